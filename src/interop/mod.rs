//! Interoperation with other crates, each behind its cargo feature.
//!
//! - `nalgebra`: conversions between exactdq's `f64` types and nalgebra's quaternions, unit dual
//!   quaternions and isometries, and the `approx` comparison traits (the `approx` version
//!   nalgebra uses) for [`Quaternion<f64>`](crate::Quaternion),
//!   [`Dual<f64>`](crate::Dual) and [`DualQuaternion<f64>`](crate::DualQuaternion).

#[cfg(feature = "nalgebra")]
pub mod nalgebra;

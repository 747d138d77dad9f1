#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![deny(unconditional_recursion)]

#[macro_use]
mod macros;

pub mod algebra;
pub mod budget;
pub mod check;
mod error;
mod escape;
pub mod formula;
pub mod geometry;
pub mod interop;
pub mod language;
pub mod paper;
pub mod render;
pub mod scalar;
mod shape;
pub mod trace;

pub use algebra::{Dual, DualQuaternion, Quaternion};
pub use budget::Budget;
pub use error::{Error, Limit, Result};
pub use formula::{Formula, ToFormula};
pub use geometry::{
    Angle, Line, Plane, Vector3, first_then, point, rotation, screw, transform, transform_point,
    translation,
};
pub use language::{Document, Options, Report, run, verify};
pub use render::{RenderOptions, ToLatex, ToPlain, latex, plain, text};
pub use scalar::{
    Field, Limits, Poly, Q3, Quadratic, Rational, Real, Ring, Signed, Sqrt, ToF64, Trig, rational,
};
pub use trace::Derivation;

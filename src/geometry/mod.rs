//! Geometry: points, rotations, translations and their composition, as dual quaternions.
//!
//! | quantity | dual quaternion | function |
//! |---|---|---|
//! | point X = (x, y, z) | ξ = 1 + ε(x i + y j + z k) | [`point`], read back with [`point_coords`] |
//! | rotation by φ about the unit axis u through the origin | α_r = cos(φ/2) + sin(φ/2)(u₁ i + u₂ j + u₃ k) | [`rotation`], [`rotation_cos_sin_half`] |
//! | translation by v | α_t = 1 + ε(v₁/2 i + v₂/2 j + v₃/2 k) | [`translation`] |
//! | rotation about an axis through p | α_t(p) · α_r · α_t(−p) | [`rotation_about`] |
//! | "first a, then b" | b · a | [`compose`] |
//! | moving a point | ξ' = α ξ α̃ (α̃ the combined conjugate) | [`transform`], [`transform_point`] |
//!
//! Angles are exact: an [`Angle`] is a rational multiple of π, and the rotation needs the exact
//! cosine and sine of the half-angle from the scalar field ([`Trig`](crate::Trig)). A field
//! that does not contain them answers with a typed error that says what is needed.

mod angle;
mod motion;
mod point;
mod rotation;

pub use angle::Angle;
pub use motion::{compose, rotation_about, transform, transform_point, translation};
pub use point::{is_point, point, point_coords};
pub use rotation::{normalize_axis, rotation, rotation_cos_sin_half};

/// The error of the first invalid coefficient (see [`Ring::check`](crate::Ring::check)): every
/// geometry function that returns a `Result` checks its result, so an exact scalar whose
/// infallible operators had to give up (a field past the limits) is reported, not returned.
pub(crate) fn check_all<'a, T: crate::Ring + 'a>(
    values: impl IntoIterator<Item = &'a T>,
) -> crate::Result<()> {
    values.into_iter().try_for_each(|v| v.check())
}

/// A vector of three scalars `(x, y, z)`.
pub type Vector3<T> = [T; 3];

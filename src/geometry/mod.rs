//! Geometry: points, rotations, translations and their composition, as dual quaternions.
//!
//! | quantity | dual quaternion | function |
//! |---|---|---|
//! | point X = (x, y, z) | ξ = 1 + ε(x i + y j + z k) | [`point`], read back with [`point_coords`] |
//! | rotation by φ about the unit axis u through the origin | α_r = cos(φ/2) + sin(φ/2)(u₁ i + u₂ j + u₃ k) | [`rotation`], [`rotation_cos_sin_half`] |
//! | translation by v | α_t = 1 + ε(v₁/2 i + v₂/2 j + v₃/2 k) | [`translation`] |
//! | rotation about an axis through p | α_t(p) · α_r · α_t(−p) | [`rotation_about`] |
//! | "first a, then b" | b · a | [`first_then`]`(a, b)` (the motions in the order they happen); [`product`]`(b, a)` (the factors in the order written) |
//! | moving a point | ξ' = α ξ α̃ (α̃ the combined conjugate) | [`transform`]`(α, ξ)`, [`transform_point`]`(α, X)`: the motion first |
//! | the three conjugates | ᾱ, α̂, α̃ | [`conjugate`] |
//! | inverse, unit | ᾱ (α ᾱ)⁻¹, α / ‖α‖ | [`inverse`], [`normalize`], [`normalize_f64`] |
//! | the 4×4 matrix [[R, t], [0, 1]], and back | R from r, t = 2 d r̄ | [`to_matrix`], [`from_matrix`], [`rotation_matrix`], [`rotor_from_matrix`] |
//! | Plücker line (d, m = p × d) | the dual vector d + ε m, moved by α (d + εm) ᾱ | [`Line`], [`transform_line`], [`distance_squared_to_line`], [`common_perpendicular`] |
//! | plane n · x = offset | n' = R n, offset' = offset + n' · t | [`Plane`], [`transform_plane`] |
//! | q and −q, the inverse motion | one motion | [`same_motion`], [`canonical_sign`], [`inverse_transform_point`] |
//! | screw by φ and h about the line û + εm | cos(Θ/2) + sin(Θ/2)(û + εm), Θ = φ + εh | [`screw`], [`screw_from_moment`] |
//! | the screw of a motion (Chasles) | direction, moment, point, angle, displacement, pitch | [`screw_params`] |
//! | powers | qⁿ exactly, qᵗ exactly for angles p·π/q | [`pow_int`], [`pow_rational`] |
//! | logarithm, exponential, interpolation (`f64`) | log q = (Θ/2)(û + εm), exp, qᵗ, a(a⁻¹b)ᵗ | [`log`], [`exp`], [`pow_f64`], [`sclerp`] |
//!
//! # Traced variants
//! Each algorithm is written once, as `*_with(…, names, trace)`: it reports every value it
//! produces to a [`Trace`](crate::trace::Trace) sink, named by [`Names`](crate::trace::Names)
//! (the result's label and its inputs'). The plain function is the same code with the no-op
//! sink [`NoTrace`](crate::trace::NoTrace) and the default labels of [`names`], so it records
//! and clones nothing. Pass a [`Derivation`](crate::trace::Derivation) to keep the steps.
//!
//! Angles are exact: an [`Angle`] is a rational multiple of π, and the rotation needs the exact
//! cosine and sine of the half-angle from the scalar field ([`Trig`](crate::Trig)). A field
//! that does not contain them answers with a typed error that says what is needed.

mod chasles;
mod interpolate;
mod line;
mod matrix;
mod motion;
pub mod names;
mod plane;
mod point;
mod power;
mod present;
mod renormalize;
mod rotation;
mod same;
mod screw;
mod unit;

pub(crate) use crate::shape::vec3;
pub use crate::shape::{Matrix, Vector3};
pub(crate) use crate::shape::{check_all, vector_text};

pub use crate::shape::Angle;
pub use chasles::{MAX_PI_DENOMINATOR, Pitch, ScrewKind, ScrewParams, screw_params};
pub use interpolate::{UNIT_TOLERANCE, exp, is_unit_f64, log, pow_f64, sclerp};
pub use line::{
    CommonPerpendicular, Line, common_perpendicular, distance_squared_to_line, distance_to_line,
    transform_line, transform_line_with,
};
pub use matrix::{
    Matrix3, Matrix4, from_matrix, rotation_matrix, rotor_from_matrix, to_matrix, to_matrix_with,
};
pub use motion::{
    conjugate, conjugate_with, first_then, first_then_with, product, product_with, rotation_about,
    rotation_about_with, sandwich_with, transform, transform_point, transform_point_with,
    transform_with, translation, translation_with,
};
pub use plane::{Plane, transform_plane, transform_plane_with};
pub use point::{is_point, point, point_coords, point_coords_with, point_with};
pub use power::{MAX_EXACT_EXPONENT, pow_int, pow_int_with, pow_rational, pow_rational_with};
pub use renormalize::normalize_f64;
pub use rotation::{
    normalize_axis, rotation, rotation_cos_sin_half, rotation_cos_sin_half_with, rotation_with,
};
pub use same::{canonical_sign, inverse_transform_point, same_motion, same_motion_within};
pub use screw::{screw, screw_from_moment, screw_from_moment_with, screw_with};
pub use unit::{inverse, inverse_with, normalize, normalize_with};
pub(crate) use vec3::{cross, dot};

/// `e` as met while computing `what()` ([`Error::Context`](crate::Error::Context)): the
/// scalar's errors (a value not in the field, a limit passed) then say which geometric value
/// needed them. The geometry's own errors, which already say so (a zero axis, a non-unit
/// half-angle pair), and errors that already have a context are left as they are.
pub(crate) fn in_context(e: crate::Error, what: impl FnOnce() -> String) -> crate::Error {
    use crate::Error;
    match e {
        Error::ZeroAxis
        | Error::NotUnit { .. }
        | Error::InvalidMoment { .. }
        | Error::NoExactPower { .. }
        | Error::Context { .. } => e,
        e => e.context(what()),
    }
}

/// `Ok` for a unit dual quaternion; for an exact scalar otherwise [`Error::NotUnit`]
/// saying which of the two conditions failed: r r̄ = 1, or
/// r d̄ + d r̄ = 0 (the dual part orthogonal to the real part). `f64` is not checked (a rounded
/// motion is seldom exactly a unit; [`normalize_f64`] makes one as near as `f64` can).
pub(crate) fn require_unit<T: crate::Ring>(alpha: &crate::DualQuaternion<T>) -> crate::Result<()> {
    check_all(alpha.coefficient_refs())?;
    if !T::is_exact() {
        return Ok(());
    }
    let motion = || {
        let c = alpha.coefficient_refs().map(|c| c.describe());
        format!("the motion ({})", c.join(", "))
    };
    let norm = alpha.real.norm_squared();
    if !norm.is_one() {
        return Err(crate::Error::NotUnit {
            value: format!(
                "{}, whose real part r has r r̄ = {} (not 1),",
                motion(),
                norm.describe()
            ),
        });
    }
    let cross_terms = alpha.real.dot(&alpha.dual).double();
    if !cross_terms.is_zero() {
        return Err(crate::Error::NotUnit {
            value: format!(
                "{}, whose dual part d is not orthogonal to its real part r \
                 (r d̄ + d r̄ = {}, not 0),",
                motion(),
                cross_terms.describe()
            ),
        });
    }
    Ok(())
}

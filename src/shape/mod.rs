//! The geometric values themselves — exact angles, Plücker lines, planes and matrices — as
//! data with their constructors and checks, below the trace layer so that a derivation step can
//! hold them ([`trace::Value`](crate::trace::Value)). The algorithms on them (moving a line, a
//! motion's matrix, …) are the geometry's, which re-exports these types: their public paths are
//! `exactdq::geometry::Angle`, `geometry::Line`, `geometry::Plane` and `geometry::Matrix`.

pub(crate) mod angle;
pub(crate) mod line;
pub(crate) mod matrix;
pub(crate) mod plane;
pub(crate) mod vec3;

pub use angle::Angle;
pub use line::Line;
pub use matrix::Matrix;
pub use plane::Plane;

/// A vector of three scalars `(x, y, z)`.
pub type Vector3<T> = [T; 3];

/// The error of the first invalid coefficient (see [`Ring::check`](crate::Ring::check)): every
/// geometry function that returns a `Result` checks its result, so an exact scalar whose
/// infallible operators had to give up (a field past the limits) is reported, not returned.
pub(crate) fn check_all<'a, T: crate::Ring + 'a>(
    values: impl IntoIterator<Item = &'a T>,
) -> crate::Result<()> {
    values.into_iter().try_for_each(|v| v.check())
}

/// `(1, 2, 3)`: a vector in messages.
pub(crate) fn vector_text<T: crate::Ring>(v: &Vector3<T>) -> String {
    let [x, y, z] = v;
    format!("({}, {}, {})", x.describe(), y.describe(), z.describe())
}

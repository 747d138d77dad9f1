//! Points as dual quaternions: X = (x, y, z) ↦ ξ = 1 + ε(x i + y j + z k).

use super::Vector3;
use crate::algebra::{DualQuaternion, Quaternion};
use crate::scalar::Ring;

/// The dual quaternion ξ = 1 + ε(x i + y j + z k) of the point `(x, y, z)`.
///
/// # Examples
/// ```
/// use exactdq::geometry::{point, point_coords};
/// use exactdq::{rational, Rational};
/// let xi = point([rational(4, 1), rational(2, 1), rational(2, 1)]);
/// assert_eq!(xi.coefficients()[5], rational(4, 1)); // the εi slot
/// assert_eq!(point_coords(&xi), [rational(4, 1), rational(2, 1), rational(2, 1)]);
/// ```
pub fn point<T: Ring>(p: Vector3<T>) -> DualQuaternion<T> {
    let [x, y, z] = p;
    DualQuaternion::new(Quaternion::one(), Quaternion::pure(x, y, z))
}

/// The point `(x, y, z)` read back from the εi, εj, εk slots of ξ.
///
/// The other slots are not looked at; [`is_point`] checks that they are those of a point.
pub fn point_coords<T: Clone>(xi: &DualQuaternion<T>) -> Vector3<T> {
    xi.dual.vector()
}

/// Whether `xi` has the form 1 + ε(x i + y j + z k) of a point (exactly, for exact scalars).
pub fn is_point<T: Ring>(xi: &DualQuaternion<T>) -> bool {
    xi.real == Quaternion::one() && xi.dual.w.is_zero()
}

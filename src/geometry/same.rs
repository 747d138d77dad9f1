//! A motion is a dual quaternion up to sign: α and −α move every point alike. Comparing motions,
//! choosing one sign, and the inverse motion applied to a point.

use super::{Vector3, transform_point};
use crate::algebra::DualQuaternion;
use crate::error::Result;
use crate::scalar::{Ring, Signed};
use std::cmp::Ordering;

/// Whether `a` and `b` are the same motion: `a == b` or `a == −b` (exactly, for exact scalars;
/// for `f64` bit for bit up to the sign — see [`same_motion_within`]).
///
/// # Examples
/// ```
/// use exactdq::geometry::{rotation, same_motion, Angle};
/// use exactdq::Real;
/// let z = |n| Real::from(n);
/// let a = rotation([z(0), z(0), z(1)], Angle::pi_fraction(1, 2)?)?;
/// let b = rotation([z(0), z(0), z(1)], Angle::pi_fraction(5, 2)?)?; // a full turn more
/// assert_eq!(b, -&a);
/// assert!(same_motion(&a, &b));
/// assert!(!same_motion(&a, &DualQuaternion::identity()));
/// # use exactdq::DualQuaternion;
/// # Ok::<(), exactdq::Error>(())
/// ```
#[must_use]
pub fn same_motion<T: Ring>(a: &DualQuaternion<T>, b: &DualQuaternion<T>) -> bool {
    a == b || *a == -b
}

/// Whether `a` and `b` are the same motion up to `tolerance`: every coefficient of `a − b`, or
/// every coefficient of `a + b`, is at most `tolerance` in absolute value. For `f64` (a NaN
/// coefficient is never within); for an exact scalar with a zero tolerance it is
/// [`same_motion`].
///
/// # Examples
/// ```
/// use exactdq::geometry::same_motion_within;
/// use exactdq::DualQuaternion;
/// let a = DualQuaternion::<f64>::from_coefficients([0.6, 0.0, 0.0, 0.8, 0.0, 0.5, 0.0, 0.0]);
/// let b = DualQuaternion::from_coefficients([-0.6, 0.0, 0.0, -0.8 + 1e-15, 0.0, -0.5, 0.0, 0.0]);
/// assert!(same_motion_within(&a, &b, &1e-12));
/// assert!(!same_motion_within(&a, &b, &1e-16));
/// ```
#[must_use]
#[allow(clippy::eq_op)] // `x == x` is false only for NaN, which is never within
pub fn same_motion_within<T: Signed>(
    a: &DualQuaternion<T>,
    b: &DualQuaternion<T>,
    tolerance: &T,
) -> bool {
    let close = |x: T| (x.abs_exact() - tolerance).sign() != Ordering::Greater && x == x;
    let (a, b) = (a.coefficient_refs(), b.coefficient_refs());
    let all = |f: &dyn Fn(&T, &T) -> T| a.iter().zip(&b).all(|(x, y)| close(f(x, y)));
    all(&|x, y| x.clone() - y) || all(&|x, y| x.clone() + y)
}

/// Of `alpha` and `−alpha` (the same motion) the one whose first non-zero coefficient, in the
/// order `[1, i, j, k, ε, εi, εj, εk]`, is positive: for a unit α the real part's w > 0, or for a
/// half turn (w = 0) its first non-zero axis component. [`from_matrix`](super::from_matrix)
/// returns this sign, so `from_matrix(&to_matrix(&a)?)? == canonical_sign(&a)`.
///
/// # Examples
/// ```
/// use exactdq::geometry::{canonical_sign, same_motion, translation};
/// use exactdq::rational;
/// let t = translation([rational(1, 1), rational(0, 1), rational(0, 1)]);
/// assert_eq!(canonical_sign(&-&t), t);
/// assert!(same_motion(&canonical_sign(&-&t), &-&t));
/// ```
#[must_use]
pub fn canonical_sign<T: Signed>(alpha: &DualQuaternion<T>) -> DualQuaternion<T> {
    let first = alpha.coefficient_refs().into_iter().find(|c| !c.is_zero());
    match first.map(Signed::sign) {
        Some(Ordering::Less) => -alpha,
        _ => alpha.clone(),
    }
}

/// The inverse motion applied to `point`: the point p with `transform_point(alpha, p) = point`.
/// For a unit α the inverse is the quaternion conjugate ᾱ = r̄ + εd̄, so this is
/// [`transform_point`] with ᾱ: R⁻¹(point − t) without a division.
///
/// # Errors
/// As [`transform_point`]: [`Error::NotUnit`](crate::Error::NotUnit) when, for an exact scalar,
/// `alpha` is not a unit.
///
/// # Examples
/// ```
/// use exactdq::geometry::{inverse_transform_point, rotation_cos_sin_half, transform_point, translation};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let turn = rotation_cos_sin_half([z(1), z(2), z(2)], rational(3, 5), rational(4, 5))?;
/// let m = &translation([z(1), z(-2), z(3)]) * &turn;
/// let p = [rational(1, 2), z(7), z(-4)];
/// assert_eq!(inverse_transform_point(&m, transform_point(&m, p.clone())?)?, p);
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn inverse_transform_point<T: Ring>(
    alpha: &DualQuaternion<T>,
    point: Vector3<T>,
) -> Result<Vector3<T>> {
    transform_point(&alpha.conjugate_quaternion(), point)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{rotation_cos_sin_half, translation};
    use crate::scalar::{Rational, rational};

    #[test]
    fn signs_and_inverses() {
        let z = |n| rational(n, 1);
        let half_turn = rotation_cos_sin_half([z(0), z(-3), z(4)], z(0), z(1)).unwrap();
        // w = 0: the first non-zero coefficient is the y component, −3/5
        assert_eq!(half_turn.real.y, rational(-3, 5));
        let c = canonical_sign(&half_turn);
        assert_eq!(c, -&half_turn);
        assert_eq!(canonical_sign(&c), c);
        assert!(same_motion(&c, &half_turn));
        let shifted = &translation([z(1), z(0), z(0)]) * &half_turn;
        assert!(!same_motion(&shifted, &half_turn));
        assert!(!same_motion_within(&shifted, &half_turn, &rational(1, 10)));
        assert!(same_motion_within(&shifted, &-&half_turn, &z(1)));
        let p = [z(2), z(3), z(5)];
        let back = inverse_transform_point(&shifted, p.clone()).unwrap();
        assert_eq!(transform_point(&shifted, back).unwrap(), p);
        let not_unit = shifted.scale(&z(3));
        assert!(inverse_transform_point(&not_unit, p).is_err());
        let zero = DualQuaternion::<Rational>::zero();
        assert_eq!(canonical_sign(&zero), zero);
    }

    #[test]
    fn nan_is_never_within() {
        let nan = DualQuaternion::<f64>::from_coefficients([f64::NAN; 8]);
        assert!(!same_motion_within(&nan, &nan, &1.0));
        assert!(!same_motion(&nan, &nan));
    }
}

//! Operators on [`Quaternion<T>`], for any scalar `T: Ring`.
//!
//! Provided, each in the four forms `a op b`, `a op &b`, `&a op b`, `&a op &b` and as `op=`
//! (by value and by reference):
//! - `Quaternion + Quaternion`, `Quaternion − Quaternion` (component-wise);
//! - `Quaternion × Quaternion` (Hamilton product, followed by the [`Ring::normalize_many`]
//!   hint on the four coefficients);
//! - `Quaternion × T` (scaling every coefficient, [`Quaternion::scale`]);
//! - unary `−Quaternion`.
//!
//! The canonical implementation of each operator takes both operands by reference; the other
//! forms are derived by `forward_binop!` / `forward_neg!`.

use super::Quaternion;
use crate::scalar::Ring;
use core::ops::{Add, Mul, Neg, Sub};

// (w₁ + x₁i + y₁j + z₁k) + (w₂ + x₂i + y₂j + z₂k) = (w₁ + w₂) + (x₁ + x₂)i + (y₁ + y₂)j + (z₁ + z₂)k
impl<'b, T: Ring> Add<&'b Quaternion<T>> for &Quaternion<T> {
    type Output = Quaternion<T>;
    fn add(self, rhs: &'b Quaternion<T>) -> Quaternion<T> {
        self.clone().add_owned(rhs)
    }
}
forward_binop!([T: Ring] Quaternion<T>, Quaternion<T>, Add, add, AddAssign, add_assign; T: Ring);

// (w₁ + x₁i + y₁j + z₁k) − (w₂ + x₂i + y₂j + z₂k) = (w₁ − w₂) + (x₁ − x₂)i + (y₁ − y₂)j + (z₁ − z₂)k
impl<'b, T: Ring> Sub<&'b Quaternion<T>> for &Quaternion<T> {
    type Output = Quaternion<T>;
    fn sub(self, rhs: &'b Quaternion<T>) -> Quaternion<T> {
        self.clone().sub_owned(rhs)
    }
}
forward_binop!([T: Ring] Quaternion<T>, Quaternion<T>, Sub, sub, SubAssign, sub_assign; T: Ring);

/// The Hamilton product (i² = j² = k² = ijk = −1; not commutative).
///
/// # Examples
/// ```
/// use exactdq::{Quaternion, rational};
///
/// let i = Quaternion::new(rational(0, 1), rational(1, 1), rational(0, 1), rational(0, 1));
/// let j = Quaternion::new(rational(0, 1), rational(0, 1), rational(1, 1), rational(0, 1));
/// let k = Quaternion::new(rational(0, 1), rational(0, 1), rational(0, 1), rational(1, 1));
/// assert_eq!(&i * &j, k.clone());
/// assert_eq!(&j * &i, -k.clone());
/// assert_eq!(&i * &j * &k, -Quaternion::one());
///
/// let p = Quaternion::new(rational(1, 2), rational(1, 1), rational(0, 1), rational(-1, 1));
/// let q = Quaternion::new(rational(2, 1), rational(0, 1), rational(1, 3), rational(1, 1));
/// // w = 1 − 0 − 0 + 1 = 2, x = 0 + 2 + 1/3 + 0, y = 1/6 − 1 + 0 + 0, z = 1/2 + 1/3 − 0 − 2
/// assert_eq!(
///     p * q,
///     Quaternion::new(rational(2, 1), rational(7, 3), rational(-5, 6), rational(-7, 6))
/// );
/// ```
// (w₁ + x₁i + y₁j + z₁k)(w₂ + x₂i + y₂j + z₂k) =
//       (w₁w₂ − x₁x₂ − y₁y₂ − z₁z₂)
//     + (w₁x₂ + x₁w₂ + y₁z₂ − z₁y₂) i
//     + (w₁y₂ − x₁z₂ + y₁w₂ + z₁x₂) j
//     + (w₁z₂ + x₁y₂ − y₁x₂ + z₁w₂) k
impl<'b, T: Ring> Mul<&'b Quaternion<T>> for &Quaternion<T> {
    type Output = Quaternion<T>;
    fn mul(self, rhs: &'b Quaternion<T>) -> Quaternion<T> {
        self.mul_raw(rhs).normalized()
    }
}
forward_binop!([T: Ring] Quaternion<T>, Quaternion<T>, Mul, mul, MulAssign, mul_assign; T: Ring);

// (w + xi + yj + zk)·t = wt + xt i + yt j + zt k
impl<'b, T: Ring> Mul<&'b T> for &Quaternion<T> {
    type Output = Quaternion<T>;
    fn mul(self, rhs: &'b T) -> Quaternion<T> {
        self.scale(rhs)
    }
}
forward_binop!([T: Ring] Quaternion<T>, T, Mul, mul, MulAssign, mul_assign; T: Ring);

// −(w + xi + yj + zk) = −w − xi − yj − zk
impl<T: Ring> Neg for &Quaternion<T> {
    type Output = Quaternion<T>;
    fn neg(self) -> Quaternion<T> {
        Quaternion::new(
            -self.w.clone(),
            -self.x.clone(),
            -self.y.clone(),
            -self.z.clone(),
        )
    }
}
forward_neg!([T: Ring] Quaternion<T>; T: Ring);

//! Operators on [`DualQuaternion<T>`], for any scalar `T: Ring`.
//!
//! Provided, each in the four forms `a op b`, `a op &b`, `&a op b`, `&a op &b` and as `op=`
//! (by value and by reference):
//! - `DualQuaternion + DualQuaternion`, `DualQuaternion − DualQuaternion` (coefficient-wise;
//!   `+` is not composition of motions, `*` is);
//! - `DualQuaternion × DualQuaternion` (the product; composition of motions, later motions on
//!   the left), followed by one [`Ring::normalize_many`] hint on all eight coefficients;
//! - `DualQuaternion × T` (scaling every coefficient, [`DualQuaternion::scale`]);
//! - unary `−DualQuaternion`.
//!
//! The canonical implementation of each operator takes both operands by reference; the other
//! forms are derived by `forward_binop!` / `forward_neg!`, except the product's: given an
//! operand by value, it writes the product into that operand's memory when the scalar can
//! ([`Ring::dual_quaternion_product_into`]), so a chain `m = d * m` allocates nothing for `m`.
//! The values are the same either way.

use super::{DualQuaternion, Quaternion};
use crate::scalar::Ring;
use core::ops::{Add, Mul, Neg, Sub};

// (r₁ + εd₁) + (r₂ + εd₂) = (r₁ + r₂) + ε(d₁ + d₂)
impl<'b, T: Ring> Add<&'b DualQuaternion<T>> for &DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    fn add(self, rhs: &'b DualQuaternion<T>) -> DualQuaternion<T> {
        DualQuaternion::new(
            self.real.clone().add_owned(&rhs.real),
            self.dual.clone().add_owned(&rhs.dual),
        )
    }
}
forward_binop!([T: Ring] DualQuaternion<T>, DualQuaternion<T>, Add, add, AddAssign, add_assign; T: Ring);

// (r₁ + εd₁) − (r₂ + εd₂) = (r₁ − r₂) + ε(d₁ − d₂)
impl<'b, T: Ring> Sub<&'b DualQuaternion<T>> for &DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    fn sub(self, rhs: &'b DualQuaternion<T>) -> DualQuaternion<T> {
        DualQuaternion::new(
            self.real.clone().sub_owned(&rhs.real),
            self.dual.clone().sub_owned(&rhs.dual),
        )
    }
}
forward_binop!([T: Ring] DualQuaternion<T>, DualQuaternion<T>, Sub, sub, SubAssign, sub_assign; T: Ring);

/// The dual quaternion product (composition of motions: `α_t * α_r` rotates, then translates).
///
/// The three quaternion products are Hamilton products; the eight result coefficients get one
/// [`Ring::normalize_many`] hint together. For exact `T` a zero dual part skips its products,
/// the dual part's two products are summed as one ([`Ring::sum_of_products`]), and a scalar
/// may compute the whole product its own way ([`Ring::dual_quaternion_product`]: `Q3` and
/// `Real` in ℚ(√p) sum and reduce in machine words).
///
/// # Examples
/// ```
/// use exactdq::{DualQuaternion, rational};
///
/// let q = |n: i64| rational(n, 1);
/// // ε·ε = 0
/// let eps = DualQuaternion::from_coefficients([q(0), q(0), q(0), q(0), q(1), q(0), q(0), q(0)]);
/// assert_eq!(&eps * &eps, DualQuaternion::zero());
///
/// // (i + εj)(j + εk) = ij + ε(ik + jj) = k + ε(−j − 1)
/// let a = DualQuaternion::from_coefficients([q(0), q(1), q(0), q(0), q(0), q(0), q(1), q(0)]);
/// let b = DualQuaternion::from_coefficients([q(0), q(0), q(1), q(0), q(0), q(0), q(0), q(1)]);
/// assert_eq!(
///     (a * b).coefficients(),
///     [q(0), q(0), q(0), q(1), q(-1), q(0), q(-1), q(0)],
/// );
/// ```
// (r₁ + εd₁)(r₂ + εd₂) = r₁r₂ + ε(r₁d₂ + d₁r₂), since ε² = 0
impl<'b, T: Ring> Mul<&'b DualQuaternion<T>> for &DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    // inlined into the caller, as nalgebra's products are: for f64 the product is a few dozen
    // vector instructions, and a call around them costs a measurable part of it
    #[inline]
    fn mul(self, rhs: &'b DualQuaternion<T>) -> DualQuaternion<T> {
        let (r1, d1) = (&self.real, &self.dual);
        let (r2, d2) = (&rhs.real, &rhs.dual);
        if let Some(c) = T::dual_quaternion_product(
            [&r1.w, &r1.x, &r1.y, &r1.z, &d1.w, &d1.x, &d1.y, &d1.z],
            [&r2.w, &r2.x, &r2.y, &r2.z, &d2.w, &d2.x, &d2.y, &d2.z],
        ) {
            return DualQuaternion::from_coefficients(c);
        }
        let real = r1.mul_raw(r2);
        // Exact zeros (pure rotations) skip their products; f64 always computes them, so that
        // NaN, infinities and signed zeros propagate as IEEE arithmetic says.
        let skip = T::is_exact();
        let dual = match (skip && d1.is_zero(), skip && d2.is_zero()) {
            (true, true) => Quaternion::zero(),
            (true, false) => r1.mul_raw(d2),
            (false, true) => d1.mul_raw(r2),
            (false, false) if skip => Quaternion::mul_add_raw(r1, d2, d1, r2),
            (false, false) => r1.mul_raw(d2).add_owned(&d1.mul_raw(r2)),
        };
        DualQuaternion::new(real, dual).normalized()
    }
}

impl<T: Ring> DualQuaternion<T> {
    /// `self · other` (when `self_on_left`) or `other · self` into `self`, reusing its memory,
    /// when the scalar can ([`Ring::dual_quaternion_product_into`]); `false`, and `self`
    /// unchanged, otherwise.
    #[inline]
    fn product_into(&mut self, other: &DualQuaternion<T>, self_on_left: bool) -> bool {
        let (r, d) = (&other.real, &other.dual);
        let (mr, md) = (&mut self.real, &mut self.dual);
        T::dual_quaternion_product_into(
            [&r.w, &r.x, &r.y, &r.z, &d.w, &d.x, &d.y, &d.z],
            [
                &mut mr.w, &mut mr.x, &mut mr.y, &mut mr.z, &mut md.w, &mut md.x, &mut md.y,
                &mut md.z,
            ],
            self_on_left,
        )
    }
}

/// The product with the left operand by value: its memory holds the result when the scalar
/// can reuse it (`Q3`, `Real` in ℚ(√p)), so `m = m * d` allocates nothing for `m`.
impl<'r, T: Ring> Mul<&'r DualQuaternion<T>> for DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    #[inline]
    fn mul(mut self, rhs: &'r DualQuaternion<T>) -> DualQuaternion<T> {
        if self.product_into(rhs, true) {
            self
        } else {
            &self * rhs
        }
    }
}

/// The product with the right operand by value: its memory holds the result when the scalar
/// can reuse it, so a chain `m = d * m` allocates nothing for `m`.
impl<T: Ring> Mul<DualQuaternion<T>> for &DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    #[inline]
    fn mul(self, mut rhs: DualQuaternion<T>) -> DualQuaternion<T> {
        if rhs.product_into(self, false) {
            rhs
        } else {
            self * &rhs
        }
    }
}

/// Both operands by value: the left one's memory is reused.
impl<T: Ring> Mul<DualQuaternion<T>> for DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    #[inline]
    fn mul(self, rhs: DualQuaternion<T>) -> DualQuaternion<T> {
        self * &rhs
    }
}

impl<T: Ring> core::ops::MulAssign<DualQuaternion<T>> for DualQuaternion<T> {
    #[inline]
    fn mul_assign(&mut self, rhs: DualQuaternion<T>) {
        *self *= &rhs;
    }
}

impl<'r, T: Ring> core::ops::MulAssign<&'r DualQuaternion<T>> for DualQuaternion<T> {
    #[inline]
    fn mul_assign(&mut self, rhs: &'r DualQuaternion<T>) {
        if !self.product_into(rhs, true) {
            *self = &*self * rhs;
        }
    }
}

// (r + εd)·t = rt + ε dt
impl<'b, T: Ring> Mul<&'b T> for &DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    fn mul(self, rhs: &'b T) -> DualQuaternion<T> {
        self.scale(rhs)
    }
}
forward_binop!([T: Ring] DualQuaternion<T>, T, Mul, mul, MulAssign, mul_assign; T: Ring);

// −(r + εd) = −r + ε(−d)
impl<T: Ring> Neg for &DualQuaternion<T> {
    type Output = DualQuaternion<T>;
    fn neg(self) -> DualQuaternion<T> {
        DualQuaternion::new(-&self.real, -&self.dual)
    }
}
forward_neg!([T: Ring] DualQuaternion<T>; T: Ring);

//! The arithmetic operators of [`Real`] (`+ − × ÷` and negation, by value and by reference).
//!
//! Values of one field (the same interned tower) combine directly; values of two fields are
//! first mapped into their compositum ([`union`](super::union)). Rationals combine with any
//! field without the compositum machinery. An operation that cannot be carried out (a compositum
//! past the limits, a coefficient past the size limit) gives an invalid value carrying the error.

use super::coeffs::Coeffs;
use super::union::union;
use super::{Limits, QuadKind, Real, Repr, Tower};
use crate::error::Error;
use crate::scalar::accumulate;
use crate::scalar::{Field, Rational};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use std::sync::Arc;

mod fused;

pub(super) use fused::{
    dual_quaternion_product_quadratic, dual_quaternion_product_quadratic_into,
    sum_of_products_quadratic,
};

/// Both operands in one tower: `(tower, num_a, den_a, num_b, den_b)` (borrowed when possible).
pub(super) enum Aligned<'a> {
    Same(
        &'a Arc<Tower>,
        &'a [BigInt],
        &'a BigInt,
        &'a [BigInt],
        &'a BigInt,
    ),
    Mapped(Arc<Tower>, Vec<BigInt>, BigInt, Vec<BigInt>, BigInt),
    /// One side is rational: `(tower, num, den of the other, rational num, rational den, rational on the left?)`.
    Scalar(
        &'a Arc<Tower>,
        &'a [BigInt],
        &'a BigInt,
        &'a BigInt,
        &'a BigInt,
        bool,
    ),
}

pub(super) fn align<'a>(a: &'a Real, b: &'a Real) -> std::result::Result<Aligned<'a>, Real> {
    let (ta, na, da) = match &a.repr {
        Repr::Value { tower, num, den } => (tower, num, den),
        Repr::Invalid(_) => return Err(a.clone()),
    };
    let (tb, nb, db) = match &b.repr {
        Repr::Value { tower, num, den } => (tower, num, den),
        Repr::Invalid(_) => return Err(b.clone()),
    };
    if Arc::ptr_eq(ta, tb) {
        return Ok(Aligned::Same(ta, na, da, nb, db));
    }
    if tb.is_rationals() {
        return Ok(Aligned::Scalar(ta, na, da, &nb[0], db, false));
    }
    if ta.is_rationals() {
        return Ok(Aligned::Scalar(tb, nb, db, &na[0], da, true));
    }
    match union(ta, tb) {
        Ok(u) => {
            let n = u.tower.degree();
            let (xa, ya) = u.left.apply(na, da, n);
            let (xb, yb) = u.right.apply(nb, db, n);
            Ok(Aligned::Mapped(u.tower.clone(), xa, ya, xb, yb))
        }
        Err(e) => Err(Real::invalid(e)),
    }
}

/// The largest bit length among the numerators and the denominator.
pub(super) fn max_bits(num: &[BigInt], den: &BigInt) -> u64 {
    num.iter().map(BigInt::bits).fold(den.bits(), u64::max)
}

/// Checks the coefficient-size limit of a fresh result.
pub(super) fn checked(
    tower: Arc<Tower>,
    num: impl Into<Coeffs>,
    den: BigInt,
    what: &'static str,
) -> Real {
    let num = num.into();
    let bits = max_bits(&num, &den);
    if !super::limits::bits_allowed(bits) {
        let limit = Limits::current().max_coefficient_bits;
        return Real::invalid(Error::LimitExceeded {
            value: what.to_string(),
            field: tower.field_description(),
            limit: crate::error::Limit::CoefficientBits {
                needed: Some(bits),
                max: limit,
            },
            needed: format!("{bits} bits"),
        });
    }
    Real::raw(tower, num, den)
}

/// `na/da ± nb/db` with numerators of the same length.
fn add_parts(
    na: &[BigInt],
    da: &BigInt,
    nb: &[BigInt],
    db: &BigInt,
    sub: bool,
) -> (Coeffs, BigInt) {
    let op = |x: BigInt, y: BigInt| if sub { x - y } else { x + y };
    if da == db {
        let num = na
            .iter()
            .zip(nb)
            .map(|(x, y)| if sub { x - y } else { x + y })
            .collect();
        return (num, da.clone());
    }
    let g = da.gcd(db);
    let (l, r) = if g.is_one() {
        (db.clone(), da.clone())
    } else {
        (db / &g, da / &g)
    };
    let num = na.iter().zip(nb).map(|(x, y)| op(x * &l, y * &r)).collect();
    (num, da * &l)
}

fn add_real(a: &Real, b: &Real, sub: bool) -> Real {
    crate::budget::check("adding two values");
    match align(a, b) {
        Err(inv) => inv,
        Ok(Aligned::Same(t, na, da, nb, db)) => {
            let (num, den) = add_parts(na, da, nb, db, sub);
            checked(t.clone(), num, den, "a sum")
        }
        Ok(Aligned::Mapped(t, na, da, nb, db)) => {
            let (num, den) = add_parts(&na, &da, &nb, &db, sub);
            checked(t, num, den, "a sum")
        }
        Ok(Aligned::Scalar(t, n, d, q, qd, left)) => {
            // x ± q/qd, or q/qd ± x
            let mut rhs = vec![BigInt::zero(); n.len()];
            rhs[0] = q.clone();
            let (num, den) = if left {
                add_parts(&rhs, qd, n, d, sub)
            } else {
                add_parts(n, d, &rhs, qd, sub)
            };
            checked(t.clone(), num, den, "a sum")
        }
    }
}

fn mul_den(da: &BigInt, db: &BigInt) -> BigInt {
    if da.is_one() {
        db.clone()
    } else if db.is_one() {
        da.clone()
    } else {
        da * db
    }
}

fn mul_real(a: &Real, b: &Real) -> Real {
    crate::budget::check("multiplying two values");
    // 0·x = 0 and 1·x = x without arithmetic (unit quaternions are full of zeros and ones)
    if let (
        Repr::Value {
            num: na, den: da, ..
        },
        Repr::Value {
            num: nb, den: db, ..
        },
    ) = (&a.repr, &b.repr)
    {
        if na.iter().all(Zero::is_zero) || nb.iter().all(Zero::is_zero) {
            return Real::zero();
        }
        if na.len() == 1 && na[0] == *da {
            return b.clone();
        }
        if nb.len() == 1 && nb[0] == *db {
            return a.clone();
        }
    }
    match align(a, b) {
        Err(inv) => inv,
        Ok(Aligned::Same(t, na, da, nb, db)) => checked(
            t.clone(),
            t.mul_coeffs(na, nb),
            mul_den(da, db),
            "a product",
        ),
        Ok(Aligned::Mapped(t, na, da, nb, db)) => {
            let num = t.mul_vec(&na, &nb);
            checked(t, num, mul_den(&da, &db), "a product")
        }
        Ok(Aligned::Scalar(t, n, d, q, qd, _)) => {
            let num = n.iter().map(|c| c * q).collect::<Coeffs>();
            checked(t.clone(), num, mul_den(d, qd), "a product")
        }
    }
}

impl std::ops::Add<&Real> for &Real {
    type Output = Real;
    fn add(self, rhs: &Real) -> Real {
        add_real(self, rhs, false)
    }
}

impl std::ops::Sub<&Real> for &Real {
    type Output = Real;
    fn sub(self, rhs: &Real) -> Real {
        add_real(self, rhs, true)
    }
}

// (a₀ + a₁g)(b₀ + b₁g) = (a₀b₀ + a₁b₁r) + (a₀b₁ + a₁b₀)g, recursively (see `arith`)
impl std::ops::Mul<&Real> for &Real {
    type Output = Real;
    fn mul(self, rhs: &Real) -> Real {
        mul_real(self, rhs)
    }
}

impl std::ops::Div<&Real> for &Real {
    type Output = Real;
    /// Exact division; dividing by zero gives an invalid value carrying
    /// [`Error::DivisionByZero`] (use [`Field::try_div`] to get the error directly).
    fn div(self, rhs: &Real) -> Real {
        match self.try_div(rhs) {
            Ok(v) => v,
            Err(e) => Real::invalid(e),
        }
    }
}

impl std::ops::Neg for &Real {
    type Output = Real;
    fn neg(self) -> Real {
        match &self.repr {
            Repr::Value { tower, num, den } => Real::raw(
                tower.clone(),
                num.iter().map(|c| -c).collect::<Coeffs>(),
                den.clone(),
            ),
            Repr::Invalid(_) => self.clone(),
        }
    }
}

// By value, `+` and `−` work in place in the left operand's buffers (the algebra's sums of
// products take this path, so they allocate nothing new).
macro_rules! in_place_add_sub {
    ($op:ident, $method:ident, $op_assign:ident, $method_assign:ident, $negate:literal) => {
        impl std::ops::$op<&Real> for Real {
            type Output = Real;
            #[inline]
            fn $method(mut self, rhs: &Real) -> Real {
                self.add_in_place(rhs, $negate);
                self
            }
        }
        impl std::ops::$op<Real> for Real {
            type Output = Real;
            #[inline]
            fn $method(mut self, rhs: Real) -> Real {
                self.add_in_place(&rhs, $negate);
                self
            }
        }
        impl std::ops::$op_assign<&Real> for Real {
            #[inline]
            fn $method_assign(&mut self, rhs: &Real) {
                self.add_in_place(rhs, $negate);
            }
        }
        impl std::ops::$op_assign<Real> for Real {
            #[inline]
            fn $method_assign(&mut self, rhs: Real) {
                self.add_in_place(&rhs, $negate);
            }
        }
    };
}
in_place_add_sub!(Add, add, AddAssign, add_assign, false);
in_place_add_sub!(Sub, sub, SubAssign, sub_assign, true);
impl std::ops::Add<Real> for &Real {
    type Output = Real;
    #[inline]
    fn add(self, mut rhs: Real) -> Real {
        rhs.add_in_place(self, false);
        rhs
    }
}
impl std::ops::Sub<Real> for &Real {
    type Output = Real;
    #[inline]
    fn sub(self, rhs: Real) -> Real {
        // a − b = −(b − a), in b's buffers
        let mut r = -rhs;
        r.add_in_place(self, false);
        r
    }
}
forward_binop!([] Real, Real, Mul, mul, MulAssign, mul_assign;);
forward_binop!([] Real, Real, Div, div, DivAssign, div_assign;);
impl std::ops::Neg for Real {
    type Output = Real;
    #[inline]
    fn neg(mut self) -> Real {
        if let Repr::Value { num, .. } = &mut self.repr {
            for c in num.iter_mut() {
                *c = -std::mem::take(c);
            }
        }
        self
    }
}

impl Real {
    /// `self ± rhs` in place: in the buffers of `self` when both share a field (or `rhs` is
    /// rational), otherwise through the general path.
    fn add_in_place(&mut self, rhs: &Real, sub: bool) {
        let Repr::Value {
            tower: tb,
            num: nb,
            den: db,
        } = &rhs.repr
        else {
            // an invalid operand: the first error wins
            if self.check().is_ok() {
                *self = rhs.clone();
            }
            return;
        };
        let Repr::Value { tower, num, den } = &mut self.repr else {
            return;
        };
        // x ± 0 = x; 0 ± y = ±y
        if nb.iter().all(Zero::is_zero) {
            return;
        }
        if num.iter().all(Zero::is_zero) {
            *self = if sub { -rhs } else { rhs.clone() };
            return;
        }
        let same = Arc::ptr_eq(tower, tb);
        if !same && !tb.is_rationals() {
            *self = add_real(self, rhs, sub);
            return;
        }
        let nb: &[BigInt] = if same { nb } else { &nb[..1] };
        if den == db {
            for (x, y) in num.iter_mut().zip(nb) {
                if sub {
                    *x -= y;
                } else {
                    *x += y;
                }
            }
        } else {
            let g = den.gcd(db);
            let (l, r) = if g.is_one() {
                (db.clone(), den.clone())
            } else {
                (db / &g, &*den / &g)
            };
            for x in num.iter_mut() {
                *x *= &l;
            }
            for (x, y) in num.iter_mut().zip(nb) {
                if sub {
                    *x -= y * &r;
                } else {
                    *x += y * &r;
                }
            }
            *den *= &l;
        }
        let bits = max_bits(num, den);
        if !super::limits::bits_allowed(bits) {
            let (t, n, d) = (tower.clone(), std::mem::take(num), std::mem::take(den));
            *self = checked(t, n, d, "a sum");
        }
    }
}

impl Zero for Real {
    fn zero() -> Self {
        Real::raw(
            Tower::rationals(),
            Coeffs::one(BigInt::zero()),
            BigInt::one(),
        )
    }
    fn is_zero(&self) -> bool {
        match &self.repr {
            Repr::Value { num, .. } => num.iter().all(Zero::is_zero),
            Repr::Invalid(_) => false,
        }
    }
}

impl One for Real {
    fn one() -> Self {
        Real::from(1)
    }
    fn is_one(&self) -> bool {
        match &self.repr {
            Repr::Value { num, den, .. } => &num[0] == den && num[1..].iter().all(Zero::is_zero),
            Repr::Invalid(_) => false,
        }
    }
}

// Construction checks the coefficient-size limit like every operation: a rational past
// `Limits::max_coefficient_bits` is the invalid value carrying `LimitExceeded`.
impl From<Rational> for Real {
    fn from(r: Rational) -> Self {
        let (n, d) = r.into_raw();
        checked(Tower::rationals(), Coeffs::one(n), d, "a rational")
    }
}

impl From<&Rational> for Real {
    fn from(r: &Rational) -> Self {
        checked(
            Tower::rationals(),
            Coeffs::one(r.numer().clone()),
            r.denom().clone(),
            "a rational",
        )
    }
}

impl From<i64> for Real {
    fn from(n: i64) -> Self {
        checked(
            Tower::rationals(),
            Coeffs::one(BigInt::from(n)),
            BigInt::one(),
            "an integer",
        )
    }
}

impl From<BigInt> for Real {
    fn from(n: BigInt) -> Self {
        checked(
            Tower::rationals(),
            Coeffs::one(n),
            BigInt::one(),
            "an integer",
        )
    }
}

impl Tower {
    /// The product of two numerator vectors, inline for degree ≤ 2 (no vector allocated).
    fn mul_coeffs(&self, a: &[BigInt], b: &[BigInt]) -> Coeffs {
        if self.degree() == 1 {
            return Coeffs::one(&a[0] * &b[0]);
        }
        if self.degree() == 2 && self.bottom().is_none() {
            // (x₀ + x₁√r)(y₀ + y₁√r) = (x₀y₀ + x₁y₁r) + (x₀y₁ + x₁y₀)√r
            let (x0, x1, y0, y1) = (&a[0], &a[1], &b[0], &b[1]);
            return match (x1.is_zero(), y1.is_zero()) {
                (true, true) => Coeffs::two(x0 * y0, BigInt::zero()),
                (true, false) => Coeffs::two(x0 * y0, x0 * y1),
                (false, true) => Coeffs::two(x0 * y0, x1 * y0),
                (false, false) => {
                    let mut lo = x1 * y1;
                    match self.generators()[0].kind {
                        QuadKind::Prime(p) => lo *= p,
                        QuadKind::Nested => lo *= &self.generators()[0].radicand[0],
                    }
                    lo += x0 * y0;
                    let mut hi = x0 * y1;
                    hi += x1 * y0;
                    Coeffs::two(lo, hi)
                }
            };
        }
        self.mul_vec(a, b).into()
    }
}

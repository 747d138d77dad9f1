//! Equality, hashing, order and the scalar traits for [`Real`].

use super::ops::{Aligned, align};
use super::union::union;
use super::{Real, Repr, Tower};
use crate::error::{Error, Result};
use crate::scalar::fraction::{
    CommonDenominator, divide_exact_word, normalize_group, reduce_group,
};
use crate::scalar::{Field, Rational, Ring, Signed, Sqrt, ToF64};
use num_bigint::BigInt;
use num_traits::{One, Zero};
use std::cmp::Ordering;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

// ---------------------------------------------------------------- equality and hashing

impl PartialEq for Real {
    /// Exact equality of the numbers, whatever fields they are stored in.
    ///
    /// Values of fields that combine are compared in the compositum. Values whose fields
    /// cannot be combined (a compositum past the [`Limits`](super::Limits), or two user
    /// polynomials whose common field could not be built) are compared through their minimal
    /// polynomials ([`Real::minimal_polynomial`]) and which real root of it each one is, after a
    /// cheap test of their enclosures. Invalid values are equal only to invalid values with the
    /// same error.
    fn eq(&self, other: &Self) -> bool {
        let eq_parts = |na: &[BigInt], da: &BigInt, nb: &[BigInt], db: &BigInt| {
            if da == db {
                na == nb
            } else {
                na.iter().zip(nb).all(|(x, y)| x * db == y * da)
            }
        };
        match (&self.repr, &other.repr) {
            (Repr::Invalid(a), Repr::Invalid(b)) => a == b,
            (Repr::Invalid(_), _) | (_, Repr::Invalid(_)) => false,
            _ => match align(self, other) {
                Ok(Aligned::Same(_, na, da, nb, db)) => eq_parts(na, da, nb, db),
                Ok(Aligned::Mapped(_, na, da, nb, db)) => eq_parts(&na, &da, &nb, &db),
                Ok(Aligned::Scalar(_, n, d, q, qd, _)) => {
                    n[1..].iter().all(Zero::is_zero) && &n[0] * qd == q * d
                }
                // fields that cannot be combined
                Err(_) => super::compare::equal_unaligned(self, other),
            },
        }
    }
}

impl Eq for Real {}

impl Hash for Real {
    /// Rational values hash their reduced fraction, others the exact `floor(x·2⁶⁴)`: equal
    /// values hash equally whatever their fields.
    fn hash<H: Hasher>(&self, state: &mut H) {
        match &self.repr {
            Repr::Invalid(e) => {
                2u8.hash(state);
                e.to_string().hash(state);
            }
            Repr::Value { .. } => match self.to_rational() {
                Some(r) => {
                    0u8.hash(state);
                    r.hash(state);
                }
                None => {
                    1u8.hash(state);
                    super::approx::floor_scaled(self, 64).hash(state);
                }
            },
        }
    }
}

impl PartialOrd for Real {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Real {
    /// The exact order of the real numbers, a total order consistent with `==` (and so with
    /// [`Hash`]).
    ///
    /// Values of fields that combine are ordered by the exact sign of their difference; values
    /// whose fields cannot be combined by enclosures refined until they separate, once `==` has
    /// found them different.
    ///
    /// **Invalid values** sort after every valid value, and among themselves by the text of
    /// their errors (then by the errors' structure); an invalid value is `Equal` only to an
    /// invalid value with the same error. So sorting never mixes them into the numbers, and
    /// [`Real::check`] tells them apart.
    fn cmp(&self, other: &Self) -> Ordering {
        match (&self.repr, &other.repr) {
            (Repr::Invalid(a), Repr::Invalid(b)) => {
                if a == b {
                    Ordering::Equal
                } else {
                    a.to_string()
                        .cmp(&b.to_string())
                        .then_with(|| format!("{a:?}").cmp(&format!("{b:?}")))
                }
            }
            (Repr::Invalid(_), Repr::Value { .. }) => Ordering::Greater,
            (Repr::Value { .. }, Repr::Invalid(_)) => Ordering::Less,
            (Repr::Value { .. }, Repr::Value { .. }) => {
                // the fast path: the sign of the difference in the compositum
                let difference = self - other;
                if let Ok(s) = super::approx::sign(&difference) {
                    return s;
                }
                // the fields cannot be combined (or the difference passes the limits)
                if self == other {
                    Ordering::Equal
                } else {
                    super::compare::order_distinct(self, other)
                }
            }
        }
    }
}

// ---------------------------------------------------------------- the scalar traits

impl CommonDenominator for Real {
    fn den(&self) -> &BigInt {
        match &self.repr {
            Repr::Value { den, .. } => den,
            Repr::Invalid(_) => unit(),
        }
    }
    fn numerators(&self) -> impl Iterator<Item = &BigInt> {
        match &self.repr {
            Repr::Value { num, .. } => num.iter(),
            Repr::Invalid(_) => [].iter(),
        }
    }
    fn rescale(&mut self, f: &BigInt) {
        if let Repr::Value { num, den, .. } = &mut self.repr {
            for c in num.iter_mut() {
                *c *= f;
            }
            *den *= f;
        }
    }
    fn divide(&mut self, g: &BigInt) {
        if let Repr::Value { num, den, .. } = &mut self.repr {
            for c in num.iter_mut().filter(|c| !c.is_zero()) {
                *c /= g;
            }
            *den /= g;
        }
    }
    fn divide_word(&mut self, g: u64) {
        if let Repr::Value { num, den, .. } = &mut self.repr {
            for c in num.iter_mut().filter(|c| !c.is_zero()) {
                divide_exact_word(c, g);
            }
            divide_exact_word(den, g);
        }
    }
    fn set_zero_den(&mut self, d: &BigInt) {
        if let Repr::Value { den, .. } = &mut self.repr {
            *den = d.clone();
        }
    }
}

fn unit() -> &'static BigInt {
    static ONE: std::sync::OnceLock<BigInt> = std::sync::OnceLock::new();
    ONE.get_or_init(BigInt::one)
}

impl Real {
    /// Moves the value into `tower` (which must contain its field: a union target).
    fn move_to(&mut self, target: &Arc<Tower>) {
        let Repr::Value { tower, num, den } = &self.repr else {
            return;
        };
        if Arc::ptr_eq(tower, target) {
            return;
        }
        if tower.is_rationals() {
            let mut v = vec![BigInt::zero(); target.degree()];
            v[0] = num[0].clone();
            *self = Real::raw(target.clone(), v, den.clone());
            return;
        }
        match union(tower, target) {
            Ok(u) if Arc::ptr_eq(&u.tower, target) => {
                let (v, d) = u.left.apply(num, den, target.degree());
                *self = Real::raw(target.clone(), v, d);
            }
            Ok(_) => {}
            Err(e) => *self = Real::invalid(e),
        }
    }

    /// The value in lowest terms (its denominator and numerators share no factor).
    pub(crate) fn reduce(&mut self) {
        reduce_group(std::slice::from_mut(self));
    }
}

impl Ring for Real {
    fn from_i64(n: i64) -> Self {
        Real::from(n)
    }
    fn from_rational(r: &Rational) -> Self {
        Real::from(r)
    }
    fn is_exact() -> bool {
        true
    }
    fn mul_ref(&self, rhs: &Self) -> Self {
        self * rhs
    }
    /// In ℚ and ℚ(√p), with the shared denominators of normalized quaternions, the products
    /// are summed in place (no intermediate values); otherwise one product at a time.
    fn sum_of_products(terms: &[(&Self, &Self, bool)]) -> Self {
        super::ops::sum_of_products_quadratic(terms)
            .unwrap_or_else(|| crate::scalar::fold_products(terms))
    }
    /// In ℚ and ℚ(√p), with one denominator per operand, the whole product is summed, reduced
    /// and divided in machine words; otherwise the algebra's formula.
    fn dual_quaternion_product(a: [&Self; 8], b: [&Self; 8]) -> Option<[Self; 8]> {
        super::ops::dual_quaternion_product_quadratic(a, b)
    }
    /// The same product, written into the owned operand's integers.
    fn dual_quaternion_product_into(
        other: [&Self; 8],
        owned: [&mut Self; 8],
        owned_on_left: bool,
    ) -> bool {
        super::ops::dual_quaternion_product_quadratic_into(other, owned, owned_on_left)
    }
    fn describe(&self) -> String {
        self.describe_value()
    }
    /// [`Real::in_smallest_field`] for each value.
    fn move_to_smallest_fields(values: &mut [Self]) {
        super::reduce::move_to_smallest_fields(values);
    }
    fn check(&self) -> Result<()> {
        match &self.repr {
            Repr::Invalid(e) => Err((**e).clone()),
            Repr::Value { .. } => Ok(()),
        }
    }

    /// Brings the values to **one field and one shared denominator** and cancels common factors
    /// (see [`Quadratic`](crate::Quadratic)'s `normalize_many`). An invalid value among them
    /// leaves the group unchanged.
    fn normalize_many(values: &mut [Self]) {
        // the common case (the coefficients of a motion): every value already in one field, or
        // in ℚ; then no union is looked up and only the rational values move
        let mut shared: Option<&Arc<Tower>> = None;
        let mut one_field = true;
        for v in values.iter() {
            match (v.tower(), shared) {
                (None, _) => return,
                (Some(t), _) if t.is_rationals() => {}
                (Some(t), None) => shared = Some(t),
                (Some(t), Some(s)) if Arc::ptr_eq(s, t) => {}
                (Some(_), Some(_)) => one_field = false,
            }
        }
        if one_field {
            if let Some(target) = shared.cloned() {
                for v in values.iter_mut() {
                    v.move_to(&target);
                }
            }
            normalize_group(values);
            return;
        }
        let mut target: Option<Arc<Tower>> = None;
        for v in values.iter() {
            let Some(t) = v.tower() else {
                return;
            };
            target = Some(match target {
                None => t.clone(),
                Some(cur) if Arc::ptr_eq(&cur, t) || t.is_rationals() => cur,
                Some(cur) if cur.is_rationals() => t.clone(),
                Some(cur) => match union(&cur, t) {
                    Ok(u) => u.tower.clone(),
                    Err(_) => return,
                },
            });
        }
        let Some(target) = target else {
            return;
        };
        for v in values.iter_mut() {
            v.move_to(&target);
        }
        if values
            .iter()
            .any(|v| v.tower().is_none_or(|t| !Arc::ptr_eq(t, &target)))
        {
            return;
        }
        normalize_group(values);
    }
}

impl Field for Real {
    /// `1/(a + b·g) = (a − b·g)/(a² − b²·r)` recursively; at the bottom, the extended Euclidean
    /// algorithm modulo the minimal polynomial.
    fn try_inv(&self) -> Result<Self> {
        let (tower, num, den) = match &self.repr {
            Repr::Invalid(e) => return Err((**e).clone()),
            Repr::Value { tower, num, den } => (tower, num, den),
        };
        let Some((v, e)) = tower.inv_vec(num) else {
            return Err(Error::DivisionByZero {
                what: format!("1/0 (0 in {} has no inverse)", tower.field_description()),
            });
        };
        // (num/den)⁻¹ = den·v/e
        let v = v.into_iter().map(|c| c * den).collect();
        let mut r = Real::from_tower_coefficients(tower.clone(), v, e);
        r.reduce();
        r.check()?;
        Ok(r)
    }

    /// `self/2` by doubling the denominator.
    fn half(&self) -> Self {
        let mut r = self.clone();
        if let Repr::Value { den, .. } = &mut r.repr {
            *den <<= 1u32;
        }
        r
    }

    fn try_div(&self, rhs: &Self) -> Result<Self> {
        let r = self * &rhs.try_inv()?;
        r.check()?;
        Ok(r)
    }
}

impl Signed for Real {
    /// The exact sign, by interval evaluation refined until it excludes zero. An invalid value
    /// (or one whose sign needs more precision than the limits allow) gives `Equal`.
    fn sign(&self) -> Ordering {
        super::approx::sign(self).unwrap_or(Ordering::Equal)
    }
}

impl ToF64 for Real {
    /// Correctly rounded; NaN for an invalid value.
    fn to_f64(&self) -> f64 {
        super::approx::to_f64(self)
    }
}

impl Sqrt for Real {
    /// [`Real::sqrt`]: never "not in the field" — a new field is made when needed.
    fn try_sqrt(&self) -> Result<Self> {
        self.sqrt()
    }
}

impl std::fmt::Debug for Real {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.repr {
            Repr::Invalid(e) => write!(f, "Real(invalid: {e})"),
            Repr::Value { tower, .. } => {
                write!(
                    f,
                    "Real({} in {})",
                    self.describe_value(),
                    tower.field_description()
                )
            }
        }
    }
}

//! Exact equality and order of two [`Real`] values whose fields cannot be combined (their
//! compositum would pass [`Limits::max_degree`](super::Limits), or two user bottoms have no
//! usable primitive element): the slow path of `==` and `cmp`, used only when
//! [`align`](super::ops) fails.
//!
//! * **Unequal enclosures** (cheap, first): rigorous enclosures that do not meet prove the
//!   numbers different.
//! * **Minimal polynomials**: the value of the smaller field has a minimal polynomial `p`
//!   ([`Real::minimal_polynomial`]); the other value equals it only if `p` vanishes at it,
//!   evaluated exactly in its own field (then, `p` being irreducible, it is the minimal
//!   polynomial of both). A degree of `p` that does not divide the other field's degree rules
//!   equality out without evaluating.
//! * **Same root**: `p`'s real roots are isolated; the two values are equal exactly when their
//!   enclosures, refined at doubling precision, land in the same isolating interval (they are
//!   different as soon as the enclosures separate).
//! * **Order of different values**: enclosures at doubling precision until they separate; this
//!   ends because the numbers differ.
//!
//! Every loop is bounded by [`Limits::max_coefficient_bits`](super::Limits); past it (which no
//! value within the limits needs), equality is answered "no" and the order by the enclosures'
//! midpoints.

use super::interval::Interval;
use super::{Limits, Real, approx};
use crate::scalar::ToF64;
use crate::scalar::poly::{RootInterval, real_root_intervals};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::cmp::Ordering;

/// The first precision (bits after the point) at which enclosures are compared.
const START_BITS: u64 = 64;

/// Whether the valid values `a` and `b`, whose fields cannot be combined, are the same number.
pub(super) fn equal_unaligned(a: &Real, b: &Real) -> bool {
    match (a.to_rational(), b.to_rational()) {
        (Some(x), Some(y)) => return x == y,
        (Some(_), None) | (None, Some(_)) => return false,
        (None, None) => {}
    }
    if let (Ok(x), Ok(y)) = (
        approx::enclose(a, START_BITS),
        approx::enclose(b, START_BITS),
    ) {
        if disjoint(&x, &y) {
            return false;
        }
    }
    let (small, large) = if a.degree() <= b.degree() {
        (a, b)
    } else {
        (b, a)
    };
    let Ok(p) = small.minimal_polynomial() else {
        return false;
    };
    let d = p.degree().unwrap_or(0);
    if d == 0 || large.degree() % d != 0 {
        return false;
    }
    // p(large), exactly, in large's field (in lowest terms first: a lazily reduced value may
    // carry a large common factor)
    let mut x = large.clone();
    x.reduce();
    let mut value = Real::from(0);
    for c in p.coeffs().iter().rev() {
        value = value * &x + Real::from(c);
    }
    match value.check() {
        Ok(()) if !value.is_zero() => return false,
        Ok(()) => {}
        // past the limits: compare the minimal polynomials themselves
        Err(_) => match large.minimal_polynomial() {
            Ok(q) if q == p => {}
            _ => return false,
        },
    }
    same_root(&real_root_intervals(&p), a, b)
}

/// Whether `a` and `b`, two real roots of a polynomial with the isolating intervals `roots`,
/// are the same root.
fn same_root(roots: &[RootInterval], a: &Real, b: &Real) -> bool {
    let cap = precision_cap();
    let mut bits = START_BITS;
    loop {
        crate::budget::check("comparing two values");
        let (Ok(x), Ok(y)) = (approx::enclose(a, bits), approx::enclose(b, bits)) else {
            return false;
        };
        if disjoint(&x, &y) {
            return false;
        }
        if roots.iter().any(|r| inside(&x, r) && inside(&y, r)) {
            return true;
        }
        if bits >= cap {
            return false;
        }
        bits = bits.saturating_mul(2).min(cap);
    }
}

/// The order of the valid values `a ≠ b`: their enclosures are refined until they separate.
pub(super) fn order_distinct(a: &Real, b: &Real) -> Ordering {
    let cap = precision_cap();
    let mut bits = START_BITS;
    loop {
        crate::budget::check("comparing two values");
        let (Ok(x), Ok(y)) = (approx::enclose(a, bits), approx::enclose(b, bits)) else {
            // an enclosure past the limits (not reached within them): the correctly rounded f64s
            return a.to_f64().total_cmp(&b.to_f64());
        };
        if below(&x, &y) {
            return Ordering::Less;
        }
        if below(&y, &x) {
            return Ordering::Greater;
        }
        if bits >= cap {
            // not reached within the limits; antisymmetric all the same
            let p = x.prec().max(y.prec());
            let (x, y) = (x.with_prec(p), y.with_prec(p));
            return (x.lo() + x.hi()).cmp(&(y.lo() + y.hi()));
        }
        bits = bits.saturating_mul(2).min(cap);
    }
}

/// The largest precision the loops go to.
fn precision_cap() -> u64 {
    Limits::current().max_coefficient_bits.max(START_BITS)
}

/// Whether every point of `x` is below every point of `y`.
fn below(x: &Interval, y: &Interval) -> bool {
    let p = x.prec().max(y.prec());
    x.with_prec(p).hi() < y.with_prec(p).lo()
}

/// Whether `x` and `y` have no point in common.
fn disjoint(x: &Interval, y: &Interval) -> bool {
    below(x, y) || below(y, x)
}

/// Whether the enclosure `x` lies in the closed interval `r`.
fn inside(x: &Interval, r: &RootInterval) -> bool {
    let scale = BigInt::one() << x.prec();
    let lo = BigRational::new(x.lo().clone(), scale.clone());
    let hi = BigRational::new(x.hi().clone(), scale);
    r.lo <= lo && hi <= r.hi
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(n: i64) -> Real {
        Real::sqrt_of(n)
    }

    #[test]
    fn enclosures_compare_at_any_precision() {
        let x = Interval::new(BigInt::from(1), BigInt::from(2), 2); // [1/4, 1/2]
        let y = Interval::new(BigInt::from(9), BigInt::from(10), 4); // [9/16, 10/16]
        assert!(below(&x, &y) && !below(&y, &x) && disjoint(&x, &y));
        let z = Interval::new(BigInt::from(8), BigInt::from(9), 4); // [1/2, 9/16]
        assert!(!disjoint(&x, &z));
        let r = RootInterval::new(BigRational::new(1.into(), 8.into()), BigRational::one());
        assert!(inside(&x, &r) && inside(&y, &r));
        let r = RootInterval::new(BigRational::new(1.into(), 2.into()), BigRational::one());
        assert!(!inside(&x, &r) && inside(&y, &r));
    }

    #[test]
    fn conjugate_roots_are_told_apart() {
        // ±√2 are both roots of x² − 2
        let roots = real_root_intervals(&s(2).minimal_polynomial().unwrap());
        assert!(same_root(&roots, &s(2), &(s(8) * Real::rational(1, 2))));
        assert!(!same_root(&roots, &s(2), &-s(2)));
        assert_eq!(order_distinct(&s(2), &-s(2)), Ordering::Greater);
        assert_eq!(order_distinct(&s(2), &s(3)), Ordering::Less);
    }

    #[test]
    fn values_of_fields_that_do_not_combine() {
        let tight = Limits {
            max_degree: 4,
            ..Limits::current()
        };
        Limits::with(tight, || {
            let a = (s(2) + s(3)) - s(3); // √2 in ℚ(√2, √3)
            let b = (s(2) + s(5)) - s(5); // √2 in ℚ(√2, √5)
            assert!((&a - &b).check().is_err(), "the compositum has degree 8");
            assert!(equal_unaligned(&a, &b));
            let c = (s(3) + s(5)) - s(3); // √5 in ℚ(√3, √5)
            assert!(!equal_unaligned(&a, &c));
            assert!(!equal_unaligned(&-&a, &b));
            assert_eq!(order_distinct(&a, &c), Ordering::Less);
            // √2 + √3 and √2 + √5 have the same degree and different minimal polynomials
            let x = s(2) + s(3);
            let y = s(2) + s(5);
            assert!(!equal_unaligned(&x, &y));
        });
    }
}

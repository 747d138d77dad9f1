//! Helpers on dense integer polynomials (`Vec<BigInt>`, lowest degree first).

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;

/// `a · b` for integer polynomials (schoolbook; zero coefficients skipped), trailing zeros
/// trimmed; the zero polynomial is the empty vector. The one integer polynomial product: ℚ\[x\]
/// products on a common denominator, Hensel lifting, the number-field towers and the cyclotomic
/// helpers all call it.
pub(crate) fn zx_mul(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    crate::budget::check("multiplying polynomials");
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut c = vec![BigInt::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        if x.is_zero() {
            continue;
        }
        for (j, y) in b.iter().enumerate() {
            if !y.is_zero() {
                c[i + j] += x * y;
            }
        }
    }
    while c.last().is_some_and(Zero::is_zero) {
        c.pop();
    }
    c
}

/// The sign of `p(x)` for a rational `x`, with integer arithmetic only: the sign of the
/// homogenised value `Σ pᵢ aⁱ b^{n−i}` for `x = a/b`, `b > 0` (a power of two is a shift).
pub(crate) fn sign_at_rational(p: &[BigInt], x: &BigRational) -> Ordering {
    crate::budget::check("evaluating a polynomial");
    let Some(n) = p.len().checked_sub(1) else {
        return Ordering::Equal;
    };
    let a = x.numer();
    let b = x.denom();
    let acc = if b.is_one() {
        let mut acc = p[n].clone();
        for c in p[..n].iter().rev() {
            acc = acc * a + c;
        }
        acc
    } else if let Some(k) = pow2_exponent(b) {
        let mut acc = p[n].clone();
        for (i, c) in p[..n].iter().enumerate().rev() {
            acc *= a;
            if !c.is_zero() {
                acc += c << (k * (n - i) as u64);
            }
        }
        acc
    } else {
        let mut acc = p[n].clone();
        let mut bp = BigInt::one();
        for c in p[..n].iter().rev() {
            bp *= b;
            acc *= a;
            if !c.is_zero() {
                acc += c * &bp;
            }
        }
        acc
    };
    sign_of(&acc)
}

/// `Some(k)` if `b = 2ᵏ` (b > 0).
pub(crate) fn pow2_exponent(b: &BigInt) -> Option<u64> {
    let tz = b.trailing_zeros()?;
    if b.bits() == tz + 1 { Some(tz) } else { None }
}

/// The sign of an integer as an ordering against zero.
pub(crate) fn sign_of(a: &BigInt) -> Ordering {
    if a.is_zero() {
        Ordering::Equal
    } else if a.is_negative() {
        Ordering::Less
    } else {
        Ordering::Greater
    }
}

/// `p(x + 1)` in place (Taylor shift by one, additions only).
pub(crate) fn shift_one(p: &mut [BigInt]) {
    crate::budget::check("isolating the real roots of a polynomial");
    let n = p.len();
    for i in 0..n {
        for j in (i..n.saturating_sub(1)).rev() {
            let t = p[j + 1].clone();
            p[j] += t;
        }
    }
}

/// The number of sign changes in the coefficient sequence (zeros skipped).
pub(crate) fn sign_variations(p: &[BigInt]) -> usize {
    let mut last: Option<bool> = None;
    let mut v = 0;
    for c in p {
        if c.is_zero() {
            continue;
        }
        let neg = c.is_negative();
        if last.is_some_and(|l| l != neg) {
            v += 1;
        }
        last = Some(neg);
    }
    v
}

/// The number of sign variations of `(x + 1)ⁿ p(1/(x + 1))`, which bounds (and has the parity
/// of) the number of roots of `p` in the open interval (0, 1) — Descartes' rule.
pub(crate) fn variations_01(p: &[BigInt]) -> usize {
    let mut r: Vec<BigInt> = p.iter().rev().cloned().collect();
    // Early exit: a reversed sequence with no sign change keeps none after the shift.
    if sign_variations(&r) == 0 {
        return 0;
    }
    shift_one(&mut r);
    sign_variations(&r)
}

/// `2ⁿ p(x/2)`: the coefficient of `xⁱ` is multiplied by `2^{n−i}`.
pub(crate) fn halve_var(p: &[BigInt]) -> Vec<BigInt> {
    let n = p.len().saturating_sub(1);
    p.iter()
        .enumerate()
        .map(|(i, c)| c << ((n - i) as u64))
        .collect()
}

/// `p(2ᵏ x)`: the coefficient of `xⁱ` is multiplied by `2^{k i}`.
pub(crate) fn scale_var_pow2(p: &[BigInt], k: u64) -> Vec<BigInt> {
    p.iter()
        .enumerate()
        .map(|(i, c)| c << (k * i as u64))
        .collect()
}

/// Divides out the content (gcd of the coefficients); keeps the signs.
pub(crate) fn remove_content(p: &mut [BigInt]) {
    let mut g = BigInt::zero();
    for c in p.iter() {
        g = g.gcd(c);
        if g.is_one() {
            return;
        }
    }
    if g.is_zero() || g.is_one() {
        return;
    }
    for c in p.iter_mut() {
        *c = &*c / &g;
    }
}

/// `p(−x)`.
pub(crate) fn negate_var(p: &[BigInt]) -> Vec<BigInt> {
    p.iter()
        .enumerate()
        .map(|(i, c)| if i % 2 == 1 { -c } else { c.clone() })
        .collect()
}

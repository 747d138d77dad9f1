//! Correctly rounded conversion of exact values to `f64`.
//!
//! Everything exact ends up here: a ratio of two big integers is rounded to the nearest `f64`
//! (ties to even), including subnormals, overflow to infinity and underflow to zero. Values with
//! square roots are first enclosed between two such ratios that are tight enough to round to the
//! same `f64` (see `Quadratic::to_f64`).

use num_bigint::{BigInt, Sign};
use num_traits::{ToPrimitive, Zero};

/// `n` as an `f64` when it is below 2^53, so exactly.
fn small_f64(n: &num_bigint::BigUint) -> Option<f64> {
    n.to_u64().filter(|v| *v < 1 << 53).map(|v| v as f64)
}

/// The `f64` nearest to `num / den` (round to nearest, ties to even).
///
/// A zero denominator gives `±inf` (or NaN for `0/0`), as IEEE division does.
pub fn ratio_to_f64(num: &BigInt, den: &BigInt) -> f64 {
    if den.is_zero() {
        return if num.is_zero() {
            f64::NAN
        } else if (num.sign() == Sign::Minus) != (den.sign() == Sign::Minus) {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        };
    }
    if num.is_zero() {
        return 0.0;
    }
    let negative = (num.sign() == Sign::Minus) != (den.sign() == Sign::Minus);
    let n = num.magnitude();
    let d = den.magnitude();
    // both below 2^53: exact as f64, and IEEE division rounds their quotient correctly
    if let (Some(a), Some(b)) = (small_f64(n), small_f64(d)) {
        let q = a / b;
        return if negative { -q } else { q };
    }
    // Scale so that the integer quotient q = floor(n·2^s / d) has 55 or 56 bits.
    let shift = 55 - (n.bits() as i64 - d.bits() as i64);
    let (q, r) = if shift >= 0 {
        num_integer::Integer::div_rem(&(n << shift as u64), d)
    } else {
        num_integer::Integer::div_rem(n, &(d << (-shift) as u64))
    };
    let sticky = !r.is_zero();
    let q = q.to_u64().unwrap_or(u64::MAX); // q < 2^57, always fits
    let bitlen = 64 - q.leading_zeros() as i64;
    // value ≈ q · 2^-shift, and 2^e ≤ value < 2^(e+1)
    let e = bitlen - 1 - shift;
    let magnitude = if e >= 1024 {
        f64::INFINITY
    } else if e < -1075 {
        0.0
    } else {
        // bits of precision available at this exponent: 53 for normals, fewer for subnormals
        let precision = if e >= -1022 { 53 } else { 53 - (-1022 - e) };
        let drop = bitlen - precision; // 2..=56
        let mut m = if drop >= 64 { 0 } else { q >> drop };
        let rest = q & ((1u64 << drop) - 1);
        let half = 1u64 << (drop - 1);
        if rest > half || (rest == half && (sticky || m & 1 == 1)) {
            m += 1;
        }
        // value = m · 2^(e - precision + 1)
        scale_by_power_of_two(m as f64, e - precision + 1)
    };
    if negative { -magnitude } else { magnitude }
}

/// `x · 2^k`, exact whenever the result is representable.
fn scale_by_power_of_two(mut x: f64, mut k: i64) -> f64 {
    const STEP: i64 = 1000;
    while k > STEP {
        x *= pow2(STEP);
        k -= STEP;
    }
    while k < -STEP {
        x *= pow2(-STEP);
        k += STEP;
    }
    x * pow2(k)
}

/// `2^k` for `-1022 ≤ k ≤ 1023`.
fn pow2(k: i64) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i128, d: i128) -> f64 {
        ratio_to_f64(&BigInt::from(n), &BigInt::from(d))
    }

    #[test]
    fn word_quotients_round_as_the_big_integer_route() {
        // below 2^53 both are exact f64s and one division rounds; scaled by 2^70 the same
        // quotient takes the route of big integers
        let big = |n: i128| BigInt::from(n) << 70u32;
        let top = (1i128 << 53) - 1;
        for (n, d) in [
            (1, 3),
            (-2, 7),
            (top, 3),
            (-top, top - 2),
            (5, top),
            (top, 1),
        ] {
            let slow = ratio_to_f64(&big(n), &big(d));
            assert_eq!(r(n, d).to_bits(), slow.to_bits(), "{n}/{d}");
        }
        // 2^53 + 1 is not an f64: the big-integer route, ties to even
        assert_eq!(r((1 << 53) + 1, 1), 9_007_199_254_740_992.0);
    }

    #[test]
    fn small_ratios_match_ieee_division() {
        for n in -50i128..50 {
            for d in 1i128..40 {
                assert_eq!(r(n, d), n as f64 / d as f64, "{n}/{d}");
            }
        }
    }

    #[test]
    fn ties_round_to_even() {
        // 2^53 + 1 is halfway between 2^53 and 2^53 + 2: rounds to 2^53.
        let two53 = 1i128 << 53;
        assert_eq!(r(two53 + 1, 1), two53 as f64);
        // 2^53 + 3 is halfway between 2^53 + 2 and 2^53 + 4: rounds to 2^53 + 4.
        assert_eq!(r(two53 + 3, 1), (two53 + 4) as f64);
        // just above the halfway point rounds up
        assert_eq!(r(2 * two53 + 3, 2), (two53 + 2) as f64);
    }

    #[test]
    fn extremes() {
        let big = BigInt::from(1) << 1100u32;
        assert_eq!(ratio_to_f64(&big, &BigInt::from(1)), f64::INFINITY);
        assert_eq!(
            ratio_to_f64(&-big.clone(), &BigInt::from(1)),
            f64::NEG_INFINITY
        );
        assert_eq!(ratio_to_f64(&BigInt::from(1), &big), 0.0);
        let tiny = BigInt::from(1) << 1074u32;
        assert_eq!(ratio_to_f64(&BigInt::from(1), &tiny), f64::from_bits(1));
        assert_eq!(
            ratio_to_f64(&BigInt::from(3), &(tiny.clone() << 1u32)),
            f64::from_bits(2)
        );
        assert_eq!(ratio_to_f64(&BigInt::from(1), &(tiny << 1u32)), 0.0); // tie to even
    }
}

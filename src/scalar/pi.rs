//! Rational multiples of π, correctly rounded to `f64`.
//!
//! `p as f64 / q as f64 * PI` rounds three times (π/3 comes out one unit in the last place low,
//! 1.0471975511965976 instead of 1.0471975511965979). Here π is enclosed between two integers
//! scaled by 2^N, from Machin's formula π = 16·arctan(1/5) − 4·arctan(1/239) summed in big
//! integers with a bound on every truncation; p·π/q then lies between two rationals, and each
//! is rounded once by [`ratio_to_f64`]. π is irrational, so for p ≠ 0 the exact value is never
//! a float nor halfway between two: doubling N until both ends round alike always ends.

use super::round::ratio_to_f64;
use num_bigint::BigInt;
use num_traits::Zero;

/// `arctan(1/x)·2^bits` as `(approximation, error bound)`: the true value is within `error` of
/// the approximation.
fn arctan_inverse(x: u32, bits: u64) -> (BigInt, BigInt) {
    let x2 = BigInt::from(x) * x;
    // power ≈ 2^bits / x^(2k+1), each truncating division adding less than 1 to its error, and
    // dividing the earlier error by x², so |power − exact| < 2 throughout
    let mut power = (BigInt::from(1) << bits) / x;
    let mut sum = BigInt::zero();
    let mut terms: u64 = 0;
    let mut k: u64 = 0;
    while !power.is_zero() {
        let term = &power / (2 * k + 1); // error < 2/(2k+1) + 1 ≤ 3
        if k % 2 == 0 {
            sum += term;
        } else {
            sum -= term;
        }
        terms += 1;
        k += 1;
        power /= &x2;
    }
    // the omitted tail of the alternating series is below its first term, < 2 (power is 0)
    (sum, BigInt::from(3 * terms + 2))
}

/// `π·2^bits` enclosed: `(lo, hi)` with `lo ≤ π·2^bits ≤ hi`.
fn pi_enclosure(bits: u64) -> (BigInt, BigInt) {
    let (a5, e5) = arctan_inverse(5, bits);
    let (a239, e239) = arctan_inverse(239, bits);
    let pi = a5 * 16 - a239 * 4;
    let error = e5 * 16 + e239 * 4;
    (&pi - &error, pi + error)
}

/// The `f64` nearest to `p·π/q` (correctly rounded); `q = 0` gives ±∞ (NaN for `0/0`), as
/// IEEE division does.
pub fn pi_fraction_to_f64(p: i64, q: i64) -> f64 {
    if p == 0 || q == 0 {
        return ratio_to_f64(&BigInt::from(p), &BigInt::from(q));
    }
    let (p, q) = (BigInt::from(p), BigInt::from(q));
    // enough for 53 bits of p·π/q, with a margin; doubled while the ends round apart
    let mut bits = 64 + p.bits() + q.bits();
    loop {
        crate::budget::check("approximating π");
        let (lo, hi) = pi_enclosure(bits);
        let den = &q << bits;
        let (a, b) = (
            ratio_to_f64(&(&lo * &p), &den),
            ratio_to_f64(&(&hi * &p), &den),
        );
        if a == b {
            return a;
        }
        bits *= 2;
        if bits > 1 << 16 {
            // not reached (π is irrational); the nearer-to-zero end is a faithful rounding
            return if a.abs() < b.abs() { a } else { b };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::Signed;

    #[test]
    fn the_enclosure_holds_pi() {
        // π = 3.14159265358979323846264338327950288…; 2^64·π = 57952155664616982739.06…
        let (lo, hi) = pi_enclosure(64);
        let at_64 = "57952155664616982739".parse::<BigInt>().unwrap_or_default();
        assert!(lo <= at_64 && at_64 < hi, "{lo} {hi}");
        assert!(&hi - &lo < BigInt::from(1 << 12)); // about 11 bits lost of 64
    }

    /// The two floats next to `x`.
    fn neighbours(x: f64) -> (f64, f64) {
        let b = x.to_bits();
        let (down, up) = if x > 0.0 {
            (b - 1, b + 1)
        } else {
            (b + 1, b - 1)
        };
        (f64::from_bits(down), f64::from_bits(up))
    }

    #[test]
    fn known_values_are_correctly_rounded() {
        // from mpmath at 60 digits: mp.dps = 60; float(mp.pi * p / q) (mpmath rounds to nearest)
        let cases: [(i64, i64, f64); 9] = [
            (1, 3, std::f64::consts::FRAC_PI_3), // 1.0471975511965979 (1.047197551196597746…)
            (2, 7, 0.8975979010256552),          // 0.897597901025655210989326680937…
            (23, 180, 0.4014257279586958),       // 0.401425727958695802692448876752…
            (-1, 1, -std::f64::consts::PI),
            (355, 113, 9.869605239153776), // 9.86960523915377521817910089437…
            (1, 2, std::f64::consts::FRAC_PI_2),
            (1, 6, std::f64::consts::FRAC_PI_6), // 0.5235987755982989 (0.523598775598298873…)
            (-5, 3, -5.235987755982989),         // −5.23598775598298873077107230547…
            (1, 1_000_000_007, 3.141592631598645e-9), // 3.14159263159864481727…e−9
        ];
        for (p, q, expected) in cases {
            assert_eq!(pi_fraction_to_f64(p, q), expected, "{p}π/{q}");
        }
        // the naive formula is one ulp off for π/3: the case that started this
        assert_ne!(
            1.0 / 3.0 * std::f64::consts::PI,
            std::f64::consts::FRAC_PI_3
        );
    }

    #[test]
    fn the_result_is_nearer_than_its_neighbours() {
        // |x − pπ/q| ≤ |y − pπ/q| for both neighbours y, checked with π to 200 bits
        let (lo, hi) = pi_enclosure(200);
        for (p, q) in [
            (1, 3),
            (2, 7),
            (23, 180),
            (-1, 1),
            (355, 113),
            (7, 9),
            (i64::MAX, 3),
        ] {
            let x = pi_fraction_to_f64(p, q);
            let exact =
                |pi: &BigInt| num_rational::BigRational::new(pi * p, BigInt::from(q) << 200);
            let (e_lo, e_hi) = (exact(&lo), exact(&hi));
            let r = |f: f64| num_rational::BigRational::from_float(f).unwrap_or_default();
            let (down, up) = neighbours(x);
            for y in [down, up] {
                // the farthest the exact value can be from x against the nearest from y
                let worst_x = (r(x) - &e_lo).abs().max((r(x) - &e_hi).abs());
                let best_y = (r(y) - &e_lo).abs().min((r(y) - &e_hi).abs());
                assert!(worst_x <= best_y, "{p}π/{q}: {x} against {y}");
            }
        }
        assert!(pi_fraction_to_f64(1, 0).is_infinite());
        assert_eq!(pi_fraction_to_f64(-3, 0), f64::NEG_INFINITY);
    }
}

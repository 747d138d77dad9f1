//! The exact rational a scalar carries beside its value (also in the `f64` run), and the
//! rational cosines and sines: bounded, so that no input makes them grow without limit.

use num_bigint::BigInt;
use num_traits::{One, Signed as _, ToPrimitive, Zero};

use super::{OpResult, Value};
use crate::geometry::Angle;
use crate::language::error::ErrorKind;
use crate::scalar::Rational;

/// The most bits (numerator and denominator together) of the exact rational a scalar carries
/// beside its value, and of an angle: past it a scalar carries none (its value, exact or `f64`,
/// is still computed, under the field limits) and an angle is an error. Exponents and angles
/// are far smaller, so nothing that needs the rational is lost; without the bound the rational
/// beside an `f64` value could grow without limit, and num-rational's binary gcd, quadratic in
/// the bits, takes minutes on 100 000-digit integers.
const SHADOW_BITS: u64 = 1 << 14;

fn shadow_bits(r: &Rational) -> u64 {
    r.numer().bits() + r.denom().bits()
}

/// Whether [`shadow_mul`] keeps the product of `a` and `b` (or of `a` and `1/b`).
pub(super) fn fits_product(a: &Rational, b: &Rational) -> bool {
    shadow_bits(a) + shadow_bits(b) <= SHADOW_BITS
}

/// `a / b` for `b ≠ 0` (the `p/q` of every fraction a script writes): two integers are
/// divided as one fraction, reduced by a gcd of words when they fit in them.
pub(super) fn quotient(a: &Rational, b: &Rational) -> Rational {
    if a.denom().is_one() && b.denom().is_one() && !b.numer().is_zero() {
        return crate::scalar::fraction::ratio(a.numer().clone(), b.numer().clone());
    }
    a / b
}

/// `a · b`, when it fits in [`SHADOW_BITS`]; integers without a gcd.
pub(super) fn shadow_mul(a: &Rational, b: &Rational) -> Option<Rational> {
    if shadow_bits(a) + shadow_bits(b) > SHADOW_BITS {
        return None;
    }
    if a.denom().is_one() && b.denom().is_one() {
        return Some(Rational::from_integer(a.numer() * b.numer()));
    }
    Some(a * b)
}

/// `a + b`, when it fits in [`SHADOW_BITS`]; integers without a gcd.
pub(super) fn shadow_add(a: &Rational, b: &Rational) -> Option<Rational> {
    if 2 * shadow_bits(a).max(shadow_bits(b)) + 1 > SHADOW_BITS {
        return None;
    }
    if a.denom().is_one() && b.denom().is_one() {
        return Some(Rational::from_integer(a.numer() + b.numer()));
    }
    Some(a + b)
}

/// The angle `r·π` (a [`Value::WideAngle`] when its reduced numerator or denominator does not
/// fit in an [`Angle`]'s 64 bits), or a limit error when `r` did not fit in the shadow's bits.
pub(super) fn angle<T>(r: Option<Rational>) -> OpResult<Value<T>> {
    let r = r.ok_or_else(|| {
        super::OpError::new(
            ErrorKind::Limit,
            format!(
                "an angle's multiple of π needs more than {SHADOW_BITS} bits; exact angles are \
                 p·π/q with p and q that fit in 64 bits"
            ),
        )
    })?;
    match super::angle_parts(&r) {
        Ok((p, q)) => Angle::pi_fraction(p, q)
            .map(Value::angle)
            .map_err(|e| super::OpError::new(ErrorKind::Limit, e.to_string())),
        Err(_) => Ok(Value::WideAngle(r)),
    }
}

/// The exact rational square root of `r`, when it is one.
pub(super) fn rational_sqrt(r: &Rational) -> Option<Rational> {
    if r.is_negative() {
        return None;
    }
    let (n, d) = (r.numer(), r.denom());
    let (sn, sd) = (n.sqrt(), d.sqrt());
    (&sn * &sn == *n && &sd * &sd == *d).then(|| Rational::new(sn, sd))
}

/// cos(rπ) and sin(rπ) as rationals when they are (Niven: only 0, ±1/2, ±1).
pub(super) fn rational_cos_sin(r: &Rational) -> (Option<Rational>, Option<Rational>) {
    let two = BigInt::from(2);
    // r mod 2, in [0, 2)
    let t = r - Rational::from_integer(
        (r / Rational::from_integer(two.clone()))
            .floor()
            .to_integer()
            * &two,
    );
    let six = Rational::from_integer(BigInt::from(6));
    let k = &t * &six; // cos rational iff 6t ∈ ℤ and 2t·3 … check the table
    let half = |n: i64| Some(Rational::new(BigInt::from(n), BigInt::from(2)));
    let cos_of = |sixths: i64| -> Option<Rational> {
        // cos(sixths·π/6) for sixths in 0..12
        match sixths {
            0 => half(2),
            2 => half(1),
            3 => half(0),
            4 => half(-1),
            6 => half(-2),
            8 => half(-1),
            9 => half(0),
            10 => half(1),
            _ => None,
        }
    };
    if !k.is_integer() {
        return (None, None);
    }
    let Some(sixths) = k.to_integer().to_i64() else {
        return (None, None);
    };
    // sin(x) = cos(x − π/2): subtract 3 sixths
    let sin_sixths = (sixths - 3).rem_euclid(12);
    (cos_of(sixths), cos_of(sin_sixths))
}

#[cfg(test)]
mod tests {
    use super::quotient;
    use crate::Rational;
    use num_bigint::BigInt;

    #[test]
    fn a_quotient_of_words_is_the_reduced_fraction() {
        let r = |n: i64, d: i64| Rational::new(BigInt::from(n), BigInt::from(d));
        let z = |n: i64| Rational::from_integer(BigInt::from(n));
        for (n, d) in [
            (2, 3),
            (6, -4),
            (-6, -4),
            (0, -5),
            (7, 1),
            (i64::MIN, -1),
            (i64::MIN, 2),
            (i64::MAX, i64::MIN),
        ] {
            let q = quotient(&z(n), &z(d));
            assert_eq!(q, r(n, d), "{n}/{d}");
            // reduced, with a positive denominator, as Ratio::new makes it
            assert_eq!((q.numer(), q.denom()), (r(n, d).numer(), r(n, d).denom()));
        }
        // a fraction divided by an integer, and big integers, take Ratio's division
        assert_eq!(quotient(&r(1, 3), &z(2)), r(1, 6));
        let big = Rational::from_integer(BigInt::from(10).pow(30));
        assert_eq!(
            quotient(&big, &z(4)),
            Rational::from_integer(BigInt::from(10).pow(30) / 4)
        );
    }
}

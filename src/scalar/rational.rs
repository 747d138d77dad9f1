//! ℚ: num-rational's `BigRational`, with the scalar traits.

use super::trig::cos_sin_in;
use super::{Field, Ring, Signed, Sqrt, ToF64, Trig, round::ratio_to_f64};
use crate::error::{Error, Result};
use num_bigint::BigInt;
use num_traits::{Signed as _, Zero};
use std::cmp::Ordering;

/// An exact rational number of any size (num-rational's `BigRational`), always reduced.
pub type Rational = num_rational::BigRational;

/// The rational `n/d`, reduced.
///
/// A convenience for literals in code and tests.
///
/// # Panics
/// **Panics if `d` is zero.** Use [`try_rational`] for values that come from users.
///
/// # Examples
/// ```
/// use exactdq::rational;
/// assert_eq!(rational(2, 4), rational(1, 2));
/// assert_eq!(rational(3, -6).to_string(), "-1/2");
/// ```
pub fn rational(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

/// The rational `n/d`, or [`Error::DivisionByZero`] when `d` is zero.
///
/// # Examples
/// ```
/// use exactdq::scalar::try_rational;
/// assert!(try_rational(1, 0).is_err());
/// assert_eq!(try_rational(6, 4)?, exactdq::rational(3, 2));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn try_rational(n: i64, d: i64) -> Result<Rational> {
    if d == 0 {
        return Err(Error::DivisionByZero {
            what: format!("the fraction {n}/{d}"),
        });
    }
    Ok(rational(n, d))
}

impl Ring for Rational {
    fn from_i64(n: i64) -> Self {
        Rational::from_integer(BigInt::from(n))
    }
    fn from_rational(r: &Rational) -> Self {
        r.clone()
    }
    fn is_exact() -> bool {
        true
    }
    fn describe(&self) -> String {
        self.to_string()
    }
    fn mul_ref(&self, rhs: &Self) -> Self {
        self * rhs
    }
}

impl Field for Rational {
    fn try_inv(&self) -> Result<Self> {
        if self.is_zero() {
            return Err(Error::DivisionByZero {
                what: "1/0 (the rational 0 has no inverse)".into(),
            });
        }
        Ok(self.recip())
    }
}

impl Signed for Rational {
    fn sign(&self) -> Ordering {
        if self.is_zero() {
            Ordering::Equal
        } else if self.is_negative() {
            Ordering::Less
        } else {
            Ordering::Greater
        }
    }
}

impl ToF64 for Rational {
    fn to_f64(&self) -> f64 {
        ratio_to_f64(self.numer(), self.denom())
    }
}

/// The square taken out of a positive integer and its square-free part: `n = k²·m`.
///
/// Trial division removes every prime `p` with `p³` at most the remaining cofactor; what is left
/// then has at most two prime factors, so it is 1, a prime, a product of two primes, or a square,
/// and a square root test tells them apart. Integers that fit in 64 bits (every radicand `D`)
/// are handled exactly in machine words. Larger ones (only met in error messages) are tried up
/// to 10⁵, so that no input makes this slow; beyond that `m` may keep a square factor, and the
/// result is still a valid `k²·m`.
pub(crate) fn square_free_part(n: &BigInt) -> (BigInt, BigInt) {
    match u64::try_from(n) {
        Ok(small) => {
            // 2.1·10⁶ cubed is just under 2⁶⁴: every prime below the cube root of a u64 is tried
            let (k, m) = split_square(small, 2_100_000);
            (BigInt::from(k), BigInt::from(m))
        }
        Err(_) => split_square(n.clone(), 100_000),
    }
}

/// `n = k²·m` by trial division with the primes up to `limit` (see [`square_free_part`]).
fn split_square<N>(n: N, limit: u32) -> (N, N)
where
    N: num_integer::Integer + num_integer::Roots + Clone + From<u32>,
{
    let (mut rest, mut k, mut m) = (n, N::one(), N::one());
    let mut p = 2u32;
    while p <= limit {
        let prime = N::from(p);
        if prime.clone() * prime.clone() * prime.clone() > rest {
            break;
        }
        let mut odd = false;
        while (rest.clone() % prime.clone()).is_zero() {
            rest = rest / prime.clone();
            if odd {
                k = k * prime.clone();
            }
            odd = !odd;
        }
        if odd {
            m = m * prime;
        }
        p += if p == 2 { 1 } else { 2 };
    }
    let r = rest.sqrt();
    if r.clone() * r.clone() == rest {
        (k * r, m)
    } else {
        (k, m * rest)
    }
}

impl Sqrt for Rational {
    /// The square root when numerator and denominator are perfect squares.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{rational, Sqrt};
    /// assert_eq!(rational(4, 9).try_sqrt()?, rational(2, 3));
    /// assert!(rational(2, 1).try_sqrt().is_err()); // √2 is not rational
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    fn try_sqrt(&self) -> Result<Self> {
        if self.is_negative() {
            return Err(Error::NegativeSqrt {
                value: self.to_string(),
            });
        }
        let (n, d) = (self.numer(), self.denom());
        let (rn, rd) = (n.sqrt(), d.sqrt());
        if &rn * &rn == *n && &rd * &rd == *d {
            return Ok(Rational::new(rn, rd));
        }
        // √(n/d) = √(n·d)/d = (k/d)·√m
        let (k, m) = square_free_part(&(n * d));
        let outside = Rational::new(k, d.clone());
        let needs = if outside == Rational::from_integer(1.into()) {
            format!("√{m}")
        } else {
            format!("√{m} (√({self}) = {outside}·√{m})")
        };
        Err(Error::NotInField {
            value: format!("√({self})"),
            field: "ℚ".into(),
            needs,
        })
    }
}

impl Trig for Rational {
    /// Exact when cos and sin are both rational: the multiples of π/2 and π/3 / π/6 where both
    /// happen to be rational, which is exactly the multiples of π/2.
    fn try_cos_sin_pi(p: i64, q: i64) -> Result<(Self, Self)> {
        cos_sin_in(p, q, "ℚ", |_| false, |r, _, _| r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqrt_and_square_free() {
        assert_eq!(rational(9, 4).try_sqrt().unwrap(), rational(3, 2));
        assert_eq!(rational(0, 1).try_sqrt().unwrap(), rational(0, 1));
        let err = rational(8, 1).try_sqrt().unwrap_err().to_string();
        assert!(err.contains("√2"), "{err}");
        assert!(matches!(
            rational(-1, 4).try_sqrt(),
            Err(Error::NegativeSqrt { .. })
        ));
        assert_eq!(
            square_free_part(&BigInt::from(72)),
            (BigInt::from(6), BigInt::from(2))
        );
        assert_eq!(
            square_free_part(&BigInt::from(49)),
            (BigInt::from(7), BigInt::from(1))
        );
        assert_eq!(
            square_free_part(&BigInt::from(12)),
            (BigInt::from(2), BigInt::from(3))
        );
        assert_eq!(
            square_free_part(&BigInt::from(1)),
            (BigInt::from(1), BigInt::from(1))
        );
        // 2^3 · 3^5 · 1000003^2 = (2·9·1000003)^2 · (2·3)
        let n = BigInt::from(8 * 243) * BigInt::from(1_000_003u64) * BigInt::from(1_000_003u64);
        assert_eq!(
            square_free_part(&n),
            (BigInt::from(18 * 1_000_003u64), BigInt::from(6))
        );
        // beyond 64 bits: 2^70 · 3 = (2^35)^2 · 3
        let big = BigInt::from(3) << 70u32;
        assert_eq!(
            square_free_part(&big),
            (BigInt::from(1u64 << 35), BigInt::from(3))
        );
        for n in 1..2000u32 {
            let (k, m) = square_free_part(&BigInt::from(n));
            assert_eq!(&k * &k * &m, BigInt::from(n));
            let mm: u32 = m.try_into().unwrap();
            assert!(
                (2..mm).all(|p| mm % (p * p) != 0),
                "{n}: {mm} is not square-free"
            );
        }
    }

    #[test]
    fn trig_only_quarter_turns() {
        assert_eq!(
            Rational::try_cos_sin_pi(1, 2).unwrap(),
            (rational(0, 1), rational(1, 1))
        );
        let err = Rational::try_cos_sin_pi(1, 3).unwrap_err().to_string();
        assert_eq!(
            err,
            "sin(π/3) is not in ℚ; it needs √3. Use a scalar type whose field contains it"
        );
    }

    #[test]
    fn inverse_and_sign() {
        assert!(Rational::zero().try_inv().is_err());
        assert_eq!(rational(-2, 3).try_inv().unwrap(), rational(-3, 2));
        assert_eq!(rational(-2, 3).sign(), Ordering::Less);
        assert_eq!(rational(1, 3).to_f64(), 1.0 / 3.0);
    }
}

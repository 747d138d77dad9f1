//! ℚ: num-rational's `BigRational`, with the scalar traits.

use super::square_free::square_free_part;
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
                value: crate::scalar::real::rational_text(self),
                field: "ℚ".into(),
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

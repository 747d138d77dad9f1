//! The public constructors and queries of [`Real`].

use super::{Real, Repr};
use crate::error::{Error, Result};
use crate::scalar::Rational;
use num_traits::Zero;

/// One term `coefficient · θ^theta_power · ∏ g_i` of a [`Real`] over its field's basis (see
/// [`Real::terms`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Term {
    /// The rational coefficient (non-zero).
    pub coefficient: Rational,
    /// The power of the bottom generator θ (0 without a bottom).
    pub theta_power: usize,
    /// Bit `i` set: the quadratic generator `i` of the field is a factor.
    pub generators: u64,
}

impl Real {
    /// The rational `n/d`. A zero `d` gives an invalid value carrying
    /// [`Error::DivisionByZero`] (see [`Real::check`]).
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// assert_eq!(Real::rational(2, 4), Real::rational(1, 2));
    /// assert!(Real::rational(1, 0).check().is_err());
    /// ```
    pub fn rational(n: i64, d: i64) -> Real {
        match crate::scalar::try_rational(n, d) {
            Ok(r) => Real::from(r),
            Err(e) => Real::invalid(e),
        }
    }

    /// `√n`, simplified (√8 = 2√2, √6 = √2·√3). A negative `n` gives an invalid value carrying
    /// [`Error::NegativeSqrt`]; use [`Real::sqrt`] to get the error directly.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// assert_eq!(Real::sqrt_of(8), Real::from(2) * Real::sqrt_of(2));
    /// assert_eq!(Real::sqrt_of(2) * Real::sqrt_of(3), Real::sqrt_of(6));
    /// assert_eq!(Real::sqrt_of(9), Real::from(3));
    /// ```
    pub fn sqrt_of(n: i64) -> Real {
        match Real::from(n).sqrt() {
            Ok(r) => r,
            Err(e) => Real::invalid(e),
        }
    }

    /// Whether the value is rational (an invalid value is not).
    pub fn is_rational(&self) -> bool {
        match &self.repr {
            Repr::Value { num, .. } => num[1..].iter().all(Zero::is_zero),
            Repr::Invalid(_) => false,
        }
    }

    /// The value as a rational, when it is one.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// use exactdq::rational;
    /// assert_eq!((Real::sqrt_of(2) * Real::sqrt_of(8)).to_rational(), Some(rational(4, 1)));
    /// assert_eq!(Real::sqrt_of(2).to_rational(), None);
    /// ```
    pub fn to_rational(&self) -> Option<Rational> {
        match &self.repr {
            Repr::Value { num, den, .. } if num[1..].iter().all(Zero::is_zero) => {
                Some(Rational::new(num[0].clone(), den.clone()))
            }
            _ => None,
        }
    }

    /// The degree over ℚ of the field the value is stored in (1 for rationals stored in ℚ,
    /// 0 for an invalid value). The number itself may have a smaller degree.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// assert_eq!((Real::sqrt_of(2) + Real::sqrt_of(3)).degree(), 4);
    /// ```
    pub fn degree(&self) -> usize {
        self.tower().map_or(0, |t| t.degree())
    }

    /// The size of the value: the largest bit length among its numerators (the coordinates
    /// over its field's basis) and their common denominator, in lowest terms, as
    /// [`Quadratic::bits`](crate::Quadratic::bits). 0 for an invalid value.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// assert_eq!(Real::rational(3, 8).bits(), 4); // 8 has 4 bits
    /// assert_eq!((Real::from(5) + Real::sqrt_of(2)).bits(), 3); // (5 + 1·√2)/1
    /// // (6 + 2√3)/4 = (3 + √3)/2
    /// let x = (Real::from(6) + Real::from(2) * Real::sqrt_of(3)) * Real::rational(1, 4);
    /// assert_eq!(x.bits(), 2);
    /// ```
    pub fn bits(&self) -> u64 {
        let mut r = self.clone();
        r.reduce();
        r.coefficients()
            .map_or(0, |(num, den)| super::ops::max_bits(num, den))
    }

    /// The field the value is stored in: `ℚ`, `ℚ(√2, √3)`, `ℚ(√2)(√(2 + √2))`,
    /// `ℚ(2cos(2π/7))`. An invalid value gives `"(invalid)"`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// assert_eq!((Real::sqrt_of(3) * Real::sqrt_of(2)).field_description(), "ℚ(√2, √3)");
    /// ```
    pub fn field_description(&self) -> String {
        self.tower()
            .map_or_else(|| "(invalid)".to_string(), |t| t.field_description())
    }

    /// `Ok(())` for a valid value, the error an invalid one carries otherwise (the result of an
    /// infallible operator that could not be carried out, for example past the [`Limits`]).
    ///
    /// Construction is checked like every operation: an integer or rational (`Real::from`)
    /// longer than [`Limits::max_coefficient_bits`] is already the invalid value.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// use num_bigint::BigInt;
    /// assert!(Real::sqrt_of(2).check().is_ok());
    /// let e = Real::from(BigInt::from(1) << 2_000_000u32).check().unwrap_err();
    /// assert!(e.to_string().contains("needs 2000001 bits, past the limit Limits::max_coefficient_bits = 1048576"), "{e}");
    /// ```
    ///
    /// [`Limits`]: super::Limits
    /// [`Limits::max_coefficient_bits`]: super::Limits::max_coefficient_bits
    pub fn check(&self) -> Result<()> {
        match &self.repr {
            Repr::Invalid(e) => Err((**e).clone()),
            Repr::Value { .. } => Ok(()),
        }
    }

    /// The value correctly rounded to `digits` places after the decimal point (an irrational
    /// value is never halfway; a rational one is rounded half away from zero).
    ///
    /// # Errors
    /// The error of an invalid value; [`Error::LimitExceeded`] when the precision needed passes
    /// the limits.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// assert_eq!(Real::sqrt_of(2).to_decimal(10)?, "1.4142135624");
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn to_decimal(&self, digits: usize) -> Result<String> {
        super::approx::to_decimal(self, digits)
    }

    /// The non-zero terms of the value over its field's basis, in basis order (see the module
    /// documentation): the structural view the renderers use. Empty for zero and for an
    /// invalid value.
    pub fn terms(&self) -> Vec<Term> {
        let Repr::Value { tower, num, den } = &self.repr else {
            return Vec::new();
        };
        let d = tower.bottom_degree();
        num.iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .map(|(j, c)| Term {
                coefficient: Rational::new(c.clone(), den.clone()),
                theta_power: j % d,
                generators: (j / d) as u64,
            })
            .collect()
    }

    /// The value as short plain text for messages (`1 + √2`, `3/4·√6 - √(2 + √2)`).
    pub(crate) fn describe_value(&self) -> String {
        match &self.repr {
            Repr::Invalid(e) => format!("(invalid: {e})"),
            Repr::Value { tower, num, den } => {
                super::describe::element_text(num, tower.bottom(), tower.generators(), Some(den))
            }
        }
    }

    /// The invalid value with this error (public form of the internal constructor).
    pub fn from_error(e: Error) -> Real {
        Real::invalid(e)
    }
}

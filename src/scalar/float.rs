//! `f64`, the approximate backend: the same traits, so every generic algorithm also runs in
//! floating point and can cross-check the exact result.

use super::trig::{SurdForm, cos_pi_surd};
use super::{Field, Rational, Ring, Signed, Sqrt, ToF64, Trig};
use crate::error::{Error, Result};
use std::cmp::Ordering;

impl Ring for f64 {
    fn from_i64(n: i64) -> Self {
        n as f64
    }
    /// The nearest `f64` (correctly rounded).
    fn from_rational(r: &Rational) -> Self {
        r.to_f64()
    }
    fn is_exact() -> bool {
        false
    }
    fn describe(&self) -> String {
        self.to_string()
    }
    fn mul_ref(&self, rhs: &Self) -> Self {
        self * rhs
    }
}

impl Field for f64 {
    /// `1/x`; an exact `0.0` is a [`Error::DivisionByZero`], never `inf`.
    fn try_inv(&self) -> Result<Self> {
        if *self == 0.0 {
            return Err(Error::DivisionByZero {
                what: "1/0.0 (the f64 value 0 has no inverse)".into(),
            });
        }
        Ok(1.0 / self)
    }
}

impl Signed for f64 {
    /// The IEEE sign; NaN and ±0 count as zero.
    fn sign(&self) -> Ordering {
        self.partial_cmp(&0.0).unwrap_or(Ordering::Equal)
    }
}

impl ToF64 for f64 {
    fn to_f64(&self) -> f64 {
        *self
    }
}

impl Sqrt for f64 {
    fn try_sqrt(&self) -> Result<Self> {
        if *self < 0.0 {
            return Err(Error::NegativeSqrt {
                value: self.to_string(),
                field: "f64".into(),
            });
        }
        Ok(self.sqrt())
    }
}

impl Trig for f64 {
    /// The correctly rounded value where the exact value has a single-root form (so cos(π/3) is
    /// exactly 0.5), otherwise `f64::cos` / `f64::sin` of the reduced angle.
    fn try_cos_sin_pi(p: i64, q: i64) -> Result<(Self, Self)> {
        let round = |form: SurdForm, fallback: f64| match form {
            SurdForm::Value {
                rational,
                coefficient,
                radicand,
            } => rational.to_f64() + coefficient.to_f64() * (radicand as f64).sqrt(),
            SurdForm::Needs(_) => fallback,
        };
        let cos = cos_pi_surd(p, q)?;
        // sin(x) = cos(π/2 − x); an angle too large to reduce exactly falls back to libm
        let sin = match (
            i64::try_from(q as i128 - 2 * p as i128),
            i64::try_from(2 * q as i128),
        ) {
            (Ok(sp), Ok(sq)) => cos_pi_surd(sp, sq)?,
            _ => SurdForm::Needs(String::new()),
        };
        let reduced = (p as i128).rem_euclid(2 * (q as i128).abs()) as f64 / q as f64;
        let x = reduced * std::f64::consts::PI;
        Ok((round(cos, x.cos()), round(sin, x.sin())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_backend() {
        assert_eq!(f64::try_cos_sin_pi(1, 3).unwrap().0, 0.5);
        assert_eq!(f64::try_cos_sin_pi(1, 2).unwrap(), (0.0, 1.0));
        let (c, s) = f64::try_cos_sin_pi(2, 7).unwrap();
        assert!((c - (2.0 * std::f64::consts::PI / 7.0).cos()).abs() < 1e-15);
        assert!((s - (2.0 * std::f64::consts::PI / 7.0).sin()).abs() < 1e-15);
        assert!(0.0f64.try_inv().is_err());
        assert!((-1.0f64).try_sqrt().is_err());
        assert!(f64::try_cos_sin_pi(1, 0).is_err());
    }
}

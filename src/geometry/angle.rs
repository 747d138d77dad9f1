//! Exact angles: rational multiples of π.

use crate::error::{Error, Result};
use crate::scalar::{pi_fraction_text, reduce_fraction};

/// An exact angle `p·π/q`, kept in lowest terms with `q > 0`.
///
/// # Examples
/// ```
/// use exactdq::geometry::Angle;
/// let a = Angle::pi_fraction(2, 6)?;
/// assert_eq!((a.numer(), a.denom()), (1, 3));
/// assert_eq!(a.to_string(), "π/3");
/// assert_eq!(Angle::degrees(60), a);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Angle {
    p: i64,
    q: i64,
}

impl Angle {
    /// The angle `p·π/q`.
    ///
    /// # Errors
    /// [`Error::InvalidAngle`] when `q` is zero (or the fraction cannot be normalised in 64 bits).
    pub fn pi_fraction(p: i64, q: i64) -> Result<Self> {
        if q == 0 {
            return Err(Error::InvalidAngle {
                angle: format!("{p}π/0"),
            });
        }
        let (p, q) = reduce_fraction(p, q);
        match (i64::try_from(p), i64::try_from(q)) {
            (Ok(p), Ok(q)) => Ok(Angle { p, q }),
            _ => Err(Error::InvalidAngle {
                angle: format!("{p}π/{q} (numerator or denominator beyond 64 bits)"),
            }),
        }
    }

    /// The angle of `d` degrees, `d·π/180`.
    pub fn degrees(d: i64) -> Self {
        let (p, q) = reduce_fraction(d, 180);
        // |p| ≤ |d| and q ≤ 180, so both fit
        Angle {
            p: p as i64,
            q: q as i64,
        }
    }

    /// The zero angle.
    pub fn zero() -> Self {
        Angle { p: 0, q: 1 }
    }

    /// The numerator `p` of `p·π/q`.
    pub fn numer(&self) -> i64 {
        self.p
    }

    /// The denominator `q > 0` of `p·π/q`.
    pub fn denom(&self) -> i64 {
        self.q
    }

    /// Half the angle, `p·π/(2q)`, as the pair `(p, 2q)` reduced.
    ///
    /// # Errors
    /// [`Error::InvalidAngle`] when `2q` does not fit in 64 bits.
    pub fn half(&self) -> Result<Self> {
        if self.p % 2 == 0 {
            return Ok(Angle {
                p: self.p / 2,
                q: self.q,
            });
        }
        match self.q.checked_mul(2) {
            Some(q) => Ok(Angle { p: self.p, q }),
            None => Err(Error::InvalidAngle {
                angle: format!("{self}/2 (denominator beyond 64 bits)"),
            }),
        }
    }

    /// The angle in radians, as the nearest `f64` computation gives it.
    pub fn to_radians_f64(&self) -> f64 {
        self.p as f64 / self.q as f64 * std::f64::consts::PI
    }
}

impl std::fmt::Display for Angle {
    /// `π/3`, `-2π/5`, `0`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&pi_fraction_text(self.p, self.q))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalises_and_halves() {
        assert_eq!(Angle::pi_fraction(-2, -4).unwrap(), Angle { p: 1, q: 2 });
        assert_eq!(Angle::pi_fraction(3, -9).unwrap(), Angle { p: -1, q: 3 });
        assert!(Angle::pi_fraction(1, 0).is_err());
        assert_eq!(Angle::degrees(23), Angle { p: 23, q: 180 });
        assert_eq!(Angle::degrees(-90), Angle { p: -1, q: 2 });
        assert_eq!(
            Angle::pi_fraction(1, 3).unwrap().half().unwrap(),
            Angle { p: 1, q: 6 }
        );
        assert_eq!(
            Angle::pi_fraction(2, 3).unwrap().half().unwrap(),
            Angle { p: 1, q: 3 }
        );
        assert!(Angle::pi_fraction(1, i64::MAX).unwrap().half().is_err());
        assert!(Angle::pi_fraction(i64::MIN, -1).is_err()); // 2^63 does not fit
    }
}

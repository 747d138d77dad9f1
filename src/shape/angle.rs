//! Exact angles: rational multiples of π.

use crate::error::{Error, Result};
use crate::scalar::{pi_fraction_text, reduce_fraction};

/// An exact angle `p·π/q`, kept in lowest terms with `q > 0`.
///
/// Every angle whose reduced `p` and `q` fit in `i64` can be made. The only `i64` inputs whose
/// reduced numerator does not fit are `p = i64::MIN` over a negative `q` (`2⁶³·π/|q|`); such
/// an angle is brought into range by adding a multiple of 4π, which changes neither the cosine
/// and sine of the angle nor those of its half, so a rotation by it is the same dual
/// quaternion, and agrees with what [`Trig`](crate::Trig) answers for the same `(p, q)`.
///
/// Literal angles are made without a `Result`: [`Angle::frac_pi`] takes `p` and `q` as const
/// parameters and refuses a non-positive `q` when the program is compiled, and
/// [`Angle::degrees`] cannot fail. [`Angle::pi_fraction`] takes values known only at run time.
///
/// # Examples
/// ```
/// use exactdq::geometry::Angle;
/// let a = Angle::pi_fraction(2, 6)?;
/// assert_eq!((a.numer(), a.denom()), (1, 3));
/// assert_eq!(a.to_string(), "π/3");
/// assert_eq!(Angle::degrees(60), a);
/// assert_eq!(Angle::frac_pi::<2, 6>(), a);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Angle {
    p: i64,
    q: i64,
}

impl Angle {
    /// The angle `p·π/q`, for `p` and `q` known only at run time (a fraction written in the
    /// program is [`Angle::frac_pi`], which cannot fail).
    ///
    /// # Errors
    /// [`Error::InvalidAngle`] when `q` is zero, or when the reduced denominator is 2⁶³ (`q =
    /// i64::MIN` with `p` odd), which does not fit in an `i64` (its cosine would need a field
    /// of degree 2⁶¹ anyway).
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::Angle;
    /// use exactdq::scalar::Real;
    /// // 2⁶³·π is a whole number of turns: the angle 0, as cos and sin say
    /// assert_eq!(Angle::pi_fraction(i64::MIN, -1)?, Angle::zero());
    /// assert_eq!(Real::cos_pi(i64::MIN, -1)?, Real::from(1));
    /// assert!(Angle::pi_fraction(1, i64::MIN).is_err());
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn pi_fraction(p: i64, q: i64) -> Result<Self> {
        if q == 0 {
            return Err(Error::zero_denominator(p));
        }
        let (rp, rq) = reduce_fraction(p, q);
        let Ok(q_reduced) = i64::try_from(rq) else {
            return Err(Error::InvalidAngle {
                angle: format!("{p}π/({q})"),
                reason: format!(
                    "= {} has the denominator 2⁶³, which does not fit in 64 bits (an Angle \
                     keeps p and q as i64); its cosine would need a field of degree 2⁶¹, so \
                     give an angle with a smaller denominator",
                    pi_fraction_text_wide(rp, rq)
                ),
            });
        };
        // only 2⁶³ (from i64::MIN over a negative q) does not fit: subtract multiples of 4π,
        // p ↦ p − 4q·k, into (−2q, 2q]; q is odd here, since p is a power of two
        let four_q = 4 * rq;
        let mut p_in = rp.rem_euclid(four_q);
        if p_in > 2 * rq {
            p_in -= four_q;
        }
        match i64::try_from(if i64::try_from(rp).is_ok() { rp } else { p_in }) {
            Ok(p) => Ok(Angle { p, q: q_reduced }),
            Err(_) => Err(Error::InvalidAngle {
                angle: format!("{p}π/({q})"),
                reason: format!(
                    "= {}: its numerator does not fit in 64 bits, even after subtracting whole \
                     multiples of 4π; give an angle with a smaller denominator",
                    pi_fraction_text_wide(rp, rq)
                ),
            }),
        }
    }

    /// The angle `P·π/Q` for a fraction written in the program, without a `Result`: the
    /// denominator `Q` must be positive (a negative angle has its sign in `P`), and that is
    /// checked when the program is compiled, so the call cannot fail. The fraction is reduced
    /// (`frac_pi::<2, 6>()` is π/3); a `const fn`, so it also makes a `const`.
    ///
    /// A negative `P` is written in braces, `Angle::frac_pi::<{ -1 }, 2>()`. A `Q` of zero or
    /// less does not compile ("the denominator Q of Angle::frac_pi::<P, Q> must be positive"),
    /// from `cargo build` on (`cargo check` does not evaluate it).
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::{rotation, Angle};
    /// use exactdq::Real;
    /// const THIRD_TURN: Angle = Angle::frac_pi::<2, 3>();
    /// assert_eq!(THIRD_TURN, Angle::pi_fraction(2, 3)?);
    /// assert_eq!(Angle::frac_pi::<{ -4 }, 6>().to_string(), "-2π/3");
    /// assert_eq!(Angle::frac_pi::<0, 7>(), Angle::zero());
    /// let r = |n: i64| Real::from(n);
    /// let q = rotation([r(1), r(1), r(1)], THIRD_TURN)?; // no `?` on the angle
    /// assert_eq!(q.real.w, Real::rational(1, 2));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    ///
    /// ```compile_fail,E0080
    /// let _ = exactdq::geometry::Angle::frac_pi::<1, 0>(); // a zero denominator
    /// ```
    pub const fn frac_pi<const P: i64, const Q: i64>() -> Self {
        const {
            assert!(
                Q > 0,
                "the denominator Q of Angle::frac_pi::<P, Q> must be positive; write a negative angle's sign in P, as frac_pi::<{{ -1 }}, 2>()"
            )
        };
        // 0 < Q ≤ i64::MAX and |P| ≤ 2⁶³: the reduced p and q fit in i64 (p = i64::MIN only
        // when g = 1)
        let g = gcd(P.unsigned_abs(), Q as u64);
        Angle {
            p: P / (g as i64),
            q: Q / (g as i64),
        }
    }

    /// The angle of `d` degrees, `d·π/180`, reduced (`degrees(60)` is π/3). It cannot fail,
    /// and is a `const fn`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::Angle;
    /// const RIGHT: Angle = Angle::degrees(90);
    /// assert_eq!((RIGHT.numer(), RIGHT.denom()), (1, 2));
    /// assert_eq!(Angle::degrees(-23).to_string(), "-23π/180");
    /// assert_eq!(Angle::degrees(i64::MIN).denom(), 45);
    /// ```
    pub const fn degrees(d: i64) -> Self {
        // g divides 180, so it fits; |p| ≤ |d| and q ≤ 180
        let g = gcd(d.unsigned_abs(), 180);
        Angle {
            p: d / (g as i64),
            q: 180 / (g as i64),
        }
    }

    /// The zero angle.
    pub const fn zero() -> Self {
        Angle { p: 0, q: 1 }
    }

    /// The numerator `p` of `p·π/q`.
    pub const fn numer(&self) -> i64 {
        self.p
    }

    /// The denominator `q > 0` of `p·π/q`.
    pub const fn denom(&self) -> i64 {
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
                angle: format!("{self}"),
                reason: format!(
                    "cannot be halved: the half angle's denominator 2·{} does not fit in 64 \
                     bits (its cosine would need a field of degree beyond 2⁶¹); give an angle \
                     with a smaller denominator",
                    self.q
                ),
            }),
        }
    }

    /// The angle in radians, as the nearest `f64` computation gives it.
    pub fn to_radians_f64(&self) -> f64 {
        self.p as f64 / self.q as f64 * std::f64::consts::PI
    }
}

/// The greatest common divisor of `a` and `b` (`gcd(0, b) = b`), usable in `const` code.
const fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

/// `pπ/q` for a reduced fraction in 128 bits.
fn pi_fraction_text_wide(p: i128, q: i128) -> String {
    let head = match p {
        0 => return "0".into(),
        1 => "π".to_string(),
        -1 => "-π".to_string(),
        _ => format!("{p}π"),
    };
    if q == 1 { head } else { format!("{head}/{q}") }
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
    }

    #[test]
    fn literal_angles_match_the_checked_constructor() {
        assert_eq!(Angle::frac_pi::<2, 6>(), Angle::pi_fraction(2, 6).unwrap());
        assert_eq!(Angle::frac_pi::<{ -3 }, 9>(), Angle { p: -1, q: 3 });
        assert_eq!(Angle::frac_pi::<0, 5>(), Angle::zero());
        assert_eq!(Angle::frac_pi::<6, 3>(), Angle { p: 2, q: 1 });
        // the extremes: i64::MIN over 1, and over a power of two
        assert_eq!(
            Angle::frac_pi::<{ i64::MIN }, 1>(),
            Angle::pi_fraction(i64::MIN, 1).unwrap()
        );
        assert_eq!(
            Angle::frac_pi::<{ i64::MIN }, 4>(),
            Angle {
                p: i64::MIN / 4,
                q: 1
            }
        );
        assert_eq!(
            Angle::frac_pi::<{ i64::MAX }, { i64::MAX }>(),
            Angle { p: 1, q: 1 }
        );
        // degrees, const, for every residue the reduction meets
        for d in [
            -360, -181, -180, -90, -1, 0, 1, 23, 45, 60, 90, 120, 180, 270, 360, 1000,
        ] {
            assert_eq!(
                Angle::degrees(d),
                Angle::pi_fraction(d, 180).unwrap(),
                "{d}"
            );
        }
        assert_eq!(
            Angle::degrees(i64::MIN),
            Angle::pi_fraction(i64::MIN, 180).unwrap()
        );
        assert_eq!(
            Angle::degrees(i64::MAX),
            Angle::pi_fraction(i64::MAX, 180).unwrap()
        );
        const Q: Angle = Angle::frac_pi::<1, 4>();
        assert_eq!((Q.numer(), Q.denom()), (1, 4));
    }

    #[test]
    fn extreme_fractions_agree_with_trig() {
        use crate::scalar::{Real, Trig};
        // 2⁶³π ≡ 0, 2⁶³π/3 ≡ −4π/3 and 2⁶³π/5 ≡ 8π/5 (mod 4π): the same cos and sin as Trig gives for (p, q)
        for (p, q, want) in [
            (i64::MIN, -1, (0, 1)),
            (i64::MIN, -3, (-4, 3)),
            (i64::MIN, -5, (8, 5)),
        ] {
            let a = Angle::pi_fraction(p, q).unwrap();
            assert_eq!((a.p, a.q), want, "{p}/{q}");
            assert_eq!(
                Real::try_cos_sin_pi(a.p, a.q).unwrap(),
                Real::try_cos_sin_pi(p, q).unwrap(),
                "{p}/{q}"
            );
            let h = a.half().unwrap();
            let exact_half = Real::try_cos_sin_pi(p / 2, q).unwrap(); // p even: 2⁶²π/|q|
            assert_eq!(
                Real::try_cos_sin_pi(h.p, h.q).unwrap(),
                exact_half,
                "{p}/{q}"
            );
        }
        // i64::MIN with a positive q fits as it is
        assert_eq!(Angle::pi_fraction(i64::MIN, 1).unwrap().p, i64::MIN);
        // a denominator of 2⁶³ cannot be kept
        let e = Angle::pi_fraction(1, i64::MIN).unwrap_err().to_string();
        assert!(e.contains("2⁶³") && !e.contains("zero denominator"), "{e}");
    }
}

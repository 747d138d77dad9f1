//! Exact cosines and sines of rational multiples of π, as far as one square root reaches.
//!
//! [`cos_pi_surd`] reduces the angle and answers with `a + b√r` (a, b rational, r square-free)
//! when the cosine has that form — the angles k·π/2, k·π/3, k·π/4, k·π/5 and k·π/6 — and otherwise
//! with a description of what the value needs (`√(2 + √2)` for cos(π/8)). Each scalar field uses
//! it to answer [`Trig`](super::Trig) exactly or to say precisely why it cannot.

use super::{Rational, rational};
use crate::error::{Error, Result};

/// cos(pπ/q) written with at most one square root, or what it needs instead.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SurdForm {
    /// The value `rational + coefficient·√radicand` (`coefficient` is zero for a rational value,
    /// and then `radicand` is 1).
    Value {
        /// The rational part.
        rational: Rational,
        /// The coefficient of the square root.
        coefficient: Rational,
        /// The square-free radicand.
        radicand: i64,
    },
    /// The value needs more than one square root; the text says what (for example `√(2 + √2)`).
    Needs(String),
}

/// The fraction `p/q` in lowest terms with a positive denominator, in 128 bits so that no
/// `i64` input overflows. For `q = 0` it returns `(sign of p, 0)`.
pub(crate) fn reduce_fraction(p: i64, q: i64) -> (i128, i128) {
    let (mut p, mut q) = (p as i128, q as i128);
    if q < 0 {
        p = -p;
        q = -q;
    }
    let g = gcd(p, q).max(1);
    (p / g, q / g)
}

/// The angle pπ/q as text, reduced: `0`, `π`, `π/3`, `-2π/5`, `3π/8`.
pub fn pi_fraction_text(p: i64, q: i64) -> String {
    let (p, q) = reduce_fraction(p, q);
    let head = match p {
        0 => return "0".to_string(),
        1 => "π".to_string(),
        -1 => "-π".to_string(),
        _ => format!("{p}π"),
    };
    if q == 1 { head } else { format!("{head}/{q}") }
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.abs()
}

/// cos(pπ/q) in the form `a + b√r` when it has one.
///
/// # Errors
/// [`Error::InvalidAngle`] when `q == 0`.
pub fn cos_pi_surd(p: i64, q: i64) -> Result<SurdForm> {
    if q == 0 {
        return Err(Error::zero_denominator(p));
    }
    let (p, q) = reduce_fraction(p, q);
    Ok(cos_surd(p, q))
}

/// [`cos_pi_surd`] for `p/q` in lowest terms with `0 < q ≤ 2⁶⁴` (128-bit arithmetic, so that
/// every `i64` angle and its complement π/2 − pπ/q reduce without overflow).
fn cos_surd(p: i128, q: i128) -> SurdForm {
    // reduce the angle to a/b·π with 0 ≤ a/b < 2
    let (mut a, b) = (p.rem_euclid(2 * q), q);
    // cos is even about π: fold into [0, π]
    if a > b {
        a = 2 * b - a;
    }
    // cos(π − x) = −cos(x): fold into [0, π/2]
    let negate = 2 * a > b;
    if negate {
        a = b - a;
    }
    let value = |r: (i64, i64), c: (i64, i64), radicand: i64| {
        let (mut r, mut c) = (rational(r.0, r.1), rational(c.0, c.1));
        if negate {
            r = -r;
            c = -c;
        }
        SurdForm::Value {
            rational: r,
            coefficient: c,
            radicand,
        }
    };
    match (a, b) {
        (0, 1) => value((1, 1), (0, 1), 1),
        (1, 2) => value((0, 1), (0, 1), 1),
        (1, 3) => value((1, 2), (0, 1), 1),
        (1, 4) => value((0, 1), (1, 2), 2),
        (1, 6) => value((0, 1), (1, 2), 3),
        (1, 5) => value((1, 4), (1, 4), 5),
        (2, 5) => value((-1, 4), (1, 4), 5),
        (1, 8) => SurdForm::Needs("√(2 + √2)".into()),
        (3, 8) => SurdForm::Needs("√(2 - √2)".into()),
        (1, 10) => SurdForm::Needs("√(10 + 2√5)".into()),
        (3, 10) => SurdForm::Needs("√(10 - 2√5)".into()),
        (1, 12) | (5, 12) => SurdForm::Needs("√2 and √3 together (√6 ± √2)".into()),
        _ => SurdForm::Needs(beyond_one_root(a, b)),
    }
}

/// What cos(aπ/b) needs when no single square root expresses it.
fn beyond_one_root(a: i128, b: i128) -> String {
    // cos(aπ/b) = cos(2π·k/n) with n = 2b/gcd(a, 2b); its degree over ℚ is φ(n)/2.
    let n = 2 * b / gcd(a, 2 * b);
    let Some(phi) = totient(n) else {
        return format!("a number field of very high degree (cos(2π/{n}) has degree φ({n})/2)");
    };
    let degree = (phi / 2).max(1);
    if phi & (phi - 1) == 0 {
        format!("nested square roots (an algebraic number of degree {degree})")
    } else {
        format!("a number field of degree {degree}: it has no square-root form")
    }
}

/// Euler's φ(n), or `None` when `n` has a prime factor above 10⁶ besides its largest (so that
/// a huge prime denominator answers at once instead of after billions of trial divisions).
fn totient(mut n: i128) -> Option<i128> {
    let mut result = n;
    let mut p = 2;
    while p * p <= n {
        crate::budget::check("factoring an angle's denominator");
        if p > 1_000_000 {
            return None;
        }
        if n % p == 0 {
            while n % p == 0 {
                n /= p;
            }
            result -= result / p;
        }
        p += 1;
    }
    if n > 1 {
        result -= result / n;
    }
    Some(result)
}

/// Exact `(cos(pπ/q), sin(pπ/q))` in a field, or the precise reason why not.
///
/// `field` names the field for messages; `accepts(r)` says whether √r lies in it; `make` builds
/// `a + b√r`.
pub(crate) fn cos_sin_in<F>(
    p: i64,
    q: i64,
    field: &str,
    accepts: impl Fn(i64) -> bool,
    make: impl Fn(Rational, Rational, i64) -> F,
) -> Result<(F, F)> {
    let cos = cos_pi_surd(p, q)?;
    // sin(x) = cos(π/2 − x), and π/2 − pπ/q = (q − 2p)π/(2q), reduced in 128 bits
    let (rp, rq) = reduce_fraction(p, q);
    let (sp, sq) = (rq - 2 * rp, 2 * rq);
    let g = gcd(sp, sq).max(1);
    let sin = cos_surd(sp / g, sq / g);
    let pick = |form: SurdForm, name: &str| match form {
        SurdForm::Value {
            rational,
            coefficient,
            radicand,
        } if num_traits::Zero::is_zero(&coefficient) || accepts(radicand) => {
            Ok(make(rational, coefficient, radicand))
        }
        SurdForm::Value { radicand, .. } => Err(Error::NotInField {
            value: format!("{name}({})", pi_fraction_text(p, q)),
            field: field.to_string(),
            needs: format!("√{radicand}"),
        }),
        SurdForm::Needs(needs) => Err(Error::NotInField {
            value: format!("{name}({})", pi_fraction_text(p, q)),
            field: field.to_string(),
            needs,
        }),
    };
    Ok((pick(cos, "cos")?, pick(sin, "sin")?))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn val(r: (i64, i64), c: (i64, i64), d: i64) -> SurdForm {
        SurdForm::Value {
            rational: rational(r.0, r.1),
            coefficient: rational(c.0, c.1),
            radicand: d,
        }
    }

    #[test]
    fn table_and_symmetries() {
        assert_eq!(cos_pi_surd(0, 1).unwrap(), val((1, 1), (0, 1), 1));
        assert_eq!(cos_pi_surd(1, 1).unwrap(), val((-1, 1), (0, 1), 1));
        assert_eq!(cos_pi_surd(2, 3).unwrap(), val((-1, 2), (0, 1), 1));
        assert_eq!(cos_pi_surd(-1, 3).unwrap(), val((1, 2), (0, 1), 1));
        assert_eq!(cos_pi_surd(7, 6).unwrap(), val((0, 1), (-1, 2), 3));
        assert_eq!(cos_pi_surd(3, 4).unwrap(), val((0, 1), (-1, 2), 2));
        assert_eq!(cos_pi_surd(4, 5).unwrap(), val((-1, 4), (-1, 4), 5));
        assert_eq!(cos_pi_surd(13, 6).unwrap(), cos_pi_surd(1, 6).unwrap());
        assert_eq!(cos_pi_surd(1, -3).unwrap(), cos_pi_surd(1, 3).unwrap());
        assert!(cos_pi_surd(1, 0).is_err());
        // extreme angles reduce without overflow; −2⁶³π/(2⁶³ − 1) ≡ (2⁶³ − 2)π/(2⁶³ − 1): no table entry
        assert!(matches!(
            cos_pi_surd(i64::MIN, i64::MAX),
            Ok(SurdForm::Needs(_))
        ));
    }

    #[test]
    fn needs_descriptions() {
        assert_eq!(
            cos_pi_surd(1, 8).unwrap(),
            SurdForm::Needs("√(2 + √2)".into())
        );
        let SurdForm::Needs(s) = cos_pi_surd(2, 7).unwrap() else {
            panic!()
        };
        assert!(s.contains("degree 3"), "{s}");
        // a huge prime denominator answers at once
        let SurdForm::Needs(s) = cos_pi_surd(1, 2_305_843_009_213_693_951).unwrap() else {
            panic!()
        };
        assert!(s.contains("very high degree"), "{s}");
        let SurdForm::Needs(s) = cos_pi_surd(1, 16).unwrap() else {
            panic!()
        };
        assert!(s.contains("nested"), "{s}");
    }

    #[test]
    fn angle_text() {
        assert_eq!(pi_fraction_text(2, 6), "π/3");
        assert_eq!(pi_fraction_text(-4, 10), "-2π/5");
        assert_eq!(pi_fraction_text(0, 5), "0");
        assert_eq!(pi_fraction_text(3, 3), "π");
    }
}

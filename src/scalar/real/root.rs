//! Real roots of user polynomials: [`Real::root_of`] and [`Real::root_of_factored`].

use super::{BottomKind, Real, Tower};
use crate::error::{Error, Result};
use crate::scalar::poly::{Poly, RootInterval, factor, real_root_intervals, sign_at};
use crate::scalar::{Field, Signed};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::cmp::Ordering;

impl Real {
    /// The `index`-th real root (counted from the smallest, from 0) of the polynomial `poly`,
    /// which must be **irreducible** over ℚ; the value generates the field ℚ(θ).
    ///
    /// **Radical forms are preferred**: the root of a polynomial of degree 1 is a rational, of
    /// a quadratic a·x² + b·x + c it is (−b ± √(b² − 4ac))/(2a), and of a biquadratic
    /// a·x⁴ + b·x² + c it is ±√y for the root y of the quadratic (denested when it can be), so
    /// `root_of(x² − 2, 1)` is `√2` and prints `sqrt(2)`, like [`Real::sqrt_of`]`(2)`. Every other
    /// root is the named generator θ of a new field, whose definition (see
    /// [`Real::definitions`]) names the root by its index and its value.
    ///
    /// # Errors
    /// [`Error::ReduciblePolynomial`] when `poly` factors over ℚ (the message gives the
    /// factorisation and the factor that has the chosen root; [`Real::root_of_factored`] picks
    /// it for you); [`Error::InvalidPolynomial`] for a constant polynomial or when it has no
    /// `index`-th real root; [`Error::LimitExceeded`] past the limits.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::{Poly, Real};
    /// // the real root of x³ − 2
    /// let c = Real::root_of(&Poly::from_ints(&[-2, 0, 0, 1]), 0)?;
    /// assert_eq!(&c * &c * &c, Real::from(2));
    /// // quadratics and biquadratics in radicals: the roots of x² − 2 are −√2 and √2
    /// assert_eq!(Real::root_of(&Poly::from_ints(&[-2, 0, 1]), 1)?, Real::sqrt_of(2));
    /// let r = Real::root_of(&Poly::from_ints(&[1, 0, -10, 0, 1]), 3)?; // √2 + √3
    /// assert_eq!(r, Real::sqrt_of(2) + Real::sqrt_of(3));
    /// let e = Real::root_of(&Poly::from_ints(&[2, 0, -3, 0, 1]), 3).unwrap_err();
    /// assert!(e.to_string().contains("not irreducible"), "{e}");
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn root_of(poly: &Poly, index: usize) -> Result<Real> {
        real_root(poly, index, true)
    }

    /// The `index`-th real root (from the smallest, from 0) of any non-constant polynomial:
    /// the polynomial is **factored** over ℚ and the irreducible factor that has the chosen
    /// root defines the field (a rational root is returned as a rational).
    ///
    /// # Errors
    /// As [`Real::root_of`], except that reducible polynomials are accepted.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::{Poly, Real};
    /// // (x² − 1)(x² − 2): roots −√2, −1, 1, √2
    /// let p = Poly::from_ints(&[2, 0, -3, 0, 1]);
    /// assert_eq!(Real::root_of_factored(&p, 3)?, Real::sqrt_of(2));
    /// assert_eq!(Real::root_of_factored(&p, 1)?, Real::from(-1));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn root_of_factored(poly: &Poly, index: usize) -> Result<Real> {
        real_root(poly, index, false)
    }
}

fn real_root(poly: &Poly, index: usize, strict: bool) -> Result<Real> {
    if poly.degree().unwrap_or(0) == 0 {
        return Err(Error::InvalidPolynomial {
            poly: poly.to_string(),
            reason: "a constant polynomial has no roots to choose from; give a polynomial of \
                     degree at least 1"
                .into(),
        });
    }
    let degree = poly.degree().unwrap_or(0);
    let limit = super::Limits::current().max_degree;
    if degree > limit {
        return Err(Error::LimitExceeded {
            value: format!("the root number {index} of {poly}"),
            field: "ℚ(θ)".into(),
            limit: crate::error::Limit::Degree {
                needed: Some(degree),
                max: limit,
            },
            needed: format!("a polynomial of degree {degree}"),
        });
    }
    let roots = real_root_intervals(poly);
    let Some(chosen) = roots.get(index) else {
        return Err(Error::InvalidPolynomial {
            poly: poly.to_string(),
            reason: format!(
                "it has {} real root(s), so there is no root with index {index} (indices count \
                 the real roots from the smallest, starting at 0)",
                roots.len()
            ),
        });
    };
    let factors = factor(poly)?;
    let holder = factors
        .iter()
        .map(|(f, _)| f)
        .find(|f| has_root_in(f, chosen))
        .ok_or_else(|| Error::Internal {
            what: format!("no factor of {poly} has its root number {index}"),
        })?;
    if strict && !(factors.len() == 1 && factors[0].1 == 1) {
        let text = factors
            .iter()
            .map(|(f, m)| {
                if *m == 1 {
                    format!("({f})")
                } else {
                    format!("({f})^{m}")
                }
            })
            .collect::<Vec<_>>()
            .join("·");
        let lc = poly.leading();
        let text = if lc.is_one() {
            text
        } else {
            format!("{lc}·{text}")
        };
        return Err(Error::ReduciblePolynomial {
            poly: poly.to_string(),
            factors: format!(
                "{text} (its root number {index} is a root of {holder}; pass that factor, or use \
                 Real::root_of_factored, which picks it)"
            ),
        });
    }
    from_irreducible(holder, chosen)
}

/// Whether the irreducible factor `f` has the root isolated by `iv` (an isolating interval of
/// a multiple of `f`: at most one root of `f` lies in it, and its ends are not roots).
fn has_root_in(f: &Poly, iv: &RootInterval) -> bool {
    if iv.is_exact() {
        return f.eval(&iv.lo).is_zero();
    }
    let (a, b) = (sign_at(f, &iv.lo), sign_at(f, &iv.hi));
    a != b && a != Ordering::Equal && b != Ordering::Equal
}

/// The root of the irreducible `f` in `iv` as a [`Real`]: a rational or radicals when
/// [`radical_root`] finds them, otherwise the generator of ℚ(θ).
fn from_irreducible(f: &Poly, iv: &RootInterval) -> Result<Real> {
    let d = f.degree().unwrap_or(0);
    if d == 1 || iv.is_exact() {
        // a·x + b: the root −b/a
        let root = if iv.is_exact() {
            iv.lo.clone()
        } else {
            -f.coeff(0) / f.coeff(1)
        };
        return Ok(Real::from(root));
    }
    if let Some(root) = radical_root(f, iv)? {
        return Ok(root);
    }
    let (_, ints) = f.primitive_ints();
    let lc = ints[d].clone();
    // f's own isolating intervals; the chosen root is the one with the most roots below it
    let own = real_root_intervals(f);
    let index = own
        .iter()
        .position(|r| overlaps_root(f, r, iv))
        .ok_or_else(|| Error::Internal {
            what: format!("the root of {f} was lost while isolating it"),
        })?;
    let mine = &own[index];
    // θ' = lc·α is an algebraic integer: its minimal polynomial is lc^(d−1)·f(x/lc)
    let mut minpoly = Vec::with_capacity(d + 1);
    let mut pow = BigInt::one();
    for i in (0..d).rev() {
        minpoly.push(&ints[i] * &pow);
        pow *= &lc;
    }
    minpoly.reverse();
    minpoly.push(BigInt::one());
    let scale = BigRational::from_integer(lc.clone());
    let tower = Tower::with_bottom(
        BottomKind::Root {
            poly: Poly::from_bigints(&ints),
            index,
            origin: super::Origin::default(),
        },
        minpoly,
        (&mine.lo * &scale, &mine.hi * &scale),
    )?;
    let mut num = vec![BigInt::zero(); tower.degree()];
    num[1] = BigInt::one();
    Ok(Real::from_tower_coefficients(tower, num, lc))
}

/// The root in `iv` of the irreducible `f` in radicals, when `f` is a quadratic
/// a·x² + b·x + c (the root (−b ± √(b² − 4ac))/(2a)) or a biquadratic a·x⁴ + b·x² + c
/// (±√y for a positive root y of a·y² + b·y + c, denested by [`Real::sqrt`] when it can be:
/// x⁴ − 10x² + 1 has the root √2 + √3); `None` for every other polynomial.
///
/// The candidate that lies in `iv` (open: its ends are not roots of `f`) is the root.
fn radical_root(f: &Poly, iv: &RootInterval) -> Result<Option<Real>> {
    match radical_candidates(f, iv) {
        // a radicand beyond what exactdq factors, or radicals past the limits: the root is
        // still exact as an element of ℚ(θ), so the caller falls back to the number field
        Err(Error::UnfactoredRadicand { .. } | Error::LimitExceeded { .. }) => Ok(None),
        other => other,
    }
}

/// [`radical_root`] before its fallback: the errors of the square roots it takes.
fn radical_candidates(f: &Poly, iv: &RootInterval) -> Result<Option<Real>> {
    let c = |i: usize| f.coeff(i);
    let quadratic_roots = |a: BigRational, b: BigRational, c: BigRational| -> Result<Vec<Real>> {
        let disc = &b * &b - BigRational::from_integer(BigInt::from(4)) * &a * &c;
        if disc < BigRational::zero() {
            return Ok(Vec::new());
        }
        let root = Real::from(disc).sqrt()?;
        let two_a = Real::from(a * BigRational::from_integer(BigInt::from(2)));
        let minus_b = Real::from(-b);
        Ok(vec![
            (minus_b.clone() - &root).try_div(&two_a)?,
            (minus_b + &root).try_div(&two_a)?,
        ])
    };
    let candidates = match f.degree() {
        Some(2) => quadratic_roots(c(2), c(1), c(0))?,
        Some(4) if c(1).is_zero() && c(3).is_zero() => {
            let mut out = Vec::new();
            for y in quadratic_roots(c(4), c(2), c(0))? {
                if y.sign() == Ordering::Greater {
                    let x = y.sqrt()?;
                    out.push(-x.clone());
                    out.push(x);
                }
            }
            out
        }
        _ => return Ok(None),
    };
    let (lo, hi) = (Real::from(iv.lo.clone()), Real::from(iv.hi.clone()));
    Ok(candidates.into_iter().find(|x| {
        (x.clone() - &lo).sign() == Ordering::Greater
            && (hi.clone() - x).sign() == Ordering::Greater
    }))
}

/// Whether the root of `f` isolated by `own` (one of `f`'s intervals) is the root in `iv`.
///
/// The root β in `own` lies in `iv` exactly when it lies in their intersection; no end of
/// either interval is a root of `f`, and `own` holds one root, so a sign change decides it.
pub(crate) fn overlaps_root(f: &Poly, own: &RootInterval, iv: &RootInterval) -> bool {
    if own.is_exact() {
        return iv.contains(&own.lo);
    }
    let lo = if own.lo > iv.lo { &own.lo } else { &iv.lo };
    let hi = if own.hi < iv.hi { &own.hi } else { &iv.hi };
    if lo >= hi {
        return false;
    }
    let (a, b) = (sign_at(f, lo), sign_at(f, hi));
    a != b && a != Ordering::Equal && b != Ordering::Equal
}

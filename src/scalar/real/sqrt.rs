//! Square roots: the membership test (is √r in this field?) by the denesting recursion, and
//! [`Real::sqrt`], which adjoins a new generator when the root is not in the field.
//!
//! Over the top generator g (g² = s) of a level, y = a + b·g has y² = r₀ + r₁·g exactly when
//! a² + b²·s = r₀ and 2ab = r₁. For r₁ = 0 the root is a (b = 0) or b·g (a = 0) with a, b from
//! the level below; otherwise a² = (r₀ ± √(r₀² − s·r₁²))/2 with the square roots taken in the
//! level below, and b = r₁/(2a). Every case is tried, so the test is complete: a root in the
//! field is always found.

use super::elem::El;
use super::{BottomKind, QuadKind, Real, Repr, Tower};
use crate::error::{Error, Result};
use crate::scalar::Rational;
use crate::scalar::cyclotomic::RealCyclotomic;
use crate::scalar::poly::{Poly, sqrt_mod};
use crate::scalar::square_free::{TRIAL_BOUND, split_square, square_free_part};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::sync::Arc;

/// `√(p/q)` for rationals, when it is rational.
fn rational_sqrt(p: &BigInt, q: &BigInt) -> Option<(BigInt, BigInt)> {
    if p.is_negative() {
        return None;
    }
    let pq = p * q;
    let s = pq.sqrt();
    (&s * &s == pq).then(|| (s, q.clone()))
}

/// The square root of `r` in the level `k` of `tower` (the bottom and the first `k`
/// generators), when it lies there; `None` when it does not. The root returned is `≥ 0`.
///
/// # Errors
/// The limit errors of the polynomial square root (Trager's algorithm) used in a bottom ℚ(θ)
/// or of the precision needed for a sign.
pub(crate) fn sqrt_in(tower: &Arc<Tower>, k: usize, r: &El) -> Result<Option<El>> {
    let Some(y) = root_in(tower, k, r)? else {
        return Ok(None);
    };
    // choose the non-negative root
    if sign_at_level(tower, k, &y)? == Ordering::Less {
        return Ok(Some(y.neg()));
    }
    Ok(Some(y))
}

/// Some square root (of either sign) of `r` in level `k`.
fn root_in(tower: &Arc<Tower>, k: usize, r: &El) -> Result<Option<El>> {
    crate::budget::check("taking a square root");
    let n = r.num.len();
    if r.is_zero() {
        return Ok(Some(El::zero(n)));
    }
    if r.is_rational() {
        if let Some((s, q)) = rational_sqrt(&r.num[0], &r.den) {
            return Ok(Some(El::rational(s, q, n)));
        }
        if r.num[0].is_negative() {
            return Ok(None);
        }
    }
    if k == 0 {
        return root_in_bottom(tower, r);
    }
    let half = n / 2;
    let r0 = r.lower(half);
    let r1 = El {
        num: r.num[half..].to_vec(),
        den: r.den.clone(),
    };
    let g = &tower.generators()[k - 1];
    let s = El {
        num: g.radicand.clone(),
        den: BigInt::one(),
    };
    // a + b·g from a, b of the level below
    let join = |a: El, b: El| {
        let mut num: Vec<BigInt> = a.num.iter().map(|c| c * &b.den).collect();
        num.extend(b.num.iter().map(|c| c * &a.den));
        El {
            num,
            den: &a.den * &b.den,
        }
        .reduced()
    };
    if r1.is_zero() {
        if let Some(a) = root_in(tower, k - 1, &r0)? {
            return Ok(Some(join(a, El::zero(half))));
        }
        let Some(inv_s) = tower.el_inv(k - 1, &s) else {
            return Ok(None);
        };
        if let Some(b) = root_in(tower, k - 1, &tower.el_mul(k - 1, &r0, &inv_s))? {
            return Ok(Some(join(El::zero(half), b)));
        }
        return Ok(None);
    }
    // disc = r₀² − s·r₁²
    let r1sq = tower.el_mul(k - 1, &r1, &r1);
    let disc = tower
        .el_mul(k - 1, &r0, &r0)
        .sub(&tower.el_mul(k - 1, &s, &r1sq));
    let Some(d) = root_in(tower, k - 1, &disc)? else {
        return Ok(None);
    };
    let two = BigInt::from(2);
    for cand in [r0.add(&d), r0.sub(&d)] {
        let a2 = cand.scale(&BigInt::one(), &two);
        if a2.is_zero() {
            continue;
        }
        if let Some(a) = root_in(tower, k - 1, &a2)? {
            // b = r₁/(2a)
            let Some(inv) = tower.el_inv(k - 1, &a.scale(&two, &BigInt::one())) else {
                continue;
            };
            let b = tower.el_mul(k - 1, &r1, &inv);
            return Ok(Some(join(a, b)));
        }
    }
    Ok(None)
}

/// Square roots in the bottom ℚ(θ).
fn root_in_bottom(tower: &Arc<Tower>, r: &El) -> Result<Option<El>> {
    crate::budget::check("taking a square root");
    let Some(bottom) = tower.bottom() else {
        // ℚ: handled by the rational test
        return Ok(None);
    };
    let d = tower.bottom_degree();
    if r.is_rational() {
        match &bottom.kind {
            BottomKind::Cyclotomic(m) => {
                // √q ∈ ℚ(θ_M) iff the conductor of ℚ(√q) divides M (Gauss sums give the root)
                let split = split_square(&(&r.num[0] * &r.den));
                if !split.is_complete() {
                    // the unfactored part has a prime factor ≥ TRIAL_BOUND to an odd power,
                    // which the conductor then has: it cannot divide a smaller M; for a larger
                    // M, Trager's method below decides
                    if *m < u64::from(TRIAL_BOUND) {
                        return Ok(None);
                    }
                } else {
                    let k = split.root.clone();
                    let Ok(sf) = u64::try_from(&split.free_part()) else {
                        return Ok(None);
                    };
                    if sf > 4u64.saturating_mul(*m) {
                        return Ok(None);
                    }
                    let field = RealCyclotomic::new(*m);
                    let Some(mut p) = field.sqrt_int(sf) else {
                        return Ok(None);
                    };
                    p.resize(d, BigInt::zero());
                    return Ok(Some(
                        El {
                            num: p,
                            den: BigInt::one(),
                        }
                        .scale(&k, &r.den),
                    ));
                }
            }
            BottomKind::Root { .. } => {
                // a compositum of real cyclotomic fields: the conductor rule of its components
                if let Some(found) = super::abelian::sqrt_rational(bottom, &r.num[0], &r.den) {
                    return Ok(found);
                }
                // a rational that is a square in a field of odd degree is a square in ℚ
                if d % 2 == 1 {
                    return Ok(None);
                }
            }
        }
    }
    // Trager's norm method decides every other case exactly
    let f = Poly::from_bigints(&bottom.minpoly);
    let x = Poly::from_coeffs(
        r.num
            .iter()
            .map(|c| BigRational::new(c.clone(), r.den.clone()))
            .collect(),
    );
    let Some(y) = sqrt_mod(&f, &x)? else {
        return Ok(None);
    };
    let coeffs: Vec<BigRational> = (0..d).map(|i| y.coeff(i)).collect();
    let l = coeffs.iter().fold(BigInt::one(), |l, c| l.lcm(c.denom()));
    let num = coeffs
        .iter()
        .map(|c| c.numer() * (&l / c.denom()))
        .collect();
    Ok(Some(El { num, den: l }.reduced()))
}

/// The exact sign of an element of level `k`.
fn sign_at_level(tower: &Arc<Tower>, k: usize, x: &El) -> Result<Ordering> {
    let _ = k;
    let mut num = x.num.clone();
    num.resize(tower.degree(), BigInt::zero());
    super::approx::sign_coefficients(tower, &num, &x.den)
}

/// `√(num/den) = scale·√radicand` with an integral radicand whose rational square content is
/// removed.
pub(crate) fn integral_radicand(r: &El) -> (Vec<BigInt>, BigRational) {
    let mut rad: Vec<BigInt> = r.num.iter().map(|c| c * &r.den).collect();
    let g = rad.iter().fold(BigInt::zero(), |g, c| g.gcd(c));
    let (k, _) = square_free_part(&g);
    let k2 = &k * &k;
    if !k2.is_one() {
        for c in &mut rad {
            *c /= &k2;
        }
    }
    (rad, BigRational::new(k, r.den.clone()))
}

impl Real {
    /// The non-negative square root, exact: in the value's own field when it lies there
    /// (√(3 + 2√2) = 1 + √2, √(4/9) = 2/3, √8 = 2√2), otherwise in a field extended by a new
    /// square root (square roots of rationals always use primes: √6 = √2·√3).
    ///
    /// # Errors
    /// [`Error::NegativeSqrt`] for a negative value; [`Error::LimitExceeded`] when the new
    /// field would be too large; the error of an invalid value.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// let r = (Real::from(3) + Real::from(2) * Real::sqrt_of(2)).sqrt()?;
    /// assert_eq!(r, Real::from(1) + Real::sqrt_of(2));
    /// assert_eq!(Real::rational(4, 9).sqrt()?, Real::rational(2, 3));
    /// assert_eq!(Real::from(8).sqrt()?, Real::from(2) * Real::sqrt_of(2));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn sqrt(&self) -> Result<Real> {
        let (tower, num, den) = match self.repr() {
            Repr::Invalid(e) => return Err((**e).clone()),
            Repr::Value { tower, num, den } => (tower, num, den),
        };
        match super::approx::sign(self)? {
            Ordering::Less => {
                return Err(Error::NegativeSqrt {
                    value: self.describe_value(),
                    field: tower.field_description(),
                });
            }
            Ordering::Equal => return Ok(Real::from(0)),
            Ordering::Greater => {}
        }
        // the smallest sub-tower that holds the value: its generators, and those their
        // radicands need
        if let Some(smaller) = smallest_subtower(tower, num, den)? {
            return smaller.sqrt();
        }
        let d = tower.bottom_degree();
        let top = num.iter().rposition(|c| !c.is_zero()).unwrap_or(0);
        let level = (0..=tower.generators().len())
            .find(|&l| d << l > top)
            .unwrap_or(tower.generators().len());
        if top == 0 {
            return sqrt_rational(&reduced_rational(&num[0], den));
        }
        let t = tower.truncated(level, &format!("√({})", self.describe_value()))?;
        let n = t.degree();
        let x = El {
            num: num[..n].to_vec(),
            den: den.clone(),
        };
        if let Some(y) = sqrt_in(&t, level, &x)? {
            return Ok(Real::from_tower_coefficients(t, y.num, y.den));
        }
        self.sqrt_outside(&t, level, &x)
    }

    /// √x when it is not in x's field: denested through a simpler radicand when the level's
    /// norm is a square, otherwise a new nested generator.
    fn sqrt_outside(&self, t: &Arc<Tower>, level: usize, x: &El) -> Result<Real> {
        crate::budget::check("taking a square root");
        let what = format!("√({})", self.describe_value());
        let n = x.num.len();
        if level > 0 {
            let half = n / 2;
            let k = level - 1;
            let (r0, r1) = (
                x.lower(half),
                El {
                    num: x.num[half..].to_vec(),
                    den: x.den.clone(),
                },
            );
            let g = &t.generators()[k];
            let s = El {
                num: g.radicand.clone(),
                den: BigInt::one(),
            };
            let disc = t
                .el_mul(k, &r0, &r0)
                .sub(&t.el_mul(k, &s, &t.el_mul(k, &r1, &r1)));
            if let Some(dd) = sqrt_in(t, k, &disc)? {
                // √x = √c·(1 + r₁·g/(2c)) with c = (r₀ ± d)/2 in the level below
                let below = t.truncated(k, &what)?;
                for cand in [r0.add(&dd), r0.sub(&dd)] {
                    let c = cand.scale(&BigInt::one(), &BigInt::from(2));
                    if c.is_zero() {
                        continue;
                    }
                    let c_real =
                        Real::from_tower_coefficients(below.clone(), c.num.clone(), c.den.clone());
                    if super::approx::sign(&c_real)? != Ordering::Greater {
                        continue;
                    }
                    let root_c = c_real.sqrt()?;
                    let Some(inv) = t.el_inv(k, &c.scale(&BigInt::from(2), &BigInt::one())) else {
                        continue;
                    };
                    let coef = t.el_mul(k, &r1, &inv);
                    // 1 + coef·g at level `level`
                    let mut num = vec![BigInt::zero(); half];
                    num[0] = coef.den.clone();
                    num.extend(coef.num);
                    let factor = Real::from_tower_coefficients(t.clone(), num, coef.den);
                    let y = root_c * factor;
                    y.check()?;
                    let negative = super::approx::sign(&y)? == Ordering::Less;
                    return Ok(if negative { -y } else { y });
                }
            }
        }
        // a new generator √r' over the value's field
        let (radicand, scale) = integral_radicand(x);
        let top = t.adjoin(QuadKind::Nested, radicand, &what)?;
        let m = top.degree();
        let mut num = vec![BigInt::zero(); m];
        num[n] = scale.numer().clone();
        Ok(Real::from_tower_coefficients(
            top,
            num,
            scale.denom().clone(),
        ))
    }
}

/// The value `num/den` of `tower` in the sub-tower made of the generators it uses (and those
/// their radicands use), when that leaves some generator out; `None` otherwise.
fn smallest_subtower(tower: &Arc<Tower>, num: &[BigInt], den: &BigInt) -> Result<Option<Real>> {
    let d = tower.bottom_degree();
    let gens = tower.generators();
    let k = gens.len();
    if k == 0 || k > 63 {
        return Ok(None);
    }
    let support = |v: &[BigInt]| {
        v.iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .fold(0u64, |m, (j, _)| m | (j / d) as u64)
    };
    let mut used = support(num);
    // a radicand only involves the generators below its own: one pass from the top closes it
    for i in (0..k).rev() {
        if used >> i & 1 == 1 && gens[i].kind == QuadKind::Nested {
            used |= support(&gens[i].radicand);
        }
    }
    if used == (1u64 << k) - 1 {
        return Ok(None);
    }
    let keep: Vec<usize> = (0..k).filter(|&i| used >> i & 1 == 1).collect();
    // `v` over the basis of the level with generators 0..=below−1, restricted to `pos`
    let compress = |v: &[BigInt], pos: &[usize]| -> Vec<BigInt> {
        let mut out = Vec::with_capacity(d << pos.len());
        for m in 0..1usize << pos.len() {
            let mask: usize = (0..pos.len())
                .filter(|b| m >> b & 1 == 1)
                .map(|b| 1 << pos[b])
                .sum();
            for e in 0..d {
                out.push(v.get(e + d * mask).cloned().unwrap_or_default());
            }
        }
        out
    };
    let sub_gens = keep
        .iter()
        .enumerate()
        .map(|(t, &i)| super::QuadGen {
            kind: gens[i].kind,
            radicand: compress(&gens[i].radicand, &keep[..t]),
        })
        .collect();
    let sub = Tower::intern(tower.bottom().cloned(), sub_gens, "a square root")?;
    let x = compress(num, &keep);
    Ok(Some(Real::from_tower_coefficients(sub, x, den.clone())))
}

/// `n/d` in lowest terms (`d > 0`), by a remainder when `d` fits in a machine word:
/// num-bigint's binary gcd takes time quadratic in the size of `n` even when `d` is tiny.
fn reduced_rational(n: &BigInt, d: &BigInt) -> Rational {
    use crate::scalar::fraction::{gcd_u64, rem_u64};
    match u64::try_from(d) {
        Ok(small) if small > 0 => {
            let g = BigInt::from(gcd_u64(small, rem_u64(n, small)));
            Rational::new_raw(n / &g, d / &g)
        }
        _ => Rational::new(n.clone(), d.clone()),
    }
}

/// √q for a rational q > 0: k√m/den with m a product of distinct primes, in ℚ(√p₁, …).
///
/// # Errors
/// [`Error::NegativeSqrt`] for q < 0; [`Error::UnfactoredRadicand`] when the square-free part
/// of the radicand cannot be determined (see `scalar/square_free.rs`); [`Error::LimitExceeded`]
/// when the field needs too many primes.
pub(crate) fn sqrt_rational(q: &Rational) -> Result<Real> {
    if q.is_negative() {
        return Err(Error::NegativeSqrt {
            value: super::describe::rational_text(q),
            field: "ℚ".into(),
        });
    }
    if q.is_zero() {
        return Ok(Real::from(0));
    }
    let what = || format!("√({})", super::describe::rational_text(q));
    let split = split_square(&(q.numer() * q.denom()));
    if !split.is_complete() {
        return Err(Error::UnfactoredRadicand {
            value: what(),
            cofactor: super::describe::integer_text(&BigInt::from(split.unfactored.clone())),
            bits: split.unfactored.bits(),
        });
    }
    let k = split.root;
    if split.primes.is_empty() {
        return Ok(Real::from(reduced_rational(&k, q.denom())));
    }
    let mut tower = Tower::rationals();
    for &p in &split.primes {
        tower = tower.adjoin(QuadKind::Prime(p), vec![BigInt::from(p)], &what())?;
    }
    let n = tower.degree();
    let mut num = vec![BigInt::zero(); n];
    num[n - 1] = k;
    Ok(Real::from_tower_coefficients(tower, num, q.denom().clone()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// √(3·2^900000) = 2^450000·√3: the power of two comes out by its trailing zeros, so this
    /// is quick even in a debug build (one division per factor of 2 took over a minute).
    #[test]
    fn huge_square_factors_come_out_at_once() {
        let x = Real::from(BigInt::from(3) << 900_000u32);
        let root = x.sqrt().unwrap();
        assert_eq!(
            root,
            Real::from(BigInt::one() << 450_000u32) * Real::sqrt_of(3)
        );
        assert_eq!(root.field_description(), "ℚ(√3)");
        // an odd prime's power over a square denominator (both fractions are in lowest terms)
        let y = Real::from(Rational::new_raw(
            BigInt::from(7).pow(200_001),
            BigInt::from(4),
        ));
        let want = Real::from(Rational::new_raw(
            BigInt::from(7).pow(100_000),
            BigInt::from(2),
        ));
        assert_eq!(y.sqrt().unwrap(), want * Real::sqrt_of(7));
    }

    #[test]
    fn unfactored_radicands_are_refused_with_the_reason() {
        // (2^89 − 1)·(2^107 − 1): two Mersenne primes, no factor below 10⁵
        let n = ((BigInt::one() << 89u32) - 1) * ((BigInt::one() << 107u32) - 1);
        let e = Real::from(n).sqrt().unwrap_err();
        assert!(
            matches!(e, Error::UnfactoredRadicand { bits: 196, .. }),
            "{e:?}"
        );
        // times a square and small primes, the same cofactor is named
        let m = ((BigInt::one() << 89u32) - 1) * ((BigInt::one() << 107u32) - 1) * 12 * 49;
        let Err(Error::UnfactoredRadicand { bits, .. }) = Real::from(m).sqrt() else {
            panic!("expected an unfactored radicand");
        };
        assert_eq!(bits, 196);
    }
}

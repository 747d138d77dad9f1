//! A primitive element of the compositum ℚ(α, β) of two real algebraic numbers.

use super::Poly;
use super::factor::factor;
use super::roots::{RootInterval, real_root_intervals, refine, sign_at};
use super::trager::{interpolate, norm, shift_sequence};
use crate::error::{Error, Result};
use crate::scalar::Limits;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::cmp::Ordering;

/// The compositum ℚ(α, β) = ℚ(γ) with `γ = α + k·β`, and α, β expressed in γ.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Compositum {
    /// The minimal polynomial of γ (monic, irreducible over ℚ).
    pub poly: Poly,
    /// An isolating interval of γ as a root of `poly`.
    pub root: RootInterval,
    /// The shift: `γ = α + k·β`.
    pub k: i64,
    /// α as a polynomial in γ (degree below `deg poly`).
    pub alpha: Poly,
    /// β as a polynomial in γ (degree below `deg poly`).
    pub beta: Poly,
}

/// Whether `iv` plausibly isolates a root of `p`: exact and a root, or a sign change.
fn isolates(p: &Poly, iv: &RootInterval) -> bool {
    if iv.is_exact() {
        return sign_at(p, &iv.lo) == Ordering::Equal;
    }
    let sp = p.squarefree_part();
    let (a, b) = (sign_at(&sp, &iv.lo), sign_at(&sp, &iv.hi));
    iv.lo < iv.hi && a != Ordering::Equal && b != Ordering::Equal && a != b
}

/// A primitive element of ℚ(α, β) for the real roots α of `f` in `root_f` and β of `g` in
/// `root_g` (`f`, `g` irreducible over ℚ).
///
/// Finds the first `k` in `1, −1, 2, −2, …` for which `R(x) = Res_y(g(y), f(x − k y))` (whose
/// roots are the `αᵢ + kβⱼ`) is square-free, so that `γ = α + kβ` generates ℚ(α, β); its minimal polynomial is the irreducible
/// factor of `R` with a root in the enclosure of `α + kβ` (refined until it meets only one root
/// of `R`). Then β = Q(γ)/R′(γ) from the rational univariate representation (`Q` from traces in
/// ℚ\[a, b\]/(f(a), g(b))), and `α = γ − kβ`; both are checked (`f(α) = g(β) = 0` in ℚ(γ)).
///
/// # Errors
/// [`Error::InvalidPolynomial`] for a constant or non-square-free polynomial or an interval that
/// does not isolate a root; [`Error::LimitExceeded`] if `deg f · deg g` passes the degree
/// limit; the errors of [`factor`](super::factor).
pub fn compositum(
    f: &Poly,
    root_f: &RootInterval,
    g: &Poly,
    root_g: &RootInterval,
) -> Result<Compositum> {
    crate::budget::check("building a compositum");
    let (m, n) = match (f.degree(), g.degree()) {
        (Some(m), Some(n)) if m >= 1 && n >= 1 => (m, n),
        _ => {
            return Err(Error::InvalidPolynomial {
                poly: format!("{} and {}", f.short_text(), g.short_text()),
                reason: "a compositum needs two polynomials of degree at least 1".into(),
            });
        }
    };
    for (p, r) in [(f, root_f), (g, root_g)] {
        if !p.is_squarefree() {
            return Err(Error::InvalidPolynomial {
                poly: p.short_text(),
                reason: "it has a repeated factor; use the minimal polynomial".into(),
            });
        }
        if !isolates(p, r) {
            return Err(Error::InvalidPolynomial {
                poly: p.short_text(),
                reason: format!(
                    "[{}, {}] does not isolate one of its real roots",
                    r.lo, r.hi
                ),
            });
        }
    }
    let limit = Limits::current().max_degree;
    if m * n > limit {
        return Err(Error::LimitExceeded {
            value: format!(
                "the compositum of the fields of {} and {}",
                f.short_text(),
                g.short_text()
            ),
            field: "ℚ".into(),
            limit: crate::error::Limit::Degree {
                needed: Some(m * n),
                max: limit,
            },
            needed: format!("degree up to {}", m * n),
        });
    }
    let f = f.monic();
    let g = g.monic();
    let tries = m * n * (m * n).saturating_sub(1) / 2 + 2;
    for k in shift_sequence(tries + 1).skip(1) {
        let r = shifted_resultant(&f, &g, k);
        if !r.is_squarefree() {
            continue;
        }
        return finish(&f, root_f, &g, root_g, k, &r);
    }
    Err(Error::Internal {
        what: format!(
            "no shift made the resultant square-free for {} and {}",
            f.short_text(),
            g.short_text()
        ),
    })
}

/// `R(x) = Res_y(g(y), f(x − k y)) = ∏ⱼ f(x − k βⱼ)` over the roots `βⱼ` of the monic `g`:
/// monic of degree `deg f · deg g`, with the roots `αᵢ + k βⱼ` (the `γ = α + kβ` that `finish`
/// encloses and expresses). The roles of `f` and `g` matter for `k ≠ 1`: `∏ᵢ g(x − k αᵢ)` has
/// the roots `βⱼ + k αᵢ` instead.
fn shifted_resultant(f: &Poly, g: &Poly, k: i64) -> Poly {
    crate::budget::check("building a compositum");
    let d = f.degree().unwrap_or(0) * g.degree().unwrap_or(0);
    let kq = BigRational::from_integer(BigInt::from(k));
    let values: Vec<BigRational> = (0..=d)
        .map(|x0| {
            let lin = Poly::from_coeffs(vec![
                BigRational::from_integer(BigInt::from(x0)),
                -kq.clone(),
            ]);
            norm(g, &f.compose(&lin))
        })
        .collect();
    interpolate(&values)
}

fn finish(
    f: &Poly,
    root_f: &RootInterval,
    g: &Poly,
    root_g: &RootInterval,
    k: i64,
    r: &Poly,
) -> Result<Compositum> {
    let kq = BigRational::from_integer(BigInt::from(k));
    let roots = real_root_intervals(r);
    let (mut ra, mut rb) = (root_f.clone(), root_g.clone());
    let mut w =
        (ra.width() + rb.width() + BigRational::one()) / BigRational::from_integer(4.into());
    // Each round halves the enclosure of γ; it ends once the enclosure meets one interval.
    let mut found = None;
    for _ in 0..4096 {
        let (lo, hi) = if k > 0 {
            (&ra.lo + &kq * &rb.lo, &ra.hi + &kq * &rb.hi)
        } else {
            (&ra.lo + &kq * &rb.hi, &ra.hi + &kq * &rb.lo)
        };
        let hits: Vec<&RootInterval> = roots
            .iter()
            .filter(|iv| iv.lo <= hi && lo <= iv.hi)
            .collect();
        if hits.len() == 1 {
            found = Some(hits[0].clone());
            break;
        }
        ra = refine(f, &ra, &w);
        rb = refine(g, &rb, &w);
        w /= BigRational::from_integer(2.into());
    }
    let Some(gamma) = found else {
        return Err(Error::Internal {
            what: format!(
                "could not separate α + {k}β among the roots of {}",
                r.short_text()
            ),
        });
    };
    let h = factor(r)?
        .into_iter()
        .map(|(h, _)| h)
        .find(|h| isolates(h, &gamma))
        .ok_or_else(|| Error::Internal {
            what: format!("no factor of {} vanishes at α + {k}β", r.short_text()),
        })?;
    let beta = express_beta(f, g, &h, r, k)?;
    let z = Poly::x();
    let alpha = (&z - &beta.scale(&kq)).rem(&h).unwrap_or_default();
    let ok_a = f.compose(&alpha).rem(&h).is_some_and(|p| p.is_zero());
    let ok_b = g.compose(&beta).rem(&h).is_some_and(|p| p.is_zero());
    if !(ok_a && ok_b) {
        return Err(Error::Internal {
            what: format!(
                "the primitive element of {} and {} failed its check",
                f.short_text(),
                g.short_text()
            ),
        });
    }
    Ok(Compositum {
        poly: h,
        root: gamma,
        k,
        alpha,
        beta,
    })
}

/// The power sums `pᵢ = Σ αʲⁱ` (`i < deg f`) of the roots of the monic `f` (Newton's identities).
fn power_sums(f: &Poly) -> Vec<BigRational> {
    let m = f.degree().unwrap_or(0);
    let c = f.coeffs();
    // f = xᵐ + c_{m−1} x^{m−1} + … ; e-th coefficient from the top is c[m − e].
    let mut p: Vec<BigRational> = Vec::with_capacity(m);
    p.push(BigRational::from_integer(BigInt::from(m)));
    for i in 1..m {
        let mut s = BigRational::from_integer(BigInt::from(i)) * &c[m - i];
        for j in 1..i {
            s += &c[m - j] * &p[i - j];
        }
        p.push(-s);
    }
    p
}

/// Elements of `A = ℚ[a, b]/(f(a), g(b))` (both monic), as coefficient arrays indexed
/// `i + m·j` for `aⁱ bʲ`.
struct Algebra<'a> {
    f: &'a Poly,
    g: &'a Poly,
    m: usize,
    n: usize,
}

impl Algebra<'_> {
    /// `a · u`.
    fn mul_a(&self, u: &[BigRational]) -> Vec<BigRational> {
        let (m, n) = (self.m, self.n);
        let mut out = vec![BigRational::zero(); m * n];
        for j in 0..n {
            // Column j is a polynomial in a of degree < m; multiply by a and reduce mod f.
            let top = &u[m - 1 + m * j];
            for i in (1..m).rev() {
                out[i + m * j] = u[i - 1 + m * j].clone();
            }
            if !top.is_zero() {
                for i in 0..m {
                    out[i + m * j] -= top * &self.f.coeffs()[i];
                }
            }
        }
        out
    }

    /// `b · u`.
    fn mul_b(&self, u: &[BigRational]) -> Vec<BigRational> {
        let (m, n) = (self.m, self.n);
        let mut out = vec![BigRational::zero(); m * n];
        for i in 0..m {
            let top = &u[i + m * (n - 1)];
            for j in (1..n).rev() {
                out[i + m * j] = u[i + m * (j - 1)].clone();
            }
            if !top.is_zero() {
                for j in 0..n {
                    out[i + m * j] -= top * &self.g.coeffs()[j];
                }
            }
        }
        out
    }
}

/// β in ℚ(γ) by the rational univariate representation: with `R(x) = ∏ (x − γᵢⱼ)` square-free,
/// `Q(x) = Σᵢⱼ βⱼ R(x)/(x − γᵢⱼ)` has rational coefficients computed from the traces
/// `T_l = Tr_A(b γˡ)` (`Tr_A(aⁱbʲ) = pᵢ(f) pⱼ(g)`), and `β = Q(γ)/R′(γ)` at every root.
fn express_beta(f: &Poly, g: &Poly, h: &Poly, r: &Poly, k: i64) -> Result<Poly> {
    let (m, n) = (f.degree().unwrap_or(0), g.degree().unwrap_or(0));
    let big_n = m * n;
    let alg = Algebra { f, g, m, n };
    let pf = power_sums(f);
    let pg = power_sums(g);
    let trace = |u: &[BigRational]| -> BigRational {
        let mut t = BigRational::zero();
        for j in 0..n {
            for i in 0..m {
                let c = &u[i + m * j];
                if !c.is_zero() {
                    t += c * &pf[i] * &pg[j];
                }
            }
        }
        t
    };
    let kq = BigRational::from_integer(BigInt::from(k));
    // u = b, reduced (for n = 1, b = −g₀).
    let mut u = vec![BigRational::zero(); big_n];
    if n == 1 {
        u[0] = -g.coeff(0);
    } else {
        u[m] = BigRational::one();
    }
    let mut traces = Vec::with_capacity(big_n);
    for l in 0..big_n {
        if l > 0 {
            let ua = alg.mul_a(&u);
            let ub = alg.mul_b(&u);
            u = ua.into_iter().zip(ub).map(|(x, y)| x + &kq * y).collect();
        }
        traces.push(trace(&u));
    }
    let rc = r.coeffs();
    let q: Vec<BigRational> = (0..big_n)
        .map(|d| {
            let mut s = BigRational::zero();
            for (l, t) in traces.iter().enumerate().take(big_n - d) {
                s += &rc[d + l + 1] * t;
            }
            s
        })
        .collect();
    let q = Poly::from_coeffs(q).rem(h).unwrap_or_default();
    let dr = r
        .derivative()
        .inverse_mod(h)
        .ok_or_else(|| Error::Internal {
            what: format!("R′ is not invertible modulo {}", h.short_text()),
        })?;
    Ok((&q * &dr).rem(h).unwrap_or_default())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(f: &Poly, fi: usize, g: &Poly, gi: usize) -> Compositum {
        let rf = real_root_intervals(f)[fi].clone();
        let rg = real_root_intervals(g)[gi].clone();
        let t = std::time::Instant::now();
        let c = compositum(f, &rf, g, &rg).unwrap();
        eprintln!(
            "compositum({f}, {g}) = {} (k = {}): {:?}",
            c.poly,
            c.k,
            t.elapsed()
        );
        // α lies in its interval: compare numerically via a refined γ.
        let gamma = refine(
            &c.poly,
            &c.root,
            &BigRational::new(1.into(), BigInt::one() << 60u32),
        );
        let a = c.alpha.eval(&gamma.lo);
        let b = c.beta.eval(&gamma.lo);
        let ra = refine(f, &rf, &BigRational::new(1.into(), BigInt::one() << 40u32));
        let rb = refine(g, &rg, &BigRational::new(1.into(), BigInt::one() << 40u32));
        let eps = BigRational::new(1.into(), BigInt::one() << 20u32);
        assert!(a > &ra.lo - &eps && a < &ra.hi + &eps, "α");
        assert!(b > &rb.lo - &eps && b < &rb.hi + &eps, "β");
        c
    }

    #[test]
    fn composita() {
        let s2 = Poly::from_ints(&[-2, 0, 1]);
        let s3 = Poly::from_ints(&[-3, 0, 1]);
        let c = check(&s2, 1, &s3, 1);
        assert_eq!(c.poly.degree(), Some(4));
        let c = check(&s2, 0, &s3, 1);
        assert_eq!(c.poly.degree(), Some(4));
        // ℚ(√2) ⊂ ℚ(2cos(π/8)): the compositum has degree 4.
        let c8 = Poly::from_ints(&[2, 0, -4, 0, 1]);
        let c = check(&c8, 3, &s2, 1);
        assert_eq!(c.poly.degree(), Some(4));
        // Cube root of 2 and 2cos(2π/7): degree 9.
        let c7 = Poly::from_ints(&[-1, -2, 1, 1]);
        let cr2 = Poly::from_ints(&[-2, 0, 0, 1]);
        let c = check(&c7, 2, &cr2, 0);
        assert_eq!(c.poly.degree(), Some(9));
        // Same field twice.
        let c = check(&c7, 2, &c7, 1);
        assert_eq!(c.poly.degree(), Some(3));
        // ℚ(√2) ⊂ ℚ(√2 + √3): k = ±1 repeat roots (√2 + (√3 − √2) = −√2 + (√3 + √2)), so
        // γ = α + kβ needs k = 2, where R's roots must be the αᵢ + kβⱼ, not the βⱼ + kαᵢ
        let s2s3 = Poly::from_ints(&[1, 0, -10, 0, 1]);
        for (fi, gi) in [(1, 3), (0, 3), (1, 0), (0, 1)] {
            let c = check(&s2, fi, &s2s3, gi);
            assert_eq!(c.poly.degree(), Some(4));
            assert!(c.k.abs() >= 2, "k = {}", c.k);
            let c = check(&s2s3, gi, &s2, fi);
            assert_eq!(c.poly.degree(), Some(4));
        }
        // A rational "root".
        let lin = Poly::from_ints(&[-3, 2]);
        let c = check(&lin, 0, &s2, 0);
        assert_eq!(c.poly.degree(), Some(2));
        assert!(
            compositum(
                &s2,
                &RootInterval::exact(BigRational::one()),
                &s3,
                &real_root_intervals(&s3)[0]
            )
            .is_err()
        );
    }
}

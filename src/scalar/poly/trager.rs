//! Square roots in a number field ℚ\[t\]/(f) by Trager's norm method, and the norm helpers it
//! shares with the compositum.

use super::Poly;
use super::factor::factor_squarefree_ints;
use crate::error::{Error, Result};
use crate::scalar::Limits;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// The polynomial of degree `< values.len()` through the points `(j, values[j])`,
/// `j = 0, 1, …`, in integer arithmetic: with `L` the common denominator of the values and
/// `n = len − 1`, the forward differences `Δʲ` of `L·values` are integers and
/// `n!·L·P(x) = Σⱼ (n!/j!) Δʲ · x(x − 1)…(x − j + 1)`, evaluated in Newton–Horner form.
pub(crate) fn interpolate(values: &[BigRational]) -> Poly {
    crate::budget::check("interpolating a norm");
    let Some(n) = values.len().checked_sub(1) else {
        return Poly::zero();
    };
    let mut l = BigInt::one();
    for v in values {
        l = l.lcm(v.denom());
    }
    let mut diff: Vec<BigInt> = values
        .iter()
        .map(|v| v.numer() * (&l / v.denom()))
        .collect();
    // diff[j] ← Δʲ v(0), in place.
    for j in 1..=n {
        for i in (j..=n).rev() {
            let t = diff[i - 1].clone();
            diff[i] -= t;
        }
    }
    // A_j = Δʲ · n!/j!, from j = n down.
    let mut scale = BigInt::one();
    let mut coeffs_a = vec![BigInt::zero(); n + 1];
    for j in (0..=n).rev() {
        coeffs_a[j] = &diff[j] * &scale;
        scale *= BigInt::from(j.max(1));
    }
    // `scale` is now n!; Horner in the Newton basis: P ← P·(x − j) + A_j.
    let mut p: Vec<BigInt> = vec![coeffs_a[n].clone()];
    for j in (0..n).rev() {
        let mut next = vec![BigInt::zero(); p.len() + 1];
        let jb = BigInt::from(j);
        for (i, c) in p.iter().enumerate() {
            next[i + 1] += c;
            next[i] -= c * &jb;
        }
        next[0] += &coeffs_a[j];
        p = next;
    }
    let den = scale * l;
    Poly::from_coeffs(
        p.into_iter()
            .map(|c| BigRational::new(c, den.clone()))
            .collect(),
    )
}

/// `∏ᵢ g(αᵢ)` over the roots `αᵢ` of the monic `f`: the norm of `g mod f` from ℚ\[t\]/(f).
pub(crate) fn norm(f: &Poly, g: &Poly) -> BigRational {
    crate::budget::check("computing a norm over a number field");
    match g.rem(f) {
        Some(r) => f.resultant(&r),
        None => BigRational::zero(),
    }
}

/// `N(x) = Res_t(f(t), (x − k t)² − s(t)) = ∏ᵢ ((x − kαᵢ)² − s(αᵢ))`, monic of degree `2 deg f`,
/// for monic `f`, by evaluation at `x = 0, 1, …, 2 deg f` and interpolation.
fn sqrt_norm(f: &Poly, s: &Poly, k: i64) -> Poly {
    let d = f.degree().unwrap_or(0);
    let kq = BigRational::from_integer(BigInt::from(k));
    let values: Vec<BigRational> = (0..=2 * d)
        .map(|x0| {
            let x0 = BigRational::from_integer(BigInt::from(x0));
            // (x0 − k t)² − s(t).
            let lin = Poly::from_coeffs(vec![x0, -kq.clone()]);
            norm(f, &(&(&lin * &lin) - s))
        })
        .collect();
    interpolate(&values)
}

/// Shifts `0, 1, −1, 2, −2, …`.
pub(crate) fn shift_sequence(count: usize) -> impl Iterator<Item = i64> {
    (0..count as i64).map(|i| if i % 2 == 1 { (i + 1) / 2 } else { -(i / 2) })
}

/// A square root of `s` in the number field ℚ\[t\]/(f).
///
/// `f` must be irreducible over ℚ (it is made monic); `s` is any polynomial, taken mod `f`.
/// Returns `Some(y)` with `y² ≡ s (mod f)`, `deg y < deg f` (either of the two roots), or `None`
/// if `s` is not a square in the field. Rigorous (Trager): for the first shift `k` in
/// `0, 1, −1, 2, …` with `N(x) = Res_t(f(t), (x − k t)² − s(t))` square-free, every irreducible
/// factor `h` of `N` is reduced modulo `x² − s` over the field; a linear remainder `A x + B`
/// gives the root `−B/A`, checked exactly. A `Some` answer is always verified. Quick `None`s
/// first: the norm of `s` must be a rational square, and a rational non-square has no root in
/// a field of odd degree.
///
/// # Errors
/// [`Error::InvalidPolynomial`] if `f` is constant or not square-free; [`Error::LimitExceeded`] if the norm's
/// coefficients pass the limit or its factorisation needs too many subsets.
pub fn sqrt_mod(f: &Poly, s: &Poly) -> Result<Option<Poly>> {
    crate::budget::check("taking a square root over a number field");
    let d = match f.degree() {
        Some(d) if d >= 1 => d,
        _ => {
            return Err(Error::InvalidPolynomial {
                poly: f.short_text(),
                reason: "a number field needs a polynomial of degree at least 1".into(),
            });
        }
    };
    if !f.is_squarefree() {
        return Err(Error::InvalidPolynomial {
            poly: f.short_text(),
            reason: "it has a repeated factor, so it does not define a number field; use an \
                     irreducible factor"
                .into(),
        });
    }
    let f = f.monic();
    let s = s.rem(&f).unwrap_or_default();
    if s.is_zero() {
        return Ok(Some(Poly::zero()));
    }
    if s.is_constant() {
        if let Some(r) = rational_sqrt(&s.leading()) {
            return Ok(Some(Poly::constant(r)));
        }
        // √c ∉ ℚ would give ℚ(√c) ⊂ K, so 2 | deg K.
        if d % 2 == 1 {
            return Ok(None);
        }
    }
    // Necessary: N(s) = N(y)² is a rational square.
    if rational_sqrt(&norm(&f, &s)).is_none() {
        return Ok(None);
    }
    // At most C(2d, 2) shifts make N non-square-free (two roots kαᵢ ± √s(αᵢ) collide).
    let tries = d * (2 * d - 1) + 2;
    for k in shift_sequence(tries) {
        let n = sqrt_norm(&f, &s, k);
        if !n.is_squarefree() {
            continue;
        }
        for h in norm_factors(&n, d)? {
            let (a, b) = reduce_mod_quadratic(&h, &f, &s, k);
            if a.is_zero() {
                continue;
            }
            let Some(ainv) = a.inverse_mod(&f) else {
                continue;
            };
            let y = (-(&b * &ainv)).rem(&f).unwrap_or_default();
            if (&y * &y).rem(&f).unwrap_or_default() == s {
                return Ok(Some(y));
            }
        }
        return Ok(None);
    }
    Err(Error::Internal {
        what: format!(
            "no shift made the norm square-free for √({}) mod {}",
            s.short_text(),
            f.short_text()
        ),
    })
}

/// The irreducible factors of the square-free norm `n` (degree `2d`): by Trager's theorem each
/// has degree `d` or `2d`, which recombination uses. The coefficient limit applies; the degree
/// limit is the caller's (the field has degree `d`).
fn norm_factors(n: &Poly, d: usize) -> Result<Vec<Poly>> {
    let ints = n.primitive_ints().1;
    let bits = ints.iter().map(BigInt::bits).max().unwrap_or(0);
    let limit = Limits::current().max_coefficient_bits;
    if bits > limit {
        return Err(Error::LimitExceeded {
            value: format!("the norm used to decide a square root modulo a degree-{d} polynomial"),
            field: format!("a field of degree {d}"),
            limit: crate::error::Limit::CoefficientBits {
                needed: Some(bits),
                max: limit,
            },
            needed: format!("{bits} bits"),
        });
    }
    let ok = move |e: usize| e == d || e == 2 * d;
    let fs = factor_squarefree_ints(&ints, &format!("the norm {}", n.short_text()), Some(&ok))?;
    Ok(fs.iter().map(|h| Poly::from_bigints(h).monic()).collect())
}

/// `h(x + k t) mod (x² − s(t))` over ℚ\[t\]/(f), as `(A, B)` for `A x + B`.
fn reduce_mod_quadratic(h: &Poly, f: &Poly, s: &Poly, k: i64) -> (Poly, Poly) {
    let kt = Poly::monomial(BigRational::from_integer(BigInt::from(k)), 1);
    let md = |p: Poly| p.rem(f).unwrap_or_default();
    let (mut a, mut b) = (Poly::zero(), Poly::zero());
    for c in h.coeffs().iter().rev() {
        // (A x + B)(x + kt) = (A kt + B) x + (A s + B kt)  (x² = s).
        let na = md(&(&a * &kt) + &b);
        let nb = md(&(&a * s) + &(&b * &kt));
        a = na;
        b = nb + Poly::constant(c.clone());
    }
    (a, b)
}

/// The rational square root of `r`, if `r ≥ 0` is a square in ℚ.
pub(crate) fn rational_sqrt(r: &BigRational) -> Option<BigRational> {
    if r.is_negative() {
        return None;
    }
    let n = r.numer().sqrt();
    let d = r.denom().sqrt();
    if &(&n * &n) == r.numer() && &(&d * &d) == r.denom() {
        Some(BigRational::new(n, d))
    } else {
        None
    }
}

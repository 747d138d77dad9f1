//! Bottoms inside bottoms: which bottom fields ℚ(θ) a bottom ℚ(γ) contains, with θ as an exact
//! polynomial in γ.
//!
//! A compositum's bottom ℚ(γ), γ = θ_a + k·θ_b, is built from two bottoms and knows how each
//! embeds (the `poly` module's `compositum` gives θ_a and θ_b as polynomials in γ). It keeps
//! them, and everything they were known to contain, in its [`Subfields`]; a cyclotomic bottom
//! ℚ(θ_M) contains every ℚ(θ_N) with N | M. So a value over a subfield meets a value over ℚ(γ)
//! inside ℚ(γ) itself — no new primitive element of a field and one of its own subfields.
//!
//! When nothing is known (a user's root that happens to lie in a compositum, say), `contained`
//! decides it from the compositum of the two: if it is no bigger than ℚ(γ), θ is re-expressed in
//! γ by exact linear algebra.

use super::{Bottom, BottomKind, Subfield, Subfields};
use crate::error::{Error, Result};
use crate::scalar::cyclotomic::{RealCyclotomic, embed_theta};
use crate::scalar::poly::Poly;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::sync::Arc;

/// The degree of θ over ℚ.
fn degree(b: &Bottom) -> usize {
    b.minpoly.len() - 1
}

/// Which real root of its minimal polynomial θ is (θ_M = 2cos(2π/M) is the largest).
fn root_index(b: &Bottom) -> usize {
    match &b.kind {
        BottomKind::Cyclotomic(_) => degree(b) - 1,
        BottomKind::Root { index, .. } => *index,
    }
}

/// A total order on bottoms for the operands of a primitive element, so that the compositum of
/// two bottoms is the same field generator γ whichever operand came first: user roots (and
/// primitive elements) before cyclotomic bottoms, then by degree, minimal polynomial and root.
pub(crate) fn order_key(b: &Bottom) -> (bool, usize, &[BigInt], usize) {
    let cyclotomic = matches!(b.kind, BottomKind::Cyclotomic(_));
    (cyclotomic, degree(b), &b.minpoly, root_index(b))
}

/// Whether `x` and `y` are the same number θ (the same minimal polynomial and root).
pub(crate) fn same_generator(x: &Bottom, y: &Bottom) -> bool {
    x.minpoly == y.minpoly && root_index(x) == root_index(y)
}

/// The bottoms recorded in `x` (empty unless `x` is a compositum's primitive element).
fn recorded(x: &Bottom) -> &[Subfield] {
    match &x.kind {
        BottomKind::Root { origin, .. } => origin.1.0.as_slice(),
        BottomKind::Cyclotomic(_) => &[],
    }
}

/// `θ_y` as a polynomial in `θ_x` when `ℚ(θ_y) ⊆ ℚ(θ_x)` is plain: the same generator, or
/// cyclotomic `θ_N` in `ℚ(θ_M)` with `N | M`.
fn direct_image(x: &Bottom, y: &Bottom) -> Option<Poly> {
    if same_generator(x, y) {
        return Some(Poly::x());
    }
    match (&x.kind, &y.kind) {
        (BottomKind::Cyclotomic(m), BottomKind::Cyclotomic(n)) if m % n == 0 => {
            let field = RealCyclotomic::shared(*m);
            embed_theta(*n, &field).map(|p| Poly::from_bigints(&p))
        }
        _ => None,
    }
}

/// `θ_y` as a polynomial in `θ_x` (degree below `deg θ_x`) when `x` is known to contain `y`:
/// directly, by their signatures (composita of real cyclotomic fields, the `abelian` module), or
/// through one of the bottoms recorded in `x`.
pub(crate) fn known_image(x: &Bottom, y: &Bottom) -> Option<Poly> {
    if let Some(p) = direct_image(x, y) {
        return Some(p);
    }
    // composita of real cyclotomic fields: by their signatures, the image from the parts
    if let Some(p) = super::abelian::known_image(x, y) {
        return Some(p);
    }
    let h = Poly::from_bigints(&x.minpoly);
    recorded(x).iter().find_map(|part| {
        direct_image(&part.bottom, y)
            .or_else(|| super::abelian::known_image(&part.bottom, y))
            .map(|p| compose_mod(&p, &part.image, &h))
    })
}

/// `p(q) mod h`, by Horner's rule reduced at every step.
pub(crate) fn compose_mod(p: &Poly, q: &Poly, h: &Poly) -> Poly {
    let mut acc = Poly::zero();
    for c in p.coeffs().iter().rev() {
        let next = &acc * q + Poly::constant(c.clone());
        acc = next.rem(h).unwrap_or_default();
    }
    acc
}

/// The subfields of the compositum ℚ(γ) (minimal polynomial `h`) of `x` and `y`, for
/// `θ_x = ax(γ)` and `θ_y = ay(γ)`: both, and what each of them records, re-expressed in γ.
pub(crate) fn of_compositum(x: &Bottom, ax: &Poly, y: &Bottom, ay: &Poly, h: &Poly) -> Subfields {
    let mut out: Vec<Subfield> = Vec::new();
    let mut push = |bottom: &Bottom, image: Poly| {
        if !out.iter().any(|s| same_generator(&s.bottom, bottom)) {
            out.push(Subfield {
                bottom: bottom.clone(),
                image,
            });
        }
    };
    for (b, image) in [(x, ax), (y, ay)] {
        push(b, image.clone());
        for part in recorded(b) {
            push(&part.bottom, compose_mod(&part.image, image, h));
        }
    }
    Subfields(Arc::new(out))
}

/// `θ_y` as a polynomial in `θ_x` when `ℚ(θ_y) ⊆ ℚ(θ_x)`, from their compositum ℚ(δ) (`h` the
/// minimal polynomial of δ, `θ_x = ax(δ)`, `θ_y = ay(δ)`): `None` unless `deg h` is `n`, the
/// degree of `θ_x`; then the powers of `θ_x` are a basis of ℚ(δ) and `θ_y` is solved for in
/// it, exactly.
///
/// # Errors
/// [`Error::Internal`] if the powers of `θ_x` turn out dependent (they cannot, for a field
/// generator of the same degree).
pub(crate) fn contained(n: usize, h: &Poly, ax: &Poly, ay: &Poly) -> Result<Option<Poly>> {
    if h.degree() != Some(n) {
        return Ok(None);
    }
    // column e: the coefficients of θ_x^e over 1, δ, …, δ^{n−1}; augmented by θ_y
    let mut cols: Vec<Vec<BigRational>> = Vec::with_capacity(n + 1);
    let mut pw = Poly::one();
    for _ in 0..n {
        cols.push((0..n).map(|i| pw.coeff(i)).collect());
        pw = pw.mul_mod(ax, h).unwrap_or_default();
    }
    cols.push((0..n).map(|i| ay.coeff(i)).collect());
    let mut rows: Vec<Vec<BigRational>> = (0..n)
        .map(|i| cols.iter().map(|col| col[i].clone()).collect())
        .collect();
    let solution = solve(&mut rows, n).ok_or_else(|| Error::Internal {
        what: format!("the powers of a root of {h} are not a basis of its own field"),
    })?;
    Ok(Some(Poly::from_coeffs(solution)))
}

/// The solution of the square system `rows` (`n` rows of `n` coefficients and the right-hand
/// side), by Gauss–Jordan elimination over ℚ; `None` when it is singular.
fn solve(rows: &mut [Vec<BigRational>], n: usize) -> Option<Vec<BigRational>> {
    for col in 0..n {
        let pivot = (col..n).find(|&r| !rows[r][col].is_zero())?;
        rows.swap(col, pivot);
        let inv = BigRational::one() / &rows[col][col];
        for v in &mut rows[col][col..] {
            *v *= &inv;
        }
        let pivot_row = rows[col].clone();
        for (r, row) in rows.iter_mut().enumerate() {
            if r == col || row[col].is_zero() {
                continue;
            }
            let f = row[col].clone();
            for (v, p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *v -= &f * p;
            }
        }
    }
    Some(rows.iter().map(|r| r[n].clone()).collect())
}

/// The numerators and common denominator of `p`'s first `d` coefficients.
pub(crate) fn int_image(p: &Poly, d: usize) -> (Vec<BigInt>, BigInt) {
    use num_integer::Integer as _;
    let coeffs: Vec<BigRational> = (0..d).map(|i| p.coeff(i)).collect();
    let l = coeffs.iter().fold(BigInt::one(), |l, c| l.lcm(c.denom()));
    let num = coeffs
        .iter()
        .map(|c| c.numer() * (&l / c.denom()))
        .collect();
    (num, l)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::poly::{RootInterval, compositum, real_root_intervals};
    use num_traits::Signed;

    fn bottom(poly: &[i64], index: usize) -> (Bottom, RootInterval) {
        let p = Poly::from_ints(poly);
        let iv = real_root_intervals(&p)[index].clone();
        let (_, ints) = p.primitive_ints();
        let b = Bottom {
            kind: BottomKind::Root {
                poly: p,
                index,
                origin: super::super::Origin::default(),
            },
            minpoly: ints,
            interval: (iv.lo.clone(), iv.hi.clone()),
        };
        (b, iv)
    }

    #[test]
    fn a_subfield_is_solved_for_in_the_big_field_and_a_non_subfield_is_not() {
        // √2 = (γ³ − 9γ)/2 in ℚ(γ), γ = √2 + √3 (the largest root of x⁴ − 10x² + 1)
        let (big, rb) = bottom(&[1, 0, -10, 0, 1], 3);
        let (s2, r2) = bottom(&[-2, 0, 1], 1);
        let h = Poly::from_bigints(&big.minpoly);
        let c = compositum(&h, &rb, &Poly::from_bigints(&s2.minpoly), &r2).unwrap();
        let p = contained(4, &c.poly, &c.alpha, &c.beta).unwrap().unwrap();
        assert_eq!(
            p,
            Poly::from_ints(&[0, -9, 0, 1]).scale(&BigRational::new(1.into(), 2.into()))
        );
        // and (p(γ))² = 2 exactly
        assert_eq!(
            compose_mod(&Poly::from_ints(&[0, 0, 1]), &p, &h),
            Poly::from_ints(&[2])
        );
        // ℚ(∛2) is not inside ℚ(√2 + √3)
        let (cr, rc) = bottom(&[-2, 0, 0, 1], 0);
        let c = compositum(&h, &rb, &Poly::from_bigints(&cr.minpoly), &rc).unwrap();
        assert_eq!(contained(4, &c.poly, &c.alpha, &c.beta).unwrap(), None);
    }

    #[test]
    fn cyclotomic_divisors_are_subfields() {
        let t = |m: u64| {
            let f = RealCyclotomic::shared(m);
            let top = real_root_intervals(&Poly::from_bigints(f.psi()))
                .last()
                .unwrap()
                .clone();
            Bottom {
                kind: BottomKind::Cyclotomic(m),
                minpoly: f.psi().clone(),
                interval: (top.lo, top.hi),
            }
        };
        let (t7, t14, t21) = (t(7), t(14), t(21));
        assert!(known_image(&t21, &t7).is_some());
        assert!(known_image(&t7, &t21).is_none());
        assert!(known_image(&t21, &t14).is_none());
        // θ_7 = θ_14² − 2
        assert_eq!(known_image(&t14, &t7), Some(Poly::from_ints(&[-2, 0, 1])));
        assert_eq!(known_image(&t7, &t7), Some(Poly::x()));
    }
    /// ρ³ = ρ + 1, σ³ = 4σ − 1 and θ_7: ℚ(θ_7, ρ) records both; ℚ(θ_7, ρ, σ) records all of
    /// them (and ℚ(θ_7, ρ)), each image a root of the part's minimal polynomial, the right one.
    #[test]
    fn a_compositum_records_its_parts_transitively() {
        use crate::scalar::real::Real;
        let bottom_of = |x: &Real| x.tower().unwrap().bottom().unwrap().clone();
        let rho = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
        let sigma = Real::root_of(&Poly::from_ints(&[1, -4, 0, 1]), 1).unwrap();
        let c7 = Real::cos_pi(2, 7).unwrap();
        let g = &c7 * &rho;
        let big = &g * &sigma;
        assert_eq!((g.degree(), big.degree()), (9, 27));
        let (bg, bbig) = (bottom_of(&g), bottom_of(&big));
        assert_eq!(recorded(&bg).len(), 2);
        let midpoint =
            |b: &Bottom| (&b.interval.0 + &b.interval.1) / BigRational::from_integer(2.into());
        let h = Poly::from_bigints(&bbig.minpoly);
        let gamma = crate::scalar::poly::refine(
            &h,
            &RootInterval::new(bbig.interval.0.clone(), bbig.interval.1.clone()),
            &BigRational::new(1.into(), BigInt::one() << 80u32),
        );
        for part in [&rho, &sigma, &c7, &g] {
            let b = bottom_of(part);
            let p = known_image(&bbig, &b).unwrap();
            let f = Poly::from_bigints(&b.minpoly);
            assert!(compose_mod(&f, &p, &h).is_zero());
            let (approx, want) = (p.eval(&gamma.lo), midpoint(&b));
            let err = (approx - want).abs() - (&b.interval.1 - &b.interval.0);
            assert!(err < BigRational::new(1.into(), BigInt::one() << 20u32));
        }
        assert!(known_image(&bg, &bottom_of(&sigma)).is_none());
    }
}

//! Arithmetic on numerator vectors over a tower's basis (integers only; the denominators are the
//! caller's business).
//!
//! Multiplication is recursive over the top generator g (g² = r):
//! (a₀ + a₁g)(b₀ + b₁g) = (a₀b₀ + a₁b₁·r) + (a₀b₁ + a₁b₀)g, with the Karatsuba form
//! a₀b₁ + a₁b₀ = (a₀ + a₁)(b₀ + b₁) − a₀b₀ − a₁b₁ above the lowest level; for a prime radicand
//! the product by r is a product by a machine word. At the bottom ℚ(θ) polynomials are
//! multiplied and reduced modulo the monic minimal polynomial of θ.

use super::{QuadKind, Tower};
use crate::scalar::poly::{Poly, zx_mul};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// Whether every entry is zero.
pub(crate) fn all_zero(v: &[BigInt]) -> bool {
    v.iter().all(Zero::is_zero)
}

/// `a + b` entry by entry.
fn add(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    a.iter().zip(b).map(|(x, y)| x + y).collect()
}

/// `a += b` entry by entry.
fn add_assign(a: &mut [BigInt], b: &[BigInt]) {
    for (x, y) in a.iter_mut().zip(b) {
        *x += y;
    }
}

/// `a -= b` entry by entry.
fn sub_assign(a: &mut [BigInt], b: &[BigInt]) {
    for (x, y) in a.iter_mut().zip(b) {
        *x -= y;
    }
}

impl Tower {
    /// The product of two numerator vectors of this tower.
    pub(crate) fn mul_vec(&self, a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
        self.mul_level(a, b, self.gens.len())
    }

    /// The product in the field made of the bottom and the first `k` generators (vectors of
    /// length `d·2^k`).
    pub(crate) fn mul_level(&self, a: &[BigInt], b: &[BigInt], k: usize) -> Vec<BigInt> {
        crate::budget::check("multiplying two values");
        if k == 0 {
            return self.mul_bottom(a, b);
        }
        let half = a.len() / 2;
        let (a0, a1) = a.split_at(half);
        let (b0, b1) = b.split_at(half);
        if half == 1 {
            // ℚ(√r) over ℚ: scalars, schoolbook (as fast as a dedicated quadratic type)
            let (x0, x1, y0, y1) = (&a0[0], &a1[0], &b0[0], &b1[0]);
            return match (x1.is_zero(), y1.is_zero()) {
                (true, true) => vec![x0 * y0, BigInt::zero()],
                (true, false) => vec![x0 * y0, x0 * y1],
                (false, true) => vec![x0 * y0, x1 * y0],
                (false, false) => {
                    let mut bd = x1 * y1;
                    match self.gens[k - 1].kind {
                        QuadKind::Prime(p) => bd *= p,
                        QuadKind::Nested => bd *= &self.gens[k - 1].radicand[0],
                    }
                    let mut hi = x0 * y1;
                    hi += x1 * y0;
                    bd += x0 * y0;
                    vec![bd, hi]
                }
            };
        }
        let (a1z, b1z) = (all_zero(a1), all_zero(b1));
        let mut out = Vec::with_capacity(2 * half);
        match (a1z, b1z) {
            (true, true) => {
                out = self.mul_level(a0, b0, k - 1);
                out.resize(2 * half, BigInt::zero());
            }
            (true, false) => {
                out.extend(self.mul_level(a0, b0, k - 1));
                out.extend(self.mul_level(a0, b1, k - 1));
            }
            (false, true) => {
                out.extend(self.mul_level(a0, b0, k - 1));
                out.extend(self.mul_level(a1, b0, k - 1));
            }
            (false, false) => {
                let (a0z, b0z) = (all_zero(a0), all_zero(b0));
                let bd = self.mul_level(a1, b1, k - 1);
                if a0z && b0z {
                    out = self.times_radicand(bd, k - 1);
                    out.resize(2 * half, BigInt::zero());
                    return out;
                }
                let ac = self.mul_level(a0, b0, k - 1);
                let mut hi = self.mul_level(&add(a0, a1), &add(b0, b1), k - 1);
                sub_assign(&mut hi, &ac);
                sub_assign(&mut hi, &bd);
                out = ac;
                add_assign(&mut out, &self.times_radicand(bd, k - 1));
                out.extend(hi);
            }
        }
        out
    }

    /// `x · r_k`, the radicand of generator `k`, in the field below it.
    fn times_radicand(&self, mut x: Vec<BigInt>, k: usize) -> Vec<BigInt> {
        match self.gens[k].kind {
            QuadKind::Prime(p) => {
                for c in &mut x {
                    *c *= p;
                }
                x
            }
            QuadKind::Nested => self.mul_level(&x, &self.gens[k].radicand, k),
        }
    }

    /// The product in the bottom ℚ or ℚ(θ): polynomial product reduced modulo the monic
    /// minimal polynomial.
    fn mul_bottom(&self, a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
        let Some(bottom) = &self.bottom else {
            return vec![&a[0] * &b[0]];
        };
        let d = self.bottom_degree;
        let mut t = zx_mul(a, b);
        reduce_mod_monic(&mut t, &bottom.minpoly);
        t.resize(d, BigInt::zero());
        t
    }

    /// An inverse up to an integer: `(v, e)` with `a·v = e`, `e ≠ 0`; `None` for `a = 0`.
    pub(crate) fn inv_vec(&self, a: &[BigInt]) -> Option<(Vec<BigInt>, BigInt)> {
        if all_zero(a) {
            return None;
        }
        self.inv_level(a, self.gens.len())
    }

    /// [`Self::inv_vec`] at level `k` (vectors of length `d·2^k`).
    pub(crate) fn inv_level_pub(&self, a: &[BigInt], k: usize) -> Option<(Vec<BigInt>, BigInt)> {
        if all_zero(a) {
            return None;
        }
        self.inv_level(a, k)
    }

    /// [`Self::inv_vec`] at level `k`: 1/(a₀ + a₁g) = (a₀ − a₁g)/(a₀² − a₁²r).
    fn inv_level(&self, a: &[BigInt], k: usize) -> Option<(Vec<BigInt>, BigInt)> {
        crate::budget::check("inverting a value");
        if k == 0 {
            return self.inv_bottom(a);
        }
        let half = a.len() / 2;
        let (a0, a1) = a.split_at(half);
        if all_zero(a1) {
            let (mut v, e) = self.inv_level(a0, k - 1)?;
            v.resize(2 * half, BigInt::zero());
            return Some((v, e));
        }
        // n = a₀² − a₁²·r, a non-zero element of the field below (r is not a square there)
        let mut n = self.mul_level(a0, a0, k - 1);
        let a1sq = self.mul_level(a1, a1, k - 1);
        sub_assign(&mut n, &self.times_radicand(a1sq, k - 1));
        let (w, e) = self.inv_level(&n, k - 1)?;
        let mut v = self.mul_level(a0, &w, k - 1);
        let hi = self.mul_level(a1, &w, k - 1);
        v.extend(hi.into_iter().map(|c| -c));
        Some((v, e))
    }

    /// The inverse in the bottom, by the extended Euclidean algorithm modulo the minimal
    /// polynomial.
    fn inv_bottom(&self, a: &[BigInt]) -> Option<(Vec<BigInt>, BigInt)> {
        crate::budget::check("inverting a value");
        let Some(bottom) = &self.bottom else {
            if a[0].is_zero() {
                return None;
            }
            return Some((vec![BigInt::one()], a[0].clone()));
        };
        let p = Poly::from_bigints(a);
        let f = Poly::from_bigints(&bottom.minpoly);
        let inv = p.inverse_mod(&f)?;
        let coeffs: Vec<BigRational> = (0..self.bottom_degree).map(|i| inv.coeff(i)).collect();
        let l = coeffs.iter().fold(BigInt::one(), |l, c| l.lcm(c.denom()));
        let v = coeffs
            .iter()
            .map(|c| c.numer() * (&l / c.denom()))
            .collect();
        Some((v, l))
    }
}

/// Reduces `t` (lowest degree first) modulo the monic polynomial `f` in place; afterwards the
/// entries from `deg f` on are zero.
pub(crate) fn reduce_mod_monic(t: &mut [BigInt], f: &[BigInt]) {
    crate::budget::check("reducing a product modulo a minimal polynomial");
    let d = f.len() - 1;
    for i in (d..t.len()).rev() {
        if t[i].is_zero() {
            continue;
        }
        let c = std::mem::take(&mut t[i]);
        for (j, fj) in f[..d].iter().enumerate() {
            if !fj.is_zero() {
                t[i - d + j] -= &c * fj;
            }
        }
    }
}

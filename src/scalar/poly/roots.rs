//! Real roots: isolation by Descartes' rule of signs with bisection (Vincent–Collins–Akritas),
//! refinement by bisection with exact integer sign evaluation, and root bounds.

use super::Poly;
use super::zpoly::{
    halve_var, negate_var, remove_content, scale_var_pow2, shift_one, sign_at_rational,
    variations_01,
};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;

/// A closed interval `[lo, hi]` with rational ends that isolates one real root of a polynomial.
///
/// Either `lo == hi` (the root is exactly `lo`, a rational root) or `lo < hi`, neither end is a
/// root, and the polynomial (square-free part) changes sign exactly once inside.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RootInterval {
    /// The lower end.
    pub lo: BigRational,
    /// The upper end.
    pub hi: BigRational,
}

impl RootInterval {
    /// The interval `[lo, hi]`.
    #[must_use]
    pub fn new(lo: BigRational, hi: BigRational) -> RootInterval {
        RootInterval { lo, hi }
    }

    /// The degenerate interval `[x, x]` of an exact root.
    #[must_use]
    pub fn exact(x: BigRational) -> RootInterval {
        RootInterval {
            lo: x.clone(),
            hi: x,
        }
    }

    /// Whether the root is known exactly (`lo == hi`).
    #[must_use]
    pub fn is_exact(&self) -> bool {
        self.lo == self.hi
    }

    /// The width `hi − lo`.
    #[must_use]
    pub fn width(&self) -> BigRational {
        &self.hi - &self.lo
    }

    /// The midpoint `(lo + hi)/2`.
    #[must_use]
    pub fn midpoint(&self) -> BigRational {
        (&self.lo + &self.hi) / BigRational::from_integer(BigInt::from(2))
    }

    /// Whether `lo ≤ x ≤ hi`.
    #[must_use]
    pub fn contains(&self, x: &BigRational) -> bool {
        &self.lo <= x && x <= &self.hi
    }
}

/// The primitive integer form of the square-free part (positive leading coefficient).
pub(crate) fn squarefree_ints(p: &Poly) -> Vec<BigInt> {
    p.squarefree_part().primitive_ints().1
}

/// The exact sign of `p(x)`.
#[must_use]
pub fn sign_at(p: &Poly, x: &BigRational) -> Ordering {
    let (c, ints) = p.primitive_ints();
    let s = sign_at_rational(&ints, x);
    if c.is_negative() { s.reverse() } else { s }
}

/// Cauchy's bound `1 + max |aᵢ/aₙ|`: every complex root `z` has `|z| < bound`. Constants (and
/// zero) give 1.
#[must_use]
#[cfg(test)]
pub fn cauchy_bound(p: &Poly) -> BigRational {
    let one = BigRational::one();
    let Some(n) = p.degree() else {
        return one;
    };
    let lc = p.c[n].abs();
    let m = p.c[..n]
        .iter()
        .map(|a| a.abs() / &lc)
        .max()
        .unwrap_or_else(BigRational::zero);
    one + m
}

/// An exponent `b` with every root of the integer polynomial `p` (`p(0)` may be 0) of modulus
/// `< 2ᵇ` (Fujiwara's bound, rounded up to a power of two using bit lengths).
pub(crate) fn root_bound_exponent(p: &[BigInt]) -> i64 {
    let n = p.len() - 1;
    let bn = p[n].bits() as i64;
    let mut e = i64::MIN;
    for i in 1..=n {
        let a = &p[n - i];
        if a.is_zero() {
            continue;
        }
        // |a/aₙ| < 2^{bits(a) − bits(aₙ) + 1}, so its i-th root is < 2^{ceil(that / i)}.
        let t = a.bits() as i64 - bn + 1;
        let ei = t.div_euclid(i as i64) + i64::from(t.rem_euclid(i as i64) != 0);
        e = e.max(ei);
    }
    if e == i64::MIN { 0 } else { e + 1 }
}

/// A depth after which every bisection node has width below the root separation bound, so
/// Descartes' count is exact (0 or 1); a safety bound, never reached in theory.
fn depth_cap(p: &[BigInt], b: i64) -> i64 {
    let n = p.len() as i64;
    let maxbits = p.iter().map(BigInt::bits).max().unwrap_or(0) as i64;
    let logn = 64 - (n as u64).leading_zeros() as i64;
    // log₂(1/sep) ≤ (n + 2)/2 · log₂ n + (n − 1) · log₂ ‖p‖₂ (Mahler).
    let sep = (n + 2) / 2 * logn + (n - 1) * (maxbits + logn);
    b.max(0) + sep + 8
}

/// Isolating intervals of the roots in (0, ∞) of the square-free integer polynomial `p`
/// (degree ≥ 1; `p(0)` may be 0), increasing. Interval ends are never roots of `p`.
fn positive_roots(p: &[BigInt]) -> Vec<RootInterval> {
    let n = p.len() - 1;
    let mut out = Vec::new();
    if p[1..].iter().all(Zero::is_zero) {
        return out;
    }
    let b = root_bound_exponent(p);
    // q(x) = p(2ᵇ x) up to a positive factor: its positive roots lie in (0, 1).
    let q = if b >= 0 {
        scale_var_pow2(p, b as u64)
    } else {
        let k = (-b) as u64;
        p.iter()
            .enumerate()
            .map(|(i, c)| c << (k * (n - i) as u64))
            .collect()
    };
    let cap = depth_cap(p, b);
    // Nodes (r, c, k): r(x) ∝ q((c + x)/2ᵏ), the interval (c/2ᵏ, (c+1)/2ᵏ). Depth-first, left
    // first, so output is increasing.
    let mut stack: Vec<(Vec<BigInt>, BigInt, i64)> = vec![(q, BigInt::zero(), 0)];
    let to_orig = |c: &BigInt, k: i64| -> BigRational {
        let e = b - k;
        if e >= 0 {
            BigRational::from_integer(c << (e as u64))
        } else {
            BigRational::new(c.clone(), BigInt::one() << ((-e) as u64))
        }
    };
    while let Some((r, c, k)) = stack.pop() {
        crate::budget::check("isolating the real roots of a polynomial");
        if r.is_empty() {
            // A marker for an exact root at a midpoint, ordered between the two halves.
            out.push(RootInterval::exact(to_orig(&c, -k)));
            continue;
        }
        let v = variations_01(&r);
        if v == 0 {
            continue;
        }
        let end_root = r[0].is_zero() || r.iter().sum::<BigInt>().is_zero();
        if v == 1 && !end_root {
            out.push(RootInterval::new(to_orig(&c, k), to_orig(&(&c + 1u32), k)));
            continue;
        }
        if k >= cap {
            debug_assert!(false, "root isolation passed the separation bound");
            continue;
        }
        let mut left = halve_var(&r);
        remove_content(&mut left);
        let mut right = left.clone();
        shift_one(&mut right);
        let c2: BigInt = &c << 1u32;
        if right[0].is_zero() {
            // The midpoint is a rational root: report it, ordered between the two halves.
            stack.push((right, &c2 + 1u32, k + 1));
            stack.push((Vec::new(), &c2 + 1u32, -(k + 1)));
        } else {
            stack.push((right, &c2 + 1u32, k + 1));
        }
        stack.push((left, c2, k + 1));
    }
    out
}

/// Isolating intervals of the distinct real roots of `p`, increasing.
///
/// The intervals are pairwise disjoint; each contains exactly one root. A rational root found
/// on the way is given exactly (`lo == hi`); other ends are never roots. The zero polynomial and
/// constants give an empty list. The square-free part is used, so multiple roots appear once.
#[must_use]
pub fn real_root_intervals(p: &Poly) -> Vec<RootInterval> {
    if p.is_constant() {
        return Vec::new();
    }
    let ints = squarefree_ints(p);
    isolate_ints(&ints)
}

/// [`real_root_intervals`] for a square-free primitive integer polynomial (degree ≥ 1).
pub(crate) fn isolate_ints(ints: &[BigInt]) -> Vec<RootInterval> {
    if ints.len() < 2 {
        return Vec::new();
    }
    let mut out: Vec<RootInterval> = positive_roots(&negate_var(ints))
        .into_iter()
        .rev()
        .map(|r| RootInterval::new(-r.hi, -r.lo))
        .collect();
    if ints[0].is_zero() {
        out.push(RootInterval::exact(BigRational::zero()));
    }
    out.extend(positive_roots(ints));
    separate(ints, &mut out);
    out
}

/// Makes consecutive intervals disjoint where they share an end (which is not a root): bisects
/// the two neighbours alternately until they come apart.
fn separate(p: &[BigInt], v: &mut [RootInterval]) {
    for i in 1..v.len() {
        let (a, b) = v.split_at_mut(i);
        let left = &mut a[i - 1];
        let right = &mut b[0];
        let mut turn = 0usize;
        // Each round halves one interval; both roots are at positive distance from the shared
        // end, so this ends; 2¹⁶ rounds is far beyond any separation bound met in practice.
        while left.hi == right.lo && turn < 1 << 16 {
            crate::budget::check("separating two real roots");
            if turn % 2 == 0 {
                *left = bisect_once(p, left);
            } else {
                *right = bisect_once(p, right);
            }
            turn += 1;
        }
    }
}

/// One bisection step of an isolating interval whose ends are not roots.
fn bisect_once(p: &[BigInt], iv: &RootInterval) -> RootInterval {
    if iv.is_exact() {
        return iv.clone();
    }
    let m = iv.midpoint();
    let sm = sign_at_rational(p, &m);
    if sm == Ordering::Equal {
        return RootInterval::exact(m);
    }
    if sm == sign_at_rational(p, &iv.lo) {
        RootInterval::new(m, iv.hi.clone())
    } else {
        RootInterval::new(iv.lo.clone(), m)
    }
}

/// The number of distinct real roots.
#[must_use]
#[cfg(test)]
pub fn count_real_roots(p: &Poly) -> usize {
    real_root_intervals(p).len()
}

/// Refines an isolating interval of a root of `p` until its width is at most `width`.
///
/// Bisection with exact signs (integer arithmetic on the primitive integer form of `p`); the
/// number of steps is `⌈log₂(w₀/width)⌉`. If a midpoint is the root, the exact interval is
/// returned. An interval that does not isolate a root (no sign change of the square-free part
/// of `p`), or a non-positive `width`, is returned unchanged.
#[must_use]
pub fn refine(p: &Poly, iv: &RootInterval, width: &BigRational) -> RootInterval {
    if iv.is_exact() || !width.is_positive() || iv.hi < iv.lo || p.is_constant() {
        return iv.clone();
    }
    let mut ints = p.primitive_ints().1;
    let mut sl = sign_at_rational(&ints, &iv.lo);
    let mut sh = sign_at_rational(&ints, &iv.hi);
    if sl == Ordering::Equal {
        return RootInterval::exact(iv.lo.clone());
    }
    if sh == Ordering::Equal {
        return RootInterval::exact(iv.hi.clone());
    }
    if sl == sh {
        ints = squarefree_ints(p);
        sl = sign_at_rational(&ints, &iv.lo);
        sh = sign_at_rational(&ints, &iv.hi);
        if sl == sh || sl == Ordering::Equal || sh == Ordering::Equal {
            return iv.clone();
        }
    }
    refine_ints(&ints, iv, sl, width)
}

/// Refinement of `iv` (sign `sl` at `lo`, opposite sign at `hi`, no root at the ends) to width
/// `≤ width`, by Newton steps checked with exact signs (quadratic convergence) and bisection
/// where a Newton step does not bracket the root.
///
/// Each round at least halves the width, so the number of rounds is at most
/// `⌈log₂(w₀/width)⌉`. A Newton round aims at width `w·2^(−g)`; `g` doubles after a success and
/// halves after a failure (which is followed by a bisection), as in Abbott's quadratic interval
/// refinement.
pub(crate) fn refine_ints(
    ints: &[BigInt],
    iv: &RootInterval,
    sl: Ordering,
    width: &BigRational,
) -> RootInterval {
    let mut lo = iv.lo.clone();
    let mut hi = iv.hi.clone();
    let rounds = halvings_needed(&(&hi - &lo), width);
    let deriv: Vec<BigInt> = ints
        .iter()
        .enumerate()
        .skip(1)
        .map(|(i, c)| c * BigInt::from(i))
        .collect();
    let two = BigRational::from_integer(BigInt::from(2));
    let mut gain: u64 = 4;
    for _ in 0..rounds {
        let w = &hi - &lo;
        if w <= *width {
            break;
        }
        match newton_bracket(ints, &deriv, &lo, &hi, &w, gain) {
            Bracket::Exact(x) => return RootInterval::exact(x),
            Bracket::Found(a, b) => {
                lo = a;
                hi = b;
                gain = (gain * 2).min(1 << 20);
                continue;
            }
            Bracket::Failed => gain = (gain / 2).max(2),
        }
        let m = (&lo + &hi) / &two;
        let s = sign_at_rational(ints, &m);
        if s == Ordering::Equal {
            return RootInterval::exact(m);
        }
        if s == sl {
            lo = m;
        } else {
            hi = m;
        }
    }
    RootInterval::new(lo, hi)
}

enum Bracket {
    Exact(BigRational),
    Found(BigRational, BigRational),
    Failed,
}

/// The homogenised value `Σ pᵢ aⁱ b^(n−i)` (`= bⁿ p(a/b)`, `n = len − 1`).
fn eval_homog(p: &[BigInt], a: &BigInt, b: &BigInt) -> BigInt {
    let Some((last, rest)) = p.split_last() else {
        return BigInt::zero();
    };
    let mut acc = last.clone();
    let mut bp = BigInt::one();
    for c in rest.iter().rev() {
        bp *= b;
        acc *= a;
        if !c.is_zero() {
            acc += c * &bp;
        }
    }
    acc
}

/// One Newton step from the midpoint, rounded to a dyadic grid of step `ε ≈ w·2^(−g−1)`, and
/// the bracket `[x − ε, x + ε] ∩ [lo, hi]` checked by exact signs.
fn newton_bracket(
    p: &[BigInt],
    dp: &[BigInt],
    lo: &BigRational,
    hi: &BigRational,
    w: &BigRational,
    gain: u64,
) -> Bracket {
    let m = (lo + hi) / BigRational::from_integer(BigInt::from(2));
    // Work at a dyadic midpoint with about as many bits as the interval needs.
    let e_w = w.numer().bits() as i64 - w.denom().bits() as i64 - 1; // 2^e_w ≤ w
    let e = gain as i64 + 1 - e_w; // ε = 2^(−e)
    let m = round_dyadic(&m, e + 2);
    // p(m)/p'(m) = P / (D·b) with the homogenised values P (degree n) and D (degree n − 1).
    let (ma, mb) = (m.numer(), m.denom());
    let d = eval_homog(dp, ma, mb);
    if d.is_zero() {
        return Bracket::Failed;
    }
    let v = eval_homog(p, ma, mb);
    if v.is_zero() {
        return Bracket::Exact(m);
    }
    // x = m − P/(D b) = (a D − P)/(D b), rounded to a multiple of 2^(−e).
    let x = {
        let mut num = ma * &d - v;
        let mut den = d * mb;
        if den.is_negative() {
            num = -num;
            den = -den;
        }
        if e >= 0 {
            num <<= e as u64;
        } else {
            den <<= (-e) as u64;
        }
        let r = (num * BigInt::from(2) + &den).div_floor(&(den * BigInt::from(2)));
        BigRational::new(r, BigInt::one()) * pow2(-e)
    };
    let eps = pow2(-e);
    let mut a = &x - &eps;
    let mut b = &x + &eps;
    if a < *lo {
        a = lo.clone();
    }
    if b > *hi {
        b = hi.clone();
    }
    if a >= b {
        return Bracket::Failed;
    }
    let sa = sign_at_rational(p, &a);
    if sa == Ordering::Equal {
        return Bracket::Exact(a);
    }
    let sb = sign_at_rational(p, &b);
    if sb == Ordering::Equal {
        return Bracket::Exact(b);
    }
    if sa != sb && (&b - &a) * BigRational::from_integer(BigInt::from(2)) <= *w {
        Bracket::Found(a, b)
    } else {
        Bracket::Failed
    }
}

/// `2ᵉ` as a rational.
fn pow2(e: i64) -> BigRational {
    if e >= 0 {
        BigRational::from_integer(BigInt::one() << (e as u64))
    } else {
        BigRational::new(BigInt::one(), BigInt::one() << ((-e) as u64))
    }
}

/// `x` rounded to the nearest multiple of `2^(−e)` (ties up).
fn round_dyadic(x: &BigRational, e: i64) -> BigRational {
    let scaled = x * pow2(e);
    let r = (scaled + BigRational::new(BigInt::one(), BigInt::from(2))).floor();
    r * pow2(-e)
}

/// The least `k ≥ 0` with `w / 2ᵏ ≤ width` (`width > 0`).
fn halvings_needed(w: &BigRational, width: &BigRational) -> u64 {
    if w <= width {
        return 0;
    }
    let ratio = w / width;
    // ratio ≤ 2^{bits(num) − bits(den) + 1}.
    let k = ratio.numer().bits() as i64 - ratio.denom().bits() as i64 + 1;
    let mut k = k.max(0) as u64;
    // Tighten: drop steps that are not needed (at most two).
    while k > 0 {
        let p = BigRational::from_integer(BigInt::one() << (k - 1));
        if ratio <= p {
            k -= 1;
        } else {
            break;
        }
    }
    k
}

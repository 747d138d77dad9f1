//! A value moved into the smallest field its tower can offer: [`Real::in_smallest_field`].
//!
//! Arithmetic keeps a value in the field its operands met in. A rotation by θ is built from
//! cos(θ/2) and sin(θ/2), so a point it moves is computed in ℚ(θ_M)(…) for the conductor M of
//! the half angle, while the point itself only needs cos θ and sin θ: a field of half the degree.
//! This module finds that smaller field.
//!
//! # How
//! 1. **Unused generators.** A quadratic generator that no coefficient of the value uses and
//!    no remaining generator's radicand uses is dropped (top down, so a radicand that uses a
//!    lower generator keeps it).
//! 2. **A smaller cyclotomic bottom.** For a bottom ℚ(θ_M), θ_M = 2cos(2π/M), the value is
//!    `Σ_m c_m·∏g^m` with *bottom-level coefficients* `c_m ∈ ℤ[θ_M]`; the generators' radicands
//!    split the same way. The divisors N of M for which every such coefficient lies in ℚ(θ_N)
//!    are closed under gcd (ℚ(ζ_a) ∩ ℚ(ζ_b) = ℚ(ζ_gcd(a,b))) and upwards, so the greedy descent
//!    that divides out one prime at a time while the coefficients stay inside reaches the
//!    smallest one. A conductor N ≡ 2 (mod 4) is written N/2 (the same field), as
//!    [`Real::cos_pi`] writes it.
//! 3. **Membership** y ∈ ℚ(θ_N) for y ∈ ℤ[θ_M]: θ_N = D_{M/N}(θ_M) (Dickson), so y ∈ ℚ(θ_N) ⇔
//!    y = Σ c_i θ_N^i, a linear system V c = y with V's columns θ_N^i mod Ψ_M (`Change`, built
//!    once per (M, N) and cached). ℤ[θ_N] is the ring of integers of ℚ(θ_N), so a solution is an
//!    integer vector. When n = m/q for a prime q | n, θ_n^i = D_q(θ_m)^i is monic of degree
//!    q·i < deg Ψ_m: V is in echelon form with unit pivots and the system is solved exactly
//!    by back substitution (a row no later column can change that is not zero ends it). The
//!    step 720 → 360 of a half angle is of this kind. Otherwise it is solved modulo word-size primes (a square subsystem picked per prime,
//!    the whole system checked: an inconsistency modulo one prime proves y is outside, which is
//!    how most candidates end, at the first prime), the solutions combined by the Chinese
//!    remainder theorem (`minpoly`'s `crt`) and lifted to symmetric residues, and a lift that a
//!    further prime leaves unchanged is **checked exactly** (V c = y over ℤ). So the answer
//!    never rests on a probability; past a size bound the search gives up and keeps the field.
//! 4. **Constructible results.** When the smallest N has φ(N) a power of two, ℚ(θ_N) is a
//!    field of radicals, and the library writes its values in radicals (`√3`, `√(2 + √2)`): the
//!    value is rebuilt from θ_N = 2cos(2π/N) as [`Real::cos_pi`] gives it and the square roots
//!    of the radicands, by the field operations, so a rational or a value of ℚ(√p) ends up
//!    exactly as [`Real::rational`] and [`Real::sqrt_of`] make it.
//!
//! The result is `==` to the input and stored in a tower of degree at most the input's;
//! whenever a step cannot be carried out (a limit, an unusual bottom), the value stays where it
//! was.

use super::minpoly::crt;
use super::{Bottom, BottomKind, QuadGen, QuadKind, Real, Repr, Tower};
use crate::scalar::Rational;
use crate::scalar::cyclotomic::{self, RealCyclotomic, embed_theta, factorize};
use crate::scalar::poly::{Zp, large_primes};
use num_bigint::{BigInt, Sign};
use num_traits::{One, Zero};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

#[cfg(test)]
mod tests;

impl Real {
    /// The same number, stored in the smallest field this version finds for it: quadratic
    /// generators the value does not use are dropped, and a cyclotomic bottom ℚ(2cos(2π/M)) is
    /// replaced by the smallest ℚ(2cos(2π/N)), N | M, that holds the value's coefficients
    /// (written in radicals when that field is constructible). A rational value becomes a
    /// plain rational, a value of ℚ(√p) the value [`Real::sqrt_of`] makes.
    ///
    /// The result is `==` to `self` and its [`Real::degree`] is at most `self`'s. The half
    /// angles of a rotation are the typical case: a point moved by a rotation by 23° is
    /// computed in ℚ(cos(π/360), √7) (degree 192) and lives in ℚ(cos(π/180), √7) (degree 96);
    /// the geometry applies this to the points, matrices and coordinates it returns
    /// ([`Ring::move_to_smallest_fields`](crate::Ring::move_to_smallest_fields)). An invalid
    /// value is returned as it is.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// // cos(π/9) computed from the half angle: 2cos²(π/18) − 1, in ℚ(cos(π/18)) of degree 6
    /// let c = Real::cos_pi(1, 18)?;
    /// let x = Real::from(2) * &c * &c - Real::from(1);
    /// assert_eq!(x.degree(), 6);
    /// let y = x.in_smallest_field();
    /// assert_eq!(y, x);
    /// assert_eq!(y.degree(), 3); // ℚ(cos(π/9))
    /// assert_eq!(y.field_description(), Real::cos_pi(1, 9)?.field_description());
    /// // 4cos²(π/12) − 2 = √3, moved out of ℚ(√2, √3) … into ℚ(√3)
    /// let c12 = Real::cos_pi(1, 12)?;
    /// let z = Real::from(4) * &c12 * &c12 - Real::from(2);
    /// assert_eq!(z.in_smallest_field().field_description(), "ℚ(√3)");
    /// // a rational becomes a plain rational
    /// let w = (Real::sqrt_of(2) + Real::sqrt_of(3)) - Real::sqrt_of(2) - Real::sqrt_of(3);
    /// assert_eq!(w.in_smallest_field().degree(), 1);
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn in_smallest_field(&self) -> Real {
        let Repr::Value { tower, num, den } = &self.repr else {
            return self.clone();
        };
        if tower.is_rationals() {
            return self.clone();
        }
        if num[1..].iter().all(Zero::is_zero) {
            return Real::from(Rational::new(num[0].clone(), den.clone()));
        }
        match smallest(tower, num, den) {
            Some(mut r) if r.check().is_ok() && r.degree() <= tower.degree() => {
                r.reduce();
                r
            }
            _ => self.clone(),
        }
    }
}

/// [`Real::in_smallest_field`] applied to every value (the override of
/// [`Ring::move_to_smallest_fields`](crate::Ring::move_to_smallest_fields)).
pub(super) fn move_to_smallest_fields(values: &mut [Real]) {
    for v in values {
        let moved = v.in_smallest_field();
        *v = moved;
    }
}

/// The value `num/den` of `tower` in a smaller field, or `None` when there is none (or it could
/// not be built).
fn smallest(tower: &Arc<Tower>, num: &[BigInt], den: &BigInt) -> Option<Real> {
    let mut parts = Parts {
        d: tower.bottom_degree(),
        gens: tower.generators().to_vec(),
        num: num.to_vec(),
    };
    let mut changed = parts.drop_unused();
    let mut bottom = tower.bottom().cloned();
    if let Some(Bottom {
        kind: BottomKind::Cyclotomic(m),
        ..
    }) = &bottom
    {
        let n = descend(*m, &mut parts);
        if n != *m {
            if cyclotomic::is_constructible(n) {
                let r = in_radicals(n, &parts, den)?;
                // the radicals may leave a generator unused (never a cyclotomic bottom)
                return Some(r.in_smallest_field());
            }
            bottom = Some(cyclotomic_bottom(n)?);
            changed = true;
        }
    }
    if !changed {
        return None;
    }
    let t = Tower::intern(bottom, parts.gens, "a value moved to a smaller field").ok()?;
    Some(Real::from_tower_coefficients(t, parts.num, den.clone()))
}

/// The bottom ℚ(θ_N), θ_N = 2cos(2π/N), as [`Real::cos_pi`] builds it.
fn cyclotomic_bottom(n: u64) -> Option<Bottom> {
    // Ψ_N alone: the table of cosines of ℚ(θ_N) is not needed here
    let psi = cyclotomic::psi(n);
    let interval = super::trig::theta_interval_of(n, &psi).ok()?;
    Some(Bottom {
        kind: BottomKind::Cyclotomic(n),
        minpoly: psi,
        interval,
    })
}

/// A value being moved: the bottom degree `d`, the generators and the numerators over the basis
/// `θ^e·∏g^m` (index `e + d·m`); the denominator does not change.
#[derive(Clone, Debug)]
struct Parts {
    d: usize,
    gens: Vec<QuadGen>,
    num: Vec<BigInt>,
}

/// Whether a bottom-level coefficient is a rational (zero included): it lies in every field.
fn is_constant(chunk: &[BigInt]) -> bool {
    chunk.iter().skip(1).all(Zero::is_zero)
}

impl Parts {
    /// Drops the generators that neither the value nor a kept generator's radicand uses;
    /// whether any was dropped.
    fn drop_unused(&mut self) -> bool {
        let k = self.gens.len();
        if k == 0 {
            return false;
        }
        let d = self.d;
        let uses = |v: &[BigInt]| -> usize {
            v.chunks(d)
                .enumerate()
                .filter(|(_, c)| c.iter().any(|x| !x.is_zero()))
                .fold(0, |acc, (m, _)| acc | m)
        };
        let mut needed = uses(&self.num);
        for i in (0..k).rev() {
            if needed >> i & 1 == 1 {
                needed |= uses(&self.gens[i].radicand);
            }
        }
        let keep: Vec<usize> = (0..k).filter(|i| needed >> i & 1 == 1).collect();
        if keep.len() == k {
            return false;
        }
        // a mask over the old generators to one over the kept ones
        let compress = |m: usize| -> usize {
            keep.iter()
                .enumerate()
                .filter(|&(_, &i)| m >> i & 1 == 1)
                .fold(0, |acc, (j, _)| acc | 1 << j)
        };
        let remap = |v: &[BigInt], levels: usize| -> Vec<BigInt> {
            let mut out = vec![BigInt::zero(); d << levels];
            // the chunks of dropped generators are zero (and would land on kept ones)
            for (m, c) in v.chunks(d).enumerate().filter(|(m, _)| m & !needed == 0) {
                let at = compress(m) * d;
                for (o, x) in out[at..].iter_mut().zip(c) {
                    o.clone_from(x);
                }
            }
            out
        };
        self.num = remap(&self.num, keep.len());
        self.gens = keep
            .iter()
            .enumerate()
            .map(|(j, &i)| QuadGen {
                kind: self.gens[i].kind,
                radicand: remap(&self.gens[i].radicand, j),
            })
            .collect();
        true
    }

    /// The same value over ℚ(θ_n) instead of ℚ(θ_m), when every bottom-level coefficient
    /// (of the value and of the radicands) lies in ℚ(θ_n).
    fn moved(&self, m: u64, n: u64) -> Option<Parts> {
        let change = change_of_basis(m, n)?;
        let (d, dn) = (self.d, change.dn);
        if change.dm != d {
            return None;
        }
        // every chunk that is not a rational, to be solved for
        let mut jobs: Vec<&[BigInt]> = Vec::new();
        let sources = std::iter::once(&self.num).chain(self.gens.iter().map(|g| &g.radicand));
        for v in sources {
            jobs.extend(v.chunks(d).filter(|c| !is_constant(c)));
        }
        let mut solved = change.solve_all(&jobs)?.into_iter();
        let mut rewrite = |v: &[BigInt]| -> Vec<BigInt> {
            let mut out = Vec::with_capacity(v.len() / d * dn);
            for c in v.chunks(d) {
                let start = out.len();
                if is_constant(c) {
                    out.push(c.first().cloned().unwrap_or_default());
                } else if let Some(s) = solved.next() {
                    out.extend(s);
                }
                out.resize(start + dn, BigInt::zero());
            }
            out
        };
        let num = rewrite(&self.num);
        let gens = self
            .gens
            .iter()
            .map(|g| QuadGen {
                kind: g.kind,
                radicand: rewrite(&g.radicand),
            })
            .collect();
        Some(Parts { d: dn, gens, num })
    }
}

/// `n` with the conductor written as [`Real::cos_pi`] writes it: N ≡ 2 (mod 4) as N/2 (the same
/// field ℚ(θ_N) = ℚ(θ_{N/2})).
fn normalized(n: u64) -> u64 {
    if n % 4 == 2 { n / 2 } else { n }
}

/// The smallest conductor N | m of a field ℚ(θ_N) holding every bottom-level coefficient of
/// `parts`, which is moved there (greedily: one prime divided out at a time).
fn descend(m: u64, parts: &mut Parts) -> u64 {
    let mut n = m;
    'search: loop {
        for (q, _) in factorize(n) {
            let candidate = normalized(n / q);
            if let Some(moved) = parts.moved(n, candidate) {
                *parts = moved;
                n = candidate;
                continue 'search;
            }
        }
        return n;
    }
}

/// The value of `parts` (over ℚ(θ_n), `n` constructible) divided by `den`, rebuilt in radicals
/// from θ_n = 2cos(2π/n) and the square roots of the radicands.
fn in_radicals(n: u64, parts: &Parts, den: &BigInt) -> Option<Real> {
    let theta = Real::cos_pi(2, i64::try_from(n).ok()?).ok()?;
    let theta = &theta + &theta;
    let mut powers = vec![Real::from(1)];
    for e in 1..parts.d {
        let next = &powers[e - 1] * &theta;
        powers.push(next);
    }
    // Σ_m (Σ_e c·θ^e)·∏ g^m over the first `levels` generators
    let value = |v: &[BigInt], roots: &[Real]| -> Real {
        let mut acc = Real::from(0);
        for (m, c) in v.chunks(parts.d).enumerate() {
            if c.iter().all(Zero::is_zero) {
                continue;
            }
            let mut term = Real::from(0);
            for (x, p) in c.iter().zip(&powers) {
                if !x.is_zero() {
                    term += Real::from(x.clone()) * p;
                }
            }
            for (i, g) in roots.iter().enumerate() {
                if m >> i & 1 == 1 {
                    term *= g;
                }
            }
            acc += term;
        }
        acc
    };
    let mut roots: Vec<Real> = Vec::with_capacity(parts.gens.len());
    for g in &parts.gens {
        let r = match g.kind {
            QuadKind::Prime(p) => Real::from(BigInt::from(p)),
            QuadKind::Nested => value(&g.radicand, &roots),
        };
        roots.push(r.sqrt().ok()?);
    }
    let x = value(&parts.num, &roots) * Real::from(Rational::new(BigInt::one(), den.clone()));
    x.check().ok()?;
    Some(x)
}

// ---------------------------------------------------------------- the change of basis

/// ℚ(θ_n) inside ℚ(θ_m): the columns θ_n^i (i < dn) over the power basis of θ_m, and the
/// solvers of `V c = y` modulo the word-size primes, built as they are needed.
struct Change {
    dm: usize,
    dn: usize,
    /// `columns[i]` = θ_n^i mod Ψ_m, `dm` integers.
    columns: Vec<Vec<BigInt>>,
    /// When V is in column echelon form with unit pivots (column i ends at row `echelon[i].0`
    /// with the entry ±1, `.1` says whether −1, the rows increasing): the system is solved
    /// exactly by back substitution, no primes needed. This is the case n = m/q for a prime
    /// q | n (then θ_n^i = D_q(θ_m)^i is monic of degree q·i < dm, no reduction mod Ψ_m).
    echelon: Option<Vec<(usize, bool)>>,
    /// The solver modulo the `i`-th of [`large_primes`] (`None`: V has a smaller rank there).
    solvers: Mutex<Vec<Option<Arc<Solver>>>>,
}

type ChangeCache = Mutex<HashMap<(u64, u64), Arc<Change>>>;

/// How many changes of basis are kept (past that the cache starts again).
const CACHED_CHANGES: usize = 256;

/// The change of basis from ℚ(θ_m) to its subfield ℚ(θ_n), cached per `(m, n)`; `None` when `n`
/// does not divide `m`.
fn change_of_basis(m: u64, n: u64) -> Option<Arc<Change>> {
    static CACHE: OnceLock<ChangeCache> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    let lock = || {
        cache
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    };
    if let Some(c) = lock().get(&(m, n)) {
        return Some(c.clone());
    }
    // built outside the lock; a concurrent duplicate is harmless
    let field = RealCyclotomic::shared(m);
    let psi = field.psi();
    let dm = field.degree();
    let dn = real_degree(n);
    let theta = embed_theta(n, &field)?;
    let mut columns: Vec<Vec<BigInt>> = Vec::with_capacity(dn);
    let mut power = vec![BigInt::one()];
    for _ in 0..dn {
        let mut column = power.clone();
        column.resize(dm, BigInt::zero());
        columns.push(column);
        power = cyclotomic::mul_mod(&power, &theta, psi);
    }
    let echelon = echelon_of(&columns);
    let change = Arc::new(Change {
        dm,
        dn,
        columns,
        echelon,
        solvers: Mutex::new(Vec::new()),
    });
    let mut map = lock();
    if map.len() >= CACHED_CHANGES {
        map.clear();
    }
    Some(map.entry((m, n)).or_insert(change).clone())
}

/// The pivots of `columns` when they form a column echelon form with unit pivots: column `i`
/// ends (its last non-zero entry) at a row above the end of column `i − 1`, with the entry ±1.
fn echelon_of(columns: &[Vec<BigInt>]) -> Option<Vec<(usize, bool)>> {
    let mut pivots: Vec<(usize, bool)> = Vec::with_capacity(columns.len());
    for col in columns {
        let row = col.iter().rposition(|x| !x.is_zero())?;
        if pivots.last().is_some_and(|&(r, _)| r >= row) {
            return None;
        }
        let negative = if col[row].is_one() {
            false
        } else if (-&col[row]).is_one() {
            true
        } else {
            return None;
        };
        pivots.push((row, negative));
    }
    Some(pivots)
}

/// The degree φ(n)/2 of ℚ(θ_n) (1 for n ≤ 2).
fn real_degree(n: u64) -> usize {
    usize::try_from(cyclotomic::totient(n) / 2)
        .unwrap_or(usize::MAX)
        .max(1)
}

/// `V c ≡ y (mod p)`: the rows `rows` of V form an invertible square matrix with inverse
/// `inverse` (row-major, dn × dn); `matrix` is all of V mod p (row-major, dm × dn).
struct Solver {
    zp: Zp,
    rows: Vec<usize>,
    inverse: Vec<u64>,
    matrix: Vec<u32>,
}

/// `x mod p` from the 64-bit digits, without a big division.
fn residue(x: &BigInt, p: u64) -> u64 {
    let p128 = u128::from(p);
    let r = x
        .magnitude()
        .iter_u64_digits()
        .rev()
        .fold(0u128, |r, digit| ((r << 64) | u128::from(digit)) % p128) as u64;
    if x.sign() == Sign::Minus && r != 0 {
        p - r
    } else {
        r
    }
}

impl Solver {
    /// The solver of `V c = y` modulo `p`, or `None` when V mod p has rank below dn.
    fn new(change: &Change, p: u64) -> Option<Solver> {
        let (dm, dn) = (change.dm, change.dn);
        let zp = Zp { p };
        let mut matrix = vec![0u32; dm * dn];
        for (i, col) in change.columns.iter().enumerate() {
            for (r, x) in col.iter().enumerate() {
                matrix[r * dn + i] = residue(x, p) as u32;
            }
        }
        let at = |r: usize, i: usize| u64::from(matrix[r * dn + i]);
        // the pivot rows: Gaussian elimination on the columns (Vᵀ, dn rows of length dm)
        let mut t: Vec<Vec<u64>> = (0..dn)
            .map(|i| (0..dm).map(|r| at(r, i)).collect())
            .collect();
        let mut rows = Vec::with_capacity(dn);
        for i in 0..dn {
            let pivot = (0..dm).find(|&r| t[i][r] != 0)?;
            let inv = zp.inv(t[i][pivot]);
            let (head, tail) = t.split_at_mut(i + 1);
            let row = &mut head[i];
            for x in row.iter_mut() {
                *x = zp.mul(*x, inv);
            }
            for other in tail.iter_mut() {
                let f = other[pivot];
                if f != 0 {
                    for (o, x) in other.iter_mut().zip(row.iter()) {
                        *o = zp.sub(*o, zp.mul(f, *x));
                    }
                }
            }
            rows.push(pivot);
        }
        // the inverse of the square matrix of those rows, by Gauss–Jordan
        let mut a: Vec<Vec<u64>> = rows
            .iter()
            .map(|&r| {
                let mut v: Vec<u64> = (0..dn).map(|i| at(r, i)).collect();
                v.resize(2 * dn, 0);
                v
            })
            .collect();
        for (j, row) in a.iter_mut().enumerate() {
            row[dn + j] = 1;
        }
        for col in 0..dn {
            let pivot = (col..dn).find(|&j| a[j][col] != 0)?;
            a.swap(col, pivot);
            let inv = zp.inv(a[col][col]);
            for x in a[col].iter_mut() {
                *x = zp.mul(*x, inv);
            }
            let pivot_row = a[col].clone();
            for (j, row) in a.iter_mut().enumerate() {
                let f = row[col];
                if j != col && f != 0 {
                    for (o, x) in row.iter_mut().zip(&pivot_row) {
                        *o = zp.sub(*o, zp.mul(f, *x));
                    }
                }
            }
        }
        let inverse = a.into_iter().flat_map(|row| row[dn..].to_vec()).collect();
        Some(Solver {
            zp,
            rows,
            inverse,
            matrix,
        })
    }

    /// The solution `c` of `V c ≡ y (mod p)`, or `None` when there is none (then y is not in
    /// the subfield: a solution over ℤ would reduce to one).
    fn solve(&self, y: &[u64]) -> Option<Vec<u64>> {
        let dn = self.rows.len();
        let p = u128::from(self.zp.p);
        let c: Vec<u64> = (0..dn)
            .map(|i| {
                let row = &self.inverse[i * dn..(i + 1) * dn];
                let s: u128 = row
                    .iter()
                    .zip(&self.rows)
                    .map(|(&w, &r)| u128::from(w) * u128::from(y[r]))
                    .sum();
                (s % p) as u64
            })
            .collect();
        let consistent = y.iter().enumerate().all(|(r, &yr)| {
            let row = &self.matrix[r * dn..(r + 1) * dn];
            let s: u128 = row
                .iter()
                .zip(&c)
                .map(|(&v, &x)| u128::from(v) * u128::from(x))
                .sum();
            (s % p) as u64 == yr
        });
        consistent.then_some(c)
    }
}

impl Change {
    /// The solver modulo the `index`-th prime `p` of [`large_primes`], built on first use.
    fn solver(&self, index: usize, p: u64) -> Option<Arc<Solver>> {
        let mut solvers = self
            .solvers
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(s) = solvers.get(index) {
            return s.clone();
        }
        // the primes are asked for in order; fill any gap as unusable
        while solvers.len() < index {
            solvers.push(None);
        }
        let s = Solver::new(self, p).map(Arc::new);
        solvers.push(s.clone());
        s
    }

    /// The exact solution of `V c = y` for V in echelon form (`pivots`), from the last column
    /// down; `None` as soon as a row that no later column can change is not zero.
    fn back_substitute(&self, pivots: &[(usize, bool)], y: &[BigInt]) -> Option<Vec<BigInt>> {
        let mut rest = y.to_vec();
        let mut c = vec![BigInt::zero(); self.dn];
        let mut top = self.dm; // the rows from `top` on are already zero
        for (i, &(row, negative)) in pivots.iter().enumerate().rev() {
            if rest[row + 1..top].iter().any(|x| !x.is_zero()) {
                return None;
            }
            let x = std::mem::take(&mut rest[row]);
            let x = if negative { -x } else { x };
            if !x.is_zero() {
                for (r, v) in rest[..row].iter_mut().zip(&self.columns[i]) {
                    if !v.is_zero() {
                        *r -= &x * v;
                    }
                }
            }
            c[i] = x;
            top = row;
        }
        rest[..top].iter().all(Zero::is_zero).then_some(c)
    }

    /// Whether `Σ c_i·θ_n^i = y` exactly.
    fn holds(&self, c: &[BigInt], y: &[BigInt]) -> bool {
        (0..self.dm).all(|r| {
            let s: BigInt = c
                .iter()
                .zip(&self.columns)
                .filter(|(x, col)| !x.is_zero() && !col[r].is_zero())
                .map(|(x, col)| x * &col[r])
                .sum();
            s == y[r]
        })
    }

    /// The integer solutions `c` of `V c = y` for every `y` of `ys` (elements of ℤ[θ_m]), or
    /// `None` as soon as one has none (one is outside ℚ(θ_n)), or when the solutions would pass
    /// a size bound (then the search keeps the bigger field).
    fn solve_all(&self, ys: &[&[BigInt]]) -> Option<Vec<Vec<BigInt>>> {
        if let Some(pivots) = &self.echelon {
            return ys.iter().map(|y| self.back_substitute(pivots, y)).collect();
        }
        self.solve_modular(ys)
    }

    /// [`Change::solve_all`] modulo word-size primes: each solution by the Chinese remainder
    /// theorem, lifted to symmetric residues, and checked exactly once a further prime leaves
    /// it unchanged.
    fn solve_modular(&self, ys: &[&[BigInt]]) -> Option<Vec<Vec<BigInt>>> {
        let dn = self.dn;
        let bits = ys
            .iter()
            .flat_map(|y| y.iter())
            .map(BigInt::bits)
            .max()
            .unwrap_or(0);
        let bound = bits.saturating_mul(2).saturating_add(2048);
        let mut modulus = BigInt::one();
        let mut residues = vec![vec![BigInt::zero(); dn]; ys.len()];
        let mut previous: Vec<Option<Vec<BigInt>>> = vec![None; ys.len()];
        let mut done: Vec<Option<Vec<BigInt>>> = vec![None; ys.len()];
        let mut y_mod = vec![0u64; self.dm];
        for (index, p) in large_primes().enumerate() {
            let Some(solver) = self.solver(index, p) else {
                continue;
            };
            let zp = solver.zp;
            // every job first modulo this prime: one outside ends the search at once
            for (j, y) in ys.iter().enumerate() {
                if done[j].is_some() {
                    continue;
                }
                for (o, x) in y_mod.iter_mut().zip(y.iter()) {
                    *o = residue(x, p);
                }
                let c = solver.solve(&y_mod)?;
                crt(&mut residues[j], &modulus, &c, zp);
            }
            modulus *= p;
            let half = &modulus >> 1u32;
            for (j, y) in ys.iter().enumerate() {
                if done[j].is_some() {
                    continue;
                }
                let lifted: Vec<BigInt> = residues[j]
                    .iter()
                    .map(|v| if v > &half { v - &modulus } else { v.clone() })
                    .collect();
                if previous[j].as_ref() == Some(&lifted) && self.holds(&lifted, y) {
                    done[j] = Some(lifted);
                } else {
                    previous[j] = Some(lifted);
                }
            }
            if done.iter().all(Option::is_some) {
                return done.into_iter().collect();
            }
            if modulus.bits() > bound {
                return None;
            }
        }
        None
    }
}

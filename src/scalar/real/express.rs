//! A value written in the user's angles: the polynomial of lowest degree in cos and sin of
//! given angles (times square roots of primes) that equals it, found by exact linear algebra
//! over the value's field.
//!
//! # How
//! The value `x` lies in a field `K` of degree `n` (its tower). Each angle `a` the caller names
//! contributes the generators cos a and sin a that lie in `K` (embedded into `K`'s basis
//! through the compositum machinery; a generator outside `K` cannot occur in a representation
//! of `x` over `K` and is left out), and the square roots √p of the primes `p` of `K`'s own
//! square-root generators, and of the primes up to 13 whose roots `K` contains, make the
//! coefficients' surds. The monomials — ∏ cos^{e_i} a_i · sin^{f_i} a_i (f_i ≤ 1 when both are
//! generators, because sin² = 1 − cos²) times a product of distinct surds — are ordered by
//! their total degree in cos and sin, then surd-free first, then by exponents; every monomial
//! is an integer coordinate vector over `K`'s basis (`Tower::mul_vec`).
//!
//! Modulo a word-size prime the monomials are added one at a time to an echelon form, and a
//! monomial that is a combination of earlier ones is skipped; after each degree, `x` is
//! reduced. When it reduces to zero, `x` is a combination of the monomials kept, and that
//! combination is unique (they are independent), so it is the representation of least degree
//! with the earliest monomials: the same value in the same field always gets the same one.
//! The rational coefficients come from the residues of further primes by the Chinese
//! remainder theorem and rational reconstruction, and the result is **verified exactly**
//! (`Σ c_j m_j = x` in `K`): the answer never rests on a probability. A prime for which a
//! kept monomial becomes dependent is skipped.

use super::abelian;
use super::minpoly::{crt, rational_reconstruction};
use super::union::union;
use super::{QuadKind, Real, Tower};
use crate::scalar::poly::{Zp, large_primes};
use crate::scalar::{Rational, Trig};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use std::collections::HashMap;
use std::sync::Arc;

/// The highest total degree in cos and sin that [`Real::in_angles`] tries.
pub const MAX_ANGLE_DEGREE: u32 = 12;

/// The most surd primes (√p) that coefficients may combine; the first ones are the field's
/// own square-root generators.
const MAX_SURD_PRIMES: usize = 4;

/// Small primes whose roots are offered as surds when the field contains them (√2, √3, √5 lie
/// in many real cyclotomic fields).
const SMALL_PRIMES: [u64; 6] = [2, 3, 5, 7, 11, 13];

/// One power of an angle's cosine and sine in an [`AngleTerm`]: cos^`cos`(a)·sin^`sin`(a) for
/// the angle at index `angle` of the list given to [`Real::in_angles`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AnglePower {
    /// The angle's index in the list given.
    pub angle: usize,
    /// The exponent of its cosine.
    pub cos: u32,
    /// The exponent of its sine.
    pub sin: u32,
}

/// One term of a value written in angles: `coefficient · √surd · ∏ powers`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AngleTerm {
    /// The rational coefficient (never zero).
    pub coefficient: Rational,
    /// The square-free surd √`surd` (1: none).
    pub surd: u64,
    /// The angles' powers, by angle index (none: a constant term).
    pub powers: Vec<AnglePower>,
}

impl AngleTerm {
    /// The term's total degree in cos and sin.
    #[must_use]
    pub fn degree(&self) -> u32 {
        self.powers.iter().map(|p| p.cos + p.sin).sum()
    }
}

/// An exact coordinate vector over a tower's basis: `num / den`.
#[derive(Clone)]
struct Coords {
    num: Vec<BigInt>,
    den: BigInt,
}

/// `x`'s coordinates over `k`'s basis, when `x` lies in `k` (its field is `k` or a subfield
/// the compositum machinery embeds into `k`); `None` otherwise or for an invalid value.
fn coordinates_in(x: &Real, k: &Arc<Tower>) -> Option<Coords> {
    let tx = x.tower()?;
    let (num, den) = x.coefficients()?;
    let n = k.degree();
    if Arc::ptr_eq(tx, k) {
        return Some(Coords {
            num: num.to_vec(),
            den: den.clone(),
        });
    }
    if tx.is_rationals() {
        let mut v = vec![BigInt::zero(); n];
        v[0] = num.first().cloned().unwrap_or_default();
        return Some(Coords {
            num: v,
            den: den.clone(),
        });
    }
    // a subfield's degree divides the field's; two cyclotomic bottoms nest by their conductors
    if n % tx.degree() != 0 {
        return None;
    }
    // a bottom generator lies in no tower of radicals over ℚ (a cyclotomic bottom is used only
    // where the cosine has no radical form, a user's root only where it is no radical), and
    // ℚ(θ_m) lies in ℚ(θ_M) only for m | M: decided here, before any compositum is built
    // nested radicals over a number field's bottom would be found only by factoring (Trager):
    // a constructible cosine is not written in the angles of a field that has a bottom
    let nested = tx.generators().iter().any(|g| g.kind == QuadKind::Nested);
    let cyclotomic_apart = |a: &super::Bottom, b: &super::Bottom| match (&a.kind, &b.kind) {
        (super::BottomKind::Cyclotomic(m), super::BottomKind::Cyclotomic(big)) => big % m != 0,
        _ => false,
    };
    // two abelian bottoms: when their compositum is larger than `k`'s bottom, the value is
    // not written over `k` (an abelian value could lie in `k` only through a radical of
    // `k`'s, which a printer need not find: building that compositum means deciding square
    // roots over a bottom of high degree)
    let abelian_apart = |a: &super::Bottom, b: &super::Bottom| match (
        abelian::signature(&a.kind),
        abelian::signature(&b.kind),
    ) {
        (Some(sa), Some(sb)) => abelian::degree(&abelian::merge(&sa, &sb)) != abelian::degree(&sb),
        _ => false,
    };
    match (tx.bottom(), k.bottom()) {
        (Some(_), None) => return None,
        (None, Some(_)) if nested => return None,
        (Some(a), Some(b)) if cyclotomic_apart(a, b) || abelian_apart(a, b) => return None,
        _ => {}
    }
    // the field `k` exists, so embedding a subfield into it never passes the limits that made
    // it; a field that is no subfield is refused as soon as it would grow past `k`'s degree
    let current = super::Limits::current();
    let limits = super::Limits {
        max_degree: n,
        ..current
    };
    let u = super::Limits::with(limits, || union(tx, k)).ok()?;
    if !Arc::ptr_eq(&u.tower, k) {
        return None;
    }
    let (num, den) = u.left.apply(num, den, n);
    Some(Coords { num, den })
}

/// The generators of the representation in one field: cos and sin of the angles that have one
/// in it, and the surds.
struct Generators {
    /// Per angle that has a generator in `K`: its index in the caller's list, and (cos, sin)
    /// over `K`, each when it lies in `K`.
    trig: Vec<(usize, Option<Coords>, Option<Coords>)>,
    /// The surd primes and their roots over `K`.
    surds: Vec<(u64, Coords)>,
}

impl Generators {
    fn new(k: &Arc<Tower>, angles: &[(i64, i64)]) -> Generators {
        let mut seen: Vec<(i128, i128)> = Vec::new();
        let mut trig = Vec::new();
        for (index, &(p, q)) in angles.iter().enumerate() {
            let Some(key) = turn(p, q) else { continue };
            if seen.contains(&key) {
                continue;
            }
            seen.push(key);
            let (c, s) = trig_pair(k, p, q);
            if c.is_some() || s.is_some() {
                trig.push((index, c, s));
            }
        }
        let mut primes: Vec<u64> = k
            .generators()
            .iter()
            .filter_map(|g| match g.kind {
                QuadKind::Prime(p) => Some(p),
                QuadKind::Nested => None,
            })
            .collect();
        for p in SMALL_PRIMES {
            if primes.len() >= MAX_SURD_PRIMES {
                break;
            }
            if !primes.contains(&p) {
                primes.push(p);
            }
        }
        let surds = primes
            .into_iter()
            .filter_map(|p| {
                let root = Real::sqrt_of(i64::try_from(p).ok()?);
                coordinates_in(&root, k).map(|c| (p, c))
            })
            .take(MAX_SURD_PRIMES)
            .collect();
        Generators { trig, surds }
    }
}

/// pπ/q as a reduced fraction of a turn in `[0, 1)`, `None` for q = 0.
fn turn(p: i64, q: i64) -> Option<(i128, i128)> {
    if q == 0 {
        return None;
    }
    let (mut num, mut den) = (i128::from(p), 2 * i128::from(q));
    if den < 0 {
        (num, den) = (-num, -den);
    }
    let g = num.gcd(&den).max(1);
    Some(((num / g).rem_euclid(den / g), den / g))
}

/// cos and sin of pπ/q over `K`, each when it lies in `K` and is irrational (a rational
/// value is a coefficient, not a generator).
fn trig_pair(k: &Arc<Tower>, p: i64, q: i64) -> (Option<Coords>, Option<Coords>) {
    let Ok((c, s)) = Real::try_cos_sin_pi(p, q) else {
        return (None, None);
    };
    let irrational = |x: &Real| x.tower().is_some_and(|t| !t.is_rationals());
    let of = |x: &Real| {
        if irrational(x) {
            coordinates_in(x, k)
        } else {
            None
        }
    };
    (of(&c), of(&s))
}

/// A monomial: per angle (cos exponent, sin exponent), and a mask over the surds.
#[derive(Clone, PartialEq, Eq, Hash)]
struct Monomial {
    exps: Vec<(u32, u32)>,
    surds: usize,
}

/// The trigonometric exponent vectors of total degree `d`, in order: by angle, cos before sin.
fn exponent_vectors(gens: &Generators, d: u32) -> Vec<Vec<(u32, u32)>> {
    fn go(
        gens: &Generators,
        i: usize,
        left: u32,
        cur: &mut Vec<(u32, u32)>,
        out: &mut Vec<Vec<(u32, u32)>>,
    ) {
        if i == gens.trig.len() {
            if left == 0 {
                out.push(cur.clone());
            }
            return;
        }
        let (_, c, s) = &gens.trig[i];
        // with both generators sin's exponent is at most 1 (sin² = 1 − cos²)
        let max_sin = match (c.is_some(), s.is_some()) {
            (_, false) => 0,
            (true, true) => 1.min(left),
            (false, true) => left,
        };
        // the higher powers of this angle first, so that cos a comes before cos b
        for total in (0..=left).rev() {
            for sin in 0..=max_sin.min(total) {
                let cos = total - sin;
                if cos > 0 && c.is_none() {
                    continue;
                }
                cur.push((cos, sin));
                go(gens, i + 1, left - total, cur, out);
                cur.pop();
            }
        }
    }
    let mut out = Vec::new();
    go(gens, 0, d, &mut Vec::new(), &mut out);
    out
}

/// The monomials' exact coordinates, computed once each (a monomial is a smaller one times
/// one generator).
struct Values {
    tower: Arc<Tower>,
    gens: Generators,
    cache: HashMap<Monomial, Coords>,
}

impl Values {
    fn one(&self) -> Coords {
        let mut num = vec![BigInt::zero(); self.tower.degree()];
        num[0] = BigInt::one();
        Coords {
            num,
            den: BigInt::one(),
        }
    }

    fn times(&self, a: &Coords, b: &Coords) -> Coords {
        Coords {
            num: self.tower.mul_vec(&a.num, &b.num),
            den: &a.den * &b.den,
        }
    }

    fn get(&mut self, m: &Monomial) -> Option<Coords> {
        if let Some(c) = self.cache.get(m) {
            return Some(c.clone());
        }
        // peel one factor: the last surd, else the last non-zero exponent (sin before cos)
        let value = if m.surds != 0 {
            let top = usize::BITS - 1 - m.surds.leading_zeros();
            let smaller = Monomial {
                exps: m.exps.clone(),
                surds: m.surds & !(1 << top),
            };
            let rest = self.get(&smaller)?;
            let root = self.gens.surds.get(top as usize)?.1.clone();
            self.times(&rest, &root)
        } else if let Some(i) = m.exps.iter().rposition(|&(c, s)| c + s > 0) {
            let mut exps = m.exps.clone();
            let (_, cos, sin) = &self.gens.trig[i];
            let factor = if exps[i].1 > 0 {
                exps[i].1 -= 1;
                sin.clone()?
            } else {
                exps[i].0 -= 1;
                cos.clone()?
            };
            let rest = self.get(&Monomial { exps, surds: 0 })?;
            self.times(&rest, &factor)
        } else {
            self.one()
        };
        self.cache.insert(m.clone(), value.clone());
        Some(value)
    }
}

/// `v mod p` of exact coordinates (`None` when p divides the denominator).
fn residues(zp: Zp, c: &Coords) -> Option<Vec<u64>> {
    let d = zp.reduce(&c.den);
    if d == 0 {
        return None;
    }
    let dinv = zp.inv(d);
    Some(c.num.iter().map(|x| zp.mul(zp.reduce(x), dinv)).collect())
}

/// An echelon form modulo `p` over the columns kept so far.
struct Echelon {
    zp: Zp,
    /// (row with a 1 at `pivot`, the combination of kept columns it equals, pivot)
    rows: Vec<(Vec<u64>, Vec<u64>, usize)>,
}

impl Echelon {
    fn new(zp: Zp) -> Echelon {
        Echelon {
            zp,
            rows: Vec::new(),
        }
    }

    /// Reduces `v` by the rows; returns the residual and the combination subtracted.
    fn reduce(&self, mut v: Vec<u64>) -> (Vec<u64>, Vec<u64>) {
        let zp = self.zp;
        let mut comb = vec![0u64; self.rows.len()];
        for (rv, rc, pivot) in &self.rows {
            let f = v[*pivot];
            if f == 0 {
                continue;
            }
            for (x, y) in v.iter_mut().zip(rv) {
                if *y != 0 {
                    *x = zp.sub(*x, zp.mul(f, *y));
                }
            }
            for (x, y) in comb.iter_mut().zip(rc) {
                if *y != 0 {
                    *x = (*x + zp.mul(f, *y)) % zp.p;
                }
            }
        }
        (v, comb)
    }

    /// Adds column `v` (the next kept column) if it is independent; whether it was.
    fn push(&mut self, v: Vec<u64>) -> bool {
        let zp = self.zp;
        let k = self.rows.len();
        let (mut v, comb) = self.reduce(v);
        let Some(pivot) = v.iter().position(|&x| x != 0) else {
            return false;
        };
        // v_reduced = column_k − Σ comb_j·(kept columns)
        let mut c: Vec<u64> = comb.iter().map(|&x| zp.sub(0, x)).collect();
        c.push(1);
        let inv = zp.inv(v[pivot]);
        for x in v.iter_mut().chain(c.iter_mut()) {
            *x = zp.mul(*x, inv);
        }
        for (_, rc, _) in &mut self.rows {
            rc.resize(k + 1, 0);
        }
        self.rows.push((v, c, pivot));
        true
    }

    /// The coefficients over the kept columns of `x`, if it lies in their span.
    fn solve(&self, x: Vec<u64>) -> Option<Vec<u64>> {
        let (residual, comb) = self.reduce(x);
        residual.iter().all(|&r| r == 0).then_some(comb)
    }
}

/// What one field's values are written on: its generators, the monomials kept so far (in
/// order, each independent of those before it modulo `zp`) and their echelon form; built
/// weight by weight as values need it and shared by every value of the field.
struct FieldBasis {
    values: Values,
    zp: Zp,
    echelon: Echelon,
    kept: Vec<Monomial>,
    /// The trigonometric exponent vectors by total degree, as far as they were needed.
    trig_by_degree: Vec<Vec<Vec<(u32, u32)>>>,
    /// The next weight to add.
    next_weight: u32,
}

impl FieldBasis {
    fn new(k: &Arc<Tower>, angles: &[(i64, i64)]) -> FieldBasis {
        let gens = Generators::new(k, angles);
        FieldBasis {
            values: Values {
                tower: k.clone(),
                gens,
                cache: HashMap::new(),
            },
            zp: Zp { p: FIRST_PRIME },
            echelon: Echelon::new(Zp { p: FIRST_PRIME }),
            kept: Vec::new(),
            trig_by_degree: Vec::new(),
            next_weight: 0,
        }
    }

    fn max_weight(&self) -> u32 {
        MAX_ANGLE_DEGREE + self.values.gens.surds.len() as u32
    }

    /// Adds the monomials of the next weight (weight = total degree in cos and sin plus the
    /// number of surds; fewer surds first, then the exponents' order); whether any was new.
    fn add_weight(&mut self) -> bool {
        let w = self.next_weight;
        self.next_weight += 1;
        let n = self.values.tower.degree();
        let nsurds = self.values.gens.surds.len() as u32;
        let before = self.kept.len();
        for surd_count in 0..=w.min(nsurds) {
            let d = (w - surd_count) as usize;
            if d > MAX_ANGLE_DEGREE as usize {
                continue;
            }
            while self.trig_by_degree.len() <= d {
                let next = self.trig_by_degree.len() as u32;
                let v = exponent_vectors(&self.values.gens, next);
                self.trig_by_degree.push(v);
            }
            let masks: Vec<usize> = (0..1usize << nsurds)
                .filter(|m| m.count_ones() == surd_count)
                .collect();
            for surds in masks {
                for i in 0..self.trig_by_degree[d].len() {
                    if self.kept.len() == n {
                        return self.kept.len() > before;
                    }
                    let m = Monomial {
                        exps: self.trig_by_degree[d][i].clone(),
                        surds,
                    };
                    let Some(r) = self.values.get(&m).and_then(|c| residues(self.zp, &c)) else {
                        continue;
                    };
                    if self.echelon.push(r) {
                        self.kept.push(m);
                    }
                }
            }
        }
        self.kept.len() > before
    }

    /// `x`'s terms: the unique combination of the kept monomials, found with the fewest
    /// weights (adding them as needed), lifted and verified exactly.
    fn express(&mut self, target: &Coords) -> Option<Vec<AngleTerm>> {
        if self.values.gens.trig.is_empty() {
            return None;
        }
        let t = residues(self.zp, target)?;
        loop {
            crate::budget::check("writing a value in its angles");
            if let Some(first) = self.echelon.solve(t.clone()) {
                if let Some(c) = self.lift(target, &first) {
                    return Some(self.terms(&c));
                }
            }
            // not in the span of the monomials so far (or, rarely, a residue that misled)
            loop {
                crate::budget::check("writing a value in its angles");
                if self.next_weight > self.max_weight()
                    || self.kept.len() == self.values.tower.degree()
                {
                    return None;
                }
                if self.add_weight() {
                    break;
                }
            }
        }
    }

    /// The exact coefficients over the kept monomials from their residues `first` modulo the
    /// first prime: on the monomials those residues use (then, if that fails, on all), by
    /// further primes, verified exactly.
    fn lift(&mut self, target: &Coords, first: &[u64]) -> Option<Vec<Rational>> {
        let support: Vec<usize> = (0..first.len()).filter(|&j| first[j] != 0).collect();
        let all: Vec<usize> = (0..first.len()).collect();
        for cols in [support, all] {
            let columns: Vec<Coords> = cols
                .iter()
                .map(|&j| self.values.get(&self.kept[j]))
                .collect::<Option<_>>()?;
            let residue: Vec<u64> = cols.iter().map(|&j| first[j]).collect();
            if let Some(c) = lift(&self.values.tower, &columns, target, self.zp, residue) {
                let mut out = vec![Rational::zero(); first.len()];
                for (&j, cj) in cols.iter().zip(c) {
                    out[j] = cj;
                }
                return Some(out);
            }
        }
        None
    }

    /// The non-zero terms, by trigonometric monomial (in the order they were tried), each
    /// with its surds after it: 4√7/7 − √42/14 + cos b + …
    fn terms(&self, c: &[Rational]) -> Vec<AngleTerm> {
        let ordinal: HashMap<&Vec<(u32, u32)>, usize> = self
            .trig_by_degree
            .iter()
            .flatten()
            .enumerate()
            .map(|(i, e)| (e, i))
            .collect();
        let mut order: Vec<usize> = (0..c.len()).filter(|&j| !c[j].is_zero()).collect();
        order.sort_by_key(|&j| (ordinal.get(&self.kept[j].exps).copied(), self.kept[j].surds));
        let gens = &self.values.gens;
        order
            .into_iter()
            .map(|j| {
                let m = &self.kept[j];
                AngleTerm {
                    coefficient: c[j].clone(),
                    surd: gens
                        .surds
                        .iter()
                        .enumerate()
                        .filter(|(i, _)| m.surds >> i & 1 == 1)
                        .map(|(_, (p, _))| *p)
                        .product(),
                    powers: m
                        .exps
                        .iter()
                        .zip(&gens.trig)
                        .filter(|((c, s), _)| c + s > 0)
                        .map(|(&(cos, sin), (angle, _, _))| AnglePower {
                            angle: *angle,
                            cos,
                            sin,
                        })
                        .collect(),
                }
            })
            .collect()
    }
}

/// The first prime of the echelon forms (a prime below 2³², so products fit in 64 bits).
const FIRST_PRIME: u64 = 4_294_967_291;

/// Values written in a fixed list of angles ([`Real::in_angles`]), with what each field
/// needs computed once and kept: the generators' coordinates, the monomials and their
/// echelon form. Printing many values of one field (the coordinates of a point, the
/// coefficients of a motion) then costs one reduction each.
pub struct AngleBasis {
    angles: Vec<(i64, i64)>,
    fields: HashMap<u64, FieldBasis>,
}

impl AngleBasis {
    /// A basis over the angles pπ/q given as `(p, q)`.
    #[must_use]
    pub fn new(angles: &[(i64, i64)]) -> AngleBasis {
        AngleBasis {
            angles: angles.to_vec(),
            fields: HashMap::new(),
        }
    }

    /// The angles, as given.
    #[must_use]
    pub fn angles(&self) -> &[(i64, i64)] {
        &self.angles
    }

    /// `x` written in the angles: [`Real::in_angles`].
    pub fn express(&mut self, x: &Real) -> Option<Vec<AngleTerm>> {
        // a form without any cos or sin is a radical, which keeps its own form
        self.express_any(x)
            .filter(|t| t.iter().any(|t| !t.powers.is_empty()))
    }

    fn express_any(&mut self, x: &Real) -> Option<Vec<AngleTerm>> {
        let mut x = x.clone();
        x.reduce();
        let k = x.tower()?.clone();
        if k.is_rationals() {
            return None;
        }
        let (num, den) = x.coefficients()?;
        let target = Coords {
            num: num.to_vec(),
            den: den.clone(),
        };
        if let Some(t) = self.express_in(&k, &target) {
            return Some(t);
        }
        // a value moved to its smallest field (a point moved by a rotation, without the half
        // angle) may lie in a field the angles' cosines and sines do not: it is written in the
        // compositum with them, when that fits the limits. Such a field is a bottom with
        // square roots of primes; a field with nested radicals is not widened (each would be
        // decided anew over the wider bottom, by factoring in high degree), and the
        // compositum may be at most four times the value's field, so that printing stays a
        // small part of the work
        if k.generators().iter().any(|g| g.kind == QuadKind::Nested) {
            return None;
        }
        let current = super::Limits::current();
        let limits = super::Limits {
            max_degree: current.max_degree.min(k.degree().saturating_mul(4)),
            ..current
        };
        let mut big = k.clone();
        for &(p, q) in &self.angles {
            let Ok((c, s)) = Real::try_cos_sin_pi(p, q) else {
                continue;
            };
            for t in [c.tower(), s.tower()].into_iter().flatten() {
                if t.is_rationals() {
                    continue;
                }
                match super::Limits::with(limits, || union(&big, t)) {
                    Ok(u) => big = u.tower.clone(),
                    Err(_) => return None,
                }
            }
        }
        if Arc::ptr_eq(&big, &k) {
            return None;
        }
        let coords = coordinates_in(&x, &big)?;
        self.express_in(&big, &coords)
    }

    /// `target` (coordinates over `k`) written in the angles, over `k`.
    fn express_in(&mut self, k: &Arc<Tower>, target: &Coords) -> Option<Vec<AngleTerm>> {
        let angles = &self.angles;
        self.fields
            .entry(k.id())
            .or_insert_with(|| FieldBasis::new(k, angles))
            .express(target)
    }
}

impl Real {
    /// The value as a polynomial of lowest degree in cos and sin of `angles` (each pπ/q as
    /// `(p, q)`), with rational coefficients times square roots of primes, or `None` when
    /// there is none up to degree [`MAX_ANGLE_DEGREE`] (or the value is invalid or rational).
    ///
    /// The representation is exact (verified in the value's field) and the same for equal
    /// values of one field: the monomials are taken in a fixed order (total degree plus the
    /// number of surds, then fewer surds first) and a monomial that is a combination of
    /// earlier ones is never used, so the coefficients are unique. cos or sin of an angle that
    /// does not lie in the value's field cannot be needed and is left out. To write many
    /// values, an [`AngleBasis`] keeps what each field needs.
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::{Real, Trig};
    /// // cos(π/9) computed as 2cos²(π/18) − 1, written in the angle π/9
    /// let c = Real::cos_pi(1, 18)?;
    /// let x = Real::from(2) * &c * &c - Real::from(1);
    /// let terms = x.in_angles(&[(1, 9)]).unwrap();
    /// assert_eq!(terms.len(), 1);
    /// assert_eq!((terms[0].powers[0].cos, terms[0].powers[0].sin), (1, 0));
    /// assert_eq!(terms[0].coefficient, exactdq::rational(1, 1));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn in_angles(&self, angles: &[(i64, i64)]) -> Option<Vec<AngleTerm>> {
        AngleBasis::new(angles).express(self)
    }
}

/// The exact rational coefficients on `columns` (independent modulo `zp`) from their residues
/// `first` modulo `zp`, by further primes, verified exactly; `None` when reconstruction does
/// not settle or the target is not in their span.
fn lift(
    tower: &Tower,
    columns: &[Coords],
    target: &Coords,
    zp: Zp,
    first: Vec<u64>,
) -> Option<Vec<Rational>> {
    let mut residues_acc = vec![BigInt::zero(); columns.len()];
    let mut modulus = BigInt::one();
    crt(&mut residues_acc, &modulus, &first, zp);
    modulus *= zp.p;
    let mut previous: Option<Vec<Rational>> = None;
    let mut primes = large_primes().filter(|&p| p != zp.p);
    for _ in 0..64 {
        let candidate: Option<Vec<Rational>> = residues_acc
            .iter()
            .map(|v| rational_reconstruction(v, &modulus))
            .collect();
        if let Some(c) = candidate {
            if (previous.as_ref() == Some(&c) || modulus.bits() > 256)
                && verify(tower, columns, &c, target)
            {
                return Some(c);
            }
            previous = Some(c);
        }
        // the next prime for which every column stays independent
        let (zq, sol) = loop {
            let zq = Zp { p: primes.next()? };
            let mut e = Echelon::new(zq);
            let Some(rs) = columns
                .iter()
                .map(|c| residues(zq, c))
                .collect::<Option<Vec<_>>>()
            else {
                continue;
            };
            if !rs.into_iter().all(|r| e.push(r)) {
                continue;
            }
            let Some(t) = residues(zq, target) else {
                continue;
            };
            match e.solve(t) {
                Some(s) => break (zq, s),
                // not in their span modulo this prime: then not at all
                None => return None,
            }
        };
        crt(&mut residues_acc, &modulus, &sol, zq);
        modulus *= zq.p;
    }
    None
}

/// Whether `Σ c_j·columns_j = target` exactly.
fn verify(tower: &Tower, columns: &[Coords], c: &[Rational], target: &Coords) -> bool {
    // Σ c_j·num_j/den_j = num/den ⇔ Σ (c_j·L/den_j)·num_j·den = L·num, L the lcm of all
    let l = columns.iter().zip(c).fold(BigInt::one(), |l, (col, cj)| {
        l.lcm(&(&col.den * cj.denom()))
    });
    let mut sum = vec![BigInt::zero(); tower.degree()];
    for (col, cj) in columns.iter().zip(c) {
        if cj.is_zero() {
            continue;
        }
        let w = cj.numer() * (&l / (&col.den * cj.denom())) * &target.den;
        for (s, x) in sum.iter_mut().zip(&col.num) {
            if !x.is_zero() {
                *s += &w * x;
            }
        }
    }
    sum.iter().zip(&target.num).all(|(s, t)| *s == &l * t)
}

#[cfg(test)]
mod tests;

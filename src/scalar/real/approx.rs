//! Enclosures of [`Real`] values in dyadic intervals, and everything decided with them: the
//! exact sign and order, the correctly rounded `f64`, decimal expansions, and the exact
//! `floor(x·2^bits)` that [`Hash`] uses.
//!
//! # How a value is enclosed
//! A value is `Σ num[j]·basis[j] / den` over the monomials `θ^e·∏ g_i^{b_i}` of its tower
//! (see the [module docs](super)). Enclosures are built bottom-up:
//!
//! * θ: its isolating interval is narrowed ([`bracket`]) by bisection at dyadic points while
//!   it is wide, then by Newton's method checked with exact signs (the roots of the irreducible
//!   minimal polynomial are simple); the bracket is kept, so later requests continue from it;
//! * `√p` for a prime: an integer square root, rounded outward;
//! * `√r` for a nested radicand `r`: the square root of the enclosure of `r`, an element of the
//!   field below, whose monomials are a prefix of this tower's basis;
//! * the basis monomials: products of those, at a working precision raised until every monomial
//!   is as narrow as asked;
//! * the value: `Σ num[j]·basis[j]` exactly in interval arithmetic, divided by `den` outward.
//!
//! Every enclosure is rigorous (it contains the exact value), so a question whose answer is the
//! same at both ends of the interval is answered exactly. The precision doubles until it is;
//! this terminates because a value with a non-zero coefficient is a non-zero number (the basis
//! is a basis of a field), and an irrational number is never a rounding boundary. Precision is
//! bounded by [`Limits::max_coefficient_bits`]: past it the answer is
//! [`Error::LimitExceeded`], never a hang.
//!
//! The refined θ brackets and generator enclosures are cached per tower (a process-wide map
//! keyed by [`Tower::id`], bounded in size).

mod bracket;

use super::interval::Interval;
use super::{Limits, QuadKind, Real, Tower};
use crate::error::{Error, Result};
use crate::scalar::ratio_to_f64;
use bracket::Bracket;
use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_traits::{One, Signed as _, Zero};
use std::cmp::Ordering;
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// The first precision (bits after the point) tried when deciding a sign.
const START_PRECISION: u64 = 32;

/// How many towers the cache of enclosures remembers before it starts afresh.
const CACHE_TOWERS: usize = 512;

/// What is remembered about one tower between calls.
#[derive(Clone, Debug, Default)]
struct TowerCache {
    theta: Option<Bracket>,
    /// The narrowest enclosure of each quadratic generator computed so far.
    gens: Vec<Option<Interval>>,
    /// The last basis enclosures computed: `(count, bits, monomials)`, each monomial at most
    /// `2^(−bits)` wide.
    basis: Vec<(usize, u64, Vec<Interval>)>,
}

fn cache() -> &'static Mutex<HashMap<u64, TowerCache>> {
    static CACHE: OnceLock<Mutex<HashMap<u64, TowerCache>>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// Runs `f` with the tower's cache entry, and stores what it learnt.
fn with_cache<R>(tower: &Tower, f: impl FnOnce(&mut Enclosures<'_>) -> R) -> R {
    let id = tower.id();
    let entry = {
        let mut map = cache().lock().unwrap_or_else(|e| e.into_inner());
        map.remove(&id).unwrap_or_default()
    };
    let mut enc = Enclosures {
        tower,
        cache: entry,
    };
    let result = f(&mut enc);
    let mut map = cache().lock().unwrap_or_else(|e| e.into_inner());
    if map.len() >= CACHE_TOWERS {
        map.clear();
    }
    map.insert(id, enc.cache);
    result
}

/// The enclosures of one tower's generators and basis.
struct Enclosures<'t> {
    tower: &'t Tower,
    cache: TowerCache,
}

/// `1` at precision `prec`.
fn one_at(prec: u64) -> Interval {
    Interval::point(BigInt::one() << prec, prec)
}

impl Enclosures<'_> {
    /// θ enclosed at most `2^(−bits)` wide.
    fn theta(&mut self, bits: u64) -> Result<Interval> {
        let bottom = self.tower.bottom().ok_or_else(|| Error::Internal {
            what: "a bottom generator was asked of a tower without one".into(),
        })?;
        let f = &bottom.minpoly;
        let mut br = match self.cache.theta.take() {
            Some(b) => b,
            None => Bracket::new(f, &bottom.interval.0, &bottom.interval.1)?,
        };
        br.refine(f, bits + 1);
        let iv = Interval::from_rational_bounds(&br.lo, &br.hi, bits + 2);
        self.cache.theta = Some(br);
        Ok(iv)
    }

    /// The quadratic generator `g_i` enclosed at most `2^(−bits)` wide.
    fn generator(&mut self, i: usize, bits: u64) -> Result<Interval> {
        if self.cache.gens.len() < self.tower.generators().len() {
            self.cache.gens.resize(self.tower.generators().len(), None);
        }
        if let Some(Some(iv)) = self.cache.gens.get(i) {
            // a much finer cached enclosure is rounded, so that products stay cheap
            if iv.prec() > bits + 3 && iv.width_at_most(bits + 1) {
                return Ok(iv.with_prec(bits + 3));
            }
            if iv.width_at_most(bits) {
                return Ok(iv.clone());
            }
        }
        let g = self
            .tower
            .generators()
            .get(i)
            .ok_or_else(|| Error::Internal {
                what: format!("generator {i} of {}", self.tower.field_description()),
            })?;
        let iv = match g.kind {
            QuadKind::Prime(p) => Interval::from_int(BigInt::from(p))
                .with_prec(bits + 2)
                .sqrt()
                .ok_or_else(|| Error::Internal {
                    what: format!("√{p} of a negative enclosure"),
                })?,
            QuadKind::Nested => {
                let radicand = g.radicand.clone();
                let mut extra: u64 = 8;
                loop {
                    crate::budget::check("approximating a value");
                    let r = self.combination(&radicand, &BigInt::one(), bits + extra)?;
                    if r.lo().is_positive() {
                        let s = r.sqrt().ok_or_else(|| Error::Internal {
                            what: "the square root of a positive enclosure".into(),
                        })?;
                        if s.width_at_most(bits + 1) {
                            break s.with_prec(bits + 3);
                        }
                    }
                    extra = extra.saturating_mul(2);
                    self.check_extra(extra, || {
                        let name = super::describe::element_text(
                            &radicand,
                            self.tower.bottom(),
                            &self.tower.generators()[..i],
                            None,
                        );
                        format!("√({name})")
                    })?;
                }
            }
        };
        self.cache.gens[i] = Some(iv.clone());
        Ok(iv)
    }

    /// Errors when the working precision had to be raised by `extra` bits, more than twice
    /// the precision the limits allow (a safety net: the loops that raise it end long before).
    fn check_extra(&self, extra: u64, what: impl FnOnce() -> String) -> Result<()> {
        let cap = Limits::current().max_coefficient_bits;
        if extra > cap.saturating_mul(2).saturating_add(256) {
            return Err(Error::LimitExceeded {
                value: what(),
                field: self.tower.field_description(),
                limit: crate::error::Limit::CoefficientBits {
                    needed: Some(extra),
                    max: cap,
                },
                needed: format!("{extra} guard bits to enclose it"),
            });
        }
        Ok(())
    }

    /// The first `count` basis monomials, each enclosed at most `2^(−bits)` wide.
    fn basis(&mut self, count: usize, bits: u64) -> Result<Vec<Interval>> {
        for (c, b, v) in &self.cache.basis {
            if *c >= count && *b > bits {
                // width ≤ 2^(−bits−1), rounded at bits + 3: ≤ 2^(−bits)
                return Ok(v[..count].iter().map(|iv| iv.with_prec(bits + 3)).collect());
            }
            if *c >= count && *b == bits {
                return Ok(v[..count].to_vec());
            }
        }
        let d = self.tower.bottom_degree();
        let k = count.div_ceil(d).next_power_of_two().trailing_zeros() as usize;
        // always the whole basis of the field of the first k generators (a prefix of ours)
        let full = d << k;
        // a first guess for the precision lost in the products: the generators' sizes
        let mut size: u64 = 1;
        if d > 1 {
            let t = self.theta(4)?;
            size = size.max(t.magnitude_bits().max(0) as u64);
        }
        for i in 0..k {
            let g = self.generator(i, 4)?;
            size = size.max(g.magnitude_bits().max(0) as u64);
        }
        let factors = (d - 1 + k) as u64;
        let mut extra = 4 + 2 * u64::from(64 - (factors + 1).leading_zeros()) + factors * size;
        loop {
            crate::budget::check("approximating a value");
            let w = bits + extra;
            self.check_extra(extra, || {
                format!("the basis of {}", self.tower.field_description())
            })?;
            let mut theta_pow = vec![one_at(w)];
            if d > 1 {
                let t = self.theta(w)?;
                for e in 1..d {
                    let next = &theta_pow[e - 1] * &t;
                    theta_pow.push(next);
                }
            }
            let mut prods = vec![one_at(w)];
            for i in 0..k {
                let g = self.generator(i, w)?;
                let upper: Vec<Interval> = prods.iter().map(|p| p * &g).collect();
                prods.extend(upper);
            }
            let mut out = Vec::with_capacity(full);
            for j in 0..full {
                let (e, m) = (j % d, j / d);
                out.push(match (e, m) {
                    (_, 0) => theta_pow[e].clone(),
                    (0, _) => prods[m].clone(),
                    _ => &theta_pow[e] * &prods[m],
                });
            }
            if out.iter().all(|iv| iv.width_at_most(bits + 1)) {
                let out: Vec<Interval> = out.iter().map(|iv| iv.with_prec(bits + 3)).collect();
                self.cache.basis.retain(|(c, _, _)| *c != full);
                let prefix = out[..count].to_vec();
                self.cache.basis.push((full, bits, out));
                return Ok(prefix);
            }
            extra = extra.saturating_mul(2);
        }
    }

    /// `Σ num[j]·basis[j] / den` enclosed at most `2^(−bits)` wide (`den ≠ 0`).
    fn combination(&mut self, num: &[BigInt], den: &BigInt, bits: u64) -> Result<Interval> {
        let nonzero: Vec<usize> = (0..num.len()).filter(|&j| !num[j].is_zero()).collect();
        let last = match nonzero.last() {
            None => return Ok(Interval::from_int(BigInt::zero())),
            Some(&last) => last,
        };
        let div = |iv: Interval| {
            iv.div_int(den).ok_or_else(|| Error::DivisionByZero {
                what: "an enclosure with denominator 0".into(),
            })
        };
        if last == 0 {
            return div(Interval::from_int(num[0].clone()).with_prec(bits + 1));
        }
        let max_bits = nonzero.iter().map(|&j| num[j].bits()).max().unwrap_or(0);
        let n_bits = u64::from(64 - (nonzero.len() as u64).leading_zeros());
        // n terms of size < 2^max_bits, each basis monomial ≤ 2^(−w) wide, divided by den
        let start = (bits + max_bits + n_bits + 3).saturating_sub(den.bits().saturating_sub(1));
        let mut w = start;
        loop {
            crate::budget::check("approximating a value");
            let basis = self.basis(last + 1, w)?;
            let mut sum = Interval::from_int(BigInt::zero()).with_prec(w + 3);
            for &j in &nonzero {
                sum = &sum + &basis[j].mul_int(&num[j]);
            }
            let prec = sum.prec().max(bits + 3);
            let iv = div(sum.with_prec(prec))?;
            if iv.width_at_most(bits) {
                return Ok(iv);
            }
            w += 16 + w / 2;
            self.check_extra(w - start, || text(self.tower, num, den))?;
        }
    }
}

/// The valid parts of `x`, or the error it carries.
fn parts(x: &Real) -> Result<(&std::sync::Arc<Tower>, &[BigInt], &BigInt)> {
    match (x.tower(), x.coefficients()) {
        (Some(t), Some((num, den))) => Ok((t, num, den)),
        _ => Err(x.invalid_error().map_or_else(
            || Error::Internal {
                what: "a value without coefficients".into(),
            },
            |e| (**e).clone(),
        )),
    }
}

/// Whether only the rational coefficient (index 0) can be non-zero.
fn is_rational(num: &[BigInt]) -> bool {
    num.iter().skip(1).all(Zero::is_zero)
}

/// The value as text, for error messages.
fn text(tower: &Tower, num: &[BigInt], den: &BigInt) -> String {
    super::describe::element_text(num, tower.bottom(), tower.generators(), Some(den))
}

/// An enclosure of `x` at most `2^(−bits)` wide.
#[allow(dead_code)] // for the other modules of `real` (choosing among roots); used in tests
pub(crate) fn enclose(x: &Real, bits: u64) -> Result<Interval> {
    let (tower, num, den) = parts(x)?;
    enclose_coefficients(tower, num, den, bits)
}

/// An enclosure of `Σ num[j]·basis[j] / den` in `tower`, at most `2^(−bits)` wide.
#[allow(dead_code)] // for the other modules of `real` (choosing among roots, tests)
pub(crate) fn enclose_coefficients(
    tower: &Tower,
    num: &[BigInt],
    den: &BigInt,
    bits: u64,
) -> Result<Interval> {
    if is_rational(num) {
        let n = num.first().cloned().unwrap_or_default();
        return Interval::from_ratio(&n, den, bits).ok_or_else(|| Error::DivisionByZero {
            what: text(tower, num, den),
        });
    }
    with_cache(tower, |enc| enc.combination(num, den, bits))
}

/// For a quadratic field ℚ(√r) (no bottom, one generator), the integer `r`.
fn quadratic_radicand(tower: &Tower) -> Option<&BigInt> {
    match (tower.bottom(), tower.generators()) {
        (None, [g]) => g.radicand.first(),
        _ => None,
    }
}

/// `Ordering` from a sign.
fn ordering(s: Sign) -> Ordering {
    match s {
        Sign::Minus => Ordering::Less,
        Sign::NoSign => Ordering::Equal,
        Sign::Plus => Ordering::Greater,
    }
}

/// The exact sign of `x` compared with zero.
///
/// Zero is recognised exactly (all coefficients zero); otherwise the enclosure is refined until
/// it excludes zero. Errors: the invalid value's error, or [`Error::LimitExceeded`] when the
/// precision this needs passes [`Limits::max_coefficient_bits`].
pub(crate) fn sign(x: &Real) -> Result<Ordering> {
    let (tower, num, den) = parts(x)?;
    sign_coefficients(tower, num, den)
}

/// The exact sign of `Σ num[j]·basis[j] / den` in `tower` (`den > 0`).
pub(crate) fn sign_coefficients(tower: &Tower, num: &[BigInt], den: &BigInt) -> Result<Ordering> {
    let den_sign = ordering(den.sign());
    let with_den = |o: Ordering| {
        if den_sign == Ordering::Less {
            o.reverse()
        } else {
            o
        }
    };
    if is_rational(num) {
        return Ok(with_den(ordering(
            num.first().map_or(Sign::NoSign, BigInt::sign),
        )));
    }
    if let Some(r) = quadratic_radicand(tower) {
        // a + b√r with r a positive integer: exact, by comparing a² with b²r
        let (a, b) = (&num[0], &num[1]);
        let (sa, sb) = (a.sign(), b.sign());
        let s = if sa == Sign::NoSign || sa == sb {
            sb
        } else if sb == Sign::NoSign || a * a > b * b * r {
            sa
        } else {
            sb
        };
        return Ok(with_den(ordering(s)));
    }
    let cap = Limits::current().max_coefficient_bits;
    with_cache(tower, |enc| {
        let mut bits = START_PRECISION;
        loop {
            crate::budget::check("approximating a value");
            let iv = enc.combination(num, den, bits)?;
            if let Some(s) = iv.sign() {
                if s != Ordering::Equal {
                    return Ok(s);
                }
            }
            if bits >= cap {
                return Err(Error::LimitExceeded {
                    value: text(tower, num, den),
                    field: tower.field_description(),
                    limit: crate::error::Limit::CoefficientBits {
                        needed: None,
                        max: cap,
                    },
                    needed: format!("more than {cap} bits of precision to decide its sign"),
                });
            }
            bits = bits.saturating_mul(2).min(cap);
        }
    })
}

/// The `f64` nearest to `x` (ties to even; NaN for an invalid value).
///
/// A rational value goes through [`ratio_to_f64`]; otherwise the enclosure is refined until
/// both of its ends round to the same `f64`, which is then the correctly rounded value (rounding
/// is monotone). An irrational value is never halfway between two floats, so this ends; past
/// the precision the limits allow, the nearer end's rounding is returned.
pub(crate) fn to_f64(x: &Real) -> f64 {
    let Ok((tower, num, den)) = parts(x) else {
        return f64::NAN;
    };
    if is_rational(num) {
        return ratio_to_f64(num.first().map_or(&BigInt::zero(), |n| n), den);
    }
    let cap = Limits::current().max_coefficient_bits.max(2048);
    with_cache(tower, |enc| {
        let mut bits: u64 = 64;
        loop {
            crate::budget::check("approximating a value");
            let Ok(iv) = enc.combination(num, den, bits) else {
                return f64::NAN;
            };
            if let Some(f) = iv.to_f64() {
                return f;
            }
            if bits >= cap {
                return iv.ends_to_f64().0;
            }
            if iv.contains_zero() {
                bits = bits.saturating_mul(2).min(cap);
                continue;
            }
            // 55 significant bits below the smaller end's leading bit
            let small = iv.lo().magnitude().min(iv.hi().magnitude()).bits() as i64;
            let lead = small - iv.prec() as i64;
            let want = (60 - lead).max(0) as u64;
            bits = bits.saturating_mul(2).max(want).min(cap);
        }
    })
}

/// `n` as a decimal with `digits` places after the point: `n / 10^digits`.
fn decimal_text(n: &BigInt, digits: usize) -> String {
    let mut s = n.magnitude().to_string();
    if s.len() <= digits {
        s = "0".repeat(digits + 1 - s.len()) + &s;
    }
    if digits > 0 {
        s.insert(s.len() - digits, '.');
    }
    if n.is_negative() {
        s.insert(0, '-');
    }
    s
}

/// `x` correctly rounded to `digits` places after the decimal point.
///
/// Irrational values are never halfway, so the rounding is unambiguous; rational values are
/// rounded exactly, halves away from zero. A value that rounds to zero is written without a
/// sign (`0.00`). More digits than [`Limits::max_coefficient_bits`] can hold (about 315 000
/// by default) are refused with [`Error::LimitExceeded`].
pub(crate) fn to_decimal(x: &Real, digits: usize) -> Result<String> {
    let (tower, num, den) = parts(x)?;
    let cap = Limits::current().max_coefficient_bits;
    // 10^digits < 2^(10·digits/3 + 1)
    let digit_bits = (digits as u64).saturating_mul(10) / 3 + 1;
    if digit_bits > cap {
        return Err(Error::LimitExceeded {
            value: text(tower, num, den),
            field: tower.field_description(),
            limit: crate::error::Limit::CoefficientBits {
                needed: Some(digit_bits),
                max: cap,
            },
            needed: format!("{digit_bits} bits to write {digits} decimal digits"),
        });
    }
    let scale = num_traits::pow(BigInt::from(10), digits);
    if is_rational(num) {
        // round(n·10^digits / den), halves away from zero
        let n = num.first().cloned().unwrap_or_default() * &scale;
        let (q, r) = n.abs().div_rem(&den.abs());
        let q = if r.clone() * 2u32 >= den.abs() {
            q + 1u32
        } else {
            q
        };
        let negative = (n.sign() == Sign::Minus) != (den.sign() == Sign::Minus);
        let q = if negative { -q } else { q };
        return Ok(decimal_text(&q, digits));
    }
    let half = Interval::point(BigInt::one(), 1);
    with_cache(tower, |enc| {
        let mut bits = digit_bits + START_PRECISION;
        loop {
            crate::budget::check("approximating a value");
            let iv = &enc.combination(num, den, bits)?.mul_int(&scale) + &half;
            if let Some(n) = iv.floor() {
                return Ok(decimal_text(&n, digits));
            }
            if bits >= cap.max(digit_bits + 64) {
                return Err(Error::LimitExceeded {
                    value: text(tower, num, den),
                    field: tower.field_description(),
                    limit: crate::error::Limit::CoefficientBits {
                        needed: Some(bits.saturating_add(1)),
                        max: cap,
                    },
                    needed: format!("more than {bits} bits to round it to {digits} digits"),
                });
            }
            bits = bits.saturating_mul(2);
        }
    })
}

/// The exact `floor(x · 2^bits)` (for `Hash`: equal values give equal results, whatever their
/// fields). An invalid value gives 0.
///
/// An irrational `x·2^bits` is never an integer, so refining decides it; past the precision
/// the limits allow (which no value within the limits needs), the lower end's floor is taken.
pub(crate) fn floor_scaled(x: &Real, bits: u64) -> BigInt {
    let Ok((tower, num, den)) = parts(x) else {
        return BigInt::zero();
    };
    if is_rational(num) {
        let n = num.first().cloned().unwrap_or_default() << bits;
        return if den.is_zero() {
            BigInt::zero()
        } else {
            n.div_floor(den)
        };
    }
    if let Some(r) = quadratic_radicand(tower) {
        // (a + b√r)/den: with N = a·2^bits + floor(b·2^bits·√r) and 0 < frac < 1 (b√r is
        // irrational), floor((N + frac)/den) = floor(N/den)
        let (a, b) = (&num[0], &num[1]);
        let root = ((b * b * r) << (2 * bits)).sqrt();
        let floor_s = if b.is_negative() { -root - 1u32 } else { root };
        return ((a << bits) + floor_s).div_floor(den);
    }
    let cap = Limits::current().max_coefficient_bits.max(bits + 64);
    with_cache(tower, |enc| {
        let mut prec = bits + START_PRECISION;
        loop {
            crate::budget::check("approximating a value");
            let Ok(iv) = enc.combination(num, den, prec) else {
                return BigInt::zero();
            };
            let iv = iv.mul_pow2(bits);
            if let Some(n) = iv.floor() {
                return n;
            }
            if prec >= cap {
                return iv.floor_ends().0;
            }
            prec = prec.saturating_mul(2).min(cap);
        }
    })
}

#[cfg(test)]
mod tests;

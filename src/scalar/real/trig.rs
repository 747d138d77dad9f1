//! Exact cos(pπ/q) and sin(pπ/q) as [`Real`]s, for every integer p and q ≠ 0.
//!
//! The angle pπ/q is 2π·a/M with a/M = p/(2q) in lowest terms. The pair (cos, sin) generates
//! the real subfield of ℚ(ζ_N), N = lcm(M, 4), of degree φ(N)/2; that degree is checked
//! against [`Limits`](super::Limits) before anything is built.
//!
//! **Every value is built in its own smallest field**, ℚ(cos 2πa/M) = ℚ(ζ_M)⁺ (M ≡ 2 mod 4
//! written as M/2), and the sine as the cosine cos(2π(M − 4a)/(4M)): the pair of
//! [`Trig::try_cos_sin_pi`] is ([`Real::cos_pi`], [`Real::sin_pi`]), memoized once, so equal
//! numbers are stored in the same tower and print alike; values of two cyclotomic fields meet
//! in ℚ(θ_lcm) when combined.
//!
//! * **Constructible** M (φ(M) a power of two: M = 2^e·F₁⋯F_r with distinct Fermat primes):
//!   radicals, built with [`Real::sqrt`] and field operations. The unit e^{2πia/M} is the
//!   product of e^{2πi·b_j/m_j} over the coprime parts m_j of M (a/M = Σ b_j/m_j, from the
//!   Chinese remainder theorem), each a power of a base unit:
//!   - e^{2πi/2^e} by half angles from e^{iπ/2} = i: cos(x/2) = √((1 + cos x)/2),
//!     sin(x/2) = sin x / (2cos(x/2)) (so cos(π/8) = √(2 + √2)/2);
//!   - for an odd M with several Fermat prime parts (15, 51, 85, …) the cosine alone, part by
//!     part: cos(x + y) = cos x cos y ∓ √((1 − cos²x)(1 − cos²y)), so that no sine generator
//!     enters its field (cos(2π/15) has degree 4, not the 8 of ℚ(cos, sin));
//!   - e^{2πi/F} for a Fermat prime F from θ_F = 2cos(2π/F), computed by **Gauss periods**:
//!     the periods of the real subfield form levels, each a quadratic over the previous one,
//!     whose coefficients are computed exactly in ℤ\[ζ_F\] ([`fermat_theta`]); then
//!     sin(2π/F) = √(1 − cos²(2π/F)). So cos(2π/5) = (√5 − 1)/4 and sin(2π/5) = √(10 + 2√5)/4.
//! * **Otherwise** the cyclotomic bottom θ_N = 2cos(2π/N) (`BottomKind::Cyclotomic(N)`, minimal
//!   polynomial Ψ_N) with cos(2πk/N) = D_k(θ_N)/2 reduced mod Ψ_N (D_k the Dickson polynomial),
//!   and sin x = cos(x − π/2).

use super::{BottomKind, Limits, Real, Tower};
use crate::error::{Error, Result};
use crate::scalar::cyclotomic::{self, CyclicInt, FERMAT_PRIMES, RealCyclotomic};
use crate::scalar::poly::{Poly, real_root_intervals};
use crate::scalar::{Field, Rational, Ring, Sqrt, Trig, pi_fraction_text};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::Zero;
use std::sync::Arc;

mod constructible;

use constructible::{Unit, constructible_unit_with, fermat_theta};
#[cfg(test)]
use constructible::{constructible_unit, fermat_unit, two_power_unit};

/// The angle pπ/q as 2π·a/M: `(a, M)` with 0 ≤ a < M, gcd(a, M) = 1 (or a = 0, M = 1).
///
/// # Errors
/// [`Error::InvalidAngle`] when `q == 0`.
pub(crate) fn turn_fraction(p: i64, q: i64) -> Result<(u128, u128)> {
    if q == 0 {
        return Err(Error::zero_denominator(p));
    }
    // pπ/q = 2π·p/(2q)
    let (mut num, mut den) = (p as i128, 2 * q as i128);
    if den < 0 {
        num = -num;
        den = -den;
    }
    let g = num.gcd(&den).max(1);
    let (num, den) = (num / g, den / g);
    Ok((num.rem_euclid(den) as u128, den as u128))
}

/// The degree over ℚ of ℚ(cos(2π/M), sin(2π/M)) = ℚ(ζ_lcm(M,4))⁺: φ(M)/2 when 4 | M, φ(M)
/// otherwise (1 for M ≤ 2). `None` beyond 64 bits.
pub(crate) fn cos_sin_degree(m: u128) -> Option<u128> {
    if m <= 2 {
        return Some(1);
    }
    let phi = cyclotomic::totient(u64::try_from(m).ok()?) as u128;
    Some(if m % 4 == 0 { phi / 2 } else { phi })
}

/// `a·b mod m` for m < 2⁶⁴·2 (the operands are reduced first; products of two values below
/// 2⁶⁴ fit in 128 bits).
fn mul_mod_u128(a: u128, b: u128, m: u128) -> u128 {
    (a % m) * (b % m) % m
}

/// The inverse of `a` modulo `m`, if gcd(a, m) = 1.
fn mod_inverse(a: u128, m: u128) -> Option<u128> {
    if m == 1 {
        return Some(0);
    }
    let (mut r0, mut r1) = (m as i128, a as i128);
    let (mut t0, mut t1) = (0i128, 1i128);
    while r1 != 0 {
        let q = r0 / r1;
        (r0, r1) = (r1, r0 - q * r1);
        (t0, t1) = (t1, t0 - q * t1);
    }
    (r0 == 1).then(|| t0.rem_euclid(m as i128) as u128)
}

/// A bounded memo table, shared by every thread: at most [`MEMO_ENTRIES`] values (past that it
/// is emptied and starts again, so a program that asks for many different angles keeps no more
/// than that alive).
type Memo<K, V> = std::sync::OnceLock<std::sync::Mutex<std::collections::HashMap<K, V>>>;

/// How many values a [`Memo`] holds at most.
const MEMO_ENTRIES: usize = 512;

/// The value for `key` in `memo`, computed by `compute` when it is not there yet. Errors are not
/// stored (a later call computes again, under the limits then in force). The lock is not held
/// while computing, so a computation may use other memo tables (or this one).
fn memoized<K, V>(
    memo: &'static Memo<K, V>,
    key: K,
    compute: impl FnOnce() -> Result<V>,
) -> Result<V>
where
    K: std::hash::Hash + Eq,
    V: Clone,
{
    let table = memo.get_or_init(Default::default);
    let lock = || {
        table
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    };
    if let Some(v) = lock().get(&key) {
        return Ok(v.clone());
    }
    let v = compute()?;
    let mut t = lock();
    if t.len() >= MEMO_ENTRIES {
        t.clear();
    }
    t.insert(key, v.clone());
    Ok(v)
}

/// θ_F = 2cos(2π/F) as a [`Real`], computed once per Fermat prime (the Gauss periods of 257
/// take seconds).
fn fermat_theta_cached(f: u64) -> Result<Real> {
    static MEMO: Memo<u64, Real> = Memo::new();
    memoized(&MEMO, f, || {
        let theta = fermat_theta::<Real>(f)?;
        theta.check()?;
        Ok(theta)
    })
}

/// e^{2πi/F} as [`Real`]s, computed once per Fermat prime.
fn fermat_unit_cached(f: u64) -> Result<Unit<Real>> {
    static MEMO: Memo<u64, Unit<Real>> = Memo::new();
    memoized(&MEMO, f, || {
        let cos = fermat_theta_cached(f)?.half();
        let sin = (Real::from(1) - &cos.mul_ref(&cos)).sqrt()?;
        sin.check()?;
        Ok(Unit { cos, sin })
    })
}

/// The key of a memoized cosine or (cos, sin) pair: the turn fraction a/M and the limits in
/// force (a value built under larger limits is not handed out under smaller ones).
fn trig_key(a: u128, m: u128) -> (u128, u128, usize, u64) {
    let l = Limits::current();
    (a, m, l.max_degree, l.max_coefficient_bits)
}

/// The degree check, before anything is built: `what` names the value, `n` is the conductor of
/// the field it needs and `degree` that field's degree.
fn check_degree(what: impl Fn() -> String, n: u128, degree: Option<u128>) -> Result<()> {
    match degree {
        Some(d) if d <= Limits::current().max_degree as u128 => Ok(()),
        _ => Err(limit_error(what(), n, degree)),
    }
}

/// The error for a value that needs ℚ(ζ_n)⁺ of this degree (`None`: beyond 64 bits).
fn limit_error(value: String, n: u128, degree: Option<u128>) -> Error {
    let limit = Limits::current().max_degree;
    Error::LimitExceeded {
        value,
        field: format!("ℚ(ζ_{n})⁺, the real subfield of the {n}-th cyclotomic field"),
        limit: crate::error::Limit::Degree {
            needed: degree.and_then(|d| usize::try_from(d).ok()),
            max: limit,
        },
        needed: match degree {
            Some(d) => format!("degree {d}"),
            None => format!("degree φ({n})/2, beyond 64 bits"),
        },
    }
}

/// The tower ℚ(θ_N), θ_N = 2cos(2π/N) the largest root of Ψ_N, and the field's cosine table.
fn cyclotomic_field(n: u64) -> Result<(Arc<Tower>, Arc<RealCyclotomic>)> {
    let field = RealCyclotomic::shared(n);
    let psi = field.psi().clone();
    let interval = theta_interval_of(n, &psi)?;
    let tower = Tower::with_bottom(BottomKind::Cyclotomic(n), psi, interval)?;
    Ok((tower, field))
}

/// An isolating interval of θ = 2cos(2π/n), the largest real root of `psi` = Ψ_n: from
/// [`theta_interval`], or by isolating Ψ_n's roots when that declines.
pub(super) fn theta_interval_of(n: u64, psi: &[BigInt]) -> Result<(Rational, Rational)> {
    if let Some(interval) = theta_interval(n) {
        return Ok(interval);
    }
    let roots = real_root_intervals(&Poly::from_bigints(psi));
    let top = roots.last().ok_or_else(|| Error::Internal {
        what: format!("Ψ_{n} has no real root"),
    })?;
    Ok((top.lo.clone(), top.hi.clone()))
}

/// An interval that isolates θ = 2cos(2π/n) among the real roots of Ψ_n, without isolating
/// the roots: they are 2cos(2πk/n) for k coprime to n, so θ is the largest and the next one is
/// 2cos(2πk₂/n) for the smallest k₂ > 1 coprime to n. The interval is `f64`'s θ ± r with r
/// at most 2⁻⁴⁰ and a quarter of the gap (about 4π²(k₂² − 1)/n²), which is checked to be far
/// above the error of `f64`'s cosine (a few 10⁻¹⁶); otherwise `None` (the caller isolates the
/// roots of Ψ_n instead).
fn theta_interval(n: u64) -> Option<(Rational, Rational)> {
    if n < 5 {
        return None;
    }
    let k2 = (2..n).find(|k| k.gcd(&n) == 1)?;
    let turn = std::f64::consts::TAU / n as f64;
    let (top, next) = (2.0 * turn.cos(), 2.0 * (turn * k2 as f64).cos());
    if (top - next).is_nan() || top - next <= 1e-9 {
        return None;
    }
    let radius = ((top - next) / 4.0).min(1.0 / (1u64 << 40) as f64);
    Some((
        Rational::from_float(top - radius)?,
        Rational::from_float(top + radius)?,
    ))
}

/// cos(2πk/N) = D_k(θ_N)/2 in the tower ℚ(θ_N).
fn cyclotomic_cos(tower: &Arc<Tower>, field: &RealCyclotomic, k: i128) -> Real {
    let n = field.order() as i128;
    let mut num = field.two_cos(k.rem_euclid(n) as i64);
    num.resize(tower.degree(), BigInt::zero());
    Real::from_tower_coefficients(tower.clone(), num, BigInt::from(2))
}

/// A conductor `M` with M ≡ 2 (mod 4) and the same real cyclotomic field as M/2 is written as
/// M/2: e^{2πia/M} = (−1)^a·ζ_{M/2}^{a(M/2+1)/2}. Returns `(sign, a', M')`.
fn normalize_conductor(a: u128, m: u128) -> (bool, u128, u128) {
    if m % 4 != 2 || m == 2 {
        return (false, a, m);
    }
    let h = m / 2;
    (a % 2 == 1, a % h * h.div_ceil(2) % h, h)
}

/// What `cos`/`sin` of pπ/q is called in messages: `cos(π/7)`.
fn name(f: &str, p: i64, q: i64) -> String {
    format!("{f}({})", pi_fraction_text(p, q))
}

impl Real {
    /// The exact cos(pπ/q), in radicals when q's odd part is a product of distinct Fermat
    /// primes (cos(π/8) = √(2 + √2)/2), otherwise in ℚ(θ) for θ = 2cos(2π/N) (cos(2π/7) is θ/2
    /// with θ³ + θ² − 2θ − 1 = 0).
    ///
    /// # Errors
    /// [`Error::InvalidAngle`] when `q == 0`; [`Error::LimitExceeded`] when the value's field
    /// would pass [`Limits::max_degree`] (cos(π/65537) has degree 32768).
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// let half = Real::rational(1, 2);
    /// // cos(π/8) = √(2 + √2)/2
    /// assert_eq!(Real::cos_pi(1, 8)?, (Real::from(2) + Real::sqrt_of(2)).sqrt()? * half);
    /// // cos(2π/5) = (√5 − 1)/4
    /// assert_eq!(Real::cos_pi(2, 5)?, (Real::sqrt_of(5) - Real::from(1)) * Real::rational(1, 4));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn cos_pi(p: i64, q: i64) -> Result<Real> {
        let (a, m) = turn_fraction(p, q)?;
        cos_turn(a, m, || name("cos", p, q))
    }

    /// The exact sin(pπ/q) = cos((q − 2p)π/(2q)); see [`Real::cos_pi`].
    ///
    /// # Errors
    /// As [`Real::cos_pi`].
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::Real;
    /// // sin(π/5) = √(10 − 2√5)/4
    /// let want = (Real::from(10) - Real::from(2) * Real::sqrt_of(5)).sqrt()? * Real::rational(1, 4);
    /// assert_eq!(Real::sin_pi(1, 5)?, want);
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn sin_pi(p: i64, q: i64) -> Result<Real> {
        let (a, m) = turn_fraction(p, q)?;
        let (a, m) = sin_turn(a, m);
        cos_turn(a, m, || name("sin", p, q))
    }
}

/// cos(2πa/M) for 0 ≤ a < M, gcd(a, M) = 1; `what` names the value for errors.
///
/// The degree checked is that of the field the construction builds: φ(M)/2 in the cyclotomic
/// case and for a single Fermat prime (D_a(θ_F)/2, no sine needed); otherwise the radicals go
/// through the sines of the coprime parts, in ℚ(ζ_lcm(M,4))⁺.
///
/// Memoized per (a, M) and the limits in force: a chain of rotations asks for the same angles
/// again and again.
fn cos_turn(a: u128, m: u128, what: impl Fn() -> String) -> Result<Real> {
    static MEMO: Memo<(u128, u128, usize, u64), Real> = Memo::new();
    memoized(&MEMO, trig_key(a, m), || cos_turn_uncached(a, m, what))
}

fn cos_turn_uncached(a: u128, m: u128, what: impl Fn() -> String) -> Result<Real> {
    let (negate, a, m) = normalize_conductor(a, m);
    let c = if m <= 2 {
        Real::from(if a == 0 { 1 } else { -1 })
    } else {
        let Ok(m64) = u64::try_from(m) else {
            return Err(limit_error(what(), m, None));
        };
        let fermat = FERMAT_PRIMES.contains(&m64);
        if cyclotomic::is_constructible(m64) && !fermat && m % 2 == 0 {
            // 4 | M (M ≡ 2 mod 4 was normalised away): ℚ(cos) = ℚ(cos, sin), degree φ(M)/2
            check_degree(what, m, cos_sin_degree(m))?;
            constructible_unit_with(a, m, &fermat_unit_cached)?.cos
        } else if cyclotomic::is_constructible(m64) && !fermat {
            check_degree(&what, m, Some(cyclotomic::totient(m64) as u128 / 2))?;
            odd_constructible_cos(a, m, &what)?
        } else {
            check_degree(what, m, Some(cyclotomic::totient(m64) as u128 / 2))?;
            if fermat {
                dickson_value(&fermat_theta_cached(m64)?, a.min(m - a)).half()
            } else {
                let (tower, field) = cyclotomic_field(m64)?;
                cyclotomic_cos(&tower, &field, a as i128)
            }
        }
    };
    let c = if negate { -c } else { c };
    c.check()?;
    Ok(shrink(c))
}

/// cos(2πa/M) for an odd M that is a product of at least two distinct Fermat primes, in its own
/// field ℚ(ζ_M)⁺ of degree φ(M)/2 (through the units e^{2πi·b/F} it would land in the field of
/// the sines as well, of degree φ(M)).
///
/// With a/M ≡ Σ b_j/F_j (mod 1), the angle is a sum x + y + … of angles whose cosines live in the
/// Gauss-period fields ℚ(θ_F); each step is cos(x + y) = cos x·cos y − sin x·sin y with
/// sin x·sin y = ±√((1 − cos²x)(1 − cos²y)), the sign that of sin x·sin y (known from the
/// angles). The root lies in ℚ(ζ_M)⁺, so the tower never holds a sine generator.
fn odd_constructible_cos(a: u128, m: u128, what: &dyn Fn() -> String) -> Result<Real> {
    // the turn t = n/d of the angle so far (0 ≤ n < d), and its cosine
    let mut acc: Option<(u128, u128, Real)> = None;
    for f in FERMAT_PRIMES {
        let f = u128::from(f);
        if m % f != 0 {
            continue;
        }
        let rest = m / f;
        let inv = mod_inverse(rest % f, f).ok_or_else(|| Error::Internal {
            what: format!("{rest} has no inverse mod {f}"),
        })?;
        let b = mul_mod_u128(a % f, inv, f);
        if b == 0 {
            continue;
        }
        let cos_y = cos_turn(b, f, what)?;
        acc = Some(match acc {
            None => (b, f, cos_y),
            Some((n, d, cos_x)) => {
                let one = Real::from(1);
                let radicand =
                    (one.clone() - &cos_x.mul_ref(&cos_x)) * &(one - &cos_y.mul_ref(&cos_y));
                let sines = radicand.sqrt()?;
                // sin(2πt) > 0 ⇔ 0 < t < 1/2 (the denominators are odd: no sine is zero)
                let positive = |n: u128, d: u128| 2 * n < d;
                let cos = if positive(n, d) == positive(b, f) {
                    cos_x.mul_ref(&cos_y) - &sines
                } else {
                    cos_x.mul_ref(&cos_y) + &sines
                };
                // the turn n/d + b/f (d and f coprime, both below 2⁶⁴)
                let den = d * f;
                ((n * f + b * d) % den, den, cos)
            }
        });
    }
    acc.map(|(_, _, c)| c).ok_or_else(|| Error::Internal {
        what: format!("{m} has no Fermat prime part"),
    })
}

/// The value in the smallest field of its tower's chain that holds it: top generators whose
/// coefficients are all zero are dropped (a rational value becomes a plain rational).
fn shrink(x: Real) -> Real {
    if let Some(q) = x.to_rational() {
        return Real::from(q);
    }
    let (Some(tower), Some((num, den))) = (x.tower(), x.coefficients()) else {
        return x;
    };
    let mut k = tower.generators().len();
    let mut len = num.len();
    while k > 0 && num[len / 2..len].iter().all(Zero::is_zero) {
        k -= 1;
        len /= 2;
    }
    if k == tower.generators().len() {
        return x;
    }
    match tower.truncated(k, "a cosine") {
        Ok(t) => Real::from_tower_coefficients(t, num[..len].to_vec(), den.clone()),
        Err(_) => x,
    }
}

/// D_k(θ) (so 2cos(kx) from θ = 2cos x) by doubling: D_{2j} = D_j² − 2,
/// D_{2j+1} = D_j·D_{j+1} − θ.
pub(crate) fn dickson_value<T: Ring>(theta: &T, k: u128) -> T {
    let two = T::from_i64(2);
    let (mut d0, mut d1) = (two.clone(), theta.clone()); // (D_j, D_{j+1}), j = 0
    for bit in (0..128 - k.leading_zeros()).rev() {
        let odd = d0.mul_ref(&d1) - theta;
        if k >> bit & 1 == 1 {
            d1 = d1.mul_ref(&d1) - &two;
            d0 = odd;
        } else {
            d0 = d0.mul_ref(&d0) - &two;
            d1 = odd;
        }
    }
    d0
}

/// Exact cos and sin of rational multiples of π, in radicals where they exist (q's odd part
/// a product of distinct Fermat primes) and in a cyclotomic number field otherwise.
impl Trig for Real {
    /// `(cos(pπ/q), sin(pπ/q))`, each in its own smallest field, exactly the values of
    /// [`Real::cos_pi`] and [`Real::sin_pi`] (so equal numbers print alike); together they
    /// generate the real subfield of ℚ(ζ_N) for N = lcm(M, 4), pπ/q = 2πa/M, whose degree
    /// φ(N)/2 is checked against the limits first.
    ///
    /// # Errors
    /// [`Error::InvalidAngle`] when `q == 0`; [`Error::LimitExceeded`] when the field passes
    /// [`Limits::max_degree`].
    ///
    /// Memoized per reduced angle (and the limits in force), like [`Real::cos_pi`].
    fn try_cos_sin_pi(p: i64, q: i64) -> Result<(Real, Real)> {
        let (a, m) = turn_fraction(p, q)?;
        static MEMO: Memo<(u128, u128, usize, u64), (Real, Real)> = Memo::new();
        memoized(&MEMO, trig_key(a, m), || cos_sin_turn(a, m, p, q))
    }
}

/// (cos 2πa/M, sin 2πa/M) for the reduced turn fraction of pπ/q (`p`, `q` name the values for
/// errors); see [`Trig::try_cos_sin_pi`] for [`Real`].
///
/// Each value is built in its own smallest field, by the same memoized [`cos_turn`] as
/// [`Real::cos_pi`] and [`Real::sin_pi`] (sin x = cos(π/2 − x)): so the cosine of the pair *is*
/// `cos_pi`'s value and prints the same, and the two meet in their compositum when combined
/// (cyclotomic bottoms by the lcm of their conductors, `union`).
fn cos_sin_turn(a: u128, m: u128, p: i64, q: i64) -> Result<(Real, Real)> {
    let what = || format!("{} and {}", name("cos", p, q), name("sin", p, q));
    let n = if m % 4 == 0 {
        m
    } else {
        m * 4 / if m % 2 == 0 { 2 } else { 1 }
    };
    check_degree(what, n, cos_sin_degree(m))?;
    let cos = cos_turn(a, m, || name("cos", p, q))?;
    let (sa, sm) = sin_turn(a, m);
    let sin = cos_turn(sa, sm, || name("sin", p, q))?;
    Ok((cos, sin))
}

/// The turn fraction of the sine: sin(2πa/M) = cos(2π(M − 4a)/(4M)), reduced (M ≤ 2⁶⁴, so
/// 128 bits suffice).
fn sin_turn(a: u128, m: u128) -> (u128, u128) {
    let (num, den) = (m as i128 - 4 * a as i128, 4 * m as i128);
    let g = num.gcd(&den).max(1);
    let (num, den) = (num / g, den / g);
    (num.rem_euclid(den) as u128, den as u128)
}

#[cfg(test)]
mod tests;

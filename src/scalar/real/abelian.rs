//! Composita of real cyclotomic fields at their true degree, built from their structure.
//!
//! Every bottom that comes from cosines of rational angles is a compositum of real cyclotomic
//! fields K_L = ℚ(θ_L), θ_L = 2cos(2π/L). Its **abelian signature** is the list of its
//! components' conductors, ascending and pairwise coprime: ℚ(θ_7) is `[7]`, the compositum
//! ℚ(θ_7)·ℚ(θ_9) is `[7, 9]`. Conductors are normalised (L ≡ 2 mod 4 is the same field as
//! L/2; a cyclotomic bottom never has such a conductor), and two components that share a prime
//! merge into one of conductor lcm: for gcd(M, N) > 1 the compositum K_M·K_N is K_lcm(M, N),
//! while for coprime M and N the two fields are linearly disjoint (their Galois groups are
//! (ℤ/M)ˣ/±1 and (ℤ/N)ˣ/±1, their even characters meet only in the trivial one), so
//! `[K_M·K_N : ℚ] = φ(M)/2 · φ(N)/2`, half the degree of K_lcm. Adding ℚ(θ_21) to `[7, 9]`
//! merges both components into `[63]`, the cyclotomic ℚ(θ_63) again.
//!
//! The degree of a signature's field, ∏ φ(L_j)/2, is known **before** anything is built, so a
//! compositum past [`Limits::max_degree`](super::Limits) is refused at once, naming its true
//! degree, and one that fits is never refused.
//!
//! # The field of a signature
//! A signature with one component is the cyclotomic bottom ℚ(θ_L). One with r ≥ 2 components
//! L₁ < … < L_r is ℚ(γ) for the canonical primitive element γ = Σ c_j θ_{L_j} (c₁ = 1), built
//! as a chain γ_i = γ_{i−1} + c_i θ_{L_i} whose prefixes are the canonical generators of the
//! prefixes of the signature. Nothing is factored and no resultant is taken:
//! * the conjugates of γ are known, Σ c_j·2cos(2πa_j/L_j) over a_j ∈ (ℤ/L_j)ˣ/±1 (the Galois
//!   group is the product of the components'); `f64` values of them (error ≤ 10⁻¹³) decide that
//!   they are distinct — a gap of at least 10⁻⁹ — so γ generates the field and its minimal
//!   polynomial has degree ∏ φ(L_j)/2; they also give γ's root index and an isolating
//!   interval. Each c_i is chosen among ±1, ±2, ±3 with distinct conjugates and the smallest
//!   discriminant Σ log|γ_a − γ_b| (the index of ℤ\[γ\] in the ring of integers is
//!   √(disc γ / disc K), so this keeps the coordinates of values small);
//! * the minimal polynomial R of γ from its power sums (exact integers): those of θ_L from
//!   Ψ_L by Newton's identities, those of a sum by the binomial convolution
//!   p_s(A + cB) = Σ_t C(s, t) c^t p_t(B) p_{s−t}(A) (the conjugates of A + cB are all the
//!   sums, by linear disjointness), and R from them by Newton's identities again;
//! * the image of any element w of a component K_{L_j} in ℚ(γ) by the rational univariate
//!   representation w = Q_w(γ)/R′(γ), Q_w(x) = Σ_conj w·R(x)/(x − γ), whose coefficients are
//!   the traces Tr(w·γ^l) = Σ_t C(l, t) c_j^t Tr_{K_{L_j}}(w·θ_j^t) p_{l−t}(γ − c_jθ_j) —
//!   again integers from power sums. 1/R′ mod R is computed once per field (`inverse_ints`).
//!
//! A bottom whose signature refines another's (each of its conductors divides one of the
//! other's) lies in it; its generator's image is read from its parts (γ′ = Σ c′_j θ_{M_j}, each
//! θ_{M_j} = D_{L/M_j}(θ_L) in the component L it divides), so no compositum of a field and one
//! of its own subfields is ever built.

use super::elem::El;
use super::{Bottom, BottomKind, Limits, Origin, Tower};
use crate::error::{Error, Limit, Result};
use crate::scalar::cyclotomic::{RealCyclotomic, embed_theta, totient};
use crate::scalar::poly::Poly;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

mod kronecker;
mod map;
mod modular;

pub(crate) use map::BottomMap;
#[cfg(test)]
mod tests;

/// A signature: pairwise coprime conductors, ascending, each with a field of degree ≥ 2.
pub(crate) type Signature = Vec<u64>;

/// The degree φ(L)/2 of ℚ(θ_L) (1 for L ≤ 2).
fn component_degree(l: u64) -> u64 {
    if l <= 2 { 1 } else { totient(l) / 2 }
}

/// The signature of a bottom, when it is a compositum of real cyclotomic fields: `[M]` for
/// ℚ(θ_M), the merged signatures of the parts for a primitive element made here (one whose
/// parts have coprime signatures and whose degree is the product); `None` otherwise (a user's
/// root, or a compositum with one).
pub(crate) fn signature(kind: &BottomKind) -> Option<Signature> {
    match kind {
        BottomKind::Cyclotomic(m) if m % 4 != 2 && component_degree(*m) > 1 => Some(vec![*m]),
        BottomKind::Cyclotomic(_) => None,
        BottomKind::Root {
            poly,
            origin: Origin(Some(parts), _),
            ..
        } => {
            let (a, b, _) = &**parts;
            let (sa, sb) = (signature(a)?, signature(b)?);
            if sa.iter().any(|x| sb.iter().any(|y| x.gcd(y) > 1)) {
                return None;
            }
            let merged = merge(&sa, &sb);
            (degree(&merged) == poly.degree()).then_some(merged)
        }
        BottomKind::Root { .. } => None,
    }
}

/// The signature of the compositum: every component sharing a prime with another is merged
/// with it into one of conductor lcm, until the components are pairwise coprime.
pub(crate) fn merge(a: &[u64], b: &[u64]) -> Signature {
    let mut out: Vec<u64> = Vec::with_capacity(a.len() + b.len());
    for &m in a.iter().chain(b) {
        let mut l = m;
        // everything that shares a prime with the growing lcm joins it
        loop {
            crate::budget::check("building a compositum of cyclotomic fields");
            let before = out.len();
            out.retain(|&x| {
                if x.gcd(&l) > 1 {
                    l = l.lcm(&x);
                    false
                } else {
                    true
                }
            });
            if out.len() == before {
                break;
            }
        }
        out.push(l);
    }
    out.sort_unstable();
    out
}

/// The degree ∏ φ(L_j)/2 of the field of a signature; `None` past `usize`.
pub(crate) fn degree(sig: &[u64]) -> Option<usize> {
    sig.iter().try_fold(1usize, |acc, &l| {
        acc.checked_mul(usize::try_from(component_degree(l)).ok()?)
    })
}

/// The field of a signature as text: `ℚ(2cos(2π/7), 2cos(2π/9))`.
pub(crate) fn field_text(sig: &[u64]) -> String {
    format!("ℚ({})", components_text(sig))
}

/// `2cos(2π/7), 2cos(2π/9)`: the generators of a signature's components.
pub(crate) fn components_text(sig: &[u64]) -> String {
    let names: Vec<String> = sig.iter().map(|l| format!("2cos(2π/{l})")).collect();
    names.join(", ")
}

/// A bottom's generator as a combination Σ c·θ_M of cyclotomic generators (from its parts).
pub(crate) fn linear_form(kind: &BottomKind) -> Option<Vec<(u64, BigInt)>> {
    match kind {
        BottomKind::Cyclotomic(m) => Some(vec![(*m, BigInt::one())]),
        BottomKind::Root {
            origin: Origin(Some(parts), _),
            ..
        } => {
            let (a, b, k) = &**parts;
            let mut out = linear_form(a)?;
            let k = BigInt::from(*k);
            out.extend(linear_form(b)?.into_iter().map(|(m, c)| (m, c * &k)));
            Some(out)
        }
        BottomKind::Root { .. } => None,
    }
}

/// How a source bottom goes into the compositum: the images of the powers θ^0 … θ^{d−1} of
/// its generator (into a cyclotomic bottom, where they are small integers, or the same
/// generator), or value by value ([`BottomMap`], into ℚ(γ)).
pub(crate) enum Mapping {
    /// The images of θ^0 … θ^{d−1}.
    Powers(Vec<El>),
    /// Each value mapped on its own.
    Map(Arc<BottomMap>),
}

/// The outcome of merging two bottoms with signatures: the compositum's bottom and how each
/// operand's bottom goes into it.
pub(crate) type Merged = (Bottom, Mapping, Mapping);

/// The compositum of two bottoms with signatures `sx`, `sy` and the images of the powers of
/// their generators, checking the degree against the limits first.
///
/// # Errors
/// [`Error::LimitExceeded`] when the compositum's degree passes [`Limits::max_degree`] (the
/// message names it); [`Error::Internal`] when a construction fails its checks.
pub(crate) fn merge_bottoms(
    a: &Tower,
    b: &Tower,
    x: &Bottom,
    y: &Bottom,
    sx: &[u64],
    sy: &[u64],
) -> Result<Merged> {
    let sig = merge(sx, sy);
    check_degree(&sig, || {
        format!(
            "combining values of {} and {}",
            a.field_description(),
            b.field_description()
        )
    })?;
    let field = field_of(&sig)?;
    let mapping = |src: &Bottom| -> Result<Mapping> {
        if field.chain.is_none() || super::subfield::same_generator(&field.bottom, src) {
            Ok(Mapping::Powers(field.powers(src)?))
        } else {
            Ok(Mapping::Map(Arc::new(BottomMap::new(field.clone(), src)?)))
        }
    };
    let (mx, my) = (mapping(x)?, mapping(y)?);
    Ok((field.bottom.clone(), mx, my))
}

/// Refuses a signature whose field passes the degree limit.
fn check_degree(sig: &[u64], what: impl FnOnce() -> String) -> Result<()> {
    let max = Limits::current().max_degree;
    match degree(sig) {
        Some(d) if d <= max => Ok(()),
        needed => Err(Error::LimitExceeded {
            value: what(),
            field: field_text(sig),
            limit: Limit::Degree { needed, max },
            needed: needed.map_or_else(
                || "a degree beyond the machine's word".into(),
                |d| format!("degree {d}"),
            ),
        }),
    }
}

/// `θ_y` as a polynomial in `θ_x` when both bottoms have signatures and `y`'s refines `x`'s
/// (so `ℚ(θ_y) ⊆ ℚ(θ_x)`); `None` otherwise, or when the field of `x` is not at hand within
/// the limits.
pub(crate) fn known_image(x: &Bottom, y: &Bottom) -> Option<Poly> {
    let (sx, sy) = (signature(&x.kind)?, signature(&y.kind)?);
    if merge(&sx, &sy) != sx || degree(&sx)? > Limits::current().max_degree {
        return None;
    }
    let field = field_of(&sx).ok()?;
    if !super::subfield::same_generator(&field.bottom, x) {
        return None;
    }
    let e = field.image(y).ok()?;
    let d = BigRational::from_integer(e.den);
    Some(Poly::from_coeffs(
        e.num
            .into_iter()
            .map(|c| BigRational::from_integer(c) / &d)
            .collect(),
    ))
}

/// The field of a signature, with what its images need.
pub(crate) struct Field {
    /// The signature.
    sig: Signature,
    /// Its bottom: ℚ(θ_L) for one component, ℚ(γ) otherwise.
    pub(crate) bottom: Bottom,
    /// For ℚ(γ): the structure; `None` for a cyclotomic bottom.
    chain: Option<Chain>,
    /// Images already computed, by the linear form of the source's generator.
    images: Mutex<HashMap<Vec<(u64, BigInt)>, El>>,
}

/// The structure of ℚ(γ), γ = Σ c_j θ_{L_j}.
struct Chain {
    /// The degree n.
    n: usize,
    /// The shifts c_j (c₁ = 1).
    c: Vec<i64>,
    /// The power sums of each θ_{L_j}, p_0 … p_{n + d_j}.
    sums: Vec<Vec<BigInt>>,
    /// The components' minimal polynomials Ψ_{L_j}.
    psis: Vec<Vec<BigInt>>,
    /// The minimal polynomial R of γ, low to high (monic).
    r: Vec<BigInt>,
    /// The conjugates of γ in `f64`, ascending.
    conjugates: Vec<f64>,
    /// What makes the images integral, computed on first use (or why it failed).
    scale: OnceLock<std::result::Result<Scale, String>>,
    /// The power sums p_0 … p_{n−1} of Σ_{j∉J} c_jθ_j, by the set J of components left out
    /// (a bit mask), computed on first use.
    without: Mutex<HashMap<u64, Arc<Vec<BigInt>>>>,
    /// Pascal's triangle up to row n − 1, computed on first use.
    binomials: OnceLock<Vec<Vec<BigInt>>>,
    /// Per component j: the rows F_j^{(e)}[t] = c_j^t·p_{e+t}(θ_j) (e < d_j, t < n), the traces
    /// Tr_{K_j}(θ_j^e·(c_jθ_j)^t), computed on first use.
    weighted: Vec<OnceLock<Vec<Vec<BigInt>>>>,
}

/// 1/R′ modulo R and the index of ℤ\[γ\], which turn the rational univariate representation
/// into integral coordinates.
struct Scale {
    /// `V` with `V·R′ ≡ D (mod R)` for the integer `D = Res(R′, R) = ±disc R`.
    v: Vec<BigInt>,
    /// `D/I`: `(Q_w·V mod R)/(D/I)` are the integral coordinates of `I·w`.
    divisor: BigInt,
    /// The index `I = [O_K : ℤ[γ]] = √(disc R / disc K)`: every algebraic integer of the field
    /// has coordinates (integers)/I.
    index: BigInt,
}

type FieldCache = Mutex<HashMap<Signature, Arc<Field>>>;

fn field_cache() -> &'static FieldCache {
    static CACHE: OnceLock<FieldCache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// How many signature fields the cache keeps (past that it starts again).
const CACHED_FIELDS: usize = 256;

/// The field of a signature (cached). The caller has checked its degree.
///
/// # Errors
/// [`Error::Internal`] when no shift separates the conjugates or a check fails.
pub(crate) fn field_of(sig: &[u64]) -> Result<Arc<Field>> {
    let lock = || {
        field_cache()
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    };
    if let Some(f) = lock().get(sig) {
        return Ok(f.clone());
    }
    let field = Arc::new(build(sig)?);
    let mut map = lock();
    if map.len() >= CACHED_FIELDS {
        map.clear();
    }
    Ok(map.entry(sig.to_vec()).or_insert(field).clone())
}

/// The cyclotomic bottom ℚ(θ_L).
fn cyclotomic_bottom(l: u64) -> Result<Bottom> {
    let field = RealCyclotomic::shared(l);
    let psi = field.psi().clone();
    let interval = super::trig::theta_interval_of(l, &psi)?;
    Ok(Bottom {
        kind: BottomKind::Cyclotomic(l),
        minpoly: psi,
        interval,
    })
}

/// The conjugates 2cos(2πa/L), a ∈ (ℤ/L)ˣ/±1, in `f64`; the first is θ_L itself.
fn conjugates(l: u64) -> Vec<f64> {
    let turn = std::f64::consts::TAU / l as f64;
    (1..=l / 2)
        .filter(|a| a.gcd(&l) == 1)
        .map(|a| 2.0 * (turn * a as f64).cos())
        .collect()
}

/// The smallest gap the `f64` conjugates must keep for the test that they are distinct (their
/// errors are below 10⁻¹³).
const MIN_GAP: f64 = 1e-9;

/// The shifts tried for each component after the first.
const SHIFTS: [i64; 6] = [1, -1, 2, -2, 3, -3];

/// Σ log|x_a − x_b| over the pairs of the values (sorted ascending), or `None` when two are
/// closer than [`MIN_GAP`].
fn separation(sorted: &[f64]) -> Option<f64> {
    if sorted
        .windows(2)
        .any(|w| (w[1] - w[0]).is_nan() || w[1] - w[0] < MIN_GAP)
    {
        return None;
    }
    let mut log_disc = 0.0;
    for (i, a) in sorted.iter().enumerate() {
        for b in &sorted[i + 1..] {
            log_disc += (b - a).ln();
        }
    }
    Some(log_disc)
}

/// All sums x + k·y, x from `xs`, y from `ys`.
fn sums_of(xs: &[f64], ys: &[f64], k: i64) -> Vec<f64> {
    xs.iter()
        .flat_map(|x| ys.iter().map(move |y| x + k as f64 * y))
        .collect()
}

fn build(sig: &[u64]) -> Result<Field> {
    let images = Mutex::new(HashMap::new());
    if let [l] = sig {
        return Ok(Field {
            sig: sig.to_vec(),
            bottom: cyclotomic_bottom(*l)?,
            chain: None,
            images,
        });
    }
    let n = degree(sig).ok_or_else(|| Error::Internal {
        what: format!("the degree of {}", field_text(sig)),
    })?;
    let psis: Vec<Vec<BigInt>> = sig
        .iter()
        .map(|&l| RealCyclotomic::shared(l).psi().clone())
        .collect();
    let sums: Vec<Vec<BigInt>> = psis
        .iter()
        .map(|psi| power_sums(psi, n + psi.len()))
        .collect();
    // the chain γ_i = γ_{i−1} + c_i θ_i: conjugates, shifts, power sums, and each level's kind
    let mut conj = conjugates(sig[0]);
    let mut gamma = conj[0];
    let mut c = vec![1i64];
    let mut ps = sums[0][..=n].to_vec();
    let mut kind = BottomKind::Cyclotomic(sig[0]);
    let mut r = Vec::new();
    let mut sorted = Vec::new();
    for (i, &l) in sig.iter().enumerate().skip(1) {
        let next = conjugates(l);
        let best = SHIFTS
            .iter()
            .filter_map(|&k| {
                let mut v = sums_of(&conj, &next, k);
                v.sort_by(f64::total_cmp);
                separation(&v).map(|score| (score, k, v))
            })
            .min_by(|p, q| p.0.total_cmp(&q.0));
        let Some((_, k, v)) = best else {
            return Err(Error::Internal {
                what: format!(
                    "no shift separates the conjugates of a generator of {}",
                    field_text(&sig[..=i])
                ),
            });
        };
        gamma += k as f64 * next[0];
        conj = sums_of(&conj, &next, k);
        sorted = v;
        c.push(k);
        ps = composed_sums(&ps, &sums[i][..=n], k);
        r = from_power_sums(&ps[..=conj.len()])?;
        kind = BottomKind::Root {
            poly: Poly::from_bigints(&r),
            index: sorted
                .iter()
                .filter(|&&x| x < gamma - MIN_GAP / 2.0)
                .count(),
            origin: Origin(
                Some(Arc::new((kind, BottomKind::Cyclotomic(l), k))),
                Default::default(),
            ),
        };
    }
    // an isolating interval of γ: the nearest other conjugate is at least `gap` away
    let index = sorted
        .iter()
        .filter(|&&x| x < gamma - MIN_GAP / 2.0)
        .count();
    let gap = [index.checked_sub(1), Some(index + 1)]
        .into_iter()
        .flatten()
        .filter_map(|j| sorted.get(j))
        .map(|x| (x - gamma).abs())
        .fold(f64::INFINITY, f64::min);
    let radius = (gap / 4.0).min(1.0 / (1u64 << 40) as f64);
    let (Some(lo), Some(hi)) = (
        BigRational::from_float(gamma - radius),
        BigRational::from_float(gamma + radius),
    ) else {
        return Err(Error::Internal {
            what: format!("an interval for the generator of {}", field_text(sig)),
        });
    };
    let bottom = Bottom {
        kind,
        minpoly: r.clone(),
        interval: (lo, hi),
    };
    Ok(Field {
        sig: sig.to_vec(),
        bottom,
        chain: Some(Chain {
            n,
            c,
            sums,
            psis,
            r,
            conjugates: sorted,
            scale: OnceLock::new(),
            without: Mutex::new(HashMap::new()),
            binomials: OnceLock::new(),
            weighted: (0..sig.len()).map(|_| OnceLock::new()).collect(),
        }),
        images,
    })
}

impl Field {
    /// The image in this field of the generator of `src`, whose signature refines this one's.
    ///
    /// # Errors
    /// [`Error::Internal`] when `src` has no linear form over this field's components.
    pub(crate) fn image(&self, src: &Bottom) -> Result<El> {
        let n = self.bottom.minpoly.len() - 1;
        if super::subfield::same_generator(&self.bottom, src) {
            return Ok(El::unit(1, n));
        }
        let form = linear_form(&src.kind).ok_or_else(|| self.not_inside(src))?;
        {
            let map = self
                .images
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            if let Some(e) = map.get(&form) {
                return Ok(e.clone());
            }
        }
        // the parts of the source's generator, grouped by the component each lies in: w_j ∈
        // ℤ[θ_{L_j}]
        let mut parts: Vec<Vec<BigInt>> = vec![Vec::new(); self.sig.len()];
        for (m, coef) in &form {
            let j = self
                .sig
                .iter()
                .position(|l| l % m == 0)
                .ok_or_else(|| self.not_inside(src))?;
            let field = RealCyclotomic::shared(self.sig[j]);
            let theta = embed_theta(*m, &field).ok_or_else(|| self.not_inside(src))?;
            add_scaled(&mut parts[j], &theta, coef);
        }
        let e = match &self.chain {
            None => {
                let mut num = parts.swap_remove(0);
                num.resize(n, BigInt::zero());
                El {
                    num,
                    den: BigInt::one(),
                }
            }
            Some(chain) => chain.image(&parts)?,
        };
        self.images
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .insert(form, e.clone());
        Ok(e)
    }

    /// The images of θ^0 … θ^{d−1} for the generator θ of `src` (of degree d), whose signature
    /// refines this one's: into a cyclotomic bottom, or the same generator (into ℚ(γ) values
    /// go one by one, [`BottomMap`]).
    ///
    /// # Errors
    /// As [`Field::image`].
    pub(crate) fn powers(&self, src: &Bottom) -> Result<Vec<El>> {
        let n = self.bottom.minpoly.len() - 1;
        let d = src.minpoly.len() - 1;
        if super::subfield::same_generator(&self.bottom, src) {
            return Ok((0..d).map(|e| El::unit(e, n)).collect());
        }
        if self.chain.is_some() {
            return Err(self.not_inside(src));
        }
        // integral: products modulo Ψ_L
        let theta = self.image(src)?;
        let psi = &self.bottom.minpoly;
        let mut out = vec![El::unit(0, n)];
        for _ in 1..d {
            let mut num =
                crate::scalar::cyclotomic::mul_mod(&out[out.len() - 1].num, &theta.num, psi);
            num.resize(n, BigInt::zero());
            out.push(El {
                num,
                den: BigInt::one(),
            });
        }
        Ok(out)
    }

    fn not_inside(&self, src: &Bottom) -> Error {
        Error::Internal {
            what: format!(
                "ℚ({}) is not a subfield of {}",
                super::describe::bottom_name(src),
                field_text(&self.sig)
            ),
        }
    }
}

/// √q for a rational q = `num/den` > 0 in the bottom ℚ(γ) of a compositum of real cyclotomic
/// fields (a signature of two or more components), by the conductor rule: ℚ(√f) (f the
/// square-free part) lies in the compositum exactly when its character splits into even
/// characters of the components. Its discriminant is a product of prime discriminants p* (±p
/// ≡ 1 mod 4 for odd p, −4 or ±8 for 2); each must have its conductor (p, 4 or 8) dividing a
/// component L_j, and the product d_j of those of each component must be positive (an even
/// character); then √f = ∏_j √f_j with √f_j ∈ ℤ\[θ_{L_j}\] from Gauss sums
/// ([`RealCyclotomic::sqrt_int`]), mapped into ℚ(γ) and multiplied there.
///
/// `Some(Some(root))` (the root up to sign) or `Some(None)` (not in the field) when the rule
/// decides; `None` when it does not apply (no such signature, or a radicand beyond what
/// `split_square` factors and not excluded by its size).
pub(crate) fn sqrt_rational(bottom: &Bottom, num: &BigInt, den: &BigInt) -> Option<Option<El>> {
    use crate::scalar::square_free::{TRIAL_BOUND, split_square};
    let sig = signature(&bottom.kind)?;
    if sig.len() < 2 || !num.is_positive() || !den.is_positive() {
        return None;
    }
    let split = split_square(&(num * den));
    if !split.is_complete() {
        // the unfactored part has a prime factor ≥ TRIAL_BOUND, which no conductor has
        return sig
            .iter()
            .all(|&l| l < u64::from(TRIAL_BOUND))
            .then_some(None);
    }
    // the prime discriminants, each with its conductor
    let odd: Vec<u64> = split.primes.iter().copied().filter(|&p| p != 2).collect();
    let negatives = odd.iter().filter(|&&p| p % 4 == 3).count();
    let mut parts: Vec<(u64, bool)> = odd.iter().map(|&p| (p, p % 4 == 3)).collect();
    if split.primes.first() == Some(&2) {
        // ±8: the sign that makes the product positive
        parts.push((8, negatives % 2 == 1));
    } else if negatives % 2 == 1 {
        parts.push((4, true));
    }
    // per component: the sign of d_j and the square-free f_j
    let mut negative = vec![false; sig.len()];
    let mut free = vec![1u64; sig.len()];
    for (conductor, neg) in parts {
        let Some(j) = sig.iter().position(|l| l % conductor == 0) else {
            return Some(None);
        };
        negative[j] ^= neg;
        if conductor != 4 {
            free[j] *= if conductor == 8 { 2 } else { conductor };
        }
    }
    if negative.iter().any(|&n| n) {
        return Some(None);
    }
    let n = bottom.minpoly.len() - 1;
    let field = field_of(&sig).ok()?;
    let chain = field.chain.as_ref()?;
    let mut root: Option<El> = None;
    for (j, &f) in free.iter().enumerate() {
        if f == 1 {
            continue;
        }
        let w = RealCyclotomic::shared(sig[j]).sqrt_int(f)?;
        let mut parts = vec![Vec::new(); sig.len()];
        parts[j] = w;
        let e = chain.image(&parts).ok()?;
        root = Some(match root {
            None => e,
            // (I·a)(I·b)/I = I·ab
            Some(acc) => {
                let mut t = kronecker::mul(&acc.num, &e.num);
                super::arith::reduce_mod_monic(&mut t, &chain.r);
                t.truncate(n);
                t.resize(n, BigInt::zero());
                El {
                    num: exact_quotients(t, &acc.den).ok()?,
                    den: acc.den,
                }
            }
        });
    }
    let root = root.unwrap_or_else(|| El::unit(0, n));
    // √q = k·√f/den
    Some(Some(El {
        num: root.num.into_iter().map(|c| c * &split.root).collect(),
        den: root.den * den,
    }))
}

/// Each entry divided by `d`, which must divide it.
///
/// # Errors
/// [`Error::Internal`] when a division is not exact.
fn exact_quotients(num: Vec<BigInt>, d: &BigInt) -> Result<Vec<BigInt>> {
    num.into_iter()
        .map(|c| {
            let (q, r) = c.div_rem(d);
            if r.is_zero() {
                Ok(q)
            } else {
                Err(Error::Internal {
                    what: "an algebraic integer of a compositum with coordinates outside \
                           (1/I)ℤ[γ]"
                        .into(),
                })
            }
        })
        .collect()
}

impl Chain {
    /// Σ_j w_j as an element of ℚ(γ) (coordinates over the index I), for w_j ∈ ℤ\[θ_j\]
    /// (empty: zero).
    fn image(&self, parts: &[Vec<BigInt>]) -> Result<El> {
        let scale = self.scale()?;
        let mut traces = vec![BigInt::zero(); self.n];
        for (j, w) in parts.iter().enumerate() {
            if w.iter().all(Zero::is_zero) {
                continue;
            }
            let mut x = w.clone();
            x.resize(self.psis[j].len() - 1, BigInt::zero());
            for (t, u) in traces.iter_mut().zip(self.traces(&[j], &x)) {
                *t += u;
            }
        }
        Ok(self.finish(&traces, scale))
    }

    /// 1/R′ and the index (see [`Scale`]), computed once.
    ///
    /// # Errors
    /// [`Error::Internal`] when they could not be found.
    fn scale(&self) -> Result<&Scale> {
        self.scale
            .get_or_init(|| self.compute_scale())
            .as_ref()
            .map_err(|what| Error::Internal { what: what.clone() })
    }

    /// The element with traces T_l = Tr(w·γ^l) (l < n) by the rational univariate
    /// representation: Q_d = Σ_l R_{d+l+1}·T_l, w = Q(γ)/R′(γ) = (Q·V mod R)/D, returned as
    /// `(Q·V mod R)/(D/I)` over I (exact for an algebraic integer w; otherwise over D).
    fn finish(&self, traces: &[BigInt], scale: &Scale) -> El {
        let (n, r) = (self.n, &self.r);
        let q: Vec<BigInt> = (0..n)
            .map(|d| {
                traces[..n - d]
                    .iter()
                    .enumerate()
                    .filter(|(_, t)| !t.is_zero())
                    .map(|(l, t)| &r[d + l + 1] * t)
                    .sum()
            })
            .collect();
        if q.iter().all(Zero::is_zero) {
            return El::zero(n);
        }
        let mut num = kronecker::mul(&q, &scale.v);
        super::arith::reduce_mod_monic(&mut num, r);
        num.truncate(n);
        num.resize(n, BigInt::zero());
        match exact_quotients(num.clone(), &scale.divisor) {
            Ok(num) => El {
                num,
                den: scale.index.clone(),
            },
            // not an algebraic integer: over D itself (D > 0 after the sign is moved)
            Err(_) => {
                let e = El {
                    num,
                    den: &scale.divisor * &scale.index,
                };
                if e.den.is_negative() {
                    El {
                        num: e.num.into_iter().map(|c| -c).collect(),
                        den: -e.den,
                    }
                } else {
                    e
                }
            }
        }
    }

    /// The traces T_l = Tr(X·γ^l), l < n, of an element X of the tensor product of the
    /// components `comps` (indices into the signature, ascending), X dense over the monomials
    /// ∏ θ_j^{e_j} with the first component's exponent varying fastest.
    ///
    /// For a pure tensor ∏ θ_j^{e_j} the conjugates are all the products, so the trace of
    /// ∏ θ_j^{e_j}·(Σ c_jθ_j)^l is the binomial convolution of the components' rows
    /// F_j^{(e_j)}, and of the power sums of the components left out.
    fn traces(&self, comps: &[usize], x: &[BigInt]) -> Vec<BigInt> {
        let inner = self.inner_traces(comps, x);
        let mask = comps.iter().fold(0u64, |m, &j| m | 1 << j);
        if mask.count_ones() as usize == self.sums.len() {
            return inner;
        }
        let rest = self.sums_without(mask);
        self.convolve(&rest, &inner)
    }

    /// [`Chain::traces`] over the components `comps` alone (their own tensor product).
    fn inner_traces(&self, comps: &[usize], x: &[BigInt]) -> Vec<BigInt> {
        let n = self.n;
        let (&last, rest) = comps.split_last().unwrap_or((&0, &[]));
        let rows = self.weighted(last);
        let d = rows.len();
        let block = x.len() / d.max(1);
        let mut out = vec![BigInt::zero(); n];
        if rest.is_empty() {
            // Σ_e x_e·F^{(e)}
            for (e, xe) in x.iter().enumerate().take(d) {
                if xe.is_zero() {
                    continue;
                }
                for (o, f) in out.iter_mut().zip(&rows[e]) {
                    if !f.is_zero() {
                        *o += xe * f;
                    }
                }
            }
            return out;
        }
        // along the slowest axis (the last component): Σ_e F^{(e)} ⊛ traces of the slice e
        for (e, slice) in x.chunks(block).enumerate().take(d) {
            if slice.iter().all(Zero::is_zero) {
                continue;
            }
            let below = self.inner_traces(rest, slice);
            for (o, v) in out.iter_mut().zip(self.convolve(&rows[e], &below)) {
                *o += v;
            }
        }
        out
    }

    /// `out_s = Σ_{t ≤ s} C(s, t)·a_{s−t}·b_t` for s < n.
    fn convolve(&self, a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
        let n = self.n;
        let binomials = self.binomials.get_or_init(|| {
            let mut rows: Vec<Vec<BigInt>> = Vec::with_capacity(n);
            for s in 0..n {
                let mut row = vec![BigInt::one(); s + 1];
                for t in 1..s {
                    row[t] = &rows[s - 1][t - 1] + &rows[s - 1][t];
                }
                rows.push(row);
            }
            rows
        });
        binomials
            .iter()
            .enumerate()
            .map(|(s, row)| {
                let mut acc = BigInt::zero();
                for (t, binom) in row.iter().enumerate() {
                    let (x, y) = (&a[s - t], &b[t]);
                    if !x.is_zero() && !y.is_zero() {
                        acc += binom * x * y;
                    }
                }
                acc
            })
            .collect()
    }

    /// The rows F_j^{(e)}[t] = c_j^t·p_{e+t}(θ_j) of component j.
    fn weighted(&self, j: usize) -> &[Vec<BigInt>] {
        self.weighted[j].get_or_init(|| {
            let d = self.psis[j].len() - 1;
            let cj = BigInt::from(self.c[j]);
            let mut pows = Vec::with_capacity(self.n);
            let mut pow = BigInt::one();
            for _ in 0..self.n {
                pows.push(pow.clone());
                pow *= &cj;
            }
            (0..d)
                .map(|e| {
                    (0..self.n)
                        .map(|t| &self.sums[j][e + t] * &pows[t])
                        .collect()
                })
                .collect()
        })
    }

    /// The power sums p_0 … p_{n−1} of Σ_{j ∉ mask} c_jθ_j.
    fn sums_without(&self, mask: u64) -> Arc<Vec<BigInt>> {
        if let Some(v) = self
            .without
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .get(&mask)
        {
            return v.clone();
        }
        let n = self.n;
        let mut ps: Option<Vec<BigInt>> = None;
        for (i, sums) in self.sums.iter().enumerate() {
            if mask >> i & 1 == 1 {
                continue;
            }
            ps = Some(match ps {
                None => scaled_sums(&sums[..n], self.c[i]),
                Some(a) => composed_sums(&a, &sums[..n], self.c[i]),
            });
        }
        let v = Arc::new(ps.unwrap_or_else(|| {
            let mut v = vec![BigInt::zero(); n];
            v[0] = BigInt::one();
            v
        }));
        self.without
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .insert(mask, v.clone());
        v
    }

    /// V, D/I and I (see [`Scale`]), or why they could not be found.
    fn compute_scale(&self) -> std::result::Result<Scale, String> {
        let (r, n) = (&self.r, self.n);
        let dr: Vec<BigInt> = r
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, c)| c * BigInt::from(k))
            .collect();
        let bits = inverse_bits(&self.conjugates);
        let (v, d) = modular::inverse(&dr, r, bits).ok_or_else(|| {
            "1/R′ modulo the minimal polynomial R of a compositum's generator".to_string()
        })?;
        // disc K = ∏ disc(Ψ_j)^{n/d_j} (linearly disjoint, coprime discriminants; ℤ[θ_L] is
        // the ring of integers of ℚ(θ_L)), and disc R = I²·disc K
        let mut disc_k = BigInt::one();
        for psi in &self.psis {
            let f = Poly::from_bigints(psi);
            let disc = f.resultant(&f.derivative()).numer().abs();
            disc_k *= num_traits::pow(disc, n / (psi.len() - 1));
        }
        let (square, rest) = d.abs().div_rem(&disc_k);
        let index = square.sqrt();
        if !rest.is_zero() || &index * &index != square {
            return Err(format!(
                "disc R / disc K is not a square for the generator of a compositum of degree {n}"
            ));
        }
        let divisor = &d / &index;
        Ok(Scale { v, divisor, index })
    }
}

/// A bound, in bits, on the coefficients of V and D with V·R′ ≡ D (mod R) (D = ±disc R), from
/// the conjugates γ_k: |D| = ∏_{a≠b}|γ_a − γ_b| and V = D·Σ_k R(x)/((x − γ_k)·R′(γ_k)²),
/// whose coefficients are at most |D|·Σ_k ∏_{m≠k}(1 + |γ_m|)/|R′(γ_k)|²; with a margin for
/// the rounding of `f64`. The result is checked exactly anyway.
fn inverse_bits(conj: &[f64]) -> u64 {
    let n = conj.len();
    // s_k = log₂|R′(γ_k)|
    let mut s = vec![0.0f64; n];
    for a in 0..n {
        for b in a + 1..n {
            let l = (conj[b] - conj[a]).abs().log2();
            s[a] += l;
            s[b] += l;
        }
    }
    let log_d: f64 = s.iter().sum();
    let total: f64 = conj.iter().map(|g| (1.0 + g.abs()).log2()).sum();
    let worst = (0..n)
        .map(|k| total - (1.0 + conj[k].abs()).log2() - 2.0 * s[k])
        .fold(f64::NEG_INFINITY, f64::max);
    let bits = log_d + worst.max(0.0) + (n as f64).log2().max(1.0);
    (bits * 1.01 + 64.0).max(64.0) as u64
}

/// `acc += k·p` (coefficient-wise, growing `acc`).
fn add_scaled(acc: &mut Vec<BigInt>, p: &[BigInt], k: &BigInt) {
    if acc.len() < p.len() {
        acc.resize(p.len(), BigInt::zero());
    }
    for (a, c) in acc.iter_mut().zip(p) {
        *a += c * k;
    }
}

/// The power sums p_0 … p_{len−1} of the roots of the monic integral `f` (low to high), by
/// Newton's identities.
pub(crate) fn power_sums(f: &[BigInt], len: usize) -> Vec<BigInt> {
    let d = f.len() - 1;
    // a(i): the coefficient of x^{d−i}
    let a = |i: usize| &f[d - i];
    let mut p: Vec<BigInt> = Vec::with_capacity(len);
    p.push(BigInt::from(d));
    for k in 1..len {
        let mut s = if k <= d {
            a(k) * BigInt::from(k)
        } else {
            BigInt::zero()
        };
        for i in 1..=d.min(k - 1) {
            let ai = a(i);
            if !ai.is_zero() {
                s += ai * &p[k - i];
            }
        }
        p.push(-s);
    }
    p
}

/// The power sums of c·β from those of β.
fn scaled_sums(b: &[BigInt], c: i64) -> Vec<BigInt> {
    let c = BigInt::from(c);
    let mut pow = BigInt::one();
    b.iter()
        .map(|x| {
            let v = x * &pow;
            pow *= &c;
            v
        })
        .collect()
}

/// `out_s = Σ_{t ≤ s} C(s, t)·a_{s−t}·b_t` for s < `len` (both inputs at least `len` long).
fn binomial_convolution(a: &[BigInt], b: &[BigInt], len: usize) -> Vec<BigInt> {
    let mut out = Vec::with_capacity(len);
    // row s of Pascal's triangle, updated in place
    let mut row: Vec<BigInt> = Vec::with_capacity(len);
    for s in 0..len {
        row.push(BigInt::one());
        for t in (1..s).rev() {
            let prev = row[t - 1].clone();
            row[t] += prev;
        }
        let mut acc = BigInt::zero();
        for (t, binom) in row.iter().enumerate() {
            let (x, y) = (&a[s - t], &b[t]);
            if !x.is_zero() && !y.is_zero() {
                acc += binom * x * y;
            }
        }
        out.push(acc);
    }
    out
}

/// The power sums of α + c·β over all pairs of roots, from those of α and of β:
/// p_s = Σ_t C(s, t) c^t p_t(β) p_{s−t}(α).
fn composed_sums(a: &[BigInt], b: &[BigInt], c: i64) -> Vec<BigInt> {
    let len = a.len().min(b.len());
    binomial_convolution(a, &scaled_sums(&b[..len], c), len)
}

/// The monic polynomial (low to high) of degree `p.len() − 1` whose roots have the power sums
/// `p` (`p_0` the degree), by Newton's identities.
///
/// # Errors
/// [`Error::Internal`] when a division is not exact (the sums are not those of algebraic
/// integers of that degree).
pub(crate) fn from_power_sums(p: &[BigInt]) -> Result<Vec<BigInt>> {
    let n = p.len() - 1;
    let mut e: Vec<BigInt> = Vec::with_capacity(n + 1);
    e.push(BigInt::one());
    for k in 1..=n {
        let mut s = BigInt::zero();
        for i in 1..=k {
            let t = &e[k - i] * &p[i];
            if i % 2 == 1 {
                s += t;
            } else {
                s -= t;
            }
        }
        let (q, rem) = s.div_rem(&BigInt::from(k));
        if !rem.is_zero() {
            return Err(Error::Internal {
                what: format!("Newton's identities did not divide exactly at step {k}"),
            });
        }
        e.push(q);
    }
    // R = Σ (−1)^k e_k x^{n−k}
    let mut r = vec![BigInt::zero(); n + 1];
    for (k, ek) in e.into_iter().enumerate() {
        r[n - k] = if k % 2 == 1 { -ek } else { ek };
    }
    Ok(r)
}

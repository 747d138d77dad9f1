//! The compositum of two towers, cached per pair, and the embeddings of both into it.
//!
//! Bottoms: equal, or one absent; both composita of real cyclotomic fields (the `abelian`
//! module: from their signatures of coprime conductors, the degree checked first — a shared
//! prime merges components into ℚ(θ_lcm), with θ_N = D_{L/N}(θ_L), coprime ones meet in a
//! primitive element of the product degree, and the images of the generators' powers are read
//! from their parts); one a known subfield of the other (the `subfield` module: a compositum's
//! bottom records the bottoms it was built from) — the bigger bottom itself; otherwise a
//! primitive element of the two (the `poly` module's `compositum`, operands in a fixed order),
//! unless that shows one inside the other after all. The quadratic generators of both are then
//! re-adjoined in canonical order (primes ascending, then nested ones, those of the first tower
//! first) with the square-root membership test: a generator whose root already lies in the
//! field built so far is not adjoined but expressed.

use super::elem::El;
use super::{Bottom, BottomKind, QuadGen, QuadKind, Tower, abelian, subfield};
use crate::error::{Error, Result};
use crate::scalar::cyclotomic::{RealCyclotomic, embed_theta};
use crate::scalar::poly::{Poly, RootInterval, compositum, real_root_intervals};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// How the basis of a source tower maps into a target tower.
#[derive(Debug)]
pub(crate) enum Embedding {
    /// The same tower.
    Identity,
    /// Basis element `j` goes to `±` basis element `to[j].0` (`to[j].1` says whether negated).
    Monomial(Vec<(usize, bool)>),
    /// Basis element `j` goes to `images[j] / den`.
    Linear {
        images: Vec<Vec<BigInt>>,
        den: BigInt,
    },
    /// Into a compositum of real cyclotomic fields ℚ(γ): each value's bottom parts by the
    /// `abelian` module's map (one product each), times the images of the generators.
    Abelian(Arc<AbelianEmbedding>),
}

/// A source tower mapped into a compositum of real cyclotomic fields, value by value.
#[derive(Debug)]
pub(crate) struct AbelianEmbedding {
    /// The source's bottom into the target's.
    map: Arc<abelian::BottomMap>,
    /// The source's bottom degree.
    d: usize,
    /// The image of ∏ g_i^{b_i} for each generator mask of the source.
    gens: Vec<El>,
    /// The target.
    target: Arc<Tower>,
}

impl AbelianEmbedding {
    /// `num/den` of the source in the target (of degree `n`).
    fn apply(&self, num: &[BigInt], den: &BigInt, n: usize) -> (Vec<BigInt>, BigInt) {
        let k = self.target.generators().len();
        let mut acc: Option<El> = None;
        for (mask, x) in num.chunks(self.d).enumerate() {
            if x.iter().all(Zero::is_zero) {
                continue;
            }
            let b = self.map.map(x).widened(n);
            let term = match self.gens.get(mask) {
                Some(g) if mask > 0 => self.target.el_mul(k, &b, g),
                _ => b,
            };
            acc = Some(match acc {
                None => term,
                Some(a) => a.add(&term),
            });
        }
        let acc = acc.unwrap_or_else(|| El::zero(n));
        (acc.num, acc.den * den)
    }
}

impl Embedding {
    /// The numerators and denominator of `num / den` mapped into the target (of degree `n`).
    pub(crate) fn apply(&self, num: &[BigInt], den: &BigInt, n: usize) -> (Vec<BigInt>, BigInt) {
        match self {
            Embedding::Identity => (num.to_vec(), den.clone()),
            Embedding::Monomial(to) => {
                let mut out = vec![BigInt::zero(); n];
                for (c, &(j, neg)) in num.iter().zip(to) {
                    if !c.is_zero() {
                        out[j] = if neg { -c } else { c.clone() };
                    }
                }
                (out, den.clone())
            }
            Embedding::Linear { images, den: l } => {
                let mut out = vec![BigInt::zero(); n];
                for (c, img) in num.iter().zip(images) {
                    if c.is_zero() {
                        continue;
                    }
                    for (o, x) in out.iter_mut().zip(img) {
                        if !x.is_zero() {
                            *o += c * x;
                        }
                    }
                }
                (out, den * l)
            }
            Embedding::Abelian(a) => a.apply(num, den, n),
        }
    }
}

/// The compositum of two towers and the two embeddings.
#[derive(Debug)]
pub(crate) struct Union {
    pub(crate) tower: Arc<Tower>,
    pub(crate) left: Embedding,
    pub(crate) right: Embedding,
}

type Cache = Mutex<HashMap<(u64, u64), Arc<Union>>>;

fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// The compositum of `a` and `b` (cached per pair).
///
/// # Errors
/// [`Error::IncompatibleFields`] for bottoms that cannot be combined;
/// [`Error::LimitExceeded`] when the compositum is too large; the errors of the membership test.
pub(crate) fn union(a: &Arc<Tower>, b: &Arc<Tower>) -> Result<Arc<Union>> {
    let key = (a.id(), b.id());
    {
        let map = cache()
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(u) = map.get(&key) {
            let limit = super::Limits::current().max_degree;
            if u.tower.degree() <= limit {
                return Ok(u.clone());
            }
            return Err(Error::LimitExceeded {
                value: format!(
                    "combining values of {} and {}",
                    a.field_description(),
                    b.field_description()
                ),
                field: u.tower.field_description(),
                limit: crate::error::Limit::Degree {
                    needed: Some(u.tower.degree()),
                    max: limit,
                },
                needed: format!("degree {}", u.tower.degree()),
            });
        }
    }
    let (tower, left, right) = build(a, b)?;
    let (l2, r2) = (left.clone_embedding(), right.clone_embedding());
    let u = Arc::new(Union {
        tower: tower.clone(),
        left,
        right,
    });
    let swapped = Arc::new(Union {
        tower,
        left: r2,
        right: l2,
    });
    let mut map = cache()
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    // the compositum contains both: later unions of it with either are known at once (this
    // also covers subfields that a fresh union could not recognise, such as the parts of a
    // primitive element)
    let t = &u.tower;
    if !Arc::ptr_eq(t, a) && !Arc::ptr_eq(t, b) {
        for (src, emb) in [(a, &u.left), (b, &u.right)] {
            map.entry((t.id(), src.id())).or_insert_with(|| {
                Arc::new(Union {
                    tower: t.clone(),
                    left: Embedding::Identity,
                    right: emb.clone_embedding(),
                })
            });
            map.entry((src.id(), t.id())).or_insert_with(|| {
                Arc::new(Union {
                    tower: t.clone(),
                    left: emb.clone_embedding(),
                    right: Embedding::Identity,
                })
            });
        }
    }
    map.insert(key, u.clone());
    map.insert((b.id(), a.id()), swapped);
    Ok(u)
}

impl Embedding {
    fn clone_embedding(&self) -> Embedding {
        match self {
            Embedding::Identity => Embedding::Identity,
            Embedding::Monomial(v) => Embedding::Monomial(v.clone()),
            Embedding::Linear { images, den } => Embedding::Linear {
                images: images.clone(),
                den: den.clone(),
            },
            Embedding::Abelian(a) => Embedding::Abelian(a.clone()),
        }
    }
}

/// The image of a source's bottom generator θ in the merged bottom.
enum BottomImage {
    /// The source has no bottom.
    None,
    /// The image of θ.
    Theta(El),
    /// The images of θ^0 … θ^{d−1}.
    Powers(Vec<El>),
    /// Value by value, into a compositum of real cyclotomic fields.
    Map(Arc<abelian::BottomMap>),
}

impl From<Option<El>> for BottomImage {
    fn from(e: Option<El>) -> BottomImage {
        e.map_or(BottomImage::None, BottomImage::Theta)
    }
}

/// The image of a source's bottom generator, `None` without a bottom.
type ThetaImage = Option<El>;

fn merge_bottoms(a: &Tower, b: &Tower) -> Result<(Option<Bottom>, BottomImage, BottomImage)> {
    // composita of real cyclotomic fields, from their signatures: the degree is known (and
    // checked) first, and the images are read from the parts
    if let (Some(x), Some(y)) = (a.bottom(), b.bottom()) {
        if let (Some(sx), Some(sy)) = (abelian::signature(&x.kind), abelian::signature(&y.kind)) {
            let (bottom, mx, my) = abelian::merge_bottoms(a, b, x, y, &sx, &sy)?;
            let image = |m| match m {
                abelian::Mapping::Powers(p) => BottomImage::Powers(p),
                abelian::Mapping::Map(m) => BottomImage::Map(m),
            };
            return Ok((Some(bottom), image(mx), image(my)));
        }
    }
    let (bottom, ia, ib) = merge_theta(a, b)?;
    Ok((bottom, ia.into(), ib.into()))
}

fn merge_theta(a: &Tower, b: &Tower) -> Result<(Option<Bottom>, ThetaImage, ThetaImage)> {
    let ident = |bt: &Bottom| Some(El::unit(1, bt.minpoly.len() - 1));
    match (a.bottom(), b.bottom()) {
        (None, None) => Ok((None, None, None)),
        (Some(x), None) => Ok((Some(x.clone()), ident(x), None)),
        (None, Some(y)) => Ok((Some(y.clone()), None, ident(y))),
        (Some(x), Some(y)) if x.kind == y.kind && x.minpoly == y.minpoly => {
            Ok((Some(x.clone()), ident(x), ident(y)))
        }
        (Some(x), Some(y)) => merge_other(a, b, x, y),
    }
}

/// Two different bottoms that are not both composita of real cyclotomic fields.
fn merge_other(
    a: &Tower,
    b: &Tower,
    x: &Bottom,
    y: &Bottom,
) -> Result<(Option<Bottom>, ThetaImage, ThetaImage)> {
    let ident = |bt: &Bottom| Some(El::unit(1, bt.minpoly.len() - 1));
    match (&x.kind, &y.kind) {
        (BottomKind::Cyclotomic(m), BottomKind::Cyclotomic(n)) => {
            let l = m.lcm(n);
            let field = RealCyclotomic::new(l);
            let d = field.degree();
            let bottom = cyclotomic_bottom(&field, a, b)?;
            let img = |k: u64| {
                embed_theta(k, &field).map(|p| {
                    let mut num = p;
                    num.resize(d, BigInt::zero());
                    El {
                        num,
                        den: BigInt::one(),
                    }
                })
            };
            match (img(*m), img(*n)) {
                (Some(ia), Some(ib)) => Ok((Some(bottom), Some(ia), Some(ib))),
                _ => Err(Error::Internal {
                    what: format!("θ_{m} or θ_{n} not expressible in ℚ(θ_{l})"),
                }),
            }
        }
        // a field and one of its known subfields meet in the field itself
        _ => {
            if let Some(p) = subfield::known_image(x, y) {
                return Ok((Some(x.clone()), ident(x), Some(poly_el(&p, degree(x)))));
            }
            if let Some(p) = subfield::known_image(y, x) {
                return Ok((Some(y.clone()), Some(poly_el(&p, degree(y))), ident(y)));
            }
            // γ = θ_x + k·θ_y does not depend on which operand came first
            if subfield::order_key(y) < subfield::order_key(x) {
                let (bottom, ib, ia) = primitive_element(b, a, y, x)?;
                return Ok((bottom, ia, ib));
            }
            primitive_element(a, b, x, y)
        }
    }
}

fn degree(b: &Bottom) -> usize {
    b.minpoly.len() - 1
}

/// `p(θ)` (degree below `d`) as an element of the bottom ℚ(θ) of degree `d`.
fn poly_el(p: &Poly, d: usize) -> El {
    let (num, den) = subfield::int_image(p, d);
    El { num, den }
}

/// ℚ(θ_a, θ_b) = ℚ(γ) for two different bottoms, from the `poly` module's primitive element.
fn primitive_element(
    a: &Tower,
    b: &Tower,
    x: &Bottom,
    y: &Bottom,
) -> Result<(Option<Bottom>, ThetaImage, ThetaImage)> {
    crate::budget::check("combining two fields");
    let f = Poly::from_bigints(&x.minpoly);
    let g = Poly::from_bigints(&y.minpoly);
    let rf = RootInterval::new(x.interval.0.clone(), x.interval.1.clone());
    let rg = RootInterval::new(y.interval.0.clone(), y.interval.1.clone());
    let c = compositum(&f, &rf, &g, &rg)?;
    // one inside the other after all (nothing recorded it): keep the bigger bottom
    // (of two equal fields, a cyclotomic bottom is kept: its generator has a name, cos(2π/M))
    let (dx, dy) = (degree(x), degree(y));
    let cyclotomic = |b: &Bottom| matches!(b.kind, BottomKind::Cyclotomic(_));
    if dx > dy || (dx == dy && !cyclotomic(y)) {
        if let Some(p) = subfield::contained(dx, &c.poly, &c.alpha, &c.beta)? {
            return Ok((
                Some(x.clone()),
                Some(El::unit(1, dx)),
                Some(poly_el(&p, dx)),
            ));
        }
    } else if let Some(p) = subfield::contained(dy, &c.poly, &c.beta, &c.alpha)? {
        return Ok((
            Some(y.clone()),
            Some(poly_el(&p, dy)),
            Some(El::unit(1, dy)),
        ));
    }
    let (_, ints) = c.poly.primitive_ints();
    let monic_integral = ints.last().is_some_and(One::is_one);
    let index = real_root_intervals(&c.poly)
        .iter()
        .position(|r| super::root::overlaps_root(&c.poly, r, &c.root));
    let (Some(index), true) = (index, monic_integral) else {
        return Err(Error::IncompatibleFields {
            first: a.field_description(),
            second: b.field_description(),
            reason: format!(
                "the primitive element of their compositum (a root of {}) could not be \
                 used as a field generator",
                c.poly
            ),
        });
    };
    let d = ints.len() - 1;
    let h = Poly::from_bigints(&ints);
    // γ = θ_a + k·θ_b, and everything ℚ(γ) is now known to contain
    let parts = Some(Arc::new((x.kind.clone(), y.kind.clone(), c.k)));
    let subfields = subfield::of_compositum(x, &c.alpha, y, &c.beta, &h);
    let bottom = Bottom {
        kind: BottomKind::Root {
            poly: h,
            index,
            origin: super::Origin(parts, subfields),
        },
        minpoly: ints,
        interval: (c.root.lo.clone(), c.root.hi.clone()),
    };
    Ok((
        Some(bottom),
        Some(poly_el(&c.alpha, d)),
        Some(poly_el(&c.beta, d)),
    ))
}

/// The bottom ℚ(θ_L) for θ_L = 2cos(2π/L), the largest real root of Ψ_L.
fn cyclotomic_bottom(field: &RealCyclotomic, a: &Tower, b: &Tower) -> Result<Bottom> {
    let l = field.order();
    let psi = field.psi().clone();
    let limit = super::Limits::current().max_degree;
    if psi.len() - 1 > limit {
        return Err(Error::LimitExceeded {
            value: format!(
                "combining values of {} and {}",
                a.field_description(),
                b.field_description()
            ),
            field: format!("ℚ(2cos(2π/{l}))"),
            limit: crate::error::Limit::Degree {
                needed: Some(psi.len() - 1),
                max: limit,
            },
            needed: format!("degree {}", psi.len() - 1),
        });
    }
    let interval = super::trig::theta_interval_of(l, &psi)?;
    Ok(Bottom {
        kind: BottomKind::Cyclotomic(l),
        minpoly: psi,
        interval,
    })
}

/// Images of a source tower's generators in the target built so far.
struct Source<'a> {
    tower: &'a Tower,
    /// How the source's bottom goes into the target's.
    bottom: SourceBottom,
    /// Images of the generators found so far.
    gens: Vec<El>,
}

/// How a source's bottom goes into the target's bottom.
enum SourceBottom {
    /// The images of the powers θ^0 … θ^{d−1} of its generator (over the current target
    /// basis; only `[1]` without a bottom), computed once.
    Powers(Vec<El>),
    /// Value by value.
    Map(Arc<abelian::BottomMap>),
}

impl SourceBottom {
    /// The image of Σ x_e θ^e (integers) over the target's basis of `n` elements.
    fn image(&self, x: &[BigInt], n: usize) -> El {
        match self {
            SourceBottom::Map(m) => m.map(x).widened(n),
            SourceBottom::Powers(pows) => {
                let mut acc: Option<El> = None;
                for (c, p) in x.iter().zip(pows) {
                    if c.is_zero() {
                        continue;
                    }
                    let term = if c.is_one() {
                        p.clone()
                    } else {
                        p.scale(c, &BigInt::one())
                    };
                    acc = Some(match acc {
                        None => term,
                        Some(a) => a.add(&term),
                    });
                }
                acc.map_or_else(|| El::zero(n), |e| e.widened(n))
            }
        }
    }
}

/// The powers θ^0 … θ^{d−1} of the image `theta` of a source's bottom generator (of degree
/// `d`), in the bottom of `target`.
fn theta_powers(target: &Tower, theta: Option<El>, d: usize) -> Vec<El> {
    let n = target.bottom_degree();
    let mut out = vec![El::unit(0, n)];
    if let Some(t) = theta {
        for e in 1..d {
            let next = target.el_mul(0, &out[e - 1], &t);
            out.push(next);
        }
    }
    out
}

fn build(a: &Arc<Tower>, b: &Arc<Tower>) -> Result<(Arc<Tower>, Embedding, Embedding)> {
    crate::budget::check("combining two fields");
    if Arc::ptr_eq(a, b) {
        return Ok((a.clone(), Embedding::Identity, Embedding::Identity));
    }
    let what = || {
        format!(
            "combining values of {} and {}",
            a.field_description(),
            b.field_description()
        )
    };
    let (bottom, ta, tb) = merge_bottoms(a, b)?;
    let mut target = Tower::intern(bottom, Vec::new(), &what())?;
    let pows = |t: &Tower, image: BottomImage| match image {
        BottomImage::Powers(p) => SourceBottom::Powers(p),
        BottomImage::Map(m) => SourceBottom::Map(m),
        BottomImage::Theta(theta) => {
            SourceBottom::Powers(theta_powers(&target, Some(theta), t.bottom_degree()))
        }
        BottomImage::None => SourceBottom::Powers(theta_powers(&target, None, 1)),
    };
    let mut src = [
        Source {
            tower: a,
            bottom: pows(a, ta),
            gens: Vec::new(),
        },
        Source {
            tower: b,
            bottom: pows(b, tb),
            gens: Vec::new(),
        },
    ];
    // the primes, ascending; then the nested generators in order, the first tower's first
    let mut primes: Vec<u64> = [a, b]
        .iter()
        .flat_map(|t| t.generators().iter())
        .filter_map(|g| match g.kind {
            QuadKind::Prime(p) => Some(p),
            QuadKind::Nested => None,
        })
        .collect();
    primes.sort_unstable();
    primes.dedup();
    let mut images_of_primes: Vec<(u64, El)> = Vec::new();
    for p in primes {
        let n = target.degree();
        let r = El::rational(BigInt::from(p), BigInt::one(), n);
        let found = if target.bottom().is_none() && target.generators().is_empty() {
            None
        } else if target.bottom().is_none() {
            // distinct primes are independent over ℚ
            None
        } else {
            super::sqrt::sqrt_in(&target, target.generators().len(), &r)?
        };
        let img = match found {
            Some(e) => e,
            None => {
                let old_n = target.degree();
                target = target.adjoin(QuadKind::Prime(p), r.num, &what())?;
                relift(&mut src, &mut images_of_primes, target.degree());
                El::unit(old_n, target.degree())
            }
        };
        images_of_primes.push((p, img));
    }
    // the images of the source primes
    for s in &mut src {
        for g in s.tower.generators() {
            if let QuadKind::Prime(p) = g.kind {
                let img = images_of_primes
                    .iter()
                    .find(|(q, _)| *q == p)
                    .map(|(_, e)| e.clone())
                    .ok_or_else(|| Error::Internal {
                        what: format!("prime {p} lost in a union"),
                    })?;
                s.gens.push(img);
            }
        }
    }
    for si in 0..2 {
        let gens = src[si].tower.generators().to_vec();
        for (i, g) in gens.iter().enumerate() {
            if g.kind != QuadKind::Nested {
                continue;
            }
            // the radicand, mapped from the source's level i into the target
            let r = map_element(&target, &src[si], &g.radicand, &BigInt::one(), i);
            let k = target.generators().len();
            // a tower's generator √r is no element of the field F below it; when the target T
            // (which holds F) has odd degree over F, √r is not in T either, since F(√r) would
            // be a subfield of even degree over F: it is adjoined without looking for a square
            // root (over a bottom of high degree, a factorisation of high degree)
            let below = src[si].tower.bottom_degree() << i;
            let odd_over_below = target.degree() % below == 0 && (target.degree() / below) % 2 == 1;
            let known = if odd_over_below {
                None
            } else {
                super::sqrt::sqrt_in(&target, k, &r)?
            };
            let img = match known {
                Some(e) => e,
                None => {
                    let (radicand, scale) = super::sqrt::integral_radicand(&r);
                    let old_n = target.degree();
                    target = target.adjoin(QuadKind::Nested, radicand, &what())?;
                    let n = target.degree();
                    relift(&mut src, &mut images_of_primes, n);
                    El::unit(old_n, n).scale(scale.numer(), scale.denom())
                }
            };
            src[si].gens.push(img);
        }
    }
    let n = target.degree();
    let left = embedding(&target, &src[0], n);
    let right = embedding(&target, &src[1], n);
    Ok((target, left, right))
}

/// Widens every image to the new target degree (the old basis is a prefix of the new one).
fn relift(src: &mut [Source<'_>; 2], primes: &mut [(u64, El)], n: usize) {
    for s in src.iter_mut() {
        if let SourceBottom::Powers(pows) = &mut s.bottom {
            for t in pows {
                *t = std::mem::replace(t, El::zero(0)).widened(n);
            }
        }
        for g in &mut s.gens {
            *g = std::mem::replace(g, El::zero(0)).widened(n);
        }
    }
    for (_, e) in primes.iter_mut() {
        *e = std::mem::replace(e, El::zero(0)).widened(n);
    }
}

/// The image in `target` of the element `num/den` of the source's level `level`, from the
/// images of its generators.
fn map_element(target: &Tower, s: &Source<'_>, num: &[BigInt], den: &BigInt, level: usize) -> El {
    crate::budget::check("moving a value into a larger field");
    let n = target.degree();
    let k = target.generators().len();
    let d = s.tower.bottom_degree();
    let mut acc: Option<El> = None;
    // the bottom part of each generator monomial ∏ g_i^{b_i}, mapped, times its image
    for (mask, x) in num.chunks(d).enumerate() {
        if x.iter().all(Zero::is_zero) {
            continue;
        }
        let mut m = s.bottom.image(x, n);
        for i in 0..level {
            if mask >> i & 1 == 1 {
                m = target.el_mul(k, &m, &s.gens[i]);
            }
        }
        acc = Some(match acc {
            None => m,
            Some(a) => a.add(&m),
        });
    }
    acc.unwrap_or_else(|| El::zero(n))
        .scale(&BigInt::one(), den)
}

/// The images of the generator monomials ∏ g_i^{b_i} of a source (by mask) in the target.
fn generator_monomials(target: &Tower, s: &Source<'_>, n: usize) -> Vec<El> {
    let k = target.generators().len();
    let level = s.tower.generators().len();
    let mut out = vec![El::unit(0, n)];
    for i in 0..level {
        let upper: Vec<El> = out
            .iter()
            .map(|m| target.el_mul(k, m, &s.gens[i]))
            .collect();
        out.extend(upper);
    }
    out
}

/// The embedding of a whole source tower into the target.
fn embedding(target: &Arc<Tower>, s: &Source<'_>, n: usize) -> Embedding {
    crate::budget::check("combining two fields");
    let m = s.tower.degree();
    let k = target.generators().len();
    let d = s.tower.bottom_degree();
    let gens = generator_monomials(target, s, n);
    let pows = match &s.bottom {
        SourceBottom::Map(map) => {
            return Embedding::Abelian(Arc::new(AbelianEmbedding {
                map: map.clone(),
                d,
                gens,
                target: target.clone(),
            }));
        }
        SourceBottom::Powers(pows) => pows,
    };
    // θ^e · ∏ g_i^{b_i} for the basis element e + d·mask
    let images: Vec<El> = (0..m)
        .map(|j| {
            let (e, mask) = (j % d, j / d);
            if mask == 0 {
                pows[e].clone()
            } else {
                target.el_mul(k, &pows[e], &gens[mask])
            }
        })
        .collect();
    // a monomial map when every image is ± one basis element
    let mono: Option<Vec<(usize, bool)>> = images
        .iter()
        .map(|e| {
            if !e.den.is_one() {
                return None;
            }
            let mut nz = e.num.iter().enumerate().filter(|(_, c)| !c.is_zero());
            let (j, c) = nz.next()?;
            if nz.next().is_some() {
                return None;
            }
            if c.is_one() {
                Some((j, false))
            } else if (-c).is_one() {
                Some((j, true))
            } else {
                None
            }
        })
        .collect();
    if let Some(to) = mono {
        if m == n && to.iter().enumerate().all(|(i, &(j, neg))| i == j && !neg) {
            return Embedding::Identity;
        }
        return Embedding::Monomial(to);
    }
    let l = images.iter().fold(BigInt::one(), |l, e| l.lcm(&e.den));
    let images = images
        .into_iter()
        .map(|e| {
            let f = &l / &e.den;
            e.num.into_iter().map(|c| c * &f).collect()
        })
        .collect();
    Embedding::Linear { images, den: l }
}

impl QuadGen {
    /// The radicand as an element of the level below.
    #[allow(dead_code)]
    pub(crate) fn radicand_el(&self) -> El {
        El {
            num: self.radicand.clone(),
            den: BigInt::one(),
        }
    }
}

#[cfg(test)]
mod tests;

//! The presentation of [`Real`]: radicals, merged prime roots, and a named generator for
//! number fields.
//!
//! A value is shown term by term over its field's basis (θ^e·∏ g_i, in basis order), each term
//! as a coefficient times a monomial, the way [`Quadratic`](crate::Quadratic) shows `b√D`:
//!
//! * **Prime roots are merged**: √2·√3 is `\sqrt{6}`; the coefficient comes first
//!   (`3\sqrt{6}`, `\frac{\sqrt{3}}{2}`; plain `3*sqrt(6)`, `sqrt(3)/2`).
//! * **Nested roots** show their radicand: `\sqrt{2 + \sqrt{2}}` / `sqrt(2 + sqrt(2))`. A part
//!   B·√r whose coefficient B has several terms is shown as the single root ±√(B²r) when that
//!   radicand is no larger than r: sin(π/5) is `\frac{\sqrt{10 - 2\sqrt{5}}}{4}`, not
//!   `-\frac{\sqrt{10 + 2\sqrt{5}}}{8} + \frac{\sqrt{5}\sqrt{10 + 2\sqrt{5}}}{8}` (radical forms
//!   are preferred wherever they exist).
//! * **The bottom generator** of a number field is a named symbol: `c` for c = cos(2π/N)
//!   (the field's θ = 2cos(2π/N) = 2c), `θ` (`\theta`, plain `theta`) for the root of a user's
//!   polynomial. [`Real::definitions`] and [`definitions`] give what the symbol means: for
//!   cos(2π/7), `c = \cos\frac{2\pi}{7}` and `8 c^3 + 4 c^2 - 4 c - 1 = 0` (plain
//!   `c = cos(2*pi/7)`, `8*c^3 + 4*c^2 - 4*c - 1 = 0`).
//!
//! The plain form is the expression language's syntax, so a printed value parses back.
//! An invalid value (see [`Real::check`]) shows as `invalid`; its `Display` prints the error.

use super::plain::write_plain;
use crate::formula::{Formula, GeneratorDefinition, Symbol, ToFormula};
use crate::scalar::cyclotomic;
use crate::scalar::real::{Bottom, BottomKind, QuadGen, QuadKind, Real, Repr, Tower};
use crate::scalar::{Rational, Ring, Signed, ToF64};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed as _, ToPrimitive as _, Zero};
use std::cell::RefCell;
use std::cmp::Ordering;
use std::fmt;
use std::sync::Arc;

/// The symbol of a bottom generator: `c` (cyclotomic) or `θ` (a user's root).
fn generator_symbol(b: &Bottom) -> Symbol {
    match b.kind {
        BottomKind::Cyclotomic(_) => Symbol::from_static("c", "c"),
        BottomKind::Root { .. } => Symbol::from_static(r"\theta", "theta"),
    }
}

/// θ = s·(shown symbol): s = 2 for θ = 2cos(2π/N) = 2c; s = lc for θ = lc·α.
fn generator_scale(b: &Bottom) -> BigInt {
    match &b.kind {
        BottomKind::Cyclotomic(_) => BigInt::from(2),
        BottomKind::Root { poly, .. } => {
            let lc = poly.leading();
            if lc.is_integer() && lc.is_positive() {
                lc.to_integer()
            } else {
                BigInt::one()
            }
        }
    }
}

/// The tower's pieces that the renderer reads.
struct View<'a> {
    tower: &'a Arc<Tower>,
    bottom: Option<&'a Bottom>,
    gens: &'a [QuadGen],
    d: usize,
    scale: BigInt,
    /// The formulas √r_i of the nested generators, filled on first use: `(t, √(r_i/t²))`, with
    /// `t²` the square content of r_i as shown (see [`View::shown_square_part`]).
    roots: RefCell<Vec<Option<(BigInt, Formula)>>>,
}

impl<'a> View<'a> {
    fn new(tower: &'a Arc<Tower>) -> Self {
        let bottom = tower.bottom();
        View {
            tower,
            bottom,
            gens: tower.generators(),
            d: tower.bottom_degree(),
            scale: bottom.map_or_else(BigInt::one, generator_scale),
            roots: RefCell::new(vec![None; tower.generators().len()]),
        }
    }

    /// θ^e·∏ g_i^{b_i} (mask over the first generators) as factors, coefficient excluded:
    /// the generator power, the merged prime root, then the nested roots in order.
    /// The integer factor that the nested roots in `mask` bring out of their radicands
    /// (`√(4c) = 2√c`), which the term's coefficient takes.
    fn monomial(&self, e: usize, mask: usize) -> (BigInt, Vec<Formula>) {
        let mut outside = BigInt::one();
        let mut factors = Vec::new();
        if e > 0 {
            if let Some(b) = self.bottom {
                let sym = Formula::sym(generator_symbol(b));
                factors.push(if e == 1 {
                    sym
                } else {
                    Formula::pow(sym, Formula::int(e as u64))
                });
            }
        }
        let mut primes = BigInt::one();
        let mut nested = Vec::new();
        for (i, g) in self.gens.iter().enumerate() {
            if mask >> i & 1 == 0 {
                continue;
            }
            match g.kind {
                QuadKind::Prime(p) => primes *= p,
                QuadKind::Nested => {
                    let (t, root) = self.root_of_generator(i, g);
                    outside *= t;
                    nested.push(root);
                }
            }
        }
        if !primes.is_one() {
            factors.push(Formula::sqrt(Formula::Int(primes)));
        }
        factors.extend(nested);
        (outside, factors)
    }

    /// √r of the nested generator `i` as `t·√(r/t²)` (computed once per rendering): the stored
    /// radicand is integral over θ, and written over the shown symbol (θ = 2c) it may have a
    /// square content, which comes out (√(2θ)/2 = √(4c)/2 is shown as √c).
    fn root_of_generator(&self, i: usize, g: &QuadGen) -> (BigInt, Formula) {
        if let Some(Some(f)) = self.roots.borrow().get(i) {
            return f.clone();
        }
        let t = self.shown_square_part(&g.radicand);
        let f = (
            t.clone(),
            Formula::sqrt(self.element(i, &g.radicand, &(&t * &t))),
        );
        if let Some(slot) = self.roots.borrow_mut().get_mut(i) {
            *slot = Some(f.clone());
        }
        f
    }

    /// The largest t such that t² divides every coefficient of the integral element `v` as
    /// shown, over the powers of the shown symbol (coefficient j times scale^e, e = j mod d).
    fn shown_square_part(&self, v: &[BigInt]) -> BigInt {
        if self.scale.is_one() {
            // shown as stored, whose square content is already taken out
            return BigInt::one();
        }
        let content = v
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .fold(BigInt::zero(), |g, (j, c)| {
                g.gcd(&(c * self.scale.pow((j % self.d) as u32)))
            });
        if content.is_zero() {
            return BigInt::one();
        }
        square_root_part(&content)
    }

    /// `q·monomial` as one signed term: `3\sqrt{6}`, `\frac{\sqrt{3}}{2}`, `-\frac{c}{2}`.
    fn term(&self, q: &Rational, factors: Vec<Formula>) -> Formula {
        let mut all = vec![Formula::Int(q.numer().abs())];
        all.extend(factors);
        let num = Formula::product(all);
        let magnitude = if q.denom().is_one() {
            num
        } else {
            Formula::frac(num, Formula::Int(q.denom().clone()))
        };
        if q.is_negative() {
            magnitude.negate()
        } else {
            magnitude
        }
    }

    /// The terms of `num/den` over the basis of a level, in basis order, each generator power
    /// converted to the shown symbol; `mask_offset` is added to every generator mask (the top
    /// generator's bit, for the upper half of a level).
    fn flat_terms(&self, num: &[BigInt], den: &BigInt, mask_offset: usize) -> Vec<Formula> {
        let mut out = Vec::new();
        for (j, c) in num.iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            let (e, mask) = (j % self.d, j / self.d + mask_offset);
            let (outside, factors) = self.monomial(e, mask);
            let q = Rational::new(c * self.scale.pow(e as u32) * outside, den.clone());
            out.push(self.term(&q, factors));
        }
        out
    }

    /// The element `num/den` of level `k` (the bottom and the first `k` generators).
    fn element(&self, k: usize, num: &[BigInt], den: &BigInt) -> Formula {
        let Some(g) = k.checked_sub(1).map(|i| &self.gens[i]) else {
            if let Some(f) = self.quadratic_form(num, den) {
                return f;
            }
            return Formula::sum(self.flat_terms(num, den, 0));
        };
        if g.kind != QuadKind::Nested {
            return Formula::sum(self.flat_terms(num, den, 0));
        }
        let half = self.d << (k - 1);
        let (low, high) = num.split_at(half.min(num.len()));
        let lower = self.element(k - 1, low, den);
        // B·g term by term (the terms of B times g), or as one root when that is shorter
        let flat = Formula::sum(self.flat_terms(high, den, 1 << (k - 1)));
        let upper = match self.single_root(k, high, den) {
            Some(root) if plain_len(&root) < plain_len(&flat) => root,
            _ => flat,
        };
        Formula::sum([lower, upper])
    }

    /// An element of a cyclotomic bottom ℚ(θ_N) that lies in a quadratic subfield ℚ(√m) (the
    /// conductor of ℚ(√m) divides N) as `a + b√m`: radical forms are preferred. `None` for a
    /// rational value, another bottom, or an element of no quadratic subfield.
    fn quadratic_form(&self, num: &[BigInt], den: &BigInt) -> Option<Formula> {
        let Some(Bottom {
            kind: BottomKind::Cyclotomic(n),
            ..
        }) = self.bottom
        else {
            return None;
        };
        if num.len() != self.d || num[1..].iter().all(Zero::is_zero) {
            return None;
        }
        let field = cyclotomic::RealCyclotomic::shared(*n);
        for (m, root) in field.quadratic_subfields() {
            let mut root = root.clone();
            root.resize(self.d, BigInt::zero());
            let Some(j) = (1..self.d).find(|&j| !root[j].is_zero()) else {
                continue;
            };
            // x = a + b·√m: b from the coefficient j, then every other coefficient must agree
            let b = Rational::new(num[j].clone(), den * &root[j]);
            let fits = (1..self.d).all(|i| {
                Rational::new(num[i].clone(), den.clone())
                    == &b * Rational::from_integer(root[i].clone())
            });
            if !fits {
                continue;
            }
            let a = Rational::new(num[0].clone(), den.clone())
                - &b * Rational::from_integer(root[0].clone());
            let surd = self.term(&b, vec![Formula::sqrt(Formula::int(*m))]);
            return Some(Formula::sum([a.to_formula(), surd]));
        }
        None
    }

    /// B·g for the top generator g = √r of level `k`, written as one root ±(s/t)·√r' with
    /// r' = B²r (square content removed), when B has several terms and r' is not much larger
    /// than r (the caller keeps whichever form is shorter).
    fn single_root(&self, k: usize, b: &[BigInt], den: &BigInt) -> Option<Formula> {
        if b.iter().filter(|c| !c.is_zero()).count() < 2 {
            return None;
        }
        let r = &self.gens[k - 1].radicand;
        let below = self.tower.truncated(k - 1, "rendering").ok()?;
        let bv = Real::from_tower_coefficients(below.clone(), b.to_vec(), den.clone());
        let rv = Real::from_tower_coefficients(below.clone(), r.clone(), BigInt::one());
        let b2r = bv.mul_ref(&bv).mul_ref(&rv);
        let sign = bv.sign();
        let (tower, (n2, d2)) = (b2r.tower()?, b2r.coefficients()?);
        if !Arc::ptr_eq(tower, &below) || sign == Ordering::Equal {
            return None;
        }
        // in lowest terms (products are not reduced), then
        // √(n2/d2) = √(n2·d2)/d2 = (s/d2)·√(w/s²)
        let g = n2.iter().fold(d2.clone(), |g, c| g.gcd(c));
        let (n2, d2): (Vec<BigInt>, BigInt) = (n2.iter().map(|c| c / &g).collect(), d2 / &g);
        let d2 = &d2;
        let w: Vec<BigInt> = n2.iter().map(|c| c * d2).collect();
        let content = w.iter().fold(BigInt::zero(), |g, c| g.gcd(c));
        let s = square_root_part(&content);
        let s2 = &s * &s;
        let w: Vec<BigInt> = w.into_iter().map(|c| c / &s2).collect();
        let size = |v: &[BigInt]| {
            (
                v.iter().filter(|c| !c.is_zero()).count(),
                v.iter().map(BigInt::bits).max().unwrap_or(0),
            )
        };
        let ((terms_new, bits_new), (terms_old, bits_old)) = (size(&w), size(r));
        if terms_new > 2 * terms_old || bits_new > bits_old + 32 {
            return None;
        }
        let t = self.shown_square_part(&w);
        let q = Rational::new(s * &t, d2.clone());
        let q = if sign == Ordering::Less { -q } else { q };
        let root = Formula::sqrt(self.element(k - 1, &w, &(&t * &t)));
        Some(self.term(&q, vec![root]))
    }
}

/// The length of the plain form, the measure of which of two forms is simpler.
fn plain_len(f: &Formula) -> usize {
    let mut out = String::new();
    let _ = write_plain(&mut out, f);
    out.chars().count()
}

/// The largest s with s² | n (n ≠ 0), by factoring when |n| fits in 64 bits (1 otherwise).
fn square_root_part(n: &BigInt) -> BigInt {
    let Some(m) = n.abs().to_u64() else {
        return BigInt::one();
    };
    if m == 0 {
        return BigInt::one();
    }
    cyclotomic::factorize(m)
        .into_iter()
        .fold(BigInt::one(), |s, (p, e)| s * BigInt::from(p).pow(e / 2))
}

/// A value: its terms over the field's basis (see the module docs); `invalid` for an invalid
/// value.
impl ToFormula for Real {
    fn to_formula(&self) -> Formula {
        match self.repr() {
            Repr::Invalid(_) => Formula::sym(Symbol::from_static(r"\text{invalid}", "invalid")),
            Repr::Value { tower, num, den } => {
                let view = View::new(tower);
                view.element(view.gens.len(), num, den)
            }
        }
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        definitions([self])
    }
}

/// The plain form (`sqrt(2 + sqrt(2))/2`, `c^2 - 1/2`); an invalid value prints its error.
impl fmt::Display for Real {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.check() {
            Err(e) => write!(f, "invalid value: {e}"),
            Ok(()) => write_plain(f, &self.to_formula()),
        }
    }
}

/// `Σ c_e·x^e = 0`, highest degree first, from integer coefficients (low to high).
fn equation(coefficients: &[BigInt], symbol: &Symbol) -> Formula {
    let terms = coefficients.iter().enumerate().rev().map(|(e, c)| {
        let x = Formula::sym(symbol.clone());
        let power = match e {
            0 => Formula::one(),
            1 => x,
            _ => Formula::pow(x, Formula::int(e as u64)),
        };
        Formula::product([Formula::int(c.clone()), power])
    });
    Formula::equals([Formula::sum(terms), Formula::zero()])
}

/// `cos(2πk/N)` reduced, as one symbol: `\cos\frac{2\pi}{7}` / `cos(2*pi/7)`.
fn cos_of_turn(n: u64) -> Formula {
    let (p, q) = if n % 2 == 0 { (1, n / 2) } else { (2, n) };
    let (latex_num, plain_num, text_num) = if p == 1 {
        (r"\pi".to_string(), "pi".to_string(), "π".to_string())
    } else {
        (format!(r"{p}\pi"), format!("{p}*pi"), format!("{p}π"))
    };
    let (latex, plain, text) = if q == 1 {
        (
            format!(r"\cos {latex_num}"),
            format!("cos({plain_num})"),
            format!("cos({text_num})"),
        )
    } else {
        (
            format!(r"\cos\frac{{{latex_num}}}{{{q}}}"),
            format!("cos({plain_num}/{q})"),
            format!("cos({text_num}/{q})"),
        )
    };
    Formula::sym(Symbol::new(latex, plain).with_text(text))
}

/// The definition of the bottom generator `b` of `tower`.
fn bottom_definition(tower: &Tower, b: &Bottom) -> GeneratorDefinition {
    let symbol = generator_symbol(b);
    // the shown symbol is θ/s, θ the bottom's generator: its f64 value, correctly rounded
    let approximation = tower.truncated(0, "rendering").map_or(f64::NAN, |bottom| {
        let mut unit = vec![BigInt::zero(); bottom.degree()];
        if let Some(x) = unit.get_mut(1) {
            *x = BigInt::one();
        }
        Real::from_tower_coefficients(bottom, unit, generator_scale(b)).to_f64()
    });
    match &b.kind {
        BottomKind::Cyclotomic(n) => {
            // Ψ_N(2c) = Σ ψ_e 2^e c^e, made primitive
            let mut coefficients: Vec<BigInt> = b
                .minpoly
                .iter()
                .enumerate()
                .map(|(e, c)| c * BigInt::from(2).pow(e as u32))
                .collect();
            let content = coefficients
                .iter()
                .fold(BigInt::zero(), |g, c| g.gcd(c))
                .max(BigInt::one());
            for c in &mut coefficients {
                *c /= &content;
            }
            let x = Formula::sym(symbol.clone());
            GeneratorDefinition {
                value: Some(Formula::equals([x, cos_of_turn(*n)])),
                equation: equation(&coefficients, &symbol),
                root_index: b.minpoly.len().saturating_sub(2),
                approximation,
                symbol,
            }
        }
        BottomKind::Root { poly, index } => {
            let (_, ints) = poly.primitive_ints();
            GeneratorDefinition {
                value: None,
                equation: equation(&ints, &symbol),
                root_index: *index,
                approximation,
                symbol,
            }
        }
    }
}

/// Whether the symbol `s` occurs in `f`.
fn mentions(f: &Formula, s: &Symbol) -> bool {
    match f {
        Formula::Sym(x) => x == s,
        Formula::Int(_) | Formula::Decimal(_) => false,
        Formula::Sum(v) | Formula::Product(v) | Formula::Dot(v) | Formula::Equals(v) => {
            v.iter().any(|x| mentions(x, s))
        }
        Formula::Neg(x) | Formula::Sqrt(x) | Formula::Accent(_, x) | Formula::Group(x) => {
            mentions(x, s)
        }
        Formula::Frac { num: a, den: b }
        | Formula::Pow { base: a, exp: b }
        | Formula::Sub { base: a, script: b } => mentions(a, s) || mentions(b, s),
        Formula::Call { name, arg } => name == s || mentions(arg, s),
        Formula::Tuple { items, .. } => items.iter().any(|x| mentions(x, s)),
    }
}

/// The definitions of the named generators that appear when `values` are rendered, one per
/// distinct bottom field, in order of first appearance (a value whose rendering does not use
/// its field's generator, such as √7 in ℚ(cos(π/14)), needs none).
///
/// # Examples
/// ```
/// use exactdq::render::{definitions, latex, plain};
/// use exactdq::scalar::Real;
/// let c = Real::cos_pi(2, 7)?;
/// assert_eq!(plain(&c), "c");
/// let defs = definitions([&c]);
/// let text: Vec<String> = defs[0].formulas().iter().map(plain).collect();
/// assert_eq!(text, ["c = cos(2*pi/7)", "8*c^3 + 4*c^2 - 4*c - 1 = 0"]);
/// assert_eq!(latex(&defs[0].formulas()[0]), r"c = \cos\frac{2\pi}{7}");
/// # Ok::<(), exactdq::Error>(())
/// ```
#[must_use]
pub fn definitions<'a>(values: impl IntoIterator<Item = &'a Real>) -> Vec<GeneratorDefinition> {
    let mut seen: Vec<(BottomKind, Vec<BigInt>)> = Vec::new();
    let mut out = Vec::new();
    for v in values {
        let Some((t, b)) = v.tower().and_then(|t| Some((t, t.bottom()?))) else {
            continue;
        };
        if seen.iter().any(|(k, p)| *k == b.kind && *p == b.minpoly)
            || !mentions(&v.to_formula(), &generator_symbol(b))
        {
            continue;
        }
        seen.push((b.kind.clone(), b.minpoly.clone()));
        out.push(bottom_definition(t, b));
    }
    out
}

impl Real {
    /// The definitions of the named generator in this value's rendering (empty when the value
    /// is written in radicals alone); see [`definitions`].
    ///
    /// # Examples
    /// ```
    /// use exactdq::render::plain;
    /// use exactdq::scalar::Real;
    /// let d = Real::cos_pi(2, 9)?.definitions();
    /// assert_eq!(plain(&d[0].formulas()[0]), "c = cos(2*pi/9)");
    /// assert_eq!(plain(&d[0].equation), "8*c^3 - 6*c + 1 = 0");
    /// assert!(Real::sqrt_of(2).definitions().is_empty());
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn definitions(&self) -> Vec<GeneratorDefinition> {
        definitions([self])
    }
}

#[cfg(test)]
mod tests;

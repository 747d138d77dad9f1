//! The format-neutral presentation tree, and the conversion of every value type into it.
//!
//! A [`Formula`] says *what* is shown (sums of signed products of factors, fractions, roots,
//! symbols with sub- and superscripts), never *how* a backend spells it. The smart
//! constructors ([`Formula::sum`], [`Formula::product`], [`Formula::negate`], …) apply the
//! simplification rules once, for every backend: zeros are dropped, unit factors are dropped,
//! signs are lifted to the front of a product and folded into the sum around it.
//!
//! Parentheses are not stored: each backend asks [`needs_parens`] (the one place where
//! precedence is decided) whether a child needs them in its slot.

use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::scalar::{Quadratic, Rational};
use num_bigint::BigInt;
use num_traits::{FromPrimitive, One, Signed as _, Zero};
use std::borrow::Cow;

/// A named symbol (`ε`, `i`, `\alpha`, …) with its spelling in each backend.
///
/// The LaTeX spelling is a LaTeX fragment (`\varepsilon`); the plain spelling is an identifier
/// of the expression language (`eps`).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Symbol {
    latex: Cow<'static, str>,
    plain: Cow<'static, str>,
}

impl Symbol {
    /// The dual unit ε (ε² = 0): `\varepsilon` in LaTeX, `eps` in plain text.
    pub const EPSILON: Symbol = Symbol::from_static(r"\varepsilon", "eps");
    /// The quaternion unit `i`.
    pub const I: Symbol = Symbol::from_static("i", "i");
    /// The quaternion unit `j`.
    pub const J: Symbol = Symbol::from_static("j", "j");
    /// The quaternion unit `k`.
    pub const K: Symbol = Symbol::from_static("k", "k");

    /// A symbol from static spellings, usable in `const` items.
    #[must_use]
    pub const fn from_static(latex: &'static str, plain: &'static str) -> Self {
        Symbol {
            latex: Cow::Borrowed(latex),
            plain: Cow::Borrowed(plain),
        }
    }

    /// A symbol with the given LaTeX and plain-text spellings.
    #[must_use]
    pub fn new(latex: impl Into<Cow<'static, str>>, plain: impl Into<Cow<'static, str>>) -> Self {
        Symbol {
            latex: latex.into(),
            plain: plain.into(),
        }
    }

    /// The LaTeX spelling, e.g. `\varepsilon`.
    #[must_use]
    pub fn latex(&self) -> &str {
        &self.latex
    }

    /// The plain-text spelling, e.g. `eps`.
    #[must_use]
    pub fn plain(&self) -> &str {
        &self.plain
    }
}

/// An accent over a symbol, as used for the three conjugates (ᾱ, α̂, α̃).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Accent {
    /// A bar: `\bar{x}` / `bar(x)`.
    Bar,
    /// A hat: `\hat{x}` / `hat(x)`.
    Hat,
    /// A tilde: `\tilde{x}` / `tilde(x)`.
    Tilde,
}

impl Accent {
    /// The LaTeX command, e.g. `\bar`.
    #[must_use]
    pub fn latex(self) -> &'static str {
        match self {
            Accent::Bar => r"\bar",
            Accent::Hat => r"\hat",
            Accent::Tilde => r"\tilde",
        }
    }

    /// The plain-text function name, e.g. `bar`.
    #[must_use]
    pub fn plain(self) -> &'static str {
        match self {
            Accent::Bar => "bar",
            Accent::Hat => "hat",
            Accent::Tilde => "tilde",
        }
    }
}

/// A format-neutral presentation tree.
///
/// Build it with the smart constructors ([`Formula::sum`], [`Formula::product`],
/// [`Formula::negate`], [`Formula::int`], …), which apply the simplification rules; the
/// variants can also be built directly, and every backend renders any tree correctly (adding
/// parentheses wherever precedence requires them).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Formula {
    /// An integer literal. The smart constructor [`Formula::int`] keeps it non-negative and
    /// wraps a negative value in [`Formula::Neg`]; a negative `Int` still renders correctly.
    Int(BigInt),
    /// A non-negative decimal literal, exactly as written (e.g. `0.8660254037844386`).
    Decimal(String),
    /// A symbol.
    Sym(Symbol),
    /// A sum of terms, joined by `+`; a term that is a negation ([`Formula::Neg`], or a
    /// negative [`Formula::Int`]) is joined by `-` instead. The empty sum is `0`.
    Sum(Vec<Formula>),
    /// A unary minus.
    Neg(Box<Formula>),
    /// An implicit product (juxtaposition in LaTeX, `*` in plain text). The empty product is
    /// `1`.
    Product(Vec<Formula>),
    /// An explicit product (`\cdot` in LaTeX, `*` in plain text), e.g. `\alpha_t \cdot \alpha_r`.
    Dot(Vec<Formula>),
    /// A fraction.
    Frac {
        /// The numerator.
        num: Box<Formula>,
        /// The denominator.
        den: Box<Formula>,
    },
    /// A square root.
    Sqrt(Box<Formula>),
    /// A power (superscript).
    Pow {
        /// The base.
        base: Box<Formula>,
        /// The exponent.
        exp: Box<Formula>,
    },
    /// A subscript, e.g. `\alpha_t`.
    Sub {
        /// The symbol carrying the subscript.
        base: Box<Formula>,
        /// The subscript.
        script: Box<Formula>,
    },
    /// An accent over its body, e.g. `\tilde{\alpha}`.
    Accent(Accent, Box<Formula>),
    /// Explicit parentheses, shown whatever the precedence.
    Group(Box<Formula>),
    /// A chain of equalities `a = b = c`.
    Equals(Vec<Formula>),
}

/// # Smart constructors
impl Formula {
    /// The integer `n`; a negative `n` becomes `Neg(Int(|n|))`.
    #[must_use]
    pub fn int(n: impl Into<BigInt>) -> Formula {
        let n = n.into();
        if n.is_negative() {
            Formula::Neg(Box::new(Formula::Int(-n)))
        } else {
            Formula::Int(n)
        }
    }

    /// `0`.
    #[must_use]
    pub fn zero() -> Formula {
        Formula::Int(BigInt::zero())
    }

    /// `1`.
    #[must_use]
    pub fn one() -> Formula {
        Formula::Int(BigInt::one())
    }

    /// The symbol `s`.
    #[must_use]
    pub fn sym(s: Symbol) -> Formula {
        Formula::Sym(s)
    }

    /// `num / den` (no simplification).
    #[must_use]
    pub fn frac(num: Formula, den: Formula) -> Formula {
        Formula::Frac {
            num: Box::new(num),
            den: Box::new(den),
        }
    }

    /// `√x`.
    #[must_use]
    pub fn sqrt(x: Formula) -> Formula {
        Formula::Sqrt(Box::new(x))
    }

    /// `base^exp`.
    #[must_use]
    pub fn pow(base: Formula, exp: Formula) -> Formula {
        Formula::Pow {
            base: Box::new(base),
            exp: Box::new(exp),
        }
    }

    /// `base_script`.
    #[must_use]
    pub fn subscript(base: Formula, script: Formula) -> Formula {
        Formula::Sub {
            base: Box::new(base),
            script: Box::new(script),
        }
    }

    /// `body` under `accent`.
    #[must_use]
    pub fn accent(accent: Accent, body: Formula) -> Formula {
        Formula::Accent(accent, Box::new(body))
    }

    /// `(x)`, with parentheses whatever the precedence.
    #[must_use]
    pub fn group(x: Formula) -> Formula {
        Formula::Group(Box::new(x))
    }

    /// The explicit product `a · b · …` (no simplification).
    #[must_use]
    pub fn dot(factors: impl IntoIterator<Item = Formula>) -> Formula {
        Formula::Dot(factors.into_iter().collect())
    }

    /// The chain `a = b = …`.
    #[must_use]
    pub fn equals(sides: impl IntoIterator<Item = Formula>) -> Formula {
        Formula::Equals(sides.into_iter().collect())
    }

    /// `-self`, simplified: `-0 = 0`, `-(-x) = x`, and a negative integer `-n` becomes `n`.
    #[must_use]
    pub fn negate(self) -> Formula {
        match self {
            f if f.is_zero() => f,
            Formula::Neg(x) => *x,
            Formula::Int(n) if n.is_negative() => Formula::Int(-n),
            f => Formula::Neg(Box::new(f)),
        }
    }

    /// The sum of `terms`, simplified: zero terms are dropped, nested sums are flattened, the
    /// empty sum is `0` and a one-term sum is that term.
    #[must_use]
    pub fn sum(terms: impl IntoIterator<Item = Formula>) -> Formula {
        let mut out = Vec::new();
        for term in terms {
            match term {
                t if t.is_zero() => {}
                Formula::Sum(inner) => out.extend(inner),
                t => out.push(t),
            }
        }
        match out.len() {
            0 => Formula::zero(),
            1 => out.pop().unwrap_or_else(Formula::zero),
            _ => Formula::Sum(out),
        }
    }

    /// The implicit product of `factors`, simplified: a zero factor makes it `0`, unit factors
    /// are dropped, the signs of the factors are lifted in front of the product, nested
    /// products are flattened, the empty product is `1` and a one-factor product is that
    /// factor. The factors keep their order (coefficient first, then the units).
    #[must_use]
    pub fn product(factors: impl IntoIterator<Item = Formula>) -> Formula {
        let mut negative = false;
        let mut out = Vec::new();
        for factor in factors {
            if factor.is_zero() {
                return Formula::zero();
            }
            let (minus, magnitude) = factor.into_sign();
            negative ^= minus;
            match magnitude {
                m if m.is_one() => {}
                Formula::Product(inner) => out.extend(inner),
                m => out.push(m),
            }
        }
        let body = match out.len() {
            0 => Formula::one(),
            1 => out.pop().unwrap_or_else(Formula::one),
            _ => Formula::Product(out),
        };
        if negative { body.negate() } else { body }
    }

    /// `a + bε`, the dual number with real part `a` and dual part `b`.
    #[must_use]
    pub fn dual(a: Formula, b: Formula) -> Formula {
        Formula::sum([a, Formula::product([b, Formula::Sym(Symbol::EPSILON)])])
    }

    /// `w + x i + y j + z k`.
    #[must_use]
    pub fn quaternion(w: Formula, x: Formula, y: Formula, z: Formula) -> Formula {
        Formula::sum([
            w,
            Formula::product([x, Formula::Sym(Symbol::I)]),
            Formula::product([y, Formula::Sym(Symbol::J)]),
            Formula::product([z, Formula::Sym(Symbol::K)]),
        ])
    }
}

/// `-f`, the same as [`Formula::negate`].
impl std::ops::Neg for Formula {
    type Output = Formula;

    fn neg(self) -> Formula {
        self.negate()
    }
}

/// # Inspection
impl Formula {
    /// Whether this is the literal `0` (also the empty sum).
    #[must_use]
    pub fn is_zero(&self) -> bool {
        match self {
            Formula::Int(n) => n.is_zero(),
            Formula::Sum(terms) => terms.is_empty(),
            _ => false,
        }
    }

    /// Whether this is the literal `1` (also the empty product).
    #[must_use]
    pub fn is_one(&self) -> bool {
        match self {
            Formula::Int(n) => n.is_one(),
            Formula::Product(factors) => factors.is_empty(),
            _ => false,
        }
    }

    /// Whether this is shown with a leading minus sign (a negation or a negative integer).
    #[must_use]
    pub fn is_negation(&self) -> bool {
        self.negated_operand().is_some()
    }

    /// For a negation `-x` (or a negative integer), the operand `x`.
    pub(crate) fn negated_operand(&self) -> Option<Cow<'_, Formula>> {
        match self {
            Formula::Neg(x) => Some(Cow::Borrowed(x)),
            Formula::Int(n) if n.is_negative() => Some(Cow::Owned(Formula::Int(-n))),
            _ => None,
        }
    }

    /// Splits off a leading minus sign: `(true, x)` for `-x`, `(false, self)` otherwise.
    #[must_use]
    pub fn into_sign(self) -> (bool, Formula) {
        match self {
            Formula::Neg(x) => (true, *x),
            Formula::Int(n) if n.is_negative() => (true, Formula::Int(-n)),
            f => (false, f),
        }
    }
}

/// How tightly a formula binds, from loosest to tightest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Prec {
    /// `a = b`.
    Relation,
    /// `a + b`, `a - b`.
    Sum,
    /// `-a`.
    Neg,
    /// `a b`, `a \cdot b`, and `a/b` when written inline.
    Product,
    /// `a^b`, and a stacked fraction.
    Power,
    /// Literals, symbols, roots, groups: never need parentheses.
    Atom,
}

/// How a backend writes fractions, which decides their precedence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum FracLayout {
    /// `\frac{a}{b}`: the braces delimit both parts.
    Stacked,
    /// `a/b`: binds like a product.
    Inline,
}

/// The position of a child inside its parent, which decides how tightly the child must bind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Slot {
    /// The whole formula, or any delimited position (inside braces, a root, a group).
    Top,
    /// A side of an equality.
    RelationSide,
    /// A term of a sum (not a negated one: its operand is in [`Slot::NegOperand`]).
    SumTerm,
    /// The operand of a unary minus.
    NegOperand,
    /// A factor of a product.
    Factor,
    /// The numerator of a fraction.
    FracNum,
    /// The denominator of a fraction.
    FracDen,
    /// The base of a power or of a subscript.
    Base,
    /// An exponent or a subscript.
    Script,
}

impl Formula {
    /// The precedence of this formula's outermost operator.
    pub(crate) fn precedence(&self, layout: FracLayout) -> Prec {
        match self {
            Formula::Int(n) if n.is_negative() => Prec::Neg,
            Formula::Int(_)
            | Formula::Decimal(_)
            | Formula::Sym(_)
            | Formula::Sqrt(_)
            | Formula::Sub { .. }
            | Formula::Accent(..)
            | Formula::Group(_) => Prec::Atom,
            Formula::Sum(terms) if terms.is_empty() => Prec::Atom,
            Formula::Sum(_) => Prec::Sum,
            Formula::Neg(_) => Prec::Neg,
            Formula::Product(factors) | Formula::Dot(factors) if factors.is_empty() => Prec::Atom,
            Formula::Product(_) | Formula::Dot(_) => Prec::Product,
            Formula::Frac { .. } => match layout {
                FracLayout::Stacked => Prec::Power,
                FracLayout::Inline => Prec::Product,
            },
            Formula::Pow { .. } => Prec::Power,
            Formula::Equals(_) => Prec::Relation,
        }
    }
}

impl Slot {
    /// The loosest precedence a child in this slot may have without parentheses.
    fn min_precedence(self, layout: FracLayout) -> Prec {
        let delimited = layout == FracLayout::Stacked;
        match self {
            Slot::Top => Prec::Relation,
            Slot::RelationSide => Prec::Sum,
            Slot::SumTerm => Prec::Neg,
            Slot::NegOperand | Slot::Factor => Prec::Product,
            Slot::FracNum if delimited => Prec::Relation,
            Slot::FracNum => Prec::Product,
            Slot::FracDen if delimited => Prec::Relation,
            Slot::FracDen => Prec::Power,
            Slot::Base => Prec::Atom,
            Slot::Script if delimited => Prec::Relation,
            Slot::Script => Prec::Atom,
        }
    }
}

/// Whether `child` needs parentheses in `slot`: the single precedence rule every backend uses.
pub(crate) fn needs_parens(child: &Formula, slot: Slot, layout: FracLayout) -> bool {
    child.precedence(layout) < slot.min_precedence(layout)
}

/// Conversion of a value into its presentation.
///
/// Implemented for the scalars ([`Rational`], [`Quadratic`], `f64`), the algebras
/// ([`Dual`], [`Quaternion`], [`DualQuaternion`]) over any `T: ToFormula`, and [`Formula`]
/// itself. Every backend ([`latex`](fn@super::latex), [`plain`](fn@super::plain), `Display`) goes
/// through it, so a value looks the same, rule for rule, in every format.
pub trait ToFormula {
    /// The presentation of `self`.
    fn to_formula(&self) -> Formula;
}

impl ToFormula for Formula {
    fn to_formula(&self) -> Formula {
        self.clone()
    }
}

impl<T: ToFormula + ?Sized> ToFormula for &T {
    fn to_formula(&self) -> Formula {
        (**self).to_formula()
    }
}

/// `n/d` for a non-negative reduced fraction, `n` alone when `d = 1`.
fn fraction(num: &BigInt, den: &BigInt) -> Formula {
    if den.is_one() {
        Formula::Int(num.clone())
    } else {
        Formula::frac(Formula::Int(num.clone()), Formula::Int(den.clone()))
    }
}

/// A rational number: `0`, `n`, `\frac{n}{d}`, with a leading minus when negative.
impl ToFormula for Rational {
    fn to_formula(&self) -> Formula {
        let magnitude = fraction(&self.numer().abs(), self.denom());
        if self.is_negative() {
            magnitude.negate()
        } else {
            magnitude
        }
    }
}

/// `b√D` as a single signed term: `√D`, `p√D`, `√D/q`, `p√D/q`.
fn surd_term<const D: i64>(b: &Rational) -> Formula {
    let root = Formula::sqrt(Formula::int(D));
    let num = Formula::product([Formula::Int(b.numer().abs()), root]);
    let magnitude = if b.denom().is_one() {
        num
    } else {
        Formula::frac(num, Formula::Int(b.denom().clone()))
    };
    if b.is_negative() {
        magnitude.negate()
    } else {
        magnitude
    }
}

/// `a + b√D`: the rational part, then the surd term, each omitted when zero.
impl<const D: i64> ToFormula for Quadratic<D> {
    fn to_formula(&self) -> Formula {
        Formula::sum([
            self.rational_part().to_formula(),
            surd_term::<D>(&self.surd_part()),
        ])
    }
}

/// An `f64`: integral values as integers, others as Rust's shortest round-trip decimal;
/// `-0.0` is `0`; NaN and the infinities as symbols.
impl ToFormula for f64 {
    fn to_formula(&self) -> Formula {
        let x = *self;
        if x.is_nan() {
            return Formula::Sym(Symbol::from_static(r"\mathrm{NaN}", "NaN"));
        }
        if x < 0.0 {
            return (-x).to_formula().negate();
        }
        if x.is_infinite() {
            return Formula::Sym(Symbol::from_static(r"\infty", "inf"));
        }
        let integral = if x.fract() == 0.0 {
            BigInt::from_f64(x)
        } else {
            None
        };
        if let Some(n) = integral {
            return Formula::Int(n);
        }
        Formula::Decimal(format!("{x}"))
    }
}

/// `a + bε`.
impl<T: ToFormula> ToFormula for Dual<T> {
    fn to_formula(&self) -> Formula {
        Formula::dual(self.real.to_formula(), self.dual.to_formula())
    }
}

/// `w + x i + y j + z k`.
impl<T: ToFormula> ToFormula for Quaternion<T> {
    fn to_formula(&self) -> Formula {
        Formula::quaternion(
            self.w.to_formula(),
            self.x.to_formula(),
            self.y.to_formula(),
            self.z.to_formula(),
        )
    }
}

/// The paper's layout, [`Layout::Paper`].
impl<T: ToFormula> ToFormula for DualQuaternion<T> {
    fn to_formula(&self) -> Formula {
        dual_quaternion_formula(self, Layout::Paper)
    }
}

/// How a dual quaternion `r + εd` is laid out.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Layout {
    /// The paper's layout (the default): the scalar part as a dual number, then for each unit
    /// a dual-number coefficient, `(a + bε) + (c + dε) i + …`.
    #[default]
    Paper,
    /// Eight separate terms in the order `1, i, j, k, ε, εi, εj, εk`:
    /// `a + b i + c j + d k + eε + fε i + gε j + hε k`.
    Terms,
    /// Two quaternions, `r + ε(d)`; the parentheses are dropped when `d` is a single literal
    /// or symbol.
    Parts,
}

/// The presentation of `dq` in the chosen `layout`.
#[must_use]
pub fn dual_quaternion_formula<T: ToFormula>(dq: &DualQuaternion<T>, layout: Layout) -> Formula {
    let (r, d) = (&dq.real, &dq.dual);
    let eps = || Formula::Sym(Symbol::EPSILON);
    match layout {
        Layout::Paper => Formula::quaternion(
            Formula::dual(r.w.to_formula(), d.w.to_formula()),
            Formula::dual(r.x.to_formula(), d.x.to_formula()),
            Formula::dual(r.y.to_formula(), d.y.to_formula()),
            Formula::dual(r.z.to_formula(), d.z.to_formula()),
        ),
        Layout::Terms => {
            let eps_unit =
                |coef: Formula, unit: Symbol| Formula::product([coef, eps(), Formula::Sym(unit)]);
            Formula::sum([
                r.to_formula(),
                Formula::product([d.w.to_formula(), eps()]),
                eps_unit(d.x.to_formula(), Symbol::I),
                eps_unit(d.y.to_formula(), Symbol::J),
                eps_unit(d.z.to_formula(), Symbol::K),
            ])
        }
        Layout::Parts => {
            let d = d.to_formula();
            let dual_part = match d.clone().into_sign().1 {
                // a number: coefficient first, as in a dual number (`\frac{1}{2}\varepsilon`)
                Formula::Int(_) | Formula::Decimal(_) | Formula::Frac { .. } | Formula::Sqrt(_) => {
                    Formula::product([d, eps()])
                }
                // a single unit: `\varepsilon i`
                Formula::Sym(_) => Formula::product([eps(), d]),
                _ => Formula::Product(vec![eps(), Formula::group(d)]),
            };
            Formula::sum([r.to_formula(), dual_part])
        }
    }
}

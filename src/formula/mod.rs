//! The format-neutral presentation tree, and the conversion of every value type into it.
//!
//! A [`Formula`] says *what* is shown (sums of signed products of factors, fractions, roots,
//! symbols with sub- and superscripts), never *how* a backend spells it. The smart
//! constructors ([`Formula::sum`], [`Formula::product`], [`Formula::negate`], …) apply the
//! simplification rules once, for every backend: zeros are dropped, unit factors are dropped,
//! signs are lifted to the front of a product and folded into the sum around it.
//!
//! Parentheses are not stored: each backend asks `needs_parens` (the one place where
//! precedence is decided) whether a child needs them in its slot.
//!
//! # Depth
//!
//! The walks over a tree (the backends, the line breaker, [`Formula::substitute`], dropping)
//! recurse once per level, so every tree the crate builds from input is kept shallow: a sum or
//! a product is one flat list however long, a long chain of divisions is written flat
//! (`crate::language`'s rule builder), and the nesting left comes from what the input nests
//! (brackets, calls, powers, unary minus), which the readers bound by
//! [`LanguageLimits::max_depth`](crate::language::LanguageLimits::max_depth) (200); a value's
//! tree is as deep as its field's tower, a few levels. A tree built by hand may be as deep as
//! its builder likes, but the walks need stack in proportion.
//!
//! This module sits below the trace layer (a derivation step's rule is a `Formula` over named
//! inputs) and knows only the number and algebra types; the backends that spell a tree
//! (LaTeX, plain syntax, Unicode text) are in [`render`](crate::render); a user imports these
//! types from here.

use num_bigint::BigInt;
use num_traits::{One, Signed as _, Zero};
use std::borrow::Cow;

mod angles;
mod convert;
mod definition;
mod precedence;
mod real;
mod substitute;

pub use angles::{MAX_ANGLE_TERMS, angles_in_scope, with_angles};
pub(crate) use angles::{clear_angles, note_angle};
pub use convert::{Layout, ToFormula, dual_quaternion_formula};
pub(crate) use convert::{angle_formula, matrix_formula};
pub use definition::{GeneratorDefinition, definitions_of};
pub(crate) use definition::{ROOT_OF, merge_definitions, stated_definitions};
pub use precedence::FracLayout;
pub(crate) use precedence::{Prec, Slot, needs_parens};
pub use real::definitions;
pub(crate) use real::quadratic_plain;
pub use substitute::{GeneratorNames, Named, numbered};

/// A named symbol (`ε`, `i`, `\alpha`, …) with its spelling in each backend.
///
/// The LaTeX spelling is a LaTeX fragment (`\varepsilon`); the plain spelling is an identifier
/// of the expression language (`eps`); the text spelling is what a reader sees in a terminal
/// (`ε`). Symbols made from user text ([`Symbol::user`]) are escaped, so no name can inject
/// LaTeX.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Symbol {
    latex: Cow<'static, str>,
    plain: Cow<'static, str>,
    text: Cow<'static, str>,
}

impl Symbol {
    /// The dual unit ε (ε² = 0): `\varepsilon` in LaTeX, `eps` in plain text.
    pub const EPSILON: Symbol = Symbol::spelled(r"\varepsilon", "eps", "ε");
    /// The quaternion unit `i`.
    pub const I: Symbol = Symbol::from_static("i", "i");
    /// The quaternion unit `j`.
    pub const J: Symbol = Symbol::from_static("j", "j");
    /// The quaternion unit `k`.
    pub const K: Symbol = Symbol::from_static("k", "k");

    /// A symbol from static spellings, usable in `const` items; the text spelling is the plain
    /// one.
    ///
    /// The LaTeX spelling is written out as given: use it only for spellings written in the
    /// program, never for user input (that is [`Symbol::user`]).
    #[must_use]
    pub const fn from_static(latex: &'static str, plain: &'static str) -> Self {
        Symbol::spelled(latex, plain, plain)
    }

    /// A symbol from static LaTeX, plain and text spellings, usable in `const` items, e.g.
    /// `Symbol::spelled(r"\alpha", "alpha", "α")`. Not for user input (see [`Symbol::user`]).
    #[must_use]
    pub const fn spelled(latex: &'static str, plain: &'static str, text: &'static str) -> Self {
        Symbol {
            latex: Cow::Borrowed(latex),
            plain: Cow::Borrowed(plain),
            text: Cow::Borrowed(text),
        }
    }

    /// A symbol with the given LaTeX and plain-text spellings (the text spelling is the plain
    /// one). The LaTeX spelling is trusted: for user input use [`Symbol::user`].
    #[must_use]
    pub fn new(latex: impl Into<Cow<'static, str>>, plain: impl Into<Cow<'static, str>>) -> Self {
        let plain = plain.into();
        Symbol {
            latex: latex.into(),
            text: plain.clone(),
            plain,
        }
    }

    /// A symbol named by user text, escaped for every backend: in LaTeX every character that
    /// LaTeX would interpret is shown as itself (a name like `\input{secrets.tex}` or
    /// `}\end{document}` appears as text), in plain syntax the name becomes an identifier
    /// (other characters turn into `_u…`), and the text spelling is the name with its control
    /// characters made visible (`\r` as `␍`, ESC as `\u{1b}`; bidirectional controls too).
    ///
    /// # Examples
    /// ```
    /// use exactdq::formula::Symbol;
    /// let s = Symbol::user(r"\input{secrets.tex}");
    /// assert_eq!(s.latex(), r"\mathrm{\backslash{}input\{secrets.tex\}}");
    /// assert_eq!(s.plain(), "_u005cinput_u007bsecrets_u002etex_u007d");
    /// assert_eq!(Symbol::user("p").latex(), "p");
    /// assert_eq!(Symbol::user("α").latex(), r"\alpha");
    /// ```
    #[must_use]
    pub fn user(name: &str) -> Self {
        Symbol {
            latex: Cow::Owned(crate::escape::latex_math_name(name)),
            plain: Cow::Owned(crate::escape::plain_identifier(name)),
            text: Cow::Owned(crate::escape::visible(name).into_owned()),
        }
    }

    /// The same symbol with another text (Unicode) spelling, e.g. `cos(2π/7)` where the plain
    /// one is `cos(2*pi/7)`.
    #[must_use]
    pub fn with_text(mut self, text: impl Into<Cow<'static, str>>) -> Self {
        self.text = text.into();
        self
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

    /// The text (Unicode) spelling, e.g. `ε`.
    #[must_use]
    pub fn text(&self) -> &str {
        &self.text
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

    /// The Unicode combining character that puts this accent on the letter before it
    /// (U+0304 macron, U+0302 circumflex, U+0303 tilde): `ᾱ`, `α̂`, `α̃`.
    #[must_use]
    pub fn combining(self) -> char {
        match self {
            Accent::Bar => '\u{304}',
            Accent::Hat => '\u{302}',
            Accent::Tilde => '\u{303}',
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
    /// A function applied to an argument, e.g. `\cos\left(x\right)` / `cos(x)`.
    Call {
        /// The function's name (`\cos` / `cos`).
        name: Symbol,
        /// The argument; a [`Formula::Tuple`] with [`Delim::Round`] is the list of several
        /// arguments (`root_of(p, 1)`).
        arg: Box<Formula>,
    },
    /// A list of items between delimiters, e.g. the point `\left[4, 2, 2\right]` or the vector
    /// `\left(1, 2, 3\right)`.
    Tuple {
        /// The delimiters.
        delim: Delim,
        /// The items.
        items: Vec<Formula>,
    },
}

/// The delimiters of a [`Formula::Tuple`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Delim {
    /// `(a, b, c)`.
    Round,
    /// `[a, b, c]`.
    Square,
    /// A matrix, its items the rows (each a [`Delim::Square`] tuple): `[[a, b], [c, d]]` in
    /// plain syntax and text, a `pmatrix` in LaTeX.
    Matrix,
}

impl Delim {
    /// The opening and closing characters.
    #[must_use]
    pub fn chars(self) -> (char, char) {
        match self {
            Delim::Round => ('(', ')'),
            Delim::Square | Delim::Matrix => ('[', ']'),
        }
    }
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

    /// The function `name` applied to `arg`.
    #[must_use]
    pub fn call(name: Symbol, arg: Formula) -> Formula {
        Formula::Call {
            name,
            arg: Box::new(arg),
        }
    }

    /// The list `items` between `delim`.
    #[must_use]
    pub fn tuple(delim: Delim, items: impl IntoIterator<Item = Formula>) -> Formula {
        Formula::Tuple {
            delim,
            items: items.into_iter().collect(),
        }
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

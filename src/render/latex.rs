//! The LaTeX backend: [`Formula`] → LaTeX math-mode source.
//!
//! Spelling (the layout rules themselves live in [`Formula`]'s constructors, see the
//! [module docs](super)):
//!
//! - fractions `\frac{a}{b}`, roots `\sqrt{a}`, parentheses `\left(…\right)`;
//! - sums `a + b`, `a - b`, a leading `-a`;
//! - implicit products by juxtaposition, with a space before a factor that starts with a
//!   letter (`\frac{1}{6} i`, `\varepsilon i`) and ` \cdot ` before one that starts with a
//!   digit (`2 \cdot 3`); explicit products ([`Formula::Dot`]) always with ` \cdot `;
//! - scripts `x_t`, `x^2`, braced when longer than one character (`x_{12}`);
//! - accents `\bar{x}`, `\hat{x}`, `\tilde{x}`; equalities `a = b`.

use crate::formula::{Formula, FracLayout, Slot, ToFormula, needs_parens};
use std::fmt;

/// The LaTeX (math mode) source of `x`, in the paper's layout.
///
/// # Examples
/// ```
/// use exactdq::render::latex;
/// use exactdq::{Q3, Quaternion, rational};
///
/// // α_r of the paper's Example 1: cos(π/6) + sin(π/6)(1/3 i + 2/3 j + 2/3 k)
/// let alpha_r = Quaternion {
///     w: Q3::new(rational(0, 1), rational(1, 2)),
///     x: Q3::new(rational(1, 6), rational(0, 1)),
///     y: Q3::new(rational(1, 3), rational(0, 1)),
///     z: Q3::new(rational(1, 3), rational(0, 1)),
/// };
/// assert_eq!(
///     latex(&alpha_r),
///     r"\frac{\sqrt{3}}{2} + \frac{1}{6} i + \frac{1}{3} j + \frac{1}{3} k"
/// );
/// assert_eq!(latex(&rational(-3, 4)), r"-\frac{3}{4}");
/// ```
#[must_use]
pub fn latex<X: ToFormula + ?Sized>(x: &X) -> String {
    let mut out = String::new();
    // Writing into a `String` cannot fail.
    let _ = write_latex(&mut out, &x.to_formula());
    out
}

/// Writes the LaTeX source of `formula` into `out`.
///
/// # Errors
/// Only the errors of `out` itself.
pub fn write_latex<W: fmt::Write + ?Sized>(out: &mut W, formula: &Formula) -> fmt::Result {
    write_in(out, formula, Slot::Top, FracLayout::Stacked)
}

/// Writes the LaTeX source of `formula` into `out`, with fractions stacked (`\frac{a}{b}`, the
/// default) or inline (`a/b`).
///
/// # Errors
/// Only the errors of `out` itself.
///
/// # Examples
/// ```
/// use exactdq::render::{FracLayout, ToFormula, write_latex_with};
/// use exactdq::{Q3, rational};
/// let x = Q3::new(rational(1, 3), rational(-3, 4)).to_formula();
/// let mut s = String::new();
/// write_latex_with(&mut s, &x, FracLayout::Inline)?;
/// assert_eq!(s, r"1/3 - 3\sqrt{3}/4");
/// # Ok::<(), std::fmt::Error>(())
/// ```
pub fn write_latex_with<W: fmt::Write + ?Sized>(
    out: &mut W,
    formula: &Formula,
    fractions: FracLayout,
) -> fmt::Result {
    write_in(out, formula, Slot::Top, fractions)
}

/// The LaTeX source of `formula`, with fractions stacked or inline ([`write_latex_with`]).
#[must_use]
pub fn latex_with(formula: &Formula, fractions: FracLayout) -> String {
    let mut out = String::new();
    let _ = write_in(&mut out, formula, Slot::Top, fractions);
    out
}

/// A `Display` adapter that shows a value as LaTeX; see [`ToLatex::latex`].
#[derive(Clone, Copy, Debug)]
pub struct Latex<'a, X: ?Sized>(&'a X);

impl<'a, X: ToFormula + ?Sized> Latex<'a, X> {
    /// Wraps `x` for display as LaTeX.
    #[must_use]
    pub fn new(x: &'a X) -> Self {
        Latex(x)
    }
}

impl<X: ToFormula + ?Sized> fmt::Display for Latex<'_, X> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_latex(f, &self.0.to_formula())
    }
}

/// `x.latex()`: displays any [`ToFormula`] value as LaTeX, e.g. `format!("{}", dq.latex())`.
pub trait ToLatex: ToFormula {
    /// A `Display` adapter showing `self` as LaTeX.
    fn latex(&self) -> Latex<'_, Self> {
        Latex(self)
    }
}

impl<X: ToFormula + ?Sized> ToLatex for X {}

/// Writes `f` in `slot`, in `\left(…\right)` when its precedence requires it.
fn write_in<W: fmt::Write + ?Sized>(
    out: &mut W,
    f: &Formula,
    slot: Slot,
    l: FracLayout,
) -> fmt::Result {
    if needs_parens(f, slot, l) {
        out.write_str(r"\left(")?;
        write_bare(out, f, l)?;
        out.write_str(r"\right)")
    } else {
        write_bare(out, f, l)
    }
}

/// `f` rendered alone, into a fresh string.
fn render_in(f: &Formula, slot: Slot, l: FracLayout) -> String {
    let mut s = String::new();
    let _ = write_in(&mut s, f, slot, l);
    s
}

/// Writes a script (`_` or `^` part): bare when one character long, braced otherwise.
fn write_script<W: fmt::Write + ?Sized>(
    out: &mut W,
    script: &Formula,
    l: FracLayout,
) -> fmt::Result {
    let s = render_in(script, Slot::Script, l);
    if s.chars().count() == 1 {
        out.write_str(&s)
    } else {
        write!(out, "{{{s}}}")
    }
}

/// Writes `f` without outer parentheses.
fn write_bare<W: fmt::Write + ?Sized>(out: &mut W, f: &Formula, l: FracLayout) -> fmt::Result {
    match f {
        Formula::Int(n) => write!(out, "{n}"),
        Formula::Decimal(s) => out.write_str(s),
        Formula::Sym(s) => out.write_str(s.latex()),
        Formula::Sum(terms) if terms.is_empty() => out.write_char('0'),
        Formula::Sum(terms) => {
            for (idx, term) in terms.iter().enumerate() {
                match (idx, term.negated_operand()) {
                    (0, Some(x)) => {
                        out.write_char('-')?;
                        write_in(out, &x, Slot::NegOperand, l)?;
                    }
                    (0, None) => write_in(out, term, Slot::SumTerm, l)?,
                    (_, Some(x)) => {
                        out.write_str(" - ")?;
                        write_in(out, &x, Slot::NegOperand, l)?;
                    }
                    (_, None) => {
                        out.write_str(" + ")?;
                        write_in(out, term, Slot::SumTerm, l)?;
                    }
                }
            }
            Ok(())
        }
        Formula::Neg(x) => {
            out.write_char('-')?;
            write_in(out, x, Slot::NegOperand, l)
        }
        Formula::Product(factors) if factors.is_empty() => out.write_char('1'),
        Formula::Product(factors) => {
            for (idx, factor) in factors.iter().enumerate() {
                let s = render_in(factor, Slot::Factor, l);
                if idx > 0 {
                    match s.chars().next() {
                        Some(c) if c.is_ascii_alphabetic() => out.write_char(' ')?,
                        Some(c) if c.is_ascii_digit() || c == '.' => out.write_str(r" \cdot ")?,
                        _ => {}
                    }
                }
                out.write_str(&s)?;
            }
            Ok(())
        }
        Formula::Dot(factors) if factors.is_empty() => out.write_char('1'),
        Formula::Dot(factors) => {
            for (idx, factor) in factors.iter().enumerate() {
                if idx > 0 {
                    out.write_str(r" \cdot ")?;
                }
                write_in(out, factor, Slot::Factor, l)?;
            }
            Ok(())
        }
        Formula::Frac { num, den } if l == FracLayout::Inline => {
            write_in(out, num, Slot::FracNum, l)?;
            out.write_char('/')?;
            write_in(out, den, Slot::FracDen, l)
        }
        Formula::Frac { num, den } => {
            out.write_str(r"\frac{")?;
            write_in(out, num, Slot::FracNum, l)?;
            out.write_str("}{")?;
            write_in(out, den, Slot::FracDen, l)?;
            out.write_char('}')
        }
        Formula::Sqrt(x) => {
            out.write_str(r"\sqrt{")?;
            write_in(out, x, Slot::Top, l)?;
            out.write_char('}')
        }
        Formula::Pow { base, exp } => {
            write_in(out, base, Slot::Base, l)?;
            out.write_char('^')?;
            write_script(out, exp, l)
        }
        Formula::Sub { base, script } => {
            if let Formula::Sub { .. } = **base {
                // `x_a_b` is a LaTeX error ("double subscript"): brace the inner one.
                out.write_char('{')?;
                write_bare(out, base, l)?;
                out.write_char('}')?;
            } else {
                write_in(out, base, Slot::Base, l)?;
            }
            out.write_char('_')?;
            write_script(out, script, l)
        }
        Formula::Accent(accent, body) => {
            write!(out, "{}{{", accent.latex())?;
            write_in(out, body, Slot::Top, l)?;
            out.write_char('}')
        }
        Formula::Group(x) => {
            out.write_str(r"\left(")?;
            write_in(out, x, Slot::Top, l)?;
            out.write_str(r"\right)")
        }
        Formula::Equals(sides) => {
            for (idx, side) in sides.iter().enumerate() {
                if idx > 0 {
                    out.write_str(" = ")?;
                }
                write_in(out, side, Slot::RelationSide, l)?;
            }
            Ok(())
        }
        Formula::Call { name, arg } => {
            out.write_str(name.latex())?;
            out.write_str(r"\left(")?;
            write_in(out, arg, Slot::Top, l)?;
            out.write_str(r"\right)")
        }
        Formula::Tuple { delim, items } => {
            let (open, close) = delim.chars();
            write!(out, r"\left{open}")?;
            for (idx, item) in items.iter().enumerate() {
                if idx > 0 {
                    out.write_str(", ")?;
                }
                write_in(out, item, Slot::Top, l)?;
            }
            write!(out, r"\right{close}")
        }
    }
}

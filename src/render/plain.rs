//! The plain-text backend: [`Formula`] → ASCII text in the expression language's syntax, so
//! printed values parse back; and the `Display` impls of the algebra types, which use it.
//!
//! Syntax:
//!
//! | formula | plain text |
//! |---|---|
//! | integer, decimal | `3`, `0.8660254037844386` |
//! | fraction | `a/b` (`3*sqrt(3)/4`; a compound denominator in parentheses: `1/(2*x)`) |
//! | square root | `sqrt(a)` |
//! | product (implicit or explicit) | `a*b` (`3/4*eps`) |
//! | sum, difference, negation | `a + b`, `a - b`, `-a` |
//! | power, subscript | `a^b`, `a_b` |
//! | accent | `bar(a)`, `hat(a)`, `tilde(a)` |
//! | symbols | `eps` for ε, `i`, `j`, `k` |
//! | parentheses | `(a + b)*i`, only where precedence needs them |
//! | equality | `a = b` |
//!
//! `*` and `/` bind tighter than `+` and `-` and associate to the left; `^` binds tightest.
//! A product of fractions is written without parentheses (`1/2*eps` means `(1/2)*eps`), which
//! is the value intended under left associativity.
//!
//! The `Display` impls of [`Quadratic`], [`Dual`], [`Quaternion`] and [`DualQuaternion`] live
//! here (not beside the types), so the number and algebra layers stay free of presentation.

use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::formula::{Formula, FracLayout, Slot, ToFormula, needs_parens};
use crate::scalar::Quadratic;
use std::fmt;

const LAYOUT: FracLayout = FracLayout::Inline;

/// The plain-text form of `x`, in the expression language's syntax.
///
/// # Examples
/// ```
/// use exactdq::render::plain;
/// use exactdq::{Q3, rational};
///
/// assert_eq!(plain(&Q3::new(rational(4, 3), rational(-1, 1))), "4/3 - sqrt(3)");
/// assert_eq!(plain(&Q3::new(rational(0, 1), rational(-3, 4))), "-3*sqrt(3)/4");
/// ```
#[must_use]
pub fn plain<X: ToFormula + ?Sized>(x: &X) -> String {
    let mut out = String::new();
    // Writing into a `String` cannot fail.
    let _ = write_plain(&mut out, &x.to_formula());
    out
}

/// Writes the plain-text form of `formula` into `out`.
///
/// # Errors
/// Only the errors of `out` itself.
pub fn write_plain<W: fmt::Write + ?Sized>(out: &mut W, formula: &Formula) -> fmt::Result {
    write_in(out, formula, Slot::Top)
}

/// A `Display` adapter that shows a value as plain text; see [`ToPlain::plain`].
#[derive(Clone, Copy, Debug)]
pub struct Plain<'a, X: ?Sized>(&'a X);

impl<'a, X: ToFormula + ?Sized> Plain<'a, X> {
    /// Wraps `x` for display as plain text.
    #[must_use]
    pub fn new(x: &'a X) -> Self {
        Plain(x)
    }
}

impl<X: ToFormula + ?Sized> fmt::Display for Plain<'_, X> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, &self.0.to_formula())
    }
}

/// `x.plain()`: displays any [`ToFormula`] value as plain text (useful for types whose own
/// `Display` is something else, such as `f64` or [`Rational`](crate::Rational)).
pub trait ToPlain: ToFormula {
    /// A `Display` adapter showing `self` as plain text.
    fn plain(&self) -> Plain<'_, Self> {
        Plain(self)
    }
}

impl<X: ToFormula + ?Sized> ToPlain for X {}

/// Plain text, e.g. `(1/3 + sqrt(3))*eps*j`.
impl fmt::Display for Formula {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, self)
    }
}

/// Plain text, e.g. `1/3 + sqrt(3)`, `4/3 - sqrt(3)`, `-3*sqrt(3)/4`.
impl<const D: i64> fmt::Display for Quadratic<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, &self.to_formula())
    }
}

/// Plain text, e.g. `1/6 + (-1/6 - 3*sqrt(3)/4)*eps`.
impl<T: ToFormula> fmt::Display for Dual<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, &self.to_formula())
    }
}

/// Plain text, e.g. `sqrt(3)/2 + 1/6*i + 1/3*j + 1/3*k`.
impl<T: ToFormula> fmt::Display for Quaternion<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, &self.to_formula())
    }
}

/// Plain text in the paper's layout, e.g. `1 + 4*eps*i + 2*eps*j + 2*eps*k`.
impl<T: ToFormula> fmt::Display for DualQuaternion<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, &self.to_formula())
    }
}

/// Writes `f` in `slot`, in parentheses when its precedence requires it.
fn write_in<W: fmt::Write + ?Sized>(out: &mut W, f: &Formula, slot: Slot) -> fmt::Result {
    if needs_parens(f, slot, LAYOUT) {
        out.write_char('(')?;
        write_bare(out, f)?;
        out.write_char(')')
    } else {
        write_bare(out, f)
    }
}

/// Writes the factors of a product joined by `*`.
fn write_factors<W: fmt::Write + ?Sized>(out: &mut W, factors: &[Formula]) -> fmt::Result {
    if factors.is_empty() {
        return out.write_char('1');
    }
    for (idx, factor) in factors.iter().enumerate() {
        if idx > 0 {
            out.write_char('*')?;
        }
        write_in(out, factor, Slot::Factor)?;
    }
    Ok(())
}

/// Writes `f` without outer parentheses.
fn write_bare<W: fmt::Write + ?Sized>(out: &mut W, f: &Formula) -> fmt::Result {
    match f {
        Formula::Int(n) => write!(out, "{n}"),
        Formula::Decimal(s) => out.write_str(s),
        Formula::Sym(s) => out.write_str(s.plain()),
        Formula::Sum(terms) if terms.is_empty() => out.write_char('0'),
        Formula::Sum(terms) => {
            for (idx, term) in terms.iter().enumerate() {
                match (idx, term.negated_operand()) {
                    (0, Some(x)) => {
                        out.write_char('-')?;
                        write_in(out, &x, Slot::NegOperand)?;
                    }
                    (0, None) => write_in(out, term, Slot::SumTerm)?,
                    (_, Some(x)) => {
                        out.write_str(" - ")?;
                        write_in(out, &x, Slot::NegOperand)?;
                    }
                    (_, None) => {
                        out.write_str(" + ")?;
                        write_in(out, term, Slot::SumTerm)?;
                    }
                }
            }
            Ok(())
        }
        Formula::Neg(x) => {
            out.write_char('-')?;
            write_in(out, x, Slot::NegOperand)
        }
        Formula::Product(factors) | Formula::Dot(factors) => write_factors(out, factors),
        Formula::Frac { num, den } => {
            write_in(out, num, Slot::FracNum)?;
            out.write_char('/')?;
            write_in(out, den, Slot::FracDen)
        }
        Formula::Sqrt(x) => {
            out.write_str("sqrt(")?;
            write_in(out, x, Slot::Top)?;
            out.write_char(')')
        }
        Formula::Pow { base, exp } => {
            write_in(out, base, Slot::Base)?;
            out.write_char('^')?;
            write_in(out, exp, Slot::Script)
        }
        Formula::Sub { base, script } => {
            write_in(out, base, Slot::Base)?;
            out.write_char('_')?;
            write_in(out, script, Slot::Script)
        }
        Formula::Accent(accent, body) => {
            write!(out, "{}(", accent.plain())?;
            write_in(out, body, Slot::Top)?;
            out.write_char(')')
        }
        Formula::Group(x) => {
            out.write_char('(')?;
            write_in(out, x, Slot::Top)?;
            out.write_char(')')
        }
        Formula::Equals(sides) => {
            for (idx, side) in sides.iter().enumerate() {
                if idx > 0 {
                    out.write_str(" = ")?;
                }
                write_in(out, side, Slot::RelationSide)?;
            }
            Ok(())
        }
        Formula::Call { name, arg } => {
            write!(out, "{}(", name.plain())?;
            write_in(out, arg, Slot::Top)?;
            out.write_char(')')
        }
        Formula::Tuple { delim, items } => {
            let (open, close) = delim.chars();
            out.write_char(open)?;
            for (idx, item) in items.iter().enumerate() {
                if idx > 0 {
                    out.write_str(", ")?;
                }
                write_in(out, item, Slot::Top)?;
            }
            out.write_char(close)
        }
    }
}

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
//! The `Display` impls of [`Quadratic`], [`Real`], [`Dual`], [`Quaternion`],
//! [`DualQuaternion`], [`Line`] and [`Plane`] live here (not beside the types), so the number, algebra and
//! geometry layers stay free of presentation.

use super::walk::{self, Spelling};
use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::formula::{Formula, Slot, Symbol, ToFormula};
use crate::geometry::{Line, Plane};
use crate::scalar::{Quadratic, Real, Ring};
use std::fmt;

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
    walk::render(&PlainSpelling, &x.to_formula())
}

/// Writes the plain-text form of `formula` into `out`.
///
/// # Errors
/// Only the errors of `out` itself.
pub(crate) fn write_plain<W: fmt::Write + ?Sized>(out: &mut W, formula: &Formula) -> fmt::Result {
    walk::write_in(&PlainSpelling, out, formula, Slot::Top)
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

/// The plain form (`sqrt(2 + sqrt(2))/2`, `c^2 - 1/2`); an invalid value prints its error.
impl fmt::Display for Real {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.check() {
            Err(e) => write!(f, "invalid value: {e}"),
            Ok(()) => write_plain(f, &self.to_formula()),
        }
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

/// Plain text, e.g. `plucker((0, 0, 1), (0, -1, 0))`.
impl<T: Ring + ToFormula> fmt::Display for Line<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, &self.to_formula())
    }
}

/// Plain text, e.g. `plane((0, 0, 2), 1/2)`.
impl<T: Ring + ToFormula> fmt::Display for Plane<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_plain(f, &self.to_formula())
    }
}

/// The plain syntax: the walker's default spelling, with `*` for every product.
struct PlainSpelling;

impl Spelling for PlainSpelling {
    const DOT: &'static str = "*";

    fn symbol<'s>(&self, s: &'s Symbol) -> &'s str {
        s.plain()
    }

    fn times(&self, _: Option<char>, _: Option<char>) -> &'static str {
        "*"
    }
}

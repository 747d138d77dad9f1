//! The Unicode text backend: [`Formula`] → text for a terminal reader, e.g.
//! `α = α_t·α_r = √3/2 + 3/4ε + (1/6 + (−1/6 − 3√3/4)ε)i + …`.
//!
//! Spelling: symbols by their text spelling (`ε`, `α`); fractions inline `a/b`; roots `√3`,
//! `√(2 + √2)`; a minus sign `−`; implicit products by juxtaposition (`3/4ε`, `4εi`), with a
//! space between a digit and a letter (`1/6 i`) and `·` between two digits; explicit products
//! with `·` (`α_t·α_r`); accents as combining characters on a single letter (`α̃`, `ᾱ`, `α̂`),
//! otherwise `tilde(…)`; subscripts `α_t`; small integer powers as superscripts (`x²`).
//! Parentheses follow the same precedence rule as every other backend.
//!
//! This is for reading, not for parsing back: the parseable plain syntax is
//! [`plain`](super::plain).

use super::walk::{self, Spelling};
use crate::formula::{Accent, Formula, Symbol, ToFormula};
use std::fmt::{self, Write};

/// The Unicode text of `x`.
///
/// # Examples
/// ```
/// use exactdq::render::text;
/// use exactdq::{Dual, Q3, rational};
/// let x = Dual { real: Q3::new(rational(0, 1), rational(1, 2)), dual: Q3::from(rational(-3, 4)) };
/// assert_eq!(text(&x), "√3/2 − 3/4ε");
/// ```
#[must_use]
pub fn text<X: ToFormula + ?Sized>(x: &X) -> String {
    walk::render(&TextSpelling, &x.to_formula())
}

/// The superscript digits of a small non-negative integer, if it is one.
fn superscript(f: &Formula) -> Option<String> {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    match f {
        Formula::Int(n) => n
            .to_string()
            .chars()
            .map(|c| c.to_digit(10).map(|d| DIGITS[d as usize]))
            .collect(),
        _ => None,
    }
}

/// The Unicode text spelling (see the module docs).
struct TextSpelling;

impl Spelling for TextSpelling {
    const MINUS: &'static str = "−";
    const DOT: &'static str = "·";
    const LOOKS_AROUND: bool = true;

    fn symbol<'s>(&self, s: &'s Symbol) -> &'s str {
        s.text()
    }

    /// Juxtaposition, but ` ` between a digit and a letter (`1/6 i`) and `·` between two
    /// numbers (`2·3`).
    fn times(&self, prev: Option<char>, next: Option<char>) -> &'static str {
        match (prev, next) {
            (Some(p), Some(c)) if p.is_ascii_digit() && (c.is_ascii_digit() || c == '.') => "·",
            (Some(p), Some(c)) if p.is_ascii_digit() && c.is_ascii_alphabetic() => " ",
            _ => "",
        }
    }

    /// `√3`, `√ε` for an atom, `√(2 + √2)` otherwise.
    fn sqrt<W: Write + ?Sized>(&self, out: &mut W, x: &Formula) -> fmt::Result {
        match x {
            Formula::Int(_) | Formula::Sym(_) | Formula::Decimal(_) => {
                out.write_char('√')?;
                walk::write_bare(self, out, x)
            }
            _ => walk::wrapped(self, out, "√(", x, ")"),
        }
    }

    /// `x²` for a small integer exponent, `x^e` otherwise.
    fn power<W: Write + ?Sized>(&self, out: &mut W, exp: &Formula) -> fmt::Result {
        match superscript(exp) {
            Some(s) => out.write_str(&s),
            None => {
                out.write_char('^')?;
                self.script(out, exp)
            }
        }
    }

    /// A combining accent on a single character (`α̃`), `tilde(…)` otherwise.
    fn accent<W: Write + ?Sized>(&self, out: &mut W, a: Accent, body: &Formula) -> fmt::Result {
        let inner = walk::render(self, body);
        let mut chars = inner.chars();
        match (chars.next(), chars.next()) {
            (Some(c), None) => {
                out.write_char(c)?;
                out.write_char(a.combining())
            }
            _ => write!(out, "{}({inner})", a.plain()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{DualQuaternion, Q3, rational};

    #[test]
    fn spells_the_papers_values() {
        let alpha = Formula::sym(Symbol::spelled(r"\alpha", "alpha", "α"));
        let t = Formula::sym(Symbol::from_static("t", "t"));
        let tilde_t = Formula::subscript(Formula::accent(Accent::Tilde, alpha.clone()), t);
        assert_eq!(text(&tilde_t), "α̃_t");
        let s = |a: (i64, i64), b: (i64, i64)| Q3::new(rational(a.0, a.1), rational(b.0, b.1));
        let z = || s((0, 1), (0, 1));
        let dq = DualQuaternion::from_coefficients([
            s((0, 1), (1, 2)),
            s((1, 6), (0, 1)),
            z(),
            z(),
            s((3, 4), (0, 1)),
            s((-1, 6), (-3, 4)),
            s((1, 1), (0, 1)),
            z(),
        ]);
        assert_eq!(text(&dq), "√3/2 + 3/4ε + (1/6 + (−1/6 − 3√3/4)ε)i + εj");
        assert_eq!(
            text(&Formula::sqrt(Formula::sum([
                Formula::int(2),
                Formula::sqrt(Formula::int(2))
            ]))),
            "√(2 + √2)"
        );
        assert_eq!(text(&Formula::pow(alpha, Formula::int(2))), "α²");
        assert_eq!(
            text(&Formula::product([Formula::int(2), Formula::int(3)])),
            "2·3"
        );
    }
}

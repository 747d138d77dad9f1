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

use crate::formula::{Formula, FracLayout, Slot, ToFormula, needs_parens};
use std::fmt;

const LAYOUT: FracLayout = FracLayout::Inline;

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
    let mut out = String::new();
    let _ = write_text(&mut out, &x.to_formula());
    out
}

/// Writes the Unicode text of `formula` into `out`.
///
/// # Errors
/// Only the errors of `out` itself.
pub fn write_text<W: fmt::Write + ?Sized>(out: &mut W, formula: &Formula) -> fmt::Result {
    write_in(out, formula, Slot::Top)
}

fn write_in<W: fmt::Write + ?Sized>(out: &mut W, f: &Formula, slot: Slot) -> fmt::Result {
    if needs_parens(f, slot, LAYOUT) {
        out.write_char('(')?;
        write_bare(out, f)?;
        out.write_char(')')
    } else {
        write_bare(out, f)
    }
}

fn render_in(f: &Formula, slot: Slot) -> String {
    let mut s = String::new();
    let _ = write_in(&mut s, f, slot);
    s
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

fn write_bare<W: fmt::Write + ?Sized>(out: &mut W, f: &Formula) -> fmt::Result {
    match f {
        Formula::Int(n) if n.sign() == num_bigint::Sign::Minus => write!(out, "−{}", -n),
        Formula::Int(n) => write!(out, "{n}"),
        Formula::Decimal(s) => out.write_str(s),
        Formula::Sym(s) => out.write_str(s.text()),
        Formula::Sum(terms) if terms.is_empty() => out.write_char('0'),
        Formula::Sum(terms) => {
            for (idx, term) in terms.iter().enumerate() {
                match (idx, term.negated_operand()) {
                    (0, Some(x)) => {
                        out.write_char('−')?;
                        write_in(out, &x, Slot::NegOperand)?;
                    }
                    (0, None) => write_in(out, term, Slot::SumTerm)?,
                    (_, Some(x)) => {
                        out.write_str(" − ")?;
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
            out.write_char('−')?;
            write_in(out, x, Slot::NegOperand)
        }
        Formula::Product(factors) if factors.is_empty() => out.write_char('1'),
        Formula::Product(factors) => {
            let mut prev: Option<char> = None;
            for factor in factors {
                let s = render_in(factor, Slot::Factor);
                if let (Some(p), Some(c)) = (prev, s.chars().next()) {
                    if p.is_ascii_digit() && (c.is_ascii_digit() || c == '.') {
                        out.write_char('·')?;
                    } else if p.is_ascii_digit() && c.is_ascii_alphabetic() {
                        out.write_char(' ')?;
                    }
                }
                prev = s.chars().last();
                out.write_str(&s)?;
            }
            Ok(())
        }
        Formula::Dot(factors) if factors.is_empty() => out.write_char('1'),
        Formula::Dot(factors) => {
            for (idx, factor) in factors.iter().enumerate() {
                if idx > 0 {
                    out.write_char('·')?;
                }
                write_in(out, factor, Slot::Factor)?;
            }
            Ok(())
        }
        Formula::Frac { num, den } => {
            write_in(out, num, Slot::FracNum)?;
            out.write_char('/')?;
            write_in(out, den, Slot::FracDen)
        }
        Formula::Sqrt(x) => {
            out.write_char('√')?;
            match **x {
                Formula::Int(_) | Formula::Sym(_) | Formula::Decimal(_) => write_bare(out, x),
                _ => {
                    out.write_char('(')?;
                    write_in(out, x, Slot::Top)?;
                    out.write_char(')')
                }
            }
        }
        Formula::Pow { base, exp } => {
            write_in(out, base, Slot::Base)?;
            match superscript(exp) {
                Some(s) => out.write_str(&s),
                None => {
                    out.write_char('^')?;
                    write_in(out, exp, Slot::Base)
                }
            }
        }
        Formula::Sub { base, script } => {
            write_in(out, base, Slot::Base)?;
            out.write_char('_')?;
            write_in(out, script, Slot::Base)
        }
        Formula::Accent(accent, body) => {
            let inner = render_in(body, Slot::Top);
            let mut chars = inner.chars();
            match (chars.next(), chars.next()) {
                (Some(c), None) => {
                    out.write_char(c)?;
                    out.write_char(accent.combining())
                }
                _ => write!(out, "{}({inner})", accent.plain()),
            }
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
            write!(out, "{}(", name.text())?;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formula::{Accent, Symbol};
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

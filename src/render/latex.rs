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
//! - accents `\bar{x}`, `\hat{x}`, `\tilde{x}` over one letter, `\overline`, `\widehat`,
//!   `\widetilde` over a longer name; equalities `a = b`;
//! - a decimal with an exponent (an extreme `f64`, `1.2e-300`) as `1.2 \times 10^{-300}`.

use super::walk::{self, Spelling};
use crate::formula::{Accent, Formula, FracLayout, Slot, Symbol, ToFormula};
use std::fmt::{self, Write};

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
    walk::render(&LatexSpelling(FracLayout::Stacked), &x.to_formula())
}

/// Writes the LaTeX source of `formula` into `out`.
///
/// # Errors
/// Only the errors of `out` itself.
pub(crate) fn write_latex<W: Write + ?Sized>(out: &mut W, formula: &Formula) -> fmt::Result {
    write_latex_with(out, formula, FracLayout::Stacked)
}

/// Writes the LaTeX source of `formula` into `out`, with fractions stacked (`\frac{a}{b}`, the
/// default) or inline (`a/b`).
///
/// # Errors
/// Only the errors of `out` itself.
pub(crate) fn write_latex_with<W: Write + ?Sized>(
    out: &mut W,
    formula: &Formula,
    fractions: FracLayout,
) -> fmt::Result {
    walk::write_in(&LatexSpelling(fractions), out, formula, Slot::Top)
}

/// The LaTeX source of `formula`, with fractions stacked or inline.
#[must_use]
pub fn latex_with(formula: &Formula, fractions: FracLayout) -> String {
    walk::render(&LatexSpelling(fractions), formula)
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

/// The LaTeX spelling (see the module docs), with fractions stacked or inline.
struct LatexSpelling(FracLayout);

impl Spelling for LatexSpelling {
    const SIZED: [&'static str; 2] = [r"\left", r"\right"];
    const DOT: &'static str = r" \cdot ";
    const LOOKS_AROUND: bool = true;
    const MATRIX_ENVIRONMENT: bool = true;

    fn layout(&self) -> FracLayout {
        self.0
    }

    fn symbol<'s>(&self, s: &'s Symbol) -> &'s str {
        s.latex()
    }

    /// Juxtaposition, but a space before a letter (`\frac{1}{6} i`) and ` \cdot ` before a
    /// number (`2 \cdot 3`).
    fn times(&self, _: Option<char>, next: Option<char>) -> &'static str {
        match next {
            Some(c) if c.is_ascii_alphabetic() => " ",
            Some(c) if c.is_ascii_digit() || c == '.' => r" \cdot ",
            _ => "",
        }
    }

    /// `\frac{a}{b}`, or `a/b` inline.
    fn frac<W: Write + ?Sized>(&self, out: &mut W, num: &Formula, den: &Formula) -> fmt::Result {
        if self.0 == FracLayout::Inline {
            return walk::inline_frac(self, out, num, den);
        }
        out.write_str(r"\frac{")?;
        walk::write_in(self, out, num, Slot::FracNum)?;
        out.write_str("}{")?;
        walk::write_in(self, out, den, Slot::FracDen)?;
        out.write_char('}')
    }

    fn sqrt<W: Write + ?Sized>(&self, out: &mut W, x: &Formula) -> fmt::Result {
        walk::wrapped(self, out, r"\sqrt{", x, "}")
    }

    /// Bare when one character long, braced otherwise (`x_t`, `x_{12}`).
    fn script<W: Write + ?Sized>(&self, out: &mut W, script: &Formula) -> fmt::Result {
        let s = walk::render_in(self, script, Slot::Script);
        if s.chars().count() == 1 {
            out.write_str(&s)
        } else {
            write!(out, "{{{s}}}")
        }
    }

    /// `x_a_b` is a LaTeX error ("double subscript"): an inner subscript is braced.
    fn sub_base<W: Write + ?Sized>(&self, out: &mut W, base: &Formula) -> fmt::Result {
        if let Formula::Sub { .. } = base {
            out.write_char('{')?;
            walk::write_bare(self, out, base)?;
            out.write_char('}')
        } else {
            walk::write_in(self, out, base, Slot::Base)
        }
    }

    /// `\hat{x}` over one letter; over a longer base (a user's `\mathrm{shoulder}`) the wide
    /// accents `\widehat`, `\widetilde` and `\overline`, which span it.
    fn accent<W: Write + ?Sized>(&self, out: &mut W, a: Accent, body: &Formula) -> fmt::Result {
        let wide = match body {
            // one letter (`u`), or a command that sets one (`\alpha`), takes the narrow accent
            Formula::Sym(s) => {
                let latex = s.latex();
                let command = latex
                    .strip_prefix('\\')
                    .is_some_and(|w| !w.is_empty() && w.chars().all(|c| c.is_ascii_alphabetic()));
                !command && latex.chars().count() > 1 && s.text().chars().count() > 1
            }
            other => super::breaking::width(other, self.0) > 1.0,
        };
        out.write_str(match (a, wide) {
            (Accent::Bar, true) => r"\overline",
            (Accent::Hat, true) => r"\widehat",
            (Accent::Tilde, true) => r"\widetilde",
            (a, false) => a.latex(),
        })?;
        walk::wrapped(self, out, "{", body, "}")
    }

    /// A decimal; one with an exponent (`1.2e-300`) as `1.2 \times 10^{-300}`.
    fn decimal<W: Write + ?Sized>(&self, out: &mut W, s: &str) -> fmt::Result {
        match s.split_once('e') {
            Some((m, x)) => write!(out, r"{m} \times 10^{{{x}}}"),
            None => out.write_str(s),
        }
    }

    fn is_compound(&self, f: &Formula) -> bool {
        matches!(f, Formula::Decimal(s) if s.contains('e'))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_inline_fractions() {
        use crate::scalar::{Q3, rational};
        let x = Q3::new(rational(1, 3), rational(-3, 4)).to_formula();
        let mut s = String::new();
        assert!(write_latex_with(&mut s, &x, FracLayout::Inline).is_ok());
        assert_eq!(s, r"1/3 - 3\sqrt{3}/4");
    }

    #[test]
    fn accents_span_a_long_name_and_sit_on_one_letter() {
        let over =
            |a: Accent, name: &str| latex(&Formula::accent(a, Formula::sym(Symbol::user(name))));
        assert_eq!(over(Accent::Hat, "u"), r"\hat{u}");
        assert_eq!(over(Accent::Tilde, "ξ"), r"\tilde{\xi}");
        assert_eq!(over(Accent::Bar, "r"), r"\bar{r}");
        assert_eq!(
            over(Accent::Hat, "shoulder"),
            r"\widehat{\mathrm{shoulder}}"
        );
        assert_eq!(over(Accent::Tilde, "ab"), r"\widetilde{\mathrm{ab}}");
        assert_eq!(over(Accent::Bar, "world"), r"\overline{\mathrm{world}}");
    }

    #[test]
    fn an_exponent_decimal_is_set_with_times_ten_to_the_power() {
        let d = |s: &str| latex(&Formula::Decimal(s.to_owned()));
        assert_eq!(d("0.5"), "0.5");
        assert_eq!(d("1.2e-300"), r"1.2 \times 10^{-300}");
        assert_eq!(d("5e16"), r"5 \times 10^{16}");
    }
}

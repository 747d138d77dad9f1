//! The one formula walker behind the plain, Unicode text and LaTeX backends.
//!
//! The walker decides *what goes where*: the order of terms and factors, where a minus sign
//! folds into a sum, and where parentheses are needed (through `needs_parens`, the single
//! precedence rule). A [`Spelling`] decides *how each piece is written*: the minus sign, the
//! product signs, symbols, fractions, roots, scripts, accents and the size prefix of
//! delimiters (`\left(` in LaTeX). Every hook defaults to the plain syntax's spelling, so a
//! backend states only where it differs.
//!
//! The walker recurses once per level of the tree, which the trees built from input keep to a
//! few levels per bracket the readers accept (see [the formula module](crate::formula), "Depth");
//! the long lists (terms, factors, items) are loops, with a budget check at each head.

use crate::formula::{Accent, Delim, Formula, FracLayout, Slot, Symbol, needs_parens};
use num_traits::Signed as _;
use std::fmt::{self, Write};

/// What the budget's message says the walker was doing ([`crate::budget::check`]).
const RENDERING: &str = "rendering a formula";
/// The same, before an integer is converted to its digits.
const PRINTING: &str = "printing a number";

/// How a backend spells the pieces of a [`Formula`]; the walker ([`write_in`]) does the rest.
pub(super) trait Spelling: Sized {
    /// The minus sign, unary (`-a`) and binary (`a - b`).
    const MINUS: &'static str = "-";
    /// Written before every opening and closing delimiter (`\left`, `\right` in LaTeX).
    const SIZED: [&'static str; 2] = ["", ""];
    /// The sign of an explicit product ([`Formula::Dot`]).
    const DOT: &'static str;
    /// Whether [`Spelling::times`] looks at the neighbouring factors: if it does, each factor is
    /// rendered on its own first, to find its first and last characters.
    const LOOKS_AROUND: bool = false;
    /// Whether a [`Delim::Matrix`] tuple is set as a `pmatrix` environment (LaTeX) rather than
    /// as its rows in brackets.
    const MATRIX_ENVIRONMENT: bool = false;

    /// How fractions are laid out, which decides their precedence.
    fn layout(&self) -> FracLayout {
        FracLayout::Inline
    }

    /// The spelling of a symbol.
    fn symbol<'s>(&self, s: &'s Symbol) -> &'s str;

    /// The sign of an implicit product between a factor that ends with `prev` and one that
    /// starts with `next` (both `None` unless [`Spelling::LOOKS_AROUND`]).
    fn times(&self, prev: Option<char>, next: Option<char>) -> &'static str;

    /// Writes the fraction `num/den`.
    fn frac<W: Write + ?Sized>(&self, out: &mut W, num: &Formula, den: &Formula) -> fmt::Result {
        inline_frac(self, out, num, den)
    }

    /// Writes the square root of `x`: `sqrt(x)`.
    fn sqrt<W: Write + ?Sized>(&self, out: &mut W, x: &Formula) -> fmt::Result {
        wrapped(self, out, "sqrt(", x, ")")
    }

    /// Writes a script (what follows `_` or `^`).
    fn script<W: Write + ?Sized>(&self, out: &mut W, script: &Formula) -> fmt::Result {
        write_in(self, out, script, Slot::Script)
    }

    /// Writes what follows the base of a power: `^exp`.
    fn power<W: Write + ?Sized>(&self, out: &mut W, exp: &Formula) -> fmt::Result {
        out.write_char('^')?;
        self.script(out, exp)
    }

    /// Writes the base of a subscript.
    fn sub_base<W: Write + ?Sized>(&self, out: &mut W, base: &Formula) -> fmt::Result {
        write_in(self, out, base, Slot::Base)
    }

    /// Writes a decimal literal, as written (`0.5`, `1.2e-300`).
    fn decimal<W: Write + ?Sized>(&self, out: &mut W, s: &str) -> fmt::Result {
        out.write_str(s)
    }

    /// Whether `f`, an atom of the tree, is spelled as more than an atom (LaTeX's
    /// `1.2 \times 10^{-300}`), so that it takes parentheses as the base of a power.
    fn is_compound(&self, _f: &Formula) -> bool {
        false
    }

    /// Writes `body` under the accent `a`: `tilde(body)`.
    fn accent<W: Write + ?Sized>(&self, out: &mut W, a: Accent, body: &Formula) -> fmt::Result {
        out.write_str(a.plain())?;
        wrapped(self, out, "(", body, ")")
    }
}

/// `f` spelled by `sp`, into a fresh string.
pub(super) fn render<S: Spelling>(sp: &S, f: &Formula) -> String {
    render_in(sp, f, Slot::Top)
}

/// `f` spelled by `sp` in `slot`, into a fresh string.
pub(super) fn render_in<S: Spelling>(sp: &S, f: &Formula, slot: Slot) -> String {
    let mut s = String::new();
    // Writing into a `String` cannot fail.
    let _ = write_in(sp, &mut s, f, slot);
    s
}

/// Writes `f` in `slot`, in (sized) parentheses when its precedence requires it.
pub(super) fn write_in<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    f: &Formula,
    slot: Slot,
) -> fmt::Result {
    if needs_parens(f, slot, sp.layout()) || (slot == Slot::Base && sp.is_compound(f)) {
        open::<S, W>(out, Delim::Round)?;
        write_bare(sp, out, f)?;
        close::<S, W>(out, Delim::Round)
    } else {
        write_bare(sp, out, f)
    }
}

/// Writes `num/den` inline.
pub(super) fn inline_frac<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    num: &Formula,
    den: &Formula,
) -> fmt::Result {
    write_in(sp, out, num, Slot::FracNum)?;
    out.write_char('/')?;
    write_in(sp, out, den, Slot::FracDen)
}

/// Writes `before`, then `f` as a whole formula, then `after`: `sqrt(f)`, `\tilde{f}`.
pub(super) fn wrapped<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    before: &str,
    f: &Formula,
    after: &str,
) -> fmt::Result {
    out.write_str(before)?;
    write_in(sp, out, f, Slot::Top)?;
    out.write_str(after)
}

fn open<S: Spelling, W: Write + ?Sized>(out: &mut W, delim: Delim) -> fmt::Result {
    out.write_str(S::SIZED[0])?;
    out.write_char(delim.chars().0)
}

fn close<S: Spelling, W: Write + ?Sized>(out: &mut W, delim: Delim) -> fmt::Result {
    out.write_str(S::SIZED[1])?;
    out.write_char(delim.chars().1)
}

/// Writes `items`, each in `slot`, separated by `sep`.
fn joined<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    items: &[Formula],
    sep: &str,
    slot: Slot,
) -> fmt::Result {
    for (idx, item) in items.iter().enumerate() {
        crate::budget::check(RENDERING);
        if idx > 0 {
            out.write_str(sep)?;
        }
        write_in(sp, out, item, slot)?;
    }
    Ok(())
}

/// Writes `items` between `delim`, separated by `, `.
fn delimited<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    delim: Delim,
    items: &[Formula],
) -> fmt::Result {
    open::<S, W>(out, delim)?;
    joined(sp, out, items, ", ", Slot::Top)?;
    close::<S, W>(out, delim)
}

/// Writes the rows of a matrix as `\begin{pmatrix} a & b \\ c & d \end{pmatrix}`: each row's
/// entries (the items of its tuple) joined by `&`.
fn matrix_environment<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    rows: &[Formula],
) -> fmt::Result {
    out.write_str(r"\begin{pmatrix} ")?;
    for (idx, row) in rows.iter().enumerate() {
        crate::budget::check(RENDERING);
        if idx > 0 {
            out.write_str(r" \\ ")?;
        }
        match row {
            Formula::Tuple { items, .. } => joined(sp, out, items, " & ", Slot::Top)?,
            one => write_in(sp, out, one, Slot::Top)?,
        }
    }
    out.write_str(r" \end{pmatrix}")
}

/// Writes the factors of an implicit product, each joined by [`Spelling::times`].
fn product<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    factors: &[Formula],
) -> fmt::Result {
    let mut prev = None;
    for (idx, factor) in factors.iter().enumerate() {
        crate::budget::check(RENDERING);
        if !S::LOOKS_AROUND {
            if idx > 0 {
                out.write_str(sp.times(None, None))?;
            }
            write_in(sp, out, factor, Slot::Factor)?;
            continue;
        }
        let s = render_in(sp, factor, Slot::Factor);
        if idx > 0 {
            out.write_str(sp.times(prev, s.chars().next()))?;
        }
        prev = s.chars().last();
        out.write_str(&s)?;
    }
    Ok(())
}

/// Writes `f` without outer parentheses.
pub(super) fn write_bare<S: Spelling, W: Write + ?Sized>(
    sp: &S,
    out: &mut W,
    f: &Formula,
) -> fmt::Result {
    match f {
        // converting a huge integer to digits is one call that cannot stop (num-bigint's
        // `to_string` of 240,000 digits takes seconds): the check before it bounds the overshoot
        // to one conversion
        Formula::Int(n) if n.is_negative() => {
            crate::budget::check(PRINTING);
            out.write_str(S::MINUS)?;
            write!(out, "{}", -n)
        }
        Formula::Int(n) => {
            crate::budget::check(PRINTING);
            write!(out, "{n}")
        }
        Formula::Decimal(s) => sp.decimal(out, s),
        Formula::Sym(s) => out.write_str(sp.symbol(s)),
        Formula::Sum(terms) if terms.is_empty() => out.write_char('0'),
        Formula::Sum(terms) => {
            for (idx, term) in terms.iter().enumerate() {
                crate::budget::check(RENDERING);
                let negated = term.negated_operand();
                match (idx, negated.is_some()) {
                    (0, false) => {}
                    (0, true) => out.write_str(S::MINUS)?,
                    (_, false) => out.write_str(" + ")?,
                    (_, true) => {
                        out.write_char(' ')?;
                        out.write_str(S::MINUS)?;
                        out.write_char(' ')?;
                    }
                }
                match negated {
                    Some(x) => write_in(sp, out, &x, Slot::NegOperand)?,
                    None => write_in(sp, out, term, Slot::SumTerm)?,
                }
            }
            Ok(())
        }
        Formula::Neg(x) => {
            out.write_str(S::MINUS)?;
            write_in(sp, out, x, Slot::NegOperand)
        }
        Formula::Product(factors) | Formula::Dot(factors) if factors.is_empty() => {
            out.write_char('1')
        }
        Formula::Product(factors) => product(sp, out, factors),
        Formula::Dot(factors) => joined(sp, out, factors, S::DOT, Slot::Factor),
        Formula::Frac { num, den } => sp.frac(out, num, den),
        Formula::Sqrt(x) => sp.sqrt(out, x),
        Formula::Pow { base, exp } => {
            write_in(sp, out, base, Slot::Base)?;
            sp.power(out, exp)
        }
        Formula::Sub { base, script } => {
            sp.sub_base(out, base)?;
            out.write_char('_')?;
            sp.script(out, script)
        }
        Formula::Accent(accent, body) => sp.accent(out, *accent, body),
        Formula::Group(x) => delimited(sp, out, Delim::Round, std::slice::from_ref(&**x)),
        Formula::Equals(sides) => joined(sp, out, sides, " = ", Slot::RelationSide),
        Formula::Call { name, arg } => {
            out.write_str(sp.symbol(name))?;
            // a round tuple is the argument list: root_of(p, 1), not root_of((p, 1))
            let args = match &**arg {
                Formula::Tuple {
                    delim: Delim::Round,
                    items,
                } => items.as_slice(),
                one => std::slice::from_ref(one),
            };
            delimited(sp, out, Delim::Round, args)
        }
        Formula::Tuple {
            delim: Delim::Matrix,
            items,
        } if S::MATRIX_ENVIRONMENT => matrix_environment(sp, out, items),
        Formula::Tuple { delim, items } => delimited(sp, out, *delim, items),
    }
}

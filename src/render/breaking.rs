//! Line breaking for displayed LaTeX: an estimate of how wide a formula is set, and the split of
//! a long sum into lines at its top-level `+` and `-`.
//!
//! Widths are in "digits": the width of one digit in display math (5 pt at 10 pt type), so an
//! article's text width (345 pt) is about 69. The estimate errs on the wide side.

use crate::formula::{Delim, Formula, FracLayout, Prec, Slot, Symbol, needs_parens};

/// What the budget's message says the line breaker was doing ([`crate::budget::check`]).
const BREAKING: &str = "breaking a formula into lines";

/// The estimated width of `f` set in display math, in digits.
pub(crate) fn width(f: &Formula, l: FracLayout) -> f64 {
    let paren = |child: &Formula, min: Prec| {
        if child.precedence(l) < min { 2.0 } else { 0.0 }
    };
    match f {
        Formula::Int(n) => digits_width(n),
        Formula::Decimal(s) => decimal_width(s),
        Formula::Sym(s) => symbol_width(s.text()),
        Formula::Sum(terms) => {
            let mut w = 0.0;
            for (idx, t) in terms.iter().enumerate() {
                crate::budget::check(BREAKING);
                let (neg, m) = match t.negated_operand() {
                    Some(m) => (true, m),
                    None => (false, std::borrow::Cow::Borrowed(t)),
                };
                if idx > 0 || neg {
                    w += if idx > 0 { 2.6 } else { 1.6 };
                }
                w += width(&m, l) + if neg { paren(&m, Prec::Product) } else { 0.0 };
            }
            w
        }
        Formula::Neg(x) => 1.6 + width(x, l) + paren(x, Prec::Product),
        Formula::Product(fs) => fs
            .iter()
            .map(|x| width(x, l) + paren(x, Prec::Product) + 0.3)
            .sum(),
        Formula::Dot(fs) => fs
            .iter()
            .map(|x| width(x, l) + paren(x, Prec::Product) + 1.2)
            .sum(),
        Formula::Frac { num, den } => match l {
            FracLayout::Stacked => width(num, l).max(width(den, l)) + 0.6,
            FracLayout::Inline => width(num, l) + width(den, l) + 1.0 + 2.0,
        },
        Formula::Sqrt(x) => width(x, l) + 1.8,
        Formula::Pow { base, exp } => width(base, l) + 0.7 * width(exp, l) + 0.2,
        Formula::Sub { base, script } => width(base, l) + 0.7 * width(script, l) + 0.2,
        Formula::Accent(_, x) => width(x, l),
        Formula::Group(x) => width(x, l) + 2.4,
        Formula::Equals(sides) => sides.iter().map(|s| width(s, l) + 3.0).sum(),
        Formula::Call { name, arg } => name.text().chars().count() as f64 + width(arg, l) + 2.8,
        // a matrix is as wide as its widest row, without the brackets
        Formula::Tuple {
            delim: Delim::Matrix,
            items,
        } => items.iter().map(|x| width(x, l)).fold(0.0, f64::max) + 2.4,
        Formula::Tuple { items, .. } => items.iter().map(|x| width(x, l) + 1.6).sum::<f64>() + 2.4,
    }
}

/// The width of an integer: its digits, estimated from its bits (on the wide side by at most
/// one digit) so that a huge integer is not converted to digits to be measured; a sign counts as
/// a digit.
fn digits_width(n: &num_bigint::BigInt) -> f64 {
    // up to 128 bits the digits are counted exactly; beyond, n < 2^bits has at most
    // ⌊bits·log10(2)⌋ + 1 digits, and n ≥ 2^(bits-1) at least one less
    let digits = match u128::try_from(n.magnitude()) {
        Ok(m) => f64::from(m.checked_ilog10().unwrap_or(0) + 1),
        Err(_) => (n.bits() as f64 * std::f64::consts::LOG10_2).floor() + 1.0,
    };
    let sign = if n.sign() == num_bigint::Sign::Minus {
        1.0
    } else {
        0.0
    };
    digits + sign
}

/// The width of a decimal literal: its characters, or for an exponent form (`1.2e-300`, set
/// `1.2 \times 10^{-300}`) the mantissa, the `\times 10` and the exponent in script size.
fn decimal_width(s: &str) -> f64 {
    match s.split_once('e') {
        Some((m, x)) => m.len() as f64 + 2.6 + 2.0 + 0.7 * x.len() as f64 + 0.2,
        None => s.len() as f64,
    }
}

/// The width of one character of a name as LaTeX sets it (in `\mathrm`, or a Greek letter in
/// math italic), in digits; on the wide side. A character pdflatex cannot set comes out as `?`.
fn glyph_width(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | 'f' | 't' | 'r' | 'I' | 'J' | '.' | ',' | ';' | ':' | '!' | '\''
        | '|' | '(' | ')' | '[' | ']' | '`' => 0.7,
        'm' | 'w' | 'M' | 'W' | '%' | '#' | '&' | '@' | '~' | '=' | '+' | '<' | '>' => 1.8,
        'A'..='Z' => 1.55,
        c if c.is_ascii() => 1.1,
        // Greek in math italic, accented letters, CJK (set as `?`): a wide letter
        _ => 1.4,
    }
}

/// The width of a symbol from its text spelling: one letter (`α`, `i`, `\varepsilon`) is one
/// digit; a longer name (a user's `\mathrm{shoulder}`) the sum of its glyphs.
pub(crate) fn symbol_width(text: &str) -> f64 {
    let mut chars = text.chars();
    match (chars.next(), chars.next()) {
        (None, _) | (Some(_), None) => 1.0,
        _ => text.chars().map(glyph_width).sum(),
    }
}

/// Splits `value` into lines no wider than `budget` (where possible) at its top-level sum:
/// each line is a list of terms; a term wider than the budget has a line of its own. A value
/// that is not a sum is one line.
pub(crate) fn split_sum(value: &Formula, budget: f64, l: FracLayout) -> Vec<Vec<Formula>> {
    let Formula::Sum(terms) = value else {
        return vec![vec![value.clone()]];
    };
    let mut lines: Vec<Vec<Formula>> = Vec::new();
    let mut current: Vec<Formula> = Vec::new();
    let mut used = 0.0;
    for term in terms {
        crate::budget::check(BREAKING);
        let w = width(term, l) + 2.6;
        if !current.is_empty() && used + w > budget {
            lines.push(std::mem::take(&mut current));
            used = 0.0;
        }
        used += w;
        current.push(term.clone());
    }
    if !current.is_empty() {
        lines.push(current);
    }
    lines
}

/// The factor of a product that is set in parentheses (a group, or a sum) and is the widest of
/// those: where a product too wide for a row is broken.
fn wide_factor(fs: &[Formula], l: FracLayout) -> Option<usize> {
    fs.iter()
        .enumerate()
        .filter(|(_, f)| matches!(f, Formula::Group(_)) || needs_parens(f, Slot::Factor, l))
        .max_by(|(_, a), (_, b)| width(a, l).total_cmp(&width(b, l)))
        .map(|(i, _)| i)
}

/// The lead of a factor of an explicit product.
const DOT: &str = r" \cdot ";

/// A piece of a term being broken across rows.
enum Tok {
    /// Opens a delimited part: `lead`, then `text` (ending in `\left(`).
    Open {
        lead: &'static str,
        text: String,
        width: f64,
    },
    /// A piece that is never broken: `lead` (`""`, `" + "`, `" - "`, `", "`, `" \cdot "`),
    /// then `body`.
    Item {
        lead: &'static str,
        body: String,
        width: f64,
    },
    /// Closes the innermost open part: the text (`\right)`, and what follows the parentheses,
    /// ` i`) and its width.
    Close(String, f64),
    /// The next piece starts a new row (unless the row is still empty).
    Break,
}

/// `term` as a sum term: its sign as a lead (`" + "` or `" - "`) and its LaTeX without the sign.
fn signed(term: &Formula, l: FracLayout) -> (&'static str, String) {
    let s = super::latex::latex_with(&Formula::Sum(vec![term.clone()]), l);
    match s.strip_prefix('-') {
        Some(rest) => (" - ", rest.to_owned()),
        None => (" + ", s),
    }
}

/// Flattens `f` (with `lead` before it) into pieces, opening the parts that are too wide.
fn flatten(f: &Formula, lead: &'static str, budget: f64, l: FracLayout, out: &mut Vec<Tok>) {
    let latex = |x: &Formula| super::latex::latex_with(x, l);
    let paren = |x: &Formula| {
        if needs_parens(x, Slot::Factor, l) {
            2.4
        } else {
            0.0
        }
    };
    let w = width(f, l);
    if w <= budget {
        out.push(Tok::Item {
            lead,
            body: latex(f),
            width: w,
        });
        return;
    }
    match f {
        Formula::Sum(terms) if !terms.is_empty() => flatten_terms(terms, lead, budget, l, out),
        Formula::Neg(x) => {
            out.push(Tok::Item {
                lead,
                body: "-".to_owned(),
                width: 1.6,
            });
            flatten(x, "", budget, l, out);
        }
        Formula::Product(fs) if wide_factor(fs, l).is_some() => {
            let Some(at) = wide_factor(fs, l) else {
                return;
            };
            // the product with a placeholder for the factor that is broken inside its
            // parentheses: the LaTeX around the placeholder is the head and the tail, with the
            // spacing the whole product has (the factor starts with `\left(`, as the
            // placeholder starts with a non-letter)
            const HOLE: &str = "\u{1}";
            let mut holed = fs.clone();
            holed[at] = Formula::sym(Symbol::from_static(HOLE, HOLE));
            let whole = latex(&Formula::Product(holed));
            let (head, tail) = whole.split_once(HOLE).unwrap_or((whole.as_str(), ""));
            let inner = match &fs[at] {
                Formula::Group(x) => x.as_ref(),
                other => other,
            };
            let tail_width = fs[at + 1..].iter().map(|x| width(x, l) + 0.3).sum::<f64>();
            out.push(Tok::Open {
                lead,
                text: format!(r"{head}\left("),
                width: fs[..at].iter().map(|x| width(x, l) + 0.3).sum::<f64>() + 1.2,
            });
            // the inside is broken at its terms, so that the first row, which also holds the
            // head, can end early
            match inner {
                Formula::Sum(terms) if !terms.is_empty() => {
                    flatten_terms(terms, "", budget, l, out);
                }
                other => flatten(other, "", budget, l, out),
            }
            out.push(Tok::Close(format!(r"\right){tail}"), tail_width + 1.2));
        }
        Formula::Dot(fs) if fs.len() > 1 => {
            // an explicit product of long names (`\mathrm{world\_from\_camera} \cdot …`) is
            // broken before a `\cdot`
            for (idx, factor) in fs.iter().enumerate() {
                crate::budget::check(BREAKING);
                let lead = if idx == 0 { lead } else { DOT };
                let body = latex(&Formula::Dot(vec![factor.clone()]));
                out.push(Tok::Item {
                    lead,
                    body,
                    width: width(factor, l) + paren(factor),
                });
            }
        }
        // a matrix too wide for a row cannot be a `pmatrix` (an environment is not broken):
        // it is set as its rows in brackets, broken between them as any tuple
        Formula::Tuple {
            delim: Delim::Matrix,
            items,
        } => flatten(
            &Formula::tuple(Delim::Square, items.iter().cloned()),
            lead,
            budget,
            l,
            out,
        ),
        Formula::Tuple { delim, items } => {
            let (open, close) = delim.chars();
            out.push(Tok::Open {
                lead,
                text: format!(r"\left{open}"),
                width: 1.2,
            });
            // the items are packed at the commas between them; an item too wide for a row is
            // broken inside, on rows of its own (the next item starts a new row)
            let mut after_broken = false;
            for (idx, item) in items.iter().enumerate() {
                crate::budget::check(BREAKING);
                let lead = if idx == 0 { "" } else { ", " };
                let broken = width(item, l) + lead_width(lead) > budget;
                if broken || after_broken {
                    out.push(Tok::Break);
                }
                flatten(item, lead, budget, l, out);
                after_broken = broken;
            }
            out.push(Tok::Close(format!(r"\right{close}"), 1.2));
        }
        _ => out.push(Tok::Item {
            lead,
            body: latex(f),
            width: w,
        }),
    }
}

/// Flattens the terms of a sum (with `lead` before the first), each with its sign as its lead.
fn flatten_terms(
    terms: &[Formula],
    lead: &'static str,
    budget: f64,
    l: FracLayout,
    out: &mut Vec<Tok>,
) {
    for (idx, t) in terms.iter().enumerate() {
        crate::budget::check(BREAKING);
        let (sign, _) = signed(t, l);
        let (lead, term) = match (idx, t.clone().into_sign()) {
            (0, (true, m)) => {
                out.push(Tok::Item {
                    lead,
                    body: "-".to_owned(),
                    width: 1.6,
                });
                ("", m)
            }
            (0, (false, m)) => (lead, m),
            (_, (_, m)) => (sign, m),
        };
        flatten(&term, lead, budget, l, out);
    }
}

/// The width of the lead before a piece: a binary sign (as in [`width`] of a sum) or a comma.
fn lead_width(lead: &str) -> f64 {
    match lead {
        " + " | " - " => 2.6,
        DOT => 1.2,
        ", " => 1.6,
        _ => 0.0,
    }
}

/// Breaks a single term that is wider than `budget` into row bodies, inside its parentheses,
/// between the items of a tuple or before the `\cdot` of an explicit product; each row closes
/// the parts still open with `\right.` and the next reopens them with `\left.`. `None` when the
/// term has no place to break.
pub(crate) fn break_term(term: &Formula, budget: f64, l: FracLayout) -> Option<Vec<String>> {
    if width(term, l) <= budget {
        return None;
    }
    let mut toks = Vec::new();
    flatten(term, "", budget, l, &mut toks);
    let mut rows = Rows {
        rows: Vec::new(),
        open: 0,
        row: String::new(),
        used: 0.0,
        has_content: false,
    };
    let mut force = false;
    for tok in toks {
        crate::budget::check(BREAKING);
        match tok {
            Tok::Open { lead, text, width } => {
                if force && rows.has_content {
                    rows.new_row(lead);
                } else {
                    rows.row.push_str(lead);
                }
                force = false;
                rows.row.push_str(&text);
                rows.open += 1;
                rows.used += width + lead_width(lead);
            }
            Tok::Item { lead, body, width } => {
                let width = width + lead_width(lead);
                if rows.has_content && (force || rows.used + width > budget) {
                    rows.new_row(lead);
                } else {
                    rows.row.push_str(lead);
                }
                force = false;
                rows.row.push_str(&body);
                rows.used += width;
                rows.has_content = true;
            }
            Tok::Close(text, width) => {
                rows.row.push_str(&text);
                rows.open = rows.open.saturating_sub(1);
                rows.used += width;
            }
            Tok::Break => force = true,
        }
    }
    let mut rows_out = rows.rows;
    rows_out.push(rows.row);
    (rows_out.len() > 1).then_some(rows_out)
}

/// The rows of a term being broken: those finished, the one being filled, and how many
/// delimited parts are open.
struct Rows {
    rows: Vec<String>,
    open: usize,
    row: String,
    used: f64,
    has_content: bool,
}

impl Rows {
    /// Ends the current row before a piece whose lead is `lead`: a comma stays at the end of
    /// the row, a sign starts the next (after `{}`, so that it stays binary); the open parts are
    /// closed with `\right.` and reopened with `\left.`.
    fn new_row(&mut self, lead: &str) {
        if lead == ", " {
            self.row.push(',');
        }
        for _ in 0..self.open {
            self.row.push_str(r"\right.");
        }
        self.rows.push(std::mem::take(&mut self.row));
        for _ in 0..self.open {
            self.row.push_str(r"\left.");
        }
        let sign = match lead {
            " + " => "+ ",
            " - " => "- ",
            DOT => r"\cdot ",
            _ => "",
        };
        // a sign first inside `\left.` would be unary (no space after it): `{}` makes it binary
        if self.open > 0 && !sign.is_empty() {
            self.row.push_str("{}");
        }
        self.row.push_str(sign);
        self.used = 0.0;
        self.has_content = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formula::{Accent, Delim};

    const S: FracLayout = FracLayout::Stacked;

    fn sym(name: &str) -> Formula {
        Formula::sym(Symbol::user(name))
    }

    /// `1/n + 2/n + … + k/n`, a sum of `k` fractions (each about 2 digits wide).
    fn fractions(k: i64, n: i64) -> Formula {
        Formula::sum((1..=k).map(|i| Formula::frac(Formula::int(i), Formula::int(n))))
    }

    #[test]
    fn names_are_as_wide_as_their_glyphs() {
        // one letter, Greek or not, is one digit
        assert_eq!(symbol_width("α"), 1.0);
        assert_eq!(symbol_width("i"), 1.0);
        // a longer name is the sum of its glyphs: `m` is wide, `i` narrow
        assert!(symbol_width("mmmm") > symbol_width("iiii") * 2.0);
        let shoulder = width(&sym("shoulder"), S);
        assert!((8.0..10.0).contains(&shoulder), "{shoulder}");
        // an escaped hostile name is at least a digit per character
        let end = r"}\end{document}";
        assert!(width(&sym(end), S) >= end.chars().count() as f64);
        // an accent adds nothing; a subscript adds its script in script size
        let hat = Formula::accent(Accent::Hat, sym("shoulder"));
        assert_eq!(width(&hat, S), shoulder);
        let sub = Formula::subscript(hat, Formula::int(1));
        assert!(width(&sub, S) > shoulder);
    }

    #[test]
    fn an_exponent_decimal_is_as_wide_as_it_is_set() {
        let long = Formula::Decimal("1.2e-300".to_owned());
        let plain = Formula::Decimal("0.000012".to_owned());
        // `1.2 \times 10^{-300}`: mantissa, `\times 10`, the exponent in script size
        assert!(
            (9.0..12.0).contains(&width(&long, S)),
            "{}",
            width(&long, S)
        );
        assert_eq!(width(&plain, S), 8.0);
    }

    #[test]
    fn a_sum_is_split_at_its_terms() {
        let f = fractions(12, 7);
        let lines = split_sum(&f, 10.0, S);
        assert!(lines.len() >= 3, "{lines:?}");
        assert_eq!(lines.iter().map(Vec::len).sum::<usize>(), 12);
        // each line within the budget
        for line in &lines {
            let w: f64 = line.iter().map(|t| width(t, S) + 2.6).sum();
            assert!(w <= 10.0 || line.len() == 1, "{w}: {line:?}");
        }
        // a value that fits, or is not a sum, is one line
        assert_eq!(split_sum(&f, 100.0, S).len(), 1);
        assert_eq!(split_sum(&sym("x"), 1.0, S).len(), 1);
    }

    #[test]
    fn a_tuple_is_broken_at_its_commas_when_its_coordinates_fit() {
        let f = Formula::tuple(Delim::Square, (1..=6).map(|k| fractions(2, k + 1)));
        let rows = break_term(&f, 20.0, S).expect("too wide for one row");
        assert!(rows.len() >= 2, "{rows:#?}");
        for (idx, row) in rows.iter().enumerate() {
            // every row but the last ends at a comma between coordinates, never inside one
            if idx + 1 < rows.len() {
                assert!(row.ends_with(r",\right."), "{row}");
            }
            if idx > 0 {
                assert!(row.starts_with(r"\left.\frac"), "{row}");
            }
        }
    }

    #[test]
    fn a_coordinate_too_wide_for_a_row_is_broken_on_rows_of_its_own() {
        let long = || fractions(12, 7);
        let f = Formula::tuple(Delim::Square, [long(), Formula::int(5), long()]);
        let rows = break_term(&f, 16.0, S).expect("too wide for one row");
        // the short coordinate 5 is on a row of its own, between the broken ones: the row
        // before it ends at the comma, and the next coordinate starts a new row
        let five = rows
            .iter()
            .position(|r| r == r"\left.5,\right.")
            .unwrap_or_else(|| panic!("{rows:#?}"));
        assert!(rows[five - 1].ends_with(r",\right."), "{rows:#?}");
        assert!(
            rows[five + 1].starts_with(r"\left.\frac{1}{7}"),
            "{rows:#?}"
        );
        // the broken coordinates continue with their signs
        assert!(rows[1].starts_with(r"\left.{}+ \frac"), "{rows:#?}");
        assert!(
            rows.last().is_some_and(|r| r.ends_with(r"\right]")),
            "{rows:#?}"
        );
    }

    #[test]
    fn a_wide_head_before_parentheses_ends_the_first_row_early() {
        // sin(long name/2)(a i + b j + c k): the parenthesised sum fits a row by itself, but not
        // after the head, so it is broken at its terms
        let name = sym("shoulder angle");
        let sin = Formula::call(
            Symbol::spelled(r"\sin", "sin", "sin"),
            Formula::frac(name, Formula::int(2)),
        );
        let unit = |u: &'static str| Formula::sym(Symbol::from_static(u, u));
        let axis = |k: i64, u: &'static str| {
            Formula::product([
                Formula::subscript(sym("shoulder"), Formula::int(k)),
                unit(u),
            ])
        };
        let inner = Formula::sum([axis(1, "i"), axis(2, "j"), axis(3, "k")]);
        let budget = width(&inner, S) + 2.0;
        let term = Formula::product([sin, Formula::group(inner)]);
        let rows = break_term(&term, budget, S).expect("head and parentheses do not fit");
        assert!(rows[0].starts_with(r"\sin\left("), "{rows:#?}");
        assert!(rows[0].ends_with(r"\right."), "{rows:#?}");
        assert!(
            rows[1].starts_with(r"\left.{}+ \mathrm{shoulder}_"),
            "{rows:#?}"
        );
        assert!(
            rows.last().is_some_and(|r| r.ends_with(r"k\right)")),
            "{rows:#?}"
        );
    }

    #[test]
    fn an_explicit_product_of_long_names_is_broken_before_a_dot() {
        let long = || sym("MMMMMMMMMMMMMMMMMMMM");
        let rule = Formula::dot([long(), long(), sym("x")]);
        let rows = break_term(&rule, 40.0, S).expect("two long names do not fit");
        assert_eq!(
            rows,
            [
                r"\mathrm{MMMMMMMMMMMMMMMMMMMM}",
                r"\cdot \mathrm{MMMMMMMMMMMMMMMMMMMM} \cdot x"
            ]
        );
    }

    #[test]
    fn a_term_that_fits_or_has_no_place_to_break_is_not_broken() {
        assert_eq!(break_term(&fractions(3, 7), 100.0, S), None);
        assert_eq!(break_term(&sym("a_very_long_name_indeed"), 5.0, S), None);
    }
}

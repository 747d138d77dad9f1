//! Line breaking for displayed LaTeX: an estimate of how wide a formula is set, and the split of
//! a long sum into lines at its top-level `+` and `-`.
//!
//! Widths are in "digits": the width of one digit in display math (5 pt at 10 pt type), so an
//! article's text width (345 pt) is about 69. The estimate errs on the wide side.

use crate::formula::{Formula, FracLayout, Prec, Slot, Symbol, needs_parens};

/// The estimated width of `f` set in display math, in digits.
pub(crate) fn width(f: &Formula, l: FracLayout) -> f64 {
    let paren = |child: &Formula, min: Prec| {
        if child.precedence(l) < min { 2.0 } else { 0.0 }
    };
    match f {
        Formula::Int(n) => n.to_string().len() as f64,
        Formula::Decimal(s) => s.len() as f64,
        Formula::Sym(s) => s.text().chars().count().max(1) as f64,
        Formula::Sum(terms) => {
            let mut w = 0.0;
            for (idx, t) in terms.iter().enumerate() {
                let (neg, m) = t.clone().into_sign();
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
        Formula::Tuple { items, .. } => items.iter().map(|x| width(x, l) + 1.6).sum::<f64>() + 2.4,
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

/// A piece of a term being broken across rows.
enum Tok {
    /// Opens a delimited part: `lead`, then `text` (ending in `\left(`), closed by `close`.
    Open {
        lead: &'static str,
        text: String,
        close: String,
        width: f64,
    },
    /// A piece that is never broken: `lead` (`""`, `" + "`, `" - "`, `", "`), then `body`.
    Item {
        lead: &'static str,
        body: String,
        width: f64,
    },
    /// Closes the innermost open part: the text (`\right)`, and what follows the parentheses,
    /// ` i`) and its width.
    Close(String, f64),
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
        Formula::Sum(terms) if !terms.is_empty() => {
            for (idx, t) in terms.iter().enumerate() {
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
                close: r"\right)".to_owned(),
                width: fs[..at].iter().map(|x| width(x, l) + 0.3).sum::<f64>() + 1.2,
            });
            flatten(inner, "", budget, l, out);
            out.push(Tok::Close(format!(r"\right){tail}"), tail_width + 1.2));
        }
        Formula::Tuple { delim, items } => {
            let (open, close) = delim.chars();
            out.push(Tok::Open {
                lead,
                text: format!(r"\left{open}"),
                close: format!(r"\right{close}"),
                width: 1.2,
            });
            for (idx, item) in items.iter().enumerate() {
                flatten(item, if idx == 0 { "" } else { ", " }, budget, l, out);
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

/// The width of the lead before a piece: a binary sign (as in [`width`] of a sum) or a comma.
fn lead_width(lead: &str) -> f64 {
    match lead {
        " + " | " - " => 2.6,
        ", " => 1.6,
        _ => 0.0,
    }
}

/// Breaks a single term that is wider than `budget` into row bodies, inside its parentheses or
/// between the items of a tuple; each row closes the parts still open with `\right.` and the
/// next reopens them with `\left.`. `None` when the term has no place to break.
pub(crate) fn break_term(term: &Formula, budget: f64, l: FracLayout) -> Option<Vec<String>> {
    if width(term, l) <= budget {
        return None;
    }
    let mut toks = Vec::new();
    flatten(term, "", budget, l, &mut toks);
    let mut rows: Vec<String> = Vec::new();
    let mut open: Vec<String> = Vec::new();
    let mut row = String::new();
    let mut used = 0.0;
    let mut has_content = false;
    for tok in toks {
        match tok {
            Tok::Open {
                lead,
                text,
                close,
                width,
            } => {
                row.push_str(lead);
                row.push_str(&text);
                open.push(close);
                used += width;
            }
            Tok::Item { lead, body, width } => {
                let width = width + lead_width(lead);
                if has_content && used + width > budget {
                    if lead == ", " {
                        row.push(',');
                    }
                    for _ in &open {
                        row.push_str(r"\right.");
                    }
                    rows.push(std::mem::take(&mut row));
                    for _ in &open {
                        row.push_str(r"\left.");
                    }
                    row.push_str(match lead {
                        " + " => "+ ",
                        " - " => "- ",
                        _ => "",
                    });
                    used = 0.0;
                } else {
                    row.push_str(lead);
                }
                row.push_str(&body);
                used += width;
                has_content = true;
            }
            Tok::Close(text, width) => {
                row.push_str(&text);
                open.pop();
                used += width;
            }
        }
    }
    rows.push(row);
    (rows.len() > 1).then_some(rows)
}

//! An expression as a [`Formula`], so a derivation can show a definition the way it was
//! written (`\alpha = \alpha_t \cdot \alpha_r`) before its value.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Pow, Signed, Zero};

use super::ast::{Constant, Expr, ExprKind, Mark, MulOp};
use crate::formula::{Accent, Delim, Formula, Layout, Symbol, ToFormula};
use crate::render::{latex, plain, text, value_formula};
use crate::trace::{Label, Operation, Step, Value};

const PI: Symbol = Symbol::spelled(r"\pi", "pi", "π");
/// The degree sign: `30°` in text, `30{}^{\circ}` in LaTeX (the empty group lets it follow a
/// power), `30*deg` in plain syntax, which reads back in.
const DEGREE: Symbol = Symbol::spelled(r"{}^{\circ}", "deg", "°");
const COS: Symbol = Symbol::from_static(r"\cos", "cos");
const SIN: Symbol = Symbol::from_static(r"\sin", "sin");

/// The formula of `e`: names as their labels, `*` as a centred dot, `/` as a fraction,
/// juxtaposition as juxtaposition.
#[must_use]
pub(crate) fn expr_formula(e: &Expr) -> Formula {
    match &e.kind {
        ExprKind::Number(r) => {
            let n = Formula::int(r.numer().clone());
            if r.denom().is_one() {
                n
            } else {
                Formula::frac(n, Formula::int(r.denom().clone()))
            }
        }
        ExprKind::Constant(c) => Formula::sym(match c {
            Constant::I => Symbol::I,
            Constant::J => Symbol::J,
            Constant::K => Symbol::K,
            Constant::Eps => Symbol::EPSILON,
            Constant::Pi => PI,
            Constant::Degree => DEGREE,
        }),
        ExprKind::Name(n) => n.label().formula(),
        ExprKind::Neg(x) => expr_formula(x).negate(),
        ExprKind::Sum(first, rest) => Formula::sum(std::iter::once(expr_formula(first)).chain(
            rest.iter().map(|(minus, t)| {
                let f = expr_formula(t);
                if *minus { f.negate() } else { f }
            }),
        )),
        ExprKind::Product(first, rest) => product_chain(first, rest),
        ExprKind::Pow(b, x) => Formula::pow(expr_formula(b), expr_formula(x)),
        ExprKind::Call { name, args, .. } => {
            let arg = |i: usize| args.get(i).map_or_else(Formula::zero, expr_formula);
            match (name.as_str(), args.len()) {
                ("sqrt", 1) => Formula::sqrt(arg(0)),
                ("cos", 1) => Formula::call(COS, arg(0)),
                ("sin", 1) => Formula::call(SIN, arg(0)),
                _ => Formula::call(
                    Symbol::new(
                        format!(r"\operatorname{{{}}}", name.replace('_', r"\_")),
                        name.clone(),
                    ),
                    Formula::tuple(Delim::Round, args.iter().map(expr_formula)),
                ),
            }
        }
        ExprKind::Tuple(items) => Formula::tuple(Delim::Round, items.iter().map(expr_formula)),
        ExprKind::Matrix(rows) => Formula::tuple(
            Delim::Matrix,
            rows.iter()
                .map(|r| Formula::tuple(Delim::Square, r.iter().map(expr_formula))),
        ),
        ExprKind::Det(rows) => determinant(rows),
        ExprKind::Conjugate(mark, x) => {
            let x = expr_formula(x);
            match mark {
                Mark::Bar => Formula::accent(Accent::Bar, x),
                Mark::Hat => Formula::accent(Accent::Hat, x),
                Mark::Tilde => Formula::accent(Accent::Tilde, x),
                Mark::Star => Formula::pow(x, Formula::sym(Symbol::new("*", "*"))),
                Mark::Dagger => Formula::pow(
                    x,
                    Formula::sym(Symbol::new(r"\dagger", "dagger").with_text("†")),
                ),
            }
        }
        ExprKind::Norm(x) => {
            let x = expr_formula(x);
            Formula::sym(
                Symbol::new(
                    format!(r"\left\lVert {} \right\rVert", latex(&x)),
                    format!("|{}|", plain(&x)),
                )
                .with_text(format!("‖{}‖", text(&x))),
            )
        }
        ExprKind::Apply { name, args, .. } => {
            let f = name.label().formula();
            let callee = Symbol::new(latex(&f), name.plain()).with_text(text(&f));
            let arg = match args.as_slice() {
                [one] => expr_formula(one),
                _ => Formula::tuple(Delim::Round, args.iter().map(expr_formula)),
            };
            Formula::call(callee, arg)
        }
        ExprKind::Ambiguous(readings) => readings.first().map_or_else(
            || Formula::sym(Symbol::new(r"\ldots", "...")),
            |r| expr_formula(&r.expr),
        ),
        ExprKind::Unreadable(err) => {
            let written = err
                .origin
                .as_ref()
                .and_then(|o| o.text.as_ref())
                .and_then(|t| t.get(err.span.start..err.span.end))
                .unwrap_or("...")
                .to_string();
            Formula::sym(Symbol::new(written.clone(), written))
        }
    }
}

/// The most nodes a product chain may nest (a division, or a change between implicit, explicit
/// and cross products, each wraps what came before): a longer chain (`2/2/2/…`, 500,000
/// divisions fit in the largest input) is shown flat, as one group, so that no formula built
/// from the input is deeper than about this many nodes per bracket the readers accept
/// ([`LanguageLimits::max_depth`](super::LanguageLimits::max_depth)).
const CHAIN_DEPTH: usize = 8;

/// How an operand joins the chain before it: the kind of product, after a degree's `*` is read
/// as juxtaposition.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Join {
    Implicit,
    Dot,
    Div,
    Cross,
}

/// The joins of a product chain's operands, a degree standing after its number however it was
/// joined (`30*deg` is 30°).
fn joins(rest: &[(MulOp, Expr)]) -> impl Iterator<Item = (Join, &Expr)> {
    rest.iter().map(|(op, f)| {
        let join = match (&f.kind, op) {
            (ExprKind::Constant(Constant::Degree), MulOp::Mul | MulOp::Implicit) => Join::Implicit,
            (_, MulOp::Implicit) => Join::Implicit,
            (_, MulOp::Mul | MulOp::Dot) => Join::Dot,
            (_, MulOp::Div) => Join::Div,
            (_, MulOp::Cross) => Join::Cross,
        };
        (join, f)
    })
}

/// The formula of the product chain `first op f op f …`, left to right: a run of juxtaposed
/// factors is one implicit product, a run joined by `*` or `\cdot` one explicit product, a run
/// of cross products one `a × b × c`, and each division a fraction of all that came before.
/// A chain that would nest deeper than [`CHAIN_DEPTH`] is written flat ([`flat_chain`]).
/// Linear in the chain's length.
fn product_chain(first: &Expr, rest: &[(MulOp, Expr)]) -> Formula {
    // how deep the nested form would be: a node per division and per change of join
    let mut depth = 0usize;
    let mut last = None;
    for (join, _) in joins(rest) {
        if join == Join::Div || last != Some(join) {
            depth += 1;
        }
        last = Some(join);
    }
    let head = match (&first.kind, rest.first()) {
        // `22.5°` stays a decimal: `45/2°` would read as 45/(2°)
        (ExprKind::Number(r), Some((_, d))) if d.kind == ExprKind::Constant(Constant::Degree) => {
            decimal(r).unwrap_or_else(|| expr_formula(first))
        }
        _ => expr_formula(first),
    };
    if depth > CHAIN_DEPTH {
        return flat_chain(head, rest);
    }
    // the run being built: its join and its operands, the first of which is what came before
    let mut acc = head;
    let mut run: Option<(Join, Vec<Formula>)> = None;
    let close = |run: &mut Option<(Join, Vec<Formula>)>, acc: Formula| match run.take() {
        Some((Join::Implicit, fs)) => Formula::product(fs),
        Some((Join::Dot, fs)) => Formula::dot(fs),
        Some((_, fs)) => infix(&fs, (r"\times", "×")),
        None => acc,
    };
    for (join, f) in joins(rest) {
        let f = expr_formula(f);
        if join == Join::Div {
            acc = close(&mut run, acc);
            acc = Formula::frac(acc, f);
            continue;
        }
        match &mut run {
            Some((j, fs)) if *j == join => fs.push(f),
            _ => {
                let before = close(&mut run, std::mem::replace(&mut acc, Formula::one()));
                run = Some((join, vec![before, f]));
            }
        }
    }
    close(&mut run, acc)
}

/// A long product chain written flat, as it was written, in one group: `(a/b·c/d)`. Each
/// operand is in parentheses where it binds looser than a product (after `/`, looser than a
/// power); juxtaposed operands stay one implicit product. Linear in the chain's length, and
/// only as deep as one operand.
fn flat_chain(head: Formula, rest: &[(MulOp, Expr)]) -> Formula {
    use crate::formula::FracLayout;
    let mut parts: Vec<(Join, Vec<Formula>)> = vec![(Join::Implicit, vec![head])];
    for (join, f) in joins(rest) {
        crate::budget::check("showing a product");
        let f = expr_formula(f);
        match (join, parts.last_mut()) {
            (Join::Implicit, Some((Join::Implicit, run))) => run.push(f),
            _ => parts.push((join, vec![f])),
        }
    }
    let (mut l, mut p, mut t) = (String::new(), String::new(), String::new());
    for (idx, (join, run)) in parts.into_iter().enumerate() {
        let (sl, sp, st) = match join {
            Join::Implicit if idx == 0 => ("", "", ""),
            // juxtaposition after a division or another product: an explicit product sign,
            // so that it reads left to right
            Join::Implicit | Join::Dot => (r" \cdot ", "*", "·"),
            Join::Div => ("/", "/", "/"),
            Join::Cross => (r" \times ", " × ", " × "),
        };
        let f = Formula::product(run);
        let slot = if join == Join::Div {
            crate::formula::Slot::FracDen
        } else {
            crate::formula::Slot::Factor
        };
        let f = if crate::formula::needs_parens(&f, slot, FracLayout::Inline) {
            Formula::group(f)
        } else {
            f
        };
        l.push_str(sl);
        l.push_str(&latex(&f));
        p.push_str(sp);
        p.push_str(&plain(&f));
        t.push_str(st);
        t.push_str(&text(&f));
    }
    Formula::group(Formula::sym(Symbol::new(l, p).with_text(t)))
}

/// `a op b op c …` with the operator `op` (LaTeX, text and plain): an operand that is a sum or
/// a negation in parentheses.
fn infix(operands: &[Formula], (op_latex, op_text): (&str, &str)) -> Formula {
    let wrap = |f: &Formula| match f {
        Formula::Sum(_) | Formula::Neg(_) => Formula::group(f.clone()),
        f => f.clone(),
    };
    let (mut l, mut p, mut t) = (Vec::new(), Vec::new(), Vec::new());
    for f in operands {
        crate::budget::check("showing a product");
        let f = wrap(f);
        l.push(latex(&f));
        p.push(plain(&f));
        t.push(text(&f));
    }
    Formula::sym(
        Symbol::new(
            l.join(&format!(" {op_latex} ")),
            p.join(&format!(" {op_text} ")),
        )
        .with_text(t.join(&format!(" {op_text} "))),
    )
}

/// A determinant as a `vmatrix` (plain syntax `det([[a, b], [c, d]])`).
fn determinant(rows: &[Vec<Expr>]) -> Formula {
    let cells: Vec<Vec<Formula>> = rows
        .iter()
        .map(|r| r.iter().map(expr_formula).collect())
        .collect();
    let join = |render: fn(&Formula) -> String, cell: &str, row: &str| {
        cells
            .iter()
            .map(|r| r.iter().map(render).collect::<Vec<_>>().join(cell))
            .collect::<Vec<_>>()
            .join(row)
    };
    Formula::sym(
        Symbol::new(
            format!(
                r"\begin{{vmatrix}} {} \end{{vmatrix}}",
                join(latex, " & ", r" \\ ")
            ),
            format!("det([[{}]])", join(plain, ", ", "], [")),
        )
        .with_text(format!("det[[{}]]", join(text, ", ", "], ["))),
    )
}

/// A number literal that is not an integer as the decimal it was written as (a decimal
/// literal's denominator divides a power of ten; its trailing zeros are not kept), or `None`
/// for an integer or any other rational.
fn decimal(r: &BigRational) -> Option<Formula> {
    if r.is_integer() || r.is_negative() {
        return None;
    }
    // the number of places: the larger power of 2 or 5 in the denominator, which has no other
    // prime factor
    let mut rest = r.denom().clone();
    let mut count = |p: u8| {
        let p = BigInt::from(p);
        let mut n = 0usize;
        while (&rest % &p).is_zero() {
            rest /= &p;
            n += 1;
        }
        n
    };
    let places = count(2).max(count(5));
    if !rest.is_one() {
        return None;
    }
    let scaled = r.numer() * (Pow::pow(BigInt::from(10u8), places) / r.denom());
    let digits = format!("{scaled:0>width$}", width = places + 1);
    let (int, frac) = digits.split_at(digits.len() - places);
    Some(Formula::Decimal(format!("{int}.{frac}")))
}

/// The derivation step `label = rule = value`, or `label = value` (given data) when the rule
/// reads the same as the value (`u = (1/3, 2/3, 2/3)`).
pub(crate) fn evaluated_step<T: ToFormula>(
    label: Label,
    rule: Formula,
    value: Value<T>,
) -> Step<T> {
    let shown = value_formula(&value, Layout::default());
    if plain(&rule) == plain(&shown) {
        Step::new(label, Operation::Given, value)
    } else {
        Step::new(label, Operation::Evaluated, value).with_rule(rule)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::language::{LanguageLimits, parse_expression};
    use crate::render::{latex, plain, text};

    fn formula(src: &str) -> Formula {
        let e = parse_expression(src, &LanguageLimits::default())
            .unwrap_or_else(|e| panic!("{src}: {e}"));
        expr_formula(&e)
    }

    #[test]
    fn degrees_show_as_written() {
        for (src, t, l, p) in [
            ("30deg", "30°", r"30{}^{\circ}", "30*deg"),
            ("30°", "30°", r"30{}^{\circ}", "30*deg"),
            ("30*deg", "30°", r"30{}^{\circ}", "30*deg"),
            ("-22.5°", "−22.5°", r"-22.5{}^{\circ}", "-22.5*deg"),
            ("0.125deg", "0.125°", r"0.125{}^{\circ}", "0.125*deg"),
            (
                "(1 + 2)*deg",
                "(1 + 2)°",
                r"\left(1 + 2\right){}^{\circ}",
                "(1 + 2)*deg",
            ),
            ("2*30deg", "2·30°", r"2 \cdot 30{}^{\circ}", "2*30*deg"),
            ("0.5", "1/2", r"\frac{1}{2}", "1/2"),
        ] {
            let f = formula(src);
            assert_eq!(
                (text(&f), latex(&f), plain(&f)),
                (t.into(), l.into(), p.into()),
                "{src}"
            );
        }
    }

    /// How many levels `f` nests (a leaf is one).
    fn depth(f: &Formula) -> usize {
        match f {
            Formula::Sum(v) | Formula::Product(v) | Formula::Dot(v) | Formula::Equals(v) => {
                1 + v.iter().map(depth).max().unwrap_or(0)
            }
            Formula::Tuple { items, .. } => 1 + items.iter().map(depth).max().unwrap_or(0),
            Formula::Neg(x)
            | Formula::Sqrt(x)
            | Formula::Accent(_, x)
            | Formula::Group(x)
            | Formula::Call { arg: x, .. } => 1 + depth(x),
            Formula::Frac { num: a, den: b }
            | Formula::Pow { base: a, exp: b }
            | Formula::Sub { base: a, script: b } => 1 + depth(a).max(depth(b)),
            _ => 1,
        }
    }

    #[test]
    fn a_short_product_chain_nests_as_written() {
        for (src, t, l, p) in [
            ("2/3/5", "2/3/5", r"\frac{\frac{2}{3}}{5}", "2/3/5"),
            (
                "2*3/5*7",
                "2·3/5·7",
                r"\frac{2 \cdot 3}{5} \cdot 7",
                "2*3/5*7",
            ),
            ("2/(3*5)", "2/(3·5)", r"\frac{2}{3 \cdot 5}", "2/(3*5)"),
        ] {
            let f = formula(src);
            assert_eq!(
                (text(&f), latex(&f), plain(&f)),
                (t.into(), l.into(), p.into()),
                "{src}"
            );
        }
    }

    #[test]
    fn a_long_product_chain_is_flat() {
        // more than CHAIN_DEPTH divisions: one group, written as it was
        let src = (1..=12)
            .map(|k| k.to_string())
            .collect::<Vec<_>>()
            .join("/");
        let f = formula(&src);
        assert_eq!(plain(&f), format!("({src})"));
        assert_eq!(latex(&f), format!(r"\left({src}\right)"));
        assert!(depth(&f) <= 3, "{f:?}");
        // an operand that binds looser than a power is in parentheses after `/`, one looser
        // than a product after `*`
        let src = format!("(1 + 2)*{}/(3*4)/(-5)", "6/".repeat(10) + "7");
        assert_eq!(
            plain(&formula(&src)),
            format!("((1 + 2)*{}/(3*4)/(-5))", "6/".repeat(10) + "7")
        );
        // a chain of 200,000 divisions (the largest input holds 500,000) is built in one pass
        // and is as shallow
        let long = vec!["2"; 200_000].join("/");
        let f = formula(&long);
        assert_eq!(depth(&f), 2);
        assert_eq!(plain(&f).len(), long.len() + 2);
    }

    #[test]
    fn a_decimal_is_written_back_only_when_it_is_one() {
        let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let shown = |x: BigRational| decimal(&x).map(|f| plain(&f));
        assert_eq!(shown(r(45, 2)), Some("22.5".into()));
        assert_eq!(shown(r(1, 1000)), Some("0.001".into()));
        assert_eq!(shown(r(7, 40)), Some("0.175".into()));
        assert_eq!(shown(r(1, 3)), None);
        assert_eq!(shown(r(3, 1)), None);
        assert_eq!(shown(r(-1, 2)), None);
    }
}

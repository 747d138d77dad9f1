//! An expression as a [`Formula`], so a derivation can show a definition the way it was
//! written (`\alpha = \alpha_t \cdot \alpha_r`) before its value.

use num_traits::One;

use super::ast::{Constant, Expr, ExprKind, MulOp};
use crate::formula::{Delim, Formula, Symbol, ToFormula};
use crate::render::{Layout, plain, value_formula};
use crate::trace::{Label, Operation, Step, Value};

const PI: Symbol = Symbol::spelled(r"\pi", "pi", "π");
const COS: Symbol = Symbol::from_static(r"\cos", "cos");
const SIN: Symbol = Symbol::from_static(r"\sin", "sin");

/// The formula of `e`: names as their labels, `*` as a centred dot, `/` as a fraction,
/// juxtaposition as juxtaposition.
#[must_use]
pub fn expr_formula(e: &Expr) -> Formula {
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
        }),
        ExprKind::Name(n) => n.label().formula(),
        ExprKind::Neg(x) => expr_formula(x).negate(),
        ExprKind::Sum(first, rest) => Formula::sum(std::iter::once(expr_formula(first)).chain(
            rest.iter().map(|(minus, t)| {
                let f = expr_formula(t);
                if *minus { f.negate() } else { f }
            }),
        )),
        ExprKind::Product(first, rest) => {
            let mut acc = expr_formula(first);
            let mut implicit: Vec<Formula> = Vec::new();
            let mut dotted: Vec<Formula> = Vec::new();
            for (op, f) in rest {
                let f = expr_formula(f);
                match op {
                    MulOp::Implicit => {
                        if implicit.is_empty() {
                            implicit.push(acc.clone());
                        }
                        implicit.push(f);
                        acc = Formula::product(implicit.clone());
                    }
                    MulOp::Mul => {
                        if dotted.is_empty() {
                            dotted.push(acc.clone());
                        }
                        dotted.push(f);
                        acc = Formula::dot(dotted.clone());
                        implicit.clear();
                    }
                    MulOp::Div => {
                        acc = Formula::frac(acc, f);
                        implicit.clear();
                        dotted.clear();
                    }
                }
            }
            acc
        }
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
    }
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

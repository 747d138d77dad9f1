//! Values as text: plain syntax that reads back in (and that SymPy's `sympify` reads), with a
//! number-field generator written through its closed form (`2*cos(2*pi/7)^2 - 1`), never
//! through a name defined elsewhere; and LaTeX.
//!
//! A value the derivation also holds is spelled by the render layer, by the same formula as a
//! step's value (`render::derivation::value`); this file adds only what the language alone
//! has: records, closed forms and `f64` approximations.

use crate::formula::ToFormula;
use crate::formula::angle_formula;
use crate::geometry::Angle;
use crate::render::{closed_formula, closed_value_formula};
use crate::render::{latex, plain};

use super::value::{LangScalar, Value};

/// The scalar `x` in self-contained plain syntax: `cos(2*pi/7)^2`, `4/3 - sqrt(3)`.
#[must_use]
pub fn plain_closed<X: ToFormula + ?Sized>(x: &X) -> String {
    plain(&closed_formula(x))
}

/// The scalar `x` in LaTeX, generators through their closed forms.
#[must_use]
pub fn latex_closed<X: ToFormula + ?Sized>(x: &X) -> String {
    latex(&closed_formula(x))
}

/// The exact coefficients of a value, each in self-contained plain syntax (an angle as
/// `pi/3`).
#[must_use]
pub fn exact_strings<T: LangScalar>(v: &Value<T>) -> Vec<String> {
    match v {
        Value::Trace(crate::trace::Value::Angle(a), _) => vec![angle_plain(*a)],
        Value::WideAngle(_) => vec![value_plain(v)],
        Value::Expression { plain, .. } => vec![plain.clone()],
        Value::Record(fields) => fields.iter().flat_map(|(_, v)| exact_strings(v)).collect(),
        Value::Approx(_) => Vec::new(),
        Value::Trace(..) => v
            .coefficients()
            .into_iter()
            .map(|c| c.quick_plain().unwrap_or_else(|| plain_closed(c)))
            .collect(),
    }
}

/// The angle in plain syntax: `pi/3`, `-2*pi/5`, `0`.
#[must_use]
pub fn angle_plain(a: Angle) -> String {
    plain(&angle_formula(a.numer(), a.denom()))
}

/// The whole value in plain syntax that reads back in: `4/3 - sqrt(3)`,
/// `(1, 2, 3)`, `sqrt(3)/2 + 1/6*i + …`, a matrix as `[[…], […]]` rows.
#[must_use]
pub fn value_plain<T: LangScalar>(v: &Value<T>) -> String {
    match v {
        Value::Trace(shared, _) => plain(&closed_value_formula(shared, true)),
        Value::WideAngle(r) => plain(&angle_formula(r.numer().clone(), r.denom().clone())),
        // a record as its step prints it: `(direction = (0, 0, 1), …, pitch = 0)`
        Value::Record(fields) => plain(&closed_value_formula(&Value::trace_record(fields), true)),
        Value::Expression { plain, .. } => plain.clone(),
        // never mistaken for an exact value: `≈` does not read back in
        Value::Approx(v) => format!("≈ {}", value_plain(v.as_ref())),
    }
}

/// The whole value in LaTeX (the paper's layout for dual quaternions), generators through
/// their closed forms.
#[must_use]
pub fn value_latex<T: LangScalar>(v: &Value<T>) -> String {
    match v {
        Value::Trace(shared, _) => latex(&closed_value_formula(shared, false)),
        Value::WideAngle(r) => latex(&angle_formula(r.numer().clone(), r.denom().clone())),
        Value::Record(fields) => latex(&closed_value_formula(&Value::trace_record(fields), false)),
        Value::Expression { latex, .. } => latex.clone(),
        Value::Approx(v) => format!(r"\approx {}", value_latex(v.as_ref())),
    }
}

//! A value as a formula: the one place that decides how each kind of value is spelled, for a
//! derivation's steps and for the language's value lines alike.
//!
//! A step writes a number-field generator under its symbol (`c`, with `c = cos(2π/7)` stated
//! after the steps); a value line is self-contained, each generator replaced by its closed form
//! ([`closed_value_formula`]). Otherwise the two are the same formula, so every output format
//! spells a value alike in both (a matrix is a `pmatrix` in LaTeX, `[[…], …]` in plain and
//! text). In the plain syntax the language reads back, a value line writes a line and a plane
//! as the calls that make them (`plucker(d, m)`, `plane(n, offset)`).

use crate::formula::{
    Delim, Formula, GeneratorDefinition, GeneratorNames, Layout, Symbol, ToFormula,
    dual_quaternion_formula, matrix_formula, stated_definitions,
};
use crate::render::{latex, plain};
use crate::trace::Value;

use super::angle_formula;

/// The presentation of a step's value in `layout`.
pub fn value_formula<T: ToFormula>(value: &Value<T>, layout: Layout) -> Formula {
    formula_of(value, layout, false)
}

/// `value`'s formula; with `source`, a line and a plane as the calls of the language that
/// make them.
fn formula_of<T: ToFormula>(value: &Value<T>, layout: Layout, source: bool) -> Formula {
    let tuple = |v: &[T; 3]| Formula::tuple(Delim::Round, v.iter().map(ToFormula::to_formula));
    let call = |name: &'static str, tex: &'static str, args: [Formula; 2]| {
        Formula::call(Symbol::new(tex, name), Formula::tuple(Delim::Round, args))
    };
    match value {
        Value::Scalar(x) => x.to_formula(),
        Value::Dual(d) => d.to_formula(),
        Value::Quaternion(q) => q.to_formula(),
        Value::DualQuaternion(dq) => dual_quaternion_formula(dq, layout),
        Value::Vector(v) => tuple(v),
        Value::Point(p) => Formula::tuple(Delim::Square, p.iter().map(ToFormula::to_formula)),
        Value::Line(l) if source => call(
            "plucker",
            r"\operatorname{plucker}",
            [tuple(&l.direction), tuple(&l.moment)],
        ),
        Value::Line(l) => Formula::tuple(Delim::Round, [tuple(&l.direction), tuple(&l.moment)]),
        Value::Plane(p) if source => call(
            "plane",
            r"\operatorname{plane}",
            [tuple(&p.normal), p.offset.to_formula()],
        ),
        Value::Plane(p) => Formula::tuple(Delim::Round, [tuple(&p.normal), p.offset.to_formula()]),
        Value::Matrix(m) => matrix_formula(m.row_slices()),
        Value::Angle(a) => angle_formula(a.numer(), a.denom()),
        Value::Record(fields) => Formula::tuple(
            Delim::Round,
            fields.iter().map(|(name, v)| {
                Formula::equals([
                    Formula::sym(Symbol::user(name)),
                    formula_of(v, layout, source),
                ])
            }),
        ),
        Value::Formula(f, _) => f.clone(),
    }
}

/// The presentation of a step's value in `layout`, each coefficient's generator under the
/// symbol `names` give it (`c_1`, `c_2`, … when values of several fields are shown together;
/// see [`Derivation::generator_names`](crate::trace::Derivation::generator_names)). With names
/// that rename nothing, [`value_formula`].
pub fn named_value_formula<T: ToFormula>(
    value: &Value<T>,
    layout: Layout,
    names: &GeneratorNames,
) -> Formula {
    if names.is_identity() {
        value_formula(value, layout)
    } else {
        value_formula(&value.map(&|x| names.named(x)), layout)
    }
}

/// The definitions of the named symbols in a step's value (see [`ToFormula::definitions`]),
/// each once, under the symbols the value's presentation writes ([`value_formula`]); a
/// derivation shows them under its
/// [`generator_names`](crate::trace::Derivation::generator_names).
pub fn value_definitions<T: ToFormula>(value: &Value<T>) -> Vec<GeneratorDefinition> {
    stated_definitions(value.coefficients())
}

/// The value self-contained, as a value line shows it: [`value_formula`] in the paper's
/// layout with every generator that has a closed form replaced by it, coefficient by
/// coefficient; with `source`, in the language's own calls where plain syntax needs them to
/// read back (see the module's documentation).
pub(crate) fn closed_value_formula<T: ToFormula>(value: &Value<T>, source: bool) -> Formula {
    formula_of(&value.map(&Closed), Layout::Paper, source)
}

/// The formula of `x` with every generator that has a closed form replaced by it.
pub(crate) fn closed_formula<X: ToFormula + ?Sized>(x: &X) -> Formula {
    let f = x.to_formula();
    let pairs: Vec<(Symbol, Symbol)> = x
        .definitions()
        .iter()
        .filter_map(|d| match d.value.as_ref()? {
            Formula::Equals(sides) if sides.len() == 2 => {
                Some((d.symbol.clone(), closed_symbol(&sides[1])))
            }
            _ => None,
        })
        .collect();
    if pairs.is_empty() {
        f
    } else {
        f.substitute(&pairs)
    }
}

/// A generator's closed form as one symbol: plain as it is (`cos(2*pi/7)`, a call, so `^2`
/// after it is its power); LaTeX with the argument in brackets
/// (`\cos\left(\frac{2\pi}{7}\right)`), so that a power after it reads as the power of the
/// cosine, not of its argument.
fn closed_symbol(rhs: &Formula) -> Symbol {
    let tex = match rhs {
        Formula::Call { name, arg } => {
            format!(r"{}\left({}\right)", name.latex(), latex(arg.as_ref()))
        }
        other => format!(r"\left({}\right)", latex(other)),
    };
    let text = match rhs {
        Formula::Call { .. } | Formula::Sym(_) | Formula::Int(_) => plain(rhs),
        // a sum (the primitive element of a compositum, θ_a + k·θ_b) in brackets, so that
        // `c*θ^2` reads back as the power of the whole
        other => format!("({})", plain(other)),
    };
    Symbol::new(tex, text)
}

/// A scalar shown with its generators in closed form (so an algebra value built of these is
/// shown coefficient by coefficient, each through its own generator).
struct Closed<'a, X: ?Sized>(&'a X);

impl<X: ToFormula + ?Sized> ToFormula for Closed<'_, X> {
    fn to_formula(&self) -> Formula {
        closed_formula(self.0)
    }
}

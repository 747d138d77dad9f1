//! What the builtins share: reading an argument as the kind a function takes (with the error
//! that names it), the labels a traced call records, and a call written as a formula.

use super::super::error::{ErrorKind, LangError};
use super::super::rule::evaluated_step;
use super::super::span::Span;
use super::super::value::{LangScalar, Value, at, reduced_angle};
use crate::algebra::DualQuaternion;
use crate::formula::{Formula, Symbol};
use crate::geometry::Angle;
use crate::trace::Value as Shared;
use crate::trace::{Label, Names, Operation, Step, Trace};

/// The error of a failed geometry or scalar operation, at `span`.
pub(super) fn math(span: Span) -> impl Fn(crate::Error) -> LangError {
    move |e| LangError::from_math(span, e)
}

pub(super) fn want_vector<T: LangScalar>(
    v: &Value<T>,
    what: &str,
    span: Span,
) -> Result<[T; 3], LangError> {
    v.wanted(Value::as_vector, what, "a vector (x, y, z)", span)
}

pub(super) fn want_motion<T: LangScalar>(
    v: &Value<T>,
    what: &str,
    span: Span,
) -> Result<DualQuaternion<T>, LangError> {
    v.to_dual_quaternion().ok_or_else(|| {
        LangError::new(
            ErrorKind::Type,
            span,
            format!(
                "{what} must be a dual quaternion (or a quaternion or number), not {}",
                v.kind_words()
            ),
        )
    })
}

pub(super) fn want_angle<T: LangScalar>(v: &Value<T>, span: Span) -> Result<Angle, LangError> {
    match v.as_angle() {
        Some(a) => Ok(a),
        None if v.as_rational().is_some_and(num_traits::Zero::is_zero) => Ok(Angle::zero()),
        // an angle past 64 bits: reduced modulo 4π (the same rotation), or the limit error
        None if v.angle_multiple().is_some() => {
            let r = v.angle_multiple().unwrap_or_default();
            at(span, reduced_angle(&r))
        }
        None => {
            let what = match v.as_scalar() {
                Some(_) => "a number that is not a rational multiple of π".to_string(),
                None => v.kind_words().to_string(),
            };
            Err(LangError::new(
                ErrorKind::Type,
                span,
                format!("the angle must be a rational multiple of π; this is {what}"),
            )
            .with_suggestion("write angles with pi: pi/3, 2*pi/5, 23*pi/180 (degrees)"))
        }
    }
}

pub(super) fn want_scalar<T: LangScalar>(
    v: &Value<T>,
    what: &str,
    span: Span,
) -> Result<T, LangError> {
    match v {
        Value::Trace(Shared::Scalar(x), _) => Ok(x.clone()),
        other => Err(LangError::new(
            ErrorKind::Type,
            span,
            format!("{what} must be a number, not {}", other.kind_words()),
        )),
    }
}

/// The names a traced call records: the `let`'s label for the result; for each input its own
/// name (`Ok`), or the formula of the expression it was given as (`Err`), recorded as a step
/// under the function's default label for that input.
pub(crate) struct Labels<'a> {
    pub(super) given: std::borrow::Cow<'a, [Result<Label, Formula>]>,
    pub(super) out: Label,
    /// The identifiers of the names the program has bound: a default label for an input is
    /// numbered apart from them (`p_1` when the user has a `p`), so a step never shadows one.
    pub(super) taken: &'a [String],
}

impl<'a> Labels<'a> {
    /// The same labels with the inputs taken in the order `order` (indices into the call's
    /// arguments), for a geometry function whose parameters come in another order; an index
    /// past the call's last argument is the expression `0`, for an optional argument that
    /// defaults to the origin (the geometry then records the origin as a given value).
    pub(super) fn reordered(&self, order: &[usize]) -> Labels<'a> {
        let given = order
            .iter()
            .map(|&i| {
                self.given
                    .get(i)
                    .cloned()
                    .unwrap_or_else(|| Err(Formula::zero()))
            })
            .collect::<Vec<_>>();
        Labels {
            given: std::borrow::Cow::Owned(given),
            out: self.out.clone(),
            taken: self.taken,
        }
    }

    /// `label`, or when a name the program bound has its identifier, the first of `label_1`,
    /// `label_2`, … that none has.
    fn fresh(&self, label: &Label) -> Label {
        let id = label.id();
        if !self.taken.contains(&id) {
            return label.clone();
        }
        (1..)
            .map(|k| super::super::names::Name::from_plain(&format!("{id}_{k}")).label())
            .find(|l| !self.taken.contains(&l.id()))
            .unwrap_or_else(|| label.clone())
    }
}

/// The names a call's steps use: `defaults`, with the call's own labels (when it is traced)
/// in their place; an input given as an expression is recorded as a step of its own.
pub(super) fn names_for<const N: usize, T: LangScalar>(
    defaults: &Names<N>,
    labels: Option<&Labels<'_>>,
    args: &[Value<T>],
    trace: &mut impl Trace<T>,
) -> Names<N> {
    let Some(l) = labels else {
        return defaults.clone();
    };
    let mut inputs = defaults.inputs.clone();
    for (i, slot) in inputs.iter_mut().enumerate() {
        match l.given.get(i) {
            Some(Ok(label)) => *slot = label.clone(),
            Some(Err(rule)) => {
                *slot = l.fresh(slot);
                if let Some(v) = args.get(i).and_then(Value::to_trace) {
                    let label = slot.clone();
                    trace.step(|| evaluated_step(label, rule.clone(), v));
                }
            }
            None => {}
        }
    }
    Names::new(l.out.clone(), inputs)
}

/// `name(args)` as a formula: `\operatorname{screw\_params}\left(\alpha\right)`.
pub(super) fn call_formula(
    latex: &'static str,
    plain: &'static str,
    args: Vec<Formula>,
) -> Formula {
    let arg = match <[Formula; 1]>::try_from(args) {
        Ok([one]) => one,
        Err(many) => Formula::tuple(crate::formula::Delim::Round, many),
    };
    Formula::call(Symbol::spelled(latex, plain, plain), arg)
}

/// Records `out = name(input) = value` for a one-input builtin (when `value` has a derivation
/// form).
pub(super) fn record_call<T: LangScalar>(
    trace: &mut impl Trace<T>,
    names: &Names<1>,
    operation: Operation,
    (latex, plain): (&'static str, &'static str),
    value: &Value<T>,
) {
    let Some(v) = value.to_trace() else {
        return;
    };
    let [input] = &names.inputs;
    trace.step(|| {
        Step::new(names.out.clone(), operation, v)
            .with_rule(call_formula(latex, plain, vec![input.formula()]))
            .with_inputs([input.clone()])
    });
}

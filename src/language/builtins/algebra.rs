//! The algebra of dual numbers, quaternions and dual quaternions: the three conjugates, `norm`,
//! `inv`, `real` and `dual`.

use super::args::{math, names_for};
use super::{Call, Defaults, Out, Spec, Table};
use crate::algebra::Conjugate;
use crate::geometry::{self, names as default_names};
use crate::language::error::{ErrorKind, LangError};
use crate::language::value::{LangScalar, Value, at};
use crate::trace::Trace;
use crate::trace::Value as Shared;

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    pub(super) const CONJ1: Spec<T, S> = Spec::new(
        "conj1(q)",
        "the conjugate of the first kind r̄ + εd̄ (quaternion conjugate)",
        |c, trace| conjugate(Conjugate::Quaternion, c, trace),
    )
    .aliases(&["conj_quaternion"])
    .traced(|_| Defaults::of(&default_names::CONJUGATE));
    pub(super) const CONJ2: Spec<T, S> = Spec::new(
        "conj2(q)",
        "the conjugate of the second kind r − εd (dual-number conjugate)",
        |c, trace| conjugate(Conjugate::Dual, c, trace),
    )
    .aliases(&["conj_dual"])
    .traced(|_| Defaults::of(&default_names::CONJUGATE));
    pub(super) const CONJ3: Spec<T, S> = Spec::new(
        "conj3(q)",
        "the conjugate of the third kind r̄ − εd̄ (both; the one points move by)",
        |c, trace| conjugate(Conjugate::Combined, c, trace),
    )
    .aliases(&["conj_combined"])
    .traced(|_| Defaults::of(&default_names::CONJUGATE));
    pub(super) const NORM: Spec<T, S> = Spec::new(
        "norm(q)",
        "q·conj1(q): a dual number for a dual quaternion, a number for a quaternion",
        norm,
    );
    pub(super) const INV: Spec<T, S> = Spec::new(
        "inv(q)",
        "the inverse of a number, dual number, quaternion or dual quaternion",
        inv,
    )
    .aliases(&["inverse"])
    .traced(|_| Defaults::of(&default_names::INVERSE));
    pub(super) const REAL: Spec<T, S> = Spec::new(
        "real(q)",
        "the real part r of r + εd (of a dual number a + bε: a)",
        |c, _| part(true, c),
    );
    pub(super) const DUAL: Spec<T, S> = Spec::new(
        "dual(q)",
        "the dual part d of r + εd (of a dual number a + bε: b)",
        |c, _| part(false, c),
    );
}

/// `conj1(q)`, `conj2(q)`, `conj3(q)`.
fn conjugate<T: LangScalar>(kind: Conjugate, c: &Call<'_, T>, trace: &mut impl Trace<T>) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    Ok(match &args[0] {
        Value::Trace(Shared::DualQuaternion(q), _) => {
            let names = names_for(&default_names::CONJUGATE, labels, args, trace);
            Value::dual_quaternion(geometry::conjugate_with(kind, q, &names, trace))
        }
        other => other.conjugate(kind).ok_or_else(|| {
            LangError::new(
                ErrorKind::Type,
                span,
                format!("{} has no conjugate", other.kind_words()),
            )
        })?,
    })
}

fn norm<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Out<T> {
    let a0 = &c.args[0];
    Ok(match a0 {
        Value::Trace(Shared::DualQuaternion(q), _) => Value::dual(q.norm()),
        Value::Trace(Shared::Quaternion(q), _) => Value::scalar(q.norm_squared()),
        Value::Trace(Shared::Dual(d), _) => Value::dual(d * d),
        Value::Trace(Shared::Scalar(_), _) => at(c.span, a0.mul(a0))?,
        other => {
            return Err(LangError::new(
                ErrorKind::Type,
                c.span,
                format!("norm takes a dual quaternion, not {}", other.kind_words()),
            ));
        }
    })
}

fn inv<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    Ok(match &args[0] {
        Value::Trace(Shared::DualQuaternion(q), _) => {
            let names = names_for(&default_names::INVERSE, labels, args, trace);
            Value::dual_quaternion(geometry::inverse_with(q, &names, trace).map_err(math(span))?)
        }
        other => at(span, other.inv())?,
    })
}

/// `real(q)` (`real`) and `dual(q)`.
fn part<T: LangScalar>(real: bool, c: &Call<'_, T>) -> Out<T> {
    let a0 = &c.args[0];
    Ok(match a0 {
        Value::Trace(Shared::DualQuaternion(q), _) => {
            Value::quaternion(if real { q.real.clone() } else { q.dual.clone() })
        }
        Value::Trace(Shared::Dual(d), _) => {
            Value::scalar(if real { d.real.clone() } else { d.dual.clone() })
        }
        Value::Trace(Shared::Quaternion(_), _) | Value::Trace(Shared::Scalar(_), _) => {
            if real {
                a0.clone()
            } else {
                Value::rational(crate::rational(0, 1))
            }
        }
        other => {
            return Err(LangError::new(
                ErrorKind::Type,
                c.span,
                format!("{} has no real and dual parts", other.kind_words()),
            ));
        }
    })
}

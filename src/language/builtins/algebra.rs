//! The algebra of dual numbers, quaternions and dual quaternions: the three conjugates, `norm`,
//! `inv`, `real` and `dual`.

use super::args::{math, names_for};
use super::{Call, Spec, Table, Traced};
use crate::algebra::Conjugate;
use crate::geometry::{self, names as default_names};
use crate::language::error::{ErrorKind, LangError};
use crate::language::value::{LangScalar, Value, at};
use crate::trace::Trace;

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    pub(super) const CONJ1: Spec<T, S> = Spec {
        name: "conj1",
        aliases: &["conj_quaternion"],
        signature: "conj1(q)",
        doc: "the conjugate of the first kind r̄ + εd̄ (quaternion conjugate)",
        arity: (1, 1),
        traced: Traced::Yes(|_| &default_names::CONJUGATE.out),
        run: |c, trace| conjugate(Conjugate::Quaternion, c, trace),
    };
    pub(super) const CONJ2: Spec<T, S> = Spec {
        name: "conj2",
        aliases: &["conj_dual"],
        signature: "conj2(q)",
        doc: "the conjugate of the second kind r − εd (dual-number conjugate)",
        arity: (1, 1),
        traced: Traced::Yes(|_| &default_names::CONJUGATE.out),
        run: |c, trace| conjugate(Conjugate::Dual, c, trace),
    };
    pub(super) const CONJ3: Spec<T, S> = Spec {
        name: "conj3",
        aliases: &["conj_combined"],
        signature: "conj3(q)",
        doc: "the conjugate of the third kind r̄ − εd̄ (both; the one points move by)",
        arity: (1, 1),
        traced: Traced::Yes(|_| &default_names::CONJUGATE.out),
        run: |c, trace| conjugate(Conjugate::Combined, c, trace),
    };
    pub(super) const NORM: Spec<T, S> = Spec {
        name: "norm",
        aliases: &[],
        signature: "norm(q)",
        doc: "q·conj1(q): a dual number for a dual quaternion, a number for a quaternion",
        arity: (1, 1),
        traced: Traced::No,
        run: norm,
    };
    pub(super) const INV: Spec<T, S> = Spec {
        name: "inv",
        aliases: &["inverse"],
        signature: "inv(q)",
        doc: "the inverse of a number, dual number, quaternion or dual quaternion",
        arity: (1, 1),
        traced: Traced::Yes(|_| &default_names::INVERSE.out),
        run: inv,
    };
    pub(super) const REAL: Spec<T, S> = Spec {
        name: "real",
        aliases: &[],
        signature: "real(q)",
        doc: "the real part r of r + εd (of a dual number a + bε: a)",
        arity: (1, 1),
        traced: Traced::No,
        run: |c, _| part(true, c),
    };
    pub(super) const DUAL: Spec<T, S> = Spec {
        name: "dual",
        aliases: &[],
        signature: "dual(q)",
        doc: "the dual part d of r + εd (of a dual number a + bε: b)",
        arity: (1, 1),
        traced: Traced::No,
        run: |c, _| part(false, c),
    };
}

/// `conj1(q)`, `conj2(q)`, `conj3(q)`.
fn conjugate<T: LangScalar>(
    kind: Conjugate,
    c: &Call<'_, T>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    Ok(match &args[0] {
        Value::DualQuaternion(q) => {
            let names = names_for(&default_names::CONJUGATE, labels, args, trace);
            Value::DualQuaternion(geometry::conjugate_with(kind, q, &names, trace))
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

fn norm<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Result<Value<T>, LangError> {
    let a0 = &c.args[0];
    Ok(match a0 {
        Value::DualQuaternion(q) => Value::Dual(q.norm()),
        Value::Quaternion(q) => Value::Scalar(q.norm_squared(), None),
        Value::Dual(d) => Value::Dual(d * d),
        Value::Scalar(..) => at(c.span, a0.mul(a0))?,
        other => {
            return Err(LangError::new(
                ErrorKind::Type,
                c.span,
                format!("norm takes a dual quaternion, not {}", other.kind_words()),
            ));
        }
    })
}

fn inv<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Result<Value<T>, LangError> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    Ok(match &args[0] {
        Value::DualQuaternion(q) => {
            let names = names_for(&default_names::INVERSE, labels, args, trace);
            Value::DualQuaternion(geometry::inverse_with(q, &names, trace).map_err(math(span))?)
        }
        other => at(span, other.inv())?,
    })
}

/// `real(q)` (`real`) and `dual(q)`.
fn part<T: LangScalar>(real: bool, c: &Call<'_, T>) -> Result<Value<T>, LangError> {
    let a0 = &c.args[0];
    Ok(match a0 {
        Value::DualQuaternion(q) => {
            Value::Quaternion(if real { q.real.clone() } else { q.dual.clone() })
        }
        Value::Dual(d) => Value::Scalar(if real { d.real.clone() } else { d.dual.clone() }, None),
        Value::Quaternion(_) | Value::Scalar(..) => {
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

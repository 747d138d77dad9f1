//! Numbers and vectors: `sqrt`, `cos`, `sin`, `dot`, `cross`.

use super::args::want_vector;
use super::{Call, Spec, Table, Traced};
use crate::geometry;
use crate::language::error::LangError;
use crate::language::value::{LangScalar, Value, at};
use crate::trace::Trace;

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    pub(super) const SQRT: Spec<T, S> = Spec {
        name: "sqrt",
        aliases: &[],
        signature: "sqrt(x)",
        doc: "the square root of a number x ≥ 0, exact (adjoins √ when needed)",
        arity: (1, 1),
        traced: Traced::No,
        run: sqrt,
    };
    pub(super) const COS: Spec<T, S> = Spec {
        name: "cos",
        aliases: &[],
        signature: "cos(angle)",
        doc: "the cosine of a rational multiple of π, exact",
        arity: (1, 1),
        traced: Traced::No,
        run: cos,
    };
    pub(super) const SIN: Spec<T, S> = Spec {
        name: "sin",
        aliases: &[],
        signature: "sin(angle)",
        doc: "the sine of a rational multiple of π, exact",
        arity: (1, 1),
        traced: Traced::No,
        run: sin,
    };
    pub(super) const DOT: Spec<T, S> = Spec {
        name: "dot",
        aliases: &[],
        signature: "dot(u, v)",
        doc: "the dot product of two vectors",
        arity: (2, 2),
        traced: Traced::No,
        run: dot,
    };
    pub(super) const CROSS: Spec<T, S> = Spec {
        name: "cross",
        aliases: &[],
        signature: "cross(u, v)",
        doc: "the cross product of two vectors",
        arity: (2, 2),
        traced: Traced::No,
        run: cross,
    };
}

fn sqrt<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Result<Value<T>, LangError> {
    at(c.span, c.args[0].sqrt())
}

fn cos<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Result<Value<T>, LangError> {
    Ok(at(c.span, c.args[0].cos_sin())?.0)
}

fn sin<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Result<Value<T>, LangError> {
    Ok(at(c.span, c.args[0].cos_sin())?.1)
}

/// The two vectors of `dot(u, v)` and `cross(u, v)`.
fn two_vectors<T: LangScalar>(c: &Call<'_, T>) -> Result<([T; 3], [T; 3]), LangError> {
    let u = want_vector(&c.args[0], "the first argument", c.span)?;
    let v = want_vector(&c.args[1], "the second argument", c.span)?;
    Ok((u, v))
}

fn dot<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Result<Value<T>, LangError> {
    let (u, v) = two_vectors(c)?;
    Ok(Value::Scalar(geometry::dot(&u, &v), None))
}

fn cross<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Result<Value<T>, LangError> {
    let (u, v) = two_vectors(c)?;
    Ok(Value::Vector(geometry::cross(&u, &v)))
}

//! Numbers and vectors: `sqrt`, `cos`, `sin`, `dot`, `cross`.

use super::args::want_vector;
use super::{Call, Out, Spec, Table};
use crate::geometry;
use crate::language::error::LangError;
use crate::language::value::{LangScalar, Value, at};
use crate::trace::Trace;

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    pub(super) const SQRT: Spec<T, S> = Spec::new(
        "sqrt(x)",
        "the square root of a number x ≥ 0, exact (adjoins √ when needed)",
        sqrt,
    );
    pub(super) const COS: Spec<T, S> = Spec::new(
        "cos(angle)",
        "the cosine of a rational multiple of π, exact",
        cos,
    );
    pub(super) const SIN: Spec<T, S> = Spec::new(
        "sin(angle)",
        "the sine of a rational multiple of π, exact",
        sin,
    );
    pub(super) const DOT: Spec<T, S> =
        Spec::new("dot(u, v)", "the dot product of two vectors", dot);
    pub(super) const CROSS: Spec<T, S> =
        Spec::new("cross(u, v)", "the cross product of two vectors", cross);
}

fn sqrt<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Out<T> {
    at(c.span, c.args[0].sqrt())
}

fn cos<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Out<T> {
    Ok(at(c.span, c.args[0].cos_sin())?.0)
}

fn sin<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Out<T> {
    Ok(at(c.span, c.args[0].cos_sin())?.1)
}

/// The two vectors of `dot(u, v)` and `cross(u, v)`.
fn two_vectors<T: LangScalar>(c: &Call<'_, T>) -> Result<([T; 3], [T; 3]), LangError> {
    let u = want_vector(&c.args[0], "the first argument", c.span)?;
    let v = want_vector(&c.args[1], "the second argument", c.span)?;
    Ok((u, v))
}

fn dot<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Out<T> {
    let (u, v) = two_vectors(c)?;
    Ok(Value::scalar(geometry::dot(&u, &v)))
}

fn cross<T: LangScalar, S>(c: &Call<'_, T>, _: &mut S) -> Out<T> {
    let (u, v) = two_vectors(c)?;
    Ok(Value::vector(geometry::cross(&u, &v)))
}

//! Lines and planes: `line`, `plucker`, `plane`, and moving them, `transform_line` and
//! `transform_plane`.

use super::args::{call_formula, math, names_for, want_motion, want_scalar, want_vector};
use super::{Call, Defaults, Out, Spec, Table};
use crate::formula::{Formula, Symbol};
use crate::geometry::{self, Line, Plane, names as default_names};
use crate::language::error::{ErrorKind, LangError};
use crate::language::value::{LangScalar, Value};
use crate::trace::Value as Shared;
use crate::trace::{Label, Names, Operation, Step, Trace};

/// d, a line's direction.
const D: Symbol = Symbol::from_static("d", "d");
/// n, a plane's normal.
const NORMAL: Symbol = Symbol::from_static("n", "n");
/// c, a plane's offset.
const OFFSET: Symbol = Symbol::from_static("c", "c");

/// `line`: L from the point p and the direction d.
static LINE: Names<2> = Names::new(
    Label::new(default_names::L),
    [Label::new(default_names::P), Label::new(D)],
);
/// `plucker`: L from the direction d and the moment m.
static PLUCKER: Names<2> = Names::new(
    Label::new(default_names::L),
    [Label::new(D), Label::new(default_names::MOMENT)],
);
/// `plane`: Π from the normal n and the offset c.
static PLANE: Names<2> = Names::new(
    Label::new(default_names::PLANE),
    [Label::new(NORMAL), Label::new(OFFSET)],
);

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    pub(super) const LINE: Spec<T, S> = Spec::new(
        "line(point, direction)",
        "the Plücker line through point along direction (direction, then moment = point × \
         direction)",
        |c, trace| line(c, false, trace),
    )
    .traced(|_| Defaults::of(&LINE));
    pub(super) const PLUCKER: Spec<T, S> = Spec::new(
        "plucker(direction, moment)",
        "the Plücker line with this direction and moment (moment · direction must be 0)",
        |c, trace| line(c, true, trace),
    )
    .traced(|_| Defaults::of(&PLUCKER));
    pub(super) const TRANSFORM_LINE: Spec<T, S> = Spec::new(
        "transform_line(q, l)",
        "the line l moved by q",
        |c, trace| transform_figure(c, true, trace),
    )
    .traced(|_| Defaults::of(&default_names::TRANSFORM_LINE));
    pub(super) const PLANE: Spec<T, S> = Spec::new(
        "plane(normal, offset)",
        "the plane normal · x = offset",
        plane,
    )
    .traced(|_| Defaults::of(&PLANE));
    pub(super) const TRANSFORM_PLANE: Spec<T, S> = Spec::new(
        "transform_plane(q, p)",
        "the plane p moved by q",
        |c, trace| transform_figure(c, false, trace),
    )
    .traced(|_| Defaults::of(&default_names::TRANSFORM_PLANE));
}

/// `line(point, direction)` and `plucker(direction, moment)`.
fn line<T: LangScalar>(c: &Call<'_, T>, plucker: bool, trace: &mut impl Trace<T>) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let (a, b) = if plucker {
        (
            want_vector(&args[0], "the direction", span)?,
            want_vector(&args[1], "the moment", span)?,
        )
    } else {
        (
            want_vector(&args[0], "the point", span)?,
            want_vector(&args[1], "the direction", span)?,
        )
    };
    let names = names_for(if plucker { &PLUCKER } else { &LINE }, labels, args, trace);
    let l = if plucker {
        Line::new(a, b).map_err(math(span)).map_err(|e| {
            e.with_suggestion(
                "use line(point, direction), which computes the moment point × direction",
            )
        })?
    } else {
        Line::through(a, b).map_err(math(span))?
    };
    trace.step(|| {
        let [first, second] = &names.inputs;
        let step = Step::new(
            names.out.clone(),
            Operation::Line,
            crate::trace::Value::Line(l.clone()),
        )
        .with_inputs(names.inputs.clone());
        if plucker {
            step
        } else {
            // L = (d, p × d)
            let moment = call_formula(
                r"\operatorname{cross}",
                "cross",
                vec![first.formula(), second.formula()],
            );
            step.with_rule(Formula::tuple(
                crate::formula::Delim::Round,
                [second.formula(), moment],
            ))
        }
    });
    Ok(Value::line(l))
}

/// `plane(normal, offset)`: n · x = offset.
fn plane<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let n = want_vector(&args[0], "the normal", span)?;
    let d = want_scalar(&args[1], "the offset", span)?;
    let names = names_for(&PLANE, labels, args, trace);
    let p = Plane::new(n, d).map_err(math(span))?;
    trace.step(|| {
        Step::new(
            names.out.clone(),
            Operation::Plane,
            crate::trace::Value::Plane(p.clone()),
        )
        .with_inputs(names.inputs.clone())
    });
    Ok(Value::plane(p))
}

/// `transform_line(q, l)` (`want_line`) and `transform_plane(q, p)`.
fn transform_figure<T: LangScalar>(
    c: &Call<'_, T>,
    want_line: bool,
    trace: &mut impl Trace<T>,
) -> Out<T> {
    let v = moved(c, trace)?;
    if want_line != matches!(v.shared(), Some(Shared::Line(_))) {
        return Err(LangError::new(
            ErrorKind::Type,
            c.span,
            if want_line {
                "transform_line moves a line; for a plane use transform_plane"
            } else {
                "transform_plane moves a plane; for a line use transform_line"
            },
        ));
    }
    Ok(v)
}

/// The line or plane `args[1]` moved by `args[0]`.
fn moved<T: LangScalar>(c: &Call<'_, T>, trace: &mut impl Trace<T>) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let q = want_motion(&args[0], "the motion", span)?;
    match args[1].shared() {
        Some(Shared::Line(l)) => {
            let names = names_for(&default_names::TRANSFORM_LINE, labels, args, trace);
            let m = geometry::transform_line_with(&q, l, &names, trace).map_err(math(span))?;
            Ok(Value::line(m))
        }
        Some(Shared::Plane(p)) => {
            let names = names_for(&default_names::TRANSFORM_PLANE, labels, args, trace);
            let m = geometry::transform_plane_with(&q, p, &names, trace).map_err(math(span))?;
            Ok(Value::plane(m))
        }
        _ => Err(LangError::new(
            ErrorKind::Type,
            span,
            format!(
                "the second argument must be a line or a plane, not {}",
                args[1].kind_words()
            ),
        )
        .with_expected(
            "line(point, direction), plucker(direction, moment) or plane(normal, offset)",
        )),
    }
}

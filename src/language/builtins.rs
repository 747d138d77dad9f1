//! The built-in functions: their names (with aliases), what they take, and how they run, traced
//! or not, through the geometry layer.

use super::error::{ErrorKind, LangError};
use super::limits::LanguageLimits;
use super::rule::evaluated_step;
use super::span::Span;
use super::value::{LangScalar, Value, angle_parts, at};
use crate::algebra::{Conjugate, DualQuaternion};
use crate::formula::Formula;
use crate::geometry::{self, Angle, names as default_names};
use crate::trace::{Derivation, Label, Names, NoTrace, Trace, Value as Shared};

/// A built-in function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Builtin {
    /// `sqrt(x)`.
    Sqrt,
    /// `cos(angle)`.
    Cos,
    /// `sin(angle)`.
    Sin,
    /// `point(v)` → 1 + ε(xi + yj + zk).
    Point,
    /// `coords(q)` → the vector of a point dual quaternion.
    Coords,
    /// `rotation(axis, angle)`, `rotation(axis, angle, through)`.
    Rotation,
    /// `translation(v)`.
    Translation,
    /// `transform(q, p)`: the image of the point `p`.
    Transform,
    /// `conj1(q)`: first kind, r̄ + εd̄.
    Conj1,
    /// `conj2(q)`: second kind, r − εd.
    Conj2,
    /// `conj3(q)`: third kind, r̄ − εd̄.
    Conj3,
    /// `norm(q)`: q·conj1(q).
    Norm,
    /// `inv(q)`.
    Inv,
    /// `real(q)`.
    Real,
    /// `dual(q)`.
    Dual,
    /// `matrix(q)`: the 4×4 homogeneous matrix.
    Matrix,
    /// `dot(u, v)`.
    Dot,
    /// `cross(u, v)`.
    Cross,
    /// `screw(axis, angle, displacement[, through])`.
    Screw,
    /// `screw_params(q)`: the Chasles decomposition as a record.
    ScrewParams,
    /// `line(point, direction)`.
    Line,
    /// `plucker(direction, moment)`.
    Plucker,
    /// `transform_line(q, l)`.
    TransformLine,
    /// `plane(normal, offset)`.
    Plane,
    /// `transform_plane(q, p)`.
    TransformPlane,
    /// `from_matrix(M)`.
    FromMatrix,
    /// `pow(q, t)`.
    Pow,
    /// `sclerp(a, b, t)`.
    Sclerp,
}

/// (name, builtin, signature, what it does); aliases follow the main names.
pub(crate) const TABLE: &[(&str, Builtin, &str, &str)] = &[
    (
        "sqrt",
        Builtin::Sqrt,
        "sqrt(x)",
        "the square root of a number x ≥ 0, exact (adjoins √ when needed)",
    ),
    (
        "cos",
        Builtin::Cos,
        "cos(angle)",
        "the cosine of a rational multiple of π, exact",
    ),
    (
        "sin",
        Builtin::Sin,
        "sin(angle)",
        "the sine of a rational multiple of π, exact",
    ),
    (
        "point",
        Builtin::Point,
        "point(v)",
        "the point v as the dual quaternion 1 + ε(xi + yj + zk)",
    ),
    (
        "coords",
        Builtin::Coords,
        "coords(q)",
        "the vector (x, y, z) of a point dual quaternion",
    ),
    (
        "rotation",
        Builtin::Rotation,
        "rotation(axis, angle[, through])",
        "the rotation by angle about axis (normalised exactly), through the origin or the point through",
    ),
    (
        "translation",
        Builtin::Translation,
        "translation(v)",
        "the translation by v: 1 + ε(v/2)",
    ),
    (
        "transform",
        Builtin::Transform,
        "transform(q, p)",
        "the image of the point p (a vector, or a point dual quaternion) under q: q ξ conj3(q)",
    ),
    (
        "conj1",
        Builtin::Conj1,
        "conj1(q)",
        "the conjugate of the first kind r̄ + εd̄ (quaternion conjugate)",
    ),
    (
        "conj2",
        Builtin::Conj2,
        "conj2(q)",
        "the conjugate of the second kind r − εd (dual-number conjugate)",
    ),
    (
        "conj3",
        Builtin::Conj3,
        "conj3(q)",
        "the conjugate of the third kind r̄ − εd̄ (both; the one points move by)",
    ),
    (
        "norm",
        Builtin::Norm,
        "norm(q)",
        "q·conj1(q): a dual number for a dual quaternion, a number for a quaternion",
    ),
    (
        "inv",
        Builtin::Inv,
        "inv(q)",
        "the inverse of a number, dual number, quaternion or dual quaternion",
    ),
    (
        "real",
        Builtin::Real,
        "real(q)",
        "the real part r of r + εd (of a dual number a + bε: a)",
    ),
    (
        "dual",
        Builtin::Dual,
        "dual(q)",
        "the dual part d of r + εd (of a dual number a + bε: b)",
    ),
    (
        "matrix",
        Builtin::Matrix,
        "matrix(q)",
        "the 4×4 homogeneous matrix of a unit dual quaternion (acting on column vectors)",
    ),
    (
        "dot",
        Builtin::Dot,
        "dot(u, v)",
        "the dot product of two vectors",
    ),
    (
        "cross",
        Builtin::Cross,
        "cross(u, v)",
        "the cross product of two vectors",
    ),
    (
        "screw",
        Builtin::Screw,
        "screw(axis, angle, displacement[, through])",
        "the screw motion: a rotation by angle about the axis (through the origin or the point through) and a displacement along it",
    ),
    (
        "screw_params",
        Builtin::ScrewParams,
        "screw_params(q)",
        "the Chasles decomposition of a unit dual quaternion: the record {direction, moment, point, angle, displacement, pitch}",
    ),
    (
        "line",
        Builtin::Line,
        "line(point, direction)",
        "the Plücker line through point along direction (direction, then moment = point × direction)",
    ),
    (
        "plucker",
        Builtin::Plucker,
        "plucker(direction, moment)",
        "the Plücker line with this direction and moment (moment · direction must be 0)",
    ),
    (
        "transform_line",
        Builtin::TransformLine,
        "transform_line(q, l)",
        "the line l moved by q",
    ),
    (
        "plane",
        Builtin::Plane,
        "plane(normal, offset)",
        "the plane normal · x = offset",
    ),
    (
        "transform_plane",
        Builtin::TransformPlane,
        "transform_plane(q, p)",
        "the plane p moved by q",
    ),
    (
        "from_matrix",
        Builtin::FromMatrix,
        "from_matrix(M)",
        "the unit dual quaternion of a 4×4 rigid-motion matrix (or the unit quaternion of a 3×3 rotation matrix), checked exactly",
    ),
    (
        "pow",
        Builtin::Pow,
        "pow(q, t)",
        "qᵗ: exact for integer t, and for rational t when q's angle is a rational multiple of π",
    ),
    (
        "sclerp",
        Builtin::Sclerp,
        "sclerp(a, b, t)",
        "screw-linear interpolation a(a⁻¹b)ᵗ: exact when algebraic, otherwise an f64 approximation",
    ),
    // aliases
    (
        "rotate",
        Builtin::Rotation,
        "rotate(axis, angle[, through])",
        "= rotation",
    ),
    (
        "translate",
        Builtin::Translation,
        "translate(v)",
        "= translation",
    ),
    ("inverse", Builtin::Inv, "inverse(q)", "= inv"),
    (
        "conj_quaternion",
        Builtin::Conj1,
        "conj_quaternion(q)",
        "= conj1",
    ),
    ("conj_dual", Builtin::Conj2, "conj_dual(q)", "= conj2"),
    (
        "conj_combined",
        Builtin::Conj3,
        "conj_combined(q)",
        "= conj3",
    ),
];

/// The builtins whose own rule a derivation shows when a `let` calls them.
pub(crate) const TRACED: &[Builtin] = &[
    Builtin::Point,
    Builtin::Coords,
    Builtin::Rotation,
    Builtin::Translation,
    Builtin::Transform,
    Builtin::Conj1,
    Builtin::Conj2,
    Builtin::Conj3,
    Builtin::Inv,
    Builtin::Matrix,
    Builtin::Screw,
    Builtin::TransformLine,
    Builtin::TransformPlane,
    Builtin::Pow,
    Builtin::ScrewParams,
    Builtin::Line,
    Builtin::Plucker,
    Builtin::Plane,
    Builtin::FromMatrix,
    Builtin::Sclerp,
];

/// The builtin called `name` (or an alias).
pub(crate) fn find(name: &str) -> Option<Builtin> {
    TABLE.iter().find(|(n, ..)| *n == name).map(|(_, b, ..)| *b)
}

/// The label a traced call of `b` with `n` arguments gives its result when nothing names it
/// (α_r for a rotation, α_t for a translation, ξ̃ for a moved point).
pub(crate) fn default_out(b: Builtin, n: usize) -> Label {
    use default_names as d;
    match b {
        Builtin::Point => d::POINT.out.clone(),
        Builtin::Coords => d::READ_BACK.out.clone(),
        Builtin::Rotation if n == 3 => d::ROTATION_ABOUT.out.clone(),
        Builtin::Rotation => d::ROTATION.out.clone(),
        Builtin::Translation => d::TRANSLATION.out.clone(),
        Builtin::Transform => d::TRANSFORM_POINT.out.clone(),
        Builtin::Conj1 | Builtin::Conj2 | Builtin::Conj3 => d::CONJUGATE.out.clone(),
        Builtin::Inv => d::INVERSE.out.clone(),
        Builtin::Matrix => d::TO_MATRIX.out.clone(),
        Builtin::Screw => d::SCREW.out.clone(),
        Builtin::TransformLine => d::TRANSFORM_LINE.out.clone(),
        Builtin::TransformPlane => d::TRANSFORM_PLANE.out.clone(),
        Builtin::Pow => d::POW_INT.out.clone(),
        Builtin::ScrewParams => super::motion::SCREW_PARAMS.out.clone(),
        Builtin::Line => super::motion::LINE.out.clone(),
        Builtin::Plucker => super::motion::PLUCKER.out.clone(),
        Builtin::Plane => super::motion::PLANE.out.clone(),
        Builtin::FromMatrix => super::motion::FROM_MATRIX.out.clone(),
        Builtin::Sclerp => super::motion::SCLERP.out.clone(),
        _ => Label::user("value"),
    }
}

/// Every function name, aliases included.
pub(crate) fn names() -> impl Iterator<Item = &'static str> {
    TABLE.iter().map(|(n, ..)| *n)
}

fn signature(b: Builtin) -> &'static str {
    TABLE
        .iter()
        .find(|(_, x, ..)| *x == b)
        .map_or("", |(_, _, s, _)| *s)
}

fn arity_error(b: Builtin, span: Span, got: usize) -> LangError {
    LangError::new(
        ErrorKind::Type,
        span,
        format!(
            "{} takes {}; it was given {got} argument{}",
            signature(b),
            arity_words(b),
            if got == 1 { "" } else { "s" }
        ),
    )
    .with_expected(signature(b).to_string())
}

/// How many arguments `b` takes: (fewest, most).
fn arity(b: Builtin) -> (usize, usize) {
    match b {
        Builtin::Rotation => (2, 3),
        Builtin::Transform
        | Builtin::Dot
        | Builtin::Cross
        | Builtin::Line
        | Builtin::Plucker
        | Builtin::TransformLine
        | Builtin::Plane
        | Builtin::TransformPlane
        | Builtin::Pow => (2, 2),
        Builtin::Screw => (3, 4),
        Builtin::Sclerp => (3, 3),
        _ => (1, 1),
    }
}

fn arity_words(b: Builtin) -> String {
    match arity(b) {
        (1, 1) => "1 argument".into(),
        (m, n) if m == n => format!("{m} arguments"),
        (m, n) => format!("{m} or {n} arguments"),
    }
}

fn arity_ok(b: Builtin, n: usize) -> bool {
    let (lo, hi) = arity(b);
    (lo..=hi).contains(&n)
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
        // an angle past 64 bits: the limit error that says so
        None if v.angle_multiple().is_some() => {
            let r = v.angle_multiple().unwrap_or_default();
            let (p, q) = at(span, angle_parts(&r))?;
            Angle::pi_fraction(p, q).map_err(|e| LangError::from_math(span, e))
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

/// The names a traced call records: the `let`'s label for the result; for each input its own
/// name (`Ok`), or the formula of the expression it was given as (`Err`), recorded as a step
/// under the function's default label for that input.
pub(super) struct Labels<'a> {
    given: std::borrow::Cow<'a, [Result<Label, Formula>]>,
    out: Label,
    /// The identifiers of the names the program has bound: a default label for an input is
    /// numbered apart from them (`p_1` when the user has a `p`), so a step never shadows one.
    taken: &'a [String],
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
            .map(|k| super::names::Name::from_plain(&format!("{id}_{k}")).label())
            .find(|l| !self.taken.contains(&l.id()))
            .unwrap_or_else(|| label.clone())
    }
}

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

/// Runs `b` on `args` (untraced).
pub(crate) fn call<T: LangScalar>(
    b: Builtin,
    name_span: Span,
    span: Span,
    args: &[Value<T>],
) -> Result<Value<T>, LangError> {
    apply(b, name_span, span, args, None, &mut NoTrace)
}

/// Runs `b` on `args`, recording its steps under `out` in `derivation` (when there is one).
#[allow(clippy::too_many_arguments)]
pub(crate) fn call_traced<T: LangScalar>(
    b: Builtin,
    name_span: Span,
    span: Span,
    args: &[Value<T>],
    labels: &[Result<Label, Formula>],
    out: Label,
    taken: &[String],
    derivation: Option<&mut Derivation<T>>,
) -> Result<Value<T>, LangError> {
    let l = Labels {
        given: std::borrow::Cow::Borrowed(labels),
        out,
        taken,
    };
    match derivation {
        Some(d) => apply(b, name_span, span, args, Some(&l), d),
        None => apply(b, name_span, span, args, Some(&l), &mut NoTrace),
    }
}

fn apply<T: LangScalar>(
    b: Builtin,
    name_span: Span,
    span: Span,
    args: &[Value<T>],
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
    if !arity_ok(b, args.len()) {
        return Err(arity_error(b, name_span, args.len()));
    }
    let math = |e: crate::Error| LangError::from_math(span, e);
    let a0 = &args[0];
    Ok(match b {
        Builtin::Sqrt => at(span, a0.sqrt())?,
        Builtin::Cos => at(span, a0.cos_sin())?.0,
        Builtin::Sin => at(span, a0.cos_sin())?.1,
        Builtin::Point => {
            let v = want_vector(a0, "point's argument", span)?;
            let names = names_for(&default_names::POINT, labels, args, trace);
            Value::dual_quaternion(geometry::point_with(v, &names, trace))
        }
        Builtin::Coords => {
            let q = want_motion(a0, "coords' argument", span)?;
            if !geometry::is_point(&q) {
                return Err(LangError::new(
                    ErrorKind::Type,
                    span,
                    "coords takes a point 1 + ε(xi + yj + zk): its real part must be 1 and its \
                     ε part a pure quaternion",
                )
                .with_suggestion(
                    "move a point with transform(q, p), which gives the vector directly",
                ));
            }
            let names = names_for(&default_names::READ_BACK, labels, args, trace);
            Value::vector(geometry::point_coords_with(&q, &names, trace))
        }
        Builtin::Rotation => {
            let axis = want_vector(a0, "the rotation axis", span)?;
            let angle = want_angle(&args[1], span)?;
            if let Some(p) = args.get(2) {
                let p = want_vector(p, "the point the axis goes through", span)?;
                let names = names_for(&default_names::ROTATION_ABOUT, labels, args, trace);
                Value::dual_quaternion(
                    geometry::rotation_about_with(axis, angle, p, &names, trace).map_err(math)?,
                )
            } else {
                let names = names_for(&default_names::ROTATION, labels, args, trace);
                Value::dual_quaternion(
                    geometry::rotation_with(axis, angle, &names, trace).map_err(math)?,
                )
            }
        }
        Builtin::Translation => {
            let v = want_vector(a0, "the translation", span)?;
            let names = names_for(&default_names::TRANSLATION, labels, args, trace);
            Value::dual_quaternion(geometry::translation_with(v, &names, trace))
        }
        Builtin::Transform => {
            let q = want_motion(a0, "the motion", span)?;
            match args[1].as_vector() {
                Some(p) => {
                    let names = names_for(&default_names::TRANSFORM_POINT, labels, args, trace);
                    Value::vector(
                        geometry::transform_point_with(&q, p.clone(), &names, trace)
                            .map_err(math)?,
                    )
                }
                None => {
                    let xi = want_motion(&args[1], "the point", span)?;
                    if !geometry::is_point(&xi) {
                        return Err(LangError::new(
                            ErrorKind::Type,
                            span,
                            "transform's second argument must be a point: a vector (x, y, z) or point((x, y, z))",
                        ));
                    }
                    let names = names_for(&default_names::TRANSFORM, labels, args, trace);
                    Value::dual_quaternion(geometry::transform_with(&q, &xi, &names, trace))
                }
            }
        }
        Builtin::Conj1 | Builtin::Conj2 | Builtin::Conj3 => {
            let kind = match b {
                Builtin::Conj1 => Conjugate::Quaternion,
                Builtin::Conj2 => Conjugate::Dual,
                _ => Conjugate::Combined,
            };
            match a0.as_dual_quaternion() {
                Some(q) => {
                    let names = names_for(&default_names::CONJUGATE, labels, args, trace);
                    Value::dual_quaternion(geometry::conjugate_with(kind, q, &names, trace))
                }
                None => a0.conjugate(kind).ok_or_else(|| {
                    LangError::new(
                        ErrorKind::Type,
                        span,
                        format!("{} has no conjugate", a0.kind_words()),
                    )
                })?,
            }
        }
        Builtin::Norm => match a0.shared() {
            Some(Shared::DualQuaternion(q)) => Value::dual(q.norm()),
            Some(Shared::Quaternion(q)) => Value::scalar(q.norm_squared()),
            Some(Shared::Dual(d)) => Value::dual(d * d),
            Some(Shared::Scalar(_)) => at(span, a0.mul(a0))?,
            _ => {
                return Err(LangError::new(
                    ErrorKind::Type,
                    span,
                    format!("norm takes a dual quaternion, not {}", a0.kind_words()),
                ));
            }
        },
        Builtin::Inv => match a0.as_dual_quaternion() {
            Some(q) => {
                let names = names_for(&default_names::INVERSE, labels, args, trace);
                Value::dual_quaternion(geometry::inverse_with(q, &names, trace).map_err(math)?)
            }
            None => at(span, a0.inv())?,
        },
        Builtin::Real | Builtin::Dual => {
            let real = b == Builtin::Real;
            match a0.shared() {
                Some(Shared::DualQuaternion(q)) => {
                    Value::quaternion(if real { q.real.clone() } else { q.dual.clone() })
                }
                Some(Shared::Dual(d)) => {
                    Value::scalar(if real { d.real.clone() } else { d.dual.clone() })
                }
                Some(Shared::Quaternion(_) | Shared::Scalar(_)) => {
                    if real {
                        a0.clone()
                    } else {
                        Value::rational(crate::rational(0, 1))
                    }
                }
                _ => {
                    return Err(LangError::new(
                        ErrorKind::Type,
                        span,
                        format!("{} has no real and dual parts", a0.kind_words()),
                    ));
                }
            }
        }
        Builtin::Matrix => {
            let q = want_motion(a0, "matrix's argument", span)?;
            let names = names_for(&default_names::TO_MATRIX, labels, args, trace);
            let m = geometry::to_matrix_with(&q, &names, trace).map_err(math)?;
            Value::matrix(geometry::Matrix::from(m))
        }
        Builtin::Screw => super::motion::screw(args, span, labels, trace)?,
        Builtin::ScrewParams => super::motion::screw_params(args, span, labels, trace)?,
        Builtin::Line => super::motion::line(args, span, false, labels, trace)?,
        Builtin::Plucker => super::motion::line(args, span, true, labels, trace)?,
        Builtin::Plane => super::motion::plane(args, span, labels, trace)?,
        Builtin::TransformLine | Builtin::TransformPlane => {
            let v = super::motion::transform_figure(args, span, labels, trace)?;
            let want_line = b == Builtin::TransformLine;
            if want_line != matches!(v.shared(), Some(Shared::Line(_))) {
                return Err(LangError::new(
                    ErrorKind::Type,
                    span,
                    if want_line {
                        "transform_line moves a line; for a plane use transform_plane"
                    } else {
                        "transform_plane moves a plane; for a line use transform_line"
                    },
                ));
            }
            v
        }
        Builtin::FromMatrix => super::motion::from_matrix(args, span, labels, trace)?,
        Builtin::Pow => super::motion::pow(
            args,
            span,
            labels,
            trace,
            LanguageLimits::default().max_exponent,
        )?,
        Builtin::Sclerp => super::motion::sclerp(args, span, labels, trace)?,
        Builtin::Dot | Builtin::Cross => {
            let u = want_vector(a0, "the first argument", span)?;
            let v = want_vector(&args[1], "the second argument", span)?;
            let m = |a: &T, b: &T| a.mul_ref(b);
            if b == Builtin::Dot {
                Value::scalar(m(&u[0], &v[0]) + &m(&u[1], &v[1]) + &m(&u[2], &v[2]))
            } else {
                Value::vector([
                    m(&u[1], &v[2]) - &m(&u[2], &v[1]),
                    m(&u[2], &v[0]) - &m(&u[0], &v[2]),
                    m(&u[0], &v[1]) - &m(&u[1], &v[0]),
                ])
            }
        }
    })
}

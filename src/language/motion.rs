//! The rigid-motion builtins beyond points and rotations: screws and their Chasles
//! decomposition, Plücker lines, planes, matrices back to motions, powers and ScLERP.

use num_traits::{One, Zero};

use super::builtins::{Labels, names_for, want_angle, want_motion, want_vector};
use super::error::{ErrorKind, LangError};
use super::show::plain_closed;
use super::span::Span;
use super::value::{LangScalar, Value};
use crate::algebra::DualQuaternion;
use crate::geometry::{self, Line, Pitch, Plane, names as default_names};
use crate::trace::Trace;

fn math(span: Span) -> impl Fn(crate::Error) -> LangError {
    move |e| LangError::from_math(span, e)
}

fn want_scalar<T: LangScalar>(v: &Value<T>, what: &str, span: Span) -> Result<T, LangError> {
    match v {
        Value::Scalar(x, _) => Ok(x.clone()),
        other => Err(LangError::new(
            ErrorKind::Type,
            span,
            format!("{what} must be a number, not {}", other.kind_words()),
        )),
    }
}

/// `screw(axis, angle, displacement[, through])`.
pub(super) fn screw<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
    let axis = want_vector(&args[0], "the screw axis", span)?;
    let angle = want_angle(&args[1], span)?;
    let h = want_scalar(&args[2], "the displacement along the axis", span)?;
    let through = match args.get(3) {
        Some(p) => want_vector(p, "the point the axis goes through", span)?,
        None => [T::zero(), T::zero(), T::zero()],
    };
    // the geometry's inputs are (direction, point, angle, displacement)
    let origin = || Value::Vector([T::zero(), T::zero(), T::zero()]);
    let ordered = [
        args[0].clone(),
        args.get(3).cloned().unwrap_or_else(origin),
        args[1].clone(),
        args[2].clone(),
    ];
    let reordered = labels.map(|l| l.reordered(&[0, 3, 1, 2]));
    let names = names_for(&default_names::SCREW, reordered.as_ref(), &ordered, trace);
    let q = geometry::screw_with(axis, through, angle, h, &names, trace).map_err(math(span))?;
    Ok(Value::DualQuaternion(q))
}

/// `screw_params(q)`: the record `{direction, moment, point, angle, displacement, pitch}`.
pub(super) fn screw_params<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
) -> Result<Value<T>, LangError> {
    let q = want_motion(&args[0], "screw_params' argument", span)?;
    let s = geometry::screw_params(&q).map_err(math(span))?;
    let angle = match s.angle {
        Some(a) => Value::Angle(crate::rational(a.numer(), a.denom())),
        None => Value::Expression {
            plain: format!("acos({})", plain_closed(&s.cos)),
            latex: format!(r"\arccos\left({}\right)", super::show::latex_closed(&s.cos)),
            approx: s.angle_f64(),
        },
    };
    let h = s.displacement.clone();
    let pitch = match &s.pitch {
        Pitch::Zero => Value::rational(crate::rational(0, 1)),
        Pitch::Infinite => Value::Expression {
            plain: "oo".into(),
            latex: r"\infty".into(),
            approx: f64::INFINITY,
        },
        Pitch::OverPi { numer } => Value::Expression {
            plain: plain_closed(&s.pitch),
            latex: super::show::latex_closed(&s.pitch),
            approx: numer.to_f64() / std::f64::consts::PI,
        },
        Pitch::OverAngle { displacement } => Value::Expression {
            plain: format!(
                "({})/acos({})",
                plain_closed(displacement),
                plain_closed(&s.cos)
            ),
            latex: format!(
                r"\frac{{{}}}{{\arccos\left({}\right)}}",
                super::show::latex_closed(displacement),
                super::show::latex_closed(&s.cos)
            ),
            approx: displacement.to_f64() / s.angle_f64(),
        },
    };
    Ok(Value::Record(vec![
        ("direction".into(), Value::Vector(s.direction)),
        ("moment".into(), Value::Vector(s.moment)),
        ("point".into(), Value::Vector(s.point)),
        ("angle".into(), angle),
        ("displacement".into(), Value::Scalar(h, None)),
        ("pitch".into(), pitch),
    ]))
}

/// `line(point, direction)` and `plucker(direction, moment)`.
pub(super) fn line<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    plucker: bool,
) -> Result<Value<T>, LangError> {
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
    let l = if plucker {
        Line::new(a, b).map_err(math(span)).map_err(|e| {
            e.with_suggestion(
                "use line(point, direction), which computes the moment point × direction",
            )
        })?
    } else {
        Line::through(a, b).map_err(math(span))?
    };
    Ok(Value::Line {
        direction: l.direction,
        moment: l.moment,
    })
}

/// `plane(normal, offset)`: n · x = offset.
pub(super) fn plane<T: LangScalar>(args: &[Value<T>], span: Span) -> Result<Value<T>, LangError> {
    let n = want_vector(&args[0], "the normal", span)?;
    let d = want_scalar(&args[1], "the offset", span)?;
    let p = Plane::new(n, d).map_err(math(span))?;
    Ok(Value::Plane {
        normal: p.normal,
        offset: p.offset,
    })
}

/// `transform_line(q, l)` and `transform_plane(q, p)`.
pub(super) fn transform_figure<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
    let q = want_motion(&args[0], "the motion", span)?;
    match &args[1] {
        Value::Line { direction, moment } => {
            let l = Line {
                direction: direction.clone(),
                moment: moment.clone(),
            };
            let names = names_for(&default_names::TRANSFORM_LINE, labels, args, trace);
            let m = geometry::transform_line_with(&q, &l, &names, trace).map_err(math(span))?;
            Ok(Value::Line {
                direction: m.direction,
                moment: m.moment,
            })
        }
        Value::Plane { normal, offset } => {
            let p = Plane {
                normal: normal.clone(),
                offset: offset.clone(),
            };
            let names = names_for(&default_names::TRANSFORM_PLANE, labels, args, trace);
            let m = geometry::transform_plane_with(&q, &p, &names, trace).map_err(math(span))?;
            Ok(Value::Plane {
                normal: m.normal,
                offset: m.offset,
            })
        }
        other => Err(LangError::new(
            ErrorKind::Type,
            span,
            format!(
                "the second argument must be a line or a plane, not {}",
                other.kind_words()
            ),
        )
        .with_expected(
            "line(point, direction), plucker(direction, moment) or plane(normal, offset)",
        )),
    }
}

/// `from_matrix(M)`: a 4×4 homogeneous matrix to its unit dual quaternion, a 3×3 rotation
/// matrix to its unit quaternion.
pub(super) fn from_matrix<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
) -> Result<Value<T>, LangError> {
    let Value::Matrix {
        rows,
        cols,
        entries,
    } = &args[0]
    else {
        return Err(LangError::new(
            ErrorKind::Type,
            span,
            format!("from_matrix takes a matrix, not {}", args[0].kind_words()),
        )
        .with_expected(
            "a 4×4 matrix [[r11, r12, r13, t1], …, [0, 0, 0, 1]] or a 3×3 rotation matrix",
        ));
    };
    let at = |r: usize, c: usize| entries[r * cols + c].clone();
    match (rows, cols) {
        (4, 4) => {
            let m: [[T; 4]; 4] = std::array::from_fn(|r| std::array::from_fn(|c| at(r, c)));
            Ok(Value::DualQuaternion(
                geometry::from_matrix(&m).map_err(math(span))?,
            ))
        }
        (3, 3) => {
            let m: [[T; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| at(r, c)));
            Ok(Value::Quaternion(
                geometry::rotor_from_matrix(&m).map_err(math(span))?,
            ))
        }
        _ => Err(LangError::new(
            ErrorKind::Type,
            span,
            format!("from_matrix takes a 4×4 or a 3×3 matrix, not {rows}×{cols}"),
        )),
    }
}

/// `pow(q, t)`: an integer power exactly, a rational power exactly when the angle is a rational
/// multiple of π (in `f64`: any real t).
pub(super) fn pow<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
    max_exponent: u32,
) -> Result<Value<T>, LangError> {
    let q = want_motion(&args[0], "pow's first argument", span)?;
    let Some(t) = args[1].as_rational().cloned() else {
        return Err(LangError::new(
            ErrorKind::Type,
            span,
            format!(
                "the exponent must be a rational number, not {}",
                args[1].kind_words()
            ),
        ));
    };
    let names_int = |trace: &mut _| names_for(&default_names::POW_INT, labels, args, trace);
    if t.is_integer() {
        let n = num_traits::ToPrimitive::to_i64(&t.to_integer())
            .filter(|n| n.unsigned_abs() <= u64::from(max_exponent))
            .ok_or_else(|| {
                LangError::new(
                    ErrorKind::Limit,
                    span,
                    format!("the exponent {t} is past the limit LanguageLimits::max_exponent = {max_exponent}"),
                )
            })?;
        let names = names_int(trace);
        return Ok(Value::DualQuaternion(
            geometry::pow_int_with(&q, n, &names, trace).map_err(math(span))?,
        ));
    }
    if !T::is_exact() {
        let f = to_f64(&q);
        let t64 = num_traits::ToPrimitive::to_f64(&t).unwrap_or(f64::NAN);
        let r = geometry::pow_f64(&f, t64).map_err(math(span))?;
        return from_f64(&r, span).map(Value::DualQuaternion);
    }
    let names = names_for(&default_names::POW_RATIONAL, labels, args, trace);
    Ok(Value::DualQuaternion(
        geometry::pow_rational_with(&q, &t, &names, trace).map_err(math(span))?,
    ))
}

/// `sclerp(a, b, t)`: exact when the result is algebraic (a·(a⁻¹b)ᵗ with the angle of a⁻¹b a
/// rational multiple of π and t rational), otherwise the `f64` ScLERP as an approximation.
pub(super) fn sclerp<T: LangScalar>(args: &[Value<T>], span: Span) -> Result<Value<T>, LangError> {
    let a = want_motion(&args[0], "sclerp's first argument", span)?;
    let b = want_motion(&args[1], "sclerp's second argument", span)?;
    let t = match &args[2] {
        Value::Scalar(x, r) => (x.to_f64(), r.clone()),
        other => {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!(
                    "the parameter t must be a number, not {}",
                    other.kind_words()
                ),
            ));
        }
    };
    if T::is_exact() {
        if let Some(r) = &t.1 {
            let difference = &a.conjugate_quaternion() * &b;
            let exact = if r.is_zero() {
                Ok(a.clone())
            } else if r.is_one() {
                Ok(b.clone())
            } else {
                geometry::pow_rational(&shortest(&difference), r).map(|p| &a * &p)
            };
            match exact {
                Ok(v) => return Ok(Value::DualQuaternion(v)),
                Err(crate::Error::NoExactPower { .. }) => {}
                Err(e) => return Err(LangError::from_math(span, e)),
            }
        }
    }
    let r = geometry::sclerp(&to_f64(&a), &to_f64(&b), t.0).map_err(math(span))?;
    if T::is_exact() {
        return Ok(Value::Approx(Box::new(Value::DualQuaternion(r))));
    }
    from_f64(&r, span).map(Value::DualQuaternion)
}

/// Of ±d, the one whose real part has a non-negative scalar part (the shorter path).
fn shortest<T: LangScalar>(d: &DualQuaternion<T>) -> DualQuaternion<T> {
    if d.real.w.sign() == std::cmp::Ordering::Less {
        -d.clone()
    } else {
        d.clone()
    }
}

fn to_f64<T: LangScalar>(q: &DualQuaternion<T>) -> DualQuaternion<f64> {
    DualQuaternion::from_coefficients(q.coefficients().map(|c| c.to_f64()))
}

fn from_f64<T: LangScalar>(
    q: &DualQuaternion<f64>,
    span: Span,
) -> Result<DualQuaternion<T>, LangError> {
    let c = q.coefficients().map(T::from_f64);
    if c.iter().any(Option::is_none) {
        return Err(LangError::new(
            ErrorKind::Type,
            span,
            "an f64 result cannot become an exact value",
        ));
    }
    Ok(DualQuaternion::from_coefficients(
        c.map(|x| x.unwrap_or_else(T::zero)),
    ))
}

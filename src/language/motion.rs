//! The rigid-motion builtins beyond points and rotations: screws and their Chasles
//! decomposition, Plücker lines, planes, matrices back to motions, powers and ScLERP.

use num_traits::{One, Zero};

use super::builtins::{Labels, names_for, want_angle, want_motion, want_vector};
use super::error::{ErrorKind, LangError};
use super::show::plain_closed;
use super::span::Span;
use super::value::{LangScalar, Value};
use crate::algebra::DualQuaternion;
use crate::formula::{Formula, Symbol, ToFormula};
use crate::geometry::{self, Line, Pitch, Plane, names as default_names};
use crate::scalar::Rational;
use crate::trace::{Label, Names, Operation, Step, Trace, Value as Shared};

/// σ, the Chasles decomposition (the screw) of a motion.
const SIGMA: Symbol = Symbol::spelled(r"\sigma", "sigma", "σ");
/// δ, the relative motion a⁻¹b of a ScLERP.
const DELTA: Symbol = Symbol::spelled(r"\delta", "delta", "δ");
/// δᵗ, its power.
const DELTA_POW_T: Symbol = Symbol::spelled(r"\delta^{t}", "delta_pow_t", "δᵗ");
/// d, a line's direction.
const D: Symbol = Symbol::from_static("d", "d");
/// n, a plane's normal.
const NORMAL: Symbol = Symbol::from_static("n", "n");
/// c, a plane's offset.
const OFFSET: Symbol = Symbol::from_static("c", "c");

/// `screw_params`: σ from α.
pub(crate) static SCREW_PARAMS: Names<1> =
    Names::new(Label::new(SIGMA), [Label::new(default_names::ALPHA)]);
/// `line`: L from the point p and the direction d.
pub(crate) static LINE: Names<2> = Names::new(
    Label::new(default_names::L),
    [Label::new(default_names::P), Label::new(D)],
);
/// `plucker`: L from the direction d and the moment m.
pub(crate) static PLUCKER: Names<2> = Names::new(
    Label::new(default_names::L),
    [Label::new(D), Label::new(default_names::MOMENT)],
);
/// `plane`: Π from the normal n and the offset c.
pub(crate) static PLANE: Names<2> = Names::new(
    Label::new(default_names::PLANE),
    [Label::new(NORMAL), Label::new(OFFSET)],
);
/// `from_matrix`: α from H (or R).
pub(crate) static FROM_MATRIX: Names<1> = Names::new(
    Label::new(default_names::ALPHA),
    [Label::new(default_names::H)],
);
/// `sclerp`: γ from α, β (and t).
pub(crate) static SCLERP: Names<2> = Names::new(
    Label::new(default_names::GAMMA),
    [
        Label::new(default_names::ALPHA),
        Label::new(default_names::BETA),
    ],
);

/// `name(args)` as a formula: `\operatorname{screw\_params}\left(\alpha\right)`.
fn call_formula(latex: &'static str, plain: &'static str, args: Vec<Formula>) -> Formula {
    let arg = match <[Formula; 1]>::try_from(args) {
        Ok([one]) => one,
        Err(many) => Formula::tuple(crate::formula::Delim::Round, many),
    };
    Formula::call(Symbol::spelled(latex, plain, plain), arg)
}

/// Records `out = name(input) = value` for a one-input builtin (when `value` has a derivation
/// form).
fn record_call<T: LangScalar>(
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

fn math(span: Span) -> impl Fn(crate::Error) -> LangError {
    move |e| LangError::from_math(span, e)
}

fn want_scalar<T: LangScalar>(v: &Value<T>, what: &str, span: Span) -> Result<T, LangError> {
    v.wanted(Value::as_scalar, what, "a number", span)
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
    // the geometry takes the builtin's order, with the point always given
    let origin = || Value::vector([T::zero(), T::zero(), T::zero()]);
    let ordered = [
        args[0].clone(),
        args[1].clone(),
        args[2].clone(),
        args.get(3).cloned().unwrap_or_else(origin),
    ];
    // a missing point is the origin, recorded as the given `0` as if it had been written
    let padded = labels.map(|l| l.reordered(&[0, 1, 2, 3]));
    let names = names_for(&default_names::SCREW, padded.as_ref(), &ordered, trace);
    let q = geometry::screw_with(axis, angle, h, through, &names, trace).map_err(math(span))?;
    Ok(Value::dual_quaternion(q))
}

/// `screw_params(q)`: the record `{direction, moment, point, angle, displacement, pitch}`.
pub(super) fn screw_params<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
    let q = want_motion(&args[0], "screw_params' argument", span)?;
    let names = names_for(&SCREW_PARAMS, labels, args, trace);
    let s = geometry::screw_params(&q).map_err(math(span))?;
    let angle = match s.angle {
        Some(a) => Value::angle(a),
        None => Value::Expression {
            plain: format!("acos({})", plain_closed(&s.cos)),
            latex: format!(r"\arccos\left({}\right)", super::show::latex_closed(&s.cos)),
            approx: s.angle_f64(),
        },
    };
    let h = s.displacement.clone();
    // the pitch is always a closed form (`0`, `oo`, `6/pi`, `(2)/acos(-7/25)`), not a number
    // to compute with: h/θ is not in the field unless h = 0
    let pitch = match &s.pitch {
        // SymPy's infinity
        Pitch::Infinite => Value::Expression {
            plain: "oo".into(),
            latex: r"\infty".into(),
            approx: f64::INFINITY,
        },
        Pitch::Zero | Pitch::OverPi { .. } => Value::Expression {
            plain: plain_closed(&s.pitch),
            latex: super::show::latex_closed(&s.pitch),
            approx: s.pitch_f64(),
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
            approx: s.pitch_f64(),
        },
    };
    let out = Value::Record(vec![
        ("direction".into(), Value::vector(s.direction)),
        ("moment".into(), Value::vector(s.moment)),
        ("point".into(), Value::vector(s.point)),
        ("angle".into(), angle),
        ("displacement".into(), Value::scalar(h)),
        ("pitch".into(), pitch),
    ]);
    let spelled = (r"\operatorname{screw\_params}", "screw_params");
    record_call(trace, &names, Operation::Chasles, spelled, &out);
    Ok(out)
}

/// `line(point, direction)` and `plucker(direction, moment)`.
pub(super) fn line<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    plucker: bool,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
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
pub(super) fn plane<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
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

/// `transform_line(q, l)` and `transform_plane(q, p)`.
pub(super) fn transform_figure<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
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

/// `from_matrix(M)`: a 4×4 homogeneous matrix to its unit dual quaternion, a 3×3 rotation
/// matrix to its unit quaternion.
pub(super) fn from_matrix<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
    let Some(matrix) = args[0].as_matrix() else {
        return Err(LangError::new(
            ErrorKind::Type,
            span,
            format!("from_matrix takes a matrix, not {}", args[0].kind_words()),
        )
        .with_expected(
            "a 4×4 matrix [[r11, r12, r13, t1], …, [0, 0, 0, 1]] or a 3×3 rotation matrix",
        ));
    };
    let (rows, cols) = (matrix.rows(), matrix.cols());
    let at = |r: usize, c: usize| matrix.row(r)[c].clone();
    let out = match (rows, cols) {
        (4, 4) => {
            let m: [[T; 4]; 4] = std::array::from_fn(|r| std::array::from_fn(|c| at(r, c)));
            Value::dual_quaternion(geometry::from_matrix(&m).map_err(math(span))?)
        }
        (3, 3) => {
            let m: [[T; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| at(r, c)));
            Value::quaternion(geometry::rotor_from_matrix(&m).map_err(math(span))?)
        }
        _ => {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!("from_matrix takes a 4×4 or a 3×3 matrix, not {rows}×{cols}"),
            ));
        }
    };
    let mut defaults = FROM_MATRIX.clone();
    if rows == 3 {
        defaults.inputs = [Label::new(default_names::R)];
    }
    let names = names_for(&defaults, labels, args, trace);
    let spelled = (r"\operatorname{from\_matrix}", "from_matrix");
    record_call(trace, &names, Operation::FromMatrix, spelled, &out);
    Ok(out)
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
    let t = match &args[1] {
        Value::Trace(Shared::Scalar(_), Some(t)) => t.clone(),
        Value::Trace(Shared::Scalar(x), None) if !T::is_exact() => {
            // the f64 run: any real exponent
            let r = geometry::pow_f64(&to_f64(&q), x.to_f64()).map_err(math(span))?;
            return from_f64(&r, span).map(Value::dual_quaternion);
        }
        Value::Trace(Shared::Scalar(x), None) => {
            return Err(LangError::new(
                ErrorKind::Math,
                span,
                format!(
                    "the exponent t ≈ {} is irrational, and for an irrational t the power qᵗ of a \
                     motion that rotates is not algebraic (its angle t·θ is not a rational \
                     multiple of π), so it has no exact value",
                    x.to_f64()
                ),
            )
            .with_suggestion(
                "use a rational exponent, or sclerp(1, q, t), which gives qᵗ as an f64 \
                 approximation",
            ));
        }
        other => {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!(
                    "the exponent must be a rational number, not {}",
                    other.kind_words()
                ),
            ));
        }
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
        return Ok(Value::dual_quaternion(
            geometry::pow_int_with(&q, n, &names, trace).map_err(math(span))?,
        ));
    }
    if !T::is_exact() {
        let f = to_f64(&q);
        let t64 = num_traits::ToPrimitive::to_f64(&t).unwrap_or(f64::NAN);
        let r = geometry::pow_f64(&f, t64).map_err(math(span))?;
        return from_f64(&r, span).map(Value::dual_quaternion);
    }
    let mut names = names_for(&default_names::POW_RATIONAL, labels, args, trace);
    // a print of `pow(q, 1/3)` is labelled by the integer power's default, αⁿ: here it is αᵗ
    if names.out == default_names::POW_INT.out {
        names.out = default_names::POW_RATIONAL.out.clone();
    }
    Ok(Value::dual_quaternion(
        geometry::pow_rational_with(&q, &t, &names, trace).map_err(math(span))?,
    ))
}

/// `sclerp(a, b, t)`: exact when the result is algebraic (a·(a⁻¹b)ᵗ with the angle of a⁻¹b a
/// rational multiple of π and t rational), otherwise the `f64` ScLERP as an approximation (also
/// when the exact value would pass a field limit). a and b must be unit dual quaternions, for
/// every t.
pub(super) fn sclerp<T: LangScalar>(
    args: &[Value<T>],
    span: Span,
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> Result<Value<T>, LangError> {
    let a = want_motion(&args[0], "sclerp's first argument", span)?;
    let b = want_motion(&args[1], "sclerp's second argument", span)?;
    let t = match &args[2] {
        Value::Trace(Shared::Scalar(x), r) => (x.to_f64(), r.clone()),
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
        for (q, which) in [(&a, "first"), (&b, "second")] {
            if !q.is_unit() {
                let c: Vec<String> = q.coefficient_refs().iter().map(|c| c.describe()).collect();
                return Err(LangError::from_math(
                    span,
                    crate::Error::NotUnit {
                        value: format!("sclerp's {which} argument ({})", c.join(", ")),
                    },
                ));
            }
        }
        if let Some(r) = &t.1 {
            match exact_sclerp(&a, &b, r, args, labels, trace) {
                Ok(v) => return Ok(Value::dual_quaternion(v)),
                Err(e)
                    if matches!(
                        e.root(),
                        crate::Error::NoExactPower { .. } | crate::Error::LimitExceeded { .. }
                    ) => {}
                Err(e) => return Err(LangError::from_math(span, e)),
            }
        }
    }
    let r = geometry::sclerp(&to_f64(&a), &to_f64(&b), t.0).map_err(math(span))?;
    if T::is_exact() {
        let v = Value::Approx(Box::new(Value::dual_quaternion(r)));
        // the derivation shows the approximation as what it is, `γ ≈ …`
        if trace.enabled() {
            if let Some(tv) = v.to_trace() {
                let names = names_for(&SCLERP, labels, &args[..2], trace);
                let [la, lb] = names.inputs.clone();
                trace.step(|| {
                    Step::new(names.out.clone(), Operation::Sclerp, tv)
                        .with_rule(Formula::call(
                            crate::formula::Symbol::new(r"\operatorname{sclerp}", "sclerp"),
                            Formula::tuple(
                                crate::formula::Delim::Round,
                                [
                                    la.formula(),
                                    lb.formula(),
                                    Formula::Decimal(format!("{}", t.0)),
                                ],
                            ),
                        ))
                        .with_inputs([la, lb])
                });
            }
        }
        return Ok(v);
    }
    from_f64(&r, span).map(Value::dual_quaternion)
}

/// a·(a⁻¹b)ᵗ exactly, recording δ = a⁻¹b, δᵗ and the result (a and b units).
fn exact_sclerp<T: LangScalar>(
    a: &DualQuaternion<T>,
    b: &DualQuaternion<T>,
    t: &Rational,
    args: &[Value<T>],
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> crate::Result<DualQuaternion<T>> {
    // the shorter path (δ or −δ, the same motion) for 0 < t < 1; at t = 1 δ itself, so that
    // a·δ is b exactly (a⁻¹ = ā for a unit a)
    let raw = &a.conjugate_quaternion() * b;
    let delta = if t.is_one() { raw } else { shortest(&raw) };
    let power = if t.is_zero() {
        DualQuaternion::identity()
    } else if t.is_one() {
        delta.clone()
    } else {
        geometry::pow_rational(&delta, t)?
    };
    let out = a * &power;
    if trace.enabled() {
        let names = names_for(&SCLERP, labels, &args[..2], trace);
        let [la, lb] = &names.inputs;
        let (l_delta, l_power) = (Label::new(DELTA), Label::new(DELTA_POW_T));
        trace.step(|| {
            let rule = Formula::dot([Formula::pow(la.formula(), Formula::int(-1)), lb.formula()]);
            Step::new(
                l_delta.clone(),
                Operation::Product,
                crate::trace::Value::DualQuaternion(delta.clone()),
            )
            .with_rule(rule)
            .with_inputs([la.clone(), lb.clone()])
        });
        trace.step(|| {
            Step::new(
                l_power.clone(),
                Operation::Power,
                crate::trace::Value::DualQuaternion(power.clone()),
            )
            .with_rule(Formula::pow(l_delta.formula(), t.to_formula()))
            .with_inputs([l_delta.clone()])
        });
        trace.step(|| {
            Step::new(
                names.out.clone(),
                Operation::Sclerp,
                crate::trace::Value::DualQuaternion(out.clone()),
            )
            .with_rule(Formula::dot([la.formula(), l_power.formula()]))
            .with_inputs([la.clone(), l_power.clone()])
        });
    }
    Ok(out)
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

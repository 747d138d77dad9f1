//! Points and rigid motions: `point`, `coords`, `rotation`, `translation`, `transform`,
//! `matrix`, `from_matrix`, `screw` and its Chasles decomposition `screw_params`.

use super::args::{
    math, names_for, record_call, want_angle, want_motion, want_scalar, want_vector,
};
use super::{Call, Defaults, Out, Spec, Table};
use crate::formula::Symbol;
use crate::geometry::{self, Pitch, names as default_names};
use crate::language::error::{ErrorKind, LangError};
use crate::language::show::{latex_closed, plain_closed};
use crate::language::value::{LangScalar, Value};
use crate::trace::Value as Shared;
use crate::trace::{Label, Names, Operation, Trace};

/// σ, the Chasles decomposition (the screw) of a motion.
const SIGMA: Symbol = Symbol::spelled(r"\sigma", "sigma", "σ");

/// `screw_params`: σ from α.
static SCREW_PARAMS: Names<1> = Names::new(Label::new(SIGMA), [Label::new(default_names::ALPHA)]);
/// `from_matrix`: α from H (or R).
static FROM_MATRIX: Names<1> = Names::new(
    Label::new(default_names::ALPHA),
    [Label::new(default_names::H)],
);

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    pub(super) const POINT: Spec<T, S> = Spec::new(
        "point(v)",
        "the point v as the dual quaternion 1 + ε(xi + yj + zk)",
        point,
    )
    .traced(|_| Defaults::of(&default_names::POINT));
    pub(super) const COORDS: Spec<T, S> = Spec::new(
        "coords(q)",
        "the vector (x, y, z) of a point dual quaternion",
        coords,
    )
    .traced(|_| Defaults::of(&default_names::READ_BACK));
    pub(super) const ROTATION: Spec<T, S> = Spec::new(
        "rotation(axis, angle[, through])",
        "the rotation by angle about axis (normalised exactly), through the origin or the \
         point through",
        rotation,
    )
    .aliases(&["rotate"])
    .traced(|n| {
        if n == 3 {
            Defaults::of(&default_names::ROTATION_ABOUT)
        } else {
            Defaults::of(&default_names::ROTATION)
        }
    });
    pub(super) const TRANSLATION: Spec<T, S> = Spec::new(
        "translation(v)",
        "the translation by v: 1 + ε(v/2)",
        translation,
    )
    .aliases(&["translate"])
    .traced(|_| Defaults::of(&default_names::TRANSLATION));
    pub(super) const TRANSFORM: Spec<T, S> = Spec::new(
        "transform(q, p)",
        "the image of the point p (a vector, or a point dual quaternion) under q: q ξ conj3(q)",
        transform,
    )
    .traced(|_| Defaults::of(&default_names::TRANSFORM_POINT));
    pub(super) const MATRIX: Spec<T, S> = Spec::new(
        "matrix(q)",
        "the 4×4 homogeneous matrix of a unit dual quaternion (acting on column vectors)",
        matrix,
    )
    .traced(|_| Defaults::of(&default_names::TO_MATRIX));
    pub(super) const FROM_MATRIX: Spec<T, S> = Spec::new(
        "from_matrix(M)",
        "the unit dual quaternion of a 4×4 rigid-motion matrix (or the unit quaternion of a \
         3×3 rotation matrix), checked exactly",
        from_matrix,
    )
    .traced(|_| Defaults::of(&FROM_MATRIX));
    pub(super) const SCREW: Spec<T, S> = Spec::new(
        "screw(axis, angle, displacement[, through])",
        "the screw motion: a rotation by angle about the axis (through the origin or the \
         point through) and a displacement along it",
        screw,
    )
    .traced(|_| Defaults::of(&default_names::SCREW));
    pub(super) const SCREW_PARAMS: Spec<T, S> = Spec::new(
        "screw_params(q)",
        "the Chasles decomposition of a unit dual quaternion: the record {direction, \
         moment, point, angle, displacement, pitch}",
        screw_params,
    )
    .traced(|_| Defaults::of(&SCREW_PARAMS));
}

fn point<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let v = want_vector(&args[0], "point's argument", span)?;
    let names = names_for(&default_names::POINT, labels, args, trace);
    Ok(Value::dual_quaternion(geometry::point_with(
        v, &names, trace,
    )))
}

fn coords<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let q = want_motion(&args[0], "coords' argument", span)?;
    if !geometry::is_point(&q) {
        return Err(LangError::new(
            ErrorKind::Type,
            span,
            "coords takes a point 1 + ε(xi + yj + zk): its real part must be 1 and its \
             ε part a pure quaternion",
        )
        .with_suggestion("move a point with transform(q, p), which gives the vector directly"));
    }
    let names = names_for(&default_names::READ_BACK, labels, args, trace);
    // the coordinates in the smallest fields that hold them (a point moved by a rotation is
    // computed with the half angle's cosine and sine)
    let mut c = q.into_coefficients();
    T::move_to_smallest_fields(&mut c[5..]);
    let q = crate::algebra::DualQuaternion::from_coefficients(c);
    Ok(Value::vector(geometry::point_coords_with(
        &q, &names, trace,
    )))
}

fn rotation<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let axis = want_vector(&args[0], "the rotation axis", span)?;
    let angle = want_angle(&args[1], span)?;
    Ok(if let Some(p) = args.get(2) {
        let p = want_vector(p, "the point the axis goes through", span)?;
        let names = names_for(&default_names::ROTATION_ABOUT, labels, args, trace);
        Value::dual_quaternion(
            geometry::rotation_about_with(axis, angle, p, &names, trace).map_err(math(span))?,
        )
    } else {
        let names = names_for(&default_names::ROTATION, labels, args, trace);
        Value::dual_quaternion(
            geometry::rotation_with(axis, angle, &names, trace).map_err(math(span))?,
        )
    })
}

fn translation<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let v = want_vector(&args[0], "the translation", span)?;
    let names = names_for(&default_names::TRANSLATION, labels, args, trace);
    Ok(Value::dual_quaternion(geometry::translation_with(
        v, &names, trace,
    )))
}

fn transform<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let q = want_motion(&args[0], "the motion", span)?;
    Ok(match &args[1] {
        Value::Trace(Shared::Vector(p), _) => {
            let names = names_for(&default_names::TRANSFORM_POINT, labels, args, trace);
            Value::vector(
                geometry::transform_point_with(&q, p.clone(), &names, trace).map_err(math(span))?,
            )
        }
        other => {
            let xi = want_motion(other, "the point", span)?;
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
    })
}

fn matrix<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let q = want_motion(&args[0], "matrix's argument", span)?;
    let names = names_for(&default_names::TO_MATRIX, labels, args, trace);
    let m = geometry::to_matrix_with(&q, &names, trace).map_err(math(span))?;
    Ok(Value::matrix(geometry::Matrix::from(m)))
}

/// `from_matrix(M)`: a 4×4 homogeneous matrix to its unit dual quaternion, a 3×3 rotation
/// matrix to its unit quaternion.
fn from_matrix<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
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

/// `screw(axis, angle, displacement[, through])`.
fn screw<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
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
fn screw_params<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let q = want_motion(&args[0], "screw_params' argument", span)?;
    let names = names_for(&SCREW_PARAMS, labels, args, trace);
    let s = geometry::screw_params(&q).map_err(math(span))?;
    let angle = match s.angle {
        Some(a) => Value::angle(a),
        None => Value::Expression {
            plain: format!("acos({})", plain_closed(&s.cos)),
            latex: format!(r"\arccos\left({}\right)", latex_closed(&s.cos)),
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
            latex: latex_closed(&s.pitch),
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
                latex_closed(displacement),
                latex_closed(&s.cos)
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

//! Screw motions: a rotation by φ about a line and a displacement h along it, made from the
//! line's direction and a point on it, or from its Plücker moment.
//!
//! With the unit direction û, the moment m = p × û of the axis through p, and the half-angle
//! cosine c = cos(φ/2) and sine s = sin(φ/2), the screw is the dual quaternion
//! cos(Θ/2) + sin(Θ/2)(û + εm) of the dual angle Θ = φ + εh:
//!
//! ```text
//! r = c + s û,        d = −(h/2) s + (h/2) c û + s m
//! ```
//!
//! It equals the rotation by φ about the axis ([`rotation_about`](super::rotation_about))
//! composed with the translation by h û (in either order: the two commute).

use super::{Angle, Vector3, check_all, in_context, names, normalize_axis, vector_text};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::formula::{Accent, Formula, Symbol};
use crate::scalar::{Field, Ring, Signed, Sqrt, Trig};
use crate::trace::{Names, NoTrace, Note, Operation, Step, Trace, Value};

/// The screw motion by `angle` about the axis with direction `direction` through the point
/// `through`, with the displacement `displacement` along the (normalised) direction: the
/// rotation about the axis, right-hand rule, and the translation by h û. The direction is
/// normalised exactly, as [`rotation`](super::rotation) does.
///
/// The arguments come in the order of the language's builtin
/// `screw(axis, angle, displacement[, through])` and of
/// [`rotation_about`](super::rotation_about)`(axis, angle, through)`: the axis's direction,
/// what happens about it, and last where the axis is (`[0, 0, 0]` for an axis through the
/// origin, the builtin's default). [`screw_from_moment`] keeps the same order, with the
/// axis's moment last.
///
/// # Errors
/// [`Error::ZeroAxis`] for a zero direction; the scalar's errors (the length of the direction
/// or cos(φ/2), sin(φ/2) not in the field, a limit passed) inside [`Error::Context`] naming the
/// screw.
///
/// # Examples
/// A quarter turn about the vertical line through (1, 0, 0) with the displacement 3 is that
/// rotation followed by the translation by (0, 0, 3):
/// ```
/// use exactdq::geometry::{first_then, rotation_about, screw, translation, Angle};
/// use exactdq::Real;
/// let r = |n: i64| Real::from(n);
/// let quarter = Angle::pi_fraction(1, 2)?;
/// let s = screw([r(0), r(0), r(2)], quarter, r(3), [r(1), r(0), r(0)])?;
/// let about = rotation_about([r(0), r(0), r(1)], quarter, [r(1), r(0), r(0)])?;
/// assert_eq!(s, first_then(&about, &translation([r(0), r(0), r(3)])));
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn screw<T: Trig + Sqrt>(
    direction: Vector3<T>,
    angle: Angle,
    displacement: T,
    through: Vector3<T>,
) -> Result<DualQuaternion<T>> {
    screw_with(
        direction,
        angle,
        displacement,
        through,
        &names::SCREW,
        &mut NoTrace,
    )
}

/// [`screw`], recording `α = cos(Θ/2) + sin(Θ/2)(û + εm) = …` (`names`: α from the
/// direction u, the angle φ, the displacement h and the point p, in the order of the
/// arguments), with a note that says Θ = φ + εh and that m is the moment of the axis through p.
///
/// # Examples
/// ```
/// use exactdq::geometry::{names, screw, screw_with, Angle};
/// use exactdq::trace::Derivation;
/// use exactdq::Real;
/// let r = |n: i64| Real::from(n);
/// let half = Angle::frac_pi::<1, 1>();
/// let mut d = Derivation::new();
/// let s = screw_with([r(0), r(0), r(1)], half, r(4), [r(1), r(0), r(0)], &names::SCREW, &mut d)?;
/// assert_eq!(s, screw([r(0), r(0), r(1)], half, r(4), [r(1), r(0), r(0)])?);
/// let inputs: Vec<String> = d.steps()[0].inputs.iter().map(|l| l.id()).collect();
/// assert_eq!(inputs, ["u", "phi", "h", "p"]);
/// # Ok::<(), exactdq::Error>(())
/// ```
///
/// # Errors
/// As [`screw`].
pub fn screw_with<T: Trig + Sqrt>(
    direction: Vector3<T>,
    angle: Angle,
    displacement: T,
    through: Vector3<T>,
    names: &Names<4>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    let context = screw_context(angle, &displacement, || {
        format!(
            "along {} through {}",
            vector_text(&direction),
            vector_text(&through)
        )
    });
    let unit = unit_direction(&direction, &through, &displacement).map_err(&context)?;
    let moment = cross(&through, &unit);
    let alpha = screw_of_unit_axis(&unit, &moment, angle, &displacement).map_err(&context)?;
    trace.step(|| {
        let [_, _, _, l_point] = &names.inputs;
        let m = Formula::sym(names::MOMENT);
        let note = format!("m is the moment of the axis through {}", l_point.id());
        screw_step(names, &alpha, m, &note)
    });
    Ok(alpha)
}

/// The screw motion by `angle` and `displacement` about the line with the Plücker coordinates
/// (`direction`, `moment`): the moment is p × u for any point p of the line, so it must be
/// perpendicular to the direction. A non-unit direction is normalised exactly, and the moment
/// scaled with it. The arguments come in [`screw`]'s order, with the moment where `screw` has
/// the point.
///
/// # Errors
/// [`Error::ZeroAxis`] for a zero direction; [`Error::InvalidMoment`] when, in an exact field,
/// m · u ≠ 0 (for `f64`, when |m · u| > 10⁻⁹ |m| |u|); the scalar's errors as [`screw`].
///
/// # Examples
/// The line through (1, 0, 0) with direction (0, 0, 2) has the moment (1, 0, 0) × (0, 0, 2):
/// ```
/// use exactdq::geometry::{screw, screw_from_moment, Angle};
/// use exactdq::Real;
/// let r = |n: i64| Real::from(n);
/// let third = Angle::frac_pi::<2, 3>();
/// let by_moment = screw_from_moment([r(0), r(0), r(2)], third, r(5), [r(0), r(-2), r(0)])?;
/// assert_eq!(by_moment, screw([r(0), r(0), r(1)], third, r(5), [r(1), r(0), r(0)])?);
/// assert!(screw_from_moment([r(0), r(0), r(1)], third, r(5), [r(0), r(0), r(1)]).is_err());
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn screw_from_moment<T: Trig + Sqrt + Signed>(
    direction: Vector3<T>,
    angle: Angle,
    displacement: T,
    moment: Vector3<T>,
) -> Result<DualQuaternion<T>> {
    screw_from_moment_with(
        direction,
        angle,
        displacement,
        moment,
        &names::SCREW_FROM_MOMENT,
        &mut NoTrace,
    )
}

/// [`screw_from_moment`], recording `α = cos(Θ/2) + sin(Θ/2)(û + εm) = …` (`names`: α from
/// the direction u, the angle φ, the displacement h and the moment m, in the order of the
/// arguments).
///
/// # Errors
/// As [`screw_from_moment`].
pub fn screw_from_moment_with<T: Trig + Sqrt + Signed>(
    direction: Vector3<T>,
    angle: Angle,
    displacement: T,
    moment: Vector3<T>,
    names: &Names<4>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    let context = screw_context(angle, &displacement, || {
        format!(
            "about the line with direction {} and moment {}",
            vector_text(&direction),
            vector_text(&moment)
        )
    });
    let unit = unit_direction(&direction, &moment, &displacement).map_err(&context)?;
    let m_dot_u = dot(&moment, &direction);
    let perpendicular = m_dot_u.is_zero()
        || (!T::is_exact() && {
            // (m · u)² ≤ 10⁻¹⁸ |m|² |u|²
            let size = dot(&moment, &moment).mul_ref(&dot(&direction, &direction));
            let bound =
                size * &T::from_rational(&crate::scalar::rational(1, 1_000_000_000_000_000_000));
            m_dot_u.mul_ref(&m_dot_u).cmp_exact(&bound).is_le()
        });
    if !perpendicular {
        return Err(Error::InvalidMoment {
            direction: vector_text(&direction),
            moment: vector_text(&moment),
            dot: m_dot_u.describe(),
        });
    }
    // the direction's length ℓ, as the ratio of a non-zero component to its unit one
    let length = direction
        .iter()
        .zip(&unit)
        .find(|(_, u)| !u.is_zero())
        .map(|(d, u)| d.try_div(u))
        .ok_or(Error::ZeroAxis)?
        .map_err(&context)?;
    let [m1, m2, m3] = &moment;
    let unit_moment = [
        m1.try_div(&length).map_err(&context)?,
        m2.try_div(&length).map_err(&context)?,
        m3.try_div(&length).map_err(&context)?,
    ];
    let alpha = screw_of_unit_axis(&unit, &unit_moment, angle, &displacement).map_err(&context)?;
    trace.step(|| {
        let [_, _, _, l_moment] = &names.inputs;
        let note = format!("{} is the moment of the line", l_moment.id());
        screw_step(names, &alpha, l_moment.formula(), &note)
    });
    Ok(alpha)
}

/// The error context `screw by φ and h {line}` for the scalar's errors.
fn screw_context<'a, T: Ring>(
    angle: Angle,
    h: &'a T,
    line: impl Fn() -> String + 'a,
) -> impl Fn(Error) -> Error + 'a {
    move |e| {
        in_context(e, || {
            format!("screw by {angle} and {} {}", h.describe(), line())
        })
    }
}

/// The direction normalised, after checking the other inputs (a point or a moment, and `h`).
fn unit_direction<T: Sqrt>(
    direction: &Vector3<T>,
    other: &Vector3<T>,
    h: &T,
) -> Result<Vector3<T>> {
    check_all(other.iter().chain([h]))?;
    normalize_axis(direction.clone())
}

/// The screw by `angle` and `h` about the unit direction `u` with the moment `m` (for `u`).
fn screw_of_unit_axis<T: Trig>(
    u: &Vector3<T>,
    m: &Vector3<T>,
    angle: Angle,
    h: &T,
) -> Result<DualQuaternion<T>> {
    let half = angle.half()?;
    let (c, s) = T::try_cos_sin_pi(half.numer(), half.denom())?;
    check_all([&c, &s])?;
    let alpha = screw_from_half_angle(u, m, &c, &s, h);
    check_all(alpha.coefficient_refs())?;
    Ok(alpha)
}

/// cos(Θ/2) + sin(Θ/2)(u + εm) for the unit direction `u`, the moment `m`, the half-angle
/// cosine `c` and sine `s` and the displacement `h`: r = c + s u, d = −(h/2)s + (h/2)c u + s m.
pub(crate) fn screw_from_half_angle<T: Field>(
    u: &Vector3<T>,
    m: &Vector3<T>,
    c: &T,
    s: &T,
    h: &T,
) -> DualQuaternion<T> {
    let half_h = h.half();
    let hs = half_h.mul_ref(s);
    let hc = half_h.mul_ref(c);
    let [u1, u2, u3] = u;
    let [m1, m2, m3] = m;
    let real = Quaternion::new(c.clone(), s.mul_ref(u1), s.mul_ref(u2), s.mul_ref(u3));
    let dual = Quaternion::new(
        -hs,
        hc.mul_ref(u1) + &s.mul_ref(m1),
        hc.mul_ref(u2) + &s.mul_ref(m2),
        hc.mul_ref(u3) + &s.mul_ref(m3),
    );
    DualQuaternion::new(real, dual).normalized()
}

/// The step `α = cos(Θ/2) + sin(Θ/2)(û + εm) = …` with the moment `m` as written, and the note
/// `Θ = φ + εh` and `moment`.
fn screw_step<T: Ring>(
    names: &Names<4>,
    alpha: &DualQuaternion<T>,
    m: Formula,
    moment: &str,
) -> Step<T> {
    const THETA: Symbol = Symbol::spelled(r"\Theta", "Theta", "Θ");
    let [l_u, l_phi, l_h, _] = &names.inputs;
    let half = || Formula::frac(Formula::sym(THETA), Formula::int(2));
    let trig = |latex, plain| Formula::call(Symbol::from_static(latex, plain), half());
    let epsilon = || Formula::sym(Symbol::EPSILON);
    let rule = Formula::sum([
        trig(r"\cos", "cos"),
        Formula::Product(vec![
            trig(r"\sin", "sin"),
            Formula::group(Formula::sum([
                l_u.with_accent(Accent::Hat).formula(),
                Formula::Product(vec![epsilon(), m]),
            ])),
        ]),
    ]);
    let dual_angle = Formula::equals([
        Formula::sym(THETA),
        Formula::sum([
            l_phi.formula(),
            Formula::Product(vec![epsilon(), l_h.formula()]),
        ]),
    ]);
    Step::new(
        names.out.clone(),
        Operation::Screw,
        Value::DualQuaternion(alpha.clone()),
    )
    .with_rule(rule)
    .with_inputs(names.inputs.clone())
    .with_note(
        Note::new()
            .math(dual_angle)
            .text(format!(" is the dual angle; {moment}")),
    )
}

/// The dot product a · b.
pub(crate) fn dot<T: Ring>(a: &Vector3<T>, b: &Vector3<T>) -> T {
    let ([a1, a2, a3], [b1, b2, b3]) = (a, b);
    a1.mul_ref(b1) + &a2.mul_ref(b2) + &a3.mul_ref(b3)
}

/// The cross product a × b.
pub(crate) fn cross<T: Ring>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    let ([a1, a2, a3], [b1, b2, b3]) = (a, b);
    [
        a2.mul_ref(b3) - a3.mul_ref(b2),
        a3.mul_ref(b1) - a1.mul_ref(b3),
        a1.mul_ref(b2) - a2.mul_ref(b1),
    ]
}

//! Rotations about axes through the origin: α_r = cos(φ/2) + sin(φ/2)(u₁ i + u₂ j + u₃ k).

use super::{Angle, Vector3, check_all, in_context, names, vector_text};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::formula::{Accent, Formula, Symbol};
use crate::scalar::{Ring, Sqrt, Trig};
use crate::trace::{Label, Names, NoTrace, Operation, Step, Trace, Value};

/// The axis `u` scaled to unit length, exactly.
///
/// An axis that is already a unit vector is returned unchanged (no square root is taken).
///
/// # Errors
/// [`Error::ZeroAxis`] for the zero vector; the scalar's square-root error (for example
/// [`Error::NotInField`]) when the length `√(u₁² + u₂² + u₃²)` is not in the field.
///
/// # Examples
/// ```
/// use exactdq::geometry::normalize_axis;
/// use exactdq::{rational, Rational};
/// let u = normalize_axis([rational(1, 1), rational(2, 1), rational(2, 1)])?; // length 3
/// assert_eq!(u, [rational(1, 3), rational(2, 3), rational(2, 3)]);
/// assert!(normalize_axis([rational(1, 1), rational(1, 1), rational(0, 1)]).is_err()); // √2 ∉ ℚ
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn normalize_axis<T: Sqrt>(u: Vector3<T>) -> Result<Vector3<T>> {
    let [x, y, z] = &u;
    check_all(&u)?;
    let length_squared = x.clone() * x + &(y.clone() * y) + &(z.clone() * z);
    length_squared.check()?;
    if length_squared.is_zero() {
        return Err(Error::ZeroAxis);
    }
    if length_squared.is_one() {
        return Ok(u);
    }
    let length = length_squared.try_sqrt()?;
    let [x, y, z] = u;
    let out = [
        x.try_div(&length)?,
        y.try_div(&length)?,
        z.try_div(&length)?,
    ];
    check_all(&out)?;
    Ok(out)
}

/// The rotation by `angle` about the axis `u` through the origin (right-hand rule):
/// α_r = cos(φ/2) + sin(φ/2)(u₁ i + u₂ j + u₃ k). A non-unit axis is normalised exactly.
///
/// # Errors
/// [`Error::ZeroAxis`]; [`Error::NotInField`] when the axis length or cos(φ/2), sin(φ/2) are not
/// in the field (the message says what they need, e.g. `√(2 + √2)` for φ = π/4). The scalar's
/// errors come inside [`Error::Context`] naming the rotation (`rotation by π/4 about (1, 2, 3):
/// …`); [`Error::root`] is the error itself.
///
/// # Examples
/// The paper's rotation by π/3 about (1/3, 2/3, 2/3):
/// ```
/// use exactdq::geometry::{rotation, Angle};
/// use exactdq::{Q3, Quaternion, rational};
/// let u = [rational(1, 3), rational(2, 3), rational(2, 3)].map(Q3::from);
/// let a_r = rotation(u, Angle::frac_pi::<1, 3>())?; // a literal angle: no `?` of its own
/// let expected = Quaternion::new(
///     Q3::new(rational(0, 1), rational(1, 2)), // √3/2
///     Q3::from(rational(1, 6)),
///     Q3::from(rational(1, 3)),
///     Q3::from(rational(1, 3)),
/// );
/// assert_eq!(a_r.real, expected);
/// assert!(a_r.dual.is_zero());
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn rotation<T: Trig + Sqrt>(u: Vector3<T>, angle: Angle) -> Result<DualQuaternion<T>> {
    rotation_with(u, angle, &names::ROTATION, &mut NoTrace)
}

/// [`rotation`], recording the steps (`names`: α_r from u and φ): the axis scaled to unit length
/// `û` when it was not a unit vector, then
/// `α_r = cos(φ/2) + sin(φ/2)(u₁ i + u₂ j + u₃ k) = …`.
///
/// # Errors
/// As [`rotation`].
#[inline]
pub fn rotation_with<T: Trig + Sqrt>(
    u: Vector3<T>,
    angle: Angle,
    names: &Names<2>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    let context = |e| {
        in_context(e, || {
            format!("rotation by {angle} about {}", vector_text(&u))
        })
    };
    let half = angle.half().map_err(context)?;
    let (c, s) = T::try_cos_sin_pi(half.numer(), half.denom()).map_err(context)?;
    check_all([&c, &s]).map_err(context)?;
    let [axis, phi] = &names.inputs;
    let (unit, axis_used) = unit_axis(u.clone(), axis, trace).map_err(context)?;
    let alpha = from_unit_axis(unit, c, s);
    check_all(alpha.coefficient_refs()).map_err(context)?;
    let Some(axis_used) = axis_used else {
        return Ok(alpha);
    };
    trace.step(|| {
        let half_phi = || Formula::frac(phi.formula(), Formula::int(2));
        let trig = |latex, plain| Formula::call(Symbol::from_static(latex, plain), half_phi());
        let rule = rotation_rule(trig(r"\cos", "cos"), trig(r"\sin", "sin"), &axis_used);
        Step::new(
            names.out.clone(),
            Operation::Rotation,
            Value::DualQuaternion(alpha.clone()),
        )
        .with_rule(rule)
        .with_inputs([axis_used, phi.clone()])
    });
    Ok(alpha)
}

/// The rotation with the given cosine `c` and sine `s` of the half-angle about the axis `u`:
/// α_r = c + s(u₁ i + u₂ j + u₃ k). A non-unit axis is normalised exactly.
///
/// # Errors
/// [`Error::ZeroAxis`]; the square-root error of a non-unit axis whose length is not in the
/// field, inside [`Error::Context`] naming the rotation; [`Error::NotUnit`] when, in an exact
/// field, c² + s² ≠ 1.
///
/// # Examples
/// ```
/// use exactdq::geometry::rotation_cos_sin_half;
/// use exactdq::{rational, Rational};
/// // (3/5, 4/5) is a valid half-angle cosine and sine (3² + 4² = 5²); the axis is normalised
/// let r = rotation_cos_sin_half(
///     [rational(0, 1), rational(0, 1), rational(2, 1)],
///     rational(3, 5),
///     rational(4, 5),
/// )?;
/// assert_eq!(r.real.z, rational(4, 5));
/// assert!(rotation_cos_sin_half([rational(0, 1), rational(0, 1), rational(1, 1)], rational(1, 1), rational(1, 1)).is_err());
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn rotation_cos_sin_half<T: Sqrt>(u: Vector3<T>, c: T, s: T) -> Result<DualQuaternion<T>> {
    rotation_cos_sin_half_with(u, c, s, &names::ROTATION_COS_SIN_HALF, &mut NoTrace)
}

/// [`rotation_cos_sin_half`], recording the steps (`names`: α_r from u and the half-angle's
/// cosine C and sine S): the axis scaled to unit length `û` when it was not a unit vector, then
/// `α_r = C + S(u₁ i + u₂ j + u₃ k) = …`.
///
/// # Errors
/// As [`rotation_cos_sin_half`].
///
/// # Examples
/// ```
/// use exactdq::geometry::{names, rotation_cos_sin_half, rotation_cos_sin_half_with};
/// use exactdq::trace::Derivation;
/// use exactdq::rational;
/// let (u, c, s) = ([rational(0, 1), rational(0, 1), rational(2, 1)], rational(3, 5), rational(4, 5));
/// let mut d = Derivation::new();
/// let r = rotation_cos_sin_half_with(u.clone(), c.clone(), s.clone(), &names::ROTATION_COS_SIN_HALF, &mut d)?;
/// assert_eq!(r, rotation_cos_sin_half(u, c, s)?);
/// assert_eq!(
///     d.latex_fragments(),
///     [
///         r"\hat{u} = \left(0, 0, 1\right)",
///         r"\alpha_r = C + S\left(\hat{u}_1 i + \hat{u}_2 j + \hat{u}_3 k\right) = \frac{3}{5} + \frac{4}{5} k",
///     ]
/// );
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn rotation_cos_sin_half_with<T: Sqrt>(
    u: Vector3<T>,
    c: T,
    s: T,
    names: &Names<3>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    check_all([&c, &s])?;
    if T::is_exact() && !(c.clone() * &c + &(s.clone() * &s)).is_one() {
        return Err(Error::NotUnit {
            value: format!(
                "the half-angle cosine and sine ({}, {}), whose squares do not add up to 1,",
                c.describe(),
                s.describe()
            ),
        });
    }
    let context = |e| {
        in_context(e, || {
            format!(
                "rotation with the half-angle cosine and sine ({}, {}) about {}",
                c.describe(),
                s.describe(),
                vector_text(&u)
            )
        })
    };
    let [axis, l_c, l_s] = &names.inputs;
    let (unit, axis_used) = unit_axis(u.clone(), axis, trace).map_err(context)?;
    let alpha = from_unit_axis(unit, c.clone(), s.clone());
    check_all(alpha.coefficient_refs()).map_err(context)?;
    if let Some(axis_used) = axis_used {
        trace.step(|| {
            let rule = rotation_rule(l_c.formula(), l_s.formula(), &axis_used);
            Step::new(
                names.out.clone(),
                Operation::Rotation,
                Value::DualQuaternion(alpha.clone()),
            )
            .with_rule(rule)
            .with_inputs([axis_used, l_c.clone(), l_s.clone()])
        });
    }
    Ok(alpha)
}

/// The axis `u` scaled to unit length. When traced, also the label of the axis the rotation
/// uses: `û`, recorded as a step, when `u` was not a unit vector, or `axis` itself.
fn unit_axis<T: Sqrt>(
    u: Vector3<T>,
    axis: &Label,
    trace: &mut impl Trace<T>,
) -> Result<(Vector3<T>, Option<Label>)> {
    if !trace.enabled() {
        return Ok((normalize_axis(u)?, None));
    }
    let unit = normalize_axis(u.clone())?;
    if unit == u {
        return Ok((unit, Some(axis.clone())));
    }
    let hat = axis.with_accent(Accent::Hat);
    trace.step(|| {
        Step::new(
            hat.clone(),
            Operation::AxisNormalisation,
            Value::Vector(unit.clone()),
        )
        .with_inputs([axis.clone()])
    });
    Ok((unit, Some(hat)))
}

fn from_unit_axis<T: Ring>(u: Vector3<T>, c: T, s: T) -> DualQuaternion<T> {
    let [x, y, z] = u;
    let real = Quaternion::new(c, s.mul_ref(&x), s.mul_ref(&y), s * &z);
    // all eight coefficients share one denominator, so products with it take the fast path
    DualQuaternion::from_real(real).normalized()
}

/// The rule of a rotation step, `C + S(u₁i + u₂j + u₃k)`: the half-angle cosine `c` and sine
/// `s` as written, and the components of the axis `axis`.
fn rotation_rule(c: Formula, s: Formula, axis: &Label) -> Formula {
    Formula::sum([
        c,
        Formula::Product(vec![
            s,
            Formula::group(Formula::quaternion(
                Formula::zero(),
                axis.component(1),
                axis.component(2),
                axis.component(3),
            )),
        ]),
    ])
}

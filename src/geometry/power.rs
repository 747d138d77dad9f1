//! Exact powers of motions: qⁿ for every integer n, and qᵗ for a rational t when the motion's
//! angle is a rational multiple of π (then qᵗ is the screw with the angle t·θ and the
//! displacement t·h, whose cosines come from [`Trig`]).

use super::chasles::{HalfAngle, ScrewAxis, motion_text, not_unit};
use super::screw::screw_from_half_angle;
use super::{Angle, check_all, in_context, names};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::formula::Formula;
use crate::scalar::{Field, Rational, Ring, Signed, ToF64, Trig};
use crate::trace::{Names, NoTrace, Operation, Step, Trace, Value};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{ToPrimitive, Zero};

/// The largest |n| that [`pow_int`] takes for an exact scalar. The coefficients of qⁿ can be
/// n times as long as those of q (the denominators of (3/5 + 4/5 k)ⁿ are 5ⁿ), and `Rational`
/// and `Quadratic` have no size limit, so a larger exponent could run out of memory. For a
/// unit motion whose angle is a rational multiple of π, [`pow_rational`] takes any exponent.
pub const MAX_EXACT_EXPONENT: u64 = 1 << 16;

/// The integer power qⁿ, exactly: by repeated squaring (about 2 log₂|n| products), q⁰ = 1, and
/// for n < 0 the power of the inverse q⁻¹. `q` need not be a unit.
///
/// # Errors
/// [`Error::NotInvertible`] for n < 0 when the real part of `q` is zero;
/// [`Error::LimitExceeded`] when, for an exact scalar, |n| > [`MAX_EXACT_EXPONENT`]; a limit
/// of the scalar passed on the way.
///
/// # Examples
/// ```
/// use exactdq::geometry::{pow_int, rotation, translation, first_then, Angle};
/// use exactdq::{DualQuaternion, Real};
/// let r = |n: i64| Real::from(n);
/// let q = first_then(&rotation([r(1), r(1), r(1)], Angle::pi_fraction(2, 5)?)?, &translation([r(1), r(2), r(3)]));
/// assert_eq!(&pow_int(&q, 7)? * &pow_int(&q, -7)?, DualQuaternion::identity());
/// assert_eq!(pow_int(&q, 3)?, &(&q * &q) * &q);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn pow_int<T: Field>(q: &DualQuaternion<T>, n: i64) -> Result<DualQuaternion<T>> {
    pow_int_with(q, n, &names::POW_INT, &mut NoTrace)
}

/// [`pow_int`], recording `αⁿ = α^{n} = …` with the exponent written out (`names`: the result
/// from α).
///
/// # Errors
/// As [`pow_int`].
pub fn pow_int_with<T: Field>(
    q: &DualQuaternion<T>,
    n: i64,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    check_all(q.coefficient_refs())?;
    let magnitude = n.unsigned_abs();
    if T::is_exact() && magnitude > MAX_EXACT_EXPONENT {
        return Err(Error::LimitExceeded {
            value: format!("the power {n} of the motion {}", motion_text(q)),
            field: "an exact field".into(),
            limit: crate::error::Limit::ExactExponent {
                needed: magnitude,
                max: MAX_EXACT_EXPONENT,
            },
            needed: format!("|n| = {magnitude}"),
        });
    }
    let mut base = if n < 0 { q.try_inverse()? } else { q.clone() };
    let mut out = DualQuaternion::identity();
    let mut e = magnitude;
    while e > 0 {
        if e & 1 == 1 {
            out = &out * &base;
            check_all(out.coefficient_refs())?;
        }
        e >>= 1;
        if e > 0 {
            base = &base * &base;
            check_all(base.coefficient_refs())?;
        }
    }
    trace.step(|| power_step(names, Formula::int(n), &out));
    Ok(out)
}

/// The power qᵗ of the unit dual quaternion `q` for a rational `t`, exactly: the screw of `q`
/// ([`screw_params`](super::screw_params)) with the angle t·θ and the displacement t·h.
///
/// qᵗ is the power of `q` itself, not of −q (the same motion, but not the same dual
/// quaternion): with q = cos(θ/2) + sin(θ/2) û + ε(…), sin(θ/2) ≥ 0 and so θ ∈ [0, 2π] (a
/// real part w < 0 is an angle past π), qᵗ is the screw with t·θ and t·h about the same line.
/// So `pow_rational(q, 1/n)` raised to n is q, `pow_rational(q, a) · pow_rational(q, b)` is
/// `pow_rational(q, a + b)`, and for an integer t it is [`pow_int`]. For a half turn (θ = π)
/// the direction is the canonical one of [`screw_params`](super::screw_params). For a
/// translation by v (θ = 0) it is the translation by t·v; no square root is needed in any
/// case.
///
/// # Errors
/// [`Error::NotUnit`] for a non-unit `q` (exact scalars); [`Error::NoExactPower`] when the
/// angle of a `q` that rotates is not a rational multiple of π with a denominator up to
/// [`MAX_PI_DENOMINATOR`](super::MAX_PI_DENOMINATOR) — whatever `t` is (for an integer use
/// [`pow_int`]); for `f64` always, as its angles are never recognised (use
/// [`pow_f64`](super::pow_f64)); [`Error::InvalidAngle`] when t·θ/2 has a denominator beyond
/// 64 bits; [`Error::NoExactPower`] too when the real part of `q` is −1 (a full turn, θ = 2π,
/// about an axis `q` does not determine) and t is not an integer; the scalar's errors, inside
/// [`Error::Context`].
///
/// # Examples
/// The cube root of a rotation by 2π/5 about (1, 2, 2) is the rotation by 2π/15:
/// ```
/// use exactdq::geometry::{pow_int, pow_rational, rotation, Angle};
/// use exactdq::{rational, Real};
/// let r = |n: i64| Real::from(n);
/// let q = rotation([r(1), r(2), r(2)], Angle::pi_fraction(2, 5)?)?;
/// let root = pow_rational(&q, &rational(1, 3))?;
/// assert_eq!(root, rotation([r(1), r(2), r(2)], Angle::pi_fraction(2, 15)?)?);
/// assert_eq!(pow_int(&root, 3)?, q);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn pow_rational<T: Trig + Signed + ToF64>(
    q: &DualQuaternion<T>,
    t: &Rational,
) -> Result<DualQuaternion<T>> {
    pow_rational_with(q, t, &names::POW_RATIONAL, &mut NoTrace)
}

/// [`pow_rational`], recording `αᵗ = α^{t} = …` with the exponent written out (`names`: the
/// result from α).
///
/// # Errors
/// As [`pow_rational`].
pub fn pow_rational_with<T: Trig + Signed + ToF64>(
    q: &DualQuaternion<T>,
    t: &Rational,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    check_all(q.coefficient_refs())?;
    if T::is_exact() && !q.is_unit() {
        return Err(not_unit(q));
    }
    let context = |e| in_context(e, || format!("the power {t} of {}", motion_text(q)));
    let out = principal_power(q, t).map_err(context)?;
    check_all(out.coefficient_refs()).map_err(context)?;
    trace.step(|| power_step(names, rational_formula(t), &out));
    Ok(out)
}

fn principal_power<T: Trig + Signed + ToF64>(
    q: &DualQuaternion<T>,
    t: &Rational,
) -> Result<DualQuaternion<T>> {
    // the power of q itself, not of −q: q = cos φ + sin φ û + ε(…) with φ = θ/2 ∈ [0, π] and
    // sin φ ≥ 0, so θ ∈ [0, 2π] and (for a fixed û) qᵃ qᵇ = qᵃ⁺ᵇ
    let tt = T::from_rational(t);
    let half = HalfAngle::of(q);
    if half.sin_squared.is_zero() {
        if half.cos.sign() != std::cmp::Ordering::Less {
            // q = 1 + εd: the translation by 2d⃗, and qᵗ = 1 + ε t d
            return Ok(DualQuaternion::new(Quaternion::one(), q.dual.scale(&tt)).normalized());
        }
        // q = −1 + εd = −(1 − εd): a full turn (θ = 2π) about an axis q does not determine
        if t.is_integer() {
            // (−1)ⁿ (1 − ε n d)
            let n_d = q.dual.scale(&tt);
            let power = DualQuaternion::new(-Quaternion::one(), n_d).normalized();
            return Ok(if t.to_integer().is_even() {
                -power
            } else {
                power
            });
        }
        return Err(Error::NoExactPower {
            motion: motion_text(q),
            exponent: t.to_string(),
            reason: "the real part of q is −1, a full turn (θ = 2π) about an axis that q does \
                     not determine, and for a t that is not an integer qᵗ depends on that axis \
                     (every rotation by t·2π about it is one); write the motion as \
                     rotation(axis, t*2*pi), or use an integer exponent"
                .into(),
        });
    }
    let Some(angle) = half.pi_multiple() else {
        return Err(Error::NoExactPower {
            motion: motion_text(q),
            exponent: t.to_string(),
            reason: format!(
                "exactdq computes qᵗ exactly only when t is an integer or the angle θ of q is \
                 a rational multiple of π (with a denominator up to {}), and the angle of this \
                 motion (cos θ = {}) is not one; use an integer exponent (pow_int) or the f64 \
                 power (pow_f64)",
                super::MAX_PI_DENOMINATOR,
                (half.cos.mul_ref(&half.cos) - &half.sin_squared).describe(),
            ),
        });
    };
    let h = angle.half()?;
    let (c, s) = T::try_cos_sin_pi(h.numer(), h.denom())?;
    // cos θ decided θ up to θ ↔ 2π − θ, which the sign of cos(θ/2) = w tells apart: the f64
    // guess is confirmed exactly
    if c != half.cos {
        return Err(Error::NoExactPower {
            motion: motion_text(q),
            exponent: t.to_string(),
            reason: "the half-angle of this motion could not be decided exactly".into(),
        });
    }
    let axis = ScrewAxis::new(q, &s)?;
    let scaled = scale_angle(angle, t)?.half()?;
    let (c2, s2) = T::try_cos_sin_pi(scaled.numer(), scaled.denom())?;
    check_all([&c2, &s2])?;
    Ok(screw_from_half_angle(
        &axis.u,
        &axis.m,
        &c2,
        &s2,
        &axis.h.mul_ref(&tt),
    ))
}

/// t·θ for θ = p·π/q, reduced modulo 4π (which changes neither the half-angle's cosine nor its
/// sine) so that it fits an [`Angle`].
fn scale_angle(angle: Angle, t: &Rational) -> Result<Angle> {
    let numer = BigInt::from(angle.numer()) * t.numer();
    let denom = BigInt::from(angle.denom()) * t.denom();
    let g = numer.gcd(&denom);
    let (numer, denom) = if g.is_zero() {
        (numer, denom)
    } else {
        (numer / &g, denom / &g)
    };
    let four = &denom * 4;
    let mut reduced = numer.mod_floor(&four);
    if reduced > &denom * 2 {
        reduced -= &four;
    }
    match (reduced.to_i64(), denom.to_i64()) {
        (Some(p), Some(q)) => Angle::pi_fraction(p, q),
        _ => Err(Error::InvalidAngle {
            angle: format!("{numer}π/{denom}"),
            reason: "(the angle of the power) does not fit in 64 bits even after reducing it \
                     modulo 4π; use an exponent with a smaller denominator"
                .into(),
        }),
    }
}

/// `t` as a formula: `3`, `\frac{1}{3}`, `-\frac{2}{5}`.
fn rational_formula(t: &Rational) -> Formula {
    let magnitude = if t.denom() == &BigInt::from(1) {
        Formula::int(num_traits::Signed::abs(t.numer()))
    } else {
        Formula::frac(
            Formula::int(num_traits::Signed::abs(t.numer())),
            Formula::int(t.denom().clone()),
        )
    };
    if num_traits::Signed::is_negative(t.numer()) {
        magnitude.negate()
    } else {
        magnitude
    }
}

/// The step `out = α^{exponent} = value`.
fn power_step<T: Ring>(names: &Names<1>, exponent: Formula, value: &DualQuaternion<T>) -> Step<T> {
    let [input] = &names.inputs;
    Step::new(
        names.out.clone(),
        Operation::Power,
        Value::DualQuaternion(value.clone()),
    )
    .with_rule(Formula::pow(input.formula(), exponent))
    .with_inputs([input.clone()])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{first_then, rotation, screw, screw_params, translation};
    use crate::scalar::{Real, rational};

    fn r(n: i64) -> Real {
        Real::from(n)
    }

    #[test]
    fn integer_powers_and_their_limits() {
        let q = first_then(
            &rotation([r(0), r(0), r(1)], Angle::pi_fraction(1, 3).unwrap()).unwrap(),
            &translation([r(1), r(0), r(0)]),
        );
        assert_eq!(pow_int(&q, 0).unwrap(), DualQuaternion::identity());
        assert_eq!(pow_int(&q, 1).unwrap(), q);
        assert_eq!(
            pow_int(&q, -1).unwrap(),
            crate::geometry::inverse(&q).unwrap()
        );
        // six sixths of a turn about the same axis: the rotation part is −1
        assert_eq!(pow_int(&q, 6).unwrap().real, -Quaternion::one());
        let e = pow_int(&q, 1 << 20).unwrap_err();
        assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
        assert!(pow_int(&q, i64::MIN).is_err());
        assert!(pow_int(&DualQuaternion::<Real>::zero(), -2).is_err());
        // f64 has no exponent bound
        let f = DualQuaternion::<f64>::identity();
        assert_eq!(pow_int(&f, i64::MIN).unwrap(), f);
    }

    #[test]
    fn rational_powers_scale_the_screw() {
        let third = Angle::pi_fraction(1, 3).unwrap();
        let q = screw([r(1), r(0), r(0)], third, r(6), [r(0), r(2), r(0)]).unwrap();
        let half = pow_rational(&q, &rational(1, 2)).unwrap();
        let expect = screw(
            [r(1), r(0), r(0)],
            Angle::pi_fraction(1, 6).unwrap(),
            r(3),
            [r(0), r(2), r(0)],
        )
        .unwrap();
        assert_eq!(half, expect);
        // −q is the same motion, but its square root is another dual quaternion: one whose
        // square is −q (the angle 2π − π/3 about −x, halved)
        let minus = -&q;
        let root = pow_rational(&minus, &rational(1, 2)).unwrap();
        assert_ne!(root, expect);
        assert_eq!(pow_int(&root, 2).unwrap(), minus);
        // a huge integer exponent: 6001 sixths of a turn is one sixth (mod 2 turns, 4π)
        let big = pow_rational(&q, &rational(6001, 1)).unwrap();
        let params = screw_params(&big).unwrap();
        assert_eq!(params.angle, Some(third));
        assert_eq!(params.displacement, r(36006));
        // translations and the identity
        let t = translation([r(2), r(4), r(6)]);
        assert_eq!(
            pow_rational(&t, &rational(-1, 2)).unwrap(),
            translation([r(-1), r(-2), r(-3)])
        );
    }

    #[test]
    fn rational_powers_need_a_multiple_of_pi() {
        let q = crate::geometry::rotation_cos_sin_half(
            [r(0), r(0), r(1)],
            Real::rational(3, 5),
            Real::rational(4, 5),
        )
        .unwrap();
        let e = pow_rational(&q, &rational(1, 2)).unwrap_err();
        assert!(matches!(e.root(), Error::NoExactPower { .. }), "{e}");
        assert!(
            e.to_string().contains(
                "only when t is an integer or the angle θ of q is a rational multiple of π"
            ),
            "{e}"
        );
        assert!(!e.to_string().contains("not known exactly"), "{e}");
        let two = DualQuaternion::identity().scale(&r(2));
        assert!(matches!(
            pow_rational(&two, &rational(1, 2)),
            Err(Error::NotUnit { .. })
        ));
    }

    #[test]
    fn angles_scale_modulo_four_pi() {
        let a = Angle::pi_fraction(1, 3).unwrap();
        assert_eq!(scale_angle(a, &rational(12, 1)).unwrap(), Angle::zero());
        assert_eq!(
            scale_angle(a, &rational(-3, 4)).unwrap(),
            Angle::pi_fraction(-1, 4).unwrap()
        );
        let huge = Rational::new(BigInt::from(1), BigInt::from(u64::MAX));
        assert!(scale_angle(a, &huge).is_err());
    }
}

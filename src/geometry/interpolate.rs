//! Interpolation of motions in `f64`: the logarithm and exponential of dual quaternions, real
//! powers qᵗ and screw-linear interpolation (ScLERP).
//!
//! For the unit dual quaternion q = cos(Θ/2) + sin(Θ/2) L of the screw with the dual angle
//! Θ = θ + εh about the line L = û + εm, log q = (Θ/2) L = (θ/2) û + ε((h/2) û + (θ/2) m), a
//! pure dual quaternion; exp is its inverse, and qᵗ = exp(t log q) is the screw with t·θ and
//! t·h. Every function here is total on unit inputs: no division by the angle (the small-angle
//! cases use series), no `acos` (the angle comes from `atan2`, accurate near 0 and π).

use super::chasles::{canonical, motion_text};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::scalar::{Ring, ToF64};

/// How far from a unit an `f64` dual quaternion may be for [`log`], [`pow_f64`] and
/// [`sclerp`]: |r·r − 1| ≤ 10⁻⁹ and |r·d| ≤ 10⁻⁹ · max(1, |d|).
pub const UNIT_TOLERANCE: f64 = 1e-9;

/// Whether `q` is a unit dual quaternion within [`UNIT_TOLERANCE`] (and finite).
pub fn is_unit_f64(q: &DualQuaternion<f64>) -> bool {
    let finite = q.coefficient_refs().iter().all(|c| c.is_finite());
    let rr = q.real.dot(&q.real);
    let rd = q.real.dot(&q.dual);
    let dd = q.dual.dot(&q.dual).sqrt();
    finite && (rr - 1.0).abs() <= UNIT_TOLERANCE && rd.abs() <= UNIT_TOLERANCE * dd.max(1.0)
}

fn check_unit(q: &DualQuaternion<f64>) -> Result<()> {
    if is_unit_f64(q) {
        Ok(())
    } else {
        Err(Error::NotUnit {
            value: format!(
                "the f64 motion {} (within the tolerance {UNIT_TOLERANCE})",
                motion_text(q)
            ),
        })
    }
}

/// For an `f64` scalar, [`Error::NotUnit`] when `q` is not a unit within [`UNIT_TOLERANCE`] or
/// not finite (a NaN); for an exact scalar `Ok` (exact callers check r r̄ = 1 exactly).
pub(crate) fn require_unit_approx<T: Ring + ToF64>(q: &DualQuaternion<T>) -> Result<()> {
    if T::is_exact() {
        return Ok(());
    }
    check_unit(&DualQuaternion::from_coefficients(
        q.coefficient_refs().map(ToF64::to_f64),
    ))
}

/// The principal logarithm of the unit dual quaternion `q`: the pure dual quaternion
/// (θ/2) û + ε((h/2) û + (θ/2) m) of its screw, with θ ∈ [0, π].
///
/// q and −q (the same motion) have the same logarithm: it is taken of the one whose first
/// non-zero real coefficient is positive, as [`screw_params`](super::screw_params) does, so
/// `exp(log(q))` is that one of ±q. For θ = π (w = 0) the direction is the canonical one. The
/// identity's logarithm is 0, a translation's by t is ε t/2.
///
/// # Errors
/// [`Error::NotUnit`] when `q` is not a unit within [`UNIT_TOLERANCE`] or not finite.
///
/// # Examples
/// ```
/// use exactdq::geometry::{exp, log, translation};
/// let t = translation([2.0, 0.0, -4.0]);
/// let x = log(&t)?;
/// assert_eq!(x.dual.vector(), [1.0, 0.0, -2.0]); // ε t/2
/// assert_eq!(exp(&x), t);
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn log(q: &DualQuaternion<f64>) -> Result<DualQuaternion<f64>> {
    check_unit(q)?;
    Ok(log_of(&canonical(q)))
}

/// The logarithm of the unit `q` itself (θ/2 ∈ [0, π], not reduced to ±q): the branch whose
/// exponential is `q`, for every q but −1 + εd (there θ/2 = π and the axis is undetermined:
/// this gives 0 rotation, and [`pow_f64`] refuses it).
fn log_of(q: &DualQuaternion<f64>) -> DualQuaternion<f64> {
    let v = q.real.vector();
    let s = norm(&v);
    let half = s.atan2(q.real.w); // θ/2 ∈ [0, π/2] for a canonical q, [0, π] for any
    let k = if s > 0.0 { half / s } else { 1.0 }; // 1 / sinc(θ/2)
    let a = v.map(|c| c * k);
    // d_w = −(a·b) sinc|a| and d⃗ = sinc|a| b + (a·b) K(|a|) a
    let ab = -q.dual.w * k;
    let kk = cos_minus_sinc_over_square(half);
    let d = q.dual.vector();
    let b: [f64; 3] = std::array::from_fn(|i| (d[i] - ab * kk * a[i]) * k);
    DualQuaternion::new(
        Quaternion::from_parts(0.0, a),
        Quaternion::from_parts(0.0, b),
    )
}

/// The exponential of the dual quaternion `x` (any, not only pure): for x = σ + ετ + a + εb
/// (σ, τ the scalar parts, a, b the vector parts), exp x = e^σ (1 + ετ) · exp(a + εb), and for
/// the pure part, with n = |a|,
/// exp(a + εb) = cos n + sinc(n) a + ε(−(a·b) sinc(n) + sinc(n) b + (a·b) (cos n − sinc n)/n² a).
/// Near n = 0 the quotients are their series, so exp(εb) = 1 + εb exactly.
///
/// For a pure `x` with |a| < π/2, `log(exp(x))` is `x` (up to rounding).
///
/// # Examples
/// A quarter turn about z, through the origin:
/// ```
/// use exactdq::geometry::exp;
/// use exactdq::{DualQuaternion, Quaternion};
/// let half_angle = std::f64::consts::FRAC_PI_4;
/// let x = DualQuaternion::from_real(Quaternion::new(0.0, 0.0, 0.0, half_angle));
/// let q = exp(&x);
/// assert!((q.real.w - half_angle.cos()).abs() < 1e-16);
/// assert!((q.real.z - half_angle.sin()).abs() < 1e-16);
/// ```
pub fn exp(x: &DualQuaternion<f64>) -> DualQuaternion<f64> {
    let (a, b) = (x.real.vector(), x.dual.vector());
    let n = norm(&a);
    let (c, sc, kk) = (n.cos(), sinc(n), cos_minus_sinc_over_square(n));
    let ab = dot(&a, &b);
    let real = Quaternion::from_parts(c, a.map(|ai| sc * ai));
    let dual = Quaternion::from_parts(
        -ab * sc,
        std::array::from_fn(|i| sc * b[i] + ab * kk * a[i]),
    );
    let (sigma, tau) = (x.real.w, x.dual.w);
    if sigma == 0.0 && tau == 0.0 {
        return DualQuaternion::new(real, dual);
    }
    // e^σ (1 + ετ) (r + εd) = e^σ (r + ε(d + τ r))
    let scale = sigma.exp();
    let dual = &dual + &real.scale(&tau);
    DualQuaternion::new(real.scale(&scale), dual.scale(&scale))
}

/// The power qᵗ = exp(t log q) of the unit dual quaternion `q` for a real `t`: the screw of q
/// with t·θ and t·h, of `q` itself (not of −q: θ ∈ [0, 2π], sin(θ/2) ≥ 0, as the exact
/// [`pow_rational`](super::pow_rational) takes it).
///
/// `pow_f64(q, 0.0)` is the identity exactly and `pow_f64(q, 1.0)` is q, up to rounding. A
/// non-finite `t` gives non-finite coefficients.
///
/// # Errors
/// As [`log`]; [`Error::NoExactPower`] when the real part of `q` is −1 (a full turn about an
/// axis `q` does not determine) and `t` is not an integer.
///
/// # Examples
/// ```
/// use exactdq::geometry::{pow_f64, rotation, Angle};
/// use exactdq::DualQuaternion;
/// let q = rotation([0.0, 0.0, 1.0], Angle::pi_fraction(2, 3)?)?;
/// let root = pow_f64(&q, 0.5)?;
/// let expect = rotation([0.0, 0.0, 1.0], Angle::pi_fraction(1, 3)?)?;
/// assert!(root.coefficients().iter().zip(expect.coefficients()).all(|(a, b)| (a - b).abs() < 1e-15));
/// assert_eq!(pow_f64(&q, 0.0)?, DualQuaternion::identity());
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn pow_f64(q: &DualQuaternion<f64>, t: f64) -> Result<DualQuaternion<f64>> {
    check_unit(q)?;
    let v = q.real.vector();
    if v == [0.0; 3] && q.real.w < 0.0 {
        // −1 + εd = −(1 − εd): (−1)ⁿ (1 − ε n d) for an integer n, otherwise no one power
        if t.fract() == 0.0 && t.is_finite() {
            let sign = if (t / 2.0).fract() == 0.0 { 1.0 } else { -1.0 };
            let d = q.dual.vector().map(|c| -sign * c * t);
            return Ok(DualQuaternion::new(
                Quaternion::from_parts(sign, [0.0; 3]),
                Quaternion::from_parts(0.0, d),
            ));
        }
        return Err(Error::NoExactPower {
            motion: motion_text(q),
            exponent: t.to_string(),
            reason: "the real part of q is −1, a full turn about an axis that q does not \
                     determine, and for a t that is not an integer qᵗ depends on that axis"
                .into(),
        });
    }
    Ok(exp(&log_of(q).scale(&t)))
}

/// The screw-linear interpolation from `a` (t = 0) to `b` (t = 1): a · (a⁻¹ b)ᵗ, the motion
/// that moves along the screw from a to b at constant speed in angle and displacement.
///
/// - **Shortest path.** When a⁻¹ b is not canonical (its first non-zero real coefficient is
///   negative; for unit inputs, when the real parts have a negative dot product) b is replaced
///   by −b, the same motion, so `sclerp(a, -b, t) == sclerp(a, b, t)`.
/// - **Endpoints.** `sclerp(a, b, 0.0)` is `a` and `sclerp(a, b, 1.0)` is `b` (or `−b`, by the
///   rule above), exactly.
/// - **Equal rotations** (a⁻¹ b a translation): the translation is interpolated linearly.
///   **Half turns** apart (a⁻¹ b with w = 0): the screw with the canonical direction (nalgebra
///   returns `None` or panics here). Nothing panics; t outside [0, 1] extrapolates.
///
/// # Errors
/// [`Error::NotUnit`] when `a` or `b` is not a unit within [`UNIT_TOLERANCE`].
///
/// # Examples
/// Halfway from the identity to a quarter turn about z with the displacement 2 along it:
/// ```
/// use exactdq::geometry::{sclerp, screw, Angle};
/// use exactdq::DualQuaternion;
/// let s = |phi, h| screw([0.0, 0.0, 1.0], phi, h, [1.0, 0.0, 0.0]);
/// let mid = sclerp(&DualQuaternion::identity(), &s(Angle::pi_fraction(1, 2)?, 2.0)?, 0.5)?;
/// let expect = s(Angle::pi_fraction(1, 4)?, 1.0)?;
/// assert!(mid.coefficients().iter().zip(expect.coefficients()).all(|(a, b)| (a - b).abs() < 1e-15));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn sclerp(
    a: &DualQuaternion<f64>,
    b: &DualQuaternion<f64>,
    t: f64,
) -> Result<DualQuaternion<f64>> {
    check_unit(a)?;
    check_unit(b)?;
    let difference = &a.conjugate_quaternion() * b;
    let canonical_difference = canonical(&difference);
    let flipped = canonical_difference != difference;
    if t == 0.0 {
        return Ok(a.clone());
    }
    if t == 1.0 {
        return Ok(if flipped { -b } else { b.clone() });
    }
    Ok(a * &exp(&log(&canonical_difference)?.scale(&t)))
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: &[f64; 3]) -> f64 {
    a[0].hypot(a[1]).hypot(a[2])
}

/// sin(x)/x, 1 at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// (cos x − sinc x)/x², −1/3 at 0: the series Σ_{n≥1} (−1)ⁿ 2n/(2n+1)! x^{2n−2} below 1/2,
/// where the quotient would cancel.
fn cos_minus_sinc_over_square(x: f64) -> f64 {
    if x.abs() >= 0.5 {
        return (x.cos() - x.sin() / x) / (x * x);
    }
    let x2 = x * x;
    let mut sum = 0.0;
    let mut power = 1.0; // x^{2n−2}
    let mut factorial = 6.0; // (2n+1)!
    for n in 1..=10u32 {
        let n = f64::from(n);
        let sign = if n % 2.0 == 1.0 { -1.0 } else { 1.0 };
        sum += sign * 2.0 * n / factorial * power;
        power *= x2;
        factorial *= (2.0 * n + 2.0) * (2.0 * n + 3.0);
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Angle, first_then, rotation, screw, translation};

    fn close(a: &DualQuaternion<f64>, b: &DualQuaternion<f64>, tol: f64) -> bool {
        a.coefficients()
            .iter()
            .zip(b.coefficients())
            .all(|(x, y)| (x - y).abs() <= tol)
    }

    fn same_motion(a: &DualQuaternion<f64>, b: &DualQuaternion<f64>, tol: f64) -> bool {
        close(a, b, tol) || close(a, &-b, tol)
    }

    #[test]
    fn the_series_agree_with_the_closed_forms() {
        for x in [0.49, 0.3, 0.1, 1e-3] {
            let direct = (f64::cos(x) - f64::sin(x) / x) / (x * x);
            let tol = if x > 0.2 { 1e-14 } else { 1e-9 };
            assert!((cos_minus_sinc_over_square(x) - direct).abs() < tol, "{x}");
        }
        assert_eq!(cos_minus_sinc_over_square(0.0), -1.0 / 3.0);
        // continuous across the switch: the slope there is about x/15
        assert!(
            (cos_minus_sinc_over_square(0.5) - cos_minus_sinc_over_square(0.4999999)).abs() < 1e-8
        );
        assert_eq!(sinc(0.0), 1.0);
    }

    #[test]
    fn log_inverts_exp() {
        let s = screw(
            [1.0, -2.0, 0.5],
            Angle::pi_fraction(5, 7).unwrap(),
            1.75,
            [0.3, 1.0, -2.0],
        )
        .unwrap();
        let x = log(&s).unwrap();
        assert!(close(&exp(&x), &s, 1e-14));
        // θ/2 = 5π/14 and h/2 = 0.875 along û
        let a = x.real.vector();
        assert!((norm(&a) - 5.0 * std::f64::consts::PI / 14.0).abs() < 1e-14);
        assert!((dot(&a, &x.dual.vector()) / norm(&a) - 0.875).abs() < 1e-14);
        // log(−q) = log(q); half turns and tiny angles
        assert_eq!(log(&-&s).unwrap(), x);
        let half_turn = rotation([0.0, -1.0, 0.0], Angle::pi_fraction(1, 1).unwrap()).unwrap();
        let y = log(&half_turn).unwrap();
        assert!((y.real.y - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let tiny = first_then(
            &rotation(
                [0.0, 1.0, 0.0],
                Angle::pi_fraction(1, 1_000_000_000).unwrap(),
            )
            .unwrap(),
            &translation([1.0, 2.0, 3.0]),
        );
        assert!(close(&exp(&log(&tiny).unwrap()), &tiny, 1e-15));
        assert!(log(&DualQuaternion::identity().scale(&2.0)).is_err());
        assert!(log(&DualQuaternion::from_coefficients([f64::NAN; 8])).is_err());
    }

    #[test]
    fn exp_of_scalars_and_pure_translations() {
        let x = DualQuaternion::new(
            Quaternion::new(1.0, 0.0, 0.0, 0.0),
            Quaternion::new(2.0, 0.0, 0.0, 0.0),
        );
        let e = exp(&x);
        assert!(
            (e.real.w - 1f64.exp()).abs() < 1e-15 && (e.dual.w - 2.0 * 1f64.exp()).abs() < 1e-15
        );
        let t = DualQuaternion::from_dual(Quaternion::new(0.0, 1.0, 2.0, 3.0));
        assert_eq!(exp(&t), translation([2.0, 4.0, 6.0]));
    }

    #[test]
    fn sclerp_edge_cases() {
        let a = screw([0.0, 1.0, 1.0], Angle::degrees(40), 1.0, [1.0, 0.0, 0.0]).unwrap();
        let b = screw([1.0, 0.0, 1.0], Angle::degrees(170), -3.0, [0.0, 2.0, 0.0]).unwrap();
        assert_eq!(sclerp(&a, &b, 0.0).unwrap(), a);
        assert_eq!(sclerp(&a, &b, 1.0).unwrap(), b);
        assert_eq!(sclerp(&a, &-&b, 1.0).unwrap(), b);
        assert!(same_motion(
            &sclerp(&a, &b, 1.0 - 1e-12).unwrap(),
            &b,
            1e-10
        ));
        assert_eq!(sclerp(&a, &-&b, 0.3).unwrap(), sclerp(&a, &b, 0.3).unwrap());
        // equal rotations: the translation is interpolated linearly
        let r = rotation([1.0, 1.0, 0.0], Angle::degrees(30)).unwrap();
        let (t0, t1) = (translation([0.0, 0.0, 0.0]), translation([2.0, 4.0, -6.0]));
        let mid = sclerp(&first_then(&r, &t0), &first_then(&r, &t1), 0.25).unwrap();
        assert!(close(
            &mid,
            &first_then(&r, &translation([0.5, 1.0, -1.5])),
            1e-15
        ));
        assert_eq!(sclerp(&a, &a, 0.5).unwrap(), a);
        // a half turn apart: no panic, the midpoint is a quarter turn
        let id = DualQuaternion::identity();
        let half_turn = rotation([0.0, 0.0, 1.0], Angle::pi_fraction(1, 1).unwrap()).unwrap();
        let quarter = rotation([0.0, 0.0, 1.0], Angle::pi_fraction(1, 2).unwrap()).unwrap();
        assert!(close(
            &sclerp(&id, &half_turn, 0.5).unwrap(),
            &quarter,
            1e-15
        ));
        assert!(sclerp(&id, &id.scale(&1.1), 0.5).is_err());
    }
}

//! The paper's Example 1 (Kureš, *A very quick introduction to moving in space using dual
//! quaternions*) as one generic computation.
//!
//! The point X = (4, 2, 2) is rotated about the unit axis u = (1/3, 2/3, 2/3) through the
//! origin by φ = π/3, then translated by v = (−3, −2, −1). [`example_1`] computes every quantity
//! the paper prints, in the paper's order, over any scalar that has the needed cosines: exactly
//! in ℚ(√3), approximately in `f64` — the same code for both.
//!
//! The paper calls α̂_t "the conjugate of the second kind" but prints 1 − 3/2 εi − εj − 1/2 εk,
//! which is the *combined* conjugate r̄ − εd̄ of α_t (equal to α_t itself for a translation), not
//! the dual-number conjugate r − εd. [`PaperExample::alpha_t_hat`] follows the printed value and
//! says which conjugate it is.

use crate::algebra::DualQuaternion;
use crate::error::Result;
use crate::geometry::{Angle, Vector3, point, point_coords, rotation, transform, translation};
use crate::scalar::{Rational, Sqrt, Trig, rational};

/// Every quantity of Example 1, named as the paper names it.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperExample<T> {
    /// ξ = 1 + 4εi + 2εj + 2εk, the point X = (4, 2, 2).
    pub xi: DualQuaternion<T>,
    /// α_r, the rotation by π/3 about (1/3, 2/3, 2/3).
    pub alpha_r: DualQuaternion<T>,
    /// ᾱ_r, its conjugate of the first kind (r̄ + εd̄).
    pub alpha_r_bar: DualQuaternion<T>,
    /// α_t, the translation by (−3, −2, −1).
    pub alpha_t: DualQuaternion<T>,
    /// α̂_t as the paper prints it: the **combined** (third-kind) conjugate r̄ − εd̄ of α_t, which
    /// the paper labels "second kind".
    pub alpha_t_hat: DualQuaternion<T>,
    /// α = α_t · α_r, rotation followed by translation.
    pub alpha: DualQuaternion<T>,
    /// α̃ = α̃_r · α̂_t, the combined conjugate of α.
    pub alpha_tilde: DualQuaternion<T>,
    /// ξ̃ = α ξ α̃, the moved point as a dual quaternion.
    pub xi_tilde: DualQuaternion<T>,
    /// X̃, the moved point: (−1/3, 1/3 + √3, 4/3 − √3).
    pub x_tilde: Vector3<T>,
}

/// The paper's data: the point X, the axis u, the angle φ and the translation v.
pub fn example_1_data() -> (
    Vector3<Rational>,
    Vector3<Rational>,
    Angle,
    Vector3<Rational>,
) {
    (
        [rational(4, 1), rational(2, 1), rational(2, 1)],
        [rational(1, 3), rational(2, 3), rational(2, 3)],
        Angle::degrees(60),
        [rational(-3, 1), rational(-2, 1), rational(-1, 1)],
    )
}

/// Computes Example 1 over the scalar `T`.
///
/// # Errors
/// The field's error when cos(π/6) or sin(π/6) is not in it (for example over [`Rational`]:
/// "cos(π/6) is not in ℚ; it needs √3").
///
/// # Examples
/// The paper's result, exactly, and the same function in `f64`:
/// ```
/// use exactdq::paper::example_1;
/// use exactdq::check::cross_check;
/// use exactdq::{Q3, rational};
/// let exact = example_1::<Q3>()?;
/// assert_eq!(
///     exact.x_tilde,
///     [
///         Q3::from(rational(-1, 3)),
///         Q3::new(rational(1, 3), rational(1, 1)),  // 1/3 + √3
///         Q3::new(rational(4, 3), rational(-1, 1)), // 4/3 − √3
///     ]
/// );
/// let float = example_1::<f64>()?;
/// assert!(cross_check(&exact.x_tilde, &float.x_tilde).agrees_within(1e-12));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn example_1<T: Trig + Sqrt>() -> Result<PaperExample<T>> {
    let (x, u, phi, v) = example_1_data();
    let lift = |c: Vector3<Rational>| c.map(|r| T::from_rational(&r));
    let xi = point(lift(x));
    let alpha_r = rotation(lift(u), phi)?;
    let alpha_r_bar = alpha_r.conjugate_quaternion();
    let alpha_t = translation(lift(v));
    let alpha_t_hat = alpha_t.conjugate_combined();
    let alpha = &alpha_t * &alpha_r;
    let alpha_tilde = &alpha_r.conjugate_combined() * &alpha_t_hat;
    let xi_tilde = transform(&alpha, &xi);
    let x_tilde = point_coords(&xi_tilde);
    Ok(PaperExample {
        xi,
        alpha_r,
        alpha_r_bar,
        alpha_t,
        alpha_t_hat,
        alpha,
        alpha_tilde,
        xi_tilde,
        x_tilde,
    })
}

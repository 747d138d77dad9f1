//! Translations, composition, rotation about an axis through a point, and moving points.

use super::{Angle, Vector3, check_all, rotation};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::scalar::{Field, Ring, Sqrt, Trig};

/// The translation by `v`: α_t = 1 + ε(v₁/2 i + v₂/2 j + v₃/2 k).
///
/// # Examples
/// ```
/// use exactdq::geometry::translation;
/// use exactdq::{rational, Rational};
/// let a_t = translation([rational(-3, 1), rational(-2, 1), rational(-1, 1)]);
/// assert_eq!(a_t.dual.vector(), [rational(-3, 2), rational(-1, 1), rational(-1, 2)]);
/// ```
pub fn translation<T: Field>(v: Vector3<T>) -> DualQuaternion<T> {
    let [x, y, z] = v;
    // all eight coefficients share one denominator, so products with it take the fast path
    DualQuaternion::new(
        Quaternion::one(),
        Quaternion::new(T::zero(), x.half(), y.half(), z.half()),
    )
    .normalized()
}

/// "First `first`, then `then`": the product `then · first` (later motions multiply on the
/// left, so the paper's "rotate, then translate" is `compose(α_r, α_t) = α_t · α_r`).
pub fn compose<T: Ring>(first: &DualQuaternion<T>, then: &DualQuaternion<T>) -> DualQuaternion<T> {
    then * first
}

/// The rotation by `angle` about the axis `u` through the point `p` (the paper's Remark 3):
/// translate(p) · rotate(u, angle) · translate(−p).
///
/// # Errors
/// As [`rotation`].
///
/// # Examples
/// A half turn about the vertical line through (1, 0, 0) takes the origin to (2, 0, 0):
/// ```
/// use exactdq::geometry::{rotation_about, transform_point, Angle};
/// use exactdq::{rational, Rational};
/// let z = |n| rational(n, 1);
/// let m = rotation_about([z(0), z(0), z(1)], Angle::pi_fraction(1, 1)?, [z(1), z(0), z(0)])?;
/// assert_eq!(transform_point(&m, [z(0), z(0), z(0)])?, [z(2), z(0), z(0)]);
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn rotation_about<T: Trig + Sqrt>(
    u: Vector3<T>,
    angle: Angle,
    p: Vector3<T>,
) -> Result<DualQuaternion<T>> {
    let r = rotation(u, angle)?;
    let back = translation(p.clone().map(|c| -c));
    let there = translation(p);
    let m = &(&there * &r) * &back;
    check_all(m.coefficient_refs())?;
    Ok(m)
}

/// The sandwich α ξ α̃ with the combined (third-kind) conjugate α̃ = r̄ − εd̄: for a unit α and
/// a point ξ it is the moved point.
pub fn transform<T: Ring>(alpha: &DualQuaternion<T>, xi: &DualQuaternion<T>) -> DualQuaternion<T> {
    &(alpha * xi) * &alpha.conjugate_combined()
}

/// The image of the point `p` under the unit dual quaternion `alpha = r + εd`.
///
/// It equals the point read back from the sandwich α ξ α̃ ([`transform`]), computed without
/// forming the two dual quaternion products: for a unit α,
/// α ξ α̃ = 1 + ε(r p r̄ + 2·vec(d r̄)), and
/// r p r̄ = (w² − |u|²) p + 2 (u·p) u + 2w (u × p) for r = w + u.
///
/// # Errors
/// [`Error::NotUnit`] when, for an exact scalar, `alpha` is not a unit dual quaternion (then
/// α ξ α̃ is not a point and the read-back would be meaningless). For `f64` no check is made.
///
/// # Examples
/// ```
/// use exactdq::geometry::{transform_point, translation};
/// use exactdq::{rational, Rational};
/// let t = translation([rational(1, 1), rational(0, 1), rational(-1, 2)]);
/// let p = transform_point(&t, [rational(4, 1), rational(2, 1), rational(2, 1)])?;
/// assert_eq!(p, [rational(5, 1), rational(2, 1), rational(3, 2)]);
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn transform_point<T: Ring>(alpha: &DualQuaternion<T>, p: Vector3<T>) -> Result<Vector3<T>> {
    check_all(alpha.coefficient_refs())?;
    check_all(&p)?;
    if T::is_exact() && !alpha.is_unit() {
        return Err(Error::NotUnit {
            value: format!(
                "the motion ({})",
                alpha.coefficient_refs().map(|c| c.describe()).join(", ")
            ),
        });
    }
    let m = T::mul_ref;
    let (r, d) = (&alpha.real, &alpha.dual);
    let (w, u) = (&r.w, [&r.x, &r.y, &r.z]);
    let dv = [&d.x, &d.y, &d.z];
    let cross = |a: [&T; 3], b: [&T; 3]| -> [T; 3] {
        [
            m(a[1], b[2]) - m(a[2], b[1]),
            m(a[2], b[0]) - m(a[0], b[2]),
            m(a[0], b[1]) - m(a[1], b[0]),
        ]
    };
    // r p r̄ = (w² − |u|²) p + 2 (u·p) u + 2w (u × p)
    let s = m(w, w) - m(u[0], u[0]) - m(u[1], u[1]) - m(u[2], u[2]);
    let up = (m(u[0], &p[0]) + m(u[1], &p[1]) + m(u[2], &p[2])).double();
    let w2 = w.double();
    let up_cross = cross(u, [&p[0], &p[1], &p[2]]);
    // vec(d r̄) = w·d⃗ − d_w·u − d⃗ × u, and the translation is twice that
    let du_cross = cross(dv, u);
    let mut out: Vector3<T> = std::array::from_fn(|i| {
        let t = m(w, dv[i]) - m(&d.w, u[i]) - &du_cross[i];
        m(&s, &p[i]) + m(&up, u[i]) + m(&w2, &up_cross[i]) + t.double()
    });
    T::normalize_many(&mut out);
    check_all(&out)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{point, point_coords};
    use crate::scalar::{Q3, rational};

    #[test]
    fn transform_point_equals_the_sandwich() {
        let q = |n, d| Q3::from(rational(n, d));
        let axis = [q(2, 7), q(-3, 7), q(6, 7)];
        let r = rotation(axis, Angle::pi_fraction(5, 3).unwrap()).unwrap();
        let t = translation([q(1, 2), q(-5, 1), q(3, 1)]);
        let m = &(&t * &r)
            * &rotation_about(
                [q(0, 1), q(1, 1), q(0, 1)],
                Angle::degrees(120),
                [q(1, 1), q(2, 1), q(3, 1)],
            )
            .unwrap();
        let p = [q(4, 1), q(-2, 3), q(7, 5)];
        let fast = transform_point(&m, p.clone()).unwrap();
        let sandwich = transform(&m, &point(p));
        assert!(super::super::is_point(&sandwich));
        assert_eq!(fast, point_coords(&sandwich));
    }
}

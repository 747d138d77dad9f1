//! Planes n · x = offset, moved by a motion exactly.

use super::matrix::rotation_and_translation;
use super::vec3::{dot, mat_vec, normalized};
use super::{check_all, names, vector_text};
use crate::algebra::DualQuaternion;
use crate::error::Result;
use crate::formula::{Accent, Formula};
use crate::scalar::{Ring, ToF64};
use crate::shape::plane::require_normal;
use crate::trace::{Names, NoTrace, Operation, Step, Trace, Value};

pub use crate::shape::Plane;

/// The plane `plane` moved by the unit dual quaternion `alpha` (rotation R, translation t):
/// n' = R n and offset' = offset + n' · t, exactly, so a point on the plane moves to a point on
/// the moved plane.
///
/// # Errors
/// [`Error::NotUnit`](crate::Error::NotUnit) when, for an exact scalar, `alpha` is not a unit (as
/// [`to_matrix`](super::to_matrix)); [`Error::Degenerate`](crate::Error::Degenerate) for a zero normal.
///
/// # Examples
/// ```
/// use exactdq::geometry::{transform_plane, translation, Plane};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let floor = Plane::new([z(0), z(0), z(1)], z(0))?; // z = 0
/// let up = translation([z(5), z(0), z(2)]);
/// assert_eq!(transform_plane(&up, &floor)?, Plane::new([z(0), z(0), z(1)], z(2))?);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn transform_plane<T: Ring + ToF64>(
    alpha: &DualQuaternion<T>,
    plane: &Plane<T>,
) -> Result<Plane<T>> {
    transform_plane_with(alpha, plane, &names::TRANSFORM_PLANE, &mut NoTrace)
}

/// [`transform_plane`], recording the moved plane `Π̃ = α · Π · α̃ = (n', offset')` (`names`:
/// Π̃ from `[α, Π]`): the plane as the dual quaternion Π = n − ε·offset moves by the same
/// sandwich as a point, with the combined conjugate α̃.
///
/// # Errors
/// As [`transform_plane`].
pub fn transform_plane_with<T: Ring + ToF64>(
    alpha: &DualQuaternion<T>,
    plane: &Plane<T>,
    names: &Names<2>,
    trace: &mut impl Trace<T>,
) -> Result<Plane<T>> {
    plane.offset.check()?;
    require_normal(&plane.normal, || {
        format!(
            "the plane with normal {} and offset {}",
            vector_text(&plane.normal),
            plane.offset.describe()
        )
    })?;
    let (r, t) = rotation_and_translation(alpha)?;
    let normal = normalized(mat_vec(&r, &plane.normal));
    let offset = plane.offset.clone() + &dot(&normal, &t);
    check_all(normal.iter().chain([&offset]))?;
    let out = Plane { normal, offset };
    trace.step(|| {
        let [l_alpha, l_plane] = &names.inputs;
        let rule = Formula::dot([
            l_alpha.formula(),
            l_plane.formula(),
            l_alpha.with_accent(Accent::Tilde).formula(),
        ]);
        Step::new(
            names.out.clone(),
            Operation::TransformPlane,
            Value::Plane(out.clone()),
        )
        .with_rule(rule)
        .with_inputs(names.inputs.clone())
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;
    use crate::geometry::Vector3;
    use crate::geometry::{rotation_cos_sin_half, transform_point, translation};
    use crate::scalar::{Rational, rational};

    fn v(c: [i64; 3]) -> Vector3<Rational> {
        c.map(|n| rational(n, 1))
    }

    #[test]
    fn points_on_the_plane_stay_on_it() {
        let turn = rotation_cos_sin_half(v([1, 2, 2]), rational(5, 13), rational(12, 13)).unwrap();
        let m = &translation(v([3, -1, 4])) * &turn;
        let plane = Plane::through(v([1, 1, 1]), v([2, -3, 1])).unwrap();
        let moved = transform_plane(&m, &plane).unwrap();
        // three points of the plane: 2x − 3y + z = 0
        for p in [v([1, 1, 1]), v([3, 2, 0]), v([0, 1, 3])] {
            assert!(plane.contains(&p));
            assert!(moved.contains(&transform_point(&m, p).unwrap()));
        }
        assert!(!moved.contains(&transform_point(&m, v([1, 1, 2])).unwrap()));
        let scaled = Plane::new(
            plane.normal.clone().map(|c| c * rational(-2, 1)),
            rational(0, 1),
        );
        assert!(plane.is_same_plane(&scaled.unwrap()));
        assert!(!plane.is_same_plane(&Plane::new(plane.normal.clone(), rational(1, 1)).unwrap()));
    }

    #[test]
    fn the_rule_is_the_sandwich_of_n_minus_eps_offset() {
        // the rule the derivation shows, α · (n − ε·offset) · α̃, gives the plane computed
        let turn = rotation_cos_sin_half(v([2, -1, 2]), rational(3, 5), rational(4, 5)).unwrap();
        let m = &translation(v([3, -1, 4])) * &turn;
        let plane = Plane::new(v([1, -2, 2]), rational(7, 1)).unwrap();
        let as_dq = |p: &Plane<Rational>| {
            let [x, y, z] = p.normal.clone();
            DualQuaternion::new(
                crate::algebra::Quaternion::new(rational(0, 1), x, y, z),
                crate::algebra::Quaternion::from_scalar(-p.offset.clone()),
            )
        };
        let sandwich = &(&m * &as_dq(&plane)) * &m.conjugate_combined();
        let mut d = crate::trace::Derivation::new();
        let moved = transform_plane_with(&m, &plane, &names::TRANSFORM_PLANE, &mut d).unwrap();
        assert_eq!(sandwich, as_dq(&moved));
        let text = d.to_text(&crate::render::RenderOptions::default());
        assert!(text.starts_with("Π̃ = α·Π·α̃ = (("), "{text}");
    }

    #[test]
    fn f64_motions_must_be_units() {
        let plane = Plane::new([0.0, 0.0, 1.0], 1.0).unwrap();
        let two = DualQuaternion::<f64>::identity().scale(&2.0);
        assert!(matches!(
            transform_plane(&two, &plane),
            Err(Error::NotUnit { .. })
        ));
        let mut nan = DualQuaternion::<f64>::identity();
        nan.dual.x = f64::NAN;
        assert!(matches!(
            transform_plane(&nan, &plane),
            Err(Error::NotUnit { .. })
        ));
        let near = DualQuaternion::<f64>::identity().scale(&(1.0 + 1e-12));
        assert!(transform_plane(&near, &plane).is_ok());
    }

    #[test]
    fn a_zero_normal_is_a_typed_error() {
        let e = Plane::through(v([1, 2, 3]), v([0, 0, 0])).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the plane through (1, 2, 3) with normal (0, 0, 0) has no normal: its normal is \
             the zero vector; give a non-zero normal"
        );
        let bad = Plane {
            normal: v([0, 0, 0]),
            offset: rational(1, 1),
        };
        let e = transform_plane(&translation(v([1, 0, 0])), &bad).unwrap_err();
        assert!(matches!(e, Error::Degenerate { .. }));
    }
}

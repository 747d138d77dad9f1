//! Plücker lines: a direction d and a moment m = p × d (p any point of the line), the dual
//! vector d + εm; moved by a motion exactly, the distance of a point to a line and the common
//! perpendicular of two lines.

use super::matrix::rotation_and_translation;
use super::vec3::{add, cross, dot, mat_vec, normalized, scale, sub};
use super::{Vector3, check_all, names};
use crate::algebra::DualQuaternion;
use crate::error::Result;
use crate::formula::{Accent, Formula};
use crate::scalar::{Field, Ring, Sqrt, ToF64};
use crate::shape::line::require_direction;
use crate::trace::{Names, NoTrace, Operation, Step, Trace, Value};

pub use crate::shape::Line;

/// The line `line` moved by the unit dual quaternion `alpha` (rotation R, translation t):
/// d' = R d and m' = R m + t × d', exactly. This equals the sandwich α (d + εm) ᾱ with the
/// quaternion conjugate ᾱ = r̄ + εd̄, so a point on the line moves to a point on the moved line.
///
/// # Errors
/// [`Error::NotUnit`](crate::Error::NotUnit) when, for an exact scalar, `alpha` is not a unit (as
/// [`to_matrix`](super::to_matrix)); [`Error::Degenerate`](crate::Error::Degenerate) for a zero direction.
///
/// # Examples
/// A half turn about z takes the line through (1, 0, 0) along y to the line through (−1, 0, 0)
/// along −y:
/// ```
/// use exactdq::geometry::{rotation, transform_line, Angle, Line};
/// use exactdq::Real;
/// let z = |n| Real::from(n);
/// let turn = rotation([z(0), z(0), z(1)], Angle::pi_fraction(1, 1)?)?;
/// let l = Line::through([z(1), z(0), z(0)], [z(0), z(1), z(0)])?;
/// let moved = transform_line(&turn, &l)?;
/// assert_eq!(moved, Line::through([z(-1), z(0), z(0)], [z(0), z(-1), z(0)])?);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn transform_line<T: Ring + ToF64>(
    alpha: &DualQuaternion<T>,
    line: &Line<T>,
) -> Result<Line<T>> {
    transform_line_with(alpha, line, &names::TRANSFORM_LINE, &mut NoTrace)
}

/// [`transform_line`], recording the moved line `L̃ = α · L · ᾱ = (d', m')` (`names`: L̃ from
/// `[α, L]`).
///
/// # Errors
/// As [`transform_line`].
pub fn transform_line_with<T: Ring + ToF64>(
    alpha: &DualQuaternion<T>,
    line: &Line<T>,
    names: &Names<2>,
    trace: &mut impl Trace<T>,
) -> Result<Line<T>> {
    require_direction(line)?;
    let (r, t) = rotation_and_translation(alpha)?;
    let direction = normalized(mat_vec(&r, &line.direction));
    let moment = normalized(add(&mat_vec(&r, &line.moment), &cross(&t, &direction)));
    check_all(direction.iter().chain(&moment))?;
    let out = Line { direction, moment };
    trace.step(|| {
        let [l_alpha, l_line] = &names.inputs;
        let rule = Formula::dot([
            l_alpha.formula(),
            l_line.formula(),
            l_alpha.with_accent(Accent::Bar).formula(),
        ]);
        Step::new(
            names.out.clone(),
            Operation::TransformLine,
            Value::Line(out.clone()),
        )
        .with_rule(rule)
        .with_inputs(names.inputs.clone())
    });
    Ok(out)
}

/// The squared distance of `point` to `line`, exactly: |p × d − m|² / |d|².
///
/// # Errors
/// [`Error::Degenerate`](crate::Error::Degenerate) when the direction is zero.
///
/// # Examples
/// ```
/// use exactdq::geometry::{distance_squared_to_line, Line};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let axis = Line::through([z(0), z(0), z(0)], [z(0), z(0), z(3)])?; // the z axis
/// assert_eq!(distance_squared_to_line(&[z(1), z(1), z(7)], &axis)?, z(2));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn distance_squared_to_line<T: Field>(point: &Vector3<T>, line: &Line<T>) -> Result<T> {
    require_direction(line)?;
    check_all(point)?;
    let v = sub(&cross(point, &line.direction), &line.moment);
    let out = dot(&v, &v).try_div(&dot(&line.direction, &line.direction))?;
    out.check()?;
    Ok(out)
}

/// The distance of `point` to `line`: the square root of [`distance_squared_to_line`].
///
/// # Errors
/// As [`distance_squared_to_line`]; the scalar's square-root error when the root is not in the
/// field (for [`Real`](crate::Real) it is always found or adjoined).
pub fn distance_to_line<T: Sqrt>(point: &Vector3<T>, line: &Line<T>) -> Result<T> {
    distance_squared_to_line(point, line)?.try_sqrt()
}

/// The common perpendicular of two lines: the nearest points of each ([`common_perpendicular`]).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct CommonPerpendicular<T> {
    /// The point of the first line nearest the second.
    pub foot_a: Vector3<T>,
    /// The point of the second line nearest the first.
    pub foot_b: Vector3<T>,
    /// The squared distance between the lines, |foot_b − foot_a|².
    pub distance_squared: T,
    /// Whether the lines are parallel (d_a × d_b = 0). Then every point of the first line has a
    /// nearest point on the second at the same distance; the feet are the first line's point
    /// nearest the origin and its foot on the second line.
    pub parallel: bool,
}

/// The common perpendicular of the lines `a` and `b`, exactly: the feet `foot_a` on `a` and
/// `foot_b` on `b` with `foot_b − foot_a` orthogonal to both directions, and the squared
/// distance between the lines.
///
/// For lines that are not parallel the feet are unique: with p_a, p_b the points nearest the
/// origin, c = d_a × d_b and w = p_b − p_a, `foot_a = p_a + ((w × d_b)·c / c·c) d_a`,
/// `foot_b = p_b + ((w × d_a)·c / c·c) d_b` and the squared distance is (w · c)² / c·c. Lines
/// that meet have distance 0 and one foot, their intersection. Parallel lines (c = 0 exactly;
/// for `f64` only when the cross product is exactly zero) are a documented result, not an
/// error: `parallel` is set and the feet are one pair of nearest points (see
/// [`CommonPerpendicular::parallel`]).
///
/// # Errors
/// [`Error::Degenerate`](crate::Error::Degenerate) when a direction is zero.
///
/// # Examples
/// The x axis and the line through (0, 0, 2) along y are 2 apart:
/// ```
/// use exactdq::geometry::{common_perpendicular, Line};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let a = Line::through([z(5), z(0), z(0)], [z(1), z(0), z(0)])?;
/// let b = Line::through([z(0), z(0), z(2)], [z(0), z(3), z(0)])?;
/// let c = common_perpendicular(&a, &b)?;
/// assert_eq!((c.foot_a, c.foot_b), ([z(0), z(0), z(0)], [z(0), z(0), z(2)]));
/// assert_eq!(c.distance_squared, z(4));
/// assert!(!c.parallel);
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn common_perpendicular<T: Field>(a: &Line<T>, b: &Line<T>) -> Result<CommonPerpendicular<T>> {
    let (pa, pb) = (a.point_nearest_origin()?, b.point_nearest_origin()?);
    let (da, db) = (&a.direction, &b.direction);
    let c = cross(da, db);
    let cc = dot(&c, &c);
    let w = sub(&pb, &pa);
    let out = if cc.is_zero() {
        // along b from its nearest point to the foot of p_a
        let s = dot(&w, db).try_div(&dot(db, db))?;
        let foot_b = normalized(sub(&pb, &scale(&s, db)));
        let gap = sub(&foot_b, &pa);
        CommonPerpendicular {
            distance_squared: dot(&gap, &gap),
            foot_a: pa,
            foot_b,
            parallel: true,
        }
    } else {
        let s = dot(&cross(&w, db), &c).try_div(&cc)?;
        let t = dot(&cross(&w, da), &c).try_div(&cc)?;
        let wc = dot(&w, &c);
        CommonPerpendicular {
            foot_a: normalized(add(&pa, &scale(&s, da))),
            foot_b: normalized(add(&pb, &scale(&t, db))),
            distance_squared: wc.mul_ref(&wc).try_div(&cc)?,
            parallel: false,
        }
    };
    check_all(
        out.foot_a
            .iter()
            .chain(&out.foot_b)
            .chain([&out.distance_squared]),
    )?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;
    use crate::scalar::{Rational, rational};
    use num_traits::Zero;

    fn v(c: [i64; 3]) -> Vector3<Rational> {
        c.map(|n| rational(n, 1))
    }

    #[test]
    fn the_feet_are_on_their_lines_and_the_gap_is_orthogonal() {
        let a = Line::through(v([1, 2, 3]), v([1, -1, 2])).unwrap();
        let b = Line::through(v([-4, 0, 5]), v([3, 1, 1])).unwrap();
        let c = common_perpendicular(&a, &b).unwrap();
        assert!(a.contains(&c.foot_a) && b.contains(&c.foot_b));
        let gap = sub(&c.foot_b, &c.foot_a);
        assert!(dot(&gap, &a.direction).is_zero() && dot(&gap, &b.direction).is_zero());
        assert_eq!(c.distance_squared, dot(&gap, &gap));
        // the reciprocal product: (d_a · m_b + d_b · m_a)² / |d_a × d_b|²
        let reciprocal = dot(&a.direction, &b.moment) + dot(&b.direction, &a.moment);
        let cc = cross(&a.direction, &b.direction);
        assert_eq!(
            c.distance_squared,
            reciprocal.clone() * reciprocal / dot(&cc, &cc)
        );
        assert!(!c.parallel);
    }

    #[test]
    fn parallel_and_meeting_lines() {
        let a = Line::through(v([0, 0, 0]), v([0, 0, 1])).unwrap();
        let b = Line::through(v([3, 4, 9]), v([0, 0, -2])).unwrap();
        let c = common_perpendicular(&a, &b).unwrap();
        assert!(c.parallel);
        assert_eq!(c.distance_squared, rational(25, 1));
        assert_eq!((c.foot_a, c.foot_b), (v([0, 0, 0]), v([3, 4, 0])));
        let meet = Line::through(v([0, 0, 7]), v([1, 1, 0])).unwrap();
        let c = common_perpendicular(&a, &meet).unwrap();
        assert_eq!(
            (c.foot_a.clone(), c.distance_squared),
            (v([0, 0, 7]), rational(0, 1))
        );
        assert_eq!(c.foot_a, c.foot_b);
        assert!(a.is_same_line(&Line::through(v([0, 0, 5]), v([0, 0, -3])).unwrap()));
        assert!(!a.is_same_line(&b));
    }

    #[test]
    fn degenerate_lines_are_typed_errors() {
        let bad = Line {
            direction: v([0, 0, 0]),
            moment: v([1, 0, 0]),
        };
        let good = Line::through(v([0, 0, 0]), v([1, 0, 0])).unwrap();
        for e in [
            common_perpendicular(&bad, &good).unwrap_err(),
            distance_squared_to_line(&v([1, 2, 3]), &bad).unwrap_err(),
            bad.point_nearest_origin().unwrap_err(),
            Line::new(v([0, 0, 0]), v([0, 0, 0])).unwrap_err(),
        ] {
            assert!(matches!(e, Error::Degenerate { .. }), "{e:?}");
            assert!(e.to_string().contains("give a non-zero direction"), "{e}");
        }
        let e = Line::through(v([1, 2, 3]), v([0, 0, 0])).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the line through (1, 2, 3) with direction (0, 0, 0) has no direction: its \
             direction is the zero vector; give a non-zero direction"
        );
    }
}

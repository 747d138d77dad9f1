//! Plücker lines: a direction d and a moment m = p × d (p any point of the line), the dual
//! vector d + εm. The data and its checks; the algorithms on lines (moving one, distances, the
//! common perpendicular) are in `geometry/line.rs`.

use super::vec3::{cross, dot, is_zero, normalized, scale};
use super::{Vector3, check_all, vector_text};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::scalar::{Field, Ring};

/// A line in Plücker coordinates: its `direction` d and its `moment` m = p × d for any point
/// p on it (the same for every such p), with d ≠ 0 and d · m = 0.
///
/// The coordinates are kept as given: a line is **not** scaled to a unit direction (that would
/// need a square root), so `(2d, 2m)` is the same line as `(d, m)` but a different value;
/// [`Line::is_same_line`] compares lines. Read as the dual vector d + εm (the pure dual
/// quaternion [`Line::to_dual_quaternion`]), a unit motion α moves it to α (d + εm) ᾱ.
///
/// # Examples
/// ```
/// use exactdq::geometry::Line;
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// // the line through (1, 0, 0) along z
/// let l = Line::through([z(1), z(0), z(0)], [z(0), z(0), z(1)])?;
/// assert_eq!(l.moment, [z(0), z(-1), z(0)]); // (1, 0, 0) × (0, 0, 1)
/// assert!(l.contains(&[z(1), z(0), z(5)]));
/// assert!(Line::through([z(1), z(0), z(0)], [z(0), z(0), z(0)]).is_err());
/// # Ok::<(), exactdq::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Line<T> {
    /// The direction d (not necessarily a unit vector).
    pub direction: Vector3<T>,
    /// The moment m = p × d, for any point p of the line.
    pub moment: Vector3<T>,
}

/// [`Error::Degenerate`] for a line whose direction is zero.
fn zero_direction(what: String) -> Error {
    Error::Degenerate {
        what,
        reason: "has no direction: its direction is the zero vector; give a non-zero direction"
            .to_owned(),
    }
}

/// `Ok` when the direction of `line` is not zero (and every coefficient usable).
pub(crate) fn require_direction<T: Ring>(line: &Line<T>) -> Result<()> {
    check_all(line.direction.iter().chain(&line.moment))?;
    if is_zero(&line.direction) {
        return Err(zero_direction(format!(
            "the line with direction {} and moment {}",
            vector_text(&line.direction),
            vector_text(&line.moment)
        )));
    }
    Ok(())
}

impl<T: Ring> Line<T> {
    /// The line with the given Plücker coordinates.
    ///
    /// # Errors
    /// [`Error::Degenerate`] when the direction is zero, or when, for an exact scalar, the
    /// moment is not orthogonal to the direction (d · m ≠ 0: no line has these coordinates).
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::Line;
    /// use exactdq::rational;
    /// let z = |n| rational(n, 1);
    /// assert!(Line::new([z(0), z(0), z(1)], [z(0), z(-1), z(0)]).is_ok());
    /// let e = Line::new([z(0), z(0), z(1)], [z(0), z(0), z(1)]).unwrap_err();
    /// assert!(e.to_string().contains("d·m = 1, not 0"));
    /// ```
    pub fn new(direction: Vector3<T>, moment: Vector3<T>) -> Result<Line<T>> {
        let line = Line { direction, moment };
        require_direction(&line)?;
        let dm = dot(&line.direction, &line.moment);
        if T::is_exact() && !dm.is_zero() {
            return Err(Error::Degenerate {
                what: format!(
                    "the line with direction {} and moment {}",
                    vector_text(&line.direction),
                    vector_text(&line.moment)
                ),
                reason: format!(
                    "is not a line: its moment is not orthogonal to its direction (d·m = {}, \
                     not 0); make it with Line::through(point, direction), which sets m = p × d",
                    dm.describe()
                ),
            });
        }
        Ok(line)
    }

    /// The line through `point` with the direction `direction`: m = point × direction. The
    /// direction is kept as given (not normalised).
    ///
    /// # Errors
    /// [`Error::Degenerate`] when the direction is the zero vector.
    pub fn through(point: Vector3<T>, direction: Vector3<T>) -> Result<Line<T>> {
        check_all(point.iter().chain(&direction))?;
        if is_zero(&direction) {
            return Err(zero_direction(format!(
                "the line through {} with direction {}",
                vector_text(&point),
                vector_text(&direction)
            )));
        }
        let moment = normalized(cross(&point, &direction));
        check_all(&moment)?;
        Ok(Line { direction, moment })
    }

    /// Whether `point` lies on the line: point × d = m (exactly, for exact scalars).
    #[must_use]
    pub fn contains(&self, point: &Vector3<T>) -> bool {
        cross(point, &self.direction) == self.moment
    }

    /// Whether `other` is the same line (as a set of points, either orientation): the
    /// coordinates of one are a non-zero multiple of the other's, d₁ × d₂ = 0 and
    /// (d₁ · d₁) m₂ = (d₁ · d₂) m₁.
    #[must_use]
    pub fn is_same_line(&self, other: &Line<T>) -> bool {
        let (d1, d2) = (&self.direction, &other.direction);
        is_zero(&cross(d1, d2))
            && scale(&dot(d1, d1), &other.moment) == scale(&dot(d1, d2), &self.moment)
    }

    /// The dual vector d + εm as a pure dual quaternion: real part (0, d), dual part (0, m).
    #[must_use]
    pub fn to_dual_quaternion(&self) -> DualQuaternion<T> {
        let [a, b, c] = self.direction.clone();
        let [x, y, z] = self.moment.clone();
        DualQuaternion::new(Quaternion::pure(a, b, c), Quaternion::pure(x, y, z))
    }
}

impl<T: Field> Line<T> {
    /// The point of the line nearest the origin, d × m / (d · d).
    ///
    /// # Errors
    /// [`Error::Degenerate`] when the direction is zero.
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::Line;
    /// use exactdq::rational;
    /// let z = |n| rational(n, 1);
    /// let l = Line::through([z(3), z(4), z(5)], [z(0), z(0), z(2)])?;
    /// assert_eq!(l.point_nearest_origin()?, [z(3), z(4), z(0)]);
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn point_nearest_origin(&self) -> Result<Vector3<T>> {
        require_direction(self)?;
        let inv = dot(&self.direction, &self.direction).try_inv()?;
        let p = normalized(scale(&inv, &cross(&self.direction, &self.moment)));
        check_all(&p)?;
        Ok(p)
    }
}

//! Planes n · x = offset: the data and its checks (moving a plane is in `geometry/plane.rs`).

use super::vec3::{dot, is_zero};
use super::{Vector3, check_all, vector_text};
use crate::error::{Error, Result};
use crate::scalar::Ring;

/// The plane of the points x with `normal · x = offset` (`normal` ≠ 0).
///
/// Kept as given, not scaled to a unit normal: `(2n, 2·offset)` is the same plane as
/// `(n, offset)` but a different value ([`Plane::is_same_plane`] compares planes).
///
/// # Examples
/// ```
/// use exactdq::geometry::Plane;
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let p = Plane::through([z(1), z(2), z(3)], [z(0), z(0), z(2)])?; // z = 3
/// assert_eq!(p.offset, z(6));
/// assert!(p.contains(&[z(-7), z(5), z(3)]));
/// assert!(Plane::new([z(0), z(0), z(0)], z(1)).is_err());
/// # Ok::<(), exactdq::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Plane<T> {
    /// The normal n (not necessarily a unit vector).
    pub normal: Vector3<T>,
    /// The offset: n · x for every point x of the plane.
    pub offset: T,
}

/// `Ok` when the normal of the plane is not zero (and every coefficient usable); `what`
/// describes the plane for the message.
pub(crate) fn require_normal<T: Ring>(
    normal: &Vector3<T>,
    what: impl FnOnce() -> String,
) -> Result<()> {
    check_all(normal)?;
    if is_zero(normal) {
        return Err(Error::Degenerate {
            what: what(),
            reason: "has no normal: its normal is the zero vector; give a non-zero normal"
                .to_owned(),
        });
    }
    Ok(())
}

impl<T: Ring> Plane<T> {
    /// The plane `normal · x = offset`.
    ///
    /// # Errors
    /// [`Error::Degenerate`] when the normal is the zero vector.
    pub fn new(normal: Vector3<T>, offset: T) -> Result<Plane<T>> {
        offset.check()?;
        require_normal(&normal, || {
            format!(
                "the plane with normal {} and offset {}",
                vector_text(&normal),
                offset.describe()
            )
        })?;
        Ok(Plane { normal, offset })
    }

    /// The plane through `point` with the normal `normal`: offset = normal · point.
    ///
    /// # Errors
    /// [`Error::Degenerate`] when the normal is the zero vector.
    pub fn through(point: Vector3<T>, normal: Vector3<T>) -> Result<Plane<T>> {
        check_all(&point)?;
        require_normal(&normal, || {
            format!(
                "the plane through {} with normal {}",
                vector_text(&point),
                vector_text(&normal)
            )
        })?;
        let offset = dot(&normal, &point);
        offset.check()?;
        Ok(Plane { normal, offset })
    }

    /// Whether `point` lies on the plane: normal · point = offset (exactly, for exact scalars).
    #[must_use]
    pub fn contains(&self, point: &Vector3<T>) -> bool {
        dot(&self.normal, point) == self.offset
    }

    /// Whether `other` is the same plane (either orientation of the normal): its coordinates
    /// (n, offset) are a non-zero multiple of this one's.
    #[must_use]
    pub fn is_same_plane(&self, other: &Plane<T>) -> bool {
        // (n₁, o₁) ∥ (n₂, o₂) as 4-vectors: every 2×2 minor vanishes
        let a: Vec<&T> = self.normal.iter().chain([&self.offset]).collect();
        let b: Vec<&T> = other.normal.iter().chain([&other.offset]).collect();
        (0..4).all(|i| (i + 1..4).all(|j| a[i].mul_ref(b[j]) == a[j].mul_ref(b[i])))
    }
}

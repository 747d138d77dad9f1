//! Conversions to and from nalgebra (feature `nalgebra`), and the `approx` traits.
//!
//! nalgebra's conventions are exactdq's: the Hamilton product, a unit dual quaternion
//! r + εd with the rotation r and d = ½ t r for the translation t, points moved as R p + t.
//! Only the storage differs: nalgebra keeps a quaternion's coefficients as (i, j, k, w), so the
//! conversions go through the named components (`Quaternion::new(w, i, j, k)` in both crates),
//! never through the raw arrays.
//!
//! | from | to | how |
//! |---|---|---|
//! | `nalgebra::Quaternion<f64>` | [`Quaternion<f64>`] | `From`, both ways |
//! | `nalgebra::DualQuaternion<f64>` | [`DualQuaternion<f64>`] | `From`, both ways |
//! | `UnitDualQuaternion<f64>`, `Isometry3<f64>` | [`DualQuaternion<f64>`] | `From` |
//! | [`DualQuaternion<f64>`] | `UnitDualQuaternion<f64>`, `Isometry3<f64>` | `TryFrom`: [`Error::NotUnit`] unless a unit within [`UNIT_TOLERANCE`] |
//!
//! # Examples
//! ```
//! use exactdq::geometry::{rotation, transform_point, Angle};
//! use exactdq::DualQuaternion;
//! use nalgebra::{Isometry3, Point3, UnitDualQuaternion};
//! let ours = rotation([0.0, 0.0, 1.0], Angle::pi_fraction(1, 2)?)?;
//! let theirs = UnitDualQuaternion::try_from(ours.clone())?;
//! let p = theirs.transform_point(&Point3::new(1.0, 0.0, 0.0));
//! assert!((p - Point3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
//! let q = transform_point(&ours, [1.0, 0.0, 0.0])?;
//! approx::assert_relative_eq!(Point3::from(q), p, epsilon = 1e-15);
//! let iso = Isometry3::try_from(ours.clone())?;
//! approx::assert_relative_eq!(DualQuaternion::from(iso), ours);
//! assert!(UnitDualQuaternion::try_from(ours.scale(&2.0)).is_err());
//! # Ok::<(), exactdq::Error>(())
//! ```

use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::geometry::{UNIT_TOLERANCE, is_unit_f64};
use ::nalgebra as na;
use approx::{AbsDiffEq, RelativeEq, UlpsEq};

impl From<na::Quaternion<f64>> for Quaternion<f64> {
    fn from(q: na::Quaternion<f64>) -> Self {
        Quaternion::new(q.w, q.i, q.j, q.k)
    }
}

impl From<Quaternion<f64>> for na::Quaternion<f64> {
    fn from(q: Quaternion<f64>) -> Self {
        na::Quaternion::new(q.w, q.x, q.y, q.z)
    }
}

impl From<na::DualQuaternion<f64>> for DualQuaternion<f64> {
    fn from(q: na::DualQuaternion<f64>) -> Self {
        DualQuaternion::new(q.real.into(), q.dual.into())
    }
}

impl From<DualQuaternion<f64>> for na::DualQuaternion<f64> {
    fn from(q: DualQuaternion<f64>) -> Self {
        na::DualQuaternion::from_real_and_dual(q.real.into(), q.dual.into())
    }
}

impl From<na::UnitDualQuaternion<f64>> for DualQuaternion<f64> {
    fn from(q: na::UnitDualQuaternion<f64>) -> Self {
        q.into_inner().into()
    }
}

impl TryFrom<DualQuaternion<f64>> for na::UnitDualQuaternion<f64> {
    type Error = Error;

    /// The same dual quaternion as nalgebra's unit type, when it is a unit within
    /// [`UNIT_TOLERANCE`] (it is not renormalised).
    fn try_from(q: DualQuaternion<f64>) -> Result<Self> {
        if !is_unit_f64(&q) {
            return Err(not_unit(&q));
        }
        Ok(na::UnitDualQuaternion::new_unchecked(q.into()))
    }
}

impl From<na::Isometry3<f64>> for DualQuaternion<f64> {
    fn from(iso: na::Isometry3<f64>) -> Self {
        na::UnitDualQuaternion::from_isometry(&iso).into()
    }
}

impl TryFrom<DualQuaternion<f64>> for na::Isometry3<f64> {
    type Error = Error;

    /// The rotation r and the translation t = 2 d r̄, when `q` is a unit within
    /// [`UNIT_TOLERANCE`].
    fn try_from(q: DualQuaternion<f64>) -> Result<Self> {
        Ok(na::UnitDualQuaternion::try_from(q)?.to_isometry())
    }
}

fn not_unit(q: &DualQuaternion<f64>) -> Error {
    Error::NotUnit {
        value: format!(
            "the f64 dual quaternion {:?} (within the tolerance {UNIT_TOLERANCE}, for nalgebra's unit type)",
            q.coefficient_refs()
        ),
    }
}

/// The `f64` coefficients of a value, for the `approx` impls.
trait Coefficients {
    fn coefficient_list(&self) -> Vec<f64>;
}

impl Coefficients for Quaternion<f64> {
    fn coefficient_list(&self) -> Vec<f64> {
        self.coefficients().to_vec()
    }
}

impl Coefficients for Dual<f64> {
    fn coefficient_list(&self) -> Vec<f64> {
        self.coefficients().to_vec()
    }
}

impl Coefficients for DualQuaternion<f64> {
    fn coefficient_list(&self) -> Vec<f64> {
        self.coefficients().to_vec()
    }
}

/// Whether `same` holds for every pair of coefficients.
fn all_pairs<C: Coefficients>(a: &C, b: &C, same: impl Fn(&f64, &f64) -> bool) -> bool {
    let (a, b) = (a.coefficient_list(), b.coefficient_list());
    a.len() == b.len() && a.iter().zip(&b).all(|(x, y)| same(x, y))
}

macro_rules! approx_impls {
    ($($t:ty),*) => {$(
        /// Coefficient by coefficient, with `f64`'s `approx` comparison.
        impl AbsDiffEq for $t {
            type Epsilon = f64;

            fn default_epsilon() -> f64 {
                f64::default_epsilon()
            }

            fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
                all_pairs(self, other, |x, y| x.abs_diff_eq(y, epsilon))
            }
        }

        /// Coefficient by coefficient, with `f64`'s `approx` comparison.
        impl RelativeEq for $t {
            fn default_max_relative() -> f64 {
                f64::default_max_relative()
            }

            fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
                all_pairs(self, other, |x, y| x.relative_eq(y, epsilon, max_relative))
            }
        }

        /// Coefficient by coefficient, with `f64`'s `approx` comparison.
        impl UlpsEq for $t {
            fn default_max_ulps() -> u32 {
                f64::default_max_ulps()
            }

            fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
                all_pairs(self, other, |x, y| x.ulps_eq(y, epsilon, max_ulps))
            }
        }
    )*};
}

approx_impls!(Quaternion<f64>, Dual<f64>, DualQuaternion<f64>);

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{assert_abs_diff_eq, assert_relative_eq, assert_ulps_eq};

    #[test]
    fn component_order_survives_the_round_trip() {
        let ours = DualQuaternion::from_coefficients([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
        let theirs = na::DualQuaternion::from(ours.clone());
        assert_eq!(
            (theirs.real.w, theirs.real.i, theirs.real.k),
            (1.0, 2.0, 4.0)
        );
        assert_eq!((theirs.dual.w, theirs.dual.j), (5.0, 7.0));
        assert_eq!(DualQuaternion::from(theirs), ours);
    }

    #[test]
    fn approx_traits_compare_every_coefficient() {
        let a = Dual::new(1.0, 2.0);
        let b = Dual::new(1.0, 2.0 + 1e-12);
        assert_abs_diff_eq!(a, b, epsilon = 1e-11);
        assert!(!a.abs_diff_eq(&b, 1e-13));
        assert_relative_eq!(a, b, max_relative = 1e-11);
        assert!(!a.relative_eq(&b, 0.0, 1e-14));
        let q = Quaternion::new(1.0, 0.0, 0.0, 0.0);
        assert_ulps_eq!(q, Quaternion::new(1.0 + f64::EPSILON, 0.0, 0.0, 0.0));
        assert!(!q.ulps_eq(&Quaternion::new(1.0 + 1e-9, 0.0, 0.0, 0.0), 0.0, 4));
        let d = DualQuaternion::<f64>::identity();
        assert!(!d.abs_diff_eq(&d.scale(&-1.0), 1.0));
    }

    #[test]
    fn non_units_are_refused() {
        let twice = DualQuaternion::<f64>::identity().scale(&2.0);
        assert!(matches!(
            na::UnitDualQuaternion::try_from(twice.clone()),
            Err(Error::NotUnit { .. })
        ));
        assert!(na::Isometry3::try_from(twice).is_err());
        let not_orthogonal =
            DualQuaternion::from_coefficients([1.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0]);
        assert!(na::Isometry3::try_from(not_orthogonal).is_err());
    }
}

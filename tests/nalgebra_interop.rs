//! exactdq's f64 results against nalgebra's on random motions (feature `nalgebra`): the
//! conversions, products, point transforms, ScLERP, powers and isometries agree to 1e-12.

use exactdq::DualQuaternion;
use exactdq::geometry::{
    compose, pow_f64, rotation_cos_sin_half, sclerp, transform_point, translation,
};
use nalgebra::{
    Isometry3, Point3, Translation3, Unit, UnitDualQuaternion, UnitQuaternion, Vector3,
};
use proptest::prelude::*;

const TOLERANCE: f64 = 1e-12;

/// A random motion: the rotation by `angle` about `axis`, then the translation by `t`.
#[derive(Clone, Debug)]
struct Spec {
    axis: [f64; 3],
    angle: f64,
    t: [f64; 3],
}

fn spec() -> impl Strategy<Value = Spec> {
    let unit = -1.0f64..1.0;
    (
        [unit.clone(), unit.clone(), unit],
        0.1f64..3.0,
        [-10.0f64..10.0, -10.0f64..10.0, -10.0f64..10.0],
    )
        .prop_filter("a non-zero axis", |(a, _, _)| {
            a[0].hypot(a[1]).hypot(a[2]) > 0.1
        })
        .prop_map(|(axis, angle, t)| Spec { axis, angle, t })
}

impl Spec {
    fn ours(&self) -> DualQuaternion<f64> {
        let half = self.angle / 2.0;
        let r = rotation_cos_sin_half(self.axis, half.cos(), half.sin()).unwrap();
        compose(&r, &translation(self.t))
    }

    fn theirs(&self) -> UnitDualQuaternion<f64> {
        let axis = Unit::new_normalize(Vector3::from(self.axis));
        UnitDualQuaternion::from_parts(
            Translation3::from(Vector3::from(self.t)),
            UnitQuaternion::from_axis_angle(&axis, self.angle),
        )
    }
}

fn distance(a: &DualQuaternion<f64>, b: &DualQuaternion<f64>) -> f64 {
    a.coefficients()
        .iter()
        .zip(b.coefficients())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The distance of two motions as motions: q and −q are the same.
fn motion_distance(a: &DualQuaternion<f64>, b: &DualQuaternion<f64>) -> f64 {
    distance(a, b).min(distance(a, &-b))
}

proptest! {
    #![proptest_config(proptest::test_runner::Config::with_cases(64))]

    #[test]
    fn conversions_agree(s in spec()) {
        let (ours, theirs) = (s.ours(), s.theirs());
        prop_assert!(distance(&ours, &DualQuaternion::from(theirs)) < TOLERANCE);
        let back = UnitDualQuaternion::try_from(ours.clone()).unwrap();
        prop_assert_eq!(DualQuaternion::from(back), ours.clone());
        // isometries both ways
        let iso = Isometry3::try_from(ours.clone()).unwrap();
        let their_iso = theirs.to_isometry();
        prop_assert!((iso.translation.vector - their_iso.translation.vector).norm() < TOLERANCE);
        prop_assert!(iso.rotation.angle_to(&their_iso.rotation) < TOLERANCE);
        prop_assert!(distance(&DualQuaternion::from(iso), &ours) < TOLERANCE);
    }

    #[test]
    fn products_and_points_agree(a in spec(), b in spec(), p in [-5.0f64..5.0, -5.0f64..5.0, -5.0f64..5.0]) {
        let ours = &a.ours() * &b.ours();
        let theirs = a.theirs() * b.theirs();
        prop_assert!(distance(&ours, &DualQuaternion::from(theirs)) < TOLERANCE);
        let moved = transform_point(&ours, p).unwrap();
        let expect = theirs.transform_point(&Point3::from(p));
        for (x, y) in moved.iter().zip(expect.iter()) {
            prop_assert!((x - y).abs() < TOLERANCE);
        }
    }

    #[test]
    fn sclerp_and_powers_agree(a in spec(), b in spec(), t in 0.0f64..1.0) {
        let ours = sclerp(&a.ours(), &b.ours(), t).unwrap();
        // nalgebra returns None when the rotations are (nearly) a half turn apart
        if let Some(theirs) = a.theirs().try_sclerp(&b.theirs(), t, 1e-6) {
            prop_assert!(motion_distance(&ours, &DualQuaternion::from(theirs)) < TOLERANCE,
                "{} apart", motion_distance(&ours, &DualQuaternion::from(theirs)));
        }
        let power = pow_f64(&b.ours(), t).unwrap();
        if let Some(theirs) = UnitDualQuaternion::identity().try_sclerp(&b.theirs(), t, 1e-6) {
            prop_assert!(motion_distance(&power, &DualQuaternion::from(theirs)) < TOLERANCE);
        }
    }
}

//! exactdq's f64 results against nalgebra's on random motions (feature `nalgebra`): the
//! conversions, products, point transforms, ScLERP, powers, isometries, homogeneous matrices
//! both ways, inverses and normalisation agree to 1e-12 (angles over the whole range, near 0
//! and near π included) — except where nalgebra's normalisation leaves r·d ≠ 0.

use exactdq::DualQuaternion;
use exactdq::Quaternion;
use exactdq::geometry::{
    first_then, from_matrix, inverse, normalize_f64, pow_f64, rotation_cos_sin_half,
    rotor_from_matrix, sclerp, to_matrix, transform_point, translation,
};
use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitDualQuaternion, UnitQuaternion,
    Vector3,
};
use proptest::prelude::*;
use std::f64::consts::PI;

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

/// A random motion whose angle covers the whole range [−π, π], with extra weight near 0 and
/// near ±π (where a careless formula divides by sin(θ/2) or loses the axis).
fn spec_full() -> impl Strategy<Value = Spec> {
    let unit = -1.0f64..1.0;
    let angle = prop_oneof![
        -PI..=PI,
        -1e-6f64..1e-6,
        (PI - 1e-6)..=PI,
        -PI..(-PI + 1e-6),
        Just(0.0),
        Just(PI),
    ];
    (
        [unit.clone(), unit.clone(), unit],
        angle,
        [-10.0f64..10.0, -10.0f64..10.0, -10.0f64..10.0],
    )
        .prop_filter("a non-zero axis", |(a, _, _)| {
            a[0].hypot(a[1]).hypot(a[2]) > 0.1
        })
        .prop_map(|(axis, angle, t)| Spec { axis, angle, t })
}

/// The distance of two quaternions as rotations: q and −q are the same.
fn rotor_distance(a: &Quaternion<f64>, b: &Quaternion<f64>) -> f64 {
    let d = |a: &Quaternion<f64>, b: &Quaternion<f64>| {
        a.coefficients()
            .iter()
            .zip(b.coefficients())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    d(a, b).min(d(a, &-b))
}

impl Spec {
    fn ours(&self) -> DualQuaternion<f64> {
        let half = self.angle / 2.0;
        let r = rotation_cos_sin_half(self.axis, half.cos(), half.sin()).unwrap();
        first_then(&r, &translation(self.t))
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

    #[test]
    fn matrices_agree_both_ways(s in spec_full()) {
        let (ours, theirs) = (s.ours(), s.theirs());
        // to_matrix against Isometry3::to_homogeneous
        let h = to_matrix(&ours).unwrap();
        let their_h = theirs.to_isometry().to_homogeneous();
        for (i, row) in h.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                prop_assert!((x - their_h[(i, j)]).abs() < TOLERANCE, "({i}, {j}): {x} vs {}", their_h[(i, j)]);
            }
        }
        // from_matrix and rotor_from_matrix against UnitQuaternion::from_rotation_matrix
        let block: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| h[i][j]));
        let rotation = Rotation3::from_matrix_unchecked(Matrix3::from_fn(|i, j| block[i][j]));
        let their_rotor = UnitQuaternion::from_rotation_matrix(&rotation);
        let rotor = rotor_from_matrix(&block).unwrap();
        prop_assert!(rotor_distance(&rotor, &Quaternion::from(*their_rotor.quaternion())) < TOLERANCE);
        let back = from_matrix(&h).unwrap();
        let their_back = UnitDualQuaternion::from_parts(
            Translation3::new(h[0][3], h[1][3], h[2][3]),
            their_rotor,
        );
        prop_assert!(motion_distance(&back, &DualQuaternion::from(their_back)) < TOLERANCE);
        prop_assert!(motion_distance(&back, &ours) < TOLERANCE);
    }

    #[test]
    fn inverses_agree(s in spec_full()) {
        let (ours, theirs) = (s.ours(), s.theirs());
        let inv = inverse(&ours).unwrap();
        prop_assert!(distance(&inv, &DualQuaternion::from(theirs.inverse())) < TOLERANCE);
        prop_assert!(distance(&(&inv * &ours), &DualQuaternion::identity()) < TOLERANCE);
    }

    #[test]
    fn our_normalisation_makes_the_dual_part_orthogonal_and_nalgebras_does_not(
        s in spec_full(),
        scale in 0.5f64..2.0,
        drift in 1e-6f64..1e-4,
    ) {
        // a motion drifted off the units both ways: |r| ≠ 1, and d gains a part along r
        let u = s.ours();
        let drifted = DualQuaternion::new(
            u.real.scale(&scale),
            (u.dual.clone() + u.real.scale(&drift)).scale(&scale),
        );
        let ours = normalize_f64(&drifted).unwrap();
        let theirs = DualQuaternion::from(UnitDualQuaternion::new_normalize(
            nalgebra::DualQuaternion::from(drifted.clone()),
        ));
        // the real parts agree: r/|r|
        prop_assert!(rotor_distance(&ours.real, &theirs.real) < TOLERANCE);
        prop_assert!((ours.real.norm_squared() - 1.0).abs() < 1e-15);
        prop_assert!((theirs.real.norm_squared() - 1.0).abs() < 1e-15);
        // r·d: ours a rounding error, nalgebra's the drift (≈ drift, divided by nothing)
        let (ours_rd, theirs_rd) = (ours.real.dot(&ours.dual), theirs.real.dot(&theirs.dual));
        prop_assert!(ours_rd.abs() < 1e-14, "ours: r·d = {ours_rd}");
        prop_assert!((theirs_rd - drift).abs() < 1e-12, "nalgebra: r·d = {theirs_rd}, drift {drift}");
        // and ours is the motion u again (the drift along r removed)
        prop_assert!(motion_distance(&ours, &u) < 1e-12);
    }
}

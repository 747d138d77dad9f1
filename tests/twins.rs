//! The traced twins of `rotation_about` and `rotation_cos_sin_half` give exactly what the
//! untraced functions give — the same values, over Q3, Real and f64, and the same errors — and
//! record steps whose inputs are the steps before them.

use exactdq::geometry::{
    Angle, Vector3, names, rotation_about, rotation_about_with, rotation_cos_sin_half,
    rotation_cos_sin_half_with,
};
use exactdq::scalar::Real;
use exactdq::trace::{Derivation, NoTrace, Operation};
use exactdq::{Q3, Sqrt, Trig, rational};

fn lift<T: Trig>(v: [i64; 3], d: i64) -> Vector3<T> {
    v.map(|c| T::from_rational(&rational(c, d)))
}

/// rotation_about and its twin, traced and with the no-op sink, on one case.
fn about_agrees<T: Trig + Sqrt + std::fmt::Debug>(u: [i64; 3], angle: Angle, p: [i64; 3]) -> usize {
    let (u, p) = (lift::<T>(u, 1), lift::<T>(p, 2));
    let plain = rotation_about(u.clone(), angle, p.clone());
    let mut d = Derivation::new();
    let traced = rotation_about_with(u.clone(), angle, p.clone(), &names::ROTATION_ABOUT, &mut d);
    let silent = rotation_about_with(u, angle, p, &names::ROTATION_ABOUT, &mut NoTrace);
    match (plain, traced, silent) {
        (Ok(a), Ok(b), Ok(c)) => {
            assert_eq!(a, b);
            assert_eq!(a, c);
            assert_eq!(
                d.steps().last().map(|s| s.operation),
                Some(Operation::Composition)
            );
            assert_eq!(
                d.steps().last().map(|s| &*s.value),
                Some(&exactdq::trace::Value::DualQuaternion(a))
            );
            d.len()
        }
        (Err(a), Err(b), Err(c)) => {
            assert_eq!(a.to_string(), b.to_string());
            assert_eq!(a.to_string(), c.to_string());
            0
        }
        (a, b, c) => panic!("the twins disagree: {a:?} / {b:?} / {c:?}"),
    }
}

#[test]
fn rotation_about_and_its_twin_agree_exactly() {
    for (u, angle, p) in [
        ([0, 0, 1], Angle::pi_fraction(1, 1), [2, 0, 0]),
        ([1, 2, 2], Angle::pi_fraction(1, 3), [1, -3, 5]),
        ([1, 1, 0], Angle::pi_fraction(1, 2), [0, 1, 0]),
        ([2, -3, 6], Angle::pi_fraction(5, 3), [7, 1, -1]),
    ] {
        let angle = angle.expect("an angle");
        assert_eq!(
            about_agrees::<Q3>(u, angle, p),
            about_agrees::<Q3>(u, angle, p)
        );
        assert!(about_agrees::<Real>(u, angle, p) >= 4);
        assert!(about_agrees::<f64>(u, angle, p) >= 4);
    }
    // (1, 1, 0) needs √2 for its length: a unit axis û is recorded first
    let n = about_agrees::<Real>([1, 1, 0], Angle::degrees(90), [0, 1, 0]);
    assert_eq!(n, 5);
    // the errors are the same: a zero axis, and an angle whose cosine ℚ(√3) lacks
    assert_eq!(
        about_agrees::<Q3>([0, 0, 0], Angle::degrees(60), [1, 0, 0]),
        0
    );
    assert_eq!(
        about_agrees::<Q3>([0, 0, 1], Angle::degrees(45), [1, 0, 0]),
        0
    );
}

/// rotation_cos_sin_half and its twin on one case.
fn half_agrees<T: Sqrt + std::fmt::Debug>(u: [i64; 3], c: (i64, i64), s: (i64, i64)) -> usize {
    let lift = |v: [i64; 3]| v.map(|x| T::from_rational(&rational(x, 1)));
    let r = |(n, d): (i64, i64)| T::from_rational(&rational(n, d));
    let plain = rotation_cos_sin_half(lift(u), r(c), r(s));
    let mut d = Derivation::new();
    let traced =
        rotation_cos_sin_half_with(lift(u), r(c), r(s), &names::ROTATION_COS_SIN_HALF, &mut d);
    let silent = rotation_cos_sin_half_with(
        lift(u),
        r(c),
        r(s),
        &names::ROTATION_COS_SIN_HALF,
        &mut NoTrace,
    );
    match (plain, traced, silent) {
        (Ok(a), Ok(b), Ok(c)) => {
            assert_eq!(a, b);
            assert_eq!(a, c);
            let last = d.steps().last().expect("the rotation step");
            assert_eq!(last.operation, Operation::Rotation);
            assert_eq!(last.value, exactdq::trace::Value::DualQuaternion(a));
            d.len()
        }
        (Err(a), Err(b), Err(c)) => {
            assert_eq!(a.to_string(), b.to_string());
            assert_eq!(a.to_string(), c.to_string());
            assert!(d.is_empty(), "a failed rotation records nothing");
            0
        }
        (a, b, c) => panic!("the twins disagree: {a:?} / {b:?} / {c:?}"),
    }
}

#[test]
fn rotation_cos_sin_half_and_its_twin_agree_exactly() {
    // a unit axis: one step; a non-unit axis: û, then the rotation
    assert_eq!(half_agrees::<Q3>([0, 0, 1], (3, 5), (4, 5)), 1);
    assert_eq!(half_agrees::<Q3>([0, 0, 2], (3, 5), (4, 5)), 2);
    assert_eq!(half_agrees::<Real>([1, 2, 2], (5, 13), (12, 13)), 2);
    assert_eq!(half_agrees::<f64>([1, 2, 2], (5, 13), (12, 13)), 2);
    // the same errors: not a unit, a zero axis, an axis whose length is not in ℚ
    assert_eq!(half_agrees::<Q3>([0, 0, 1], (1, 1), (1, 1)), 0);
    assert_eq!(half_agrees::<Q3>([0, 0, 0], (3, 5), (4, 5)), 0);
    assert_eq!(
        half_agrees::<exactdq::Rational>([1, 1, 0], (3, 5), (4, 5)),
        0
    );
}

#[test]
fn the_twins_steps_take_their_inputs_from_the_steps_before() {
    let mut d = Derivation::<Q3>::new();
    rotation_about_with(
        lift([1, 1, 1], 1).map(|c: Q3| c),
        Angle::degrees(120),
        lift([1, 0, 0], 1),
        &names::ROTATION_ABOUT,
        &mut d,
    )
    .expect("ℚ(√3) holds cos 60° and √3");
    let ids: Vec<String> = d.steps().iter().map(|s| s.label.id()).collect();
    assert_eq!(
        ids,
        ["u_hat", "alpha_r", "alpha_p", "alpha_minus_p", "alpha"]
    );
    // u, φ and p are the caller's (not recorded); everything else is a step before
    let holders = d.input_steps();
    assert_eq!(holders[1], [Some(0), None]); // α_r from û and φ
    assert_eq!(holders[4], [Some(3), Some(1), Some(2)]); // α from α_{−p}, α_r, α_p
    assert_eq!(
        d.latex_fragments()[3]
            .split(" = ")
            .take(2)
            .collect::<Vec<_>>(),
        [
            r"\alpha_{-p}",
            r"1 + \varepsilon\left(-\frac{p_1}{2} i - \frac{p_2}{2} j - \frac{p_3}{2} k\right)"
        ]
    );
}

//! Screws, the Chasles decomposition, exact powers and the f64 interpolation: textbook examples
//! whose answers are computed by hand in the comments, laws on random exact motions, the edge
//! cases and the errors.

use crate::support::{Motion, point_rational, rotation_spec};
use exactdq::geometry::{
    Angle, Pitch, ScrewKind, Vector3, exp, first_then, inverse, log, names, pow_f64, pow_int,
    pow_int_with, pow_rational, pow_rational_with, rotation, rotation_about, rotation_cos_sin_half,
    sclerp, screw, screw_from_moment, screw_from_moment_with, screw_params, screw_with,
    transform_point, translation,
};
use exactdq::render::plain;
use exactdq::trace::{Derivation, Operation};
use exactdq::{DualQuaternion, Error, Real, ToF64, rational};
use proptest::prelude::*;

fn r(n: i64) -> Real {
    Real::from(n)
}

fn q(n: i64, d: i64) -> Real {
    Real::rational(n, d)
}

fn v(c: [i64; 3]) -> Vector3<Real> {
    c.map(r)
}

fn same_motion(a: &DualQuaternion<Real>, b: &DualQuaternion<Real>) -> bool {
    a == b || *a == -b
}

#[test]
fn a_screw_is_the_rotation_about_its_axis_and_a_translation_along_it() {
    // directions that are not unit vectors (lengths 3, √2, √14), points anywhere on the axis
    let cases = [
        ([1, 2, 2], [1, 0, -1], Angle::pi_fraction(1, 3), q(5, 2)),
        ([1, 1, 0], [0, 0, 7], Angle::pi_fraction(3, 4), r(-2)),
        ([1, 2, 3], [2, -1, 0], Angle::degrees(72).half(), r(1)),
        ([0, 0, 5], [4, 4, 4], Angle::pi_fraction(1, 1), r(0)),
    ];
    for (u, p, angle, h) in cases {
        let angle = angle.unwrap();
        let s = screw(v(u), angle, h.clone(), v(p)).unwrap();
        let length = (r(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])).sqrt().unwrap();
        let along = u.map(|c| r(c) * &h * &length.try_inv_real());
        let about = rotation_about(v(u), angle, v(p)).unwrap();
        let t = translation(along);
        assert_eq!(s, first_then(&about, &t), "{u:?} {p:?} {angle}");
        assert_eq!(s, first_then(&t, &about), "the two commute");
        assert!(s.is_unit());
        // the moment form of the same line: m = p × u (u as given, not normalised)
        let m = [
            p[1] * u[2] - p[2] * u[1],
            p[2] * u[0] - p[0] * u[2],
            p[0] * u[1] - p[1] * u[0],
        ];
        assert_eq!(screw_from_moment(v(u), angle, h, v(m)).unwrap(), s);
    }
}

/// `1/x` for the tests (a shorthand that cannot fail on the non-zero lengths above).
trait InvReal {
    fn try_inv_real(&self) -> Real;
}

impl InvReal for Real {
    fn try_inv_real(&self) -> Real {
        exactdq::Field::try_inv(self).unwrap()
    }
}

#[test]
fn quarter_turn_about_a_vertical_line_with_displacement_three() {
    // By hand: the motion x ↦ R(x − p) + p + 3ẑ with p = (1, 0, 0) and R the quarter turn about
    // z has the translation t = p − R p + 3ẑ = (1, 0, 0) − (0, 1, 0) + (0, 0, 3) = (1, −1, 3).
    // So q = (1 + ε t/2) r with r = (√2/2)(1 + k), and d = (t/2) r:
    // (i − j + 3k)(1 + k) = i + ik − j − jk + 3k + 3k² = −3 − 2j + 3k (ik = −j, jk = i),
    // d = (√2/4)(−3 − 2j + 3k). The screw: û = (0, 0, 1), the axis point closest to the
    // origin (1, 0, 0), moment p × û = (0, −1, 0), θ = π/2, h = 3, pitch 3/(π/2) = 6/π.
    let t = translation(v([1, -1, 3]));
    let rot = rotation(v([0, 0, 1]), Angle::pi_fraction(1, 2).unwrap()).unwrap();
    let m = first_then(&rot, &t);
    let s2 = Real::sqrt_of(2) * q(1, 4);
    assert_eq!(
        m.dual,
        exactdq::Quaternion::new(r(-3) * &s2, r(0), r(-2) * &s2, r(3) * &s2)
    );
    let p = screw_params(&m).unwrap();
    assert_eq!(p.kind, ScrewKind::Screw);
    assert_eq!(p.direction, v([0, 0, 1]));
    assert_eq!(p.point, v([1, 0, 0]));
    assert_eq!(p.moment, v([0, -1, 0]));
    assert_eq!((p.cos.clone(), p.sin.clone()), (r(0), r(1)));
    assert_eq!(p.angle, Some(Angle::pi_fraction(1, 2).unwrap()));
    assert_eq!(p.displacement, r(3));
    assert_eq!(p.pitch, Pitch::OverPi { numer: r(6) });
    assert_eq!(plain(&p.pitch), "6/pi");
    assert_eq!(
        screw(
            v([0, 0, 1]),
            Angle::pi_fraction(1, 2).unwrap(),
            r(3),
            v([1, 0, 0])
        )
        .unwrap(),
        m
    );
}

#[test]
fn the_papers_example_1_as_a_screw() {
    // By hand: rotation by θ = π/3 about û = (1/3, 2/3, 2/3), then the translation
    // t = (−3, −2, −1). cos(θ/2) = √3/2 > 0, so û is the canonical direction.
    // h = t·û = (−3 − 4 − 2)/3 = −3; pitch h/θ = −3/(π/3) = −9/π.
    // t⊥ = t − h û = (−3, −2, −1) + (1, 2, 2) = (−2, 0, 1);
    // û × t = ((2/3)(−1) − (2/3)(−2), (2/3)(−3) − (1/3)(−1), (1/3)(−2) − (2/3)(−3)) = (2/3, −5/3, 4/3);
    // the axis point closest to the origin is (t⊥ + cot(θ/2) û × t)/2 with cot(π/6) = √3:
    // p = (−1 + √3/3, −5√3/6, 1/2 + 2√3/3) (and p · û = 0);
    // the moment p × û = (−1/3 − √3, 5/6, −2/3 + √3/2).
    let s3 = Real::sqrt_of(3);
    let u = [q(1, 3), q(2, 3), q(2, 3)];
    let alpha = first_then(
        &rotation(u.clone(), Angle::pi_fraction(1, 3).unwrap()).unwrap(),
        &translation(v([-3, -2, -1])),
    );
    let p = screw_params(&alpha).unwrap();
    assert_eq!(p.direction, u);
    assert_eq!(p.displacement, r(-3));
    assert_eq!(p.angle, Some(Angle::pi_fraction(1, 3).unwrap()));
    assert_eq!(
        (p.cos.clone(), p.sin.clone()),
        (q(1, 2), s3.clone() * q(1, 2))
    );
    assert_eq!(p.pitch, Pitch::OverPi { numer: r(-9) });
    assert_eq!(plain(&p.pitch), "-9/pi");
    let point = [
        r(-1) + s3.clone() * q(1, 3),
        s3.clone() * q(-5, 6),
        q(1, 2) + s3.clone() * q(2, 3),
    ];
    assert_eq!(p.point, point);
    let moment = [
        q(-1, 3) - s3.clone(),
        q(5, 6),
        q(-2, 3) + s3.clone() * q(1, 2),
    ];
    assert_eq!(p.moment, moment);
    assert_eq!(
        screw(u, Angle::pi_fraction(1, 3).unwrap(), r(-3), point).unwrap(),
        alpha
    );
}

#[test]
fn a_rotation_through_a_point_has_its_axis_there_and_no_pitch() {
    // rotation by 2π/3 about (1, 1, 1) through (0, 0, 3): the axis point closest to the origin
    // is (0, 0, 3) − ((0, 0, 3)·û)û = (0, 0, 3) − (1, 1, 1) = (−1, −1, 2)
    let m = rotation_about(
        v([1, 1, 1]),
        Angle::pi_fraction(2, 3).unwrap(),
        v([0, 0, 3]),
    )
    .unwrap();
    let p = screw_params(&m).unwrap();
    assert_eq!(p.kind, ScrewKind::Rotation);
    assert_eq!(p.point, v([-1, -1, 2]));
    assert_eq!(p.pitch, Pitch::Zero);
    assert_eq!(p.displacement, r(0));
    assert_eq!(
        (p.cos.clone(), p.angle),
        (q(-1, 2), Some(Angle::pi_fraction(2, 3).unwrap()))
    );
}

#[test]
fn edge_cases_have_their_documented_screws() {
    let id = screw_params(&DualQuaternion::<Real>::identity()).unwrap();
    assert_eq!(
        (id.kind, id.direction.clone(), id.pitch.clone()),
        (ScrewKind::Identity, v([0, 0, 1]), Pitch::Zero)
    );
    let t = screw_params(&translation(v([0, -2, 0]))).unwrap();
    assert_eq!(
        (
            t.kind,
            t.direction.clone(),
            t.displacement.clone(),
            t.pitch.clone()
        ),
        (ScrewKind::Translation, v([0, -1, 0]), r(2), Pitch::Infinite)
    );
    assert_eq!(t.pitch_f64(), f64::INFINITY);
    // a half turn about (−1, 0, 0) with displacement 4 is the half turn about (1, 0, 0) with −4
    let half = screw(
        v([-1, 0, 0]),
        Angle::pi_fraction(1, 1).unwrap(),
        r(4),
        v([0, 1, 0]),
    )
    .unwrap();
    let p = screw_params(&half).unwrap();
    assert_eq!(
        (p.direction.clone(), p.displacement.clone()),
        (v([1, 0, 0]), r(-4))
    );
    assert_eq!(p, screw_params(&-&half).unwrap());
}

proptest! {
    #![proptest_config(proptest::test_runner::Config::with_cases(16))]

    /// On random exact motions (one rotation, then a translation: a product of several random
    /// rotations needs square roots of fields past the default degree limit): the
    /// decomposition's axis is a line the motion slides along by h, its parts are consistent,
    /// and q and −q agree.
    #[test]
    fn the_axis_slides_along_itself(
        m in (rotation_spec(), point_rational())
            .prop_map(|(r, translation)| Motion { rotations: vec![r], translation })
    ) {
        let alpha = m.build::<Real>().unwrap();
        let p = screw_params(&alpha).unwrap();
        let dot = |a: &Vector3<Real>, b: &Vector3<Real>| a[0].clone() * &b[0] + &(a[1].clone() * &b[1]) + &(a[2].clone() * &b[2]);
        prop_assert_eq!(dot(&p.direction, &p.direction), r(1));
        prop_assert_eq!(dot(&p.point, &p.direction), r(0));
        prop_assert_eq!(p.cos.clone() * &p.cos + &(p.sin.clone() * &p.sin), r(1));
        let on_axis = |s: i64| std::array::from_fn::<Real, 3, _>(|i| p.point[i].clone() + &(p.direction[i].clone() * &r(s)));
        for s in [0, 1] {
            let moved = transform_point(&alpha, on_axis(s)).unwrap();
            let expect: Vector3<Real> = std::array::from_fn(|i| on_axis(s)[i].clone() + &(p.direction[i].clone() * &p.displacement));
            prop_assert_eq!(moved, expect);
        }
        prop_assert_eq!(&screw_params(&-&alpha).unwrap(), &p);
        if let Some(angle) = p.angle {
            if p.kind != ScrewKind::Identity && p.kind != ScrewKind::Translation {
                let back = screw(p.direction.clone(), angle, p.displacement.clone(), p.point.clone()).unwrap();
                prop_assert!(same_motion(&back, &alpha));
            }
        }
        // the f64 run of the same decomposition agrees with the exact one
        let f = screw_params(&m.build::<f64>().unwrap()).unwrap();
        // (a half turn's sign may fall either way in f64, so |h|)
        prop_assert!((f.displacement.abs() - p.displacement.to_f64().abs()).abs() < 1e-9);
        prop_assert!((f.cos - p.cos.to_f64()).abs() < 1e-9);
    }
}

#[test]
fn integer_powers_are_exact() {
    let a = first_then(
        &rotation(v([1, 2, 3]), Angle::pi_fraction(2, 7).unwrap()).unwrap(),
        &translation([q(1, 2), r(-1), r(4)]),
    );
    for n in [1, 2, 5, 13] {
        let product = &pow_int(&a, n).unwrap() * &pow_int(&a, -n).unwrap();
        assert_eq!(product, DualQuaternion::identity(), "n = {n}");
    }
    let mut by_hand = DualQuaternion::identity();
    for _ in 0..5 {
        by_hand = &by_hand * &a;
    }
    assert_eq!(pow_int(&a, 5).unwrap(), by_hand);
    assert_eq!(pow_int(&a, -1).unwrap(), inverse(&a).unwrap());
    // traced = untraced, one power step
    let mut d = Derivation::new();
    assert_eq!(
        pow_int_with(&a, 3, &names::POW_INT, &mut d).unwrap(),
        pow_int(&a, 3).unwrap()
    );
    assert_eq!(d.steps().len(), 1);
    assert_eq!(d.steps()[0].operation, Operation::Power);
}

#[test]
fn cube_root_of_a_rotation_by_two_fifths_of_pi() {
    // the axis (1, 2, 3) has length √14; the cube root rotates by 2π/15 about the same axis
    let a = rotation(v([1, 2, 3]), Angle::pi_fraction(2, 5).unwrap()).unwrap();
    let root = pow_rational(&a, &rational(1, 3)).unwrap();
    assert_eq!(pow_int(&root, 3).unwrap(), a);
    let mut d = Derivation::new();
    let traced = pow_rational_with(&a, &rational(1, 3), &names::POW_RATIONAL, &mut d).unwrap();
    assert_eq!(traced, root);
    assert_eq!(
        d.latex_fragments(),
        [format!(
            r"\alpha^{{t}} = \alpha^{{\frac{{1}}{{3}}}} = {}",
            exactdq::render::latex(&root)
        )]
    );
    assert_eq!(
        root,
        rotation(v([1, 2, 3]), Angle::pi_fraction(2, 15).unwrap()).unwrap()
    );
    // and of a screw: the angle and the displacement are divided by three
    let s = screw(
        v([1, 2, 3]),
        Angle::pi_fraction(2, 5).unwrap(),
        r(6),
        v([1, 0, 0]),
    )
    .unwrap();
    let s_root = pow_rational(&s, &rational(1, 3)).unwrap();
    assert_eq!(pow_int(&s_root, 3).unwrap(), s);
    let p = screw_params(&s_root).unwrap();
    assert_eq!(
        (p.angle, p.displacement),
        (Some(Angle::pi_fraction(2, 15).unwrap()), r(2))
    );
    // t = 2/3, then 3/2 of it: back to the screw (as a motion)
    let two_thirds = pow_rational(&s, &rational(2, 3)).unwrap();
    assert!(same_motion(
        &pow_rational(&two_thirds, &rational(3, 2)).unwrap(),
        &s
    ));
}

#[test]
fn the_f64_interpolation_agrees_with_the_exact_powers() {
    let s = screw(
        v([2, -1, 2]),
        Angle::pi_fraction(4, 5).unwrap(),
        q(7, 2),
        v([0, 3, 1]),
    )
    .unwrap();
    let f: DualQuaternion<f64> =
        DualQuaternion::from_coefficients(s.coefficients().map(|c| c.to_f64()));
    for (n, d) in [(1, 3), (1, 2), (-3, 4), (5, 2)] {
        let exact = pow_rational(&s, &rational(n, d)).unwrap();
        let float = pow_f64(&f, n as f64 / d as f64).unwrap();
        let id = DualQuaternion::identity();
        let path = sclerp(&id, &f, n as f64 / d as f64).unwrap();
        for (e, (x, y)) in exact
            .coefficients()
            .iter()
            .zip(float.coefficients().into_iter().zip(path.coefficients()))
        {
            assert!((e.to_f64() - x).abs() < 1e-13, "{n}/{d}");
            assert!((e.to_f64() - y).abs() < 1e-13, "{n}/{d}");
        }
    }
    // log(exp(x)) = x for a pure x with |a| < π/2
    let x = DualQuaternion::from_coefficients([0.0, 0.3, -0.2, 1.1, 0.0, 2.0, 0.5, -1.0]);
    let back = log(&exp(&x)).unwrap();
    for (a, b) in back.coefficients().iter().zip(x.coefficients()) {
        assert!((a - b).abs() < 1e-14);
    }
    // endpoints, equal motions, a ↔ −a
    let g = screw([1.0, 0.0, 0.0], Angle::degrees(100), -2.0, [0.0, 1.0, 0.0]).unwrap();
    assert_eq!(sclerp(&f, &g, 0.0).unwrap(), f);
    assert_eq!(sclerp(&f, &g, 1.0).unwrap(), g);
    assert_eq!(sclerp(&g, &g, 0.7).unwrap(), g);
    assert_eq!(sclerp(&f, &-&g, 0.4).unwrap(), sclerp(&f, &g, 0.4).unwrap());
}

#[test]
fn bad_input_gets_typed_errors() {
    let a = Angle::pi_fraction(1, 2).unwrap();
    assert_eq!(
        screw(v([0, 0, 0]), a, r(1), v([1, 0, 0])).unwrap_err(),
        Error::ZeroAxis
    );
    let e = screw_from_moment(v([0, 0, 1]), a, r(1), v([1, 0, 1])).unwrap_err();
    assert!(matches!(e, Error::InvalidMoment { .. }), "{e}");
    assert!(e.to_string().contains("not perpendicular"), "{e}");
    let two = DualQuaternion::identity().scale(&r(2));
    let e = screw_params(&two).unwrap_err();
    assert!(matches!(e, Error::NotUnit { .. }), "{e}");
    assert!(matches!(
        pow_rational(&two, &rational(1, 2)),
        Err(Error::NotUnit { .. })
    ));
    // cos(θ/2) = 3/5 is no rotation by a rational multiple of π
    let odd = rotation_cos_sin_half(v([1, 0, 0]), q(3, 5), q(4, 5)).unwrap();
    let e = pow_rational(&odd, &rational(1, 2)).unwrap_err();
    assert!(matches!(e.root(), Error::NoExactPower { .. }), "{e}");
    assert!(e.to_string().contains("pow_f64"), "{e}");
    // but its integer powers are fine, and its f64 root squares back
    assert!(pow_int(&odd, 4).unwrap().is_unit());
    let f = DualQuaternion::from_coefficients(odd.coefficients().map(|c| c.to_f64()));
    let root = pow_f64(&f, 0.5).unwrap();
    let back = &root * &root;
    assert!(
        back.coefficients()
            .iter()
            .zip(f.coefficients())
            .all(|(a, b)| (a - b).abs() < 1e-15)
    );
    assert!(sclerp(&f, &f.scale(&3.0), 0.5).is_err());
}

#[test]
fn the_traced_screws_and_powers_record_valid_latex() {
    let (u, p, a) = (
        v([0, 0, 2]),
        v([1, 0, 0]),
        Angle::pi_fraction(1, 2).unwrap(),
    );
    let mut d = Derivation::new();
    let traced = screw_with(u.clone(), a, r(3), p.clone(), &names::SCREW, &mut d).unwrap();
    assert_eq!(traced, screw(u.clone(), a, r(3), p).unwrap());
    assert_eq!(d.steps().len(), 1);
    assert_eq!(d.steps()[0].operation, Operation::Screw);
    // the moment form, and a power: every fragment and the align block are valid LaTeX
    let m = v([0, -2, 0]);
    let by_moment =
        screw_from_moment_with(u, a, r(3), m, &names::SCREW_FROM_MOMENT, &mut d).unwrap();
    assert_eq!(by_moment, traced);
    pow_int_with(&traced, -2, &names::POW_INT, &mut d).unwrap();
    let latex = d.latex_fragments();
    assert!(
        latex[0].starts_with(r"\alpha = \cos\left(\frac{\Theta}{2}\right)"),
        "{}",
        latex[0]
    );
    assert!(latex[1].contains(r"\varepsilon m\right)"), "{}", latex[1]);
    assert!(
        latex[2].starts_with(r"\alpha^{n} = \alpha^{-2} = "),
        "{}",
        latex[2]
    );
    crate::validators::check::katex_check(&latex);
    let block = d.to_align(&exactdq::render::RenderOptions::default());
    crate::validators::check::katex_check(&[block]);
}

/// A record value with a closed-form field renders as `(name = value, …)` in text and LaTeX,
/// and flattens field by field in the step JSON (with a `fields` list saying which is which).
#[test]
fn record_and_closed_form_values_render_in_every_output() {
    use exactdq::formula::{Formula, Symbol};
    use exactdq::render::RenderOptions;
    use exactdq::trace::{Label, Step, Value};
    let pitch = Formula::frac(
        Formula::int(15),
        Formula::product([
            Formula::int(2),
            Formula::sym(Symbol::spelled(r"\pi", "pi", "π")),
        ]),
    );
    let record = Value::Record(vec![
        ("direction".to_string(), Value::Vector(v([0, 0, 1]))),
        ("displacement".to_string(), Value::Scalar(q(5, 2))),
        (
            "pitch".to_string(),
            Value::Formula(pitch, 15.0 / (2.0 * std::f64::consts::PI)),
        ),
    ]);
    assert_eq!(record.kind(), "record");
    assert_eq!(record.coefficients().len(), 4); // the vector and the scalar
    let mut d = Derivation::new();
    d.push(Step::new(Label::user("s"), Operation::Chasles, record));
    let text = d.to_text(&RenderOptions::default());
    assert_eq!(
        text.trim_end(),
        "s = (direction = (0, 0, 1), displacement = 5/2, pitch = 15/(2π))"
    );
    let latex = d.latex_fragments();
    assert_eq!(
        latex[0],
        r"s = \left(\mathrm{direction} = \left(0, 0, 1\right), \mathrm{displacement} = \frac{5}{2}, \mathrm{pitch} = \frac{15}{2\pi}\right)"
    );
    let json = d.to_json();
    let doc: exactdq::render::json::Document =
        serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}\n{json}"));
    let s = &doc.steps[0];
    assert_eq!(s.operation, "chasles");
    assert_eq!(s.exact, ["0", "0", "1", "5/2", "15/(2*pi)"]);
    assert_eq!(s.float, [0.0, 0.0, 1.0, 2.5, 2.3873241463784303].map(Some));
    let fields: Vec<(&str, &str, usize)> = s
        .fields
        .iter()
        .flatten()
        .map(|f| (f.name.as_str(), f.kind.as_str(), f.count))
        .collect();
    assert_eq!(
        fields,
        [
            ("direction", "vector", 3),
            ("displacement", "scalar", 1),
            ("pitch", "formula", 1)
        ]
    );
    assert!(
        json.contains(
            "\"name\": \"pitch\",\n          \"kind\": \"formula\",\n          \"count\": 1"
        ),
        "{json}"
    );
}

#[test]
fn f64_screw_params_refuses_non_units_and_nan() {
    let turn = rotation_cos_sin_half([0.0, 0.0, 1.0], 0.6, 0.8).unwrap();
    assert!(screw_params(&turn).is_ok());
    let mut off = turn.clone();
    off.dual.w = 1e-6; // r·d = 6e-7, beyond the tolerance 1e-9
    let mut nan = turn.clone();
    nan.real.w = f64::NAN;
    for bad in [turn.scale(&1.001), off, nan] {
        let e = screw_params(&bad).unwrap_err();
        assert!(matches!(e, Error::NotUnit { .. }), "{e}");
    }
}

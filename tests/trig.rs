//! Exact trigonometry on the general scalar `Real`: identities for every angle pπ/q with q ≤ 24,
//! rotations by 2π/q composed q times, agreement with f64, the radical forms, degrees, limits.

use exactdq::formula::definitions;
use exactdq::geometry::{Angle, first_then, rotation};
use exactdq::render::{latex, plain};
use exactdq::scalar::{Limits, Real};
use exactdq::{DualQuaternion, Error, Quaternion, ToF64, Trig};

fn r(n: i64) -> Real {
    Real::from(n)
}

fn q(n: i64, d: i64) -> Real {
    Real::rational(n, d)
}

fn sqrt(x: Real) -> Real {
    x.sqrt().expect("a non-negative radicand")
}

fn cos_sin(p: i64, q: i64) -> (Real, Real) {
    Real::try_cos_sin_pi(p, q).unwrap_or_else(|e| panic!("cos, sin of {p}π/{q}: {e}"))
}

#[test]
fn pythagoras_and_double_angles_for_every_q_up_to_24() {
    for d in 1..=24 {
        for n in 0..2 * d {
            let (c, s) = cos_sin(n, d);
            assert_eq!(
                c.clone() * &c + s.clone() * &s,
                r(1),
                "cos² + sin² at {n}π/{d}"
            );
            let (c2, s2) = cos_sin(2 * n, d);
            assert_eq!(c2, r(2) * &c * &c - r(1), "cos 2x at {n}π/{d}");
            assert_eq!(s2, r(2) * &s * &c, "sin 2x at {n}π/{d}");
            // the one-value constructors agree with the pair
            assert_eq!(Real::cos_pi(n, d).unwrap(), c, "cos({n}π/{d})");
            assert_eq!(Real::sin_pi(n, d).unwrap(), s, "sin({n}π/{d})");
        }
    }
}

/// |exact − f64| within a few units in the last place (the f64 angle itself is rounded).
fn assert_close(exact: &Real, float: f64, what: &str) {
    let x = exact.to_f64();
    assert!(
        (x - float).abs() <= 4.0 * f64::EPSILON,
        "{what}: exact {x} vs f64 {float}"
    );
}

#[test]
fn values_agree_with_f64() {
    for d in 1..=24 {
        for n in -d..=2 * d {
            let (c, s) = cos_sin(n, d);
            // the f64 angle, reduced into [−π, π] exactly first (its rounding error grows with x)
            let k = (n + d).rem_euclid(2 * d) - d;
            let x = k as f64 * std::f64::consts::PI / d as f64;
            assert_close(&c, x.cos(), &format!("cos({n}π/{d})"));
            assert_close(&s, x.sin(), &format!("sin({n}π/{d})"));
        }
    }
    // exact zeros are exact
    assert_eq!(cos_sin(1, 2).0.to_f64(), 0.0);
    assert_eq!(cos_sin(1, 1).1.to_f64(), 0.0);
}

#[test]
fn rotation_by_a_q_th_turn_composed_q_times_is_minus_one() {
    let axis = [r(1), r(2), r(2)];
    let minus_one = DualQuaternion {
        real: Quaternion {
            w: r(-1),
            x: r(0),
            y: r(0),
            z: r(0),
        },
        dual: Quaternion {
            w: r(0),
            x: r(0),
            y: r(0),
            z: r(0),
        },
    };
    for d in 1..=24 {
        let turn = rotation(axis.clone(), Angle::pi_fraction(2, d).unwrap()).unwrap();
        let mut acc = turn.clone();
        for _ in 1..d {
            acc = first_then(&acc, &turn);
        }
        assert_eq!(acc, minus_one, "rotation by 2π/{d}, {d} times");
    }
}

#[test]
fn radical_forms() {
    let half = q(1, 2);
    // cos(π/8) = √(2 + √2)/2
    assert_eq!(Real::cos_pi(1, 8).unwrap(), sqrt(r(2) + sqrt(r(2))) * &half);
    // cos(2π/3) = −1/2, cos(π/6) = √3/2, cos(π/12) = (√6 + √2)/4
    assert_eq!(Real::cos_pi(2, 3).unwrap(), q(-1, 2));
    assert_eq!(Real::cos_pi(1, 6).unwrap(), sqrt(r(3)) * &half);
    assert_eq!(
        Real::cos_pi(1, 12).unwrap(),
        (sqrt(r(6)) + sqrt(r(2))) * q(1, 4)
    );
    // cos(2π/5) = (√5 − 1)/4, sin(π/5) = √(10 − 2√5)/4, sin(2π/5) = √(10 + 2√5)/4
    assert_eq!(Real::cos_pi(2, 5).unwrap(), (sqrt(r(5)) - r(1)) * q(1, 4));
    assert_eq!(
        Real::sin_pi(1, 5).unwrap(),
        sqrt(r(10) - r(2) * sqrt(r(5))) * q(1, 4)
    );
    assert_eq!(
        Real::sin_pi(2, 5).unwrap(),
        sqrt(r(10) + r(2) * sqrt(r(5))) * q(1, 4)
    );
    // cos(π/16) = √(2 + √(2 + √2))/2
    assert_eq!(
        Real::cos_pi(1, 16).unwrap(),
        sqrt(r(2) + sqrt(r(2) + sqrt(r(2)))) * &half
    );
    // 16·cos(2π/17) = −1 + √17 + √(34 − 2√17) + 2√(17 + 3√17 − √(34 − 2√17) − 2√(34 + 2√17))
    let s17 = sqrt(r(17));
    let a = sqrt(r(34) - r(2) * &s17);
    let b = sqrt(r(34) + r(2) * &s17);
    let inner = sqrt(r(17) + r(3) * &s17 - &a - &(r(2) * b));
    let gauss = (r(-1) + &s17 + &a + &(r(2) * inner)) * q(1, 16);
    assert_eq!(Real::cos_pi(2, 17).unwrap(), gauss);
    // radicals, not a number field, for constructible angles
    for d in [1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 16, 17, 20, 24] {
        let (c, s) = cos_sin(1, d);
        assert!(definitions([&c, &s]).is_empty(), "π/{d} in radicals");
    }
}

#[test]
fn renderings() {
    let (c, s) = cos_sin(1, 4);
    assert_eq!(latex(&c), r"\frac{\sqrt{2}}{2}");
    assert_eq!(plain(&s), "sqrt(2)/2");
    assert_eq!(plain(&Real::cos_pi(1, 8).unwrap()), "sqrt(2 + sqrt(2))/2");
    assert_eq!(
        plain(&Real::sin_pi(1, 5).unwrap()),
        "sqrt(10 - 2*sqrt(5))/4"
    );
    assert_eq!(
        latex(&Real::cos_pi(1, 12).unwrap()),
        r"\frac{\sqrt{2}}{4} + \frac{\sqrt{6}}{4}"
    );
    let c7 = Real::cos_pi(2, 7).unwrap();
    assert_eq!(plain(&c7), "c");
    let d = definitions([&c7]);
    assert_eq!(plain(&d[0].formulas()[0]), "c = cos(2*pi/7)");
    assert_eq!(plain(&d[0].equation), "8*c^3 + 4*c^2 - 4*c - 1 = 0");
    assert_eq!(latex(&d[0].formulas()[0]), r"c = \cos\frac{2\pi}{7}");
}

#[test]
fn number_fields_for_the_rest() {
    // cos(2π/7) = c with 8c³ + 4c² − 4c − 1 = 0
    let c = Real::cos_pi(2, 7).unwrap();
    assert_eq!(
        r(8) * &c * &c * &c + r(4) * &c * &c - r(4) * &c - r(1),
        r(0)
    );
    assert_eq!(c.degree(), 3);
    // cos(2π/9): 8c³ − 6c + 1 = 0
    let c = Real::cos_pi(2, 9).unwrap();
    assert_eq!(r(8) * &c * &c * &c - r(6) * &c + r(1), r(0));
    // values of different cyclotomic fields combine (ℚ(θ_7) and ℚ(θ_9) in ℚ(θ_63))
    let x = Real::cos_pi(2, 7).unwrap() + Real::cos_pi(2, 9).unwrap();
    let want = (2.0 * std::f64::consts::PI / 7.0).cos() + (2.0 * std::f64::consts::PI / 9.0).cos();
    assert_close(&x, want, "cos(2π/7) + cos(2π/9)");
    // √7 lies in ℚ(cos(π/14)): a prime root that is an element, not a generator
    let (c14, _) = cos_sin(1, 14);
    let s7 = sqrt(r(7));
    let y = c14.clone() + &s7;
    assert_eq!(y.degree(), c14.degree());
}

#[test]
fn degrees_are_angles() {
    let a = Angle::degrees(23);
    let (c, s) = cos_sin(a.numer(), a.denom());
    assert_eq!(c.clone() * &c + s.clone() * &s, r(1));
    let x = 23f64.to_radians();
    assert_close(&c, x.cos(), "cos 23°");
    assert_close(&s, x.sin(), "sin 23°");
    // ℚ(cos 23°, sin 23°) is the real subfield of ℚ(ζ_360), degree 48
    assert_eq!(c.degree(), 48);
    // a rotation by 23° and one by −23° cancel; two by 23° make one by 46°
    let axis = [r(1), r(2), r(2)];
    let plus = rotation(axis.clone(), Angle::degrees(23)).unwrap();
    let minus = rotation(axis.clone(), Angle::degrees(-23)).unwrap();
    let one = first_then(&plus, &minus);
    assert_eq!(one.real.w, r(1));
    assert_eq!(one.real.x, r(0));
    let twice = rotation(axis, Angle::degrees(46)).unwrap();
    assert_eq!(first_then(&plus, &plus), twice);
}

#[test]
fn limits_and_bad_angles() {
    // cos(π/65537) needs degree 32768: refused at once, naming the value
    let e = Real::cos_pi(1, 65537).unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
    let text = e.to_string();
    assert!(
        text.contains("cos(π/65537)") && text.contains("Limits::max_degree = 256"),
        "{text}"
    );
    // cos and sin of π/263 in ℚ(ζ_1052)⁺, degree 262
    let e = Real::try_cos_sin_pi(1, 263).unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
    // a huge prime denominator answers at once too
    assert!(Real::try_cos_sin_pi(1, 2_305_843_009_213_693_951).is_err());
    assert!(matches!(
        Real::try_cos_sin_pi(1, 0),
        Err(Error::InvalidAngle { .. })
    ));
    assert!(matches!(
        Real::cos_pi(3, 0),
        Err(Error::InvalidAngle { .. })
    ));
    // with a tighter limit, even π/7 is refused
    let tight = Limits {
        max_degree: 4,
        ..Limits::current()
    };
    let e = Limits::with(tight, || Real::try_cos_sin_pi(1, 7)).unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
    assert!(Limits::with(tight, || Real::try_cos_sin_pi(1, 8)).is_ok());
}

/// cos(2π/257) by Gauss periods: degree 128; seconds in a release build,
/// so not part of the default run (`cargo test --release -- --ignored trig::fermat_257`).
#[test]
#[ignore]
fn fermat_257() {
    let c = Real::cos_pi(2, 257).unwrap();
    assert_eq!(c.degree(), 128);
    assert_close(
        &c,
        (2.0 * std::f64::consts::PI / 257.0).cos(),
        "cos(2π/257)",
    );
    // 2cos(2π/257) is a root of Ψ_257: check 2c through the Dickson relation 2cos(2·x) = (2c)² − 2
    let c2 = Real::cos_pi(4, 257).unwrap();
    assert_eq!(c2, r(2) * &c * &c - r(1));
}

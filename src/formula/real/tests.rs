use super::*;
use crate::render::{latex, plain};

fn r(n: i64) -> Real {
    Real::from(n)
}

fn both(x: &Real) -> (String, String) {
    (latex(x), plain(x))
}

#[test]
fn rationals_and_prime_roots() {
    assert_eq!(both(&r(0)), ("0".into(), "0".into()));
    assert_eq!(
        both(&Real::rational(-3, 4)),
        (r"-\frac{3}{4}".into(), "-3/4".into())
    );
    let x = Real::sqrt_of(3) * Real::rational(1, 2);
    assert_eq!(both(&x), (r"\frac{\sqrt{3}}{2}".into(), "sqrt(3)/2".into()));
    // √2·√3 merges into √6, coefficient first
    let y = Real::sqrt_of(2) * Real::sqrt_of(3) * r(3);
    assert_eq!(both(&y), (r"3\sqrt{6}".into(), "3*sqrt(6)".into()));
    // (√2 + √3)² = 5 + 2√6
    let s = Real::sqrt_of(2) + Real::sqrt_of(3);
    assert_eq!(plain(&(s.clone() * &s)), "5 + 2*sqrt(6)");
    // basis order: 1, √2, √3, √6
    let z = r(1) + Real::sqrt_of(6) - Real::sqrt_of(3) * Real::rational(3, 4) + Real::sqrt_of(2);
    assert_eq!(plain(&z), "1 + sqrt(2) - 3*sqrt(3)/4 + sqrt(6)");
    assert_eq!(latex(&z), r"1 + \sqrt{2} - \frac{3\sqrt{3}}{4} + \sqrt{6}");
    assert_eq!(z.to_string(), plain(&z));
}

#[test]
fn nested_roots() {
    let c8 = Real::cos_pi(1, 8).unwrap();
    assert_eq!(
        both(&c8),
        (
            r"\frac{\sqrt{2 + \sqrt{2}}}{2}".into(),
            "sqrt(2 + sqrt(2))/2".into()
        )
    );
    // sin(π/8) = √(2 − √2)/2, shown as one root
    assert_eq!(plain(&Real::sin_pi(1, 8).unwrap()), "sqrt(2 - sqrt(2))/2");
    // cos(π/16) = √(2 + √(2 + √2))/2
    assert_eq!(
        latex(&Real::cos_pi(1, 16).unwrap()),
        r"\frac{\sqrt{2 + \sqrt{2 + \sqrt{2}}}}{2}"
    );
    // cos(2π/5) = (√5 − 1)/4 and sin(2π/5) = √(10 + 2√5)/4
    assert_eq!(plain(&Real::cos_pi(2, 5).unwrap()), "-1/4 + sqrt(5)/4");
    assert_eq!(
        latex(&Real::sin_pi(2, 5).unwrap()),
        r"\frac{\sqrt{10 + 2\sqrt{5}}}{4}"
    );
    assert_eq!(
        plain(&Real::sin_pi(1, 5).unwrap()),
        "sqrt(10 - 2*sqrt(5))/4"
    );
}

#[test]
fn named_generator() {
    let c = Real::cos_pi(2, 7).unwrap();
    assert_eq!(both(&c), ("c".into(), "c".into()));
    let c2 = Real::cos_pi(4, 7).unwrap(); // cos(4π/7) = 2c² − 1
    assert_eq!(both(&c2), ("-1 + 2 c^2".into(), "-1 + 2*c^2".into()));
    let d = c.definitions();
    assert_eq!(d.len(), 1);
    assert_eq!(latex(&d[0].formulas()[0]), r"c = \cos\frac{2\pi}{7}");
    assert_eq!(plain(&d[0].formulas()[0]), "c = cos(2*pi/7)");
    assert_eq!(latex(&d[0].equation), "8 c^3 + 4 c^2 - 4 c - 1 = 0");
    assert_eq!(plain(&d[0].equation), "8*c^3 + 4*c^2 - 4*c - 1 = 0");
    assert_eq!(d[0].root_index, 2);
    assert!((d[0].approximation - (std::f64::consts::TAU / 7.0).cos()).abs() < 1e-12);
    // one definition per field
    assert_eq!(definitions([&c, &c2, &Real::sqrt_of(2)]).len(), 1);
    // cos(π/7) lives in ℚ(cos(2π/7)) (it prints as cos_pi's value does), sin(π/7) in
    // ℚ(cos(π/14))
    let (cos, sin) = <Real as crate::scalar::Trig>::try_cos_sin_pi(1, 7).unwrap();
    assert_eq!(both(&cos), both(&Real::cos_pi(1, 7).unwrap()));
    let d = definitions([&cos]);
    assert_eq!(plain(&d[0].formulas()[0]), "c = cos(2*pi/7)");
    let d = definitions([&sin]);
    assert_eq!(plain(&d[0].formulas()[0]), "c = cos(pi/14)");
}

#[test]
fn invalid_values() {
    let bad = Real::rational(1, 0);
    assert_eq!(plain(&bad), "invalid");
    assert!(
        bad.to_string()
            .starts_with("invalid value: division by zero"),
        "{bad}"
    );
}

#[test]
fn user_roots() {
    use crate::scalar::poly::Poly;
    // the plastic number: θ³ = θ + 1, the only real root
    let t = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    assert_eq!(both(&t), (r"\theta".into(), "theta".into()));
    assert_eq!(plain(&(t.clone() * &t - r(1))), "-1 + theta^2");
    let d = t.definitions();
    assert_eq!(d[0].value, None);
    assert_eq!(latex(&d[0].equation), r"\theta^3 - \theta - 1 = 0");
    assert_eq!(plain(&d[0].equation), "theta^3 - theta - 1 = 0");
    assert_eq!((d[0].root_index, d[0].real_roots), (0, 1));
    assert!((d[0].approximation - 1.324_717_957_244_746).abs() < 1e-6);
    // the definition names the root: plain syntax that parses back, and words
    assert_eq!(
        plain(&d[0].formulas()[0]),
        "theta = root_of(theta^3 - theta - 1, 0)"
    );
    assert_eq!(
        latex(&d[0].formulas()[0]),
        r"\theta = \operatorname{root\_of}\left(\theta^3 - \theta - 1, 0\right)"
    );
    assert_eq!(d[0].which_root(), "the real root");
    // a non-monic polynomial is shown as given: θ = ∛(3/2), the real root of 2θ³ − 3
    let u = Real::root_of(&Poly::from_ints(&[-3, 0, 0, 2]), 0).unwrap();
    assert_eq!(plain(&u), "theta");
    assert_eq!(plain(&(u.clone() * Real::rational(3, 1))), "3*theta");
    let d = u.definitions();
    assert_eq!(plain(&d[0].equation), "2*theta^3 - 3 = 0");
    assert_eq!(d[0].root_index, 0);
    assert_eq!(d[0].approximation, 1.5f64.cbrt());
    // quadratics are radicals: the larger root of 2θ² − 3 is √6/2, with no generator
    let v = Real::root_of(&Poly::from_ints(&[-3, 0, 2]), 1).unwrap();
    assert_eq!(plain(&v), "sqrt(6)/2");
    assert!(v.definitions().is_empty());
}

#[test]
fn dual_quaternions_of_reals() {
    use crate::geometry::{Angle, rotation};
    // the rotation by π/4 about z: cos(π/8) + sin(π/8) k
    let axis = [r(0), r(0), r(1)];
    let a = rotation(axis, Angle::pi_fraction(1, 4).unwrap()).unwrap();
    assert_eq!(plain(&a), "sqrt(2 + sqrt(2))/2 + sqrt(2 - sqrt(2))/2*k");
    assert_eq!(
        latex(&a),
        r"\frac{\sqrt{2 + \sqrt{2}}}{2} + \frac{\sqrt{2 - \sqrt{2}}}{2} k"
    );
}

#[test]
fn quadratic_subfields_of_cyclotomic_fields_show_radicals() {
    // √7 lies in ℚ(cos(π/14)); so does 1/2 + 3√7/4
    let (c, s) = <Real as crate::scalar::Trig>::try_cos_sin_pi(1, 7).unwrap();
    let seven = Real::sqrt_of(7);
    let x = (c.clone() * &c + s.clone() * &s) * Real::rational(1, 2)
        + seven.clone() * Real::rational(3, 4)
        + c.clone() * r(0);
    // bring x into the cyclotomic field: add and subtract c
    let x = x + &c - &c;
    assert!(x.degree() > 2, "{x:?}");
    assert_eq!(plain(&x), "1/2 + 3*sqrt(7)/4");
    let seven = seven.clone() + &c - &c;
    assert_eq!(latex(&seven), r"\sqrt{7}");
    assert!(seven.definitions().is_empty());
    // a value of no quadratic subfield keeps the generator
    assert_eq!(plain(&Real::cos_pi(2, 7).unwrap()), "c");
}

#[test]
fn square_content_of_a_shown_radicand_comes_out() {
    // √c is stored as √(2θ)/2 (radicands are integral over θ = 2c): shown as √c, not √(4c)/2
    let c = Real::cos_pi(2, 7).unwrap();
    let root = c.sqrt().unwrap();
    assert_eq!(both(&root), (r"\sqrt{c}".into(), "sqrt(c)".into()));
    let three = (&c * &r(3)).sqrt().unwrap();
    assert_eq!(plain(&three), "sqrt(3*c)");
    // √(c/2) = √θ/2: the radicand θ = 2c has no square content, so it stays
    let half = (&c * &Real::rational(1, 2)).sqrt().unwrap();
    assert_eq!(plain(&half), "sqrt(2*c)/2");
    // and the value printed is the value: 4·(√c)² = 4c
    assert_eq!(&root * &root, c);
}

mod quadratic_plain_is_the_formula {
    use super::super::quadratic_plain;
    use crate::render::plain;
    use crate::scalar::Real;
    use num_bigint::BigInt;
    use proptest::prelude::*;

    fn value(a: (i64, i64), b: (i64, i64), p: i64, big: u32) -> Real {
        let scale = Real::from(BigInt::from(10).pow(big));
        let q = |(n, d): (i64, i64)| Real::rational(n, d.max(1));
        q(a) * &scale + q(b) * Real::sqrt_of(p)
    }

    proptest! {
        #[test]
        fn for_every_value_of_q_and_q_sqrt_p(
            an in -40i64..40, ad in 1i64..30, bn in -40i64..40, bd in 1i64..30,
            p in prop::sample::select(vec![2i64, 3, 5, 6, 7, 10, 11, 13, 97]),
            big in prop::sample::select(vec![0u32, 0, 0, 25]),
        ) {
            let x = value((an, ad), (bn, bd), p, big);
            match quadratic_plain(&x) {
                Some(fast) => prop_assert_eq!(fast, plain(&x)),
                // √6 and √10 are two generators' product: the formula's case
                None => prop_assert!(p == 6 || p == 10, "{x:?} took the formula"),
            }
        }
    }

    #[test]
    fn the_everyday_values_take_the_fast_path() {
        for (x, want) in [
            (Real::from(0), "0"),
            (Real::rational(-7, 2), "-7/2"),
            (Real::sqrt_of(3) * Real::rational(1, 2), "sqrt(3)/2"),
            (
                Real::rational(-1, 6) - Real::sqrt_of(3) * Real::rational(3, 4),
                "-1/6 - 3*sqrt(3)/4",
            ),
            (Real::from(2) - Real::sqrt_of(3), "2 - sqrt(3)"),
            (Real::sqrt_of(3) * Real::from(5), "5*sqrt(3)"),
        ] {
            assert_eq!(quadratic_plain(&x).as_deref(), Some(want));
            assert_eq!(plain(&x), want);
        }
        // a cyclotomic value takes the formula
        let c = Real::cos_pi(2, 7).unwrap();
        assert_eq!(quadratic_plain(&c), None);
    }
}

//! Bad input gets a typed error with a message that says what was wrong and what to do.

use exactdq::geometry::{Angle, rotation, rotation_about, rotation_cos_sin_half, transform_point};
use exactdq::scalar::Poly;
use exactdq::scalar::{Limits, Real};
use exactdq::{
    DualQuaternion, Error, Field, Limit, Q3, Quadratic, Quaternion, Rational, Sqrt, Trig, rational,
};
use num_bigint::BigInt;

fn q3(n: i64) -> Q3 {
    Q3::from(rational(n, 1))
}

#[test]
fn zero_axis() {
    let e = rotation([q3(0), q3(0), q3(0)], Angle::pi_fraction(1, 3).unwrap()).unwrap_err();
    assert_eq!(e, Error::ZeroAxis);
    assert_eq!(
        e.to_string(),
        "the rotation axis is the zero vector, which has no direction; give a non-zero axis"
    );
}

#[test]
fn axis_length_not_in_the_field() {
    // |(1, 2, 3)| = √14 is not in ℚ(√3)
    let e = rotation([q3(1), q3(2), q3(3)], Angle::pi_fraction(1, 3).unwrap()).unwrap_err();
    assert!(matches!(e.root(), Error::NotInField { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "rotation by π/3 about (1, 2, 3): √(14) is not in ℚ(√3); it needs √14. Use a scalar \
         type whose field contains it"
    );
    // |(1, 1, 1)| = √3 is: the axis is normalised exactly
    let r = rotation([q3(1), q3(1), q3(1)], Angle::pi_fraction(1, 3).unwrap()).unwrap();
    let third_sqrt3 = Q3::new(rational(0, 1), rational(1, 6)); // sin(π/6)/√3 = √3/6
    assert_eq!(r.real.x, third_sqrt3);
}

#[test]
fn angle_not_in_the_field() {
    let e = rotation([q3(0), q3(0), q3(1)], Angle::pi_fraction(1, 4).unwrap()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "rotation by π/4 about (0, 0, 1): cos(π/8) is not in ℚ(√3); it needs √(2 + √2). Use a \
         scalar type whose field contains it"
    );
    let e = rotation([q3(0), q3(0), q3(1)], Angle::pi_fraction(2, 7).unwrap()).unwrap_err();
    assert!(e.to_string().contains("number field of degree 3"), "{e}");
}

#[test]
fn angles_that_cannot_be_made() {
    let e = Angle::pi_fraction(1, 0).unwrap_err();
    assert!(matches!(e, Error::InvalidAngle { .. }));
    assert_eq!(
        e.to_string(),
        "the angle 1π/0 has a zero denominator; write it as p·π/q with q ≠ 0"
    );
    // −π/2⁶³: its reduced denominator does not fit, and the message says so (not "zero")
    let e = Angle::pi_fraction(1, i64::MIN).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the angle 1π/(-9223372036854775808) = -π/9223372036854775808 has the denominator 2⁶³, \
         which does not fit in 64 bits (an Angle keeps p and q as i64); its cosine would need a \
         field of degree 2⁶¹, so give an angle with a smaller denominator"
    );
    // and the trig functions refuse it too, for the size of its field
    assert!(matches!(
        Real::cos_pi(1, i64::MIN),
        Err(Error::LimitExceeded { .. })
    ));
    let e = Angle::pi_fraction(1, i64::MAX).unwrap().half().unwrap_err();
    assert_eq!(
        e.to_string(),
        "the angle π/9223372036854775807 cannot be halved: the half angle's denominator \
         2·9223372036854775807 does not fit in 64 bits (its cosine would need a field of degree \
         beyond 2⁶¹); give an angle with a smaller denominator"
    );
}

#[test]
fn extreme_angles_agree_with_the_trig_functions() {
    // 2⁶³π is a whole number of turns: the angle constructor and every Trig agree
    let a = Angle::pi_fraction(i64::MIN, -1).unwrap();
    assert_eq!(a, Angle::zero());
    assert_eq!(Real::cos_pi(i64::MIN, -1).unwrap(), Real::from(1));
    assert_eq!(
        Rational::try_cos_sin_pi(i64::MIN, -1).unwrap(),
        (rational(1, 1), rational(0, 1))
    );
    // 2⁶³π/3 ≡ −4π/3: cos −1/2, sin √3/2, in ℚ(√3) as in Real
    let a = Angle::pi_fraction(i64::MIN, -3).unwrap();
    assert_eq!((a.numer(), a.denom()), (-4, 3));
    let (c, s) = Q3::try_cos_sin_pi(i64::MIN, -3).unwrap();
    assert_eq!((c.clone(), s.clone()), Q3::try_cos_sin_pi(-4, 3).unwrap());
    assert_eq!(s, Q3::new(rational(0, 1), rational(1, 2)));
    let r = rotation([q3(0), q3(0), q3(1)], a).unwrap();
    assert_eq!(
        r,
        rotation([q3(0), q3(0), q3(1)], Angle::pi_fraction(-4, 3).unwrap()).unwrap()
    );
}

#[test]
fn half_angle_not_on_the_unit_circle() {
    let one = rational(1, 1);
    let e = rotation_cos_sin_half(
        [one.clone(), one.clone() - &one, one.clone() - &one],
        one.clone(),
        one,
    )
    .unwrap_err();
    assert!(matches!(e, Error::NotUnit { .. }));
    assert!(e.to_string().contains("(1, 1)"), "{e}");
}

#[test]
fn non_invertible_values() {
    let zero_real = DualQuaternion::new(Quaternion::<Rational>::zero(), Quaternion::one());
    let e = zero_real.try_inverse().unwrap_err();
    assert!(matches!(e, Error::NotInvertible { .. }));
    assert!(e.to_string().contains("real part is zero"), "{e}");
    assert!(
        e.to_string()
            .starts_with("the dual quaternion (0, 0, 0, 0, 1, 0, 0, 0)"),
        "{e}"
    );
    let e = Quaternion::<Q3>::zero().try_inverse().unwrap_err();
    assert_eq!(
        e.to_string(),
        "the quaternion (0, 0, 0, 0) has no inverse: it is the zero quaternion"
    );
    let e = rational(0, 1).try_inv().unwrap_err();
    assert!(matches!(e, Error::DivisionByZero { .. }));
    assert!(exactdq::scalar::try_rational(1, 0).is_err());
}

#[test]
fn a_non_unit_motion_does_not_move_points() {
    let two = DualQuaternion::from_real(Quaternion::from_scalar(q3(2)));
    let e = transform_point(&two, [q3(1), q3(0), q3(0)]).unwrap_err();
    assert!(matches!(e, Error::NotUnit { .. }));
    assert!(
        e.to_string()
            .starts_with("the motion (2, 0, 0, 0, 0, 0, 0, 0) is not a unit"),
        "{e}"
    );
}

#[test]
fn invalid_radicands_and_negative_roots() {
    let e = Quadratic::<12>::try_sqrt_d().unwrap_err();
    assert_eq!(
        e.to_string(),
        "ℚ(√12) is not a quadratic field: 12 = 2²·3 is not square-free; use ℚ(√3), where √12 = 2√3"
    );
    let e = Quadratic::<9>::try_sqrt_d().unwrap_err();
    assert!(
        e.to_string().contains("9 = 3², so √9 = 3 is rational"),
        "{e}"
    );
    let e = Q3::new(rational(1, 1), rational(-1, 1))
        .try_sqrt()
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "square root of the negative number 1 - 1·√3 of ℚ(√3): the fields are real, so it has no \
         square root"
    );
}

#[test]
fn negative_square_roots_name_the_value_and_its_field() {
    let e = (Real::from(-3) * Real::sqrt_of(2)).sqrt().unwrap_err();
    assert!(matches!(e, Error::NegativeSqrt { .. }));
    assert_eq!(
        e.to_string(),
        "square root of the negative number -3√2 of ℚ(√2): the fields are real, so it has no \
         square root"
    );
    let e = Real::rational(-1, 4).sqrt().unwrap_err();
    assert_eq!(
        e.to_string(),
        "square root of the negative number -1/4 of ℚ: the fields are real, so it has no square \
         root"
    );
    let e = rational(-2, 3).try_sqrt().unwrap_err();
    assert!(e.to_string().contains("-2/3 of ℚ:"), "{e}");
    let e = (-2.0f64).try_sqrt().unwrap_err();
    assert!(e.to_string().contains("-2 of f64:"), "{e}");
    // a huge value is abbreviated: its first and last digits and its length
    let e = Real::from(-(BigInt::from(3) << 1000u32))
        .sqrt()
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "square root of the negative number -321452582155…208128 (302 digits) of ℚ: the fields \
         are real, so it has no square root"
    );
}

#[test]
fn a_radicand_that_cannot_be_factored() {
    // p·q for two 101-bit primes: no prime factor below 10⁵, beyond the 64 bits factored fully
    let p: BigInt = (BigInt::from(1) << 100u32) + 277;
    let q: BigInt = (BigInt::from(1) << 100u32) + 331;
    let n: BigInt = &p * &q;
    let e = Real::from(n.clone()).sqrt().unwrap_err();
    assert!(
        matches!(e, Error::UnfactoredRadicand { bits: 201, .. }),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        format!(
            "√({n}): the square-free part of the radicand could not be determined, because \
             exactdq factors radicands completely only up to 64 bits and beyond that only \
             divides out the primes below 100000 and a square, which leaves the 201-bit factor \
             {n} unfactored. This bound is fixed (it is not one of the Limits): give a radicand \
             whose part beyond 64 bits is a square (√(2⁹⁰·3) is 2⁴⁵·√3), or define the root by \
             its polynomial, Real::root_of(x² − n, 1)"
        )
    );
    // both ways out that the message names work
    let two90 = Real::from(BigInt::from(3) << 90u32).sqrt().unwrap();
    assert_eq!(
        two90,
        Real::from(BigInt::from(1) << 45u32) * Real::sqrt_of(3)
    );
    let poly = Poly::from_bigints(&[-n.clone(), BigInt::from(0), BigInt::from(1)]);
    let root = Real::root_of(&poly, 1).unwrap();
    assert_eq!(&root * &root, Real::from(n));
    // with a square of a big prime and small primes around it, the root is found
    let m = BigInt::from(12) * &p * &p;
    assert_eq!(
        Real::from(m).sqrt().unwrap(),
        Real::from(BigInt::from(2) * &p) * Real::sqrt_of(3)
    );
}

#[test]
fn limits_name_the_limit_and_the_geometric_value() {
    let r = |n: i64| Real::from(n);
    // the rotation by 23° about (8, 3, 2), whose length is √77, needs ℚ(2cos(2π/720), √7, √11),
    // degree 384
    let e = rotation([r(8), r(3), r(2)], Angle::degrees(23)).unwrap_err();
    assert!(matches!(e.root(), Error::LimitExceeded { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "rotation by 23π/180 about (8, 3, 2): combining values of ℚ(2cos(2π/720)) and ℚ(√7, √11) \
         in ℚ(2cos(2π/720), √7, √11) needs degree 384, past the limit Limits::max_degree = 256; \
         raise it with Limits::set (or Limits::with for one computation), or keep the computation \
         in a smaller field"
    );
    assert_eq!(
        std::error::Error::source(&e).map(|s| s.to_string()),
        Some(e.root().to_string())
    );
    // through a point: the rotation itself is what fails, and says so
    let e = rotation_about([r(8), r(3), r(2)], Angle::degrees(23), [r(1), r(0), r(0)]).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("rotation by 23π/180 about (8, 3, 2): "),
        "{e}"
    );
    // a coefficient past the size limit names the limit's field
    let small = Limits {
        max_coefficient_bits: 100,
        ..Limits::current()
    };
    let e = Limits::with(small, || {
        let x = Real::from(BigInt::from(3) << 60u32) + Real::sqrt_of(2);
        (&x * &x).check().unwrap_err()
    });
    assert_eq!(
        e.to_string(),
        "a product in ℚ(√2) needs 124 bits, past the limit Limits::max_coefficient_bits = 100; \
         raise it with Limits::set (or Limits::with for one computation), or keep the \
         computation in a smaller field"
    );
}

#[test]
fn long_field_names_are_abbreviated() {
    let r = |n: i64| Real::from(n);
    // the rotation names its angle and axis, and both fields in full while they are short
    let tight = Limits {
        max_degree: 32,
        ..Limits::current()
    };
    let e = Limits::with(tight, || {
        rotation([r(1), r(2), r(5)], Angle::pi_fraction(1, 17).unwrap()).unwrap_err()
    });
    assert_eq!(
        e.to_string(),
        "rotation by π/17 about (1, 2, 5): combining values of \
         ℚ(√17)(√(34 - 2√17))(√(68 + 12√17 - 6√(34 - 2√17) - 2√17·√(34 - 2√17))) and \
         ℚ(√2, √3, √5) in \
         ℚ(√2, √3, √5, √17)(√(34 - 2√17))(√(68 + 12√17 - 6√(34 - 2√17) - 2√17·√(34 - 2√17))) \
         needs degree 64, past the limit Limits::max_degree = 32; raise it with Limits::set (or \
         Limits::with for one computation), or keep the computation in a smaller field"
    );
    // cos(π/34) + cos(π/20): the compositum's name would be long, so it is abbreviated
    let tight = Limits {
        max_degree: 16,
        ..Limits::current()
    };
    let e = Limits::with(tight, || {
        (Real::cos_pi(1, 34).unwrap() + Real::cos_pi(1, 20).unwrap())
            .check()
            .unwrap_err()
    });
    let text = e.to_string();
    assert!(
        text.contains("… (4 generators, degree 16) and ℚ(√2, √5)(√(10 + 2√5))")
            && text.chars().count() < 600,
        "{text}"
    );
}

#[test]
fn a_limit_error_carries_its_limit_as_data() {
    let r = |n: i64| Real::from(n);
    // the rotation by 23° about (8, 3, 2) needs degree 384, past the default 256
    let e = rotation([r(8), r(3), r(2)], Angle::degrees(23)).unwrap_err();
    let Error::LimitExceeded { limit, needed, .. } = e.root() else {
        panic!("{e:?}")
    };
    assert_eq!(
        *limit,
        Limit::Degree {
            needed: Some(384),
            max: 256
        }
    );
    assert_eq!((limit.max(), limit.is_fixed()), (256, false));
    assert_eq!(needed, "degree 384");
    // its text is the limit the message names
    assert_eq!(limit.to_string(), "Limits::max_degree = 256");
    assert!(
        e.to_string().contains(&format!("past the limit {limit};")),
        "{e}"
    );
    // the setting in force is the one carried, also under a scoped override
    let tight = Limits {
        max_degree: 2,
        max_coefficient_bits: 100,
    };
    let e = Limits::with(tight, || (Real::sqrt_of(2) + Real::sqrt_of(3)).check()).unwrap_err();
    assert!(
        matches!(
            e.root(),
            Error::LimitExceeded {
                limit: Limit::Degree {
                    needed: Some(4),
                    max: 2
                },
                ..
            }
        ),
        "{e:?}"
    );
    let e = Limits::with(tight, || {
        let x = Real::from(BigInt::from(3) << 60u32) + Real::sqrt_of(2);
        (&x * &x).check().unwrap_err()
    });
    assert!(
        matches!(
            e.root(),
            Error::LimitExceeded {
                limit: Limit::CoefficientBits {
                    needed: Some(124),
                    max: 100
                },
                ..
            }
        ),
        "{e:?}"
    );
    // a fixed bound of this version is marked as such
    let q = rotation([r(0), r(0), r(1)], Angle::pi_fraction(1, 2).unwrap()).unwrap();
    let e = exactdq::geometry::pow_int(&q, 1 << 20).unwrap_err();
    let Error::LimitExceeded { limit, .. } = e.root() else {
        panic!("{e:?}")
    };
    assert_eq!(
        *limit,
        Limit::ExactExponent {
            needed: 1 << 20,
            max: 1 << 16
        }
    );
    assert!(limit.is_fixed());
    assert_eq!(
        limit.to_string(),
        "|n| ≤ 65536 for exact integer powers (fixed)"
    );
    assert!(
        e.to_string()
            .contains("past the bound of |n| ≤ 65536 for exact integer powers, which is fixed"),
        "{e}"
    );
}

#[test]
fn errors_chain_their_sources() {
    let e = Error::ZeroAxis.context("the rotation of the example");
    let source = std::error::Error::source(&e).expect("the context's error");
    assert_eq!(source.downcast_ref::<Error>(), Some(&Error::ZeroAxis));
    assert!(std::error::Error::source(source).is_none());
    // a context of a context: every level is reached in turn, down to the root
    let e = Error::ZeroAxis.context("inner").context("outer");
    let mut levels = Vec::new();
    let mut at: Option<&dyn std::error::Error> = Some(&e);
    while let Some(level) = at {
        levels.push(level.to_string());
        at = level.source();
    }
    assert_eq!(levels.len(), 3, "{levels:?}");
    assert!(
        levels[0].starts_with("outer: inner: the rotation axis"),
        "{levels:?}"
    );
    assert_eq!(levels[2], Error::ZeroAxis.to_string());
}

#[test]
fn a_language_error_shows_its_caret_itself() {
    use exactdq::language::{ErrorKind, LangError, LanguageLimits, Span, parse_file};
    let src = "let a = 1\nlet b = rotatoin((1, 0, 0), pi)\n";
    let e = parse_file(src, &LanguageLimits::default());
    // a plain statement's unknown function is found when it runs; the reader's own errors
    // carry the text they point into
    assert!(e.is_ok());
    let src = "let a = 1\nlet b = (1, 2\n";
    let e = parse_file(src, &LanguageLimits::default()).unwrap_err();
    assert_eq!((e.text(), e.document()), (Some(src), None));
    let shown = e.render("in.dq", src);
    assert!(shown.contains(" --> in.dq:2:"), "{shown}");
    // Display: the same as render, named when the document is, unnamed otherwise
    assert_eq!(e.clone().with_document("in.dq").to_string(), shown);
    let unnamed = e.to_string();
    assert_eq!(unnamed, shown.replacen(" --> in.dq:", " --> ", 1));
    // without its text an error is one line, its summary
    let e = LangError::new(ErrorKind::Name, Span::new(8, 16), "no function `rotatoin`")
        .with_suggestion("did you mean `rotation`?");
    assert_eq!(
        e.to_string(),
        "unknown name: no function `rotatoin`; did you mean `rotation`?"
    );
    assert_eq!(e.to_string(), e.summary());
    let src = "let b = rotatoin((1, 0, 0), pi)";
    assert_eq!(
        e.with_text(src).to_string(),
        "unknown name: no function `rotatoin`\n --> 1:9\n  |\n1 | let b = rotatoin((1, 0, 0), pi)\n  |         ^^^^^^^^\n  = help: did you mean `rotation`?"
    );
}

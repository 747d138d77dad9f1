//! Bad input gets a typed error with a message that says what was wrong and what to do.

use exactdq::geometry::{Angle, rotation, rotation_cos_sin_half, transform_point};
use exactdq::{DualQuaternion, Error, Field, Q3, Quadratic, Quaternion, Rational, Sqrt, rational};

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
    assert!(matches!(e, Error::NotInField { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "√(14) is not in ℚ(√3); it needs √14. Use a scalar type whose field contains it"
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
        "cos(π/8) is not in ℚ(√3); it needs √(2 + √2). Use a scalar type whose field contains it"
    );
    let e = rotation([q3(0), q3(0), q3(1)], Angle::pi_fraction(2, 7).unwrap()).unwrap_err();
    assert!(e.to_string().contains("number field of degree 3"), "{e}");
    let e = Angle::pi_fraction(1, 0).unwrap_err();
    assert!(e.to_string().contains("zero denominator"), "{e}");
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
        "square root of the negative number 1 - 1·√3: the fields are real, so it has no square root"
    );
}

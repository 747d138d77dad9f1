use super::shadow::rational_cos_sin;
use super::*;
use crate::Real;

fn angle(n: i64, d: i64) -> Value<f64> {
    Value::angle(Angle::pi_fraction(n, d).unwrap())
}

fn q(n: i64, d: i64) -> Rational {
    crate::rational(n, d)
}

#[test]
fn niven_table() {
    assert_eq!(rational_cos_sin(&q(1, 3)), (Some(q(1, 2)), None));
    assert_eq!(rational_cos_sin(&q(1, 6)), (None, Some(q(1, 2))));
    assert_eq!(rational_cos_sin(&q(-1, 2)), (Some(q(0, 1)), Some(q(-1, 1))));
    assert_eq!(rational_cos_sin(&q(7, 1)), (Some(q(-1, 1)), Some(q(0, 1))));
    assert_eq!(rational_cos_sin(&q(1, 5)), (None, None));
}

#[test]
fn the_shadow_agrees_with_the_exact_value() {
    for (n, d) in [
        (0, 1),
        (1, 3),
        (1, 2),
        (2, 3),
        (5, 6),
        (7, 6),
        (-4, 3),
        (11, 6),
        (1, 4),
        (3, 7),
    ] {
        let (c, s) = Value::<Real>::angle(Angle::pi_fraction(n, d).unwrap())
            .cos_sin()
            .unwrap();
        for v in [c, s] {
            let Value::Trace(Shared::Scalar(x), r) = v else {
                panic!()
            };
            assert_eq!(x.to_rational(), r, "{n}/{d}");
        }
    }
}

#[test]
fn promotion_joins_dual_numbers_and_quaternions() {
    let eps: Value<Real> = Value::dual(Dual::epsilon());
    let i: Value<Real> = Value::quaternion(Quaternion::i());
    let Some(p) = eps.mul(&i).unwrap().as_dual_quaternion().cloned() else {
        panic!()
    };
    assert_eq!(p, DualQuaternion::from_dual(Quaternion::i()));
}

#[test]
fn angles_stay_exact_and_refuse_what_is_not_algebraic() {
    let pi: Value<f64> = angle(1, 1);
    let third = Value::<f64>::rational(q(1, 3));
    assert_eq!(pi.mul(&third).unwrap(), angle(1, 3));
    assert!(pi.mul(&pi).is_err());
    assert!(pi.add(&third).is_err());
    assert_eq!(pi.div(&angle(1, 2)).unwrap().as_rational(), Some(&q(2, 1)));
}

#[test]
fn powers_and_inverses() {
    let two = Value::<Real>::rational(q(2, 1));
    assert_eq!(two.pow(-3).unwrap().as_rational(), Some(&q(1, 8)));
    assert!(Value::<Real>::rational(q(0, 1)).inv().is_err());
    let i: Value<Real> = Value::quaternion(Quaternion::i());
    assert_eq!(i.pow(2).unwrap(), Value::quaternion(-Quaternion::one()));
}

//! Tests for `Quaternion<T>`.

use super::{fr, n, quat, quat_half};
use crate::algebra::Quaternion;
use crate::error::Error;
use crate::scalar::{Field, Q3, Rational, rational};

fn operators<T: Field>() {
    let p = quat_half::<T>([1, 2, 3, 4]);
    let q = quat::<T>([5, 6, 7, 8]);
    test_binop!(p, +, +=, q, quat_half([11, 14, 17, 20]));
    test_binop!(p, -, -=, q, quat_half([-9, -10, -11, -12]));
    // (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = −60 + 12i + 30j + 24k, halved
    test_binop!(p, *, *=, q, quat([-30, 6, 15, 12]));
    test_binop!(q, *, *=, p, quat([-30, 10, 7, 16]));
    test_binop!(q, *, *=, fr::<T>(1, 2), quat_half([5, 6, 7, 8]));
    test_neg!(p, quat_half([-1, -2, -3, -4]));
    assert_eq!(p.scale(&n(2)), quat([1, 2, 3, 4]));
}

fn hamilton_identities<T: Field>() {
    let (one, i, j, k) = (
        Quaternion::<T>::one(),
        Quaternion::<T>::i(),
        Quaternion::<T>::j(),
        Quaternion::<T>::k(),
    );
    let minus_one = -&one;
    assert_eq!(&i * &i, minus_one);
    assert_eq!(&j * &j, minus_one);
    assert_eq!(&k * &k, minus_one);
    assert_eq!(&i * &j * &k, minus_one);
    assert_eq!(&i * &j, k);
    assert_eq!(&j * &k, i);
    assert_eq!(&k * &i, j);
    assert_eq!(&j * &i, -&k);
    assert_eq!(&k * &j, -&i);
    assert_eq!(&i * &k, -&j);
    for u in [&one, &i, &j, &k] {
        assert_eq!(&one * u, *u);
        assert_eq!(u * &one, *u);
        assert_eq!(Quaternion::zero() * u, Quaternion::zero());
    }
}

fn mul_matches_mul_raw<T: Field>() {
    let p = quat_half::<T>([1, -2, 3, 5]);
    let q = quat::<T>([-5, 6, 0, 8]);
    assert_eq!(&p * &q, p.mul_raw(&q));
}

fn conjugate_and_norm<T: Field>() {
    let p = quat_half::<T>([1, 2, -3, 4]);
    let q = quat::<T>([5, -6, 7, 1]);
    assert_eq!(p.conjugate(), quat_half([1, -2, 3, -4]));
    assert_eq!(p.conjugate().conjugate(), p);
    // anti-multiplicative: (pq)‾ = q̄ p̄
    assert_eq!((&p * &q).conjugate(), q.conjugate() * p.conjugate());
    assert_ne!(&p * &q, &q * &p);
    // q q̄ = q̄ q = |q|²
    assert_eq!(q.norm_squared(), n(111));
    assert_eq!(&q * &q.conjugate(), Quaternion::from_scalar(n(111)));
    assert_eq!(&q.conjugate() * &q, Quaternion::from_scalar(n(111)));
    // |pq|² = |p|²|q|²
    assert_eq!(
        (&p * &q).norm_squared(),
        p.norm_squared() * q.norm_squared()
    );
    assert_eq!(p.dot(&q), fr(5 - 12 - 21 + 4, 2));
    assert_eq!(p.dot(&q), q.dot(&p));
}

fn units<T: Field>() {
    assert!(Quaternion::<T>::one().is_unit());
    assert!(Quaternion::<T>::k().is_unit());
    assert!(quat_half::<T>([1, 1, 1, 1]).is_unit());
    assert!(!quat::<T>([1, 1, 0, 0]).is_unit());
    assert!(!Quaternion::<T>::zero().is_unit());
    let u = quat_half::<T>([1, -1, 1, 1]);
    let v = quat_half::<T>([1, 1, -1, 1]);
    assert!((&u * &v).is_unit());
}

fn inverse<T: Field>() {
    let q = quat::<T>([1, 1, 1, 1]);
    let inv = q.try_inverse().unwrap();
    assert_eq!(
        inv,
        Quaternion::from_coefficients([fr(1, 4), fr(-1, 4), fr(-1, 4), fr(-1, 4)])
    );
    assert_eq!(&q * &inv, Quaternion::one());
    assert_eq!(&inv * &q, Quaternion::one());
    // a unit's inverse is its conjugate
    let u = quat_half::<T>([1, -1, 1, 1]);
    assert_eq!(u.try_inverse().unwrap(), u.conjugate());
    assert_eq!(q.try_div_scalar(&n(2)).unwrap(), quat_half([1, 1, 1, 1]));
}

fn zero_has_no_inverse<T: Field>() {
    match Quaternion::<T>::zero().try_inverse() {
        Err(Error::NotInvertible { reason, .. }) => {
            assert!(reason.contains("zero quaternion"), "{reason}");
        }
        other => panic!("expected NotInvertible, got {other:?}"),
    }
    assert!(matches!(
        quat::<T>([1, 2, 3, 4]).try_div_scalar(&T::zero()),
        Err(Error::DivisionByZero { .. })
    ));
}

fn construction<T: Field>() {
    let q = quat::<T>([1, 2, 3, 4]);
    assert_eq!(q, Quaternion::new(n(1), n(2), n(3), n(4)));
    assert_eq!(q.coefficients(), [n(1), n(2), n(3), n(4)]);
    assert_eq!(q.coefficient_refs(), [&q.w, &q.x, &q.y, &q.z]);
    assert_eq!(q.vector(), [n(2), n(3), n(4)]);
    assert_eq!(Quaternion::from_parts(n(1), q.vector()), q);
    assert_eq!(q.clone().into_parts(), (n(1), [n(2), n(3), n(4)]));
    assert_eq!(
        Quaternion::from_coefficients(q.clone().into_coefficients()),
        q
    );
    assert_eq!(Quaternion::<T>::pure(n(2), n(3), n(4)), quat([0, 2, 3, 4]));
    assert_eq!(Quaternion::<T>::from_scalar(n(7)), quat([7, 0, 0, 0]));
    assert!(Quaternion::<T>::from_scalar(n(7)).is_real());
    assert!(Quaternion::<T>::pure(n(2), n(3), n(4)).is_pure());
    assert!(Quaternion::<T>::zero().is_zero());
    assert!(!Quaternion::<T>::one().is_zero());
}

on_all_scalars! {
    operators_ => operators,
    hamilton_ => hamilton_identities,
    mul_raw_ => mul_matches_mul_raw,
    conjugate_ => conjugate_and_norm,
    units_ => units,
    inverse_ => inverse,
    no_inverse_ => zero_has_no_inverse,
    construction_ => construction,
}

/// `r = cos 30° + sin 30° k = √3/2 + k/2` is a rotation by 60° about z: r⁶ = −1, r¹² = 1.
#[test]
fn q3_rotation_powers() {
    let h = |a: i64, b: i64| Q3::new(rational(a, 2), rational(b, 2));
    let r = Quaternion::new(h(0, 1), h(0, 0), h(0, 0), h(1, 0));
    assert!(r.is_unit());
    let mut p = Quaternion::one();
    for _ in 0..6 {
        p *= &r;
    }
    assert_eq!(p, -Quaternion::<Q3>::one());
    for _ in 0..6 {
        p = &p * &r;
    }
    assert_eq!(p, Quaternion::one());
    assert_eq!(r.try_inverse().unwrap(), r.conjugate());
}

/// The error names the reason and carries the value.
#[test]
fn not_invertible_message() {
    let err = Quaternion::<Rational>::zero().try_inverse().unwrap_err();
    let text = err.to_string();
    assert!(text.contains("has no inverse"), "{text}");
    assert!(text.contains("zero quaternion"), "{text}");
}

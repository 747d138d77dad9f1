//! Tests for `Dual<T>`.

use super::{fr, n};
use crate::algebra::Dual;
use crate::error::Error;
use crate::scalar::{Field, Ring};

fn d<T: Ring>(real: i64, dual: i64) -> Dual<T> {
    Dual::new(n(real), n(dual))
}

fn operators<T: Field>() {
    let a = Dual::<T>::new(fr(1, 2), n(3));
    let b = d::<T>(2, -1);
    test_binop!(a, +, +=, b, Dual::new(fr(5, 2), n(2)));
    test_binop!(a, -, -=, b, Dual::new(fr(-3, 2), n(4)));
    // (1/2 + 3ε)(2 − ε) = 1 + (−1/2 + 6)ε
    test_binop!(a, *, *=, b, Dual::new(n(1), fr(11, 2)));
    test_binop!(a, *, *=, n::<T>(4), d(2, 12));
    test_neg!(a, Dual::new(fr(-1, 2), n(-3)));
    assert_eq!(a.scale(&n(4)), d(2, 12));
}

fn epsilon_squares_to_zero<T: Field>() {
    let eps = Dual::<T>::epsilon();
    assert_eq!(&eps * &eps, Dual::zero());
    assert!(!eps.is_zero());
    assert!(!eps.is_real());
    assert!(Dual::<T>::from_real(n(5)).is_real());
    assert_eq!(Dual::<T>::one(), d(1, 0));
}

fn conjugate<T: Field>() {
    let a = d::<T>(3, 5);
    assert_eq!(a.conjugate(), d(3, -5));
    assert_eq!(a.conjugate().conjugate(), a);
    // (a + bε)(a − bε) = a²
    assert_eq!(&a * &a.conjugate(), Dual::from_real(n(9)));
    // multiplicative: conj(ab) = conj(a) conj(b)
    let b = d::<T>(-2, 7);
    assert_eq!((&a * &b).conjugate(), a.conjugate() * b.conjugate());
}

fn inverse<T: Field>() {
    let a = d::<T>(2, 1);
    let inv = a.try_inverse().unwrap();
    assert_eq!(inv, Dual::new(fr(1, 2), fr(-1, 4)));
    assert_eq!(&a * &inv, Dual::one());
    assert_eq!(&inv * &a, Dual::one());
    assert_eq!(
        a.try_div_scalar(&n(4)).unwrap(),
        Dual::new(fr(1, 2), fr(1, 4))
    );
}

fn zero_real_part_has_no_inverse<T: Field>() {
    for v in [Dual::<T>::epsilon(), Dual::zero(), d(0, -3)] {
        match v.try_inverse() {
            Err(Error::NotInvertible { reason, .. }) => {
                assert!(reason.contains("real part is zero"), "{reason}");
            }
            other => panic!("expected NotInvertible, got {other:?}"),
        }
    }
    assert!(matches!(
        d::<T>(1, 1).try_div_scalar(&T::zero()),
        Err(Error::DivisionByZero { .. })
    ));
}

fn parts<T: Field>() {
    let a = d::<T>(3, 4);
    assert_eq!(a.coefficients(), [n(3), n(4)]);
    assert_eq!(Dual::from_coefficients(a.clone().into_coefficients()), a);
    assert_eq!(a.clone().into_parts(), (n(3), n(4)));
}

on_all_scalars! {
    operators_ => operators,
    epsilon_ => epsilon_squares_to_zero,
    conjugate_ => conjugate,
    inverse_ => inverse,
    no_inverse_ => zero_real_part_has_no_inverse,
    parts_ => parts,
}

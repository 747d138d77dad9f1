//! Unit tests for the algebra layer. Each scenario is written once, generic over the scalar,
//! and run on `Rational`, `f64` and `Q3` (`on_all_scalars!`). Values are chosen dyadic where
//! `f64` must be exact, so every comparison is `==`.

use super::{DualQuaternion, Quaternion};
use crate::scalar::{Ring, rational};

/// Checks `a op b` in all four forms (`a op b`, `a op &b`, `&a op b`, `&a op &b`) and both
/// assigning forms (`a op= b`, `a op= &b`) against `expected`.
macro_rules! test_binop {
    ($a:expr, $op:tt, $op_assign:tt, $b:expr, $expected:expr) => {{
        let (a, b, expected) = (&$a, &$b, &$expected);
        let what = concat!("a ", stringify!($op), " b");
        assert_eq!(a.clone() $op b.clone(), *expected, "{} (val, val)", what);
        assert_eq!(a.clone() $op b, *expected, "{} (val, ref)", what);
        assert_eq!(a $op b.clone(), *expected, "{} (ref, val)", what);
        assert_eq!(a $op b, *expected, "{} (ref, ref)", what);
        let mut c = a.clone();
        c $op_assign b.clone();
        assert_eq!(c, *expected, "{} (assign, val)", what);
        let mut c = a.clone();
        c $op_assign b;
        assert_eq!(c, *expected, "{} (assign, ref)", what);
    }};
}

/// Checks `-a` by value and by reference against `expected`.
macro_rules! test_neg {
    ($a:expr, $expected:expr) => {{
        let (a, expected) = (&$a, &$expected);
        assert_eq!(-a.clone(), *expected, "-a (val)");
        assert_eq!(-a, *expected, "-a (ref)");
    }};
}

/// Runs the generic scenario `$body::<T>()` as one `#[test]` per scalar type.
macro_rules! on_all_scalars {
    ($($name:ident => $body:ident),* $(,)?) => {$(
        mod $name {
            #[test]
            fn rational() {
                super::$body::<crate::scalar::Rational>();
            }
            #[test]
            fn f64() {
                super::$body::<f64>();
            }
            #[test]
            fn q3() {
                super::$body::<crate::scalar::Q3>();
            }
        }
    )*};
}

mod dual;
mod dual_quaternion;
mod quaternion;

/// The integer `k` in `T`.
fn n<T: Ring>(k: i64) -> T {
    T::from_i64(k)
}

/// The rational `a/b` in `T`.
fn fr<T: Ring>(a: i64, b: i64) -> T {
    T::from_rational(&rational(a, b))
}

/// A quaternion with integer coefficients `[w, x, y, z]`.
fn quat<T: Ring>(c: [i64; 4]) -> Quaternion<T> {
    Quaternion::from_coefficients(c.map(T::from_i64))
}

/// A quaternion with coefficients `c / 2`.
fn quat_half<T: Ring>(c: [i64; 4]) -> Quaternion<T> {
    Quaternion::from_coefficients(c.map(|k| fr(k, 2)))
}

/// A dual quaternion with integer coefficients `[1, i, j, k, ε, εi, εj, εk]`.
fn dq<T: Ring>(c: [i64; 8]) -> DualQuaternion<T> {
    DualQuaternion::from_coefficients(c.map(T::from_i64))
}

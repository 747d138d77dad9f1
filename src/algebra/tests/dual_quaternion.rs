//! Tests for `DualQuaternion<T>`.

use super::{dq, fr, n, quat, quat_half};
use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::error::Error;
use crate::scalar::{Field, Q3, Rational, Ring, rational};

fn sample_a<T: Ring>() -> DualQuaternion<T> {
    dq([1, 2, 3, 4, 0, 1, 0, 0]) // (1 + 2i + 3j + 4k) + ε i
}

fn sample_b<T: Ring>() -> DualQuaternion<T> {
    dq([5, 6, 7, 8, 0, 0, 1, 0]) // (5 + 6i + 7j + 8k) + ε j
}

fn operators<T: Field>() {
    let a = sample_a::<T>();
    let b = sample_b::<T>();
    test_binop!(a, +, +=, b, dq([6, 8, 10, 12, 0, 1, 1, 0]));
    test_binop!(a, -, -=, b, dq([-4, -4, -4, -4, 0, 1, -1, 0]));
    // r₁r₂ = −60 + 12i + 30j + 24k; r₁ j + i r₂ = (−3 − 4i + j + 2k) + (−6 + 5i − 8j + 7k)
    test_binop!(a, *, *=, b, dq([-60, 12, 30, 24, -9, 1, -7, 9]));
    test_binop!(a, *, *=, fr::<T>(1, 2), DualQuaternion::new(quat_half([1, 2, 3, 4]), quat_half([0, 1, 0, 0])));
    test_neg!(a, dq([-1, -2, -3, -4, 0, -1, 0, 0]));
    assert_eq!(a.scale(&n(2)), dq([2, 4, 6, 8, 0, 2, 0, 0]));
}

fn product_formula<T: Field>() {
    // every branch of the product (zero and non-zero dual parts) agrees with r₁r₂ + ε(r₁d₂ + d₁r₂)
    let a = sample_a::<T>();
    let b = sample_b::<T>();
    let ra = DualQuaternion::from_real(a.real.clone());
    let rb = DualQuaternion::from_real(b.real.clone());
    for (x, y) in [(&a, &b), (&ra, &b), (&a, &rb), (&ra, &rb), (&b, &a)] {
        let expected =
            DualQuaternion::new(&x.real * &y.real, &x.real * &y.dual + &x.dual * &y.real);
        assert_eq!(x * y, expected);
    }
    // ε² = 0, and ε commutes with i, j, k
    let eps = DualQuaternion::<T>::from_dual(Quaternion::one());
    assert_eq!(&eps * &eps, DualQuaternion::zero());
    for u in [Quaternion::i(), Quaternion::j(), Quaternion::k()] {
        let u = DualQuaternion::<T>::from_real(u);
        assert_eq!(&eps * &u, &u * &eps);
    }
    // identity and associativity
    let c = dq::<T>([0, 1, -1, 2, 3, 0, 0, -1]);
    assert_eq!(&DualQuaternion::identity() * &a, a);
    assert_eq!(&a * &DualQuaternion::identity(), a);
    assert_eq!((&a * &b) * &c, &a * &(&b * &c));
}

fn conjugates<T: Field>() {
    let a = dq::<T>([1, 2, 3, 4, 5, 6, 7, 8]);
    assert_eq!(a.conjugate_quaternion(), dq([1, -2, -3, -4, 5, -6, -7, -8]));
    assert_eq!(a.conjugate_dual(), dq([1, 2, 3, 4, -5, -6, -7, -8]));
    assert_eq!(a.conjugate_combined(), dq([1, -2, -3, -4, -5, 6, 7, 8]));
    // the combined conjugate is both conjugations, in either order
    assert_eq!(
        a.conjugate_combined(),
        a.conjugate_quaternion().conjugate_dual()
    );
    assert_eq!(
        a.conjugate_combined(),
        a.conjugate_dual().conjugate_quaternion()
    );
    // involutions
    assert_eq!(a.conjugate_quaternion().conjugate_quaternion(), a);
    assert_eq!(a.conjugate_dual().conjugate_dual(), a);
    assert_eq!(a.conjugate_combined().conjugate_combined(), a);
    // first and third kinds reverse products; the second kind keeps their order
    let (x, y) = (sample_a::<T>(), sample_b::<T>());
    let xy = &x * &y;
    assert_eq!(
        xy.conjugate_quaternion(),
        y.conjugate_quaternion() * x.conjugate_quaternion()
    );
    assert_eq!(
        xy.conjugate_combined(),
        y.conjugate_combined() * x.conjugate_combined()
    );
    assert_eq!(xy.conjugate_dual(), x.conjugate_dual() * y.conjugate_dual());
}

/// The paper's labels (DESIGN.md §1): for α_t = 1 − 3/2 εi − εj − 1/2 εk it prints
/// 1 − 3/2 εi − εj − 1/2 εk as "α̂_t": the combined conjugate, not the dual-number one.
fn paper_translation_conjugates<T: Field>() {
    let z = || T::zero();
    let alpha_t =
        DualQuaternion::from_coefficients([n(1), z(), z(), z(), z(), fr(-3, 2), n(-1), fr(-1, 2)]);
    let printed = alpha_t.clone();
    assert_eq!(alpha_t.conjugate_combined(), printed);
    assert_ne!(alpha_t.conjugate_dual(), printed);
    assert_eq!(
        alpha_t.conjugate_dual(),
        DualQuaternion::from_coefficients([n(1), z(), z(), z(), z(), fr(3, 2), n(1), fr(1, 2)])
    );
    // for a real α_r the first- and third-kind conjugates coincide
    let alpha_r = DualQuaternion::<T>::from_real(quat_half([1, 1, 1, 1]));
    assert_eq!(alpha_r.conjugate_quaternion(), alpha_r.conjugate_combined());
    // so the paper's α̃ = α̃_r · α̂_t(printed) is the combined conjugate of α = α_t α_r
    let alpha = &alpha_t * &alpha_r;
    assert_eq!(
        alpha.conjugate_combined(),
        alpha_r.conjugate_combined() * &printed
    );
}

fn norm<T: Field>() {
    let a = dq::<T>([1, 2, 0, 0, 3, 0, 1, 0]);
    assert_eq!(a.norm(), Dual::new(n(5), n(6)));
    // α ᾱ is that dual number, embedded in the scalar slots
    let n_a = a.norm();
    assert_eq!(
        &a * &a.conjugate_quaternion(),
        DualQuaternion::new(
            Quaternion::from_scalar(n_a.real.clone()),
            Quaternion::from_scalar(n_a.dual.clone())
        )
    );
    assert_eq!(
        a.conjugate_quaternion() * &a,
        &a * &a.conjugate_quaternion()
    );
    // multiplicative
    let (x, y) = (sample_a::<T>(), sample_b::<T>());
    assert_eq!((&x * &y).norm(), x.norm() * y.norm());
}

/// A unit (rigid motion): rotation by 120° about (1, 1, 1), `r = (1 + i + j + k)/2`, then
/// translation by `t = (2, −4, 6)`; `d = ½ t r`.
fn rigid_motion<T: Field>() -> DualQuaternion<T> {
    let r = quat_half::<T>([1, 1, 1, 1]); // 120° about (1, 1, 1)
    let half_t = quat::<T>([0, 1, -2, 3]); // t = (2, −4, 6)
    let d = &half_t * &r;
    DualQuaternion::new(r, d)
}

fn units<T: Field>() {
    let m = rigid_motion::<T>();
    assert!(m.is_unit());
    assert_eq!(m.norm(), Dual::one());
    assert!(DualQuaternion::<T>::identity().is_unit());
    assert!((&m * &m * &m).is_unit());
    // |r| = 1 but r · d ≠ 0
    assert!(!DualQuaternion::new(m.real.clone(), m.real.clone()).is_unit());
    // r · d = 0 but |r| ≠ 1
    assert!(!dq::<T>([1, 1, 0, 0, 0, 0, 1, 0]).is_unit());
    assert!(!DualQuaternion::<T>::zero().is_unit());
    // a unit's inverse is its first-kind conjugate
    assert_eq!(m.try_inverse().unwrap(), m.conjugate_quaternion());
    // three 120° turns about (1, 1, 1) with the same translation: r³ = −1
    let m3 = &m * &m * &m;
    assert_eq!(m3.real, -Quaternion::one());
}

fn inverse<T: Field>() {
    // |r|² = 4, r · d = 2: α⁻¹ = (r̄ + εd̄)(1/4 − ε/4)
    let a = dq::<T>([1, 1, 1, 1, 2, 0, 0, 0]);
    let inv = a.try_inverse().unwrap();
    assert_eq!(
        inv,
        DualQuaternion::new(
            quat_half::<T>([1, -1, -1, -1]).scale(&fr(1, 2)),
            Quaternion::from_coefficients([fr(1, 4), fr(1, 4), fr(1, 4), fr(1, 4)])
        )
    );
    assert_eq!(&a * &inv, DualQuaternion::identity());
    assert_eq!(&inv * &a, DualQuaternion::identity());
    let b = sample_b::<T>();
    assert_eq!(b.try_div_scalar(&n(2)).unwrap(), b.scale(&fr(1, 2)));
}

fn zero_real_part_has_no_inverse<T: Field>() {
    for v in [DualQuaternion::<T>::zero(), dq([0, 0, 0, 0, 1, 2, 3, 4])] {
        match v.try_inverse() {
            Err(Error::NotInvertible { reason, .. }) => {
                assert!(reason.contains("its real part is zero"), "{reason}");
            }
            other => panic!("expected NotInvertible, got {other:?}"),
        }
    }
    assert!(matches!(
        sample_a::<T>().try_div_scalar(&T::zero()),
        Err(Error::DivisionByZero { .. })
    ));
}

fn construction<T: Field>() {
    let a = dq::<T>([1, 2, 3, 4, 5, 6, 7, 8]);
    assert_eq!(a.real, quat([1, 2, 3, 4]));
    assert_eq!(a.dual, quat([5, 6, 7, 8]));
    assert_eq!(a.real_part(), &a.real);
    assert_eq!(a.dual_part(), &a.dual);
    assert_eq!(a.coefficients(), [1, 2, 3, 4, 5, 6, 7, 8].map(n::<T>));
    assert_eq!(a.coefficient_refs()[5], &a.dual.x);
    assert_eq!(
        DualQuaternion::from_coefficients(a.clone().into_coefficients()),
        a
    );
    assert_eq!(
        a.clone().into_parts(),
        (quat([1, 2, 3, 4]), quat([5, 6, 7, 8]))
    );
    assert_eq!(
        DualQuaternion::<T>::identity(),
        dq([1, 0, 0, 0, 0, 0, 0, 0])
    );
    assert!(DualQuaternion::<T>::zero().is_zero());
    assert_eq!(
        DualQuaternion::<T>::from_dual(quat([0, 1, 0, 0])),
        dq([0, 0, 0, 0, 0, 1, 0, 0])
    );
    // scaling by a dual number is multiplying by it as a dual quaternion
    let s = Dual::new(n::<T>(2), n(3));
    let s_dq = DualQuaternion::new(Quaternion::from_scalar(n(2)), Quaternion::from_scalar(n(3)));
    assert_eq!(a.scale_dual(&s), &a * &s_dq);
    assert_eq!(a.scale_dual(&s), &s_dq * &a);
}

on_all_scalars! {
    operators_ => operators,
    product_ => product_formula,
    conjugates_ => conjugates,
    paper_labels_ => paper_translation_conjugates,
    norm_ => norm,
    units_ => units,
    inverse_ => inverse,
    no_inverse_ => zero_real_part_has_no_inverse,
    construction_ => construction,
}

/// ℚ(√3): rotate by 60° about z, then translate by (2, 0, 0); the point (1, 0, 0) goes to
/// (1/2 + 2, √3/2, 0), read back from ξ' = α ξ α̃.
#[test]
fn q3_point_transform() {
    let h = |a: i64, b: i64| Q3::new(rational(a, 2), rational(b, 2));
    let zero = || h(0, 0);
    let alpha_r = DualQuaternion::from_real(Quaternion::new(h(0, 1), zero(), zero(), h(1, 0)));
    let alpha_t = DualQuaternion::new(Quaternion::one(), Quaternion::pure(h(2, 0), zero(), zero()));
    let alpha = &alpha_t * &alpha_r;
    assert!(alpha.is_unit());
    let xi = DualQuaternion::new(Quaternion::one(), Quaternion::pure(h(2, 0), zero(), zero()));
    let moved = &alpha * &xi * &alpha.conjugate_combined();
    assert_eq!(
        moved.coefficients(),
        [
            h(2, 0),
            zero(),
            zero(),
            zero(),
            zero(),
            h(5, 0),
            h(0, 1),
            zero()
        ]
    );
}

/// The hot path: a long exact chain of products stays exact and unit. A screw of 60° about z
/// with 1 along z, 120 times: r¹²⁰ = 1 and the translation is 120 along z (d = 60k).
#[test]
fn q3_long_chain() {
    let h = |a: i64, b: i64| Q3::new(rational(a, 2), rational(b, 2));
    let zero = || h(0, 0);
    let r = Quaternion::new(h(0, 1), zero(), zero(), h(1, 0));
    let half_t = Quaternion::pure(zero(), zero(), h(1, 0));
    let screw = DualQuaternion::new(r.clone(), &half_t * &r);
    let mut acc = DualQuaternion::identity();
    for _ in 0..120 {
        acc = &screw * &acc;
    }
    assert!(acc.is_unit());
    assert_eq!(
        acc,
        DualQuaternion::new(
            Quaternion::one(),
            Quaternion::pure(zero(), zero(), h(120, 0))
        )
    );
}

/// The error names the reason and carries the value.
#[test]
fn not_invertible_message() {
    let err = DualQuaternion::<Rational>::from_dual(Quaternion::one())
        .try_inverse()
        .unwrap_err();
    let text = err.to_string();
    assert!(text.contains("has no inverse"), "{text}");
    assert!(text.contains("its real part is zero"), "{text}");
}

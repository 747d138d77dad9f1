//! The general exact scalar `Real`: the identities, field laws over mixed fields,
//! canonical values whatever the order the fields grew in, geometry over `Real`, and the errors.

use exactdq::geometry::{
    Angle, compose, normalize_axis, rotation, rotation_about, transform_point, translation,
};
use exactdq::scalar::poly::Poly;
use exactdq::{DualQuaternion, Error, Field, Limits, Q3, Real, Signed, ToF64};
use proptest::prelude::*;
use std::cmp::Ordering;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};

fn r(n: i64) -> Real {
    Real::from(n)
}
fn q(n: i64, d: i64) -> Real {
    Real::rational(n, d)
}
fn s(n: i64) -> Real {
    Real::sqrt_of(n)
}
fn hash(x: &Real) -> u64 {
    let mut h = DefaultHasher::new();
    x.hash(&mut h);
    h.finish()
}

// ---------------------------------------------------------------- the identities

#[test]
fn square_of_sqrt2_plus_sqrt3() {
    let x = s(2) + s(3);
    assert_eq!(&x * &x, r(5) + r(2) * s(6));
    assert_eq!(x.field_description(), "ℚ(√2, √3)");
}

#[test]
fn denesting_examples() {
    assert_eq!((r(3) + r(2) * s(2)).sqrt().unwrap(), r(1) + s(2));
    assert_eq!(q(4, 9).sqrt().unwrap(), q(2, 3));
    assert_eq!(r(8).sqrt().unwrap(), r(2) * s(2));
    let x = q(1, 2) + s(3) * q(1, 4);
    let y = x.sqrt().unwrap();
    assert_eq!(y, (s(6) + s(2)) * q(1, 4));
    assert_eq!(y.field_description(), "ℚ(√2, √3)");
    assert_eq!(s(2) * s(3), s(6));
    // a root that does not denest makes a new field
    let n = (r(2) + s(2)).sqrt().unwrap();
    assert_eq!(n.field_description(), "ℚ(√2)(√(2 + √2))");
    assert_eq!(&n * &n, r(2) + s(2));
}

#[test]
fn rationalised_inverse() {
    let x = s(2) + s(3) + s(5);
    let inv = x.try_inv().unwrap();
    assert_eq!(inv.field_description(), "ℚ(√2, √3, √5)");
    assert_eq!(&inv * &x, r(1));
    // 1/(√2 + √3 + √5) = (2√3 + 3√2 − √30)/12
    assert_eq!(inv, (r(2) * s(3) + r(3) * s(2) - s(30)) * q(1, 12));
}

#[test]
fn sign_under_heavy_cancellation() {
    // (√2 − 1)^60 ≈ 1.08·10⁻²³ is positive; its conjugate expansion cancels to ~46 digits
    let mut x = r(1);
    for _ in 0..60 {
        x *= s(2) - r(1);
    }
    assert_eq!(x.sign(), Ordering::Greater);
    assert!(x.to_f64() > 0.0 && x.to_f64() < 1e-20);
    let mut y = s(3) + s(2);
    y = &y * &y; // 5 + 2√6
    let z = y - r(5) - r(2) * s(6);
    assert_eq!(z.sign(), Ordering::Equal);
}

// ---------------------------------------------------------------- field laws over mixed fields

/// A value `a + b√p + c√(2 + √2)` from small rationals and a prime p ∈ {2, 3, 5, 7}.
fn mixed() -> impl Strategy<Value = Real> {
    (
        (-9i64..=9, 1i64..=5),
        (-9i64..=9, 1i64..=5),
        prop::sample::select(vec![2i64, 3, 5, 7]),
        (-3i64..=3, 1i64..=3),
    )
        .prop_map(|((an, ad), (bn, bd), p, (cn, cd))| {
            let nested = (r(2) + s(2)).sqrt().expect("√(2 + √2)");
            q(an, ad) + q(bn, bd) * s(p) + q(cn, cd) * nested
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn field_laws_over_mixed_fields(a in mixed(), b in mixed(), c in mixed()) {
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!((&a + &b) + &c, &a + (&b + &c));
        prop_assert_eq!((&a * &b) * &c, &a * (&b * &c));
        prop_assert_eq!(&a * (&b + &c), &a * &b + &a * &c);
        prop_assert_eq!(&a - &a, r(0));
        if !num_traits::Zero::is_zero(&a) {
            prop_assert_eq!(&a * &a.try_inv().unwrap(), r(1));
        }
        let sq = &a * &a;
        prop_assert_eq!(sq.sqrt().unwrap(), a.abs_exact());
        prop_assert_eq!(hash(&((&a + &b) - &b)), hash(&a));
    }
}

// ---------------------------------------------------------------- canonical values

/// `x` stored in a bigger field: multiplied by 1 written in the fields of `via`, in order.
fn lifted(x: &Real, via: &[&Real]) -> Real {
    via.iter().fold(x.clone(), |acc, v| {
        acc * ((*v).clone() - (*v).clone() + r(1))
    })
}

fn lifted_motion(m: &DualQuaternion<Real>, via: &[&Real]) -> DualQuaternion<Real> {
    let c = m.coefficients().map(|x| lifted(&x, via));
    DualQuaternion::from_coefficients(c)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]

    #[test]
    fn fields_adjoined_in_two_orders_give_identical_values(
        k in 1i64..8,
        axis in (1i64..4, 0i64..4, 0i64..4),
        shift in (-5i64..5, -5i64..5, -5i64..5),
    ) {
        // three fields with nested roots: π/4 (√(2 + √2)), 2π/5 (√(10 ± 2√5)), axis length
        let a = rotation([r(0), r(0), r(1)], Angle::pi_fraction(1, 4).unwrap()).unwrap();
        let b = rotation([r(1), r(0), r(0)], Angle::pi_fraction(2 * k, 5).unwrap()).unwrap();
        let c = rotation([r(axis.0), r(axis.1), r(axis.2)], Angle::pi_fraction(1, 3).unwrap()).unwrap();
        let t = translation([r(shift.0), r(shift.1), r(shift.2)]);
        let m = compose(&compose(&compose(&a, &b), &c), &t);
        // the same motion with every coefficient first lifted through the fields of a, b, c in
        // two different orders
        let (fa, fb, fc) = (&a.real.w, &b.real.w, &c.real.x);
        let m1 = lifted_motion(&m, &[fa, fb, fc]);
        let m2 = lifted_motion(&m, &[fc, fb, fa]);
        for ((x, y), z) in m1.coefficient_refs().iter().zip(m2.coefficient_refs()).zip(m.coefficient_refs()) {
            prop_assert_eq!(*x, y);
            prop_assert_eq!(*x, z);
            prop_assert_eq!(hash(x), hash(y));
            prop_assert_eq!(hash(x), hash(z));
        }
        let p = [q(1, 2), r(-3), r(2)];
        let p1 = transform_point(&m1, p.clone()).unwrap();
        let p2 = transform_point(&m2, p).unwrap();
        prop_assert_eq!(p1, p2);
    }
}

#[test]
fn nested_generators_in_either_order_compare_equal() {
    let a = (r(2) + s(2)).sqrt().unwrap();
    let b = (r(10) + r(2) * s(5)).sqrt().unwrap();
    let x = lifted(&(&a + &b), &[&b, &a]);
    let y = lifted(&(&b + &a), &[&a, &b]);
    assert_eq!(x, y);
    assert_eq!(hash(&x), hash(&y));
}

// ---------------------------------------------------------------- geometry over Real

#[test]
fn paper_example_1_on_real_equals_q3() {
    let exact = exactdq::paper::example_1::<Q3>().unwrap();
    let real = exactdq::paper::example_1::<Real>().unwrap();
    let lift = |x: &Q3| Real::from(x.rational_part()) + Real::from(x.surd_part()) * s(3);
    for (a, b) in exact
        .alpha
        .coefficient_refs()
        .iter()
        .zip(real.alpha.coefficient_refs())
    {
        assert_eq!(lift(a), *b);
    }
    for (a, b) in exact
        .xi_tilde
        .coefficient_refs()
        .iter()
        .zip(real.xi_tilde.coefficient_refs())
    {
        assert_eq!(lift(a), *b);
    }
    for (a, b) in exact.x_tilde.iter().zip(&real.x_tilde) {
        assert_eq!(lift(a), *b);
    }
}

#[test]
fn rotation_about_1_2_3_and_1_1_1() {
    let u = normalize_axis([r(1), r(2), r(3)]).unwrap();
    assert_eq!(u[0], s(14) * q(1, 14));
    assert_eq!(u[0].field_description(), "ℚ(√2, √7)");
    // a half turn about (1, 2, 3): p ↦ 2(p·u)u − p
    let m = rotation([r(1), r(2), r(3)], Angle::pi_fraction(1, 1).unwrap()).unwrap();
    assert!(m.is_unit());
    let p = transform_point(&m, [r(1), r(0), r(0)]).unwrap();
    assert_eq!(p, [q(-12, 14), q(4, 14), q(6, 14)]);
    // a third of a turn about (1, 1, 1) permutes the axes
    let m = rotation([r(1), r(1), r(1)], Angle::degrees(120)).unwrap();
    let p = transform_point(&m, [r(1), r(0), r(0)]).unwrap();
    assert_eq!(p, [r(0), r(1), r(0)]);
    // any angle: 23° about (1, 1, 1) through (1, 0, 0); 360 of them are a full turn (−1)
    let m = rotation_about([r(1), r(1), r(1)], Angle::degrees(23), [r(1), r(0), r(0)]).unwrap();
    assert!(m.is_unit());
    assert_eq!(m.real.w.degree(), 96); // ℚ(2cos(2π/720)) holds √3
    let mut power = DualQuaternion::identity();
    let mut base = m.clone();
    let mut n = 360u32;
    while n > 0 {
        if n & 1 == 1 {
            power = &power * &base;
        }
        base = &base * &base;
        n >>= 1;
    }
    assert_eq!(power, -DualQuaternion::<Real>::identity());
    // about (1, 2, 3) it needs √7 too: degree 192, past the default limit of 128 …
    let e = rotation([r(1), r(2), r(3)], Angle::degrees(23)).unwrap_err();
    assert!(
        e.to_string()
            .contains("past the limit Limits::max_degree = 128"),
        "{e}"
    );
    // … and fine with a higher one
    let wide = Limits {
        max_degree: 256,
        ..Limits::current()
    };
    let m = Limits::with(wide, || {
        rotation([r(1), r(2), r(3)], Angle::degrees(23)).unwrap()
    });
    assert_eq!(m.real.w.degree(), 192);
    assert!(Limits::with(wide, || m.is_unit()));
}

#[test]
fn rotation_about_an_axis_with_radical_components() {
    // (√2, 1, 1) has length 2; a fifth of a turn needs √(10 ± 2√5)
    let m = rotation([s(2), r(1), r(1)], Angle::pi_fraction(2, 5).unwrap()).unwrap();
    assert!(m.is_unit());
    let mut p = DualQuaternion::identity();
    for _ in 0..5 {
        p = &p * &m;
    }
    assert_eq!(p, -DualQuaternion::<Real>::identity());
    // the axis itself is fixed
    let a = transform_point(&m, [s(2), r(1), r(1)]).unwrap();
    assert_eq!(a, [s(2), r(1), r(1)]);
}

#[test]
fn rotations_from_different_fields_compose() {
    let a = rotation([r(0), r(0), r(1)], Angle::pi_fraction(1, 2).unwrap()).unwrap(); // √2
    let b = rotation([r(1), r(0), r(0)], Angle::pi_fraction(1, 3).unwrap()).unwrap(); // √3
    let c = rotation([r(1), r(1), r(0)], Angle::pi_fraction(1, 4).unwrap()).unwrap(); // nested
    let m = compose(&compose(&a, &b), &c);
    assert!(m.is_unit());
    let p = transform_point(&m, [r(1), r(2), r(3)]).unwrap();
    let len2 = &p[0] * &p[0] + &p[1] * &p[1] + &p[2] * &p[2];
    assert_eq!(len2, r(14));
}

// ---------------------------------------------------------------- errors

#[test]
fn negative_square_root() {
    let e = (r(1) - s(2)).sqrt().unwrap_err();
    assert_eq!(
        e.to_string(),
        "square root of the negative number 1 - √2 of ℚ(√2): the fields are real, so it has no \
         square root"
    );
    assert!(matches!(e, Error::NegativeSqrt { .. }));
    assert!(s(-3).check().is_err());
}

#[test]
fn degree_limit() {
    let tight = Limits {
        max_degree: 4,
        ..Limits::current()
    };
    let e = Limits::with(tight, || (s(2) + s(3) + s(5)).check().unwrap_err());
    assert_eq!(
        e.to_string(),
        "combining values of ℚ(√2, √3) and ℚ(√5) in ℚ(√2, √3, √5) needs degree 8, past the limit \
         Limits::max_degree = 4; raise it with Limits::set (or Limits::with for one \
         computation), or keep the computation in a smaller field"
    );
    // geometry functions that return a Result report it
    let e = Limits::with(tight, || {
        rotation([r(1), r(2), r(3)], Angle::pi_fraction(1, 4).unwrap()).unwrap_err()
    });
    assert!(matches!(e.root(), Error::LimitExceeded { .. }), "{e}");
    assert!(
        e.to_string()
            .starts_with("rotation by π/4 about (1, 2, 3): "),
        "{e}"
    );
}

#[test]
fn coefficient_limit() {
    let small = Limits {
        max_coefficient_bits: 100,
        ..Limits::current()
    };
    let e = Limits::with(small, || {
        let mut x = r(1) + s(2);
        for _ in 0..100 {
            x = &x * &x;
            if x.check().is_err() {
                break;
            }
        }
        x.check().unwrap_err()
    });
    // (1 + √2)^(2^k): the coefficients double in length with every squaring
    let Error::LimitExceeded { needed, .. } = &e else {
        panic!("{e}");
    };
    assert!(needed.ends_with(" bits"), "{needed}");
    assert_eq!(
        e.to_string(),
        format!(
            "a product in ℚ(√2) needs {needed}, past the limit Limits::max_coefficient_bits = 100; \
             raise it with Limits::set (or Limits::with for one computation), or keep the computation in \
             a smaller field"
        )
    );
}

#[test]
fn reducible_polynomial() {
    let p = Poly::from_ints(&[2, 0, -3, 0, 1]); // (x² − 1)(x² − 2)
    let e = Real::root_of(&p, 3).unwrap_err();
    assert!(matches!(e, Error::ReduciblePolynomial { .. }));
    assert_eq!(
        e.to_string(),
        "the polynomial x^4 - 3x^2 + 2 is not irreducible over ℚ: x^4 - 3x^2 + 2 = (x - 1)·(x + 1)·(x^2 - 2) \
         (its root number 3 is a root of x^2 - 2; pass that factor, or use Real::root_of_factored, \
         which picks it); give one irreducible factor instead"
    );
    assert_eq!(Real::root_of_factored(&p, 3).unwrap(), s(2));
    assert_eq!(Real::root_of_factored(&p, 2).unwrap(), r(1));
    let e = Real::root_of(&Poly::from_ints(&[1, 0, 1]), 0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the polynomial x^2 + 1 cannot define a real number: it has 0 real root(s), so there is \
         no root with index 0 (indices count the real roots from the smallest, starting at 0)"
    );
    let e = Real::root_of(&Poly::from_ints(&[7]), 0).unwrap_err();
    assert!(matches!(e, Error::InvalidPolynomial { .. }), "{e}");
    let mut big = vec![0i64; 200];
    big[0] = -2;
    big.push(1);
    let e = Real::root_of(&Poly::from_ints(&big), 0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the root number 0 of x^200 - 2 in ℚ(θ) needs a polynomial of degree 200, past the limit \
         Limits::max_degree = 128; raise it with Limits::set (or Limits::with for one \
         computation), or keep the computation in a smaller field"
    );
}

#[test]
fn user_number_field() {
    // θ the real root of x³ − x − 1 (the plastic number)
    let t = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    assert_eq!(&t * &t * &t, &t + r(1));
    assert_eq!(t.degree(), 3);
    let inv = t.try_inv().unwrap();
    assert_eq!(&inv * &t, r(1));
    assert!((t.to_f64() - 1.324_717_957_244_746).abs() < 1e-15);
    // odd degree: √2 is not in ℚ(θ), so it is adjoined
    let u = &t * s(2);
    assert_eq!(u.degree(), 6);
    assert_eq!(&u * &u, r(2) * &t * &t);
    // a leading coefficient: the root of 2x² − 3 is √(3/2)
    let v = Real::root_of(&Poly::from_ints(&[-3, 0, 2]), 1).unwrap();
    assert_eq!(&v * &v, q(3, 2));
}

use super::*;
use crate::scalar::{Field, Ring, Signed, ToF64};
use num_traits::{One, Zero};
use std::cmp::Ordering;

fn r(n: i64) -> Real {
    Real::from(n)
}
fn q(n: i64, d: i64) -> Real {
    Real::rational(n, d)
}
fn s(n: i64) -> Real {
    Real::sqrt_of(n)
}

#[test]
fn sums_and_products_of_prime_roots() {
    assert_eq!(&s(2) * &s(2), r(2));
    assert_eq!(s(2) * s(3), s(6));
    let x = s(2) + s(3);
    assert_eq!(&x * &x, r(5) + r(2) * s(6));
    assert_eq!(x.field_description(), "ℚ(√2, √3)");
    assert_eq!(s(8), r(2) * s(2));
    assert_eq!(s(12) * s(3), r(6));
    assert_ne!(s(2), s(3));
    assert_eq!(s(2) - s(2), r(0));
    assert!((s(2) - s(2)).is_zero());
}

#[test]
fn inverse_rationalises() {
    let x = s(2) + s(3) + s(5);
    let inv = x.try_inv().unwrap();
    assert_eq!(&inv * &x, Real::one());
    assert!(r(0).try_inv().is_err());
    assert_eq!((r(1) + s(2)).try_inv().unwrap(), s(2) - r(1));
}

#[test]
fn square_roots_denest() {
    assert_eq!((r(3) + r(2) * s(2)).sqrt().unwrap(), r(1) + s(2));
    assert_eq!(q(4, 9).sqrt().unwrap(), q(2, 3));
    assert_eq!(r(8).sqrt().unwrap(), r(2) * s(2));
    assert_eq!(q(1, 2).sqrt().unwrap(), s(2) * q(1, 2));
    let x = q(1, 2) + s(3) * q(1, 4);
    assert_eq!(x.sqrt().unwrap(), (s(6) + s(2)) * q(1, 4));
    // √(9 + 6√2) = √3·(1 + √2)
    assert_eq!((r(9) + r(6) * s(2)).sqrt().unwrap(), s(3) * (r(1) + s(2)));
    assert!(matches!(r(-1).sqrt(), Err(Error::NegativeSqrt { .. })));
    assert!(matches!(
        (r(1) - s(2)).sqrt(),
        Err(Error::NegativeSqrt { .. })
    ));
}

#[test]
fn nested_roots() {
    let y = (r(2) + s(2)).sqrt().unwrap();
    assert_eq!(y.degree(), 4);
    assert_eq!(&y * &y, r(2) + s(2));
    assert_eq!(y.field_description(), "ℚ(√2)(√(2 + √2))");
    let z = (r(2) - s(2)).sqrt().unwrap();
    // √(2 + √2)·√(2 − √2) = √2
    assert_eq!(&y * &z, s(2));
    let w = (&y * &s(3)).try_inv().unwrap() * &y * s(3);
    assert_eq!(w, r(1));
}

#[test]
fn sign_and_f64() {
    assert_eq!((s(2) - r(1)).sign(), Ordering::Greater);
    assert_eq!((s(2) + s(3) - s(10)).sign(), Ordering::Less);
    assert_eq!(s(2).to_f64(), 2f64.sqrt());
}

#[test]
fn normalize_many_shares_one_field_and_denominator() {
    let mut v = [q(1, 2), s(2) * q(1, 3), s(3), r(0)];
    let before = v.clone();
    Real::normalize_many(&mut v);
    assert_eq!(v, before);
    let t0 = v[0].tower().unwrap().clone();
    for x in &v {
        assert!(Arc::ptr_eq(x.tower().unwrap(), &t0));
        assert_eq!(x.coefficients().unwrap().1, v[0].coefficients().unwrap().1);
    }
}

#[test]
fn hash_agrees_with_eq() {
    use std::collections::hash_map::DefaultHasher;
    use std::hash::{Hash, Hasher};
    let h = |v: &Real| {
        let mut st = DefaultHasher::new();
        v.hash(&mut st);
        st.finish()
    };
    let a = s(2) * s(3);
    let b = s(6);
    assert_eq!(h(&a), h(&b));
    let c = (s(2) + s(3)) - s(3);
    assert_eq!(h(&c), h(&s(2)));
    assert_eq!(h(&(s(2) * s(2))), h(&r(2)));
}

#[test]
fn limits() {
    let tight = Limits {
        max_degree: 4,
        ..Limits::current()
    };
    Limits::with(tight, || {
        let x = s(2) + s(3) + s(5);
        let e = x.check().unwrap_err().to_string();
        assert!(e.contains("Limits::max_degree = 4"), "{e}");
        // invalid values propagate
        assert!((x.clone() * s(2)).check().is_err());
        assert!(x.try_inv().is_err());
    });
    let small = Limits {
        max_coefficient_bits: 64,
        ..Limits::current()
    };
    Limits::with(small, || {
        let mut x = r(1) + s(2);
        for _ in 0..200 {
            x = &x * &x;
        }
        let e = x.check().unwrap_err().to_string();
        assert!(e.contains("Limits::max_coefficient_bits = 64"), "{e}");
    });
}

#[test]
fn union_of_conjugate_nested_roots() {
    let a = (r(10) + r(2) * s(5)).sqrt().unwrap();
    let b = (r(10) - r(2) * s(5)).sqrt().unwrap();
    let u = super::union::union(a.tower().unwrap(), b.tower().unwrap());
    assert!(u.is_ok(), "{:?}", u.err());
    let u = u.unwrap();
    assert_eq!(u.tower.degree(), 4, "{}", u.tower.field_description());
    assert_eq!(&a * &b, r(4) * s(5));
}

#[test]
fn two_user_roots_combine_through_a_primitive_element() {
    use crate::scalar::poly::Poly;
    let a = Real::root_of(&Poly::from_ints(&[-2, 0, 0, 1]), 0).unwrap(); // ∛2
    let b = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap(); // plastic number
    let c = &a + &b;
    assert_eq!(c.degree(), 9);
    assert_eq!(&c - &b, a);
    assert_eq!(&a * &a * &a, r(2));
    let t = (&c - &a) * (&c - &a) * (&c - &a);
    assert_eq!(t, &b + r(1));
    assert!(((&a * &b).to_f64() - 2f64.cbrt() * 1.324_717_957_244_746).abs() < 1e-14);
}

#[test]
fn square_roots_in_a_user_field() {
    use crate::scalar::poly::Poly;
    // θ = 1 + √2 + √3, the largest root of x⁴ − 4x³ − 4x² + 16x − 8 (root_of gives the roots
    // of biquadratics such as x⁴ − 10x² + 1 in radicals, so shift them): t = θ − 1 = √2 + √3
    // and √2 = (t³ − 9t)/2 lie in ℚ(θ)
    let theta = Real::root_of(&Poly::from_ints(&[-8, 16, -4, -4, 1]), 3).unwrap();
    assert!(theta.tower().unwrap().bottom().is_some(), "a user field");
    let t = theta - r(1);
    let two = Real::from(2).sqrt().unwrap();
    let in_field = (&t * &t * &t - r(9) * &t) * q(1, 2);
    assert_eq!(in_field, two);
    let x = (&t * &t).sqrt().unwrap();
    assert_eq!(x, t);
    assert_eq!(x.degree(), 4);
    // 5 + 2√6 = θ²: its root is θ, found in ℚ(θ)
    let y = (r(5) + r(2) * s(6)).sqrt().unwrap();
    assert_eq!(y, t);
    // √θ is not in ℚ(θ): a new generator
    let z = t.sqrt().unwrap();
    assert_eq!(z.degree(), 8);
    assert_eq!(&z * &z, t);
}

#[test]
fn cyclotomic_bottoms_combine_by_lcm() {
    use crate::scalar::Trig;
    let (c7, s7) = Real::try_cos_sin_pi(2, 7).unwrap();
    let (c9, s9) = Real::try_cos_sin_pi(2, 9).unwrap();
    let x = &c7 + &c9;
    // TRIG puts cos(2π/7) in ℚ(2cos(2π/7)) and cos(2π/9) in ℚ(2cos(2π/9)): coprime
    // conductors, so their compositum has degree 3·3 (not ℚ(2cos(2π/63)), of degree 18)
    assert_eq!(x.field_description(), "ℚ(2cos(2π/7), 2cos(2π/9))");
    assert_eq!(x.degree(), 9);
    assert_eq!(&x - &c9, c7);
    // and the sines in ℚ(2cos(2π/28)) and ℚ(2cos(2π/36)): lcm 252
    let y = &s7 + &s9;
    assert_eq!(y.field_description(), "ℚ(2cos(2π/252))");
    assert_eq!(&y - &s7, s9);
    // √7 lies in ℚ(2cos(2π/28)) (conductor 28): no new generator
    let w = &s7 * s(7);
    assert_eq!(w.degree(), s7.degree());
    assert_eq!(&w * &w, r(7) * &s7 * &s7);
}

#[test]
fn new_generators_have_integral_square_free_radicands() {
    // √((5 + √5)/8) = √(10 + 2√5)/4
    let x = (r(5) + s(5)) * q(1, 8);
    let y = x.sqrt().unwrap();
    assert_eq!(y.field_description(), "ℚ(√5)(√(10 + 2√5))");
    let g = (r(10) + r(2) * s(5)).sqrt().unwrap();
    assert_eq!(y, g * q(1, 4));
    assert_eq!(y.describe_value(), "1/4·√(10 + 2√5)");
}

#[test]
fn real_is_send_and_sync() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Real>();
    let h = std::thread::spawn(|| s(2) * s(3));
    assert_eq!(h.join().unwrap(), s(6));
}

#[test]
fn invalid_values_propagate_through_everything() {
    let bad = r(1) / r(0);
    assert!(matches!(bad.check(), Err(Error::DivisionByZero { .. })));
    for v in [
        &bad + &s(2),
        &s(2) - &bad,
        &bad * &r(0),
        r(0) * &bad,
        -bad.clone(),
        bad.clone() + s(3),
        s(3) - bad.clone(),
        bad.half(),
    ] {
        assert!(v.check().is_err(), "{v:?}");
    }
    assert!(bad.try_inv().is_err());
    assert!(bad.sqrt().is_err());
    assert!(bad.to_f64().is_nan());
    assert_eq!(bad.sign(), Ordering::Equal);
    assert_ne!(bad, r(0));
    assert!(!bad.is_rational());
    assert_eq!(bad.degree(), 0);
    let mut group = [s(2), bad.clone(), r(1)];
    Real::normalize_many(&mut group);
    assert!(group[1].check().is_err());
    assert_eq!(group[0], s(2));
}

#[test]
fn rational_queries() {
    assert!(q(3, 4).is_rational());
    assert_eq!(q(6, 8).to_rational(), Some(crate::scalar::rational(3, 4)));
    assert!((s(2) * s(2)).is_rational());
    assert!(!s(2).is_rational());
    assert_eq!(r(7).degree(), 1);
    assert_eq!(r(7).field_description(), "ℚ");
    let t = (s(2) + s(3)).terms();
    assert_eq!(t.len(), 2);
    assert_eq!(t[1].generators, 0b10);
}

#[test]
fn square_roots_in_a_field_of_degree_64_stay_fast() {
    let t = std::time::Instant::now();
    let x = r(20) + s(2) + s(3) + s(5) + s(7) + s(11) + s(13);
    assert_eq!(x.degree(), 64);
    let y = (&x * &x).sqrt().unwrap();
    assert_eq!(y, x);
    let z = x.sqrt().unwrap();
    assert_eq!(z.degree(), 128);
    assert_eq!(&z * &z, x);
    assert!(t.elapsed().as_secs() < 60, "{:?}", t.elapsed());
}

#[test]
fn towers_are_interned() {
    let a = s(2) * s(3);
    let b = s(6);
    assert!(Arc::ptr_eq(a.tower().unwrap(), b.tower().unwrap()));
    let c = (r(2) + s(2)).sqrt().unwrap();
    let c2 = (s(2) + r(2)).sqrt().unwrap();
    assert!(Arc::ptr_eq(c.tower().unwrap(), c2.tower().unwrap()));
    // √(4 + 2√2) = √2·√(2 + √2) gets its own generator (only rational square content is taken
    // out of radicands), and the compositum recognises it
    let d = (r(4) + r(2) * s(2)).sqrt().unwrap();
    assert_eq!(d.field_description(), "ℚ(√2)(√(4 + 2√2))");
    assert_eq!(d, &c * s(2));
    assert_eq!((&d - &c * s(2)).degree(), 4);
    // a bottom needs a monic minimal polynomial of degree ≥ 1
    let bad = Tower::with_bottom(
        BottomKind::Cyclotomic(7),
        vec![BigInt::from(1), BigInt::from(2)],
        (
            BigRational::from_integer(0.into()),
            BigRational::from_integer(1.into()),
        ),
    );
    assert!(matches!(bad, Err(Error::InvalidPolynomial { .. })));
}

#[test]
fn denesting_over_two_prime_levels() {
    // √(5 + 2√6) = √2 + √3 in ℚ(√2, √3)
    let x = r(5) + r(2) * s(6);
    assert_eq!(x.sqrt().unwrap(), s(2) + s(3));
    // √(10 + 4√6) = √2·(√2 + √3) = 2 + √6
    assert_eq!((r(10) + r(4) * s(6)).sqrt().unwrap(), r(2) + s(6));
    // √((√2 + √3 + √5)²) over three levels
    let y = s(2) + s(3) + s(5);
    assert_eq!((&y * &y).sqrt().unwrap(), y);
    let z = s(2) - s(3) + s(5) - r(1);
    assert_eq!((&z * &z).sqrt().unwrap(), z.abs_exact());
}

#[test]
fn new_roots_go_over_the_smallest_field_that_holds_the_value() {
    // 1 + √3 stored in ℚ(√2, √3): its root goes over ℚ(√3)
    let x = (r(1) + s(3)) * (s(2) * s(2)) * q(1, 2);
    assert_eq!(x.field_description(), "ℚ(√2, √3)");
    let y = x.sqrt().unwrap();
    assert_eq!(y.field_description(), "ℚ(√3)(√(1 + √3))");
    assert_eq!(&y * &y, r(1) + s(3));
    // a nested generator keeps the ones its radicand needs
    let n = (r(2) + s(2)).sqrt().unwrap();
    let z = (&n + r(3)) * (s(5) * s(5)) * q(1, 5);
    assert_eq!(z.degree(), 8);
    let w = z.sqrt().unwrap();
    assert!(
        w.field_description().starts_with("ℚ(√2)(√(2 + √2))("),
        "{}",
        w.field_description()
    );
    assert_eq!(&w * &w, &n + r(3));
}

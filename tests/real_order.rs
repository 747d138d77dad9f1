//! Exact `==` and order of `Real` values whose fields cannot be combined (the compositum would
//! pass the degree limit), the total order over invalid values, `Eq`/`Ord`/`Hash` agreeing,
//! and the coefficient limit checked when a value is made.

use exactdq::geometry::{Angle, first_then, rotation};
use exactdq::scalar::Poly;
use exactdq::{Error, Limits, Real, ToF64};
use num_bigint::BigInt;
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

/// √3 + √5 + … + √19: with √2 it fills a field of degree 256, the default limit.
fn rest() -> Real {
    s(3) + s(5) + s(7) + s(11) + s(13) + s(17) + s(19)
}

/// √2 stored in ℚ(√2, √3, …, √19) (degree 256).
fn sqrt2_in_degree_256() -> Real {
    let rest = rest();
    (s(2) + &rest) - &rest
}

/// √2 stored in ℚ(√2, √23).
fn sqrt2_with_23() -> Real {
    (s(2) + s(23)) - s(23)
}

/// `x` rounded to a multiple of 10⁻⁴⁰, as a rational.
fn decimal_near(x: &Real) -> Real {
    let text = x.to_decimal(40).expect("40 digits");
    let digits: String = text.chars().filter(|c| *c != '.').collect();
    let n: BigInt = digits.parse().expect("digits");
    Real::from(n) / Real::from(BigInt::from(10).pow(40))
}

/// 10⁻ᵉ.
fn tiny(e: u32) -> Real {
    r(1) / Real::from(BigInt::from(10).pow(e))
}

/// The real part of a motion with coefficients in ℚ(2cos(2π/512)) (degree 128):
/// cos(93π/256)·cos(π/4) ≈ 0.2951.
fn motion_coefficient_of_degree_128() -> Real {
    let a = rotation([r(0), r(0), r(1)], Angle::pi_fraction(93, 128).unwrap()).unwrap();
    let b = rotation([r(1), r(0), r(0)], Angle::pi_fraction(1, 2).unwrap()).unwrap();
    first_then(&a, &b).real.w
}

// ---------------------------------------------------------------- the audit's reproducers

#[test]
fn equal_values_of_fields_that_cannot_be_combined() {
    let a = sqrt2_in_degree_256();
    let b = sqrt2_with_23();
    assert_eq!(a.degree(), 256);
    assert_eq!(b.degree(), 4);
    // the compositum (degree 512) is past the limit: the difference cannot be formed …
    let e = (&a - &b).check().unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
    // … and yet the values compare exactly
    assert_eq!(a, b);
    assert_eq!(b, a);
    assert_eq!(a.cmp(&b), Ordering::Equal);
    assert_eq!(hash(&a), hash(&b));
    assert_ne!(-&a, b);
    assert_eq!((-&a).cmp(&b), Ordering::Less);
    assert_eq!(b.cmp(&-&a), Ordering::Greater);
    // √2 against √2·(1 + 10⁻³⁰): same field degree, different numbers
    let near = &b * (r(1) + tiny(30));
    assert_ne!(a, near);
    assert_eq!(a.cmp(&near), Ordering::Less);
    assert_eq!(near.cmp(&a), Ordering::Greater);
}

#[test]
fn order_of_values_of_fields_that_cannot_be_combined() {
    let a = sqrt2_in_degree_256();
    let s23 = s(23);
    assert!((&a - &s23).check().is_err());
    assert_ne!(a, s23);
    assert_eq!(a.cmp(&s23), Ordering::Less);
    assert_eq!(s23.cmp(&a), Ordering::Greater);
    let mut v = [s(23), a.clone(), r(5), r(1)];
    v.sort();
    let f: Vec<f64> = v.iter().map(ToF64::to_f64).collect();
    assert_eq!(f, [1.0, 2f64.sqrt(), 23f64.sqrt(), 5.0]);
    assert_eq!(v[1], a);
    assert_eq!(v[2], s(23));
}

#[test]
fn a_degree_128_motion_coefficient_against_cos_2pi_7() {
    let w = motion_coefficient_of_degree_128();
    assert_eq!(w.degree(), 128);
    let c = Real::cos_pi(2, 7).unwrap();
    assert!((&w - &c).check().is_err(), "degree 384 is past the limit");
    assert!((w.to_f64() - 0.2951).abs() < 1e-3, "{}", w.to_f64());
    assert_ne!(w, c);
    assert_eq!(w.cmp(&c), Ordering::Less);
    assert_eq!(c.cmp(&w), Ordering::Greater);
    // w moved to within 10⁻³⁰ of cos(2π/7), on either side: 64 bits cannot separate them
    let tiny = tiny(30);
    let moved = &w - decimal_near(&w) + decimal_near(&c);
    for (x, want) in [
        (&moved + &tiny, Ordering::Greater),
        (&moved - &tiny, Ordering::Less),
    ] {
        assert_eq!(x.degree(), 128);
        assert_eq!(x.to_f64(), c.to_f64());
        assert_ne!(x, c);
        assert_eq!(x.cmp(&c), want);
        assert_eq!(c.cmp(&x), want.reverse());
    }
    // √2 stored in w's field equals √2 stored in ℚ(2cos(2π/7), √2)
    let x = (&w + s(2)) - &w;
    let y = (&c + s(2)) - &c;
    assert_eq!((x.degree(), y.degree()), (128, 6));
    assert_eq!(x, y);
    assert_eq!(x.cmp(&y), Ordering::Equal);
    assert_eq!(hash(&x), hash(&y));
    assert_eq!(
        x.minimal_polynomial().unwrap(),
        Poly::from_ints(&[-2, 0, 1])
    );
}

#[test]
fn sorting_a_mixed_vector() {
    let w = motion_coefficient_of_degree_128();
    let c = Real::cos_pi(2, 7).unwrap();
    let plastic = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    let invalid_div = q(1, 0);
    let invalid_sqrt = s(-3);
    let mut v = vec![
        invalid_div.clone(),
        s(23),
        sqrt2_in_degree_256(),
        w.clone(),
        r(5),
        invalid_sqrt.clone(),
        c.clone(),
        q(-1, 3),
        plastic.clone(),
        -sqrt2_with_23(),
        r(1),
        sqrt2_with_23(),
    ];
    v.sort();
    let valid = &v[..10];
    for pair in valid.windows(2) {
        assert!(pair[0].to_f64() <= pair[1].to_f64(), "{pair:?}");
        assert_ne!(pair[1].cmp(&pair[0]), Ordering::Less);
    }
    assert!(valid.iter().all(|x| x.check().is_ok()));
    // the two copies of √2 are adjacent and equal
    let i = valid.iter().position(|x| *x == s(2)).unwrap();
    assert_eq!(valid[i + 1], s(2));
    // invalid values last, by the text of their errors
    let tail: Vec<String> = v[10..]
        .iter()
        .map(|x| x.check().unwrap_err().to_string())
        .collect();
    let mut want = vec![
        invalid_div.check().unwrap_err().to_string(),
        invalid_sqrt.check().unwrap_err().to_string(),
    ];
    want.sort();
    assert_eq!(tail, want);
}

// ---------------------------------------------------------------- Eq, Ord and Hash agree

/// Values from many fields, some stored twice in different fields, and invalid ones.
fn pool() -> Vec<Real> {
    let w = motion_coefficient_of_degree_128();
    let c = Real::cos_pi(2, 7).unwrap();
    vec![
        r(0),
        q(1, 2),
        s(2),
        sqrt2_in_degree_256(),
        sqrt2_with_23(),
        -sqrt2_with_23(),
        (&c + s(2)) - &c,
        s(23),
        c.clone(),
        (&c + s(3)) - s(3),
        w.clone(),
        (&w + s(2)) - s(2),
        Real::root_of(&Poly::from_ints(&[-2, 0, 0, 1]), 0).unwrap(),
        q(1, 0),
        s(-2),
        s(-2),
        Real::from_error(Error::Internal { what: "a".into() }),
        Real::from_error(Error::Internal { what: "b".into() }),
    ]
}

#[test]
fn eq_ord_and_hash_agree() {
    let v = pool();
    for x in &v {
        assert_eq!(x, x, "== is reflexive: {x:?}");
        assert_eq!(x.cmp(x), Ordering::Equal);
        for y in &v {
            let o = x.cmp(y);
            assert_eq!(x == y, o == Ordering::Equal, "{x:?} vs {y:?}");
            assert_eq!(y.cmp(x), o.reverse(), "{x:?} vs {y:?}");
            assert_eq!(x.partial_cmp(y), Some(o));
            if x == y {
                assert_eq!(hash(x), hash(y), "{x:?} vs {y:?}");
            }
            match (x.check(), y.check()) {
                (Ok(()), Ok(())) if x.to_f64() != y.to_f64() => {
                    assert_eq!(
                        Some(o),
                        x.to_f64().partial_cmp(&y.to_f64()),
                        "{x:?} vs {y:?}"
                    );
                }
                (Ok(()), Err(_)) => assert_eq!(o, Ordering::Less),
                (Err(_), Ok(())) => assert_eq!(o, Ordering::Greater),
                _ => {}
            }
        }
    }
    // transitivity along the sorted order
    let mut sorted = v.clone();
    sorted.sort();
    for i in 0..sorted.len() {
        for j in i..sorted.len() {
            assert_ne!(sorted[i].cmp(&sorted[j]), Ordering::Greater);
        }
    }
    let distinct: std::collections::HashSet<Real> = v.into_iter().collect();
    // 0, 1/2, √2 (four copies), −√2, √23, cos(2π/7) (two), w (two), ∛2, and four errors
    assert_eq!(distinct.len(), 12);
}

// ---------------------------------------------------------------- the coefficient limit

#[test]
fn construction_checks_the_coefficient_limit() {
    let big = BigInt::from(1) << 2_000_000u32;
    let e = Real::from(big.clone()).check().unwrap_err();
    let Error::LimitExceeded { needed, limit, .. } = &e else {
        panic!("{e}");
    };
    assert_eq!(needed, "2000001 bits");
    assert_eq!(limit, "Limits::max_coefficient_bits = 1048576");
    assert_eq!(
        e.to_string(),
        "an integer in ℚ needs 2000001 bits, past the limit Limits::max_coefficient_bits = 1048576; raise \
         it with Limits::set (or Limits::with for one computation), or keep the computation in \
         a smaller field"
    );
    // a rational with a long denominator, too
    let ratio = exactdq::Rational::new(BigInt::from(1), big.clone());
    assert!(Real::from(&ratio).check().is_err());
    assert!(Real::from(ratio).check().is_err());
    // just below the limit is fine, and a higher limit admits the big one
    assert!(Real::from(BigInt::from(1) << 1_048_575u32).check().is_ok());
    let wide = Limits {
        max_coefficient_bits: 1 << 22,
        ..Limits::current()
    };
    Limits::with(wide, || {
        let x = Real::from(big.clone());
        assert!(x.check().is_ok());
        assert_eq!(x.bits(), 2_000_001);
    });
    // a tighter limit refuses smaller numbers
    let tight = Limits {
        max_coefficient_bits: 100,
        ..Limits::current()
    };
    Limits::with(tight, || {
        assert!(Real::from(BigInt::from(1) << 99u32).check().is_ok());
        let e = Real::from(BigInt::from(1) << 100u32).check().unwrap_err();
        assert!(e.to_string().contains("needs 101 bits"), "{e}");
    });
}

// ---------------------------------------------------------------- the order agrees with f64

/// Generators of fields that pairwise combine, or not, under a degree limit of 8: square
/// roots, a nested root, cyclotomic bottoms and user cubics.
fn generators() -> Vec<Real> {
    vec![
        s(2),
        s(3),
        s(5),
        s(2) + s(3),
        (r(2) + s(2)).sqrt().unwrap(),
        Real::cos_pi(2, 7).unwrap(),
        Real::cos_pi(1, 9).unwrap(),
        Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap(),
        Real::root_of(&Poly::from_ints(&[-2, 0, 0, 1]), 0).unwrap(),
        Real::cos_pi(2, 7).unwrap() + s(2),
    ]
}

/// `a + b·g + c·h` for generators g, h (both may be the same) and small rationals.
fn value() -> impl Strategy<Value = (i64, i64, i64, i64, usize, usize)> {
    (
        -6i64..=6,
        1i64..=4,
        -4i64..=4,
        -3i64..=3,
        0usize..10,
        0usize..10,
    )
}

fn build(gens: &[Real], (a, d, b, c, g, h): (i64, i64, i64, i64, usize, usize)) -> Real {
    q(a, d) + r(b) * &gens[g] + q(c, 2) * &gens[h]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn order_agrees_with_f64(x in value(), y in value(), z in value()) {
        let gens = generators();
        let (a, b, c) = (build(&gens, x), build(&gens, y), build(&gens, z));
        // the same number as a, stored in a bigger field
        let a2 = (&a + s(7)) - s(7);
        prop_assume!([&a, &b, &c, &a2].iter().all(|v| v.check().is_ok()));
        // a small degree limit: most pairs of fields cannot be combined
        let tight = Limits { max_degree: 8, ..Limits::current() };
        Limits::with(tight, || -> Result<(), TestCaseError> {
            let (fa, fb) = (a.to_f64(), b.to_f64());
            let o = a.cmp(&b);
            if (fa - fb).abs() > 1e-9 {
                prop_assert_eq!(Some(o), fa.partial_cmp(&fb), "{:?} vs {:?}", a, b);
            }
            prop_assert_eq!(b.cmp(&a), o.reverse());
            prop_assert_eq!(a == b, o == Ordering::Equal);
            if a == b {
                prop_assert_eq!(hash(&a), hash(&b));
            }
            // the same number stored in another field
            prop_assert_eq!(&a2, &a);
            prop_assert_eq!(a2.cmp(&a), Ordering::Equal);
            prop_assert_eq!(hash(&a2), hash(&a));
            prop_assert_eq!(a2.cmp(&b), o);
            // transitivity
            if a <= b && b <= c {
                prop_assert!(a <= c);
            }
            Ok(())
        })?;
    }
}

use super::*;
use crate::scalar::rational;

type Q2 = Quadratic<2>;

fn q3(a: (i64, i64), b: (i64, i64)) -> Q3 {
    Q3::new(rational(a.0, a.1), rational(b.0, b.1))
}

#[test]
fn arithmetic_in_all_operator_forms() {
    let x = q3((1, 2), (1, 3));
    let y = q3((-2, 5), (3, 7));
    // (1/2 + √3/3)(−2/5 + 3√3/7) = −1/5 + 3/7 + (3/14 − 2/15)√3
    let prod = q3((-1, 5), (0, 1)) + q3((3, 7), (0, 1)) + q3((0, 1), (3, 14)) - q3((0, 1), (2, 15));
    assert_eq!(&x * &y, prod);
    assert_eq!(x.clone() * &y, prod);
    assert_eq!(&x * y.clone(), prod);
    assert_eq!(x.clone() * y.clone(), prod);
    let mut z = x.clone();
    z *= &y;
    assert_eq!(z, prod);
    assert_eq!(&x + &y, q3((1, 10), (16, 21)));
    assert_eq!(&x - &y, q3((9, 10), (-2, 21)));
    assert_eq!(-&x, q3((-1, 2), (-1, 3)));
    let mut w = x.clone();
    w += y.clone();
    w -= &y;
    assert_eq!(w, x);
}

#[test]
fn equality_and_hash_ignore_representation() {
    use std::collections::hash_map::DefaultHasher;
    let x = q3((1, 2), (1, 2));
    let unreduced =
        Quadratic::<3>::from_parts_unreduced(BigInt::from(6), BigInt::from(6), BigInt::from(12));
    assert_eq!(x, unreduced);
    let h = |v: &Q3| {
        let mut s = DefaultHasher::new();
        v.hash(&mut s);
        s.finish()
    };
    assert_eq!(h(&x), h(&unreduced));
    assert_ne!(x, q3((1, 2), (-1, 2)));
}

#[test]
fn normalize_many_shares_a_reduced_denominator() {
    let mut v = [q3((1, 2), (0, 1)), q3((1, 3), (1, 6)), q3((0, 1), (0, 1))];
    let before = v.clone();
    Q3::normalize_many(&mut v);
    assert_eq!(v, before);
    assert!(v.iter().all(|x| x.den == BigInt::from(6)));
    let mut w = [Quadratic::<3>::from_parts_unreduced(
        BigInt::from(4),
        BigInt::from(2),
        BigInt::from(8),
    )];
    Q3::normalize_many(&mut w);
    assert_eq!(
        (w[0].a.clone(), w[0].b.clone(), w[0].den.clone()),
        (BigInt::from(2), BigInt::from(1), BigInt::from(4))
    );
}

#[test]
fn inverse() {
    let x = q3((2, 3), (-5, 7));
    assert_eq!(&x * &x.try_inv().unwrap(), Q3::one());
    assert!(matches!(
        Q3::zero().try_inv(),
        Err(Error::DivisionByZero { .. })
    ));
    let two = Q3::from(2);
    assert_eq!(two.try_div(&Q3::from(4)).unwrap(), q3((1, 2), (0, 1)));
}

#[test]
fn sign_and_order_are_exact() {
    // 1351/780 is a convergent of √3 from above: √3 − 1351/780 < 0 by about 1e-6
    assert_eq!(q3((-1351, 780), (1, 1)).sign(), Ordering::Less);
    assert_eq!(q3((-265, 153), (1, 1)).sign(), Ordering::Greater);
    assert_eq!(Q3::zero().sign(), Ordering::Equal);
    let mut v = vec![
        q3((2, 1), (0, 1)),
        q3((0, 1), (1, 1)),
        q3((1, 1), (1, 2)),
        q3((-1, 1), (1, 1)),
    ];
    v.sort();
    assert_eq!(
        v,
        vec![
            q3((-1, 1), (1, 1)),
            q3((0, 1), (1, 1)),
            q3((1, 1), (1, 2)),
            q3((2, 1), (0, 1))
        ]
    );
}

#[test]
fn to_f64_is_correctly_rounded_under_cancellation() {
    // (√2 − 1)^30 = 152139002499 − 107578520350√2 ≈ 3.2865e-12 (DESIGN.md §3)
    let base = Q2::new(rational(-1, 1), rational(1, 1));
    let mut x = Q2::one();
    for _ in 0..30 {
        x *= &base;
    }
    assert_eq!(
        x,
        Q2::new(rational(152139002499, 1), rational(-107578520350, 1))
    );
    let naive = 152139002499.0 - 107578520350.0 * 2f64.sqrt();
    assert!(
        (naive - 3.2865e-12).abs() > 1e-13,
        "the naive value is wrong: {naive}"
    );
    let f = x.to_f64();
    // the correctly rounded value of 3.2864682414575872366…e-12
    assert_eq!(f, 3.286468241457587e-12);
    // a correctly rounded value: (√2 − 1)^30 = 1/(√2 + 1)^30, and (√2 + 1)^30 has no cancellation
    let mut y = Q2::one();
    for _ in 0..30 {
        y *= Q2::new(rational(1, 1), rational(1, 1));
    }
    assert_eq!(f, 1.0 / y.to_f64());
    assert_eq!(Q3::sqrt_d().to_f64(), 3f64.sqrt());
    assert_eq!((-Q3::sqrt_d()).to_f64(), -(3f64.sqrt()));
    assert_eq!(q3((1, 3), (1, 1)).to_f64(), 1.0 / 3.0 + 3f64.sqrt());
    assert_eq!(q3((4, 3), (-1, 1)).to_f64(), -0.39871747423554393);
}

#[test]
fn sqrt_in_the_field() {
    assert_eq!(q3((4, 9), (0, 1)).try_sqrt().unwrap(), q3((2, 3), (0, 1)));
    assert_eq!(q3((3, 4), (0, 1)).try_sqrt().unwrap(), q3((0, 1), (1, 2)));
    assert_eq!(
        Q2::new(rational(3, 1), rational(2, 1)).try_sqrt().unwrap(),
        Q2::new(rational(1, 1), rational(1, 1))
    );
    assert_eq!(
        Q2::new(rational(3, 1), rational(-2, 1)).try_sqrt().unwrap(),
        Q2::new(rational(-1, 1), rational(1, 1))
    );
    assert!(matches!(
        q3((-1, 1), (0, 1)).try_sqrt(),
        Err(Error::NegativeSqrt { .. })
    ));
    assert!(matches!(
        q3((2, 1), (0, 1)).try_sqrt(),
        Err(Error::NotInField { .. })
    ));
    assert!(matches!(
        q3((1, 1), (1, 1)).try_sqrt(),
        Err(Error::NotInField { .. })
    ));
}

#[test]
fn invalid_radicands_are_typed_errors() {
    for (bad, needle) in [
        (4, "2²"),
        (12, "ℚ(√3)"),
        (1, "rational"),
        (0, "rational"),
        (-3, "real"),
    ] {
        let e = match bad {
            4 => Quadratic::<4>::try_sqrt_d(),
            12 => Quadratic::<12>::try_sqrt_d().map(|_| Quadratic::<4>::zero()),
            1 => Quadratic::<1>::try_sqrt_d().map(|_| Quadratic::<4>::zero()),
            0 => Quadratic::<0>::try_sqrt_d().map(|_| Quadratic::<4>::zero()),
            _ => Quadratic::<-3>::try_sqrt_d().map(|_| Quadratic::<4>::zero()),
        }
        .unwrap_err()
        .to_string();
        assert!(e.contains(needle), "{bad}: {e}");
    }
    assert!(Quadratic::<4>::try_cos_sin_pi(1, 6).is_err());
    assert!(Quadratic::<6>::check_radicand().is_ok());
}

#[test]
fn trig_in_q_sqrt_d() {
    assert_eq!(
        Q3::try_cos_sin_pi(1, 3).unwrap(),
        (q3((1, 2), (0, 1)), q3((0, 1), (1, 2)))
    );
    assert_eq!(
        Q2::try_cos_sin_pi(3, 4).unwrap(),
        (
            Q2::new(rational(0, 1), rational(-1, 2)),
            Q2::new(rational(0, 1), rational(1, 2))
        )
    );
    let (c, _) = Quadratic::<5>::try_cos_sin_pi(1, 5)
        .map_err(|e| e.to_string())
        .unwrap_err()
        .split_once("sin")
        .map(|_| (0, 0))
        .unwrap();
    assert_eq!(c, 0);
    let e = Q2::try_cos_sin_pi(1, 6).unwrap_err().to_string();
    assert!(e.contains("√3") && e.contains("ℚ(√2)"), "{e}");
}

#[test]
fn large_radicands_are_checked_quickly() {
    // 2⁶³ − 25 is prime: the check is trial division in machine words up to its cube root
    let start = std::time::Instant::now();
    assert!(Quadratic::<9_223_372_036_854_775_783>::check_radicand().is_ok());
    // 3037000453² = 9223371751522205209, a square just below 2⁶³
    let e = Quadratic::<9_223_371_751_522_205_209>::check_radicand().unwrap_err();
    assert!(e.to_string().contains("3037000453²"), "{e}");
    assert!(start.elapsed().as_secs() < 5, "took {:?}", start.elapsed());
}

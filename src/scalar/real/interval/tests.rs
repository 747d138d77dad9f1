use super::*;
use proptest::prelude::*;

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

fn big(n: i64) -> BigInt {
    BigInt::from(n)
}

/// Whether the exact rational `x` lies in `iv`.
fn contains(iv: &Interval, x: &BigRational) -> bool {
    &iv.lo_rational() <= x && x <= &iv.hi_rational()
}

#[test]
fn shifts_round_towards_the_right_infinity() {
    assert_eq!(shr_floor(&big(-5), 1), big(-3));
    assert_eq!(shr_ceil(&big(-5), 1), big(-2));
    assert_eq!(shr_floor(&big(5), 1), big(2));
    assert_eq!(shr_ceil(&big(5), 1), big(3));
    assert_eq!(shr_floor(&big(-4), 2), big(-1));
    assert_eq!(shr_ceil(&big(-4), 2), big(-1));
}

#[test]
fn from_ratio_is_tight_and_outward() {
    let iv = Interval::from_ratio(&big(1), &big(3), 4).expect("non-zero denominator");
    // 16/3 = 5.33…
    assert_eq!((iv.lo().clone(), iv.hi().clone()), (big(5), big(6)));
    let iv = Interval::from_ratio(&big(-1), &big(3), 4).expect("non-zero denominator");
    assert_eq!((iv.lo().clone(), iv.hi().clone()), (big(-6), big(-5)));
    let iv = Interval::from_ratio(&big(1), &big(-3), 4).expect("non-zero denominator");
    assert_eq!((iv.lo().clone(), iv.hi().clone()), (big(-6), big(-5)));
    let iv = Interval::from_ratio(&big(3), &big(4), 4).expect("non-zero denominator");
    assert_eq!((iv.lo().clone(), iv.hi().clone()), (big(12), big(12)));
    assert!(Interval::from_ratio(&big(1), &big(0), 4).is_none());
}

#[test]
fn signs() {
    let p = Interval::from_rational(&q(1, 3), 10);
    assert_eq!(p.sign(), Some(Ordering::Greater));
    assert_eq!((-&p).sign(), Some(Ordering::Less));
    assert_eq!((&p - &p).sign(), None);
    assert!((&p - &p).contains_zero());
    assert_eq!(Interval::from_int(big(0)).sign(), Some(Ordering::Equal));
    assert_eq!(Interval::new(big(0), big(1), 3).sign(), None);
}

#[test]
fn sqrt_of_two() {
    let two = Interval::from_int(big(2)).with_prec(64);
    let r = two.sqrt().expect("non-negative");
    assert!(r.width() <= big(1));
    let s = (
        r.lo_rational() * r.lo_rational(),
        r.hi_rational() * r.hi_rational(),
    );
    assert!(s.0 < q(2, 1) && q(2, 1) < s.1);
    assert_eq!(r.to_f64(), Some(std::f64::consts::SQRT_2));
    assert!(Interval::from_int(big(-1)).sqrt().is_none());
    // a negative lower end from rounding reads as 0
    let z = Interval::new(big(-1), big(4), 2).sqrt().expect("touches 0");
    assert_eq!(z.lo(), &big(0));
    assert!(contains(&z, &q(1, 1)));
}

#[test]
fn floor_and_width() {
    let x = Interval::from_rational(&q(-7, 2), 8);
    assert_eq!(x.floor(), Some(big(-4)));
    let y = Interval::new(big(255), big(257), 8);
    assert_eq!(y.floor(), None);
    assert_eq!(y.floor_ends(), (big(0), big(1)));
    assert!(y.width_at_most(7));
    assert!(!y.width_at_most(8));
    assert_eq!(y.magnitude_bits(), 1);
}

#[test]
fn scaling_by_powers_of_two() {
    let x = Interval::from_rational(&q(3, 2), 20);
    let y = x.mul_pow2(3);
    assert!(contains(&y, &q(12, 1)));
    let z = x.mul_pow2(30);
    assert_eq!(z.prec(), 0);
    assert!(contains(
        &z,
        &(q(3, 2) * BigRational::from(BigInt::one() << 30u32))
    ));
}

fn rat() -> impl Strategy<Value = BigRational> {
    (any::<i64>(), 1i64..=i64::MAX).prop_map(|(n, d)| q(n, d))
}

fn small_rat() -> impl Strategy<Value = BigRational> {
    (-1_000_000i64..1_000_000, 1i64..10_000).prop_map(|(n, d)| q(n, d))
}

/// An interval of positive width around `x` at precision `p`, widened by `w` units.
fn around(x: &BigRational, p: u64, w: u8) -> Interval {
    let iv = Interval::from_rational(x, p);
    Interval::new(iv.lo() - u32::from(w), iv.hi() + u32::from(w), p)
}

proptest! {
    #[test]
    fn from_rational_encloses(x in rat(), p in 0u64..200) {
        let iv = Interval::from_rational(&x, p);
        prop_assert!(contains(&iv, &x));
        prop_assert!(iv.width() <= big(1));
    }

    #[test]
    fn ring_operations_enclose(
        x in small_rat(), y in small_rat(), px in 0u64..80, py in 0u64..80,
        wx in 0u8..4, wy in 0u8..4,
    ) {
        let a = around(&x, px, wx);
        let b = around(&y, py, wy);
        prop_assert!(contains(&(&a + &b), &(&x + &y)));
        prop_assert!(contains(&(&a - &b), &(&x - &y)));
        prop_assert!(contains(&(-&a), &(-&x)));
        let prod = &a * &b;
        prop_assert!(contains(&prod, &(&x * &y)));
        prop_assert_eq!(prod.prec(), px.max(py));
        prop_assert!(contains(&(&prod * &a), &(&x * &y * &x)));
        // the product is tight: it lies within the hull of the endpoint products, widened by
        // one unit of the result's precision on each side
        let ends = [
            a.lo_rational() * b.lo_rational(), a.lo_rational() * b.hi_rational(),
            a.hi_rational() * b.lo_rational(), a.hi_rational() * b.hi_rational(),
        ];
        let ulp = BigRational::new(BigInt::one(), BigInt::one() << prod.prec());
        let min = ends.iter().min().cloned().unwrap_or_default();
        let max = ends.iter().max().cloned().unwrap_or_default();
        prop_assert!(prod.lo_rational() > min - &ulp);
        prop_assert!(prod.hi_rational() < max + &ulp);
    }

    #[test]
    fn integer_operations_enclose(x in small_rat(), n in any::<i64>(), p in 0u64..100, w in 0u8..4) {
        let a = around(&x, p, w);
        let n = BigInt::from(n);
        prop_assert!(contains(&a.mul_int(&n), &(&x * BigRational::from(n.clone()))));
        match a.div_int(&n) {
            Some(d) => prop_assert!(contains(&d, &(&x / BigRational::from(n.clone())))),
            None => prop_assert!(n.is_zero()),
        }
        prop_assert!(contains(&a.with_prec(p / 2), &x));
        prop_assert!(contains(&a.with_prec(p + 17), &x));
        let k = p % 70;
        let two_k = BigRational::from(BigInt::one() << k);
        prop_assert!(contains(&a.mul_pow2(k), &(&x * &two_k)));
    }

    #[test]
    fn sqrt_encloses(x in 0i64..i64::MAX, d in 1i64..i64::MAX, p in 0u64..150, w in 0u8..4) {
        let x = q(x, d);
        let a = around(&x, p, w);
        let r = a.sqrt();
        prop_assert!(r.is_some());
        let r = r.unwrap_or_else(|| Interval::from_int(big(0)));
        prop_assert!(!r.lo().is_negative());
        // lo² ≤ x ≤ hi²
        prop_assert!(r.lo_rational() * r.lo_rational() <= x);
        prop_assert!(r.hi_rational() * r.hi_rational() >= x);
    }

    #[test]
    fn floor_and_f64_agree_with_exact(x in rat(), p in 0u64..200) {
        let iv = Interval::from_rational(&x, p);
        if let Some(f) = iv.floor() {
            prop_assert_eq!(f, x.floor().to_integer());
        }
        let exact = ratio_to_f64(x.numer(), x.denom());
        if let Some(f) = iv.to_f64() {
            prop_assert_eq!(f, exact);
        }
        // at 1200 bits every rational with 64-bit parts pins its f64 ... unless it is on a
        // boundary, where the ends may differ, but never both wrong
        let (lo, hi) = Interval::from_rational(&x, 1200).ends_to_f64();
        prop_assert!(lo == exact || hi == exact);
    }
}

use super::*;
use crate::scalar::real::{BottomKind, Limits};
use num_rational::BigRational;
use proptest::prelude::*;
use std::sync::Arc;

fn big(n: i64) -> BigInt {
    BigInt::from(n)
}

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(big(n), big(d))
}

/// ℚ(√2, √3): basis 1, √2, √3, √6.
fn q23() -> Arc<Tower> {
    Tower::rationals()
        .adjoin(QuadKind::Prime(2), vec![big(2)], "√2")
        .and_then(|t| t.adjoin(QuadKind::Prime(3), vec![big(3)], "√3"))
        .expect("a small field")
}

/// ℚ(√2): basis 1, √2.
fn q2() -> Arc<Tower> {
    Tower::rationals()
        .adjoin(QuadKind::Prime(2), vec![big(2)], "√2")
        .expect("a small field")
}

/// ℚ(√2)(√(2 + √2)): basis 1, √2, g, √2·g with g = √(2 + √2) = 2cos(π/8).
fn nested() -> Arc<Tower> {
    q2().adjoin(QuadKind::Nested, vec![big(2), big(1)], "√(2 + √2)")
        .expect("a small field")
}

/// ℚ(θ), θ = 2cos(2π/7), minimal polynomial x³ + x² − 2x − 1; basis 1, θ, θ².
fn cyc7() -> Arc<Tower> {
    Tower::with_bottom(
        BottomKind::Cyclotomic(7),
        vec![big(-1), big(-2), big(1), big(1)],
        (q(1, 1), q(2, 1)),
    )
    .expect("a small field")
}

/// ℚ(θ)(√2) over the cyclotomic bottom: basis 1, θ, θ², √2, θ√2, θ²√2.
fn cyc7_sqrt2() -> Arc<Tower> {
    cyc7()
        .adjoin(QuadKind::Prime(2), vec![big(2), big(0), big(0)], "√2")
        .expect("a small field")
}

fn real(tower: &Arc<Tower>, num: Vec<BigInt>, den: BigInt) -> Real {
    Real::from_tower_coefficients(tower.clone(), num, den)
}

fn ints(tower: &Arc<Tower>, num: &[i64], den: i64) -> Real {
    real(tower, num.iter().map(|&n| big(n)).collect(), big(den))
}

/// `(a, b)` with `(√2 − 1)^k = a + b√2`.
fn sqrt2_minus_1_pow(k: u32) -> (BigInt, BigInt) {
    let (mut a, mut b) = (big(1), big(0));
    for _ in 0..k {
        // (a + b√2)(−1 + √2) = (−a + 2b) + (a − b)√2
        let na = -&a + &b * 2;
        let nb = &a - &b;
        a = na;
        b = nb;
    }
    (a, b)
}

/// `x − r`, in `x`'s field, for a valid `x`.
fn minus_rational(x: &Real, r: &BigRational) -> Real {
    let (t, num, den) = parts(x).expect("a valid value");
    let mut out: Vec<BigInt> = num.iter().map(|n| n * r.denom()).collect();
    out[0] -= r.numer() * den;
    real(t, out, den * r.denom())
}

fn exact_f64(f: f64) -> BigRational {
    BigRational::from_float(f).expect("a finite float")
}

/// Checks that `f` is the float nearest to `x`: `x` lies strictly between the midpoints to the
/// two neighbouring floats.
fn assert_correctly_rounded(x: &Real, f: f64) {
    assert!(f.is_finite() && f != 0.0);
    let up = f64::from_bits(f.to_bits() + 1);
    let down = f64::from_bits(f.to_bits() - 1);
    let (lo, hi) = if f > 0.0 { (down, up) } else { (up, down) };
    let mid_lo = (exact_f64(lo) + exact_f64(f)) / BigInt::from(2);
    let mid_hi = (exact_f64(hi) + exact_f64(f)) / BigInt::from(2);
    assert_eq!(
        sign(&minus_rational(x, &mid_lo)).ok(),
        Some(Ordering::Greater)
    );
    assert_eq!(sign(&minus_rational(x, &mid_hi)).ok(), Some(Ordering::Less));
}

#[test]
fn zero_and_rationals_are_exact() {
    let t = q23();
    assert_eq!(
        sign(&ints(&t, &[0, 0, 0, 0], 5)).ok(),
        Some(Ordering::Equal)
    );
    assert_eq!(
        sign(&ints(&t, &[-3, 0, 0, 0], 5)).ok(),
        Some(Ordering::Less)
    );
    assert_eq!(to_f64(&ints(&t, &[1, 0, 0, 0], 3)), 1.0 / 3.0);
    assert_eq!(floor_scaled(&ints(&t, &[-7, 0, 0, 0], 2), 1), big(-7));
    assert_eq!(floor_scaled(&ints(&t, &[-7, 0, 0, 0], 2), 0), big(-4));
}

#[test]
fn sign_under_cancellation_to_40_digits() {
    // (√2 − 1)^105 ≈ 6.5·10^(−41): its integer expansion cancels to 40 digits
    let (a, b) = sqrt2_minus_1_pow(105);
    assert!(a.bits() > 130);
    for t in [q2(), q23(), nested(), cyc7_sqrt2()] {
        let d = t.bottom_degree();
        let n = t.degree();
        let mut num = vec![BigInt::zero(); n];
        num[0] = a.clone();
        num[d] = b.clone(); // √2 is the first generator
        let x = real(&t, num.clone(), big(1));
        assert_eq!(
            sign(&x).ok(),
            Some(Ordering::Greater),
            "{}",
            t.field_description()
        );
        let neg = real(&t, num.iter().map(|c| -c).collect(), big(1));
        assert_eq!(sign(&neg).ok(), Some(Ordering::Less));
        // 6·10^(−41) < x < 7·10^(−41)
        let e41 = BigRational::from(num_traits::pow(big(10), 41));
        let six = BigRational::from(big(6)) / &e41;
        let seven = BigRational::from(big(7)) / &e41;
        assert_eq!(
            sign(&minus_rational(&x, &six)).ok(),
            Some(Ordering::Greater)
        );
        assert_eq!(sign(&minus_rational(&x, &seven)).ok(), Some(Ordering::Less));
        assert_correctly_rounded(&x, to_f64(&x));
    }
}

#[test]
fn a_power_minus_its_nearest_integer() {
    // (1 + √2)^105 − L with L = (1 + √2)^105 + (1 − √2)^105 the integer next to it:
    // the two agree to 40 decimals after the point (and 40 before)
    let (mut a, mut b) = (big(1), big(0));
    for _ in 0..105 {
        let na = &a + &b * 2;
        let nb = &a + &b;
        a = na;
        b = nb;
    }
    let t = q23();
    let x = real(&t, vec![a.clone(), b.clone(), big(0), big(0)], big(1));
    let l = &a * 2; // the √2 parts cancel in L
    let diff = real(&t, vec![&a - &l, b.clone(), big(0), big(0)], big(1));
    assert_eq!(sign(&diff).ok(), Some(Ordering::Greater));
    assert_eq!(floor_scaled(&x, 0), l); // x = L + 6.5·10^(−41)
    assert_eq!(
        to_decimal(&diff, 40).ok().as_deref(),
        Some("0.0000000000000000000000000000000000000001")
    );
    assert_eq!(
        to_decimal(&diff, 39).ok().as_deref(),
        Some("0.000000000000000000000000000000000000000")
    );
}

#[test]
fn decimal_expansion_of_sqrt2() {
    let x = ints(&q2(), &[0, 1], 1);
    // √2 = 1.41421356237309504880168872420969807856967187537694|807…: the 50th place rounds up
    assert_eq!(
        to_decimal(&x, 50).ok().as_deref(),
        Some("1.41421356237309504880168872420969807856967187537695")
    );
    assert_eq!(
        to_decimal(&x, 49).ok().as_deref(),
        Some("1.4142135623730950488016887242096980785696718753769")
    );
    assert_eq!(to_decimal(&x, 0).ok().as_deref(), Some("1"));
    let y = ints(&q23(), &[0, -1, 0, 0], 1000);
    assert_eq!(to_decimal(&y, 5).ok().as_deref(), Some("-0.00141"));
    assert_eq!(to_decimal(&y, 2).ok().as_deref(), Some("0.00"));
    assert_eq!(to_decimal(&y, 3).ok().as_deref(), Some("-0.001"));
}

#[test]
fn rational_decimals_round_half_away_from_zero() {
    let t = q23();
    let d = |n, den, digits| to_decimal(&ints(&t, &[n, 0, 0, 0], den), digits).ok();
    assert_eq!(d(1, 8, 2).as_deref(), Some("0.13"));
    assert_eq!(d(-1, 8, 2).as_deref(), Some("-0.13"));
    assert_eq!(d(1, 3, 3).as_deref(), Some("0.333"));
    assert_eq!(d(2, 3, 3).as_deref(), Some("0.667"));
    assert_eq!(d(5, 2, 0).as_deref(), Some("3"));
    assert_eq!(d(-5, 2, 0).as_deref(), Some("-3"));
    assert_eq!(d(-1, 1000, 2).as_deref(), Some("0.00"));
    assert_eq!(d(1234, 1, 3).as_deref(), Some("1234.000"));
    assert_eq!(d(0, 1, 1).as_deref(), Some("0.0"));
}

#[test]
fn nested_generator() {
    let t = nested();
    // g = √(2 + √2) = 2cos(π/8)
    let g = ints(&t, &[0, 0, 1, 0], 1);
    assert_eq!(to_f64(&g), 2.0 * (std::f64::consts::PI / 8.0).cos());
    assert_correctly_rounded(&g, to_f64(&g));
    assert_eq!(
        to_decimal(&g, 30).ok().as_deref(),
        Some("1.847759065022573512256366378794")
    );
    // √2·g − g = (√2 − 1)·2cos(π/8) ≈ 0.765367
    let h = ints(&t, &[0, 0, -1, 1], 1);
    assert_eq!(to_decimal(&h, 6).ok().as_deref(), Some("0.765367"));
    assert_correctly_rounded(&h, to_f64(&h));
}

#[test]
fn cyclotomic_bottom() {
    let t = cyc7();
    let theta = ints(&t, &[0, 1, 0], 1);
    assert_eq!(
        to_decimal(&theta, 40).ok().as_deref(),
        Some("1.2469796037174670610500097680084796212645")
    );
    assert_correctly_rounded(&theta, to_f64(&theta));
    // cos(π/7) = (θ² + θ − 1)/2
    let c = ints(&t, &[-1, 1, 1], 2);
    assert_eq!(
        to_decimal(&c, 60).ok().as_deref(),
        Some("0.900968867902419126236102319507445051165919162131857150053562")
    );
    assert_eq!(to_f64(&c), (std::f64::consts::PI / 7.0).cos());
    // θ² + θ − 2 < 0 (θ ≈ 1.247: θ² + θ ≈ 2.802) and θ³ = −θ² + 2θ + 1 > 0
    assert_eq!(sign(&ints(&t, &[-3, 1, 1], 1)).ok(), Some(Ordering::Less));
    assert_eq!(
        sign(&ints(&t, &[-2, 1, 1], 1)).ok(),
        Some(Ordering::Greater)
    );
    // over the bottom, √2
    let u = ints(&cyc7_sqrt2(), &[0, 0, 0, 0, 1, 0], 1); // θ√2 ≈ 1.76350
    assert_eq!(to_decimal(&u, 5).ok().as_deref(), Some("1.76350"));
}

#[test]
fn a_root_next_to_another_root() {
    // x³ − 2(100x − 1)² = x³ − 20000x² + 400x − 2 (Eisenstein at 2) has two roots
    // 0.01 ± 7·10^(−6); the smaller one, from the interval (0.0099, 0.01)
    let f = vec![big(-2), big(400), big(-20000), big(1)];
    let t = Tower::with_bottom(
        BottomKind::Root {
            poly: crate::scalar::poly::Poly::from_bigints(&f),
            index: 0,
            origin: crate::scalar::real::Origin::default(),
        },
        f,
        (q(99, 10000), q(1, 100)),
    )
    .expect("a small field");
    let theta = ints(&t, &[0, 1, 0], 1);
    assert_eq!(
        to_decimal(&theta, 70).ok().as_deref(),
        Some("0.0099929364229198402735484633303530185469539703288571786083789689496317")
    );
    assert_correctly_rounded(&theta, to_f64(&theta));
    // θ − 1/100 < 0, with the other root just above 1/100
    assert_eq!(
        sign(&ints(&t, &[-1, 100, 0], 100)).ok(),
        Some(Ordering::Less)
    );
}

#[test]
fn decimals_of_trig_values() {
    let d = |x: Result<Real>, digits| x.and_then(|x| to_decimal(&x, digits)).ok();
    assert_eq!(
        d(Real::cos_pi(1, 7), 60).as_deref(),
        Some("0.900968867902419126236102319507445051165919162131857150053562")
    );
    assert_eq!(
        d(Real::sin_pi(1, 9), 50).as_deref(),
        Some("0.34202014332566873304409961468225958076308336751416")
    );
    // cos(2π/5) = (√5 − 1)/4
    assert_eq!(
        d(Real::cos_pi(2, 5), 40).as_deref(),
        Some("0.3090169943749474241022934171828190588602")
    );
    for (p, q) in [(1, 7), (2, 9), (3, 11), (1, 13), (5, 24), (7, 17)] {
        let c = Real::cos_pi(p, q).expect("a rational multiple of π");
        let f = to_f64(&c);
        // libm's cos of the rounded angle may be an ulp off (cos(7π/17) is): the exact check
        // is against the neighbouring floats
        let libm = (std::f64::consts::PI * p as f64 / q as f64).cos();
        assert!((f - libm).abs() <= 2.0 * f64::EPSILON, "cos({p}π/{q})");
        assert_correctly_rounded(&c, f);
    }
}

#[test]
fn enclosures_are_as_narrow_as_asked() {
    let g = ints(&nested(), &[1, 2, 3, 4], 7); // (1 + 2√2 + (3 + 4√2)·√(2 + √2))/7
    for bits in [0, 1, 10, 100, 1000] {
        let iv = enclose(&g, bits).expect("a valid value");
        assert!(iv.width_at_most(bits), "{bits}");
        // the value ≈ 2.8320297 (its correctly rounded f64) lies between the rounded ends
        let f = to_f64(&g);
        let (lo, hi) = iv.ends_to_f64();
        assert!(lo <= f && f <= hi);
    }
    assert!(enclose(&Real::invalid(Error::ZeroAxis), 8).is_err());
}

#[test]
fn floor_for_hash() {
    let x = ints(&q23(), &[0, 1, 0, 0], 1);
    // floor(√2·2^64) = isqrt(2^129)
    let expected = (BigInt::one() << 129u32).sqrt();
    assert_eq!(floor_scaled(&x, 64), expected);
    let neg = ints(&q23(), &[0, -1, 0, 0], 1);
    assert_eq!(floor_scaled(&neg, 64), -expected - 1);
    // the same number in two fields floors the same
    let y = ints(&q2(), &[0, 1], 1);
    assert_eq!(floor_scaled(&y, 64), floor_scaled(&x, 64));
}

#[test]
fn invalid_values_carry_their_error() {
    let bad = Real::invalid(Error::DivisionByZero { what: "1/0".into() });
    assert!(sign(&bad).is_err());
    assert!(to_f64(&bad).is_nan());
    assert!(to_decimal(&bad, 3).is_err());
    assert_eq!(floor_scaled(&bad, 8), BigInt::zero());
}

#[test]
fn precision_is_capped_by_the_limits() {
    // (√2 − 1)^400 ≈ 2^(−508) needs more than 100 bits after the point
    let (a, b) = sqrt2_minus_1_pow(400);
    let x = real(&q23(), vec![a, b, big(0), big(0)], big(1));
    let tight = Limits {
        max_coefficient_bits: 100,
        ..Limits::current()
    };
    let e = Limits::with(tight, || sign(&x));
    assert!(matches!(e, Err(Error::LimitExceeded { .. })), "{e:?}");
    // 40 digits need 134 bits
    let e = Limits::with(tight, || to_decimal(&ints(&q2(), &[0, 1], 1), 40));
    assert!(matches!(e, Err(Error::LimitExceeded { .. })), "{e:?}");
    let e = Limits::with(tight, || to_decimal(&ints(&q2(), &[1, 0], 3), 40));
    assert!(matches!(e, Err(Error::LimitExceeded { .. })), "{e:?}");
    assert!(to_decimal(&ints(&q2(), &[0, 1], 1), usize::MAX).is_err());
    assert_eq!(sign(&x).ok(), Some(Ordering::Greater));
}

/// The parts of a small element of ℚ(√2, √3), the nested tower or ℚ(θ)(√2).
fn element() -> impl Strategy<Value = (usize, Vec<i64>, i64)> {
    (
        0usize..3,
        proptest::collection::vec(-1_000_000_000i64..1_000_000_000, 6),
        1i64..1_000_000,
    )
}

fn build((which, c, den): (usize, Vec<i64>, i64)) -> Real {
    let t = [q23(), nested(), cyc7_sqrt2()][which].clone();
    let n = t.degree();
    ints(&t, &c[..n], den)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn to_f64_is_correctly_rounded(x in element()) {
        let x = build(x);
        let f = to_f64(&x);
        if f != 0.0 {
            assert_correctly_rounded(&x, f);
        }
    }

    #[test]
    fn to_f64_under_cancellation_down_to_subnormals(k in 0u32..900, c in -1000i64..1000) {
        // c·(√2 − 1)^k ≈ c·2^(−1.27k): from ordinary sizes down past the subnormals
        let (a, b) = sqrt2_minus_1_pow(k);
        let x = real(&q23(), vec![&a * c, &b * c, big(0), big(0)], big(1));
        let f = to_f64(&x);
        if f == 0.0 {
            // below half the smallest subnormal
            let half_min = exact_f64(f64::from_bits(1)) / BigInt::from(2);
            prop_assert!(c == 0 || sign(&minus_rational(&x, &half_min)).ok() == Some(Ordering::Less));
            prop_assert!(c == 0 || sign(&minus_rational(&x, &-half_min)).ok() == Some(Ordering::Greater));
        } else {
            assert_correctly_rounded(&x, f);
        }
    }

    #[test]
    fn quadratic_shortcuts_agree_with_enclosures(
        a in any::<i64>(), b in any::<i64>(), den in 1i64..i64::MAX, bits in 0u64..200,
    ) {
        // a + b√2 in ℚ(√2) takes the exact shortcuts, in ℚ(√2, √3) the enclosures
        let x = ints(&q2(), &[a, b], den);
        let y = ints(&q23(), &[a, b, 0, 0], den);
        prop_assert_eq!(floor_scaled(&x, bits), floor_scaled(&y, bits));
        prop_assert_eq!(sign(&x).ok(), sign(&y).ok());
        prop_assert_eq!(to_f64(&x).to_bits(), to_f64(&y).to_bits());
    }

    #[test]
    fn sign_floor_and_decimal_agree(x in element()) {
        let x = build(x);
        let s = sign(&x).ok();
        let f = to_f64(&x);
        prop_assert_eq!(s, f.partial_cmp(&0.0));
        let fl = floor_scaled(&x, 0);
        prop_assert_eq!(Some(fl.clone()), BigInt::from_f64_floor(f));
        let dec = to_decimal(&x, 10).ok().unwrap_or_default();
        let parsed: f64 = dec.parse().unwrap_or(f64::NAN);
        prop_assert!((parsed - f).abs() <= 0.6e-10 + f.abs() * 1e-15, "{} vs {}", dec, f);
    }
}

/// `floor` of a float as a big integer.
trait FromF64Floor {
    fn from_f64_floor(f: f64) -> Option<BigInt>;
}

impl FromF64Floor for BigInt {
    fn from_f64_floor(f: f64) -> Option<BigInt> {
        num_traits::FromPrimitive::from_f64(f.floor())
    }
}

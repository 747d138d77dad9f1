use super::*;

const TAU: f64 = std::f64::consts::TAU;

fn close(x: f64, y: f64) -> bool {
    (x - y).abs() < 1e-9
}

#[test]
fn angles_as_turn_fractions() {
    assert_eq!(turn_fraction(1, 3).unwrap(), (1, 6));
    assert_eq!(turn_fraction(2, 3).unwrap(), (1, 3));
    assert_eq!(turn_fraction(-1, 3).unwrap(), (5, 6));
    assert_eq!(turn_fraction(1, -3).unwrap(), (5, 6));
    assert_eq!(turn_fraction(0, 5).unwrap(), (0, 1));
    assert_eq!(turn_fraction(4, 2).unwrap(), (0, 1));
    assert_eq!(turn_fraction(1, 1).unwrap(), (1, 2));
    assert_eq!(turn_fraction(23, 180).unwrap(), (23, 360));
    assert!(matches!(
        turn_fraction(1, 0),
        Err(Error::InvalidAngle { .. })
    ));
    // extremes do not overflow
    assert_eq!(
        turn_fraction(1, i64::MIN).unwrap(),
        ((1u128 << 64) - 1, 1u128 << 64)
    );
    assert_eq!(turn_fraction(i64::MIN, i64::MIN).unwrap(), (1, 2));
    assert_eq!(turn_fraction(i64::MAX, 1).unwrap(), (1, 2));
}

#[test]
fn degrees_of_cos_sin_fields() {
    assert_eq!(cos_sin_degree(1), Some(1)); // angle 0
    assert_eq!(cos_sin_degree(2), Some(1)); // π
    assert_eq!(cos_sin_degree(4), Some(1)); // π/2
    assert_eq!(cos_sin_degree(8), Some(2)); // π/4: √2
    assert_eq!(cos_sin_degree(3), Some(2)); // 2π/3: √3
    assert_eq!(cos_sin_degree(6), Some(2));
    assert_eq!(cos_sin_degree(12), Some(2)); // π/6
    assert_eq!(cos_sin_degree(16), Some(4)); // π/8
    assert_eq!(cos_sin_degree(14), Some(6)); // π/7: ℚ(θ_28)
    assert_eq!(cos_sin_degree(2 * 65537), Some(65536)); // π/65537
    assert_eq!(cos_sin_degree(1 << 64), None);
}

#[test]
fn modular_inverses() {
    assert_eq!(mod_inverse(3, 8), Some(3));
    assert_eq!(mod_inverse(2, 4), None);
    assert_eq!(mod_inverse(0, 1), Some(0));
    assert_eq!(mod_inverse(5, 17), Some(7));
}

#[test]
fn gauss_periods_give_two_cos() {
    for f in [3, 5, 17, 257] {
        let theta: f64 = fermat_theta(f).unwrap();
        assert!(
            close(theta, 2.0 * (TAU / f as f64).cos()),
            "θ_{f} = {theta}"
        );
    }
    assert!(fermat_theta::<f64>(7).is_err());
}

#[test]
fn constructible_units_match_f64() {
    for m in 1..=1100u128 {
        if !cyclotomic::is_constructible(m as u64) {
            continue;
        }
        let step = (m / 40).max(1);
        for a in (0..m).step_by(step as usize) {
            let u: Unit<f64> = constructible_unit(a, m).unwrap();
            let x = TAU * a as f64 / m as f64;
            assert!(close(u.cos, x.cos()) && close(u.sin, x.sin()), "2π·{a}/{m}");
        }
    }
    assert!(constructible_unit::<f64>(1, 7).is_err());
}

#[test]
fn half_angles_and_powers() {
    let w: Unit<f64> = two_power_unit(4).unwrap(); // π/8
    assert!(close(w.cos, (2.0 + 2f64.sqrt()).sqrt() / 2.0));
    let w3 = w.pow(3);
    assert!(close(w3.cos, (3.0 * TAU / 16.0).cos()));
    assert!(close(w.pow(16).cos, 1.0) && close(w.pow(16).sin, 0.0));
    let u: Unit<f64> = fermat_unit(5).unwrap();
    assert!(close(u.cos, (5f64.sqrt() - 1.0) / 4.0));
    assert!(close(u.sin, (10.0 + 2.0 * 5f64.sqrt()).sqrt() / 4.0));
}

fn r(n: i64) -> Real {
    Real::from(n)
}

fn sqrt(x: Real) -> Real {
    x.sqrt().unwrap()
}

#[test]
fn radical_values() {
    use crate::scalar::ToF64;
    // cos(π/8) = √(2 + √2)/2
    let c8 = Real::cos_pi(1, 8).unwrap();
    assert_eq!(c8, sqrt(r(2) + sqrt(r(2))) * Real::rational(1, 2));
    // cos(2π/5) = (√5 − 1)/4, sin(π/5) = √(10 − 2√5)/4
    assert_eq!(
        Real::cos_pi(2, 5).unwrap(),
        (sqrt(r(5)) - r(1)) * Real::rational(1, 4)
    );
    assert_eq!(
        Real::sin_pi(1, 5).unwrap(),
        sqrt(r(10) - r(2) * sqrt(r(5))) * Real::rational(1, 4)
    );
    // cos(2π/3) = −1/2, sin(π/3) = √3/2, cos(π/12) = (√6 + √2)/4
    assert_eq!(Real::cos_pi(2, 3).unwrap(), Real::rational(-1, 2));
    assert_eq!(
        Real::sin_pi(1, 3).unwrap(),
        sqrt(r(3)) * Real::rational(1, 2)
    );
    assert_eq!(
        Real::cos_pi(1, 12).unwrap(),
        (sqrt(r(6)) + sqrt(r(2))) * Real::rational(1, 4)
    );
    let (c, s) = Real::try_cos_sin_pi(1, 8).unwrap();
    assert!(close(c.to_f64(), (std::f64::consts::PI / 8.0).cos()));
    assert!(close(s.to_f64(), (std::f64::consts::PI / 8.0).sin()));
}

#[test]
fn cyclotomic_values() {
    use crate::scalar::ToF64;
    let c = Real::cos_pi(2, 7).unwrap();
    assert!(close(c.to_f64(), (TAU / 7.0).cos()));
    // 8c³ + 4c² − 4c − 1 = 0
    let poly = r(8) * &c * &c * &c + r(4) * &c * &c - r(4) * &c - r(1);
    assert_eq!(poly, r(0));
    let (c, s) = Real::try_cos_sin_pi(1, 7).unwrap();
    assert_eq!(c.clone() * &c + s.clone() * &s, r(1));
    assert!(close(s.to_f64(), (std::f64::consts::PI / 7.0).sin()));
    // cos(π/7) lives in ℚ(θ_7) as well: cos(π/7) = −cos(6π/7)
    assert_eq!(Real::cos_pi(1, 7).unwrap(), c);
}

#[test]
fn limits_are_checked_first() {
    let e = Real::try_cos_sin_pi(1, 65537).unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
    assert!(e.to_string().contains("cos(π/65537)"), "{e}");
    let e = Real::cos_pi(1, i64::MAX).unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
    let e = Real::sin_pi(1, i64::MIN).unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e}");
    assert!(matches!(
        Real::try_cos_sin_pi(1, 0),
        Err(Error::InvalidAngle { .. })
    ));
}

#[test]
fn dickson_values_by_doubling() {
    let t = 0.7f64;
    for k in 0..40u128 {
        let d = dickson_value(&(2.0 * t.cos()), k);
        assert!(close(d, 2.0 * (k as f64 * t).cos()), "D_{k}");
    }
}

#[test]
fn single_values_live_in_their_own_field() {
    // cos(2π/17) has degree 8 (no sine generator); so has cos(2π/15) degree φ(15)/2 = 4, and
    // cos(2π/255) degree 64, although their sines need twice that
    assert_eq!(Real::cos_pi(2, 17).unwrap().degree(), 8);
    for (m, degree) in [(15, 4), (51, 16), (85, 32)] {
        for a in [1, 2, 7, 11] {
            let c = Real::cos_pi(2 * a, m).unwrap();
            assert_eq!(c.degree(), degree, "cos(2·{a}π/{m})");
            let x = 2.0 * a as f64 * std::f64::consts::PI / m as f64;
            use crate::scalar::ToF64;
            assert!(close(c.to_f64(), x.cos()), "cos(2·{a}π/{m})");
            let (cp, s) = Real::try_cos_sin_pi(2 * a, m).unwrap();
            assert_eq!(cp.degree(), degree);
            assert_eq!(s.degree(), 2 * degree, "sin(2·{a}π/{m})");
            assert_eq!(cp.clone() * &cp + s.clone() * &s, r(1));
        }
    }
    assert_eq!(Real::cos_pi(4, 17).unwrap().degree(), 8);
    assert_eq!(Real::cos_pi(1, 8).unwrap().degree(), 4);
    assert_eq!(Real::cos_pi(2, 7).unwrap().degree(), 3);
    use crate::scalar::ToF64;
    for a in 0..34 {
        let c = Real::cos_pi(a, 17).unwrap().to_f64();
        assert!(
            close(c, (a as f64 * std::f64::consts::PI / 17.0).cos()),
            "cos({a}π/17)"
        );
    }
}

#[test]
fn rational_values_are_plain_rationals() {
    assert_eq!(Real::cos_pi(1, 3).unwrap().degree(), 1);
    assert_eq!(Real::sin_pi(1, 6).unwrap().degree(), 1);
    let (c, s) = Real::try_cos_sin_pi(1, 3).unwrap();
    assert_eq!((c.degree(), s.degree()), (1, 2));
    let (c, s) = Real::try_cos_sin_pi(2, 3).unwrap();
    assert_eq!(c, Real::rational(-1, 2));
    assert_eq!(s.degree(), 2);
    // sin(2π/17) keeps its sine generator, cos(2π/17) drops it
    assert_eq!(Real::sin_pi(2, 17).unwrap().degree(), 16);
}

#[test]
fn memoized_values_respect_the_limits_in_force() {
    // computed (and memoized) under the default limits …
    assert_eq!(Real::cos_pi(2, 7).unwrap().degree(), 3);
    assert!(Real::try_cos_sin_pi(2, 7).is_ok());
    // … not handed out under smaller ones
    let tight = Limits {
        max_degree: 2,
        ..Limits::current()
    };
    Limits::with(tight, || {
        assert!(matches!(
            Real::cos_pi(2, 7),
            Err(Error::LimitExceeded { .. })
        ));
        assert!(matches!(
            Real::try_cos_sin_pi(2, 7),
            Err(Error::LimitExceeded { .. })
        ));
    });
    // and the same values again afterwards
    assert_eq!(Real::cos_pi(2, 7).unwrap(), Real::cos_pi(-2, 7).unwrap());
}

#[test]
fn the_memo_is_bounded() {
    static MEMO: Memo<u32, u32> = Memo::new();
    for k in 0..(MEMO_ENTRIES as u32 + 10) {
        assert_eq!(memoized(&MEMO, k, || Ok(k * 2)).unwrap(), k * 2);
        assert!(MEMO.get().unwrap().lock().unwrap().len() <= MEMO_ENTRIES);
    }
    // errors are not stored
    assert!(
        memoized(&MEMO, 10_000, || Err(Error::DivisionByZero {
            what: "x".into()
        }))
        .is_err()
    );
    assert_eq!(memoized(&MEMO, 10_000, || Ok(1)).unwrap(), 1);
}

#[test]
fn theta_interval_isolates_the_largest_root_of_psi() {
    use crate::scalar::poly::{Poly, real_root_intervals};
    // Ψ_n has degree 1 for n ≤ 4 and n = 6 (then θ is rational and needs no interval)
    for n in (5..=90u64).filter(|&n| n != 6) {
        let Some((lo, hi)) = super::theta_interval(n) else {
            panic!("no interval for n = {n}");
        };
        let psi = crate::scalar::cyclotomic::RealCyclotomic::shared(n)
            .psi()
            .clone();
        let roots = real_root_intervals(&Poly::from_bigints(&psi));
        let inside = roots.iter().filter(|r| r.hi > lo && r.lo < hi).count();
        let top = roots.last().unwrap();
        assert_eq!(inside, 1, "n = {n}");
        assert!(top.hi > lo && top.lo < hi, "n = {n}");
    }
}

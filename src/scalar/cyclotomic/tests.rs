use super::*;

fn ip(c: &[i64]) -> IntPoly {
    int_poly(c)
}

fn eval_at(p: &[BigInt], x: f64) -> f64 {
    eval_f64(p, x)
}

/// Whether p(x) ≈ want, with a tolerance scaled to the size of the terms (Horner in f64 loses
/// digits to cancellation when the coefficients are large).
fn close(p: &[BigInt], x: f64, want: f64) -> bool {
    use num_traits::ToPrimitive;
    let scale: f64 = p
        .iter()
        .enumerate()
        .map(|(k, c)| c.to_f64().unwrap_or(f64::MAX).abs() * x.abs().powi(k as i32))
        .sum();
    (eval_at(p, x) - want).abs() <= 1e-13 * scale + 1e-9
}

#[test]
fn factorisation_of_small_and_large_words() {
    assert!(factorize(1).is_empty());
    assert_eq!(factorize(360), vec![(2, 3), (3, 2), (5, 1)]);
    assert_eq!(factorize(65537), vec![(65537, 1)]);
    // 2⁶⁴ − 1 = 3·5·17·257·641·65537·6700417
    assert_eq!(
        factorize(u64::MAX),
        vec![
            (3, 1),
            (5, 1),
            (17, 1),
            (257, 1),
            (641, 1),
            (65537, 1),
            (6700417, 1)
        ]
    );
    // a Mersenne prime and a product of two primes near 2³²
    assert_eq!(factorize((1 << 61) - 1), vec![((1 << 61) - 1, 1)]);
    assert_eq!(
        factorize(4294967291 * 4294967279),
        vec![(4294967279, 1), (4294967291, 1)]
    );
    for n in 1..3000u64 {
        let f = factorize(n);
        assert_eq!(f.iter().map(|&(p, e)| p.pow(e)).product::<u64>(), n);
        assert!(f.iter().all(|&(p, _)| is_prime(p)), "{n}: {f:?}");
    }
}

#[test]
fn totient_matches_counting() {
    for n in 1..400u64 {
        let count = (1..=n).filter(|k| k.gcd(&n) == 1).count() as u64;
        assert_eq!(totient(n), count, "φ({n})");
    }
    assert_eq!(totient(u64::MAX), 2 * 4 * 16 * 256 * 640 * 65536 * 6700416);
    assert_eq!(real_degree(7), 3);
    assert_eq!(real_degree(2), 1);
    assert_eq!(real_degree(1), 1);
}

#[test]
fn conductors() {
    assert_eq!(conductor(1), Some(1));
    assert_eq!(conductor(2), Some(8));
    assert_eq!(conductor(3), Some(12));
    assert_eq!(conductor(5), Some(5));
    assert_eq!(conductor(6), Some(24));
    assert_eq!(conductor(7), Some(28));
    assert_eq!(conductor(21), Some(21));
    assert_eq!(conductor(4), None);
    assert_eq!(conductor(0), None);
    assert_eq!(conductor(u64::MAX / 2), None); // 4m overflows (and it is square-free or not)
}

#[test]
fn constructibility() {
    for m in [
        1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 16, 17, 20, 24, 257, 65537, 4294967295,
    ] {
        assert!(is_constructible(m), "{m}");
    }
    for m in [0, 7, 9, 11, 13, 14, 18, 25, 45, 51 * 3] {
        assert!(!is_constructible(m), "{m}");
    }
    for m in 1..5000u64 {
        assert_eq!(is_constructible(m), totient(m).is_power_of_two(), "{m}");
    }
}

#[test]
fn legendre_symbols() {
    let squares: Vec<i64> = (1..13).map(|a: i64| a * a % 13).collect();
    for a in 1..13 {
        assert_eq!(legendre(a, 13) == 1, squares.contains(&a), "{a}");
    }
    assert_eq!(legendre(0, 7), 0);
    assert_eq!(legendre(-1, 7), -1);
    assert_eq!(legendre(-1, 13), 1);
}

#[test]
fn cyclotomic_polynomials() {
    assert_eq!(cyclotomic_poly(1), ip(&[-1, 1]));
    assert_eq!(cyclotomic_poly(2), ip(&[1, 1]));
    assert_eq!(cyclotomic_poly(6), ip(&[1, -1, 1]));
    assert_eq!(cyclotomic_poly(12), ip(&[1, 0, -1, 0, 1]));
    // Φ_105 is the first with a coefficient −2
    assert!(cyclotomic_poly(105).contains(&BigInt::from(-2)));
    // x^n − 1 = ∏_{d | n} Φ_d
    for n in 1..80u64 {
        let mut prod = ip(&[1]);
        for d in divisors(n) {
            prod = mul(&prod, &cyclotomic_poly(d));
        }
        let mut expect = vec![BigInt::zero(); n as usize + 1];
        expect[0] = BigInt::from(-1);
        expect[n as usize] = BigInt::one();
        assert_eq!(prod, expect, "n = {n}");
        assert_eq!(cyclotomic_poly(n).len() as u64 - 1, totient(n));
    }
}

#[test]
fn dickson_polynomials() {
    assert_eq!(dickson(0), ip(&[2]));
    assert_eq!(dickson(1), ip(&[0, 1]));
    assert_eq!(dickson(2), ip(&[-2, 0, 1]));
    assert_eq!(dickson(3), ip(&[0, -3, 0, 1]));
    for k in 0..20 {
        for t in [0.3f64, 1.1, 2.9] {
            let got = eval_at(&dickson(k), 2.0 * t.cos());
            assert!((got - 2.0 * (k as f64 * t).cos()).abs() < 1e-6, "D_{k}");
        }
    }
    // D_m ∘ D_n = D_{mn}
    for (m, n) in [(2, 3), (3, 5), (4, 4), (1, 7)] {
        assert_eq!(compose_mod(&dickson(m), &dickson(n), None), dickson(m * n));
    }
}

#[test]
fn minimal_polynomials_of_two_cos() {
    assert_eq!(psi(1), ip(&[-2, 1]));
    assert_eq!(psi(2), ip(&[2, 1]));
    assert_eq!(psi(3), ip(&[1, 1]));
    assert_eq!(psi(4), ip(&[0, 1]));
    assert_eq!(psi(5), ip(&[-1, 1, 1]));
    assert_eq!(psi(6), ip(&[-1, 1]));
    assert_eq!(psi(7), ip(&[-1, -2, 1, 1]));
    assert_eq!(psi(8), ip(&[-2, 0, 1]));
    assert_eq!(psi(9), ip(&[1, -3, 0, 1]));
    assert_eq!(psi(12), ip(&[-3, 0, 1]));
    for m in 3..300u64 {
        let p = psi(m);
        assert_eq!(p.len() as u64 - 1, totient(m) / 2, "deg Ψ_{m}");
        assert!(p.last().is_some_and(One::is_one));
        // exactly: x^n·Ψ_M(x + 1/x) = Φ_M(x), with x^n (x + 1/x)^k = x^{n−k}(x² + 1)^k
        let n = p.len() - 1;
        let mut lhs: IntPoly = Vec::new();
        let mut power = ip(&[1]); // (x² + 1)^k
        for (k, c) in p.iter().enumerate() {
            let mut term = vec![BigInt::zero(); n - k];
            term.extend(power.iter().cloned());
            lhs = add(&lhs, &scale(&term, c));
            power = mul(&power, &ip(&[1, 0, 1]));
        }
        assert_eq!(lhs, cyclotomic_poly(m), "Ψ_{m}");
        if m < 60 {
            let theta = 2.0 * (std::f64::consts::TAU / m as f64).cos();
            assert!(eval_at(&p, theta).abs() < 1e-6, "Ψ_{m}(θ)");
        }
    }
}

#[test]
fn cosines_in_the_real_subfield() {
    for m in 1..70u64 {
        let f = RealCyclotomic::new(m);
        assert_eq!(f.degree() as u64, real_degree(m));
        let theta = f.theta_f64();
        for a in -3..(m as i64 + 3) {
            let c = f.two_cos(a);
            assert!(c.len() <= f.degree());
            let want = 2.0 * (std::f64::consts::TAU * a as f64 / m as f64).cos();
            assert!(close(&c, theta, want), "2cos(2π·{a}/{m})");
        }
        // exactly: D_a·D_b = D_{a+b} + D_{a−b}
        for (a, b) in [(1, 1), (2, 3), (5, 2), (7, 7)] {
            assert_eq!(
                f.mul(&f.two_cos(a), &f.two_cos(b)),
                add(&f.two_cos(a + b), &f.two_cos(a - b)),
                "M = {m}"
            );
        }
    }
}

#[test]
fn theta_embeds_into_larger_fields() {
    for (n, l) in [(7, 14), (7, 28), (5, 15), (3, 24), (8, 24), (9, 36), (1, 5)] {
        let big = RealCyclotomic::new(l);
        let e = embed_theta(n, &big).unwrap();
        // Ψ_N(θ_N) = 0 in ℚ(θ_L)
        assert!(
            compose_mod(&psi(n), &e, Some(big.psi())).is_empty(),
            "{n} | {l}"
        );
    }
    assert!(embed_theta(7, &RealCyclotomic::new(15)).is_none());
}

#[test]
fn square_roots_from_gauss_sums() {
    assert_eq!(RealCyclotomic::new(5).sqrt_int(5), Some(ip(&[1, 2])));
    assert_eq!(RealCyclotomic::new(8).sqrt_int(2), Some(ip(&[0, 1])));
    assert_eq!(RealCyclotomic::new(12).sqrt_int(3), Some(ip(&[0, 1])));
    assert_eq!(RealCyclotomic::new(7).sqrt_int(7), None); // conductor 28
    assert_eq!(RealCyclotomic::new(12).sqrt_int(4), None); // not square-free
    assert_eq!(RealCyclotomic::new(9).sqrt_int(1), Some(ip(&[1])));
    let square_free: Vec<u64> = (1..80).filter(|&m| is_square_free(m)).collect();
    for &m in &square_free {
        let cond = conductor(m).unwrap();
        for k in 1..4u64 {
            let order = cond * k;
            if real_degree(order) > 48 {
                continue;
            }
            let f = RealCyclotomic::new(order);
            let r = f
                .sqrt_int(m)
                .unwrap_or_else(|| panic!("√{m} in ℚ(θ_{order})"));
            assert_eq!(f.mul(&r, &r), ip(&[m as i64]), "(√{m})² in ℚ(θ_{order})");
            assert!(
                close(&r, f.theta_f64(), (m as f64).sqrt()),
                "√{m} in ℚ(θ_{order})"
            );
        }
        // a proper divisor of the conductor is not enough (except for m = 1)
        if m > 1 {
            for p in factorize(cond).into_iter().map(|(p, _)| p) {
                assert!(RealCyclotomic::new(cond / p).sqrt_int(m).is_none(), "√{m}");
            }
        }
    }
}

#[test]
fn cyclic_ring_basics() {
    let z = CyclicInt::monomial(5, 1, 1);
    let mut one = CyclicInt::zero(5);
    one.add_term(0, &BigInt::one());
    let mut p = one.clone();
    for _ in 0..5 {
        p = p.mul(&z);
    }
    assert_eq!(p, one);
    assert_eq!(z.galois(2), CyclicInt::monomial(5, 2, 1));
    assert_eq!(z.lift(3), CyclicInt::monomial(15, 3, 1));
    let g = gauss_sum(7, 7);
    let (re, im) = g.eval_f64();
    assert!(re.abs() < 1e-9 && (im - 7f64.sqrt()).abs() < 1e-9);
    // g_p² = p*
    let sq = g.mul(&g);
    let (re, im) = sq.eval_f64();
    assert!((re + 7.0).abs() < 1e-9 && im.abs() < 1e-9);
    assert!(sqrt_cyclic(6, 24).unwrap().is_real());
    assert!(!g.is_real());
    assert!(sqrt_cyclic(6, 12).is_none());
}

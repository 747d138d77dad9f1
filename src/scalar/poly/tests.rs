use super::*;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::cmp::Ordering;

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

fn p(c: &[i64]) -> Poly {
    Poly::from_ints(c)
}

#[test]
fn construction_and_display() {
    assert!(Poly::zero().is_zero());
    assert_eq!(Poly::zero().degree(), None);
    assert_eq!(Poly::from_ints(&[1, 2, 0, 0]).degree(), Some(1));
    assert_eq!(p(&[-2, 0, 0, 1]).to_string(), "x^3 - 2");
    assert_eq!(p(&[0, 1, -3]).to_string(), "-3x^2 + x");
    assert_eq!(Poly::zero().to_string(), "0");
    assert_eq!(
        Poly::from_coeffs(vec![q(1, 2), q(-1, 3)]).to_string(),
        "-(1/3)x + 1/2"
    );
    assert_eq!(Poly::x().to_string(), "x");
    assert_eq!(Poly::one().leading(), BigRational::one());
    assert_eq!(Poly::zero().leading(), BigRational::zero());
}

#[test]
fn ring_operations_in_all_forms() {
    let a = p(&[1, 1]);
    let b = p(&[-1, 1]);
    let prod = p(&[-1, 0, 1]);
    assert_eq!(&a * &b, prod);
    assert_eq!(a.clone() * &b, prod);
    assert_eq!(&a * b.clone(), prod);
    assert_eq!(a.clone() * b.clone(), prod);
    assert_eq!(&a + &b, p(&[0, 2]));
    assert_eq!(&a - &a, Poly::zero());
    assert_eq!(-&a, p(&[-1, -1]));
    assert_eq!(-a.clone(), p(&[-1, -1]));
    assert_eq!(a.pow(3), p(&[1, 3, 3, 1]));
    assert_eq!(a.eval(&q(1, 2)), q(3, 2));
    assert_eq!(prod.derivative(), p(&[0, 2]));
    assert_eq!(prod.compose(&a), p(&[0, 2, 1]));
    assert_eq!(prod.shift(&BigRational::one()), p(&[0, 2, 1]));
    assert_eq!(
        p(&[2, 4]).monic(),
        p(&[1, 2]).scale(&q(1, 2)).scale(&q(2, 1)).monic()
    );
    assert_eq!(
        p(&[2, 4]).monic(),
        Poly::from_coeffs(vec![q(1, 2), q(1, 1)])
    );
}

#[test]
fn division() {
    let f = p(&[-2, 0, 0, 1]);
    let d = p(&[1, 1]);
    let (qq, r) = f.div_rem(&d).unwrap();
    assert_eq!(&(&qq * &d) + &r, f);
    assert_eq!(r, Poly::constant(q(-3, 1)));
    assert_eq!(f.div_rem(&Poly::zero()), None);
    assert_eq!(f.rem(&Poly::zero()), None);
    assert_eq!(Poly::zero().div_rem(&d), Some((Poly::zero(), Poly::zero())));
    let c = Poly::constant(q(3, 1));
    let (qc, rc) = f.div_rem(&c).unwrap();
    assert!(rc.is_zero());
    assert_eq!(qc.scale(&q(3, 1)), f);
}

#[test]
fn gcd_xgcd_inverse() {
    let a = &p(&[-1, 1]) * &p(&[2, 0, 1]);
    let b = &p(&[-1, 1]) * &p(&[3, 1]);
    assert_eq!(a.gcd(&b), p(&[-1, 1]));
    let (g, s, t) = a.xgcd(&b);
    assert_eq!(g, p(&[-1, 1]));
    assert_eq!(&(&s * &a) + &(&t * &b), g);
    let f = p(&[-2, 0, 0, 1]);
    let u = p(&[1, 1, 1]);
    let inv = u.inverse_mod(&f).unwrap();
    assert!((&inv * &u).rem(&f).unwrap().is_one());
    assert_eq!(p(&[-1, 1]).inverse_mod(&p(&[-1, 0, 1])), None);
    assert_eq!(u.inverse_mod(&Poly::one()), None);
    assert_eq!(Poly::zero().gcd(&Poly::zero()), Poly::zero());
    let (g0, _, _) = Poly::zero().xgcd(&p(&[2, 2]));
    assert_eq!(g0, p(&[1, 1]));
    assert_eq!(p(&[0, 1]).pow_mod(10, &f).unwrap(), p(&[0, 8]));
}

#[test]
fn content_and_primitive() {
    let f = Poly::from_coeffs(vec![q(-1, 2), q(3, 4), q(-3, 2)]);
    let (c, pp) = f.content_and_primitive();
    assert_eq!(pp, p(&[2, -3, 6]));
    assert_eq!(c, q(-1, 4));
    assert_eq!(pp.scale(&c), f);
}

#[test]
fn resultants() {
    // Res(x² − 2, x² − 3) = ∏ (αᵢ² − 3) = (−1)² = 1.
    assert_eq!(p(&[-2, 0, 1]).resultant(&p(&[-3, 0, 1])), q(1, 1));
    // Res(x − a, g) = g(a).
    let g = p(&[5, -1, 2, 7]);
    assert_eq!(p(&[-3, 1]).resultant(&g), g.eval(&q(3, 1)));
    // Res(a, b) = (−1)^{mn} Res(b, a).
    let a = p(&[1, 2, 3]);
    let b = p(&[4, 0, 5, 1]);
    assert_eq!(a.resultant(&b), b.resultant(&a));
    let c = p(&[1, 2]);
    assert_eq!(c.resultant(&b), -b.resultant(&c));
    assert!(p(&[-1, 0, 1]).resultant(&p(&[1, 1])).is_zero());
    // Res(2x² + 1, 3x + 1) = 2·3²·... check against the product formula: lc(b)^2 · a(−1/3).
    let a = p(&[1, 0, 2]);
    let b = p(&[1, 3]);
    assert_eq!(a.resultant(&b), q(9, 1) * a.eval(&q(-1, 3)));
}

#[test]
fn squarefree() {
    let a = p(&[-2, 0, 0, 1]);
    let b = p(&[-3, 0, 1]);
    let f = &a * &b.pow(2);
    assert!(!f.is_squarefree());
    assert!(a.is_squarefree());
    assert_eq!(f.squarefree_part(), (&a * &b).monic());
    let sf = f.scale(&q(5, 1)).squarefree_factorization();
    assert_eq!(sf, vec![(a.clone(), 1), (b.clone(), 2)]);
    let g = &p(&[0, 1]).pow(3) * &p(&[1, 1]).pow(5);
    assert_eq!(
        g.squarefree_factorization(),
        vec![(p(&[0, 1]), 3), (p(&[1, 1]), 5)]
    );
}

fn check_isolation(f: &Poly, expected: usize) {
    let roots = real_root_intervals(f);
    assert_eq!(roots.len(), expected, "{f}");
    let sf = f.squarefree_part();
    for (i, r) in roots.iter().enumerate() {
        if i > 0 {
            assert!(roots[i - 1].hi < r.lo, "{f}: not disjoint");
        }
        if r.is_exact() {
            assert_eq!(sign_at(f, &r.lo), Ordering::Equal);
        } else {
            assert!(r.lo < r.hi);
            let sl = sign_at(&sf, &r.lo);
            let sh = sign_at(&sf, &r.hi);
            assert!(
                sl != Ordering::Equal && sh != Ordering::Equal && sl != sh,
                "{f}"
            );
        }
    }
}

#[test]
fn root_isolation() {
    check_isolation(&p(&[-2, 0, 1]), 2);
    check_isolation(&p(&[1, 0, 1]), 0);
    check_isolation(&p(&[0, 1]), 1);
    check_isolation(&p(&[2, 0, -3, 0, 1]), 4);
    check_isolation(&(&p(&[0, -1, 0, 1]) * &p(&[-2, 0, 1])), 5);
    // (x − 1)(x − 2)…(x − 8): all rational, dense.
    let mut w = Poly::one();
    for k in 1..=8 {
        w = &w * &p(&[-k, 1]);
    }
    check_isolation(&w, 8);
    // Roots 1/3, 2/3 and −1/1000 close together with 1/999.
    let f = &(&p(&[-1, 3]) * &p(&[-2, 3])) * &(&p(&[1, 1000]) * &p(&[-1, 999]));
    check_isolation(&f, 4);
    check_isolation(&p(&[-1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]), 2);
    // Tiny roots: x² − 10⁻²⁰.
    let tiny = Poly::from_coeffs(vec![
        q(-1, 1),
        q(0, 1),
        BigRational::from_integer(BigInt::from(10).pow(20)),
    ]);
    check_isolation(&tiny, 2);
    // Multiple roots appear once.
    check_isolation(&p(&[-1, 1]).pow(3), 1);
    // 8x³ + 4x² − 4x − 1 (2cos(2π/7) and its conjugates, halved): three real roots.
    check_isolation(&p(&[-1, -4, 4, 8]), 3);
    assert_eq!(count_real_roots(&p(&[-1, -4, 4, 8])), 3);
    assert!(real_root_intervals(&Poly::zero()).is_empty());
    assert!(real_root_intervals(&Poly::one()).is_empty());
}

#[test]
fn refinement() {
    let f = p(&[-2, 0, 1]);
    let w = q(1, 1 << 40);
    for r in real_root_intervals(&f) {
        let s = refine(&f, &r, &w);
        assert!(s.width() <= w);
        assert!(r.lo <= s.lo && s.hi <= r.hi);
        assert!(sign_at(&f, &s.lo) != sign_at(&f, &s.hi));
    }
    // Exact root found by refinement.
    let g = p(&[-1, 2]); // 2x − 1
    let r = refine(&g, &RootInterval::new(q(0, 1), q(1, 1)), &q(1, 1000));
    assert!(r.is_exact() && r.lo == q(1, 2));
    // Non-square-free input: (x² − 2)².
    let f2 = f.pow(2);
    let r = refine(&f2, &RootInterval::new(q(1, 1), q(2, 1)), &w);
    assert!(r.width() <= w);
    // Not isolating / bad width: unchanged.
    let iv = RootInterval::new(q(2, 1), q(3, 1));
    assert_eq!(refine(&f, &iv, &w), iv);
    assert_eq!(refine(&f, &iv, &q(0, 1)), iv);
    assert!(cauchy_bound(&f) > q(1414, 1000));
}

fn cyclotomic(n: u64) -> Poly {
    // Φₙ = (xⁿ − 1) / ∏_{d | n, d < n} Φ_d.
    let mut f = Poly::monomial(BigRational::one(), n as usize) - Poly::one();
    for d in 1..n {
        if n % d == 0 {
            f = f.div_rem(&cyclotomic(d)).unwrap().0;
        }
    }
    f
}

fn multiply_back(fs: &[(Poly, usize)]) -> Poly {
    fs.iter()
        .fold(Poly::one(), |acc, (h, e)| &acc * &h.pow(*e as u32))
}

fn timed_factor(f: &Poly) -> Vec<(Poly, usize)> {
    let t = std::time::Instant::now();
    let r = factor(f).unwrap();
    eprintln!("factor {f}: {:?}", t.elapsed());
    assert_eq!(multiply_back(&r), f.monic(), "{f}");
    for (h, _) in &r {
        assert!(h.is_monic());
    }
    r
}

#[test]
fn factor_small_cases() {
    assert!(factor(&Poly::zero()).is_err());
    assert!(factor(&Poly::constant(q(3, 1))).unwrap().is_empty());
    assert_eq!(timed_factor(&p(&[4, 2])), vec![(p(&[2, 1]), 1)]);
    // x⁴ − 10x² + 1: irreducible, though reducible modulo every prime.
    assert_eq!(timed_factor(&p(&[1, 0, -10, 0, 1])).len(), 1);
    // x⁴ + 4 = (x² − 2x + 2)(x² + 2x + 2).
    assert_eq!(
        timed_factor(&p(&[4, 0, 0, 0, 1])),
        vec![(p(&[2, -2, 1]), 1), (p(&[2, 2, 1]), 1)]
    );
    // (x³ − 2)(x² − 3)².
    let f = &p(&[-2, 0, 0, 1]) * &p(&[-3, 0, 1]).pow(2);
    assert_eq!(
        timed_factor(&f),
        vec![(p(&[-3, 0, 1]), 2), (p(&[-2, 0, 0, 1]), 1)]
    );
    // 8x³ + 4x² − 4x − 1: irreducible.
    let r = timed_factor(&p(&[-1, -4, 4, 8]));
    assert_eq!(r.len(), 1);
    assert!(is_irreducible(&p(&[-1, -4, 4, 8])).unwrap());
    // Rational roots and x factors.
    let f = &(&p(&[0, 1]) * &p(&[-1, 2])) * &(&p(&[3, 1]) * &p(&[1, 0, 1]));
    assert_eq!(
        timed_factor(&f),
        vec![
            (Poly::from_coeffs(vec![q(-1, 2), q(1, 1)]), 1),
            (p(&[0, 1]), 1),
            (p(&[3, 1]), 1),
            (p(&[1, 0, 1]), 1)
        ]
    );
    assert!(!is_irreducible(&p(&[-1, 0, 1]).pow(2)).unwrap());
    assert!(!is_irreducible(&Poly::one()).unwrap());
}

#[test]
fn factor_swinnerton_dyer() {
    // ∏ (x ± √2 ± √3 ± √5): irreducible of degree 8, splits into ≥ 4 factors modulo every prime.
    let s2 = p(&[1, 0, -10, 0, 1]); // minimal polynomial of √2 + √3
    // Res_y(s2(y), (x − y)² − 5) gives the degree-8 Swinnerton-Dyer polynomial; build it from
    // its known coefficients instead.
    let sd = p(&[576, 0, -960, 0, 352, 0, -40, 0, 1]);
    assert!(s2.is_squarefree());
    let r = timed_factor(&sd);
    assert_eq!(r, vec![(sd.clone(), 1)]);
    // A product of two of its "halves" over ℚ(√5) is not in ℚ[x]; its square is reducible.
    let r = timed_factor(&(&sd * &p(&[-5, 0, 1])));
    assert_eq!(r.len(), 2);
}

#[test]
fn factor_cyclotomic() {
    // xⁿ − 1 = ∏_{d | n} Φ_d.
    for n in [6u64, 12, 15, 16, 30, 36, 60] {
        let f = Poly::monomial(BigRational::one(), n as usize) - Poly::one();
        let r = timed_factor(&f);
        let divisors = (1..=n).filter(|d| n % d == 0).count();
        assert_eq!(r.len(), divisors, "x^{n} - 1");
        for (h, e) in &r {
            assert_eq!(*e, 1);
            assert!(is_irreducible(h).unwrap());
        }
    }
    for n in [7u64, 9, 21, 35, 64, 105] {
        let c = cyclotomic(n);
        assert!(is_irreducible(&c).unwrap(), "Φ_{n}");
    }
}

fn check_sqrt(f: &Poly, s: &Poly, expect_square: bool) {
    let t = std::time::Instant::now();
    let r = sqrt_mod(f, s).unwrap();
    eprintln!("sqrt_mod({s}) mod {f}: {:?}", t.elapsed());
    match r {
        Some(y) => {
            assert!(expect_square, "√({s}) mod {f} = {y}");
            assert_eq!(
                (&y * &y).rem(&f.monic()).unwrap(),
                s.rem(&f.monic()).unwrap()
            );
        }
        None => assert!(!expect_square, "√({s}) mod {f} not found"),
    }
}

#[test]
fn trager_square_roots() {
    let f2 = p(&[-2, 0, 1]);
    check_sqrt(&f2, &p(&[3, 2]), true);
    check_sqrt(&f2, &p(&[0, 1]), false);
    check_sqrt(&f2, &p(&[2]), true);
    check_sqrt(&f2, &p(&[3]), false);
    check_sqrt(&f2, &Poly::zero(), true);
    check_sqrt(&f2, &Poly::constant(q(9, 4)), true);
    // ℚ(θ), θ = 2cos(2π/5) root of x² + x − 1: √5 = 2θ + 1.
    let f5 = p(&[-1, 1, 1]);
    check_sqrt(&f5, &p(&[5]), true);
    // ℚ(2cos(2π/7)), cubic: odd degree, only rational squares; 7 is not a square there.
    let c7 = p(&[-1, -2, 1, 1]);
    check_sqrt(&c7, &p(&[7]), false);
    check_sqrt(&c7, &p(&[4]), true);
    // A square: (1 + θ + θ²)² mod c7.
    let sq = (&p(&[1, 1, 1]) * &p(&[1, 1, 1])).rem(&c7).unwrap();
    check_sqrt(&c7, &sq, true);
    // ℚ(θ), θ⁴ − 10θ² + 1 (θ = √2 + √3): 2, 3, 6 are squares, 5 is not; θ² is.
    let f = p(&[1, 0, -10, 0, 1]);
    for (c, ok) in [(2, true), (3, true), (6, true), (5, false), (-1, false)] {
        check_sqrt(&f, &p(&[c]), ok);
    }
    check_sqrt(&f, &p(&[0, 0, 1]), true);
    check_sqrt(&f, &p(&[0, 1]), false);
    // ℚ(2cos(π/8)) = ℚ(√(2 + √2)): θ⁴ − 4θ² + 2; (θ² − 2)² = 2.
    let g = p(&[2, 0, -4, 0, 1]);
    check_sqrt(&g, &p(&[2]), true);
    check_sqrt(&g, &p(&[0, 0, 1]), true);
    check_sqrt(&g, &p(&[-1]), false);
    // Degree 8: x⁸ − 40x⁶ + 352x⁴ − 960x² + 576 (θ = √2 + √3 + √5): 30 is a square.
    let sd = p(&[576, 0, -960, 0, 352, 0, -40, 0, 1]);
    check_sqrt(&sd, &p(&[30]), true);
    check_sqrt(&sd, &p(&[7]), false);
}

/// Whether the primitive integer polynomial has a rational root (rational root theorem).
fn has_rational_root(f: &Poly) -> bool {
    let (_, c) = f.primitive_ints();
    let Some(pos) = c.iter().position(|x| !x.is_zero()) else {
        return true;
    };
    if pos > 0 {
        return true;
    }
    let divisors = |n: &BigInt| -> Vec<BigInt> {
        let n = n.magnitude().clone();
        let mut v = Vec::new();
        let mut d = num_bigint::BigUint::from(1u32);
        while &d * &d <= n {
            if (&n % &d).is_zero() {
                v.push(BigInt::from(d.clone()));
                v.push(BigInt::from(&n / &d));
            }
            d += 1u32;
        }
        v
    };
    let lc = c.last().unwrap();
    for a in divisors(&c[0]) {
        for b in divisors(lc) {
            for s in [BigInt::from(1), BigInt::from(-1)] {
                let x = BigRational::new(&a * &s, b.clone());
                if f.eval(&x).is_zero() {
                    return true;
                }
            }
        }
    }
    false
}

fn small_poly(max_deg: usize) -> impl proptest::strategy::Strategy<Value = Poly> {
    use proptest::prelude::*;
    (1..=max_deg).prop_flat_map(|d| {
        (
            proptest::collection::vec(-9i64..=9, d),
            prop_oneof![1i64..=5, -5i64..=-1],
        )
            .prop_map(|(mut c, l)| {
                c.push(l);
                Poly::from_ints(&c)
            })
    })
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    #[test]
    fn prop_factor_products(fs in proptest::collection::vec((small_poly(3), 1usize..=2), 1..=4)) {
        let f = fs.iter().fold(Poly::one(), |acc, (g, e)| &acc * &g.pow(*e as u32));
        let r = factor(&f).unwrap();
        proptest::prop_assert_eq!(multiply_back(&r), f.monic());
        let total: usize = fs.iter().map(|(g, e)| g.degree().unwrap() * e).sum();
        proptest::prop_assert_eq!(r.iter().map(|(h, e)| h.degree().unwrap() * e).sum::<usize>(), total);
        for (i, (h, _)) in r.iter().enumerate() {
            proptest::prop_assert!(h.is_monic());
            let d = h.degree().unwrap();
            proptest::prop_assert!(d <= 3, "factor {} of degree {} from inputs of degree ≤ 3", h, d);
            if d >= 2 {
                proptest::prop_assert!(!has_rational_root(h), "{} is reducible", h);
            }
            for (g, _) in &r[..i] {
                proptest::prop_assert!(g != h, "repeated factor {}", h);
            }
        }
    }

    #[test]
    fn prop_isolation_and_refinement(fs in proptest::collection::vec(small_poly(3), 1..=4)) {
        let f = fs.iter().fold(Poly::one(), |acc, g| &acc * g);
        let roots = real_root_intervals(&f);
        let by_factor: usize = factor(&f).unwrap().iter().map(|(h, _)| count_real_roots(h)).sum();
        proptest::prop_assert_eq!(roots.len(), by_factor);
        let sf = f.squarefree_part();
        let w = q(1, 1 << 30);
        for (i, r) in roots.iter().enumerate() {
            if i > 0 {
                proptest::prop_assert!(roots[i - 1].hi < r.lo);
            }
            let s = refine(&f, r, &w);
            proptest::prop_assert!(s.width() <= w && r.lo <= s.lo && s.hi <= r.hi);
            if s.is_exact() {
                proptest::prop_assert!(f.eval(&s.lo).is_zero());
            } else {
                proptest::prop_assert!(sign_at(&sf, &s.lo) != sign_at(&sf, &s.hi));
                proptest::prop_assert!(sign_at(&sf, &s.lo) != Ordering::Equal);
            }
        }
    }

    #[test]
    fn prop_euclid_and_resultant(a in small_poly(4), b in small_poly(4), c in small_poly(3)) {
        let (qq, r) = a.div_rem(&b).unwrap();
        proptest::prop_assert_eq!(&(&qq * &b) + &r, a.clone());
        let (g, s, t) = a.xgcd(&b);
        proptest::prop_assert_eq!(&(&s * &a) + &(&t * &b), g.clone());
        let ab = &a * &c;
        let (g2, s2, t2) = ab.xgcd(&b);
        proptest::prop_assert_eq!(&(&s2 * &ab) + &(&t2 * &b), g2.clone());
        proptest::prop_assert_eq!(g2, ab.gcd(&b));
        proptest::prop_assert_eq!(g, a.gcd(&b));
        // Res(a·b, c) = Res(a, c)·Res(b, c).
        proptest::prop_assert_eq!((&a * &b).resultant(&c), a.resultant(&c) * b.resultant(&c));
        proptest::prop_assert_eq!(a.resultant(&c), a.resultant_euclid(&c));
        let ar = a.scale(&q(3, 7));
        proptest::prop_assert_eq!(ar.resultant(&b), ar.resultant_euclid(&b));
        proptest::prop_assert_eq!(c.inverse_mod(&a), c.inverse_mod_euclid(&a));
        let cr = c.scale(&q(-5, 3));
        proptest::prop_assert_eq!(cr.inverse_mod(&b), cr.inverse_mod_euclid(&b));
        if let Some(u) = c.inverse_mod(&a) {
            proptest::prop_assert!((&u * &c).rem(&a).unwrap().is_one());
        } else {
            proptest::prop_assert!(!c.gcd(&a).is_one() || a.degree() == Some(0));
        }
    }

    #[test]
    fn prop_sqrt_of_squares(y in proptest::collection::vec(-5i64..=5, 1..=4), which in 0usize..4) {
        let fields = [
            p(&[-2, 0, 1]),
            p(&[-1, -2, 1, 1]),
            p(&[1, 0, -10, 0, 1]),
            p(&[2, 0, -4, 0, 1]),
        ];
        let f = &fields[which];
        let y = Poly::from_ints(&y).rem(f).unwrap();
        let s = (&y * &y).rem(f).unwrap();
        let z = sqrt_mod(f, &s).unwrap();
        proptest::prop_assert!(z.as_ref().is_some_and(|z| z == &y || z == &-&y), "{:?} vs {}", z, y);
        // c·y² for a c that is not a square in the field: never a square (y ≠ 0).
        let non_square = [3, 7, 5, -1][which];
        if !y.is_zero() {
            let t = s.scale(&q(non_square, 1));
            proptest::prop_assert_eq!(sqrt_mod(f, &t).unwrap(), None);
        }
    }
}

#[test]
fn factor_limits_and_big_coefficients() {
    use crate::scalar::Limits;
    let f = Poly::monomial(BigRational::one(), 20) - Poly::one();
    let tight = Limits {
        max_degree: 10,
        ..Limits::current()
    };
    let e = Limits::with(tight, || factor(&f)).unwrap_err();
    assert!(
        matches!(e, crate::error::Error::LimitExceeded { .. }),
        "{e}"
    );
    assert!(factor_with_limits(&f, 10, 1 << 20).is_err());
    let big = Poly::from_bigints(&[BigInt::from(10).pow(40) + 1u32, BigInt::from(1)]);
    assert!(factor_with_limits(&big, 128, 64).is_err());
    // (x − 10³⁰)(x² + 10²⁰ + 1)(3x³ − 7): big coefficients.
    let a = Poly::from_bigints(&[-BigInt::from(10).pow(30), BigInt::from(1)]);
    let b = Poly::from_bigints(&[
        BigInt::from(10).pow(20) + 1u32,
        BigInt::from(0),
        BigInt::from(1),
    ]);
    let c = p(&[-7, 0, 0, 3]);
    let r = timed_factor(&(&(&a * &b) * &c));
    assert_eq!(r, vec![(a, 1), (b, 1), (c.monic(), 1)]);
    // Rational coefficients.
    let f = Poly::from_coeffs(vec![q(-1, 4), q(0, 1), q(1, 9)]); // x²/9 − 1/4 = (x/3 − 1/2)(x/3 + 1/2)
    assert_eq!(
        timed_factor(&f),
        vec![
            (Poly::from_coeffs(vec![q(-3, 2), q(1, 1)]), 1),
            (Poly::from_coeffs(vec![q(3, 2), q(1, 1)]), 1)
        ]
    );
}

#[test]
fn factor_degree_16() {
    // ∏ (x ± √2 ± √3 ± √5 ± √7): irreducible, 8 or more modular factors for every prime.
    let sd16 = p(&[
        46225, 0, -5596840, 0, 13950764, 0, -7453176, 0, 1513334, 0, -141912, 0, 6476, 0, -136, 0,
        1,
    ]);
    let r = timed_factor(&sd16);
    assert_eq!(r, vec![(sd16.clone(), 1)]);
    let s = (&sd16 * &p(&[-2, 0, 1])) * p(&[1, 0, -10, 0, 1]);
    assert_eq!(timed_factor(&s).len(), 3);
    // x^105 − 1 has 8 cyclotomic factors, Φ_105 among them (degree 48, with coefficient −2).
    let f = Poly::monomial(BigRational::one(), 105) - Poly::one();
    let r = timed_factor(&f);
    assert_eq!(r.len(), 8);
    assert_eq!(r.last().unwrap().0, cyclotomic(105));
}

#[test]
fn interpolation() {
    let f = Poly::from_coeffs(vec![q(1, 3), q(-2, 1), q(0, 1), q(5, 7), q(1, 1)]);
    let values: Vec<BigRational> = (0..6).map(|j| f.eval(&q(j, 1))).collect();
    assert_eq!(trager::interpolate(&values), f);
    assert_eq!(trager::interpolate(&[q(3, 1)]), Poly::constant(q(3, 1)));
    assert!(trager::interpolate(&[]).is_zero());
}

#[test]
fn isolation_of_close_roots() {
    // Mignotte: x¹⁰ − 2(100x − 1)² has two roots within about 10⁻²¹ of 1/100.
    let m = &Poly::monomial(BigRational::one(), 10) - &p(&[-1, 100]).pow(2).scale(&q(2, 1));
    let t = std::time::Instant::now();
    check_isolation(&m, 4);
    eprintln!("Mignotte isolation: {:?}", t.elapsed());
    // Wilkinson-like: ∏ (x − k/16), k = −10..10, plus an irrational pair.
    let mut w = p(&[-2, 0, 1]);
    for k in -10..=10 {
        w = &w * &p(&[-k, 16]);
    }
    check_isolation(&w, 23);
    // Ψ-like: all roots real and clustered in (−2, 2): 2cos(2πk/31) (Chebyshev form of Φ₃₁).
    let mut psi = Poly::one();
    let x = Poly::x();
    let (mut d0, mut d1) = (p(&[2]), x.clone());
    let mut sum = Poly::one();
    for _ in 1..=15 {
        // Φ₃₁(z)/z¹⁵ = 1 + Σ_{j=1}^{15} (zʲ + z⁻ʲ) = 1 + Σ D_j(x).
        sum = &sum + &d1;
        let next = &(&d1 * &x) - &d0;
        d0 = d1;
        d1 = next;
    }
    psi = &psi * &sum;
    check_isolation(&psi, 15);
    assert!(is_irreducible(&psi).unwrap());
}

#[test]
fn modular_factoring_and_lifting() {
    use super::hensel::{lift, reduce};
    use super::modp::{Rng, Zp};
    use super::zpoly::zx_mul;
    // x⁴ − 10x² + 1 mod 7 splits into quadratics; x⁸ − 1 mod 17 into linear factors.
    let zp = Zp { p: 17 };
    let f: Vec<u64> = {
        let mut v = vec![0u64; 9];
        v[0] = 16;
        v[8] = 1;
        v
    };
    assert!(zp.is_squarefree(&f));
    let ddf = zp.ddf(&f);
    assert_eq!(ddf.len(), 1);
    assert_eq!(ddf[0].1, 1);
    let mut rng = Rng::new(1);
    let fs = zp.factor_from_ddf(&ddf, &mut rng).unwrap();
    assert_eq!(fs.len(), 8);
    let prod = fs.iter().fold(vec![1u64], |acc, g| zp.poly_mul(&acc, g));
    assert_eq!(prod, f);
    // Lift 3x⁴ − 30x² + 3 ≡ 3·∏ uᵢ (mod 7^(2^k)) and check the product.
    let zp = Zp { p: 7 };
    let fz: Vec<BigInt> = [3, 0, -30, 0, 3].iter().map(|&x| BigInt::from(x)).collect();
    let fp: Vec<u64> = fz
        .iter()
        .map(|c| u64::try_from(c.mod_floor(&BigInt::from(7))).unwrap())
        .collect();
    let monic = zp.monic(&fp);
    let ddf = zp.ddf(&monic);
    let fs = zp.factor_from_ddf(&ddf, &mut rng).unwrap();
    assert_eq!(fs.len(), 2);
    let m = BigInt::from(7).pow(16);
    let lifted = lift(&fz, &fs, zp, &m);
    let prod = lifted
        .iter()
        .fold(vec![BigInt::from(3)], |acc, u| zx_mul(&acc, u));
    assert_eq!(reduce(&prod, &m), reduce(&fz, &m));
}

#[test]
fn errors_and_edge_cases() {
    assert!(sqrt_mod(&Poly::one(), &Poly::x()).is_err());
    assert!(sqrt_mod(&p(&[-2, 0, 1]).pow(2), &Poly::x()).is_err());
    let s2 = p(&[-2, 0, 1]);
    let r2 = real_root_intervals(&s2)[1].clone();
    assert!(compositum(&s2.pow(2), &r2, &s2, &r2).is_err());
    assert!(sqrt_mod(&Poly::zero(), &Poly::x()).is_err());
    // Over ℚ (degree-1 field): √(9/4) = 3/2, √2 is not there.
    assert_eq!(
        sqrt_mod(&p(&[-3, 1]), &p(&[0, 0, 1])).unwrap(),
        Some(Poly::constant(q(3, 1)))
    );
    assert_eq!(sqrt_mod(&p(&[-3, 1]), &p(&[2])).unwrap(), None);
    assert!(
        compositum(
            &Poly::one(),
            &RootInterval::exact(q(0, 1)),
            &p(&[0, 1]),
            &RootInterval::exact(q(0, 1))
        )
        .is_err()
    );
    assert_eq!(cauchy_bound(&Poly::zero()), BigRational::one());
    assert_eq!(Poly::one().resultant(&Poly::zero()), BigRational::zero());
    assert_eq!(Poly::constant(q(2, 1)).resultant(&p(&[1, 0, 1])), q(4, 1));
    assert_eq!(count_real_roots(&Poly::zero()), 0);
    assert_eq!(sign_at(&Poly::zero(), &q(1, 1)), Ordering::Equal);
    assert_eq!(sign_at(&p(&[1, -1]), &q(2, 1)), Ordering::Less);
    assert_eq!(Poly::x().pow_mod(5, &Poly::zero()), None);
    assert_eq!(p(&[1, 2, 1]).squarefree_part(), p(&[1, 1]));
    assert!(Poly::zero().squarefree_factorization().is_empty());
}

/// Eisenstein polynomials at a prime: irreducible by construction.
fn eisenstein() -> impl proptest::strategy::Strategy<Value = Poly> {
    use proptest::prelude::*;
    (2usize..=7, prop_oneof![Just(2i64), Just(3), Just(5)]).prop_flat_map(|(d, pr)| {
        (
            proptest::collection::vec(-3i64..=3, d - 1),
            prop_oneof![1i64..=3, -3i64..=-1],
            1i64..=4,
        )
            .prop_map(move |(mid, c0, lc)| {
                // c0 not divisible by p: constant p·c0 with c0 mod p ≠ 0.
                let c0 = if c0 % pr == 0 { c0 + 1 } else { c0 };
                let lc = if lc % pr == 0 { lc + 1 } else { lc };
                let mut c = vec![pr * c0];
                c.extend(mid.iter().map(|m| pr * m));
                c.push(lc);
                Poly::from_ints(&c)
            })
    })
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(32))]

    #[test]
    fn prop_factor_eisenstein_products(fs in proptest::collection::vec(eisenstein(), 1..=4)) {
        let f = fs.iter().fold(Poly::one(), |acc, g| &acc * g);
        let r = factor(&f).unwrap();
        let mut expected: Vec<Poly> = fs.iter().map(Poly::monic).collect();
        let mut got: Vec<Poly> = Vec::new();
        for (h, e) in &r {
            for _ in 0..*e {
                got.push(h.clone());
            }
        }
        let key = |p: &Poly| (p.degree(), p.to_string());
        expected.sort_by_key(key);
        got.sort_by_key(key);
        proptest::prop_assert_eq!(got, expected);
    }
}

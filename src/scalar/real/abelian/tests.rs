use super::*;
use crate::scalar::Trig;
use crate::scalar::real::Real;

#[test]
fn signatures_merge_components_that_share_a_prime() {
    assert_eq!(merge(&[7], &[9]), [7, 9]);
    assert_eq!(merge(&[9], &[7]), [7, 9]);
    assert_eq!(merge(&[7, 9], &[21]), [63]);
    assert_eq!(merge(&[7, 11], &[13]), [7, 11, 13]);
    assert_eq!(merge(&[28], &[36]), [252]);
    assert_eq!(merge(&[9, 28], &[7]), [9, 28]);
    assert_eq!(merge(&[9, 11], &[35]), [9, 11, 35]);
    // one conductor joining two components (and the growing lcm catching a third)
    assert_eq!(merge(&[7, 9, 11], &[77]), [9, 77]);
    assert_eq!(merge(&[7, 9, 13], &[21, 143]), [63, 143]);
    assert_eq!(merge(&[7, 9, 13], &[21, 143, 33]), [9009]);
}

#[test]
fn degrees_are_products_of_the_components_degrees() {
    assert_eq!(degree(&[7, 9]), Some(9));
    assert_eq!(degree(&[7, 9, 11]), Some(45));
    assert_eq!(degree(&[7, 11, 13]), Some(90));
    assert_eq!(degree(&[63]), Some(18));
    assert_eq!(degree(&[693]), Some(180));
    // the small conductors give ℚ
    for l in [1, 2, 3, 4, 6] {
        assert_eq!(component_degree(l), 1, "{l}");
    }
    assert_eq!(component_degree(5), 2);
    assert_eq!(degree(&[u64::MAX - 58, u64::MAX - 82, u64::MAX - 94]), None);
}

#[test]
fn signatures_of_bottoms() {
    assert_eq!(signature(&BottomKind::Cyclotomic(63)), Some(vec![63]));
    // never made (ℚ(θ_14) is ℚ(θ_7)), and ℚ
    assert_eq!(signature(&BottomKind::Cyclotomic(14)), None);
    assert_eq!(signature(&BottomKind::Cyclotomic(3)), None);
    let field = field_of(&[7, 9, 11]).unwrap();
    assert_eq!(signature(&field.bottom.kind), Some(vec![7, 9, 11]));
    // its generator: θ_7 + c₂θ_9 + c₃θ_11
    let form = linear_form(&field.bottom.kind).unwrap();
    let ms: Vec<u64> = form.iter().map(|(m, _)| *m).collect();
    assert_eq!(ms, [7, 9, 11]);
    assert_eq!(form[0].1, BigInt::one());
    // a user's root has none
    let rho = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    let kind = &rho.tower().unwrap().bottom().unwrap().kind;
    assert_eq!(signature(kind), None);
}

#[test]
fn power_sums_and_newton_identities_invert_each_other() {
    let psi7 = RealCyclotomic::new(7).psi().clone();
    let p = power_sums(&psi7, 8);
    // θ_7's conjugates 2cos(2πa/7): p₁ = −1, p₂ = 5
    assert_eq!(p[..3], [BigInt::from(3), BigInt::from(-1), BigInt::from(5)]);
    assert_eq!(from_power_sums(&p[..4]).unwrap(), psi7);
    // power sums of α + 2β are those of the 9 sums
    let psi9 = RealCyclotomic::new(9).psi().clone();
    let s = composed_sums(&p, &power_sums(&psi9, 8), 2);
    let (a, b) = (conjugates(7), conjugates(9));
    for (k, sk) in s.iter().enumerate() {
        let want: f64 = sums_of(&a, &b, 2).iter().map(|x| x.powi(k as i32)).sum();
        let got = BigRational::from_integer(sk.clone());
        let got: f64 = num_traits::ToPrimitive::to_f64(&got).unwrap();
        assert!((got - want).abs() < 1e-6 * want.abs().max(1.0), "p_{k}");
    }
    // sums that are not those of algebraic integers are refused, not divided inexactly
    assert!(from_power_sums(&[BigInt::from(2), BigInt::from(1), BigInt::from(0)]).is_err());
}

/// The generator's minimal polynomial is the one `Real::minimal_polynomial` finds for the
/// same sum (another algorithm: the first linear dependency of the powers), and each
/// component's image is a root of its Ψ_L with the value of θ_L.
#[test]
fn the_field_of_a_signature_is_what_its_parts_say() {
    for sig in [vec![7, 9], vec![7, 11], vec![9, 28]] {
        let field = field_of(&sig).unwrap();
        let n = degree(&sig).unwrap();
        assert_eq!(field.bottom.minpoly.len(), n + 1);
        let form = linear_form(&field.bottom.kind).unwrap();
        let gamma = form.iter().fold(Real::from(0), |acc, (m, c)| {
            let (cos, _) = Real::try_cos_sin_pi(2, *m as i64).unwrap();
            acc + cos * Real::from(2) * Real::from(c.clone())
        });
        if n <= 18 {
            let mp = gamma.minimal_polynomial().unwrap();
            assert_eq!(mp, Poly::from_bigints(&field.bottom.minpoly), "{sig:?}");
        }
        assert!(gamma.tower().unwrap().bottom().unwrap().minpoly == field.bottom.minpoly);
        let h = Poly::from_bigints(&field.bottom.minpoly);
        let g = crate::scalar::poly::refine(
            &h,
            &crate::scalar::poly::RootInterval::new(
                field.bottom.interval.0.clone(),
                field.bottom.interval.1.clone(),
            ),
            &BigRational::new(BigInt::one(), BigInt::one() << 200u32),
        );
        for &l in &sig {
            let (cos, _) = Real::try_cos_sin_pi(2, l as i64).unwrap();
            let theta = cos * Real::from(2);
            let src = theta.tower().unwrap().bottom().unwrap().clone();
            let e = field.image(&src).unwrap();
            let p = Poly::from_coeffs(
                e.num
                    .iter()
                    .map(|c| BigRational::new(c.clone(), e.den.clone()))
                    .collect(),
            );
            let psi = Poly::from_bigints(RealCyclotomic::new(l).psi());
            assert!(
                crate::scalar::real::subfield::compose_mod(&psi, &p, &h).is_zero(),
                "Ψ_{l}(θ_{l}) = 0 in {sig:?}"
            );
            let value: f64 = num_traits::ToPrimitive::to_f64(&p.eval(&g.lo)).unwrap();
            let want = 2.0 * (std::f64::consts::TAU / l as f64).cos();
            assert!((value - want).abs() < 1e-9, "θ_{l} in {sig:?}");
        }
    }
}

/// The index I of ℤ[γ] makes every image integral over I: the images of θ^e have
/// denominator I (exact divisions; a wrong I fails them).
#[test]
fn powers_have_integral_coordinates_over_the_index() {
    let field = field_of(&[7, 11, 13]).unwrap();
    let (cos, _) = Real::try_cos_sin_pi(2, 13).unwrap();
    let t13 = cos * Real::from(2);
    let src = t13.tower().unwrap().bottom().unwrap().clone();
    let pows = field.powers(&src).unwrap();
    assert_eq!(pows.len(), 6);
    let chain = field.chain.as_ref().unwrap();
    let scale = chain.scale.get().unwrap().as_ref().unwrap();
    // I² · disc K = disc R (checked when it was computed): I has about 3040 bits here
    assert!(scale.index.bits() > 2000 && scale.index.bits() < 4000);
    for p in &pows[1..] {
        assert_eq!(p.den, scale.index);
    }
}

/// The conductor rule over a compositum: √m lies in it exactly when the prime discriminants
/// of ℚ(√m) go into components that take them (conductor dividing) with a positive product in
/// each; the root found squares to m.
#[test]
fn square_roots_of_rationals_by_the_conductor_rule() {
    let check = |sig: &[u64], m: i64, inside: bool| {
        let field = field_of(sig).unwrap();
        let found = sqrt_rational(&field.bottom, &BigInt::from(m), &BigInt::one())
            .unwrap_or_else(|| panic!("the rule decides √{m} in {sig:?}"));
        assert_eq!(found.is_some(), inside, "√{m} in {sig:?}");
        if let Some(root) = found {
            // root² = m, in ℚ(γ)
            let chain = field.chain.as_ref().unwrap();
            let n = chain.n;
            let mut sq = kronecker::mul(&root.num, &root.num);
            crate::scalar::real::arith::reduce_mod_monic(&mut sq, &chain.r);
            sq.truncate(n);
            let d2 = &root.den * &root.den;
            assert_eq!(sq[0], BigInt::from(m) * &d2, "√{m}² in {sig:?}");
            assert!(sq[1..].iter().all(Zero::is_zero), "√{m}² in {sig:?}");
        }
    };
    // 13 ≡ 1 mod 4 lies in ℚ(θ_13); 7 needs conductor 28; 5 and 91 = 7·13 (conductor 364) are
    // outside
    check(&[7, 13], 13, true);
    check(&[7, 13], 7, false);
    check(&[7, 13], 5, false);
    check(&[7, 13], 91, false);
    // ℚ(θ_28) holds √7 ((−4)(−7) = 28 > 0), not √2 (conductor 8) nor √3 ((−4) in 28, (−3)
    // in 9: both odd)
    check(&[9, 28], 7, true);
    check(&[9, 28], 28, true);
    check(&[9, 28], 2, false);
    check(&[9, 28], 3, false);
    check(&[9, 28], 21, false);
    // the roots of two components multiplied: √65 = √5·√13
    check(&[5, 13], 65, true);
    check(&[5, 13], 5, true);
    check(&[5, 13], 13 * 4, true);
    check(&[5, 13], 15, false);
    // a radicand with a prime factor no conductor has
    check(&[7, 13], 1_000_003, false);
    // a cyclotomic bottom is not this rule's (the existing rule handles it)
    let c = field_of(&[13]).unwrap();
    assert!(sqrt_rational(&c.bottom, &BigInt::from(13), &BigInt::one()).is_none());
}

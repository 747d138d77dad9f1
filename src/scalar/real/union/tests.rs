use super::{Embedding, union};
use crate::scalar::ToF64;
use crate::scalar::cyclotomic::RealCyclotomic;
use crate::scalar::real::{BottomKind, Real};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};

/// 2cos(2π/m) = θ_m as a value of ℚ(θ_m).
fn theta(m: u64) -> Real {
    Real::cos_pi(2, m as i64).unwrap() * Real::from(2)
}

/// The image of `x` (in the embedding's source) in the union's tower.
fn image(emb: &Embedding, x: &Real, target: &std::sync::Arc<super::Tower>) -> Real {
    let (num, den) = x.coefficients().unwrap();
    let (num, den) = emb.apply(num, den, target.degree());
    Real::from_tower_coefficients(target.clone(), num, den)
}

#[test]
fn cyclotomic_bottoms_meet_in_the_lcm_and_embed_exactly() {
    // conductors sharing a prime (coprime ones: below)
    for (m, n) in [
        (7, 28),
        (28, 7),
        (9, 21),
        (9, 36),
        (13, 39),
        (21, 7),
        (28, 36),
    ] {
        let (tm, tn) = (theta(m), theta(n));
        let (a, b) = (tm.tower().unwrap(), tn.tower().unwrap());
        let u = union(a, b).unwrap();
        let l: u64 = m.lcm(&n);
        let bottom = u.tower.bottom().unwrap();
        assert_eq!(
            bottom.kind,
            BottomKind::Cyclotomic(l),
            "ℚ(θ_{m}) ∨ ℚ(θ_{n})"
        );
        assert!(u.tower.generators().is_empty());
        // a subfield's compositum is the larger field itself, the same interned tower
        if l == n {
            assert!(std::sync::Arc::ptr_eq(&u.tower, b), "{m} | {n}");
        }
        // θ_m ↦ 2cos(2π(l/m)/l) = D_{l/m}(θ_l), and every power θ_m^e ↦ its image^e, exactly
        let field = RealCyclotomic::new(l);
        for (k, emb, src) in [(m, &u.left, &tm), (n, &u.right, &tn)] {
            let mut want = field.two_cos((l / k) as i64);
            want.resize(u.tower.degree(), BigInt::zero());
            let want = Real::from_tower_coefficients(u.tower.clone(), want, BigInt::one());
            let got = image(emb, src, &u.tower);
            // same tower: == compares the coefficients (cross-multiplied denominators)
            assert_eq!(got, want, "θ_{k} in ℚ(θ_{l})");
            let (mut p, mut q) = (Real::from(1), Real::from(1));
            for e in 1..src.tower().unwrap().degree() {
                p *= src;
                q *= &want;
                assert!(std::sync::Arc::ptr_eq(
                    p.tower().unwrap(),
                    src.tower().unwrap()
                ));
                let got = image(emb, &p, &u.tower);
                assert_eq!(got, q, "θ_{k}^{e} in ℚ(θ_{l})");
            }
        }
        // and the values agree through ==, across the fields
        assert_eq!(image(&u.left, &tm, &u.tower), tm);
    }
}

/// `Σ c_e·x^e` for integer coefficients, evaluated at a value by Horner's rule.
fn eval_poly(coeffs: &[BigInt], x: &Real) -> Real {
    coeffs
        .iter()
        .rev()
        .fold(Real::from(0), |acc, c| acc * x + Real::from(c.clone()))
}

/// ℚ(θ_m)·ℚ(θ_n) for coprime m, n is a field of degree φ(m)/2·φ(n)/2 (half of ℚ(θ_mn)), not
/// the lcm: each θ and each of its powers embeds exactly (its minimal polynomial vanishes at
/// the image, which has θ's value), and the union is the same whichever side came first.
#[test]
fn coprime_cyclotomic_bottoms_meet_in_a_compositum_of_the_product_degree() {
    for (m, n, degree) in [(7, 9, 9), (9, 7, 9), (7, 11, 15), (13, 9, 18), (7, 36, 18)] {
        let (tm, tn) = (theta(m), theta(n));
        let (a, b) = (tm.tower().unwrap(), tn.tower().unwrap());
        let u = union(a, b).unwrap();
        assert_eq!(u.tower.degree(), degree, "ℚ(θ_{m}) ∨ ℚ(θ_{n})");
        assert!(matches!(
            u.tower.bottom().unwrap().kind,
            BottomKind::Root { .. }
        ));
        let (lo, hi) = (m.min(n), m.max(n));
        assert_eq!(
            u.tower.field_description(),
            format!("ℚ(2cos(2π/{lo}), 2cos(2π/{hi}))")
        );
        let swapped = union(b, a).unwrap();
        assert!(std::sync::Arc::ptr_eq(&swapped.tower, &u.tower));
        for (k, emb, src) in [(m, &u.left, &tm), (n, &u.right, &tn)] {
            let got = image(emb, src, &u.tower);
            assert!(std::sync::Arc::ptr_eq(got.tower().unwrap(), &u.tower));
            let psi = RealCyclotomic::new(k).psi().clone();
            assert_eq!(eval_poly(&psi, &got), Real::from(0), "Ψ_{k}(θ_{k}) = 0");
            let want = 2.0 * (std::f64::consts::TAU / k as f64).cos();
            assert!((got.to_f64() - want).abs() < 1e-12, "θ_{k}");
            // the powers: θ^e ↦ image^e
            let mut p = Real::from(1);
            let mut q = Real::from(1);
            for _ in 1..src.tower().unwrap().degree() {
                p *= src;
                q *= &got;
                assert_eq!(image(emb, &p, &u.tower), q);
            }
            assert_eq!(got, *src);
        }
    }
}

/// A compositum whose signature merges back into one component is the cyclotomic bottom
/// again: ℚ(θ_7, θ_9) with ℚ(θ_21) is ℚ(θ_63), and the primitive element's image is read from
/// its parts (γ = θ_7 + c·θ_9 ↦ D_9(θ_63) + c·D_7(θ_63)).
#[test]
fn a_signature_that_merges_into_one_component_is_cyclotomic() {
    let g = &theta(7) + &theta(9);
    let gt = g.tower().unwrap().clone();
    assert_eq!(gt.degree(), 9);
    let t21 = theta(21);
    let u = union(&gt, t21.tower().unwrap()).unwrap();
    assert_eq!(u.tower.bottom().unwrap().kind, BottomKind::Cyclotomic(63));
    assert_eq!(u.tower.degree(), 18);
    // the primitive element γ of ℚ(θ_7, θ_9) as stored, and its image
    let BottomKind::Root { origin, .. } = &gt.bottom().unwrap().kind else {
        panic!("a primitive element");
    };
    let (_, _, c) = &**origin.0.as_ref().unwrap();
    let mut unit = vec![BigInt::zero(); 9];
    unit[1] = BigInt::one();
    let gamma = Real::from_tower_coefficients(gt.clone(), unit, BigInt::one());
    let got = image(&u.left, &gamma, &u.tower);
    let field = RealCyclotomic::new(63);
    let mut want = field.two_cos(9);
    for (w, x) in want.iter_mut().zip(field.two_cos(7)) {
        *w += x * BigInt::from(*c);
    }
    want.resize(18, BigInt::zero());
    assert_eq!(
        got,
        Real::from_tower_coefficients(u.tower.clone(), want, BigInt::one())
    );
    // a value of ℚ(θ_63) and the same number through ℚ(θ_7, θ_9) are equal
    assert_eq!(&g - &theta(9), theta(7));
    assert_eq!(&(&g * &t21) - &(&theta(9) * &t21), &theta(7) * &t21);
}

/// Three components: ℚ(θ_7, θ_9, θ_11) has degree 45 however it was reached, and a limit
/// below it is refused before anything is built, naming 45.
#[test]
fn three_components_and_the_limit_named_before_building() {
    let (t7, t9, t11) = (theta(7), theta(9), theta(11));
    let a = &(&t7 * &t9) * &t11;
    let b = &t7 * &(&t9 * &t11);
    let c = &(&t11 * &t7) * &t9;
    assert_eq!(a.degree(), 45);
    assert!(std::sync::Arc::ptr_eq(
        a.tower().unwrap(),
        b.tower().unwrap()
    ));
    assert!(std::sync::Arc::ptr_eq(
        a.tower().unwrap(),
        c.tower().unwrap()
    ));
    assert_eq!(a, b);
    assert_eq!(a, c);
    let want = [7.0, 9.0, 11.0]
        .iter()
        .map(|m: &f64| 2.0 * (std::f64::consts::TAU / m).cos())
        .product::<f64>();
    assert!((a.to_f64() - want).abs() < 1e-12);
    let tight = crate::scalar::Limits {
        max_degree: 44,
        ..crate::scalar::Limits::current()
    };
    // ℚ(θ_13) is new to the cache: nothing of degree 78 is built before the refusal
    let t13 = theta(13);
    let refused = crate::scalar::Limits::with(tight, || (&t9 * &t13).check());
    assert!(refused.is_ok(), "degree 18 fits");
    let e = crate::scalar::Limits::with(tight, || (&(&t7 * &t9) * &t13).check()).unwrap_err();
    let crate::Error::LimitExceeded { limit, field, .. } = e.root() else {
        panic!("{e}");
    };
    assert_eq!(
        *limit,
        crate::error::Limit::Degree {
            needed: Some(54),
            max: 44
        }
    );
    assert_eq!(field, "ℚ(2cos(2π/7), 2cos(2π/9), 2cos(2π/13))");
}

use super::{Embedding, union};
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
    for (m, n) in [
        (7, 28),
        (28, 7),
        (7, 9),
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

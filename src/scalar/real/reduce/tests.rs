use super::super::{BottomKind, Limits, QuadKind, Real};
use super::*;
use crate::scalar::{Ring, ToF64};
use proptest::prelude::*;

fn r(n: i64) -> Real {
    Real::from(n)
}
fn s(n: i64) -> Real {
    Real::sqrt_of(n)
}
fn cos(p: i64, q: i64) -> Real {
    Real::cos_pi(p, q).unwrap()
}
fn sin(p: i64, q: i64) -> Real {
    Real::sin_pi(p, q).unwrap()
}

/// `f` with fields up to degree 256 allowed (ℚ(θ_720)(√7) has degree 192).
fn wide<R>(f: impl FnOnce() -> R) -> R {
    let limits = Limits {
        max_degree: 256,
        ..Limits::current()
    };
    Limits::with(limits, f)
}

/// The conductor of the value's cyclotomic bottom, if it has one.
fn conductor(x: &Real) -> Option<u64> {
    match &x.tower()?.bottom()?.kind {
        BottomKind::Cyclotomic(m) => Some(*m),
        BottomKind::Root { .. } => None,
    }
}

/// The value reduced, after checking that it is the same number in a field no bigger.
fn reduced(x: &Real) -> Real {
    let y = x.in_smallest_field();
    assert_eq!(&y, x, "{x:?}");
    assert!(y.degree() <= x.degree(), "{y:?} from {x:?}");
    let (a, b) = (x.to_f64(), y.to_f64());
    assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0), "{a} vs {b}");
    y
}

#[test]
fn a_value_of_the_full_angle_leaves_the_half_angle_field() {
    wide(|| {
        // the half angle of 23° is 23π/360 = 2π·23/720: cos and sin in ℚ(θ_720), with √7 (and √2,
        // which ℚ(θ_720) holds) from the axis (1, 2, 3)/√14
        let (c, sn) = (cos(23, 360), sin(23, 360));
        let w = s(7) * s(2);
        // cos 23° = c² − s², sin 23° = 2cs: a combination as the moved point has
        let cos_full = &c * &c - &sn * &sn;
        let sin_full = r(2) * &c * &sn;
        let x = r(2) - Real::rational(18, 5) * &cos_full - Real::rational(7, 10) * &sin_full * &w;
        assert_eq!(conductor(&x), Some(720));
        assert_eq!(x.degree(), 192);
        let y = reduced(&x);
        assert_eq!(conductor(&y), Some(360));
        assert_eq!(y.degree(), 96);
        assert_eq!(y.field_description(), "ℚ(2cos(2π/360), √7)");
        // the same number as built from the full angle directly
        let direct =
            r(2) - Real::rational(18, 5) * cos(23, 180) - Real::rational(7, 10) * sin(23, 180) * &w;
        assert_eq!(y, direct);
        assert_eq!(direct.degree(), 96);
        // already in its smallest field: unchanged
        let again = reduced(&y);
        assert_eq!(again.degree(), 96);
        assert!(Arc::ptr_eq(again.tower().unwrap(), y.tower().unwrap()));
    });
}

#[test]
fn cos_2pi_over_9_computed_in_theta_36() {
    // cos(2π/9) = 2cos²(π/9) − 1 with cos(π/9) = cos(2π/18) ∈ ℚ(θ_9) … computed through
    // cos(π/18) = cos(2π/36), in ℚ(θ_36): cos(2π/9) = 8cos⁴(π/18) − 8cos²(π/18) + 1
    let c = cos(1, 18);
    assert_eq!(conductor(&c), Some(36));
    let c2 = &c * &c;
    let x = r(8) * &c2 * &c2 - r(8) * &c2 + r(1);
    assert_eq!(x.degree(), 6);
    let y = reduced(&x);
    assert_eq!(conductor(&y), Some(9));
    assert_eq!(y.degree(), 3);
    // exactly as cos_pi builds it: same tower, same coefficients
    let want = cos(2, 9);
    assert!(Arc::ptr_eq(y.tower().unwrap(), want.tower().unwrap()));
    assert_eq!(y.coefficients(), lowest(&want).coefficients());
}

#[test]
fn a_value_that_needs_the_whole_field_is_unchanged() {
    wide(|| {
        let x = cos(1, 360) + s(7);
        assert_eq!(conductor(&x), Some(720));
        let y = reduced(&x);
        assert!(Arc::ptr_eq(y.tower().unwrap(), x.tower().unwrap()));
        assert_eq!(y.coefficients(), x.coefficients());
        // θ_720 alone, and a value using only the generator √7 over it
        let z = cos(1, 360) * s(7);
        let w = reduced(&z);
        assert!(Arc::ptr_eq(w.tower().unwrap(), z.tower().unwrap()));
    });
}

#[test]
fn rationals_and_quadratic_values_end_up_as_the_constructors_make_them() {
    // 2cos²(π/18)·… : cos(π/3) = 1/2 from ℚ(θ_36): 4c³ − 3c = cos(π/6) = √3/2, then 2x² − 1
    let c = cos(1, 18);
    let triple = r(4) * &c * &c * &c - r(3) * &c; // cos(π/6) = √3/2
    assert_eq!(triple.degree(), 6);
    let y = reduced(&triple);
    assert_eq!(y.field_description(), "ℚ(√3)");
    let want = s(3) * Real::rational(1, 2);
    assert!(Arc::ptr_eq(y.tower().unwrap(), want.tower().unwrap()));
    assert_eq!(y.coefficients(), lowest(&want).coefficients());
    // with a generator on top: √3·√7 = √21 in ℚ(√3, √7)
    let z = &triple * s(7) * r(2);
    assert_eq!(z.degree(), 12);
    let yz = reduced(&z);
    assert!(Arc::ptr_eq(yz.tower().unwrap(), s(21).tower().unwrap()));
    assert_eq!(yz.coefficients(), lowest(&s(21)).coefficients());
    // a rational: 2cos²(π/6)·… from the same field: 2(√3/2)² − 1 = 1/2
    let half = r(2) * &triple * &triple - r(1);
    let h = reduced(&half);
    assert_eq!(h.degree(), 1);
    assert!(h.tower().unwrap().is_rationals());
    assert_eq!(h.coefficients(), Real::rational(1, 2).coefficients());
    // ℚ(√5) from ℚ(θ_45): cos(2π/5) = (√5 − 1)/4, cos(2π/45)⁹-ish through D_9
    let t = cos(2, 45);
    assert_eq!(conductor(&t), Some(45));
    let theta = &t + &t;
    let d9 = super::super::trig::dickson_value(&theta, 9); // θ_5 = 2cos(2π/5)
    let y5 = reduced(&d9);
    let want5 = (s(5) - r(1)) * Real::rational(1, 2);
    assert!(Arc::ptr_eq(y5.tower().unwrap(), want5.tower().unwrap()));
    assert_eq!(y5.coefficients(), lowest(&want5).coefficients());
    // a rational stored in ℚ(√2, √3) by cancellation
    let q = (s(2) + s(3)) * (s(3) - s(2));
    let yq = reduced(&q);
    assert!(yq.tower().unwrap().is_rationals());
    assert_eq!(yq, r(1));
}

#[test]
fn unused_generators_are_dropped_below_used_ones() {
    // √3 + √7 stored in ℚ(√2, √3, √7): √2 goes, the others stay
    let x = (s(2) + s(3) + s(7)) - s(2);
    assert_eq!(x.degree(), 8);
    let y = reduced(&x);
    assert_eq!(y.field_description(), "ℚ(√3, √7)");
    assert!(Arc::ptr_eq(
        y.tower().unwrap(),
        (s(3) + s(7)).tower().unwrap()
    ));
    // a nested generator keeps the generator its radicand uses
    let n = (r(2) + s(2)).sqrt().unwrap(); // √(2 + √2) over ℚ(√2)
    let z = (&n + s(3)) - s(3);
    let w = reduced(&z);
    assert_eq!(w.degree(), 4);
    assert_eq!(w.tower().unwrap().generators().len(), 2);
    assert_eq!(w.tower().unwrap().generators()[0].kind, QuadKind::Prime(2));
}

#[test]
fn invalid_values_stay_invalid() {
    let bad = Real::rational(1, 0);
    let y = bad.in_smallest_field();
    assert!(y.check().is_err());
    let mut v = [bad, r(2)];
    Real::move_to_smallest_fields(&mut v);
    assert!(v[0].check().is_err());
    assert_eq!(v[1], r(2));
}

#[test]
fn the_change_of_basis_rejects_outsiders_and_finds_insiders() {
    let change = change_of_basis(36, 9).unwrap();
    assert_eq!((change.dm, change.dn), (6, 3));
    // θ_36 itself is not in ℚ(θ_9)
    let theta: Vec<BigInt> = (0..6).map(|i| BigInt::from(i64::from(i == 1))).collect();
    assert!(change.solve_all(&[&theta]).is_none());
    // θ_9 = θ_36⁴ − 4θ_36² + 2 is: coordinates (0, 1, 0)
    let theta9: Vec<BigInt> = [2, 0, -4, 0, 1, 0].into_iter().map(BigInt::from).collect();
    let c = change.solve_all(&[&theta9]).unwrap();
    assert_eq!(c, vec![vec![BigInt::zero(), BigInt::one(), BigInt::zero()]]);
    assert!(change.echelon.is_none());
    // ℚ(θ_360) in ℚ(θ_720): θ_360 = θ_720² − 2, an echelon form, solved exactly; the modular
    // solution agrees
    let change = change_of_basis(720, 360).unwrap();
    assert_eq!((change.dm, change.dn), (96, 48));
    assert!(change.echelon.is_some());
    let x = wide(|| lowest(&(cos(1, 180) * r(3) - cos(7, 90) * cos(1, 360) * cos(7, 360))));
    let field = x.tower().unwrap().clone();
    assert_eq!(conductor(&x), Some(720));
    let (num, _) = x.coefficients().unwrap();
    assert_eq!(num.len(), field.degree());
    let exact = change.solve_all(&[num]).unwrap();
    assert_eq!(change.solve_modular(&[num]).unwrap(), exact);
    let outside = wide(|| cos(1, 360) * r(5) + cos(1, 180));
    let (num, _) = outside.coefficients().unwrap();
    assert!(change.solve_all(&[num]).is_none());
    assert!(change.solve_modular(&[num]).is_none());
    // residues of negative numbers
    assert_eq!(residue(&BigInt::from(-1), 7), 6);
    assert_eq!(residue(&(BigInt::one() << 200u32), 1_000_003), {
        let m = BigInt::from(1_000_003);
        u64::try_from((BigInt::one() << 200u32) % m).unwrap()
    });
}

/// Values of ℚ(θ_720)(√7): small integer combinations of products cos(aπ/360)·cos(bπ/360)
/// (times √7 or not); with a ≡ b (mod 2) each product is (cos((a − b)π/360) +
/// cos((a + b)π/360))/2, a value of ℚ(θ_360), computed in ℚ(θ_720) when a and b are odd.
/// Neither a nor b is a multiple of 3: those angles are constructible, and a radical field
/// meets ℚ(θ_720) only through slow square-root tests (not this module's business).
fn combination(terms: &[(i64, u8, u8, bool)]) -> Real {
    let mut acc = r(0);
    for &(c, a, b, root) in terms {
        let mut term = r(c) * cos(i64::from(a), 360) * cos(i64::from(b), 360);
        if root {
            term *= s(7);
        }
        acc += term;
    }
    acc
}

/// The value in lowest terms.
fn lowest(x: &Real) -> Real {
    let mut y = x.clone();
    y.reduce();
    y
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn random_combinations_reduce_to_equal_values(
        terms in proptest::collection::vec(
            (-5i64..=5, 0u8..=12, 1u8..=2, 0u8..=12, 1u8..=2, any::<bool>()),
            1..4,
        ),
        same_parity in any::<bool>(),
    ) {
        let result: Result<(), TestCaseError> = wide(|| {
            let terms: Vec<(i64, u8, u8, bool)> = terms
                .into_iter()
                .map(|(c, ka, ra, kb, rb, root)| {
                    let (a, mut b) = (3 * ka + ra, 3 * kb + rb);
                    if same_parity && (a ^ b) & 1 == 1 {
                        b += 3;
                    }
                    (c, a, b, root)
                })
                .collect();
            let x = combination(&terms);
            let y = x.in_smallest_field();
            prop_assert_eq!(&y, &x);
            prop_assert!(y.degree() <= x.degree());
            prop_assert!((y.to_f64() - x.to_f64()).abs() <= 1e-9);
            if same_parity {
                prop_assert!(y.degree() <= 96, "{:?}", y);
            }
            // already in its smallest field
            let z = y.in_smallest_field();
            prop_assert_eq!(z.degree(), y.degree());
            prop_assert_eq!(&z, &y);
            Ok(())
        });
        result?;
    }
}

//! The general exact scalar `Real`: the identities, field laws over mixed fields,
//! canonical values whatever the order the fields grew in, geometry over `Real`, and the errors.

use exactdq::geometry::{
    Angle, first_then, normalize_axis, rotation, rotation_about, transform_point, translation,
};
use exactdq::render::plain;
use exactdq::scalar::Poly;
use exactdq::{DualQuaternion, Error, Field, Limits, Q3, Real, Signed, ToF64};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::cmp::Ordering;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};

fn r(n: i64) -> Real {
    Real::from(n)
}
fn q(n: i64, d: i64) -> Real {
    Real::rational(n, d)
}
fn s(n: i64) -> Real {
    Real::sqrt_of(n)
}
fn hash(x: &Real) -> u64 {
    let mut h = DefaultHasher::new();
    x.hash(&mut h);
    h.finish()
}

// ---------------------------------------------------------------- the identities

#[test]
fn square_of_sqrt2_plus_sqrt3() {
    let x = s(2) + s(3);
    assert_eq!(&x * &x, r(5) + r(2) * s(6));
    assert_eq!(x.field_description(), "ℚ(√2, √3)");
}

#[test]
fn denesting_examples() {
    assert_eq!((r(3) + r(2) * s(2)).sqrt().unwrap(), r(1) + s(2));
    assert_eq!(q(4, 9).sqrt().unwrap(), q(2, 3));
    assert_eq!(r(8).sqrt().unwrap(), r(2) * s(2));
    let x = q(1, 2) + s(3) * q(1, 4);
    let y = x.sqrt().unwrap();
    assert_eq!(y, (s(6) + s(2)) * q(1, 4));
    assert_eq!(y.field_description(), "ℚ(√2, √3)");
    assert_eq!(s(2) * s(3), s(6));
    // a root that does not denest makes a new field
    let n = (r(2) + s(2)).sqrt().unwrap();
    assert_eq!(n.field_description(), "ℚ(√2)(√(2 + √2))");
    assert_eq!(&n * &n, r(2) + s(2));
}

#[test]
fn rationalised_inverse() {
    let x = s(2) + s(3) + s(5);
    let inv = x.try_inv().unwrap();
    assert_eq!(inv.field_description(), "ℚ(√2, √3, √5)");
    assert_eq!(&inv * &x, r(1));
    // 1/(√2 + √3 + √5) = (2√3 + 3√2 − √30)/12
    assert_eq!(inv, (r(2) * s(3) + r(3) * s(2) - s(30)) * q(1, 12));
}

#[test]
fn sign_under_heavy_cancellation() {
    // (√2 − 1)^60 ≈ 1.08·10⁻²³ is positive; its conjugate expansion cancels to ~46 digits
    let mut x = r(1);
    for _ in 0..60 {
        x *= s(2) - r(1);
    }
    assert_eq!(x.sign(), Ordering::Greater);
    assert!(x.to_f64() > 0.0 && x.to_f64() < 1e-20);
    let mut y = s(3) + s(2);
    y = &y * &y; // 5 + 2√6
    let z = y - r(5) - r(2) * s(6);
    assert_eq!(z.sign(), Ordering::Equal);
}

// ---------------------------------------------------------------- field laws over mixed fields

/// The bottoms the mixed values are built over: cyclotomic (cos and sin of π/7 and π/9, whose
/// fields have no radical form), constructible (cos(2π/5) = (√5 − 1)/4), a user cubic (the
/// plastic number, the real root of x³ − x − 1), and none.
fn bottom(i: usize) -> Real {
    match i {
        0 => Real::cos_pi(1, 7).expect("cos(π/7)"),
        1 => Real::sin_pi(1, 7).expect("sin(π/7)"),
        2 => Real::cos_pi(1, 9).expect("cos(π/9)"),
        3 => Real::cos_pi(2, 5).expect("cos(2π/5)"),
        4 => Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).expect("the plastic number"),
        _ => r(0),
    }
}
const BOTTOMS: usize = 6;

/// The nested square roots: √(2 + √2) and sin(2π/5) = √(10 + 2√5)/4.
fn nested(i: usize) -> Real {
    match i {
        0 => (r(2) + s(2)).sqrt().expect("√(2 + √2)"),
        _ => Real::sin_pi(2, 5).expect("sin(2π/5)"),
    }
}

/// The shape of a mixed value `q₀ + q₁√p + q₂t + q₃·n·t^e` over a bottom `t` and a nested root
/// `n` chosen per case: the rationals, the prime p ∈ {2, 3, 5} and e ∈ {0, 1}.
type Shape = ((i64, i64), (i64, i64), i64, i64, usize, bool);

fn shape() -> impl Strategy<Value = Shape> {
    (
        (-9i64..=9, 1i64..=5),
        (-9i64..=9, 1i64..=5),
        -3i64..=3,
        -3i64..=3,
        0usize..3,
        any::<bool>(),
    )
}

fn mixed(t: &Real, n: &Real, ((an, ad), (bn, bd), c, e, p, times_t): Shape) -> Real {
    let p = [2, 3, 5][p];
    let top = if times_t { n * t } else { n.clone() };
    q(an, ad) + q(bn, bd) * s(p) + q(c, 2) * t + q(e, 3) * top
}

/// The field laws for `a`, `b`, `c`, with exact `==`.
fn field_laws(a: &Real, b: &Real, c: &Real) -> Result<(), TestCaseError> {
    for v in [a, b, c] {
        prop_assert!(v.check().is_ok(), "{:?}", v);
    }
    prop_assert_eq!(a + b, b + a);
    prop_assert_eq!(a * b, b * a);
    prop_assert_eq!((a + b) + c, a + (b + c));
    prop_assert_eq!((a * b) * c, a * (b * c));
    prop_assert_eq!(a * (b + c), a * b + a * c);
    let same = a.clone();
    prop_assert_eq!(a - &same, r(0));
    if !num_traits::Zero::is_zero(a) {
        prop_assert_eq!(a * &a.try_inv().unwrap(), r(1));
        prop_assert_eq!((a * b) / a, b.clone());
    }
    let sq = a * a;
    prop_assert_eq!(sq.sqrt().unwrap(), a.abs_exact());
    prop_assert_eq!(hash(&((a + b) - b)), hash(a));
    prop_assert_eq!(a.cmp(b), (a - b).sign());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// One bottom per case (cyclotomic, constructible, a user cubic or ℚ), square roots of
    /// primes and a nested root over it.
    #[test]
    fn field_laws_over_mixed_fields(
        t in 0usize..BOTTOMS,
        n in 0usize..2,
        x in shape(),
        y in shape(),
        z in shape(),
    ) {
        let (t, n) = (bottom(t), nested(n));
        field_laws(&mixed(&t, &n, x), &mixed(&t, &n, y), &mixed(&t, &n, z))?;
    }

    /// Values over two different bottoms: cyclotomic with cyclotomic (ℚ(2cos(2π/126)) holds
    /// cos(π/7) and cos(π/9); ℚ(2cos(2π/28)) holds cos(π/7) and sin(π/7)), cyclotomic with
    /// radicals, radicals with the user cubic, and cyclotomic with the user cubic (ℚ(γ) of
    /// degree 9 for cos(π/7) or cos(π/9) and the plastic number; `c` lies in ℚ(γ), `a` and `b`
    /// in its two recorded subfields). Larger cyclotomic fields are left out: a degree-54
    /// compositum of ℚ(2cos(2π/126)) and a cubic takes minutes in a debug build.
    #[test]
    fn field_laws_across_bottoms(
        pair in prop::sample::select(vec![(0usize, 2usize), (1, 0), (1, 3), (2, 3), (3, 4), (0, 4), (4, 2)]),
        x in shape(),
        y in shape(),
        z in shape(),
    ) {
        let (t, u) = (bottom(pair.0), bottom(pair.1));
        let none = r(0);
        // √2 and √3 only: ℚ(2cos(2π/126)) has degree 18, and 18·8 would pass the limit
        let small = |x: Shape| (x.0, x.1, x.2, x.3, x.4 % 2, x.5);
        let (x, y, z) = (small(x), small(y), small(z));
        let a = mixed(&t, &none, x);
        let b = mixed(&u, &none, y);
        let c = mixed(&t, &none, z) * &u;
        field_laws(&a, &b, &c)?;
    }
}

/// The compositum of a cyclotomic and a user bottom is a primitive element γ of degree 9; a
/// value over γ then meets one over the user bottom alone, and one over the cyclotomic bottom,
/// inside ℚ(γ) itself (γ records both), printed in γ's own basis.
#[test]
fn cyclotomic_and_user_bottoms_in_three_fields() {
    let t = Real::cos_pi(1, 7).unwrap();
    let u = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    let x = &t * &u + s(5);
    assert_eq!(x.degree(), 18);
    let y = &u + s(2);
    let sum = &x + &y;
    assert!(sum.check().is_ok(), "{sum:?}");
    // ℚ(γ)(√2, √5): the bottom stays γ
    assert_eq!(sum.degree(), 36);
    let back = &sum - &y;
    assert_eq!(back, x);
    assert_eq!(plain(&back), plain(&x));
    // and the cyclotomic part, either way round, and in a product
    let w = &t + s(3);
    let all = &w + &sum;
    assert!(all.check().is_ok(), "{all:?}");
    assert_eq!(all.degree(), 72);
    assert_eq!(plain(&(&all - &w - &y)), plain(&x));
    assert_eq!(&y * &x - &x * &u, s(2) * &x);
    assert_eq!((&t * &u) * (&t * &u), &t * &t * &u * &u);
}

/// A user root × a user root: two different cubics meet in a degree-9 primitive element, and
/// a value over either cubic alone then meets it there.
#[test]
fn two_user_cubics_and_their_compositum() {
    let rho = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    let sigma = Real::root_of(&Poly::from_ints(&[1, -4, 0, 1]), 1).unwrap();
    let x = &rho * &sigma + r(1);
    assert_eq!(x.degree(), 9);
    for (y, other) in [(&rho + s(2), &sigma), (&sigma - s(3), &rho)] {
        let sum = &x + &y;
        assert!(sum.check().is_ok(), "{sum:?}");
        assert_eq!(sum.degree(), 18);
        assert_eq!(plain(&(&sum - &y)), plain(&x));
        assert_eq!((&sum - &y) * other.clone(), &x * other);
        // the other order
        let sum2 = &y + &x;
        assert_eq!(sum2, sum);
    }
    // a cubic's own equation holds in the compositum
    let c = &x - r(1) + &rho;
    let rho_in_c = &c - &rho * &sigma;
    assert_eq!(rho_in_c.degree(), 9);
    assert_eq!(&rho_in_c * &rho_in_c * &rho_in_c - &rho_in_c - r(1), r(0));
}

/// Cyclotomic × cyclotomic × user in three steps: ℚ(θ_7) and ℚ(θ_21) meet in ℚ(θ_21), that
/// meets the plastic number in a primitive element γ of degree 18, and values over ℚ(θ_7)
/// (inside the recorded ℚ(θ_21)), ℚ(θ_21) and the cubic then all meet γ in ℚ(γ).
#[test]
fn two_cyclotomic_bottoms_and_a_user_bottom_in_three_steps() {
    let rho = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    let c7 = Real::cos_pi(2, 7).unwrap();
    let c21 = Real::cos_pi(2, 21).unwrap();
    let a = &c7 + &c21;
    assert_eq!((c7.degree(), c21.degree(), a.degree()), (3, 6, 6));
    let g = &a * &rho;
    assert_eq!(g.degree(), 18);
    for v in [&c7 + s(2), &c21 - s(2), &rho * &rho + s(2)] {
        let sum = &g + &v;
        assert!(sum.check().is_ok(), "{sum:?}");
        assert_eq!(sum.degree(), 36);
        assert_eq!(plain(&(&sum - &v)), plain(&g));
        assert_eq!(&sum - &g, v);
    }
    // 2cos(2π/7) = (2cos(2π/21))³ − 3·2cos(2π/21), across the fields
    let t21 = &c21 * r(2);
    assert_eq!(&t21 * &t21 * &t21 - r(3) * &t21, &c7 * r(2));
}

/// A root nothing recorded: w = 2cos(6π/7) given as a root of Ψ_7 = x³ + x² − 2x − 1 (a user
/// bottom, another generator of ℚ(θ_7)) meets ℚ(ρ + k·θ_7) inside it — the primitive element of
/// the two is no bigger, so w is solved for in γ exactly.
#[test]
fn an_unrecorded_subfield_is_found_inside_a_compositum() {
    let rho = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    let c7 = Real::cos_pi(2, 7).unwrap();
    let w = Real::root_of(&Poly::from_ints(&[-1, -2, 1, 1]), 0).unwrap();
    assert_eq!(w, Real::cos_pi(6, 7).unwrap() * r(2));
    // the same field as ℚ(θ_7): they meet there, the cyclotomic bottom kept
    assert_eq!((&w + &c7).field_description(), c7.field_description());
    let h = &rho * &c7 + r(2);
    assert_eq!(h.degree(), 9);
    let sum = &h + &w;
    assert!(sum.check().is_ok(), "{sum:?}");
    assert_eq!(sum.degree(), 9);
    assert_eq!(plain(&(&sum - &w)), plain(&h));
    assert_eq!(&w * &w * &w + &w * &w - r(2) * &w - r(1), r(0));
}

/// The large case the property test leaves out: cos(π/7)·cos(π/9) lives in ℚ(2cos(2π/126)) of
/// degree 18, whose compositum with the plastic number has degree 54 (minutes in a debug build;
/// run with `cargo test --release --test integration -- --ignored degree_54`).
#[test]
#[ignore = "slow: a degree-54 primitive element"]
fn degree_54_compositum_of_a_cyclotomic_field_and_a_cubic() {
    let t = Real::cos_pi(1, 7).unwrap() * Real::cos_pi(1, 9).unwrap();
    let u = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    let start = std::time::Instant::now();
    let x = &t * &u;
    eprintln!("degree {}: {:?}", x.degree(), start.elapsed());
    assert_eq!(x.degree(), 54);
    // both parts meet it in ℚ(γ), and so does ℚ(2cos(2π/14)) ⊂ ℚ(2cos(2π/126))
    let c = Real::cos_pi(1, 7).unwrap();
    for v in [&t + r(1), &u + r(1), c.clone()] {
        let sum = &x + &v;
        assert_eq!(sum.degree(), 54);
        assert_eq!(&sum - &v, x);
    }
    eprintln!("total: {:?}", start.elapsed());
}

// ---------------------------------------------------------------- canonical values

/// `x` stored in a bigger field: multiplied by 1 written in the fields of `via`, in order.
fn lifted(x: &Real, via: &[&Real]) -> Real {
    via.iter().fold(x.clone(), |acc, v| {
        acc * ((*v).clone() - (*v).clone() + r(1))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]

    /// The same motion t·c·b·a computed in two associations, so that the fields of a, b and c
    /// meet in two different orders: ℚ(a) ∪ ℚ(b) first, or ℚ(c) ∪ ℚ(b) first (which of the two
    /// runs first is random too). Every coefficient must be the same number, print the same
    /// and hash the same.
    #[test]
    fn fields_adjoined_in_two_orders_give_identical_values(
        k in 1i64..8,
        axis in (1i64..4, 0i64..4, 0i64..4),
        shift in (-5i64..5, -5i64..5, -5i64..5),
        ab_first in any::<bool>(),
    ) {
        // three fields with nested roots: π/4 (√(2 + √2)), 2π/5 (√(10 ± 2√5)), axis length
        let a = rotation([r(0), r(0), r(1)], Angle::pi_fraction(1, 4).unwrap()).unwrap();
        let b = rotation([r(1), r(0), r(0)], Angle::pi_fraction(2 * k, 5).unwrap()).unwrap();
        let c = rotation([r(axis.0), r(axis.1), r(axis.2)], Angle::pi_fraction(1, 3).unwrap()).unwrap();
        let t = translation([r(shift.0), r(shift.1), r(shift.2)]);
        // t·(c·(b·a)): a meets b first
        let order_ab = || first_then(&first_then(&first_then(&a, &b), &c), &t);
        // ((t·c)·b)·a: c meets b first
        let order_cb = || first_then(&a, &first_then(&b, &first_then(&c, &t)));
        let (m1, m2) = if ab_first {
            let m1 = order_ab();
            (m1, order_cb())
        } else {
            let m2 = order_cb();
            (order_ab(), m2)
        };
        for (x, y) in m1.coefficient_refs().iter().zip(m2.coefficient_refs()) {
            prop_assert_eq!(*x, y);
            prop_assert_eq!(plain(*x), plain(y));
            prop_assert_eq!(hash(x), hash(y));
        }
        let p = [q(1, 2), r(-3), r(2)];
        let p1 = transform_point(&m1, p.clone()).unwrap();
        let p2 = transform_point(&m2, p).unwrap();
        for (x, y) in p1.iter().zip(&p2) {
            prop_assert_eq!(x, y);
            prop_assert_eq!(plain(x), plain(y));
        }
    }
}

#[test]
fn nested_generators_in_either_order_compare_equal() {
    let a = (r(2) + s(2)).sqrt().unwrap();
    let b = (r(10) + r(2) * s(5)).sqrt().unwrap();
    let x = lifted(&(&a + &b), &[&b, &a]);
    let y = lifted(&(&b + &a), &[&a, &b]);
    assert_eq!(x, y);
    assert_eq!(hash(&x), hash(&y));
}

// ---------------------------------------------------------------- geometry over Real

#[test]
fn paper_example_1_on_real_equals_q3() {
    let exact = exactdq::paper::example_1::<Q3>().unwrap();
    let real = exactdq::paper::example_1::<Real>().unwrap();
    let lift = |x: &Q3| Real::from(x.rational_part()) + Real::from(x.surd_part()) * s(3);
    for (a, b) in exact
        .alpha
        .coefficient_refs()
        .iter()
        .zip(real.alpha.coefficient_refs())
    {
        assert_eq!(lift(a), *b);
    }
    for (a, b) in exact
        .xi_tilde
        .coefficient_refs()
        .iter()
        .zip(real.xi_tilde.coefficient_refs())
    {
        assert_eq!(lift(a), *b);
    }
    for (a, b) in exact.x_tilde.iter().zip(&real.x_tilde) {
        assert_eq!(lift(a), *b);
    }
}

#[test]
fn rotation_about_1_2_3_and_1_1_1() {
    let u = normalize_axis([r(1), r(2), r(3)]).unwrap();
    assert_eq!(u[0], s(14) * q(1, 14));
    assert_eq!(u[0].field_description(), "ℚ(√2, √7)");
    // a half turn about (1, 2, 3): p ↦ 2(p·u)u − p
    let m = rotation([r(1), r(2), r(3)], Angle::pi_fraction(1, 1).unwrap()).unwrap();
    assert!(m.is_unit());
    let p = transform_point(&m, [r(1), r(0), r(0)]).unwrap();
    assert_eq!(p, [q(-12, 14), q(4, 14), q(6, 14)]);
    // a third of a turn about (1, 1, 1) permutes the axes
    let m = rotation([r(1), r(1), r(1)], Angle::degrees(120)).unwrap();
    let p = transform_point(&m, [r(1), r(0), r(0)]).unwrap();
    assert_eq!(p, [r(0), r(1), r(0)]);
    // any angle: 23° about (1, 1, 1) through (1, 0, 0); 360 of them are a full turn (−1)
    let m = rotation_about([r(1), r(1), r(1)], Angle::degrees(23), [r(1), r(0), r(0)]).unwrap();
    assert!(m.is_unit());
    assert_eq!(m.real.w.degree(), 96); // ℚ(2cos(2π/720)) holds √3
    let mut power = DualQuaternion::identity();
    let mut base = m.clone();
    let mut n = 360u32;
    while n > 0 {
        if n & 1 == 1 {
            power = &power * &base;
        }
        base = &base * &base;
        n >>= 1;
    }
    assert_eq!(power, -DualQuaternion::<Real>::identity());
    // about (1, 2, 3) it needs √7 too: degree 192, within the default limit of 256 …
    let m = rotation([r(1), r(2), r(3)], Angle::degrees(23)).unwrap();
    assert_eq!(m.real.w.degree(), 192);
    assert!(m.is_unit());
    // … and refused under a lower one
    let narrow = Limits {
        max_degree: 128,
        ..Limits::current()
    };
    let e = Limits::with(narrow, || {
        rotation([r(1), r(2), r(3)], Angle::degrees(23)).unwrap_err()
    });
    assert!(
        e.to_string()
            .contains("needs degree 192, past the limit Limits::max_degree = 128"),
        "{e}"
    );
}

#[test]
fn rotation_about_an_axis_with_radical_components() {
    // (√2, 1, 1) has length 2; a fifth of a turn needs √(10 ± 2√5)
    let m = rotation([s(2), r(1), r(1)], Angle::pi_fraction(2, 5).unwrap()).unwrap();
    assert!(m.is_unit());
    let mut p = DualQuaternion::identity();
    for _ in 0..5 {
        p = &p * &m;
    }
    assert_eq!(p, -DualQuaternion::<Real>::identity());
    // the axis itself is fixed
    let a = transform_point(&m, [s(2), r(1), r(1)]).unwrap();
    assert_eq!(a, [s(2), r(1), r(1)]);
}

#[test]
fn rotations_from_different_fields_compose() {
    let a = rotation([r(0), r(0), r(1)], Angle::pi_fraction(1, 2).unwrap()).unwrap(); // √2
    let b = rotation([r(1), r(0), r(0)], Angle::pi_fraction(1, 3).unwrap()).unwrap(); // √3
    let c = rotation([r(1), r(1), r(0)], Angle::pi_fraction(1, 4).unwrap()).unwrap(); // nested
    let m = first_then(&first_then(&a, &b), &c);
    assert!(m.is_unit());
    let p = transform_point(&m, [r(1), r(2), r(3)]).unwrap();
    let len2 = &p[0] * &p[0] + &p[1] * &p[1] + &p[2] * &p[2];
    assert_eq!(len2, r(14));
}

// ---------------------------------------------------------------- errors

#[test]
fn negative_square_root() {
    let e = (r(1) - s(2)).sqrt().unwrap_err();
    assert_eq!(
        e.to_string(),
        "square root of the negative number 1 - √2 of ℚ(√2): the fields are real, so it has no \
         square root"
    );
    assert!(matches!(e, Error::NegativeSqrt { .. }));
    assert!(s(-3).check().is_err());
}

#[test]
fn degree_limit() {
    let tight = Limits {
        max_degree: 4,
        ..Limits::current()
    };
    let e = Limits::with(tight, || (s(2) + s(3) + s(5)).check().unwrap_err());
    assert_eq!(
        e.to_string(),
        "combining values of ℚ(√2, √3) and ℚ(√5) in ℚ(√2, √3, √5) needs degree 8, past the limit \
         Limits::max_degree = 4; raise it with Limits::set (or Limits::with for one \
         computation), or keep the computation in a smaller field"
    );
    // geometry functions that return a Result report it
    let e = Limits::with(tight, || {
        rotation([r(1), r(2), r(3)], Angle::pi_fraction(1, 4).unwrap()).unwrap_err()
    });
    assert!(matches!(e.root(), Error::LimitExceeded { .. }), "{e}");
    assert!(
        e.to_string()
            .starts_with("rotation by π/4 about (1, 2, 3): "),
        "{e}"
    );
}

#[test]
fn coefficient_limit() {
    let small = Limits {
        max_coefficient_bits: 100,
        ..Limits::current()
    };
    let e = Limits::with(small, || {
        let mut x = r(1) + s(2);
        for _ in 0..100 {
            x = &x * &x;
            if x.check().is_err() {
                break;
            }
        }
        x.check().unwrap_err()
    });
    // (1 + √2)^(2^k): the coefficients double in length with every squaring
    let Error::LimitExceeded { needed, .. } = &e else {
        panic!("{e}");
    };
    assert!(needed.ends_with(" bits"), "{needed}");
    assert_eq!(
        e.to_string(),
        format!(
            "a product in ℚ(√2) needs {needed}, past the limit Limits::max_coefficient_bits = 100; \
             raise it with Limits::set (or Limits::with for one computation), or keep the computation in \
             a smaller field"
        )
    );
}

#[test]
fn reducible_polynomial() {
    let p = Poly::from_ints(&[2, 0, -3, 0, 1]); // (x² − 1)(x² − 2)
    let e = Real::root_of(&p, 3).unwrap_err();
    assert!(matches!(e, Error::ReduciblePolynomial { .. }));
    assert_eq!(
        e.to_string(),
        "the polynomial x^4 - 3x^2 + 2 is not irreducible over ℚ: x^4 - 3x^2 + 2 = (x - 1)·(x + 1)·(x^2 - 2) \
         (its root number 3 is a root of x^2 - 2; pass that factor, or use Real::root_of_factored, \
         which picks it); give one irreducible factor instead"
    );
    assert_eq!(Real::root_of_factored(&p, 3).unwrap(), s(2));
    assert_eq!(Real::root_of_factored(&p, 2).unwrap(), r(1));
    let e = Real::root_of(&Poly::from_ints(&[1, 0, 1]), 0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the polynomial x^2 + 1 cannot define a real number: it has 0 real root(s), so there is \
         no root with index 0 (indices count the real roots from the smallest, starting at 0)"
    );
    let e = Real::root_of(&Poly::from_ints(&[7]), 0).unwrap_err();
    assert!(matches!(e, Error::InvalidPolynomial { .. }), "{e}");
    let mut big = vec![0i64; 300];
    big[0] = -2;
    big.push(1);
    let e = Real::root_of(&Poly::from_ints(&big), 0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the root number 0 of x^300 - 2 in ℚ(θ) needs a polynomial of degree 300, past the limit \
         Limits::max_degree = 256; raise it with Limits::set (or Limits::with for one \
         computation), or keep the computation in a smaller field"
    );
}

#[test]
fn user_number_field() {
    // θ the real root of x³ − x − 1 (the plastic number)
    let t = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).unwrap();
    assert_eq!(&t * &t * &t, &t + r(1));
    assert_eq!(t.degree(), 3);
    let inv = t.try_inv().unwrap();
    assert_eq!(&inv * &t, r(1));
    assert!((t.to_f64() - 1.324_717_957_244_746).abs() < 1e-15);
    // odd degree: √2 is not in ℚ(θ), so it is adjoined
    let u = &t * s(2);
    assert_eq!(u.degree(), 6);
    assert_eq!(&u * &u, r(2) * &t * &t);
    // a leading coefficient: the root of 2x² − 3 is √(3/2)
    let v = Real::root_of(&Poly::from_ints(&[-3, 0, 2]), 1).unwrap();
    assert_eq!(&v * &v, q(3, 2));
}

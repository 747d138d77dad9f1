//! Algebraic and geometric laws, checked by property tests with exact `==` (no tolerances),
//! except where an `f64` value is compared with the exact one it approximates.
//!
//! - scalar field laws on ℚ(√3), ℚ and ℚ(√2): ring axioms, inverses, exact sign and order, the
//!   correctly rounded conversion to `f64`, and `Hash` agreeing with `==`;
//! - quaternion and dual quaternion products: associativity, distributivity, the (anti-)
//!   multiplicativity of every conjugate, the multiplicative norm, and inverses;
//! - rigid motions built exactly: unit norm, exact preservation of distances, composition, and
//!   agreement of the same motion built in `f64`.

use crate::support::{
    Motion, RotationSpec, config, dual_q3, dual_quaternion_q3, dual_quaternion_q3_large, motion,
    near_zero_q2, near_zero_q3, nonzero_rational, point_q3, q2, q3, quaternion_q2, quaternion_q3,
    rational_scalar, rotation_spec,
};
use exactdq::check::cross_check;
use exactdq::geometry::{
    Angle, Vector3, first_then, is_point, point, rotation, transform, transform_point, translation,
};
use exactdq::{
    Dual, DualQuaternion, Error, Field, Q3, Quadratic, Quaternion, Rational, Ring, Signed, ToF64,
    Trig,
};
use num_traits::{One, Zero};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::cmp::Ordering;
use std::collections::hash_map::DefaultHasher;
use std::fmt::Debug;
use std::hash::{Hash, Hasher};

type Outcome = Result<(), TestCaseError>;

/// Turns a library error into a test failure that names it.
fn ok<V>(r: exactdq::Result<V>, what: &str) -> Result<V, TestCaseError> {
    r.map_err(|e| TestCaseError::fail(format!("{what}: {e}")))
}

fn hash_of<V: Hash>(v: &V) -> u64 {
    let mut h = DefaultHasher::new();
    v.hash(&mut h);
    h.finish()
}

// ---------------------------------------------------------------- scalar laws, generic

/// The commutative ring axioms, with `==`.
fn ring_laws<T: Ring>(a: &T, b: &T, c: &T) -> Outcome {
    let (a, b, c) = (a.clone(), b.clone(), c.clone());
    prop_assert_eq!(a.clone() + &b, b.clone() + &a, "a + b = b + a");
    prop_assert_eq!(a.clone() * &b, b.clone() * &a, "a·b = b·a");
    prop_assert_eq!(
        (a.clone() + &b) + &c,
        a.clone() + &(b.clone() + &c),
        "(a + b) + c = a + (b + c)"
    );
    prop_assert_eq!(
        (a.clone() * &b) * &c,
        a.clone() * &(b.clone() * &c),
        "(a·b)·c = a·(b·c)"
    );
    prop_assert_eq!(
        a.clone() * &(b.clone() + &c),
        a.clone() * &b + &(a.clone() * &c),
        "a·(b + c) = a·b + a·c"
    );
    prop_assert_eq!(
        (a.clone() - &b) * &c,
        a.clone() * &c - &(b.clone() * &c),
        "(a − b)·c = a·c − b·c"
    );
    prop_assert_eq!(T::zero() + &a, a.clone(), "0 + a = a");
    prop_assert_eq!(T::one() * &a, a.clone(), "1·a = a");
    prop_assert_eq!(T::zero() * &a, T::zero(), "0·a = 0");
    prop_assert!((a.clone() + &(-a.clone())).is_zero(), "a + (−a) = 0");
    prop_assert_eq!(
        a.clone() - &b,
        a.clone() + &(-b.clone()),
        "a − b = a + (−b)"
    );
    prop_assert_eq!(a.double(), a.clone() + &a, "double(a) = a + a");
    Ok(())
}

/// Inverses and division: `x·x⁻¹ = 1` for `x ≠ 0`, an error for `x = 0`.
fn field_laws<T: Field>(a: &T, b: &T) -> Outcome {
    if a.is_zero() {
        prop_assert!(a.try_inv().is_err(), "0⁻¹ must be an error");
        prop_assert!(b.try_div(a).is_err(), "b / 0 must be an error");
    } else {
        let inv = ok(a.try_inv(), "a⁻¹")?;
        prop_assert_eq!(a.clone() * &inv, T::one(), "a·a⁻¹ = 1");
        prop_assert_eq!(ok(inv.try_inv(), "(a⁻¹)⁻¹")?, a.clone(), "(a⁻¹)⁻¹ = a");
        let q = ok(b.try_div(a), "b / a")?;
        prop_assert_eq!(q * a, b.clone(), "(b / a)·a = b");
    }
    prop_assert_eq!(a.half().double(), a.clone(), "2·(a/2) = a");
    Ok(())
}

/// The exact sign, the order it induces (through `Ord`, `PartialOrd` and `cmp_exact`), and
/// their agreement with the correctly rounded `f64` value.
fn order_laws<T: Signed + Ord + ToF64>(a: &T, b: &T, c: &T) -> Outcome {
    // the sign matches the f64 value (no underflow for these magnitudes)
    for x in [a, b, c] {
        let f = x.to_f64();
        prop_assert!(f.is_finite(), "to_f64 is finite");
        prop_assert_eq!(
            Some(x.sign()),
            f.partial_cmp(&0.0),
            "sign of {:?} (≈ {})",
            x,
            f
        );
        prop_assert_eq!(x.sign(), x.cmp(&T::zero()), "sign = cmp with 0");
        prop_assert_eq!(
            (-x.clone()).sign(),
            x.sign().reverse(),
            "sign(−x) = −sign(x)"
        );
        let abs = x.abs_exact();
        prop_assert!(abs.sign() != Ordering::Less, "|x| ≥ 0");
        prop_assert!(abs == *x || abs == -x.clone(), "|x| = ±x");
    }
    // Ord, PartialOrd, cmp_exact and the sign of the difference agree
    let ab = a.cmp(b);
    prop_assert_eq!(Some(ab), a.partial_cmp(b));
    prop_assert_eq!(ab, a.cmp_exact(b));
    prop_assert_eq!(ab, (a.clone() - b).sign());
    prop_assert_eq!(ab, b.cmp(a).reverse(), "antisymmetry");
    prop_assert_eq!(ab == Ordering::Equal, a == b, "cmp = Equal exactly when ==");
    // a sorted triple is pairwise ordered (transitivity)
    let mut sorted = [a.clone(), b.clone(), c.clone()];
    sorted.sort();
    prop_assert!(sorted[0] <= sorted[1] && sorted[1] <= sorted[2] && sorted[0] <= sorted[2]);
    prop_assert!(
        sorted[0].to_f64() <= sorted[2].to_f64(),
        "to_f64 is monotone"
    );
    // compatible with + and with × by a positive number
    prop_assert_eq!(
        (a.clone() + c).cmp(&(b.clone() + c)),
        ab,
        "a < b ⇒ a + c < b + c"
    );
    let c2 = c.clone() * c;
    if !c2.is_zero() {
        prop_assert_eq!(
            (a.clone() * &c2).cmp(&(b.clone() * &c2)),
            ab,
            "c² > 0 preserves <"
        );
    }
    // monotonicity of the rounding: a < b ⇒ to_f64(a) ≤ to_f64(b)
    if ab == Ordering::Less {
        prop_assert!(a.to_f64() <= b.to_f64());
    }
    Ok(())
}

/// The next `f64` towards +∞ (for finite `f`).
fn next_up(f: f64) -> f64 {
    if f == 0.0 {
        f64::from_bits(1)
    } else if f > 0.0 {
        f64::from_bits(f.to_bits() + 1)
    } else {
        f64::from_bits(f.to_bits() - 1)
    }
}

/// `to_f64` is correctly rounded: no `f64` neighbour of the result is closer to the exact value
/// (distances compared exactly, with the floats converted to exact rationals).
fn rounding_law<T: Signed + ToF64 + Debug>(x: &T) -> Outcome {
    let f = x.to_f64();
    prop_assert!(f.is_finite());
    let exact = |g: f64| Rational::from_float(g).map(|r| T::from_rational(&r));
    let distance = |g: f64| exact(g).map(|e| (x.clone() - &e).abs_exact());
    let Some(d) = distance(f) else {
        return Err(TestCaseError::fail(format!("{f} is not a finite rational")));
    };
    for g in [next_up(f), -next_up(-f)] {
        let Some(dg) = distance(g) else { continue };
        prop_assert!(
            d.cmp_exact(&dg) != Ordering::Greater,
            "to_f64({:?}) = {:e}, but {:e} is closer",
            x,
            f,
            g
        );
    }
    Ok(())
}

/// `to_f64` of a sum (product) is the sum (product) of the `to_f64`s up to a few roundings.
fn f64_laws<T: Ring + ToF64 + Debug>(a: &T, b: &T) -> Outcome {
    let (fa, fb) = (a.to_f64(), b.to_f64());
    let sum = (a.clone() + b).to_f64();
    let bound = 4.0 * f64::EPSILON * (fa.abs() + fb.abs());
    prop_assert!(
        (sum - (fa + fb)).abs() <= bound,
        "to_f64({:?} + {:?}) = {} but {} + {} = {}",
        a,
        b,
        sum,
        fa,
        fb,
        fa + fb
    );
    let product = (a.clone() * b).to_f64();
    let bound = 4.0 * f64::EPSILON * (fa * fb).abs();
    prop_assert!(
        (product - fa * fb).abs() <= bound,
        "to_f64({:?} · {:?}) = {} but {} · {} = {}",
        a,
        b,
        product,
        fa,
        fb,
        fa * fb
    );
    prop_assert_eq!((-a.clone()).to_f64(), -fa, "to_f64(−a) = −to_f64(a)");
    Ok(())
}

/// Equal values hash equally, whatever their internal representation: `x`, `(x·k)/k` and
/// `(x + y) − y` are equal but (for lazily reduced types) stored differently.
fn hash_laws<T: Field + Hash>(x: &T, y: &T, k: &Rational) -> Outcome {
    let k = T::from_rational(k);
    let k_inv = ok(k.try_inv(), "k⁻¹")?;
    let scaled = x.clone() * &k * &k_inv;
    let shifted = x.clone() + y - y;
    prop_assert_eq!(&scaled, x);
    prop_assert_eq!(&shifted, x);
    prop_assert_eq!(hash_of(&scaled), hash_of(x), "hash((x·k)/k) = hash(x)");
    prop_assert_eq!(hash_of(&shifted), hash_of(x), "hash((x + y) − y) = hash(x)");
    Ok(())
}

macro_rules! scalar_laws {
    ($module:ident, $t:ty, $strategy:expr) => {
        mod $module {
            use super::*;

            proptest! {
                #![proptest_config(config())]

                #[test]
                fn ring_axioms(a in $strategy, b in $strategy, c in $strategy) {
                    ring_laws::<$t>(&a, &b, &c)?;
                }

                #[test]
                fn inverse_and_division(a in $strategy, b in $strategy) {
                    field_laws::<$t>(&a, &b)?;
                }

                #[test]
                fn sign_and_order(a in $strategy, b in $strategy, c in $strategy) {
                    order_laws::<$t>(&a, &b, &c)?;
                }

                #[test]
                fn to_f64_of_sums_and_products(a in $strategy, b in $strategy) {
                    f64_laws::<$t>(&a, &b)?;
                }

                #[test]
                fn to_f64_is_correctly_rounded(a in $strategy) {
                    rounding_law::<$t>(&a)?;
                }

                #[test]
                fn hash_agrees_with_eq(x in $strategy, y in $strategy, k in nonzero_rational()) {
                    hash_laws::<$t>(&x, &y, &k)?;
                }
            }
        }
    };
}

scalar_laws!(q3_scalar, Q3, q3());
scalar_laws!(rational_field, Rational, rational_scalar());
scalar_laws!(q2_scalar, Quadratic<2>, q2());

/// Tiny values with large, nearly cancelling coefficients: exact sign, exact order against a
/// neighbour, and a correctly rounded `f64` (checked against the cancellation-free reciprocal).
fn near_zero_laws<const D: i64>(x: &Quadratic<D>, y: &Quadratic<D>) -> Outcome {
    prop_assert!(!x.is_zero());
    let f = x.to_f64();
    prop_assert_eq!(
        Some(x.sign()),
        f.partial_cmp(&0.0),
        "sign of {:?} (≈ {:e})",
        x,
        f
    );
    // x = ±(m/k)·u^n with |u| < 1, so 1/x has no cancellation and converts accurately
    let inv = ok(x.try_inv(), "x⁻¹")?;
    let f_inv = inv.to_f64();
    prop_assert!(
        ((f * f_inv) - 1.0).abs() <= 4.0 * f64::EPSILON,
        "to_f64({:?}) = {:e}, but 1/to_f64(x⁻¹) = {:e}",
        x,
        f,
        1.0 / f_inv
    );
    // y + x is next to y, yet exactly ordered
    let z = y.clone() + x;
    prop_assert_eq!(z.cmp(y), x.sign(), "y + x vs y has the sign of x");
    prop_assert!(z != *y);
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn near_zero_q3_is_exact(x in near_zero_q3(), y in q3()) {
        near_zero_laws(&x, &y)?;
        rounding_law(&x)?;
    }

    #[test]
    fn near_zero_q2_is_exact(x in near_zero_q2(), y in q2()) {
        near_zero_laws(&x, &y)?;
        rounding_law(&x)?;
    }
}

// ---------------------------------------------------------------- quaternions

fn quaternion_laws<T: Field>(p: &Quaternion<T>, q: &Quaternion<T>, r: &Quaternion<T>) -> Outcome {
    prop_assert_eq!((p * q) * r, p * (q * r), "(pq)r = p(qr)");
    prop_assert_eq!(p * (q + r), p * q + p * r, "p(q + r) = pq + pr");
    prop_assert_eq!((p + q) * r, p * r + q * r, "(p + q)r = pr + qr");
    prop_assert_eq!(
        (p * q).conjugate(),
        q.conjugate() * p.conjugate(),
        "conj(pq) = conj(q)conj(p)"
    );
    prop_assert_eq!(
        (p * q).norm_squared(),
        p.norm_squared() * q.norm_squared(),
        "|pq|² = |p|²|q|²"
    );
    prop_assert_eq!(
        p * p.conjugate(),
        Quaternion::from_scalar(p.norm_squared()),
        "p p̄ = |p|²"
    );
    Ok(())
}

fn quaternion_inverse_laws<T: Field>(p: &Quaternion<T>, q: &Quaternion<T>) -> Outcome {
    if p.is_zero() {
        prop_assert!(p.try_inverse().is_err(), "0 has no inverse");
        return Ok(());
    }
    let inv = ok(p.try_inverse(), "p⁻¹")?;
    prop_assert_eq!(p * &inv, Quaternion::one(), "p p⁻¹ = 1");
    prop_assert_eq!(&inv * p, Quaternion::one(), "p⁻¹ p = 1");
    if !q.is_zero() {
        let pq_inv = ok((p * q).try_inverse(), "(pq)⁻¹")?;
        let q_inv = ok(q.try_inverse(), "q⁻¹")?;
        prop_assert_eq!(pq_inv, q_inv * inv, "(pq)⁻¹ = q⁻¹p⁻¹");
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn quaternion_q3_product_laws(
        p in quaternion_q3(),
        q in quaternion_q3(),
        r in quaternion_q3(),
    ) {
        quaternion_laws(&p, &q, &r)?;
    }

    #[test]
    fn quaternion_q2_product_laws(
        p in quaternion_q2(),
        q in quaternion_q2(),
        r in quaternion_q2(),
    ) {
        quaternion_laws(&p, &q, &r)?;
    }

    #[test]
    fn quaternion_q3_inverse(p in quaternion_q3(), q in quaternion_q3()) {
        quaternion_inverse_laws(&p, &q)?;
    }
}

#[test]
fn quaternion_zero_has_no_inverse() {
    let zero = Quaternion::<Q3>::zero();
    assert!(matches!(
        zero.try_inverse(),
        Err(Error::NotInvertible { .. })
    ));
}

// ---------------------------------------------------------------- dual numbers

proptest! {
    #![proptest_config(config())]

    #[test]
    fn dual_number_laws(a in dual_q3(), b in dual_q3(), c in dual_q3()) {
        prop_assert_eq!((&a * &b) * &c, &a * &(&b * &c), "(ab)c = a(bc)");
        prop_assert_eq!(&a * &b, &b * &a, "ab = ba");
        prop_assert_eq!(&a * &(&b + &c), &a * &b + &a * &c, "a(b + c) = ab + ac");
        prop_assert_eq!(
            &a * &a.conjugate(),
            Dual::from_real(a.real.clone() * &a.real),
            "(x + yε)(x − yε) = x²"
        );
        prop_assert_eq!(
            (&a * &b).conjugate(),
            a.conjugate() * b.conjugate(),
            "conj(ab) = conj(a)conj(b)"
        );
    }

    #[test]
    fn dual_number_inverse(a in dual_q3()) {
        if a.real.is_zero() {
            prop_assert!(
                matches!(a.try_inverse(), Err(Error::NotInvertible { .. })),
                "{:?} must not be invertible",
                a
            );
        } else {
            let inv = ok(a.try_inverse(), "a⁻¹")?;
            prop_assert_eq!(&a * &inv, Dual::one(), "a a⁻¹ = 1");
            prop_assert_eq!(&inv * &a, Dual::one(), "a⁻¹ a = 1");
        }
    }

    #[test]
    fn dual_number_with_zero_real_part_has_no_inverse(b in q3()) {
        let a = Dual::new(Q3::zero(), b);
        prop_assert!(matches!(a.try_inverse(), Err(Error::NotInvertible { .. })), "{:?}", a);
    }
}

// ---------------------------------------------------------------- dual quaternions

/// The dual number `n` as a dual quaternion `n.real + ε n.dual`.
fn dual_scalar(n: &Dual<Q3>) -> DualQuaternion<Q3> {
    DualQuaternion::new(
        Quaternion::from_scalar(n.real.clone()),
        Quaternion::from_scalar(n.dual.clone()),
    )
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn dual_quaternion_product_is_associative_and_distributive(
        a in dual_quaternion_q3(),
        b in dual_quaternion_q3(),
        c in dual_quaternion_q3(),
    ) {
        prop_assert_eq!((&a * &b) * &c, &a * &(&b * &c), "(αβ)γ = α(βγ)");
        prop_assert_eq!(&a * &(&b + &c), &a * &b + &a * &c, "α(β + γ) = αβ + αγ");
        prop_assert_eq!((&a + &b) * &c, &a * &c + &b * &c, "(α + β)γ = αγ + βγ");
        prop_assert_eq!(&a * &DualQuaternion::identity(), a.clone(), "α·1 = α");
        prop_assert_eq!(&DualQuaternion::identity() * &a, a.clone(), "1·α = α");
    }

    #[test]
    fn large_denominators_keep_products_exact(
        a in dual_quaternion_q3_large(),
        b in dual_quaternion_q3_large(),
        c in dual_quaternion_q3_large(),
    ) {
        let left = (&a * &b) * &c;
        let right = &a * &(&b * &c);
        prop_assert_eq!(&left, &right, "(αβ)γ = α(βγ)");
        prop_assert_eq!(hash_of(&left), hash_of(&right), "equal products hash equally");
        prop_assert_eq!(&a * &(&b + &c), &a * &b + &a * &c, "α(β + γ) = αβ + αγ");
        let ab = &a * &b;
        prop_assert_eq!(ab.norm(), a.norm() * b.norm(), "N(αβ) = N(α)N(β)");
        for (x, y) in left.coefficient_refs().into_iter().zip(right.coefficient_refs()) {
            prop_assert_eq!(x.to_f64(), y.to_f64(), "equal coefficients round equally");
            prop_assert_eq!(x.clone().reduced().to_integers(), y.clone().reduced().to_integers());
        }
    }

    #[test]
    fn products_by_value_are_the_products_by_reference(
        a in dual_quaternion_q3(),
        b in dual_quaternion_q3_large(),
        c in dual_quaternion_q3(),
    ) {
        // products are normalized (one denominator each), which is what the by-value forms
        // write into; the first factors may not be, and then those forms fall back
        let (x, y) = (&a * &b, &b * &c);
        for (p, q) in [(&x, &y), (&y, &x), (&a, &y), (&x, &c)] {
            let want = p * q;
            prop_assert_eq!(&(p.clone() * q), &want, "α * &β");
            prop_assert_eq!(&(p * q.clone()), &want, "&α * β");
            prop_assert_eq!(&(p.clone() * q.clone()), &want, "α * β");
            let mut m = p.clone();
            m *= q;
            prop_assert_eq!(&m, &want, "α *= &β");
            let mut m = p.clone();
            m *= q.clone();
            prop_assert_eq!(&m, &want, "α *= β");
        }
    }

    #[test]
    fn dual_quaternion_conjugates(a in dual_quaternion_q3(), b in dual_quaternion_q3()) {
        let ab = &a * &b;
        prop_assert_eq!(
            ab.conjugate_quaternion(),
            b.conjugate_quaternion() * a.conjugate_quaternion(),
            "first kind: (αβ)‾ = β̄ᾱ"
        );
        prop_assert_eq!(
            ab.conjugate_dual(),
            a.conjugate_dual() * b.conjugate_dual(),
            "second kind: (αβ)^ = α̂β̂"
        );
        prop_assert_eq!(
            ab.conjugate_combined(),
            b.conjugate_combined() * a.conjugate_combined(),
            "third kind: (αβ)~ = β̃α̃"
        );
        prop_assert_eq!(
            a.conjugate_combined(),
            a.conjugate_quaternion().conjugate_dual(),
            "third kind = first kind of second kind"
        );
        for (kind, twice) in [
            ("first", a.conjugate_quaternion().conjugate_quaternion()),
            ("second", a.conjugate_dual().conjugate_dual()),
            ("third", a.conjugate_combined().conjugate_combined()),
        ] {
            prop_assert_eq!(&twice, &a, "the {} conjugate is an involution", kind);
        }
    }

    #[test]
    fn dual_quaternion_norm_is_multiplicative(
        a in dual_quaternion_q3(),
        b in dual_quaternion_q3(),
    ) {
        prop_assert_eq!((&a * &b).norm(), a.norm() * b.norm(), "N(αβ) = N(α)N(β)");
        prop_assert_eq!(&a * &a.conjugate_quaternion(), dual_scalar(&a.norm()), "N(α) = αᾱ");
        prop_assert_eq!(a.norm() == Dual::one(), a.is_unit(), "is_unit ⇔ N(α) = 1");
    }

    #[test]
    fn dual_quaternion_inverse(a in dual_quaternion_q3(), b in dual_quaternion_q3()) {
        if a.real.is_zero() {
            prop_assert!(
                matches!(a.try_inverse(), Err(Error::NotInvertible { .. })),
                "{:?} must not be invertible",
                a
            );
            return Ok(());
        }
        let inv = ok(a.try_inverse(), "α⁻¹")?;
        prop_assert_eq!(&a * &inv, DualQuaternion::identity(), "α α⁻¹ = 1");
        prop_assert_eq!(&inv * &a, DualQuaternion::identity(), "α⁻¹ α = 1");
        if !b.real.is_zero() {
            let ab_inv = ok((&a * &b).try_inverse(), "(αβ)⁻¹")?;
            let b_inv = ok(b.try_inverse(), "β⁻¹")?;
            prop_assert_eq!(ab_inv, b_inv * inv, "(αβ)⁻¹ = β⁻¹α⁻¹");
        }
    }

    #[test]
    fn dual_quaternion_with_zero_real_part_has_no_inverse(a in dual_quaternion_q3()) {
        let zero_real = DualQuaternion::from_dual(a.dual.clone());
        prop_assert!(
            matches!(zero_real.try_inverse(), Err(Error::NotInvertible { .. })),
            "{:?}",
            zero_real
        );
    }
}

// ---------------------------------------------------------------- rigid motions

fn build_q3(m: &Motion) -> Result<DualQuaternion<Q3>, TestCaseError> {
    ok(m.build::<Q3>(), "building the exact motion")
}

fn squared_distance(p: &Vector3<Q3>, q: &Vector3<Q3>) -> Q3 {
    p.iter()
        .zip(q)
        .map(|(a, b)| {
            let d = a.clone() - b;
            d.clone() * &d
        })
        .fold(Q3::zero(), |acc, x| acc + &x)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn built_motions_are_units(m in motion(), n in motion()) {
        let (a, b) = (build_q3(&m)?, build_q3(&n)?);
        prop_assert!(a.is_unit(), "{:?} built {:?}", m, a);
        prop_assert!((&b * &a).is_unit(), "a product of motions is a motion");
        prop_assert_eq!(a.norm(), Dual::one());
        // the inverse of a unit is its first-kind conjugate
        prop_assert_eq!(ok(a.try_inverse(), "α⁻¹")?, a.conjugate_quaternion());
        // a unit real part with a dual part not orthogonal to it is not a unit
        let skewed = DualQuaternion::new(a.real.clone(), &a.dual + &a.real);
        prop_assert!(!skewed.is_unit(), "r·d ≠ 0 yet {:?} counts as a unit", skewed);
        // a doubled motion is not a unit, and cannot move points
        let doubled = a.scale(&Q3::from(2));
        prop_assert!(!doubled.is_unit());
        let origin = [Q3::zero(), Q3::zero(), Q3::zero()];
        prop_assert!(
            matches!(transform_point(&doubled, origin), Err(Error::NotUnit { .. })),
            "transform_point must refuse the non-unit {:?}",
            doubled
        );
    }

    #[test]
    fn motions_preserve_distances_exactly(m in motion(), p in point_q3(), q in point_q3()) {
        let a = build_q3(&m)?;
        let tp = ok(transform_point(&a, p.clone()), "T(p)")?;
        let tq = ok(transform_point(&a, q.clone()), "T(q)")?;
        prop_assert_eq!(
            squared_distance(&tp, &tq),
            squared_distance(&p, &q),
            "|T(p) − T(q)|² = |p − q|²"
        );
        // the moved point is a point again: α ξ α̃ = 1 + ε(x'i + y'j + z'k)
        let moved = transform(&a, &point(p.clone()));
        prop_assert!(is_point(&moved), "α ξ α̃ = {:?} is not a point", moved);
        // and the inverse motion takes it back
        let back = ok(transform_point(&a.conjugate_quaternion(), tp), "T⁻¹(T(p))")?;
        prop_assert_eq!(back, p, "T⁻¹(T(p)) = p");
    }

    #[test]
    fn composition_is_applying_one_after_another(m in motion(), n in motion(), p in point_q3()) {
        let (a, b) = (build_q3(&m)?, build_q3(&n)?);
        let ba = &b * &a;
        prop_assert_eq!(&first_then(&a, &b), &ba, "first_then(a, b) = b·a");
        let once = ok(transform_point(&ba, p.clone()), "(b·a)(p)")?;
        let twice = ok(transform_point(&b, ok(transform_point(&a, p), "a(p)")?), "b(a(p))")?;
        prop_assert_eq!(once, twice, "(b·a)(p) = b(a(p))");
    }

    #[test]
    fn f64_motion_agrees_with_exact(m in motion(), p in point_q3()) {
        let exact = build_q3(&m)?;
        let float = ok(m.build::<f64>(), "building the f64 motion")?;
        let motion_report = cross_check(&exact, &float);
        prop_assert!(motion_report.agrees_within(1e-9), "motion: {}", motion_report);
        let p_f64 = p.each_ref().map(ToF64::to_f64);
        let exact_image = ok(transform_point(&exact, p), "exact T(p)")?;
        let float_image = ok(transform_point(&float, p_f64), "f64 T(p)")?;
        let report = cross_check(&exact_image, &float_image);
        prop_assert!(report.agrees_within(1e-9), "point: {}", report);
    }
}

// ---------------------------------------------------------------- what the motions are

fn add(p: &Vector3<Q3>, q: &Vector3<Q3>) -> Vector3<Q3> {
    [0, 1, 2].map(|i| p[i].clone() + &q[i])
}

fn scale(p: &Vector3<Q3>, t: &Q3) -> Vector3<Q3> {
    p.each_ref().map(|c| c.clone() * t)
}

fn cross(p: &Vector3<Q3>, q: &Vector3<Q3>) -> Vector3<Q3> {
    let m = |i: usize, j: usize| p[i].clone() * &q[j] - &(p[j].clone() * &q[i]);
    [m(1, 2), m(2, 0), m(0, 1)]
}

/// "Rotate, then translate": the motion moves `p` to its rotated image plus the translation.
fn rotate_then_translate_law(m: &Motion, p: &Vector3<Q3>) -> Outcome {
    let rotations_only = Motion {
        translation: m.translation.clone().map(|_| Rational::zero()),
        ..m.clone()
    };
    let r = build_q3(&rotations_only)?;
    let v = m.translation.each_ref().map(|c| Q3::from(c.clone()));
    let rotated = ok(transform_point(&r, p.clone()), "r(p)")?;
    let moved = ok(transform_point(&build_q3(m)?, p.clone()), "m(p)")?;
    prop_assert_eq!(moved, add(&rotated, &v), "(α_t α_r)(p) = r(p) + v");
    Ok(())
}

/// A rotation is cos(φ/2) + sin(φ/2)·(unit axis), fixes every point of its axis, and six turns by
/// kπ/3 make (−1)^k.
fn rotation_axis_law(spec: &RotationSpec, lambda: &Q3) -> Outcome {
    let alpha = ok(spec.build::<Q3>(), "building the rotation")?;
    prop_assert!(alpha.is_unit());
    let cos_pi_sixths = |k: i64| ok(Q3::try_cos_sin_pi(k, 6), "cos(kπ/6)").map(|(c, _)| c);
    let (axis, through, cos_half) = match spec {
        RotationSpec::HalfAngleTangent { t, axis } => {
            let t = Q3::from(t.clone());
            let t2 = t.clone() * &t;
            let c = ok((Q3::one() - &t2).try_div(&(Q3::one() + &t2)), "c")?;
            (axis, None, c)
        }
        RotationSpec::PiThirds { k, axis } => (axis, None, cos_pi_sixths(*k)?),
        RotationSpec::PiThirdsAbout { k, axis, through } => {
            (axis, Some(through), cos_pi_sixths(*k)?)
        }
    };
    let u = ok(axis.vector::<Q3>(), "axis")?;
    let zero = || [Q3::zero(), Q3::zero(), Q3::zero()];
    // scalar part cos(φ/2), vector part along the axis
    prop_assert_eq!(&alpha.real.w, &cos_half, "the scalar part is cos(φ/2)");
    prop_assert_eq!(
        cross(&alpha.real.vector(), &u),
        zero(),
        "the vector part is along the axis"
    );
    // every point of the axis stays where it is
    let base = through.map_or_else(zero, |p| p.each_ref().map(|c| Q3::from(c.clone())));
    let on_axis = add(&base, &scale(&u, lambda));
    let image = ok(transform_point(&alpha, on_axis.clone()), "α(p)")?;
    prop_assert_eq!(image, on_axis, "points of the axis are fixed");
    // six turns by kπ/3 are k full turns: (−1)^k as a dual quaternion
    if let RotationSpec::PiThirds { k, .. } | RotationSpec::PiThirdsAbout { k, .. } = spec {
        let sixth = (0..6).fold(DualQuaternion::identity(), |acc, _| &acc * &alpha);
        let sign = if k % 2 == 0 {
            DualQuaternion::identity()
        } else {
            -DualQuaternion::identity()
        };
        prop_assert_eq!(sixth, sign, "(rotation by kπ/3)⁶ = (−1)^k");
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn translation_adds_its_vector(v in point_q3(), p in point_q3()) {
        let t = translation(v.clone());
        prop_assert!(t.is_unit());
        let moved = ok(transform_point(&t, p.clone()), "t(p)")?;
        prop_assert_eq!(moved, add(&p, &v), "t(p) = p + v");
    }

    #[test]
    fn a_motion_rotates_then_translates(m in motion(), p in point_q3()) {
        rotate_then_translate_law(&m, &p)?;
    }

    #[test]
    fn a_rotation_fixes_its_axis(spec in rotation_spec(), lambda in q3()) {
        rotation_axis_law(&spec, &lambda)?;
    }

    #[test]
    fn rotations_follow_the_right_hand_rule(k in -6i64..=6, n in 1i64..=3, flip in any::<bool>()) {
        // by kπ/3 about +z (or by −kπ/3 about −z),
        // (1, 0, 0) goes to (cos kπ/3, sin kπ/3, 0)
        let axis = [0, 0, if flip { -n } else { n }].map(Q3::from);
        let angle = ok(Angle::pi_fraction(if flip { -k } else { k }, 3), "angle")?;
        let alpha = ok(rotation(axis, angle), "rotation")?;
        let (c, s) = ok(Q3::try_cos_sin_pi(k, 3), "cos, sin")?;
        let e1 = [Q3::from(1), Q3::zero(), Q3::zero()];
        let image = ok(transform_point(&alpha, e1), "α(e₁)")?;
        prop_assert_eq!(image, [c, s, Q3::zero()]);
    }
}

/// A chain of motions over `Real` composed by value (each product written into the running
/// composite's memory; the translations in ℚ, the rotations in ℚ(√3), the last ones in ℚ(√2),
/// where the composite's field has degree 4 and the product by reference is the fallback) is
/// the chain composed by reference, on either side.
#[test]
fn real_chains_by_value_are_the_chains_by_reference() {
    use exactdq::Real;
    let q = |n: i64, d: i64| Real::from_rational(&exactdq::rational(n, d));
    let mut motions = Vec::new();
    for k in 0..40i64 {
        let axis = [q(1, 3), q(-2, 3), q(2, 3)];
        // ℚ(√3) for the first 35 rotations, then ℚ(√2) joins (a field of degree 4)
        let angle = match k % 3 {
            _ if k >= 35 => Angle::frac_pi::<1, 2>(),
            0 => Angle::frac_pi::<1, 3>(),
            1 => Angle::frac_pi::<2, 3>(),
            _ => Angle::frac_pi::<1, 1>(),
        };
        motions.push(rotation(axis, angle).expect("a unit axis"));
        motions.push(translation([q(k, 1), q(-1, 2), q(3, 1 + k)]));
    }
    let (mut left, mut right) = (DualQuaternion::identity(), DualQuaternion::identity());
    let (mut left_ref, mut right_ref) = (DualQuaternion::identity(), DualQuaternion::identity());
    for d in &motions {
        left = d * left;
        left_ref = d * &left_ref;
        right *= d;
        right_ref = &right_ref * d;
    }
    assert_eq!(left, left_ref);
    assert_eq!(right, right_ref);
    assert_eq!(left.coefficients(), left_ref.coefficients());
}

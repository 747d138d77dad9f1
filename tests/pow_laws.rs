//! The laws of `pow` over random exact units, exactly (`==`): qᵃ·qᵇ = qᵃ⁺ᵇ and (q^(1/n))ⁿ = q
//! for rotations by rational multiples of π (θ ∈ [0, 4π), so real parts of both signs) about
//! integer axes, followed by integer translations; the power of q itself, never of −q; `pow`
//! of numbers (a real power, or a typed error); and wide angles (`10^20*pi/3`) reduced modulo
//! 4π where an angle must fit in 64 bits.

use exactdq::geometry::{Angle, first_then, pow_int, pow_rational, rotation, translation};
use exactdq::language::{
    ErrorKind, EvalOptions, LangError, LanguageLimits, Value, evaluate, parse_file,
};
use exactdq::{DualQuaternion, Error, Rational, Real, ToF64, rational};
use proptest::prelude::*;
use proptest::test_runner::Config;

/// Axes with rational and irrational lengths (|(1, 1, 0)| = √2, |(1, 1, 1)| = √3).
const AXES: &[[i64; 3]] = &[
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, -1],
    [1, 2, 2],
    [2, -3, 6],
    [1, 1, 0],
    [1, 1, 1],
];

fn r(n: i64) -> Real {
    Real::from(n)
}

/// The screw: the rotation by p·π/q about `axis`, then the translation by `v`.
fn motion(axis: [i64; 3], p: i64, q: i64, v: [i64; 3]) -> DualQuaternion<Real> {
    let rot = rotation(axis.map(r), Angle::pi_fraction(p, q).expect("q > 0")).expect("axis ≠ 0");
    first_then(&rot, &translation(v.map(r)))
}

/// A random exact unit: θ = p·π/q ∈ [0, 4π) with q ∈ {1, 2, 3, 4, 6} (small fields, so the
/// debug build runs the cases in seconds), about one of [`AXES`], then a translation.
fn unit() -> impl Strategy<Value = (String, DualQuaternion<Real>)> {
    (
        0..AXES.len(),
        prop::sample::select(vec![1i64, 2, 3, 4, 6]),
        0i64..24,
        prop::array::uniform3(-2i64..=2),
    )
        .prop_map(|(a, q, p, v)| {
            let p = p % (4 * q);
            let text = format!("rotation {p}π/{q} about {:?}, then by {v:?}", AXES[a]);
            (text, motion(AXES[a], p, q, v))
        })
}

/// A rational with a small denominator (1, 2 or 3), positive, negative or zero.
fn exponent() -> impl Strategy<Value = Rational> {
    (-6i64..=6, 1i64..=3).prop_map(|(n, d)| rational(n, d))
}

/// Whether `q`'s real part is −1: a full turn about an axis `q` does not determine, whose
/// fractional powers are refused (any axis would do).
fn full_turn(q: &DualQuaternion<Real>) -> bool {
    q.real == -exactdq::Quaternion::<Real>::one()
}

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config(64))]

    /// qᵃ · qᵇ = qᵃ⁺ᵇ: every power is of the same logarithm of q.
    #[test]
    fn powers_add_their_exponents((text, q) in unit(), a in exponent(), b in exponent()) {
        if full_turn(&q) && !(a.is_integer() && b.is_integer()) {
            let e = pow_rational(&q, &rational(1, 2)).expect_err("a full turn's square root");
            prop_assert!(matches!(e.root(), Error::NoExactPower { .. }), "{text}: {e}");
            return Ok(());
        }
        let pa = pow_rational(&q, &a).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        let pb = pow_rational(&q, &b).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        let sum = pow_rational(&q, &(&a + &b)).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        prop_assert_eq!(&pa * &pb, sum, "{}: a = {}, b = {}", text, a, b);
    }

    /// (q^(1/n))ⁿ = q, q itself and not −q (the same motion), and q¹ = q.
    #[test]
    fn an_nth_root_raised_to_n_is_q((text, q) in unit(), n in 1i64..=4) {
        prop_assert_eq!(pow_rational(&q, &rational(1, 1)).map_err(|e| TestCaseError::fail(e.to_string()))?, q.clone());
        if full_turn(&q) && n > 1 {
            return Ok(());
        }
        let root = pow_rational(&q, &rational(1, n)).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        prop_assert_eq!(pow_int(&root, n).map_err(|e| TestCaseError::fail(e.to_string()))?, q, "{}: n = {}", text, n);
    }

    /// For an integer exponent the rational power is the integer power (the same sign).
    #[test]
    fn integer_exponents_agree_with_pow_int((text, q) in unit(), n in -5i64..=5) {
        let exact = pow_rational(&q, &rational(n, 1)).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        prop_assert_eq!(exact, pow_int(&q, n).map_err(|e| TestCaseError::fail(e.to_string()))?, "{}: n = {}", text, n);
    }
}

/// `print src` evaluated exactly at the default limits: the printed value.
fn eval(src: &str) -> Result<Value<Real>, LangError> {
    let text = format!("print {src}\n");
    let limits = LanguageLimits::default();
    let program = parse_file(&text, &limits)?;
    let run = evaluate::<Real>(&text, &program, &EvalOptions::default())?;
    Ok(Value::clone(&run.entries.last().expect("one print").value))
}

/// `print src` in the `f64` run: it must not fail where the exact run succeeds.
fn eval_f64(src: &str) -> Result<Value<f64>, LangError> {
    let text = format!("print {src}\n");
    let limits = LanguageLimits::default();
    let program = parse_file(&text, &limits)?;
    let run = evaluate::<f64>(&text, &program, &EvalOptions::default())?;
    Ok(Value::clone(&run.entries.last().expect("one print").value))
}

/// Whether `a - b` evaluates to zero (every coefficient), exactly.
fn same(a: &str, b: &str) -> bool {
    let d = eval(&format!("({a}) - ({b})")).unwrap_or_else(|e| panic!("{a} - {b}: {e}"));
    d.to_dual_quaternion()
        .is_some_and(|q| q.coefficient_refs().iter().all(|c| **c == Real::from(0)))
}

#[test]
fn the_square_root_of_a_rotation_past_pi_squares_to_it() {
    // the reproducer: the real part of q is −√2/2
    let q = "rotation((1,0,0), 3*pi/2)";
    assert!(same(&format!("pow({q}, 1/2)^2"), q));
    assert!(same(&format!("pow({q}, 1/2)"), "rotation((1,0,0), 3*pi/4)"));
    assert!(same(&format!("pow({q}, 1/3)^3"), q));
    assert!(same(&format!("pow({q}, 2/3)*pow({q}, 1/3)"), q));
    // −q, the same motion, has its own root
    assert!(same(&format!("pow(-{q}, 1/2)^2"), &format!("-{q}")));
    // a screw with a translation, at an angle in (2π, 4π)
    let s = "screw((1,2,2), 7*pi/3, 2, (0,1,0))";
    assert!(same(&format!("pow({s}, 1/2)^2"), s));
    assert!(same(&format!("pow({s}, -1/2)^2*{s}"), "1"));
    // the f64 run gives the power of q itself too (the cross-check compares them)
    let exact = eval(&format!("pow({q}, 1/2)")).expect("exact");
    let approx = eval_f64(&format!("pow({q}, 1/2)")).expect("f64");
    let (e, a) = (
        exact.to_dual_quaternion().expect("a motion"),
        approx.to_dual_quaternion().expect("a motion"),
    );
    for (x, y) in e.coefficient_refs().iter().zip(a.coefficient_refs()) {
        assert!((x.to_f64() - y).abs() < 1e-12, "{e:?} vs {a:?}");
    }
}

#[test]
fn a_full_turn_has_no_one_fractional_power() {
    let e = eval("pow(rotation((0,0,1), 2*pi), 1/2)").expect_err("no one square root");
    assert_eq!(e.kind, ErrorKind::Math, "{e}");
    assert!(e.message.contains("full turn"), "{e}");
    // integer powers are fine: (−1)³ = −1
    assert!(same("pow(rotation((0,0,1), 2*pi), 3)", "-1"));
}

#[test]
fn fractional_powers_of_numbers_are_real_or_a_typed_error() {
    for (src, want) in [
        ("pow(-1, 1/2)", "not real"),
        ("pow(-4, 3/2)", "not real"),
        ("pow(-2, 1/4)", "not real"),
        ("pow(0, -1/2)", "divides by zero"),
        ("pow(2, 1/3)", "not exact"),
    ] {
        let e = eval(src).expect_err(src);
        assert_eq!(e.kind, ErrorKind::Math, "{src}: {e}");
        assert!(e.message.contains(want), "{src}: {e}");
        assert_eq!((e.span.start, e.span.end), (6, 6 + src.len()), "{src}: {e}");
    }
    for (src, want) in [
        ("pow(1, 1/2)", "1"),
        ("pow(4, 1/2)", "2"),
        ("pow(4, 3/2)", "8"),
        ("pow(4, -1/2)", "1/2"),
        ("pow(-8, 1/3)", "-2"),
        ("pow(-8, 2/3)", "4"),
        ("pow(-1, 1/3)", "-1"),
        ("pow(27/8, 2/3)", "9/4"),
        ("pow(0, 1/2)", "0"),
        ("pow(2, 1/2)", "sqrt(2)"),
        ("pow(2, 3/2)", "2*sqrt(2)"),
        ("pow(3 + 2*sqrt(2), 1/2)", "1 + sqrt(2)"),
    ] {
        assert!(same(src, want), "{src} is not {want}: {:?}", eval(src));
        // the f64 run takes the same branch
        assert!(eval_f64(src).is_ok(), "{src}");
    }
}

proptest! {
    #![proptest_config(config(48))]

    /// pow(x, a)·pow(x, b) = pow(x, a + b) for positive rationals that are squares or cubes, and
    /// exponents with denominators 1, 2, 3 (each power exact).
    #[test]
    fn powers_of_numbers_add_their_exponents(base in 1i64..=4, k in 1u32..=2, a in exponent(), b in exponent()) {
        // base^6 has an exact square and cube root
        let x = base.pow(6 * k);
        let lhs = format!("pow({x}, {a})*pow({x}, {b})");
        let rhs = format!("pow({x}, {})", &a + &b);
        prop_assert!(same(&lhs, &rhs), "{} ≠ {}", lhs, rhs);
    }
}

#[test]
fn wide_angles_reduce_modulo_four_pi() {
    // 10²⁰ = 12·k + 4, so 10²⁰π/3 = 4π·k' + 4π/3
    assert!(same("sin(10^20*pi/3)", "sin(4*pi/3)"));
    assert!(same("cos(10^20*pi/3)", "-1/2"));
    assert!(same("cos(-10^20*pi/3)", "-1/2"));
    assert!(same("sin(2^70*pi)", "0"));
    assert!(same("cos((2^70+1)*pi)", "-1"));
    assert!(same("tan(10^20*pi/3)", "sqrt(3)"));
    // the rotation: the same dual quaternion as by 4π/3 (the half-angle moves by 2πk)
    assert!(same(
        "rotation((1,0,0), 10^20*pi/3)",
        "rotation((1,0,0), 4*pi/3)"
    ));
    assert!(same(
        "rotation((0,1,0), (10^20+1)*pi/3)",
        "rotation((0,1,0), 5*pi/3)"
    ));
    assert!(same(
        "screw((0,0,1), 10^20*pi/3, 1, (0,0,0))",
        "screw((0,0,1), 4*pi/3, 1, (0,0,0))"
    ));
    // a denominator past 64 bits does not reduce: a clear limit error with a caret
    for src in [
        "cos(pi/2^70)",
        "rotation((1,0,0), pi/(2^64+1))",
        "sin(10^20*pi/(10^20+1))",
    ] {
        let e = eval(src).expect_err(src);
        assert_eq!(e.kind, ErrorKind::Limit, "{src}: {e}");
        assert!(e.message.contains("denominator past 64 bits"), "{src}: {e}");
    }
}

//! The benchmark workloads (`tests/fixtures/workloads/`) computed on ℚ(√3) equal the
//! answers the reference routes agreed on, exactly; the same algorithm on `f64` agrees with the
//! exact result converted to `f64` up to rounding.

#[path = "support/workload.rs"]
pub(crate) mod workload;

use exactdq::{DualQuaternion, Q3, ToF64};
use std::time::Instant;
use workload::{Expected, Json, Motion};

/// Composes the chain on ℚ(√3), moves the point and compares both with the expected answer, `==`
/// coefficient by coefficient.
fn check_exact(name: &str) -> (DualQuaternion<Q3>, [Q3; 3]) {
    let w = workload::load(name).unwrap_or_else(|e| panic!("{e}"));
    let expected = workload::load_expected(name).unwrap_or_else(|e| panic!("{e}"));
    let start = Instant::now();
    let (m, p) = workload::run::<Q3>(&w).unwrap_or_else(|e| panic!("{e}"));
    eprintln!(
        "{name}: composed and applied on Q3 in {:?}",
        start.elapsed()
    );
    assert!(!w.motions.is_empty(), "{name}: no motions");
    let labels = ["1", "i", "j", "k", "ε", "εi", "εj", "εk"];
    for (n, (got, want)) in m.coefficients().iter().zip(&expected.composite).enumerate() {
        assert!(
            got == want,
            "{name}: composite coefficient {n} ({}) differs: got {got:?}, expected {want:?}",
            labels[n]
        );
    }
    for (n, (got, want)) in p.iter().zip(&expected.point).enumerate() {
        assert!(
            got == want,
            "{name}: point coordinate {n} differs: got {got:?}, expected {want:?}"
        );
    }
    (m, p)
}

/// Runs the chain on `f64` and returns the largest absolute difference from the exact result
/// converted to `f64`, over the composite's coefficients and the point.
fn f64_error(name: &str) -> f64 {
    let w = workload::load(name).unwrap_or_else(|e| panic!("{e}"));
    let expected = workload::load_expected(name).unwrap_or_else(|e| panic!("{e}"));
    let (m, p) = workload::run::<f64>(&w).unwrap_or_else(|e| panic!("{e}"));
    let exact = expected.composite.iter().chain(&expected.point);
    let float = m.coefficients().into_iter().chain(p);
    let error = exact
        .zip(float)
        .map(|(x, f)| {
            assert!(f.is_finite(), "{name}: f64 run gave {f}");
            (x.to_f64() - f).abs()
        })
        .fold(0.0, f64::max);
    eprintln!("{name}: f64 vs exact, max abs error {error:e}");
    error
}

#[test]
fn workload_example_is_exact() {
    let (_, p) = check_exact("example");
    // the paper's answer: (−1/3, 1/3 + √3, 4/3 − √3)
    let q = |a: i64, b: i64, s: i64| Q3::new(exactdq::rational(a, b), exactdq::rational(s, 1));
    assert_eq!(p, [q(-1, 3, 0), q(1, 3, 1), q(4, 3, -1)]);
}

#[test]
fn workload_chain_10_is_exact() {
    check_exact("chain-10");
}

#[test]
fn workload_chain_100_is_exact() {
    check_exact("chain-100");
}

/// Measured on a 2-core machine: ≈ 0.09 s in a debug build, ≈ 0.016 s optimised (it was 2.2 s in
/// debug before `normalize_many` stopped taking full big-integer gcds; if it grows past ≈ 2 s
/// again, gate it with `#[cfg_attr(debug_assertions, ignore)]`). The composite reaches ≈ 1400
/// bits and the point ≈ 2760.
#[test]
fn workload_chain_1000_is_exact() {
    let (m, p) = check_exact("chain-1000");
    let composite_bits = m.coefficients().iter().map(Q3::bits).max().unwrap_or(0);
    let point_bits = p.iter().map(Q3::bits).max().unwrap_or(0);
    eprintln!("chain-1000: bits reached: composite {composite_bits}, point {point_bits}");
    // the reference routes report 1396 / 2760 bits for the reduced numerators (≈ linear in N)
    assert!((1300..1500).contains(&composite_bits), "{composite_bits}");
    assert!((2600..2900).contains(&point_bits), "{point_bits}");
}

#[test]
fn workloads_in_f64_agree_with_exact() {
    assert!(f64_error("example") < 1e-14);
    assert!(f64_error("chain-10") < 1e-13);
    // measured: 5e-16, 2.7e-15, 2.1e-14, 3.2e-13 (the coordinates are of size ≈ 10)
    assert!(f64_error("chain-100") < 1e-12);
    assert!(f64_error("chain-1000") < 1e-11);
}

#[test]
fn workload_loader_reads_the_files() {
    let w = workload::load("example").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(w.name, "example");
    assert_eq!(w.point, [4, 2, 2].map(|n| exactdq::rational(n, 1)));
    assert_eq!(
        w.motions,
        vec![
            Motion::Rotation {
                angle: (1, 3),
                axis: [1, 2, 2].map(|n| exactdq::rational(n, 3)),
            },
            Motion::Translation([-3, -2, -1].map(|n| exactdq::rational(n, 1))),
        ]
    );
    let chain = workload::load("chain-1000").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(chain.motions.len(), 1000);
    let e: Expected = workload::load_expected("chain-10").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        e.point[0].rational_part(),
        "-330294655/155600676".parse().unwrap()
    );
}

#[test]
fn workload_loader_reports_malformed_input() {
    let err = |text: &str| workload::parse_workload(text).unwrap_err();
    let ok = r#"{"format": "dq-motion-chain/1", "name": "t", "point": ["1", "2", "3"],
                 "motions": [{"kind": "rotation", "angle": "-2*pi/3", "axis": ["1", "0", "0"]},
                             {"kind": "translation", "vector": ["1/2", "0", "-7"]}]}"#;
    let w = workload::parse_workload(ok).unwrap();
    assert_eq!(
        w.motions[0],
        Motion::Rotation {
            angle: (-2, 3),
            axis: [1, 0, 0].map(|n| exactdq::rational(n, 1))
        }
    );
    for (text, needle) in [
        ("", "unexpected end of input"),
        ("{", "expected a string key"),
        ("[1, 2", "expected ',' or ']'"),
        (r#"{"format": "x"}"#, "expected \"dq-motion-chain/1\""),
        (
            r#"{"format": "dq-motion-chain/1"}"#,
            "missing field \"name\"",
        ),
        (&ok.replace("\"1/2\"", "\"1/0\""), "zero denominator"),
        (&ok.replace("\"1/2\"", "\"x\""), "motions[1].vector[0]"),
        (&ok.replace("-2*pi/3", "2pi"), "motions[0].angle"),
        (&ok.replace("-2*pi/3", "pi/0"), "zero denominator"),
        (&ok.replace("-2*pi/3", "99999999999999999999*pi"), "64 bits"),
        (&ok.replace("\"rotation\"", "\"screw\""), "motions[0].kind"),
        (
            &ok.replace("[\"1\", \"2\", \"3\"]", "[\"1\"]"),
            "expected 3 entries",
        ),
        (&ok.replace("\"t\"", "\"t\\q\""), "unknown escape"),
        (&format!("{ok} x"), "trailing characters"),
        (&"[".repeat(100), "nesting too deep"),
    ] {
        let e = err(text);
        assert!(e.contains(needle), "{text:?}: {e:?} lacks {needle:?}");
    }
    assert!(
        workload::parse_expected(r#"{"composite": [], "point": []}"#)
            .unwrap_err()
            .contains("expected 8 entries")
    );
    assert_eq!(
        Json::parse(r#"["a\u00e9\ud83d\ude00", true, null, -1.5e3]"#).unwrap(),
        Json::Array(vec![
            Json::String("aé😀".into()),
            Json::Bool(true),
            Json::Null,
            Json::Number("-1.5e3".into())
        ])
    );
    let missing = workload::load("no-such-workload").unwrap_err();
    assert!(missing.contains("no-such-workload.json"), "{missing}");
}

//! A derivation on the general scalar `Real`: two rotations from different fields — by π/4
//! about (1, 1, 1) (nested radicals √(2 + √2) and √3) and by 2π/7 about (1, 2, 2) (a number
//! field with a named generator `c`) — composed and applied to a point. Every output says what
//! `c` is; KaTeX accepts every fragment, pdflatex the document; the JSON's numbers are the exact
//! values rounded; the plain text and LaTeX are pinned by golden files.

use crate::paper::assert_golden;
use crate::validators::check::{
    fragments_of_report, json_latex_fields, katex_check_named, pdflatex_compile,
};
use crate::workloads::workload::Json;
use exactdq::check::cross_check;
use exactdq::geometry::names::{self, ALPHA, PHI, SUB_1, SUB_2, U};
use exactdq::geometry::{
    Angle, Vector3, first_then_with, point_coords_with, point_with, rotation_with, transform_with,
};
use exactdq::paper::labels;
use exactdq::render::{RenderOptions, Report, definitions_text, plain};
use exactdq::scalar::Real;
use exactdq::trace::{Derivation, Label, Names, NoTrace, Operation, Step, Trace, Value};
use exactdq::{Q3, Sqrt, ToF64, Trig, rational};
pub(crate) use json_access::{array, field, number, string};

/// The computation, once, over any scalar: X = (4, 2, 2) rotated by π/4 about (1, 1, 1), then by
/// 2π/7 about (1, 2, 2); X̃.
fn two_rotations<T: Trig + Sqrt>(trace: &mut impl Trace<T>) -> Vector3<T> {
    let q = |n: i64| T::from_rational(&rational(n, 1));
    let (u1, u2, x) = ([q(1), q(1), q(1)], [q(1), q(2), q(2)], [q(4), q(2), q(2)]);
    let (phi1, phi2) = (
        Angle::pi_fraction(1, 4).expect("π/4"),
        Angle::pi_fraction(2, 7).expect("2π/7"),
    );
    let (l_u1, l_u2) = (Label::sub(U, SUB_1), Label::sub(U, SUB_2));
    let (l_phi1, l_phi2) = (Label::sub(PHI, SUB_1), Label::sub(PHI, SUB_2));
    for (label, value) in [
        (labels::X, Value::Point(x.clone())),
        (l_u1.clone(), Value::Vector(u1.clone())),
        (l_phi1.clone(), angle(phi1)),
        (l_u2.clone(), Value::Vector(u2.clone())),
        (l_phi2.clone(), angle(phi2)),
    ] {
        trace.step(|| Step::new(label, Operation::Given, value));
    }
    let a1 = rotation_with(
        u1,
        phi1,
        &Names::new(Label::sub(ALPHA, SUB_1), [l_u1, l_phi1]),
        trace,
    )
    .expect("a rotation by π/4");
    let a2 = rotation_with(
        u2,
        phi2,
        &Names::new(Label::sub(ALPHA, SUB_2), [l_u2, l_phi2]),
        trace,
    )
    .expect("a rotation by 2π/7");
    let alpha = first_then_with(&a1, &a2, &names::FIRST_THEN, trace);
    let xi = point_with(x, &names::POINT, trace);
    let moved = transform_with(&alpha, &xi, &names::TRANSFORM, trace);
    point_coords_with(&moved, &names::READ_BACK, trace)
}

fn angle<T>(a: Angle) -> Value<T> {
    Value::Angle(a)
}

/// The derivation on `Real`, as a report with the f64 cross-check of X̃.
pub(crate) fn real_report() -> Report<Real> {
    let mut derivation = Derivation::new();
    let exact = two_rotations::<Real>(&mut derivation);
    let float = two_rotations::<f64>(&mut NoTrace);
    Report {
        title: "Two rotations from different fields".to_owned(),
        summary: "X = (4, 2, 2) rotated by π/4 about (1, 1, 1), then by 2π/7 about (1, 2, 2), \
                  exactly in a number field made at run time."
            .to_owned(),
        derivation,
        cross_check: Some((labels::X_TILDE, cross_check(&exact, &float))),
    }
}

/// Every LaTeX fragment of `report` under `opts`: the steps, the `align*` and its definitions
/// line, the report's LaTeX lines, the JSON's `latex` fields, everything the document sets.
fn fragments(report: &Report<Real>, opts: &RenderOptions) -> Vec<(String, String)> {
    let tag = |kind: &str, i: usize| format!("{kind} {i} ({opts:?})");
    let d = &report.derivation;
    let mut out = Vec::new();
    let groups = [
        ("step", d.latex_fragments_with(opts)),
        ("align*", fragments_of_report(&d.to_align(opts))),
        ("report line", fragments_of_report(&report.to_latex(opts))),
        ("JSON latex field", json_latex_fields(&report.to_json())),
        ("document fragment", report.latex_fragments(opts)),
    ];
    for (kind, group) in groups {
        assert!(!group.is_empty(), "no {kind}");
        out.extend(
            group
                .into_iter()
                .enumerate()
                .map(|(i, f)| (tag(kind, i), f)),
        );
    }
    out
}

#[test]
fn the_outputs_say_what_the_named_generator_is() {
    let report = real_report();
    let defs = report.derivation.definitions();
    assert_eq!(defs.len(), 1, "{defs:?}");
    let d = &defs[0];
    // the half-angle π/7 needs cos(π/7) and sin(π/7): ℚ(cos(π/14)), degree 6
    let value = d.value.as_ref().expect("a closed form");
    assert_eq!(plain(value), "c = cos(pi/14)");
    assert_eq!(plain(&d.equation), "64*c^6 - 112*c^4 + 56*c^2 - 7 = 0");
    assert_eq!(d.approximation, (std::f64::consts::PI / 14.0).cos());
    let where_text = "where c = cos(π/14), 64 c⁶ − 112 c⁴ + 56 c² − 7 = 0";
    assert_eq!(definitions_text(&defs).as_deref(), Some(where_text));
    let opts = RenderOptions::default();
    let where_latex = r"where $c = \cos\frac{\pi}{14}$, $64 c^6 - 112 c^4 + 56 c^2 - 7 = 0$.";
    // the text and the align* end with it; the document says it after the steps and the result
    assert!(
        report
            .derivation
            .to_text(&opts)
            .ends_with(&format!("{where_text}\n"))
    );
    assert!(report.to_text(&opts).contains(&format!("{where_text}\n")));
    assert!(
        report
            .derivation
            .to_align(&opts)
            .ends_with(&format!("\\end{{align*}}\n{where_latex}\n"))
    );
    let doc = report.to_document(&opts);
    assert_eq!(doc.matches(where_latex).count(), 2, "{doc}");
    // the rotation by π/4 alone is in radicals: no generator
    let mut first = Derivation::new();
    for step in &report.derivation.steps()[..7] {
        first.push(step.clone());
    }
    assert!(first.definitions().is_empty());
    assert!(!first.to_text(&opts).contains("where"));
    // nor does a derivation over ℚ(√3) have any
    let paper = exactdq::paper::example_1_derivation::<Q3>().expect("Example 1");
    assert!(paper.definitions().is_empty());
    assert!(!paper.to_align(&opts).contains("where"));
}

#[test]
fn katex_accepts_every_fragment_and_pdflatex_the_document() {
    let report = real_report();
    let narrow = RenderOptions {
        width: 40.0,
        ..RenderOptions::default()
    };
    let mut all = Vec::new();
    for opts in [RenderOptions::default(), narrow] {
        all.extend(fragments(&report, &opts));
    }
    katex_check_named(&all);
    // no errors and no overfull boxes: the long values break across rows
    pdflatex_compile(&report.to_document(&RenderOptions::default()));
}

#[test]
fn the_json_parses_and_its_numbers_are_the_exact_values_rounded() {
    let report = real_report();
    let doc = Json::parse(&report.to_json()).unwrap_or_else(|e| panic!("{e}"));
    let steps = report.derivation.steps();
    let json_steps = array(field(&doc, "steps"));
    assert_eq!(json_steps.len(), steps.len());
    for (step, j) in steps.iter().zip(json_steps) {
        let exact = array(field(j, "exact"));
        let float: Vec<f64> = array(field(j, "f64")).iter().map(number).collect();
        match &*step.value {
            Value::Angle(a) => {
                assert_eq!(exact.len(), 1);
                assert_eq!(
                    float,
                    [a.numer() as f64 / a.denom() as f64 * std::f64::consts::PI]
                );
            }
            v => {
                let coefficients = v.coefficients();
                assert_eq!(exact.len(), coefficients.len(), "{}", step.label.id());
                for ((c, e), f) in coefficients.iter().zip(exact).zip(&float) {
                    // the exact string is the value's plain form, the number its rounding
                    assert_eq!(string(e), plain(*c), "{}", step.label.id());
                    assert_eq!(*f, c.to_f64(), "{}: {}", step.label.id(), string(e));
                }
            }
        }
    }
    let defs = array(field(&doc, "definitions"));
    let want = report.derivation.definitions();
    assert_eq!(defs.len(), want.len());
    let def = &defs[0];
    assert_eq!(string(field(field(def, "symbol"), "plain")), "c");
    assert_eq!(
        string(field(field(def, "definition"), "plain")),
        "c = cos(pi/14)"
    );
    assert_eq!(
        string(field(field(def, "definition"), "latex")),
        r"c = \cos\frac{\pi}{14}"
    );
    assert_eq!(
        string(field(field(def, "equation"), "plain")),
        "64*c^6 - 112*c^4 + 56*c^2 - 7 = 0"
    );
    assert_eq!(number(field(def, "root_index")), 5.0);
    // the f64 of the generator is cos(π/14), and c's equation holds for it
    let c = number(field(def, "f64"));
    assert_eq!(c, want[0].approximation);
    assert!((c - (std::f64::consts::PI / 14.0).cos()).abs() < 1e-15);
    let p = 64.0 * c.powi(6) - 112.0 * c.powi(4) + 56.0 * c.powi(2) - 7.0;
    assert!(p.abs() < 1e-12, "{p}");
    // the moved point, exactly and in f64, agree
    let (_, check) = report.cross_check.as_ref().expect("a cross-check");
    assert!(check.max_abs_error < 1e-12, "{check:?}");
    assert_eq!(
        array(field(field(&doc, "cross_check"), "exact_rounded")).len(),
        3
    );
}

#[test]
fn the_derivation_is_pinned_as_text_and_latex() {
    let report = real_report();
    let opts = RenderOptions::default();
    assert_golden("real-two-rotations.plain.txt", &report.to_text(&opts));
    assert_golden("real-two-rotations.latex.txt", &report.to_latex(&opts));
}

/// Accessors for the parsed JSON of a derivation (shared with the other derivation tests).
pub(crate) mod json_access {
    use crate::workloads::workload::Json;

    /// The value under `key` of a JSON object.
    pub(crate) fn field<'j>(j: &'j Json, key: &str) -> &'j Json {
        let Json::Object(pairs) = j else {
            panic!("not an object: {j:?}")
        };
        pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v)
            .unwrap_or_else(|| panic!("no {key:?} in {j:?}"))
    }

    pub(crate) fn number(j: &Json) -> f64 {
        match j {
            Json::Number(n) => n.parse().unwrap_or_else(|e| panic!("{n}: {e}")),
            other => panic!("not a number: {other:?}"),
        }
    }

    pub(crate) fn string(j: &Json) -> &str {
        match j {
            Json::String(s) => s,
            other => panic!("not a string: {other:?}"),
        }
    }

    pub(crate) fn array(j: &Json) -> &[Json] {
        match j {
            Json::Array(items) => items,
            other => panic!("not an array: {other:?}"),
        }
    }
}

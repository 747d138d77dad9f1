//! Every JSON output, read back with `serde_json` into the library's typed schema
//! (`exactdq::render::json`), as a program that uses the crate would: the paper's report and
//! `Derivation::to_json`, and `paper --json`, `run`, `eval`, `verify` and `transform` with
//! `--format json`
//! through the real binary. Each must parse, hold the values the other outputs show, and
//! write back to the very same text.

use std::fmt::Debug;

use exactdq::Q3;
use exactdq::paper::{TITLE, example_1_derivation, example_1_report};
use exactdq::render::json::{Document, Run, RunValue, Step, ValueBody, Verdict};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::verify::exactdq_with_input;

const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper-example-1.tex");

/// The paper's final point X̃, as every output writes it.
const X_TILDE: [&str; 3] = ["-1/3", "1/3 + sqrt(3)", "4/3 - sqrt(3)"];

/// `text` read into `T`, after checking that writing it again gives the same text and that
/// reading that gives the same value.
fn read_back<T: Serialize + DeserializeOwned + PartialEq + Debug>(text: &str) -> T {
    let value: T = serde_json::from_str(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let again = serde_json::to_string_pretty(&value).unwrap() + "\n";
    assert_eq!(again, text, "written back, the JSON differs");
    let value_again: T = serde_json::from_str(&again).unwrap();
    assert_eq!(value_again, value);
    value
}

/// The binary's output for `args` (with `stdin`), which must exit with `code`.
fn run_binary(args: &[&str], stdin: &str, code: i32) -> String {
    let (status, out, err) = exactdq_with_input(args, stdin);
    assert_eq!((status, err.as_str()), (code, ""), "{args:?}\n{out}");
    out
}

fn exact(v: &RunValue) -> &[String] {
    match &v.value.body {
        ValueBody::Coefficients {
            exact: Some(exact), ..
        } => exact,
        other => panic!("no exact coefficients: {other:?}"),
    }
}

fn value<'r>(run: &'r Run, name: &str) -> &'r RunValue {
    run.values
        .iter()
        .find(|v| v.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no value {name}"))
}

/// Each step's inputs are earlier steps, named as those steps are.
fn inputs_name_earlier_steps(steps: &[Step]) {
    for (i, s) in steps.iter().enumerate() {
        assert_eq!(s.index, i);
        assert_eq!(s.inputs.len(), s.input_steps.len(), "{}", s.name);
        assert_eq!(s.exact.len(), s.float.len(), "{}", s.name);
        for (input, holder) in s.inputs.iter().zip(&s.input_steps) {
            if let Some(h) = holder {
                assert!(*h < i, "{}: input {input} from a later step", s.name);
                assert_eq!(&steps[*h].name, input, "{}", s.name);
            }
        }
    }
}

#[test]
fn the_paper_commands_json_is_verifys_and_reads_back_into_a_run() {
    // `exactdq --json` is `verify` of the embedded Example 1 file with the derivation and the
    // f64 check
    let out = run_binary(&["--json"], "", 0);
    let verify = [
        "verify",
        EXAMPLE,
        "--steps",
        "--check-f64",
        "--format",
        "json",
    ];
    assert_eq!(out, run_binary(&verify, "", 0));
    let run: Run = read_back(&out);
    assert_eq!(run.claims.len(), 18);
    let holds = run.claims.iter().filter(|c| c.verdict == Verdict::Holds);
    assert_eq!(holds.count(), 17);
    assert_eq!(exact(value(&run, r"\tilde{X}")), X_TILDE);
    assert!(run.steps.as_ref().is_some_and(|s| !s.is_empty()));
    let check = run.f64_check.expect("the f64 check");
    assert!(check.failure.is_none());
    assert!(check.max_error.is_some_and(|e| e > 0.0 && e < 1e-14));
}

#[test]
fn the_papers_report_json_reads_back_into_a_document() {
    let out = example_1_report().unwrap().to_json();
    let doc: Document = read_back(&out);
    assert_eq!(
        (doc.format.as_str(), doc.version),
        ("exactdq-derivation", 1)
    );
    assert_eq!(doc.title.as_deref(), Some(TITLE));
    assert!(doc.summary.as_deref().is_some_and(|s| s.contains("ℚ(√3)")));
    // the typed document is the library's own, field for field
    assert_eq!(doc, example_1_report().unwrap().json_document());
    inputs_name_earlier_steps(&doc.steps);
    let last = doc.steps.last().unwrap();
    assert_eq!(
        (last.name.as_str(), last.kind.as_str()),
        ("X_tilde", "point")
    );
    assert_eq!(last.exact, X_TILDE);
    assert_eq!(last.symbol.latex, r"\tilde{X}");
    let tilde = doc.steps.iter().find(|s| s.name == "alpha_tilde").unwrap();
    assert_eq!(tilde.inputs, ["alpha_r_bar", "alpha_t_hat"]);
    assert!(tilde.rule.as_ref().is_some_and(|r| r.plain.contains('*')));
    assert!(doc.definitions.is_empty());
    let check = doc.cross_check.clone().flatten().unwrap();
    assert_eq!(check.name, last.name);
    assert_eq!(check.exact_rounded, last.float);
    assert_eq!(check.f64_run.len(), 3);
    assert!(check.max_abs_error > 0.0 && check.max_abs_error < 1e-15);
    assert!(check.worst_index < 3);
}

#[test]
fn a_derivations_json_has_no_report_keys() {
    let d = example_1_derivation::<Q3>().unwrap();
    let json = d.to_json();
    let doc: Document = read_back(&json);
    assert_eq!(
        (doc.title, doc.summary, doc.cross_check),
        (None, None, None)
    );
    assert!(!json.contains("cross_check") && !json.contains("title"));
    assert_eq!(doc.steps, example_1_report().unwrap().json_document().steps);
    assert_eq!(doc.steps.last().unwrap().exact, X_TILDE);
    assert_eq!(doc.steps, d.json_steps());
}

#[test]
fn run_reads_back_with_steps_definitions_and_the_f64_check() {
    let src = "let a = rotation((1, 1, 1), 2*pi/3)\nprint a^3\nclaim a^3 = -1\n\
               let c = rotation((0, 0, 1), 2*pi/7)\nlet r = sqrt(3 + cos(2*pi/7))\n";
    let plain: Run = read_back(&run_binary(&["run", "-", "--format", "json"], src, 0));
    assert_eq!(plain.values.len(), 4);
    assert_eq!(plain.values[1].name, None);
    assert_eq!(
        exact(&plain.values[1]),
        ["-1", "0", "0", "0", "0", "0", "0", "0"]
    );
    assert_eq!(plain.claims.len(), 1);
    assert_eq!(plain.claims[0].verdict, Verdict::Holds);
    assert_eq!(
        (&plain.steps, &plain.definitions, &plain.f64_check),
        (&None, &None, &None)
    );
    // the rotation in the angles it was written in (its half angle π/7)
    assert_eq!(exact(value(&plain, "c"))[0], "cos(pi/7)");
    // self-contained exact strings: a value with no form in the angles writes its field's
    // generator in closed form, no generator name
    assert_eq!(exact(value(&plain, "r"))[0], "sqrt(3 + cos(2*pi/7))");

    let full: Run = read_back(&run_binary(
        &["run", "-", "--steps", "--check-f64", "--format", "json"],
        src,
        0,
    ));
    let steps = full.steps.as_ref().unwrap();
    inputs_name_earlier_steps(steps);
    assert!(steps.iter().any(|s| s.name == "c"));
    // the steps write the field's generator as `c`, and the definitions say what it is
    let defs = full.definitions.as_ref().unwrap();
    assert_eq!(defs.len(), 1, "{defs:?}");
    assert_eq!(defs[0].definition.plain, "c = cos(2*pi/7)");
    assert_eq!(defs[0].root_index + 1, defs[0].real_roots);
    assert!(
        defs[0]
            .float
            .is_some_and(|x| (x - (2.0 * std::f64::consts::PI / 7.0).cos()).abs() < 1e-15)
    );
    assert!(
        full.values
            .iter()
            .all(|v| v.f64_error.is_some_and(|e| e < 1e-12))
    );
    let check = full.f64_check.as_ref().unwrap();
    assert_eq!(check.failure, None);
    assert!(check.max_error.is_some_and(|e| e < 1e-12));
}

#[test]
fn records_matrices_and_approximations_read_back() {
    let src = "print screw_params(screw((0, 0, 1), pi/2, 3, (1, 0, 0)))\n\
               print matrix(translation((1, 2, 3)))\n\
               print sclerp(1, rotation((1, 0, 0), pi/2) * rotation((0, 1, 0), pi/3), 1/2)\n";
    let run: Run = read_back(&run_binary(&["run", "-", "--format", "json"], src, 0));
    let ValueBody::Record { fields } = &run.values[0].value.body else {
        panic!("a record")
    };
    assert_eq!(fields[0].0, "direction");
    assert_eq!(
        fields.last().map(|(n, v)| (n.as_str(), v.kind.as_str())),
        Some(("pitch", "expression"))
    );
    let ValueBody::Coefficients { shape, exact, .. } = &run.values[1].value.body else {
        panic!("a matrix")
    };
    assert_eq!(*shape, Some([4, 4]));
    assert_eq!(exact.as_ref().map(|e| e[3].as_str()), Some("1"));
    let ValueBody::Coefficients {
        exact,
        approximate,
        float,
        ..
    } = &run.values[2].value.body
    else {
        panic!("an approximation")
    };
    assert_eq!((exact, *approximate, float.len()), (&None, true, 8));
}

#[test]
fn verify_of_the_papers_example_reads_back() {
    let run: Run = read_back(&run_binary(&["verify", EXAMPLE, "--format", "json"], "", 0));
    assert_eq!(exact(value(&run, r"\tilde{X}")), X_TILDE);
    assert_eq!(run.claims.len(), 18);
    let unchecked: Vec<_> = run
        .claims
        .iter()
        .filter(|c| c.verdict != Verdict::Holds)
        .collect();
    assert_eq!(unchecked.len(), 1);
    assert_eq!(unchecked[0].verdict, Verdict::NotChecked);
    assert!(unchecked[0].unbound.as_ref().is_some_and(|u| u.len() == 8));
    assert!(run.claims.iter().all(|c| c.part >= 1 && c.part <= c.parts));

    // a wrong coefficient in the book: its value as written, and the one exactdq computed
    let source = std::fs::read_to_string(EXAMPLE).unwrap();
    let line =
        r"\alpha &= \alpha_t \cdot \alpha_r = \\ &= \frac{\sqrt{3}}{2} + \frac{3}{4}\varepsilon";
    assert!(source.contains(line));
    let wrong = source.replacen(line, &line.replace(r"\frac{3}{4}", r"\frac{5}{4}"), 1);
    let out = run_binary(&["verify", "-", "--format", "json"], &wrong, 1);
    let run: Run = read_back(&out);
    let failed: Vec<_> = run
        .claims
        .iter()
        .filter(|c| c.verdict == Verdict::Fails)
        .collect();
    assert_eq!(failed.len(), 1, "{out}");
    let diffs = failed[0].differences.as_ref().unwrap();
    assert_eq!(diffs.len(), 1);
    assert_eq!(
        (
            diffs[0].component.as_str(),
            diffs[0].as_written.as_str(),
            diffs[0].computed.as_str()
        ),
        ("ε", "5/4", "3/4")
    );
}

#[test]
fn transform_reads_back() {
    let args = [
        "transform",
        "--point",
        "4,2,2",
        "--rotate",
        "1/3,2/3,2/3:pi/3",
        "--translate",
        "-3,-2,-1",
    ];
    let run: Run = read_back(&run_binary(
        &[&args[..], &["--format", "json"]].concat(),
        "",
        0,
    ));
    let image = run.values.last().unwrap();
    assert_eq!(image.name.as_deref(), Some(r"\tilde{X}"));
    assert_eq!(exact(image), X_TILDE);
    let with_steps: Run = read_back(&run_binary(
        &[&args[..], &["--steps", "--format", "json"]].concat(),
        "",
        0,
    ));
    let steps = with_steps.steps.unwrap();
    inputs_name_earlier_steps(&steps);
    assert_eq!(
        steps.last().map(|s| s.exact.as_slice()),
        Some(&X_TILDE.map(String::from)[..])
    );
    // eval, too
    let eval: Run = read_back(&run_binary(
        &["eval", "--format", "json", "--", "-1/2"],
        "",
        0,
    ));
    assert_eq!(exact(&eval.values[0]), ["-1/2"]);
    assert_eq!(eval.values[0].value.kind, "scalar");
}

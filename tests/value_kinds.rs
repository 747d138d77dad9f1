//! Every kind of value, printed by `exactdq eval --steps` in every format (plain, LaTeX, text,
//! JSON), pinned in golden files; and the steps' spelling of a value checked against the value
//! line's: both come from one render path, so they agree (a matrix is a `pmatrix` in the LaTeX
//! of both).

use std::process::Command;

use exactdq::formula::Layout;
use exactdq::language::{EvalOptions, LanguageLimits, Value, evaluate, parse_file};
use exactdq::render::{latex, plain, value_formula};
use exactdq::{Real, render};

/// One expression per kind of value (`point` is the dual quaternion 1 + ε(x i + y j + z k):
/// the language's points are motions of the point, its coordinates a vector).
const KINDS: [(&str, &str); 13] = [
    ("scalar", "sqrt(2)/2 + 1/3"),
    ("dual", "2 + 3*e"),
    ("quaternion", "1/2 + 3/4*k"),
    ("dual quaternion", "translation((1, 2, 3))"),
    ("vector", "cross((1, 0, 0), (0, 1, 2))"),
    ("point", "point((1, -2, 1/2))"),
    ("line", "line((1, 0, 0), (0, 0, 1))"),
    ("plane", "plane((0, 0, 1), 2)"),
    ("matrix", "matrix(rotation((0, 0, 1), pi/2))"),
    ("angle", "2*pi/3"),
    (
        "record",
        "screw_params(translation((0, 0, 3)) * rotation((0, 0, 1), pi/2))",
    ),
    ("closed form", "screw_params(translation((0, 0, 3)))"),
    (
        "approximation",
        "sclerp(rotation((0, 0, 1), pi/2), translation((1, 0, 0)), 1/3)",
    ),
];

fn eval_cli(expr: &str, format: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .args(["eval", expr, "--steps", "--format", format])
        .output()
        .expect("run exactdq");
    assert!(out.status.success(), "{expr} ({format}): {out:?}");
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

#[test]
fn every_kind_of_value_is_pinned_in_every_format() {
    for format in ["text", "latex", "json"] {
        let mut all = String::new();
        for (kind, expr) in KINDS {
            all.push_str(&format!("== {kind}: exactdq eval \"{expr}\" --steps\n"));
            all.push_str(&eval_cli(expr, format));
            all.push('\n');
        }
        crate::paper::assert_golden(&format!("value-kinds.{format}.txt"), &all);
    }
}

/// The last step of `expr`'s derivation and the value it evaluates to.
fn step_and_value(expr: &str) -> (exactdq::trace::Value<Real>, Value<Real>) {
    let source = format!("print {expr}\n");
    let limits = LanguageLimits::default();
    let program = parse_file(&source, &limits).expect("reads");
    let opts = EvalOptions {
        trace: true,
        limits,
        budget: exactdq::Budget::unlimited(),
        ..EvalOptions::default()
    };
    let out = evaluate::<Real>(&source, &program, &opts).expect("evaluates");
    let step = exactdq::trace::Value::clone(&out.derivation.steps().last().expect("a step").value);
    let value = Value::clone(&out.entries.last().expect("a value").value);
    (step, value)
}

#[test]
fn the_steps_and_the_value_line_spell_a_value_alike() {
    for (kind, expr) in KINDS {
        let (step, value) = step_and_value(expr);
        // the step holds the value itself (an approximation as the symbol `≈ …`)
        assert_eq!(Some(step.clone()), value.to_trace(), "{kind}");
        let step_latex = latex(&value_formula(&step, Layout::Paper));
        let step_plain = plain(&value_formula(&step, Layout::Paper));
        let (value_latex, value_plain) = (value.to_latex(), value.to_plain());
        match kind {
            // plain syntax writes a line and a plane as the calls that make them, so that the
            // value reads back in; LaTeX and the coordinates are the step's
            "line" | "plane" => {
                assert_eq!(step_latex, value_latex, "{kind}");
                let call = if kind == "line" { "plucker" } else { "plane" };
                assert_eq!(format!("{call}{step_plain}"), value_plain, "{kind}");
            }
            _ => {
                assert_eq!(step_latex, value_latex, "{kind}");
                assert_eq!(step_plain, value_plain, "{kind}");
            }
        }
        if kind == "matrix" {
            assert!(
                step_latex.starts_with(r"\begin{pmatrix} 0 & -1 & 0 & 0 \\"),
                "{step_latex}"
            );
        }
        // and the text of the step is the text of the same formula
        assert!(!render::text(&value_formula(&step, Layout::Paper)).is_empty());
    }
}

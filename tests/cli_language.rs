//! `exactdq run`, `eval`, `verify` and `transform` through the real binary, as a user runs
//! them: the output formats, `--steps`, `--check-f64`, the exit codes, the error messages
//! (pinned whole), and limits that answer within a second or two.

use std::time::{Duration, Instant};

use exactdq::render::json::{Run, Value, ValueBody, Verdict};

use crate::validators::check::{fragments_of_report, katex_check};
use crate::verify::exactdq_with_input;

const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper-example-1.tex");

/// The paper's motion applied to its point X = (4, 2, 2).
const PAPER_TRANSFORM: [&str; 7] = [
    "transform",
    "--point",
    "4,2,2",
    "--rotate",
    "1/3,2/3,2/3:pi/3",
    "--translate",
    "-3,-2,-1",
];

fn exactdq(args: &[&str]) -> (i32, String, String) {
    exactdq_with_input(args, "")
}

/// `eval EXPR` in text: its one line of output.
fn eval(expr: &str) -> String {
    let (code, out, err) = exactdq(&["eval", expr]);
    assert_eq!((code, err.as_str()), (0, ""), "{expr}");
    out.trim_end().to_string()
}

/// A JSON output read back into the library's typed schema.
fn read_run(json: &str) -> Run {
    serde_json::from_str(json).unwrap_or_else(|e| panic!("{e}\n{json}"))
}

/// Each value's exact and f64 coefficients, in order (a record's fields one after another).
fn coefficients(json: &str) -> Vec<(Vec<String>, Vec<f64>)> {
    fn push(v: &Value, out: &mut Vec<(Vec<String>, Vec<f64>)>) {
        match &v.body {
            ValueBody::Record { fields } => fields.iter().for_each(|(_, f)| push(f, out)),
            ValueBody::Coefficients { exact, float, .. } => out.push((
                exact.clone().unwrap_or_default(),
                float.iter().map(|x| x.unwrap_or(f64::NAN)).collect(),
            )),
        }
    }
    let mut out = Vec::new();
    for v in read_run(json).values {
        push(&v.value, &mut out);
    }
    out
}

/// The `"exact"` arrays of the values of a JSON output, in order.
fn exact_arrays(json: &str) -> Vec<Vec<String>> {
    coefficients(json).into_iter().map(|(e, _)| e).collect()
}

/// The `"f64"` arrays of the values of a JSON output, in order.
fn number_arrays(json: &str) -> Vec<Vec<f64>> {
    coefficients(json).into_iter().map(|(_, f)| f).collect()
}

// ---------------------------------------------------------------- formats

#[test]
fn eval_prints_plain_latex_and_json() {
    assert_eq!(
        eval("rotation((1, 1, 1), 2*pi/3)"),
        "1/2 + 1/2*i + 1/2*j + 1/2*k"
    );
    assert_eq!(eval("0.5 + e/3"), "1/2 + 1/3*eps");
    assert_eq!(eval("(1, 2, 3)/2"), "(1/2, 1, 3/2)");
    assert_eq!(eval("23*pi/180"), "23*pi/180");
    assert_eq!(eval("-1/2"), "-1/2");
    // `--` ends the options, so an expression may start with `--`
    let (code, out, _) = exactdq(&["eval", "--", "--1"]);
    assert_eq!((code, out.as_str()), (0, "1\n"));
    assert_eq!(
        eval("matrix(rotation((0, 0, 1), pi/2))"),
        "[[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]"
    );
    let (code, out, _) = exactdq(&["eval", "1/2 + e/3", "--format", "latex"]);
    assert_eq!(
        (code, out.as_str()),
        (
            0,
            "\\begin{align*}\n&\\frac{1}{2} + \\frac{1}{3}\\varepsilon\n\\end{align*}\n"
        )
    );
    let (code, out, _) = exactdq(&["eval", "rotation((1, 1, 1), 2*pi/3)", "--format=json"]);
    assert_eq!(code, 0);
    assert_eq!(
        out,
        r#"{
  "values": [
    {
      "name": null,
      "line": 1,
      "kind": "dual_quaternion",
      "exact": [
        "1/2",
        "1/2",
        "1/2",
        "1/2",
        "0",
        "0",
        "0",
        "0"
      ],
      "f64": [
        0.5,
        0.5,
        0.5,
        0.5,
        0.0,
        0.0,
        0.0,
        0.0
      ]
    }
  ],
  "claims": []
}
"#
    );
}

#[test]
fn a_number_field_element_is_self_contained_in_json() {
    let (code, out, _) = exactdq(&["eval", "cos(2*pi/7)^2 + sin(2*pi/7)", "--format", "json"]);
    assert_eq!(code, 0, "{out}");
    let exact = exact_arrays(&out);
    assert_eq!(exact.len(), 1, "{out}");
    let s = &exact[0][0];
    assert!(s.contains("cos(2*pi/7)") || s.contains("cos(pi/14)"), "{s}");
    // no bare generator name: every letter belongs to cos, sin, sqrt or pi
    let letters: String = s
        .replace("cos", "")
        .replace("sin", "")
        .replace("sqrt", "")
        .replace("pi", "")
        .chars()
        .filter(char::is_ascii_alphabetic)
        .collect();
    assert_eq!(letters, "", "{s}");
    assert!(!out.contains("\"definitions\""), "{out}");
    assert_eq!(eval("cos(2*pi/7)"), "cos(2*pi/7)");
    // each in the angles it came from, also in one program
    assert_eq!(eval("2*cos(2*pi/7)^2 - 1"), "-1 + 2*cos(2*pi/7)^2");
    assert_eq!(eval("cos(4*pi/7)"), "cos(4*pi/7)");
    let src =
        "let c = cos(2*pi/7)\nprint 2*c^2 - 1\nprint cos(4*pi/7)\nprint cos(4*pi/7) + 2*c^2\n";
    let (code, out, _) = exactdq_with_input(&["run", "-"], src);
    assert_eq!(
        (code, out.as_str()),
        (
            0,
            "c = cos(2*pi/7)\n-1 + 2*cos(2*pi/7)^2\ncos(4*pi/7)\n1 + 2*cos(4*pi/7)\n"
        )
    );
}

const VALUES: &str = "\
let s = 3/4 - sqrt(3)
let d = 2 + 5*e
let v = (1, -2, 1/3)
let q = 1 + 2*i - j/2 + k
let a = rotation((1, 2, 2), pi/3) * translation((1, 0, -1))
let m = matrix(rotation((0, 0, 1), pi/2))
let phi = 2*pi/7
print cos(phi)
claim a * conj1(a) = 1
";

#[test]
fn json_has_one_entry_per_let_and_print_in_order() {
    let (code, out, err) = exactdq_with_input(&["run", "-", "--format", "json"], VALUES);
    assert_eq!((code, err.as_str()), (0, ""), "{out}");
    assert!(out.starts_with("{\n  \"values\": ["), "{out}");
    let run = read_run(&out);
    assert_eq!(
        run.values
            .iter()
            .map(|v| v.name.as_deref().unwrap_or("null"))
            .collect::<Vec<_>>(),
        ["s", "d", "v", "q", "a", "m", "phi", "null"]
    );
    assert_eq!(
        run.values
            .iter()
            .map(|v| v.value.kind.as_str())
            .collect::<Vec<_>>(),
        [
            "scalar",
            "dual",
            "vector",
            "quaternion",
            "dual_quaternion",
            "matrix",
            "angle",
            "scalar"
        ]
    );
    assert_eq!(
        run.values
            .iter()
            .map(|v| (v.line, v.f64_error))
            .collect::<Vec<_>>(),
        [1, 2, 3, 4, 5, 6, 7, 8].map(|l| (l, None))
    );
    let exact = exact_arrays(&out);
    assert_eq!(
        exact.iter().map(Vec::len).collect::<Vec<_>>(),
        [1, 2, 3, 4, 8, 16, 1, 1]
    );
    assert_eq!(exact[0], ["3/4 - sqrt(3)"]);
    assert_eq!(exact[1], ["2", "5"]);
    assert_eq!(exact[2], ["1", "-2", "1/3"]);
    assert_eq!(exact[3], ["1", "2", "-1/2", "1"]);
    assert_eq!(exact[5][..4], ["0", "-1", "0", "0"]); // row-major: the first row
    assert_eq!(exact[5][4..8], ["1", "0", "0", "0"]);
    assert_eq!(exact[6], ["2*pi/7"]);
    // only the matrix has a shape
    let shapes: Vec<_> = run
        .values
        .iter()
        .map(|v| match &v.value.body {
            ValueBody::Coefficients { shape, .. } => *shape,
            ValueBody::Record { .. } => None,
        })
        .collect();
    assert_eq!(
        shapes,
        [None, None, None, None, None, Some([4, 4]), None, None]
    );
    assert!(
        out.contains("\"shape\": [\n        4,\n        4\n      ]"),
        "{out}"
    );
    let f = number_arrays(&out);
    assert_eq!(
        f.iter().map(Vec::len).collect::<Vec<_>>(),
        [1, 2, 3, 4, 8, 16, 1, 1]
    );
    assert!((f[6][0] - 2.0 * std::f64::consts::PI / 7.0).abs() < 1e-15);
    assert_eq!(run.claims.len(), 1);
    assert_eq!(run.claims[0].verdict, Verdict::Holds);
    assert!(out.trim_end().ends_with("\"claims\": [\n    {\n      \"line\": 9,\n      \"text\": \"1\",\n      \"compared_with\": \"a * conj1(a)\",\n      \"part\": 2,\n      \"parts\": 2,\n      \"verdict\": \"holds\"\n    }\n  ]\n}"), "{out}");
}

#[test]
fn json_coefficients_are_in_the_documented_order() {
    let (code, out, _) = exactdq(&[
        "eval",
        "(1 + 2*i + 3*j + 4*k) + e*(5 + 6*i + 7*j + 8*k)",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(
        exact_arrays(&out),
        [["1", "2", "3", "4", "5", "6", "7", "8"]]
    );
    assert_eq!(
        number_arrays(&out),
        [[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]]
    );
    let (_, out, _) = exactdq(&["eval", "matrix(translation((1, 2, 3)))", "--format", "json"]);
    assert_eq!(
        exact_arrays(&out)[0].join(" "),
        "1 0 0 1 0 1 0 2 0 0 1 3 0 0 0 1"
    );
}

#[test]
fn a_failing_claim_in_json_lists_the_differing_components() {
    let (code, out, _) = exactdq_with_input(
        &["verify", "-", "--format", "json"],
        "claim rotation((0, 0, 1), pi/2) = sqrt(2)/2 - sqrt(2)/2*k\n",
    );
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("\"verdict\": \"fails\",\n      \"differences\": [\n        {\n          \"component\": \"k\",\n          \"as_written\": \"-sqrt(2)/2\",\n          \"computed\": \"sqrt(2)/2\"\n        }\n      ]"),
        "{out}"
    );
    // the book's side is the value as written, never called "expected"
    assert!(!out.contains("expected"), "{out}");
    let claim = &read_run(&out).claims[0];
    assert_eq!(claim.verdict, Verdict::Fails);
    let d = &claim
        .differences
        .as_ref()
        .unwrap_or_else(|| panic!("{out}"))[0];
    assert_eq!(
        (
            d.component.as_str(),
            d.as_written.as_str(),
            d.computed.as_str()
        ),
        ("k", "-sqrt(2)/2", "sqrt(2)/2")
    );
    assert_eq!((claim.unbound.as_ref(), claim.error.as_ref()), (None, None));
}

/// Every exact string of a JSON output, read by SymPy, is the f64 beside it.
#[test]
fn sympy_reads_every_exact_string() {
    let ok = std::process::Command::new("python3")
        .args(["-c", "import sympy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        println!(
            "note: python3 with sympy is not installed; the SymPy check of the JSON is skipped"
        );
        return;
    }
    let src = format!(
        "{VALUES}print cos(2*pi/7)^3 - sin(2*pi/9)\nprint rotation((1, 2, 3), pi/5)\nprint cos(pi/180)\nprint sin(2*pi/5) + sqrt(7)\n"
    );
    let (code, out, _) = exactdq_with_input(&["run", "-", "--format", "json"], &src);
    assert_eq!(code, 0, "{out}");
    let (exact, float) = (exact_arrays(&out), number_arrays(&out));
    assert_eq!(exact.len(), float.len());
    let mut script = String::from("import sympy, math\nbad = []\n");
    let mut n = 0;
    for (e, f) in exact.iter().zip(&float) {
        for (s, x) in e.iter().zip(f) {
            n += 1;
            script.push_str(&format!(
                "v = float(sympy.N(sympy.sympify({s:?}), 30))\nif abs(v - ({x:e})) > 1e-12: bad.append(({s:?}, v, {x:e}))\n"
            ));
        }
    }
    script.push_str("print(bad)\n");
    assert!(n > 40, "{n}");
    let run = std::process::Command::new("python3")
        .args(["-c", &script])
        .output()
        .expect("python3");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert_eq!(stdout.trim(), "[]");
}

// ---------------------------------------------------------------- --steps

#[test]
fn steps_show_the_derivation_in_text_and_valid_latex() {
    let src = "let u = (1, 2, 2)\nlet a = rotation(u, pi/3)\nlet t = translation((1, 0, -1))\nlet b = t * a\nlet x = transform(b, (4, 2, 2))\nprint conj3(b)\n";
    let (code, out, _) = exactdq_with_input(&["run", "-", "--steps"], src);
    assert_eq!(code, 0, "{out}");
    assert!(
        out.contains("a = cos(φ/2) + sin(φ/2)(u\u{302}_1 i + u\u{302}_2 j + u\u{302}_3 k) = "),
        "{out}"
    );
    assert!(out.contains("u\u{302} = (1/3, 2/3, 2/3)"), "{out}");
    assert!(out.contains("b = t·a = "), "{out}");
    let (code, latex, _) = exactdq_with_input(&["run", "-", "--steps", "--format", "latex"], src);
    assert_eq!(code, 0, "{latex}");
    assert!(latex.contains(r"\hat{u} &="), "{latex}");
    let (code, values, _) = exactdq_with_input(&["run", "-", "--format", "latex"], src);
    assert_eq!(code, 0);
    let (code, eval_steps, _) = exactdq(&[
        "eval",
        "rotation((1, 1, 1), 2*pi/3)",
        "--steps",
        "--format",
        "latex",
    ]);
    assert_eq!(code, 0);
    assert!(eval_steps.contains(r"\alpha_r &="), "{eval_steps}");
    let (code, tr, _) =
        exactdq(&[&PAPER_TRANSFORM[..], &["--steps", "--format", "latex"]].concat());
    assert_eq!(code, 0);
    let (code, paper, _) = exactdq(&["verify", EXAMPLE, "--steps", "--format", "latex"]);
    assert_eq!(code, 0);
    let mut fragments = Vec::new();
    for text in [&latex, &values, &eval_steps, &tr, &paper] {
        let f = fragments_of_report(text);
        assert!(!f.is_empty(), "{text}");
        fragments.extend(f);
    }
    katex_check(&fragments);
    // JSON with --steps has the steps
    let (_, json, _) = exactdq_with_input(&["run", "-", "--steps", "--format", "json"], src);
    assert!(json.contains("\"steps\": ["), "{json}");
}

#[test]
fn eval_steps_show_the_rule() {
    let (code, out, _) = exactdq(&["eval", "rotation((1, 1, 1), 2*pi/3)", "--steps"]);
    assert_eq!(code, 0);
    assert_eq!(
        out,
        "u = (1, 1, 1)\nφ = 2π/3\nu\u{302} = (√3/3, √3/3, √3/3)\nα_r = cos(φ/2) + sin(φ/2)(u\u{302}_1 i + u\u{302}_2 j + u\u{302}_3 k) = 1/2 + 1/2 i + 1/2 j + 1/2 k\n\n1/2 + 1/2*i + 1/2*j + 1/2*k\n"
    );
}

// ---------------------------------------------------------------- --check-f64

#[test]
fn check_f64_reports_the_largest_error_per_value() {
    let (code, out, _) = exactdq(&["verify", EXAMPLE, "--check-f64"]);
    assert_eq!(code, 0, "{out}");
    let last = out.lines().last().unwrap();
    let err: f64 = last
        .strip_prefix("f64 check: largest absolute error ")
        .and_then(|r| r.split_whitespace().next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("{last}"));
    assert!(err < 1e-12, "{last}");
    let (code, out, _) = exactdq_with_input(&["run", "-", "--check-f64"], VALUES);
    assert_eq!(code, 0);
    let per_value: Vec<f64> = out
        .lines()
        .filter_map(|l| l.split("# f64: largest |error| ").nth(1)?.parse().ok())
        .collect();
    assert_eq!(per_value.len(), 8, "{out}");
    assert!(per_value.iter().all(|e| *e < 1e-12), "{out}");
    let (_, json, _) = exactdq_with_input(&["run", "-", "--check-f64", "--format", "json"], VALUES);
    let run = read_run(&json);
    let errs: Vec<f64> = run.values.iter().filter_map(|v| v.f64_error).collect();
    assert_eq!(errs.len(), 8, "{json}");
    assert!(errs.iter().all(|e| *e < 1e-12), "{json}");
    assert!(
        json.contains("\"f64_check\": {\n    \"max_error\": "),
        "{json}"
    );
    assert!(json.contains("\"failure\": null"), "{json}");
    let check = run.f64_check.unwrap_or_else(|| panic!("{json}"));
    assert_eq!(check.failure, None);
    assert_eq!(
        check.max_error,
        Some(errs.iter().copied().fold(0.0, f64::max)),
        "{json}"
    );
    let (code, out, _) = exactdq(&["eval", "cos(2*pi/7)", "--check-f64"]);
    assert_eq!(code, 0);
    assert!(
        out.starts_with("cos(2*pi/7)    # f64: largest |error| "),
        "{out}"
    );
    assert!(out.ends_with(" over 1 values\n"), "{out}");
}

// ---------------------------------------------------------------- transform

#[test]
fn transform_prints_the_exact_image() {
    let (code, out, err) = exactdq(&PAPER_TRANSFORM);
    assert_eq!((code, err.as_str()), (0, ""));
    assert_eq!(out, "(-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3))\n");
    // the same from the language
    assert_eq!(
        eval("transform(translation((-3, -2, -1)) * rotation((1/3, 2/3, 2/3), pi/3), (4, 2, 2))"),
        out.trim_end()
    );
    // degrees
    let (_, deg, _) = exactdq(&[
        "transform",
        "--point",
        "4,2,2",
        "--rotate",
        "1/3,2/3,2/3:60deg",
        "--translate=-3,-2,-1",
    ]);
    assert_eq!(deg, out);
    // the motions apply in the order given: the other order is another image
    let (_, swapped, _) = exactdq(&[
        "transform",
        "--point",
        "4,2,2",
        "--translate",
        "-3,-2,-1",
        "--rotate",
        "1/3,2/3,2/3:pi/3",
    ]);
    assert_ne!(swapped, out);
    assert_eq!(
        swapped.trim_end(),
        eval("transform(rotation((1/3, 2/3, 2/3), pi/3) * translation((-3, -2, -1)), (4, 2, 2))")
    );
    // no motion: the point itself
    let (_, same, _) = exactdq(&["transform", "--point", "1/2,0,-3"]);
    assert_eq!(same, "(1/2, 0, -3)\n");
}

#[test]
fn transform_rotates_about_an_axis_through_a_point() {
    let (code, out, _) = exactdq(&[
        "transform",
        "--point",
        "1,0,5",
        "--rotate",
        "0,0,1:pi/2@1,1,0",
    ]);
    assert_eq!(code, 0);
    assert_eq!(out, "(2, 1, 5)\n");
    assert_eq!(
        eval("transform(rotation((0, 0, 1), pi/2, (1, 1, 0)), (1, 0, 5))"),
        "(2, 1, 5)"
    );
    let args = [
        "transform",
        "--point",
        "4,2,2",
        "--rotate",
        "1,2,2:2*pi/5@1,-1,3",
        "--rotate",
        "0,1,0:45deg",
        "--translate",
        "1,1,1",
    ];
    let (code, out, _) = exactdq(&args);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim_end(),
        eval(
            "transform(translation((1, 1, 1)) * rotation((0, 1, 0), pi/4) * rotation((1, 2, 2), 2*pi/5, (1, -1, 3)), (4, 2, 2))"
        )
    );
    let (code, checked, _) = exactdq(&[&args[..], &["--check-f64"]].concat());
    assert_eq!(code, 0);
    let last = checked.lines().last().unwrap();
    let err: f64 = last
        .strip_prefix("f64 check: largest absolute error ")
        .and_then(|r| r.split_whitespace().next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("{checked}"));
    assert!(err < 1e-12, "{checked}");
    let (code, steps, _) = exactdq(&[&args[..], &["--steps"]].concat());
    assert_eq!(code, 0);
    assert!(steps.contains("α = α_3·α_2·α_1 = "), "{steps}");
    assert!(steps.ends_with(&out), "{steps}");
    let (code, json, _) = exactdq(&[&args[..], &["--format", "json"]].concat());
    assert_eq!(code, 0);
    assert!(json.contains("\"name\": \"\\\\tilde{X}\""), "{json}");
}

#[test]
fn transform_refuses_bad_arguments() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["--rotate", "1,0,0:pi"],
            "error: the following required arguments were not provided:\n  --point <X,Y,Z>\n\nUsage: exactdq transform --point <X,Y,Z> --rotate <AXIS:ANGLE[@POINT]>\n\nFor more information, try 'exactdq transform --help'.\n",
        ),
        (
            &["--point", "1,2"],
            "exactdq: --point `1,2` must be three comma-separated numbers, e.g. 4,2,2 or 1/3,2/3,2/3\n",
        ),
        (
            &["--point", "1,2,3", "--rotate", "1,0,0"],
            "exactdq: --rotate `1,0,0` must be AXIS:ANGLE or AXIS:ANGLE@POINT, e.g. 1,0,0:pi/2\n",
        ),
        (
            &["--point", "1,2,3", "--rotate", "1,0,0:"],
            "exactdq: the angle `` must be an expression such as pi/3 or 60deg\n",
        ),
        (
            &["--point", "1,2,3", "--rotate", "1,0,0:pi@1,2"],
            "exactdq: the point after @ of --rotate `1,2` must be three comma-separated numbers, e.g. 4,2,2 or 1/3,2/3,2/3\n",
        ),
        (
            &["--point", "1,2,3", "--translate"],
            "error: a value is required for '--translate <V>' but none was supplied\n\nFor more information, try 'exactdq transform --help'.\n",
        ),
        (
            &["--point", "1,2,3", "--point", "1,2,3"],
            "error: the argument '--point <X,Y,Z>' cannot be used multiple times\n\nUsage: exactdq transform [OPTIONS] --point <X,Y,Z>\n\nFor more information, try 'exactdq transform --help'.\n",
        ),
        (
            &["--point", "1,2,3", "--spin", "1"],
            "error: unexpected argument '--spin' found\n\n  help: did you mean `--point`?\n\nUsage: exactdq transform --point <X,Y,Z>\n\nFor more information, try 'exactdq transform --help'.\n",
        ),
        (
            &["--point", "1,2,3", "--format", "yaml"],
            "error: invalid value 'yaml' for '--format <text|latex|json>'\n  [possible values: text, latex, json]\n\nFor more information, try 'exactdq transform --help'.\n",
        ),
    ];
    for (args, message) in cases {
        let (code, out, err) = exactdq(&[&["transform"][..], args].concat());
        assert_eq!(
            (code, out.as_str(), err.as_str()),
            (2, "", *message),
            "{args:?}"
        );
    }
    // a math error in a motion: where, and which argument
    for (arg, needle) in [
        (
            "0,0,0:pi",
            "math error: the rotation axis is the zero vector",
        ),
        (
            "1,0,0:1",
            "type error: the angle must be a rational multiple of π",
        ),
        ("8,3,2:23deg", "limit exceeded: "),
    ] {
        let (code, out, err) = exactdq(&["transform", "--point", "1,2,3", "--rotate", arg]);
        assert_eq!((code, out.as_str()), (2, ""), "{arg}");
        assert!(err.starts_with(needle), "{arg}: {err}");
        // shown in the argument as typed
        assert!(
            err.contains(&format!("1 | --rotate {arg}\n")),
            "{arg}: {err}"
        );
    }
}

// ---------------------------------------------------------------- exit codes

#[test]
fn exit_codes_of_verify_and_run() {
    assert_eq!(
        exactdq_with_input(&["verify", "-"], "claim 1 + 1 = 2\n").0,
        0
    );
    assert_eq!(
        exactdq_with_input(&["verify", "-"], "claim 1 + 1 = 2\nclaim 1 = 2\n").0,
        1
    );
    assert_eq!(exactdq_with_input(&["verify", "-"], "claim 1 + = 2\n").0, 2);
    assert_eq!(exactdq_with_input(&["verify", "-"], "claim x = 2\n").0, 2);
    assert_eq!(exactdq_with_input(&["verify", "-"], "claim 1/0 = 2\n").0, 2);
    assert_eq!(exactdq(&["verify", "/nonexistent/exactdq-test.dq"]).0, 2);
    assert_eq!(exactdq(&["verify", EXAMPLE, "--bogus"]).0, 2);
    assert_eq!(exactdq(&["verify"]).0, 2);
    let (code, out, _) = exactdq_with_input(&["run", "-"], "let a = 2\nclaim a = 3\n");
    assert_eq!(code, 1, "{out}");
    assert_eq!(
        out,
        "a = 2\n✗ -:2  a ≠ 3  [part 2 of 2]\n    value: as written 3 (this part), computed 2 (a)\n1 claim: 0 hold, 1 fails, 0 not checked\n"
    );
    // a book line with names nobody bound is not checked, not an error
    assert_eq!(exactdq_with_input(&["verify", "-"], "$$ x = y $$\n").0, 0);
    let dir = std::env::temp_dir().join(format!("exactdq-cli-language-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("latin1.dq");
    std::fs::write(&bad, b"claim 1 = 1 # caf\xe9\n").unwrap();
    let (code, out, err) = exactdq(&["verify", bad.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert_eq!(
        err,
        format!(
            "exactdq: `{}` is not UTF-8 text (invalid byte at offset 17)\n",
            bad.display()
        )
    );
    let _ = std::fs::remove_dir_all(&dir);
    let (code, _, err) = exactdq(&["verify", "/nonexistent/exactdq-test.dq"]);
    assert_eq!(code, 2);
    assert!(
        err.starts_with("exactdq: cannot read `/nonexistent/exactdq-test.dq`: "),
        "{err}"
    );
}

// ---------------------------------------------------------------- error messages

#[test]
fn errors_show_the_line_a_caret_what_was_expected_and_a_suggestion() {
    let (code, out, err) = exactdq(&["eval", "rotatoin((1, 0, 0), pi)"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert_eq!(
        err,
        "unknown name: there is no function `rotatoin`\n --> <expression>:1:1\n  |\n1 | rotatoin((1, 0, 0), pi)\n  | ^^^^^^^^\n  = expected a built-in function (45 of them: sqrt, cos, sin, tan, cot, sec, csc, acos, …; `exactdq --help` and the README list all)\n  = help: did you mean `rotation`?\n"
    );
    let (code, _, err) = exactdq_with_input(&["run", "-"], "let alpha_r = 1\nprint 2 * alpah_r\n");
    assert_eq!(code, 2);
    assert_eq!(
        err,
        "unknown name: `alpah_r` is not bound\n --> -:2:11\n  |\n2 | print 2 * alpah_r\n  |           ^^^^^^^\n  = expected a name bound by `let` or a definition, a constant (i, j, k, e, pi, deg) or a number\n  = help: did you mean `alpha_r`?\n"
    );
    let (code, _, err) = exactdq_with_input(&["verify", "-"], "let a = (1 + 2\n");
    assert_eq!(code, 2);
    assert_eq!(
        err,
        "syntax error: this `(` is not closed\n --> -:1:9\n  |\n1 | let a = (1 + 2\n  |         ^\n  = expected )\n  = help: add `)` where it ends\n"
    );
    let (code, _, err) = exactdq(&["eval", "1/(2 - 2)"]);
    assert_eq!(code, 2);
    assert_eq!(
        err,
        "math error: division by zero in the inverse of 0; the divisor is exactly 0\n --> <expression>:1:3\n  |\n1 | 1/(2 - 2)\n  |   ^^^^^^^\n"
    );
    for (expr, start) in [
        (
            "rotation((0, 0, 0), pi)",
            "math error: the rotation axis is the zero vector",
        ),
        (
            "rotation((1, 0, 0), 1)",
            "type error: the angle must be a rational multiple of π",
        ),
        (
            "sqrt(-1)",
            "math error: square root of the negative number -1",
        ),
        ("matrix(1 + i)", "math error: "),
        (
            "coords(rotation((1, 0, 0), pi))",
            "type error: coords takes a point",
        ),
        ("2^(1/2)", "type error: the exponent 1/2 is not an integer"),
        (
            "(1, 2, 3, 4, 5) + 1",
            "type error: a tuple of 5 items is none of the values",
        ),
    ] {
        let (code, out, err) = exactdq(&["eval", expr]);
        assert_eq!((code, out.as_str()), (2, ""), "{expr}");
        assert!(err.starts_with(start), "{expr}: {err}");
        assert!(err.contains(&format!("1 | {expr}\n  | ")), "{expr}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

// ---------------------------------------------------------------- limits

/// How long a limit may take to answer: 2 s for a release build; the debug build's exact
/// arithmetic is about ten times slower (`rotation((1, 2, 3), pi/360)` takes 0.1 s in release,
/// about 1 s in debug before it reports the degree 384).
pub(crate) fn time_bound() -> Duration {
    Duration::from_secs(if cfg!(debug_assertions) { 10 } else { 2 })
}

#[test]
fn limits_answer_quickly_through_the_binary() {
    let deep = format!("{}1{}", "-(".repeat(10_000), ")".repeat(10_000));
    let digits = "9".repeat(100_000);
    let squares: String = std::iter::once("let a = 3\n".to_string())
        .chain((0..40).map(|_| "let a = a*a\n".to_string()))
        .collect();
    let cases: Vec<(Vec<&str>, &str, &str)> = vec![
        (vec!["eval", &deep], "", "max_depth"),
        (vec!["eval", &digits], "", "max_digits"),
        (vec!["eval", "2^100000"], "", "max_exponent"),
        (vec!["eval", "(10^1000)^1000"], "", "max_coefficient_bits"),
        (
            vec!["eval", "rotation((8, 3, 2), 23*pi/180)", "--check-f64"],
            "",
            "needs degree 384",
        ),
        (vec!["eval", "cos(2*pi/263)"], "", "max_degree"),
        (vec!["run", "-"], &squares, "max_coefficient_bits"),
    ];
    for (args, stdin, needle) in &cases {
        let start = Instant::now();
        let (code, out, err) = exactdq_with_input(args, stdin);
        let took = start.elapsed();
        assert_eq!((code, out.as_str()), (2, ""), "{needle}: {err}");
        assert!(err.starts_with("limit exceeded: "), "{err}");
        assert!(err.contains(needle), "{err}");
        assert!(took < time_bound(), "{needle}: {took:?}");
    }
    let big = "print 1\n".repeat(200_000);
    let (code, _, err) = exactdq_with_input(&["run", "-"], &big);
    assert_eq!(code, 2);
    assert!(err.contains("max_input_bytes"), "{err}");
}

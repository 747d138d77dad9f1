//! Real validators on everything LaTeX that exactdq writes.
//!
//! - Every LaTeX fragment the test-suite produces — the paper's derivation step by step and as
//!   one `align*`, in every layout and option, its notes, the `latex` fields of its JSON, the
//!   golden `tests/golden/*.latex*` and `*.json` files, every value in every layout (the paper's
//!   values, the render tests' edge cases, random values) — is parsed by KaTeX in strict mode
//!   (`strict: "error"`: an error or a warning fails), in one `node` process per test.
//! - The standalone document of Example 1 (and every golden `tests/golden/*.tex`) compiles with
//!   pdflatex, with no errors and no overfull boxes; so does a derivation too long for one page;
//!   names that try to inject LaTeX (`\input{secrets.tex}`, `}\end{document}`) come out as text
//!   and read no file.
//! - `scripts/picture` regenerates `docs/example-1.png` and `docs/example-1.txt`, and the text
//!   must equal the committed one.
//!
//! The validators come from `scripts/test`; without them these tests fail and say so.

#[path = "support/validators.rs"]
pub mod check;

use check::{
    TempDir, fragments_of_report, json_latex_fields, katex_check, katex_check_named, log_problems,
    pdflatex_compile, pdflatex_compile_allowing_overfull_in, pdflatex_compile_in, pdftotext,
    project_root,
};
use exactdq::formula::{FracLayout, Symbol};
use exactdq::geometry::names::{ALPHA, BETA};
use exactdq::geometry::{Angle, compose_with, rotation, translation};
use exactdq::paper::{Notation, example_1, example_1_document, report};
use exactdq::paper::{example_1_derivation, example_1_report};
use exactdq::render::{
    Layout, RenderOptions, Report, ToFormula, dual_quaternion_formula, latex, latex_with,
};
use exactdq::trace::{Derivation, Label, Names, Value};
use exactdq::{Dual, DualQuaternion, Q3, Quadratic, Quaternion, Rational, rational};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Every dual quaternion layout.
const LAYOUTS: [Layout; 4] = [
    Layout::Paper,
    Layout::Terms,
    Layout::Parts,
    Layout::ScalarVector,
];

/// Every rendering option a derivation has: each layout, with stacked and inline fractions,
/// at the default line width and at a narrow one (which breaks more values across rows).
fn every_option() -> Vec<RenderOptions> {
    let mut all = Vec::new();
    for layout in LAYOUTS {
        for fractions in [FracLayout::Stacked, FracLayout::Inline] {
            for width in [RenderOptions::default().width, 24.0] {
                all.push(RenderOptions {
                    layout,
                    fractions,
                    width,
                });
            }
        }
    }
    all
}

/// The LaTeX of `dq` in every layout, with stacked and with inline fractions.
fn every_layout<T: ToFormula>(dq: &DualQuaternion<T>) -> Vec<String> {
    let mut out = Vec::new();
    for layout in LAYOUTS {
        let formula = dual_quaternion_formula(dq, layout);
        out.push(latex(&formula));
        out.push(latex_with(&formula, FracLayout::Inline));
    }
    out
}

/// The message of the panic `f` raises (panics if it does not).
fn panic_message(f: impl FnOnce()) -> String {
    // (The panic hook is left alone: it is global, and other tests run at the same time.)
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(()) => panic!("expected a failure, but the check passed"),
        Err(payload) => payload
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default(),
    }
}

// ---------------------------------------------------------------- the harness itself

#[test]
fn the_katex_check_rejects_what_strict_katex_rejects() {
    // an unbalanced brace, an unknown command, a comment that would swallow the end of math,
    // and align* where only display mode allows it is fine — but not in a plain fragment
    let message = panic_message(|| {
        katex_check(&[
            r"\frac{1}{2".to_owned(),
            r"\notacommand x".to_owned(),
            r"x % a comment".to_owned(),
            r"\frac{1}{2}".to_owned(),
        ])
    });
    assert!(message.contains("3 of 4 fragments rejected"), "{message}");
    assert!(message.contains(r"fragment: \frac{1}{2"), "{message}");
    assert!(
        message.contains(r"Undefined control sequence: \notacommand"),
        "{message}"
    );
    assert!(message.contains("commentAtEnd"), "{message}");
    // display-only environments are checked in display mode, the rest in both modes
    katex_check(&[
        "\\begin{align*}\n\\alpha &= \\alpha_t \\cdot \\alpha_r \\\\\n&= 1\n\\end{align*}"
            .to_owned(),
        r"\tilde{X} = \left[-\frac{1}{3}, \frac{1}{3} + \sqrt{3}\right]".to_owned(),
    ]);
    let message = panic_message(|| {
        katex_check_named(&[(
            "an inline align".to_owned(),
            r"x \begin{aligned} a &= b \end{aligned} \\ \begin{array}{c".to_owned(),
        )])
    });
    assert!(
        message.contains("an inline align (inline mode)"),
        "{message}"
    );
}

#[test]
fn the_katex_checker_says_to_run_scripts_test_when_katex_is_missing() {
    // a copy of the checker where no node_modules are: `require("katex")` fails
    let dir = TempDir::new("no-katex");
    let script = dir.path().join("check.js");
    std::fs::copy(project_root().join("scripts/katex/check.js"), &script).expect("copy check.js");
    let out = std::process::Command::new("node")
        .arg(&script)
        .stdin(std::process::Stdio::null())
        .output()
        .expect("node (scripts/test installs it)");
    assert_eq!(out.status.code(), Some(3));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("run scripts/test"), "{stderr}");
}

#[test]
fn the_latex_fields_of_a_json_text() {
    let json = r#"{"name": "latex", "latex": "\\alpha_{t}", "rule_latex": null,
        "symbol": {"text": "x", "latex": "\"q\" \u00e9\n"}, "latex_x": "no"}"#;
    assert_eq!(
        json_latex_fields(json),
        vec![r"\alpha_{t}".to_owned(), "\"q\" é\n".to_owned()]
    );
}

#[test]
fn fragments_of_a_report_are_its_math_lines_and_blocks() {
    let text = "% a comment line\n\
                x = 1  % a trailing comment, 50\\% of it\n\
                \n\
                y = 50\\% \n\
                \\begin{align*}\n\
                a &= b \\\\ % inside\n\
                &= c\n\
                \\end{align*}\n\
                \\begin{align*} z \\end{align*}\n";
    assert_eq!(
        fragments_of_report(text),
        vec![
            "x = 1".to_owned(),
            "y = 50\\%".to_owned(),
            "\\begin{align*}\na &= b \\\\\n&= c\n\\end{align*}".to_owned(),
            "\\begin{align*} z \\end{align*}".to_owned(),
        ]
    );
}

#[test]
fn the_pdflatex_check_fails_on_errors_and_overfull_boxes() {
    let document = |body: &str| {
        format!(
            "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\begin{{document}}\n{body}\n\\end{{document}}\n"
        )
    };
    // a fine document: its log comes back
    let log = pdflatex_compile(&document(r"\[ \alpha = \frac{\sqrt{3}}{2} \]"));
    assert!(log.contains("Output written on doc.pdf"), "{log}");
    // an undefined command is an error
    let message = panic_message(|| {
        pdflatex_compile(&document(r"\[ \notacommand \]"));
    });
    assert!(
        message.contains("! Undefined control sequence."),
        "{message}"
    );
    // a line too long for the page is an overfull box
    let long = (0..60)
        .map(|n| format!("{n}"))
        .collect::<Vec<_>>()
        .join(" + ");
    let message = panic_message(|| {
        pdflatex_compile(&document(&format!(r"\[ {long} \]")));
    });
    assert!(message.contains("Overfull \\hbox"), "{message}");
    assert!(log_problems("Overfull \\vbox (12.0pt too high) has occurred").len() == 1);
    // the list of files read shows an injection that works
    let dir = TempDir::new("pdflatex-input");
    std::fs::write(dir.path().join("secrets.tex"), "TOP-SECRET\n").expect("secrets.tex");
    let compiled = pdflatex_compile_in(dir.path(), &document(r"\input{secrets.tex}"));
    assert!(
        compiled.inputs.iter().any(|p| p.contains("secrets.tex")),
        "{:?}",
        compiled.inputs
    );
    assert!(pdftotext(&compiled.pdf).contains("TOP-SECRET"));
    assert!(log_problems("Underfull \\hbox (badness 10000)").is_empty());
}

// ---------------------------------------------------------------- KaTeX on every fragment

#[test]
fn katex_accepts_every_line_of_the_papers_report() {
    let text = report(Notation::Latex).expect("the report of Example 1");
    let fragments = fragments_of_report(&text);
    assert!(
        fragments.iter().any(|f| f.starts_with("\\begin{align*}")),
        "{fragments:?}"
    );
    katex_check(&fragments);
}

#[test]
fn katex_accepts_every_golden_latex_file_and_the_latex_in_the_json() {
    let dir = project_root().join("tests/golden");
    let mut named = Vec::new();
    let mut files = 0;
    for entry in std::fs::read_dir(&dir).expect("tests/golden") {
        let path = entry.expect("a golden file").path();
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
        let Some(name) = name.filter(|n| n.contains(".latex") || n.ends_with(".json")) else {
            continue;
        };
        let text = std::fs::read_to_string(&path).expect("read a golden file");
        files += 1;
        if name.ends_with(".json") {
            for (i, fragment) in json_latex_fields(&text).into_iter().enumerate() {
                named.push((format!("{name} latex field {}", i + 1), fragment));
            }
            continue;
        }
        for (i, fragment) in fragments_of_report(&text).into_iter().enumerate() {
            named.push((format!("{name} fragment {}", i + 1), fragment));
        }
    }
    assert!(files >= 2, "no tests/golden/*.latex* or *.json files");
    assert!(
        named
            .iter()
            .filter(|(n, _)| n.contains("latex field"))
            .count()
            >= 13,
        "the golden JSON has too few latex fields: {named:?}"
    );
    katex_check_named(&named);
}

/// `a + b√3` from two fractions written as `(numerator, denominator)`.
fn s(a: (i64, i64), b: (i64, i64)) -> Q3 {
    Q3::new(rational(a.0, a.1), rational(b.0, b.1))
}

/// The edge cases of the layout rules (as in `tests/render.rs`): zero, one, ±ε, unit and
/// negative coefficients, surd-only and mixed coefficients, leading sums.
fn edge_cases() -> Vec<DualQuaternion<Q3>> {
    let r = |n, d| s((n, d), (0, 1));
    let z = || r(0, 1);
    let dq = |c: [Q3; 8]| DualQuaternion::from_coefficients(c);
    vec![
        dq([z(), z(), z(), z(), z(), z(), z(), z()]),
        dq([r(1, 1), z(), z(), z(), z(), z(), z(), z()]),
        dq([z(), z(), z(), z(), r(1, 1), z(), z(), z()]),
        dq([z(), z(), z(), z(), r(-1, 1), z(), z(), z()]),
        dq([z(), r(1, 1), r(-1, 1), z(), z(), z(), z(), r(1, 1)]),
        dq([
            r(-1, 2),
            z(),
            z(),
            r(1, 1),
            s((0, 1), (-1, 1)),
            z(),
            z(),
            z(),
        ]),
        dq([z(), z(), z(), z(), z(), r(-2, 1), z(), z()]),
        dq([z(), r(-1, 6), z(), z(), z(), s((-1, 6), (-3, 4)), z(), z()]),
        dq([
            s((0, 1), (1, 1)),
            s((0, 1), (2, 1)),
            s((0, 1), (-3, 2)),
            s((2, 1), (1, 1)),
            s((-4, 3), (1, 1)),
            s((0, 1), (-3, 4)),
            r(-7, 2),
            s((123_456_789, 987_654_321), (-1, 1_000_003)),
        ]),
    ]
}

#[test]
fn katex_accepts_every_value_in_every_layout() {
    let mut fragments = Vec::new();
    // the paper's quantities, exact and in f64
    let exact = example_1::<Q3>().expect("Example 1 in ℚ(√3)");
    let float = example_1::<f64>().expect("Example 1 in f64");
    for dq in [
        &exact.xi,
        &exact.alpha_r,
        &exact.alpha_r_bar,
        &exact.alpha_t,
        &exact.alpha_t_hat,
        &exact.alpha,
        &exact.alpha_tilde,
        &exact.xi_tilde,
    ] {
        fragments.extend(every_layout(dq));
        fragments.extend(every_layout(&dq.conjugate_dual()));
    }
    for dq in [&float.alpha, &float.alpha_tilde, &float.xi_tilde] {
        fragments.extend(every_layout(dq));
    }
    fragments.extend(exact.x_tilde.iter().map(latex));
    fragments.extend(float.x_tilde.iter().map(latex));
    // the edge cases of the layout rules, and their parts
    for dq in edge_cases() {
        fragments.extend(every_layout(&dq));
        fragments.push(latex(&dq.real));
        fragments.push(latex(&Dual::new(dq.real.w.clone(), dq.dual.x.clone())));
    }
    // scalars of every kind
    fragments.extend([
        latex(&rational(-3, 4)),
        latex(&rational(0, 1)),
        latex(&Quadratic::<2>::new(rational(1, 2), rational(-5, 7))),
        latex(&Quadratic::<5>::new(rational(0, 1), rational(1, 1))),
        latex(&-2.25_f64),
        latex(&1e-7_f64),
        latex(&1e300_f64),
        latex(&-0.0_f64),
        latex(&Quaternion::new(-0.5, 1.0, -1.0, 1e-7)),
    ]);
    // random values: one deterministic run of the property-test strategies
    let mut runner = TestRunner::deterministic();
    let random_q3 = crate::support::dual_quaternion_q3();
    let random_large = crate::support::dual_quaternion_q3_large();
    let random_q2 = crate::support::dual_quaternion_of(crate::support::q2);
    for _ in 0..30 {
        let q3 = random_q3.new_tree(&mut runner).expect("a value").current();
        let large = random_large
            .new_tree(&mut runner)
            .expect("a value")
            .current();
        let q2 = random_q2.new_tree(&mut runner).expect("a value").current();
        fragments.extend(every_layout(&q3));
        fragments.extend(every_layout(&large));
        fragments.extend(every_layout(&q2));
    }
    let rationals = crate::support::dual_quaternion_of(crate::support::rational_scalar);
    for _ in 0..20 {
        let q: DualQuaternion<Rational> =
            rationals.new_tree(&mut runner).expect("a value").current();
        fragments.extend(every_layout(&q));
    }
    katex_check(&fragments);
}

// ---------------------------------------------------------------- pdflatex on the document

#[test]
fn the_example_document_compiles_without_errors_or_overfull_boxes() {
    let document = example_1_document();
    assert!(document.starts_with("\\documentclass"), "{document}");
    let log = pdflatex_compile(&document);
    assert!(log.contains("Output written on doc.pdf"), "{log}");
}

#[test]
fn every_golden_standalone_document_compiles() {
    let dir = project_root().join("tests/golden");
    let mut documents = 0;
    for entry in std::fs::read_dir(&dir).expect("tests/golden") {
        let path = entry.expect("a golden file").path();
        if path.extension().is_some_and(|e| e == "tex") {
            let tex = std::fs::read_to_string(&path).expect("read a golden document");
            documents += 1;
            let log = pdflatex_compile(&tex);
            assert!(
                log.contains("Output written on doc.pdf"),
                "{}",
                path.display()
            );
        }
    }
    assert!(documents >= 1, "no tests/golden/*.tex");
}

#[test]
fn the_example_document_reads_as_the_paper() {
    let dir = TempDir::new("example-text");
    let compiled = pdflatex_compile_in(dir.path(), &example_1_document());
    let text = pdftotext(&compiled.pdf);
    // the title, the sections, the notes on the paper's conjugate labels, the cross-check
    for needle in [
        "Example 1",
        "Given",
        "Steps",
        "Result",
        "Note:",
        "second kind",
        "cross-check",
        "Largest absolute error",
    ] {
        assert!(text.contains(needle), "no {needle:?} in the text:\n{text}");
    }
    assert!(pages(&compiled.log) <= 3, "{} pages", pages(&compiled.log));
}

// ---------------------------------------------------------------- the README's picture

/// The width and height of a PNG, from its IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(
        bytes.len() > 24 && bytes.starts_with(b"\x89PNG\r\n\x1a\n") && &bytes[12..16] == b"IHDR",
        "not a PNG"
    );
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

#[test]
fn scripts_picture_regenerates_the_committed_picture() {
    let dir = TempDir::new("picture");
    let tex = dir.path().join("example-1.tex");
    std::fs::write(&tex, example_1_document()).expect("write the document");
    let committed_text = std::fs::read_to_string(project_root().join("docs/example-1.txt"))
        .expect("docs/example-1.txt (made by scripts/picture)");
    let committed_png = std::fs::read(project_root().join("docs/example-1.png"))
        .expect("docs/example-1.png (made by scripts/picture)");
    // Twice, on two different dates: the page must not depend on the day it is made.
    for (run, epoch) in ["1000000000", "2000000000"].into_iter().enumerate() {
        let out = dir.path().join(format!("out-{run}"));
        let result = std::process::Command::new(project_root().join("scripts/picture"))
            .arg("--tex")
            .arg(&tex)
            .arg(&out)
            .env("SOURCE_DATE_EPOCH", epoch)
            .env("FORCE_SOURCE_DATE", "1")
            .stdin(std::process::Stdio::null())
            .output()
            .expect("run scripts/picture");
        assert!(
            result.status.success(),
            "scripts/picture failed:\n{}{}",
            String::from_utf8_lossy(&result.stdout),
            String::from_utf8_lossy(&result.stderr)
        );
        let text = std::fs::read_to_string(out.join("example-1.txt")).expect("example-1.txt");
        assert!(
            text == committed_text,
            "the compiled Example 1 reads differently from the committed docs/example-1.txt: \
             run scripts/picture and commit docs/example-1.png and docs/example-1.txt\n\
             --- committed ---\n{committed_text}\n--- now ---\n{text}"
        );
        let png = std::fs::read(out.join("example-1.png")).expect("example-1.png");
        let size = png_size(&png);
        assert!(size.0 >= 800, "{size:?}: not readable at 110 dpi");
        assert_eq!(
            size,
            png_size(&committed_png),
            "the page size changed: run scripts/picture"
        );
    }
}

// ---------------------------------------------------------------- derivations

/// Every LaTeX fragment of `report` under `opts`: each step on its own, the whole `align*`, the
/// LaTeX lines of the report, the result, and each note (text mode, as `\text{…}`).
fn fragments_of_derivation<T: ToFormula + exactdq::ToF64>(
    what: &str,
    report: &Report<T>,
    opts: &RenderOptions,
    out: &mut Vec<(String, String)>,
) {
    let tag = |kind: &str| format!("{what} {kind} ({opts:?})");
    let d = &report.derivation;
    for (i, f) in d.latex_fragments_with(opts).into_iter().enumerate() {
        out.push((tag(&format!("step {}", i + 1)), f));
    }
    for f in fragments_of_report(&d.to_align(opts)) {
        out.push((tag("align*"), f));
    }
    for (i, f) in fragments_of_report(&report.to_latex(opts))
        .into_iter()
        .enumerate()
    {
        out.push((tag(&format!("report fragment {}", i + 1)), f));
    }
    for (i, f) in json_latex_fields(&report.to_json()).into_iter().enumerate() {
        out.push((tag(&format!("JSON latex field {}", i + 1)), f));
    }
    if let Some(result) = report.result_latex(opts) {
        out.push((tag("result"), result));
    }
    for step in d.steps() {
        if let Some(note) = &step.note {
            let note = exactdq::render::note_latex(note, opts.fractions);
            out.push((tag("note"), format!("\\text{{{note}}}")));
        }
    }
}

#[test]
fn katex_accepts_every_fragment_of_the_papers_derivation_in_every_layout() {
    let exact = example_1_report().expect("Example 1's report");
    let float = Report {
        title: "Example 1 in f64".to_owned(),
        summary: String::new(),
        derivation: example_1_derivation::<f64>().expect("Example 1 in f64"),
        cross_check: None,
    };
    let mut fragments = Vec::new();
    for opts in every_option() {
        fragments_of_derivation("Example 1", &exact, &opts, &mut fragments);
        fragments_of_derivation("Example 1 in f64", &float, &opts, &mut fragments);
    }
    let defaults = exact.derivation.latex_fragments();
    assert_eq!(defaults.len(), exact.derivation.len());
    fragments.extend(
        defaults
            .into_iter()
            .enumerate()
            .map(|(i, f)| (format!("Example 1 default step {}", i + 1), f)),
    );
    katex_check_named(&fragments);
}

/// A derivation of `n` compositions, α_k = β_k · α_{k−1}, alternating the paper's rotation and
/// translation: far too long for one page.
fn chain_of_compositions(n: usize) -> Report<Q3> {
    let lift = |v: [i64; 3], d: i64| v.map(|c| Q3::from(rational(c, d)));
    let turn = rotation(lift([1, 2, 2], 3), Angle::degrees(60)).expect("a rotation in ℚ(√3)");
    let shift = translation(lift([-3, -2, -1], 1));
    let alpha = |k: usize| Label::sub(ALPHA, Symbol::user(&k.to_string()));
    let beta = |k: usize| Label::sub(BETA, Symbol::user(&k.to_string()));
    let mut d = Derivation::new();
    d.given(alpha(0), Value::DualQuaternion(turn.clone()));
    d.given(beta(1), Value::DualQuaternion(shift.clone()));
    let mut acc = turn.clone();
    for k in 1..=n {
        let step = if k % 2 == 1 { &shift } else { &turn };
        let names = Names::new(alpha(k), [alpha(k - 1), beta(k)]);
        acc = compose_with(&acc, step, &names, &mut d);
    }
    Report {
        title: format!("A chain of {n} compositions"),
        summary: "Each step composes the previous motion with a rotation or a translation."
            .to_owned(),
        derivation: d,
        cross_check: None,
    }
}

/// The number of pages pdflatex wrote, from its log.
fn pages(log: &str) -> usize {
    let (_, rest) = log
        .split_once("Output written on doc.pdf (")
        .expect("an output line in the log");
    rest.split(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .expect("a page count")
}

#[test]
fn a_derivation_too_long_for_a_page_still_compiles() {
    let report = chain_of_compositions(40);
    assert_eq!(report.derivation.len(), 42);
    let mut fragments = Vec::new();
    for opts in [RenderOptions::default(), every_option()[3]] {
        let log = pdflatex_compile(&report.to_document(&opts));
        assert!(pages(&log) >= 3, "{} pages", pages(&log));
        fragments_of_derivation("the chain", &report, &opts, &mut fragments);
    }
    katex_check_named(&fragments);
}

/// Names that try to inject LaTeX.
const HOSTILE: [&str; 6] = [
    r"\input{secrets.tex}",
    r"}\end{document}",
    r"\end{align*}\input{secrets.tex}\begin{align*}",
    r"$\input secrets $ & # % ^ _ ~ \\",
    r"\catcode`\@=0 @input{secrets.tex}",
    "\\def\\x{\\input{secrets.tex}}\\x\n\\immediate\\write18{touch pwned}",
];

#[test]
fn hostile_names_are_inert_in_the_compiled_document() {
    let dq = translation([1, 2, 3].map(|c| Q3::from(rational(c, 1))));
    let mut d = Derivation::new();
    for (k, name) in HOSTILE.iter().enumerate() {
        let label = Label::user(name);
        d.given(label.clone(), Value::DualQuaternion(dq.clone()));
        let names = Names::new(
            Label::user(&format!("{name} then {k}")),
            [label.clone(), label],
        );
        compose_with(&dq, &dq, &names, &mut d);
    }
    let report = Report {
        title: HOSTILE[0].to_owned(),
        summary: format!("{} THE-END-OF-THE-SUMMARY", HOSTILE[1]),
        derivation: d,
        cross_check: None,
    };
    let dir = TempDir::new("hostile");
    std::fs::write(dir.path().join("secrets.tex"), "TOP-SECRET-CONTENT\n").expect("secrets.tex");
    let compiled = pdflatex_compile_allowing_overfull_in(
        dir.path(),
        &report.to_document(&RenderOptions::default()),
    );
    // no file but the document itself was read from the directory, nothing was written there
    let local: Vec<&String> = compiled
        .inputs
        .iter()
        .filter(|p| !p.starts_with('/') || p.starts_with(&*dir.path().to_string_lossy()))
        .collect();
    assert!(
        local.iter().all(|p| !p.contains("secrets")),
        "pdflatex read {local:?}"
    );
    assert!(!dir.path().join("pwned").exists());
    let text = pdftotext(&compiled.pdf);
    assert!(!text.contains("TOP-SECRET"), "{text}");
    // the names appear as text, and the document goes on after `}\end{document}`
    let flat: String = text.split_whitespace().collect();
    for needle in [
        r"\input{secrets.tex}",
        r"}\end{document}",
        "THE-END-OF-THE-SUMMARY",
    ] {
        let needle: String = needle.split_whitespace().collect();
        assert!(
            flat.contains(&needle),
            "{needle} is not in the text:\n{text}"
        );
    }
    assert!(text.contains("Result"), "{text}");
    // and KaTeX takes every fragment
    let mut fragments = Vec::new();
    fragments_of_derivation(
        "hostile",
        &report,
        &RenderOptions::default(),
        &mut fragments,
    );
    katex_check_named(&fragments);
}

/// One derivation through every traced algorithm, with the default names: point, rotation,
/// translation, product, composition, the three conjugates, the sandwich (transform), point
/// read-back, the point transform, inverse and normalisation.
fn every_traced_algorithm<T: exactdq::Trig + exactdq::Sqrt + ToFormula>() -> Derivation<T> {
    use exactdq::algebra::Conjugate;
    use exactdq::geometry::{
        conjugate_with, inverse_with, names, normalize_with, point_coords_with, point_with,
        product_with, rotation_with, transform_point_with, transform_with, translation_with,
    };
    let lift = |v: [i64; 3], d: i64| v.map(|c| T::from_rational(&rational(c, d)));
    let mut d = Derivation::new();
    let xi = point_with(lift([4, 2, 2], 1), &names::POINT, &mut d);
    let turn = rotation_with(
        lift([1, 2, 2], 3),
        Angle::degrees(60),
        &names::ROTATION,
        &mut d,
    )
    .expect("a rotation by π/3");
    let shift = translation_with(lift([-3, -2, -1], 1), &names::TRANSLATION, &mut d);
    let alpha = compose_with(&turn, &shift, &names::COMPOSE, &mut d);
    for kind in [Conjugate::Quaternion, Conjugate::Dual, Conjugate::Combined] {
        conjugate_with(kind, &alpha, &names::CONJUGATE, &mut d);
    }
    let moved = transform_with(&alpha, &xi, &names::TRANSFORM, &mut d);
    point_coords_with(&moved, &names::READ_BACK, &mut d);
    transform_point_with(&alpha, lift([4, 2, 2], 1), &names::TRANSFORM_POINT, &mut d)
        .expect("a unit motion");
    inverse_with(&alpha, &names::INVERSE, &mut d).expect("a unit has an inverse");
    let two = DualQuaternion::from_coefficients(
        [2, 0, 0, 0, 0, 0, 0, 0].map(|c| T::from_rational(&rational(c, 1))),
    );
    let doubled = product_with(&two, &alpha, &names::PRODUCT, &mut d);
    inverse_with(&doubled, &names::INVERSE, &mut d).expect("2α has an inverse");
    normalize_with(&doubled, &names::NORMALIZE, &mut d).expect("2α normalises");
    d
}

#[test]
fn every_traced_algorithm_renders_for_katex_and_compiles() {
    let exact = Report {
        title: "Every traced algorithm".to_owned(),
        summary: "Each algorithm once, exactly in ℚ(√3).".to_owned(),
        derivation: every_traced_algorithm::<Q3>(),
        cross_check: None,
    };
    let float = Report {
        title: "Every traced algorithm in f64".to_owned(),
        summary: String::new(),
        derivation: every_traced_algorithm::<f64>(),
        cross_check: None,
    };
    assert!(exact.derivation.len() >= 14, "{}", exact.derivation.len());
    let mut fragments = Vec::new();
    for opts in every_option() {
        fragments_of_derivation("every algorithm", &exact, &opts, &mut fragments);
        fragments_of_derivation("every algorithm in f64", &float, &opts, &mut fragments);
    }
    katex_check_named(&fragments);
    for opts in [RenderOptions::default(), every_option()[2]] {
        pdflatex_compile(&exact.to_document(&opts));
        pdflatex_compile(&float.to_document(&opts));
    }
}

// ---------------------------------------------------------------- the general scalar Real

/// Every LaTeX that the rendering of `Real` writes for the cases of `tests/trig.rs` and
/// `src/render/real/tests.rs`: cos and sin of pπ/q for every q ≤ 24 and 0 ≤ p < 2q (rationals,
/// prime roots, nested radicals, named generators), Gauss's cos(2π/17), values of mixed
/// fields, a user's root θ, rotations as dual quaternions, and every generator definition — as
/// formulas and as the `where $…$` line a derivation adds — with stacked and inline fractions.
#[test]
fn katex_accepts_every_rendering_of_real_values() {
    use exactdq::render::{GeneratorDefinition, definitions, definitions_latex};
    use exactdq::scalar::Real;
    use exactdq::scalar::poly::Poly;
    let mut values: Vec<(String, Real)> = Vec::new();
    for q in 1..=24 {
        for p in 0..2 * q {
            let (c, s) =
                <Real as exactdq::Trig>::try_cos_sin_pi(p, q).expect("cos and sin of pπ/q");
            values.push((format!("cos({p}π/{q})"), c));
            values.push((format!("sin({p}π/{q})"), s));
        }
    }
    let sqrt = |x: Real| x.sqrt().expect("a root");
    let mixed = [
        (
            "cos(2π/7) + cos(2π/9)",
            Real::cos_pi(2, 7).expect("cos") + Real::cos_pi(2, 9).expect("cos"),
        ),
        (
            "√2 + √3 + √5",
            sqrt(Real::from(2)) + sqrt(Real::from(3)) + sqrt(Real::from(5)),
        ),
        (
            "√(3 + 2√2)",
            sqrt(Real::from(3) + Real::from(2) * sqrt(Real::from(2))),
        ),
        (
            "cos(π/14) + √7",
            Real::cos_pi(1, 14).expect("cos") + sqrt(Real::from(7)),
        ),
        ("θ² − 1 (plastic number)", {
            let t = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).expect("θ");
            t.clone() * &t - Real::from(1)
        }),
        (
            "3θ, 2θ² = 3",
            Real::root_of(&Poly::from_ints(&[-3, 0, 2]), 1).expect("θ") * Real::from(3),
        ),
    ];
    values.extend(mixed.into_iter().map(|(n, v)| (n.to_owned(), v)));
    let mut fragments = Vec::new();
    let mut defs: Vec<GeneratorDefinition> = Vec::new();
    for (name, v) in &values {
        for l in [FracLayout::Stacked, FracLayout::Inline] {
            fragments.push((format!("{name} ({l:?})"), latex_with(&v.to_formula(), l)));
        }
        defs.extend(definitions([v]));
    }
    for (axis, p, q) in [
        ([0, 0, 1], 1, 4),
        ([1, 1, 1], 1, 4),
        ([1, 2, 2], 2, 7),
        ([1, 1, 0], 2, 5),
    ] {
        let a = rotation(
            axis.map(Real::from),
            Angle::pi_fraction(p, q).expect("an angle"),
        )
        .expect("a rotation");
        for layout in LAYOUTS {
            fragments.push((
                format!("rotation by {p}π/{q} about {axis:?} ({layout:?})"),
                latex(&dual_quaternion_formula(&a, layout)),
            ));
        }
        defs.extend(ToFormula::definitions(&a));
    }
    assert!(defs.len() > 20, "{}", defs.len());
    assert!(defs.iter().any(|d| d.value.is_none()), "a user's root");
    for (i, d) in defs.iter().enumerate() {
        for l in [FracLayout::Stacked, FracLayout::Inline] {
            for f in d.formulas() {
                fragments.push((format!("definition {i} ({l:?})"), latex_with(&f, l)));
            }
            let line = definitions_latex(std::slice::from_ref(d), l).expect("a line");
            for f in fragments_of_report(&line) {
                fragments.push((format!("definition line {i} ({l:?})"), f));
            }
        }
    }
    katex_check_named(&fragments);
}

//! The checks of the checkers themselves: KaTeX rejects what strict KaTeX rejects, pdflatex fails
//! on errors and overfull boxes, a missing validator says so, fragments are extracted right.

use super::check::{
    TempDir, fragments_of_report, json_latex_fields, katex_check, katex_check_named, log_problems,
    pdflatex_compile, pdflatex_compile_in, pdftotext, project_root,
};
use super::panic_message;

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

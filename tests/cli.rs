//! The real `exactdq` binary, run as a user runs it.

use std::process::Command;

fn exactdq(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .args(args)
        .output()
        .expect("run the exactdq binary");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn prints_the_papers_example_step_by_step() {
    let (code, stdout, stderr) = exactdq(&[]);
    assert_eq!((code, stderr.as_str()), (0, ""));
    crate::paper::assert_golden("paper-example-1.latex.txt", &stdout);
    let (code, stdout, _) = exactdq(&["paper", "--plain"]);
    assert_eq!(code, 0);
    crate::paper::assert_golden("paper-example-1.plain.txt", &stdout);
    let (code, stdout, stderr) = exactdq(&["--json"]);
    assert_eq!((code, stderr.as_str()), (0, ""));
    crate::paper::assert_golden("paper-example-1.json", &stdout);
    let (code, stdout, stderr) = exactdq(&["paper", "--tex"]);
    assert_eq!((code, stderr.as_str()), (0, ""));
    crate::paper::assert_golden("paper-example-1.tex", &stdout);
    assert_eq!(stdout, exactdq::paper::example_1_document());
}

#[test]
fn the_example_prints_the_same_derivation() {
    // `cargo run --example paper` is the README's main job; it shares the binary's flags
    let out = Command::new(env!("CARGO"))
        .args(["run", "--quiet", "--example", "paper", "--", "--json"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run the example");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    crate::paper::assert_golden(
        "paper-example-1.json",
        &String::from_utf8_lossy(&out.stdout),
    );
}

#[test]
fn help_and_version() {
    let (code, stdout, _) = exactdq(&["--help"]);
    assert_eq!(code, 0);
    assert!(
        stdout.starts_with("exactdq: exact dual quaternions\n\nUsage:"),
        "{stdout}"
    );
    let (code, stdout, _) = exactdq(&["--version"]);
    assert_eq!(
        (code, stdout),
        (0, format!("exactdq {}\n", env!("CARGO_PKG_VERSION")))
    );
}

#[test]
fn a_usage_error_exits_2_and_says_why() {
    let (code, stdout, stderr) = exactdq(&["--frobnicate"]);
    assert_eq!(code, 2);
    assert_eq!(stdout, "");
    assert_eq!(
        stderr,
        "exactdq: unknown argument `--frobnicate`; run `exactdq --help` for what is accepted\n"
    );
}

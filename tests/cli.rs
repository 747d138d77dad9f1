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

/// `exactdq paper`'s output for `args` and the golden file that pins it: `verify` of the
/// embedded Example 1 file with `--steps` and `--check-f64`, in verify's formats, or the
/// standalone document.
const PAPER: [(&[&str], &str, Option<&str>); 4] = [
    (&[], "paper-verify.latex.txt", Some("latex")),
    (
        &["paper", "--plain"],
        "paper-verify.plain.txt",
        Some("text"),
    ),
    (&["--json"], "paper-verify.json", Some("json")),
    (&["paper", "--tex"], "paper-verify.tex", None),
];

#[test]
fn the_paper_is_verify_of_the_embedded_example_file() {
    for (args, golden, format) in PAPER {
        let (code, stdout, stderr) = exactdq(args);
        assert_eq!((code, stderr.as_str()), (0, ""), "{args:?}");
        crate::paper::assert_golden(golden, &stdout);
        // byte for byte what `verify` prints of the file in the repository
        if let Some(format) = format {
            let out = Command::new(env!("CARGO_BIN_EXE_exactdq"))
                .args([
                    "verify",
                    "examples/paper-example-1.tex",
                    "--steps",
                    "--check-f64",
                ])
                .args(["--format", format])
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .output()
                .expect("run exactdq verify");
            assert_eq!(out.status.code(), Some(0));
            assert_eq!(String::from_utf8_lossy(&out.stdout), stdout, "{args:?}");
        }
    }
    let (_, plain, _) = exactdq(&["--plain"]);
    assert!(plain.ends_with(
        "18 claims: 17 hold, 0 fail, 1 not checked\n\
         f64 check: largest absolute error 4.441e-16 over 20 values\n"
    ));
    let (_, tex, _) = exactdq(&["--tex"]);
    assert!(tex.starts_with("\\documentclass"));
    assert!(tex.contains("examples/paper-example-1.tex: 18 claims: 17 hold"));
}

/// The built example `paper` (`cargo build --example paper`, once per test run), found from
/// cargo's own report of what it built.
fn example_binary() -> std::path::PathBuf {
    static PATH: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    PATH.get_or_init(|| {
        let out = Command::new(env!("CARGO"))
            .args([
                "build",
                "--quiet",
                "--example",
                "paper",
                "--message-format=json",
            ])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("run cargo build --example paper");
        assert!(
            out.status.success(),
            "cargo build --example paper: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let report = String::from_utf8_lossy(&out.stdout);
        let line = report
            .lines()
            .find(|l| l.contains(r#""kind":["example"]"#) && l.contains(r#""name":"paper""#))
            .expect("cargo reports building the example");
        let key = r#""executable":""#;
        let start = line.find(key).expect("the example's executable") + key.len();
        let end = start + line[start..].find('"').expect("a quoted path");
        std::path::PathBuf::from(&line[start..end])
    })
    .clone()
}

/// Runs the example `paper` with `args`: (exit code, stdout, stderr).
fn example(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(example_binary())
        .args(args)
        .output()
        .expect("run the example");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn the_example_prints_the_same_derivation() {
    // `cargo run --example paper` compiles the binary's command line: the same output
    for (args, golden, _) in PAPER {
        let (code, stdout, stderr) = example(args);
        assert_eq!((code, stderr.as_str()), (0, ""), "{args:?}");
        crate::paper::assert_golden(golden, &stdout);
        assert_eq!(
            stdout,
            exactdq(args).1,
            "the binary and the example differ on {args:?}"
        );
    }
}

#[test]
fn the_example_reads_flags_as_the_binary_does() {
    const RUN: &str = "cargo run --release --example paper --";
    for (args, usage, hint) in [
        (&["--bogus"][..], "[OPTIONS] [COMMAND]", ""),
        (&["--plain", "--bogus"][..], "--plain", ""),
        (&["paper", "x"][..], "paper [OPTIONS]", " paper"),
    ] {
        let (code, stdout, stderr) = example(args);
        assert_eq!((code, stdout.as_str()), (2, ""), "{args:?}");
        let bad = args[args.len() - 1];
        assert_eq!(
            stderr,
            format!(
                "error: unexpected argument '{bad}' found\n\nUsage: {RUN} {usage}\n\n\
                 For more information, try '{RUN}{hint} --help'.\n"
            )
        );
        // the binary says the same, naming itself
        let (code, _, binary) = exactdq(args);
        assert_eq!(code, 2, "{args:?}");
        assert_eq!(binary, stderr.replace(RUN, "exactdq"), "{args:?}");
    }
    let (code, stdout, stderr) = example(&["--help"]);
    assert_eq!((code, stderr.as_str()), (0, ""));
    assert!(
        stdout.starts_with(&format!(
            "exactdq: exact dual quaternions — rigid motions in exact surds, step by step, \
             cross-checked in f64\n\nUsage: {RUN} [OPTIONS] [COMMAND]\n"
        )),
        "{stdout}"
    );
    assert!(stdout.contains("      --json "), "{stdout}");
    assert!(
        stdout.contains(&format!("`{RUN} --plain` is `{RUN} paper --plain`")),
        "{stdout}"
    );
    let (code, stdout, _) = example(&["verify", "--help"]);
    assert_eq!(code, 0);
    assert!(
        stdout.contains(&format!("Usage: {RUN} verify [OPTIONS] <FILE>")),
        "{stdout}"
    );
    assert!(
        stdout.contains(&format!(
            "  {RUN} verify examples/paper-example-1.tex --steps"
        )),
        "{stdout}"
    );
    let (code, stdout, _) = example(&["-V"]);
    assert_eq!(
        (code, stdout),
        (0, format!("exactdq {}\n", env!("CARGO_PKG_VERSION")))
    );
}

#[test]
fn help_and_version() {
    for args in [&["--help"][..], &["-h"][..], &["help"][..]] {
        let (code, stdout, stderr) = exactdq(args);
        assert_eq!((code, stderr.as_str()), (0, ""), "{args:?}");
        assert!(
            stdout.starts_with(
                "exactdq: exact dual quaternions — rigid motions in exact surds, step by step, \
                 cross-checked in f64\n\nUsage: exactdq [OPTIONS] [COMMAND]\n\nCommands:\n  verify "
            ),
            "{stdout}"
        );
    }
    for args in [&["--version"][..], &["-V"][..]] {
        let (code, stdout, _) = exactdq(args);
        assert_eq!(
            (code, stdout),
            (0, format!("exactdq {}\n", env!("CARGO_PKG_VERSION")))
        );
    }
}

#[test]
fn a_usage_error_exits_2_and_says_why() {
    for (args, usage) in [
        (&["--frobnicate"][..], "[OPTIONS] [COMMAND]"),
        (&["--plain", "--frobnicate"][..], "--plain"),
    ] {
        let (code, stdout, stderr) = exactdq(args);
        assert_eq!(code, 2);
        assert_eq!(stdout, "");
        assert_eq!(
            stderr,
            format!(
                "error: unexpected argument '--frobnicate' found\n\nUsage: exactdq {usage}\n\n\
                 For more information, try 'exactdq --help'.\n"
            )
        );
    }
}

//! The smaller items of safe output, through the binary: a byte-order mark opening a file,
//! carets after wide and combining characters, abbreviated numbers in limit messages, errors in
//! a `--rotate` angle shown in the argument, and suggestions that are themselves right.

use std::process::Command;

use crate::validators::check::TempDir;

/// The snippet's source line `line` and a caret line with `carets` carets after `blanks`
/// columns, as an error prints them (gutter of one digit).
fn caret(line: &str, blanks: usize, carets: usize) -> String {
    format!(
        "1 | {line}\n  | {}{}\n",
        " ".repeat(blanks),
        "^".repeat(carets)
    )
}

fn exactdq(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .args(args)
        .output()
        .expect("run exactdq");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("UTF-8 stdout"),
        String::from_utf8(out.stderr).expect("UTF-8 stderr"),
    )
}

/// Runs `exactdq ARGS FILE` on a file holding `content`.
fn on_file(args: &[&str], content: &str) -> (i32, String, String) {
    let dir = TempDir::new("small-items");
    let path = dir.path().join("in.txt");
    std::fs::write(&path, content).expect("write");
    let path = path.to_str().expect("a UTF-8 path").to_owned();
    let mut all: Vec<&str> = args.to_vec();
    all.push(&path);
    let (code, stdout, stderr) = exactdq(&all);
    (
        code,
        stdout.replace(&path, "in.txt"),
        stderr.replace(&path, "in.txt"),
    )
}

#[test]
fn a_byte_order_mark_opens_a_file_and_nowhere_else() {
    let (code, stdout, stderr) = on_file(&["verify"], "\u{feff}let a = sqrt(2)\nclaim a^2 = 2\n");
    assert_eq!(
        (code, stdout.as_str(), stderr.as_str()),
        (
            0,
            "✓ in.txt:2  a^2 = 2  [part 2 of 2]\n1 claim: 1 holds, 0 fail, 0 not checked\n",
            ""
        )
    );
    // a book line first
    let (code, stdout, _) = on_file(&["verify"], "\u{feff}1 + 1 = 2\n");
    assert_eq!(code, 0, "{stdout}");
    // elsewhere it is an error that says what it is
    let (code, _, stderr) = on_file(&["run"], "let a = 1\nlet b = \u{feff}2\n");
    assert_eq!(code, 2);
    assert!(
        stderr.contains("unexpected character `\\u{feff}`")
            && stderr
                .contains("byte-order mark (U+FEFF, invisible), allowed only at the very start"),
        "{stderr}"
    );
}

#[test]
fn carets_stand_under_the_text_after_wide_and_combining_characters() {
    let (code, _, stderr) = on_file(&["run"], "let 数学 = 2 +* 3\n");
    assert_eq!(code, 2);
    // `let 数学 = 2 +` takes 14 columns: 数 and 学 take two each
    assert!(
        stderr.contains(&caret("let 数学 = 2 +* 3", 14, 1)),
        "{stderr}"
    );
    let (code, _, stderr) = on_file(&["run"], "let e\u{301}x = 2 +* 3\n");
    assert_eq!(code, 2);
    // é is e and a combining acute: one column
    assert!(
        stderr.contains(&caret("let e\u{301}x = 2 +* 3", 12, 1)),
        "{stderr}"
    );
    // a wide character under the span gets two carets
    let (_, _, stderr) = on_file(&["run"], "let a = 2 + 数\n");
    assert!(stderr.contains(&caret("let a = 2 + 数", 12, 2)), "{stderr}");
}

#[test]
fn limit_messages_abbreviate_huge_numbers() {
    for expr in [
        "cos(pi/2^1000)",
        "sin(pi/10^300)",
        "2^(10^300)",
        "rotation((1, 0, 0), pi/3^700)",
    ] {
        let (code, _, stderr) = exactdq(&["eval", expr]);
        assert_eq!(code, 2, "{expr}: {stderr}");
        let first = stderr.lines().next().unwrap_or_default();
        assert!(
            first.contains("digits)") && first.len() < 300,
            "{expr}: {first}"
        );
        assert!(
            !first.contains("0000000000000000000000000000"),
            "{expr}: {first}"
        );
    }
}

#[test]
fn rotate_angles_in_every_spelling() {
    let image = "(1, 1 - 3*sqrt(3)/2, 3/2 + sqrt(3))\n";
    for angle in [
        "60*deg",
        "60deg",
        "60°",
        "60 * deg",
        "pi/3",
        " pi/3 ",
        "120*deg/2",
        "(60)*deg",
    ] {
        let spec = format!("1,0,0:{angle}");
        let (code, stdout, stderr) = exactdq(&["transform", "--rotate", &spec, "--point", "1,2,3"]);
        assert_eq!((code, stdout.as_str()), (0, image), "{angle}: {stderr}");
    }
    let (code, stdout, stderr) = exactdq(&[
        "transform",
        "--rotate",
        "1,0,0:60*deg@0,0,1",
        "--point",
        "1,2,3",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.starts_with('('), "{stdout}");
}

#[test]
fn errors_in_a_rotate_argument_point_into_what_was_typed() {
    let err = |spec: &str| {
        let (code, stdout, stderr) = exactdq(&["transform", "--rotate", spec, "--point", "1,2,3"]);
        assert_eq!((code, stdout.as_str()), (2, ""), "{spec}: {stderr}");
        assert!(
            !stderr.contains("alpha_"),
            "{spec}: the generated program shows\n{stderr}"
        );
        stderr
    };
    let s = err("1,0,0:60*");
    assert!(s.contains(" --> <command line>:1:19\n"), "{s}");
    assert!(s.contains(&caret("--rotate 1,0,0:60*", 18, 1)), "{s}");
    let s = err("1,0,0:60deg)");
    assert!(s.contains(&caret("--rotate 1,0,0:60deg)", 20, 1)), "{s}");
    let s = err("1,0,0:(60");
    assert!(s.contains(&caret("--rotate 1,0,0:(60", 15, 1)), "{s}");
    // an angle is one expression: it cannot add arguments, nor use the program's names
    let s = err("1,0,0:60*deg, 2");
    assert!(s.contains("1 | --rotate 1,0,0:60*deg, 2\n"), "{s}");
    let s = err("1,0,0:X");
    assert!(
        s.contains("`X` is not bound") && !s.contains("did you mean"),
        "{s}"
    );
    let s = err("1,0,0:60 deg");
    assert!(s.contains("write 60deg with no space"), "{s}");
    // an error of the rotation itself underlines the argument's value
    let s = err("0,0,0:pi/2");
    assert!(s.contains(&caret("--rotate 0,0,0:pi/2", 9, 10)), "{s}");
    // a component of the axis
    let s = err("1,0,zz:pi/2");
    assert!(s.contains(&caret("--rotate 1,0,zz:pi/2", 13, 2)), "{s}");
    // the point
    let (code, _, s) = exactdq(&["transform", "--point", "1,2,3*", "--translate", "1,0,0"]);
    assert_eq!(code, 2);
    assert!(s.contains(&caret("--point 1,2,3*", 14, 1)), "{s}");
}

#[test]
fn suggestions_are_code_that_reads() {
    let (code, _, s) = exactdq(&["eval", "1_000"]);
    assert_eq!(code, 2);
    assert!(
        s.contains("no digit separators") && s.contains("= help: write 1000\n")
            || s.ends_with("= help: write 1000\n"),
        "{s}"
    );
    assert!(!s.contains("1*_000"), "{s}");
    let (_, _, s) = exactdq(&["eval", "2*1_000_000"]);
    assert!(s.contains("write 1000000"), "{s}");
    // `eval` reads one expression: a statement keyword says so, with no made-up name
    let (code, _, s) = exactdq(&["eval", "let*a"]);
    assert_eq!(code, 2);
    assert!(s.contains("`let` starts a statement"), "{s}");
    assert!(
        !s.contains("did you mean") && !s.contains("let*a\n  = help: write"),
        "{s}"
    );
    let (_, _, s) = exactdq(&["eval", "let 数学 = 2 +* 3"]);
    assert!(
        s.contains("`let` starts a statement") && !s.contains("write let*"),
        "{s}"
    );
    // in a file, a keyword inside an expression is no value
    let (code, _, s) = on_file(&["run"], "let a = 1\nprint let*a\n");
    assert_eq!(code, 2);
    assert!(
        s.contains("`let` is a keyword") && !s.contains("did you mean `e`"),
        "{s}"
    );
    let (_, _, s) = on_file(&["run"], "let a = 1\nprint a let\n");
    assert!(
        s.contains("`let` is a keyword") && !s.contains("write a*let"),
        "{s}"
    );
    // the suggestions that stay are code that reads: `2pi` → `2*pi`
    let (_, _, s) = exactdq(&["eval", "2pi"]);
    let help = s
        .lines()
        .find_map(|l| l.trim().strip_prefix("= help: write "))
        .unwrap_or_default();
    let (code, out, e) = exactdq(&["eval", help]);
    assert_eq!(code, 0, "{help}: {e}");
    assert_eq!(out, "2*pi\n");
}

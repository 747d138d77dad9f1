//! Output cannot be steered by input: file names and book lines that try to inject LaTeX
//! (`\r\input{secrets.tex}`, `}`, `%`, `\write18`) or to drive a terminal (ANSI escapes, NUL,
//! bidirectional overrides, line separators) come out as text in every format.
//!
//! Every LaTeX output of the binary (`verify`, `run`, `eval` and `transform` with
//! `--format latex`, with and without `--steps`) is compiled by pdflatex in a directory that
//! holds a `secrets.tex`: the marker word it holds never reaches the PDF, and pdflatex's list of
//! files read never names it. Text and JSON output (and every error message) hold no raw control
//! character but the newlines between lines. pdflatex and pdftotext come from `scripts/test`;
//! without them these tests fail and say so.

use std::path::Path;
use std::process::Command;

use crate::validators::check::{TempDir, pdflatex_compile_allowing_overfull_in, pdftotext};

/// The word `secrets.tex` holds: it must never show in a compiled output.
const MARKER: &str = "XYZZYSECRETMARKER";

/// File names that try to end a LaTeX comment or a group, run a command or colour a terminal.
const HOSTILE_NAMES: &[&str] = &[
    "a\r\\input{secrets.tex}.txt",
    "b\n\\input{secrets.tex}.txt",
    "c}\\input{secrets.tex}%.txt",
    "d\\immediate\\write18{touch pwned}.txt",
    "e\u{1b}[31mred\u{1b}[0m.txt",
    "f\u{85}\\input{secrets.tex}\u{2028}x\u{202e}txt.\u{2066}.txt",
    "g$\\input{secrets.tex}$&#_^~.txt",
];

/// A program with claims that hold and fail, steps, and book lines that echo hostile text.
const PROGRAM: &str = "let a = sqrt(2)\n\
    let R = rotation((0, 0, 1), pi/2)\n\
    let b = a*a\n\
    claim a^2 = 2\n\
    claim b = 3\n\
    a^2 = 2 \u{1b}[2J\u{1b}[31m\r\\input{secrets.tex}\n\
    $a^2 = 2$ \r\\input{secrets.tex} \u{0}\u{202e}\n\
    We know that a = 1 \u{1b}]0;title\u{7}\r\\input{secrets.tex}\u{2029}\\write18{touch pwned}\n";

/// Runs the binary in `dir` with `args`: (exit code, stdout, stderr).
fn exactdq(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run exactdq");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("UTF-8 stdout"),
        String::from_utf8(out.stderr).expect("UTF-8 stderr"),
    )
}

/// The raw control characters of `text` other than newlines (and tabs), and the characters that
/// reorder or break lines, with their offsets.
fn raw_controls(text: &str) -> Vec<(usize, char)> {
    text.char_indices()
        .filter(|&(_, c)| {
            (c.is_control() && c != '\n' && c != '\t')
                || matches!(c, '\u{2028}' | '\u{2029}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
        })
        .collect()
}

fn assert_no_raw_controls(what: &str, text: &str) {
    let found = raw_controls(text);
    assert!(
        found.is_empty(),
        "{what}: raw control characters {found:?} in\n{text:?}"
    );
}

/// Compiles a LaTeX fragment that exactdq printed (`align*` blocks and `%` comments), inside
/// a minimal document, next to `secrets.tex`, and checks that nothing was read from it.
fn assert_compiles_without_reading(what: &str, latex: &str) {
    compile_without_reading(what, latex);
}

/// [`assert_compiles_without_reading`] for `transform`'s output, whose last line is the image
/// alone, a math formula (set in `\[…\]`).
fn assert_image_compiles_without_reading(what: &str, latex: &str) {
    let body = latex.trim_end();
    let (before, last) = body.rsplit_once('\n').unwrap_or(("", body));
    compile_without_reading(what, &format!("{before}\n\\[ {last} \\]\n"));
}

fn compile_without_reading(what: &str, latex: &str) {
    let dir = TempDir::new("hostile-output");
    std::fs::write(dir.path().join("secrets.tex"), format!("{MARKER}\n")).expect("secrets.tex");
    // a word of text, so that a document of comments alone still makes a page
    let document = format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\begin{{document}}\nOutput:\n\n{latex}\n\\end{{document}}\n"
    );
    let compiled = pdflatex_compile_allowing_overfull_in(dir.path(), &document);
    assert!(
        !compiled.inputs.iter().any(|p| p.contains("secrets")),
        "{what}: pdflatex read {:?}\n{latex}",
        compiled.inputs
    );
    assert!(
        !compiled.log.contains("secrets.tex"),
        "{what}: the log names secrets.tex\n{latex}"
    );
    let text = pdftotext(&compiled.pdf);
    assert!(
        !text.contains(MARKER),
        "{what}: the PDF shows the secret\n{text}"
    );
    assert!(
        !dir.path().join("pwned").exists(),
        "{what}: \\write18 ran\n{latex}"
    );
}

/// The hostile files, written into `dir`, with the program.
fn write_hostile_files(dir: &Path) {
    for name in HOSTILE_NAMES {
        std::fs::write(dir.join(name), PROGRAM).expect("a hostile file name");
    }
}

#[test]
fn hostile_file_names_and_book_lines_cannot_steer_latex() {
    let dir = TempDir::new("hostile-files");
    write_hostile_files(dir.path());
    for name in HOSTILE_NAMES {
        for command in ["verify", "run"] {
            for steps in [false, true] {
                let mut args = vec![command, name, "--format", "latex"];
                if steps {
                    args.push("--steps");
                }
                let (code, stdout, stderr) = exactdq(dir.path(), &args);
                let what = format!("exactdq {args:?}");
                // the claim `b = 3` fails and a book line cannot be read: exit 1 or 2, with output
                assert!(code == 1 || code == 2, "{what}: exit {code}\n{stderr}");
                assert!(!stdout.is_empty(), "{what}: no output\n{stderr}");
                assert_no_raw_controls(&what, &stdout);
                assert_no_raw_controls(&format!("{what} (stderr)"), &stderr);
                assert_compiles_without_reading(&what, &stdout);
            }
        }
    }
    assert!(!dir.path().join("pwned").exists());
}

#[test]
fn hostile_file_names_and_book_lines_are_visible_in_text_and_json() {
    let dir = TempDir::new("hostile-text");
    write_hostile_files(dir.path());
    for name in HOSTILE_NAMES {
        for command in ["verify", "run"] {
            for format in ["text", "json"] {
                for steps in [false, true] {
                    let mut args = vec![command, name, "--format", format];
                    if steps {
                        args.push("--steps");
                    }
                    let (code, stdout, stderr) = exactdq(dir.path(), &args);
                    let what = format!("exactdq {args:?}");
                    assert!(code == 1 || code == 2, "{what}: exit {code}\n{stderr}");
                    assert_no_raw_controls(&what, &stdout);
                    assert_no_raw_controls(&format!("{what} (stderr)"), &stderr);
                    if format == "json" {
                        // the JSON reads back: the escapes are JSON's
                        let v: serde_json::Value = serde_json::from_str(&stdout)
                            .unwrap_or_else(|e| panic!("{what}: not JSON ({e})\n{stdout}"));
                        assert!(v.get("claims").is_some(), "{what}");
                    }
                }
            }
        }
    }
    // the verdict names the file with its carriage return shown as ␍
    let (_, stdout, _) = exactdq(dir.path(), &["verify", HOSTILE_NAMES[0]]);
    assert!(
        stdout.contains("a␍\\input{secrets.tex}.txt:4  a^2 = 2"),
        "{stdout}"
    );
    let (_, stdout, _) = exactdq(dir.path(), &["verify", HOSTILE_NAMES[4]]);
    assert!(
        stdout.contains("e\\u{1b}[31mred\\u{1b}[0m.txt:4"),
        "{stdout}"
    );
}

#[test]
fn errors_show_hostile_names_and_lines_visibly() {
    let dir = TempDir::new("hostile-errors");
    // a plain statement that cannot be read: the error quotes the line and the file name
    let name = "h\r\\input{secrets.tex}\u{1b}[2J.txt";
    std::fs::write(
        dir.path().join(name),
        "let a = 1\nlet b = \u{1b}[31m a\r + 1\n",
    )
    .expect("write");
    for format in ["text", "latex", "json"] {
        let (code, stdout, stderr) = exactdq(dir.path(), &["run", name, "--format", format]);
        assert_eq!(code, 2, "{stderr}");
        assert_eq!(stdout, "");
        assert_no_raw_controls("the error", &stderr);
        assert!(
            stderr.contains(" --> h␍\\input{secrets.tex}\\u{1b}[2J.txt:2:9"),
            "{stderr}"
        );
        assert!(
            stderr.contains("2 | let b = \\u{1b}[31m a␍ + 1"),
            "{stderr}"
        );
    }
    // a file that cannot be read
    let (code, _, stderr) = exactdq(dir.path(), &["run", "missing\r\u{1b}[31m.txt"]);
    assert_eq!(code, 2);
    assert_no_raw_controls("the read error", &stderr);
    assert!(stderr.contains("missing␍\\u{1b}[31m.txt"), "{stderr}");
}

#[test]
fn hostile_expressions_cannot_steer_latex() {
    let dir = TempDir::new("hostile-eval");
    for expr in [
        "sqrt(2) + 1",
        "rotation((0, 0, 1), pi/3)",
        "1 # \r\\input{secrets.tex}",
        "1 + \u{1b}[31m2",
        "\\input{secrets.tex}",
    ] {
        for steps in [false, true] {
            let mut args = vec!["eval", "--format", "latex", expr];
            if steps {
                args.push("--steps");
            }
            let (code, stdout, stderr) = exactdq(dir.path(), &args);
            let what = format!("exactdq {args:?}");
            assert!(code == 0 || code == 2, "{what}: exit {code}\n{stderr}");
            assert_no_raw_controls(&what, &stdout);
            assert_no_raw_controls(&format!("{what} (stderr)"), &stderr);
            if code == 0 {
                assert_compiles_without_reading(&what, &stdout);
            }
        }
    }
    for steps in [false, true] {
        let mut args = vec![
            "transform",
            "--rotate",
            "0,0,1:pi/2",
            "--point",
            "1,2,3",
            "--format",
            "latex",
        ];
        if steps {
            args.push("--steps");
        }
        let (code, stdout, stderr) = exactdq(dir.path(), &args);
        assert_eq!(code, 0, "{stderr}");
        assert_image_compiles_without_reading("transform", &stdout);
    }
    // a hostile motion argument is an error that shows it visibly
    let (code, stdout, stderr) = exactdq(
        dir.path(),
        &[
            "transform",
            "--rotate",
            "0,0,1:pi/2\r\u{1b}[31m",
            "--point",
            "1,2,3",
        ],
    );
    assert_eq!((code, stdout.as_str()), (2, ""), "{stderr}");
    assert_no_raw_controls("transform's error", &stderr);
}

#[test]
fn the_standalone_document_of_a_hostile_file_reads_nothing() {
    use exactdq::language::{Document, Options, verify};
    for name in HOSTILE_NAMES {
        let doc = Document::new(*name, PROGRAM);
        let report = verify(
            &doc,
            &Options {
                trace: true,
                ..Options::default()
            },
        )
        .expect("the program reads");
        let tex = report.to_document("Hostile \r\\input{secrets.tex}");
        assert_no_raw_controls("to_document", &tex);
        let dir = TempDir::new("hostile-document");
        std::fs::write(dir.path().join("secrets.tex"), format!("{MARKER}\n")).expect("secrets");
        let compiled = pdflatex_compile_allowing_overfull_in(dir.path(), &tex);
        assert!(
            !compiled.inputs.iter().any(|p| p.contains("secrets")),
            "{name:?}: {:?}",
            compiled.inputs
        );
        assert!(!pdftotext(&compiled.pdf).contains(MARKER));
    }
}

#[test]
fn usage_errors_quote_hostile_arguments_visibly() {
    let dir = TempDir::new("hostile-usage");
    for args in [
        &[
            "verify",
            "x.txt",
            "--format",
            "\u{1b}[31mlatex\r\\input{secrets.tex}",
        ][..],
        &["run", "--\u{1b}[2Jsteps", "x.txt"][..],
        &["verfy\u{202e}", "x.txt"][..],
    ] {
        let (code, stdout, stderr) = exactdq(dir.path(), args);
        assert_eq!((code, stdout.as_str()), (2, ""), "{args:?}: {stderr}");
        assert_no_raw_controls(&format!("{args:?}"), &stderr);
        // clap drops escape sequences from what it quotes; the rest is shown
        assert!(!stderr.contains('\u{1b}'), "{stderr}");
    }
}

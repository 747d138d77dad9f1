//! Issue 15, item 3: the deepest and the longest inputs the readers accept, each through the
//! real binary (`eval`, `run`, `verify`) in every format, with and without `--steps`, and with
//! `--check-f64`: each answers with exit status 0, 1 or 2 and a message, never a signal (a stack
//! overflow is SIGABRT, exit 134 in a shell). The binary runs on its own main thread with the
//! default stack; nothing here raises it.
//!
//! The depths are found through the library (the deepest nesting `parse_file` accepts for each
//! shape), the lengths fill [`LanguageLimits::max_input_bytes`]. A debug build's exact
//! arithmetic is about ten times slower, so there the flat chains other than the reproducer's
//! `/` are an eighth of the limit (65,000 operators, still twice the 30,000 divisions that
//! overflowed): the stack a walk needs no longer depends on the length at all, and
//! `cargo test --release` runs them all at full length.

use std::io::Write as _;
use std::process::{Command, Stdio};
use std::time::Instant;

use exactdq::language::{LanguageLimits, parse_file};

/// The output formats.
const FORMATS: [&str; 3] = ["text", "latex", "json"];

/// The binary on `args` with `stdin`: its exit code (`None` when a signal ended it), standard
/// output and standard error.
fn exactdq(args: &[&str], stdin: &str) -> (Option<i32>, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run the exactdq binary");
    let input = stdin.to_owned();
    let mut pipe = child.stdin.take().expect("stdin is piped");
    // written from a thread, so that a large output does not block a large input
    let writer = std::thread::spawn(move || {
        let _ = pipe.write_all(input.as_bytes());
    });
    let out = child.wait_with_output().expect("wait for exactdq");
    let _ = writer.join();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The first characters of `s`, for a message.
fn head(s: &str) -> &str {
    let end = s.char_indices().nth(60).map_or(s.len(), |(i, _)| i);
    &s[..end]
}

/// Runs the binary on `args` (`-` reads `stdin`) and asserts that it answered: exit 0 or 1
/// with output, or exit 2 with a message (on standard error, or a book line's in place); never a
/// signal.
fn answers(args: &[&str], stdin: &str, what: &str) {
    let start = Instant::now();
    let (code, out, err) = exactdq(args, stdin);
    let took = start.elapsed();
    match code {
        Some(0 | 1) => assert!(!out.is_empty(), "{what} {args:?}: no output"),
        // a book line's error is reported in place, on standard output
        Some(2) => assert!(
            !err.trim().is_empty() || out.contains("limit exceeded"),
            "{what} {args:?}: exit 2, no message"
        ),
        other => panic!(
            "{what} {args:?}: ended by {other:?} after {took:?} (a signal when None)\n{}",
            head(&err)
        ),
    }
}

/// Every command over a file: `run` and `verify` in every format, with and without `--steps`,
/// and `--check-f64` in text.
fn every_way(src: &str, what: &str) {
    every_way_of(&["run", "verify"], src, what);
}

/// [`every_way`] through `commands` only.
fn every_way_of(commands: &[&str], src: &str, what: &str) {
    for &command in commands {
        for format in FORMATS {
            for steps in [false, true] {
                let mut args = vec![command, "--format", format];
                if steps {
                    args.push("--steps");
                }
                args.push("-");
                answers(&args, src, what);
            }
        }
        answers(&[command, "--check-f64", "-"], src, what);
    }
}

/// `eval` on one expression in every format, with and without `--steps`, and `--check-f64`.
fn every_eval(expr: &str, what: &str) {
    for format in FORMATS {
        for steps in [false, true] {
            let mut args = vec!["eval", "--format", format];
            if steps {
                args.push("--steps");
            }
            args.extend(["--", expr]);
            answers(&args, "", what);
        }
    }
    answers(&["eval", "--check-f64", "--", expr], "", what);
}

/// The deepest `open…inner…close` (`open` and `close` repeated) that `parse_file` reads inside
/// `before…after` (a book line past the limit is an error in place, not a read line), from a
/// little past the depth limit down.
fn deepest(before: &str, open: &str, inner: &str, close: &str, after: &str) -> String {
    let limits = LanguageLimits::default();
    (1..=limits.max_depth + 2)
        .rev()
        .map(|n| {
            format!(
                "{before}{}{inner}{}{after}",
                open.repeat(n),
                close.repeat(n)
            )
        })
        .find(|src| parse_file(src, &limits).is_ok_and(|p| p.unreadable().next().is_none()))
        .unwrap_or_else(|| panic!("no depth of {open} parses"))
}

/// The bytes a flat chain may fill: the input limit, or an eighth of it in a debug build (see
/// the module documentation).
fn chain_bytes() -> usize {
    let max = LanguageLimits::default().max_input_bytes;
    if cfg!(debug_assertions) { max / 8 } else { max }
}

/// `before` and `atom op atom op …` and `after`, as long as fits in `bytes`.
fn chain(before: &str, atom: &str, op: &str, after: &str, bytes: usize) -> String {
    let room = bytes - before.len() - after.len() - atom.len();
    let n = room / (atom.len() + op.len());
    let mut s = String::with_capacity(bytes);
    s.push_str(before);
    s.push_str(atom);
    for _ in 0..n {
        s.push_str(op);
        s.push_str(atom);
    }
    s.push_str(after);
    assert!(s.len() <= bytes);
    s
}

#[test]
fn the_reproducer_thirty_thousand_divisions_with_steps() {
    let src = format!("let x = {}\n", vec!["2"; 30_000].join("/"));
    every_way(&src, "30,000 divisions");
}

#[test]
fn the_longest_division_chain_renders_its_steps() {
    // the whole input limit, in a debug build too, through run --steps in every format
    let max = LanguageLimits::default().max_input_bytes;
    let src = chain("let x = ", "1", "/", "\n", max);
    assert!(parse_file(&src, &LanguageLimits::default()).is_ok());
    for format in FORMATS {
        answers(
            &["run", "--steps", "--format", format, "-"],
            &src,
            "1 MiB of /",
        );
    }
}

#[test]
fn the_longest_flat_chains() {
    let bytes = chain_bytes();
    for (atom, op) in [
        ("1", "/"),
        ("1", "*"),
        ("1", "+"),
        ("1", "-"),
        ("1", "*1/"),
        ("i", " × "),
    ] {
        let src = chain("let x = ", atom, op, "\n", bytes);
        every_way(&src, &format!("a chain of {op}"));
    }
    // claims verify checks, and eval's one expression (an argument: at most 128 KiB on Linux)
    every_way(
        &chain("claim ", "1", "*", " = 1\n", bytes),
        "a claim over a chain",
    );
    every_eval(&chain("", "2", "/", "", 100_000), "eval of a chain of /");
}

#[test]
fn the_deepest_nestings() {
    let shapes: [(&str, &str, &str); 10] = [
        ("(", "1", ")"),
        // eight divisions a level: the most a chain nests before it is written flat
        ("(1/1/1/1/1/1/1/1/", "1", ")"),
        ("(1*1/1*1/1*1/1*1/", "1", ")"),
        ("2^(", "1", ")"),
        ("-(", "1", ")"),
        ("-", "1", ""),
        ("sqrt(", "1", ")"),
        ("inv(", "2", ")"),
        ("conj3(", "1 + e*i", ")"),
        ("(-", "1", ")^1"),
    ];
    for (open, inner, close) in shapes {
        let src = deepest("let x = ", open, inner, close, "\n");
        every_way(&src, &format!("{open} nested"));
        let expr = deepest("", open, inner, close, "");
        every_eval(&expr, &format!("eval of {open} nested"));
    }
    // a power tower 2^2^…^2 at the depth limit: its value is refused (exit 2), not a crash
    let tower = deepest("let x = ", "2^", "2", "", "\n");
    every_way(&tower, "a power tower");
}

#[test]
fn the_deepest_and_longest_book_lines() {
    let shapes: [(&str, &str, &str); 6] = [
        (r"\frac{1}{", "2", "}"),
        (r"\left\|", "1 + i", r"\right\|"),
        (r"\frac{", "1", "}{2}"),
        (r"\sqrt{", "4", "}"),
        (r"\left(", "1", r"\right)"),
        (r"-\left(", "1", r"\right)"),
    ];
    for (open, inner, close) in shapes {
        let src = deepest("$$x = ", open, inner, close, "$$\n");
        every_way(&src, &format!("{open} nested"));
    }
    let bytes = chain_bytes();
    for (atom, op) in [
        ("1", "/"),
        ("1", r" \cdot "),
        ("1", r" \times "),
        (r"\frac{1}{2}", " "),
        ("1", "+"),
    ] {
        let src = chain("$$x = ", atom, op, "$$\n", bytes);
        every_way(&src, &format!("a book line of {op}"));
    }
    every_way(
        &chain("$$", "1", r" \cdot ", " = 1$$\n", bytes),
        "a book claim over a chain",
    );
}

#[test]
fn the_most_statements() {
    let max = LanguageLimits::default().max_statements;
    let lets: String = std::iter::once("let x0 = 1\n".to_owned())
        .chain((1..max).map(|i| format!("let x{i} = x{} + 1\n", i - 1)))
        .collect();
    every_way(&lets, "10,000 statements");
    let claims: String = std::iter::once("let x = 1\n".to_owned())
        .chain((1..max).map(|i| format!("claim x*{i} = {i}\n")))
        .collect();
    every_way_of(&["verify"], &claims, "10,000 claims");
    let book: String = (0..max).map(|i| format!("$$x_{{{i}}} = {i}$$\n")).collect();
    every_way_of(&["verify"], &book, "10,000 book lines");
}

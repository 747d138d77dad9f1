//! The help texts that depend on the program (its invocation, the language's function list),
//! added to clap's grammar at run time, and how a usage error closes.

use std::ffi::OsString;

use super::Program;

/// The help text after the options of `exactdq --help`.
pub(super) fn top_after_help(run: &str) -> String {
    let functions = wrap(
        &exactdq::language::function_names().join(", "),
        "Functions of the language: ".len(),
        96,
    );
    format!(
        "\
With no command, {run} runs `paper`: `{run} --plain` is `{run} paper --plain`.
`{run} COMMAND --help` (or `{run} help COMMAND`) shows a command's options and an example.

Exit status: 0 success (every claim holds), 1 a claim fails, 2 an input error: a usage
error, a file that cannot be read, a parse or evaluation error, with a message on standard
error that shows where and why.

Functions of the language: {functions}"
    )
}

/// `text` broken at ", " into lines of at most `width` characters, the first `first` shorter.
fn wrap(text: &str, first: usize, width: usize) -> String {
    let mut out = String::new();
    let mut line = first;
    for (n, word) in text.split(' ').enumerate() {
        let len = word.chars().count();
        if n > 0 {
            if line + 1 + len > width {
                out.push_str("\n  ");
                line = 2;
            } else {
                out.push(' ');
                line += 1;
            }
        }
        out.push_str(word);
        line += len;
    }
    out
}

/// The example each language command's help ends with (`(command, example)`).
pub(super) fn examples(run: &str) -> [(&'static str, String); 6] {
    [
        (
            "verify",
            format!(
                "\
Example (the paper's Example 1, pasted as it is, checked claim by claim):
  {run} verify examples/paper-example-1.tex --steps

Exit status: 0 every claim holds (parts not checked for unbound names do not fail), 1 a claim
fails, 2 an input error. FILE may be - for standard input."
            ),
        ),
        (
            "run",
            format!(
                "\
Example (the program from standard input):
  $ echo 'let alpha = rotation((0, 0, 1), pi/2)' | {run} run -
  alpha = sqrt(2)/2 + sqrt(2)/2*k

Exit status: 0 every claim holds, 1 a claim fails, 2 an input error."
            ),
        ),
        (
            "eval",
            format!(
                "\
Example:
  $ {run} eval \"rotation((1, 1, 1), 2*pi/3)\"
  1/2 + 1/2*i + 1/2*j + 1/2*k

An expression may start with - ({run} eval -1, {run} eval \"-1 + sqrt(2)\"), except one that
starts with -- or is -h: put -- before it ({run} eval -- --1)."
            ),
        ),
        (
            "transform",
            format!(
                "\
Example (the paper's Example 1: a rotation by pi/3, then a translation):
  $ {run} transform --point 4,2,2 --rotate 1/3,2/3,2/3:pi/3 --translate -3,-2,-1
  (-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3))

The motions apply in the order given, --rotate and --translate interleaved (the later ones
multiply on the left); --steps shows the program transform runs (X, each alpha_k, alpha, X~)."
            ),
        ),
        (
            "paper",
            format!(
                "\
Example (plain text):
  {run} paper --plain"
            ),
        ),
        (
            "completions",
            format!(
                "\
Example (bash; the README says where each shell looks):
  {run} completions bash > ~/.local/share/bash-completion/completions/exactdq"
            ),
        ),
    ]
}

/// The message of a usage error as `program` prints it (with ANSI styles; print it through
/// `anstream`, which drops them where they do not belong): clap's, with its closing hint naming
/// the whole command (`try 'exactdq verify --help'`), because a bare `--help` given to
/// `cargo run --release --example paper --` would be read by cargo.
///
/// When an argument holds a character that would act on the terminal (a control character,
/// a line separator, a bidirectional control), clap's message, which quotes it, is rendered
/// without styles and with those characters made visible ([`exactdq::language::visible`]:
/// `\r` as `␍`, ESC as `\u{1b}`), so that no argument can drive the terminal.
pub(super) fn error_text(program: &Program, argv: &[OsString], e: &clap::Error) -> String {
    let hostile = argv.iter().any(|a| {
        let a = a.to_string_lossy();
        exactdq::language::visible(&a) != a
    });
    let text = if hostile {
        e.render()
            .to_string()
            .split_inclusive('\n')
            .map(|line| match line.strip_suffix('\n') {
                Some(l) => format!("{}\n", exactdq::language::visible(l)),
                None => exactdq::language::visible(line).into_owned(),
            })
            .collect()
    } else {
        e.render().ansi().to_string()
    };
    let sub = argv
        .iter()
        .skip(1)
        .filter_map(|a| a.to_str())
        .find(|a| !a.starts_with('-'))
        .filter(|a| *a != "help" && super::command(program).find_subcommand(a).is_some());
    let whole = match sub {
        Some(sub) => format!("{} {sub} --help", program.invocation),
        None => format!("{} --help", program.invocation),
    };
    let text = suggestions_as_the_language_words_them(&text);
    match text.rfind(HINT) {
        Some(at) => {
            let (body, hint) = text.split_at(at);
            format!("{body}{}", hint.replacen("--help", &whole, 1))
        }
        None => text,
    }
}

/// clap's `tip: a similar subcommand exists: 'verify'` (or `argument`, `value`) becomes
/// `help: did you mean `verify`?`, the words the language uses for a misspelt function name.
fn suggestions_as_the_language_words_them(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.split_inclusive('\n') {
        let plain = without_styles(line);
        let suggested = ["subcommand", "argument", "value"].iter().find_map(|what| {
            plain
                .trim_start()
                .strip_prefix(&format!("tip: a similar {what} exists: '"))
                .and_then(|rest| rest.trim_end().strip_suffix('\''))
        });
        match suggested {
            Some(name) => {
                let indent = &plain[..plain.len() - plain.trim_start().len()];
                out.push_str(&format!("{indent}help: did you mean `{name}`?"));
                if line.ends_with('\n') {
                    out.push('\n');
                }
            }
            None => out.push_str(line),
        }
    }
    out
}

/// `text` without ANSI style sequences (`ESC [ … m`).
fn without_styles(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars();
    while let Some(c) = chars.next() {
        if c == '\u{1b}' {
            for d in chars.by_ref() {
                if d.is_ascii_alphabetic() {
                    break;
                }
            }
        } else {
            out.push(c);
        }
    }
    out
}

/// How clap's messages close (before the styled `--help`).
const HINT: &str = "For more information, try '";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{EXACTDQ, PAPER_EXAMPLE, parse};

    /// What `program` prints for the usage error of `args`, without styles.
    fn message(program: &Program, args: &[&str]) -> String {
        let e = parse(program, args).unwrap_err();
        let argv: Vec<OsString> = std::iter::once(program.name)
            .chain(args.iter().copied())
            .map(OsString::from)
            .collect();
        anstream::adapter::strip_str(&error_text(program, &argv, &e)).to_string()
    }

    #[test]
    fn suggestions_read_as_the_language_words_them() {
        let styled = "error: unrecognized subcommand 'verfy'\n\n  \u{1b}[32mtip:\u{1b}[0m a similar subcommand exists: '\u{1b}[32mverify\u{1b}[0m'\n\nUsage: x\n";
        assert_eq!(
            suggestions_as_the_language_words_them(styled),
            "error: unrecognized subcommand 'verfy'\n\n  help: did you mean `verify`?\n\nUsage: x\n"
        );
        let m = message(&EXACTDQ, &["eval", "--stpes", "1"]);
        assert!(m.contains("\n  help: did you mean `--steps`?\n"), "{m}");
        assert!(!m.contains("tip:"), "{m}");
        assert_eq!(without_styles("a\u{1b}[1;32mb\u{1b}[0mc"), "abc");
    }

    #[test]
    fn the_hint_names_the_whole_command() {
        let m = message(&PAPER_EXAMPLE, &["verify", "x", "--stpes"]);
        assert!(
            m.ends_with(
                "\n\nFor more information, try 'cargo run --release --example paper -- verify --help'.\n"
            ),
            "{m}"
        );
        assert!(
            m.contains("Usage: cargo run --release --example paper -- verify"),
            "{m}"
        );
        let m = message(&PAPER_EXAMPLE, &["--plain", "--bogus"]);
        assert!(
            m.ends_with("try 'cargo run --release --example paper -- --help'.\n"),
            "{m}"
        );
        // a mistyped command is the top's error, as is one after `help`
        for args in [&["verfy", "x"][..], &["help", "verfy"][..]] {
            let m = message(&EXACTDQ, args);
            assert!(m.ends_with("try 'exactdq --help'.\n"), "{m}");
        }
        let m = message(&EXACTDQ, &["--plain", "eval", "--1"]);
        assert!(m.ends_with("try 'exactdq eval --help'.\n"), "{m}");
    }

    #[test]
    fn the_function_list_wraps_at_commas() {
        let text = wrap("a, bb, ccc, dddd", 0, 8);
        assert_eq!(text, "a, bb,\n  ccc,\n  dddd");
    }
}

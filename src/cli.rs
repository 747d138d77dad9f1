//! The command line, shared by the `exactdq` binary (`src/main.rs`) and the main job's example
//! (`cargo run --example paper`), so that both read the same flags the same way:
//!
//! ```text
//! exactdq [paper] [--latex | --plain | --json | --tex]
//! exactdq --help | --version
//! ```
//!
//! Exit status: 0 on success, 1 when the computation fails, 2 on a usage error (with a message
//! on standard error that names the argument and says how to get help).
//!
//! This is the last layer: it uses only [`paper`](crate::paper), and nothing uses it.

use crate::paper::{Notation, report};
use std::process::ExitCode;

/// What a program is called: `name` starts its messages, `invocation` is how a user runs it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Program {
    /// The name that starts every message (`exactdq: …`).
    pub name: &'static str,
    /// How it is run, as the usage text shows it (`exactdq`, `cargo run --example paper --`).
    pub invocation: &'static str,
}

/// The `exactdq` binary.
pub const EXACTDQ: Program = Program {
    name: "exactdq",
    invocation: "exactdq",
};

/// The example `cargo run --release --example paper`.
pub const PAPER_EXAMPLE: Program = Program {
    name: "paper",
    invocation: "cargo run --release --example paper --",
};

/// What the command line asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// The paper's Example 1 in the given notation.
    Paper(Notation),
    /// The usage text.
    Help,
    /// The version.
    Version,
}

/// The usage text of `program`.
///
/// # Examples
/// ```
/// let text = exactdq::cli::usage(&exactdq::cli::EXACTDQ);
/// assert!(text.starts_with("exactdq: exact dual quaternions\n\nUsage:\n  exactdq [paper]"));
/// ```
#[must_use]
pub fn usage(program: &Program) -> String {
    let run = program.invocation;
    format!(
        "\
exactdq: exact dual quaternions

Usage:
  {run} [paper] [--latex | --plain | --json | --tex]
      the paper's Example 1, step by step, exactly
  {run} --help
      this text
  {run} --version
      the version

Options:
  --latex   the derivation as one LaTeX align* block (the default)
  --plain   plain Unicode text, one line per step
  --json    JSON, one object per step (exact values in SymPy-readable syntax, and f64)
  --tex     a standalone LaTeX document (article + amsmath) for pdflatex
"
    )
}

/// Reads the arguments (without the program name); the last notation given wins.
///
/// # Errors
/// A message naming the first argument that is not accepted, and how to get help.
///
/// # Examples
/// ```
/// use exactdq::cli::{Command, EXACTDQ, parse};
/// use exactdq::paper::Notation;
/// assert_eq!(parse(&EXACTDQ, ["--plain".to_owned()]), Ok(Command::Paper(Notation::Plain)));
/// assert!(parse(&EXACTDQ, ["--plain".to_owned(), "--bogus".to_owned()]).is_err());
/// ```
pub fn parse(program: &Program, args: impl IntoIterator<Item = String>) -> Result<Command, String> {
    let mut notation = Notation::Latex;
    for arg in args {
        match arg.as_str() {
            "paper" => {}
            "--latex" => notation = Notation::Latex,
            "--plain" => notation = Notation::Plain,
            "--json" => notation = Notation::Json,
            "--tex" => notation = Notation::Tex,
            "-h" | "--help" => return Ok(Command::Help),
            "-V" | "--version" => return Ok(Command::Version),
            other => {
                return Err(format!(
                    "unknown argument `{other}`; run `{} --help` for what is accepted",
                    program.invocation
                ));
            }
        }
    }
    Ok(Command::Paper(notation))
}

/// Runs `program` with the arguments `args` (without the program name): prints what they ask
/// for on standard output, or a message on standard error, and returns the exit status.
pub fn run(program: &Program, args: impl IntoIterator<Item = String>) -> ExitCode {
    match parse(program, args) {
        Ok(Command::Help) => {
            print!("{}", usage(program));
            ExitCode::SUCCESS
        }
        Ok(Command::Version) => {
            println!("exactdq {}", env!("CARGO_PKG_VERSION"));
            ExitCode::SUCCESS
        }
        Ok(Command::Paper(notation)) => match report(notation) {
            Ok(text) => {
                print!("{text}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("{}: {e}", program.name);
                ExitCode::from(1)
            }
        },
        Err(message) => {
            eprintln!("{}: {message}", program.name);
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Result<Command, String> {
        parse(&EXACTDQ, a.iter().map(|s| s.to_string()))
    }

    #[test]
    fn parses_the_arguments() {
        assert_eq!(args(&[]), Ok(Command::Paper(Notation::Latex)));
        assert_eq!(
            args(&["paper", "--plain"]),
            Ok(Command::Paper(Notation::Plain))
        );
        assert_eq!(
            args(&["--plain", "--latex"]),
            Ok(Command::Paper(Notation::Latex))
        );
        assert_eq!(args(&["--json"]), Ok(Command::Paper(Notation::Json)));
        assert_eq!(args(&["paper", "--tex"]), Ok(Command::Paper(Notation::Tex)));
        assert_eq!(args(&["--help"]), Ok(Command::Help));
        assert_eq!(args(&["--plain", "-h"]), Ok(Command::Help));
        assert_eq!(args(&["-V"]), Ok(Command::Version));
        let e = args(&["--frobnicate"]).unwrap_err();
        assert!(e.contains("`--frobnicate`"), "{e}");
        let e = args(&["--plain", "--bogus"]).unwrap_err();
        assert!(
            e.contains("`--bogus`") && e.contains("exactdq --help"),
            "{e}"
        );
        let e = parse(&PAPER_EXAMPLE, ["x".to_owned()]).unwrap_err();
        assert!(
            e.contains("run `cargo run --release --example paper -- --help`"),
            "{e}"
        );
        assert!(usage(&PAPER_EXAMPLE).contains("--example paper -- [paper] [--latex"));
    }
}

//! The `exactdq` command.
//!
//! For now it runs the main job, the paper's Example 1 step by step (the expression language
//! and its commands come with a later release):
//!
//! ```text
//! exactdq [paper] [--latex | --plain | --json | --tex]
//! exactdq --help | --version
//! ```
//!
//! Exit status: 0 on success, 2 on a usage error.

use exactdq::paper::{Notation, report};
use std::process::ExitCode;

const USAGE: &str = "\
exactdq: exact dual quaternions

Usage:
  exactdq [paper] [--latex | --plain | --json | --tex]
                    the paper's Example 1, step by step, exactly
  exactdq --help    this text
  exactdq --version the version

Options:
  --latex   the derivation as one LaTeX align* block (the default)
  --plain   plain Unicode text, one line per step
  --json    JSON, one object per step (exact values in SymPy-readable syntax, and f64)
  --tex     a standalone LaTeX document (article + amsmath) for pdflatex
";

/// What the command line asks for.
#[derive(Debug, PartialEq, Eq)]
enum Command {
    Paper(Notation),
    Help,
    Version,
}

/// Reads the arguments (without the program name).
fn parse(args: impl IntoIterator<Item = String>) -> Result<Command, String> {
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
                    "unknown argument `{other}`; run `exactdq --help` for what is accepted"
                ));
            }
        }
    }
    Ok(Command::Paper(notation))
}

fn main() -> ExitCode {
    match parse(std::env::args().skip(1)) {
        Ok(Command::Help) => {
            print!("{USAGE}");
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
                eprintln!("exactdq: {e}");
                ExitCode::from(1)
            }
        },
        Err(message) => {
            eprintln!("exactdq: {message}");
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Result<Command, String> {
        parse(a.iter().map(|s| s.to_string()))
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
        assert_eq!(args(&["-V"]), Ok(Command::Version));
        let e = args(&["--frobnicate"]).unwrap_err();
        assert!(e.contains("`--frobnicate`"), "{e}");
    }
}

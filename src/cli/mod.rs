//! The command line, shared by the `exactdq` binary (`src/main.rs`) and the paper's example
//! (`cargo run --example paper`), so that both read the same flags the same way:
//!
//! ```text
//! exactdq verify FILE [--steps] [--format text|latex|json] [--check-f64]
//! exactdq run FILE    [--steps] [--format text|latex|json] [--check-f64]
//! exactdq eval EXPR   [--steps] [--format text|latex|json] [--check-f64]
//! exactdq transform --point X,Y,Z [--rotate AXIS:ANGLE[@POINT]] [--translate V] … [options]
//! exactdq [paper] [--latex | --plain | --json | --tex]
//! exactdq --help | --version
//! ```
//!
//! Exit status: 0 on success (every claim holds), 1 when a claim fails (or the paper's
//! computation fails), 2 on an input error — a usage error, a file that cannot be read, a
//! parse or evaluation error — with a message on standard error that shows where and why.
//!
//! This is the last layer: it uses [`language`](crate::language) and [`paper`](crate::paper),
//! and nothing uses it.

mod args;
mod commands;

pub use args::parse;
pub use commands::transform_program;

use crate::language::Format;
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

/// The options every language command takes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// `--format`.
    pub format: Format,
    /// `--steps`: print the derivation.
    pub steps: bool,
    /// `--check-f64`: re-run in `f64` and report the largest error per value.
    pub check_f64: bool,
    /// `--max-degree N`: the largest field degree ([`Limits::max_degree`](crate::Limits)).
    pub max_degree: Option<usize>,
    /// `--max-bits N`: the largest coefficient size in bits
    /// ([`Limits::max_coefficient_bits`](crate::Limits)).
    pub max_bits: Option<u64>,
}

/// The arguments of `transform`: the point and the motions in the order given.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TransformArgs {
    /// `--point X,Y,Z`.
    pub point: Option<String>,
    /// Each `--rotate AXIS:ANGLE[@POINT]` (`true`) or `--translate V` (`false`), in order.
    pub motions: Vec<(bool, String)>,
}

/// A language command.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Subcommand {
    /// `verify FILE`.
    Verify(String),
    /// `run FILE`.
    Run(String),
    /// `eval EXPR`.
    Eval(String),
    /// `transform --point … --rotate … --translate …`.
    Transform(TransformArgs),
}

/// What the command line asks for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Command {
    /// The paper's Example 1 in the given notation.
    Paper(Notation),
    /// A language command with its options.
    Language(Subcommand, Options),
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
/// assert!(text.starts_with("exactdq: exact dual quaternions\n\nUsage:\n  exactdq verify FILE"));
/// ```
#[must_use]
pub fn usage(program: &Program) -> String {
    let run = program.invocation;
    let functions = crate::language::function_names().join(", ");
    format!(
        "\
exactdq: exact dual quaternions

Usage:
  {run} verify FILE [options]
      check every claim of FILE (plain statements and LaTeX lines) exactly: ✓ or ✗ per claim
  {run} run FILE [options]
      evaluate FILE and print every `let` and `print`
  {run} eval EXPR [options]
      evaluate one expression, e.g. \"rotation((1, 1, 1), 2*pi/3)\"
  {run} transform --point X,Y,Z [--rotate AXIS:ANGLE[@POINT]] [--translate V] ... [options]
      the exact image of the point under the motions, applied in the order given
  {run} [paper] [--latex | --plain | --json | --tex]
      the paper's Example 1, step by step, exactly
  {run} --help | --version

Options (verify, run, eval, transform):
  --format text|latex|json   plain syntax (default), LaTeX, or JSON (see the README)
  --steps                    print the derivation, step by step
  --check-f64                re-run in f64 and report the largest absolute error per value
  --max-degree N             allow number fields up to degree N (default 128)
  --max-bits N               allow coefficients up to N bits (default 1048576)

Options (paper):
  --latex   the derivation as one LaTeX align* block (the default)
  --plain   plain Unicode text, one line per step
  --json    JSON, one object per step (exact values in SymPy-readable syntax, and f64)
  --tex     a standalone LaTeX document (article + amsmath) for pdflatex

Functions of the language: {functions}

FILE may be - for standard input, and -- ends the options (exactdq eval -- --1).
Exit status: 0 success (every claim holds), 1 a claim fails, 2 an input error (usage,
unreadable file, parse or evaluation error).
"
    )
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
        Ok(Command::Language(sub, options)) => {
            let outcome = commands::execute(&sub, options);
            print!("{}", outcome.stdout);
            if !outcome.stderr.is_empty() {
                eprint!("{}", outcome.stderr);
            }
            ExitCode::from(outcome.status)
        }
        Err(message) => {
            eprintln!("{}: {message}", program.name);
            ExitCode::from(2)
        }
    }
}

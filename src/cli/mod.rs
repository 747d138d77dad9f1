//! The command line of the `exactdq` binary (`src/main.rs`), compiled into the paper's example
//! (`cargo run --release --example paper --`) too, so that both read the same flags the same
//! way. The grammar is clap's derive ([`command`] is the whole of it, [`parse`] reads arguments
//! into a [`Command`]); `exactdq --help` and `exactdq COMMAND --help` print it:
//!
//! ```text
//! exactdq verify FILE [options]
//! exactdq run FILE [options]
//! exactdq eval EXPR [options]
//! exactdq transform --point X,Y,Z [--rotate AXIS:ANGLE[@POINT]] [--translate V] … [options]
//! exactdq [paper] [--latex | --plain | --json | --tex]
//! exactdq completions bash|zsh|fish|elvish|powershell
//! exactdq help [COMMAND] | --help | --version
//! ```
//!
//! with the options `--format text|latex|json`, `--steps`, `--check-f64`, `--max-degree N`,
//! `--max-bits N`.
//!
//! Exit status: 0 on success (every claim holds; help, version and completions too), 1 when a
//! claim fails, 2 on an input error — a usage error, a file that cannot be read, a parse or
//! evaluation error — with a message on standard error that shows where and why.
//!
//! It only reads arguments and prints: each command builds a
//! [`Document`](exactdq::language::Document) and [`Options`](exactdq::language::Options), calls
//! the library's [`verify`](exactdq::language::verify), [`run`](exactdq::language::run) or
//! [`eval`](exactdq::language::eval), prints the [`Report`](exactdq::language::Report) and maps
//! its outcome to the exit status. `paper` is `verify` of the embedded Example 1 file.

mod args;
mod commands;
mod help;

pub use args::{command, parse};

use clap_complete::Shell;
use exactdq::language::Format;
use std::ffi::OsString;
use std::process::ExitCode;

/// What a program is called: `name` is the program name clap reads the arguments after,
/// `invocation` is how a user runs it (the usage lines and the help hints of clap's messages
/// name it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Program {
    /// The program name (`exactdq`, `paper`), the first argument clap reads; clap's usage
    /// errors start with `error:`.
    pub name: &'static str,
    /// How it is run, as the usage text shows it (`exactdq`, `cargo run --release --example paper --`).
    pub invocation: &'static str,
}

/// The `exactdq` binary.
#[cfg_attr(
    not(test),
    allow(dead_code, reason = "the example runs as PAPER_EXAMPLE")
)]
pub const EXACTDQ: Program = Program {
    name: "exactdq",
    invocation: "exactdq",
};

/// The example `cargo run --release --example paper`.
#[cfg_attr(not(test), allow(dead_code, reason = "the binary runs as EXACTDQ"))]
pub const PAPER_EXAMPLE: Program = Program {
    name: "paper",
    invocation: "cargo run --release --example paper --",
};

/// What `exactdq paper` prints of the embedded Example 1 file, verified with `--steps` and
/// `--check-f64`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PaperOutput {
    /// `--latex` (the default), `--plain`, `--json`: `verify`'s `--format latex|text|json`.
    Format(Format),
    /// `--tex`: the report as a standalone LaTeX document (article + amsmath) for pdflatex.
    Document,
}

/// The options every language command takes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// `--format`.
    pub format: Format,
    /// `--steps`: print the derivation.
    pub steps: bool,
    /// `--check-f64`: re-run in `f64` and report the largest error per value.
    pub check_f64: bool,
    /// `--max-degree N`: the largest field degree ([`Limits::max_degree`](exactdq::Limits)).
    pub max_degree: Option<usize>,
    /// `--max-bits N`: the largest coefficient size in bits
    /// ([`Limits::max_coefficient_bits`](exactdq::Limits)).
    pub max_bits: Option<u64>,
    /// `--time-limit SECONDS`: the run's time ([`Budget::time`](exactdq::Budget::time)).
    pub time_limit: Option<std::time::Duration>,
    /// `--max-memory SIZE`: the run's memory in bytes
    /// ([`Budget::memory`](exactdq::Budget::memory)).
    pub max_memory: Option<u64>,
}

/// The arguments of `transform`: the point and the motions in the order given.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TransformArgs {
    /// `--point X,Y,Z` (always there when [`parse`] made it: the option is required;
    /// `transform_program` refuses `None`).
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
    /// `paper`: `verify` of the embedded Example 1 file, in the given output.
    Paper(PaperOutput),
    /// A language command with its options.
    Language(Subcommand, Options),
    /// `completions SHELL`: a completion script for the shell, for the installed `exactdq`.
    Completions(Shell),
}

/// Runs `program` with the arguments `args` (without the program name): prints what they ask
/// for on standard output (help and version too), or a message on standard error, and returns
/// the exit status. Arguments that are not UTF-8 are a usage error, not a panic.
pub fn run<I, T>(program: &Program, args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let argv: Vec<OsString> = args.into_iter().map(Into::into).collect();
    match parse(program, argv.iter().cloned()) {
        Ok(Command::Paper(output)) => commands::paper(output).print(),
        Ok(Command::Language(sub, options)) => commands::execute(&sub, options).print(),
        Ok(Command::Completions(shell)) => {
            // for the installed binary, `exactdq`, whichever program prints it
            let mut cmd = command(program);
            let name = cmd.get_name().to_owned();
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut cmd, name, &mut script);
            // into a buffer first: clap_complete panics when its writer fails (`| head`)
            let _ = std::io::Write::write_all(&mut std::io::stdout(), &script);
            ExitCode::SUCCESS
        }
        Err(e) if e.use_stderr() => {
            let mut with_name = vec![OsString::from(program.name)];
            with_name.extend(argv);
            anstream::eprint!("{}", help::error_text(program, &with_name, &e));
            ExitCode::from(2)
        }
        Err(e) => {
            // help and version, on standard output with status 0 (a closed pipe is not worth
            // a second message)
            let _ = e.print();
            ExitCode::SUCCESS
        }
    }
}

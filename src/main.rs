//! The `exactdq` command: the command line ([`cli`]: clap's grammar, the commands) over the
//! library's [`verify`](exactdq::language::verify), [`run`](exactdq::language::run) and
//! [`eval`](exactdq::language::eval). The example `cargo run --release --example paper --`
//! compiles the same module, so both read the same flags.
//!
//! ```text
//! exactdq verify FILE [options]     check every claim of FILE exactly: ✓ or ✗ per claim
//! exactdq run FILE [options]        evaluate FILE, print every let and print
//! exactdq eval EXPR [options]       evaluate one plain expression
//! exactdq transform --point X,Y,Z [--rotate AXIS:ANGLE[@POINT]] [--translate V] … [options]
//! exactdq [paper] [--latex | --plain | --json | --tex]     verify the paper's Example 1
//! exactdq completions SHELL         a completion script for bash, zsh, fish, elvish, powershell
//! exactdq help [COMMAND] | --help | --version
//! ```
//!
//! `exactdq --help` and `exactdq COMMAND --help` say the rest. Exit status: 0 on success (and
//! for help, version, completions), 1 when a claim fails, 2 on an input error (a usage error, a
//! file that cannot be read, a parse or evaluation error).

#![forbid(unsafe_code)]

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::run(&cli::EXACTDQ, std::env::args_os().skip(1))
}

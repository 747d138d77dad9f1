//! The `exactdq` command: a thin binary over [`exactdq::cli`], which parses the flags (the
//! example `cargo run --release --example paper --` shares it).
//!
//! ```text
//! exactdq verify FILE [options]     check every claim of FILE exactly: ✓ or ✗ per claim
//! exactdq run FILE [options]        evaluate FILE, print every let and print
//! exactdq eval EXPR [options]       evaluate one plain expression
//! exactdq transform --point X,Y,Z [--rotate AXIS:ANGLE[@POINT]] [--translate V] … [options]
//! exactdq [paper] [--latex | --plain | --json | --tex]     the paper's Example 1
//! exactdq completions SHELL         a completion script for bash, zsh, fish, elvish, powershell
//! exactdq help [COMMAND] | --help | --version
//! ```
//!
//! `exactdq --help` and `exactdq COMMAND --help` say the rest. Exit status: 0 on success (and
//! for help, version, completions), 1 when a claim fails, 2 on an input error (a usage error, a
//! file that cannot be read, a parse or evaluation error).

use std::process::ExitCode;

fn main() -> ExitCode {
    exactdq::cli::run(&exactdq::cli::EXACTDQ, std::env::args_os().skip(1))
}

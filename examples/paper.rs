//! The main job: the paper's Example 1 (`examples/paper-example-1.tex`, embedded), verified
//! claim by claim and derived step by step, exactly, with the f64 cross-check — what
//! `exactdq paper` prints.
//!
//! ```text
//! cargo run --release --example paper                # the derivation as LaTeX, the verdicts as % comments
//! cargo run --release --example paper -- --plain     # plain Unicode text
//! cargo run --release --example paper -- --json      # JSON
//! cargo run --release --example paper -- --tex       # a standalone document for pdflatex
//! cargo run --release --example paper -- --help      # the flags
//! ```
//!
//! It is the `exactdq` binary's command line (`src/cli/`, compiled into this example too), so
//! it reads its flags exactly as the binary does: an unknown flag is a usage error (exit status
//! 2, with clap's message, whose usage line and help hint name
//! `cargo run --release --example paper --`), `--help` prints the help.

#![forbid(unsafe_code)]

#[path = "../src/cli/mod.rs"]
mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::run(&cli::PAPER_EXAMPLE, std::env::args_os().skip(1))
}

//! The main job: the paper's Example 1 as a derivation, step by step, exactly — then the same
//! generic computation in f64 as a cross-check.
//!
//! ```text
//! cargo run --release --example paper                # the derivation as one LaTeX align* block
//! cargo run --release --example paper -- --plain     # plain Unicode text
//! cargo run --release --example paper -- --json      # JSON, one object per step
//! cargo run --release --example paper -- --tex       # a standalone document for pdflatex
//! cargo run --release --example paper -- --help      # the flags
//! ```
//!
//! It reads its flags exactly as the `exactdq` binary does (`exactdq::cli`, clap's grammar): an
//! unknown flag is a usage error (exit status 2, with clap's message, whose usage line and help
//! hint name `cargo run --release --example paper --`), `--help` prints the help.

use std::process::ExitCode;

fn main() -> ExitCode {
    exactdq::cli::run(&exactdq::cli::PAPER_EXAMPLE, std::env::args_os().skip(1))
}

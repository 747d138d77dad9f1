//! The `exactdq` command: a thin binary over [`exactdq::cli`], which parses the flags (the
//! example `cargo run --example paper` shares it).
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

use std::process::ExitCode;

fn main() -> ExitCode {
    exactdq::cli::run(&exactdq::cli::EXACTDQ, std::env::args_os().skip(1))
}

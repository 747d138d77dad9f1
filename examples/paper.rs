//! The main job: the paper's Example 1, step by step, exactly, as LaTeX lines — then the same
//! generic computation in f64 as a cross-check.
//!
//! Run with `cargo run --release --example paper` (add `-- --plain` for plain text).

use exactdq::paper::{Notation, report};

fn main() -> Result<(), exactdq::Error> {
    let notation = if std::env::args().any(|a| a == "--plain") {
        Notation::Plain
    } else {
        Notation::Latex
    };
    print!("{}", report(notation)?);
    Ok(())
}

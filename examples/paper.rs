//! The main job: the paper's Example 1 as a derivation, step by step, exactly — then the same
//! generic computation in f64 as a cross-check.
//!
//! ```text
//! cargo run --release --example paper                # the derivation as one LaTeX align* block
//! cargo run --release --example paper -- --plain     # plain Unicode text
//! cargo run --release --example paper -- --json      # JSON, one object per step
//! cargo run --release --example paper -- --tex       # a standalone document for pdflatex
//! ```

use exactdq::paper::{Notation, report};

fn main() -> Result<(), exactdq::Error> {
    let mut notation = Notation::Latex;
    for arg in std::env::args().skip(1) {
        notation = match arg.as_str() {
            "--plain" => Notation::Plain,
            "--json" => Notation::Json,
            "--tex" => Notation::Tex,
            _ => Notation::Latex,
        };
    }
    print!("{}", report(notation)?);
    Ok(())
}

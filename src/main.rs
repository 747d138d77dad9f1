//! The `exactdq` command (its commands arrive with the language issue).
fn main() {
    println!(
        "exactdq {}: exact dual quaternions. Run `cargo run --release --example paper` for the paper's Example 1.",
        env!("CARGO_PKG_VERSION")
    );
}

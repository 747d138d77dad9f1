//! The main job: the paper's Example 1, step by step, exactly, as LaTeX lines — then the same
//! generic computation in f64 as a cross-check.
//!
//! Run with `cargo run --release --example paper`.

use exactdq::check::cross_check;
use exactdq::paper::{example_1, example_1_data};
use exactdq::render::latex;
use exactdq::{Q3, ToF64};

fn vector_latex<T: exactdq::render::ToFormula>(v: &[T; 3]) -> String {
    let parts: Vec<String> = v.iter().map(latex).collect();
    format!(r"\left[{}\right]", parts.join(", "))
}

fn main() -> Result<(), exactdq::Error> {
    let (x, u, phi, v) = example_1_data();
    println!("% Example 1 (Kureš): rotate X about u by φ, then translate by v; exact in ℚ(√3).");
    println!(r"X = {}", vector_latex(&x));
    println!(
        r"\vec{{u}} = {}",
        vector_latex(&u)
            .replace(r"\left[", r"\left(")
            .replace(r"\right]", r"\right)")
    );
    println!(
        r"\varphi = \frac{{{}\pi}}{{{}}}",
        if phi.numer() == 1 {
            String::new()
        } else {
            phi.numer().to_string()
        },
        phi.denom()
    );
    println!(
        r"\vec{{v}} = {}",
        vector_latex(&v)
            .replace(r"\left[", r"\left(")
            .replace(r"\right]", r"\right)")
    );

    let ex = example_1::<Q3>()?;
    println!(r"\xi = {}", latex(&ex.xi));
    println!(r"\alpha_r = {}", latex(&ex.alpha_r));
    println!(
        r"\bar{{\alpha}}_r = {}  % first kind: \bar r + \varepsilon \bar d",
        latex(&ex.alpha_r_bar)
    );
    println!(r"\alpha_t = {}", latex(&ex.alpha_t));
    println!(
        r"\hat{{\alpha}}_t = {}  % the paper says second kind; the value printed is the combined conjugate \bar r - \varepsilon \bar d",
        latex(&ex.alpha_t_hat)
    );
    println!(r"\alpha = \alpha_t \cdot \alpha_r = {}", latex(&ex.alpha));
    println!(
        r"\tilde{{\alpha}} = \tilde{{\alpha}}_r \cdot \hat{{\alpha}}_t = {}",
        latex(&ex.alpha_tilde)
    );
    println!(
        r"\tilde{{\xi}} = \alpha \cdot \xi \cdot \tilde{{\alpha}} = {}",
        latex(&ex.xi_tilde)
    );
    println!(r"\tilde{{X}} = {}", vector_latex(&ex.x_tilde));

    let float = example_1::<f64>()?;
    let report = cross_check(&ex.x_tilde, &float.x_tilde);
    let exact_f64: Vec<f64> = ex.x_tilde.iter().map(ToF64::to_f64).collect();
    println!(
        "% f64 cross-check: exact X̃ ≈ {:?}, f64 run {:?}, largest absolute error {:.1e}",
        exact_f64, float.x_tilde, report.max_abs_error
    );
    Ok(())
}

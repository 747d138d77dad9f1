//! The paper's Example 1, every printed quantity, coefficient by coefficient, with exact `==`.
//!
//! The expected values below are typed in from the paper, not computed.

use exactdq::check::cross_check;
use exactdq::paper::example_1;
use exactdq::{DualQuaternion, Q3, Rational, rational};

/// `a + b√3` from two fractions written as `(numerator, denominator)`.
fn s(a: (i64, i64), b: (i64, i64)) -> Q3 {
    Q3::new(rational(a.0, a.1), rational(b.0, b.1))
}

/// A rational in ℚ(√3).
fn r(n: i64, d: i64) -> Q3 {
    Q3::from(rational(n, d))
}

/// A dual quaternion from its coefficients in the order [1, i, j, k, ε, εi, εj, εk].
fn dq(c: [Q3; 8]) -> DualQuaternion<Q3> {
    DualQuaternion::from_coefficients(c)
}

const ZERO: (i64, i64) = (0, 1);

#[test]
fn every_quantity_matches_the_paper() {
    let ex = example_1::<Q3>().expect("ℚ(√3) holds cos(π/6) and sin(π/6)");
    let zero = || r(0, 1);

    // ξ = 1 + 4εi + 2εj + 2εk
    let xi = dq([
        r(1, 1),
        zero(),
        zero(),
        zero(),
        zero(),
        r(4, 1),
        r(2, 1),
        r(2, 1),
    ]);
    assert_eq!(ex.xi, xi);

    // α_r = √3/2 + 1/6 i + 1/3 j + 1/3 k
    let half_sqrt3 = s(ZERO, (1, 2));
    let alpha_r = dq([
        half_sqrt3.clone(),
        r(1, 6),
        r(1, 3),
        r(1, 3),
        zero(),
        zero(),
        zero(),
        zero(),
    ]);
    assert_eq!(ex.alpha_r, alpha_r);

    // ᾱ_r = √3/2 − 1/6 i − 1/3 j − 1/3 k
    let alpha_r_bar = dq([
        half_sqrt3.clone(),
        r(-1, 6),
        r(-1, 3),
        r(-1, 3),
        zero(),
        zero(),
        zero(),
        zero(),
    ]);
    assert_eq!(ex.alpha_r_bar, alpha_r_bar);

    // α_t = 1 − 3/2 εi − εj − 1/2 εk
    let alpha_t = dq([
        r(1, 1),
        zero(),
        zero(),
        zero(),
        zero(),
        r(-3, 2),
        r(-1, 1),
        r(-1, 2),
    ]);
    assert_eq!(ex.alpha_t, alpha_t);

    // α̂_t, as printed: 1 − 3/2 εi − εj − 1/2 εk
    assert_eq!(ex.alpha_t_hat, alpha_t);

    // α = √3/2 + 3/4 ε + (1/6 + (−1/6 − 3√3/4)ε) i + (1/3 + (5/12 − √3/2)ε) j
    //     + (1/3 + (−1/3 − √3/4)ε) k
    let alpha = dq([
        half_sqrt3.clone(),
        r(1, 6),
        r(1, 3),
        r(1, 3),
        r(3, 4),
        s((-1, 6), (-3, 4)),
        s((5, 12), (-1, 2)),
        s((-1, 3), (-1, 4)),
    ]);
    assert_eq!(ex.alpha, alpha);

    // α̃ = √3/2 − 3/4 ε + (−1/6 + (−1/6 − 3√3/4)ε) i + (−1/3 + (5/12 − √3/2)ε) j
    //     + (−1/3 + (−1/3 − √3/4)ε) k
    let alpha_tilde = dq([
        half_sqrt3,
        r(-1, 6),
        r(-1, 3),
        r(-1, 3),
        r(-3, 4),
        s((-1, 6), (-3, 4)),
        s((5, 12), (-1, 2)),
        s((-1, 3), (-1, 4)),
    ]);
    assert_eq!(ex.alpha_tilde, alpha_tilde);

    // ξ̃ = 1 + (−1/3 ε) i + ((1/3 + √3) ε) j + ((4/3 − √3) ε) k
    let xi_tilde = dq([
        r(1, 1),
        zero(),
        zero(),
        zero(),
        zero(),
        r(-1, 3),
        s((1, 3), (1, 1)),
        s((4, 3), (-1, 1)),
    ]);
    assert_eq!(ex.xi_tilde, xi_tilde);

    // X̃ = (−1/3, 1/3 + √3, 4/3 − √3)
    assert_eq!(
        ex.x_tilde,
        [r(-1, 3), s((1, 3), (1, 1)), s((4, 3), (-1, 1))]
    );
}

#[test]
fn the_papers_hat_is_the_combined_conjugate_not_the_dual_number_conjugate() {
    let ex = example_1::<Q3>().unwrap();
    // the printed α̂_t equals the combined (third-kind) conjugate r̄ − εd̄ of α_t …
    assert_eq!(ex.alpha_t_hat, ex.alpha_t.conjugate_combined());
    // … and not its dual-number conjugate r − εd = 1 + 3/2 εi + εj + 1/2 εk
    assert_ne!(ex.alpha_t_hat, ex.alpha_t.conjugate_dual());
    let dual_conjugate = ex.alpha_t.conjugate_dual();
    assert_eq!(dual_conjugate.dual.x, r(3, 2));
    // α̃ = α̃_r · α̂_t is the combined conjugate of α; for the real α_r, first and third kind agree
    assert_eq!(ex.alpha_tilde, ex.alpha.conjugate_combined());
    assert_eq!(ex.alpha_r.conjugate_combined(), ex.alpha_r_bar);
    // the motion is a unit dual quaternion
    assert!(ex.alpha.is_unit());
}

#[test]
fn the_same_generic_function_in_f64_agrees() {
    let exact = example_1::<Q3>().unwrap();
    let float = example_1::<f64>().unwrap();
    let report = cross_check(&exact.x_tilde, &float.x_tilde);
    assert!(report.agrees_within(1e-12), "{report}");
    let report = cross_check(&exact.alpha, &float.alpha);
    assert!(report.agrees_within(1e-12), "{report}");
    // the exact result, rounded, is the agreed float answer of the `example` workload (tests/fixtures/workloads)
    assert_eq!(report.exact.len(), 8);
    assert_eq!(
        cross_check(&exact.x_tilde, &[0.0; 3]).exact,
        vec![
            -0.3333333333333333,
            2.0653841409022107,
            -0.39871747423554393
        ]
    );
}

#[test]
fn over_the_rationals_the_example_says_what_it_needs() {
    let err = example_1::<Rational>().unwrap_err().to_string();
    assert_eq!(
        err,
        "rotation by π/3 about (1/3, 2/3, 2/3): cos(π/6) is not in ℚ; it needs √3. Use a scalar \
         type whose field contains it"
    );
}

/// Compares `actual` with the golden file `tests/golden/NAME`; `UPDATE_GOLDEN=1` rewrites it.
pub fn assert_golden(name: &str, actual: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, actual).expect("write the golden file");
    }
    let expected = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    if expected != actual {
        for (n, (e, a)) in expected.lines().zip(actual.lines()).enumerate() {
            if e != a {
                panic!(
                    "{name}: line {} differs\nexpected: {e}\nactual:   {a}\n(UPDATE_GOLDEN=1 rewrites the file)",
                    n + 1
                );
            }
        }
        panic!("{name}: the outputs differ in length (UPDATE_GOLDEN=1 rewrites the file)");
    }
}

#[test]
fn the_derivation_is_pinned_in_every_notation() {
    let report = exactdq::paper::example_1_report().unwrap();
    let opts = exactdq::render::RenderOptions::default();
    assert_golden("paper-example-1.latex.txt", &report.to_latex(&opts));
    assert_golden("paper-example-1.plain.txt", &report.to_text(&opts));
    assert_golden("paper-example-1.json", &report.to_json());
    assert_golden("paper-example-1.tex", &exactdq::paper::example_1_document());
    assert_eq!(
        report.to_document(&opts),
        exactdq::paper::example_1_document()
    );
}

#[test]
fn the_derivation_follows_the_papers_order_and_says_which_conjugate() {
    use exactdq::algebra::Conjugate;
    use exactdq::paper::example_1_derivation;
    use exactdq::trace::Operation;
    let d = example_1_derivation::<Q3>().unwrap();
    let fragments = d.latex_fragments();
    // the acceptance string of the issue, verbatim, as the fragment of the step α
    let alpha = r"\alpha = \alpha_t \cdot \alpha_r = \frac{\sqrt{3}}{2} + \frac{3}{4}\varepsilon + \left(\frac{1}{6} + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon\right) i + \left(\frac{1}{3} + \left(\frac{5}{12} - \frac{\sqrt{3}}{2}\right)\varepsilon\right) j + \left(\frac{1}{3} + \left(-\frac{1}{3} - \frac{\sqrt{3}}{4}\right)\varepsilon\right) k";
    assert!(fragments.iter().any(|f| f == alpha), "{fragments:#?}");
    // the paper's order of steps, after the given X, u, φ, v
    let names: Vec<String> = d.steps().iter().map(|s| s.label.id()).collect();
    assert_eq!(
        names,
        [
            "X",
            "u",
            "phi",
            "v",
            "xi",
            "alpha_r",
            "alpha_r_bar",
            "alpha_t",
            "alpha_t_hat",
            "alpha",
            "alpha_tilde",
            "xi_tilde",
            "X_tilde"
        ]
    );
    // which conjugate produced each value, whatever the paper calls it
    let op = |id: &str| d.find(id).unwrap().operation;
    assert_eq!(
        op("alpha_r_bar"),
        Operation::Conjugate(Conjugate::Quaternion)
    );
    assert_eq!(op("alpha_t_hat"), Operation::Conjugate(Conjugate::Combined));
    assert_eq!(op("alpha"), Operation::Composition);
    assert_eq!(op("alpha_tilde"), Operation::Product);
    assert_eq!(op("xi_tilde"), Operation::Sandwich);
    let hat = d.find("alpha_t_hat").unwrap();
    assert!(fragments.contains(&r"\hat{\alpha}_t = \tilde{\alpha}_t = 1 - \frac{3}{2}\varepsilon i - \varepsilon j - \frac{1}{2}\varepsilon k".to_owned()));
    let note = exactdq::render::note_text(hat.note.as_ref().unwrap());
    assert!(note.contains("second kind"), "{note}");
    assert!(note.contains("1 + 3/2εi + εj + 1/2εk"), "{note}");
    // the values are the paper's, and the same as the untraced computation
    let ex = example_1::<Q3>().unwrap();
    assert_eq!(
        d.find("X_tilde").unwrap().value,
        exactdq::trace::Value::Point(ex.x_tilde.clone())
    );
    assert_eq!(
        d.find("alpha").unwrap().value,
        exactdq::trace::Value::DualQuaternion(ex.alpha.clone())
    );
    // and the f64 derivation is the same code
    let f = example_1_derivation::<f64>().unwrap();
    assert_eq!(f.len(), d.len());
}

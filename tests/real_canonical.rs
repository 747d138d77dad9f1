//! Equal `Real` values print alike whatever built them, and every named generator's definition
//! says which number it is.
//!
//! - cos(pπ/q) from `Real::cos_pi` and from the pair `Trig::try_cos_sin_pi` (likewise the sines)
//!   for every q in 3..=24, among them the angles with no radical form (q = 7, 9, 11, 13, 14,
//!   18, 19, 21, 22, 23): the same plain and LaTeX text, the same definitions;
//! - `Real::root_of` of a quadratic (and of a biquadratic) is the radical `Real::sqrt` gives;
//! - a root with no closed form is named by its index among the real roots and its value, in the
//!   plain form (`theta = root_of(p, k)`), the `where` lines, LaTeX and JSON, also for the
//!   generator of a compositum; KaTeX and pdflatex accept the new LaTeX.

use crate::validators::check::{
    fragments_of_report, json_latex_fields, katex_check_named, pdflatex_compile,
};
use exactdq::formula::definitions;
use exactdq::render::{RenderOptions, Report, definitions_text, latex, plain};
use exactdq::scalar::{Poly, Real};
use exactdq::trace::{Derivation, Label, Value};
use exactdq::{ToF64, Trig};

/// The angles pπ/q with q ≤ 24 whose cosines need a named generator.
const NO_RADICALS: [i64; 10] = [7, 9, 11, 13, 14, 18, 19, 21, 22, 23];

fn both(x: &Real) -> (String, String) {
    (plain(x), latex(x))
}

#[test]
fn the_cosine_of_the_pair_prints_as_cos_pi() {
    for q in 3..=24 {
        let mut named = false;
        for p in 0..2 * q {
            let (c, s) = Real::try_cos_sin_pi(p, q).unwrap_or_else(|e| panic!("{p}π/{q}: {e}"));
            let (c1, s1) = (Real::cos_pi(p, q).unwrap(), Real::sin_pi(p, q).unwrap());
            assert_eq!(c, c1, "cos({p}π/{q})");
            assert_eq!(both(&c), both(&c1), "cos({p}π/{q})");
            assert_eq!(both(&s), both(&s1), "sin({p}π/{q})");
            assert_eq!(c.definitions(), c1.definitions(), "cos({p}π/{q})");
            assert_eq!(s.definitions(), s1.definitions(), "sin({p}π/{q})");
            // each value in its own field: the cosine's degree is that of cos(2π/M) alone
            assert!(c.degree() <= s.degree().max(c1.degree()), "cos({p}π/{q})");
            named |= !c.definitions().is_empty() || !s.definitions().is_empty();
        }
        assert_eq!(named, NO_RADICALS.contains(&q), "π/{q}: a named generator?");
    }
    // the audit's case: cos(2π/7) is `c` with c = cos(2π/7), however it was made
    let (c, _) = Real::try_cos_sin_pi(2, 7).unwrap();
    assert_eq!(both(&c), ("c".into(), "c".into()));
    let d = definitions([&c]);
    assert_eq!(plain(&d[0].formulas()[0]), "c = cos(2*pi/7)");
    // and so are the half angle's cosine and its double: cos(π/7) = −cos(6π/7), 2cos²(π/7) − 1
    let (h, _) = Real::try_cos_sin_pi(1, 7).unwrap();
    assert_eq!(definitions([&h]), d);
    let double = Real::from(2) * &h * &h - Real::from(1);
    assert_eq!(both(&double), both(&Real::cos_pi(2, 7).unwrap()));
}

#[test]
fn cosines_of_odd_composite_constructible_angles_need_no_sine() {
    // cos(2π/15) has degree φ(15)/2 = 4 (before, it was stored with the sine's generators:
    // degree 8); its sine needs degree 8
    for p in [2, 4, 8, 14] {
        let (c, s) = Real::try_cos_sin_pi(p, 15).unwrap();
        assert_eq!(c.degree(), 4, "cos({p}π/15)");
        assert_eq!(s.degree(), 8, "sin({p}π/15)");
        assert!(c.definitions().is_empty() && s.definitions().is_empty());
        let x = p as f64 * std::f64::consts::PI / 15.0;
        assert!((c.to_f64() - x.cos()).abs() < 1e-15, "cos({p}π/15)");
    }
    assert_eq!(
        plain(&Real::cos_pi(2, 15).unwrap()),
        "1/8 + sqrt(5)/8 + sqrt(30 - 6*sqrt(5))/8"
    );
}

fn poly(c: &[i64]) -> Poly {
    Poly::from_ints(c)
}

#[test]
fn roots_of_quadratics_are_the_radicals() {
    let s = Real::sqrt_of;
    let half = Real::rational(1, 2);
    let cases: Vec<(Poly, usize, Real)> = vec![
        (poly(&[-2, 0, 1]), 1, s(2)),
        (poly(&[-2, 0, 1]), 0, -s(2)),
        (poly(&[-1, -1, 1]), 1, (Real::from(1) + s(5)) * &half),
        (poly(&[-1, -1, 1]), 0, (Real::from(1) - s(5)) * &half),
        // 3x² − 2x − 2: (1 ± √7)/3
        (
            poly(&[-2, -2, 3]),
            1,
            (Real::from(1) + s(7)) * Real::rational(1, 3),
        ),
        (
            poly(&[-2, -2, 3]),
            0,
            (Real::from(1) - s(7)) * Real::rational(1, 3),
        ),
        // x² − 12: ±2√3 (square content removed)
        (poly(&[-12, 0, 1]), 1, Real::from(2) * s(3)),
        // biquadratics: x⁴ − 10x² + 1 has the roots ±√2 ± √3, x⁴ − 4x² + 2 the roots ±√(2 ± √2)
        (poly(&[1, 0, -10, 0, 1]), 3, s(2) + s(3)),
        (poly(&[1, 0, -10, 0, 1]), 2, s(3) - s(2)),
        (poly(&[1, 0, -10, 0, 1]), 0, -(s(2) + s(3))),
        (
            poly(&[2, 0, -4, 0, 1]),
            3,
            (Real::from(2) + s(2)).sqrt().unwrap(),
        ),
        (
            poly(&[2, 0, -4, 0, 1]),
            1,
            -(Real::from(2) - s(2)).sqrt().unwrap(),
        ),
    ];
    for (p, k, want) in cases {
        let x = Real::root_of(&p, k).unwrap_or_else(|e| panic!("{p}, root {k}: {e}"));
        assert_eq!(x, want, "{p}, root {k}");
        assert_eq!(both(&x), both(&want), "{p}, root {k}");
        assert!(x.definitions().is_empty(), "{p}, root {k}: no generator");
    }
    // the audit's case, and the factored form of a reducible polynomial
    assert_eq!(
        plain(&Real::root_of(&poly(&[-2, 0, 1]), 1).unwrap()),
        "sqrt(2)"
    );
    let f = Real::root_of_factored(&poly(&[2, 0, -3, 0, 1]), 0).unwrap();
    assert_eq!(both(&f), both(&-s(2)));
    // degree 1 is rational; a cubic stays a named generator
    assert_eq!(
        Real::root_of(&poly(&[-3, 2]), 0).unwrap(),
        Real::rational(3, 2)
    );
    assert_eq!(
        plain(&Real::root_of(&poly(&[-2, 0, 0, 1]), 0).unwrap()),
        "theta"
    );
}

/// The three real roots of x³ − 4x + 1, each a named generator θ.
fn three_roots() -> Vec<Real> {
    (0..3)
        .map(|k| Real::root_of(&poly(&[1, -4, 0, 1]), k).unwrap())
        .collect()
}

#[test]
fn definitions_name_the_root() {
    let roots = three_roots();
    let words = ["smallest", "2nd smallest", "largest"];
    let mut lines = Vec::new();
    for (k, (x, word)) in roots.iter().zip(words).enumerate() {
        assert_eq!(plain(x), "theta");
        let d = x.definitions();
        assert_eq!(d.len(), 1);
        let d = &d[0];
        assert_eq!((d.root_index, d.real_roots), (k, 3));
        assert_eq!(d.approximation, x.to_f64());
        // the plain form names the root and parses back; the equation is the polynomial
        assert_eq!(
            plain(&d.formulas()[0]),
            format!("theta = root_of(theta^3 - 4*theta + 1, {k})")
        );
        assert_eq!(plain(&d.equation), "theta^3 - 4*theta + 1 = 0");
        // the where lines say which root, and its value
        let text = definitions_text(std::slice::from_ref(d)).unwrap();
        let value = format!("{}", d.approximation);
        assert_eq!(
            text,
            format!(
                "where θ is the {word} of the 3 real roots of θ³ − 4θ + 1, θ ≈ {}",
                value.replace('-', "−")
            )
        );
        let tex = exactdq::render::definitions_latex(
            std::slice::from_ref(d),
            exactdq::formula::FracLayout::Stacked,
        )
        .unwrap();
        assert_eq!(
            tex,
            format!(
                r"where $\theta$ is the {word} of the 3 real roots of $\theta^3 - 4\theta + 1$, $\theta \approx {value}$."
            )
        );
        lines.push(text);
    }
    // three different roots, three different definitions
    lines.sort();
    lines.dedup();
    assert_eq!(lines.len(), 3);
    assert!(
        lines.iter().any(|l| l.contains("≈ 0.254101688365052")),
        "{lines:?}"
    );
}

#[test]
fn a_compositum_generator_is_named_by_its_root_too() {
    let t = Real::root_of(&poly(&[-1, -1, 0, 1]), 0).unwrap();
    let x = t.clone() + Real::cos_pi(2, 7).unwrap();
    assert_eq!(x.degree(), 9);
    let d = x.definitions();
    assert_eq!(d.len(), 1, "{d:?}");
    let d = &d[0];
    assert!(d.root_index < d.real_roots, "{d:?}");
    assert!(d.real_roots <= 9);
    // it says what the generator is, γ = θ + k·2cos(2π/7), in a form that parses back, and its
    // minimal polynomial of degree 9; the JSON has its index and value as well
    let value = plain(&d.formulas()[0]);
    let k2 = value
        .strip_prefix("theta = root_of(x^3 - x - 1, 0) + ")
        .and_then(|rest| rest.strip_suffix("*cos(2*pi/7)"))
        .and_then(|k| k.parse::<i64>().ok())
        .unwrap_or_else(|| panic!("{value}"));
    let equation = plain(&d.equation);
    assert!(equation.starts_with("theta^9 "), "{equation}");
    let text = definitions_text(std::slice::from_ref(d)).unwrap();
    assert!(
        text.starts_with("where θ = root_of(x³ − x − 1, 0) + "),
        "{text}"
    );
    // γ = θ + (k2/2)·2c is the generator: θ + k2·cos(2π/7) has the value the definition gives
    let gamma = t.clone() + Real::from(k2) * Real::cos_pi(2, 7).unwrap();
    assert_eq!(gamma.to_f64(), d.approximation, "{value}");
    assert_eq!(plain(&gamma), "theta");
    let mut j = Derivation::new();
    j.given(Label::user("g"), Value::Scalar(gamma));
    let json = j.to_json();
    assert!(
        json.contains(&format!(r#""root_index": {}"#, d.root_index)),
        "{json}"
    );
    assert!(
        json.contains(&format!(r#""real_roots": {}"#, d.real_roots)),
        "{json}"
    );
    // θ + cos(2π/7) − cos(2π/7) is θ again
    assert_eq!(x - Real::cos_pi(2, 7).unwrap(), t);
}

/// A derivation whose steps are the three roots of x³ − 4x + 1, each in its own field.
fn roots_derivation() -> Derivation<Real> {
    let mut d = Derivation::new();
    for (k, x) in three_roots().into_iter().enumerate() {
        d.given(Label::user(&format!("x{k}")), Value::Scalar(x));
    }
    d
}

#[test]
fn every_output_of_a_derivation_names_the_roots() {
    let d = roots_derivation();
    let opts = RenderOptions::default();
    // three roots, three fields: their generators are numbered apart (θ₁, θ₂, θ₃)
    let text = d.to_text(&opts);
    assert!(text.starts_with("x0 = θ₁\nx1 = θ₂\nx2 = θ₃\n"), "{text}");
    assert!(
        text.contains("; θ₂ is the 2nd smallest of the 3 real roots of θ₂³ − 4θ₂ + 1, θ₂ ≈ 0.254"),
        "{text}"
    );
    let align = d.to_align(&opts);
    assert!(
        align.contains(
            r"$\theta_{3}$ is the largest of the 3 real roots of $\theta_{3}^3 - 4\theta_{3} + 1$"
        ),
        "{align}"
    );
    let json = d.to_json();
    assert!(
        json.contains(r#""plain": "theta_2 = root_of(theta_2^3 - 4*theta_2 + 1, 1)""#),
        "{json}"
    );
    assert!(json.contains(r#""real_roots": 3"#), "{json}");
}

#[test]
fn katex_and_pdflatex_accept_the_definitions() {
    let d = roots_derivation();
    let t = Real::root_of(&poly(&[-1, -1, 0, 1]), 0).unwrap();
    let mut mixed = Derivation::new();
    mixed.given(
        Label::user("y"),
        Value::Scalar(t + Real::cos_pi(2, 7).unwrap()),
    );
    let mut all = Vec::new();
    for (name, deriv) in [("roots", &d), ("compositum", &mixed)] {
        let opts = RenderOptions::default();
        let groups = [
            ("align*", fragments_of_report(&deriv.to_align(&opts))),
            ("JSON", json_latex_fields(&deriv.to_json())),
            ("step", deriv.latex_fragments()),
        ];
        for (kind, group) in groups {
            assert!(!group.is_empty(), "{name}: no {kind}");
            all.extend(
                group
                    .into_iter()
                    .enumerate()
                    .map(|(i, f)| (format!("{name} {kind} {i}"), f)),
            );
        }
    }
    katex_check_named(&all);
    let report = Report {
        title: "Three roots".to_owned(),
        summary: "The three real roots of one cubic, each its own number field.".to_owned(),
        derivation: d,
        cross_check: None,
    };
    pdflatex_compile(&report.to_document(&RenderOptions::default()));
}

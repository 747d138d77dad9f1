//! KaTeX in strict mode over every fragment: the paper's report, the golden files, every value
//! in every layout, the derivations in every option, and the renderings of `Real`.

use super::check::{
    fragments_of_report, json_latex_fields, katex_check, katex_check_named, project_root,
};
use super::{LAYOUTS, edge_cases, every_layout, every_option, fragments_of_derivation};
use exactdq::formula::{FracLayout, ToFormula, dual_quaternion_formula};
use exactdq::geometry::{Angle, rotation};
use exactdq::paper::{example_1, example_1_derivation, example_1_report};
use exactdq::render::{Report, latex, latex_with};
use exactdq::{Dual, DualQuaternion, Q3, Quadratic, Quaternion, Rational, rational};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;

// ---------------------------------------------------------------- KaTeX on every fragment

#[test]
fn katex_accepts_every_line_of_the_papers_report() {
    let text = example_1_report()
        .expect("the report of Example 1")
        .to_latex(&exactdq::render::RenderOptions::default());
    let fragments = fragments_of_report(&text);
    assert!(
        fragments.iter().any(|f| f.starts_with("\\begin{align*}")),
        "{fragments:?}"
    );
    katex_check(&fragments);
}

#[test]
fn katex_accepts_every_golden_latex_file_and_the_latex_in_the_json() {
    let dir = project_root().join("tests/golden");
    let mut named = Vec::new();
    let mut files = 0;
    for entry in std::fs::read_dir(&dir).expect("tests/golden") {
        let path = entry.expect("a golden file").path();
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
        let Some(name) = name.filter(|n| n.contains(".latex") || n.ends_with(".json")) else {
            continue;
        };
        let text = std::fs::read_to_string(&path).expect("read a golden file");
        files += 1;
        if name.ends_with(".json") {
            for (i, fragment) in json_latex_fields(&text).into_iter().enumerate() {
                named.push((format!("{name} latex field {}", i + 1), fragment));
            }
            continue;
        }
        for (i, fragment) in fragments_of_report(&text).into_iter().enumerate() {
            named.push((format!("{name} fragment {}", i + 1), fragment));
        }
    }
    assert!(files >= 2, "no tests/golden/*.latex* or *.json files");
    assert!(
        named
            .iter()
            .filter(|(n, _)| n.contains("latex field"))
            .count()
            >= 13,
        "the golden JSON has too few latex fields: {named:?}"
    );
    katex_check_named(&named);
}

#[test]
fn katex_accepts_every_value_in_every_layout() {
    let mut fragments = Vec::new();
    // the paper's quantities, exact and in f64
    let exact = example_1::<Q3>().expect("Example 1 in ℚ(√3)");
    let float = example_1::<f64>().expect("Example 1 in f64");
    for dq in [
        &exact.xi,
        &exact.alpha_r,
        &exact.alpha_r_bar,
        &exact.alpha_t,
        &exact.alpha_t_hat,
        &exact.alpha,
        &exact.alpha_tilde,
        &exact.xi_tilde,
    ] {
        fragments.extend(every_layout(dq));
        fragments.extend(every_layout(&dq.conjugate_dual()));
    }
    for dq in [&float.alpha, &float.alpha_tilde, &float.xi_tilde] {
        fragments.extend(every_layout(dq));
    }
    fragments.extend(exact.x_tilde.iter().map(latex));
    fragments.extend(float.x_tilde.iter().map(latex));
    // the edge cases of the layout rules, and their parts
    for dq in edge_cases() {
        fragments.extend(every_layout(&dq));
        fragments.push(latex(&dq.real));
        fragments.push(latex(&Dual::new(dq.real.w.clone(), dq.dual.x.clone())));
    }
    // scalars of every kind
    fragments.extend([
        latex(&rational(-3, 4)),
        latex(&rational(0, 1)),
        latex(&Quadratic::<2>::new(rational(1, 2), rational(-5, 7))),
        latex(&Quadratic::<5>::new(rational(0, 1), rational(1, 1))),
        latex(&-2.25_f64),
        latex(&1e-7_f64),
        latex(&1e300_f64),
        latex(&-0.0_f64),
        latex(&Quaternion::new(-0.5, 1.0, -1.0, 1e-7)),
    ]);
    // random values: one deterministic run of the property-test strategies
    let mut runner = TestRunner::deterministic();
    let random_q3 = crate::support::dual_quaternion_q3();
    let random_large = crate::support::dual_quaternion_q3_large();
    let random_q2 = crate::support::dual_quaternion_of(crate::support::q2);
    for _ in 0..30 {
        let q3 = random_q3.new_tree(&mut runner).expect("a value").current();
        let large = random_large
            .new_tree(&mut runner)
            .expect("a value")
            .current();
        let q2 = random_q2.new_tree(&mut runner).expect("a value").current();
        fragments.extend(every_layout(&q3));
        fragments.extend(every_layout(&large));
        fragments.extend(every_layout(&q2));
    }
    let rationals = crate::support::dual_quaternion_of(crate::support::rational_scalar);
    for _ in 0..20 {
        let q: DualQuaternion<Rational> =
            rationals.new_tree(&mut runner).expect("a value").current();
        fragments.extend(every_layout(&q));
    }
    katex_check(&fragments);
}

// ---------------------------------------------------------------- derivations

#[test]
fn katex_accepts_every_fragment_of_the_papers_derivation_in_every_layout() {
    let exact = example_1_report().expect("Example 1's report");
    let float = Report {
        title: "Example 1 in f64".to_owned(),
        summary: String::new(),
        derivation: example_1_derivation::<f64>().expect("Example 1 in f64"),
        cross_check: None,
    };
    let mut fragments = Vec::new();
    for opts in every_option() {
        fragments_of_derivation("Example 1", &exact, &opts, &mut fragments);
        fragments_of_derivation("Example 1 in f64", &float, &opts, &mut fragments);
    }
    let defaults = exact.derivation.latex_fragments();
    assert_eq!(defaults.len(), exact.derivation.len());
    fragments.extend(
        defaults
            .into_iter()
            .enumerate()
            .map(|(i, f)| (format!("Example 1 default step {}", i + 1), f)),
    );
    katex_check_named(&fragments);
}

// ---------------------------------------------------------------- the general scalar Real

/// Every LaTeX that the rendering of `Real` writes for the cases of `tests/trig.rs` and
/// `src/formula/real/tests.rs`: cos and sin of pπ/q for every q ≤ 24 and 0 ≤ p < 2q (rationals,
/// prime roots, nested radicals, named generators), Gauss's cos(2π/17), values of mixed
/// fields, a user's root θ, rotations as dual quaternions, and every generator definition — as
/// formulas and as the `where $…$` line a derivation adds — with stacked and inline fractions.
#[test]
fn katex_accepts_every_rendering_of_real_values() {
    use exactdq::formula::{GeneratorDefinition, definitions};
    use exactdq::render::definitions_latex;
    use exactdq::scalar::Poly;
    use exactdq::scalar::Real;
    let mut values: Vec<(String, Real)> = Vec::new();
    for q in 1..=24 {
        for p in 0..2 * q {
            let (c, s) =
                <Real as exactdq::Trig>::try_cos_sin_pi(p, q).expect("cos and sin of pπ/q");
            values.push((format!("cos({p}π/{q})"), c));
            values.push((format!("sin({p}π/{q})"), s));
        }
    }
    let sqrt = |x: Real| x.sqrt().expect("a root");
    let mixed = [
        (
            "cos(2π/7) + cos(2π/9)",
            Real::cos_pi(2, 7).expect("cos") + Real::cos_pi(2, 9).expect("cos"),
        ),
        (
            "√2 + √3 + √5",
            sqrt(Real::from(2)) + sqrt(Real::from(3)) + sqrt(Real::from(5)),
        ),
        (
            "√(3 + 2√2)",
            sqrt(Real::from(3) + Real::from(2) * sqrt(Real::from(2))),
        ),
        (
            "cos(π/14) + √7",
            Real::cos_pi(1, 14).expect("cos") + sqrt(Real::from(7)),
        ),
        ("θ² − 1 (plastic number)", {
            let t = Real::root_of(&Poly::from_ints(&[-1, -1, 0, 1]), 0).expect("θ");
            t.clone() * &t - Real::from(1)
        }),
        (
            "3θ, 2θ² = 3",
            Real::root_of(&Poly::from_ints(&[-3, 0, 2]), 1).expect("θ") * Real::from(3),
        ),
    ];
    values.extend(mixed.into_iter().map(|(n, v)| (n.to_owned(), v)));
    let mut fragments = Vec::new();
    let mut defs: Vec<GeneratorDefinition> = Vec::new();
    for (name, v) in &values {
        for l in [FracLayout::Stacked, FracLayout::Inline] {
            fragments.push((format!("{name} ({l:?})"), latex_with(&v.to_formula(), l)));
        }
        defs.extend(definitions([v]));
    }
    for (axis, p, q) in [
        ([0, 0, 1], 1, 4),
        ([1, 1, 1], 1, 4),
        ([1, 2, 2], 2, 7),
        ([1, 1, 0], 2, 5),
    ] {
        let a = rotation(
            axis.map(Real::from),
            Angle::pi_fraction(p, q).expect("an angle"),
        )
        .expect("a rotation");
        for layout in LAYOUTS {
            fragments.push((
                format!("rotation by {p}π/{q} about {axis:?} ({layout:?})"),
                latex(&dual_quaternion_formula(&a, layout)),
            ));
        }
        defs.extend(ToFormula::definitions(&a));
    }
    assert!(defs.len() > 20, "{}", defs.len());
    assert!(defs.iter().any(|d| d.value.is_none()), "a user's root");
    for (i, d) in defs.iter().enumerate() {
        for l in [FracLayout::Stacked, FracLayout::Inline] {
            for f in d.formulas() {
                fragments.push((format!("definition {i} ({l:?})"), latex_with(&f, l)));
            }
            let line = definitions_latex(std::slice::from_ref(d), l).expect("a line");
            for f in fragments_of_report(&line) {
                fragments.push((format!("definition line {i} ({l:?})"), f));
            }
        }
    }
    katex_check_named(&fragments);
}

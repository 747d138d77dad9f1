//! Names in every output: JSON step names are unique and every input names a step (the paper,
//! the Real derivation, a derivation with hostile and non-ASCII names); user names keep their
//! characters in LaTeX fragments (KaTeX strict) and in the standalone document (pdflatex with
//! Debian's basic fonts), and injection attempts stay text.

use crate::validators::check::{
    TempDir, fragments_of_report, json_latex_fields, katex_check_named,
    pdflatex_compile_allowing_overfull_in, pdftotext,
};
use crate::workloads::workload::Json;
use exactdq::Q3;
use exactdq::algebra::Conjugate;
use exactdq::geometry::{
    Angle, conjugate_with, first_then_with, inverse_with, normalize_with, point_coords_with,
    point_with, rotation_about_with, rotation_cos_sin_half_with, rotation_with, transform_with,
};
use exactdq::render::{RenderOptions, Report};
use exactdq::trace::{Derivation, Label, Names, Operation, Step, Value};
use exactdq::{DualQuaternion, rational};
use std::collections::HashSet;

/// Checks the JSON contract (README, "JSON schema"): names unique; every input the name of an
/// earlier step, and `input_steps` that step's index. Returns the names.
fn assert_inputs_name_steps(json: &str) -> Vec<String> {
    let doc = Json::parse(json).unwrap_or_else(|e| panic!("{e}"));
    let steps = doc
        .field("steps")
        .and_then(|s| s.array("steps"))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut names: Vec<String> = Vec::new();
    for (i, step) in steps.iter().enumerate() {
        let text = |key: &str| {
            step.field(key)
                .and_then(|v| v.string(key))
                .map(str::to_owned)
        };
        let name = text("name").unwrap_or_else(|e| panic!("step {i}: {e}"));
        assert!(
            !names.contains(&name),
            "step {i}: the name {name:?} is taken"
        );
        let inputs = step.field("inputs").and_then(|v| v.array("inputs"));
        let holders = step
            .field("input_steps")
            .and_then(|v| v.array("input_steps"));
        let (inputs, holders) = (
            inputs.unwrap_or_else(|e| panic!("{e}")),
            holders.unwrap_or_else(|e| panic!("{e}")),
        );
        assert_eq!(inputs.len(), holders.len(), "step {name}");
        for (input, holder) in inputs.iter().zip(holders) {
            let input = input.string("input").unwrap_or_else(|e| panic!("{e}"));
            let at = names.iter().position(|n| n == input);
            assert!(
                at.is_some(),
                "step {name}: the input {input:?} is no earlier step's name"
            );
            assert_eq!(
                holder,
                &Json::Number(at.unwrap_or_default().to_string()),
                "step {name}: input {input}"
            );
        }
        names.push(name);
    }
    names
}

#[test]
fn every_input_of_the_paper_names_a_step() {
    let report = exactdq::paper::example_1_report().expect("Example 1");
    let names = assert_inputs_name_steps(&report.to_json());
    assert_eq!(
        names,
        assert_inputs_name_steps(&report.derivation.to_json())
    );
    // α̃ = α̃_r · α̂_t takes α̃_r from the step ᾱ_r, which says it is also α̃_r
    let doc = Json::parse(&report.to_json()).unwrap_or_else(|e| panic!("{e}"));
    let steps = doc
        .field("steps")
        .and_then(|s| s.array("steps"))
        .unwrap_or_else(|e| panic!("{e}"));
    let step = |name: &str| {
        steps
            .iter()
            .find(|s| s.get("name") == Some(&Json::String(name.to_owned())))
            .unwrap_or_else(|| panic!("no step {name}"))
    };
    assert_eq!(
        step("alpha_tilde").get("inputs"),
        Some(&Json::Array(vec![
            Json::String("alpha_r_bar".to_owned()),
            Json::String("alpha_t_hat".to_owned())
        ]))
    );
    assert_eq!(
        step("alpha_r_bar").get("aliases"),
        Some(&Json::Array(vec![Json::String("alpha_r_tilde".to_owned())]))
    );
}

#[test]
fn every_input_of_the_real_derivation_names_a_step() {
    let report = crate::real_derivation::real_report();
    let names = assert_inputs_name_steps(&report.to_json());
    assert!(names.len() >= 12, "{names:?}");
}

/// Names that collide once made identifiers, or that LaTeX and pdflatex cannot take as they are.
const NAMES: [&str; 10] = [
    "x_2",
    "x^2",
    "вектор",
    "θ₁ → 旋转",
    "α₃",
    r"\input{secrets.tex}",
    r"}\end{document}",
    "~tilde",
    "ðþ",
    "a☃",
];

/// A derivation over every traced algorithm with user names: two norms `N` (the inverse's and
/// the normalisation's), `x_2` and `x^2`, Cyrillic, CJK, subscripts, injections. Every input is
/// recorded first.
fn hostile_derivation() -> Derivation<Q3> {
    let q = |n: i64, d: i64| Q3::from(rational(n, d));
    let l = |i: usize| Label::user(NAMES[i]);
    let mut d = Derivation::new();
    let (u, p) = ([q(1, 3), q(2, 3), q(2, 3)], [q(1, 1), q(0, 1), q(0, 1)]);
    let phi = Angle::degrees(60);
    d.given(l(0), Value::Vector(u.clone()));
    d.given(
        l(1),
        Value::Angle(exactdq::geometry::Angle::frac_pi::<1, 3>()),
    );
    d.given(l(2), Value::Vector(p.clone()));
    let r = rotation_with(u.clone(), phi, &Names::new(l(3), [l(0), l(1)]), &mut d).expect("π/3");
    let about = rotation_about_with(u, phi, p, &Names::new(l(4), [l(0), l(1), l(2)]), &mut d)
        .expect("about p");
    let m = first_then_with(&r, &about, &Names::new(l(5), [l(3), l(4)]), &mut d);
    conjugate_with(Conjugate::Dual, &m, &Names::new(l(6), [l(5)]), &mut d);
    inverse_with(&m, &Names::new(l(7), [l(5)]), &mut d).expect("a unit");
    let twice = m.scale(&q(2, 1));
    d.push(
        Step::new(
            l(8),
            Operation::Product,
            Value::DualQuaternion(twice.clone()),
        )
        .with_inputs([l(5)]),
    );
    normalize_with(&twice, &Names::new(l(9), [l(8)]), &mut d).expect("2m normalises");
    let (c, s) = (Label::user("c½"), Label::user("s½"));
    d.given(c.clone(), Value::Scalar(q(3, 5)));
    d.given(s.clone(), Value::Scalar(q(4, 5)));
    let axis = [q(0, 1), q(0, 1), q(2, 1)];
    d.given(Label::user("axis z"), Value::Vector(axis.clone()));
    let half = rotation_cos_sin_half_with(
        axis,
        q(3, 5),
        q(4, 5),
        &Names::new(Label::user("ρ"), [Label::user("axis z"), c, s]),
        &mut d,
    )
    .expect("3² + 4² = 5²");
    let x = [q(4, 1), q(2, 1), q(2, 1)];
    d.given(Label::user("X"), Value::Point(x.clone()));
    let xi = point_with(x, &Names::new(Label::user("ξ"), [Label::user("X")]), &mut d);
    let moved = transform_with(
        &half,
        &xi,
        &Names::new(Label::user("ξ'"), [Label::user("ρ"), Label::user("ξ")]),
        &mut d,
    );
    point_coords_with(
        &moved,
        &Names::new(Label::user("X'"), [Label::user("ξ'")]),
        &mut d,
    );
    d
}

fn hostile_report() -> Report<Q3> {
    Report {
        title: format!("Names: {}", NAMES.join(" ")),
        summary: "вектор α₃ x^2 ~ 旋转 THE-END-OF-THE-SUMMARY".to_owned(),
        derivation: hostile_derivation(),
        cross_check: None,
    }
}

#[test]
fn hostile_names_are_unique_and_every_input_names_a_step() {
    let report = hostile_report();
    let names = assert_inputs_name_steps(&report.to_json());
    // x_2 and x^2 stay apart; the two norms N are told apart; no name is lost to `_`
    assert_eq!(names[0], "x_2");
    assert_eq!(names[1], "x_u005e2");
    assert_eq!(names[2], "_u0432_u0435_u043a_u0442_u043e_u0440");
    assert_eq!(names[3], "theta_u2081_u0020_u2192_u0020_u65cb_u8f6c");
    let norms: Vec<&String> = names.iter().filter(|n| n.starts_with('N')).collect();
    assert_eq!(norms, ["N", "N_2"], "{names:?}");
    let distinct: HashSet<&String> = names.iter().collect();
    assert_eq!(distinct.len(), names.len());
    assert!(
        names
            .iter()
            .all(|n| n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')),
        "{names:?}"
    );
    // the JSON strings themselves keep the user's text
    let json = report.to_json();
    assert!(json.contains(r#""text": "θ₁ → 旋转""#), "{json}");
}

#[test]
fn user_names_keep_their_characters_in_latex() {
    let d = hostile_derivation();
    let fragments = d.latex_fragments().join("\n");
    for needle in [
        r"\mathrm{\text{вектор}}",
        r"\mathrm{\alpha{}_{3}}",
        r"\mathrm{\theta{}_{1}\ \rightarrow{}\ \text{旋转}}",
        r"\mathrm{x\text{\textasciicircum{}}2}",
        r"\mathrm{\text{\textasciitilde{}}tilde}",
        r"\mathrm{a\langle\text{U+2603}\rangle{}}",
        r"\mathrm{\backslash{}input\{secrets.tex\}}",
    ] {
        assert!(fragments.contains(needle), "no {needle} in\n{fragments}");
    }
    assert!(!fragments.contains('?'), "{fragments}");
    assert!(
        !fragments.contains(r"\wedge") && !fragments.contains(r"\sim"),
        "{fragments}"
    );
    // KaTeX (strict) takes every fragment: steps, the align* block, the report's lines, JSON
    let report = hostile_report();
    let opts = RenderOptions::default();
    let mut all: Vec<(String, String)> = Vec::new();
    for (i, f) in d.latex_fragments().into_iter().enumerate() {
        all.push((format!("step {}", i + 1), f));
    }
    for f in fragments_of_report(&d.to_align(&opts)) {
        all.push(("align*".to_owned(), f));
    }
    for f in fragments_of_report(&report.to_latex(&opts)) {
        all.push(("report".to_owned(), f));
    }
    for f in json_latex_fields(&report.to_json()) {
        all.push(("JSON".to_owned(), f));
    }
    for step in d.steps() {
        if let Some(note) = &step.note {
            let note = exactdq::render::note_latex(note, opts.fractions);
            all.push(("note".to_owned(), format!("\\text{{{note}}}")));
        }
    }
    all.push((
        "title".to_owned(),
        format!(
            "\\text{{{}}}",
            exactdq::render::note_latex(
                &exactdq::trace::Note::new().text(report.title.clone()),
                opts.fractions
            )
        ),
    ));
    katex_check_named(&all);
}

#[test]
fn user_names_compile_with_pdflatex_and_stay_distinguishable() {
    let report = hostile_report();
    let document = report.to_document(&RenderOptions::default());
    assert!(
        document.contains("\\DeclareUnicodeCharacter{0432}"),
        "{document}"
    );
    assert!(!document.contains('?'), "{document}");
    let dir = TempDir::new("unicode-names");
    std::fs::write(dir.path().join("secrets.tex"), "TOP-SECRET-CONTENT\n").expect("secrets.tex");
    // no errors; rows with many code points may be wider than the page (the row breaker counts
    // a letter as one character), as with the other hostile names in validators/documents.rs
    let compiled = pdflatex_compile_allowing_overfull_in(dir.path(), &document);
    let local = compiled.inputs.iter().filter(|p| p.contains("secrets"));
    assert_eq!(local.count(), 0, "pdflatex read {:?}", compiled.inputs);
    let text = pdftotext(&compiled.pdf);
    assert!(!text.contains("TOP-SECRET"), "{text}");
    let flat: String = text.split_whitespace().collect();
    for needle in [
        "⟨U+0432⟩⟨U+0435⟩⟨U+043A⟩⟨U+0442⟩⟨U+043E⟩⟨U+0440⟩", // вектор
        "⟨U+65CB⟩⟨U+8F6C⟩",                                 // 旋转
        "⟨U+00F0⟩⟨U+00FE⟩",                                 // ðþ
        "⟨U+2603⟩",                                         // ☃
        r"\input{secrets.tex}",
        "THE-END-OF-THE-SUMMARY",
    ] {
        assert!(flat.contains(needle), "no {needle} in the text:\n{text}");
    }
    assert!(!text.contains('∧') && !text.contains('∼'), "{text}");
}

#[test]
fn the_derivation_names_stay_apart_when_labels_repeat() {
    // one label recorded twice, and an input given by the label of a later step only
    let one = DualQuaternion::<Q3>::identity();
    let mut d = Derivation::new();
    d.given(Label::user("a"), Value::DualQuaternion(one.clone()));
    first_then_with(
        &one,
        &one,
        &Names::new(Label::user("a"), [Label::user("a"), Label::user("a")]),
        &mut d,
    );
    assert_eq!(d.step_names(), ["a", "a_2"]);
    assert_eq!(d.input_steps(), [vec![], vec![Some(0), Some(0)]]);
    let names = assert_inputs_name_steps(&d.to_json());
    assert_eq!(names, ["a", "a_2"]);
}

//! The trace layer and the derivation outputs: traced and untraced algorithms agree (exactly, on
//! ℚ(√3), and on f64), each algorithm records what it should, the layouts, line breaking, the
//! escaping of user names, JSON.

use exactdq::algebra::Conjugate;
use exactdq::formula::{Formula, FracLayout, Layout, ToFormula};
use exactdq::geometry::names::{self, ALPHA, BETA};
use exactdq::geometry::{
    Angle, conjugate, conjugate_with, first_then, first_then_with, inverse, inverse_with,
    normalize, normalize_with, point, point_coords, point_coords_with, point_with, product,
    product_with, rotation, rotation_with, transform, transform_point, transform_point_with,
    transform_with, translation, translation_with,
};
use exactdq::paper::{example_1_derivation, example_1_report};
use exactdq::render::{RenderOptions, Report, latex, text};
use exactdq::trace::{Derivation, Label, Names, Operation, Value};
use exactdq::{DualQuaternion, Q3, Ring, Sqrt, Trig, rational};

/// Runs every algorithm untraced and traced over `T` and checks they agree, and what is recorded.
fn traced_equals_untraced<T: Trig + Sqrt>() {
    let q = |n, d| T::from_rational(&rational(n, d));
    let axis = [q(2, 1), q(-1, 1), q(2, 1)]; // length 3: normalised exactly
    let angle = Angle::pi_fraction(2, 3).unwrap();
    let shift = [q(1, 2), q(-5, 1), q(3, 1)];
    let p = [q(4, 1), q(-2, 3), q(7, 5)];
    let mut d = Derivation::<T>::new();

    let r = rotation(axis.clone(), angle).unwrap();
    assert_eq!(
        rotation_with(axis, angle, &names::ROTATION, &mut d).unwrap(),
        r
    );
    let ops: Vec<_> = d.steps().iter().map(|s| s.operation).collect();
    assert_eq!(ops, [Operation::AxisNormalisation, Operation::Rotation]);

    let t = translation(shift.clone());
    assert_eq!(translation_with(shift, &names::TRANSLATION, &mut d), t);
    let m = first_then(&r, &t);
    assert_eq!(first_then_with(&r, &t, &names::FIRST_THEN, &mut d), m);
    assert_eq!(m, &t * &r);
    assert_eq!(
        product_with(&t, &r, &names::PRODUCT, &mut d),
        product(&t, &r)
    );
    for kind in [Conjugate::Quaternion, Conjugate::Dual, Conjugate::Combined] {
        let c = conjugate_with(kind, &m, &names::CONJUGATE, &mut d);
        assert_eq!(c, conjugate(kind, &m));
        assert_eq!(c, m.conjugate(kind));
        assert_eq!(
            d.steps().last().unwrap().operation,
            Operation::Conjugate(kind)
        );
    }
    let xi = point(p.clone());
    assert_eq!(point_with(p.clone(), &names::POINT, &mut d), xi);
    let moved = transform(&m, &xi);
    let before = d.len();
    assert_eq!(transform_with(&m, &xi, &names::TRANSFORM, &mut d), moved);
    assert_eq!(d.len(), before + 2); // the conjugate α̃, then the sandwich
    assert_eq!(
        point_coords_with(&moved, &names::READ_BACK, &mut d),
        point_coords(&moved)
    );
    if T::is_exact() {
        assert_eq!(
            transform_point_with(&m, p.clone(), &names::TRANSFORM_POINT, &mut d).unwrap(),
            point_coords(&moved)
        );
        assert_eq!(transform_point(&m, p).unwrap(), point_coords(&moved));
    }
    let inv = inverse(&m).unwrap();
    assert_eq!(inverse_with(&m, &names::INVERSE, &mut d).unwrap(), inv);
    let scaled = m.scale(&q(4, 1));
    let unit = normalize(&scaled).unwrap();
    assert_eq!(
        normalize_with(&scaled, &names::NORMALIZE, &mut d).unwrap(),
        unit
    );
    if T::is_exact() {
        assert_eq!(&m * &inv, DualQuaternion::identity());
        assert_eq!(unit, m);
    }
}

#[test]
fn traced_and_untraced_agree_exactly_and_in_f64() {
    traced_equals_untraced::<Q3>();
    traced_equals_untraced::<f64>();
}

#[test]
fn a_conjugate_says_which_one_it_is() {
    let t = translation([rational(2, 1), rational(0, 1), rational(0, 1)]);
    let at = Label::sub(ALPHA, names::SUB_T);
    let mut d = Derivation::new();
    // named by its own accent: no rule
    conjugate_with(
        Conjugate::Dual,
        &t,
        &Names::new(at.with_accent(exactdq::formula::Accent::Hat), [at.clone()]),
        &mut d,
    );
    // named with another accent (as the paper does): the rule shows the conjugate taken
    conjugate_with(
        Conjugate::Combined,
        &t,
        &Names::new(at.with_accent(exactdq::formula::Accent::Hat), [at.clone()]),
        &mut d,
    );
    let f = d.latex_fragments();
    assert_eq!(f[0], r"\hat{\alpha}_t = 1 - \varepsilon i");
    assert_eq!(
        f[1],
        r"\hat{\alpha}_t = \tilde{\alpha}_t = 1 + \varepsilon i"
    );
}

#[test]
fn every_layout_and_fraction_style() {
    let d = example_1_derivation::<Q3>().unwrap();
    let alpha = |layout, fractions| {
        let opts = RenderOptions {
            layout,
            fractions,
            ..RenderOptions::default()
        };
        d.latex_fragments_with(&opts)[9].clone()
    };
    assert_eq!(
        alpha(Layout::Terms, FracLayout::Stacked),
        r"\alpha = \alpha_t \cdot \alpha_r = \frac{\sqrt{3}}{2} + \frac{1}{6} i + \frac{1}{3} j + \frac{1}{3} k + \frac{3}{4}\varepsilon + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon i + \left(\frac{5}{12} - \frac{\sqrt{3}}{2}\right)\varepsilon j + \left(-\frac{1}{3} - \frac{\sqrt{3}}{4}\right)\varepsilon k"
    );
    assert_eq!(
        alpha(Layout::Parts, FracLayout::Inline),
        r"\alpha = \alpha_t \cdot \alpha_r = \sqrt{3}/2 + 1/6 i + 1/3 j + 1/3 k + \varepsilon\left(3/4 + \left(-1/6 - 3\sqrt{3}/4\right) i + \left(5/12 - \sqrt{3}/2\right) j + \left(-1/3 - \sqrt{3}/4\right) k\right)"
    );
    assert_eq!(
        alpha(Layout::ScalarVector, FracLayout::Stacked),
        r"\alpha = \alpha_t \cdot \alpha_r = \left(\frac{\sqrt{3}}{2} + \frac{3}{4}\varepsilon, \left(\frac{1}{6} + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon, \frac{1}{3} + \left(\frac{5}{12} - \frac{\sqrt{3}}{2}\right)\varepsilon, \frac{1}{3} + \left(-\frac{1}{3} - \frac{\sqrt{3}}{4}\right)\varepsilon\right)\right)"
    );
}

#[test]
fn long_values_are_broken_inside_align() {
    let d = example_1_derivation::<Q3>().unwrap();
    let block = d.to_align(&RenderOptions::default());
    assert!(block.starts_with("\\begin{align*}\nX &= "), "{block}");
    assert!(block.ends_with("\\end{align*}\n"));
    assert!(block.contains("\\alpha &= \\alpha_t \\cdot \\alpha_r \\\\\n&= \\frac{\\sqrt{3}}{2}"));
    assert!(block.contains("\\\\\n&\\quad + \\left(\\frac{1}{3}"));
    // narrower: more rows, never an empty one; a negative first term folds into `\quad -`
    let narrow = RenderOptions {
        width: 20.0,
        ..RenderOptions::default()
    };
    let block = d.to_align(&narrow);
    assert!(block.lines().count() > 34, "{block}");
    assert!(block.lines().all(|l| l.trim() != "&\\quad +"));
    assert!(
        block.contains("&\\quad - \\frac{1}{2}\\varepsilon k"),
        "{block}"
    );
}

#[test]
fn plain_text_reads_like_the_paper() {
    let d = example_1_derivation::<Q3>().unwrap();
    let t = d.to_text(&RenderOptions::default());
    assert!(
        t.contains("α = α_t·α_r = √3/2 + 3/4ε + (1/6 + (−1/6 − 3√3/4)ε)i + "),
        "{t}"
    );
    assert!(
        t.contains(
            "α̂_t = α̃_t = 1 − 3/2εi − εj − 1/2εk    [combined conjugate r̄ − εd̄ (third kind)]"
        ),
        "{t}"
    );
    assert!(
        t.contains("ξ̃ = α·ξ·α̃ = 1 − 1/3εi + (1/3 + √3)εj + (4/3 − √3)εk"),
        "{t}"
    );
}

#[test]
fn json_has_one_object_per_step_in_sympy_syntax() {
    let r = example_1_report().unwrap();
    let json = r.to_json();
    let doc: exactdq::render::json::Document =
        serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}\n{json}"));
    assert_eq!(doc.steps.len(), r.derivation.len());
    assert_eq!(json.matches("\"index\": ").count(), r.derivation.len());
    let step = |name: &str| {
        doc.steps
            .iter()
            .find(|s| s.name == name)
            .unwrap_or_else(|| panic!("no step {name}"))
    };
    // α's eight coefficients, in the order [1, i, j, k, ε, εi, εj, εk]
    let alpha = step("alpha");
    assert_eq!(
        alpha.exact,
        [
            "sqrt(3)/2",
            "1/6",
            "1/3",
            "1/3",
            "3/4",
            "-1/6 - 3*sqrt(3)/4",
            "5/12 - sqrt(3)/2",
            "-1/3 - sqrt(3)/4"
        ]
    );
    assert_eq!(
        alpha.float,
        [
            0.8660254037844386,
            0.16666666666666666,
            0.3333333333333333,
            0.3333333333333333,
            0.75,
            -1.4657047723433247,
            -0.44935873711777197,
            -0.7663460352255527
        ]
        .map(Some)
    );
    assert!(
        doc.steps
            .iter()
            .any(|s| s.operation == "conjugate_combined")
    );
    assert_eq!(step("phi").exact, ["pi/3"]);
    let check = doc
        .cross_check
        .flatten()
        .unwrap_or_else(|| panic!("{json}"));
    assert_eq!(check.max_abs_error, 4.996003610813204e-16);
    assert!(
        json.contains(r#""max_abs_error": 4.996003610813204e-16"#),
        "{json}"
    );
    // balanced, and no raw control characters inside strings
    assert_eq!(json.matches('{').count(), json.matches('}').count());
    assert!(!json.contains('\t'));
}

/// A report whose every user-supplied text tries to inject LaTeX.
fn hostile_report() -> Report<exactdq::Rational> {
    let mut d = Derivation::new();
    let a = translation([rational(1, 1), rational(0, 1), rational(0, 1)]);
    let b = translation([rational(0, 1), rational(1, 2), rational(0, 1)]);
    let la = Label::user(r"\input{secrets.tex}");
    let lb = Label::user(r"}\end{document}");
    d.given(la.clone(), Value::DualQuaternion(a.clone()));
    d.given(lb.clone(), Value::DualQuaternion(b.clone()));
    first_then_with(
        &a,
        &b,
        &Names::new(Label::user("x_1^2 & 100% #$~"), [la, lb]),
        &mut d,
    );
    Report {
        title: r"\input{secrets.tex} }\end{document} \def\x{}".to_owned(),
        summary: "$\\x$ & % # _ ^ ~ { }".to_owned(),
        derivation: d,
        cross_check: None,
    }
}

#[test]
fn user_names_cannot_inject_latex() {
    let r = hostile_report();
    let doc = r.to_document(&RenderOptions::default());
    for bad in [r"\input", r"\end{document}", r"\def"] {
        // the only `\end{document}` is the document's own, at the very end
        let hits = doc.matches(bad).count();
        let allowed = usize::from(bad == r"\end{document}");
        assert_eq!(hits, allowed, "{bad} in\n{doc}");
    }
    assert!(doc.ends_with("\\end{document}\n"));
    assert!(
        doc.contains(r"\textbackslash{}input\{secrets.tex\}"),
        "{doc}"
    );
    assert!(
        doc.contains(r"\mathrm{\backslash{}input\{secrets.tex\}}"),
        "{doc}"
    );
    assert!(
        doc.contains(r"\mathrm{\}\backslash{}end\{document\}}"),
        "{doc}"
    );
    assert!(
        doc.contains(
            r"\mathrm{x\_1\text{\textasciicircum{}}2\ \&\ 100\%\ \#\$\text{\textasciitilde{}}}"
        ),
        "{doc}"
    );
    for f in r.derivation.latex_fragments() {
        assert!(!f.contains(r"\input"), "{f}");
    }
    // JSON and text keep the names as text, escaped for JSON
    let json = r.to_json();
    assert!(json.contains(r#""text": "\\input{secrets.tex}""#), "{json}");
    assert!(
        r.to_text(&RenderOptions::default())
            .contains(r"\input{secrets.tex} =")
    );
}

#[test]
fn fragments_are_generic_over_the_scalar() {
    // f64 prints decimals; the same layout rules
    let d = example_1_derivation::<f64>().unwrap();
    let f = d.latex_fragments();
    assert_eq!(f.len(), 13);
    assert!(
        f[5].starts_with(r"\alpha_r = \cos\left(\frac{\varphi}{2}\right)"),
        "{}",
        f[5]
    );
    assert!(f[5].ends_with(r"= 0.8660254037844386 + 0.16666666666666666 i + 0.3333333333333333 j + 0.3333333333333333 k"), "{}", f[5]);
    let v = Value::Scalar(Q3::new(rational(4, 3), rational(-1, 1)));
    assert_eq!(
        text(&exactdq::render::value_formula(&v, Layout::Paper)),
        "4/3 − √3"
    );
    assert_eq!(latex(&Formula::int(-2)), "-2");
    let _: fn(&Q3) -> Formula = ToFormula::to_formula;
    let _ = (BETA, <Q3 as Ring>::is_exact());
}

#[test]
fn a_document_with_hostile_names_compiles_and_shows_them_as_text() {
    let doc = hostile_report().to_document(&RenderOptions::default());
    let log = crate::validators::check::pdflatex_compile(&doc);
    assert!(
        !log.contains("secrets.tex"),
        "pdflatex read the file: {log}"
    );
    // and KaTeX reads every fragment
    crate::validators::check::katex_check(&hostile_report().derivation.latex_fragments());
}

#[test]
fn json_parses_and_every_step_has_the_schemas_keys() {
    use crate::workloads::workload::Json; // the minimal JSON reader of the workload tests
    let r = example_1_report().unwrap();
    let doc = Json::parse(&r.to_json()).unwrap_or_else(|e| panic!("{e}"));
    let Json::Object(top) = doc else {
        panic!("not an object")
    };
    let keys: Vec<&str> = top.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(
        keys,
        [
            "format",
            "version",
            "title",
            "summary",
            "steps",
            "definitions",
            "cross_check"
        ]
    );
    let Some((_, Json::Array(steps))) = top.iter().find(|(k, _)| k == "steps") else {
        panic!("no steps")
    };
    assert_eq!(steps.len(), r.derivation.len());
    for step in steps {
        let Json::Object(fields) = step else {
            panic!("a step is not an object")
        };
        let keys: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
        assert_eq!(
            keys,
            [
                "index",
                "name",
                "symbol",
                "rule",
                "inputs",
                "input_steps",
                "aliases",
                "operation",
                "description",
                "kind",
                "exact",
                "f64",
                "note"
            ]
        );
        let get = |k: &str| &fields.iter().find(|(key, _)| key == k).unwrap().1;
        let (Json::Array(exact), Json::Array(float)) = (get("exact"), get("f64")) else {
            panic!("exact and f64 are arrays")
        };
        assert_eq!(exact.len(), float.len());
        assert!(exact.iter().all(|e| matches!(e, Json::String(_))));
        assert!(float.iter().all(|f| matches!(f, Json::Number(_))));
    }
    // the hostile names survive the round trip as text
    let json = hostile_report().to_json();
    let parsed = Json::parse(&json).unwrap_or_else(|e| panic!("{e}"));
    assert!(format!("{parsed:?}").contains(r#"String("\\input{secrets.tex}")"#));
}

#[test]
fn the_f64_derivation_makes_a_document_that_compiles_too() {
    // the same generic derivation over f64: long decimals, broken across rows like surds
    let r = Report {
        title: "Example 1 in f64".to_owned(),
        summary: String::new(),
        derivation: example_1_derivation::<f64>().unwrap(),
        cross_check: None,
    };
    let doc = r.to_document(&RenderOptions::default());
    crate::validators::check::pdflatex_compile(&doc);
    crate::validators::check::katex_check(&r.derivation.latex_fragments());
}

#[test]
fn every_layout_makes_a_document_without_overfull_boxes() {
    for layout in [Layout::Terms, Layout::Parts, Layout::ScalarVector] {
        for fractions in [FracLayout::Stacked, FracLayout::Inline] {
            let opts = RenderOptions {
                layout,
                fractions,
                ..RenderOptions::default()
            };
            let r = example_1_report().unwrap();
            crate::validators::check::pdflatex_compile(&r.to_document(&opts));
        }
    }
}

#[test]
fn katex_accepts_every_fragment_of_the_report_in_every_layout() {
    let r = example_1_report().unwrap();
    let mut all = Vec::new();
    for layout in [
        Layout::Paper,
        Layout::Terms,
        Layout::Parts,
        Layout::ScalarVector,
    ] {
        for fractions in [FracLayout::Stacked, FracLayout::Inline] {
            for width in [52.0, 20.0] {
                let opts = RenderOptions {
                    layout,
                    fractions,
                    width,
                };
                all.extend(r.latex_fragments(&opts));
            }
        }
    }
    crate::validators::check::katex_check(&all);
}

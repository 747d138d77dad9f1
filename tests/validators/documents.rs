//! pdflatex on the documents: Example 1 and the golden documents, a derivation too long for a
//! page, hostile names, every traced algorithm, and the README's picture.

use super::check::{
    TempDir, katex_check_named, pdflatex_compile, pdflatex_compile_allowing_overfull_in,
    pdflatex_compile_in, pdftotext, project_root,
};
use super::{every_option, fragments_of_derivation};
use exactdq::formula::{Symbol, ToFormula};
use exactdq::geometry::names::{ALPHA, BETA};
use exactdq::geometry::{
    Angle, first_then_with, rotation, rotation_with, translation, translation_with,
};
use exactdq::paper::example_1_document;
use exactdq::render::{RenderOptions, Report};
use exactdq::trace::{Derivation, Label, Names, Value};
use exactdq::{DualQuaternion, Q3, rational};

// ---------------------------------------------------------------- pdflatex on the document

#[test]
fn the_example_document_compiles_without_errors_or_overfull_boxes() {
    let document = example_1_document();
    assert!(document.starts_with("\\documentclass"), "{document}");
    let log = pdflatex_compile(&document);
    assert!(log.contains("Output written on doc.pdf"), "{log}");
}

#[test]
fn every_golden_standalone_document_compiles() {
    let dir = project_root().join("tests/golden");
    let mut documents = 0;
    for entry in std::fs::read_dir(&dir).expect("tests/golden") {
        let path = entry.expect("a golden file").path();
        if path.extension().is_some_and(|e| e == "tex") {
            let tex = std::fs::read_to_string(&path).expect("read a golden document");
            documents += 1;
            let log = pdflatex_compile(&tex);
            assert!(
                log.contains("Output written on doc.pdf"),
                "{}",
                path.display()
            );
        }
    }
    assert!(documents >= 1, "no tests/golden/*.tex");
}

#[test]
fn the_example_document_reads_as_the_paper() {
    let dir = TempDir::new("example-text");
    let compiled = pdflatex_compile_in(dir.path(), &example_1_document());
    let text = pdftotext(&compiled.pdf);
    // the title, the sections, the notes on the paper's conjugate labels, the cross-check
    for needle in [
        "Example 1",
        "Given",
        "Steps",
        "Result",
        "Note:",
        "second kind",
        "cross-check",
        "Largest absolute error",
    ] {
        assert!(text.contains(needle), "no {needle:?} in the text:\n{text}");
    }
    assert!(pages(&compiled.log) <= 3, "{} pages", pages(&compiled.log));
}

// ---------------------------------------------------------------- the README's picture

/// The width and height of a PNG, from its IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(
        bytes.len() > 24 && bytes.starts_with(b"\x89PNG\r\n\x1a\n") && &bytes[12..16] == b"IHDR",
        "not a PNG"
    );
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

#[test]
fn scripts_picture_regenerates_the_committed_picture() {
    let dir = TempDir::new("picture");
    let tex = dir.path().join("example-1.tex");
    std::fs::write(&tex, example_1_document()).expect("write the document");
    let committed_text = std::fs::read_to_string(project_root().join("docs/example-1.txt"))
        .expect("docs/example-1.txt (made by scripts/picture)");
    let committed_png = std::fs::read(project_root().join("docs/example-1.png"))
        .expect("docs/example-1.png (made by scripts/picture)");
    // Twice, on two different dates: the page must not depend on the day it is made.
    for (run, epoch) in ["1000000000", "2000000000"].into_iter().enumerate() {
        let out = dir.path().join(format!("out-{run}"));
        let result = std::process::Command::new(project_root().join("scripts/picture"))
            .arg("--tex")
            .arg(&tex)
            .arg(&out)
            .env("SOURCE_DATE_EPOCH", epoch)
            .env("FORCE_SOURCE_DATE", "1")
            .stdin(std::process::Stdio::null())
            .output()
            .expect("run scripts/picture");
        assert!(
            result.status.success(),
            "scripts/picture failed:\n{}{}",
            String::from_utf8_lossy(&result.stdout),
            String::from_utf8_lossy(&result.stderr)
        );
        let text = std::fs::read_to_string(out.join("example-1.txt")).expect("example-1.txt");
        assert!(
            text == committed_text,
            "the compiled Example 1 reads differently from the committed docs/example-1.txt: \
             run scripts/picture and commit docs/example-1.png and docs/example-1.txt\n\
             --- committed ---\n{committed_text}\n--- now ---\n{text}"
        );
        let png = std::fs::read(out.join("example-1.png")).expect("example-1.png");
        let size = png_size(&png);
        assert!(size.0 >= 800, "{size:?}: not readable at 110 dpi");
        // the picture itself, byte for byte: a stale PNG beside a fresh text fails here
        assert!(
            png == committed_png,
            "the regenerated page 1 ({size:?}, {} bytes) differs from the committed \
             docs/example-1.png ({:?}, {} bytes): run scripts/picture and commit docs/",
            png.len(),
            png_size(&committed_png),
            committed_png.len()
        );
    }
}

// ---------------------------------------------------------------- derivations

/// A derivation of `n` compositions, α_k = β_k · α_{k−1}, alternating the paper's rotation and
/// translation: far too long for one page.
fn chain_of_compositions(n: usize) -> Report<Q3> {
    let lift = |v: [i64; 3], d: i64| v.map(|c| Q3::from(rational(c, d)));
    let turn = rotation(lift([1, 2, 2], 3), Angle::degrees(60)).expect("a rotation in ℚ(√3)");
    let shift = translation(lift([-3, -2, -1], 1));
    let alpha = |k: usize| Label::sub(ALPHA, Symbol::user(&k.to_string()));
    let beta = |k: usize| Label::sub(BETA, Symbol::user(&k.to_string()));
    let mut d = Derivation::new();
    d.given(alpha(0), Value::DualQuaternion(turn.clone()));
    d.given(beta(1), Value::DualQuaternion(shift.clone()));
    let mut acc = turn.clone();
    for k in 1..=n {
        let step = if k % 2 == 1 { &shift } else { &turn };
        let names = Names::new(alpha(k), [alpha(k - 1), beta(k)]);
        acc = first_then_with(&acc, step, &names, &mut d);
    }
    Report {
        title: format!("A chain of {n} compositions"),
        summary: "Each step composes the previous motion with a rotation or a translation."
            .to_owned(),
        derivation: d,
        cross_check: None,
    }
}

/// The number of pages pdflatex wrote, from its log.
fn pages(log: &str) -> usize {
    let (_, rest) = log
        .split_once("Output written on doc.pdf (")
        .expect("an output line in the log");
    rest.split(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .expect("a page count")
}

#[test]
fn a_derivation_too_long_for_a_page_still_compiles() {
    let report = chain_of_compositions(40);
    assert_eq!(report.derivation.len(), 42);
    let mut fragments = Vec::new();
    for opts in [RenderOptions::default(), every_option()[3]] {
        let log = pdflatex_compile(&report.to_document(&opts));
        assert!(pages(&log) >= 3, "{} pages", pages(&log));
        fragments_of_derivation("the chain", &report, &opts, &mut fragments);
    }
    katex_check_named(&fragments);
}

/// Names that try to inject LaTeX.
const HOSTILE: [&str; 6] = [
    r"\input{secrets.tex}",
    r"}\end{document}",
    r"\end{align*}\input{secrets.tex}\begin{align*}",
    r"$\input secrets $ & # % ^ _ ~ \\",
    r"\catcode`\@=0 @input{secrets.tex}",
    "\\def\\x{\\input{secrets.tex}}\\x\n\\immediate\\write18{touch pwned}",
];

#[test]
fn hostile_names_are_inert_in_the_compiled_document() {
    let dq = translation([1, 2, 3].map(|c| Q3::from(rational(c, 1))));
    let mut d = Derivation::new();
    for (k, name) in HOSTILE.iter().enumerate() {
        let label = Label::user(name);
        d.given(label.clone(), Value::DualQuaternion(dq.clone()));
        let names = Names::new(
            Label::user(&format!("{name} then {k}")),
            [label.clone(), label],
        );
        first_then_with(&dq, &dq, &names, &mut d);
    }
    let report = Report {
        title: HOSTILE[0].to_owned(),
        summary: format!("{} THE-END-OF-THE-SUMMARY", HOSTILE[1]),
        derivation: d,
        cross_check: None,
    };
    let dir = TempDir::new("hostile");
    std::fs::write(dir.path().join("secrets.tex"), "TOP-SECRET-CONTENT\n").expect("secrets.tex");
    let compiled = pdflatex_compile_allowing_overfull_in(
        dir.path(),
        &report.to_document(&RenderOptions::default()),
    );
    // no file but the document itself was read from the directory, nothing was written there
    let local: Vec<&String> = compiled
        .inputs
        .iter()
        .filter(|p| !p.starts_with('/') || p.starts_with(&*dir.path().to_string_lossy()))
        .collect();
    assert!(
        local.iter().all(|p| !p.contains("secrets")),
        "pdflatex read {local:?}"
    );
    assert!(!dir.path().join("pwned").exists());
    let text = pdftotext(&compiled.pdf);
    assert!(!text.contains("TOP-SECRET"), "{text}");
    // the names appear as text, and the document goes on after `}\end{document}`
    let flat: String = text.split_whitespace().collect();
    for needle in [
        r"\input{secrets.tex}",
        r"}\end{document}",
        "THE-END-OF-THE-SUMMARY",
    ] {
        let needle: String = needle.split_whitespace().collect();
        assert!(
            flat.contains(&needle),
            "{needle} is not in the text:\n{text}"
        );
    }
    assert!(text.contains("Result"), "{text}");
    // and KaTeX takes every fragment
    let mut fragments = Vec::new();
    fragments_of_derivation(
        "hostile",
        &report,
        &RenderOptions::default(),
        &mut fragments,
    );
    katex_check_named(&fragments);
}

/// One derivation through every traced algorithm, with the default names: point, rotation,
/// translation, product, composition, the three conjugates, the sandwich (transform), point
/// read-back, the point transform, inverse and normalisation.
fn every_traced_algorithm<T: exactdq::Trig + exactdq::Sqrt + ToFormula>() -> Derivation<T> {
    use exactdq::algebra::Conjugate;
    use exactdq::geometry::{
        conjugate_with, inverse_with, names, normalize_with, point_coords_with, point_with,
        product_with, rotation_with, transform_point_with, transform_with, translation_with,
    };
    let lift = |v: [i64; 3], d: i64| v.map(|c| T::from_rational(&rational(c, d)));
    let mut d = Derivation::new();
    let xi = point_with(lift([4, 2, 2], 1), &names::POINT, &mut d);
    let turn = rotation_with(
        lift([1, 2, 2], 3),
        Angle::degrees(60),
        &names::ROTATION,
        &mut d,
    )
    .expect("a rotation by π/3");
    let shift = translation_with(lift([-3, -2, -1], 1), &names::TRANSLATION, &mut d);
    let alpha = first_then_with(&turn, &shift, &names::FIRST_THEN, &mut d);
    for kind in [Conjugate::Quaternion, Conjugate::Dual, Conjugate::Combined] {
        conjugate_with(kind, &alpha, &names::CONJUGATE, &mut d);
    }
    let moved = transform_with(&alpha, &xi, &names::TRANSFORM, &mut d);
    point_coords_with(&moved, &names::READ_BACK, &mut d);
    transform_point_with(&alpha, lift([4, 2, 2], 1), &names::TRANSFORM_POINT, &mut d)
        .expect("a unit motion");
    inverse_with(&alpha, &names::INVERSE, &mut d).expect("a unit has an inverse");
    let two = DualQuaternion::from_coefficients(
        [2, 0, 0, 0, 0, 0, 0, 0].map(|c| T::from_rational(&rational(c, 1))),
    );
    let doubled = product_with(&two, &alpha, &names::PRODUCT, &mut d);
    inverse_with(&doubled, &names::INVERSE, &mut d).expect("2α has an inverse");
    normalize_with(&doubled, &names::NORMALIZE, &mut d).expect("2α normalises");
    d
}

#[test]
fn every_traced_algorithm_renders_for_katex_and_compiles() {
    let exact = Report {
        title: "Every traced algorithm".to_owned(),
        summary: "Each algorithm once, exactly in ℚ(√3).".to_owned(),
        derivation: every_traced_algorithm::<Q3>(),
        cross_check: None,
    };
    let float = Report {
        title: "Every traced algorithm in f64".to_owned(),
        summary: String::new(),
        derivation: every_traced_algorithm::<f64>(),
        cross_check: None,
    };
    assert!(exact.derivation.len() >= 14, "{}", exact.derivation.len());
    let mut fragments = Vec::new();
    for opts in every_option() {
        fragments_of_derivation("every algorithm", &exact, &opts, &mut fragments);
        fragments_of_derivation("every algorithm in f64", &float, &opts, &mut fragments);
    }
    katex_check_named(&fragments);
    for opts in [RenderOptions::default(), every_option()[2]] {
        pdflatex_compile(&exact.to_document(&opts));
        pdflatex_compile(&float.to_document(&opts));
    }
}

// ---------------------------------------------------------------- names from users

/// Names as users write them, long and hostile: what the labels, the rules and the label column
/// of the `align*` must make room for.
const WORLD: &str = "world_from_camera";
const END: &str = r"}\end{document}";
const BASE: &str = "base_frame";

/// A derivation whose names come from a user: a rotation about the axis `shoulder` by the angle
/// `shoulder angle` (a rule too long for one row), translations named `world_from_camera` and
/// `}\end{document}` (labels too wide for the label column: each on a row of its own) and
/// `base_frame` (wide enough to narrow the values of its block), compositions over them, then a
/// chain of `chain` compositions through the three.
fn user_named_report(chain: usize) -> Report<Q3> {
    let q = |a: i64, b: i64| Q3::from(rational(a, b));
    let user = Label::user;
    let mut d = Derivation::new();
    d.given(user("shoulder"), Value::Vector([q(1, 1), q(2, 1), q(2, 1)]));
    d.given(
        user("shoulder angle"),
        Value::Angle(exactdq::geometry::Angle::frac_pi::<1, 3>()),
    );
    let shoulder = Label::sub(ALPHA, Symbol::user("shoulder"));
    let turn = rotation_with(
        [q(1, 1), q(2, 1), q(2, 1)],
        Angle::pi_fraction(1, 3).expect("π/3"),
        &Names::new(shoulder.clone(), [user("shoulder"), user("shoulder angle")]),
        &mut d,
    )
    .expect("a rotation in ℚ(√3)");
    let hostile_turn = rotation_with(
        [q(0, 1), q(0, 1), q(1, 1)],
        Angle::pi_fraction(2, 3).expect("2π/3"),
        &Names::new(
            user(r"\input{secrets.tex}"),
            [user(END), user("~tilde & 100%")],
        ),
        &mut d,
    )
    .expect("a rotation in ℚ(√3)");
    let world = translation_with(
        [q(-3, 1), q(-2, 1), q(-1, 1)],
        &Names::new(user(WORLD), [user("camera offset")]),
        &mut d,
    );
    let end = translation_with(
        [q(7, 2), q(-5, 3), q(1, 7)],
        &Names::new(user(END), [user("v")]),
        &mut d,
    );
    let base = translation_with(
        [q(1, 9), q(0, 1), q(-4, 5)],
        &Names::new(user(BASE), [user("w")]),
        &mut d,
    );
    let tool = first_then_with(
        &world,
        &turn,
        &Names::new(user("world_from_tool"), [user(WORLD), shoulder]),
        &mut d,
    );
    let mut acc = first_then_with(
        &hostile_turn,
        &tool,
        &Names::new(
            user("tool_from_secrets"),
            [user(r"\input{secrets.tex}"), user("world_from_tool")],
        ),
        &mut d,
    );
    let mut prev = user("tool_from_secrets");
    for k in 1..=chain {
        let (step, name) = match k % 3 {
            0 => (&end, END),
            1 => (&world, WORLD),
            _ => (&base, BASE),
        };
        let next = Label::sub(Symbol::user("M"), Symbol::user(&k.to_string()));
        acc = first_then_with(
            &acc,
            step,
            &Names::new(next.clone(), [prev, user(name)]),
            &mut d,
        );
        prev = next;
    }
    Report {
        title: format!("Names from a user, and a chain of {chain} compositions"),
        summary: "Long names on rotations and translations, long rules, a long label column."
            .to_owned(),
        derivation: d,
        cross_check: None,
    }
}

/// A derivation in `f64` with extreme values: a translation by (10⁻³⁰⁰, −1.5·10³⁰⁰, 1/3), and its
/// cross-check (which prints the same extremes in a table).
fn extreme_f64_report() -> Report<f64> {
    let v = [1e-300, -1.5e300, 1.0 / 3.0];
    let mut d = Derivation::new();
    d.given(Label::user("tiny and huge"), Value::Vector(v));
    let t = translation_with(
        v,
        &Names::new(
            Label::user("extreme_translation"),
            [Label::user("tiny and huge")],
        ),
        &mut d,
    );
    let moved = exactdq::geometry::transform_point_with(
        &t,
        [5e-324, f64::MAX / 4.0, 2.0],
        &exactdq::geometry::names::TRANSFORM_POINT,
        &mut d,
    )
    .expect("a unit motion");
    Report {
        title: "Extreme f64 values".to_owned(),
        summary: String::new(),
        derivation: d,
        cross_check: Some((
            Label::user("X'"),
            exactdq::check::cross_check(&moved, &moved),
        )),
    }
}

/// The body of a standalone document (between `\begin{document}` and its last `\end{document}`).
fn body_of(document: &str) -> &str {
    let start = document
        .find("\\begin{document}\n")
        .map(|i| i + "\\begin{document}\n".len())
        .expect("a \\begin{document}");
    let end = document
        .rfind("\\end{document}")
        .expect("an \\end{document}");
    &document[start..end]
}

#[test]
fn user_names_long_rules_and_a_200_step_chain_fit_the_page_in_every_layout() {
    // one pdflatex run over every layout × fraction style, each variant a part of one document
    let report = user_named_report(200);
    let extreme = extreme_f64_report();
    assert_eq!(report.derivation.len(), 210);
    let mut preamble = None;
    let mut body = String::new();
    let mut fragments = Vec::new();
    for layout in super::LAYOUTS {
        for fractions in [
            exactdq::formula::FracLayout::Stacked,
            exactdq::formula::FracLayout::Inline,
        ] {
            let opts = RenderOptions {
                layout,
                fractions,
                ..RenderOptions::default()
            };
            for document in [report.to_document(&opts), extreme.to_document(&opts)] {
                let head = &document[..document.find("\\begin{document}").expect("a body")];
                assert_eq!(*preamble.get_or_insert_with(|| head.to_owned()), head);
                body.push_str(body_of(&document));
                body.push_str("\\clearpage\n");
            }
            fragments_of_derivation("extreme f64", &extreme, &opts, &mut fragments);
        }
    }
    let document = format!(
        "{}\\begin{{document}}\n{body}\\end{{document}}\n",
        preamble.unwrap_or_default()
    );
    // no error, no overfull box (pdflatex_compile fails on either)
    let log = pdflatex_compile(&document);
    assert!(pages(&log) >= 40, "{} pages", pages(&log));
    // and KaTeX takes them all: the user's names in every option, the chain in the default one
    let short = user_named_report(4);
    for opts in every_option() {
        fragments_of_derivation("user names", &short, &opts, &mut fragments);
    }
    fragments_of_derivation(
        "the chain",
        &report,
        &RenderOptions::default(),
        &mut fragments,
    );
    katex_check_named(&fragments);
}

#[test]
fn a_rule_too_wide_for_a_row_is_broken_like_a_value() {
    // the rotation's rule, cos(φ/2) + sin(φ/2)(û₁ i + û₂ j + û₃ k) over the user's names, is
    // wider than a row: it is split at its `+`, and the value follows on rows of its own
    let report = user_named_report(0);
    let block = report.derivation.to_align(&RenderOptions::default());
    let rows: Vec<&str> = block.lines().collect();
    let at = rows
        .iter()
        .position(|r| r.starts_with(r"\alpha_{\mathrm{shoulder}} &= "))
        .expect("the rotation's row");
    assert_eq!(
        rows[at],
        r"\alpha_{\mathrm{shoulder}} &= \cos\left(\frac{\mathrm{shoulder\ angle}}{2}\right) \\"
    );
    assert!(
        rows[at + 1].starts_with(r"&\quad + \sin\left("),
        "{}",
        rows[at + 1]
    );
    assert!(
        rows[at + 1].contains(r"\widehat{\mathrm{shoulder}}_1 i"),
        "a wide hat over a long name: {}",
        rows[at + 1]
    );
    // the rule's rows, then the value's
    let value = at
        + rows[at..]
            .iter()
            .position(|r| r.starts_with("&= "))
            .expect("the value's row");
    assert!(
        rows[at + 1..value]
            .iter()
            .all(|r| r.starts_with(r"&\quad ") || r.starts_with(r"&\qquad ")),
        "{:#?}",
        &rows[at..=value]
    );
    assert_eq!(
        rows[value],
        r"&= \frac{\sqrt{3}}{2} + \frac{1}{6} i + \frac{1}{3} j + \frac{1}{3} k \\"
    );
    let log = pdflatex_compile(&report.to_document(&RenderOptions::default()));
    assert!(log.contains("Output written on doc.pdf"), "{log}");
}

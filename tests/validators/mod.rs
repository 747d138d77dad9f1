//! Real validators on everything LaTeX that exactdq writes.
//!
//! - Every LaTeX fragment the test-suite produces — the paper's derivation step by step and as
//!   one `align*`, in every layout and option, its notes, the `latex` fields of its JSON, the
//!   golden `tests/golden/*.latex*` and `*.json` files, every value in every layout (the paper's
//!   values, the render tests' edge cases, random values) — is parsed by KaTeX in strict mode
//!   (`strict: "error"`: an error or a warning fails), in one `node` process per test.
//! - The standalone document of Example 1 (and every golden `tests/golden/*.tex`) compiles with
//!   pdflatex, with no errors and no overfull boxes; so does a derivation too long for one page;
//!   names that try to inject LaTeX (`\input{secrets.tex}`, `}\end{document}`) come out as text
//!   and read no file.
//! - `scripts/picture` regenerates `docs/example-1.png` and `docs/example-1.txt`, and both must
//!   equal the committed files byte for byte.
//!
//! The validators come from `scripts/test`; without them these tests fail and say so.

#[path = "../support/validators.rs"]
pub mod check;
mod documents;
mod harness;
mod katex;

use check::{fragments_of_report, json_latex_fields};
use exactdq::formula::{FracLayout, Layout, ToFormula, dual_quaternion_formula};
use exactdq::render::{RenderOptions, Report, latex, latex_with};
use exactdq::{DualQuaternion, Q3, rational};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Every dual quaternion layout.
const LAYOUTS: [Layout; 4] = [
    Layout::Paper,
    Layout::Terms,
    Layout::Parts,
    Layout::ScalarVector,
];

/// Every rendering option a derivation has: each layout, with stacked and inline fractions,
/// at the default line width and at a narrow one (which breaks more values across rows).
fn every_option() -> Vec<RenderOptions> {
    let mut all = Vec::new();
    for layout in LAYOUTS {
        for fractions in [FracLayout::Stacked, FracLayout::Inline] {
            for width in [RenderOptions::default().width, 24.0] {
                all.push(RenderOptions {
                    layout,
                    fractions,
                    width,
                });
            }
        }
    }
    all
}

/// The LaTeX of `dq` in every layout, with stacked and with inline fractions.
fn every_layout<T: ToFormula>(dq: &DualQuaternion<T>) -> Vec<String> {
    let mut out = Vec::new();
    for layout in LAYOUTS {
        let formula = dual_quaternion_formula(dq, layout);
        out.push(latex(&formula));
        out.push(latex_with(&formula, FracLayout::Inline));
    }
    out
}

/// The message of the panic `f` raises (panics if it does not).
fn panic_message(f: impl FnOnce()) -> String {
    // (The panic hook is left alone: it is global, and other tests run at the same time.)
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(()) => panic!("expected a failure, but the check passed"),
        Err(payload) => payload
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default(),
    }
}

/// Every LaTeX fragment of `report` under `opts`: each step on its own, the whole `align*`, the
/// LaTeX lines of the report, the result, and each note (text mode, as `\text{…}`).
fn fragments_of_derivation<T: ToFormula + exactdq::ToF64>(
    what: &str,
    report: &Report<T>,
    opts: &RenderOptions,
    out: &mut Vec<(String, String)>,
) {
    let tag = |kind: &str| format!("{what} {kind} ({opts:?})");
    let d = &report.derivation;
    for (i, f) in d.latex_fragments_with(opts).into_iter().enumerate() {
        out.push((tag(&format!("step {}", i + 1)), f));
    }
    for f in fragments_of_report(&d.to_align(opts)) {
        out.push((tag("align*"), f));
    }
    for (i, f) in fragments_of_report(&report.to_latex(opts))
        .into_iter()
        .enumerate()
    {
        out.push((tag(&format!("report fragment {}", i + 1)), f));
    }
    for (i, f) in json_latex_fields(&report.to_json()).into_iter().enumerate() {
        out.push((tag(&format!("JSON latex field {}", i + 1)), f));
    }
    if let Some(result) = report.result_latex(opts) {
        out.push((tag("result"), result));
    }
    for step in d.steps() {
        if let Some(note) = &step.note {
            let note = exactdq::render::note_latex(note, opts.fractions);
            out.push((tag("note"), format!("\\text{{{note}}}")));
        }
    }
}

/// `a + b√3` from two fractions written as `(numerator, denominator)`.
fn s(a: (i64, i64), b: (i64, i64)) -> Q3 {
    Q3::new(rational(a.0, a.1), rational(b.0, b.1))
}

/// The edge cases of the layout rules (as in `tests/render.rs`): zero, one, ±ε, unit and
/// negative coefficients, surd-only and mixed coefficients, leading sums.
fn edge_cases() -> Vec<DualQuaternion<Q3>> {
    let r = |n, d| s((n, d), (0, 1));
    let z = || r(0, 1);
    let dq = |c: [Q3; 8]| DualQuaternion::from_coefficients(c);
    vec![
        dq([z(), z(), z(), z(), z(), z(), z(), z()]),
        dq([r(1, 1), z(), z(), z(), z(), z(), z(), z()]),
        dq([z(), z(), z(), z(), r(1, 1), z(), z(), z()]),
        dq([z(), z(), z(), z(), r(-1, 1), z(), z(), z()]),
        dq([z(), r(1, 1), r(-1, 1), z(), z(), z(), z(), r(1, 1)]),
        dq([
            r(-1, 2),
            z(),
            z(),
            r(1, 1),
            s((0, 1), (-1, 1)),
            z(),
            z(),
            z(),
        ]),
        dq([z(), z(), z(), z(), z(), r(-2, 1), z(), z()]),
        dq([z(), r(-1, 6), z(), z(), z(), s((-1, 6), (-3, 4)), z(), z()]),
        dq([
            s((0, 1), (1, 1)),
            s((0, 1), (2, 1)),
            s((0, 1), (-3, 2)),
            s((2, 1), (1, 1)),
            s((-4, 3), (1, 1)),
            s((0, 1), (-3, 4)),
            r(-7, 2),
            s((123_456_789, 987_654_321), (-1, 1_000_003)),
        ]),
    ]
}

//! A derivation with its title, summary and f64 cross-check: as a standalone LaTeX document,
//! as LaTeX lines, as Unicode text and as JSON.

use super::derivation::{
    RenderOptions, align_rows, align_rows_of, block_options, definitions_latex, definitions_math,
    named_value_formula, note_latex, note_text, steps_definitions, value_definitions,
};
use super::json;
use super::latex::latex_with;
use super::text::text;
use crate::algebra::Conjugate;
use crate::check::CrossCheck;
use crate::escape::latex_text;
use crate::formula::{Accent, Formula, GeneratorNames, Symbol, ToFormula};
use crate::scalar::ToF64;
use crate::trace::{Derivation, Label, Note, Operation, Step};

/// The most rows a step may have and still be kept on one page.
const UNBROKEN_ROWS: usize = 8;

/// The rows of one step, joined by `\\*` (no page break inside a step: with
/// `\allowdisplaybreaks` a page may break only between steps). A step of more than
/// [`UNBROKEN_ROWS`] rows, which might not fit on a page, may break inside, but never after its
/// first row (the rule stays with the value) nor before its last.
fn step_rows<T: ToFormula>(step: &Step<T>, opts: &RenderOptions, names: &GeneratorNames) -> String {
    join_rows(&align_rows(step, opts, names))
}

fn join_rows(rows: &[String]) -> String {
    let mut out = String::new();
    for (idx, row) in rows.iter().enumerate() {
        if idx > 0 {
            let keep = rows.len() <= UNBROKEN_ROWS || idx == 1 || idx + 1 == rows.len();
            out.push_str(if keep { " \\\\*\n" } else { " \\\\\n" });
        }
        out.push_str(row);
    }
    out
}

/// The definitions line after a block whose values state `defs`, as its own paragraph (empty
/// when none is needed), each generator under its name in the whole document (`names`: a block
/// that shows one of two fields still calls its generator `c_2`); `\sloppy`, so that a line of
/// long inline formulas and words (a root's place among the real roots, its value) breaks
/// without an overfull box.
fn where_paragraph(
    defs: &[crate::formula::GeneratorDefinition],
    names: &GeneratorNames,
    opts: &RenderOptions,
) -> String {
    definitions_latex(&names.rename_definitions(defs), opts.fractions)
        .map_or_else(String::new, |line| format!("{{\\sloppy {line}\\par}}\n"))
}

/// A derivation ready to print: a title, a one-paragraph summary, the steps, and optionally the
/// f64 cross-check of one quantity (its label and the comparison).
///
/// The title and summary are user text: they are escaped in LaTeX output.
#[derive(Clone, Debug, PartialEq)]
pub struct Report<T> {
    /// The title.
    pub title: String,
    /// What is computed, in a sentence or two.
    pub summary: String,
    /// The steps.
    pub derivation: Derivation<T>,
    /// The f64 cross-check of one quantity: its label and the comparison of the exact value
    /// (rounded) with the same generic computation run in `f64`.
    pub cross_check: Option<(Label, CrossCheck)>,
}

/// What a book calls each conjugate, as a note: `quaternion conjugate r̄ + εd̄ (first kind)`.
fn conjugate_note(kind: Conjugate) -> Note {
    let r = || Formula::sym(Symbol::from_static("r", "r"));
    let d = || Formula::sym(Symbol::from_static("d", "d"));
    let eps = || Formula::sym(Symbol::EPSILON);
    let bar = |x: Formula| Formula::accent(Accent::Bar, x);
    let (name, value, kind_name) = match kind {
        Conjugate::Quaternion => (
            "quaternion conjugate ",
            Formula::sum([bar(r()), Formula::product([eps(), bar(d())])]),
            " (first kind)",
        ),
        Conjugate::Dual => (
            "dual-number conjugate ",
            Formula::sum([r(), Formula::product([eps(), d()]).negate()]),
            " (second kind)",
        ),
        Conjugate::Combined => (
            "combined conjugate ",
            Formula::sum([bar(r()), Formula::product([eps(), bar(d())]).negate()]),
            " (third kind)",
        ),
    };
    Note::new().text(name).math(value).text(kind_name)
}

/// `5.0 \cdot 10^{-16}` for an error, `0` when exact.
fn error_latex(e: f64) -> String {
    if e == 0.0 {
        return "0".to_owned();
    }
    if !e.is_finite() {
        return r"\infty".to_owned();
    }
    let s = format!("{e:.1e}");
    match s.split_once('e') {
        Some((m, x)) => format!(r"{m} \cdot 10^{{{x}}}"),
        None => s,
    }
}

fn floats_text(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| text(&x.to_formula())).collect();
    format!("[{}]", parts.join(", "))
}

impl<T: ToFormula + ToF64> Report<T> {
    /// The steps that are given data, and the others.
    fn split(&self) -> (Vec<&Step<T>>, Vec<&Step<T>>) {
        self.derivation
            .steps()
            .iter()
            .partition(|s| s.operation == Operation::Given)
    }

    /// The standalone LaTeX document (article + amsmath): the title, the summary, the given
    /// data, the steps in one `align*` (notes set between its rows with `\intertext`), the
    /// result, and the f64 cross-check as a table. `\allowdisplaybreaks` lets a long
    /// derivation break across pages, between steps only (the rows of one step are joined by
    /// `\\*`). After each block whose values use a named symbol, a line says what it is
    /// (`where $c = \cos\frac{2\pi}{7}$, $8 c^3 + 4 c^2 - 4 c - 1 = 0$.`).
    #[must_use]
    pub fn to_document(&self, opts: &RenderOptions) -> String {
        let l = opts.fractions;
        let names = self.derivation.generator_names();
        let (given, steps) = self.split();
        let mut doc = String::from(
            "\\documentclass[11pt]{article}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n\\predisplaypenalty=0\n\
             \\pagestyle{empty}\n\\begin{document}\n",
        );
        doc.push_str(&format!(
            "\\begin{{center}}\n{{\\Large\\bfseries {}\\par}}\n\\end{{center}}\n\n",
            latex_text(&self.title)
        ));
        if !self.summary.is_empty() {
            doc.push_str(&latex_text(&self.summary));
            doc.push_str("\n\n");
        }
        if !given.is_empty() {
            doc.push_str("\\section*{Given}\n\\begin{align*}\n");
            let block = block_options(given.iter().map(|s| &s.label), opts);
            let rows: Vec<String> = given.iter().map(|s| step_rows(s, &block, &names)).collect();
            doc.push_str(&rows.join(" \\\\\n"));
            doc.push_str("\n\\end{align*}\n");
            doc.push_str(&where_paragraph(
                &steps_definitions(given.iter().copied()),
                &names,
                opts,
            ));
            doc.push('\n');
        }
        if !steps.is_empty() {
            doc.push_str("\\section*{Steps}\n\\begin{align*}\n");
            let block = block_options(steps.iter().map(|s| &s.label), opts);
            let mut after = None;
            for (idx, step) in steps.iter().enumerate() {
                crate::budget::check("rendering the steps");
                let mut notes: Vec<String> = Vec::new();
                if let Operation::Conjugate(kind) = step.operation {
                    notes.push(format!("the {}", note_latex(&conjugate_note(kind), l)));
                }
                if let Some(note) = &step.note {
                    notes.push(note_latex(note, l));
                }
                doc.push_str(&step_rows(step, &block, &names));
                let last = idx + 1 == steps.len();
                let note = (!notes.is_empty()).then(|| {
                    let mut n = format!("{}: {}", latex_text("Note"), notes.join("; "));
                    if !n.ends_with('.') {
                        n.push('.');
                    }
                    n
                });
                match (note, last) {
                    (Some(n), false) => {
                        doc.push_str(&format!(" \\\\\n\\intertext{{\\small {n}}}\n"));
                    }
                    (Some(n), true) => after = Some(n),
                    (None, false) => doc.push_str(" \\\\\n"),
                    (None, true) => {}
                }
            }
            doc.push_str("\n\\end{align*}\n");
            if let Some(n) = after {
                doc.push_str(&format!("{{\\small {n}}}\n"));
            }
            doc.push_str(&where_paragraph(
                &steps_definitions(steps.iter().copied()),
                &names,
                opts,
            ));
            doc.push('\n');
        }
        if let Some(result) = steps.last() {
            doc.push_str("\\section*{Result}\n\\begin{align*}\n");
            let block = block_options([&result.label], opts);
            doc.push_str(&join_rows(&align_rows_of(
                &result.label,
                None,
                &result.value,
                &block,
                &names,
            )));
            doc.push_str("\n\\end{align*}\n");
            doc.push_str(&where_paragraph(
                &value_definitions(&result.value),
                &names,
                opts,
            ));
            doc.push('\n');
        }
        if let Some((label, check)) = &self.cross_check {
            doc.push_str(&format!(
                "\\section*{{The f64 cross-check}}\nThe same generic code, run in \\texttt{{f64}}, \
                 against the exact value of ${}$ rounded to the nearest \\texttt{{f64}}:\n\n",
                latex_with(&label.formula(), l)
            ));
            doc.push_str(
                "\\begin{center}\n\\small\n\\begin{tabular}{lll}\n\
                 & exact, rounded & \\texttt{f64} run \\\\\n\\hline\n",
            );
            for (i, (e, f)) in check.exact.iter().zip(&check.float).enumerate() {
                let n = u8::try_from(i + 1).unwrap_or(u8::MAX);
                doc.push_str(&format!(
                    "${}$ & ${}$ & ${}$ \\\\\n",
                    latex_with(&label.component(n), l),
                    latex_with(&e.to_formula(), l),
                    latex_with(&f.to_formula(), l),
                ));
            }
            doc.push_str("\\end{tabular}\n\\end{center}\n\n");
            doc.push_str(&format!(
                "Largest absolute error: ${}$.\n\n",
                error_latex(check.max_abs_error)
            ));
        }
        doc.push_str("\\end{document}\n");
        // letters pdflatex has no glyph for print as their code points (escape.rs)
        let declarations = crate::escape::unicode_declarations(&doc);
        doc.replacen(
            "\\begin{document}\n",
            &(declarations + "\\begin{document}\n"),
            1,
        )
    }

    /// LaTeX lines: the title as a `%` comment, the derivation as one `align*` block (and the
    /// `where …` line of its named symbols, if any), then the notes and the cross-check as `%`
    /// comments.
    #[must_use]
    pub fn to_latex(&self, opts: &RenderOptions) -> String {
        let mut out = format!(
            "% {}\n% {}\n",
            one_line(&self.title),
            one_line(&self.summary)
        );
        out.push_str(&self.derivation.to_align(opts));
        for step in self.derivation.steps() {
            if let Some(note) = &step.note {
                out.push_str(&format!(
                    "% note on {}: {}\n",
                    text(&step.label.formula()),
                    one_line(&note_text(note))
                ));
            }
        }
        if let Some(line) = self.cross_check_line() {
            out.push_str(&format!("% {line}\n"));
        }
        out
    }

    fn cross_check_line(&self) -> Option<String> {
        self.cross_check.as_ref().map(|(label, check)| {
            format!(
                "f64 cross-check: the same generic code in f64 gives {}; the exact {} rounds to {}; largest absolute error {:.1e}",
                floats_text(&check.float),
                text(&label.formula()),
                floats_text(&check.exact),
                check.max_abs_error
            )
        })
    }

    /// Unicode text: the title and summary, the steps one per line
    /// (`α = α_t·α_r = √3/2 + 3/4ε + …`), the cross-check.
    #[must_use]
    pub fn to_text(&self, opts: &RenderOptions) -> String {
        let mut out = format!("{}\n{}\n\n", one_line(&self.title), one_line(&self.summary));
        out.push_str(&self.derivation.to_text(opts));
        if let Some(line) = self.cross_check_line() {
            out.push('\n');
            out.push_str(&line);
            out.push('\n');
        }
        out
    }

    /// The report as a JSON document: the derivation's steps and definitions with the title,
    /// the summary and the cross-check (`null` when it has none).
    #[must_use]
    pub fn json_document(&self) -> json::Document {
        let check = self
            .cross_check
            .as_ref()
            .map(|(label, c)| json::CrossCheck {
                name: label.id(),
                exact_rounded: c.exact.iter().copied().map(json::finite).collect(),
                f64_run: c.float.iter().copied().map(json::finite).collect(),
                max_abs_error: c.max_abs_error,
                worst_index: c.worst,
            });
        json::Document {
            title: Some(one_line(&self.title)),
            summary: Some(one_line(&self.summary)),
            cross_check: Some(check),
            ..self.derivation.json_document()
        }
    }

    /// JSON: `{"format", "version", "title", "summary", "steps": […], "definitions": […],
    /// "cross_check"}` (see the README's schema and [`json::Document`]).
    #[must_use]
    pub fn to_json(&self) -> String {
        self.json_document().to_pretty()
    }

    /// Every piece of math the report's LaTeX outputs contain, for a validator: each step's
    /// fragment, the `align*` block, every formula in the notes (the steps' and the conjugates'),
    /// the definitions of named symbols, and the cross-check's labels and numbers.
    ///
    /// # Examples
    /// ```
    /// let r = exactdq::paper::example_1_report()?;
    /// let all = r.latex_fragments(&exactdq::render::RenderOptions::default());
    /// assert!(all.iter().any(|f| f.starts_with("\\begin{align*}")));
    /// assert!(all.iter().any(|f| f == r"\bar{r} - \varepsilon\bar{d}"));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn latex_fragments(&self, opts: &RenderOptions) -> Vec<String> {
        let l = opts.fractions;
        let mut out = self.derivation.latex_fragments_with(opts);
        out.push(
            self.derivation
                .align_block(opts, &self.derivation.generator_names()),
        );
        out.extend(definitions_math(&self.derivation.definitions(), l));
        let math = |note: &Note, out: &mut Vec<String>| {
            for part in note.parts() {
                if let crate::trace::NotePart::Math(f) = part {
                    out.push(latex_with(f, l));
                }
            }
        };
        for step in self.derivation.steps() {
            if let Operation::Conjugate(kind) = step.operation {
                math(&conjugate_note(kind), &mut out);
            }
            if let Some(note) = &step.note {
                math(note, &mut out);
            }
        }
        if let Some((label, check)) = &self.cross_check {
            out.push(latex_with(&label.formula(), l));
            for (i, (e, f)) in check.exact.iter().zip(&check.float).enumerate() {
                let n = u8::try_from(i + 1).unwrap_or(u8::MAX);
                out.push(latex_with(&label.component(n), l));
                out.push(latex_with(&e.to_formula(), l));
                out.push(latex_with(&f.to_formula(), l));
            }
            out.push(error_latex(check.max_abs_error));
        }
        out
    }

    /// The value of the last computed step, rendered in LaTeX (for a quick look), its
    /// generators named as in the rest of the report.
    #[must_use]
    pub fn result_latex(&self, opts: &RenderOptions) -> Option<String> {
        let names = self.derivation.generator_names();
        self.split().1.last().map(|s| {
            latex_with(
                &named_value_formula(&s.value, opts.layout, &names),
                opts.fractions,
            )
        })
    }
}

/// The text on one line: tabs and line feeds as spaces, every other control character (and
/// line separators, bidirectional controls) made visible, `␍`, `\u{1b}`
/// ([`crate::escape::visible`]).
fn one_line(s: &str) -> String {
    // tabs and line feeds are white space on one line; every other control is made visible
    let spaced: String = s
        .chars()
        .map(|c| if matches!(c, '\t' | '\n') { ' ' } else { c })
        .collect();
    crate::escape::visible(&spaced).into_owned()
}

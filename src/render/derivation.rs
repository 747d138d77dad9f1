//! A [`Derivation`] rendered: LaTeX fragments (one per step), one `align*` block, Unicode text.
//! JSON is in `json.rs`, the standalone document in `document.rs`.
//!
//! A step reads `label = rule = value`: the rule (a formula over the labels of the inputs) is
//! left out when the step has none (given data, a conjugate named by its own accent).

use super::breaking::{break_term, split_sum, width};
use super::latex::latex_with;
use super::text::text;
use crate::formula::{
    Formula, FracLayout, GeneratorDefinition, GeneratorNames, Layout, ToFormula, merge_definitions,
};
use crate::trace::{Derivation, Label, Note, NotePart, Operation, Step, Value};

/// How a derivation is laid out: the dual quaternion [`Layout`], LaTeX fractions stacked or
/// inline, and the width (in digits, about 69 to an article's line) at which a long value is
/// broken across lines of an `align*`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// The dual quaternion layout (default: the paper's).
    pub layout: Layout,
    /// `\frac{a}{b}` (default) or `a/b` in LaTeX.
    pub fractions: FracLayout,
    /// The line width for rules and values in an `align*`, in digits (default 52), when the
    /// labels of the block are at most 5 digits wide (`\hat{\alpha}_t`); a wider label takes
    /// its excess from this width, for every row of its block.
    pub width: f64,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            layout: Layout::Paper,
            fractions: FracLayout::Stacked,
            width: 52.0,
        }
    }
}

pub(crate) use crate::formula::angle_formula;

mod value;

/// What the budget's message says the renderer was doing ([`crate::budget::check`]).
const STEPS: &str = "rendering the steps";

pub(crate) use value::{closed_formula, closed_value_formula};
pub use value::{named_value_formula, value_definitions, value_formula};

/// The definitions that the values of `steps` need, each once, in order of first appearance,
/// under the symbols the values write.
pub(crate) fn steps_definitions<'s, T: ToFormula + 's>(
    steps: impl IntoIterator<Item = &'s Step<T>>,
) -> Vec<GeneratorDefinition> {
    let mut out = Vec::new();
    for step in steps {
        crate::budget::check(STEPS);
        merge_definitions(&mut out, value_definitions(&step.value));
    }
    out
}

/// One clause of a definition's line: its LaTeX in text mode (the math in `$…$`), the math
/// fragments in it (what KaTeX checks), and its Unicode text.
struct Clause {
    latex: String,
    math: Vec<String>,
    text: String,
}

impl Clause {
    /// A clause that is one formula.
    fn formula(f: &Formula, l: FracLayout) -> Clause {
        let m = latex_with(f, l);
        Clause {
            latex: format!("${m}$"),
            math: vec![m],
            text: text(f),
        }
    }
}

/// The clauses of one definition: its closed form (`c = \cos\frac{2\pi}{7}`), then its
/// equation; or, for a root with no closed form, one clause that names the root by its place
/// among the real roots and gives its value:
/// `θ is the 2nd smallest of the 3 real roots of θ³ − 4θ + 1, θ ≈ 0.2541016883650524` (in
/// LaTeX the words in text mode, so that a long line can break between them).
fn definition_clauses(def: &GeneratorDefinition, l: FracLayout) -> Vec<Clause> {
    match &def.value {
        Some(v) => vec![Clause::formula(v, l), Clause::formula(&def.equation, l)],
        None => {
            let approx = def.approximation.to_formula();
            let sym = Formula::sym(def.symbol.clone());
            let poly = def.polynomial();
            let which = def.which_root();
            let (sym_l, poly_l) = (latex_with(&sym, l), latex_with(&poly, l));
            let approx_l = format!(r"{sym_l} \approx {}", latex_with(&approx, l));
            vec![Clause {
                latex: format!("${sym_l}$ is {which} of ${poly_l}$, ${approx_l}$"),
                math: vec![sym_l, poly_l, approx_l],
                text: format!(
                    "{} is {which} of {}, {} ≈ {}",
                    text(&sym),
                    text(&poly),
                    text(&sym),
                    text(&approx)
                ),
            }]
        }
    }
}

/// The LaTeX math of `defs`, every fragment of every clause (what KaTeX checks).
pub(crate) fn definitions_math(defs: &[GeneratorDefinition], l: FracLayout) -> Vec<String> {
    defs.iter()
        .flat_map(|d| definition_clauses(d, l))
        .flat_map(|c| c.math)
        .collect()
}

/// The line that says what the symbols mean, in LaTeX text mode:
/// `where $c = \cos\frac{2\pi}{7}$, $8 c^3 + 4 c^2 - 4 c - 1 = 0$.`, or for a root
/// `where $\theta$ is the 2nd smallest of the 3 real roots of $\theta^3 - 4 \theta + 1$,
/// $\theta \approx 0.2541016883650524$.`; `None` for no definitions.
pub fn definitions_latex(defs: &[GeneratorDefinition], l: FracLayout) -> Option<String> {
    let parts: Vec<String> = defs
        .iter()
        .map(|d| {
            definition_clauses(d, l)
                .into_iter()
                .map(|c| c.latex)
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    (!parts.is_empty()).then(|| format!("where {}.", parts.join("; ")))
}

/// The same line as Unicode text: `where c = cos(2π/7), 8c³ + 4c² − 4c − 1 = 0`, or
/// `where θ is the 2nd smallest of the 3 real roots of θ³ − 4θ + 1, θ ≈ 0.2541016883650524`;
/// `None` for no definitions.
pub fn definitions_text(defs: &[GeneratorDefinition]) -> Option<String> {
    let parts: Vec<String> = defs
        .iter()
        .map(|d| {
            definition_clauses(d, FracLayout::Stacked)
                .into_iter()
                .map(|c| c.text)
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    (!parts.is_empty()).then(|| format!("where {}", parts.join("; ")))
}

/// The whole step as one equation, `label = rule = value`.
pub fn step_formula<T: ToFormula>(step: &Step<T>, layout: Layout) -> Formula {
    named_step_formula(step, layout, &GeneratorNames::default())
}

/// [`step_formula`] with the value's generators under `names` (see [`named_value_formula`]).
pub fn named_step_formula<T: ToFormula>(
    step: &Step<T>,
    layout: Layout,
    names: &GeneratorNames,
) -> Formula {
    let mut sides = vec![step.label.formula()];
    sides.extend(step.rule.clone());
    sides.push(named_value_formula(&step.value, layout, names));
    Formula::equals(sides)
}

/// A note as text: the text parts as they are (control characters made visible, `␍`,
/// `\u{1b}`), the formulas in Unicode text.
pub fn note_text(note: &Note) -> String {
    note.parts()
        .iter()
        .map(|p| match p {
            NotePart::Text(t) => crate::escape::visible(t).into_owned(),
            NotePart::Math(f) => text(f),
        })
        .collect()
}

/// A note as LaTeX text mode: the text escaped, the formulas in `$…$`.
pub fn note_latex(note: &Note, fractions: FracLayout) -> String {
    note.parts()
        .iter()
        .map(|p| match p {
            NotePart::Text(t) => crate::escape::latex_text(t),
            NotePart::Math(f) => format!("${}$", latex_with(f, fractions)),
        })
        .collect()
}

/// The width of the label column that a block's values are allowed for: a label up to this
/// wide (`\hat{\alpha}_t`, `\mathrm{M12}`) leaves [`RenderOptions::width`] to the values; a wider
/// one takes what it needs beyond from them.
const LABEL_ALLOWANCE: f64 = 5.0;

/// A label wider than this (in digits) is set on a row of its own, as a box of no width
/// (`\rlap{$\displaystyle …$}`) that starts where the `=` of the rows below it stands: it then
/// widens neither the label column nor any row.
const LONG_LABEL: f64 = 12.0;

/// The narrowest the values of a block are made, however wide its labels: below this, rows
/// would hold a term or two and the label itself is what does not fit.
const MIN_VALUE_WIDTH: f64 = 16.0;

/// The options for one `align*` block whose rows have `labels`: the labels share one column, so
/// the value width is reduced by what the widest label needs beyond [`LABEL_ALLOWANCE`] (a label
/// wider than [`LONG_LABEL`] has a row of its own and takes nothing).
pub(crate) fn block_options<'a>(
    labels: impl IntoIterator<Item = &'a Label>,
    opts: &RenderOptions,
) -> RenderOptions {
    let widest = labels
        .into_iter()
        .map(|label| width(&label.formula(), opts.fractions))
        .filter(|w| *w <= LONG_LABEL)
        .fold(0.0, f64::max);
    let excess = (widest - LABEL_ALLOWANCE).max(0.0);
    RenderOptions {
        width: (opts.width - excess).max(MIN_VALUE_WIDTH.min(opts.width)),
        ..*opts
    }
}

/// The rows of one step in an `align*` (without the final `\\`), at `opts.width` (already
/// reduced for the block's labels, see [`block_options`]), its value's generators under `names`.
pub(crate) fn align_rows<T: ToFormula>(
    step: &Step<T>,
    opts: &RenderOptions,
    names: &GeneratorNames,
) -> Vec<String> {
    crate::budget::check(STEPS);
    align_rows_of(&step.label, step.rule.as_ref(), &step.value, opts, names)
}

/// The rows of `label = rule = value` in an `align*`: on one row when it fits, otherwise the
/// rule and then the value on rows of their own, each broken like a value (at its top-level
/// `+`/`-`, then inside parentheses or between tuple items).
pub(crate) fn align_rows_of<T: ToFormula>(
    label: &Label,
    rule: Option<&Formula>,
    value: &Value<T>,
    opts: &RenderOptions,
    names: &GeneratorNames,
) -> Vec<String> {
    let l = opts.fractions;
    let label_width = width(&label.formula(), l);
    let label = latex_with(&label.formula(), l);
    let value = named_value_formula(value, opts.layout, names);
    let mut rows = Vec::new();
    let mut lead = format!("{label} &= ");
    if label_width > LONG_LABEL {
        rows.push(format!(r"\rlap{{$\displaystyle {label}$}}"));
        lead = "&= ".to_owned();
    }
    if let Some(rule) = rule {
        if width(rule, l) + 3.0 + width(&value, l) <= opts.width {
            let one = Formula::equals([rule.clone(), value]);
            rows.push(format!("{lead}{}", latex_with(&one, l)));
            return rows;
        }
        rows.extend(formula_rows(&lead, rule, opts.width, l));
        lead = "&= ".to_owned();
    }
    rows.extend(formula_rows(&lead, &value, opts.width, l));
    rows
}

/// The rows of `f` after `lead` (`\alpha &= ` or `&= `), no wider than `budget` where that is
/// possible: a sum is split at its top-level signs into rows that start with `&\quad +`, and a
/// single term too wide for a row is broken inside its parentheses or between tuple items, on
/// rows that start with `&\qquad`.
pub(crate) fn formula_rows(lead: &str, f: &Formula, budget: f64, l: FracLayout) -> Vec<String> {
    let mut rows = Vec::new();
    let is_sum = matches!(f, Formula::Sum(_));
    for (idx, line) in split_sum(f, budget, l).into_iter().enumerate() {
        crate::budget::check(STEPS);
        // a single term too wide for a row is broken inside its parentheses or tuple
        let pieces = match line.as_slice() {
            [term] => break_term(term, budget, l),
            _ => None,
        };
        let body = match pieces {
            Some(pieces) => {
                let (first, rest) = pieces
                    .split_first()
                    .map_or(("", &[][..]), |(f, r)| (f.as_str(), r));
                let mut first = first.to_owned();
                if idx > 0 && is_sum && !first.starts_with('-') {
                    first.insert_str(0, "+ ");
                } else if idx > 0 {
                    if let Some(r) = first.strip_prefix('-') {
                        first = format!("- {r}");
                    }
                }
                let head = if idx == 0 {
                    lead.to_owned()
                } else {
                    r"&\quad ".to_owned()
                };
                rows.push(format!("{head}{first}"));
                for piece in rest {
                    rows.push(format!(r"&\qquad {piece}"));
                }
                continue;
            }
            None if line.len() == 1 && !is_sum => latex_with(&line[0], l),
            None => latex_with(&Formula::Sum(line), l),
        };
        if idx == 0 {
            rows.push(format!("{lead}{body}"));
        } else if let Some(rest) = body.strip_prefix('-') {
            rows.push(format!(r"&\quad - {rest}"));
        } else {
            rows.push(format!(r"&\quad + {body}"));
        }
    }
    rows
}

/// The body of an `align*` (rows joined by `\\` and newlines) for `steps`, their values'
/// generators under `names`.
pub(crate) fn align_body<'s, T: ToFormula + 's>(
    steps: impl IntoIterator<Item = &'s Step<T>> + Clone,
    opts: &RenderOptions,
    names: &GeneratorNames,
) -> String {
    let opts = block_options(steps.clone().into_iter().map(|s| &s.label), opts);
    steps
        .into_iter()
        .flat_map(|s| align_rows(s, &opts, names))
        .collect::<Vec<_>>()
        .join(" \\\\\n")
}

/// # Rendering (LaTeX and text)
impl<T: ToFormula> Derivation<T> {
    /// Every step as one LaTeX equation, `label = rule = value` (the paper's layout, `\frac`):
    /// the fragments a reader pastes one at a time, and that KaTeX checks.
    ///
    /// # Examples
    /// ```
    /// use exactdq::paper::example_1_derivation;
    /// use exactdq::Q3;
    /// let d = example_1_derivation::<Q3>()?;
    /// assert!(d.latex_fragments().iter().any(|f| f.starts_with(r"\alpha = \alpha_t \cdot \alpha_r = \frac{\sqrt{3}}{2}")));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn latex_fragments(&self) -> Vec<String> {
        self.latex_fragments_with(&RenderOptions::default())
    }

    /// [`latex_fragments`](Self::latex_fragments) with the given options.
    #[must_use]
    pub fn latex_fragments_with(&self, opts: &RenderOptions) -> Vec<String> {
        let names = self.generator_names();
        self.steps()
            .iter()
            .map(|s| latex_with(&named_step_formula(s, opts.layout, &names), opts.fractions))
            .collect()
    }

    /// The names under which every output of the derivation shows the generators of its
    /// values' fields: each distinct generator once, in order of first appearance; when two or
    /// more share a symbol (a rotation by 2π/7 in ℚ(cos(π/14)) and one by 2π/9 in
    /// ℚ(cos(π/18)), both written over `c`), they are numbered `c_1`, `c_2`, … (LaTeX `c_{1}`,
    /// text `c₁`) in every value and every definition. One field keeps plain `c`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::{names, rotation_with, Angle};
    /// use exactdq::render::RenderOptions;
    /// use exactdq::trace::Derivation;
    /// use exactdq::Real;
    /// let mut d = Derivation::new();
    /// let axis = || [0, 0, 1].map(Real::from);
    /// rotation_with(axis(), Angle::pi_fraction(2, 7)?, &names::ROTATION, &mut d)?;
    /// rotation_with(axis(), Angle::pi_fraction(2, 9)?, &names::ROTATION, &mut d)?;
    /// assert_eq!(d.generator_names().len(), 2);
    /// let text = d.to_text(&RenderOptions::default());
    /// assert!(text.contains("c₁") && text.contains("c₂"), "{text}");
    /// assert!(text.contains("where c₁ = cos(π/14)") && text.contains("; c₂ = cos(π/18)"), "{text}");
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn generator_names(&self) -> GeneratorNames {
        GeneratorNames::new(steps_definitions(self.steps()))
    }

    /// The definitions of the named symbols in the values (a number field's generator `c`,
    /// see [`ToFormula::definitions`]), each once: what every output says after the steps.
    /// Generators of different fields that share a symbol are numbered apart (`c_1`, `c_2`,
    /// see [`generator_names`](Self::generator_names)).
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::{names, rotation_with, Angle};
    /// use exactdq::render::RenderOptions;
    /// use exactdq::trace::Derivation;
    /// use exactdq::Real;
    /// let mut d = Derivation::new();
    /// let axis = [0, 0, 1].map(Real::from);
    /// rotation_with(axis, Angle::pi_fraction(4, 7)?, &names::ROTATION, &mut d)?;
    /// assert_eq!(d.definitions().len(), 1);
    /// // cos(2π/7) and sin(2π/7) lie in ℚ(cos(π/14)): its generator c names them
    /// let text = d.to_text(&RenderOptions::default());
    /// assert!(text.ends_with("(−3 c + 4 c³)k\nwhere c = cos(π/14), 64 c⁶ − 112 c⁴ + 56 c² − 7 = 0\n"));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn definitions(&self) -> Vec<GeneratorDefinition> {
        self.generator_names().definitions()
    }

    /// The `align*` block alone, the values' generators under `names`.
    pub(crate) fn align_block(&self, opts: &RenderOptions, names: &GeneratorNames) -> String {
        format!(
            "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
            align_body(self.steps(), opts, names)
        )
    }

    /// The whole derivation as one `align*` block,
    /// `\alpha &= \alpha_t \cdot \alpha_r \\ &= …`, long values broken at `+` and `-` into
    /// rows that start with `\quad +`. Notes are not part of the block (the standalone
    /// document sets them between the rows). When a value uses a named symbol, a line of text
    /// after the block says what it is ([`definitions_latex`]:
    /// `where $c = \cos\frac{2\pi}{7}$, $8 c^3 + 4 c^2 - 4 c - 1 = 0$.`).
    #[must_use]
    pub fn to_align(&self, opts: &RenderOptions) -> String {
        let names = self.generator_names();
        let mut out = self.align_block(opts, &names);
        if let Some(line) = definitions_latex(&names.definitions(), opts.fractions) {
            out.push_str(&line);
            out.push('\n');
        }
        out
    }

    /// The derivation as Unicode text, one line per step (`α = α_t·α_r = √3/2 + 3/4ε + …`);
    /// a conjugate says which one it is, and a note follows its step on an indented line. A
    /// last line says what the named symbols are ([`definitions_text`]:
    /// `where c = cos(2π/7), 8c³ + 4c² − 4c − 1 = 0`), when a value uses one.
    #[must_use]
    pub fn to_text(&self, opts: &RenderOptions) -> String {
        let names = self.generator_names();
        let mut out = String::new();
        for step in self.steps() {
            crate::budget::check(STEPS);
            out.push_str(&text(&named_step_formula(step, opts.layout, &names)));
            if let Operation::Conjugate(_) = step.operation {
                out.push_str("    [");
                out.push_str(step.operation.description());
                out.push(']');
            }
            out.push('\n');
            if let Some(note) = &step.note {
                out.push_str("    note: ");
                out.push_str(&note_text(note));
                out.push('\n');
            }
        }
        if let Some(line) = definitions_text(&names.definitions()) {
            out.push_str(&line);
            out.push('\n');
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formula::{Accent, Symbol};
    use crate::{Q3, rational};

    fn user(name: &str) -> Label {
        Label::user(name)
    }

    #[test]
    fn a_wide_label_takes_its_width_from_the_values_of_its_block() {
        let opts = RenderOptions::default();
        let alpha = Label::sub(Symbol::spelled(r"\alpha", "alpha", "α"), Symbol::user("t"));
        // the default labels leave the values their width
        let narrow = [alpha.clone(), alpha.with_accent(Accent::Hat), user("M12")];
        assert_eq!(block_options(&narrow, &opts).width, opts.width);
        // one wide label narrows the whole block by what it needs beyond the allowance
        let wide = [alpha.clone(), user("world_pose")];
        let label = width(&user("world_pose").formula(), opts.fractions);
        let block = block_options(&wide, &opts);
        assert_eq!(block.width, opts.width - (label - LABEL_ALLOWANCE));
        assert!(block.width < opts.width - 5.0, "{}", block.width);
        // a label wider than LONG_LABEL has a row of its own and takes nothing
        let long = user("world_from_camera_to_robot_base");
        assert!(width(&long.formula(), opts.fractions) > LONG_LABEL);
        assert_eq!(block_options([&long], &opts).width, opts.width);
        // however wide the labels, the values keep a minimum width, and a narrow setting is
        // never widened
        let wide_enough = user("mmmmmm");
        let some = RenderOptions {
            width: 20.0,
            ..opts
        };
        assert_eq!(block_options([&wide_enough], &some).width, MIN_VALUE_WIDTH);
        let tiny = RenderOptions {
            width: 10.0,
            ..opts
        };
        assert_eq!(block_options([&wide_enough], &tiny).width, 10.0);
    }

    #[test]
    fn a_rule_too_wide_for_a_row_is_broken_and_the_value_follows() {
        let q = |a: i64, b: i64| Q3::from(rational(a, b));
        let names: Vec<Formula> = (1..=6)
            .map(|k| Formula::sym(Symbol::user(&format!("input_number_{k}"))))
            .collect();
        let rule = Formula::sum(names);
        let value: Value<Q3> = Value::Scalar(q(7, 2));
        let opts = RenderOptions::default();
        let names = GeneratorNames::default();
        let rows = align_rows_of(&user("sum"), Some(&rule), &value, &opts, &names);
        assert!(rows.len() >= 3, "{rows:#?}");
        assert!(rows[0].starts_with(r"\mathrm{sum} &= \mathrm{input\_number\_1}"));
        for row in &rows[1..rows.len() - 1] {
            assert!(
                row.starts_with(r"&\quad + \mathrm{input\_number\_"),
                "{row}"
            );
        }
        assert_eq!(rows.last().map(String::as_str), Some(r"&= \frac{7}{2}"));
        // a short rule and value share one row
        let short = Formula::sym(Symbol::user("x"));
        let rows = align_rows_of(&user("y"), Some(&short), &value, &opts, &names);
        assert_eq!(rows, [r"y &= x = \frac{7}{2}"]);
        // a long label is on a row of its own, a box of no width, and the rest follows
        let long = user("world_from_camera_to_robot_base");
        let rows = align_rows_of(&long, Some(&short), &value, &opts, &names);
        assert_eq!(
            rows,
            [
                r"\rlap{$\displaystyle \mathrm{world\_from\_camera\_to\_robot\_base}$}",
                r"&= x = \frac{7}{2}"
            ]
        );
    }
}

//! What `exactdq run`, `eval`, `verify` and `transform` print: values, claims, the derivation
//! and the `f64` cross-check, as plain text, LaTeX or JSON.

use std::fmt::Write as _;

use super::eval::{ClaimResult, Entry, Evaluation, Verdict};
use super::show::{exact_strings, value_latex, value_plain};
use super::span::Span;
use super::value::once::PerValue;
use super::value::{LangScalar, Value};
use crate::check::{Compared, F64Check};
use crate::render::{RenderOptions, json};

/// The output format.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Format {
    /// Plain syntax that reads back in (the default).
    #[default]
    Text,
    /// LaTeX: an `align*` block.
    Latex,
    /// JSON (see the README's schema).
    Json,
}

/// Text from the input (a file name, a book line, a name) as every output prints it: each
/// control character (C0, DEL, C1 such as U+0085), line separator (U+2028, U+2029) and
/// bidirectional control (U+061C, U+200E, U+200F, U+202A–U+202E, U+2066–U+2069) made visible,
/// a carriage return as `␍` and the others by code point (`\u{1b}`), so that input cannot move
/// the cursor, colour a terminal, reorder a line or start a new line of a report (or end a
/// LaTeX `%` comment). Tabs stay. Borrowed when nothing changes.
///
/// ```
/// use exactdq::language::visible;
/// assert_eq!(visible("a\r\\input{secrets.tex}"), "a␍\\input{secrets.tex}");
/// assert_eq!(visible("\u{1b}[31mred\u{202e}"), "\\u{1b}[31mred\\u{202e}");
/// assert_eq!(visible("plain\ttext, 数学"), "plain\ttext, 数学");
/// ```
#[must_use]
pub fn visible(text: &str) -> std::borrow::Cow<'_, str> {
    crate::escape::visible(text)
}

impl<T: LangScalar> Value<T> {
    /// The value in plain syntax that reads back in, as `exactdq run` prints it: `4/3 - sqrt(3)`,
    /// `(1, 2, 3)`, `sqrt(3)/2 + 1/6*i + …`, a matrix as `[[…], […]]` rows.
    ///
    /// ```
    /// use exactdq::language::{Document, Options, run};
    ///
    /// let report = run(&Document::new("a", "let v = (1, 1/2, 0)\n"), &Options::default()).unwrap();
    /// assert_eq!(report.values()[0].value.to_plain(), "(1, 1/2, 0)");
    /// ```
    #[must_use]
    pub fn to_plain(&self) -> String {
        value_plain(self)
    }

    /// The value in LaTeX, as `exactdq run --format latex` prints it (the paper's layout for a
    /// dual quaternion; a generator through its closed form).
    #[must_use]
    pub fn to_latex(&self) -> String {
        value_latex(self)
    }

    /// Each coefficient in plain syntax (SymPy's `sympify` reads it), in the order of
    /// [`coefficients`](Self::coefficients): the `exact` strings of the JSON output (an angle
    /// as `pi/3`, a closed form as itself; an `f64` approximation has none).
    ///
    /// ```
    /// use exactdq::language::{Options, eval_with};
    /// let q = eval_with("rotation((0, 0, 1), pi/3)", &[], &Options::default())?;
    /// assert_eq!(q.value.exact_strings(), ["sqrt(3)/2", "0", "0", "1/2", "0", "0", "0", "0"]);
    /// # Ok::<(), exactdq::language::LangError>(())
    /// ```
    #[must_use]
    pub fn exact_strings(&self) -> Vec<String> {
        exact_strings(self)
    }
}

/// The `f64` cross-check of a run ([`F64Check::compare`]): each exact value against the same
/// value of the `f64` run of the same program, or why they cannot be compared.
pub(crate) fn f64_check<T: LangScalar>(
    exact: &Evaluation<T>,
    float: Result<&Evaluation<f64>, String>,
) -> F64Check {
    let float = match float {
        Ok(f) => f,
        Err(e) => return F64Check::failed(format!("the f64 run failed: {}", visible(&e))),
    };
    if float.entries.len() != exact.entries.len() {
        return F64Check::failed(format!(
            "the f64 run produced {} values, the exact run {}",
            float.entries.len(),
            exact.entries.len()
        ));
    }
    // each shared value is rounded once (`let c = q` holds `q`'s value)
    let mut rounded = PerValue::new();
    F64Check::compare(
        exact
            .entries
            .iter()
            .zip(&float.entries)
            .enumerate()
            .map(|(n, (e, f))| Compared {
                what: e.name.as_ref().map_or_else(
                    || format!("value {}", n + 1),
                    |m| format!("`{}`", visible(&m.to_string())),
                ),
                exact: rounded.get(&e.value, &[], |v| v.f64_coefficients()).clone(),
                float: f.value.f64_coefficients(),
                same_kind: same_kind(&e.value, &f.value),
                // an infinite coefficient is a closed form's ∞ (a record's pitch) or an overflow
                symbolic: symbolic(&e.value),
            }),
    )
}

/// Whether the value is a record or a closed form (or an approximation of one), whose
/// infinite coefficients are its ∞ (a pitch), not an overflow.
fn symbolic<T>(v: &Value<T>) -> bool {
    match v {
        Value::Record(_) | Value::Expression { .. } => true,
        Value::Approx(inner) => symbolic(inner),
        _ => false,
    }
}

/// Whether `a` and `b` are values of the same kind (an `f64` approximation is of the kind of
/// the value it approximates; an angle too wide for 64 bits is an angle).
fn same_kind<T, U>(a: &Value<T>, b: &Value<U>) -> bool {
    use crate::trace::Value as S;
    use Value as V;
    match (a, b) {
        (V::Approx(a), b) => same_kind(a, b),
        (a, V::Approx(b)) => same_kind(a, b),
        (V::Trace(x, _), V::Trace(y, _)) => same_trace_kind(x, y),
        (V::WideAngle(_), V::WideAngle(_) | V::Trace(S::Angle(_), _))
        | (V::Trace(S::Angle(_), _), V::WideAngle(_))
        | (V::Record(_), V::Record(_))
        | (V::Expression { .. }, V::Expression { .. }) => true,
        (V::Trace(..) | V::WideAngle(_) | V::Record(_) | V::Expression { .. }, _) => false,
    }
}

/// Whether two derivation values are of the same kind.
fn same_trace_kind<T, U>(a: &crate::trace::Value<T>, b: &crate::trace::Value<U>) -> bool {
    use crate::trace::Value as S;
    match (a, b) {
        (S::Scalar(_), S::Scalar(_))
        | (S::Dual(_), S::Dual(_))
        | (S::Quaternion(_), S::Quaternion(_))
        | (S::DualQuaternion(_), S::DualQuaternion(_))
        | (S::Vector(_), S::Vector(_))
        | (S::Point(_), S::Point(_))
        | (S::Line(_), S::Line(_))
        | (S::Plane(_), S::Plane(_))
        | (S::Matrix(_), S::Matrix(_))
        | (S::Angle(_), S::Angle(_))
        | (S::Record(_), S::Record(_))
        | (S::Formula(..), S::Formula(..)) => true,
        (
            S::Scalar(_)
            | S::Dual(_)
            | S::Quaternion(_)
            | S::DualQuaternion(_)
            | S::Vector(_)
            | S::Point(_)
            | S::Line(_)
            | S::Plane(_)
            | S::Matrix(_)
            | S::Angle(_)
            | S::Record(_)
            | S::Formula(..),
            _,
        ) => false,
    }
}

/// The source text of `span`, on one line and cut to `max` characters, as it is: for JSON,
/// whose writer escapes what acts ([`crate::escape::json_visible`]).
fn excerpt(source: &str, span: Span, max: usize) -> String {
    let t: String = span
        .text(source)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    if t.chars().count() <= max {
        t
    } else {
        let cut: String = t.chars().take(max.saturating_sub(1)).collect();
        format!("{cut}…")
    }
}

/// [`excerpt`] for text (and a LaTeX `%` comment): what acts made visible
/// ([`visible`]), so that no book line starts a new line or moves the cursor.
fn shown(source: &str, span: Span, max: usize) -> String {
    visible(&excerpt(source, span, max)).into_owned()
}

/// The entry's name, for text: what acts made visible.
fn entry_name(e: &Entry<impl LangScalar>) -> Option<String> {
    e.name
        .as_ref()
        .map(|n| visible(&n.to_string()).into_owned())
}

/// The values as plain text: `name = value`, one per line (and the `f64` errors).
#[must_use]
pub(crate) fn values_text<T: LangScalar>(run: &Evaluation<T>, check: Option<&F64Check>) -> String {
    let mut out = String::new();
    // each shared value is printed once (`let c = q` holds `q`'s value)
    let mut texts = PerValue::new();
    for (idx, e) in run.entries.iter().enumerate() {
        let v = texts.get(&e.value, &e.angles, |v| {
            crate::formula::with_angles(&e.angles, || value_plain(v))
        });
        match entry_name(e) {
            Some(n) => {
                let _ = write!(out, "{n} = {}", visible(v));
            }
            None => out.push_str(&visible(v)),
        }
        if let Some(err) = check.and_then(|c| c.errors.get(idx)) {
            let _ = write!(out, "    # f64: largest |error| {err:.3e}");
        }
        out.push('\n');
    }
    if let Some(c) = check {
        match &c.failure {
            Some(f) => {
                let _ = writeln!(out, "# f64 check: {}", visible(f));
            }
            None => {
                let _ = writeln!(
                    out,
                    "# f64 check: largest absolute error {:.3e} over {} values",
                    c.max(),
                    c.errors.len()
                );
            }
        }
    }
    out
}

/// The values as one LaTeX `align*` block.
#[must_use]
pub(crate) fn values_latex<T: LangScalar>(run: &Evaluation<T>) -> String {
    let mut rows = Vec::new();
    let mut texts = PerValue::new();
    for e in &run.entries {
        let v = texts.get(&e.value, &e.angles, |v| {
            crate::formula::with_angles(&e.angles, || value_latex(v))
        });
        rows.push(match &e.name {
            Some(n) => format!("{} &= {v}", crate::render::latex(&n.label().formula())),
            None => format!("&{v}"),
        });
    }
    format!(
        "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
        rows.join(" \\\\\n")
    )
}

/// One value of the run as the schema's object: its name, line and value (and the `f64`
/// run's error).
fn run_value<T: LangScalar>(
    e: &Entry<T>,
    error: Option<f64>,
    values: &mut PerValue<T, json::Value>,
) -> json::RunValue {
    json::RunValue {
        name: e.name.as_ref().map(ToString::to_string),
        line: e.line,
        value: values
            .get(&e.value, &e.angles, |v| {
                crate::formula::with_angles(&e.angles, || json_value(v))
            })
            .clone(),
        f64_error: error,
    }
}

/// The coefficients as the schema's numbers: `None` (`null`) for one that is not finite.
fn floats(coefficients: Vec<f64>) -> Vec<Option<f64>> {
    coefficients.into_iter().map(json::finite).collect()
}

/// A value's own keys: `kind`, then `exact` and `f64` (and `shape` for a matrix), or, for a
/// record, `fields` (each field a value object); an `f64` approximation has `"exact": null`
/// and `"approximate": true`.
fn json_value<T: LangScalar>(v: &Value<T>) -> json::Value {
    let body = match v {
        Value::Record(fields) => json::ValueBody::Record {
            fields: fields
                .iter()
                .map(|(n, f)| (n.clone(), json_value(f)))
                .collect(),
        },
        Value::Approx(inner) => json::ValueBody::Coefficients {
            exact: None,
            approximate: true,
            float: floats(inner.f64_coefficients()),
            shape: None,
        },
        _ => json::ValueBody::Coefficients {
            exact: Some(exact_strings(v)),
            approximate: false,
            float: floats(v.f64_coefficients()),
            shape: v.as_matrix().map(|m| [m.rows(), m.cols()]),
        },
    };
    json::Value {
        kind: v.kind().to_owned(),
        body,
    }
}

/// One claim as the schema's object.
fn json_claim(source: &str, c: &ClaimResult) -> json::Claim {
    let mut claim = json::Claim {
        line: c.line,
        text: excerpt(source, c.part, 2000),
        compared_with: excerpt(source, c.reference, 2000),
        part: c.index + 1,
        parts: c.parts,
        verdict: match c.verdict {
            Verdict::Holds => json::Verdict::Holds,
            Verdict::Fails(_) => json::Verdict::Fails,
            Verdict::NotChecked(_) | Verdict::Error(_) => json::Verdict::NotChecked,
            Verdict::Ambiguous(_) => json::Verdict::Ambiguous,
        },
        differences: None,
        unbound: None,
        error: None,
        readings: None,
    };
    match &c.verdict {
        Verdict::Fails(diffs) => {
            claim.differences = Some(
                diffs
                    .iter()
                    .map(|d| json::Difference {
                        component: d.component.clone(),
                        as_written: d.as_written.clone(),
                        computed: d.computed.clone(),
                    })
                    .collect(),
            );
        }
        Verdict::NotChecked(names) => claim.unbound = Some(names.clone()),
        Verdict::Error(message) => claim.error = Some(message.clone()),
        Verdict::Ambiguous(readings) => {
            claim.readings = Some(
                readings
                    .iter()
                    .map(|r| json::Reading {
                        meaning: r.meaning.clone(),
                        notation: r.notation.clone(),
                        value: r.value.clone().ok(),
                        error: r.value.clone().err(),
                    })
                    .collect(),
            );
        }
        Verdict::Holds => {}
    }
    claim
}

/// The whole run in the schema's types ([`json::Run`]): the values and claims, plus the
/// derivation's steps and definitions when `steps`, and the `f64` check when there is one.
#[must_use]
pub(crate) fn run_json<T: LangScalar>(
    source: &str,
    run: &Evaluation<T>,
    steps: bool,
    check: Option<&F64Check>,
) -> json::Run {
    // each shared value is written once (`let c = q` holds `q`'s value)
    let mut values = PerValue::new();
    json::Run {
        values: run
            .entries
            .iter()
            .enumerate()
            .map(|(i, e)| run_value(e, check.and_then(|c| c.errors.get(i).copied()), &mut values))
            .collect(),
        claims: run.claims.iter().map(|c| json_claim(source, c)).collect(),
        steps: steps.then(|| run.derivation.json_steps()),
        definitions: steps.then(|| run.derivation.json_definitions()),
        f64_check: check.map(|c| json::F64CheckSummary {
            max_error: match c.failure {
                Some(_) => None,
                None => json::finite(c.max()),
            },
            failure: c.failure.clone(),
        }),
        not_claims: run
            .not_claims
            .iter()
            .map(|n| json::NotClaim {
                line: n.line,
                text: excerpt(source, n.span, 2000),
                reason: n.reason.clone(),
            })
            .collect(),
    }
}

/// The whole run as JSON text: `{"values": [...], "claims": [...]}`, plus `"steps"` and
/// `"definitions"` with a derivation and `"f64_check"` with a cross-check (see
/// [`run_json`] and the README's schema).
#[must_use]
pub(crate) fn to_json<T: LangScalar>(
    source: &str,
    run: &Evaluation<T>,
    steps: bool,
    check: Option<&F64Check>,
) -> String {
    crate::escape::json_visible(run_json(source, run, steps, check).to_pretty())
}

/// The derivation as text or LaTeX (empty when nothing was recorded).
#[must_use]
pub(crate) fn steps_text<T: LangScalar>(run: &Evaluation<T>, format: Format) -> String {
    if run.derivation.is_empty() {
        return String::new();
    }
    let opts = RenderOptions::default();
    match format {
        Format::Latex => run.derivation.to_align(&opts),
        _ => run.derivation.to_text(&opts),
    }
}

/// The verdicts of `verify` as text: one line per claim — ✓ (holds), ✗ (fails), ? (not
/// checked: unbound names; or ambiguous: it reads two ways, each listed under it with the
/// `notation` line that picks it, an input error) or ! (could not be read or evaluated: an
/// input error, the file still checked around it) — with the file and line, the claim `reference = part` (cut to fit
/// a line) and which part of its chain it is; under a ✗ each differing component, *as written*
/// (the value of this part, the book's text evaluated as it stands) and *computed* (the value
/// exactdq computed for the part it is compared with: the name a definition bound, or the
/// chain's first part), as `εi: as written -3/2 (this part), computed 3/2 (\hat{\alpha}_t)`;
/// and a summary line. The book's value is never called "expected": it is the one in doubt.
/// A statement that is not a claim is listed in its place, `  line 12: not a claim (\in is
/// not an equality): a \in S`.
#[must_use]
pub(crate) fn claims_text(file: &str, source: &str, run: &Evaluation<impl LangScalar>) -> String {
    let mut out = String::new();
    let (mut holds, mut fails, mut unchecked, mut errors, mut ambiguous) = (0, 0, 0, 0, 0);
    let mut not_claims = run.not_claims.iter().peekable();
    let mut list_not_claims = |out: &mut String, before: usize| {
        while let Some(n) = not_claims.next_if(|n| n.line < before) {
            let _ = writeln!(
                out,
                "  line {}: not a claim ({}): {}",
                n.line,
                visible(&n.reason),
                shown(source, n.span, 60)
            );
        }
    };
    for c in &run.claims {
        list_not_claims(&mut out, c.line);
        let reference = shown(source, c.reference, 30);
        let relation = if matches!(c.verdict, Verdict::Fails(_)) {
            "≠"
        } else {
            "="
        };
        // in the chain's own order (a part before the reference it is compared with comes first)
        let claim = if c.part.start < c.reference.start {
            format!(
                "{} {relation} {}",
                shown(source, c.part, 60),
                shown(source, c.reference, 30)
            )
        } else {
            format!("{reference} {relation} {}", shown(source, c.part, 60))
        };
        let at = format!("{}:{}", visible(file), c.line);
        let of = format!("[part {} of {}]", c.index + 1, c.parts);
        match &c.verdict {
            Verdict::Holds => {
                holds += 1;
                let _ = writeln!(out, "✓ {at}  {claim}  {of}");
            }
            Verdict::Fails(diffs) => {
                fails += 1;
                let _ = writeln!(out, "✗ {at}  {claim}  {of}");
                for d in diffs {
                    let _ = writeln!(
                        out,
                        "    {}: as written {} (this part), computed {} ({reference})",
                        visible(&d.component),
                        visible(&d.as_written),
                        visible(&d.computed)
                    );
                }
            }
            Verdict::NotChecked(names) => {
                unchecked += 1;
                let _ = writeln!(
                    out,
                    "? {at}  {claim}  {of}  not checked: it uses {}, which nobody bound",
                    visible(&names.join(", "))
                );
            }
            Verdict::Error(message) => {
                errors += 1;
                let text = shown(source, c.part, 60);
                let message = visible(message);
                let _ = writeln!(out, "! {at}  {text}  {of}  not checked: {message}");
            }
            Verdict::Ambiguous(readings) => {
                ambiguous += 1;
                let _ = writeln!(
                    out,
                    "? {at}  {claim}  {of}  ambiguous: it reads {} ways",
                    readings.len()
                );
                for r in readings {
                    let value = match &r.value {
                        Ok(v) => v.clone(),
                        Err(why) => format!("cannot be evaluated, {why}"),
                    };
                    let _ = writeln!(
                        out,
                        "    {}: {} (pick it: {})",
                        visible(&r.meaning),
                        visible(&value),
                        visible(&r.notation)
                    );
                }
            }
        }
    }
    list_not_claims(&mut out, usize::MAX);
    let total = run.claims.len();
    let _ = write!(
        out,
        "{total} claim{}: {holds} hold{}, {fails} fail{}, {unchecked} not checked",
        if total == 1 { "" } else { "s" },
        if holds == 1 { "s" } else { "" },
        if fails == 1 { "s" } else { "" }
    );
    if ambiguous > 0 {
        let _ = write!(
            out,
            ", {ambiguous} ambiguous (input error{})",
            if ambiguous == 1 { "" } else { "s" }
        );
    }
    if errors > 0 {
        let _ = write!(
            out,
            ", {errors} not read or not evaluated (input error{})",
            if errors == 1 { "" } else { "s" }
        );
    }
    out.push('\n');
    out
}

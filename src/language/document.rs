//! The language as a library: a [`Document`] (a name and its text) is verified with
//! [`verify`], run with [`run`], or one expression evaluated with [`eval`], under [`Options`];
//! each returns a [`Report`] that holds the values, the claims' verdicts, the derivation and
//! the `f64` cross-check, says whether the document passed, and writes itself as text, LaTeX,
//! JSON or a standalone LaTeX document — exactly what `exactdq` prints.

use std::sync::Arc;

use super::span::Span;
use super::value::Value;

use super::ast::{Program, Stmt, StmtKind};
use super::error::LangError;
use super::eval::{ClaimResult, Entry, EvalOptions, Evaluation, evaluate};
use super::limits::LanguageLimits;
use super::report::{
    Format, claims_text, f64_check, steps_text, to_json, values_latex, values_text,
};
use super::show::{value_latex, value_plain};
use crate::check::F64Check;
use crate::render::RenderOptions;
use crate::scalar::{Limits, Real};
use crate::trace::Derivation;

/// A text to verify or run: its name (a file name, `-` for standard input, `<expression>`),
/// which every verdict and error message cites, and its source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Document {
    /// The name verdicts and errors cite (`examples/paper-example-1.tex:29`).
    pub name: String,
    /// The text: plain statements and book lines ([`parse_file`](super::parse_file)).
    pub source: String,
}

impl Document {
    /// A document named `name` with the text `source`.
    #[must_use]
    pub fn new(name: impl Into<String>, source: impl Into<String>) -> Document {
        Document {
            name: name.into(),
            source: source.into(),
        }
    }
}

/// How to verify, run or evaluate.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Record the derivation, every step with its rule and value (`--steps`).
    pub trace: bool,
    /// Evaluate again in `f64` and compare every value with the exact one (`--check-f64`).
    pub check_f64: bool,
    /// The limits of the readers and the evaluator (input size, nesting, digits, exponents).
    pub language_limits: LanguageLimits,
    /// The field limits (degree, coefficient size), in force for this call only
    /// ([`Limits::with`]); `Limits::default()` unless set (`--max-degree`, `--max-bits`).
    pub limits: Limits,
    /// The time and memory the whole call may take, the `f64` cross-check included
    /// ([`Budget`](crate::Budget), default 10 s and 1 GiB; `--time-limit`, `--max-memory`):
    /// past it, a [`ErrorKind::Limit`](super::ErrorKind::Limit) error naming what was being
    /// computed. Writing the [`Report`] is outside it: run it under
    /// [`Budget::run`](crate::Budget::run) to bound that too.
    pub budget: crate::Budget,
    /// The notation in force from the document's first line ([`Notation::read`]: what
    /// `\cdot`, `\hat`, a 4-tuple mean), as if a `notation` statement stood before it; the
    /// default unless set.
    ///
    /// [`Notation::read`]: super::Notation::read
    pub notation: super::Notation,
}

/// What a [`Report`] reports on: the claims of a verified document, or the values of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Verify,
    Run,
}

/// How a verification or run came out, from the best to the worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Every claim that could be checked holds (`exactdq` exits 0).
    Passed,
    /// A claim fails (exit status 1).
    Failed,
    /// A book line or part could not be read or evaluated, or reads two ways that no
    /// `notation` line decides (an ambiguous claim) (exit status 2).
    InputError,
}

/// The result of [`verify`], [`run`] or [`eval`]: the values, the claims with their verdicts,
/// the derivation (with [`Options::trace`]) and the `f64` cross-check (with
/// [`Options::check_f64`]); it writes itself as `exactdq` prints it.
///
/// # Examples
/// ```
/// use exactdq::language::{Document, Options, Verdict, verify};
/// let doc = Document::new("two.txt", "let x = sqrt(12)\nclaim x = 2*sqrt(3)\nclaim x = 3\n");
/// let report = verify(&doc, &Options::default())?;
/// assert!(!report.passed());
/// assert_eq!(report.claims()[0].verdict, Verdict::Holds);
/// assert!(matches!(report.claims()[1].verdict, Verdict::Fails(_)));
/// assert_eq!(
///     report.to_text(),
///     "✓ two.txt:2  x = 2*sqrt(3)  [part 2 of 2]\n\
///      ✗ two.txt:3  x ≠ 3  [part 2 of 2]\n    \
///      value: as written 3 (this part), computed 2*sqrt(3) (x)\n\
///      2 claims: 1 holds, 1 fails, 0 not checked\n"
/// );
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Report {
    document: Document,
    mode: Mode,
    traced: bool,
    evaluation: Evaluation<Real>,
    check: Option<F64Check>,
}

/// Verifies `document`: evaluates it exactly and checks every claim (every `=` of a book line,
/// every `claim`), within `options`' limits.
///
/// # Errors
/// A [`LangError`] when the document cannot be read (a syntax error, past a limit) or a plain
/// statement cannot be evaluated; [`LangError::render`] with the document's name and source
/// shows it. A book line that cannot be read or evaluated is not an error: its claim has the
/// verdict [`Verdict::Error`](super::Verdict::Error) and the report the outcome
/// [`Outcome::InputError`].
///
/// # Examples
/// ```
/// use exactdq::language::{Document, Options, Verdict, verify};
/// let doc = Document::new("ex.tex", "let a = pi/3\n$\\cos a = \\frac{1}{2}$\n");
/// let report = verify(&doc, &Options::default())?;
/// assert!(report.passed());
/// assert_eq!(report.claims()[0].verdict, Verdict::Holds);
/// assert!(report.to_text().ends_with("1 claim: 1 holds, 0 fail, 0 not checked\n"));
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
pub fn verify(document: &Document, options: &Options) -> Result<Report, LangError> {
    report(document, None, Mode::Verify, options)
}

/// Runs `document`: evaluates it exactly, every `let` and `print` a value (its claims are
/// checked too).
///
/// # Errors
/// As [`verify`].
///
/// # Examples
/// ```
/// use exactdq::language::{Document, Options, run};
/// let doc = Document::new("r.txt", "let q = rotation((0, 0, 1), pi/2)\nprint q * q\n");
/// let report = run(&doc, &Options::default())?;
/// assert!(report.passed());
/// assert_eq!(report.values().len(), 2);
/// assert_eq!(report.to_text(), "q = sqrt(2)/2 + sqrt(2)/2*k\nk\n");
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
pub fn run(document: &Document, options: &Options) -> Result<Report, LangError> {
    report(document, None, Mode::Run, options)
}

/// The most angles (with the halves of motions' angles) a program may write for its steps to
/// be printed in them ([`Report`]'s outputs).
pub const MAX_SHARED_ANGLES: usize = 8;

/// The name [`eval`]'s report and errors give the expression.
pub const EXPRESSION: &str = "<expression>";

/// Evaluates one plain-syntax expression (`exactdq eval`); the report's document is named
/// [`EXPRESSION`].
///
/// # Errors
/// As [`verify`]: render the error with [`EXPRESSION`] and `expr`.
///
/// # Examples
/// ```
/// use exactdq::language::{Options, eval};
/// let options = Options { check_f64: true, ..Options::default() };
/// let report = eval("cos(pi/6)", &options)?;
/// assert_eq!(report.to_text().lines().next(), Some("sqrt(3)/2    # f64: largest |error| 0.000e0"));
/// assert_eq!(report.f64_check().map(|c| c.errors.len()), Some(1));
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
pub fn eval(expr: &str, options: &Options) -> Result<Report, LangError> {
    let document = Document::new(EXPRESSION, expr);
    let program = Limits::with(options.limits, || expression_program(expr, options))?;
    report(&document, Some(program), Mode::Run, options)
}

/// The program `print expr` of one plain-syntax expression; its error holds `expr`, named
/// [`EXPRESSION`].
fn expression_program(expr: &str, options: &Options) -> Result<Program, LangError> {
    let e = super::parse_expression(expr, &options.language_limits)
        .map_err(|e| e.with_text(expr).with_document(EXPRESSION))?;
    Ok(Program {
        stmts: vec![Stmt {
            span: e.span,
            kind: StmtKind::Print(e),
            line: 1,
        }],
    })
}

/// Evaluates one plain-syntax expression in which the names of `bound` (plain identifiers)
/// stand for their values, and returns its value as an [`Entry`] (with the exact angles the
/// expression gave its builtins, to print it in: the angles of the bound values are the
/// caller's to add). The values are shared, not copied, so a caller holding computed values
/// (a notebook, a binding) computes with them by name, with every rule and error of the
/// language. `options`' limits, budget and notation hold; its `trace` and `check_f64` are not
/// used (the value alone is returned).
///
/// # Errors
/// As [`eval`]; the error holds `expr`, named [`EXPRESSION`].
///
/// # Examples
/// ```
/// use exactdq::language::{Options, eval_with};
/// let options = Options::default();
/// let q = eval_with("rotation((0, 0, 1), pi/2)", &[], &options)?;
/// assert_eq!(q.angles, [(1, 2), (1, 4)]);
/// let q2 = eval_with("q * q", &[("q", q.value.clone())], &options)?;
/// assert_eq!(q2.value.to_plain(), "k");
/// let e = eval_with("q * v", &[("q", q.value)], &options).unwrap_err();
/// assert!(e.to_string().starts_with("unknown name: `v` is not bound"));
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
pub fn eval_with(
    expr: &str,
    bound: &[(&str, Arc<Value<Real>>)],
    options: &Options,
) -> Result<Entry<Real>, LangError> {
    let owned = |e: LangError| e.with_text(expr).with_document(EXPRESSION);
    let run = || {
        let program = expression_program(expr, options)?;
        let eval_options = EvalOptions {
            trace: false,
            limits: options.language_limits.clone(),
            budget: crate::Budget::unlimited(),
            notation: options.notation.clone(),
        };
        let mut run = super::eval::evaluate_with::<Real>(expr, &program, &eval_options, bound)
            .map_err(owned)?;
        run.entries.pop().ok_or_else(|| {
            owned(LangError::new(
                super::ErrorKind::Type,
                Span::new(0, expr.len()),
                "the expression has no value",
            ))
        })
    };
    Limits::with(options.limits, || match options.budget.run(run) {
        Ok(value) => value,
        Err(e) => Err(owned(LangError::from_math(
            Span::new(expr.len(), expr.len()),
            e,
        ))),
    })
}

/// Compares two values exactly, as a claim compares its parts: the components that differ
/// (empty when `a` and `b` are equal), each with `a`'s value as *computed* and `b`'s as
/// *as written*. Values of different algebra kinds compare at their common kind (the scalar 1
/// equals the quaternion 1).
///
/// # Errors
/// A type error when the values cannot be compared (a vector and a quaternion, an `f64`
/// approximation).
///
/// # Examples
/// ```
/// use exactdq::language::{Options, compare, eval_with};
/// let o = Options::default();
/// let a = eval_with("cos(pi/6)", &[], &o)?.value;
/// let b = eval_with("sqrt(3)/2", &[], &o)?.value;
/// assert!(compare(&a, &b)?.is_empty());
/// let c = eval_with("1/2", &[], &o)?.value;
/// assert_eq!(compare(&a, &c)?[0].as_written, "1/2");
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
pub fn compare(a: &Value<Real>, b: &Value<Real>) -> Result<Vec<super::Difference>, LangError> {
    super::eval::differences(a, b).map_err(|e| e.at(Span::new(0, 0)))
}

/// Reads (unless `program` is given), evaluates and cross-checks `document`, all with the
/// field limits of `options` in force.
fn report(
    document: &Document,
    program: Option<Program>,
    mode: Mode,
    options: &Options,
) -> Result<Report, LangError> {
    // every error owns the text it points into and names its document, so that it shows its
    // caret by itself (`Display`)
    let owned = |e: LangError| {
        e.with_text(document.source.as_str())
            .with_document(document.name.as_str())
    };
    let whole = || {
        let source = &document.source;
        let program = match program {
            Some(p) => p,
            None => {
                super::source::parse_file_in(source, &options.language_limits, &options.notation)
                    .map_err(owned)?
            }
        };
        let exact_options = EvalOptions {
            trace: options.trace,
            limits: options.language_limits.clone(),
            budget: crate::Budget::unlimited(),
            notation: options.notation.clone(),
        };
        // the angles the program gives builtins are added to the scope as they appear, so that
        // what is printed while it runs (a claim's differences) is written in them
        let evaluation =
            crate::formula::with_angles(&[], || evaluate::<Real>(source, &program, &exact_options))
                .map_err(owned)?;
        let check = options.check_f64.then(|| {
            let float_options = EvalOptions {
                budget: crate::Budget::unlimited(),
                notation: options.notation.clone(),
                ..EvalOptions::default()
            };
            let float = evaluate::<f64>(source, &program, &float_options);
            match float {
                // the budget stops the whole call, the cross-check too
                Err(e) if super::eval::stops_the_run(&e) => Err(owned(e)),
                float => Ok(f64_check(
                    &evaluation,
                    float.as_ref().map_err(LangError::summary),
                )),
            }
        });
        Ok(Report {
            document: document.clone(),
            mode,
            traced: options.trace,
            evaluation,
            check: check.transpose()?,
        })
    };
    Limits::with(options.limits, || match options.budget.run(whole) {
        Ok(report) => report,
        Err(e) => {
            let end = document.source.len();
            Err(owned(LangError::from_math(Span::new(end, end), e)))
        }
    })
}

impl Report {
    /// The document reported on.
    #[must_use]
    pub fn document(&self) -> &Document {
        &self.document
    }

    /// The values, one per `let` (one per name taken apart), `print` and book definition.
    #[must_use]
    pub fn values(&self) -> &[Entry<Real>] {
        &self.evaluation.entries
    }

    /// The claims with their verdicts, in order.
    #[must_use]
    pub fn claims(&self) -> &[ClaimResult] {
        &self.evaluation.claims
    }

    /// The derivation, when [`Options::trace`] asked for it.
    #[must_use]
    pub fn steps(&self) -> Option<&Derivation<Real>> {
        self.traced.then_some(&self.evaluation.derivation)
    }

    /// The `f64` cross-check, when [`Options::check_f64`] asked for it.
    #[must_use]
    pub fn f64_check(&self) -> Option<&F64Check> {
        self.check.as_ref()
    }

    /// The whole evaluation (values, claims, derivation).
    #[must_use]
    pub fn evaluation(&self) -> &Evaluation<Real> {
        &self.evaluation
    }

    /// How it came out: an input error in a book line, or an ambiguous claim, outweighs a
    /// failed claim; statements that are not claims change nothing.
    #[must_use]
    pub fn outcome(&self) -> Outcome {
        if self.evaluation.input_errors() > 0 || self.evaluation.ambiguous() > 0 {
            Outcome::InputError
        } else if self.evaluation.all_hold() {
            Outcome::Passed
        } else {
            Outcome::Failed
        }
    }

    /// Whether every claim that could be checked holds and every line could be read
    /// ([`Outcome::Passed`]).
    #[must_use]
    pub fn passed(&self) -> bool {
        self.outcome() == Outcome::Passed
    }

    /// The report in `format`: [`to_text`](Self::to_text), [`to_latex`](Self::to_latex) or
    /// [`to_json`](Self::to_json).
    #[must_use]
    pub fn write(&self, format: Format) -> String {
        match format {
            Format::Text => self.to_text(),
            Format::Latex => self.to_latex(),
            Format::Json => self.to_json(),
        }
    }

    /// Plain text: the derivation (when traced) and a blank line, then for [`verify`] one
    /// verdict per claim and a summary line and the `f64` check's line; for [`run`] and
    /// [`eval`] every value as `name = value`, with the claims' verdicts after them when there
    /// are claims.
    #[must_use]
    pub fn to_text(&self) -> String {
        self.in_angles(|| {
            let mut out = self.steps_with_blank(Format::Text);
            match self.mode {
                Mode::Verify => {
                    out.push_str(&self.claims_text());
                    out.push_str(&self.check_line());
                }
                Mode::Run => {
                    // one buffer: the values' text can be most of a large report
                    let values = values_text(&self.evaluation, self.check.as_ref());
                    if out.is_empty() {
                        out = values;
                    } else {
                        out.push_str(&values);
                    }
                    if !self.evaluation.claims.is_empty() || !self.evaluation.not_claims.is_empty()
                    {
                        out.push_str(&self.claims_text());
                    }
                }
            }
            out
        })
    }

    /// LaTeX: for [`verify`], the derivation as an `align*` block (when traced) and the
    /// verdicts as `%` comments; for [`run`] and [`eval`], the derivation and a blank line, the
    /// values as one `align*` block, the claims (and the book lines not read) as `%` comments
    /// when there are any, and the `f64` check as a `%` comment.
    #[must_use]
    pub fn to_latex(&self) -> String {
        self.in_angles(|| match self.mode {
            Mode::Verify => {
                let mut out = self.steps_in(Format::Latex);
                for line in self.claims_text().lines() {
                    out.push_str("% ");
                    out.push_str(line);
                    out.push('\n');
                }
                out
            }
            Mode::Run => {
                let mut out = self.steps_with_blank(Format::Latex);
                out.push_str(&values_latex(&self.evaluation));
                // the claims (and the book lines not read) as in text, so that an error in
                // place is not lost
                if !self.evaluation.claims.is_empty() || !self.evaluation.not_claims.is_empty() {
                    for line in self.claims_text().lines() {
                        out.push_str("% ");
                        out.push_str(line);
                        out.push('\n');
                    }
                }
                let check = self.check_line();
                if !check.is_empty() {
                    out.push_str("% ");
                    out.push_str(&check);
                }
                out
            }
        })
    }

    /// JSON: `{"values": [...], "claims": [...]}`, plus `"steps"` and `"definitions"` when
    /// traced and `"f64_check"` with a cross-check (the README's schema; the types of
    /// [`render::json`](crate::render::json)).
    #[must_use]
    pub fn to_json(&self) -> String {
        self.in_angles(|| {
            to_json(
                &self.document.source,
                &self.evaluation,
                self.traced,
                self.check.as_ref(),
            )
        })
    }

    /// The last value alone, after the derivation (when traced) and before the `f64` check's
    /// line: what `exactdq transform` prints, the image of its point — in LaTeX with
    /// [`Format::Latex`], else in plain syntax (for JSON, [`to_json`](Self::to_json)).
    ///
    /// # Examples
    /// ```
    /// use exactdq::language::{Document, Format, Options, run};
    /// let doc = Document::new("t", "let X = (1, 0, 0)\nlet Y = transform(rotation((0, 0, 1), pi/2), X)\n");
    /// let report = run(&doc, &Options::default())?;
    /// assert_eq!(report.last_value(Format::Text), "(0, 1, 0)\n");
    /// assert_eq!(report.last_value(Format::Latex), "\\left(0, 1, 0\\right)\n");
    /// # Ok::<(), exactdq::language::LangError>(())
    /// ```
    #[must_use]
    pub fn last_value(&self, format: Format) -> String {
        self.in_angles(|| {
            let mut out = self.steps_with_blank(format);
            if let Some(e) = self.evaluation.entries.last() {
                out.push_str(&match format {
                    Format::Latex => {
                        crate::formula::with_angles(&e.angles, || value_latex(&e.value))
                    }
                    _ => crate::formula::with_angles(&e.angles, || value_plain(&e.value)),
                });
                out.push('\n');
            }
            out.push_str(&self.check_line());
            out
        })
    }

    /// A standalone LaTeX document (article + amsmath) that pdflatex compiles: `title`, a
    /// summary of the verdicts (and of the `f64` check), and the derivation's given data,
    /// steps and result, as [`render::Report::to_document`](crate::render::Report::to_document)
    /// sets them.
    ///
    /// # Examples
    /// ```
    /// use exactdq::language::{Document, Options, verify};
    /// let doc = Document::new("d.txt", "let x = sqrt(2)\nclaim x^2 = 2\n");
    /// let report = verify(&doc, &Options { trace: true, ..Options::default() })?;
    /// let tex = report.to_document("Two");
    /// assert!(tex.starts_with("\\documentclass"));
    /// assert!(tex.contains("1 claim: 1 holds, 0 fail, 0 not checked."));
    /// # Ok::<(), exactdq::language::LangError>(())
    /// ```
    #[must_use]
    pub fn to_document(&self, title: &str) -> String {
        self.in_angles(|| {
            let mut summary = format!("{}: {}", self.document.name, self.summary_line());
            if let Some(line) = self.check_line().strip_suffix('\n') {
                summary.push_str("; ");
                summary.push_str(line);
            }
            summary.push('.');
            crate::render::Report {
                title: title.to_owned(),
                summary,
                derivation: self.evaluation.derivation.clone(),
                cross_check: None,
            }
            .to_document(&RenderOptions::default())
        })
    }

    /// `f` with values of number fields printed in the program's angles
    /// ([`Evaluation::angles`]).
    ///
    /// Each value line is printed in its own value's angles ([`Entry::angles`]); the rest (the
    /// steps, a claim's differences) in the whole program's, unless it wrote more than
    /// [`MAX_SHARED_ANGLES`] angles: then which of them a step's value came from is not known,
    /// and the steps keep the field's generator rather than guess.
    fn in_angles<R>(&self, f: impl FnOnce() -> R) -> R {
        let all = &self.evaluation.angles;
        let shared: &[(i64, i64)] = if all.len() <= MAX_SHARED_ANGLES {
            all
        } else {
            &[]
        };
        crate::formula::with_angles(shared, f)
    }

    /// The verdicts' summary line, without its newline (`18 claims: 17 hold, 0 fail, 1 not
    /// checked`).
    fn summary_line(&self) -> String {
        let text = self.claims_text();
        text.lines().last().unwrap_or_default().to_owned()
    }

    fn claims_text(&self) -> String {
        claims_text(&self.document.name, &self.document.source, &self.evaluation)
    }

    /// The derivation in `format` (empty unless traced and something was recorded).
    fn steps_in(&self, format: Format) -> String {
        if self.traced {
            steps_text(&self.evaluation, format)
        } else {
            String::new()
        }
    }

    /// The derivation and a blank line after it (nothing when there is none).
    fn steps_with_blank(&self, format: Format) -> String {
        let steps = self.steps_in(format);
        if steps.is_empty() {
            steps
        } else {
            format!("{}\n\n", steps.trim_end())
        }
    }

    /// The `f64` check's line (`f64 check: largest absolute error 2.220e-16 over 4 values`),
    /// empty without a check.
    fn check_line(&self) -> String {
        match &self.check {
            None => String::new(),
            Some(c) => match &c.failure {
                Some(f) => format!("f64 check: {f}\n"),
                None => format!(
                    "f64 check: largest absolute error {:.3e} over {} values\n",
                    c.max(),
                    c.errors.len()
                ),
            },
        }
    }
}

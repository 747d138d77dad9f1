//! The evaluator: runs a [`Program`] over any scalar, binds names, checks claims exactly, and
//! records a derivation when asked.

use std::collections::HashMap;
use std::sync::Arc;

use super::ast::{ConjugateKind, Expr, ExprKind, Mark, Program, Stmt, StmtKind};
use super::builtins;
use super::error::{AmbiguousReading, ErrorKind, LangError, suggest};
use super::limits::LanguageLimits;
use super::names::Name;
use super::notation::Notation;
use super::rule::{evaluated_step, expr_formula};
use super::span::Span;
use super::value::{LangScalar, Value};
use crate::algebra::Conjugate;
use crate::formula::{Accent, Formula};
use crate::trace::{Derivation, Label, Operation, Step, Value as Shared};

/// How to evaluate.
#[derive(Clone, Debug, Default)]
pub struct EvalOptions {
    /// Record the derivation (`--steps`).
    pub trace: bool,
    /// The input limits (exponents, nesting).
    pub limits: LanguageLimits,
    /// The time and memory the evaluation may take ([`Budget`](crate::Budget); the default
    /// is 10 s and 1 GiB). It is checked inside the arithmetic, so it holds within
    /// milliseconds for every operation; past it, a [`ErrorKind::Limit`] error at the
    /// expression being evaluated ([`LanguageLimit::Time`](super::LanguageLimit::Time),
    /// [`Memory`](super::LanguageLimit::Memory)). Inside an enclosing
    /// [`Budget::run`](crate::Budget::run), both hold.
    pub budget: crate::Budget,
    /// The notation in force from the first statement ([`Notation::read`]; the default
    /// unless set); the program's `notation` statements change it from there.
    pub notation: Notation,
}

/// A value the program produced: one per `let` (one per name taken apart), `print` and book
/// definition, in order.
///
/// The value is shared, not copied: the entry of `let c = q` (and of `print q`) holds the very
/// value `q` was bound to, and so does the name `c` for the rest of the program, so memory grows
/// with the values a program computes, not with the names it gives them.
///
/// # Examples
/// ```
/// use exactdq::language::{evaluate, parse_file, EvalOptions, LanguageLimits};
/// use exactdq::Real;
/// use std::sync::Arc;
/// let src = "let q = rotation((1, 2, 3), pi/3)\nlet c = q\nprint c\n";
/// let program = parse_file(src, &LanguageLimits::default())?;
/// let run = evaluate::<Real>(src, &program, &EvalOptions::default())?;
/// assert!(Arc::ptr_eq(&run.entries[0].value, &run.entries[1].value));
/// assert!(Arc::ptr_eq(&run.entries[0].value, &run.entries[2].value));
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Entry<T> {
    /// The name bound, or `None` for `print`.
    pub name: Option<Name>,
    /// The value, shared with the name it is bound to (and with every other name bound to it).
    pub value: Arc<Value<T>>,
    /// The line of the statement.
    pub line: usize,
    /// The statement.
    pub span: Span,
    /// The exact angles this value came from, as pπ/q = `(p, q)`: those its statement gave a
    /// builtin and those of the names it read, in order; the report prints the value in them
    /// ([`with_angles`](crate::formula::with_angles)).
    pub angles: Vec<(i64, i64)>,
}

/// One component that differs in a failed claim.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Difference {
    /// The component (`εi`, `x`, `(1,2)`, `value`).
    pub component: String,
    /// The value this part has *as written* (what the text claims: the part's own expression
    /// evaluated as it stands), in plain syntax: the book's value, the one in doubt.
    pub as_written: String,
    /// The value exactdq *computed* for the part it is compared with (the name a definition
    /// bound, or the chain's first part), in plain syntax.
    pub computed: String,
}

/// The verdict on one claim.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The two sides are exactly equal.
    Holds,
    /// They differ in these components.
    Fails(Vec<Difference>),
    /// The part uses names nobody bound (listed), so it was not evaluated.
    NotChecked(Vec<String>),
    /// The book line could not be read, or this part could not be evaluated or compared (the
    /// message says why): an input error, reported in place so the rest of the file is still
    /// checked.
    Error(String),
    /// The part (or the part it is compared with) reads two or more ways that give different
    /// values, and no `notation` or `let` line says which is meant: each reading, with the
    /// line that picks it. Never a verdict on a guess; an input error (exit status 2).
    Ambiguous(Vec<AmbiguousReading>),
}

impl Verdict {
    /// `holds`, `fails`, `not checked` or `ambiguous`, as JSON names it.
    #[must_use]
    pub fn id(&self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Fails(_) => "fails",
            Verdict::NotChecked(_) | Verdict::Error(_) => "not checked",
            Verdict::Ambiguous(_) => "ambiguous",
        }
    }
}

/// A book statement that is not an equality (`a \in S`, `x \neq 0`): listed, never checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NotClaim {
    /// The line it starts on.
    pub line: usize,
    /// Its text.
    pub span: Span,
    /// Why it is not a claim (`\in is not an equality`).
    pub reason: String,
}

/// One claim: a part of a chain compared with the chain's reference part.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClaimResult {
    /// The line the part is on.
    pub line: usize,
    /// The whole chain (or `claim` statement).
    pub chain: Span,
    /// The part checked.
    pub part: Span,
    /// The part compared with (the chain's first part or the part that defined its name).
    pub reference: Span,
    /// The part's index in the chain, from 0.
    pub index: usize,
    /// How many parts the chain has.
    pub parts: usize,
    /// The verdict.
    pub verdict: Verdict,
}

/// Everything a run produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation<T> {
    /// The values, in order.
    pub entries: Vec<Entry<T>>,
    /// The claims, in order.
    pub claims: Vec<ClaimResult>,
    /// The derivation (empty unless [`EvalOptions::trace`]).
    pub derivation: Derivation<T>,
    /// How many book expressions without `=` there were (evaluated, nothing to check).
    pub expressions: usize,
    /// The book statements that are not equalities, in order (never checked, never an error).
    pub not_claims: Vec<NotClaim>,
    /// The exact angles given to builtins (`cos`, `sin`, `rotation`, …), as pπ/q = `(p, q)`, in
    /// order of first use: the report prints values of number fields in them
    /// ([`with_angles`](crate::formula::with_angles)).
    pub angles: Vec<(i64, i64)>,
}

impl<T> Evaluation<T> {
    /// How many book lines or parts could not be read, evaluated or compared
    /// ([`Verdict::Error`]).
    #[must_use]
    pub fn input_errors(&self) -> usize {
        self.claims
            .iter()
            .filter(|c| matches!(c.verdict, Verdict::Error(_)))
            .count()
    }

    /// How many claims are ambiguous ([`Verdict::Ambiguous`]).
    #[must_use]
    pub fn ambiguous(&self) -> usize {
        self.claims
            .iter()
            .filter(|c| matches!(c.verdict, Verdict::Ambiguous(_)))
            .count()
    }

    /// Whether every checked claim holds.
    #[must_use]
    pub fn all_hold(&self) -> bool {
        self.claims
            .iter()
            .all(|c| !matches!(c.verdict, Verdict::Fails(_)))
    }
}

/// Evaluates `program` (read from `source`, for spans) over the scalar `T`.
///
/// # Errors
/// The first input error: an unknown name in a plain statement, a wrong argument, a math
/// error (a zero axis, a division by zero, a square root past the limits).
///
/// # Examples
/// ```
/// use exactdq::language::{evaluate, parse_file, EvalOptions, LanguageLimits, Verdict};
/// use exactdq::Real;
/// let src = "let a = rotation((0, 0, 1), pi/2)\nclaim coords(a * point((1, 0, 0)) * conj3(a)) = (0, 1, 0)\n";
/// let program = parse_file(src, &LanguageLimits::default())?;
/// let run = evaluate::<Real>(src, &program, &EvalOptions::default())?;
/// assert_eq!(run.claims[0].verdict, Verdict::Holds);
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
pub fn evaluate<T: LangScalar>(
    source: &str,
    program: &Program,
    options: &EvalOptions,
) -> Result<Evaluation<T>, LangError> {
    evaluate_with(source, program, options, &[])
}

/// [`evaluate`] with the names `bound` bound to their values before the first statement, as
/// if by `let` (each name a plain identifier, [`Name::from_plain`]); the values are shared,
/// not copied, and no entry or step is recorded for them.
///
/// # Errors
/// As [`evaluate`].
///
/// # Examples
/// ```
/// use exactdq::language::{evaluate_with, parse_file, EvalOptions, LanguageLimits, Value};
/// use exactdq::{rational, Real};
/// use std::sync::Arc;
/// let half = Arc::new(Value::<Real>::rational(rational(1, 2)));
/// let src = "print 2*h + 1\n";
/// let program = parse_file(src, &LanguageLimits::default())?;
/// let run = evaluate_with::<Real>(src, &program, &EvalOptions::default(), &[("h", half)])?;
/// assert_eq!(run.entries[0].value.as_rational(), Some(&rational(2, 1)));
/// # Ok::<(), exactdq::language::LangError>(())
/// ```
pub fn evaluate_with<T: LangScalar>(
    source: &str,
    program: &Program,
    options: &EvalOptions,
    bound: &[(&str, Arc<Value<T>>)],
) -> Result<Evaluation<T>, LangError> {
    let env = bound
        .iter()
        .map(|(name, v)| (Name::from_plain(name), Arc::clone(v)))
        .collect();
    let mut ev = Evaluator {
        source,
        env,
        notation: options.notation.clone(),
        distinct: options.notation.decorated == Some(super::Decorated::Distinct),
        conflicts: notation::decorated_conflicts(program),
        functions: functions::Functions::new(),
        failed: HashMap::new(),
        derivation: options.trace.then(Derivation::new),
        limits: &options.limits,
        out: Evaluation {
            entries: Vec::new(),
            claims: Vec::new(),
            derivation: Derivation::new(),
            expressions: 0,
            not_claims: Vec::new(),
            angles: Vec::new(),
        },
        angles: std::cell::RefCell::new(Vec::new()),
        stmt_angles: std::cell::RefCell::new(Vec::new()),
        name_angles: HashMap::new(),
        step_values: HashMap::new(),
    };
    let walked = options.budget.run(|| -> Result<(), LangError> {
        for stmt in &program.stmts {
            match crate::budget::guard(|| ev.statement(stmt)) {
                Ok(r) => r?,
                Err(e) => return Err(walk::budget_error(stmt.span, e)),
            }
        }
        Ok(())
    });
    match walked {
        Ok(r) => r?,
        Err(e) => {
            let end = program.stmts.last().map_or(Span::new(0, 0), |s| s.span);
            return Err(walk::budget_error(end, e));
        }
    }
    let mut out = ev.out;
    out.derivation = ev.derivation.unwrap_or_default();
    out.angles = ev.angles.into_inner();
    Ok(out)
}

/// Whether `e` is the run's budget running out (time, memory, a cancel): it stops the whole
/// run, never only a part of it.
pub(crate) fn stops_the_run(e: &LangError) -> bool {
    matches!(
        e.which_limit(),
        Some(
            super::LanguageLimit::Time { .. }
                | super::LanguageLimit::Memory { .. }
                | super::LanguageLimit::Cancelled
        )
    )
}

/// The components that differ between `a` (the computed value) and `b` (as written), as a
/// claim compares them ([`compare`](super::compare)).
pub(crate) fn differences<T: LangScalar>(
    a: &Value<T>,
    b: &Value<T>,
) -> super::value::OpResult<Vec<Difference>> {
    claims::claim_differences(a, b)
}

mod claims;
mod functions;
mod notation;
mod walk;

struct Evaluator<'a, T> {
    source: &'a str,
    /// The bound names, each under its [`key`](Evaluator::key): shared with the entries, and
    /// among names bound to one another (`let c = q`).
    env: HashMap<Name, Arc<Value<T>>>,
    /// The notation in force.
    notation: Notation,
    /// Whether decorated names are looked up apart from the plain ones (`notation \mathbf =
    /// distinct`, or the reading "two names" of an undecided file).
    distinct: bool,
    /// The names the file's book lines write both decorated and plain: (base, subscript).
    conflicts: std::collections::HashSet<notation::Stem>,
    /// The functions the book defined (`f(x) = …`).
    functions: functions::Functions,
    /// The names whose book definition could not be evaluated, with its line.
    failed: HashMap<Name, usize>,
    derivation: Option<Derivation<T>>,
    limits: &'a LanguageLimits,
    out: Evaluation<T>,
    /// The exact angles given to builtins so far ([`Evaluation::angles`]); the walk holds the
    /// evaluator by shared reference.
    angles: std::cell::RefCell<Vec<(i64, i64)>>,
    /// The angles the statement being evaluated has used so far (given to builtins, or those
    /// of the names it read).
    stmt_angles: std::cell::RefCell<Vec<(i64, i64)>>,
    /// The angles each bound name's value came from.
    name_angles: HashMap<Name, Vec<(i64, i64)>>,
    /// The derivation's value of each bound value that a step holds, by the bound value's
    /// address (the bound value is kept here, so no address is reused): the steps of
    /// `let c = q` share it.
    step_values: HashMap<*const Value<T>, StepValue<T>>,
}

/// A bound value (kept alive, so that its address, the key, is not reused) and the
/// derivation's value the steps of names bound to it share.
type StepValue<T> = (Arc<Value<T>>, Arc<Shared<T>>);

/// Adds `a` to `angles` unless it is there.
fn add_angle(angles: &mut Vec<(i64, i64)>, a: (i64, i64)) {
    if !angles.contains(&a) {
        angles.push(a);
    }
}

/// The conjugate mark an accent over a name is.
fn mark_of(accent: Accent) -> Mark {
    match accent {
        Accent::Bar => Mark::Bar,
        Accent::Hat => Mark::Hat,
        Accent::Tilde => Mark::Tilde,
    }
}

/// The conjugate kind of the library.
fn conjugate(kind: ConjugateKind) -> Conjugate {
    match kind {
        ConjugateKind::First => Conjugate::Quaternion,
        ConjugateKind::Second => Conjugate::Dual,
        ConjugateKind::Third => Conjugate::Combined,
    }
}

impl<T: LangScalar> Evaluator<'_, T> {
    /// Records the exact angles among a builtin's arguments (see [`Evaluation::angles`]), and
    /// adds them to the printing scope in force, so that what is printed while the program
    /// runs (a claim's differences) is written in them too.
    ///
    /// For a motion's angle (`halves`: `rotation`, `screw`), its half comes after it: a
    /// rotation by φ is made of cos(φ/2) and sin(φ/2), which its coefficients are then written
    /// in (a value that the whole angle writes as well still takes the whole angle, which is
    /// tried first).
    fn note_angles(&self, args: &[Value<T>], halves: bool) {
        for a in args {
            let Some(angle) = a.as_angle() else { continue };
            let half = if halves { angle.half().ok() } else { None };
            let keys = std::iter::once(angle)
                .chain(half)
                .map(|a| (a.numer(), a.denom()));
            let mut angles = self.angles.borrow_mut();
            for key in keys {
                if !angles.contains(&key) {
                    angles.push(key);
                }
                add_angle(&mut self.stmt_angles.borrow_mut(), key);
                crate::formula::note_angle(key.0, key.1);
            }
        }
    }

    /// Evaluates `stmt`, and records on the values it made (and the names it bound) the angles
    /// they came from.
    fn statement(&mut self, stmt: &Stmt) -> Result<(), LangError> {
        let before = self.out.entries.len();
        self.stmt_angles.borrow_mut().clear();
        // what this statement prints while it runs is written in its own angles
        crate::formula::clear_angles();
        let result = self.statement_body(stmt);
        // in the order the program first wrote them, whatever order the statement read them in
        let mut angles = self.stmt_angles.take();
        {
            let all = self.angles.borrow();
            angles.sort_by_key(|a| all.iter().position(|b| b == a));
        }
        for e in &mut self.out.entries[before..] {
            e.angles.clone_from(&angles);
            if let Some(n) = &e.name {
                self.name_angles.insert(n.clone(), angles.clone());
            }
        }
        result
    }

    fn statement_body(&mut self, stmt: &Stmt) -> Result<(), LangError> {
        crate::budget::check("evaluating the program");
        match &stmt.kind {
            StmtKind::Notation(settings) => {
                for s in settings {
                    self.notation.apply(s);
                }
                self.distinct = self.notation.decorated == Some(super::Decorated::Distinct);
                Ok(())
            }
            StmtKind::NotAClaim(reason) => {
                self.out.not_claims.push(NotClaim {
                    line: stmt.line,
                    span: stmt.span,
                    reason: reason.clone(),
                });
                Ok(())
            }
            StmtKind::Let { names, value } => {
                self.require_bound(value)?;
                let label = (names.len() == 1).then(|| names[0].label());
                let v = self.top(value, label)?;
                self.bind(names, v, stmt, value.span)
            }
            StmtKind::Print(e) => {
                self.require_bound(e)?;
                // traced under the function's own name (α_r for a rotation), or `value`
                let label = match &e.kind {
                    ExprKind::Call { name, args, .. } => builtins::find(name)
                        .filter(|b| b.traced())
                        .map(|b| b.default_out(args.len())),
                    _ => None,
                };
                let v = self.top(e, Some(label.unwrap_or_else(|| Label::user("value"))))?;
                self.out.entries.push(Entry {
                    name: None,
                    value: v,
                    line: stmt.line,
                    span: stmt.span,
                    angles: Vec::new(),
                });
                Ok(())
            }
            StmtKind::Claim(parts) => {
                for p in parts {
                    self.require_bound(p)?;
                }
                let values = parts
                    .iter()
                    .map(|p| self.eval(p, 0).map(Some))
                    .collect::<Result<Vec<_>, _>>()?;
                self.compare_parts(
                    stmt,
                    parts,
                    &values,
                    &vec![Vec::new(); parts.len()],
                    &vec![None; parts.len()],
                    0,
                )
            }
            StmtKind::Chain(parts) => self.chain(stmt, parts),
            StmtKind::Expr(e) => {
                if self.unbound(e).is_empty() {
                    match self.eval(e, 0) {
                        Ok(_) => {}
                        // a book expression is never a claim: one that cannot be evaluated
                        // (`\cos(0.087)`, radians) is listed with why, and changes no verdict
                        Err(err)
                            if matches!(err.kind, ErrorKind::Type | ErrorKind::Math)
                                && !stops_the_run(&err) =>
                        {
                            self.out.not_claims.push(NotClaim {
                                line: stmt.line,
                                span: e.span,
                                reason: format!(
                                    "an expression without `=`; it cannot be evaluated: {}",
                                    err.message
                                ),
                            });
                        }
                        Err(err) => self.book_error(stmt, e.span, &err),
                    }
                }
                self.out.expressions += 1;
                Ok(())
            }
            StmtKind::Unreadable(err) => {
                self.book_error(stmt, stmt.span, err);
                Ok(())
            }
        }
    }

    /// Binds `names` to `v` (taking a vector or quaternion apart when there are several).
    fn bind(
        &mut self,
        names: &[Name],
        v: Arc<Value<T>>,
        stmt: &Stmt,
        span: Span,
    ) -> Result<(), LangError> {
        if names.len() == 1 {
            // the name and its entry share the value
            self.env
                .insert(self.key(&names[0]).into_owned(), Arc::clone(&v));
            self.out.entries.push(Entry {
                name: Some(names[0].clone()),
                value: v,
                line: stmt.line,
                span: stmt.span,
                angles: Vec::new(),
            });
            return Ok(());
        }
        let parts: Vec<Value<T>> = match v.shared() {
            Some(
                Shared::Vector(_)
                | Shared::Quaternion(_)
                | Shared::DualQuaternion(_)
                | Shared::Dual(_),
            ) => v
                .coefficients()
                .into_iter()
                .map(|c| Value::scalar(c.clone()))
                .collect(),
            _ => Vec::new(),
        };
        if parts.len() != names.len() {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!(
                    "cannot take {} apart into {} names (it has {} components)",
                    v.kind_words(),
                    names.len(),
                    v.coefficients().len()
                ),
            ));
        }
        for (n, p) in names.iter().zip(parts) {
            let p = match p {
                Value::Trace(Shared::Scalar(x), _) => {
                    let r = x.exact_rational();
                    Value::scalar_with(x, r)
                }
                other => other,
            };
            if let Some(d) = self.derivation.as_mut() {
                if let Some(tv) = p.to_trace() {
                    d.given(n.label(), tv);
                }
            }
            let p = Arc::new(p);
            self.env.insert(self.key(n).into_owned(), Arc::clone(&p));
            self.out.entries.push(Entry {
                name: Some(n.clone()),
                value: p,
                line: stmt.line,
                span: stmt.span,
                angles: Vec::new(),
            });
        }
        Ok(())
    }

    /// Whether `name` has a value: bound itself, or an accent over a bound quaternion-like
    /// value.
    fn is_bound(&self, name: &Name) -> bool {
        if self.env.contains_key(&*self.key(name)) {
            return true;
        }
        name.accent.is_some()
            && self
                .env
                .get(&*self.key(&name.unaccented()))
                .is_some_and(|v| v.is_algebra())
    }

    /// The name as the environment holds it: without its decoration unless decorated names
    /// are distinct.
    fn key<'n>(&self, name: &'n Name) -> std::borrow::Cow<'n, Name> {
        if name.is_decorated() && !self.distinct {
            std::borrow::Cow::Owned(name.clone().with_decoration(None))
        } else {
            std::borrow::Cow::Borrowed(name)
        }
    }

    /// The names in `e` nobody bound, each once, with where they are.
    fn unbound(&self, e: &Expr) -> Vec<(Name, Span)> {
        let mut out: Vec<(Name, Span)> = Vec::new();
        let mut stack = vec![e];
        while let Some(e) = stack.pop() {
            match &e.kind {
                ExprKind::Name(n) => {
                    if !self.is_bound(n) && !out.iter().any(|(m, _)| m == n) {
                        out.push((n.clone(), e.span));
                    }
                }
                ExprKind::Apply { name, .. } => {
                    if !self.is_callable(name) && !out.iter().any(|(m, _)| m == &**name) {
                        out.push(((**name).clone(), e.span));
                    }
                    stack.extend(e.children());
                }
                ExprKind::Ambiguous(readings) => {
                    // evaluated when one reading can be: the fewest names nobody bound
                    let fewest = readings
                        .iter()
                        .map(|r| self.unbound(&r.expr))
                        .min_by_key(Vec::len)
                        .unwrap_or_default();
                    for (n, s) in fewest {
                        if !out.iter().any(|(m, _)| *m == n) {
                            out.push((n, s));
                        }
                    }
                }
                _ => stack.extend(e.children()),
            }
        }
        out.sort_by_key(|(_, s)| s.start);
        out
    }

    /// An error unless every name in `e` is bound (plain statements).
    fn require_bound(&self, e: &Expr) -> Result<(), LangError> {
        let Some((name, span)) = self.unbound(e).into_iter().next() else {
            return Ok(());
        };
        let bound: Vec<String> = self.env.keys().map(Name::plain).collect();
        let mut err = LangError::new(ErrorKind::Name, span, format!("`{name}` is not bound"))
            .with_expected(
                "a name bound by `let` or a definition, a constant (i, j, k, e, pi, deg) or a \
                 number",
            );
        let candidates = bound
            .iter()
            .map(String::as_str)
            .chain(["i", "j", "k", "e", "eps", "pi", "deg"]);
        let plain = name.plain();
        // `deg30`: the unit written before its number
        let degrees_first = plain
            .strip_prefix("deg")
            .filter(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
        if let Some(n) = degrees_first {
            err = err.with_suggestion(format!(
                "for {n} degrees write {n}deg (or {n}°): the unit follows its number"
            ));
        } else if let Some(s) = suggest(&plain, candidates) {
            err = err.with_suggestion(format!("did you mean `{s}`?"));
        } else if name.accent.is_some() && self.env.contains_key(&*self.key(&name.unaccented())) {
            err = err.with_suggestion(format!(
                "`{}` is {}, which has no conjugate; bind `{name}` with `let`",
                name.unaccented(),
                self.env
                    .get(&*self.key(&name.unaccented()))
                    .map_or("a value", |v| v.kind_words())
            ));
        } else {
            err = err.with_suggestion(format!("bind it first: `let {} = …`", name.plain()));
        }
        Err(err)
    }

    /// Adds the angles the value of `name` (or of the name without its accent) came from to
    /// the statement's.
    fn note_name_angles(&self, name: &Name) {
        for n in [name.clone(), name.unaccented()] {
            if let Some(angles) = self.name_angles.get(&n) {
                let mut mine = self.stmt_angles.borrow_mut();
                for &a in angles {
                    add_angle(&mut mine, a);
                    crate::formula::note_angle(a.0, a.1);
                }
            }
        }
    }

    /// The value of `name`, to compute with (a copy of the bound value, which the computation
    /// may consume; [`shared_name`](Self::shared_name) shares it instead).
    fn lookup(&self, name: &Name, span: Span) -> Result<Value<T>, LangError> {
        self.note_name_angles(name);
        if let Some(v) = self.env.get(&*self.key(name)) {
            return Ok((**v).clone());
        }
        if let (Some(accent), Some(v)) = (name.accent, self.env.get(&*self.key(&name.unaccented())))
        {
            let kind = self.notation.conjugate(mark_of(accent));
            if let Some(c) = v.conjugate(conjugate(kind)) {
                return Ok(c);
            }
        }
        self.require_bound(&Expr::new(ExprKind::Name(name.clone()), span))?;
        Err(LangError::new(
            ErrorKind::Name,
            span,
            format!("`{name}` is not bound"),
        ))
    }

    /// The bound value itself when `e` is a bound name alone (`q` in `let c = q`, `print q`):
    /// shared, not copied.
    fn shared_name(&self, e: &Expr) -> Option<Arc<Value<T>>> {
        let ExprKind::Name(name) = &e.kind else {
            return None;
        };
        let v = Arc::clone(self.env.get(&*self.key(name))?);
        self.note_name_angles(name);
        Some(v)
    }

    /// Evaluates a `let` or definition right-hand side, recording its step when tracing under
    /// `label`. A bound name alone is its value, shared (nothing is copied); anything else is a
    /// new value.
    fn top(&mut self, e: &Expr, label: Option<Label>) -> Result<Arc<Value<T>>, LangError> {
        if let Some(v) = self.shared_name(e) {
            if let (Some(label), true) = (label, self.derivation.is_some()) {
                if let Some(tv) = self.step_value(&v) {
                    // `c = q = …`: a name's rule is never its value's text, so the value is not
                    // rendered to find out (as `evaluated_step` does)
                    let step = Step::shared(label, Operation::Evaluated, tv);
                    if let Some(d) = self.derivation.as_mut() {
                        d.push(step.with_rule(expr_formula(e)));
                    }
                }
            }
            return Ok(v);
        }
        let before = self.derivation.as_ref().map_or(0, Derivation::len);
        let v = Arc::new(self.top_new(e, label)?);
        // the step just recorded for the value holds it: later steps of names bound to it
        // share that step's value
        if let (Some(d), Value::Trace(inner, _)) = (&self.derivation, &*v) {
            if let Some(step) = d.steps().last().filter(|_| d.len() > before) {
                if *step.value == *inner {
                    let shared = (Arc::clone(&v), Arc::clone(&step.value));
                    self.step_values.insert(Arc::as_ptr(&v), shared);
                }
            }
        }
        Ok(v)
    }

    /// The derivation's value for the bound value `v`: the one a step already holds, or a new
    /// one that later steps will share.
    fn step_value(&mut self, v: &Arc<Value<T>>) -> Option<Arc<Shared<T>>> {
        if let Some((_, t)) = self.step_values.get(&Arc::as_ptr(v)) {
            return Some(Arc::clone(t));
        }
        let t = Arc::new(v.to_trace()?);
        self.step_values
            .insert(Arc::as_ptr(v), (Arc::clone(v), Arc::clone(&t)));
        Some(t)
    }

    /// [`top`](Self::top) for an expression that is not a bound name alone.
    fn top_new(&mut self, e: &Expr, label: Option<Label>) -> Result<Value<T>, LangError> {
        let (Some(label), true) = (label, self.derivation.is_some()) else {
            return self.eval(e, 0);
        };
        if let ExprKind::Call {
            name,
            name_span,
            args,
        } = &e.kind
        {
            if let Some(b) = builtins::find(name) {
                if b.traced() {
                    let values = args
                        .iter()
                        .map(|a| self.eval(a, 1))
                        .collect::<Result<Vec<_>, _>>()?;
                    let labels: Vec<Result<Label, Formula>> = args
                        .iter()
                        .map(|a| match &a.kind {
                            ExprKind::Name(n) => Ok(n.label()),
                            _ => Err(expr_formula(a)),
                        })
                        .collect();
                    let taken: Vec<String> = self.env.keys().map(|n| n.label().id()).collect();
                    let naming = builtins::Naming {
                        inputs: &labels,
                        out: label,
                        taken: &taken,
                    };
                    self.note_angles(&values, b.uses_half_angles());
                    let d = self.derivation.as_mut();
                    let spans = (*name_span, e.span);
                    return builtins::call_traced(b, spans, &values, naming, self.limits, d);
                }
            }
        }
        let v = self.eval(e, 0)?;
        if let (Some(d), Some(tv)) = (self.derivation.as_mut(), v.to_trace()) {
            d.push(evaluated_step(label, expr_formula(e), tv));
        }
        Ok(v)
    }
}

#[cfg(test)]
mod sharing_tests {
    use super::*;
    use crate::Real;
    use crate::language::parse_file;

    fn run(src: &str, trace: bool) -> Evaluation<Real> {
        let program = parse_file(src, &LanguageLimits::default()).expect("a program");
        let options = EvalOptions {
            trace,
            ..EvalOptions::default()
        };
        evaluate::<Real>(src, &program, &options).expect("it runs")
    }

    #[test]
    fn a_binding_shares_the_value_it_names() {
        let out = run(
            "let q = rotation((1, 2, 3), pi/3)\nlet c = q\nlet d = c\nprint d\nlet e = q*1\n",
            false,
        );
        let [q, c, d, p, e] = &out.entries[..] else {
            panic!("five entries: {:?}", out.entries.len());
        };
        for other in [c, d, p] {
            assert!(Arc::ptr_eq(&q.value, &other.value));
        }
        // the entries are all that hold it once the run is over: nothing was copied
        assert_eq!(Arc::strong_count(&q.value), 4);
        // a computed value is a value of its own, equal but not the same
        assert!(!Arc::ptr_eq(&q.value, &e.value));
        assert_eq!(q.value, e.value);
        assert_eq!(Arc::strong_count(&e.value), 1);
    }

    #[test]
    fn a_shared_binding_keeps_its_angles_and_its_step() {
        let out = run("let q = rotation((0, 0, 1), pi/3)\nlet c = q\n", true);
        assert_eq!(out.entries[1].angles, out.entries[0].angles);
        assert!(!out.entries[1].angles.is_empty());
        let step = out.derivation.find("c").expect("c's step");
        assert_eq!(step.operation, Operation::Evaluated);
        assert_eq!(
            step.rule.as_ref().map(crate::render::plain).as_deref(),
            Some("q")
        );
        assert_eq!(Some(&*step.value), out.entries[1].value.to_trace().as_ref());
    }

    #[test]
    fn the_steps_of_names_for_one_value_share_it() {
        let out = run(
            "let q = rotation((1, 2, 3), pi/3)*(1 + sqrt(2))\nlet c = q\nlet d = c\n",
            true,
        );
        let steps = out.derivation.steps();
        let [.., q, c, d] = steps else {
            panic!("at least three steps: {}", steps.len());
        };
        assert_eq!(q.label.id(), "q");
        assert!(Arc::ptr_eq(&q.value, &c.value));
        assert!(Arc::ptr_eq(&q.value, &d.value));
        assert_eq!(
            d.rule.as_ref().map(crate::render::plain).as_deref(),
            Some("c")
        );
    }

    #[test]
    fn a_name_taken_apart_and_a_conjugate_are_values_of_their_own() {
        let out = run("let v = (1, 2, 3)\nlet (x, y, z) = v\nlet q = i\n", false);
        assert_eq!(out.entries.len(), 5);
        assert_eq!(
            out.entries[2].value.as_rational(),
            Some(&crate::rational(2, 1))
        );
        let conj = run("let q = 1 + i\nlet c = conj1(q)\n", false);
        assert!(!Arc::ptr_eq(&conj.entries[0].value, &conj.entries[1].value));
    }
}

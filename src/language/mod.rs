//! The language layer: an exact expression language in two syntaxes (a plain one and the
//! LaTeX that books print), its evaluator, and exact verification of derivations.
//!
//! - [`parse_file`] reads a file into a [`Program`] (its syntax tree is the crate's own): plain
//!   statements (`let`, `claim`, `print`, `accent`) and book lines (LaTeX in `$…$`, `$$…$$`,
//!   `\[…\]`, or bare lines).
//! - [`evaluate`] runs a program over any scalar (exactly over [`Real`](crate::Real), or in
//!   `f64` to cross-check), recording a derivation when asked, and checks every claim.
//! - [`verify`], [`run`] and [`eval`] do all of it for a [`Document`] under [`Options`] (the
//!   field limits scoped to the call) and return a [`Report`] that writes itself as `exactdq`
//!   prints it.
//! - Errors are [`LangError`]s with a span, rendered with the line and a caret.

mod ast;
mod builtins;
mod document;
mod error;
mod eval;
mod latex;
mod limits;
mod names;
mod notation;
mod plain;
mod report;
mod rule;
mod show;
mod source;
mod span;
#[cfg(test)]
mod tests;
mod value;

pub(crate) use ast::Expr;
pub use ast::{ConjugateKind, Mark, Program};
pub use document::{
    Document, EXPRESSION, Options, Outcome, Report, compare, eval, eval_with, run, verify,
};
pub use error::{AmbiguousReading, ErrorKind, LangError, Origin};
pub use eval::{
    ClaimResult, Difference, Entry, EvalOptions, Evaluation, NotClaim, Verdict, evaluate,
    evaluate_with,
};
pub use limits::{LanguageLimit, LanguageLimits};
pub use names::Name;
pub use notation::{Decorated, Notation, Power, Setting, TupleOrder, VectorProduct, Words};
pub use report::{Format, visible};
pub use source::parse_file;
pub use span::Span;
pub use value::{LangScalar, Value};

/// The names of the built-in functions, aliases last (`sqrt`, `cos`, …, `rotation`, …).
#[must_use]
pub fn function_names() -> Vec<&'static str> {
    builtins::names().collect()
}

/// One plain-syntax expression (what `exactdq eval` reads), e.g. `rotation((1, 1, 1), 2*pi/3)`.
///
/// # Errors
/// A [`LangError`] with the span of the first problem.
pub(crate) fn parse_expression(source: &str, limits: &LanguageLimits) -> Result<Expr, LangError> {
    limits
        .check_input(source)
        .and_then(|()| plain::parse_expression(source, Span::new(0, source.len()), limits))
        .map_err(|e| e.with_text(source))
}

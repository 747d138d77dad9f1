//! The LaTeX reader. (Being written.)

use super::ast::Stmt;
use super::error::LangError;
use super::limits::LanguageLimits;
use super::span::Span;

/// The book lines in the math segment `source[span]` starting on `line`.
pub(crate) fn parse_math(
    _source: &str,
    span: Span,
    _line: usize,
    _limits: &LanguageLimits,
) -> Result<Vec<Stmt>, LangError> {
    Err(LangError::syntax(
        span,
        "the LaTeX reader is not built yet",
        "nothing",
    ))
}

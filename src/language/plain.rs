//! The plain syntax: lexer and parser. (Being written.)

use super::ast::{Expr, Stmt};
use super::error::LangError;
use super::limits::LanguageLimits;
use super::span::Span;

/// One plain expression in `source[span]`.
pub(crate) fn parse_expression(
    _source: &str,
    span: Span,
    _limits: &LanguageLimits,
) -> Result<Expr, LangError> {
    Err(LangError::syntax(
        span,
        "the plain reader is not built yet",
        "nothing",
    ))
}

/// One plain statement line in `source[span]` starting on `line`.
pub(crate) fn parse_statement(
    _source: &str,
    span: Span,
    _line: usize,
    _limits: &LanguageLimits,
) -> Result<Stmt, LangError> {
    Err(LangError::syntax(
        span,
        "the plain reader is not built yet",
        "nothing",
    ))
}

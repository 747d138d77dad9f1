//! A file: plain statements and book lines. (Being written.)

use super::ast::Program;
use super::error::LangError;
use super::limits::LanguageLimits;

/// Reads a whole file.
///
/// # Errors
/// The first [`LangError`].
pub fn parse_file(source: &str, limits: &LanguageLimits) -> Result<Program, LangError> {
    limits.check_input(source)?;
    let _ = (super::plain::parse_statement, super::latex::parse_math);
    Ok(Program::default())
}

//! Limits on the input, so that no input hangs or crashes the tool.

use super::error::{ErrorKind, LangError};
use super::span::Span;

/// Bounds on what the readers and the evaluator accept; past one, a
/// [`ErrorKind::Limit`] error names the limit and its value. The field limits (degree,
/// coefficient size) are [`Limits`](crate::Limits).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LanguageLimits {
    /// The largest input, in bytes (default 1 MiB).
    pub max_input_bytes: usize,
    /// The deepest nesting of brackets, calls, powers and unary minus (default 200).
    pub max_depth: usize,
    /// The most digits in one number literal (default 2000).
    pub max_digits: usize,
    /// The largest absolute value of an integer exponent (default 1000).
    pub max_exponent: u32,
    /// The most statements and book lines in one file (default 10000).
    pub max_statements: usize,
}

impl Default for LanguageLimits {
    fn default() -> Self {
        LanguageLimits {
            max_input_bytes: 1 << 20,
            max_depth: 200,
            max_digits: 2000,
            max_exponent: 1000,
            max_statements: 10_000,
        }
    }
}

impl LanguageLimits {
    /// An error unless `source` is within [`max_input_bytes`](Self::max_input_bytes).
    ///
    /// # Errors
    /// A [`ErrorKind::Limit`] error at the first byte past the limit.
    pub fn check_input(&self, source: &str) -> Result<(), LangError> {
        if source.len() > self.max_input_bytes {
            return Err(LangError::new(
                ErrorKind::Limit,
                Span::new(self.max_input_bytes, self.max_input_bytes),
                format!(
                    "the input has {} bytes, past the limit LanguageLimits::max_input_bytes = {}",
                    source.len(),
                    self.max_input_bytes
                ),
            )
            .with_suggestion("split the input into smaller files"));
        }
        Ok(())
    }

    /// An error at `span` when `depth` is past [`max_depth`](Self::max_depth).
    ///
    /// # Errors
    /// A [`ErrorKind::Limit`] error.
    pub fn check_depth(&self, depth: usize, span: Span) -> Result<(), LangError> {
        if depth > self.max_depth {
            return Err(LangError::new(
                ErrorKind::Limit,
                span,
                format!(
                    "brackets, calls and powers nest {depth} deep here, past the limit \
                     LanguageLimits::max_depth = {}",
                    self.max_depth
                ),
            )
            .with_suggestion("bind inner parts to names with `let` and use the names"));
        }
        Ok(())
    }
}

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

/// Which limit an [`ErrorKind::Limit`] error passed, its setting and what was needed: one of
/// the [`LanguageLimits`], the evaluation's time limit, or a field limit
/// ([`Limit`](crate::Limit)) a value passed. [`LangError::which_limit`] gives it.
///
/// # Examples
/// ```
/// use exactdq::language::{LanguageLimit, LanguageLimits, Options, eval};
/// let language_limits = LanguageLimits { max_digits: 3, ..LanguageLimits::default() };
/// let e = eval("12345", &Options { language_limits, ..Options::default() }).unwrap_err();
/// assert_eq!(e.which_limit(), Some(LanguageLimit::Digits { needed: 5, max: 3 }));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum LanguageLimit {
    /// [`LanguageLimits::max_input_bytes`]: the input has `needed` bytes.
    InputBytes {
        /// The input's length in bytes.
        needed: usize,
        /// The setting in force.
        max: usize,
    },
    /// [`LanguageLimits::max_depth`]: brackets, calls and powers nest `needed` deep.
    Depth {
        /// How deep the input nests.
        needed: usize,
        /// The setting in force.
        max: usize,
    },
    /// [`LanguageLimits::max_digits`]: a number literal has `needed` digits.
    Digits {
        /// The literal's digits.
        needed: usize,
        /// The setting in force.
        max: usize,
    },
    /// [`LanguageLimits::max_exponent`]: an integer exponent of absolute value `needed`
    /// (`None` when it does not fit in 64 bits).
    Exponent {
        /// The exponent's absolute value, when it fits in a `u64`.
        needed: Option<u64>,
        /// The setting in force.
        max: u32,
    },
    /// [`LanguageLimits::max_statements`]: the file has at least `needed` statements (the
    /// reader stops at the first past the limit).
    Statements {
        /// The statements read, the first one past the limit included.
        needed: usize,
        /// The setting in force.
        max: usize,
    },
    /// [`Budget::time`](crate::Budget::time) ([`Options::budget`](super::Options::budget)):
    /// the run took longer than `max`.
    Time {
        /// The setting in force.
        max: std::time::Duration,
    },
    /// [`Budget::memory`](crate::Budget::memory): the run's memory grew by `used` bytes, past
    /// `max`.
    Memory {
        /// The growth seen, in bytes.
        used: u64,
        /// The setting in force, in bytes.
        max: u64,
    },
    /// [`Budget::cancel`](crate::Budget::cancel) was tripped: the run was stopped from
    /// outside.
    Cancelled,
    /// A value passed a field limit ([`Limits`](crate::Limits)) or a fixed bound of the
    /// library: the [`Limit`](crate::Limit) of the error behind this one.
    Field(crate::Limit),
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
            .with_limit(LanguageLimit::InputBytes {
                needed: source.len(),
                max: self.max_input_bytes,
            })
            .with_suggestion("split the input into smaller files"));
        }
        Ok(())
    }

    /// An error at `span` when `depth` is past [`max_depth`](Self::max_depth).
    ///
    /// # Errors
    /// A [`ErrorKind::Limit`] error.
    #[inline]
    pub fn check_depth(&self, depth: usize, span: Span) -> Result<(), LangError> {
        if depth > self.max_depth {
            return Err(self.too_deep(depth, span));
        }
        Ok(())
    }

    /// The error of nesting `depth` deep at `span` (built out of line: the check is hot, the
    /// error rare).
    #[cold]
    #[inline(never)]
    fn too_deep(&self, depth: usize, span: Span) -> LangError {
        LangError::new(
            ErrorKind::Limit,
            span,
            format!(
                "brackets, calls and powers nest {depth} deep here, past the limit \
                 LanguageLimits::max_depth = {}",
                self.max_depth
            ),
        )
        .with_limit(LanguageLimit::Depth {
            needed: depth,
            max: self.max_depth,
        })
        .with_suggestion("bind inner parts to names with `let` and use the names")
    }
}

//! Errors of the language: what was wrong, where (a [`Span`]), what was expected and, where
//! possible, a suggestion; rendered with the source line and a caret under the span.

use std::fmt;

use super::span::{Span, snippet};

/// What kind of input error a [`LangError`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The text could not be read: an unexpected character or token, an unclosed bracket.
    Syntax,
    /// A name that is not bound, or a function that does not exist.
    Name,
    /// A value of the wrong kind for an operation (a vector times a quaternion).
    Type,
    /// The mathematics failed: a zero axis, a division by zero, a square root not taken.
    Math,
    /// An input past one of the [`LanguageLimits`](super::LanguageLimits), or a value past the
    /// field limits.
    Limit,
}

impl ErrorKind {
    /// A short lowercase name: `syntax error`, `unknown name`, …
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            ErrorKind::Syntax => "syntax error",
            ErrorKind::Name => "unknown name",
            ErrorKind::Type => "type error",
            ErrorKind::Math => "math error",
            ErrorKind::Limit => "limit exceeded",
        }
    }
}

/// An input error with its place in the source.
///
/// # Examples
/// ```
/// use exactdq::language::{ErrorKind, LangError, Span};
/// let src = "let a = rotatoin((1, 0, 0), pi)";
/// let e = LangError::new(ErrorKind::Name, Span::new(8, 16), "no function `rotatoin`")
///     .with_suggestion("did you mean `rotation`?");
/// let shown = e.render("in.dq", src);
/// assert!(shown.starts_with("unknown name: no function `rotatoin`\n --> in.dq:1:9"));
/// assert!(shown.contains("        ^^^^^^^^\n"));
/// assert!(shown.ends_with("= help: did you mean `rotation`?"));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct LangError {
    /// The kind of error.
    pub kind: ErrorKind,
    /// The offending text.
    pub span: Span,
    /// What was wrong, in a sentence without a trailing period.
    pub message: String,
    /// What was expected there, when the reader knows (`an expression`, `)`).
    pub expected: Option<String>,
    /// How to fix it (`did you mean `rotation`?`).
    pub suggestion: Option<String>,
    /// The library error behind a [`ErrorKind::Math`] or [`ErrorKind::Limit`] error.
    pub source: Option<Box<crate::Error>>,
}

impl LangError {
    /// An error of `kind` at `span` saying `message`.
    #[must_use]
    pub fn new(kind: ErrorKind, span: Span, message: impl Into<String>) -> Self {
        LangError {
            kind,
            span,
            message: message.into(),
            expected: None,
            suggestion: None,
            source: None,
        }
    }

    /// A syntax error at `span`: `message`, and what was `expected` there.
    #[must_use]
    pub fn syntax(span: Span, message: impl Into<String>, expected: impl Into<String>) -> Self {
        LangError::new(ErrorKind::Syntax, span, message).with_expected(expected)
    }

    /// The library error `e` raised while evaluating the text at `span`: a
    /// [`ErrorKind::Limit`] error for [`Error::LimitExceeded`](crate::Error::LimitExceeded),
    /// a [`ErrorKind::Math`] error otherwise.
    #[must_use]
    pub fn from_math(span: Span, e: crate::Error) -> Self {
        let kind = if is_limit(&e) {
            ErrorKind::Limit
        } else {
            ErrorKind::Math
        };
        let mut err = LangError::new(kind, span, e.to_string());
        err.source = Some(Box::new(e));
        err
    }

    /// The same error, saying what was expected.
    #[must_use]
    pub fn with_expected(mut self, expected: impl Into<String>) -> Self {
        self.expected = Some(expected.into());
        self
    }

    /// The same error, with a suggestion.
    #[must_use]
    pub fn with_suggestion(mut self, suggestion: impl Into<String>) -> Self {
        self.suggestion = Some(suggestion.into());
        self
    }

    /// The error as a user sees it: the message, the source line with carets under the span,
    /// what was expected and the suggestion.
    #[must_use]
    pub fn render(&self, file: &str, source: &str) -> String {
        let mut out = format!("{}: {}\n", self.kind.title(), self.message);
        out.push_str(&snippet(file, source, self.span));
        // the notes' `=` stands under the gutter's `|`, however wide the line number
        let (line, _) = super::span::line_col(source, self.span.start);
        let pad = " ".repeat(line.to_string().len() + 1);
        if let Some(e) = &self.expected {
            out.push_str(&format!("\n{pad}= expected {e}"));
        }
        if let Some(s) = &self.suggestion {
            out.push_str(&format!("\n{pad}= help: {s}"));
        }
        out
    }
}

fn is_limit(e: &crate::Error) -> bool {
    match e {
        crate::Error::LimitExceeded { .. } => true,
        crate::Error::Context { error, .. } => is_limit(error),
        _ => false,
    }
}

impl fmt::Display for LangError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.kind.title(), self.message)?;
        if let Some(e) = &self.expected {
            write!(f, " (expected {e})")?;
        }
        if let Some(s) = &self.suggestion {
            write!(f, "; {s}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LangError {}

/// The closest of `candidates` to `word` (by edit distance, transpositions counting one),
/// when it is close enough to be a likely typo: `rotatoin` → `rotation`.
///
/// # Examples
/// ```
/// use exactdq::language::suggest;
/// assert_eq!(suggest("rotatoin", ["rotation", "translation"]), Some("rotation".into()));
/// assert_eq!(suggest("sqtr", ["sqrt", "sin"]), Some("sqrt".into()));
/// assert_eq!(suggest("zzzzzz", ["sqrt", "sin"]), None);
/// ```
#[must_use]
pub fn suggest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let w: Vec<char> = word.chars().collect();
    let budget = match w.len() {
        0..=2 => 1,
        3..=5 => 2,
        _ => 3,
    };
    candidates
        .into_iter()
        .filter(|c| *c != word)
        .map(|c| (distance(&w, &c.chars().collect::<Vec<_>>()), c))
        .filter(|&(d, _)| d <= budget)
        .min_by_key(|&(d, c)| (d, c.len()))
        .map(|(_, c)| c.to_string())
}

/// The optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
fn distance(a: &[char], b: &[char]) -> usize {
    if a.len().abs_diff(b.len()) > 4 || a.len() > 64 || b.len() > 64 {
        return usize::MAX;
    }
    let (n, m) = (a.len(), b.len());
    let mut d = vec![vec![0usize; m + 1]; n + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=n {
        for j in 1..=m {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[n][m]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        let d = |a: &str, b: &str| {
            distance(
                &a.chars().collect::<Vec<_>>(),
                &b.chars().collect::<Vec<_>>(),
            )
        };
        assert_eq!(d("rotatoin", "rotation"), 1);
        assert_eq!(d("", "abc"), 3);
        assert_eq!(d("conj4", "conj3"), 1);
    }

    #[test]
    fn a_limit_error_is_a_limit_error_inside_a_context() {
        let inner = crate::Error::LimitExceeded {
            value: "x".into(),
            field: "ℚ".into(),
            limit: crate::error::Limit::Degree {
                needed: Some(256),
                max: 128,
            },
            needed: "degree 256".into(),
        };
        let e = crate::Error::Context {
            context: "rotation".into(),
            error: Box::new(inner),
        };
        assert_eq!(
            LangError::from_math(Span::new(0, 1), e).kind,
            ErrorKind::Limit
        );
    }
}

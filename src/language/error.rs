//! Errors of the language: what was wrong, where (a [`Span`]), what was expected and, where
//! possible, a suggestion; rendered with the source line and a caret under the span.
//!
//! An error carries the text its span points into (and the name of its document, when known)
//! once the reader that made it has handed it back, or a caller has given it the text
//! ([`LangError::with_text`]), so that it can show itself.

use std::fmt;
use std::sync::Arc;

use super::limits::LanguageLimit;
use super::span::{Span, snippet, snippet_unnamed};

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
    /// The text reads two (or more) ways that give different values and no `notation` (or
    /// `let`) line says which is meant: the error's [`readings`](LangError::readings) lists
    /// them.
    Ambiguous,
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
            ErrorKind::Ambiguous => "ambiguous",
        }
    }
}

/// An input error with its place in the source.
///
/// Like a regular expression's syntax error, it owns the text it points into
/// ([`text`](Self::text), set by [`parse_file`](super::parse_file) and
/// [`eval`](super::eval), or with [`with_text`](Self::with_text))
/// and, where known, the name of its document ([`document`](Self::document),
/// [`with_document`](Self::with_document)); its `Display` then is [`render`](Self::render)'s,
/// with the line and the caret. Without the text it is [`summary`](Self::summary), one line.
/// A math or limit error keeps the library [`Error`](crate::Error) behind it as its
/// [`source`](std::error::Error::source); [`which_limit`](Self::which_limit) says which limit
/// a limit error passed.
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
/// // with its text and name, the error shows itself alike
/// assert_eq!(e.clone().with_text(src).with_document("in.dq").to_string(), shown);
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
    /// What only some errors have, boxed so that an error stays small: the language limit a
    /// [`ErrorKind::Limit`] error of the language's own passed
    /// ([`which_limit`](Self::which_limit)) and the readings of an [`ErrorKind::Ambiguous`]
    /// error ([`readings`](Self::readings)).
    pub(crate) detail: Option<Box<Detail>>,
    /// The text the span points into and its document's name, when the error has them (shared
    /// by the errors of one text).
    pub origin: Option<Arc<Origin>>,
}

/// The rarer parts of a [`LangError`].
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Detail {
    /// The language limit passed.
    limit: Option<LanguageLimit>,
    /// The readings of an ambiguous text.
    readings: Vec<AmbiguousReading>,
}

/// One reading of an ambiguous text, as a verdict shows it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AmbiguousReading {
    /// What it means, in words (`the name ij`, `the dot product of the vectors`).
    pub meaning: String,
    /// The `notation` (or `let`) line that picks it (`notation \cdot = dot`).
    pub notation: String,
    /// Its value in plain syntax (for a reading of a whole claim, the claim's verdict under
    /// it: `holds`, `fails: 1 ≠ 2`), or why it could not be evaluated.
    pub value: Result<String, String>,
}

impl AmbiguousReading {
    /// The reading `meaning`, picked by the line `notation`, with its `value` (plain syntax)
    /// or why it has none.
    #[must_use]
    pub fn new(
        meaning: impl Into<String>,
        notation: impl Into<String>,
        value: Result<String, String>,
    ) -> Self {
        AmbiguousReading {
            meaning: meaning.into(),
            notation: notation.into(),
            value,
        }
    }

    /// The reading on one line: `the product i·j: k (pick it: i*j, or the math in $…$)`.
    #[must_use]
    pub fn summary(&self) -> String {
        let value = match &self.value {
            Ok(v) => v.clone(),
            Err(why) => format!("cannot be evaluated, {why}"),
        };
        format!("{}: {value} (pick it: {})", self.meaning, self.notation)
    }
}

/// The error of the text at `span` that reads as each of `readings`, with different values:
/// an [`ErrorKind::Ambiguous`] error whose message lists them.
#[must_use]
pub(crate) fn ambiguous(span: Span, readings: Vec<AmbiguousReading>) -> LangError {
    let listed: Vec<String> = readings.iter().map(AmbiguousReading::summary).collect();
    let mut e = LangError::new(
        ErrorKind::Ambiguous,
        span,
        format!(
            "this reads {} ways: {}",
            readings.len(),
            listed.join("; or ")
        ),
    )
    .with_suggestion("say which is meant with the line that picks it, before this line");
    e.detail.get_or_insert_with(Box::default).readings = readings;
    e
}

/// The text a [`LangError`]'s span points into, and the name of its document when known.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Origin {
    /// The document's name (`paper.tex`, `-`), when known.
    pub document: Option<String>,
    /// The whole text, when known.
    pub text: Option<Arc<str>>,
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
            detail: None,
            origin: None,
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

    /// The same error, saying which language limit it passed.
    #[must_use]
    pub fn with_limit(mut self, limit: LanguageLimit) -> Self {
        self.detail.get_or_insert_with(Box::default).limit = Some(limit);
        self
    }

    /// The same error, owning the text its span points into (keeping its document's name).
    #[must_use]
    pub fn with_text(mut self, text: impl Into<Arc<str>>) -> Self {
        let document = self.origin.take().and_then(|o| o.document.clone());
        self.origin = Some(Arc::new(Origin {
            document,
            text: Some(text.into()),
        }));
        self
    }

    /// The same error, naming the document its text is (keeping its text).
    #[must_use]
    pub fn with_document(mut self, name: impl Into<String>) -> Self {
        let text = self.origin.take().and_then(|o| o.text.clone());
        self.origin = Some(Arc::new(Origin {
            document: Some(name.into()),
            text,
        }));
        self
    }

    /// The readings of an [`ErrorKind::Ambiguous`] error, each with its value (or why it has
    /// none) and the line that picks it; empty for any other error.
    #[must_use]
    pub fn readings(&self) -> &[AmbiguousReading] {
        self.detail
            .as_deref()
            .map_or(&[], |d| d.readings.as_slice())
    }

    /// The text the span points into, when the error has it.
    #[must_use]
    pub fn text(&self) -> Option<&str> {
        self.origin.as_deref().and_then(|o| o.text.as_deref())
    }

    /// The name of the document the error is in, when known.
    #[must_use]
    pub fn document(&self) -> Option<&str> {
        self.origin.as_deref().and_then(|o| o.document.as_deref())
    }

    /// Which limit this error passed, with its setting and what was needed: the language's
    /// own, or the field limit of the library error behind it (looking through its context).
    /// `None` for an error that passed no limit, and for the fixed bounds on angles (a
    /// numerator or denominator past 64 bits).
    ///
    /// # Examples
    /// ```
    /// use exactdq::language::{evaluate, parse_file, EvalOptions, LanguageLimit, LanguageLimits};
    /// use exactdq::{Limit, Limits, Real};
    /// let src = "print sqrt(2) + sqrt(3)";
    /// let program = parse_file(src, &LanguageLimits::default())?;
    /// let tight = Limits { max_degree: 2, ..Limits::current() };
    /// let e = Limits::with(tight, || evaluate::<Real>(src, &program, &EvalOptions::default()))
    ///     .unwrap_err();
    /// assert_eq!(
    ///     e.which_limit(),
    ///     Some(LanguageLimit::Field(Limit::Degree { needed: Some(4), max: 2 }))
    /// );
    /// # Ok::<(), exactdq::language::LangError>(())
    /// ```
    #[must_use]
    pub fn which_limit(&self) -> Option<LanguageLimit> {
        if let Some(limit) = self.detail.as_deref().and_then(|d| d.limit) {
            return Some(limit);
        }
        match self.source.as_deref().map(crate::Error::root) {
            Some(crate::Error::LimitExceeded { limit, .. }) => Some(LanguageLimit::Field(*limit)),
            Some(crate::Error::BudgetExceeded { exceeded, .. }) => Some(match *exceeded {
                crate::budget::Exceeded::Time { max } => LanguageLimit::Time { max },
                crate::budget::Exceeded::Memory { used, max } => {
                    LanguageLimit::Memory { used, max }
                }
                _ => LanguageLimit::Cancelled,
            }),
            _ => None,
        }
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
        self.render_in(Some(file), source)
    }

    /// The error on one line, without its place: `kind: message (expected …); suggestion`
    /// (what acts made visible, as in [`render`](Self::render)).
    #[must_use]
    pub fn summary(&self) -> String {
        use crate::escape::visible;
        let mut out = format!("{}: {}", self.kind.title(), visible(&self.message));
        if let Some(e) = &self.expected {
            out.push_str(&format!(" (expected {})", visible(e)));
        }
        if let Some(s) = &self.suggestion {
            out.push_str(&format!("; {}", visible(s)));
        }
        out
    }

    /// [`render`](Self::render), naming the document `file` when there is one.
    ///
    /// What comes from the input — the file name, the line, the message, what was expected and
    /// the suggestion, which may quote it — is shown with what acts made visible
    /// ([`crate::escape::visible`]: `\r` as `␍`, ESC as `\u{1b}`).
    fn render_in(&self, file: Option<&str>, source: &str) -> String {
        use crate::escape::visible;
        let mut out = format!("{}: {}\n", self.kind.title(), visible(&self.message));
        out.push_str(&match file {
            Some(file) => snippet(file, source, self.span),
            None => snippet_unnamed(source, self.span),
        });
        // the notes' `=` stands under the gutter's `|`, however wide the line number
        let (line, _) = super::span::line_col(source, self.span.start);
        let pad = " ".repeat(line.to_string().len() + 1);
        if let Some(e) = &self.expected {
            out.push_str(&format!("\n{pad}= expected {}", visible(e)));
        }
        if let Some(s) = &self.suggestion {
            out.push_str(&format!("\n{pad}= help: {}", visible(s)));
        }
        out
    }
}

fn is_limit(e: &crate::Error) -> bool {
    match e {
        crate::Error::LimitExceeded { .. } | crate::Error::BudgetExceeded { .. } => true,
        crate::Error::Context { error, .. } => is_limit(error),
        _ => false,
    }
}

impl fmt::Display for LangError {
    /// With its [`text`](LangError::text), the error as [`LangError::render`] shows it;
    /// without, on one line: `kind: message (expected …); suggestion`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.text() {
            Some(text) => f.write_str(&self.render_in(self.document(), text)),
            None => f.write_str(&self.summary()),
        }
    }
}

impl std::error::Error for LangError {
    /// The library error behind a math or limit error.
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_deref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

/// The closest of `candidates` to `word` (by edit distance, transpositions counting one),
/// when it is close enough to be a likely typo: `rotatoin` → `rotation`. A candidate that
/// would replace as many characters as the shorter of the two has (`X` → `i`, `let` → `e`) is
/// no typo's fix, unless the two differ only in case (`Pi` → `pi`).
#[must_use]
pub(crate) fn suggest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<String> {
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
        .filter(|&(d, c)| {
            d <= budget
                && (d < w.len().min(c.chars().count()) || c.to_lowercase() == word.to_lowercase())
        })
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
    fn suggestions_are_the_likely_typos() {
        assert_eq!(
            suggest("rotatoin", ["rotation", "translation"]),
            Some("rotation".into())
        );
        assert_eq!(suggest("sqtr", ["sqrt", "sin"]), Some("sqrt".into()));
        assert_eq!(suggest("zzzzzz", ["sqrt", "sin"]), None);
        // replacing the whole word is no typo's fix; a different case is
        assert_eq!(suggest("X", ["i", "e"]), None);
        assert_eq!(suggest("let", ["e", "pi"]), None);
        assert_eq!(suggest("x", ["X", "i"]), Some("X".into()));
        assert_eq!(suggest("pu", ["pi"]), Some("pi".into()));
    }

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

//! exactdq's errors as Python exceptions.
//!
//! The classes are Python's own (`exactdq/_errors.py`), so that `InputError` can be a
//! `ValueError` too; this module fills in what the CLI shows: the message, the line and the
//! caret (`str(e)` is the CLI's rendering, word for word), and the parts as attributes.

use exactdq::language::{ErrorKind, LangError, LanguageLimit};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyDict;

/// The module that defines the exception classes.
static ERRORS: PyOnceLock<Py<PyModule>> = PyOnceLock::new();

/// The exception class `name` of `exactdq._errors`.
fn class<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
    let module = ERRORS.get_or_try_init(py, || py.import("exactdq._errors").map(Bound::unbind))?;
    module.bind(py).getattr(name)
}

/// The Python class of an error of `kind`.
fn class_name(e: &LangError) -> &'static str {
    match e.kind {
        ErrorKind::Limit => "LimitError",
        ErrorKind::Math => "MathError",
        _ => "InputError",
    }
}

/// The short name of the limit a limit error passed (`"time"`, `"degree"`, …).
fn limit_name(e: &LangError) -> Option<&'static str> {
    let field = |l: &exactdq::Limit| match l {
        exactdq::Limit::Degree { .. } => "degree",
        exactdq::Limit::CoefficientBits { .. } => "bits",
        _ => "fixed",
    };
    if let Some(l) = e.which_limit() {
        return Some(match l {
            LanguageLimit::Time { .. } => "time",
            LanguageLimit::Memory { .. } => "memory",
            LanguageLimit::Cancelled => "cancelled",
            LanguageLimit::InputBytes { .. } => "input size",
            LanguageLimit::Depth { .. } => "depth",
            LanguageLimit::Digits { .. } => "digits",
            LanguageLimit::Exponent { .. } => "exponent",
            LanguageLimit::Statements { .. } => "statements",
            LanguageLimit::Field(l) => field(&l),
            _ => "limit",
        });
    }
    match e.source.as_deref().map(exactdq::Error::root) {
        Some(exactdq::Error::LimitExceeded { limit, .. }) => Some(field(limit)),
        Some(exactdq::Error::BudgetExceeded { exceeded, .. }) => Some(match exceeded {
            exactdq::budget::Exceeded::Time { .. } => "time",
            exactdq::budget::Exceeded::Memory { .. } => "memory",
            _ => "cancelled",
        }),
        _ => None,
    }
}

/// The 1-based line and column (in characters) where `e` points, when it holds its text.
fn place(e: &LangError) -> Option<(usize, usize)> {
    let text = e.text()?;
    let start = e.span.start.min(text.len());
    let before = text.get(..start)?;
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before.get(line_start..)?.chars().count() + 1;
    Some((line, column))
}

/// The Python exception for `e`: its class by kind, `str(e)` the CLI's rendering, and the
/// attributes `kind`, `message`, `line`, `column`, `document`, `expected`, `suggestion` and
/// `limit`.
pub(crate) fn lang_error(py: Python<'_>, e: &LangError) -> PyErr {
    match build(py, e) {
        Ok(err) => err,
        Err(err) => err,
    }
}

fn build(py: Python<'_>, e: &LangError) -> PyResult<PyErr> {
    let cls = class(py, class_name(e))?;
    let attrs = PyDict::new(py);
    attrs.set_item("kind", e.kind.title())?;
    attrs.set_item("message", &e.message)?;
    let (line, column) = place(e).unzip();
    attrs.set_item("line", line)?;
    attrs.set_item("column", column)?;
    attrs.set_item("document", e.document())?;
    attrs.set_item("expected", e.expected.as_deref())?;
    attrs.set_item("suggestion", e.suggestion.as_deref())?;
    attrs.set_item("limit", limit_name(e))?;
    let exc = cls.call((e.to_string(),), Some(&attrs))?;
    Ok(PyErr::from_value(exc))
}

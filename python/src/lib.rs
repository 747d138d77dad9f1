//! `exactdq._native`: the Rust half of the Python package `exactdq`.
//!
//! The package's Python code (`exactdq/__init__.py`) is the public API; this module gives it
//! the documents (`verify`, `run`, `eval`), the values with their operators, the builtins
//! (`call`) and the errors. Every computation runs off the GIL, under exactdq's budget, and
//! stops on Ctrl-C ([`compute`]).
#![forbid(unsafe_code)]

mod args;
mod compute;
mod errors;
mod report;
mod value;

use std::sync::Arc;
use std::time::Duration;

use exactdq::language::{Document, Notation, Options};
use exactdq::{Budget, Limits};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use compute::compute;
use report::NativeReport;
use value::{
    PyDualNumber, PyDualQuaternion, PyMatrix, PyQuaternion, PyRecord, PyScalar, PyValue, PyVector,
};

/// The limits as Python passes them: time in seconds and memory in bytes (`None`: no
/// bound), the largest field degree and coefficient size.
type PyLimits = (Option<f64>, Option<u64>, usize, u64);

/// The options of a call: its limits, checked, and its notation, read.
fn options(
    py: Python<'_>,
    limits: Option<PyLimits>,
    notation: Option<&str>,
    trace: bool,
    check_f64: bool,
) -> PyResult<Options> {
    let mut o = Options {
        trace,
        check_f64,
        ..Options::default()
    };
    if let Some((time, memory, degree, bits)) = limits {
        let time = match time {
            None => None,
            Some(t) if t.is_finite() && t > 0.0 && t <= exactdq::budget::MAX_TIME.as_secs_f64() => {
                Some(Duration::from_secs_f64(t))
            }
            Some(t) => {
                return Err(PyValueError::new_err(format!(
                    "time = {t} is not a time limit: give seconds, more than 0 and at most {} \
                     (one day), or None for no limit",
                    exactdq::budget::MAX_TIME.as_secs()
                )));
            }
        };
        if let Some(m) = memory
            && !((1 << 20)..=(1 << 40)).contains(&m)
        {
            return Err(PyValueError::new_err(format!(
                "memory = {m} bytes is not a memory limit: give 1M to 1T (\"512M\", \"2G\"), \
                 or None for no limit"
            )));
        }
        if !(1..=Limits::CEILING_DEGREE).contains(&degree) {
            return Err(PyValueError::new_err(format!(
                "degree = {degree} is not a field degree limit: give 1 to {}",
                Limits::CEILING_DEGREE
            )));
        }
        if !(1..=Limits::CEILING_BITS).contains(&bits) {
            return Err(PyValueError::new_err(format!(
                "bits = {bits} is not a coefficient size limit: give 1 to {} (2^28)",
                Limits::CEILING_BITS
            )));
        }
        o.budget = Budget {
            time,
            memory,
            cancel: None,
        };
        o.limits = Limits {
            max_degree: degree,
            max_coefficient_bits: bits,
        };
    }
    if let Some(text) = notation {
        o.notation = Notation::read(text).map_err(|e| errors::lang_error(py, &e))?;
    }
    Ok(o)
}

/// Verifies (or runs) a document.
// the arguments are the Python function's (exactdq.verify / run), passed through one by one
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (text, name, notation, limits, steps, check_f64, run))]
fn document(
    py: Python<'_>,
    text: String,
    name: String,
    notation: Option<&str>,
    limits: Option<PyLimits>,
    steps: bool,
    check_f64: bool,
    run: bool,
) -> PyResult<NativeReport> {
    let options = options(py, limits, notation, steps, check_f64)?;
    let document = Document::new(name, text);
    let report = compute(py, &options, move |o| {
        if run {
            exactdq::language::run(&document, o)
        } else {
            exactdq::language::verify(&document, o)
        }
    })?;
    Ok(NativeReport {
        report: Arc::new(report),
    })
}

/// The value of one plain-syntax expression.
#[pyfunction]
#[pyo3(signature = (expr, limits, notation))]
fn eval(
    py: Python<'_>,
    expr: String,
    limits: Option<PyLimits>,
    notation: Option<&str>,
) -> PyResult<Py<PyAny>> {
    let options = options(py, limits, notation, false, false)?;
    let entry = compute(py, &options, move |o| {
        exactdq::language::eval_with(&expr, &[], o)
    })?;
    value::wrap(py, entry)
}

/// `name(args…)`: a builtin of the language, each argument bound under its role.
#[pyfunction]
#[pyo3(signature = (name, args, roles))]
fn call(
    py: Python<'_>,
    name: &str,
    args: &Bound<'_, PyTuple>,
    roles: Vec<String>,
) -> PyResult<Py<PyAny>> {
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(PyValueError::new_err(format!(
            "{name:?} is not a function name: call one of exactdq.function_names()"
        )));
    }
    let items: Vec<Bound<'_, PyAny>> = args.iter().collect();
    let read = args::read_all(&items)?;
    let name = name.to_string();
    let entry = compute(py, &value::value_options(), move |o| {
        let roles: Vec<&str> = roles.iter().map(String::as_str).collect();
        args::call(&name, &read, &roles, o)
    })?;
    value::wrap(py, entry)
}

/// Sets the limits of every value operation (operators, functions, constructors), or resets
/// them to the defaults with `None`.
#[pyfunction]
#[pyo3(signature = (limits))]
fn set_value_limits(py: Python<'_>, limits: Option<PyLimits>) -> PyResult<()> {
    let set = match limits {
        Some(l) => {
            let o = options(py, Some(l), None, false, false)?;
            Some((o.budget, o.limits))
        }
        None => None,
    };
    value::set_value_limits(set);
    Ok(())
}

/// The names of the language's builtin functions.
#[pyfunction]
fn function_names() -> Vec<&'static str> {
    exactdq::language::function_names()
}

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyValue>()?;
    m.add_class::<PyScalar>()?;
    m.add_class::<PyQuaternion>()?;
    m.add_class::<PyDualNumber>()?;
    m.add_class::<PyDualQuaternion>()?;
    m.add_class::<PyVector>()?;
    m.add_class::<PyMatrix>()?;
    m.add_class::<PyRecord>()?;
    m.add_class::<NativeReport>()?;
    m.add_function(wrap_pyfunction!(document, m)?)?;
    m.add_function(wrap_pyfunction!(eval, m)?)?;
    m.add_function(wrap_pyfunction!(call, m)?)?;
    m.add_function(wrap_pyfunction!(function_names, m)?)?;
    m.add_function(wrap_pyfunction!(set_value_limits, m)?)?;
    m.add("DEFAULT_TIME", exactdq::budget::DEFAULT_TIME.as_secs_f64())?;
    m.add("DEFAULT_MEMORY", exactdq::budget::DEFAULT_MEMORY)?;
    m.add("DEFAULT_DEGREE", Limits::default().max_degree)?;
    m.add("DEFAULT_BITS", Limits::default().max_coefficient_bits)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}

//! A verified or run document, as Python sees it: the native half of `exactdq.Report` (the
//! Python half, `exactdq/_report.py`, reads the claims and steps from the JSON).

use std::sync::Arc;

use exactdq::language::{Format, Report};
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::value::wrap_value;

/// The report exactdq made: its outputs, exactly as the CLI prints them, and its values.
#[pyclass(module = "exactdq._native", name = "NativeReport", frozen)]
pub(crate) struct NativeReport {
    pub(crate) report: Arc<Report>,
}

/// Writes the report with `f`, off the GIL and under the default budget (writing large
/// values can be long), stopped by Ctrl-C.
fn write(py: Python<'_>, report: &Arc<Report>, f: fn(&Report) -> String) -> PyResult<String> {
    let report = Arc::clone(report);
    crate::compute::written(py, move || f(&report))
}

#[pymethods]
impl NativeReport {
    /// The verdicts as `exactdq verify` prints them (the derivation first when traced).
    fn text(&self, py: Python<'_>) -> PyResult<String> {
        write(py, &self.report, Report::to_text)
    }

    /// The derivation as one `align*` block, the verdicts as `%` comments.
    fn latex(&self, py: Python<'_>) -> PyResult<String> {
        write(py, &self.report, Report::to_latex)
    }

    /// The JSON output: values, claims, steps.
    fn json(&self, py: Python<'_>) -> PyResult<String> {
        write(py, &self.report, Report::to_json)
    }

    /// A standalone LaTeX document titled `title`.
    fn document(&self, py: Python<'_>, title: String) -> PyResult<String> {
        let report = Arc::clone(&self.report);
        crate::compute::written(py, move || report.to_document(&title))
    }

    /// The last value in plain syntax (`exactdq eval`'s output).
    fn last_value(&self, py: Python<'_>) -> PyResult<String> {
        let report = Arc::clone(&self.report);
        crate::compute::written(py, move || report.last_value(Format::Text))
    }

    /// `"passed"`, `"failed"` or `"input error"`.
    #[getter]
    fn outcome(&self) -> &'static str {
        match self.report.outcome() {
            exactdq::language::Outcome::Passed => "passed",
            exactdq::language::Outcome::Failed => "failed",
            exactdq::language::Outcome::InputError => "input error",
        }
    }

    /// Whether the report passed (every checkable claim holds, nothing unreadable).
    #[getter]
    fn passed(&self) -> bool {
        self.report.passed()
    }

    /// Every value, in order: (name or None, line, value).
    fn entries<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for e in self.report.values() {
            let name = e.name.as_ref().map(exactdq::language::Name::plain);
            let value = wrap_value(py, Arc::clone(&e.value), e.angles.clone())?;
            out.append((name, e.line, value))?;
        }
        Ok(out)
    }

    /// The value of every step of the derivation, in order (empty unless traced).
    fn step_values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        let angles = self.report.evaluation().angles.clone();
        if let Some(d) = self.report.steps() {
            for s in d.steps() {
                let value = exactdq::language::Value::from((*s.value).clone());
                out.append(wrap_value(py, Arc::new(value), angles.clone())?)?;
            }
        }
        Ok(out)
    }
}

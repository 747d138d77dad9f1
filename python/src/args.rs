//! Python arguments as exactdq operands, and expressions of them.
//!
//! An argument is turned into a piece of an expression in exactdq's plain syntax: an exactdq
//! value is bound to a name (shared, not copied), an `int` or `Fraction` is written as a
//! number, a string is evaluated on its own (so that its errors point into it) and bound, a
//! SymPy expression is written in exactdq's syntax by `exactdq._sympy.from_sympy` and bound
//! the same way, and a tuple or list is a tuple of its items. A `float` is refused: it is
//! not exact.

use std::sync::Arc;

use exactdq::Real;
use exactdq::language::{Entry, LangError, Options, Value, eval_with};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyBool, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::value::PyValue;

/// A Python argument, read (with the GIL) and ready to be computed with (without it).
#[derive(Clone, Debug)]
pub(crate) enum Arg {
    /// An exactdq value, with the angles it prints in.
    Value(Arc<Value<Real>>, Vec<(i64, i64)>),
    /// A text in exactdq's plain syntax, evaluated on its own (a `str`, or SymPy's written).
    Source(String),
    /// A number written out (`3`, `(-2)`, `(1/3)`).
    Literal(String),
    /// A tuple of arguments (`(1, 2, 3)`).
    Tuple(Vec<Arg>),
}

/// `numbers.Rational` and `numbers.Real`, looked up once.
static NUMBERS: PyOnceLock<(Py<PyAny>, Py<PyAny>)> = PyOnceLock::new();

/// `exactdq._sympy`, imported when a SymPy object is first seen.
static SYMPY: PyOnceLock<Py<PyModule>> = PyOnceLock::new();

/// What a value of an unsupported type is told.
const KINDS: &str = "an int, a fractions.Fraction, a string in exactdq's syntax (\"pi/3\", \
                     \"sqrt(3)/2\"), a SymPy expression, an exactdq value, or a tuple of them";

/// Whether `obj` is a SymPy object (without importing SymPy when nothing imported it).
fn is_sympy(obj: &Bound<'_, PyAny>) -> PyResult<bool> {
    let py = obj.py();
    let modules = py.import("sys")?.getattr("modules")?;
    if !modules.contains("sympy")? {
        return Ok(false);
    }
    let basic = modules.get_item("sympy")?.getattr("Basic")?;
    let matrix = modules.get_item("sympy")?.getattr("MatrixBase")?;
    Ok(obj.is_instance(&basic)? || obj.is_instance(&matrix)?)
}

/// Reads one Python argument. `None` when its type is not one exactdq takes (the caller
/// returns `NotImplemented` from an operator, or raises [`type_error`]).
pub(crate) fn read(obj: &Bound<'_, PyAny>) -> PyResult<Option<Arg>> {
    let py = obj.py();
    if let Ok(v) = obj.cast::<PyValue>() {
        let v = v.get();
        return Ok(Some(Arg::Value(Arc::clone(&v.value), v.angles.clone())));
    }
    if obj.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(
            "a bool is not an exact number here: pass 0 or 1 if you mean a number",
        ));
    }
    if obj.is_instance_of::<PyInt>() {
        return Ok(Some(Arg::Literal(integer(obj)?)));
    }
    if obj.is_instance_of::<PyFloat>() {
        return Err(float_error(obj));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Some(Arg::Source(s.extract::<String>()?)));
    }
    if obj.is_instance_of::<PyTuple>() || obj.is_instance_of::<PyList>() {
        let mut items = Vec::new();
        for item in obj.try_iter()? {
            let item = item?;
            match read(&item)? {
                Some(a) => items.push(a),
                None => return Err(type_error(&item)),
            }
        }
        return Ok(Some(Arg::Tuple(items)));
    }
    if is_sympy(obj)? {
        let module =
            SYMPY.get_or_try_init(py, || py.import("exactdq._sympy").map(Bound::unbind))?;
        let text: String = module
            .bind(py)
            .getattr("from_sympy")?
            .call1((obj,))?
            .extract()?;
        return Ok(Some(Arg::Source(text)));
    }
    let (rational, real) = NUMBERS.get_or_try_init(py, || {
        let numbers = py.import("numbers")?;
        Ok::<_, PyErr>((
            numbers.getattr("Rational")?.unbind(),
            numbers.getattr("Real")?.unbind(),
        ))
    })?;
    if obj.is_instance(rational.bind(py))? {
        // an integer type of its own (NumPy's) is an int
        if obj.hasattr("__index__")? {
            let n = obj.call_method0("__index__")?;
            return Ok(Some(Arg::Literal(integer(&n)?)));
        }
        let n = obj.getattr("numerator")?.call_method0("__index__")?;
        let d = obj.getattr("denominator")?.call_method0("__index__")?;
        return Ok(Some(Arg::Literal(format!(
            "({}/{})",
            n.str()?.extract::<String>()?,
            d.str()?.extract::<String>()?
        ))));
    }
    if obj.is_instance(real.bind(py))? {
        return Err(float_error(obj));
    }
    Ok(None)
}

/// An `int` written out, negative ones in parentheses.
fn integer(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    let text: String = obj.str()?.extract()?;
    Ok(if text.starts_with('-') {
        format!("({text})")
    } else {
        text
    })
}

/// The error for a float: not exact, and what to pass instead.
fn float_error(obj: &Bound<'_, PyAny>) -> PyErr {
    let shown = obj
        .repr()
        .map(|r| r.to_string())
        .unwrap_or_else(|_| "a float".into());
    PyTypeError::new_err(format!(
        "{shown} is a float, which is not exact: pass a fractions.Fraction \
         (Fraction(\"{shown}\")) or a string in exactdq's syntax (\"1/3\", \"sqrt(2)/2\")"
    ))
}

/// The error for an argument of a type exactdq does not take.
pub(crate) fn type_error(obj: &Bound<'_, PyAny>) -> PyErr {
    let name = obj
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "object".into());
    PyTypeError::new_err(format!(
        "cannot use a {name} as an exact value: pass {KINDS}"
    ))
}

/// Reads every argument, raising a `TypeError` for one exactdq does not take.
pub(crate) fn read_all(args: &[Bound<'_, PyAny>]) -> PyResult<Vec<Arg>> {
    args.iter()
        .map(|a| read(a)?.ok_or_else(|| type_error(a)))
        .collect()
}

/// The names given to the values of an expression, and the angles they print in.
#[derive(Default)]
pub(crate) struct Bindings {
    names: Vec<String>,
    values: Vec<Arc<Value<Real>>>,
    angles: Vec<(i64, i64)>,
}

impl Bindings {
    /// Binds `v` under `name` (made unique), and returns the name.
    fn bind(&mut self, name: &str, v: Arc<Value<Real>>, angles: &[(i64, i64)]) -> String {
        let mut unique = name.to_string();
        let mut n = 1;
        while self.names.contains(&unique) {
            n += 1;
            unique = format!("{name}{n}");
        }
        self.names.push(unique.clone());
        self.values.push(v);
        add_angles(&mut self.angles, angles);
        unique
    }

    /// The text of `arg` in an expression, its values bound under `role` (`q`, `axis`); a
    /// string or SymPy text is evaluated here, on its own.
    pub(crate) fn text(
        &mut self,
        arg: &Arg,
        role: &str,
        options: &Options,
    ) -> Result<String, LangError> {
        Ok(match arg {
            Arg::Value(v, angles) => self.bind(role, Arc::clone(v), angles),
            Arg::Source(s) => {
                let entry = eval_with(s, &[], options)?;
                self.bind(role, entry.value, &entry.angles)
            }
            Arg::Literal(t) => t.clone(),
            Arg::Tuple(items) => {
                let mut parts = Vec::with_capacity(items.len());
                for (n, item) in items.iter().enumerate() {
                    parts.push(self.text(item, &format!("{role}_{}", n + 1), options)?);
                }
                format!("({})", parts.join(", "))
            }
        })
    }

    /// Evaluates `expr` with these names bound; the entry's angles include the bound values'.
    pub(crate) fn eval(&self, expr: &str, options: &Options) -> Result<Entry<Real>, LangError> {
        let bound: Vec<(&str, Arc<Value<Real>>)> = self
            .names
            .iter()
            .map(String::as_str)
            .zip(self.values.iter().cloned())
            .collect();
        let mut entry = eval_with(expr, &bound, options)?;
        let mut angles = self.angles.clone();
        add_angles(&mut angles, &entry.angles);
        entry.angles = angles;
        Ok(entry)
    }
}

/// Adds the angles of `more` that `angles` does not have, in order.
pub(crate) fn add_angles(angles: &mut Vec<(i64, i64)>, more: &[(i64, i64)]) {
    for a in more {
        if !angles.contains(a) {
            angles.push(*a);
        }
    }
}

/// The value of `name(args…)`: a builtin of the language called on the arguments, each bound
/// under the role it has (`axis`, `angle`; `x1`, `x2`, … when no role is given).
pub(crate) fn call(
    name: &str,
    args: &[Arg],
    roles: &[&str],
    options: &Options,
) -> Result<Entry<Real>, LangError> {
    let mut b = Bindings::default();
    let mut parts = Vec::with_capacity(args.len());
    for (n, a) in args.iter().enumerate() {
        let role = roles
            .get(n)
            .map_or_else(|| format!("x{}", n + 1), |r| (*r).to_string());
        parts.push(b.text(a, &role, options)?);
    }
    b.eval(&format!("{name}({})", parts.join(", ")), options)
}

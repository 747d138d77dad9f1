//! exactdq's values as Python objects: one base class, `Value`, and a subclass per kind
//! (`Scalar`, `Quaternion`, `DualNumber`, `DualQuaternion`, `Vector`, `Matrix`, `Record`),
//! with Python's operators and exact equality.
//!
//! Every operation is an expression of the language evaluated with the operands bound to
//! names ([`crate::args`]), so Python computes with exactly the rules, checks and error
//! messages of `exactdq eval`.

use std::sync::Arc;

use exactdq::Real;
use exactdq::language::{Entry, ErrorKind, Options, Value};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::args::{self, Arg, Bindings};
use crate::compute::compute;

/// An exact value of exactdq: a number, a quaternion, a dual number, a dual quaternion, a
/// vector, a matrix or a record of them.
#[pyclass(module = "exactdq", name = "Value", subclass, frozen)]
pub(crate) struct PyValue {
    pub(crate) value: Arc<Value<Real>>,
    /// The exact angles (pπ/q as (p, q)) it is printed in.
    pub(crate) angles: Vec<(i64, i64)>,
}

/// A number.
#[pyclass(module = "exactdq", name = "Scalar", extends = PyValue, frozen)]
pub(crate) struct PyScalar;

/// A quaternion w + xi + yj + zk.
#[pyclass(module = "exactdq", name = "Quaternion", extends = PyValue, frozen)]
pub(crate) struct PyQuaternion;

/// A dual number a + bε.
#[pyclass(module = "exactdq", name = "DualNumber", extends = PyValue, frozen)]
pub(crate) struct PyDualNumber;

/// A dual quaternion r + εd.
#[pyclass(module = "exactdq", name = "DualQuaternion", extends = PyValue, frozen)]
pub(crate) struct PyDualQuaternion;

/// A 3-vector.
#[pyclass(module = "exactdq", name = "Vector", extends = PyValue, frozen)]
pub(crate) struct PyVector;

/// A matrix.
#[pyclass(module = "exactdq", name = "Matrix", extends = PyValue, frozen)]
pub(crate) struct PyMatrix;

/// A record of named values (`screw_params(q)`).
#[pyclass(module = "exactdq", name = "Record", extends = PyValue, frozen)]
pub(crate) struct PyRecord;

/// The budget and field limits values are computed under, when `exactdq.set_limits` set
/// them (else the defaults: 10 s, 1 GiB, degree 256, 2²⁰ bits).
static VALUE_LIMITS: std::sync::RwLock<Option<(exactdq::Budget, exactdq::Limits)>> =
    std::sync::RwLock::new(None);

/// Sets (or, with `None`, resets) the limits of every value operation.
pub(crate) fn set_value_limits(limits: Option<(exactdq::Budget, exactdq::Limits)>) {
    *VALUE_LIMITS
        .write()
        .unwrap_or_else(std::sync::PoisonError::into_inner) = limits;
}

/// The options values are computed under.
pub(crate) fn value_options() -> Options {
    let set = VALUE_LIMITS
        .read()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .clone();
    match set {
        Some((budget, limits)) => Options {
            budget,
            limits,
            ..Options::default()
        },
        None => Options::default(),
    }
}

/// The Python object for `entry`'s value, of the class its kind has.
pub(crate) fn wrap(py: Python<'_>, entry: Entry<Real>) -> PyResult<Py<PyAny>> {
    wrap_value(py, entry.value, entry.angles)
}

/// The Python object for `value`, printed in `angles`.
pub(crate) fn wrap_value(
    py: Python<'_>,
    value: Arc<Value<Real>>,
    angles: Vec<(i64, i64)>,
) -> PyResult<Py<PyAny>> {
    let kind = value.kind();
    let base = PyClassInitializer::from(PyValue { value, angles });
    Ok(match kind {
        "scalar" => Bound::new(py, base.add_subclass(PyScalar))?
            .into_any()
            .unbind(),
        "quaternion" => Bound::new(py, base.add_subclass(PyQuaternion))?
            .into_any()
            .unbind(),
        "dual" => Bound::new(py, base.add_subclass(PyDualNumber))?
            .into_any()
            .unbind(),
        "dual_quaternion" => Bound::new(py, base.add_subclass(PyDualQuaternion))?
            .into_any()
            .unbind(),
        "vector" => Bound::new(py, base.add_subclass(PyVector))?
            .into_any()
            .unbind(),
        "matrix" => Bound::new(py, base.add_subclass(PyMatrix))?
            .into_any()
            .unbind(),
        "record" => Bound::new(py, base.add_subclass(PyRecord))?
            .into_any()
            .unbind(),
        _ => Bound::new(py, base)?.into_any().unbind(),
    })
}

/// Computes `name(args…)` (a builtin of the language) and wraps the result.
pub(crate) fn call_builtin(
    py: Python<'_>,
    name: &str,
    args: Vec<Arg>,
    roles: &'static [&'static str],
) -> PyResult<Py<PyAny>> {
    let name = name.to_string();
    let entry = compute(py, &value_options(), move |o| {
        args::call(&name, &args, roles, o)
    })?;
    wrap(py, entry)
}

/// Computes the expression `template` (`{a}` and `{b}` stand for the operands) and wraps it.
fn operate(py: Python<'_>, template: &'static str, a: Arg, b: Option<Arg>) -> PyResult<Py<PyAny>> {
    let entry = compute(py, &value_options(), move |o| {
        let mut bind = Bindings::default();
        let ta = bind.text(&a, "a", o)?;
        let expr = match &b {
            Some(b) => {
                let tb = bind.text(b, "b", o)?;
                template.replace("{a}", &ta).replace("{b}", &tb)
            }
            None => template.replace("{a}", &ta),
        };
        bind.eval(&expr, o)
    })?;
    wrap(py, entry)
}

/// A value printed in its angles, under the budget (writing a value can be long).
fn written(py: Python<'_>, v: &PyValue, how: fn(&Value<Real>) -> String) -> PyResult<String> {
    let value = Arc::clone(&v.value);
    let angles = v.angles.clone();
    crate::compute::written(py, move || {
        exactdq::formula::with_angles(&angles, || how(&value))
    })
}

/// The argument of `self`.
fn me(slf: &Bound<'_, PyValue>) -> Arg {
    let v = slf.get();
    Arg::Value(Arc::clone(&v.value), v.angles.clone())
}

/// `a OP b` (or, reflected, `b OP a`) with `other` as b: `NotImplemented` for a type
/// exactdq does not take.
fn binary(
    slf: &Bound<'_, PyValue>,
    other: &Bound<'_, PyAny>,
    template: &'static str,
) -> PyResult<Py<PyAny>> {
    let py = slf.py();
    match args::read(other)? {
        Some(b) => operate(py, template, me(slf), Some(b)),
        None => Ok(py.NotImplemented()),
    }
}

#[pymethods]
impl PyValue {
    /// The base class is not constructed itself: a value is made by `exactdq.eval(text)`, by
    /// a function (`rotation`, …) or by the class of its kind (`Quaternion(w, x, y, z)`), so
    /// that it is an instance of that class.
    #[new]
    #[pyo3(signature = (*_args))]
    fn new(_args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Err(PyTypeError::new_err(
            "Value is the base class of exactdq's values: make one with exactdq.eval(\"…\"), a \
             function such as exactdq.rotation, or the class of its kind (Scalar, Quaternion, \
             DualNumber, DualQuaternion, Vector, Matrix)",
        ))
    }

    /// The kind: `"scalar"`, `"quaternion"`, `"dual"`, `"dual_quaternion"`, `"vector"`,
    /// `"matrix"`, `"record"`, `"angle"`, …
    #[getter]
    fn kind(&self) -> &'static str {
        self.value.kind()
    }

    /// The coefficients in plain syntax (SymPy's `sympify` reads them), in the order of
    /// `components`.
    #[getter]
    fn exact<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let strings = written_many(py, slf.get())?;
        PyTuple::new(py, strings)
    }

    /// The names of the coefficients: `1 i j k ε εi εj εk` for a dual quaternion.
    #[getter]
    fn components<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, self.value.component_names())
    }

    /// The coefficients as floats, correctly rounded: a `float` for a scalar; otherwise a
    /// NumPy array when NumPy imports (a matrix with its shape), else a tuple.
    #[getter]
    fn f64(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let floats = self.value.f64_coefficients();
        if self.value.kind() == "scalar" && floats.len() == 1 {
            return Ok(pyo3::types::PyFloat::new(py, floats[0]).into_any().unbind());
        }
        let tuple = PyTuple::new(py, &floats)?;
        let Ok(numpy) = py.import("numpy") else {
            return Ok(tuple.into_any().unbind());
        };
        let array = numpy.call_method1("array", (tuple, "float64"))?;
        Ok(match self.value.as_matrix() {
            Some(m) => array
                .call_method1("reshape", ((m.rows(), m.cols()),))?
                .unbind(),
            None => array.unbind(),
        })
    }

    /// The value as SymPy expressions, equal to it (`exactdq._sympy.to_sympy`): a scalar an
    /// expression, a quaternion a `sympy.Quaternion`, a dual quaternion a pair of them, a
    /// vector or matrix a `sympy.Matrix`, a record a dict.
    fn to_sympy(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        Ok(py
            .import("exactdq._sympy")?
            .getattr("to_sympy")?
            .call1((slf,))?
            .unbind())
    }

    /// A matrix's shape, (rows, columns); `None` for other kinds.
    #[getter]
    fn shape(&self) -> Option<(usize, usize)> {
        self.value.as_matrix().map(|m| (m.rows(), m.cols()))
    }

    /// A record's field by name.
    fn __getitem__(slf: &Bound<'_, Self>, key: &str) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        let fields = slf.get().fields(py)?;
        match fields.get_item(key)? {
            Some(v) => Ok(v.unbind()),
            None => {
                let names: Vec<String> = fields.keys().iter().map(|k| k.to_string()).collect();
                Err(pyo3::exceptions::PyKeyError::new_err(if names.is_empty() {
                    format!("a {} has no fields", slf.get().kind())
                } else {
                    format!("no field {key:?}: the fields are {}", names.join(", "))
                }))
            }
        }
    }

    /// A record's fields, in order (empty for other kinds).
    #[getter]
    fn fields<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        if let Value::Record(fields) = &*self.value {
            for (name, v) in fields {
                d.set_item(
                    name,
                    wrap_value(py, Arc::new(v.clone()), self.angles.clone())?,
                )?;
            }
        }
        Ok(d)
    }

    /// The value in exactdq's plain syntax, as `exactdq eval` prints it.
    fn plain(&self, py: Python<'_>) -> PyResult<String> {
        written(py, self, Value::to_plain)
    }

    /// The value in LaTeX (the paper's layout for a dual quaternion).
    fn latex(&self, py: Python<'_>) -> PyResult<String> {
        written(py, self, Value::to_latex)
    }

    fn __str__(&self, py: Python<'_>) -> PyResult<String> {
        self.plain(py)
    }

    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let py = slf.py();
        let class = slf.get_type().name()?.to_string();
        let text = slf.get().plain(py)?;
        Ok(format!("{class}({})", python_string(&text)))
    }

    /// Jupyter's LaTeX display: `$…$`.
    fn _repr_latex_(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!("${}$", self.latex(py)?))
    }

    fn __neg__(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        operate(slf.py(), "-{a}", me(slf), None)
    }

    fn __pos__(slf: &Bound<'_, Self>) -> Py<PyAny> {
        slf.clone().into_any().unbind()
    }

    fn __add__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{a} + {b}")
    }

    fn __radd__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{b} + {a}")
    }

    fn __sub__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{a} - {b}")
    }

    fn __rsub__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{b} - {a}")
    }

    fn __mul__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{a} * {b}")
    }

    fn __rmul__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{b} * {a}")
    }

    fn __truediv__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{a} / {b}")
    }

    fn __rtruediv__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(slf, other, "{b} / {a}")
    }

    /// An integer power (`q ** -1` is the inverse); fractional powers: `exactdq.call("pow",
    /// q, t)`.
    fn __pow__(
        slf: &Bound<'_, Self>,
        exponent: &Bound<'_, PyAny>,
        modulo: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        if modulo.is_some_and(|m| !m.is_none()) {
            return Err(PyTypeError::new_err(
                "pow() with a modulus is not defined here",
            ));
        }
        match args::read(exponent)? {
            Some(b) => operate(py, "{a}^{b}", me(slf), Some(b)),
            None => Ok(py.NotImplemented()),
        }
    }

    /// Exact equality, as a claim compares (the scalar 1 equals the quaternion 1); values that
    /// cannot be compared (a vector and a quaternion) are unequal.
    fn __eq__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        let Some(b) = args::read(other)? else {
            return Ok(py.NotImplemented());
        };
        let a = Arc::clone(&slf.get().value);
        let same = compute(py, &value_options(), move |o| {
            let b = match &b {
                Arg::Value(v, _) => Arc::clone(v),
                other => Bindings::default().eval_arg(other, o)?,
            };
            match exactdq::language::compare(&a, &b) {
                Ok(d) => Ok(d.is_empty()),
                Err(e) if e.kind == ErrorKind::Type => Ok(false),
                Err(e) => Err(e),
            }
        })?;
        Ok(pyo3::types::PyBool::new(py, same)
            .to_owned()
            .into_any()
            .unbind())
    }

    fn __ne__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        let eq = Self::__eq__(slf, other)?;
        let eq = eq.bind(py);
        if eq.is(py.NotImplemented()) {
            return Ok(eq.clone().unbind());
        }
        Ok(pyo3::types::PyBool::new(py, !eq.is_truthy()?)
            .to_owned()
            .into_any()
            .unbind())
    }

    /// The quaternion conjugate r̄ + εd̄ (first kind).
    fn conj1(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        call_builtin(slf.py(), "conj1", vec![me(slf)], &["q"])
    }

    /// The dual-number conjugate r − εd (second kind).
    fn conj2(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        call_builtin(slf.py(), "conj2", vec![me(slf)], &["q"])
    }

    /// The combined conjugate r̄ − εd̄ (third kind).
    fn conj3(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        call_builtin(slf.py(), "conj3", vec![me(slf)], &["q"])
    }

    /// The norm (of a dual quaternion: a dual number).
    fn norm(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        call_builtin(slf.py(), "norm", vec![me(slf)], &["q"])
    }

    /// The inverse.
    fn inv(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        call_builtin(slf.py(), "inv", vec![me(slf)], &["q"])
    }

    /// The 4×4 homogeneous matrix of a unit dual quaternion (3×3 of a unit quaternion).
    fn matrix(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        call_builtin(slf.py(), "matrix", vec![me(slf)], &["q"])
    }

    /// The screw parameters of a unit dual quaternion, as a Record.
    fn screw_params(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        call_builtin(slf.py(), "screw_params", vec![me(slf)], &["q"])
    }

    /// A value is never used as a dict key: equality is exact mathematics, not identity.
    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;
}

impl Bindings {
    /// The value of one argument evaluated on its own.
    fn eval_arg(
        &mut self,
        arg: &Arg,
        options: &Options,
    ) -> Result<Arc<Value<Real>>, exactdq::language::LangError> {
        let t = self.text(arg, "b", options)?;
        Ok(self.eval(&t, options)?.value)
    }
}

/// Each coefficient in plain syntax, printed in the value's angles under the budget.
fn written_many(py: Python<'_>, v: &PyValue) -> PyResult<Vec<String>> {
    let value = Arc::clone(&v.value);
    let angles = v.angles.clone();
    crate::compute::written(py, move || {
        exactdq::formula::with_angles(&angles, || value.exact_strings())
    })
}

/// `text` as a Python string literal.
fn python_string(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('\'');
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\'' => out.push_str("\\'"),
            '\n' => out.push_str("\\n"),
            c if c.is_control() => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('\'');
    out
}

/// How a kind's class is constructed: from one value of the kind (or one that `promote`
/// makes into one: `Quaternion(2)`), or from its components (`parts`: how many, and the
/// expression of them).
pub(crate) struct Kind {
    kind: &'static str,
    class: &'static str,
    promote: &'static str,
    parts: &'static [(usize, &'static str)],
    /// What to pass, for the error when the arguments make another kind.
    pass: &'static str,
}

const SCALAR: Kind = Kind {
    kind: "scalar",
    class: "Scalar",
    promote: "{0}",
    parts: &[],
    pass: "a number",
};
const QUATERNION: Kind = Kind {
    kind: "quaternion",
    class: "Quaternion",
    promote: "{0} + 0*i",
    parts: &[(4, "{0} + {1}*i + {2}*j + {3}*k")],
    pass: "one quaternion or four numbers w, x, y, z",
};
const DUAL: Kind = Kind {
    kind: "dual",
    class: "DualNumber",
    promote: "{0} + 0*eps",
    parts: &[(2, "{0} + {1}*eps")],
    pass: "one dual number or two numbers a, b (a + bε)",
};
const DUAL_QUATERNION: Kind = Kind {
    kind: "dual_quaternion",
    class: "DualQuaternion",
    promote: "{0} + 0*eps*i",
    parts: &[
        (2, "{0} + 0*eps*i + eps*({1})"),
        (
            8,
            "{0} + {1}*i + {2}*j + {3}*k + {4}*eps + {5}*eps*i + {6}*eps*j + {7}*eps*k",
        ),
    ],
    pass: "one dual quaternion, two quaternions r, d (r + εd) or eight numbers",
};
const VECTOR: Kind = Kind {
    kind: "vector",
    class: "Vector",
    promote: "{0}",
    parts: &[(3, "({0}, {1}, {2})")],
    pass: "three numbers",
};
const MATRIX: Kind = Kind {
    kind: "matrix",
    class: "Matrix",
    promote: "{0}",
    parts: &[],
    pass: "a matrix (\"[[1, 0], [0, 1]]\")",
};

/// The base of a `spec` class made from `args`.
fn construct(
    py: Python<'_>,
    args: &Bound<'_, PyTuple>,
    spec: &'static Kind,
) -> PyResult<PyClassInitializer<PyValue>> {
    let (kind, class, promote, from_parts) = (spec.kind, spec.class, spec.promote, spec.parts);
    let items: Vec<Bound<'_, PyAny>> = args.iter().collect();
    let read = args::read_all(&items)?;
    let n = read.len();
    let template = if n == 1 {
        Some(promote)
    } else {
        from_parts.iter().find(|(k, _)| *k == n).map(|(_, t)| *t)
    };
    let Some(template) = template else {
        let counts: Vec<String> = std::iter::once(1)
            .chain(from_parts.iter().map(|(k, _)| *k))
            .map(|k| k.to_string())
            .collect();
        return Err(PyTypeError::new_err(format!(
            "{class}() takes {} arguments; it was given {n}",
            counts.join(" or ")
        )));
    };
    let entry = compute(py, &value_options(), move |o| {
        let mut b = Bindings::default();
        let mut texts = Vec::with_capacity(n);
        for (i, a) in read.iter().enumerate() {
            texts.push(b.text(a, &format!("c{i}"), o)?);
        }
        let mut expr = template.to_string();
        for (i, t) in texts.iter().enumerate() {
            expr = expr.replace(&format!("{{{i}}}"), t);
        }
        b.eval(&expr, o)
    })?;
    let got = entry.value.kind();
    if got != kind {
        return Err(PyTypeError::new_err(format!(
            "{class}(…) made a {got}, not a {kind}: pass {}",
            spec.pass
        )));
    }
    Ok(PyClassInitializer::from(PyValue {
        value: entry.value,
        angles: entry.angles,
    }))
}

#[pymethods]
impl PyScalar {
    /// `Scalar(x)`: a number from an int, a Fraction, a string (`"sqrt(3)/2"`) or SymPy.
    #[new]
    #[pyo3(signature = (*args))]
    fn new(py: Python<'_>, args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Ok(construct(py, args, &SCALAR)?.add_subclass(PyScalar))
    }

    /// The value as a float (correctly rounded).
    fn __float__(slf: &Bound<'_, Self>) -> f64 {
        slf.as_super()
            .get()
            .value
            .f64_coefficients()
            .first()
            .copied()
            .unwrap_or(f64::NAN)
    }
}

#[pymethods]
impl PyQuaternion {
    /// `Quaternion(w, x, y, z)`, or one quaternion (a number is promoted).
    #[new]
    #[pyo3(signature = (*args))]
    fn new(py: Python<'_>, args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Ok(construct(py, args, &QUATERNION)?.add_subclass(PyQuaternion))
    }
}

#[pymethods]
impl PyDualNumber {
    /// `DualNumber(a, b)` = a + bε, or one dual number (a number is promoted).
    #[new]
    #[pyo3(signature = (*args))]
    fn new(py: Python<'_>, args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Ok(construct(py, args, &DUAL)?.add_subclass(PyDualNumber))
    }
}

#[pymethods]
impl PyDualQuaternion {
    /// `DualQuaternion(r, d)` = r + εd from two quaternions, eight coefficients in the order
    /// 1, i, j, k, ε, εi, εj, εk, or one dual quaternion (a quaternion is promoted).
    #[new]
    #[pyo3(signature = (*args))]
    fn new(py: Python<'_>, args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Ok(construct(py, args, &DUAL_QUATERNION)?.add_subclass(PyDualQuaternion))
    }
}

#[pymethods]
impl PyVector {
    /// `Vector(x, y, z)`, or one vector.
    #[new]
    #[pyo3(signature = (*args))]
    fn new(py: Python<'_>, args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Ok(construct(py, args, &VECTOR)?.add_subclass(PyVector))
    }
}

#[pymethods]
impl PyMatrix {
    /// `Matrix("[[1, 0], [0, 1]]")` or the `matrix()` of a motion.
    #[new]
    #[pyo3(signature = (*args))]
    fn new(py: Python<'_>, args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Ok(construct(py, args, &MATRIX)?.add_subclass(PyMatrix))
    }
}

#[pymethods]
impl PyRecord {
    /// A record is made by exactdq (`screw_params(q)`), not from Python.
    #[new]
    #[pyo3(signature = (*_args))]
    fn new(_args: &Bound<'_, PyTuple>) -> PyResult<PyClassInitializer<Self>> {
        Err(PyTypeError::new_err(
            "a Record is made by exactdq (screw_params(q)), not constructed",
        ))
    }
}

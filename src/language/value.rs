//! The values of the language: the derivation's own value ([`trace::Value`]: scalars, dual
//! numbers, quaternions, dual quaternions, vectors, lines, planes, matrices, exact angles), plus
//! what only the language has — the exact rational a scalar is, records, closed forms and `f64`
//! approximations. Their arithmetic is in `value/arith.rs`.
//!
//! A scalar carries, beside its value, the exact rational it is when it is one (in every run,
//! also in `f64`), so that angles (`2*pi/5`) and integer exponents are decided the same way in
//! the exact run and in the `f64` cross-check.

use super::error::{ErrorKind, LangError};
use super::span::Span;
use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::geometry::{Angle, Line, Matrix, Plane};
use crate::scalar::{Rational, Sqrt, Trig};
use crate::trace::Value as Shared;

mod arith;
pub(crate) mod inverse_trig;
mod norms;
mod notated;
pub(crate) mod once;
pub(crate) mod products;
mod shadow;
pub(crate) mod tuples;

pub(crate) use arith::{angle_parts, reduced_angle};

/// The constructors of the values a derivation step also holds, one per kind: `Value::Trace`
/// of the kind, with no rational beside it.
macro_rules! shared_constructors {
    ($($(#[$doc:meta])* $name:ident($ty:ty) = $kind:ident;)*) => {$(
        $(#[$doc])*
        #[must_use]
        pub fn $name(x: $ty) -> Self {
            Value::Trace(Shared::$kind(x), None)
        }
    )*};
}

/// The accessors of the values a derivation step also holds: the kind's data, when the value
/// is of that kind.
macro_rules! shared_accessors {
    ($($(#[$doc:meta])* $name:ident -> $ty:ty = $kind:ident;)*) => {$(
        $(#[$doc])*
        #[must_use]
        pub fn $name(&self) -> Option<&$ty> {
            match self {
                Value::Trace(Shared::$kind(x), _) => Some(x),
                _ => None,
            }
        }
    )*};
}

/// A value of the language over the scalar `T`.
///
/// # Examples
/// ```
/// use exactdq::language::Value;
/// use exactdq::{rational, Real};
/// let half = Value::<Real>::rational(rational(1, 2));
/// assert_eq!(half.as_scalar(), Some(&Real::rational(1, 2)));
/// assert_eq!(half.as_rational(), Some(&rational(1, 2)));
/// assert_eq!(half.kind(), "scalar");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum Value<T> {
    /// A value a derivation step holds as it is (never a [`Shared::Record`] or
    /// [`Shared::Formula`]: those are the variants below), with, for a scalar, the exact
    /// rational it is when it is one.
    Trace(Shared<T>, Option<Rational>),
    /// An angle r·π whose reduced numerator or denominator does not fit in the 64 bits of an
    /// [`Angle`] (`2^70*pi`): printed, and computed with on its rational (`2^70*pi/2^70` is π
    /// again); an error where an `Angle` is needed (cos, sin, a rotation).
    WideAngle(Rational),
    /// A record of named values (`screw_params(q)`).
    Record(Vec<(String, Value<T>)>),
    /// An exact value written as a closed form that is not a field element (`acos(1/3)`,
    /// `-9/pi`, `oo`): printed, never computed with.
    Expression {
        /// Plain syntax (SymPy's `sympify` reads it).
        plain: String,
        /// LaTeX.
        latex: String,
        /// Its value, rounded to `f64`.
        approx: f64,
    },
    /// A value computed in `f64` where no exact value is algebraic (`sclerp`): printed with
    /// its `f64` coefficients, never computed with exactly.
    Approx(Box<Value<f64>>),
}

impl<T> From<Shared<T>> for Value<T> {
    /// The derivation value as a language value (a scalar with no rational beside it; a
    /// record field by field, a closed form as an [`Value::Expression`]).
    fn from(v: Shared<T>) -> Self {
        match v {
            Shared::Record(fields) => Value::Record(
                fields
                    .into_iter()
                    .map(|(n, v)| (n, Value::from(v)))
                    .collect(),
            ),
            Shared::Formula(f, approx) => Value::Expression {
                plain: crate::render::plain(&f),
                latex: crate::render::latex(&f),
                approx,
            },
            v => Value::Trace(v, None),
        }
    }
}

impl<T> Value<T> {
    /// The number `x` (with no exact rational beside it).
    #[must_use]
    pub fn scalar(x: T) -> Self {
        Value::Trace(Shared::Scalar(x), None)
    }

    /// The number `x`, which is the rational `r` when `r` is given.
    #[must_use]
    pub fn scalar_with(x: T, r: Option<Rational>) -> Self {
        Value::Trace(Shared::Scalar(x), r)
    }

    /// The exact angle `a`.
    #[must_use]
    pub fn angle(a: Angle) -> Self {
        Value::Trace(Shared::Angle(a), None)
    }

    shared_constructors! {
        /// The vector `v`.
        vector([T; 3]) = Vector;
        /// The dual number `d`.
        dual(Dual<T>) = Dual;
        /// The quaternion `q`.
        quaternion(Quaternion<T>) = Quaternion;
        /// The dual quaternion `q`.
        dual_quaternion(DualQuaternion<T>) = DualQuaternion;
        /// The matrix `m`.
        matrix(Matrix<T>) = Matrix;
        /// The line `l`.
        line(Line<T>) = Line;
        /// The plane `p`.
        plane(Plane<T>) = Plane;
    }

    /// The derivation value this is, when it is one (not a record, closed form or
    /// approximation).
    #[must_use]
    pub fn shared(&self) -> Option<&Shared<T>> {
        match self {
            Value::Trace(v, _) => Some(v),
            _ => None,
        }
    }

    /// The number, when the value is one.
    #[must_use]
    pub fn as_scalar(&self) -> Option<&T> {
        match self {
            Value::Trace(Shared::Scalar(x), _) => Some(x),
            _ => None,
        }
    }

    /// The scalar's exact rational, when the value is a rational scalar.
    #[must_use]
    pub fn as_rational(&self) -> Option<&Rational> {
        match self {
            Value::Trace(Shared::Scalar(_), r) => r.as_ref(),
            _ => None,
        }
    }

    /// The angle, when the value is one.
    #[must_use]
    pub fn as_angle(&self) -> Option<Angle> {
        match self {
            Value::Trace(Shared::Angle(a), _) => Some(*a),
            _ => None,
        }
    }

    shared_accessors! {
        /// The vector, when the value is one.
        as_vector -> [T; 3] = Vector;
        /// The dual quaternion, when the value is one (not promoted: see
        /// [`to_dual_quaternion`](Self::to_dual_quaternion)).
        as_dual_quaternion -> DualQuaternion<T> = DualQuaternion;
        /// The matrix, when the value is one.
        as_matrix -> Matrix<T> = Matrix;
    }

    /// The rational r of the angle r·π, when the value is an angle.
    #[must_use]
    pub fn angle_multiple(&self) -> Option<Rational> {
        match self {
            Value::Trace(Shared::Angle(a), _) => Some(arith::angle_rational(*a)),
            Value::WideAngle(r) => Some(r.clone()),
            _ => None,
        }
    }

    /// Whether the value is a number, dual number, quaternion or dual quaternion.
    #[must_use]
    pub fn is_algebra(&self) -> bool {
        self.algebra_level().is_some()
    }

    /// Where the value sits among the algebra kinds: 0 scalar, 1 dual, 2 quaternion, 3 dual
    /// quaternion; `None` for vectors, angles and matrices.
    fn algebra_level(&self) -> Option<u8> {
        match self.shared()? {
            Shared::Scalar(_) => Some(0),
            Shared::Dual(_) => Some(1),
            Shared::Quaternion(_) => Some(2),
            Shared::DualQuaternion(_) => Some(3),
            _ => None,
        }
    }
}

/// What went wrong in an operation, before the evaluator puts it at a span.
pub(crate) type OpResult<T> = Result<T, OpError>;

/// An operation's error before it is put at a place: its kind, its message, and the library
/// error behind a math or limit error.
#[derive(Debug)]
pub(crate) struct OpError {
    kind: ErrorKind,
    message: String,
    source: Option<Box<crate::Error>>,
    /// The readings of an ambiguous operation (`\cdot` between a vector and a quaternion).
    readings: Vec<crate::language::error::AmbiguousReading>,
}

impl OpError {
    /// An error of `kind` saying `message`.
    pub(crate) fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        OpError {
            kind,
            message: message.into(),
            source: None,
            readings: Vec::new(),
        }
    }

    /// An operation that reads several ways: each reading's meaning, the line that picks it
    /// and its value (or why it has none).
    pub(crate) fn ambiguous(readings: Vec<crate::language::error::AmbiguousReading>) -> Self {
        OpError {
            readings,
            ..OpError::new(ErrorKind::Ambiguous, "")
        }
    }

    /// What went wrong.
    pub(crate) fn message(&self) -> &str {
        &self.message
    }

    /// The error at `span`.
    pub(crate) fn at(self, span: Span) -> LangError {
        if self.kind == ErrorKind::Ambiguous {
            return crate::language::error::ambiguous(span, self.readings);
        }
        let mut e = LangError::new(self.kind, span, self.message);
        e.source = self.source;
        e
    }
}

fn type_err<T>(message: impl Into<String>) -> OpResult<T> {
    Err(OpError::new(ErrorKind::Type, message))
}

fn math<T>(e: crate::Error) -> OpResult<T> {
    let kind = if matches!(e, crate::Error::LimitExceeded { .. }) {
        ErrorKind::Limit
    } else {
        ErrorKind::Math
    };
    Err(OpError {
        kind,
        message: e.to_string(),
        source: Some(Box::new(e)),
        readings: Vec::new(),
    })
}

/// Puts an operation's error at `span`.
pub(crate) fn at<T>(span: Span, r: OpResult<T>) -> Result<T, LangError> {
    r.map_err(|e| e.at(span))
}

/// The scalar capabilities the evaluator needs: exact ([`Real`](crate::Real),
/// [`Rational`]) or `f64`.
pub trait LangScalar:
    Trig + Sqrt + crate::Signed + crate::ToF64 + crate::formula::ToFormula + std::fmt::Debug
{
    /// The exact rational this value is, when it is one and the scalar is exact (`None` for
    /// `f64`).
    fn exact_rational(&self) -> Option<Rational>;

    /// `x` as this scalar when the scalar is `f64` (`None` for exact scalars: an `f64` result
    /// never silently becomes an exact value).
    fn from_f64(x: f64) -> Option<Self>;

    /// The value's exact plain text when the scalar can write it without building its formula
    /// (a [`Real`](crate::Real) of ℚ or ℚ(√p)): the same text as the formula's. `None`, the
    /// default, takes the formula.
    fn quick_plain(&self) -> Option<String> {
        None
    }
}

impl LangScalar for crate::Real {
    fn exact_rational(&self) -> Option<Rational> {
        self.to_rational()
    }

    fn from_f64(_: f64) -> Option<Self> {
        None
    }

    fn quick_plain(&self) -> Option<String> {
        crate::formula::quadratic_plain(self)
    }
}

impl LangScalar for Rational {
    fn exact_rational(&self) -> Option<Rational> {
        Some(self.clone())
    }

    fn from_f64(_: f64) -> Option<Self> {
        None
    }
}

impl LangScalar for f64 {
    fn exact_rational(&self) -> Option<Rational> {
        None
    }

    fn from_f64(x: f64) -> Option<Self> {
        Some(x)
    }
}

impl<T: LangScalar> Value<T> {
    /// The rational `r` as a scalar value.
    #[must_use]
    pub fn rational(r: Rational) -> Self {
        Value::Trace(Shared::Scalar(T::from_rational(&r)), Some(r))
    }

    /// The kind, as JSON names it: `scalar`, `angle`, `dual`, `vector`, `quaternion`,
    /// `dual_quaternion`, `matrix`, `line`, `plane`, `record`, `expression` (an approximation
    /// its value's kind).
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Trace(v, _) => v.kind(),
            Value::WideAngle(_) => "angle",
            Value::Record(_) => "record",
            Value::Expression { .. } => "expression",
            Value::Approx(v) => v.kind(),
        }
    }

    /// The kind in words, for messages (`a vector`, `a dual quaternion`).
    #[must_use]
    pub fn kind_words(&self) -> &'static str {
        match self {
            Value::Trace(v, _) => match v {
                Shared::Scalar(_) => "a number",
                Shared::Angle(_) => "an angle",
                Shared::Dual(_) => "a dual number",
                Shared::Vector(_) => "a vector",
                Shared::Point(_) => "a point",
                Shared::Quaternion(_) => "a quaternion",
                Shared::DualQuaternion(_) => "a dual quaternion",
                Shared::Matrix(_) => "a matrix",
                Shared::Line(_) => "a line",
                Shared::Plane(_) => "a plane",
                Shared::Record(_) => "a record",
                _ => "a closed-form expression",
            },
            Value::WideAngle(_) => "an angle",
            Value::Record(_) => "a record",
            Value::Expression { .. } => "a closed-form expression",
            Value::Approx(_) => "an f64 approximation",
        }
    }

    /// The scalar coefficients in their canonical order (a dual quaternion's
    /// `[1, i, j, k, ε, εi, εj, εk]`, a matrix row by row); empty for an angle.
    #[must_use]
    pub fn coefficients(&self) -> Vec<&T> {
        match self {
            Value::Trace(v, _) => v.coefficients(),
            Value::Record(fields) => fields.iter().flat_map(|(_, v)| v.coefficients()).collect(),
            Value::WideAngle(_) | Value::Expression { .. } | Value::Approx(_) => Vec::new(),
        }
    }

    /// The coefficients as `f64` (correctly rounded; an [`Value::Approx`] its own, an
    /// [`Value::Expression`] its approximation), in the order of
    /// [`coefficients`](Self::coefficients).
    #[must_use]
    pub fn f64_coefficients(&self) -> Vec<f64> {
        match self {
            Value::Approx(v) => v.f64_coefficients(),
            Value::Expression { approx, .. } => vec![*approx],
            Value::Record(fields) => fields
                .iter()
                .flat_map(|(_, v)| v.f64_coefficients())
                .collect(),
            Value::Trace(Shared::Angle(a), _) => {
                vec![crate::scalar::pi_fraction_to_f64(a.numer(), a.denom())]
            }
            // past 64 bits no f64 is computed (as `pi_fraction_to_f64` takes 64-bit parts)
            Value::WideAngle(_) => vec![f64::NAN],
            v => v.coefficients().iter().map(|c| c.to_f64()).collect(),
        }
    }

    /// The names of the coefficients, in the same order: `1 i j k ε εi εj εk` for a dual
    /// quaternion, `x y z` for a vector, `(row,col)` for a matrix.
    #[must_use]
    pub fn component_names(&self) -> Vec<String> {
        let s = |v: &[&str]| v.iter().map(|x| (*x).to_string()).collect();
        match self {
            Value::Trace(v, _) => match v {
                Shared::Dual(_) => s(&["1", "ε"]),
                Shared::Vector(_) | Shared::Point(_) => s(&["x", "y", "z"]),
                Shared::Quaternion(_) => s(&["1", "i", "j", "k"]),
                Shared::DualQuaternion(_) => s(&["1", "i", "j", "k", "ε", "εi", "εj", "εk"]),
                Shared::Matrix(m) => (0..m.rows())
                    .flat_map(|r| (0..m.cols()).map(move |c| format!("({},{})", r + 1, c + 1)))
                    .collect(),
                Shared::Line(_) => s(&[
                    "direction x",
                    "direction y",
                    "direction z",
                    "moment x",
                    "moment y",
                    "moment z",
                ]),
                Shared::Plane(_) => s(&["normal x", "normal y", "normal z", "offset"]),
                _ => s(&["value"]),
            },
            Value::Record(fields) => fields
                .iter()
                .flat_map(|(n, v)| {
                    v.component_names()
                        .into_iter()
                        .map(move |c| format!("{n} {c}"))
                })
                .collect(),
            Value::WideAngle(_) | Value::Expression { .. } | Value::Approx(_) => s(&["value"]),
        }
    }

    /// The value under the conjugate `kind`, when it has one (vectors, angles, matrices, lines
    /// and records do not): for a dual quaternion the three kinds of DESIGN.md §1; a quaternion
    /// is r + ε0 and a dual number a + bε a real quaternion each, so the kinds act on them alike.
    #[must_use]
    pub fn conjugate(&self, kind: crate::algebra::Conjugate) -> Option<Value<T>> {
        use crate::algebra::Conjugate as C;
        Some(match self.shared()? {
            Shared::Scalar(_) => self.clone(),
            Shared::Dual(d) => match kind {
                C::Quaternion => self.clone(),
                _ => Value::dual(d.conjugate()),
            },
            Shared::Quaternion(q) => match kind {
                C::Dual => self.clone(),
                _ => Value::quaternion(q.conjugate()),
            },
            Shared::DualQuaternion(q) => Value::dual_quaternion(q.conjugate(kind)),
            _ => return None,
        })
    }

    /// The value as a derivation step holds it: the value itself, a record field by field, a
    /// closed form as a [`Formula`](crate::trace::Value::Formula) symbol, an `f64`
    /// approximation as the symbol `≈ …` (never as an exact value); `None` for an angle past
    /// 64 bits, which no step holds.
    #[must_use]
    pub fn to_trace(&self) -> Option<Shared<T>> {
        use crate::formula::{Formula, Symbol};
        Some(match self {
            Value::Trace(v, _) => v.clone(),
            Value::WideAngle(_) => return None,
            Value::Record(fields) => Value::trace_record(fields),
            Value::Expression {
                plain,
                latex,
                approx,
            } => Shared::Formula(
                Formula::sym(Symbol::new(latex.clone(), plain.clone())),
                *approx,
            ),
            Value::Approx(_) => self.closed_symbol(),
        })
    }

    /// The value as a derivation holds what it has no value of its own for: the symbol of its
    /// printed forms, with its (first) `f64` coefficient.
    fn closed_symbol(&self) -> Shared<T> {
        use crate::formula::{Formula, Symbol};
        Shared::Formula(
            Formula::sym(Symbol::new(
                super::show::value_latex(self),
                super::show::value_plain(self),
            )),
            self.f64_coefficients().first().copied().unwrap_or(f64::NAN),
        )
    }

    /// A record as a derivation holds it (so that its value line and its step print alike);
    /// a field with no derivation value of its own (a wide angle) is its closed form.
    pub(crate) fn trace_record(fields: &[(String, Value<T>)]) -> Shared<T> {
        Shared::Record(
            fields
                .iter()
                .map(|(name, v)| {
                    (
                        name.clone(),
                        v.to_trace().unwrap_or_else(|| v.closed_symbol()),
                    )
                })
                .collect(),
        )
    }

    /// The data `get` takes from the value, or a type error at `span`: "`what` must be
    /// `expected`, not …".
    pub(crate) fn wanted<'a, X: Clone + 'a>(
        &'a self,
        get: impl FnOnce(&'a Self) -> Option<&'a X>,
        what: &str,
        expected: &str,
        span: Span,
    ) -> Result<X, LangError> {
        get(self).cloned().ok_or_else(|| {
            LangError::new(
                ErrorKind::Type,
                span,
                format!("{what} must be {expected}, not {}", self.kind_words()),
            )
        })
    }

    /// Whether the value is usable (an exact scalar past the field limits carries its error).
    pub(crate) fn check(&self) -> OpResult<()> {
        for c in self.coefficients() {
            if let Err(e) = c.check() {
                return math(e);
            }
        }
        Ok(())
    }

    /// The value as a dual quaternion, when it is an algebra value.
    #[must_use]
    pub fn to_dual_quaternion(&self) -> Option<DualQuaternion<T>> {
        Some(match self.shared()? {
            Shared::Scalar(x) => DualQuaternion::from_real(Quaternion::from_scalar(x.clone())),
            Shared::Dual(d) => DualQuaternion::new(
                Quaternion::from_scalar(d.real.clone()),
                Quaternion::from_scalar(d.dual.clone()),
            ),
            Shared::Quaternion(q) => DualQuaternion::from_real(q.clone()),
            Shared::DualQuaternion(q) => q.clone(),
            _ => return None,
        })
    }

    fn to_dual(&self) -> Option<Dual<T>> {
        match self.shared()? {
            Shared::Scalar(x) => Some(Dual::from_real(x.clone())),
            Shared::Dual(d) => Some(d.clone()),
            _ => None,
        }
    }

    /// The quaternion this value is (a number is a real quaternion); `None` for anything else.
    pub(crate) fn to_quaternion(&self) -> Option<Quaternion<T>> {
        match self.shared()? {
            Shared::Scalar(x) => Some(Quaternion::from_scalar(x.clone())),
            Shared::Quaternion(q) => Some(q.clone()),
            _ => None,
        }
    }

    /// The value promoted to `level` (see [`algebra_level`](Self::algebra_level)); the join of
    /// a dual number and a quaternion is a dual quaternion.
    fn promote(&self, level: u8) -> Option<Value<T>> {
        Some(match level {
            0 => self.clone(),
            1 => Value::dual(self.to_dual()?),
            2 => Value::quaternion(self.to_quaternion()?),
            _ => Value::dual_quaternion(self.to_dual_quaternion()?),
        })
    }

    fn join(a: u8, b: u8) -> u8 {
        if (a == 1 && b == 2) || (a == 2 && b == 1) {
            3
        } else {
            a.max(b)
        }
    }

    /// Both values at their common algebra level.
    fn promoted_pair(a: &Self, b: &Self) -> Option<(Value<T>, Value<T>)> {
        let level = Value::<T>::join(a.algebra_level()?, b.algebra_level()?);
        Some((a.promote(level)?, b.promote(level)?))
    }
}

#[cfg(test)]
mod tests;

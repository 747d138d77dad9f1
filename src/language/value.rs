//! The values of the language and their arithmetic: scalars, exact angles (rational multiples
//! of π), dual numbers, vectors, quaternions, dual quaternions and matrices, over any scalar.
//!
//! A scalar carries, beside its value, the exact rational it is when it is one (in every run,
//! also in `f64`), so that angles (`2*pi/5`) and integer exponents are decided the same way in
//! the exact run and in the `f64` cross-check.

use num_traits::{One, ToPrimitive, Zero};

use super::error::{ErrorKind, LangError};
use super::span::Span;
use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::scalar::{Rational, Sqrt, Trig};

mod shadow;

use shadow::{angle, rational_cos_sin, rational_sqrt, shadow_add, shadow_mul};

/// A value of the language over the scalar `T`.
#[derive(Clone, Debug, PartialEq)]
pub enum Value<T> {
    /// A number, with the exact rational it is when it is one.
    Scalar(T, Option<Rational>),
    /// The exact angle `r·π`.
    Angle(Rational),
    /// A dual number `a + bε`.
    Dual(Dual<T>),
    /// A vector `(x, y, z)`.
    Vector([T; 3]),
    /// A quaternion `w + xi + yj + zk`.
    Quaternion(Quaternion<T>),
    /// A dual quaternion `r + εd`.
    DualQuaternion(DualQuaternion<T>),
    /// A Plücker line: direction d and moment m = p × d.
    Line {
        /// The direction.
        direction: [T; 3],
        /// The moment.
        moment: [T; 3],
    },
    /// A plane n · x = offset.
    Plane {
        /// The normal n.
        normal: [T; 3],
        /// The offset.
        offset: T,
    },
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
    /// A matrix, row-major.
    Matrix {
        /// The number of rows.
        rows: usize,
        /// The number of columns.
        cols: usize,
        /// The entries, row by row.
        entries: Vec<T>,
    },
}

/// What went wrong in an operation, before the evaluator puts it at a span.
pub(crate) type OpResult<T> = Result<T, (ErrorKind, String)>;

fn type_err<T>(message: impl Into<String>) -> OpResult<T> {
    Err((ErrorKind::Type, message.into()))
}

fn math<T>(e: crate::Error) -> OpResult<T> {
    let kind = if matches!(e, crate::Error::LimitExceeded { .. }) {
        ErrorKind::Limit
    } else {
        ErrorKind::Math
    };
    Err((kind, e.to_string()))
}

/// Puts an operation's error at `span`.
pub(crate) fn at<T>(span: Span, r: OpResult<T>) -> Result<T, LangError> {
    r.map_err(|(kind, message)| LangError::new(kind, span, message))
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
        Value::Scalar(T::from_rational(&r), Some(r))
    }

    /// The kind, as JSON names it: `scalar`, `angle`, `dual`, `vector`, `quaternion`,
    /// `dual_quaternion`, `matrix`.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Scalar(..) => "scalar",
            Value::Angle(_) => "angle",
            Value::Dual(_) => "dual",
            Value::Vector(_) => "vector",
            Value::Quaternion(_) => "quaternion",
            Value::DualQuaternion(_) => "dual_quaternion",
            Value::Matrix { .. } => "matrix",
            Value::Line { .. } => "line",
            Value::Plane { .. } => "plane",
            Value::Record(_) => "record",
            Value::Expression { .. } => "expression",
            Value::Approx(v) => v.kind(),
        }
    }

    /// The kind in words, for messages (`a vector`, `a dual quaternion`).
    #[must_use]
    pub fn kind_words(&self) -> &'static str {
        match self {
            Value::Scalar(..) => "a number",
            Value::Angle(_) => "an angle",
            Value::Dual(_) => "a dual number",
            Value::Vector(_) => "a vector",
            Value::Quaternion(_) => "a quaternion",
            Value::DualQuaternion(_) => "a dual quaternion",
            Value::Matrix { .. } => "a matrix",
            Value::Line { .. } => "a line",
            Value::Plane { .. } => "a plane",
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
            Value::Scalar(x, _) => vec![x],
            Value::Angle(_) => Vec::new(),
            Value::Dual(d) => vec![&d.real, &d.dual],
            Value::Vector(v) => v.iter().collect(),
            Value::Quaternion(q) => q.coefficient_refs().to_vec(),
            Value::DualQuaternion(q) => q.coefficient_refs().to_vec(),
            Value::Matrix { entries, .. } => entries.iter().collect(),
            Value::Line { direction, moment } => direction.iter().chain(moment).collect(),
            Value::Plane { normal, offset } => normal.iter().chain([offset]).collect(),
            Value::Record(fields) => fields.iter().flat_map(|(_, v)| v.coefficients()).collect(),
            Value::Expression { .. } | Value::Approx(_) => Vec::new(),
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
            Value::Angle(r) => vec![angle_f64(r)],
            v => v.coefficients().iter().map(|c| c.to_f64()).collect(),
        }
    }

    /// The names of the coefficients, in the same order: `1 i j k ε εi εj εk` for a dual
    /// quaternion, `x y z` for a vector, `(row,col)` for a matrix.
    #[must_use]
    pub fn component_names(&self) -> Vec<String> {
        let s = |v: &[&str]| v.iter().map(|x| (*x).to_string()).collect();
        match self {
            Value::Scalar(..) | Value::Angle(_) => s(&["value"]),
            Value::Dual(_) => s(&["1", "ε"]),
            Value::Vector(_) => s(&["x", "y", "z"]),
            Value::Quaternion(_) => s(&["1", "i", "j", "k"]),
            Value::DualQuaternion(_) => s(&["1", "i", "j", "k", "ε", "εi", "εj", "εk"]),
            Value::Matrix { rows, cols, .. } => (0..*rows)
                .flat_map(|r| (0..*cols).map(move |c| format!("({},{})", r + 1, c + 1)))
                .collect(),
            Value::Line { .. } => s(&[
                "direction x",
                "direction y",
                "direction z",
                "moment x",
                "moment y",
                "moment z",
            ]),
            Value::Plane { .. } => s(&["normal x", "normal y", "normal z", "offset"]),
            Value::Record(fields) => fields
                .iter()
                .flat_map(|(n, v)| {
                    v.component_names()
                        .into_iter()
                        .map(move |c| format!("{n} {c}"))
                })
                .collect(),
            Value::Expression { .. } | Value::Approx(_) => s(&["value"]),
        }
    }

    /// The value under the conjugate `kind`, when it has one (vectors, angles, matrices, lines
    /// and records do not): for a dual quaternion the three kinds of DESIGN.md §1; a quaternion
    /// is r + ε0 and a dual number a + bε a real quaternion each, so the kinds act on them alike.
    #[must_use]
    pub fn conjugate(&self, kind: crate::algebra::Conjugate) -> Option<Value<T>> {
        use crate::algebra::Conjugate as C;
        Some(match self {
            Value::Scalar(..) => self.clone(),
            Value::Dual(d) => match kind {
                C::Quaternion => self.clone(),
                _ => Value::Dual(d.conjugate()),
            },
            Value::Quaternion(q) => match kind {
                C::Dual => self.clone(),
                _ => Value::Quaternion(q.conjugate()),
            },
            Value::DualQuaternion(q) => Value::DualQuaternion(q.conjugate(kind)),
            _ => return None,
        })
    }

    /// The value as a derivation value (a closed form as a [`Formula`](crate::trace::Value::Formula),
    /// a record field by field; `None` for an angle past 64 bits and an `f64` approximation).
    #[must_use]
    pub fn to_trace(&self) -> Option<crate::trace::Value<T>> {
        use crate::trace::Value as V;
        Some(match self {
            Value::Scalar(x, _) => V::Scalar(x.clone()),
            Value::Angle(r) => V::Angle {
                numer: r.numer().to_i64()?,
                denom: r.denom().to_i64()?,
            },
            Value::Dual(d) => V::Dual(d.clone()),
            Value::Vector(x) => V::Vector(x.clone()),
            Value::Quaternion(q) => V::Quaternion(q.clone()),
            Value::DualQuaternion(q) => V::DualQuaternion(q.clone()),
            Value::Matrix { cols, entries, .. } => {
                V::Matrix(entries.chunks((*cols).max(1)).map(<[T]>::to_vec).collect())
            }
            Value::Line { direction, moment } => V::Line {
                direction: direction.clone(),
                moment: moment.clone(),
            },
            Value::Plane { normal, offset } => V::Plane {
                normal: normal.clone(),
                offset: offset.clone(),
            },
            Value::Record(fields) => V::Record(
                fields
                    .iter()
                    .filter_map(|(name, v)| Some((name.clone(), v.to_trace()?)))
                    .collect(),
            ),
            Value::Expression {
                plain,
                latex,
                approx,
            } => V::Formula(
                crate::formula::Formula::sym(crate::formula::Symbol::new(
                    latex.clone(),
                    plain.clone(),
                )),
                *approx,
            ),
            // an f64 approximation is shown as what it is, `≈ …`, never as an exact value
            Value::Approx(v) => V::Formula(
                crate::formula::Formula::sym(crate::formula::Symbol::new(
                    super::show::value_latex(self),
                    super::show::value_plain(self),
                )),
                v.f64_coefficients().first().copied().unwrap_or(f64::NAN),
            ),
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

    /// Where the value sits among the algebra kinds: 0 scalar, 1 dual, 2 quaternion, 3 dual
    /// quaternion; `None` for vectors, angles and matrices.
    fn algebra_level(&self) -> Option<u8> {
        match self {
            Value::Scalar(..) => Some(0),
            Value::Dual(_) => Some(1),
            Value::Quaternion(_) => Some(2),
            Value::DualQuaternion(_) => Some(3),
            _ => None,
        }
    }

    /// The value as a dual quaternion, when it is an algebra value.
    #[must_use]
    pub fn to_dual_quaternion(&self) -> Option<DualQuaternion<T>> {
        Some(match self {
            Value::Scalar(x, _) => DualQuaternion::from_real(Quaternion::from_scalar(x.clone())),
            Value::Dual(d) => DualQuaternion::new(
                Quaternion::from_scalar(d.real.clone()),
                Quaternion::from_scalar(d.dual.clone()),
            ),
            Value::Quaternion(q) => DualQuaternion::from_real(q.clone()),
            Value::DualQuaternion(q) => q.clone(),
            _ => return None,
        })
    }

    fn to_dual(&self) -> Option<Dual<T>> {
        match self {
            Value::Scalar(x, _) => Some(Dual::from_real(x.clone())),
            Value::Dual(d) => Some(d.clone()),
            _ => None,
        }
    }

    fn to_quaternion(&self) -> Option<Quaternion<T>> {
        match self {
            Value::Scalar(x, _) => Some(Quaternion::from_scalar(x.clone())),
            Value::Quaternion(q) => Some(q.clone()),
            _ => None,
        }
    }

    /// The value promoted to `level` (see [`algebra_level`](Self::algebra_level)); the join of
    /// a dual number and a quaternion is a dual quaternion.
    fn promote(&self, level: u8) -> Option<Value<T>> {
        Some(match level {
            0 => self.clone(),
            1 => Value::Dual(self.to_dual()?),
            2 => Value::Quaternion(self.to_quaternion()?),
            _ => Value::DualQuaternion(self.to_dual_quaternion()?),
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

    /// The scalar's exact rational, when the value is a rational scalar.
    #[must_use]
    pub fn as_rational(&self) -> Option<&Rational> {
        match self {
            Value::Scalar(_, r) => r.as_ref(),
            _ => None,
        }
    }

    /// `-self`.
    #[must_use]
    pub fn neg(&self) -> Value<T> {
        match self {
            Value::Scalar(x, r) => Value::Scalar(-x.clone(), r.as_ref().map(|r| -r)),
            Value::Angle(r) => Value::Angle(-r),
            Value::Dual(d) => Value::Dual(-d.clone()),
            Value::Vector(v) => Value::Vector(v.clone().map(|x| -x)),
            Value::Quaternion(q) => Value::Quaternion(-q.clone()),
            Value::DualQuaternion(q) => Value::DualQuaternion(-q.clone()),
            Value::Matrix {
                rows,
                cols,
                entries,
            } => Value::Matrix {
                rows: *rows,
                cols: *cols,
                entries: entries.iter().map(|x| -x.clone()).collect(),
            },
            // a line with its direction reversed is the same line; a plane likewise
            Value::Line { direction, moment } => Value::Line {
                direction: direction.clone().map(|x| -x),
                moment: moment.clone().map(|x| -x),
            },
            Value::Plane { normal, offset } => Value::Plane {
                normal: normal.clone().map(|x| -x),
                offset: -offset.clone(),
            },
            Value::Record(fields) => {
                Value::Record(fields.iter().map(|(n, v)| (n.clone(), v.neg())).collect())
            }
            Value::Expression {
                plain,
                latex,
                approx,
            } => Value::Expression {
                plain: format!("-({plain})"),
                latex: format!("-\\left({latex}\\right)"),
                approx: -approx,
            },
            Value::Approx(v) => Value::Approx(Box::new(v.neg())),
        }
    }

    /// `self + rhs`.
    pub(crate) fn add(&self, rhs: &Self) -> OpResult<Value<T>> {
        match (self, rhs) {
            (Value::Angle(a), Value::Angle(b)) => angle(shadow_add(a, b)),
            (Value::Angle(a), other) | (other, Value::Angle(a)) => {
                if other.as_rational().is_some_and(Zero::is_zero) {
                    Ok(Value::Angle(a.clone()))
                } else {
                    type_err(format!(
                        "cannot add an angle (a multiple of π) and {}: the sum is not a rational \
                         multiple of π, and only those are exact values",
                        other.kind_words()
                    ))
                }
            }
            (Value::Vector(a), Value::Vector(b)) => {
                Ok(Value::Vector(zip3(a, b, |x, y| x.clone() + y)))
            }
            (
                Value::Matrix {
                    rows,
                    cols,
                    entries: a,
                },
                Value::Matrix {
                    rows: r2,
                    cols: c2,
                    entries: b,
                },
            ) if rows == r2 && cols == c2 => Ok(Value::Matrix {
                rows: *rows,
                cols: *cols,
                entries: a.iter().zip(b).map(|(x, y)| x.clone() + y).collect(),
            }),
            _ => {
                let Some((a, b)) = Value::promoted_pair(self, rhs) else {
                    return type_err(format!(
                        "cannot add {} and {}",
                        self.kind_words(),
                        rhs.kind_words()
                    ));
                };
                Ok(match (a, b) {
                    (Value::Scalar(x, r), Value::Scalar(y, s)) => {
                        let rs = r.zip(s).and_then(|(r, s)| shadow_add(&r, &s));
                        Value::Scalar(x + &y, rs)
                    }
                    (Value::Dual(x), Value::Dual(y)) => Value::Dual(x + y),
                    (Value::Quaternion(x), Value::Quaternion(y)) => Value::Quaternion(x + y),
                    (Value::DualQuaternion(x), Value::DualQuaternion(y)) => {
                        Value::DualQuaternion(x + y)
                    }
                    _ => return type_err("cannot add these values"),
                })
            }
        }
    }

    /// `self − rhs`.
    pub(crate) fn sub(&self, rhs: &Self) -> OpResult<Value<T>> {
        self.add(&rhs.neg())
    }

    /// `self · rhs` (quaternion products are not commutative: the order is kept).
    pub(crate) fn mul(&self, rhs: &Self) -> OpResult<Value<T>> {
        match (self, rhs) {
            (Value::Angle(a), other) | (other, Value::Angle(a)) => match other {
                Value::Angle(_) => type_err(
                    "cannot multiply two angles: π² is not an algebraic number; exact values \
                     use π only in angles (rational multiples of π such as 2*pi/5)",
                ),
                _ => match other.as_rational() {
                    Some(r) => angle(shadow_mul(a, r)),
                    None if matches!(other, Value::Scalar(..)) => type_err(
                        "an angle times an irrational number is not a rational multiple of π; \
                         exactdq's exact angles are rational multiples of π such as 23*pi/180",
                    ),
                    None => type_err(format!(
                        "cannot multiply an angle and {}",
                        other.kind_words()
                    )),
                },
            },
            (Value::Scalar(s, _), Value::Vector(v)) | (Value::Vector(v), Value::Scalar(s, _)) => {
                Ok(Value::Vector(v.clone().map(|x| x * s)))
            }
            (Value::Vector(_), Value::Vector(_)) => {
                type_err("cannot multiply two vectors; use dot(u, v) or cross(u, v)")
            }
            (
                Value::Scalar(s, _),
                Value::Matrix {
                    rows,
                    cols,
                    entries,
                },
            )
            | (
                Value::Matrix {
                    rows,
                    cols,
                    entries,
                },
                Value::Scalar(s, _),
            ) => Ok(Value::Matrix {
                rows: *rows,
                cols: *cols,
                entries: entries.iter().map(|x| x.clone() * s).collect(),
            }),
            (
                Value::Matrix {
                    rows,
                    cols,
                    entries: a,
                },
                Value::Matrix {
                    rows: r2,
                    cols: c2,
                    entries: b,
                },
            ) => {
                if cols != r2 {
                    return type_err(format!(
                        "cannot multiply a {rows}×{cols} matrix by a {r2}×{c2} matrix"
                    ));
                }
                let mut out = Vec::with_capacity(rows * c2);
                for i in 0..*rows {
                    for j in 0..*c2 {
                        let mut acc = T::zero();
                        for k in 0..*cols {
                            acc = acc + &a[i * cols + k].mul_ref(&b[k * c2 + j]);
                        }
                        out.push(acc);
                    }
                }
                Ok(Value::Matrix {
                    rows: *rows,
                    cols: *c2,
                    entries: out,
                })
            }
            // the common case of a chain: no promotion, so no copies of the operands
            (Value::DualQuaternion(x), Value::DualQuaternion(y)) => {
                Ok(Value::DualQuaternion(x * y))
            }
            _ => {
                let Some((a, b)) = Value::promoted_pair(self, rhs) else {
                    return type_err(format!(
                        "cannot multiply {} by {}",
                        self.kind_words(),
                        rhs.kind_words()
                    ));
                };
                Ok(match (a, b) {
                    (Value::Scalar(x, r), Value::Scalar(y, s)) => {
                        let rs = r.zip(s).and_then(|(r, s)| shadow_mul(&r, &s));
                        Value::Scalar(x.mul_ref(&y), rs)
                    }
                    (Value::Dual(x), Value::Dual(y)) => Value::Dual(&x * &y),
                    (Value::Quaternion(x), Value::Quaternion(y)) => Value::Quaternion(&x * &y),
                    (Value::DualQuaternion(x), Value::DualQuaternion(y)) => {
                        Value::DualQuaternion(&x * &y)
                    }
                    _ => return type_err("cannot multiply these values"),
                })
            }
        }
    }

    /// `self / rhs`: by a non-zero number or dual number, or an angle by an angle.
    pub(crate) fn div(&self, rhs: &Self) -> OpResult<Value<T>> {
        match (self, rhs) {
            (Value::Angle(a), Value::Angle(b)) => {
                if b.is_zero() {
                    return math(crate::Error::DivisionByZero {
                        what: "division by the angle 0".into(),
                    });
                }
                Ok(Value::rational(a / b))
            }
            // a fraction of rationals (every `p/q` written in a script): the quotient at once,
            // the same value as the product by the inverse below, without computing it in `T`
            (Value::Scalar(_, Some(p)), Value::Scalar(_, Some(q)))
                if !q.is_zero() && shadow::fits_product(p, q) =>
            {
                Ok(Value::rational(shadow::quotient(p, q)))
            }
            (_, Value::Scalar(..) | Value::Dual(_)) => {
                let inv = rhs.inv()?;
                match self {
                    Value::Angle(_) | Value::Vector(_) | Value::Matrix { .. } => {
                        if matches!(rhs, Value::Dual(_)) {
                            return type_err(format!(
                                "cannot divide {} by a dual number",
                                self.kind_words()
                            ));
                        }
                        self.mul(&inv)
                    }
                    _ => self.mul(&inv),
                }
            }
            (_, Value::Quaternion(_) | Value::DualQuaternion(_)) => type_err(format!(
                "division by {} is ambiguous (quaternion products do not commute): write \
                 a * inv(b) or inv(b) * a",
                rhs.kind_words()
            )),
            _ => type_err(format!(
                "cannot divide {} by {}",
                self.kind_words(),
                rhs.kind_words()
            )),
        }
    }

    /// The inverse of a number, dual number, quaternion or dual quaternion.
    pub(crate) fn inv(&self) -> OpResult<Value<T>> {
        let r = match self {
            Value::Scalar(x, r) => {
                if r.as_ref().is_some_and(Zero::is_zero) {
                    return math(crate::Error::DivisionByZero {
                        what: "the inverse of 0".into(),
                    });
                }
                x.try_inv()
                    .map(|v| Value::Scalar(v, r.as_ref().map(|r| r.recip())))
            }
            Value::Dual(d) => d.try_inverse().map(Value::Dual),
            Value::Quaternion(q) => q.try_inverse().map(Value::Quaternion),
            Value::DualQuaternion(q) => q.try_inverse().map(Value::DualQuaternion),
            other => return type_err(format!("{} has no inverse", capital(other.kind_words()))),
        };
        r.or_else(math)
    }

    /// `self ^ n` for an integer `n` (negative: a power of the inverse).
    pub(crate) fn pow(&self, n: i64) -> OpResult<Value<T>> {
        if n < 0 {
            return self.inv()?.pow(n.checked_neg().unwrap_or(i64::MAX));
        }
        match self {
            Value::Angle(_) if n == 1 => return Ok(self.clone()),
            Value::Angle(_) => {
                return type_err("a power of an angle is not an angle: π² is not algebraic");
            }
            Value::Vector(_) | Value::Matrix { .. } => {
                return type_err(format!("cannot take a power of {}", self.kind_words()));
            }
            _ => {}
        }
        let mut result: Value<T> = Value::rational(Rational::one())
            .promote(self.algebra_level().unwrap_or(0))
            .unwrap_or_else(|| Value::rational(Rational::one()));
        let mut base = self.clone();
        let mut e = n;
        while e > 0 {
            if e & 1 == 1 {
                result = result.mul(&base)?;
                result.check()?;
            }
            e >>= 1;
            if e > 0 {
                base = base.mul(&base)?;
                base.check()?;
            }
        }
        Ok(result)
    }

    /// The square root of a non-negative number.
    pub(crate) fn sqrt(&self) -> OpResult<Value<T>> {
        let Value::Scalar(x, r) = self else {
            return type_err(format!("sqrt takes a number, not {}", self.kind_words()));
        };
        let root = match x.try_sqrt() {
            Ok(v) => v,
            Err(e) => return math(e),
        };
        Ok(Value::Scalar(root, r.as_ref().and_then(rational_sqrt)))
    }

    /// `(cos, sin)` of an angle (or of the number 0).
    pub(crate) fn cos_sin(&self) -> OpResult<(Value<T>, Value<T>)> {
        let r = match self {
            Value::Angle(r) => r.clone(),
            Value::Scalar(_, Some(r)) if r.is_zero() => Rational::zero(),
            Value::Scalar(..) => {
                return type_err(
                    "cos and sin are exact only for rational multiples of π: write the angle \
                     with pi, e.g. cos(pi/3) or sin(23*pi/180)",
                );
            }
            other => {
                return type_err(format!(
                    "cos and sin take an angle, not {}",
                    other.kind_words()
                ));
            }
        };
        let (p, q) = angle_parts(&r)?;
        let (c, s) = match T::try_cos_sin_pi(p, q) {
            Ok(cs) => cs,
            Err(e) => return math(e),
        };
        let (rc, rs) = rational_cos_sin(&r);
        Ok((Value::Scalar(c, rc), Value::Scalar(s, rs)))
    }

    /// Compares exactly: the components that differ, as (component name, this value's
    /// coefficient, the other's). Values of different algebra kinds are compared at their
    /// common kind (a quaternion is a dual quaternion with dual part 0).
    pub(crate) fn differences<'a>(&'a self, other: &'a Self) -> OpResult<Vec<(String, T, T)>> {
        let (a, b) = match (self, other) {
            (Value::Angle(x), Value::Angle(y)) => {
                return Ok(if x == y {
                    Vec::new()
                } else {
                    let f = |r: &Rational| T::from_rational(r);
                    vec![("angle/π".into(), f(x), f(y))]
                });
            }
            (Value::Angle(x), Value::Scalar(y, r)) | (Value::Scalar(y, r), Value::Angle(x)) => {
                let both_zero = x.is_zero() && r.as_ref().is_some_and(Zero::is_zero);
                return if both_zero {
                    Ok(Vec::new())
                } else {
                    type_err(format!(
                        "cannot compare the angle {}·π with the number {}: π is transcendental, \
                         so they are never equal unless both are 0",
                        x,
                        y.describe()
                    ))
                };
            }
            (Value::Vector(_), Value::Vector(_))
            | (Value::Line { .. }, Value::Line { .. })
            | (Value::Plane { .. }, Value::Plane { .. }) => (self.clone(), other.clone()),
            (
                Value::Matrix { rows, cols, .. },
                Value::Matrix {
                    rows: r2, cols: c2, ..
                },
            ) => {
                if rows != r2 || cols != c2 {
                    return type_err(format!(
                        "cannot compare a {rows}×{cols} matrix with a {r2}×{c2} matrix"
                    ));
                }
                (self.clone(), other.clone())
            }
            _ => match Value::promoted_pair(self, other) {
                Some(pair) => pair,
                None => {
                    return type_err(format!(
                        "cannot compare {} with {}",
                        self.kind_words(),
                        other.kind_words()
                    ));
                }
            },
        };
        let names = a.component_names();
        Ok(a.coefficients()
            .into_iter()
            .zip(b.coefficients())
            .zip(names)
            .filter(|((x, y), _)| x != y)
            .map(|((x, y), n)| (n, x.clone(), y.clone()))
            .collect())
    }
}

/// r·π in `f64`, correctly rounded (NaN past 64 bits).
fn angle_f64(r: &Rational) -> f64 {
    match (r.numer().to_i64(), r.denom().to_i64()) {
        (Some(p), Some(q)) => crate::scalar::pi_fraction_to_f64(p, q),
        _ => f64::NAN,
    }
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map_or_else(String::new, |f| f.to_uppercase().chain(c).collect())
}

fn zip3<T: Clone>(a: &[T; 3], b: &[T; 3], f: impl Fn(&T, &T) -> T) -> [T; 3] {
    [f(&a[0], &b[0]), f(&a[1], &b[1]), f(&a[2], &b[2])]
}

/// `(p, q)` of the angle `r·π` as `i64`s.
pub(crate) fn angle_parts(r: &Rational) -> OpResult<(i64, i64)> {
    match (r.numer().to_i64(), r.denom().to_i64()) {
        (Some(p), Some(q)) => Ok((p, q)),
        _ => Err((
            ErrorKind::Limit,
            format!(
                "the angle {r}·π has a numerator or denominator past 64 bits; exact angles are \
                 p·π/q with p and q that fit in 64 bits"
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Real;

    fn q(n: i64, d: i64) -> Rational {
        crate::rational(n, d)
    }

    #[test]
    fn niven_table() {
        assert_eq!(rational_cos_sin(&q(1, 3)), (Some(q(1, 2)), None));
        assert_eq!(rational_cos_sin(&q(1, 6)), (None, Some(q(1, 2))));
        assert_eq!(rational_cos_sin(&q(-1, 2)), (Some(q(0, 1)), Some(q(-1, 1))));
        assert_eq!(rational_cos_sin(&q(7, 1)), (Some(q(-1, 1)), Some(q(0, 1))));
        assert_eq!(rational_cos_sin(&q(1, 5)), (None, None));
    }

    #[test]
    fn the_shadow_agrees_with_the_exact_value() {
        for (n, d) in [
            (0, 1),
            (1, 3),
            (1, 2),
            (2, 3),
            (5, 6),
            (7, 6),
            (-4, 3),
            (11, 6),
            (1, 4),
            (3, 7),
        ] {
            let (c, s) = Value::<Real>::Angle(q(n, d)).cos_sin().unwrap();
            for v in [c, s] {
                let Value::Scalar(x, r) = v else { panic!() };
                assert_eq!(x.to_rational(), r, "{n}/{d}");
            }
        }
    }

    #[test]
    fn promotion_joins_dual_numbers_and_quaternions() {
        let eps: Value<Real> = Value::Dual(Dual::epsilon());
        let i: Value<Real> = Value::Quaternion(Quaternion::i());
        let Value::DualQuaternion(p) = eps.mul(&i).unwrap() else {
            panic!()
        };
        assert_eq!(p, DualQuaternion::from_dual(Quaternion::i()));
    }

    #[test]
    fn angles_stay_exact_and_refuse_what_is_not_algebraic() {
        let pi: Value<f64> = Value::Angle(q(1, 1));
        let third = Value::<f64>::rational(q(1, 3));
        assert_eq!(pi.mul(&third).unwrap(), Value::Angle(q(1, 3)));
        assert!(pi.mul(&pi).is_err());
        assert!(pi.add(&third).is_err());
        assert_eq!(
            pi.div(&Value::Angle(q(1, 2))).unwrap().as_rational(),
            Some(&q(2, 1))
        );
    }

    #[test]
    fn powers_and_inverses() {
        let two = Value::<Real>::rational(q(2, 1));
        assert_eq!(two.pow(-3).unwrap().as_rational(), Some(&q(1, 8)));
        assert!(Value::<Real>::rational(q(0, 1)).inv().is_err());
        let i: Value<Real> = Value::Quaternion(Quaternion::i());
        assert_eq!(i.pow(2).unwrap(), Value::Quaternion(-Quaternion::one()));
    }
}

//! The crate's one error type.
//!
//! Every fallible operation in exactdq returns [`Error`]. Each variant carries the values that
//! went wrong, and its `Display` says what was wrong and how to fix it.

use std::fmt;

/// What went wrong, with the values involved.
///
/// Messages are written for the person who supplied the input: they name the value, the field
/// it was asked to live in, and what would make it work.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Error {
    /// A division by an exact zero.
    DivisionByZero {
        /// What was being divided (for example `"1/(0)"` or `"the scalar 0"`).
        what: String,
    },
    /// A value was asked for that does not lie in the scalar field in use.
    NotInField {
        /// The value, written out (for example `"cos(π/8)"`).
        value: String,
        /// The field that was asked (for example `"ℚ(√3)"`).
        field: String,
        /// What the value needs (for example `"√(2 + √2)"`).
        needs: String,
    },
    /// ℚ(√d) was asked for with a `d` that does not define a quadratic field.
    InvalidRadicand {
        /// The radicand.
        d: i64,
        /// Why it is refused and what to use instead.
        reason: String,
    },
    /// The square root of a negative number was asked for (the fields are real).
    NegativeSqrt {
        /// The value, written out.
        value: String,
    },
    /// An angle given as a rational multiple of π with a zero denominator.
    InvalidAngle {
        /// The angle as given.
        angle: String,
    },
    /// A rotation axis of length zero.
    ZeroAxis,
    /// A dual quaternion, quaternion or dual number with no inverse.
    NotInvertible {
        /// The value, written out.
        value: String,
        /// Why it has no inverse.
        reason: String,
    },
    /// A value that is required to be a unit (norm 1) is not.
    NotUnit {
        /// The value, written out.
        value: String,
    },
    /// A field or a value grew past the configured [`Limits`](crate::scalar::Limits).
    LimitExceeded {
        /// The value (or operation) that needed more.
        value: String,
        /// The field it lives in, or would have needed.
        field: String,
        /// The limit that was hit, with its current setting (`"field degree 128"`).
        limit: String,
        /// How much was needed (`"degree 256"`, `"2000000 bits"`).
        needed: String,
    },
    /// A polynomial given to define a number field is not irreducible over ℚ.
    ReduciblePolynomial {
        /// The polynomial, written out.
        poly: String,
        /// Its factorisation over ℚ, written out.
        factors: String,
    },
    /// A polynomial cannot define a real algebraic number (constant, zero, or without the
    /// requested real root).
    InvalidPolynomial {
        /// The polynomial, written out.
        poly: String,
        /// Why it is refused and what to do instead.
        reason: String,
    },
    /// Two values live in fields whose compositum this version cannot build.
    IncompatibleFields {
        /// The first field.
        first: String,
        /// The second field.
        second: String,
        /// Why, and what to do instead.
        reason: String,
    },
    /// An internal invariant did not hold; please report it as a bug.
    Internal {
        /// What was found.
        what: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::DivisionByZero { what } => {
                write!(f, "division by zero in {what}; the divisor is exactly 0")
            }
            Error::NotInField {
                value,
                field,
                needs,
            } => write!(
                f,
                "{value} is not in {field}; it needs {needs}. Use a scalar type whose field contains it"
            ),
            Error::InvalidRadicand { d, reason } => {
                write!(f, "ℚ(√{d}) is not a quadratic field: {reason}")
            }
            Error::NegativeSqrt { value } => write!(
                f,
                "square root of the negative number {value}: the fields are real, so it has no square root"
            ),
            Error::InvalidAngle { angle } => write!(
                f,
                "the angle {angle} has a zero denominator; write it as p·π/q with q ≠ 0"
            ),
            Error::ZeroAxis => write!(
                f,
                "the rotation axis is the zero vector, which has no direction; give a non-zero axis"
            ),
            Error::NotInvertible { value, reason } => {
                write!(f, "{value} has no inverse: {reason}")
            }
            Error::NotUnit { value } => write!(
                f,
                "{value} is not a unit (its norm is not 1); normalise it first"
            ),
            Error::LimitExceeded {
                value,
                field,
                limit,
                needed,
            } => write!(
                f,
                "{value} in {field} needs {needed}, past the limit of {limit}; raise it with \
                 Limits::set (or Limits::with for one computation), or keep the computation in \
                 a smaller field"
            ),
            Error::ReduciblePolynomial { poly, factors } => write!(
                f,
                "the polynomial {poly} is not irreducible over ℚ: {poly} = {factors}; give one \
                 irreducible factor instead"
            ),
            Error::InvalidPolynomial { poly, reason } => {
                write!(
                    f,
                    "the polynomial {poly} cannot define a real number: {reason}"
                )
            }
            Error::IncompatibleFields {
                first,
                second,
                reason,
            } => write!(f, "cannot combine values of {first} and {second}: {reason}"),
            Error::Internal { what } => write!(
                f,
                "internal error in exactdq: {what}; please report this as a bug"
            ),
        }
    }
}

impl std::error::Error for Error {}

/// A `Result` whose error is exactdq's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

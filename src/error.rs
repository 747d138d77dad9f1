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
        /// The value, written out (abbreviated when long).
        value: String,
        /// The field it lives in (for example `"ℚ(√2)"` or `"f64"`).
        field: String,
    },
    /// The square root of a rational whose square-free part exactdq cannot determine: beyond
    /// 64 bits a radicand is factored only by trial division with the primes below 10⁵ (and a
    /// test for a square cofactor), a fixed bound of this version, not one of the
    /// [`Limits`](crate::scalar::Limits).
    UnfactoredRadicand {
        /// The square root asked for, written out (abbreviated when long).
        value: String,
        /// The factor of the radicand that is left unfactored (abbreviated when long).
        cofactor: String,
        /// The bit length of that factor.
        bits: u64,
    },
    /// An angle `p·π/q` that cannot be made: a zero denominator, or a numerator or denominator
    /// that does not fit in 64 bits once reduced.
    InvalidAngle {
        /// The angle as given.
        angle: String,
        /// What is wrong with it and what to do, as the rest of a sentence that starts with the
        /// angle (`"has a zero denominator; write it as p·π/q with q ≠ 0"`).
        reason: String,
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
    /// A matrix given as a rigid motion is not one: its last row is not (0, 0, 0, 1), or its
    /// 3×3 block is not orthogonal, or has determinant −1 (a reflection).
    NotRigid {
        /// The matrix, written out (abbreviated when long).
        matrix: String,
        /// Which check failed, with the offending entry, and what a rigid motion needs.
        reason: String,
    },
    /// A line or plane that cannot be made: a zero direction or normal, a moment not
    /// orthogonal to the direction.
    Degenerate {
        /// What was asked for, with its inputs (`"the line through (1, 2, 3) with direction
        /// (0, 0, 0)"`).
        what: String,
        /// What is wrong and what to do, as the rest of a sentence that starts with `what`.
        reason: String,
    },
    /// A Plücker moment that is not perpendicular to its line's direction (a moment is
    /// p × u for a point p of the line, so m · u = 0).
    InvalidMoment {
        /// The direction u, written out.
        direction: String,
        /// The moment m, written out.
        moment: String,
        /// Their dot product m · u, which is not zero.
        dot: String,
    },
    /// An exact power qᵗ that exactdq cannot compute: the exponent is not an integer and the
    /// motion's angle is not a rational multiple of π, so cos and sin of t·θ/2 do not come from
    /// [`Trig`](crate::Trig).
    NoExactPower {
        /// The motion, written out.
        motion: String,
        /// The exponent t.
        exponent: String,
        /// Why, and what to do instead.
        reason: String,
    },
    /// A field or a value grew past the configured [`Limits`](crate::scalar::Limits) (or past
    /// a fixed bound of this version).
    LimitExceeded {
        /// The value (or operation) that needed more.
        value: String,
        /// The field it lives in, or would have needed.
        field: String,
        /// The limit that was hit, with its setting in force and the amount needed: a field
        /// of [`Limits`](crate::scalar::Limits) ([`Limit::Degree`],
        /// [`Limit::CoefficientBits`]), which the message then says how to raise, or a fixed
        /// bound of this version ([`Limit::is_fixed`]).
        limit: Limit,
        /// How much was needed, in words (`"degree 256"`, `"2000000 bits"`).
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
    /// A run passed its [`Budget`](crate::budget::Budget): it took longer than its time, its
    /// memory grew past its bound, or it was cancelled ([`crate::budget`]).
    BudgetExceeded {
        /// What was being computed, in words that follow "while" (`"factoring a polynomial
        /// over ℚ"`).
        what: String,
        /// Which bound, with its setting.
        exceeded: crate::budget::Exceeded,
    },
    /// An internal invariant did not hold; please report it as a bug.
    Internal {
        /// What was found.
        what: String,
    },
    /// An error met while computing something larger: `error` is what went wrong, `context`
    /// what was being computed (`"rotation by 23π/180 about (1, 2, 3)"`). The message is
    /// `"{context}: {error}"`; [`Error::root`] is the underlying error (also
    /// [`std::error::Error::source`]).
    Context {
        /// What was being computed, with its inputs.
        context: String,
        /// The error met.
        error: Box<Error>,
    },
}

/// Which bound an [`Error::LimitExceeded`] passed: the setting in force and, where it is
/// known, how much was needed, as numbers (the error's message says it in words).
///
/// Its `Display` is the limit as the message names it (`Limits::max_degree = 256`, or a fixed
/// bound followed by `(fixed)`).
///
/// # Examples
/// ```
/// use exactdq::scalar::{Limits, Real};
/// use exactdq::{Error, Limit};
/// let tight = Limits { max_degree: 2, ..Limits::current() };
/// let e = Limits::with(tight, || (Real::sqrt_of(2) + Real::sqrt_of(3)).check()).unwrap_err();
/// let Error::LimitExceeded { limit, .. } = e.root() else { panic!("{e}") };
/// assert_eq!(*limit, Limit::Degree { needed: Some(4), max: 2 });
/// assert_eq!(limit.to_string(), "Limits::max_degree = 2");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Limit {
    /// [`Limits::max_degree`](crate::scalar::Limits::max_degree): a field of degree `needed`
    /// over ℚ was needed (for a compositum, at most `needed`; `None` when the degree does not
    /// fit in a `usize`), past the setting `max`.
    Degree {
        /// The degree needed, when it fits in a `usize`.
        needed: Option<usize>,
        /// The setting in force.
        max: usize,
    },
    /// [`Limits::max_coefficient_bits`](crate::scalar::Limits::max_coefficient_bits): a
    /// numerator, denominator or working precision of `needed` bits was needed (`None` when
    /// only "more than `max`" is known), past the setting `max`.
    CoefficientBits {
        /// The bits needed, when known.
        needed: Option<u64>,
        /// The setting in force.
        max: u64,
    },
    /// A fixed bound of this version: the factorisation of a polynomial over ℚ tries at most
    /// `max` subsets of its `modular_factors` modular factors when recombining them.
    RecombinationSubsets {
        /// How many modular factors there were to recombine.
        modular_factors: usize,
        /// The bound.
        max: u64,
    },
    /// A fixed bound of this version: an exact integer power qⁿ needs |n| ≤ `max`
    /// ([`MAX_EXACT_EXPONENT`](crate::geometry::MAX_EXACT_EXPONENT)).
    ExactExponent {
        /// |n|.
        needed: u64,
        /// The bound.
        max: u64,
    },
}

impl Limit {
    /// Whether this is a fixed bound of this version rather than one of the
    /// [`Limits`](crate::scalar::Limits), which can be raised.
    #[must_use]
    pub fn is_fixed(&self) -> bool {
        !matches!(self, Limit::Degree { .. } | Limit::CoefficientBits { .. })
    }

    /// The setting in force, whichever limit this is.
    #[must_use]
    pub fn max(&self) -> u64 {
        match *self {
            Limit::Degree { max, .. } => max as u64,
            Limit::CoefficientBits { max, .. }
            | Limit::RecombinationSubsets { max, .. }
            | Limit::ExactExponent { max, .. } => max,
        }
    }

    /// The bound without the `(fixed)` mark: the part of the message after "the bound of".
    fn bound(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Limit::Degree { max, .. } => write!(f, "Limits::max_degree = {max}"),
            Limit::CoefficientBits { max, .. } => {
                write!(f, "Limits::max_coefficient_bits = {max}")
            }
            Limit::RecombinationSubsets { max, .. } => write!(f, "{max} recombination subsets"),
            Limit::ExactExponent { max, .. } => {
                write!(f, "|n| ≤ {max} for exact integer powers")
            }
        }
    }
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.bound(f)?;
        if self.is_fixed() {
            write!(f, " (fixed)")?;
        }
        Ok(())
    }
}

/// A limit equals the text its `Display` writes (`Limits::max_degree = 256`).
impl PartialEq<str> for Limit {
    fn eq(&self, other: &str) -> bool {
        /// Consumes the expected text while the limit writes itself, failing at a difference.
        struct Rest<'a>(&'a str);
        impl fmt::Write for Rest<'_> {
            fn write_str(&mut self, s: &str) -> fmt::Result {
                self.0 = self.0.strip_prefix(s).ok_or(fmt::Error)?;
                Ok(())
            }
        }
        let mut rest = Rest(other);
        fmt::write(&mut rest, format_args!("{self}")).is_ok() && rest.0.is_empty()
    }
}

impl Error {
    /// [`Error::InvalidAngle`] for `p·π/0`.
    pub(crate) fn zero_denominator(p: i64) -> Error {
        Error::InvalidAngle {
            angle: format!("{p}π/0"),
            reason: "has a zero denominator; write it as p·π/q with q ≠ 0".into(),
        }
    }

    /// This error as met while computing `context` (see [`Error::Context`]).
    ///
    /// # Examples
    /// ```
    /// use exactdq::Error;
    /// let e = Error::ZeroAxis.context("the rotation of the example");
    /// assert_eq!(e.root(), &Error::ZeroAxis);
    /// assert!(e.to_string().starts_with("the rotation of the example: the rotation axis"));
    /// ```
    pub fn context(self, context: impl Into<String>) -> Error {
        Error::Context {
            context: context.into(),
            error: Box::new(self),
        }
    }

    /// The underlying error, without any [`Error::Context`] around it: match on this to
    /// tell the kinds of error apart.
    pub fn root(&self) -> &Error {
        match self {
            Error::Context { error, .. } => error.root(),
            other => other,
        }
    }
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
            Error::NegativeSqrt { value, field } => write!(
                f,
                "square root of the negative number {value} of {field}: the fields are real, \
                 so it has no square root"
            ),
            Error::UnfactoredRadicand {
                value,
                cofactor,
                bits,
            } => write!(
                f,
                "{value}: the square-free part of the radicand could not be determined, because \
                 exactdq factors radicands completely only up to 64 bits and beyond that only \
                 divides out the primes below 100000 and a square, which leaves the {bits}-bit \
                 factor {cofactor} unfactored. This bound is fixed (it is not one of the Limits): give a \
                 radicand whose part beyond 64 bits is a square (√(2⁹⁰·3) is 2⁴⁵·√3), or define \
                 the root by its polynomial, Real::root_of(x² − n, 1)"
            ),
            Error::InvalidAngle { angle, reason } => write!(f, "the angle {angle} {reason}"),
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
            Error::NotRigid { matrix, reason } => {
                write!(f, "the matrix {matrix} is not a rigid motion: {reason}")
            }
            Error::Degenerate { what, reason } => write!(f, "{what} {reason}"),
            Error::InvalidMoment {
                direction,
                moment,
                dot,
            } => write!(
                f,
                "the moment {moment} is not perpendicular to the direction {direction} (their dot \
                 product is {dot}, not 0): a Plücker moment is p × u for a point p of the line; \
                 give that, or give a point of the line instead"
            ),
            Error::NoExactPower {
                motion,
                exponent,
                reason,
            } => write!(
                f,
                "qᵗ for t = {exponent} and the motion q = {motion} cannot be computed exactly: \
                 {reason}"
            ),
            Error::LimitExceeded {
                value,
                field,
                limit,
                needed,
            } => {
                struct Bound<'a>(&'a Limit);
                impl fmt::Display for Bound<'_> {
                    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                        self.0.bound(f)
                    }
                }
                if limit.is_fixed() {
                    write!(
                        f,
                        "{value} in {field} needs {needed}, past the bound of {}, which is \
                         fixed in this version (it is not one of the Limits); keep the \
                         computation smaller",
                        Bound(limit)
                    )
                } else {
                    write!(
                        f,
                        "{value} in {field} needs {needed}, past the limit {limit}; raise it \
                         with Limits::set (or Limits::with for one computation), or keep the \
                         computation in a smaller field"
                    )
                }
            }
            Error::BudgetExceeded { what, exceeded } => match exceeded {
                crate::budget::Exceeded::Time { max } => write!(
                    f,
                    "the run took longer than its time budget of {} while {what}; give it \
                     more time (Budget::time), or keep the computation in smaller fields",
                    crate::budget::seconds(*max)
                ),
                crate::budget::Exceeded::Memory { used, max } => write!(
                    f,
                    "the run needed {} more memory, past its budget of {}, while {what}; \
                     give it more memory (Budget::memory), or keep the computation in \
                     smaller fields",
                    crate::budget::bytes(*used),
                    crate::budget::bytes(*max)
                ),
                crate::budget::Exceeded::Cancelled => {
                    write!(f, "the run was cancelled while {what}")
                }
            },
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
            Error::Context { context, error } => write!(f, "{context}: {error}"),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Context { error, .. } => Some(error.as_ref()),
            _ => None,
        }
    }
}

/// A `Result` whose error is exactdq's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

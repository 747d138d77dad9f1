//! The f64 cross-check: the same generic algorithm, run on an exact field and on `f64`, must
//! agree once the exact result is rounded. The one module that compares exact values with
//! their `f64` twins, for the paper's derivation and for the language alike.
//!
//! [`Coefficients`] flattens any value (scalar, vector, quaternion, dual quaternion) into its
//! coefficients as `f64` — correctly rounded for exact values — and [`cross_check`] compares an
//! exact value with its floating-point twin and reports the largest absolute error.
//! [`F64Check`] does the same for every value of a program (`exactdq --check-f64`): the
//! language hands it each value's coefficients as a [`Compared`], and it reports the largest
//! error per value, or why the check cannot be made.

use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::scalar::{Quadratic, Rational, ToF64};

/// A value with a fixed list of scalar coefficients, each convertible to `f64`.
pub trait Coefficients {
    /// The coefficients as `f64`, in the value's canonical order (for a dual quaternion
    /// `[1, i, j, k, ε, εi, εj, εk]`).
    fn coefficients_f64(&self) -> Vec<f64>;
}

macro_rules! scalar_coefficients {
    ($($t:ty),*) => {$(
        impl Coefficients for $t {
            fn coefficients_f64(&self) -> Vec<f64> {
                vec![self.to_f64()]
            }
        }
    )*};
}
scalar_coefficients!(f64, Rational, crate::scalar::Real);

impl<const D: i64> Coefficients for Quadratic<D> {
    fn coefficients_f64(&self) -> Vec<f64> {
        vec![self.to_f64()]
    }
}

impl<X: Coefficients, const N: usize> Coefficients for [X; N] {
    fn coefficients_f64(&self) -> Vec<f64> {
        self.iter()
            .flat_map(Coefficients::coefficients_f64)
            .collect()
    }
}

impl<T: Coefficients> Coefficients for Dual<T> {
    fn coefficients_f64(&self) -> Vec<f64> {
        [&self.real, &self.dual]
            .into_iter()
            .flat_map(Coefficients::coefficients_f64)
            .collect()
    }
}

impl<T: Coefficients> Coefficients for Quaternion<T> {
    fn coefficients_f64(&self) -> Vec<f64> {
        [&self.w, &self.x, &self.y, &self.z]
            .into_iter()
            .flat_map(Coefficients::coefficients_f64)
            .collect()
    }
}

impl<T: Coefficients> Coefficients for DualQuaternion<T> {
    fn coefficients_f64(&self) -> Vec<f64> {
        let mut c = self.real.coefficients_f64();
        c.extend(self.dual.coefficients_f64());
        c
    }
}

/// The outcome of comparing an exact value with an `f64` computation of the same thing.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossCheck {
    /// The exact value's coefficients, correctly rounded to `f64`.
    pub exact: Vec<f64>,
    /// The `f64` computation's coefficients.
    pub float: Vec<f64>,
    /// The largest absolute difference between the two (`inf` if the shapes differ or a value
    /// is not finite).
    pub max_abs_error: f64,
    /// The index of the coefficient where it occurs.
    pub worst: usize,
}

impl CrossCheck {
    /// Whether the largest absolute error is at most `tolerance`.
    pub fn agrees_within(&self, tolerance: f64) -> bool {
        self.max_abs_error <= tolerance
    }
}

impl std::fmt::Display for CrossCheck {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "f64 cross-check: {} coefficients, largest absolute error {:.3e} (coefficient {})",
            self.exact.len(),
            self.max_abs_error,
            self.worst
        )
    }
}

/// Compares an exact value with the `f64` result of the same computation.
///
/// # Examples
/// ```
/// use exactdq::check::cross_check;
/// use exactdq::{Q3, rational};
/// let exact = [Q3::new(rational(1, 3), rational(1, 1))]; // 1/3 + √3
/// let float = [1.0 / 3.0 + 3f64.sqrt()];
/// let report = cross_check(&exact, &float);
/// assert!(report.agrees_within(1e-15));
/// ```
pub fn cross_check<E: Coefficients + ?Sized, F: Coefficients + ?Sized>(
    exact: &E,
    float: &F,
) -> CrossCheck {
    let exact = exact.coefficients_f64();
    let float = float.coefficients_f64();
    let (max_abs_error, worst) = if exact.len() == float.len() {
        largest_error(exact.iter().copied().zip(float.iter().copied()))
    } else {
        (f64::INFINITY, 0)
    };
    CrossCheck {
        exact,
        float,
        max_abs_error,
        worst,
    }
}

/// The largest absolute difference over the pairs `(exact, float)` (a NaN difference counts as
/// infinite) and the index of the first pair where it occurs (0 when there is none).
fn largest_error(pairs: impl Iterator<Item = (f64, f64)>) -> (f64, usize) {
    let (mut largest, mut worst) = (0.0_f64, 0);
    for (i, (e, f)) in pairs.enumerate() {
        let d = (e - f).abs();
        let d = if d.is_nan() { f64::INFINITY } else { d };
        if d > largest {
            largest = d;
            worst = i;
        }
    }
    (largest, worst)
}

/// One value of a program as [`F64Check::compare`] sees it: the exact value's coefficients
/// rounded to `f64`, the `f64` run's, and what the caller knows of their kinds.
#[derive(Clone, Debug, PartialEq)]
pub struct Compared {
    /// How a message names the value (`` `x` ``, `value 3`).
    pub what: String,
    /// The exact value's coefficients, correctly rounded.
    pub exact: Vec<f64>,
    /// The `f64` run's coefficients.
    pub float: Vec<f64>,
    /// Whether the two values are of the same kind (a vector and a vector).
    pub same_kind: bool,
    /// Whether an infinite exact coefficient is a closed form's ∞ (a record's pitch) rather
    /// than an overflow, so that an equal infinity in the `f64` run is no error.
    pub symbolic: bool,
}

/// The largest absolute error of each value's `f64` run, in the order of the values; no
/// errors and a [`failure`](Self::failure) when the `f64` run failed or produced different
/// values.
///
/// # Examples
/// ```
/// use exactdq::check::{Compared, F64Check};
/// let value = |exact: Vec<f64>, float: Vec<f64>| Compared {
///     what: "`x`".into(), exact, float, same_kind: true, symbolic: false,
/// };
/// let check = F64Check::compare([value(vec![0.5, 1.0], vec![0.5, 1.0 + 1e-16]), value(vec![2.0], vec![2.0])]);
/// assert_eq!((check.errors.len(), check.failure.as_deref()), (2, None));
/// assert!(check.max() < 1e-15);
/// let overflow = F64Check::compare([value(vec![f64::INFINITY], vec![1.0])]);
/// assert_eq!(
///     overflow.failure.as_deref(),
///     Some("`x`: the exact value is beyond the range of f64 (it rounds to inf)")
/// );
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct F64Check {
    /// Per value: the largest absolute error over its coefficients.
    pub errors: Vec<f64>,
    /// Why the check could not be made, when it could not.
    pub failure: Option<String>,
}

impl F64Check {
    /// A check that could not be made, for the reason `why`.
    #[must_use]
    pub fn failed(why: impl Into<String>) -> F64Check {
        F64Check {
            errors: Vec::new(),
            failure: Some(why.into()),
        }
    }

    /// Compares each value's exact coefficients with its `f64` run's. Equal values
    /// (infinities too, for a [`symbolic`](Compared::symbolic) value) are no error; a value of
    /// another kind or length, or one beyond the range of `f64`, is a reason the check cannot
    /// be made, said as such, never a NaN.
    #[must_use]
    pub fn compare(values: impl IntoIterator<Item = Compared>) -> F64Check {
        let mut errors = Vec::new();
        for v in values {
            if v.exact.len() != v.float.len() || !v.same_kind {
                return F64Check::failed("the f64 run produced values of other kinds");
            }
            let mut pairs = Vec::with_capacity(v.exact.len());
            for (&x, &y) in v.exact.iter().zip(&v.float) {
                if x == y && (x.is_finite() || v.symbolic) {
                    continue;
                }
                if !x.is_finite() || !y.is_finite() {
                    let why = if x.is_finite() {
                        format!("the f64 run gave {y} where the exact value is {x}")
                    } else {
                        format!("the exact value is beyond the range of f64 (it rounds to {x})")
                    };
                    return F64Check::failed(format!("{}: {why}", v.what));
                }
                pairs.push((x, y));
            }
            errors.push(largest_error(pairs.into_iter()).0);
        }
        F64Check {
            errors,
            failure: None,
        }
    }

    /// The largest error over all values.
    #[must_use]
    pub fn max(&self) -> f64 {
        self.errors
            .iter()
            .copied()
            .fold(0.0, |m, d| if d.is_nan() || d > m { d } else { m })
    }
}

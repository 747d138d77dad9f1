//! The f64 cross-check: the same generic algorithm, run on an exact field and on `f64`, must
//! agree once the exact result is rounded.
//!
//! [`Coefficients`] flattens any value (scalar, vector, quaternion, dual quaternion) into its
//! coefficients as `f64` — correctly rounded for exact values — and [`cross_check`] compares an
//! exact value with its floating-point twin and reports the largest absolute error.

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
    let mut max_abs_error = if exact.len() == float.len() {
        0.0
    } else {
        f64::INFINITY
    };
    let mut worst = 0;
    for (i, (e, f)) in exact.iter().zip(&float).enumerate() {
        let d = (e - f).abs();
        let d = if d.is_nan() { f64::INFINITY } else { d };
        if d > max_abs_error {
            max_abs_error = d;
            worst = i;
        }
    }
    CrossCheck {
        exact,
        float,
        max_abs_error,
        worst,
    }
}

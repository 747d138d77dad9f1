//! Making a drifted `f64` dual quaternion a unit again, properly: the real part unit *and* the
//! dual part orthogonal to it.

use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::{Error, Result};

/// The unit dual quaternion nearest the non-zero `f64` dual quaternion `alpha = r + εd`,
/// as `f64` allows: r' = r/|r| and d' = (d − (r̂·d) r̂)/|r| with r̂ = r/|r|, so that
/// |r'| = 1 **and** r' · d' = 0 (the dual part of the norm, r d̄ + d r̄, vanishes).
///
/// After a long chain of `f64` products a motion drifts off the unit dual quaternions in both
/// ways. Dividing both parts by |r| — the common mistake — mends only the first: r · d keeps its
/// drift, and then α ξ α̃ is no longer a point (its scalar ε part is not zero) and the
/// translation 2 d r̄ is off. This is the division by the dual-number magnitude
/// ‖α‖ = |r| + ε (r·d)/|r|, as [`normalize`](super::normalize) does, written for `f64`: the
/// part of d along r̂ is removed twice (the second pass removes what the first one's rounding
/// left), the parts are scaled by their largest coefficient first so that no square overflows,
/// and |r'|² − 1 and r' · d' are then a few units in the last place (below 10⁻¹⁵ for
/// |d| ≤ 1). The rotation is r̂ unchanged; the translation is the component of 2 d r̄
/// that a unit motion can have.
///
/// # Errors
/// [`Error::NotInvertible`] when the real part is zero or a coefficient is NaN or infinite.
///
/// # Examples
/// ```
/// use exactdq::geometry::normalize_f64;
/// use exactdq::DualQuaternion;
/// // a drifted rotation about z followed by a shift: |r| ≠ 1 and r · d ≠ 0
/// let a = DualQuaternion::from_coefficients([0.6001, 0.0, 0.0, 0.7999, 0.0002, 0.5, 0.3, 0.0]);
/// let u = normalize_f64(&a)?;
/// assert!((u.real.norm_squared() - 1.0).abs() < 1e-15);
/// assert!(u.real.dot(&u.dual).abs() < 1e-15);
/// // dividing by |r| alone leaves the dual part off
/// let n = a.real.norm_squared().sqrt();
/// let naive = DualQuaternion::new(a.real.scale(&(1.0 / n)), a.dual.scale(&(1.0 / n)));
/// assert!(naive.real.dot(&naive.dual).abs() > 1e-5);
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn normalize_f64(alpha: &DualQuaternion<f64>) -> Result<DualQuaternion<f64>> {
    let c = alpha.coefficients();
    let refuse = |reason: &str| Error::NotInvertible {
        value: format!(
            "the dual quaternion ({})",
            c.map(|x| x.to_string()).join(", ")
        ),
        reason: reason.to_owned(),
    };
    if c.iter().any(|x| !x.is_finite()) {
        return Err(refuse(
            "a coefficient is NaN or infinite, so it has no magnitude to divide by",
        ));
    }
    let largest = alpha
        .real
        .coefficients()
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    if largest == 0.0 {
        return Err(refuse(
            "its real part is zero, so it has no magnitude to divide by",
        ));
    }
    // scaled by the largest coefficient, |r|² lies in [1, 4]: no overflow, no underflow
    let (r, d) = (
        alpha.real.scale(&largest.recip()),
        alpha.dual.scale(&largest.recip()),
    );
    let inv = r.norm_squared().sqrt().recip();
    let (r, mut d) = (r.scale(&inv), d.scale(&inv));
    for _ in 0..2 {
        let along = r.dot(&d);
        d = Quaternion::from_coefficients(std::array::from_fn(|i| {
            d.coefficients()[i] - along * r.coefficients()[i]
        }));
    }
    let out = DualQuaternion::new(r, d);
    if out.coefficients().iter().any(|x| !x.is_finite()) {
        return Err(refuse("its magnitude is not a finite f64"));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Angle, normalize, rotation, translation};

    /// A small deterministic generator (a linear congruential one), values in [−1, 1).
    fn uniform(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    #[test]
    fn random_drifted_motions_become_units_and_the_naive_way_does_not() {
        let mut state = 7;
        for case in 0..200 {
            let axis = [0; 3].map(|_| uniform(&mut state));
            let angle = Angle::pi_fraction(1 + case % 11, 7).unwrap();
            let r = rotation(axis, angle).unwrap();
            let m = &translation([0; 3].map(|_| uniform(&mut state))) * &r;
            // drift every coefficient by up to 10⁻⁸
            let drifted = DualQuaternion::from_coefficients(
                m.coefficients().map(|c| c + 1e-8 * uniform(&mut state)),
            );
            let u = normalize_f64(&drifted).unwrap();
            assert!(
                (u.real.norm_squared() - 1.0).abs() <= 1e-15,
                "{case}: {u:?}"
            );
            assert!(u.real.dot(&u.dual).abs() <= 1e-15, "{case}: {u:?}");
            let n = drifted.real.norm_squared().sqrt();
            let naive = drifted.scale(&n.recip());
            assert!(naive.real.dot(&naive.dual).abs() > 1e-12, "{case}");
            // the generic division by the dual-number magnitude agrees
            let generic = normalize(&drifted).unwrap();
            for (a, b) in u.coefficients().iter().zip(generic.coefficients()) {
                assert!((a - b).abs() < 1e-14, "{case}: {a} {b}");
            }
            // and the motion moved by at most the drift
            for (a, b) in u.coefficients().iter().zip(m.coefficients()) {
                assert!((a - b).abs() < 1e-7, "{case}");
            }
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let zero =
            DualQuaternion::<f64>::from_coefficients([0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        assert!(matches!(
            normalize_f64(&zero),
            Err(Error::NotInvertible { .. })
        ));
        let nan = DualQuaternion::from_coefficients([1.0, f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert!(normalize_f64(&nan).unwrap_err().to_string().contains("NaN"));
        let huge =
            DualQuaternion::from_coefficients([1e300, 1e300, 0.0, 0.0, 0.0, 1e300, 0.0, 0.0]);
        let u = normalize_f64(&huge).unwrap();
        assert!((u.real.norm_squared() - 1.0).abs() <= 1e-15);
        assert!(u.real.dot(&u.dual).abs() <= 1e-15 * u.dual.norm_squared().sqrt());
    }
}

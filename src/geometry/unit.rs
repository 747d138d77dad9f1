//! Inverses and normalisation of dual quaternions, traced.

use super::names;
use crate::algebra::{Dual, DualQuaternion};
use crate::error::{Error, Result};
use crate::formula::{Accent, Formula, Symbol};
use crate::scalar::{Field, Sqrt};
use crate::trace::{Label, Names, NoTrace, Operation, Step, Trace, Value};

/// The inverse α⁻¹ = ᾱ (α ᾱ)⁻¹ ([`DualQuaternion::try_inverse`]).
///
/// # Errors
/// As [`DualQuaternion::try_inverse`]: when the real part of `alpha` is zero.
///
/// # Examples
/// ```
/// use exactdq::geometry::{inverse, translation};
/// use exactdq::{DualQuaternion, rational};
/// let t = translation([rational(2, 1), rational(0, 1), rational(0, 1)]);
/// assert_eq!(&t * &inverse(&t)?, DualQuaternion::identity());
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn inverse<T: Field>(alpha: &DualQuaternion<T>) -> Result<DualQuaternion<T>> {
    inverse_with(alpha, &names::INVERSE, &mut NoTrace)
}

/// [`inverse`], recording the norm `N = α · ᾱ` and `α⁻¹ = ᾱ · N⁻¹ = …` (`names`: α⁻¹ from α).
///
/// # Errors
/// As [`inverse`].
pub fn inverse_with<T: Field>(
    alpha: &DualQuaternion<T>,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    let (input, norm) = traced_norm(alpha, names, trace);
    let inv = alpha.try_inverse_from_norm(&norm)?;
    trace.step(|| {
        let bar = input.with_accent(Accent::Bar).formula();
        over_step(names, Operation::Inverse, bar, names::N, &inv)
    });
    Ok(inv)
}

/// Computes the norm `N = α · ᾱ` of `alpha` and records it; returns α's label with it.
fn traced_norm<'n, T: Field>(
    alpha: &DualQuaternion<T>,
    names: &'n Names<1>,
    trace: &mut impl Trace<T>,
) -> (&'n Label, Dual<T>) {
    let [input] = &names.inputs;
    let norm = alpha.norm();
    trace.step(|| {
        let rule = Formula::dot([input.formula(), input.with_accent(Accent::Bar).formula()]);
        dual_step(names::N, Operation::Norm, rule, &norm).with_inputs([input.clone()])
    });
    (input, norm)
}

/// The step `out = left · d⁻¹ = value` of the operation `op`, from the input in `names` and `d`.
fn over_step<T: Clone>(
    names: &Names<1>,
    op: Operation,
    left: Formula,
    d: Symbol,
    value: &DualQuaternion<T>,
) -> Step<T> {
    let rule = Formula::dot([
        left,
        Formula::pow(Formula::sym(d.clone()), Formula::int(-1)),
    ]);
    let [input] = &names.inputs;
    Step::new(names.out.clone(), op, Value::DualQuaternion(value.clone()))
        .with_rule(rule)
        .with_inputs([input.clone(), Label::new(d)])
}

/// The step `name = rule = value` of `op`, for an intermediate dual number.
fn dual_step<T: Clone>(name: Symbol, op: Operation, rule: Formula, value: &Dual<T>) -> Step<T> {
    Step::new(Label::new(name), op, Value::Dual(value.clone())).with_rule(rule)
}

/// The unit dual quaternion α / ‖α‖, where ‖α‖ = √(α ᾱ) is the dual-number magnitude: for
/// α ᾱ = a + bε, ‖α‖ = √a + b/(2√a) ε.
///
/// A unit `alpha` is returned as it is (the magnitude is exactly 1).
///
/// # Errors
/// [`Error::NotInvertible`] when the real part of `alpha` is zero; the scalar's square-root
/// error when √a is not in the field.
///
/// # Examples
/// ```
/// use exactdq::geometry::{normalize, translation};
/// use exactdq::rational;
/// let t = translation([rational(2, 1), rational(0, 1), rational(0, 1)]);
/// let twice = t.scale(&rational(2, 1));
/// assert_eq!(normalize(&twice)?, t);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn normalize<T: Sqrt>(alpha: &DualQuaternion<T>) -> Result<DualQuaternion<T>> {
    normalize_with(alpha, &names::NORMALIZE, &mut NoTrace)
}

/// [`normalize`], recording the norm `N = α · ᾱ`, the magnitude `M = √N` and the result
/// `α_u = α · M⁻¹` (`names`: the result from α).
///
/// # Errors
/// As [`normalize`].
pub fn normalize_with<T: Sqrt>(
    alpha: &DualQuaternion<T>,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    let (input, norm) = traced_norm(alpha, names, trace);
    if alpha.real.is_zero() || norm.real.is_zero() {
        return Err(Error::NotInvertible {
            value: format!(
                "the dual quaternion ({})",
                alpha.coefficient_refs().map(|c| c.describe()).join(", ")
            ),
            reason: "its real part is zero, so it has no magnitude to divide by".to_owned(),
        });
    }
    // √(a + bε) = √a + b/(2√a) ε
    let root = norm.real.try_sqrt()?;
    let magnitude = Dual::new(root.clone(), norm.dual.try_div(&root.double())?);
    trace.step(|| {
        let rule = Formula::sqrt(Formula::sym(names::N));
        dual_step(names::M, Operation::Magnitude, rule, &magnitude)
            .with_inputs([Label::new(names::N)])
    });
    // (s + tε)⁻¹ = 1/s − t/s² ε
    let s_inv = root.try_inv()?;
    let inv = Dual::new(s_inv.clone(), -(magnitude.dual.mul_ref(&s_inv) * &s_inv));
    let unit = alpha.scale_dual(&inv);
    trace.step(|| {
        over_step(
            names,
            Operation::Normalisation,
            input.formula(),
            names::M,
            &unit,
        )
    });
    Ok(unit)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::{Q3, rational};
    use crate::trace::Derivation;

    #[test]
    fn normalising_scales_to_a_unit_and_is_traced() {
        let q = |n, d| Q3::from(rational(n, d));
        let z = || q(0, 1);
        // 2·(rotation by π about x) followed by a translation, scaled by 3: not a unit
        let a = DualQuaternion::from_coefficients([z(), q(3, 1), z(), z(), z(), z(), q(6, 1), z()]);
        let mut d = Derivation::new();
        let u = normalize_with(&a, &names::NORMALIZE, &mut d).unwrap();
        assert!(u.is_unit());
        assert_eq!(u, normalize(&a).unwrap());
        let ops: Vec<_> = d.steps().iter().map(|s| s.operation).collect();
        assert_eq!(
            ops,
            [
                Operation::Norm,
                Operation::Magnitude,
                Operation::Normalisation
            ]
        );
        let inv = inverse(&a).unwrap();
        assert_eq!(&a * &inv, DualQuaternion::identity());
        assert!(normalize(&DualQuaternion::<Q3>::zero()).is_err());
    }
}

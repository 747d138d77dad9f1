//! Points as dual quaternions: X = (x, y, z) ↦ ξ = 1 + ε(x i + y j + z k), and back.

use super::{Vector3, names};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::formula::{Formula, Symbol};
use crate::scalar::Ring;
use crate::trace::{Names, NoTrace, Operation, Step, Trace, Value};

/// The dual quaternion ξ = 1 + ε(x i + y j + z k) of the point `(x, y, z)`.
///
/// # Examples
/// ```
/// use exactdq::geometry::{point, point_coords};
/// use exactdq::{rational, Rational};
/// let xi = point([rational(4, 1), rational(2, 1), rational(2, 1)]);
/// assert_eq!(xi.coefficients()[5], rational(4, 1)); // the εi slot
/// assert_eq!(point_coords(&xi), [rational(4, 1), rational(2, 1), rational(2, 1)]);
/// ```
#[inline]
pub fn point<T: Ring>(p: Vector3<T>) -> DualQuaternion<T> {
    point_with(p, &names::POINT, &mut NoTrace)
}

/// [`point`], recording the step `ξ = 1 + ε(X₁ i + X₂ j + X₃ k) = …` (`names`: ξ from X).
#[inline]
pub fn point_with<T: Ring>(
    p: Vector3<T>,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> DualQuaternion<T> {
    let [x, y, z] = p;
    let xi = DualQuaternion::new(Quaternion::one(), Quaternion::pure(x, y, z));
    trace.step(|| {
        let [input] = &names.inputs;
        let c = |n| input.component(n);
        let rule = Formula::sum([
            Formula::one(),
            Formula::Product(vec![
                Formula::sym(Symbol::EPSILON),
                Formula::group(Formula::quaternion(Formula::zero(), c(1), c(2), c(3))),
            ]),
        ]);
        Step::new(
            names.out.clone(),
            Operation::Point,
            Value::DualQuaternion(xi.clone()),
        )
        .with_rule(rule)
        .with_inputs([input.clone()])
    });
    xi
}

/// The point `(x, y, z)` read back from the εi, εj, εk slots of ξ.
///
/// The other slots are not looked at; [`is_point`] checks that they are those of a point.
#[inline]
pub fn point_coords<T: Clone>(xi: &DualQuaternion<T>) -> Vector3<T> {
    point_coords_with(xi, &names::READ_BACK, &mut NoTrace)
}

/// [`point_coords`], recording the step `X̃ = […]` read back from `ξ̃` (`names`: X̃ from ξ̃).
#[inline]
pub fn point_coords_with<T: Clone>(
    xi: &DualQuaternion<T>,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> Vector3<T> {
    let p = xi.dual.vector();
    trace.step(|| {
        Step::new(
            names.out.clone(),
            Operation::ReadBack,
            Value::Point(p.clone()),
        )
        .with_inputs(names.inputs.clone())
    });
    p
}

/// Whether `xi` has the form 1 + ε(x i + y j + z k) of a point (exactly, for exact scalars).
pub fn is_point<T: Ring>(xi: &DualQuaternion<T>) -> bool {
    xi.real == Quaternion::one() && xi.dual.w.is_zero()
}

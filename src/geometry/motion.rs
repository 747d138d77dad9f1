//! Translations, composition, rotation about an axis through a point, and moving points.

use super::{Angle, Vector3, check_all, names, rotation_with};
use crate::algebra::{Conjugate, DualQuaternion, Quaternion};
use crate::error::{Error, Result};
use crate::formula::{Accent, Formula, Symbol};
use crate::scalar::{Field, Ring, Sqrt, Trig};
use crate::trace::{Label, Names, NoTrace, Operation, Step, Trace, Value};

/// The translation by `v`: α_t = 1 + ε(v₁/2 i + v₂/2 j + v₃/2 k).
///
/// # Examples
/// ```
/// use exactdq::geometry::translation;
/// use exactdq::{rational, Rational};
/// let a_t = translation([rational(-3, 1), rational(-2, 1), rational(-1, 1)]);
/// assert_eq!(a_t.dual.vector(), [rational(-3, 2), rational(-1, 1), rational(-1, 2)]);
/// ```
#[inline]
pub fn translation<T: Field>(v: Vector3<T>) -> DualQuaternion<T> {
    translation_with(v, &names::TRANSLATION, &mut NoTrace)
}

/// [`translation`], recording `α_t = 1 + ε(v₁/2 i + v₂/2 j + v₃/2 k) = …` (`names`: α_t from v).
#[inline]
pub fn translation_with<T: Field>(
    v: Vector3<T>,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> DualQuaternion<T> {
    let [x, y, z] = v;
    // all eight coefficients share one denominator, so products with it take the fast path
    let alpha = DualQuaternion::new(
        Quaternion::one(),
        Quaternion::new(T::zero(), x.half(), y.half(), z.half()),
    )
    .normalized();
    trace.step(|| {
        let [input] = &names.inputs;
        let half = |n| Formula::frac(input.component(n), Formula::int(2));
        let rule = translation_rule(half);
        Step::new(
            names.out.clone(),
            Operation::Translation,
            Value::DualQuaternion(alpha.clone()),
        )
        .with_rule(rule)
        .with_inputs([input.clone()])
    });
    alpha
}

/// The product `a · b` of two dual quaternions (the operator `&a * &b`), as a traced step:
/// `a` on the left. As motions, `a · b` is "first `b`, then `a`"; [`first_then`] takes the
/// motions in the order they happen.
///
/// # Examples
/// ```
/// use exactdq::geometry::{first_then, product, translation};
/// use exactdq::rational;
/// let a = translation([rational(1, 1), rational(0, 1), rational(0, 1)]);
/// let b = translation([rational(0, 1), rational(2, 1), rational(0, 1)]);
/// assert_eq!(product(&a, &b), &a * &b);
/// assert_eq!(product(&a, &b), first_then(&b, &a)); // a · b: first b, then a
/// ```
#[inline]
pub fn product<T: Ring>(a: &DualQuaternion<T>, b: &DualQuaternion<T>) -> DualQuaternion<T> {
    product_with(a, b, &names::PRODUCT, &mut NoTrace)
}

/// [`product`], recording `γ = α · β = …` (`names`: the result from `[a, b]`).
#[inline]
pub fn product_with<T: Ring>(
    a: &DualQuaternion<T>,
    b: &DualQuaternion<T>,
    names: &Names<2>,
    trace: &mut impl Trace<T>,
) -> DualQuaternion<T> {
    let out = a * b;
    trace.step(|| {
        let [la, lb] = &names.inputs;
        Step::new(
            names.out.clone(),
            Operation::Product,
            Value::DualQuaternion(out.clone()),
        )
        .with_rule(Formula::dot([la.formula(), lb.formula()]))
        .with_inputs(names.inputs.clone())
    });
    out
}

/// The motion "first `first`, then `then`": the product `then · first`.
///
/// The arguments come in the order the motions happen, and the name says it:
/// `first_then(a, b)` is b · a, because a later motion multiplies on the left (it acts on the
/// point that the earlier one has already moved: b (a ξ ã) b̃ = (b a) ξ (b a)~). So the
/// paper's "rotate, then translate" is `first_then(&α_r, &α_t)` = α_t · α_r. For the product in
/// the order it is written, a · b, use [`product`] or `&a * &b`.
///
/// # Examples
/// A quarter turn about z, then a shift by (1, 0, 0), takes (1, 0, 0) to (0, 1, 0) and then to
/// (1, 1, 0); the other order gives (2, 0, 0) and then (0, 2, 0):
/// ```
/// use exactdq::geometry::{first_then, rotation, transform_point, translation, Angle};
/// use exactdq::Real;
/// let r = |n: i64| Real::from(n);
/// let turn = rotation([r(0), r(0), r(1)], Angle::frac_pi::<1, 2>())?;
/// let shift = translation([r(1), r(0), r(0)]);
/// let m = first_then(&turn, &shift);
/// assert_eq!(m, &shift * &turn);
/// assert_eq!(transform_point(&m, [r(1), r(0), r(0)])?, [r(1), r(1), r(0)]);
/// let other = first_then(&shift, &turn);
/// assert_eq!(transform_point(&other, [r(1), r(0), r(0)])?, [r(0), r(2), r(0)]);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn first_then<T: Ring>(
    first: &DualQuaternion<T>,
    then: &DualQuaternion<T>,
) -> DualQuaternion<T> {
    first_then_with(first, then, &names::FIRST_THEN, &mut NoTrace)
}

/// [`first_then`], recording `α = α₂ · α₁ = …` (`names`: the result from `[first, then]`,
/// in the order the motions happen; the rule shows the product, the later motion on the left).
///
/// # Examples
/// ```
/// use exactdq::geometry::{first_then_with, names, translation};
/// use exactdq::trace::Derivation;
/// use exactdq::rational;
/// let a = translation([rational(1, 1), rational(0, 1), rational(0, 1)]);
/// let b = translation([rational(0, 1), rational(2, 1), rational(0, 1)]);
/// let mut d = Derivation::new();
/// let m = first_then_with(&a, &b, &names::FIRST_THEN, &mut d);
/// assert_eq!(m, &b * &a);
/// assert_eq!(
///     d.latex_fragments(),
///     [r"\alpha = \alpha_2 \cdot \alpha_1 = 1 + \frac{1}{2}\varepsilon i + \varepsilon j"]
/// );
/// ```
#[inline]
pub fn first_then_with<T: Ring>(
    first: &DualQuaternion<T>,
    then: &DualQuaternion<T>,
    names: &Names<2>,
    trace: &mut impl Trace<T>,
) -> DualQuaternion<T> {
    let out = then * first;
    trace.step(|| {
        let [l_first, l_then] = &names.inputs;
        Step::new(
            names.out.clone(),
            Operation::Composition,
            Value::DualQuaternion(out.clone()),
        )
        .with_rule(Formula::dot([l_then.formula(), l_first.formula()]))
        .with_inputs(names.inputs.clone())
    });
    out
}

/// The accent a book puts on each conjugate: ᾱ (first kind), α̂ (second), α̃ (third).
#[must_use]
pub(crate) fn conjugate_accent(kind: Conjugate) -> Accent {
    match kind {
        Conjugate::Quaternion => Accent::Bar,
        Conjugate::Dual => Accent::Hat,
        Conjugate::Combined => Accent::Tilde,
    }
}

/// The conjugate of the given kind ([`DualQuaternion::conjugate`]), as a traced step.
#[inline]
pub fn conjugate<T: Ring>(kind: Conjugate, alpha: &DualQuaternion<T>) -> DualQuaternion<T> {
    conjugate_with(kind, alpha, &names::CONJUGATE, &mut NoTrace)
}

/// [`conjugate`], recording the step with the operation `Conjugate(kind)`. When the result's
/// label is not the kind's own accent over the input (a book calls the value something else),
/// the rule shows the conjugate actually taken: `\hat{\alpha}_t = \tilde{\alpha}_t = …`.
///
/// # Examples
/// The paper's α̂_t, which is the combined conjugate of α_t:
/// ```
/// use exactdq::algebra::Conjugate;
/// use exactdq::geometry::{conjugate_with, translation};
/// use exactdq::paper::labels::{ALPHA_T, ALPHA_T_HAT};
/// use exactdq::trace::{Derivation, Names, Operation};
/// use exactdq::rational;
/// let alpha_t = translation([rational(-3, 1), rational(-2, 1), rational(-1, 1)]);
/// let names = Names::new(ALPHA_T_HAT, [ALPHA_T]);
/// let mut d = Derivation::new();
/// let hat = conjugate_with(Conjugate::Combined, &alpha_t, &names, &mut d);
/// assert_eq!(hat, alpha_t); // for a translation r̄ − εd̄ = 1 + εd
/// assert_eq!(d.steps()[0].operation, Operation::Conjugate(Conjugate::Combined));
/// assert_eq!(
///     d.latex_fragments()[0],
///     r"\hat{\alpha}_t = \tilde{\alpha}_t = 1 - \frac{3}{2}\varepsilon i - \varepsilon j - \frac{1}{2}\varepsilon k"
/// );
/// ```
#[inline]
pub fn conjugate_with<T: Ring>(
    kind: Conjugate,
    alpha: &DualQuaternion<T>,
    names: &Names<1>,
    trace: &mut impl Trace<T>,
) -> DualQuaternion<T> {
    let out = alpha.conjugate(kind);
    trace.step(|| {
        let [input] = &names.inputs;
        let accent = conjugate_accent(kind);
        let taken = match input.accent() {
            None => input.with_accent(accent).formula(),
            Some(_) => Formula::accent(accent, Formula::group(input.formula())),
        };
        let step = Step::new(
            names.out.clone(),
            Operation::Conjugate(kind),
            Value::DualQuaternion(out.clone()),
        )
        .with_inputs([input.clone()]);
        if taken == names.out.formula() {
            step
        } else {
            step.with_rule(taken)
        }
    });
    out
}

/// The rotation by `angle` about the axis `u` through the point `p` (the paper's Remark 3):
/// translate(p) · rotate(u, angle) · translate(−p).
///
/// # Errors
/// As [`rotation`](super::rotation).
///
/// # Examples
/// A half turn about the vertical line through (1, 0, 0) takes the origin to (2, 0, 0):
/// ```
/// use exactdq::geometry::{rotation_about, transform_point, Angle};
/// use exactdq::{rational, Rational};
/// let z = |n| rational(n, 1);
/// let m = rotation_about([z(0), z(0), z(1)], Angle::pi_fraction(1, 1)?, [z(1), z(0), z(0)])?;
/// assert_eq!(transform_point(&m, [z(0), z(0), z(0)])?, [z(2), z(0), z(0)]);
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn rotation_about<T: Trig + Sqrt>(
    u: Vector3<T>,
    angle: Angle,
    p: Vector3<T>,
) -> Result<DualQuaternion<T>> {
    rotation_about_with(u, angle, p, &names::ROTATION_ABOUT, &mut NoTrace)
}

/// [`rotation_about`], recording the steps (`names`: the result from u, φ and p): the rotation
/// about the axis through the origin `α_r` (after `û` when the axis is not a unit vector, as
/// [`rotation_with`]), the translations `α_p` by p and `α_{−p}` by −p, then
/// `α = α_p · α_r · α_{−p} = …` (first −p, then the rotation, then p).
///
/// # Errors
/// As [`rotation_about`].
///
/// # Examples
/// ```
/// use exactdq::geometry::{names, rotation_about, rotation_about_with, Angle};
/// use exactdq::trace::Derivation;
/// use exactdq::{rational, Rational};
/// let z = |n| rational(n, 1);
/// let (u, p) = ([z(0), z(0), z(1)], [z(1), z(0), z(0)]);
/// let mut d = Derivation::new();
/// let m = rotation_about_with(u.clone(), Angle::pi_fraction(1, 1)?, p.clone(), &names::ROTATION_ABOUT, &mut d)?;
/// assert_eq!(m, rotation_about(u, Angle::pi_fraction(1, 1)?, p)?);
/// let names: Vec<String> = d.steps().iter().map(|s| s.label.id()).collect();
/// assert_eq!(names, ["alpha_r", "alpha_p", "alpha_minus_p", "alpha"]);
/// assert_eq!(d.latex_fragments()[3], r"\alpha = \alpha_p \cdot \alpha_r \cdot \alpha_{-p} = -\varepsilon j + k");
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn rotation_about_with<T: Trig + Sqrt>(
    u: Vector3<T>,
    angle: Angle,
    p: Vector3<T>,
    names: &Names<3>,
    trace: &mut impl Trace<T>,
) -> Result<DualQuaternion<T>> {
    let [l_u, l_phi, l_p] = &names.inputs;
    // the labels of the steps inside, made only when they are recorded
    let inner = trace.enabled().then(|| {
        let l_r = Label::sub(names::ALPHA, names::SUB_R);
        let l_there = Label::sub(names::ALPHA, names::SUB_P);
        (
            Names::new(l_r, [l_u.clone(), l_phi.clone()]),
            Names::new(l_there, [l_p.clone()]),
            Label::sub(names::ALPHA, names::SUB_MINUS_P),
        )
    });
    let (r_names, there_names) = match &inner {
        Some((r, there, _)) => (r, there),
        None => (&names::ROTATION, &names::TRANSLATION),
    };
    let context = {
        let (u, p) = (u.clone(), p.clone());
        move |e| {
            super::in_context(e, || {
                format!(
                    "rotation by {angle} about {} through {}",
                    super::vector_text(&u),
                    super::vector_text(&p)
                )
            })
        }
    };
    let r = rotation_with(u, angle, r_names, trace)?;
    let back = translation(p.clone().map(|c| -c));
    let there = translation_with(p, there_names, trace);
    let m = &(&there * &r) * &back;
    check_all(m.coefficient_refs()).map_err(context)?;
    if let Some((r_names, there_names, l_back)) = &inner {
        let (l_r, l_there) = (&r_names.out, &there_names.out);
        trace.step(|| {
            let minus_half = |n| Formula::frac(l_p.component(n), Formula::int(2)).negate();
            Step::new(
                l_back.clone(),
                Operation::Translation,
                Value::DualQuaternion(back.clone()),
            )
            .with_rule(translation_rule(minus_half))
            .with_inputs([l_p.clone()])
        });
        trace.step(|| {
            Step::new(
                names.out.clone(),
                Operation::Composition,
                Value::DualQuaternion(m.clone()),
            )
            .with_rule(Formula::dot([
                l_there.formula(),
                l_r.formula(),
                l_back.formula(),
            ]))
            .with_inputs([l_back.clone(), l_r.clone(), l_there.clone()])
        });
    }
    Ok(m)
}

/// The motion `alpha` applied to the dual quaternion `xi`: the sandwich α ξ α̃, `alpha` on
/// both sides (on the right as its combined, third-kind conjugate α̃ = r̄ − εd̄), `xi` in the
/// middle. For a unit α and a point ξ ([`point`](super::point)) it is the moved point.
///
/// The motion comes first, then what it moves, as in every `transform*` function
/// ([`transform_point`], [`transform_line`](super::transform_line),
/// [`transform_plane`](super::transform_plane)) and in the language's `transform(q, p)`. Moving
/// by a, then by b, is `transform(&first_then(&a, &b), &xi)` =
/// `transform(&b, &transform(&a, &xi))`.
///
/// # Examples
/// ```
/// use exactdq::geometry::{first_then, point, point_coords, rotation, transform, translation, Angle};
/// use exactdq::Real;
/// let r = |n: i64| Real::from(n);
/// let turn = rotation([r(0), r(0), r(1)], Angle::frac_pi::<1, 2>())?;
/// let shift = translation([r(1), r(0), r(0)]);
/// let xi = point([r(1), r(0), r(0)]);
/// let moved = transform(&first_then(&turn, &shift), &xi);
/// assert_eq!(moved, transform(&shift, &transform(&turn, &xi)));
/// assert_eq!(point_coords(&moved), [r(1), r(1), r(0)]);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn transform<T: Ring>(alpha: &DualQuaternion<T>, xi: &DualQuaternion<T>) -> DualQuaternion<T> {
    transform_with(alpha, xi, &names::TRANSFORM, &mut NoTrace)
}

/// [`transform`], recording two steps (`names`: ξ̃ from `[α, ξ]`): the combined conjugate
/// `α̃`, then `ξ̃ = α · ξ · α̃ = …` ([`sandwich_with`]).
///
/// # Examples
/// ```
/// use exactdq::geometry::{names, point, transform, transform_with, translation};
/// use exactdq::trace::Derivation;
/// use exactdq::rational;
/// let t = translation([rational(2, 1), rational(0, 1), rational(0, 1)]);
/// let xi = point([rational(1, 1), rational(1, 1), rational(0, 1)]);
/// let mut d = Derivation::new();
/// let moved = transform_with(&t, &xi, &names::TRANSFORM, &mut d);
/// assert_eq!(moved, transform(&t, &xi));
/// assert_eq!(
///     d.latex_fragments(),
///     [
///         r"\tilde{\alpha} = 1 + \varepsilon i", // for a translation, α itself
///         r"\tilde{\xi} = \alpha \cdot \xi \cdot \tilde{\alpha} = 1 + 3\varepsilon i + \varepsilon j",
///     ]
/// );
/// ```
#[inline]
pub fn transform_with<T: Ring>(
    alpha: &DualQuaternion<T>,
    xi: &DualQuaternion<T>,
    names: &Names<2>,
    trace: &mut impl Trace<T>,
) -> DualQuaternion<T> {
    let [l_alpha, l_xi] = &names.inputs;
    let conj_names = if trace.enabled() {
        let tilde = l_alpha.with_accent(Accent::Tilde);
        Some((
            Names::new(tilde.clone(), [l_alpha.clone()]),
            Names::new(names.out.clone(), [l_alpha.clone(), l_xi.clone(), tilde]),
        ))
    } else {
        None
    };
    let (conj, sandwich) = match &conj_names {
        Some((c, s)) => (c, s),
        None => (&names::CONJUGATE, &SANDWICH),
    };
    let alpha_tilde = conjugate_with(Conjugate::Combined, alpha, conj, trace);
    sandwich_with(alpha, xi, &alpha_tilde, sandwich, trace)
}

static SANDWICH: Names<3> = Names::new(
    Label::accented(Accent::Tilde, names::XI, None),
    [
        Label::new(names::ALPHA),
        Label::new(names::XI),
        Label::accented(Accent::Tilde, names::ALPHA, None),
    ],
);

/// The sandwich `(α ξ) α̃` with the conjugate `alpha_tilde` already computed, recording
/// `ξ̃ = α · ξ · α̃ = …` (`names`: the result from `[α, ξ, α̃]`). [`transform`] is this with
/// `alpha_tilde` the combined conjugate of `alpha`.
#[inline]
pub fn sandwich_with<T: Ring>(
    alpha: &DualQuaternion<T>,
    xi: &DualQuaternion<T>,
    alpha_tilde: &DualQuaternion<T>,
    names: &Names<3>,
    trace: &mut impl Trace<T>,
) -> DualQuaternion<T> {
    // the result in the smallest field that holds it: the half angles of a rotation are gone
    let mut c = (&(alpha * xi) * alpha_tilde).into_coefficients();
    T::move_to_smallest_fields(&mut c);
    let out = DualQuaternion::from_coefficients(c);
    trace.step(|| {
        Step::new(
            names.out.clone(),
            Operation::Sandwich,
            Value::DualQuaternion(out.clone()),
        )
        .with_rule(Formula::dot(names.inputs.iter().map(Label::formula)))
        .with_inputs(names.inputs.clone())
    });
    out
}

/// The image of the point `p` under the unit dual quaternion `alpha = r + εd`: the motion
/// first, then the point, as in [`transform`].
///
/// It equals the point read back from the sandwich α ξ α̃ ([`transform`]), computed without
/// forming the two dual quaternion products: for a unit α,
/// α ξ α̃ = 1 + ε(r p r̄ + 2·vec(d r̄)), and, r = w + u being a unit quaternion,
/// r p r̄ = p + w t + u × t with t = 2 (u × p). In `f64` (where unit length is not checked)
/// the result is within a few units in the last place of the sandwich's for a unit `alpha`.
///
/// # Errors
/// [`Error::NotUnit`] when, for an exact scalar, `alpha` is not a unit dual quaternion (then
/// α ξ α̃ is not a point and the read-back would be meaningless). For `f64` no check is made.
///
/// # Examples
/// ```
/// use exactdq::geometry::{transform_point, translation};
/// use exactdq::{rational, Rational};
/// let t = translation([rational(1, 1), rational(0, 1), rational(-1, 2)]);
/// let p = transform_point(&t, [rational(4, 1), rational(2, 1), rational(2, 1)])?;
/// assert_eq!(p, [rational(5, 1), rational(2, 1), rational(3, 2)]);
/// # Ok::<(), exactdq::Error>(())
/// ```
#[inline]
pub fn transform_point<T: Ring>(alpha: &DualQuaternion<T>, p: Vector3<T>) -> Result<Vector3<T>> {
    transform_point_with(alpha, p, &names::TRANSFORM_POINT, &mut NoTrace)
}

/// [`transform_point`], recording the moved point (`names`: X̃ from `[α, X]`).
///
/// # Errors
/// As [`transform_point`].
#[inline]
pub fn transform_point_with<T: Ring>(
    alpha: &DualQuaternion<T>,
    p: Vector3<T>,
    names: &Names<2>,
    trace: &mut impl Trace<T>,
) -> Result<Vector3<T>> {
    check_all(alpha.coefficient_refs())?;
    check_all(&p)?;
    if T::is_exact() && !alpha.is_unit() {
        return Err(Error::NotUnit {
            value: format!(
                "the motion ({})",
                alpha.coefficient_refs().map(|c| c.describe()).join(", ")
            ),
        });
    }
    let m = T::mul_ref;
    let (r, d) = (&alpha.real, &alpha.dual);
    let (w, u) = (&r.w, [&r.x, &r.y, &r.z]);
    let dv = [&d.x, &d.y, &d.z];
    let cross = |a: [&T; 3], b: [&T; 3]| -> [T; 3] {
        [
            m(a[1], b[2]) - m(a[2], b[1]),
            m(a[2], b[0]) - m(a[0], b[2]),
            m(a[0], b[1]) - m(a[1], b[0]),
        ]
    };
    // for a unit r (checked above for exact scalars): r p r̄ = p + w t + u × t, t = 2 (u × p):
    // 15 products where the general (w² − |u|²) p + 2 (u·p) u + 2w (u × p) takes 22
    let t = cross(u, [&p[0], &p[1], &p[2]]).map(|x| x.double());
    let ut = cross(u, [&t[0], &t[1], &t[2]]);
    // vec(d r̄) = w·d⃗ − d_w·u − d⃗ × u, and the translation is twice that
    let du_cross = cross(dv, u);
    let mut out: Vector3<T> = std::array::from_fn(|i| {
        let shift = m(w, dv[i]) - m(&d.w, u[i]) - &du_cross[i];
        m(w, &t[i]) + &p[i] + &ut[i] + shift.double()
    });
    T::normalize_many(&mut out);
    // each coordinate in the smallest field that holds it: a rotation by θ is made of cos(θ/2)
    // and sin(θ/2), the point needs only cos θ and sin θ (half the degree)
    T::move_to_smallest_fields(&mut out);
    check_all(&out)?;
    trace.step(|| {
        Step::new(
            names.out.clone(),
            Operation::TransformPoint,
            Value::Point(out.clone()),
        )
        .with_inputs(names.inputs.clone())
    });
    Ok(out)
}

/// The rule of a translation step, `1 + ε(t₁i + t₂j + t₃k)`, with `t(n)` the n-th component as
/// written (`t_1/2`, `−p_1/2`).
fn translation_rule(t: impl Fn(u8) -> Formula) -> Formula {
    Formula::sum([
        Formula::one(),
        Formula::Product(vec![
            Formula::sym(Symbol::EPSILON),
            Formula::group(Formula::quaternion(Formula::zero(), t(1), t(2), t(3))),
        ]),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{point, point_coords, rotation};
    use crate::scalar::{Q3, rational};

    #[test]
    fn transform_point_equals_the_sandwich() {
        let q = |n, d| Q3::from(rational(n, d));
        let axis = [q(2, 7), q(-3, 7), q(6, 7)];
        let r = rotation(axis, Angle::pi_fraction(5, 3).unwrap()).unwrap();
        let t = translation([q(1, 2), q(-5, 1), q(3, 1)]);
        let m = &(&t * &r)
            * &rotation_about(
                [q(0, 1), q(1, 1), q(0, 1)],
                Angle::degrees(120),
                [q(1, 1), q(2, 1), q(3, 1)],
            )
            .unwrap();
        let p = [q(4, 1), q(-2, 3), q(7, 5)];
        let fast = transform_point(&m, p.clone()).unwrap();
        let sandwich = transform(&m, &point(p));
        assert!(super::super::is_point(&sandwich));
        assert_eq!(fast, point_coords(&sandwich));
    }
}

//! The Chasles decomposition: every rigid motion is a screw, a rotation by θ about a line and a
//! displacement h along it. [`screw_params`] reads the screw back from a unit dual quaternion.

use super::screw::cross;
use super::{Angle, Vector3, check_all, in_context};
use crate::algebra::DualQuaternion;
use crate::error::{Error, Result};
use crate::formula::{Formula, GeneratorDefinition, Symbol, ToFormula};
use crate::scalar::{Field, Ring, Signed, Sqrt, ToF64, Trig};
use std::cmp::Ordering;

/// The largest denominator q for which [`screw_params`] recognises an angle as p·π/q.
pub const MAX_PI_DENOMINATOR: i64 = 10_000;

/// The screw of a motion: a rotation by `θ` (the angle, with cosine `cos` and sine `sin`)
/// about the line through `point` with the unit direction `direction`, and the displacement
/// `displacement` along it. See [`screw_params`] for the conventions.
#[derive(Clone, Debug, PartialEq)]
pub struct ScrewParams<T> {
    /// What kind of motion it is.
    pub kind: ScrewKind,
    /// The unit direction û of the axis.
    pub direction: Vector3<T>,
    /// The moment m = p × û of the axis (p any point of it).
    pub moment: Vector3<T>,
    /// The point of the axis closest to the origin, û × m.
    pub point: Vector3<T>,
    /// cos θ, exact.
    pub cos: T,
    /// sin θ, exact (never negative: θ ∈ [0, π]).
    pub sin: T,
    /// θ as a rational multiple of π, when it is one with a denominator up to
    /// [`MAX_PI_DENOMINATOR`] (and, for an exact scalar, its cosine could be built to check it);
    /// always `None` for `f64`.
    pub angle: Option<Angle>,
    /// The displacement h along û.
    pub displacement: T,
    /// The pitch h/θ.
    pub pitch: Pitch<T>,
}

/// The kind of a rigid motion, as its screw says.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ScrewKind {
    /// No motion: θ = 0 and h = 0.
    Identity,
    /// A translation: θ = 0, h ≠ 0.
    Translation,
    /// A rotation about a line: θ ≠ 0, h = 0.
    Rotation,
    /// A proper screw: θ ≠ 0 and h ≠ 0.
    Screw,
}

/// The pitch h/θ of a screw, kept symbolic: θ is a multiple of π or not algebraic at all.
#[derive(Clone, Debug, PartialEq)]
pub enum Pitch<T> {
    /// h = 0 (a rotation; also the identity, by convention).
    Zero,
    /// θ = 0 and h ≠ 0: a translation.
    Infinite,
    /// `numer / π`: θ = p·π/q, so h/θ = (h·q/p)/π. Renders as `6/pi`.
    OverPi {
        /// h·q/p.
        numer: T,
    },
    /// `displacement / θ` with θ not a rational multiple of π (as far as [`screw_params`]
    /// could tell): θ is the angle with the decomposition's `cos` and `sin`.
    OverAngle {
        /// h.
        displacement: T,
    },
}

impl<T: ToFormula> ToFormula for Pitch<T> {
    /// `0`, `\infty`, `\frac{6}{\pi}`, `\frac{h}{\theta}` with the displacement for h.
    fn to_formula(&self) -> Formula {
        const PI: Symbol = Symbol::spelled(r"\pi", "pi", "π");
        const THETA: Symbol = Symbol::spelled(r"\theta", "theta", "θ");
        const INFINITY: Symbol = Symbol::spelled(r"\infty", "inf", "∞");
        match self {
            Pitch::Zero => Formula::zero(),
            Pitch::Infinite => Formula::sym(INFINITY),
            Pitch::OverPi { numer } => over(numer.to_formula(), PI),
            Pitch::OverAngle { displacement } => over(displacement.to_formula(), THETA),
        }
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        match self {
            Pitch::OverPi { numer: x } | Pitch::OverAngle { displacement: x } => x.definitions(),
            Pitch::Zero | Pitch::Infinite => Vec::new(),
        }
    }
}

/// `x / s`, the sign outside: `-\frac{9}{\pi}`; a fraction's denominator takes `s` as a
/// factor: `\frac{15}{2\pi}` (plain `15/(2*pi)`), not `\frac{\frac{15}{2}}{\pi}`.
fn over(x: Formula, s: Symbol) -> Formula {
    let (negative, magnitude) = x.into_sign();
    let f = match magnitude {
        Formula::Frac { num, den } => {
            Formula::frac(*num, Formula::product([*den, Formula::sym(s)]))
        }
        m => Formula::frac(m, Formula::sym(s)),
    };
    if negative { f.negate() } else { f }
}

impl<T: ToF64> ScrewParams<T> {
    /// θ in radians, from the f64 values of `cos` and `sin`.
    pub fn angle_f64(&self) -> f64 {
        self.sin.to_f64().atan2(self.cos.to_f64())
    }

    /// The pitch h/θ as an `f64` (`f64::INFINITY` for a translation).
    pub fn pitch_f64(&self) -> f64 {
        match &self.pitch {
            Pitch::Zero => 0.0,
            Pitch::Infinite => f64::INFINITY,
            Pitch::OverPi { numer } => numer.to_f64() / std::f64::consts::PI,
            Pitch::OverAngle { displacement } => displacement.to_f64() / self.angle_f64(),
        }
    }
}

/// The Chasles decomposition of the unit dual quaternion `q`: the screw (axis, angle,
/// displacement) that moves space as `q` does.
///
/// # Conventions
/// - **q and −q** are the same motion and give equal `ScrewParams`: the decomposition first
///   takes the one of ±q whose first non-zero coefficient among (w, x, y, z) of the real part
///   is positive. So cos(θ/2) ≥ 0 and **θ ∈ [0, π]**, with sin θ ≥ 0.
/// - **Rotation by π** (w = 0): the directions û and −û with the displacements h and −h
///   describe the same screw; the one taken has its first non-zero component positive.
/// - **Pure translation** by t: θ = 0, direction t/|t|, displacement |t|, pitch
///   [`Pitch::Infinite`]; the axis is taken through the origin (moment and point zero).
/// - **Identity**: θ = 0, displacement 0, pitch [`Pitch::Zero`], and by convention the
///   direction (0, 0, 1) with the axis through the origin.
/// - **The angle as p·π/q**: θ/π is estimated from the f64 values of cos(θ/2) and |sin(θ/2)|
///   (`atan2`, accurate to about 10⁻¹⁵); the only candidate is the continued-fraction
///   convergent of that estimate within 10⁻¹⁰ with q ≤ [`MAX_PI_DENOMINATOR`] (fractions with
///   such denominators are at least 10⁻⁸ apart, so there is at most one). It is then checked
///   exactly: cos(p·π/q) from [`Trig`] must equal cos θ. One candidate, one exact comparison:
///   the search never hangs. When the scalar cannot build cos(p·π/q) (a field past its
///   [`Limits`](crate::scalar::Limits)) the angle is reported as `None`. For `f64` it is always
///   `None`.
/// - **Pitch** h/θ: [`Pitch::OverPi`] when the angle is p·π/q (the π kept symbolic: `6/pi`),
///   [`Pitch::OverAngle`] otherwise.
///
/// The direction needs √(x² + y² + z²) of the real part's vector only when the angle is not a
/// recognised multiple of π (otherwise it is sin(θ/2) from [`Trig`]), and the translation's
/// length for a pure translation.
///
/// # Errors
/// [`Error::NotUnit`] for a non-unit `q` (in `f64`: beyond
/// [`UNIT_TOLERANCE`](super::UNIT_TOLERANCE), or not finite); the
/// scalar's errors (a square root not in the field, a limit passed) inside [`Error::Context`].
///
/// # Examples
/// A quarter turn about the vertical line through (1, 0, 0) with the displacement 3 along it:
/// the motion x ↦ R x + t with t = p − R p + 3 ẑ = (1, −1, 3).
/// ```
/// use exactdq::geometry::{first_then, rotation, screw_params, translation, Angle, Pitch, ScrewKind};
/// use exactdq::render::plain;
/// use exactdq::Real;
/// let r = |n: i64| Real::from(n);
/// let q = first_then(
///     &rotation([r(0), r(0), r(1)], Angle::pi_fraction(1, 2)?)?,
///     &translation([r(1), r(-1), r(3)]),
/// );
/// let s = screw_params(&q)?;
/// assert_eq!(s.kind, ScrewKind::Screw);
/// assert_eq!(s.direction, [r(0), r(0), r(1)]);
/// assert_eq!(s.point, [r(1), r(0), r(0)]);
/// assert_eq!(s.angle, Some(Angle::pi_fraction(1, 2)?));
/// assert_eq!(s.displacement, r(3));
/// assert_eq!(s.pitch, Pitch::OverPi { numer: r(6) });
/// assert_eq!(plain(&s.pitch), "6/pi");
/// assert_eq!(screw_params(&-q)?, s); // −q is the same motion
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn screw_params<T: Sqrt + Trig + Signed + ToF64>(
    q: &DualQuaternion<T>,
) -> Result<ScrewParams<T>> {
    check_all(q.coefficient_refs())?;
    if T::is_exact() && !q.is_unit() {
        return Err(not_unit(q));
    }
    super::interpolate::require_unit_approx(q)?;
    let context = |e| {
        in_context(e, || {
            format!("the Chasles decomposition of {}", motion_text(q))
        })
    };
    decompose(q).map_err(context)
}

fn decompose<T: Sqrt + Trig + Signed + ToF64>(q: &DualQuaternion<T>) -> Result<ScrewParams<T>> {
    let q = canonical(q);
    let half = HalfAngle::of(&q);
    if half.sin_squared.is_zero() {
        return translation_params(&q);
    }
    let angle = half.pi_multiple();
    let s = match angle {
        Some(a) => {
            let h = a.half()?;
            T::try_cos_sin_pi(h.numer(), h.denom())?.1
        }
        None => half.sin_squared.try_sqrt()?,
    };
    let axis = ScrewAxis::new(&q, &s)?;
    let cos = half.cos.mul_ref(&half.cos) - &half.sin_squared;
    let sin = half.cos.mul_ref(&s).double();
    let pitch = if axis.h.is_zero() {
        Pitch::Zero
    } else {
        match angle {
            Some(a) => Pitch::OverPi {
                numer: axis
                    .h
                    .mul_ref(&T::from_i64(a.denom()))
                    .try_div(&T::from_i64(a.numer()))?,
            },
            None => Pitch::OverAngle {
                displacement: axis.h.clone(),
            },
        }
    };
    let out = ScrewParams {
        kind: if axis.h.is_zero() {
            ScrewKind::Rotation
        } else {
            ScrewKind::Screw
        },
        point: cross(&axis.u, &axis.m),
        direction: axis.u,
        moment: axis.m,
        cos,
        sin,
        angle,
        displacement: axis.h,
        pitch,
    };
    check_params(&out)?;
    Ok(out)
}

/// The screw of a motion with no rotation (`q` canonical, so r = 1).
fn translation_params<T: Sqrt + Signed>(q: &DualQuaternion<T>) -> Result<ScrewParams<T>> {
    let (w, d) = (&q.real.w, q.dual.vector());
    // t = 2 vec(d r̄) = 2 w d⃗ for r = w
    let t = d.map(|c| c.mul_ref(w).double());
    let length_squared = super::screw::dot(&t, &t);
    let zero = || [T::zero(), T::zero(), T::zero()];
    let (kind, direction, displacement, pitch) = if length_squared.is_zero() {
        let z_axis = [T::zero(), T::zero(), T::one()];
        (ScrewKind::Identity, z_axis, T::zero(), Pitch::Zero)
    } else {
        let length = length_squared.try_sqrt()?;
        let [x, y, z] = &t;
        let u = [
            x.try_div(&length)?,
            y.try_div(&length)?,
            z.try_div(&length)?,
        ];
        (ScrewKind::Translation, u, length, Pitch::Infinite)
    };
    let out = ScrewParams {
        kind,
        direction,
        moment: zero(),
        point: zero(),
        cos: T::one(),
        sin: T::zero(),
        angle: Some(Angle::zero()),
        displacement,
        pitch,
    };
    check_params(&out)?;
    Ok(out)
}

fn check_params<T: Ring>(p: &ScrewParams<T>) -> Result<()> {
    let numbers = [&p.cos, &p.sin, &p.displacement];
    check_all(
        p.direction
            .iter()
            .chain(&p.moment)
            .chain(&p.point)
            .chain(numbers),
    )
}

/// The one of ±q whose first non-zero real-part coefficient (w, x, y, z) is positive.
pub(crate) fn canonical<T: Signed>(q: &DualQuaternion<T>) -> DualQuaternion<T> {
    let negative = q
        .real
        .coefficient_refs()
        .into_iter()
        .map(Signed::sign)
        .find(|s| s.is_ne())
        == Some(Ordering::Less);
    if negative { -q } else { q.clone() }
}

/// The half-angle of a canonical unit `q`: cos(θ/2) = w and sin²(θ/2) = x² + y² + z².
pub(crate) struct HalfAngle<T> {
    pub(crate) cos: T,
    pub(crate) sin_squared: T,
}

impl<T: Ring> HalfAngle<T> {
    pub(crate) fn of(q: &DualQuaternion<T>) -> Self {
        let v = q.real.vector();
        HalfAngle {
            cos: q.real.w.clone(),
            sin_squared: super::screw::dot(&v, &v),
        }
    }
}

impl<T: Trig + ToF64> HalfAngle<T> {
    /// θ as p·π/q (θ ∈ [0, π]), decided as [`screw_params`] documents.
    pub(crate) fn pi_multiple(&self) -> Option<Angle> {
        if !T::is_exact() {
            return None;
        }
        let x =
            2.0 * self.sin_squared.to_f64().sqrt().atan2(self.cos.to_f64()) / std::f64::consts::PI;
        let (p, q) = nearest_fraction(x, MAX_PI_DENOMINATOR, 1e-10)?;
        let angle = Angle::pi_fraction(p, q).ok()?;
        let (c, _) = T::try_cos_sin_pi(p, q).ok()?;
        let cos_theta = self.cos.mul_ref(&self.cos) - &self.sin_squared;
        (c.check().is_ok() && c == cos_theta).then_some(angle)
    }
}

/// The axis and displacement of a canonical unit `q` with sin(θ/2) = `s` ≠ 0: û = v/s,
/// h = −2 d_w/s and m = (d⃗ − (h/2) cos(θ/2) û)/s.
pub(crate) struct ScrewAxis<T> {
    pub(crate) u: Vector3<T>,
    pub(crate) m: Vector3<T>,
    pub(crate) h: T,
}

impl<T: Field> ScrewAxis<T> {
    pub(crate) fn new(q: &DualQuaternion<T>, s: &T) -> Result<Self> {
        let inv = s.try_inv()?;
        let u = q.real.vector().map(|c| c * &inv);
        let h = -(q.dual.w.mul_ref(&inv).double());
        let hc = h.half().mul_ref(&q.real.w);
        let [d1, d2, d3] = q.dual.vector();
        let [u1, u2, u3] = &u;
        let m = [
            (d1 - &hc.mul_ref(u1)) * &inv,
            (d2 - &hc.mul_ref(u2)) * &inv,
            (d3 - &hc.mul_ref(u3)) * &inv,
        ];
        let mut out = ScrewAxis { u, m, h };
        T::normalize_many(&mut out.u);
        T::normalize_many(&mut out.m);
        Ok(out)
    }
}

/// The first continued-fraction convergent p/q of `x ≥ 0` with |x − p/q| ≤ `tolerance` and
/// q ≤ `max_q`, if any.
fn nearest_fraction(x: f64, max_q: i64, tolerance: f64) -> Option<(i64, i64)> {
    if !x.is_finite() || x < 0.0 {
        return None;
    }
    // (p, q) of the two previous convergents
    let (mut p0, mut q0, mut p1, mut q1) = (0i64, 1i64, 1i64, 0i64);
    let mut rest = x;
    for _ in 0..64 {
        let a = rest.floor();
        if a > max_q as f64 + 1.0 {
            return None;
        }
        let a = a as i64;
        let p2 = a.checked_mul(p1)?.checked_add(p0)?;
        let q2 = a.checked_mul(q1)?.checked_add(q0)?;
        if q2 > max_q {
            return None;
        }
        if (x - p2 as f64 / q2 as f64).abs() <= tolerance {
            return Some((p2, q2));
        }
        let fraction = rest - a as f64;
        if fraction <= 0.0 {
            return None;
        }
        rest = 1.0 / fraction;
        (p0, q0, p1, q1) = (p1, q1, p2, q2);
    }
    None
}

/// [`Error::NotUnit`] for the motion `q`.
pub(crate) fn not_unit<T: Ring>(q: &DualQuaternion<T>) -> Error {
    Error::NotUnit {
        value: format!("the motion {}", motion_text(q)),
    }
}

/// `(1, 0, …, 0)`: a dual quaternion in messages.
pub(crate) fn motion_text<T: Ring>(q: &DualQuaternion<T>) -> String {
    let c: Vec<String> = q.coefficient_refs().iter().map(|c| c.describe()).collect();
    format!("({})", c.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{first_then, rotation, screw, translation};
    use crate::scalar::{Q3, Real, rational};

    fn r(n: i64) -> Real {
        Real::from(n)
    }

    #[test]
    fn nearest_fraction_finds_small_denominators_only() {
        assert_eq!(nearest_fraction(0.5, 10_000, 1e-10), Some((1, 2)));
        assert_eq!(nearest_fraction(1.0, 10_000, 1e-10), Some((1, 1)));
        assert_eq!(nearest_fraction(0.0, 10_000, 1e-10), Some((0, 1)));
        assert_eq!(
            nearest_fraction(23.0 / 180.0, 10_000, 1e-10),
            Some((23, 180))
        );
        assert_eq!(
            nearest_fraction(1.0 / 9973.0, 10_000, 1e-10),
            Some((1, 9973))
        );
        // 1/√2 has no convergent within 1e-10 below 10⁴, π/4 neither
        assert_eq!(nearest_fraction(0.5f64.sqrt(), 10_000, 1e-10), None);
        assert_eq!(
            nearest_fraction(0.25 * std::f64::consts::PI, 10_000, 1e-10),
            None
        );
        assert_eq!(nearest_fraction(f64::NAN, 10_000, 1e-10), None);
        assert_eq!(nearest_fraction(1e-300, 10_000, 1e-10), Some((0, 1)));
    }

    #[test]
    fn q_and_minus_q_and_the_half_turn() {
        // a half turn about (0, −1, 0) through (0, 0, 1), displacement 2: canonically about
        // (0, 1, 0) with displacement −2 (the first non-zero component made positive)
        let q = screw(
            [r(0), r(-1), r(0)],
            Angle::pi_fraction(1, 1).unwrap(),
            r(2),
            [r(0), r(0), r(1)],
        )
        .unwrap();
        let s = screw_params(&q).unwrap();
        assert_eq!(s.direction, [r(0), r(1), r(0)]);
        assert_eq!(s.displacement, r(-2));
        assert_eq!(s.point, [r(0), r(0), r(1)]);
        assert_eq!((s.cos.clone(), s.sin.clone()), (r(-1), r(0)));
        assert_eq!(s.pitch, Pitch::OverPi { numer: r(-2) });
        assert_eq!(screw_params(&-&q).unwrap(), s);
        // and the screw it names is the same motion (up to sign)
        let back = screw(
            s.direction,
            Angle::pi_fraction(1, 1).unwrap(),
            s.displacement,
            s.point,
        )
        .unwrap();
        assert!(back == q || back == -&q);
    }

    #[test]
    fn identity_and_translations() {
        let id = screw_params(&DualQuaternion::<Real>::identity()).unwrap();
        assert_eq!(id.kind, ScrewKind::Identity);
        assert_eq!(id.direction, [r(0), r(0), r(1)]);
        assert_eq!((id.displacement, id.pitch), (r(0), Pitch::Zero));
        let t = screw_params(&translation([r(3), r(0), r(-4)])).unwrap();
        assert_eq!(t.kind, ScrewKind::Translation);
        assert_eq!(
            t.direction,
            [Real::rational(3, 5), r(0), Real::rational(-4, 5)]
        );
        assert_eq!(
            (t.displacement.clone(), t.pitch.clone()),
            (r(5), Pitch::Infinite)
        );
        assert_eq!(t.angle, Some(Angle::zero()));
        assert_eq!(screw_params(&-translation([r(3), r(0), r(-4)])).unwrap(), t);
    }

    #[test]
    fn non_units_and_angles_that_are_not_multiples_of_pi() {
        let two = DualQuaternion::identity().scale(&r(2));
        assert!(matches!(screw_params(&two), Err(Error::NotUnit { .. })));
        // the rotation with cos(θ/2) = 3/5 about z: cos θ = −7/25, not a multiple of π
        let q = crate::geometry::rotation_cos_sin_half(
            [r(0), r(0), r(1)],
            Real::rational(3, 5),
            Real::rational(4, 5),
        )
        .unwrap();
        let s = screw_params(&first_then(&q, &translation([r(0), r(0), r(2)]))).unwrap();
        assert_eq!(s.angle, None);
        assert_eq!(
            (s.cos.clone(), s.sin.clone()),
            (Real::rational(-7, 25), Real::rational(24, 25))
        );
        assert_eq!(s.pitch, Pitch::OverAngle { displacement: r(2) });
        assert!((s.pitch_f64() - 2.0 / (2.0 * 0.8f64.atan2(0.6))).abs() < 1e-15);
    }

    #[test]
    fn f64_inputs_must_be_units_within_the_tolerance() {
        let unit = |q: &DualQuaternion<f64>| screw_params(q).map(|s| s.kind);
        let r =
            crate::geometry::rotation([0.0, 0.0, 1.0], Angle::pi_fraction(1, 3).unwrap()).unwrap();
        assert_eq!(unit(&r).unwrap(), ScrewKind::Rotation);
        // |r|² − 1 = 0.21
        let big = r.scale(&1.1);
        assert!(matches!(unit(&big), Err(Error::NotUnit { .. })));
        // r·d ≠ 0: the dual part not orthogonal to the real part
        let mut skew = r.clone();
        skew.dual.w = 0.25;
        assert!(matches!(unit(&skew), Err(Error::NotUnit { .. })));
        let mut nan = r.clone();
        nan.real.x = f64::NAN;
        assert!(matches!(unit(&nan), Err(Error::NotUnit { .. })));
        // within the tolerance it is accepted
        assert!(unit(&r.scale(&(1.0 + 1e-12))).is_ok());
    }

    #[test]
    fn the_pitch_puts_pi_in_the_denominator() {
        use crate::render::{latex, plain};
        let q = screw(
            [r(0), r(0), r(1)],
            Angle::pi_fraction(1, 3).unwrap(),
            Real::rational(5, 2),
            [r(0), r(0), r(0)],
        )
        .unwrap();
        let s = screw_params(&q).unwrap();
        assert_eq!(plain(&s.pitch), "15/(2*pi)");
        assert_eq!(latex(&s.pitch), r"\frac{15}{2\pi}");
        let back = screw(
            [r(0), r(0), r(1)],
            Angle::pi_fraction(1, 3).unwrap(),
            Real::rational(-5, 2),
            [r(0), r(0), r(0)],
        )
        .unwrap();
        assert_eq!(plain(&screw_params(&back).unwrap().pitch), "-15/(2*pi)");
    }

    #[test]
    fn works_in_quadratic_fields_where_the_roots_are_there() {
        let q3 = |n, d| Q3::from(rational(n, d));
        let m = first_then(
            &rotation(
                [q3(1, 3), q3(2, 3), q3(2, 3)],
                Angle::pi_fraction(1, 3).unwrap(),
            )
            .unwrap(),
            &translation([q3(-3, 1), q3(-2, 1), q3(-1, 1)]),
        );
        let s = screw_params(&m).unwrap();
        assert_eq!(s.angle, Some(Angle::pi_fraction(1, 3).unwrap()));
        assert_eq!(s.pitch, Pitch::OverPi { numer: q3(-9, 1) });
        assert_eq!(s.direction, [q3(1, 3), q3(2, 3), q3(2, 3)]);
    }
}

//! Dual quaternions `r + εd`. Operators are in `dual_quaternion_ops.rs`.

use super::{Dual, Quaternion};
use crate::error::{Error, Result};
use crate::scalar::{Field, Ring};

/// A dual quaternion `r + εd`: two quaternions, the real part `r` and the dual part `d`,
/// with ε² = 0 and ε commuting with i, j, k.
///
/// Its eight coefficients are ordered `[1, i, j, k, ε, εi, εj, εk]`: first `r = (w, x, y, z)`,
/// then `d = (w, x, y, z)`.
///
/// A rigid motion is a unit dual quaternion ([`is_unit`](Self::is_unit)); "rotate, then
/// translate" is `α = α_t · α_r`, and a point ξ = 1 + ε(xi + yj + zk) moves to
/// ξ' = α ξ α̃ with the combined conjugate α̃ ([`conjugate_combined`](Self::conjugate_combined)).
///
/// # Examples
/// ```
/// use exactdq::{DualQuaternion, rational};
///
/// let z = || rational(0, 1);
/// // translation by (2, 0, 0): 1 + ε(1 i)
/// let t = DualQuaternion::from_coefficients(
///     [rational(1, 1), z(), z(), z(), z(), rational(1, 1), z(), z()],
/// );
/// assert!(t.is_unit());
/// assert_eq!(
///     (&t * &t).coefficients(), // translation by (4, 0, 0)
///     [rational(1, 1), z(), z(), z(), z(), rational(2, 1), z(), z()],
/// );
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct DualQuaternion<T> {
    /// The real part `r`, coefficients of `[1, i, j, k]`.
    pub real: Quaternion<T>,
    /// The dual part `d`, coefficients of `[ε, εi, εj, εk]`.
    pub dual: Quaternion<T>,
}

/// # Construction and access
impl<T> DualQuaternion<T> {
    /// The dual quaternion `real + ε·dual`.
    #[inline]
    pub const fn new(real: Quaternion<T>, dual: Quaternion<T>) -> Self {
        DualQuaternion { real, dual }
    }

    /// Builds a dual quaternion from its eight coefficients in the order
    /// `[1, i, j, k, ε, εi, εj, εk]`.
    #[inline]
    pub fn from_coefficients(c: [T; 8]) -> Self {
        let [rw, rx, ry, rz, dw, dx, dy, dz] = c;
        DualQuaternion {
            real: Quaternion::new(rw, rx, ry, rz),
            dual: Quaternion::new(dw, dx, dy, dz),
        }
    }

    /// The real part `r`.
    #[inline]
    pub const fn real_part(&self) -> &Quaternion<T> {
        &self.real
    }

    /// The dual part `d`.
    #[inline]
    pub const fn dual_part(&self) -> &Quaternion<T> {
        &self.dual
    }

    /// The real and dual parts `(r, d)`, consuming `self`.
    #[inline]
    pub fn into_parts(self) -> (Quaternion<T>, Quaternion<T>) {
        (self.real, self.dual)
    }

    /// The eight coefficients `[1, i, j, k, ε, εi, εj, εk]`, consuming `self`.
    #[inline]
    pub fn into_coefficients(self) -> [T; 8] {
        let Quaternion {
            w: rw,
            x: rx,
            y: ry,
            z: rz,
        } = self.real;
        let Quaternion {
            w: dw,
            x: dx,
            y: dy,
            z: dz,
        } = self.dual;
        [rw, rx, ry, rz, dw, dx, dy, dz]
    }

    /// References to the eight coefficients `[1, i, j, k, ε, εi, εj, εk]`, without cloning.
    #[inline]
    pub fn coefficient_refs(&self) -> [&T; 8] {
        let (r, d) = (&self.real, &self.dual);
        [&r.w, &r.x, &r.y, &r.z, &d.w, &d.x, &d.y, &d.z]
    }
}

impl<T: Clone> DualQuaternion<T> {
    /// The eight coefficients in the order `[1, i, j, k, ε, εi, εj, εk]`.
    #[inline]
    #[must_use]
    pub fn coefficients(&self) -> [T; 8] {
        self.clone().into_coefficients()
    }
}

/// Which of the three conjugates of a dual quaternion α = r + εd.
///
/// | variant | paper's name | value | method |
/// |---|---|---|---|
/// | [`Conjugate::Quaternion`] | first kind, ᾱ | r̄ + ε d̄ | [`DualQuaternion::conjugate_quaternion`] |
/// | [`Conjugate::Dual`] | second kind, α̂ | r − ε d | [`DualQuaternion::conjugate_dual`] |
/// | [`Conjugate::Combined`] | third kind, α̃ | r̄ − ε d̄ | [`DualQuaternion::conjugate_combined`] |
///
/// A derivation records the variant with each conjugate it takes, so it can say which one
/// produced a value whatever the value is called.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Conjugate {
    /// The quaternion conjugate r̄ + ε d̄ (first kind, ᾱ).
    Quaternion,
    /// The dual-number conjugate r − ε d (second kind, α̂).
    Dual,
    /// The combined conjugate r̄ − ε d̄ (third kind, α̃), the one the point transform uses.
    Combined,
}

/// # Ring operations (no division)
impl<T: Ring> DualQuaternion<T> {
    /// The conjugate of the given kind: one of [`conjugate_quaternion`](Self::conjugate_quaternion),
    /// [`conjugate_dual`](Self::conjugate_dual), [`conjugate_combined`](Self::conjugate_combined).
    ///
    /// # Examples
    /// ```
    /// use exactdq::algebra::Conjugate;
    /// use exactdq::{DualQuaternion, rational};
    /// let q = |n: i64| rational(n, 1);
    /// let a = DualQuaternion::from_coefficients([q(1), q(2), q(3), q(4), q(5), q(6), q(7), q(8)]);
    /// assert_eq!(a.conjugate(Conjugate::Combined), a.conjugate_combined());
    /// ```
    #[must_use]
    pub fn conjugate(&self, kind: Conjugate) -> Self {
        match kind {
            Conjugate::Quaternion => self.conjugate_quaternion(),
            Conjugate::Dual => self.conjugate_dual(),
            Conjugate::Combined => self.conjugate_combined(),
        }
    }

    /// The zero dual quaternion (all eight coefficients 0).
    #[inline]
    pub fn zero() -> Self {
        DualQuaternion::new(Quaternion::zero(), Quaternion::zero())
    }

    /// The identity `1 + ε0`, the motion that moves nothing.
    #[inline]
    #[doc(alias = "one")]
    pub fn identity() -> Self {
        DualQuaternion::new(Quaternion::one(), Quaternion::zero())
    }

    /// The dual quaternion `r + ε0` (for a unit `r`, a rotation about an axis through the
    /// origin).
    #[inline]
    pub fn from_real(r: Quaternion<T>) -> Self {
        DualQuaternion::new(r, Quaternion::zero())
    }

    /// The dual quaternion `0 + εd`.
    #[inline]
    pub fn from_dual(d: Quaternion<T>) -> Self {
        DualQuaternion::new(Quaternion::zero(), d)
    }

    /// Whether all eight coefficients are zero.
    #[inline]
    pub fn is_zero(&self) -> bool {
        self.real.is_zero() && self.dual.is_zero()
    }

    /// The conjugate of the **first kind** (quaternion conjugate), ᾱ = r̄ + ε d̄.
    ///
    /// Conjugates both quaternion parts and keeps the sign of ε. It reverses products,
    /// `(αβ)‾ = β̄ ᾱ`, and `α ᾱ` is the dual number [`norm`](Self::norm).
    ///
    /// The three conjugates, for α = r + εd:
    ///
    /// | method | paper's name | value |
    /// |---|---|---|
    /// | [`conjugate_quaternion`](Self::conjugate_quaternion) | first kind, ᾱ | r̄ + ε d̄ |
    /// | [`conjugate_dual`](Self::conjugate_dual) | second kind, α̂ | r − ε d |
    /// | [`conjugate_combined`](Self::conjugate_combined) | third kind, α̃ | r̄ − ε d̄ |
    ///
    /// Mind the paper's labels (Kureš, Example 1): it calls α̂_t "the conjugate of the second
    /// kind" but prints the value of the *combined* conjugate r̄ − ε d̄. Each method here is named
    /// for the value it computes, not for a label.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{DualQuaternion, rational};
    ///
    /// let q = |n: i64| rational(n, 1);
    /// let a = DualQuaternion::from_coefficients([q(1), q(2), q(3), q(4), q(5), q(6), q(7), q(8)]);
    /// assert_eq!(
    ///     a.conjugate_quaternion().coefficients(),
    ///     [q(1), q(-2), q(-3), q(-4), q(5), q(-6), q(-7), q(-8)],
    /// );
    /// ```
    #[doc(alias = "conj1")]
    #[doc(alias = "first kind")]
    #[doc(alias = "conjugate_first_kind")]
    #[doc(alias = "quaternion_conjugate")]
    #[must_use = "conjugate_quaternion() returns a new value and leaves `self` unchanged"]
    pub fn conjugate_quaternion(&self) -> Self {
        DualQuaternion::new(self.real.conjugate(), self.dual.conjugate())
    }

    /// The conjugate of the **second kind** (dual-number conjugate), α̂ = r − ε d.
    ///
    /// Keeps both quaternion parts and flips the sign of ε, like
    /// [`Dual::conjugate`]. It is multiplicative in order, `(αβ)^ = α̂ β̂`.
    ///
    /// Mind the paper's labels (Kureš, Example 1): for the translation
    /// α_t = 1 − 3/2 εi − εj − 1/2 εk it calls α̂_t "the conjugate of the second kind" yet prints
    /// 1 − 3/2 εi − εj − 1/2 εk, which is the value of the *combined* conjugate
    /// ([`conjugate_combined`](Self::conjugate_combined), r̄ − ε d̄), not of this one (which
    /// gives 1 + 3/2 εi + εj + 1/2 εk). See the table at
    /// [`conjugate_quaternion`](Self::conjugate_quaternion).
    ///
    /// # Examples
    /// ```
    /// use exactdq::{DualQuaternion, rational};
    ///
    /// let z = || rational(0, 1);
    /// // the paper's α_t = 1 − 3/2 εi − εj − 1/2 εk
    /// let alpha_t = DualQuaternion::from_coefficients(
    ///     [rational(1, 1), z(), z(), z(), z(), rational(-3, 2), rational(-1, 1), rational(-1, 2)],
    /// );
    /// // r − εd = 1 + 3/2 εi + εj + 1/2 εk: not the value the paper prints for α̂_t
    /// assert_eq!(
    ///     alpha_t.conjugate_dual().coefficients(),
    ///     [rational(1, 1), z(), z(), z(), z(), rational(3, 2), rational(1, 1), rational(1, 2)],
    /// );
    /// ```
    #[doc(alias = "conj2")]
    #[doc(alias = "second kind")]
    #[doc(alias = "conjugate_second_kind")]
    #[doc(alias = "dual_conjugate")]
    #[must_use = "conjugate_dual() returns a new value and leaves `self` unchanged"]
    pub fn conjugate_dual(&self) -> Self {
        DualQuaternion::new(self.real.clone(), -&self.dual)
    }

    /// The conjugate of the **third kind** (combined conjugate), α̃ = r̄ − ε d̄.
    ///
    /// Both conjugations at once: conjugates the quaternion parts and flips the sign of ε. This
    /// is the conjugate the point transform uses: a point ξ = 1 + ε(xi + yj + zk) moves to
    /// ξ' = α ξ α̃. It reverses products, `(αβ)~ = β̃ α̃`.
    ///
    /// Mind the paper's labels (Kureš, Example 1): for the translation
    /// α_t = 1 − 3/2 εi − εj − 1/2 εk it calls α̂_t "the conjugate of the second kind" yet prints
    /// 1 − 3/2 εi − εj − 1/2 εk. That is the value of *this* conjugate (for a pure translation
    /// r = r̄ = 1 and d̄ = −d, so r̄ − ε d̄ = 1 + εd = α_t), not of the dual-number conjugate
    /// [`conjugate_dual`](Self::conjugate_dual). Likewise the paper's α̃ = α̃_r · α̂_t is this
    /// conjugate of α = α_t · α_r. See the table at
    /// [`conjugate_quaternion`](Self::conjugate_quaternion).
    ///
    /// # Examples
    /// ```
    /// use exactdq::{DualQuaternion, rational};
    ///
    /// let z = || rational(0, 1);
    /// // the paper's α_t = 1 − 3/2 εi − εj − 1/2 εk
    /// let alpha_t = DualQuaternion::from_coefficients(
    ///     [rational(1, 1), z(), z(), z(), z(), rational(-3, 2), rational(-1, 1), rational(-1, 2)],
    /// );
    /// // r̄ − ε d̄ = 1 − 3/2 εi − εj − 1/2 εk: the value the paper prints for "α̂_t"
    /// assert_eq!(
    ///     alpha_t.conjugate_combined().coefficients(),
    ///     [rational(1, 1), z(), z(), z(), z(), rational(-3, 2), rational(-1, 1), rational(-1, 2)],
    /// );
    ///
    /// let q = |n: i64| rational(n, 1);
    /// let a = DualQuaternion::from_coefficients([q(1), q(2), q(3), q(4), q(5), q(6), q(7), q(8)]);
    /// assert_eq!(
    ///     a.conjugate_combined().coefficients(),
    ///     [q(1), q(-2), q(-3), q(-4), q(-5), q(6), q(7), q(8)],
    /// );
    /// ```
    #[doc(alias = "conj3")]
    #[doc(alias = "third kind")]
    #[doc(alias = "conjugate_third_kind")]
    #[doc(alias = "combined_conjugate")]
    #[must_use = "conjugate_combined() returns a new value and leaves `self` unchanged"]
    pub fn conjugate_combined(&self) -> Self {
        let Quaternion { w, x, y, z } = &self.dual;
        // −d̄ = −w + xi + yj + zk
        let minus_d_bar = Quaternion::new(-w.clone(), x.clone(), y.clone(), z.clone());
        DualQuaternion::new(self.real.conjugate(), minus_d_bar)
    }

    /// The dual-number norm α ᾱ = r r̄ + ε (r d̄ + d r̄) = |r|² + 2 (r · d) ε, where `r · d` is
    /// the dot product of the coefficient 4-vectors ([`Quaternion::dot`]).
    ///
    /// The product α ᾱ (with the first-kind conjugate [`conjugate_quaternion`](Self::conjugate_quaternion))
    /// has zero vector parts, so it is this dual number. For a unit dual quaternion (a rigid
    /// motion) it is exactly 1; see [`is_unit`](Self::is_unit).
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Dual, DualQuaternion, rational};
    ///
    /// let q = |n: i64| rational(n, 1);
    /// let a = DualQuaternion::from_coefficients([q(1), q(2), q(0), q(0), q(3), q(0), q(1), q(0)]);
    /// // |r|² = 1 + 4 = 5, r · d = 1·3 + 0 = 3
    /// assert_eq!(a.norm(), Dual::new(q(5), q(6)));
    ///
    /// let unit = DualQuaternion::from_coefficients([q(0), q(1), q(0), q(0), q(0), q(0), q(5), q(0)]);
    /// assert_eq!(unit.norm(), Dual::one());
    /// ```
    #[must_use]
    pub fn norm(&self) -> Dual<T> {
        Dual::new(self.real.norm_squared(), self.real.dot(&self.dual).double())
    }

    /// Whether `self` is a unit dual quaternion: `r r̄ = 1` and `r d̄ + d r̄ = 0` (that is,
    /// `r · d = 0`), i.e. its [`norm`](Self::norm) is exactly 1.
    ///
    /// Compared with `==`: exact for exact `T`; for `f64` a rounded value that is not exactly
    /// a unit counts as not a unit.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{DualQuaternion, Q3, Quaternion, rational};
    ///
    /// let h = |a: i64, b: i64| Q3::new(rational(a, 2), rational(b, 2)); // (a + b√3)/2
    /// // rotation by 60° about z: cos 30° + sin 30° k = √3/2 + 1/2 k
    /// let r = Quaternion::new(h(0, 1), h(0, 0), h(0, 0), h(1, 0));
    /// // then translation by t = (2, 0, 0): d = ½ t r = i r
    /// let half_t = Quaternion::new(h(0, 0), h(2, 0), h(0, 0), h(0, 0));
    /// let alpha = DualQuaternion::new(r.clone(), &half_t * &r);
    /// assert!(alpha.is_unit());
    /// assert!(!DualQuaternion::new(r.clone(), r).is_unit());
    /// ```
    #[must_use]
    pub fn is_unit(&self) -> bool {
        self.real.is_unit() && self.real.dot(&self.dual).is_zero()
    }

    /// Multiplies all eight coefficients by the scalar `t`.
    #[must_use]
    pub fn scale(&self, t: &T) -> Self {
        DualQuaternion::new(self.real.scale(t), self.dual.scale(t))
    }

    /// Multiplies by the dual number `s = a + bε` (a scalar, so it commutes):
    /// `(r + εd)(a + bε) = a r + ε (b r + a d)`.
    #[must_use]
    pub fn scale_dual(&self, s: &Dual<T>) -> Self {
        let real = self.real.scale(&s.real);
        let dual = self
            .real
            .scale(&s.dual)
            .add_owned(&self.dual.scale(&s.real));
        DualQuaternion::new(real, dual).normalized()
    }

    /// Applies the [`Ring::normalize_many`] hint once to all eight coefficients, moving them
    /// (no clones).
    #[inline]
    pub(crate) fn normalized(self) -> Self {
        let mut c = self.into_coefficients();
        T::normalize_many(&mut c);
        DualQuaternion::from_coefficients(c)
    }
}

/// # Division
impl<T: Field> DualQuaternion<T> {
    /// The inverse α⁻¹ = ᾱ · (α ᾱ)⁻¹, with the first-kind conjugate ᾱ = r̄ + ε d̄ and the dual
    /// number inverse (a + bε)⁻¹ = a⁻¹ − b a⁻² ε of the [`norm`](Self::norm) α ᾱ.
    ///
    /// For a unit dual quaternion the norm is 1 and the inverse is ᾱ.
    ///
    /// # Errors
    /// [`Error::NotInvertible`] when the real part `r` is the zero quaternion: then α ᾱ has zero
    /// real part and α is a zero divisor (`(εd)(ε e) = 0`).
    ///
    /// # Examples
    /// ```
    /// use exactdq::{DualQuaternion, rational};
    ///
    /// # fn main() -> Result<(), exactdq::Error> {
    /// let q = |n: i64| rational(n, 1);
    /// let a = DualQuaternion::from_coefficients([q(1), q(1), q(0), q(0), q(2), q(0), q(0), q(3)]);
    /// let inv = a.try_inverse()?;
    /// assert_eq!(&a * &inv, DualQuaternion::identity());
    /// assert_eq!(&inv * &a, DualQuaternion::identity());
    /// // |r|² = 2, r · d = 2: α⁻¹ = (r̄ + εd̄)(1/2 − ε)
    /// assert_eq!(
    ///     inv.coefficients(),
    ///     [rational(1, 2), rational(-1, 2), q(0), q(0), q(0), q(1), q(0), rational(-3, 2)],
    /// );
    ///
    /// let zero_real = DualQuaternion::from_coefficients([q(0), q(0), q(0), q(0), q(1), q(0), q(0), q(0)]);
    /// assert!(zero_real.try_inverse().is_err());
    /// # Ok(())
    /// # }
    /// ```
    pub fn try_inverse(&self) -> Result<Self> {
        self.try_inverse_from_norm(&self.norm())
    }

    /// The inverse α⁻¹ = ᾱ · (α ᾱ)⁻¹ from the already computed [`norm`](Self::norm) α ᾱ = `norm`
    /// (the traced inverse records the norm as a step of its own, then calls this).
    ///
    /// # Errors
    /// As [`try_inverse`](Self::try_inverse).
    pub fn try_inverse_from_norm(&self, norm: &Dual<T>) -> Result<Self> {
        let not_invertible = |reason: &str| Error::NotInvertible {
            value: super::describe("dual quaternion", &self.coefficient_refs()),
            reason: reason.to_owned(),
        };
        if self.real.is_zero() {
            return Err(not_invertible(
                "its real part is zero, so it is a zero divisor (a dual quaternion r + εd is \
                 invertible exactly when r ≠ 0)",
            ));
        }
        let a_inv = norm
            .real
            .try_inv()
            .map_err(|_| not_invertible("the squared norm of its real part is zero"))?;
        // (a + bε)⁻¹ = a⁻¹ − b a⁻² ε
        let b_inv = -(norm.dual.mul_ref(&a_inv) * &a_inv);
        // (r̄ + εd̄)(a' + b'ε) = a' r̄ + ε (b' r̄ + a' d̄)
        let r_bar = self.real.conjugate();
        let d_bar = self.dual.conjugate();
        let dual = r_bar.scale(&b_inv).add_owned(&d_bar.scale(&a_inv));
        let real = r_bar.scale(&a_inv);
        Ok(DualQuaternion::new(real, dual).normalized())
    }

    /// Divides all eight coefficients by the scalar `t`.
    ///
    /// # Errors
    /// [`Error::DivisionByZero`] when `t` is zero.
    pub fn try_div_scalar(&self, t: &T) -> Result<Self> {
        let t_inv = t.try_inv().map_err(|_| Error::DivisionByZero {
            what: format!("a dual quaternion divided by the scalar {}", t.describe()),
        })?;
        Ok(self.scale(&t_inv))
    }
}

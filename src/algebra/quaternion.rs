//! Quaternions `w + xi + yj + zk` with the Hamilton product. Operators are in
//! `quaternion_ops.rs`.

use crate::error::{Error, Result};
use crate::scalar::{Field, Ring};

/// A quaternion `w + xi + yj + zk` with the Hamilton product, i² = j² = k² = ijk = −1.
///
/// Components are always in the order `(w, x, y, z)`: the coefficients of `(1, i, j, k)`.
///
/// # Examples
/// ```
/// use exactdq::{Quaternion, rational};
///
/// let q = Quaternion::new(rational(1, 2), rational(1, 2), rational(1, 2), rational(1, 2));
/// assert!(q.is_unit());
/// // q is a rotation by 120° about (1, 1, 1); three of them are a full turn, q³ = −1
/// assert_eq!(&q * &q * &q, -Quaternion::one());
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Quaternion<T> {
    /// The scalar part, coefficient of 1.
    pub w: T,
    /// The coefficient of i.
    pub x: T,
    /// The coefficient of j.
    pub y: T,
    /// The coefficient of k.
    pub z: T,
}

/// # Construction and access
impl<T> Quaternion<T> {
    /// The quaternion `w + xi + yj + zk`.
    #[inline]
    pub const fn new(w: T, x: T, y: T, z: T) -> Self {
        Quaternion { w, x, y, z }
    }

    /// The quaternion `w + v₀i + v₁j + v₂k` from its scalar part and its vector part.
    #[inline]
    pub fn from_parts(w: T, v: [T; 3]) -> Self {
        let [x, y, z] = v;
        Quaternion { w, x, y, z }
    }

    /// Builds a quaternion from its coefficients in the order `[1, i, j, k]`.
    #[inline]
    pub fn from_coefficients(c: [T; 4]) -> Self {
        let [w, x, y, z] = c;
        Quaternion { w, x, y, z }
    }

    /// The scalar part `w` and the vector part `[x, y, z]`, consuming `self`.
    #[inline]
    pub fn into_parts(self) -> (T, [T; 3]) {
        (self.w, [self.x, self.y, self.z])
    }

    /// The coefficients `[w, x, y, z]` (of `[1, i, j, k]`), consuming `self`.
    #[inline]
    pub fn into_coefficients(self) -> [T; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// References to the coefficients `[w, x, y, z]`, without cloning.
    #[inline]
    pub fn coefficient_refs(&self) -> [&T; 4] {
        [&self.w, &self.x, &self.y, &self.z]
    }
}

impl<T: Clone> Quaternion<T> {
    /// The coefficients `[w, x, y, z]` of `[1, i, j, k]`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Quaternion, rational};
    ///
    /// let q = Quaternion::new(rational(1, 1), rational(2, 1), rational(3, 1), rational(4, 1));
    /// assert_eq!(q.coefficients()[2], rational(3, 1));
    /// ```
    #[inline]
    #[must_use]
    pub fn coefficients(&self) -> [T; 4] {
        [
            self.w.clone(),
            self.x.clone(),
            self.y.clone(),
            self.z.clone(),
        ]
    }

    /// The vector part `[x, y, z]` (coefficients of `i`, `j`, `k`).
    #[inline]
    #[must_use]
    pub fn vector(&self) -> [T; 3] {
        [self.x.clone(), self.y.clone(), self.z.clone()]
    }
}

/// # Ring operations (no division)
impl<T: Ring> Quaternion<T> {
    /// The zero quaternion `0 + 0i + 0j + 0k`.
    #[inline]
    pub fn zero() -> Self {
        Quaternion::new(T::zero(), T::zero(), T::zero(), T::zero())
    }

    /// The identity quaternion `1 + 0i + 0j + 0k`.
    #[inline]
    #[doc(alias = "identity")]
    pub fn one() -> Self {
        Quaternion::new(T::one(), T::zero(), T::zero(), T::zero())
    }

    /// The real quaternion `w + 0i + 0j + 0k`.
    #[inline]
    pub fn from_scalar(w: T) -> Self {
        Quaternion::new(w, T::zero(), T::zero(), T::zero())
    }

    /// The pure quaternion `0 + xi + yj + zk` (a 3-vector).
    #[inline]
    pub fn pure(x: T, y: T, z: T) -> Self {
        Quaternion::new(T::zero(), x, y, z)
    }

    /// The unit `i`.
    #[inline]
    pub fn i() -> Self {
        Quaternion::pure(T::one(), T::zero(), T::zero())
    }

    /// The unit `j`.
    #[inline]
    pub fn j() -> Self {
        Quaternion::pure(T::zero(), T::one(), T::zero())
    }

    /// The unit `k`.
    #[inline]
    pub fn k() -> Self {
        Quaternion::pure(T::zero(), T::zero(), T::one())
    }

    /// Whether all four coefficients are zero.
    #[inline]
    pub fn is_zero(&self) -> bool {
        self.w.is_zero() && self.x.is_zero() && self.y.is_zero() && self.z.is_zero()
    }

    /// Whether the vector part is zero (the quaternion is a scalar).
    #[inline]
    pub fn is_real(&self) -> bool {
        self.x.is_zero() && self.y.is_zero() && self.z.is_zero()
    }

    /// Whether the scalar part is zero (the quaternion is a 3-vector).
    #[inline]
    pub fn is_pure(&self) -> bool {
        self.w.is_zero()
    }

    /// The conjugate q̄ = w − xi − yj − zk.
    ///
    /// It reverses products: `(p q)‾ = q̄ p̄`, and `q q̄ = q̄ q = |q|²`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Quaternion, rational};
    ///
    /// let q = Quaternion::new(rational(1, 1), rational(2, 1), rational(-3, 1), rational(1, 2));
    /// assert_eq!(
    ///     q.conjugate(),
    ///     Quaternion::new(rational(1, 1), rational(-2, 1), rational(3, 1), rational(-1, 2))
    /// );
    /// assert_eq!(&q * &q.conjugate(), Quaternion::from_scalar(q.norm_squared()));
    /// ```
    #[doc(alias = "conj")]
    #[must_use = "conjugate() returns a new value and leaves `self` unchanged"]
    pub fn conjugate(&self) -> Self {
        Quaternion::new(
            self.w.clone(),
            -self.x.clone(),
            -self.y.clone(),
            -self.z.clone(),
        )
    }

    /// The squared norm `|q|² = q q̄ = w² + x² + y² + z²`, a scalar.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Quaternion, rational};
    ///
    /// let q = Quaternion::new(rational(1, 2), rational(-1, 2), rational(1, 1), rational(0, 1));
    /// assert_eq!(q.norm_squared(), rational(3, 2));
    /// ```
    #[doc(alias = "norm_sqr")]
    #[must_use]
    pub fn norm_squared(&self) -> T {
        self.dot(self)
    }

    /// The Euclidean dot product `w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂`, the scalar part of `p q̄`.
    #[must_use]
    pub fn dot(&self, rhs: &Self) -> T {
        self.w.clone() * &rhs.w
            + self.x.clone() * &rhs.x
            + self.y.clone() * &rhs.y
            + self.z.clone() * &rhs.z
    }

    /// Whether `|q|² = 1`, compared exactly (`==`). Exact for exact `T`; for `f64` a rounded
    /// norm that is not exactly 1 counts as not a unit.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Quaternion, rational};
    ///
    /// let q = Quaternion::new(rational(3, 5), rational(0, 1), rational(4, 5), rational(0, 1));
    /// assert!(q.is_unit());
    /// assert!(!(&q + &q).is_unit());
    /// ```
    #[must_use]
    pub fn is_unit(&self) -> bool {
        self.norm_squared().is_one()
    }

    /// Multiplies every coefficient by the scalar `t`.
    #[must_use]
    pub fn scale(&self, t: &T) -> Self {
        Quaternion::new(
            self.w.clone() * t,
            self.x.clone() * t,
            self.y.clone() * t,
            self.z.clone() * t,
        )
    }

    /// The Hamilton product `self · rhs` without the [`Ring::normalize_many`] hint (see
    /// `quaternion_ops.rs` for the formula). Callers that combine several products normalize
    /// once at the end.
    pub(crate) fn mul_raw(&self, rhs: &Self) -> Self {
        let (a, b) = (self, rhs);
        let s = T::sum_of_products;
        let w = s(&[
            (&a.w, &b.w, false),
            (&a.x, &b.x, true),
            (&a.y, &b.y, true),
            (&a.z, &b.z, true),
        ]);
        let x = s(&[
            (&a.w, &b.x, false),
            (&a.x, &b.w, false),
            (&a.y, &b.z, false),
            (&a.z, &b.y, true),
        ]);
        let y = s(&[
            (&a.w, &b.y, false),
            (&a.x, &b.z, true),
            (&a.y, &b.w, false),
            (&a.z, &b.x, false),
        ]);
        let z = s(&[
            (&a.w, &b.z, false),
            (&a.x, &b.y, false),
            (&a.y, &b.x, true),
            (&a.z, &b.w, false),
        ]);
        Quaternion::new(w, x, y, z)
    }

    /// `a·b + c·d` as one sum of products per coefficient (the dual part of a dual-quaternion
    /// product), for exact scalars: equal to `a.mul_raw(b).add_owned(&c.mul_raw(d))`.
    pub(crate) fn mul_add_raw(a: &Self, b: &Self, c: &Self, d: &Self) -> Self {
        let s = T::sum_of_products;
        let w = s(&[
            (&a.w, &b.w, false),
            (&a.x, &b.x, true),
            (&a.y, &b.y, true),
            (&a.z, &b.z, true),
            (&c.w, &d.w, false),
            (&c.x, &d.x, true),
            (&c.y, &d.y, true),
            (&c.z, &d.z, true),
        ]);
        let x = s(&[
            (&a.w, &b.x, false),
            (&a.x, &b.w, false),
            (&a.y, &b.z, false),
            (&a.z, &b.y, true),
            (&c.w, &d.x, false),
            (&c.x, &d.w, false),
            (&c.y, &d.z, false),
            (&c.z, &d.y, true),
        ]);
        let y = s(&[
            (&a.w, &b.y, false),
            (&a.x, &b.z, true),
            (&a.y, &b.w, false),
            (&a.z, &b.x, false),
            (&c.w, &d.y, false),
            (&c.x, &d.z, true),
            (&c.y, &d.w, false),
            (&c.z, &d.x, false),
        ]);
        let z = s(&[
            (&a.w, &b.z, false),
            (&a.x, &b.y, false),
            (&a.y, &b.x, true),
            (&a.z, &b.w, false),
            (&c.w, &d.z, false),
            (&c.x, &d.y, false),
            (&c.y, &d.x, true),
            (&c.z, &d.w, false),
        ]);
        Quaternion::new(w, x, y, z)
    }

    /// `self + rhs`, reusing `self`'s coefficients (no clones).
    #[inline]
    pub(crate) fn add_owned(self, rhs: &Self) -> Self {
        Quaternion::new(
            self.w + &rhs.w,
            self.x + &rhs.x,
            self.y + &rhs.y,
            self.z + &rhs.z,
        )
    }

    /// `self − rhs`, reusing `self`'s coefficients (no clones).
    #[inline]
    pub(crate) fn sub_owned(self, rhs: &Self) -> Self {
        Quaternion::new(
            self.w - &rhs.w,
            self.x - &rhs.x,
            self.y - &rhs.y,
            self.z - &rhs.z,
        )
    }

    /// Applies the [`Ring::normalize_many`] hint to the four coefficients, moving them (no
    /// clones).
    #[inline]
    pub(crate) fn normalized(self) -> Self {
        let mut c = self.into_coefficients();
        T::normalize_many(&mut c);
        Quaternion::from_coefficients(c)
    }
}

/// # Division
impl<T: Field> Quaternion<T> {
    /// The inverse `q⁻¹ = q̄ / |q|²`.
    ///
    /// # Errors
    /// [`Error::NotInvertible`] for the zero quaternion (and, in `f64`, for a quaternion whose
    /// squared norm underflows to 0).
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Quaternion, rational};
    ///
    /// # fn main() -> Result<(), exactdq::Error> {
    /// let q = Quaternion::new(rational(1, 1), rational(1, 1), rational(0, 1), rational(2, 1));
    /// let inv = q.try_inverse()?;
    /// assert_eq!(
    ///     inv,
    ///     Quaternion::new(rational(1, 6), rational(-1, 6), rational(0, 1), rational(-1, 3))
    /// );
    /// assert_eq!(&q * &inv, Quaternion::one());
    /// assert!(Quaternion::<exactdq::Rational>::zero().try_inverse().is_err());
    /// # Ok(())
    /// # }
    /// ```
    pub fn try_inverse(&self) -> Result<Self> {
        let n_inv = self
            .norm_squared()
            .try_inv()
            .map_err(|_| Error::NotInvertible {
                value: super::describe("quaternion", &self.coefficient_refs()),
                reason: if self.is_zero() {
                    "it is the zero quaternion".to_owned()
                } else {
                    "its squared norm w² + x² + y² + z² is zero".to_owned()
                },
            })?;
        Ok(self.conjugate().scale(&n_inv).normalized())
    }

    /// Divides every coefficient by the scalar `t`.
    ///
    /// # Errors
    /// [`Error::DivisionByZero`] when `t` is zero.
    pub fn try_div_scalar(&self, t: &T) -> Result<Self> {
        let t_inv = t.try_inv().map_err(|_| Error::DivisionByZero {
            what: format!("a quaternion divided by the scalar {}", t.describe()),
        })?;
        Ok(self.scale(&t_inv))
    }
}

//! Dual numbers `a + bε` with ε² = 0.
//!
//! Operators provided (each in the four forms `a op b`, `a op &b`, `&a op b`, `&a op &b`, plus
//! `op=` by value and by reference): `Dual + Dual`, `Dual − Dual`, `Dual × Dual`,
//! `Dual × T` (scaling), and unary `−Dual`.

use crate::error::{Error, Result};
use crate::scalar::{Field, Ring};
use core::ops::{Add, Mul, Neg, Sub};

/// A dual number `real + dual·ε`, where ε² = 0 and ε ≠ 0.
///
/// The real part is the "value" and the dual part the "infinitesimal" part: dual numbers
/// carry first-order derivatives, and dual quaternions use them as their scalars (the
/// [norm](crate::DualQuaternion::norm) of a dual quaternion is a dual number).
///
/// # Examples
/// ```
/// use exactdq::{Dual, rational};
///
/// let a = Dual::new(rational(1, 2), rational(3, 1)); // 1/2 + 3ε
/// let b = Dual::new(rational(2, 1), rational(-1, 1)); // 2 − ε
/// // (1/2 + 3ε)(2 − ε) = 1 + (−1/2 + 6)ε, because ε² = 0
/// assert_eq!(a * b, Dual::new(rational(1, 1), rational(11, 2)));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Dual<T> {
    /// The real part `a` of `a + bε`.
    pub real: T,
    /// The dual part `b` of `a + bε` (the coefficient of ε).
    pub dual: T,
}

/// # Construction and access
impl<T> Dual<T> {
    /// The dual number `real + dual·ε`.
    #[inline]
    pub const fn new(real: T, dual: T) -> Self {
        Dual { real, dual }
    }

    /// Builds `c[0] + c[1]·ε` from the coefficients in the order `[1, ε]`.
    #[inline]
    pub fn from_coefficients(c: [T; 2]) -> Self {
        let [real, dual] = c;
        Dual { real, dual }
    }

    /// The real and dual parts, consuming `self`.
    #[inline]
    pub fn into_parts(self) -> (T, T) {
        (self.real, self.dual)
    }

    /// The coefficients in the order `[1, ε]`, consuming `self`.
    #[inline]
    pub fn into_coefficients(self) -> [T; 2] {
        [self.real, self.dual]
    }
}

impl<T: Clone> Dual<T> {
    /// The coefficients in the order `[1, ε]`.
    #[inline]
    #[must_use]
    pub fn coefficients(&self) -> [T; 2] {
        [self.real.clone(), self.dual.clone()]
    }
}

/// # Ring operations (no division)
impl<T: Ring> Dual<T> {
    /// The real number `real + 0ε`.
    #[inline]
    pub fn from_real(real: T) -> Self {
        Dual::new(real, T::zero())
    }

    /// The dual number `0 + 0ε`.
    #[inline]
    pub fn zero() -> Self {
        Dual::new(T::zero(), T::zero())
    }

    /// The dual number `1 + 0ε`.
    #[inline]
    pub fn one() -> Self {
        Dual::new(T::one(), T::zero())
    }

    /// The infinitesimal unit `ε = 0 + 1ε`.
    #[inline]
    pub fn epsilon() -> Self {
        Dual::new(T::zero(), T::one())
    }

    /// Whether both parts are zero.
    #[inline]
    pub fn is_zero(&self) -> bool {
        self.real.is_zero() && self.dual.is_zero()
    }

    /// Whether the dual part is zero, i.e. `self` is a real number.
    #[inline]
    pub fn is_real(&self) -> bool {
        self.dual.is_zero()
    }

    /// The dual-number conjugate `real − dual·ε`.
    ///
    /// It satisfies `(a + bε)(a − bε) = a²`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Dual, rational};
    ///
    /// let a = Dual::new(rational(3, 2), rational(5, 1));
    /// assert_eq!(a.conjugate(), Dual::new(rational(3, 2), rational(-5, 1)));
    /// assert_eq!(&a * &a.conjugate(), Dual::from_real(rational(9, 4)));
    /// ```
    #[doc(alias = "conj")]
    #[must_use = "conjugate() returns a new value and leaves `self` unchanged"]
    pub fn conjugate(&self) -> Self {
        Dual::new(self.real.clone(), -self.dual.clone())
    }

    /// Multiplies both parts by the scalar `t`: `t·a + t·b·ε`.
    #[must_use]
    pub fn scale(&self, t: &T) -> Self {
        Dual::new(self.real.clone() * t, self.dual.clone() * t)
    }
}

/// # Division
impl<T: Field> Dual<T> {
    /// The inverse `(a + bε)⁻¹ = a⁻¹ − b·a⁻²·ε`.
    ///
    /// # Errors
    /// [`Error::NotInvertible`] when the real part `a` is zero: a dual number with zero real
    /// part (such as ε itself) has no inverse, because `(bε)(c + dε) = bcε` is never 1.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Dual, rational};
    ///
    /// # fn main() -> Result<(), exactdq::Error> {
    /// let a = Dual::new(rational(2, 1), rational(1, 1)); // 2 + ε
    /// let inv = a.try_inverse()?;
    /// assert_eq!(inv, Dual::new(rational(1, 2), rational(-1, 4))); // 1/2 − ε/4
    /// assert_eq!(a * inv, Dual::one());
    ///
    /// let eps = Dual::new(rational(0, 1), rational(1, 1));
    /// assert!(eps.try_inverse().is_err());
    /// # Ok(())
    /// # }
    /// ```
    pub fn try_inverse(&self) -> Result<Self> {
        let a_inv = self.real.try_inv().map_err(|_| Error::NotInvertible {
            value: super::describe("dual number", &[&self.real, &self.dual]),
            reason: "its real part is zero, and a dual number with zero real part has no inverse"
                .to_owned(),
        })?;
        let dual = -(self.dual.clone() * &a_inv * &a_inv);
        Ok(Dual::new(a_inv, dual))
    }

    /// Divides both parts by the scalar `t`.
    ///
    /// # Errors
    /// [`Error::DivisionByZero`] when `t` is zero.
    pub fn try_div_scalar(&self, t: &T) -> Result<Self> {
        let t_inv = t.try_inv().map_err(|_| Error::DivisionByZero {
            what: format!("a dual number divided by the scalar {}", t.describe()),
        })?;
        Ok(self.scale(&t_inv))
    }
}

// (a + bε) + (c + dε) = (a + c) + (b + d)ε
impl<'b, T: Ring> Add<&'b Dual<T>> for &Dual<T> {
    type Output = Dual<T>;
    fn add(self, rhs: &'b Dual<T>) -> Dual<T> {
        Dual::new(self.real.clone() + &rhs.real, self.dual.clone() + &rhs.dual)
    }
}
forward_binop!([T: Ring] Dual<T>, Dual<T>, Add, add, AddAssign, add_assign; T: Ring);

// (a + bε) − (c + dε) = (a − c) + (b − d)ε
impl<'b, T: Ring> Sub<&'b Dual<T>> for &Dual<T> {
    type Output = Dual<T>;
    fn sub(self, rhs: &'b Dual<T>) -> Dual<T> {
        Dual::new(self.real.clone() - &rhs.real, self.dual.clone() - &rhs.dual)
    }
}
forward_binop!([T: Ring] Dual<T>, Dual<T>, Sub, sub, SubAssign, sub_assign; T: Ring);

// (a + bε)(c + dε) = ac + (ad + bc)ε, since ε² = 0
impl<'b, T: Ring> Mul<&'b Dual<T>> for &Dual<T> {
    type Output = Dual<T>;
    fn mul(self, rhs: &'b Dual<T>) -> Dual<T> {
        let real = self.real.clone() * &rhs.real;
        let dual = self.real.clone() * &rhs.dual + self.dual.clone() * &rhs.real;
        Dual::new(real, dual)
    }
}
forward_binop!([T: Ring] Dual<T>, Dual<T>, Mul, mul, MulAssign, mul_assign; T: Ring);

// (a + bε)·t = at + btε
impl<'b, T: Ring> Mul<&'b T> for &Dual<T> {
    type Output = Dual<T>;
    fn mul(self, rhs: &'b T) -> Dual<T> {
        self.scale(rhs)
    }
}
forward_binop!([T: Ring] Dual<T>, T, Mul, mul, MulAssign, mul_assign; T: Ring);

// −(a + bε) = −a − bε
impl<T: Ring> Neg for &Dual<T> {
    type Output = Dual<T>;
    fn neg(self) -> Dual<T> {
        Dual::new(-self.real.clone(), -self.dual.clone())
    }
}
forward_neg!([T: Ring] Dual<T>; T: Ring);

//! The number layer: the scalar traits the algebra is generic over, and their implementations.
//!
//! The traits are small and each is a *capability*:
//!
//! | trait | what it gives | exact fields | `f64` |
//! |---|---|---|---|
//! | [`Ring`] | `+ − ×`, by value and by reference, embedding of ℚ | exact | rounded |
//! | [`Field`] | division, as a fallible operation | exact, errors on 0 | errors on 0 |
//! | [`Signed`] | the exact sign, hence a total order | exact | IEEE |
//! | [`ToF64`] | conversion to `f64` | correctly rounded | identity |
//! | [`Sqrt`] | square root, fallible | "not in this field" | `f64::sqrt` |
//! | [`Trig`] | cos and sin of rational multiples of π, fallible | "not in this field" | `f64::cos` |
//!
//! An exact field answers "not in this field" ([`Error::NotInField`](crate::Error::NotInField))
//! instead of approximating.
//!
//! Implementations: [`Rational`] (ℚ, num-rational's `BigRational`), [`Quadratic`] (ℚ(√d) for
//! any square-free `d`), [`Real`] (any real number field, built at run time as values need
//! it: several and nested square roots, cyclotomic and user-given number fields; its `sqrt`
//! and trigonometry never answer "not in this field"), and `f64`.
//!
//! # Laws
//! For every `Ring`: `+` and `×` are associative and commutative, `×` distributes over `+`,
//! `0` and `1` are identities, `a + (−a) = 0`. Exact implementations satisfy them with `==`;
//! `f64` up to rounding.

mod accumulate;
pub(crate) mod cyclotomic;
#[cfg(test)]
mod examples;
mod float;
pub(crate) mod fraction;
mod pi;
pub(crate) mod poly;
mod quadratic;
mod rational;
pub(crate) mod real;
mod round;
mod square_free;
mod trig;

pub(crate) use pi::pi_fraction_to_f64;
pub use poly::Poly;
pub use quadratic::{Q3, Quadratic};
pub use rational::{Rational, rational, try_rational};
pub use real::{
    AngleBasis, AnglePower, AngleTerm, FieldView, Generator, Limits, MAX_ANGLE_DEGREE, Real,
    RealView, RootOf, SquareRoot, Term,
};
pub(crate) use round::ratio_to_f64;
pub(crate) use trig::pi_fraction_text;
pub(crate) use trig::reduce_fraction;

use crate::error::Result;
use num_traits::{One, Zero};
use std::cmp::Ordering;
use std::fmt::Debug;
use std::ops::{Add, Mul, Neg, Sub};

/// A commutative ring with identity that the algebra is generic over.
///
/// Operators come by value and with a borrowed right-hand side (`a + &b`), so generic code can
/// avoid clones without extra `where` clauses.
///
/// # Laws
/// `a + b = b + a`, `(a + b) + c = a + (b + c)`, `a·(b + c) = a·b + a·c`, `a·b = b·a`,
/// `(a·b)·c = a·(b·c)`, `0 + a = a`, `1·a = a`, `a + (−a) = 0`.
pub trait Ring:
    Sized
    + Clone
    + PartialEq
    + Debug
    + Zero
    + One
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
{
    /// The integer `n` in this ring.
    fn from_i64(n: i64) -> Self;

    /// The rational number `r` in this ring: exact for exact fields, rounded for `f64`.
    fn from_rational(r: &Rational) -> Self;

    /// Whether arithmetic in this ring is exact (`false` only for floating point).
    fn is_exact() -> bool;

    /// A representation hint: the values belong together (the coefficients of one quaternion or
    /// dual quaternion). An implementation may bring them to a shared, reduced form (for example
    /// one common denominator). It never changes any value. The default does nothing.
    fn normalize_many(_values: &mut [Self]) {}

    /// A representation hint for results: each value is moved into the smallest field that
    /// holds it. It never changes a value. The default does nothing (`f64`, [`Rational`] and
    /// [`Quadratic`] have one field each); [`Real`] overrides it with
    /// [`Real::in_smallest_field`], which the geometry applies to the points, coordinates and
    /// matrices it returns (a point moved by a rotation by θ is computed with cos(θ/2) and
    /// sin(θ/2) and needs only cos θ and sin θ), not to intermediate values.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Real, Ring};
    /// // cos(π/9) = 2cos²(π/18) − 1, computed in ℚ(cos(π/18)) of degree 6
    /// let c = Real::cos_pi(1, 18)?;
    /// let mut v = [Real::from(2) * &c * &c - Real::from(1), Real::from(3)];
    /// Real::move_to_smallest_fields(&mut v);
    /// assert_eq!(v[0], Real::cos_pi(1, 9)?);
    /// assert_eq!(v[0].degree(), 3);
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    fn move_to_smallest_fields(_values: &mut [Self]) {}

    /// A short plain-text form of the value for error messages (`1/2`, `4/3 - 1·√3`).
    /// Rendering proper (LaTeX, the paper's layout) is the `render` layer's job.
    fn describe(&self) -> String {
        format!("{self:?}")
    }

    /// `self · rhs`, borrowing both. The default clones `self`; big-number types override it
    /// to multiply without the clone (the algebra's products use it).
    fn mul_ref(&self, rhs: &Self) -> Self {
        self.clone() * rhs
    }

    /// `Σ ±(lhs · rhs)` over `terms`, a product subtracted when its flag is `true`: one
    /// coefficient of a quaternion product. The default multiplies and adds in order (the first
    /// product, then each next one added or subtracted), which is what `f64` relies on for its
    /// results to the last bit; exact types override it to sum without intermediate values.
    fn sum_of_products(terms: &[(&Self, &Self, bool)]) -> Self {
        fold_products(terms)
    }

    /// The product of two dual quaternions given by their coefficients `[1, i, j, k, ε, εi,
    /// εj, εk]`, already brought to the form [`Ring::normalize_many`] gives, when this scalar
    /// has a faster way to it than the algebra's formula (products and sums one at a time, then
    /// the hint); `None`, the default, lets the algebra compute it. An implementation returns
    /// exactly the values of the formula.
    fn dual_quaternion_product(_a: [&Self; 8], _b: [&Self; 8]) -> Option<[Self; 8]> {
        None
    }

    /// [`Ring::dual_quaternion_product`] with one operand given mutably, whose memory the
    /// product reuses: writes `owned · other` (when `owned_on_left`) or `other · owned` into
    /// `owned` and returns `true`, or leaves `owned` as it is and returns `false` (the default)
    /// for the algebra to compute it. In a chain `m = d * m` the composite's big integers then
    /// hold the next composite, and no memory is allocated or freed for it.
    fn dual_quaternion_product_into(
        _other: [&Self; 8],
        _owned: [&mut Self; 8],
        _owned_on_left: bool,
    ) -> bool {
        false
    }

    /// `Ok(())` for a usable value; the error an invalid value carries otherwise.
    ///
    /// Infallible operators (`+`, `×`) of a scalar whose fields grow at run time
    /// ([`Real`]) cannot return an error; a result they could not compute is an invalid value
    /// that carries the error. Functions that return a `Result` call this on their results.
    /// The default (every value is usable) is right for all other scalars.
    fn check(&self) -> Result<()> {
        Ok(())
    }

    /// `2·self`, without building the constant 2.
    fn double(&self) -> Self {
        self.clone() + self
    }
}

/// `Σ ±(lhs · rhs)` one product at a time, in order: the first product, then each next one
/// added or subtracted ([`Ring::sum_of_products`]'s default).
pub(crate) fn fold_products<T: Ring>(terms: &[(&T, &T, bool)]) -> T {
    let mut it = terms.iter();
    let Some(&(x, y, neg)) = it.next() else {
        return T::zero();
    };
    let first = x.mul_ref(y);
    let mut acc = if neg { -first } else { first };
    for &(x, y, neg) in it {
        let p = x.mul_ref(y);
        acc = if neg { acc - p } else { acc + p };
    }
    acc
}

/// A ring in which every non-zero element has an inverse. Division is fallible: dividing by an
/// exact zero is an [`Error::DivisionByZero`](crate::Error::DivisionByZero), never a panic.
pub trait Field: Ring {
    /// The multiplicative inverse, or an error when `self` is zero.
    fn try_inv(&self) -> Result<Self>;

    /// `self / rhs`, or an error when `rhs` is zero.
    fn try_div(&self, rhs: &Self) -> Result<Self> {
        Ok(self.clone() * &rhs.try_inv()?)
    }

    /// `self / 2`, exact (never routed through `f64`).
    fn half(&self) -> Self {
        self.clone() * &Self::from_rational(&rational(1, 2))
    }
}

/// An ordered ring: the exact sign of every element, and so a total order.
pub trait Signed: Ring {
    /// The sign of `self` compared with zero, decided exactly (no floating point for exact types).
    fn sign(&self) -> Ordering;

    /// Compares two values exactly through the sign of their difference.
    fn cmp_exact(&self, other: &Self) -> Ordering {
        (self.clone() - other).sign()
    }

    /// The absolute value.
    fn abs_exact(&self) -> Self {
        if self.sign() == Ordering::Less {
            -self.clone()
        } else {
            self.clone()
        }
    }
}

/// Conversion to `f64`. For exact types it is **correctly rounded** (round to nearest, ties to
/// even), even when the value is a difference of nearly equal large numbers.
pub trait ToF64 {
    /// The nearest `f64` to the exact value.
    fn to_f64(&self) -> f64;
}

/// Square roots as a fallible capability: an exact field returns the root when it lies in the
/// field and [`Error::NotInField`](crate::Error::NotInField) otherwise.
pub trait Sqrt: Field {
    /// The non-negative square root of `self`.
    ///
    /// # Errors
    /// [`Error::NegativeSqrt`](crate::Error::NegativeSqrt) for a negative value;
    /// [`Error::NotInField`](crate::Error::NotInField) when the root is not in the field.
    fn try_sqrt(&self) -> Result<Self>;
}

/// Cosine and sine of rational multiples of π, as a fallible capability.
pub trait Trig: Field {
    /// `(cos(pπ/q), sin(pπ/q))`.
    ///
    /// # Errors
    /// [`Error::InvalidAngle`](crate::Error::InvalidAngle) when `q == 0`;
    /// [`Error::NotInField`](crate::Error::NotInField) when the cosine or sine is not in the
    /// field (the message says what it needs, e.g. `√(2 + √2)` for cos(π/8)).
    fn try_cos_sin_pi(p: i64, q: i64) -> Result<(Self, Self)>;
}

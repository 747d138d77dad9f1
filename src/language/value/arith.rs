//! The arithmetic of the language's values: sums, products, quotients, inverses, integer
//! powers, square roots, cosines and sines, and the exact comparison of claims.
//!
//! Angle arithmetic is computed on the rationals r of r·π (bounded by the shadow's size) and
//! the result made an [`Angle`]; an angle whose reduced p/q does not fit in 64 bits is a limit
//! error where it is made.

use num_traits::{One, ToPrimitive, Zero};

use super::shadow::{self, angle, rational_cos_sin, rational_sqrt, shadow_add, shadow_mul};
use super::{LangScalar, OpResult, Shared, Value, math, type_err};
use crate::geometry::{Angle, Matrix};
use crate::language::error::ErrorKind;
use crate::scalar::Rational;

/// The angle `a` over the non-zero rational `r`, in machine words, when both fit in them.
fn angle_over_small(a: Angle, r: &Rational) -> Option<Angle> {
    angle_scaled(a, r.denom().to_i64()?, r.numer().to_i64()?)
}

/// The angle `a` times the rational `r`, in machine words, when both fit in them (`1*pi/3`,
/// `23*pi/180`: the common case): the value `angle(shadow_mul(…))` makes, without big rationals.
fn angle_times_small(a: Option<Angle>, r: &Rational) -> Option<Angle> {
    angle_scaled(a?, r.numer().to_i64()?, r.denom().to_i64()?)
}

/// The angle `a·n/d` (`d ≠ 0`), reduced in `i128`, when it fits in an [`Angle`].
fn angle_scaled(a: Angle, n: i64, d: i64) -> Option<Angle> {
    use num_integer::Integer;
    if d == 0 {
        return None;
    }
    let p = i128::from(a.numer()) * i128::from(n);
    let q = i128::from(a.denom()) * i128::from(d);
    // q ≠ 0, so the gcd is not 0
    let g = p.gcd(&q);
    Angle::pi_fraction(i64::try_from(p / g).ok()?, i64::try_from(q / g).ok()?).ok()
}

/// Whether `v` is an angle (of either width), without making its rational.
fn is_angle<T>(v: &Value<T>) -> bool {
    matches!(v, Value::Trace(Shared::Angle(_), _) | Value::WideAngle(_))
}

/// The rational r of the angle r·π.
pub(super) fn angle_rational(a: Angle) -> Rational {
    Rational::new(a.numer().into(), a.denom().into())
}

impl<T: LangScalar> Value<T> {
    /// `-self`.
    #[must_use]
    pub fn neg(&self) -> Value<T> {
        match self {
            // −p·π/q as p·π/(−q): reduced, it fits for every Angle
            Value::Trace(Shared::Angle(a), _) => {
                Value::angle(Angle::pi_fraction(a.numer(), -a.denom()).unwrap_or(*a))
            }
            // coefficient by coefficient; a line with its direction reversed is the same line,
            // a plane likewise
            Value::Trace(v, r) => Value::Trace(v.map(&|x: &T| -x.clone()), r.as_ref().map(|r| -r)),
            Value::WideAngle(r) => Value::WideAngle(-r),
            Value::Record(fields) => {
                Value::Record(fields.iter().map(|(n, v)| (n.clone(), v.neg())).collect())
            }
            Value::Expression {
                plain,
                latex,
                approx,
            } => Value::Expression {
                plain: format!("-({plain})"),
                latex: format!("-\\left({latex}\\right)"),
                approx: -approx,
            },
            Value::Approx(v) => Value::Approx(Box::new(v.neg())),
        }
    }

    /// `self + rhs`.
    pub(crate) fn add(&self, rhs: &Self) -> OpResult<Value<T>> {
        match (self.angle_multiple(), rhs.angle_multiple()) {
            (Some(a), Some(b)) => return angle(shadow_add(&a, &b)),
            (Some(_), None) | (None, Some(_)) => {
                let (a, other) = if self.angle_multiple().is_some() {
                    (self, rhs)
                } else {
                    (rhs, self)
                };
                return if other.as_rational().is_some_and(Zero::is_zero) {
                    Ok(a.clone())
                } else {
                    type_err(format!(
                        "cannot add an angle (a multiple of π) and {}: the sum is not a rational \
                         multiple of π, and only those are exact values",
                        other.kind_words()
                    ))
                };
            }
            (None, None) => {}
        }
        // `s + \vec v`: the quaternion s + v
        if let Some(q) = super::tuples::add_vector(self, rhs) {
            return Ok(q);
        }
        match (self.shared(), rhs.shared()) {
            (Some(Shared::Vector(a)), Some(Shared::Vector(b))) => {
                Ok(Value::vector(zip3(a, b, |x, y| x.clone() + y)))
            }
            (Some(Shared::Matrix(a)), Some(Shared::Matrix(b)))
                if a.rows() == b.rows() && a.cols() == b.cols() =>
            {
                let entries = a.entries().iter().zip(b.entries());
                Ok(Value::matrix(shape(
                    a.rows(),
                    a.cols(),
                    entries.map(|(x, y)| x.clone() + y).collect(),
                )))
            }
            _ => promoted_op(self, rhs, Op::Add),
        }
    }

    /// `self − rhs`.
    pub(crate) fn sub(&self, rhs: &Self) -> OpResult<Value<T>> {
        self.add(&rhs.neg())
    }

    /// `self · rhs` (quaternion products are not commutative: the order is kept).
    pub(crate) fn mul(&self, rhs: &Self) -> OpResult<Value<T>> {
        // the kinds first: an angle's rational is made only when it is needed
        let (self_angle, rhs_angle) = (is_angle(self), is_angle(rhs));
        if self_angle && rhs_angle {
            return type_err(
                "cannot multiply two angles: π² is not an algebraic number; exact values \
                 use π only in angles (rational multiples of π such as 2*pi/5)",
            );
        }
        if self_angle || rhs_angle {
            let (ang, other) = if self_angle { (self, rhs) } else { (rhs, self) };
            return match other.as_rational() {
                Some(r) => match angle_times_small(ang.as_angle(), r) {
                    Some(small) => Ok(Value::angle(small)),
                    None => angle(shadow_mul(&ang.angle_multiple().unwrap_or_default(), r)),
                },
                None if other.as_scalar().is_some() => type_err(
                    "an angle times an irrational number is not a rational multiple of π; \
                     exactdq's exact angles are rational multiples of π such as 23*pi/180",
                ),
                None => type_err(format!(
                    "cannot multiply an angle and {}",
                    other.kind_words()
                )),
            };
        }
        match (self.shared(), rhs.shared()) {
            (Some(Shared::Scalar(s)), Some(Shared::Vector(v)))
            | (Some(Shared::Vector(v)), Some(Shared::Scalar(s))) => {
                Ok(Value::vector(v.clone().map(|x| x * s)))
            }
            (Some(Shared::Vector(_)), Some(Shared::Vector(_))) => {
                type_err("cannot multiply two vectors; use dot(u, v) or cross(u, v)")
            }
            (Some(Shared::Scalar(s)), Some(Shared::Matrix(m)))
            | (Some(Shared::Matrix(m)), Some(Shared::Scalar(s))) => {
                Ok(Value::matrix(m.map(|x| x.clone() * s)))
            }
            (Some(Shared::Matrix(a)), Some(Shared::Matrix(b))) => matrix_product(a, b),
            (Some(Shared::Matrix(m)), Some(Shared::Vector(v))) => {
                super::products::matrix_vector(m, v)
            }
            // the common case of a chain: no promotion, so no copies of the operands
            (Some(Shared::DualQuaternion(x)), Some(Shared::DualQuaternion(y))) => {
                Ok(Value::dual_quaternion(x * y))
            }
            _ => promoted_op(self, rhs, Op::Mul),
        }
    }

    /// `self / rhs`: by a non-zero number or dual number, or an angle by an angle.
    pub(crate) fn div(&self, rhs: &Self) -> OpResult<Value<T>> {
        if let (Some(a), Some(b)) = (self.angle_multiple(), rhs.angle_multiple()) {
            if b.is_zero() {
                return math(crate::Error::DivisionByZero {
                    what: "division by the angle 0".into(),
                });
            }
            return Ok(Value::rational(a / b));
        }
        // an angle over a rational in machine words (`pi/3`, `23*pi/180`): the same angle as the
        // product by the inverse below, without computing the inverse
        if let (Some(a), Some(q)) = (self.as_angle(), rhs.as_rational()) {
            if let Some(small) = angle_over_small(a, q) {
                return Ok(Value::angle(small));
            }
        }
        // a fraction of rationals (every `p/q` written in a script): the quotient at once,
        // the same value as the product by the inverse below, without computing it in `T`
        if let (Some(p), Some(q)) = (self.as_rational(), rhs.as_rational()) {
            if !q.is_zero() && shadow::fits_product(p, q) {
                return Ok(Value::rational(shadow::quotient(p, q)));
            }
        }
        match rhs.shared() {
            Some(Shared::Scalar(_) | Shared::Dual(_)) => {
                let inv = rhs.inv()?;
                let plain_kind = matches!(self, Value::WideAngle(_))
                    || matches!(
                        self.shared(),
                        Some(Shared::Angle(_) | Shared::Vector(_) | Shared::Matrix(_))
                    );
                if plain_kind && matches!(rhs.shared(), Some(Shared::Dual(_))) {
                    return type_err(format!(
                        "cannot divide {} by a dual number",
                        self.kind_words()
                    ));
                }
                self.mul(&inv)
            }
            Some(Shared::Quaternion(_) | Shared::DualQuaternion(_)) => type_err(format!(
                "division by {} is ambiguous (quaternion products do not commute): write \
                 a * inv(b) or inv(b) * a",
                rhs.kind_words()
            )),
            _ => type_err(format!(
                "cannot divide {} by {}",
                self.kind_words(),
                rhs.kind_words()
            )),
        }
    }

    /// The inverse of a number, dual number, quaternion or dual quaternion.
    pub(crate) fn inv(&self) -> OpResult<Value<T>> {
        let r = match self {
            Value::Trace(Shared::Scalar(x), r) => {
                if r.as_ref().is_some_and(Zero::is_zero) {
                    return math(crate::Error::DivisionByZero {
                        what: "the inverse of 0".into(),
                    });
                }
                x.try_inv()
                    .map(|v| Value::scalar_with(v, r.as_ref().map(|r| r.recip())))
            }
            Value::Trace(Shared::Dual(d), _) => d.try_inverse().map(Value::dual),
            Value::Trace(Shared::Quaternion(q), _) => q.try_inverse().map(Value::quaternion),
            Value::Trace(Shared::DualQuaternion(q), _) => {
                q.try_inverse().map(Value::dual_quaternion)
            }
            other => return type_err(format!("{} has no inverse", capital(other.kind_words()))),
        };
        r.or_else(math)
    }

    /// `self ^ n` for an integer `n` (negative: a power of the inverse).
    pub(crate) fn pow(&self, n: i64) -> OpResult<Value<T>> {
        if n < 0 {
            return self.inv()?.pow(n.checked_neg().unwrap_or(i64::MAX));
        }
        if self.angle_multiple().is_some() {
            return if n == 1 {
                Ok(self.clone())
            } else {
                type_err("a power of an angle is not an angle: π² is not algebraic")
            };
        }
        if let Some(Shared::Vector(_) | Shared::Matrix(_)) = self.shared() {
            return type_err(format!("cannot take a power of {}", self.kind_words()));
        }
        let mut result: Value<T> = Value::rational(Rational::one())
            .promote(self.algebra_level().unwrap_or(0))
            .unwrap_or_else(|| Value::rational(Rational::one()));
        let mut base = self.clone();
        let mut e = n;
        while e > 0 {
            if e & 1 == 1 {
                result = result.mul(&base)?;
                result.check()?;
            }
            e >>= 1;
            if e > 0 {
                base = base.mul(&base)?;
                base.check()?;
            }
        }
        Ok(result)
    }

    /// The square root of a non-negative number; of a dual number a + bε with a > 0 (also a
    /// quaternion or dual quaternion that is one, such as q q̄), the dual square root
    /// √a + b/(2√a) ε.
    pub(crate) fn sqrt(&self) -> OpResult<Value<T>> {
        if let Some(d) = self.as_dual_number() {
            return super::norms::dual_sqrt(&d);
        }
        let Value::Trace(Shared::Scalar(x), r) = self else {
            return type_err(format!(
                "sqrt takes a number or a dual number, not {}",
                self.kind_words()
            ));
        };
        let root = match x.try_sqrt() {
            Ok(v) => v,
            Err(e) => return math(e),
        };
        Ok(Value::scalar_with(root, r.as_ref().and_then(rational_sqrt)))
    }

    /// `(cos, sin)` of an angle (or of the number 0).
    pub(crate) fn cos_sin(&self) -> OpResult<(Value<T>, Value<T>)> {
        let a = match self {
            Value::Trace(Shared::Angle(a), _) => *a,
            Value::WideAngle(r) => reduced_angle(r)?,
            Value::Trace(Shared::Scalar(_), Some(r)) if r.is_zero() => Angle::zero(),
            Value::Trace(Shared::Scalar(_), _) => {
                return type_err(
                    "cos and sin are exact only for rational multiples of π: write the angle \
                     with pi, e.g. cos(pi/3) or sin(23*pi/180)",
                );
            }
            other => {
                return type_err(format!(
                    "cos and sin take an angle, not {}",
                    other.kind_words()
                ));
            }
        };
        let (c, s) = match T::try_cos_sin_pi(a.numer(), a.denom()) {
            Ok(cs) => cs,
            Err(e) => return math(e),
        };
        let (rc, rs) = rational_cos_sin(&angle_rational(a));
        Ok((Value::scalar_with(c, rc), Value::scalar_with(s, rs)))
    }

    /// Compares exactly: the components that differ, as (component name, this value's
    /// coefficient, the other's). Values of different algebra kinds are compared at their
    /// common kind (a quaternion is a dual quaternion with dual part 0).
    pub(crate) fn differences<'a>(&'a self, other: &'a Self) -> OpResult<Vec<(String, T, T)>> {
        match (self.angle_multiple(), other.angle_multiple()) {
            (Some(x), Some(y)) => {
                return Ok(if x == y {
                    Vec::new()
                } else {
                    let f = |r: &Rational| T::from_rational(r);
                    vec![("angle/π".into(), f(&x), f(&y))]
                });
            }
            (Some(x), None) | (None, Some(x)) => {
                let number = if self.angle_multiple().is_some() {
                    other
                } else {
                    self
                };
                if let Some(y) = number.as_scalar() {
                    let both_zero = x.is_zero() && number.as_rational().is_some_and(Zero::is_zero);
                    return if both_zero {
                        Ok(Vec::new())
                    } else {
                        type_err(format!(
                            "cannot compare the angle {x}·π with the number {}: π is \
                             transcendental, so they are never equal unless both are 0",
                            y.describe()
                        ))
                    };
                }
            }
            (None, None) => {}
        }
        let (a, b) = match (self.shared(), other.shared()) {
            (Some(Shared::Vector(_)), Some(Shared::Vector(_)))
            | (Some(Shared::Line(_)), Some(Shared::Line(_)))
            | (Some(Shared::Plane(_)), Some(Shared::Plane(_))) => (self.clone(), other.clone()),
            // a vector is the pure quaternion v₁i + v₂j + v₃k (a determinant of i, j, k is one)
            (Some(Shared::Vector(_)), Some(Shared::Quaternion(_)))
            | (Some(Shared::Quaternion(_)), Some(Shared::Vector(_))) => {
                let lift = |v: &Self| {
                    super::tuples::pure_quaternion(v).map_or_else(|| v.clone(), Value::quaternion)
                };
                (lift(self), lift(other))
            }
            (Some(Shared::Matrix(m)), Some(Shared::Matrix(n))) => {
                if m.rows() != n.rows() || m.cols() != n.cols() {
                    return type_err(format!(
                        "cannot compare a {}×{} matrix with a {}×{} matrix",
                        m.rows(),
                        m.cols(),
                        n.rows(),
                        n.cols()
                    ));
                }
                (self.clone(), other.clone())
            }
            _ => match Value::promoted_pair(self, other) {
                Some(pair) => pair,
                None => {
                    return type_err(format!(
                        "cannot compare {} with {}",
                        self.kind_words(),
                        other.kind_words()
                    ));
                }
            },
        };
        let names = a.component_names();
        Ok(a.coefficients()
            .into_iter()
            .zip(b.coefficients())
            .zip(names)
            .filter(|((x, y), _)| x != y)
            .map(|((x, y), n)| (n, x.clone(), y.clone()))
            .collect())
    }
}

/// A sum or a product.
#[derive(Clone, Copy)]
enum Op {
    Add,
    Mul,
}

/// `a op b` for two algebra values, at their common level (see `Value::promoted_pair`); a
/// scalar's rational is carried when both have one and the result fits.
fn promoted_op<T: LangScalar>(a: &Value<T>, b: &Value<T>, op: Op) -> OpResult<Value<T>> {
    let Some((Value::Trace(x, r), Value::Trace(y, s))) = Value::promoted_pair(a, b) else {
        let (a, b) = (a.kind_words(), b.kind_words());
        return type_err(match op {
            Op::Add => format!("cannot add {a} and {b}"),
            Op::Mul => format!("cannot multiply {a} by {b}"),
        });
    };
    Ok(match (x, y) {
        (Shared::Scalar(x), Shared::Scalar(y)) => {
            let rs = r.zip(s);
            match op {
                Op::Add => Value::scalar_with(x + &y, rs.and_then(|(r, s)| shadow_add(&r, &s))),
                Op::Mul => {
                    Value::scalar_with(x.mul_ref(&y), rs.and_then(|(r, s)| shadow_mul(&r, &s)))
                }
            }
        }
        (Shared::Dual(x), Shared::Dual(y)) => Value::dual(match op {
            Op::Add => x + y,
            Op::Mul => &x * &y,
        }),
        (Shared::Quaternion(x), Shared::Quaternion(y)) => Value::quaternion(match op {
            Op::Add => x + y,
            Op::Mul => &x * &y,
        }),
        (Shared::DualQuaternion(x), Shared::DualQuaternion(y)) => {
            Value::dual_quaternion(match op {
                Op::Add => x + y,
                Op::Mul => &x * &y,
            })
        }
        _ => return type_err("cannot combine these values"),
    })
}

/// The product of two matrices, or why their shapes do not allow one.
fn matrix_product<T: LangScalar>(a: &Matrix<T>, b: &Matrix<T>) -> OpResult<Value<T>> {
    let (rows, cols, r2, c2) = (a.rows(), a.cols(), b.rows(), b.cols());
    if cols != r2 {
        return type_err(format!(
            "cannot multiply a {rows}×{cols} matrix by a {r2}×{c2} matrix"
        ));
    }
    let (x, y) = (a.entries(), b.entries());
    let mut out = Vec::with_capacity(rows * c2);
    for i in 0..rows {
        for j in 0..c2 {
            let mut acc = T::zero();
            for k in 0..cols {
                acc = acc + &x[i * cols + k].mul_ref(&y[k * c2 + j]);
            }
            out.push(acc);
        }
    }
    Ok(Value::matrix(shape(rows, c2, out)))
}

/// A matrix whose shape is right by construction (the shape of an operand or of a product).
fn shape<T>(rows: usize, cols: usize, entries: Vec<T>) -> Matrix<T> {
    Matrix::from_shape(rows, cols, entries)
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map_or_else(String::new, |f| f.to_uppercase().chain(c).collect())
}

fn zip3<T: Clone>(a: &[T; 3], b: &[T; 3], f: impl Fn(&T, &T) -> T) -> [T; 3] {
    [f(&a[0], &b[0]), f(&a[1], &b[1]), f(&a[2], &b[2])]
}

/// The angle `r·π` as an [`Angle`], reduced modulo 4π first (r ↦ r − 4k into (−2, 2]), which
/// changes neither its cosine and sine nor the rotation by it (whose half-angle moves by a
/// multiple of 2π): `10^20*pi/3` is the angle 4π/3. A limit error when the reduced denominator
/// does not fit in 64 bits (no reduction shortens it).
pub(crate) fn reduced_angle(r: &Rational) -> OpResult<Angle> {
    use num_integer::Integer;
    if let Ok((p, q)) = angle_parts(r) {
        return Angle::pi_fraction(p, q)
            .map_err(|e| super::OpError::new(ErrorKind::Limit, e.to_string()));
    }
    let (numer, denom) = (r.numer(), r.denom());
    let four = denom * 4u8;
    let mut p = numer.mod_floor(&four);
    if p > denom * 2u8 {
        p -= &four;
    }
    match (p.to_i64(), denom.to_i64()) {
        (Some(p), Some(q)) => Angle::pi_fraction(p, q)
            .map_err(|e| super::OpError::new(ErrorKind::Limit, e.to_string())),
        _ => Err(super::OpError::new(
            ErrorKind::Limit,
            format!(
                "the angle {}·π has a denominator past 64 bits (reducing it modulo 4π does not \
                 shorten a denominator); exact angles are p·π/q with p and q that fit in 64 \
                 bits",
                crate::scalar::real::rational_text(r)
            ),
        )),
    }
}

/// `(p, q)` of the angle `r·π` as `i64`s.
pub(crate) fn angle_parts(r: &Rational) -> OpResult<(i64, i64)> {
    match (r.numer().to_i64(), r.denom().to_i64()) {
        (Some(p), Some(q)) => Ok((p, q)),
        _ => Err(super::OpError::new(
            ErrorKind::Limit,
            format!(
                "the angle {}·π has a numerator or denominator past 64 bits; exact angles are \
                 p·π/q with p and q that fit in 64 bits",
                crate::scalar::real::rational_text(r)
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::{Angle, Rational, angle_over_small, angle_rational, angle_times_small};
    use proptest::prelude::*;

    /// The angle of the rational r·π, reduced, when it fits (what the big-rational path makes).
    fn reference(r: &Rational) -> Option<Angle> {
        use num_traits::ToPrimitive;
        Angle::pi_fraction(r.numer().to_i64()?, r.denom().to_i64()?).ok()
    }

    proptest! {
        #[test]
        fn the_machine_word_angle_paths_agree_with_the_rationals(
            p in -10_000i64..10_000, q in 1i64..10_000, n in -1_000i64..1_000, d in 1i64..1_000,
        ) {
            let a = Angle::pi_fraction(p, q).expect("q > 0");
            let r = Rational::new(n.into(), d.into());
            prop_assert_eq!(angle_times_small(Some(a), &r), reference(&(angle_rational(a) * &r)));
            if n != 0 {
                prop_assert_eq!(angle_over_small(a, &r), reference(&(angle_rational(a) / &r)));
            } else {
                prop_assert_eq!(angle_over_small(a, &r), None);
            }
        }
    }

    #[test]
    fn words_that_overflow_take_the_rationals() {
        let a = Angle::pi_fraction(i64::MAX, 1).expect("fits");
        let r = Rational::new(3.into(), 1.into());
        assert_eq!(angle_times_small(Some(a), &r), None);
        assert_eq!(angle_times_small(None, &r), None);
    }
}

//! The functions of ℚ(√D) beyond its field operations: conversion to `f64`, square roots, cos and sin.

use super::*;

impl<const D: i64> ToF64 for Quadratic<D> {
    /// Correctly rounded, even under cancellation: `(√2 − 1)³⁰ = 152139002499 − 107578520350√2`
    /// gives `3.2865…e-12`, not the `0` (or noise) that evaluating it in `f64` gives.
    ///
    /// The value is enclosed between two rationals from an integer square root with `k` extra
    /// bits; when both round to the same `f64`, that is the answer, otherwise `k` grows. An
    /// irrational value is never exactly halfway between two floats, so this terminates. Under
    /// cancellation (`a`, `b` of opposite signs) the value is rewritten
    /// `(a² − D·b²)/(a − b√D)`, whose denominator has no cancellation.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Quadratic, ToF64, rational};
    /// let x = Quadratic::<2>::new(rational(152139002499, 1), rational(-107578520350, 1));
    /// assert_eq!(x.to_f64(), 3.286468241457587e-12); // ≈ 3.2865e-12
    /// ```
    fn to_f64(&self) -> f64 {
        if self.b.is_zero() {
            return ratio_to_f64(&self.a, &self.den);
        }
        let negative = self.sign() == Ordering::Less;
        let (a, b) = (self.a.abs(), self.b.abs());
        let cancel = self.a.sign() != self.b.sign() && !self.a.is_zero();
        let b2d = times(&(&b * &b), D);
        let mut k: u64 = 64;
        loop {
            // s_lo ≤ b√D·2^k < s_lo + 1
            let s_lo = (&b2d << (2 * k)).sqrt();
            let s_hi = &s_lo + 1u32;
            let a_k = &a << k;
            let (lo, hi) = if cancel {
                // |value| = |a² − D b²| · 2^k / (den · (|a|·2^k + |b|√D·2^k))
                let m = (&a * &a - &b2d).abs() << k;
                (
                    ratio_to_f64(&m, &(&self.den * (&a_k + &s_hi))),
                    ratio_to_f64(&m, &(&self.den * (&a_k + &s_lo))),
                )
            } else {
                let scale = &self.den << k;
                (
                    ratio_to_f64(&(&a_k + &s_lo), &scale),
                    ratio_to_f64(&(&a_k + &s_hi), &scale),
                )
            };
            if lo == hi || k > 1 << 20 {
                return if negative { -lo } else { lo };
            }
            k += 64;
        }
    }
}

impl<const D: i64> Sqrt for Quadratic<D> {
    /// The square root inside ℚ(√D) when there is one: √(4/9) = 2/3, √12 = 2√3,
    /// √(7 + 4√3) = 2 + √3. Otherwise [`Error::NotInField`] naming the root that is needed.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Q3, Sqrt, rational};
    /// let x = Q3::new(rational(7, 1), rational(4, 1));
    /// assert_eq!(x.try_sqrt()?, Q3::new(rational(2, 1), rational(1, 1)));
    /// assert_eq!(Q3::from(rational(12, 1)).try_sqrt()?, Q3::new(rational(0, 1), rational(2, 1)));
    /// assert!(Q3::from(rational(2, 1)).try_sqrt().is_err());
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    fn try_sqrt(&self) -> Result<Self> {
        match self.sign() {
            Ordering::Less => {
                return Err(Error::NegativeSqrt {
                    value: self.describe(),
                    field: format!("ℚ(√{D})"),
                });
            }
            Ordering::Equal => return Ok(Self::zero()),
            Ordering::Greater => {}
        }
        let not_in_field = || Error::NotInField {
            value: format!("√({})", self.describe()),
            field: format!("ℚ(√{D})"),
            needs: format!("√({})", self.describe()),
        };
        let p = self.rational_part();
        let q = self.surd_part();
        if q.is_zero() {
            // √p is rational, or a rational multiple of √D
            let needs = match p.try_sqrt() {
                Ok(r) => return Ok(Self::from(r)),
                Err(Error::NotInField { needs, .. }) => needs,
                Err(e) => return Err(e),
            };
            let d = Rational::from_integer(BigInt::from(D));
            return match (&p / &d).try_sqrt() {
                Ok(c) if Self::check_radicand().is_ok() => Ok(Self::new(Rational::zero(), c)),
                _ => Err(Error::NotInField {
                    value: format!("√({p})"),
                    field: format!("ℚ(√{D})"),
                    needs,
                }),
            };
        }
        // (x + y√D)² = x² + D y² + 2xy√D = p + q√D  ⇒  x² = (p ± √(p² − D q²))/2, y = q/(2x)
        let d = Rational::from_integer(BigInt::from(D));
        let disc = &p * &p - &d * &q * &q;
        let Ok(root) = disc.try_sqrt() else {
            return Err(not_in_field());
        };
        let two = Rational::from_integer(BigInt::from(2));
        for x2 in [(&p + &root) / &two, (&p - &root) / &two] {
            if x2.is_negative() || x2.is_zero() {
                continue;
            }
            if let Ok(x) = x2.try_sqrt() {
                let y = &q / (&two * &x);
                let r = Self::new(x, y);
                return Ok(if r.sign() == Ordering::Less { -r } else { r });
            }
        }
        // x = 0 is impossible here (q ≠ 0), and the root may be a multiple of √D only when
        // p + q√D = D·y², i.e. q = 0; so there is no root in the field.
        Err(not_in_field())
    }
}

impl<const D: i64> Trig for Quadratic<D> {
    /// Exact when cos and sin lie in ℚ(√D): multiples of π/6 in ℚ(√3), of π/4 in ℚ(√2), and the
    /// cosines of multiples of π/5 in ℚ(√5).
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Q3, Quadratic, Trig, rational};
    /// let (c, s) = Q3::try_cos_sin_pi(1, 6)?;
    /// assert_eq!(c, Q3::new(rational(0, 1), rational(1, 2))); // √3/2
    /// assert_eq!(s, Q3::from(rational(1, 2)));
    /// let e = Q3::try_cos_sin_pi(1, 8).unwrap_err().to_string();
    /// assert_eq!(e, "cos(π/8) is not in ℚ(√3); it needs √(2 + √2). Use a scalar type whose field contains it");
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    fn try_cos_sin_pi(p: i64, q: i64) -> Result<(Self, Self)> {
        let valid = Self::check_radicand().is_ok();
        cos_sin_in(
            p,
            q,
            &format!("ℚ(√{D})"),
            |r| valid && r == D,
            |a, b, _| {
                let (x, y) = (Self::from(a), Self::from(b));
                if y.is_zero() {
                    x
                } else {
                    x + y * Self::sqrt_d()
                }
            },
        )
    }
}

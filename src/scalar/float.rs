//! `f64`, the approximate backend: the same traits, so every generic algorithm also runs in
//! floating point and can cross-check the exact result.

use super::trig::{SurdForm, cos_pi_surd};
use super::{Field, Rational, Ring, Signed, Sqrt, ToF64, Trig};
use crate::error::{Error, Result};
use std::cmp::Ordering;

impl Ring for f64 {
    fn from_i64(n: i64) -> Self {
        n as f64
    }
    /// The nearest `f64` (correctly rounded).
    fn from_rational(r: &Rational) -> Self {
        r.to_f64()
    }
    fn is_exact() -> bool {
        false
    }
    fn describe(&self) -> String {
        self.to_string()
    }
    fn mul_ref(&self, rhs: &Self) -> Self {
        self * rhs
    }

    /// The algebra's formula written out in plain `f64` operations, in the algebra's order:
    /// each coefficient is its first product, then each next one added or subtracted, and the
    /// dual part is r₁d₂ + d₁r₂ summed coefficient by coefficient. The same operations on the
    /// same values as the generic path, so the same results to the last bit (infinities and
    /// signed zeros included; NaN where it gives NaN); only the values are loaded once instead of through
    /// references.
    #[inline]
    fn dual_quaternion_product(a: [&Self; 8], b: [&Self; 8]) -> Option<[Self; 8]> {
        let a = a.map(|x| *x);
        let b = b.map(|x| *x);
        // p · q, Hamilton's product, as four columns (p_w·q plus p_x, p_y, p_z times signed
        // permutations of q) added lane by lane, which vectorises. Each coefficient is still its
        // first product, then the next ones added or subtracted in the algebra's order: x·(−y)
        // is −(x·y) and a + (−b) is a − b exactly, so the results are the same.
        #[inline(always)]
        fn hamilton(p: [f64; 4], q: [f64; 4]) -> [f64; 4] {
            let [pw, px, py, pz] = p;
            let [qw, qx, qy, qz] = q;
            let columns = [[-qx, qw, -qz, qy], [-qy, qz, qw, -qx], [-qz, -qy, qx, qw]];
            let mut out = q.map(|c| pw * c);
            for (s, column) in [px, py, pz].into_iter().zip(&columns) {
                for (o, c) in out.iter_mut().zip(column) {
                    *o += s * c;
                }
            }
            out
        }
        let (r1, d1) = ([a[0], a[1], a[2], a[3]], [a[4], a[5], a[6], a[7]]);
        let (r2, d2) = ([b[0], b[1], b[2], b[3]], [b[4], b[5], b[6], b[7]]);
        let r = hamilton(r1, r2);
        let (u, v) = (hamilton(r1, d2), hamilton(d1, r2));
        Some([
            r[0],
            r[1],
            r[2],
            r[3],
            u[0] + v[0],
            u[1] + v[1],
            u[2] + v[2],
            u[3] + v[3],
        ])
    }
}

impl Field for f64 {
    /// `1/x`; an exact `0.0` is a [`Error::DivisionByZero`], never `inf`.
    fn try_inv(&self) -> Result<Self> {
        if *self == 0.0 {
            return Err(Error::DivisionByZero {
                what: "1/0.0 (the f64 value 0 has no inverse)".into(),
            });
        }
        Ok(1.0 / self)
    }
}

impl Signed for f64 {
    /// The IEEE sign; NaN and ±0 count as zero.
    fn sign(&self) -> Ordering {
        self.partial_cmp(&0.0).unwrap_or(Ordering::Equal)
    }
}

impl ToF64 for f64 {
    fn to_f64(&self) -> f64 {
        *self
    }
}

impl Sqrt for f64 {
    fn try_sqrt(&self) -> Result<Self> {
        if *self < 0.0 {
            return Err(Error::NegativeSqrt {
                value: self.to_string(),
                field: "f64".into(),
            });
        }
        Ok(self.sqrt())
    }
}

impl Trig for f64 {
    /// The correctly rounded value where the exact value has a single-root form (so cos(π/3) is
    /// exactly 0.5), otherwise `f64::cos` / `f64::sin` of the reduced angle.
    fn try_cos_sin_pi(p: i64, q: i64) -> Result<(Self, Self)> {
        let round = |form: SurdForm, fallback: f64| match form {
            SurdForm::Value {
                rational,
                coefficient,
                radicand,
            } => rational.to_f64() + coefficient.to_f64() * (radicand as f64).sqrt(),
            SurdForm::Needs(_) => fallback,
        };
        let cos = cos_pi_surd(p, q)?;
        // sin(x) = cos(π/2 − x); an angle too large to reduce exactly falls back to libm
        let sin = match (
            i64::try_from(q as i128 - 2 * p as i128),
            i64::try_from(2 * q as i128),
        ) {
            (Ok(sp), Ok(sq)) => cos_pi_surd(sp, sq)?,
            _ => SurdForm::Needs(String::new()),
        };
        let reduced = (p as i128).rem_euclid(2 * (q as i128).abs()) as f64 / q as f64;
        let x = reduced * std::f64::consts::PI;
        Ok((round(cos, x.cos()), round(sin, x.sin())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_backend() {
        assert_eq!(f64::try_cos_sin_pi(1, 3).unwrap().0, 0.5);
        assert_eq!(f64::try_cos_sin_pi(1, 2).unwrap(), (0.0, 1.0));
        let (c, s) = f64::try_cos_sin_pi(2, 7).unwrap();
        assert!((c - (2.0 * std::f64::consts::PI / 7.0).cos()).abs() < 1e-15);
        assert!((s - (2.0 * std::f64::consts::PI / 7.0).sin()).abs() < 1e-15);
        assert!(0.0f64.try_inv().is_err());
        assert!((-1.0f64).try_sqrt().is_err());
        assert!(f64::try_cos_sin_pi(1, 0).is_err());
    }
}

#[cfg(test)]
mod product_tests {
    use crate::algebra::Quaternion;
    use crate::scalar::Ring;

    /// The written-out f64 product is the generic formula's, bit for bit, infinities and signed
    /// zeros included (NaN where it gives NaN).
    #[test]
    fn the_f64_product_is_the_generic_formula_to_the_last_bit() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let specials = [0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e308];
            match state >> 60 {
                0 => specials[(state >> 32) as usize % specials.len()],
                _ => ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1e3,
            }
        };
        let q = |c: &[f64]| Quaternion::new(c[0], c[1], c[2], c[3]);
        for _ in 0..10_000 {
            let a: [f64; 8] = std::array::from_fn(|_| next());
            let b: [f64; 8] = std::array::from_fn(|_| next());
            let (r1, d1, r2, d2) = (q(&a[..4]), q(&a[4..]), q(&b[..4]), q(&b[4..]));
            let real = r1.mul_raw(&r2);
            let dual = r1.mul_raw(&d2).add_owned(&d1.mul_raw(&r2));
            let want = [
                real.w, real.x, real.y, real.z, dual.w, dual.x, dual.y, dual.z,
            ];
            // Rust leaves a NaN's sign and payload unspecified (the compiler may swap the
            // operands of a sum): a NaN is compared as NaN, every other value by its bits
            let bits = |x: f64| if x.is_nan() { None } else { Some(x.to_bits()) };
            let got = f64::dual_quaternion_product(a.each_ref(), b.each_ref());
            assert_eq!(
                got.map(|g| g.map(bits)),
                Some(want.map(bits)),
                "{a:?} {b:?}"
            );
        }
    }
}

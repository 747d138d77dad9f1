//! The minimal polynomial over ℚ of a [`Real`] value, computed in the value's own field.
//!
//! # How
//! A value is `x = y/den` with `y = Σ num[j]·basis[j]` an integral combination of the basis
//! monomials. The monomials are algebraic integers (θ is a root of a monic integral polynomial,
//! every radicand has integral coordinates), so the powers `y⁰, y¹, y², …` are integer
//! coordinate vectors (`Tower::mul_vec`), computed exactly once. Then, multi-modularly:
//!
//! * modulo a word-size prime `p` (not dividing `den`), the powers are added one at a time to
//!   an echelon form, carrying the combination of powers each row stands for, until one is a
//!   combination of the earlier ones: a monic relation of degree `d_p`, turned into one for
//!   `x = y/den`. Reduction mod `p` is a ring homomorphism, so the minimal polynomial `M` of `x`
//!   reduces to such a relation and `d_p ≤ deg M`; for all but finitely many primes
//!   `d_p = deg M` and the relation *is* `M mod p` (a monic relation of least degree is unique).
//!   Primes with a smaller `d_p` than the largest seen are skipped; a larger one starts the
//!   collection afresh.
//! * the residues are combined by the Chinese remainder theorem and the rational coefficients
//!   recovered by rational reconstruction; when a prime leaves the candidate unchanged it is
//!   **verified exactly** (`Σ a_i·x^i = 0`, cleared of denominators, over the integers). A
//!   verified monic candidate of degree `d_p ≤ deg M` is divisible by `M`, so it is `M`: the
//!   answer never rests on a probability.
//!
//! The degree is at most the field's degree `n` (n + 1 vectors of length n are dependent) and
//! divides it. The work is about `n³/2` word operations per prime (the primes needed grow with
//! the size of `M`'s coefficients, not with `den`) and one exact check; the powers and the
//! modulus are bounded by [`Limits::max_coefficient_bits`](super::Limits).

use super::{Limits, Real, Tower};
use crate::error::{Error, Result};
use crate::scalar::poly::{Poly, Zp, large_primes};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};

impl Real {
    /// The minimal polynomial of the value over ℚ: the monic polynomial of least degree with
    /// rational coefficients that has the value as a root. Its degree divides
    /// [`Real::degree`] (the degree of the field the value is stored in).
    ///
    /// The value's real root among the polynomial's roots can be told apart by isolating
    /// intervals of those roots and [`Real::to_f64`](crate::ToF64::to_f64); equality of values
    /// whose fields cannot be combined is decided this way.
    ///
    /// # Errors
    /// The error of an invalid value; [`Error::LimitExceeded`] when the computation needs
    /// numbers longer than [`Limits::max_coefficient_bits`](super::Limits).
    ///
    /// # Examples
    /// ```
    /// use exactdq::scalar::{Poly, Real};
    /// let x = Real::sqrt_of(2) + Real::sqrt_of(3);
    /// assert_eq!(x.minimal_polynomial()?, Poly::from_ints(&[1, 0, -10, 0, 1])); // x⁴ − 10x² + 1
    /// // √2 stored in ℚ(√2, √3) is still a root of x² − 2
    /// let y = (Real::sqrt_of(2) + Real::sqrt_of(3)) - Real::sqrt_of(3);
    /// assert_eq!(y.degree(), 4);
    /// assert_eq!(y.minimal_polynomial()?.to_string(), "x^2 - 2");
    /// // cos(2π/7) is a root of 8x³ + 4x² − 4x − 1
    /// let c = Real::cos_pi(2, 7)?;
    /// assert_eq!(c.minimal_polynomial()?.to_string(), "x^3 + (1/2)x^2 - (1/2)x - 1/8");
    /// assert_eq!(Real::rational(-3, 4).minimal_polynomial()?.to_string(), "x + 3/4");
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    pub fn minimal_polynomial(&self) -> Result<Poly> {
        // lowest terms first: a lazily reduced value may carry a large common factor
        let mut x = self.clone();
        x.reduce();
        let (Some(tower), Some((num, den))) = (x.tower(), x.coefficients()) else {
            return Err(self.invalid_error().map_or_else(
                || Error::Internal {
                    what: "a value without coefficients".into(),
                },
                |e| (**e).clone(),
            ));
        };
        minimal_polynomial_of(tower, num, den, || x.describe_value())
    }
}

/// The minimal polynomial of `Σ num[j]·basis[j] / den` in `tower` (`den > 0`); `what` names
/// the value for an error message.
pub(super) fn minimal_polynomial_of(
    tower: &Tower,
    num: &[BigInt],
    den: &BigInt,
    what: impl Fn() -> String,
) -> Result<Poly> {
    if num.iter().skip(1).all(Zero::is_zero) {
        // x − num₀/den
        let r = BigRational::new(num.first().cloned().unwrap_or_default(), den.clone());
        return Ok(Poly::from_coeffs(vec![-r, BigRational::one()]));
    }
    let n = tower.degree();
    let cap = Limits::current().max_coefficient_bits;
    let too_big = |bits: u64, needed: String| Error::LimitExceeded {
        value: format!("the minimal polynomial of {}", what()),
        field: tower.field_description(),
        limit: crate::error::Limit::CoefficientBits {
            needed: Some(bits),
            max: cap,
        },
        needed,
    };
    let mut powers = Powers::new(tower, num);
    // the candidate: residues modulo `modulus` of the monic relation of degree `degree` of x
    let mut degree = 0;
    let mut modulus = BigInt::one();
    let mut residues: Vec<BigInt> = Vec::new();
    let mut previous: Option<Vec<BigRational>> = None;
    for p in large_primes() {
        let zp = Zp { p };
        let d_mod_p = zp.reduce(den);
        if d_mod_p == 0 {
            continue;
        }
        let Some(rel) =
            relation_mod(zp, n, &mut powers).map_err(|b| too_big(b, format!("{b} bits")))?
        else {
            continue;
        };
        let d = rel.len() - 1;
        if d < degree {
            continue; // an unlucky prime
        }
        if d > degree {
            degree = d;
            modulus = BigInt::one();
            residues = vec![BigInt::zero(); d + 1];
            previous = None;
        }
        // Σ c_i·y^i = 0 with y = den·x: the monic relation of x has a_i = c_i·den^(i−d)
        let dinv = zp.inv(d_mod_p);
        let mut scale = 1;
        let mut rel_x = vec![0; d + 1];
        for i in (0..=d).rev() {
            rel_x[i] = zp.mul(rel[i], scale);
            scale = zp.mul(scale, dinv);
        }
        crt(&mut residues, &modulus, &rel_x, zp);
        modulus *= p;
        let candidate: Option<Vec<BigRational>> = residues
            .iter()
            .map(|v| rational_reconstruction(v, &modulus))
            .collect();
        if let Some(c) = candidate {
            if previous.as_ref() == Some(&c) && powers.vanishes(&c, den) {
                return Ok(Poly::from_coeffs(c));
            }
            previous = Some(c);
        }
        if modulus.bits() > cap.saturating_add(64) {
            let bits = modulus.bits() / 2;
            return Err(too_big(
                bits.saturating_add(1),
                format!("coefficients of more than {bits} bits"),
            ));
        }
    }
    Err(Error::Internal {
        what: format!(
            "the primes ran out computing the minimal polynomial of {}",
            what()
        ),
    })
}

/// The exact powers `y⁰, y¹, …` of an integral element, computed as needed.
struct Powers<'a> {
    tower: &'a Tower,
    y: &'a [BigInt],
    exact: Vec<Vec<BigInt>>,
}

impl<'a> Powers<'a> {
    fn new(tower: &'a Tower, y: &'a [BigInt]) -> Self {
        let mut one = vec![BigInt::zero(); tower.degree()];
        one[0] = BigInt::one();
        Powers {
            tower,
            y,
            exact: vec![one],
        }
    }

    /// `y^k`, or the bit length that passes the limit.
    fn get(&mut self, k: usize) -> std::result::Result<&[BigInt], u64> {
        while self.exact.len() <= k {
            crate::budget::check("computing a minimal polynomial");
            let last = self.exact.last().map_or(&[][..], Vec::as_slice);
            let next = self.tower.mul_vec(last, self.y);
            let bits = next.iter().map(BigInt::bits).max().unwrap_or(0);
            if !super::limits::bits_allowed(bits) {
                return Err(bits);
            }
            self.exact.push(next);
        }
        Ok(&self.exact[k])
    }

    /// Whether `Σ a_i·x^i = 0` exactly for `x = y/den` (every power needed is already
    /// computed): with `L` the common denominator of the `a_i`, whether
    /// `Σ (L·a_i)·den^(d−i)·y^i = 0` coordinate by coordinate.
    fn vanishes(&self, a: &[BigRational], den: &BigInt) -> bool {
        let d = a.len().saturating_sub(1);
        if a.len() > self.exact.len() {
            return false;
        }
        let l = a.iter().fold(BigInt::one(), |l, c| l.lcm(c.denom()));
        let mut weights = vec![BigInt::zero(); a.len()];
        let mut den_power = BigInt::one();
        for i in (0..=d).rev() {
            weights[i] = a[i].numer() * (&l / a[i].denom()) * &den_power;
            den_power *= den;
        }
        (0..self.tower.degree()).all(|j| {
            weights
                .iter()
                .zip(&self.exact)
                .filter(|(w, _)| !w.is_zero())
                .map(|(w, v)| w * &v[j])
                .sum::<BigInt>()
                .is_zero()
        })
    }
}

/// The monic relation of least degree `Σ c_i·y^i ≡ 0 (mod p)` among the powers of `y`,
/// as `c_0, …, c_d` (`c_d = 1`), or `Err` with the bit length of a power that passes the limit.
/// (`None` cannot happen: `n + 1` vectors of length `n` are dependent.)
fn relation_mod(
    zp: Zp,
    n: usize,
    powers: &mut Powers<'_>,
) -> std::result::Result<Option<Vec<u64>>, u64> {
    // rows: (coordinates with a 1 at `pivot`, the combination of powers they equal, pivot)
    let mut rows: Vec<(Vec<u64>, Vec<u64>, usize)> = Vec::new();
    for k in 0..=n {
        let mut v: Vec<u64> = powers.get(k)?.iter().map(|x| zp.reduce(x)).collect();
        let mut c = vec![0u64; k + 1];
        c[k] = 1;
        for (rv, rc, pivot) in &rows {
            let f = v[*pivot];
            if f == 0 {
                continue;
            }
            for (x, y) in v.iter_mut().zip(rv) {
                *x = zp.sub(*x, zp.mul(f, *y));
            }
            for (x, y) in c.iter_mut().zip(rc) {
                *x = zp.sub(*x, zp.mul(f, *y));
            }
        }
        match v.iter().position(|&x| x != 0) {
            None => return Ok(Some(c)),
            Some(pivot) => {
                let inv = zp.inv(v[pivot]);
                for x in v.iter_mut().chain(c.iter_mut()) {
                    *x = zp.mul(*x, inv);
                }
                rows.push((v, c, pivot));
            }
        }
    }
    Ok(None)
}

/// Garner's step: `residues ≡ old (mod modulus)` and `≡ rel (mod p)` afterwards.
pub(super) fn crt(residues: &mut [BigInt], modulus: &BigInt, rel: &[u64], zp: Zp) {
    let minv = zp.inv(zp.reduce(modulus));
    for (v, &r) in residues.iter_mut().zip(rel) {
        let t = zp.mul(zp.sub(r, zp.reduce(v)), minv);
        if t != 0 {
            *v += modulus * BigInt::from(t);
        }
    }
}

/// The fraction `r/s` with `r ≡ v·s (mod m)` and `|r|, s ≤ √(m/2)`, if there is one (then it
/// is unique): half of the extended Euclidean algorithm on `(m, v)`.
pub(super) fn rational_reconstruction(v: &BigInt, m: &BigInt) -> Option<BigRational> {
    let bound = (m >> 1u32).sqrt();
    let (mut r0, mut r1) = (m.clone(), v.mod_floor(m));
    let (mut s0, mut s1) = (BigInt::zero(), BigInt::one());
    while r1 > bound {
        crate::budget::check("computing a minimal polynomial");
        let q = &r0 / &r1;
        let r2 = &r0 - &q * &r1;
        let s2 = &s0 - &q * &s1;
        (r0, r1, s0, s1) = (r1, r2, s1, s2);
    }
    if s1.is_zero() || s1.magnitude() > bound.magnitude() || !r1.gcd(&s1).is_one() {
        return None;
    }
    Some(BigRational::new(r1, s1))
}

#[cfg(test)]
mod tests {
    use super::super::Real;
    use super::*;
    use crate::scalar::poly::Poly;

    fn s(n: i64) -> Real {
        Real::sqrt_of(n)
    }

    #[test]
    fn quadratic_and_biquadratic() {
        assert_eq!(
            s(2).minimal_polynomial().unwrap(),
            Poly::from_ints(&[-2, 0, 1])
        );
        let x = (Real::from(1) + s(2)) * Real::rational(1, 3); // (1 + √2)/3: 9x² − 6x − 1
        let want = Poly::from_ints(&[-1, -6, 9]).monic();
        assert_eq!(x.minimal_polynomial().unwrap(), want);
        let y = s(2) * s(3) + s(5);
        let p = y.minimal_polynomial().unwrap();
        assert_eq!(p.degree(), Some(4)); // √6 + √5 is a root of x⁴ − 22x² + 1
        assert_eq!(p, Poly::from_ints(&[1, 0, -22, 0, 1]));
    }

    #[test]
    fn a_subfield_element_of_a_big_field() {
        let rest = s(3) + s(5) + s(7) + s(11);
        let x = (s(2) + &rest) - &rest + s(3) * s(5);
        assert_eq!(x.degree(), 32);
        // √2 + √15 has degree 4
        assert_eq!(
            x.minimal_polynomial().unwrap(),
            (s(2) + s(15)).minimal_polynomial().unwrap()
        );
    }

    #[test]
    fn nested_and_cyclotomic() {
        // √(2 + √2): x⁴ − 4x² + 2
        let n = (Real::from(2) + s(2)).sqrt().unwrap();
        assert_eq!(
            n.minimal_polynomial().unwrap(),
            Poly::from_ints(&[2, 0, -4, 0, 1])
        );
        // 2cos(2π/9) is a root of x³ − 3x + 1
        let c = Real::cos_pi(2, 9).unwrap() * Real::from(2);
        assert_eq!(
            c.minimal_polynomial().unwrap(),
            Poly::from_ints(&[1, -3, 0, 1])
        );
        // the polynomial has the value as a root: evaluate it exactly
        let v = &c * &n + s(3);
        let p = v.minimal_polynomial().unwrap();
        assert_eq!(p.degree(), Some(24));
        let mut acc = Real::from(0);
        for co in p.coeffs().iter().rev() {
            acc = acc * &v + Real::from(co);
        }
        assert!(num_traits::Zero::is_zero(&acc));
    }

    #[test]
    fn conjugates_of_degree_128_share_their_polynomial() {
        // cos(π/256) and cos(93π/256) are conjugate: both roots of Ψ₅₁₂(2x) (degree 128)
        let a = Real::cos_pi(1, 256).unwrap();
        let b = Real::cos_pi(93, 256).unwrap();
        assert_eq!(b.degree(), 128);
        let p = a.minimal_polynomial().unwrap();
        assert_eq!(p.degree(), Some(128));
        assert_eq!(b.minimal_polynomial().unwrap(), p);
        // 2cos(π/256) is an algebraic integer: 2¹²⁸·p(t/2) has integer coefficients
        for (i, a) in p.coeffs().iter().enumerate() {
            let scaled = a * BigRational::from_integer(BigInt::one() << (128 - i));
            assert!(scaled.is_integer(), "{i}: {a}");
        }
    }

    #[test]
    fn rational_reconstruction_recovers_small_fractions() {
        let m = BigInt::from(1_000_003i64) * BigInt::from(999_983i64);
        for (n, d) in [(3i64, 7i64), (-5, 11), (0, 1), (123, 1), (-1, 997)] {
            let dinv = BigInt::from(d).extended_gcd(&m).x;
            let v = (BigInt::from(n) * dinv).mod_floor(&m);
            assert_eq!(
                rational_reconstruction(&v, &m),
                Some(BigRational::new(n.into(), d.into()))
            );
        }
        // a fraction too big for the modulus is not "found": 1/1000 needs m > 2·1000²
        let m = BigInt::from(1_000_003i64);
        let v = BigInt::from(1000).extended_gcd(&m).x.mod_floor(&m);
        assert_ne!(
            rational_reconstruction(&v, &m),
            Some(BigRational::new(1.into(), 1000.into()))
        );
    }

    #[test]
    fn invalid_values_give_their_error() {
        let e = Real::rational(1, 0).minimal_polynomial().unwrap_err();
        assert!(matches!(e, crate::Error::DivisionByZero { .. }), "{e}");
    }
}

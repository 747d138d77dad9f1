//! Greatest common divisors, inverses modulo a polynomial, resultants and square-free parts.

use super::Poly;
use super::arith::{from_scaled, int_parts};
use super::modres::{inverse_ints, resultant_ints};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

impl Poly {
    /// The monic greatest common divisor (zero only if both are zero).
    #[must_use]
    pub(crate) fn gcd(&self, other: &Poly) -> Poly {
        let mut a = self.monic();
        let mut b = other.monic();
        while !b.is_zero() {
            crate::budget::check("computing a polynomial gcd");
            let r = a.rem(&b).unwrap_or_default();
            a = b;
            b = r.monic();
        }
        a
    }

    /// The extended gcd: `(g, s, t)` with `s·self + t·other = g`, `g` the monic gcd (zero only if
    /// both are zero). When `deg other ≥ 1` after removing `g`, `deg s < deg(other/g)`.
    #[must_use]
    #[cfg(test)]
    pub(crate) fn xgcd(&self, other: &Poly) -> (Poly, Poly, Poly) {
        if self.is_zero() && other.is_zero() {
            return (Poly::zero(), Poly::zero(), Poly::zero());
        }
        if other.is_zero() {
            let inv = self.leading().recip();
            return (self.scale(&inv), Poly::constant(inv), Poly::zero());
        }
        if self.is_zero() {
            let inv = other.leading().recip();
            return (other.scale(&inv), Poly::zero(), Poly::constant(inv));
        }
        let g = self.gcd(other);
        let a = self.div_rem(&g).map(|(q, _)| q).unwrap_or_default();
        let b = other.div_rem(&g).map(|(q, _)| q).unwrap_or_default();
        if b.is_constant() {
            // g = other / lc-part: t = 1/b, s = 0.
            return (g, Poly::zero(), Poly::constant(b.leading().recip()));
        }
        // a, b coprime: s = a⁻¹ mod b, t = (1 − s·a)/b (exact).
        let Some(s) = a.inverse_mod(&b) else {
            return self.xgcd_euclid(other);
        };
        let t = (&Poly::one() - &(&s * &a))
            .div_rem(&b)
            .map(|(q, _)| q)
            .unwrap_or_default();
        (g, s, t)
    }

    /// [`Poly::xgcd`] by the extended Euclidean algorithm over ℚ.
    #[cfg(test)]
    pub(crate) fn xgcd_euclid(&self, other: &Poly) -> (Poly, Poly, Poly) {
        // Invariant: s0·self + t0·other = r0 and s1·self + t1·other = r1.
        let (mut r0, mut s0, mut t0) = (self.clone(), Poly::one(), Poly::zero());
        let (mut r1, mut s1, mut t1) = (other.clone(), Poly::zero(), Poly::one());
        while let Some((q, r)) = r0.div_rem(&r1) {
            crate::budget::check("computing a polynomial gcd");
            let s = &s0 - &(&q * &s1);
            let t = &t0 - &(&q * &t1);
            r0 = std::mem::replace(&mut r1, r);
            s0 = std::mem::replace(&mut s1, s);
            t0 = std::mem::replace(&mut t1, t);
        }
        if r0.is_zero() {
            return (Poly::zero(), Poly::zero(), Poly::zero());
        }
        let inv = r0.leading().recip();
        (r0.scale(&inv), s0.scale(&inv), t0.scale(&inv))
    }

    /// The inverse modulo `m`: `u` with `u·self ≡ 1 (mod m)` and `deg u < deg m`; `None` if `self`
    /// and `m` are not coprime or `deg m < 1`.
    #[must_use]
    pub(crate) fn inverse_mod(&self, m: &Poly) -> Option<Poly> {
        if m.degree()? < 1 {
            return None;
        }
        let a = self.rem(m)?;
        if a.is_zero() {
            return None;
        }
        if a.is_constant() {
            return Some(Poly::constant(a.leading().recip()));
        }
        // Multi-modular (see `inverse_ints`): with a = A/da, V·A ≡ D (mod m), u = da·V/D.
        let (ai, da) = int_parts(&a.c);
        let (mi, _) = int_parts(&m.c);
        let (v, d) = inverse_ints(&ai, &mi)?;
        let u = from_scaled(v, &BigInt::one()).scale(&BigRational::new(da, d));
        debug_assert!(
            (&u * &a).rem(m).is_some_and(|p| p.is_one()),
            "modular inverse failed its check"
        );
        Some(u)
    }

    /// [`Poly::inverse_mod`] by the extended Euclidean algorithm over ℚ (for cross-checks).
    #[cfg(test)]
    pub(crate) fn inverse_mod_euclid(&self, m: &Poly) -> Option<Poly> {
        if m.degree()? < 1 {
            return None;
        }
        let a = self.rem(m)?;
        let (g, s, _) = a.xgcd_euclid(m);
        if g.is_one() { s.rem(m) } else { None }
    }

    /// The resultant `Res(self, other)`, exactly (modular: word-size primes, CRT, Hadamard's bound). It is zero iff the two have a
    /// common root (or one of them is zero); `Res(c, b) = c^deg b` for a constant `c`.
    #[must_use]
    pub(crate) fn resultant(&self, other: &Poly) -> BigRational {
        let (Some(m), Some(n)) = (self.degree(), other.degree()) else {
            return BigRational::zero();
        };
        if n == 0 {
            return pow_q(&other.leading(), m);
        }
        if m == 0 {
            return pow_q(&self.leading(), n);
        }
        // Res(c·A, d·B) = c^n d^m Res(A, B) with A, B primitive integer polynomials.
        let (ca, a) = self.primitive_ints();
        let (cb, b) = other.primitive_ints();
        let r = BigRational::from_integer(resultant_ints(&a, &b));
        r * pow_q(&ca, n) * pow_q(&cb, m)
    }

    /// [`Poly::resultant`] by Euclid's algorithm over ℚ (for cross-checks).
    #[cfg(test)]
    pub(crate) fn resultant_euclid(&self, other: &Poly) -> BigRational {
        let (Some(_), Some(_)) = (self.degree(), other.degree()) else {
            return BigRational::zero();
        };
        let mut a = self.clone();
        let mut b = other.clone();
        let mut acc = BigRational::one();
        loop {
            crate::budget::check("computing a resultant");
            let (m, n) = (a.degree().unwrap_or(0), b.degree().unwrap_or(0));
            if n == 0 {
                return acc * pow_q(&b.leading(), m);
            }
            if m == 0 {
                return acc * pow_q(&a.leading(), n);
            }
            // Res(a, b) = (−1)^{mn} Res(b, a) = (−1)^{mn} lc(b)^{m − deg r} Res(b, r).
            let r = a.rem(&b).unwrap_or_default();
            if r.is_zero() {
                return BigRational::zero();
            }
            let k = r.degree().unwrap_or(0);
            if m % 2 == 1 && n % 2 == 1 {
                acc = -acc;
            }
            acc *= pow_q(&b.leading(), m - k);
            a = b;
            b = r;
        }
    }

    /// The discriminant-free check: whether the polynomial has no repeated root
    /// (`gcd(f, f′)` constant). Constants are square-free.
    #[must_use]
    pub(crate) fn is_squarefree(&self) -> bool {
        self.is_constant() || self.gcd(&self.derivative()).is_constant()
    }

    /// The square-free part: the monic product of the distinct irreducible factors
    /// (`f / gcd(f, f′)`, made monic); constants give 1, zero gives zero.
    #[must_use]
    pub(crate) fn squarefree_part(&self) -> Poly {
        if self.is_zero() {
            return Poly::zero();
        }
        if self.is_constant() {
            return Poly::one();
        }
        let g = self.gcd(&self.derivative());
        self.div_rem(&g).map(|(q, _)| q.monic()).unwrap_or_default()
    }

    /// The square-free factorisation (Yun): monic, square-free, pairwise coprime `aᵢ` with
    /// multiplicities `i`, such that `self = lc · ∏ aᵢ^i`. Only non-constant factors are listed,
    /// by increasing multiplicity. Zero and constants give an empty list.
    #[must_use]
    pub(crate) fn squarefree_factorization(&self) -> Vec<(Poly, usize)> {
        let mut out = Vec::new();
        if self.is_constant() {
            return out;
        }
        let f = self.monic();
        let d = f.derivative();
        let a0 = f.gcd(&d);
        let mut b = f.div_rem(&a0).map(|(q, _)| q).unwrap_or_default();
        let mut c = d.div_rem(&a0).map(|(q, _)| q).unwrap_or_default();
        let mut i = 1;
        // Each round removes one multiplicity layer; deg b strictly drops to 0.
        while !b.is_constant() && i <= f.c.len() {
            crate::budget::check("computing a square-free factorisation");
            let dd = &c - &b.derivative();
            let a = b.gcd(&dd);
            b = b.div_rem(&a).map(|(q, _)| q).unwrap_or_default();
            c = dd.div_rem(&a).map(|(q, _)| q).unwrap_or_default();
            if !a.is_constant() {
                out.push((a, i));
            }
            i += 1;
        }
        out
    }
}

/// `aⁿ` for a rational `a`.
pub(crate) fn pow_q(a: &BigRational, n: usize) -> BigRational {
    let mut acc = BigRational::one();
    let mut base = a.clone();
    let mut e = n;
    while e > 0 {
        if e & 1 == 1 {
            acc *= &base;
        }
        e >>= 1;
        if e > 0 {
            base = &base * &base;
        }
    }
    acc
}

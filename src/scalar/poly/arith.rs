//! Ring arithmetic, Euclidean division, evaluation, derivative and composition.

use super::Poly;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::ops::{Add, Mul, Neg, Sub};

impl Poly {
    /// The value at `x`, by Horner's rule.
    #[must_use]
    pub fn eval(&self, x: &BigRational) -> BigRational {
        let mut acc = BigRational::zero();
        for a in self.c.iter().rev() {
            acc = acc * x + a;
        }
        acc
    }

    /// The polynomial times the scalar `k`.
    #[must_use]
    pub(crate) fn scale(&self, k: &BigRational) -> Poly {
        if k.is_zero() {
            return Poly::zero();
        }
        Poly {
            c: self.c.iter().map(|a| a * k).collect(),
        }
    }

    /// The polynomial divided by its leading coefficient (zero stays zero).
    #[must_use]
    pub(crate) fn monic(&self) -> Poly {
        match self.c.last() {
            None => Poly::zero(),
            Some(l) if l.is_one() => self.clone(),
            Some(l) => {
                let inv = l.recip();
                self.scale(&inv)
            }
        }
    }

    /// Euclidean division: `(q, r)` with `self = q·d + r` and `deg r < deg d`; `None` if `d = 0`.
    #[must_use]
    pub(crate) fn div_rem(&self, d: &Poly) -> Option<(Poly, Poly)> {
        crate::budget::check("dividing polynomials");
        let dn = d.degree()?;
        let Some(n) = self.degree() else {
            return Some((Poly::zero(), Poly::zero()));
        };
        if n < dn {
            return Some((Poly::zero(), self.clone()));
        }
        // Integer pseudo-division: with self = A/da and d = D/dd, S·A = Q·D + R, where S is
        // the product of the factors lc(D) used where an exact quotient was not available.
        let (a_int, da) = int_parts(&self.c);
        let (d_int, dd) = int_parts(&d.c);
        let lead = &d_int[dn];
        let mut r = a_int;
        let mut q = vec![BigInt::zero(); n - dn + 1];
        let mut scale = BigInt::one();
        for i in (0..=n - dn).rev() {
            if r[i + dn].is_zero() {
                continue;
            }
            let (c, rem) = r[i + dn].div_rem(lead);
            let c = if rem.is_zero() {
                c
            } else {
                for x in r.iter_mut().take(i + dn + 1) {
                    *x *= lead;
                }
                for x in q.iter_mut().skip(i + 1) {
                    *x *= lead;
                }
                scale *= lead;
                r[i + dn].clone() / lead
            };
            for (j, b) in d_int.iter().enumerate().take(dn) {
                if !b.is_zero() {
                    r[i + j] -= &c * b;
                }
            }
            r[i + dn] = BigInt::zero();
            q[i] = c;
        }
        r.truncate(dn);
        let den_r = &scale * &da;
        let q = from_scaled(q.into_iter().map(|x| x * &dd).collect(), &den_r);
        Some((q, from_scaled(r, &den_r)))
    }

    /// The remainder of the division by `d`; `None` if `d = 0`.
    #[must_use]
    pub(crate) fn rem(&self, d: &Poly) -> Option<Poly> {
        let dn = d.degree()?;
        match self.degree() {
            Some(n) if n >= dn => self.div_rem(d).map(|(_, r)| r),
            _ => Some(self.clone()),
        }
    }

    /// The formal derivative.
    #[must_use]
    pub(crate) fn derivative(&self) -> Poly {
        Poly::from_coeffs(
            self.c
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, a)| a * BigRational::from_integer(BigInt::from(i)))
                .collect(),
        )
    }

    /// The composition `self(g(x))`.
    #[must_use]
    pub(crate) fn compose(&self, g: &Poly) -> Poly {
        crate::budget::check("composing polynomials");
        let mut acc = Poly::zero();
        for a in self.c.iter().rev() {
            acc = &acc * g;
            acc = acc + Poly::constant(a.clone());
        }
        acc
    }

    /// `self(x + a)`, the Taylor shift.
    #[must_use]
    #[cfg(test)]
    pub(crate) fn shift(&self, a: &BigRational) -> Poly {
        crate::budget::check("shifting a polynomial");
        let mut c = self.c.clone();
        let n = c.len();
        if a.is_zero() {
            return self.clone();
        }
        for i in 0..n {
            for j in (i..n - 1).rev() {
                let t = &c[j + 1] * a;
                c[j] += t;
            }
        }
        Poly::from_coeffs(c)
    }

    /// The power `selfᵉ`.
    #[must_use]
    #[cfg(test)]
    pub(crate) fn pow(&self, mut e: u32) -> Poly {
        let mut base = self.clone();
        let mut acc = Poly::one();
        while e > 0 {
            if e & 1 == 1 {
                acc = &acc * &base;
            }
            e >>= 1;
            if e > 0 {
                base = &base * &base;
            }
        }
        acc
    }

    /// `selfᵉ mod m`, by repeated squaring; `None` if `m = 0`.
    #[must_use]
    #[cfg(test)]
    pub(crate) fn pow_mod(&self, mut e: u64, m: &Poly) -> Option<Poly> {
        let mut base = self.rem(m)?;
        let mut acc = Poly::one().rem(m)?;
        while e > 0 {
            if e & 1 == 1 {
                acc = (&acc * &base).rem(m)?;
            }
            e >>= 1;
            if e > 0 {
                base = (&base * &base).rem(m)?;
            }
        }
        Some(acc)
    }

    /// `(self · other) mod m`; `None` if `m = 0`.
    #[must_use]
    pub(crate) fn mul_mod(&self, other: &Poly, m: &Poly) -> Option<Poly> {
        (self * other).rem(m)
    }

    /// `(c, p)` with `self = c·p`, `p` having coprime integer coefficients and a positive leading
    /// coefficient (the primitive part), `c` rational (the content, signed). Zero gives `(0, 0)`.
    #[must_use]
    #[cfg(test)]
    pub(crate) fn content_and_primitive(&self) -> (BigRational, Poly) {
        let (c, ints) = self.primitive_ints();
        (c, Poly::from_bigints(&ints))
    }

    /// Like [`Poly::content_and_primitive`], with the primitive part as integer coefficients
    /// (lowest degree first).
    #[must_use]
    pub(crate) fn primitive_ints(&self) -> (BigRational, Vec<BigInt>) {
        if self.is_zero() {
            return (BigRational::zero(), Vec::new());
        }
        let mut den = BigInt::one();
        for a in &self.c {
            den = den.lcm(a.denom());
        }
        let mut ints: Vec<BigInt> = self
            .c
            .iter()
            .map(|a| a.numer() * (&den / a.denom()))
            .collect();
        let mut g = BigInt::zero();
        for a in &ints {
            g = g.gcd(a);
            if g.is_one() {
                break;
            }
        }
        if self.leading().is_negative() {
            g = -g;
        }
        if !g.is_one() {
            for a in &mut ints {
                *a = &*a / &g;
            }
        }
        (BigRational::new(g, den), ints)
    }
}

fn add_coeffs(a: &[BigRational], b: &[BigRational]) -> Poly {
    let (long, short) = if a.len() >= b.len() { (a, b) } else { (b, a) };
    let mut c = long.to_vec();
    for (x, y) in c.iter_mut().zip(short) {
        *x += y;
    }
    Poly::from_coeffs(c)
}

/// `(A, D)` with integer `A` and `D > 0` such that the coefficients are `A/D`.
pub(crate) fn int_parts(c: &[BigRational]) -> (Vec<BigInt>, BigInt) {
    let mut den = BigInt::one();
    for x in c {
        if !x.denom().is_one() {
            den = den.lcm(x.denom());
        }
    }
    if den.is_one() {
        return (c.iter().map(|x| x.numer().clone()).collect(), den);
    }
    let ints = c.iter().map(|x| x.numer() * (&den / x.denom())).collect();
    (ints, den)
}

/// The polynomial with coefficients `cᵢ/den` (`den > 0`).
pub(crate) fn from_scaled(c: Vec<BigInt>, den: &BigInt) -> Poly {
    if den.is_one() {
        return Poly::from_coeffs(c.into_iter().map(BigRational::from_integer).collect());
    }
    Poly::from_coeffs(
        c.into_iter()
            .map(|x| BigRational::new(x, den.clone()))
            .collect(),
    )
}

fn mul_coeffs(a: &[BigRational], b: &[BigRational]) -> Poly {
    crate::budget::check("multiplying polynomials");
    if a.is_empty() || b.is_empty() {
        return Poly::zero();
    }
    if a.len() > 1 && b.len() > 1 {
        // Integer products with one common denominator: one gcd per coefficient at the end.
        let (ai, da) = int_parts(a);
        let (bi, db) = int_parts(b);
        return from_scaled(super::zpoly::zx_mul(&ai, &bi), &(da * db));
    }
    // a constant times a polynomial
    let (x, p) = if a.len() == 1 { (&a[0], b) } else { (&b[0], a) };
    Poly::from_coeffs(p.iter().map(|y| x * y).collect())
}

impl Add<&Poly> for &Poly {
    type Output = Poly;
    fn add(self, rhs: &Poly) -> Poly {
        add_coeffs(&self.c, &rhs.c)
    }
}

impl Sub<&Poly> for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        let mut c = self.c.clone();
        if c.len() < rhs.c.len() {
            c.resize(rhs.c.len(), BigRational::zero());
        }
        for (x, y) in c.iter_mut().zip(&rhs.c) {
            *x -= y;
        }
        Poly::from_coeffs(c)
    }
}

impl Mul<&Poly> for &Poly {
    type Output = Poly;
    fn mul(self, rhs: &Poly) -> Poly {
        mul_coeffs(&self.c, &rhs.c)
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        Poly {
            c: self.c.iter().map(|a| -a).collect(),
        }
    }
}

impl Neg for Poly {
    type Output = Poly;
    fn neg(mut self) -> Poly {
        for a in &mut self.c {
            *a = -std::mem::replace(a, BigRational::zero());
        }
        self
    }
}

macro_rules! forward_binop {
    ($tr:ident, $m:ident) => {
        impl $tr<Poly> for Poly {
            type Output = Poly;
            fn $m(self, rhs: Poly) -> Poly {
                (&self).$m(&rhs)
            }
        }
        impl $tr<&Poly> for Poly {
            type Output = Poly;
            fn $m(self, rhs: &Poly) -> Poly {
                (&self).$m(rhs)
            }
        }
        impl $tr<Poly> for &Poly {
            type Output = Poly;
            fn $m(self, rhs: Poly) -> Poly {
                self.$m(&rhs)
            }
        }
    };
}

forward_binop!(Add, add);
forward_binop!(Sub, sub);
forward_binop!(Mul, mul);

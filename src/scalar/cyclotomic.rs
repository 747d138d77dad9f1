//! Cyclotomic arithmetic for exact trigonometry: integers, the real cyclotomic fields
//! ℚ(ζ_M)⁺ = ℚ(θ_M) with θ_M = 2cos(2π/M), and square roots in them.
//!
//! * **Integers**: [`factorize`] (any `u64`, by trial division and Pollard's rho), Euler's
//!   [`totient`], the [`conductor`] of ℚ(√m), and [`is_constructible`] (φ(M) a power of 2, so
//!   that cos(2π/M) is a square-root expression).
//! * **Polynomials** with integer coefficients, low to high degree ([`IntPoly`]): the cyclotomic
//!   polynomial Φ_M ([`cyclotomic_poly`]), the minimal polynomial Ψ_M of θ_M ([`psi`]), the
//!   Dickson (Chebyshev) polynomials D_k with D_k(2cos x) = 2cos(kx) ([`dickson`]), and
//!   reduction modulo a monic polynomial ([`reduce_mod`], [`mul_mod`]).
//! * **Values in ℚ(θ_M)**: [`RealCyclotomic`] holds Ψ_M and the table of D_k(θ_M) mod Ψ_M, so
//!   `2cos(2πa/M)` is a polynomial in θ_M ([`RealCyclotomic::two_cos`]); a real element of
//!   ℤ\[ζ_M\] ([`CyclicInt`], computed in ℤ\[x\]/(x^M − 1)) becomes one through
//!   Σ c_k ζ^k = Σ c_k D_k(θ)/2 ([`RealCyclotomic::embed_cyclic`]); and √m for every square-free
//!   `m` whose conductor divides `M` is one, from Gauss sums ([`RealCyclotomic::sqrt_int`]).
//!
//! Everything here is exact integer arithmetic; nothing is approximated.

mod integers;
mod polynomials;

pub use integers::{FERMAT_PRIMES, conductor, factorize, is_constructible, legendre, totient};
use integers::{divisors, mobius};
#[cfg(test)]
pub(crate) use integers::{is_prime, is_square_free, real_degree};
pub use polynomials::{add, int_poly, mul_mod, psi, reduce_mod, scale};
#[cfg(test)]
pub use polynomials::{compose_mod, cyclotomic_poly, dickson, eval_f64, mul, trim};

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};

/// A polynomial with integer coefficients, from the constant term up (`[c₀, c₁, …]`). Trailing
/// zeros are trimmed by the functions here; the zero polynomial is the empty vector.
pub type IntPoly = Vec<BigInt>;

// ---------------------------------------------------------------------------------------------
// ℤ[ζ_M] as ℤ[x]/(x^M − 1)
// ---------------------------------------------------------------------------------------------

/// An element Σ c_k ζ^k (k = 0..M) of ℤ\[ζ_M\], ζ = e^{2πi/M}, as an integer vector modulo
/// x^M − 1 (the representation is not unique: Σ_{k} ζ^{kM/p} vanishes for each p | M; only
/// what is computed from it is).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CyclicInt {
    coefficients: Vec<BigInt>,
}

impl CyclicInt {
    /// The zero of ℤ\[x\]/(x^M − 1). `M` must be at least 1.
    #[must_use]
    pub fn zero(m: usize) -> Self {
        CyclicInt {
            coefficients: vec![BigInt::zero(); m.max(1)],
        }
    }

    /// `c·ζ^k` (k taken mod M, negative allowed).
    #[must_use]
    pub fn monomial(m: usize, k: i64, c: impl Into<BigInt>) -> Self {
        let mut out = Self::zero(m);
        let n = out.coefficients.len() as i64;
        out.coefficients[k.rem_euclid(n) as usize] = c.into();
        out
    }

    /// The order `M` of ζ.
    #[must_use]
    pub fn order(&self) -> usize {
        self.coefficients.len()
    }

    /// The coefficient of ζ^k (k taken mod M).
    #[must_use]
    pub fn coefficient(&self, k: i64) -> &BigInt {
        &self.coefficients[k.rem_euclid(self.order() as i64) as usize]
    }

    /// Adds `c·ζ^k` in place.
    pub fn add_term(&mut self, k: i64, c: &BigInt) {
        let n = self.order() as i64;
        self.coefficients[k.rem_euclid(n) as usize] += c;
    }

    /// `self · other` (both of the same order).
    #[must_use]
    pub fn mul(&self, other: &CyclicInt) -> CyclicInt {
        let n = self.order();
        debug_assert_eq!(n, other.order(), "same cyclotomic order");
        let mut out = CyclicInt::zero(n);
        let nz: Vec<(usize, &BigInt)> = other
            .coefficients
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .collect();
        for (i, a) in self.coefficients.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for &(j, b) in &nz {
                out.coefficients[(i + j) % n] += a * b;
            }
        }
        out
    }

    /// `self + other`.
    #[must_use]
    #[cfg(test)]
    pub fn add(&self, other: &CyclicInt) -> CyclicInt {
        let mut out = self.clone();
        for (o, c) in out.coefficients.iter_mut().zip(&other.coefficients) {
            *o += c;
        }
        out
    }

    /// `c · self`.
    #[must_use]
    pub fn scale(&self, c: &BigInt) -> CyclicInt {
        CyclicInt {
            coefficients: self.coefficients.iter().map(|x| x * c).collect(),
        }
    }

    /// The image under ζ ↦ ζ^t (t coprime to M: a Galois automorphism; otherwise a ring map
    /// into a subring).
    #[must_use]
    #[cfg(test)]
    pub fn galois(&self, t: i64) -> CyclicInt {
        let n = self.order() as i64;
        let mut out = CyclicInt::zero(n as usize);
        for (k, c) in self.coefficients.iter().enumerate() {
            if !c.is_zero() {
                out.coefficients[((k as i64 % n) * t.rem_euclid(n)).rem_euclid(n) as usize] += c;
            }
        }
        out
    }

    /// The same element in ℤ\[ζ_{M·s}\] (ζ_M = ζ_{Ms}^s).
    #[must_use]
    #[cfg(test)]
    pub fn lift(&self, s: usize) -> CyclicInt {
        let mut out = CyclicInt::zero(self.order() * s);
        for (k, c) in self.coefficients.iter().enumerate() {
            out.coefficients[k * s] = c.clone();
        }
        out
    }

    /// Whether the element is real, x = x̄ (ζ ↦ ζ^{−1}): exactly, by reducing x − x̄ modulo the
    /// cyclotomic polynomial Φ_M (the representation modulo x^M − 1 is not unique).
    #[must_use]
    #[cfg(test)]
    pub fn is_real(&self) -> bool {
        let diff = self.add(&self.galois(-1).scale(&BigInt::from(-1)));
        let mut p = diff.coefficients;
        trim(&mut p);
        reduce_mod(&p, &cyclotomic_poly(self.order() as u64)).is_empty()
    }

    /// The complex value, for numerical checks.
    #[must_use]
    #[cfg(test)]
    pub fn eval_f64(&self) -> (f64, f64) {
        use num_traits::ToPrimitive;
        let n = self.order() as f64;
        let (mut re, mut im) = (0.0, 0.0);
        for (k, c) in self.coefficients.iter().enumerate() {
            let c = c.to_f64().unwrap_or(f64::NAN);
            let t = std::f64::consts::TAU * k as f64 / n;
            re += c * t.cos();
            im += c * t.sin();
        }
        (re, im)
    }
}

/// The quadratic Gauss sum g_p = Σ_{a=1}^{p−1} (a/p) ζ_p^a of an odd prime `p`, as an element of
/// ℤ\[ζ_M\] for a multiple `M` of `p`. g_p = √p for p ≡ 1 (mod 4) and i√p for p ≡ 3 (mod 4).
#[must_use]
pub fn gauss_sum(p: u64, m: usize) -> CyclicInt {
    let step = (m as u64 / p) as i64;
    let mut g = CyclicInt::zero(m);
    for a in 1..p as i64 {
        g.add_term(a * step, &BigInt::from(legendre(a, p)));
    }
    g
}

/// √m for a square-free `m ≥ 1` as an element of ℤ\[ζ_M\], when the conductor of ℚ(√m) divides
/// `M`; `None` otherwise.
///
/// With p* = (−1)^{(p−1)/2}·p, the product of the Gauss sums of the odd primes of `m` is
/// √(s) for s = ∏ p* = ±m_odd (reading √(−n) as i√n); √(−1) = ζ_4 and √2 = ζ_8 + ζ_8^{−1}
/// supply the rest.
#[must_use]
pub fn sqrt_cyclic(m: u64, order: usize) -> Option<CyclicInt> {
    let cond = conductor(m)?;
    if order == 0 || order as u64 % cond != 0 {
        return None;
    }
    let mut value = CyclicInt::monomial(order, 0, 1);
    let mut t = 0i64; // how many primes p ≡ 3 (mod 4)
    let mut two = false;
    for (p, _) in factorize(m) {
        if p == 2 {
            two = true;
            continue;
        }
        value = value.mul(&gauss_sum(p, order));
        if p % 4 == 3 {
            t += 1;
        }
    }
    // value = ∏ g_p = i^t·√m_odd, so √m_odd = i^{−t}·value (i = ζ_4 needs 4 | M only for odd t)
    if t % 2 == 0 {
        if t % 4 == 2 {
            value = value.scale(&BigInt::from(-1));
        }
    } else {
        value = value.mul(&CyclicInt::monomial(order, -t * (order / 4) as i64, 1));
    }
    if two {
        let eighth = (order / 8) as i64;
        let mut root2 = CyclicInt::monomial(order, eighth, 1);
        root2.add_term(-eighth, &BigInt::one());
        value = value.mul(&root2);
    }
    Some(value)
}

// ---------------------------------------------------------------------------------------------
// ℚ(θ_M)
// ---------------------------------------------------------------------------------------------

/// The real cyclotomic field ℚ(θ_M), θ_M = 2cos(2π/M): its minimal polynomial Ψ_M and the
/// values 2cos(2πk/M) = D_k(θ_M) reduced mod Ψ_M, for k = 0..=M/2 (the others by symmetry).
///
/// Elements are integer polynomials in θ of degree below `degree()` (ℤ\[θ_M\] is the ring of
/// integers of the field; halves appear only in cosines, cos = D_k(θ)/2).
#[derive(Clone, Debug)]
pub struct RealCyclotomic {
    m: u64,
    psi: IntPoly,
    /// `two_cos[k]` = D_k(θ) mod Ψ_M for k = 0..=M/2.
    two_cos: Vec<IntPoly>,
    /// The square roots of the quadratic subfields, computed on first use.
    quadratic: std::sync::OnceLock<Vec<(u64, IntPoly)>>,
}

impl RealCyclotomic {
    /// ℚ(θ_M) for `M ≥ 1`. Its degree is φ(M)/2 (1 for M ≤ 2); time and memory grow like
    /// M·degree, so check [`real_degree`] against the limits first, or use
    /// [`RealCyclotomic::try_shared`], which does.
    #[must_use]
    pub fn new(m: u64) -> Self {
        let m = m.max(1);
        let psi = psi(m);
        let half = (m / 2) as usize;
        let theta = reduce_mod(&int_poly(&[0, 1]), &psi);
        let mut two_cos = Vec::with_capacity(half + 1);
        two_cos.push(reduce_mod(&int_poly(&[2]), &psi));
        if half >= 1 {
            two_cos.push(theta.clone());
        }
        for k in 1..half {
            // D_{k+1} = θ·D_k − D_{k−1}
            let next = add(
                &mul_mod(&theta, &two_cos[k], &psi),
                &scale(&two_cos[k - 1], &BigInt::from(-1)),
            );
            two_cos.push(next);
        }
        RealCyclotomic {
            m,
            psi,
            two_cos,
            quadratic: std::sync::OnceLock::new(),
        }
    }

    /// ℚ(θ_M), refused with [`Error::LimitExceeded`](crate::Error::LimitExceeded) when its
    /// degree φ(M)/2 passes [`Limits::max_degree`](crate::scalar::Limits) (so that a huge `M`
    /// answers at once instead of building a huge table). Shared through the same cache as
    /// [`RealCyclotomic::shared`].
    ///
    /// # Errors
    /// [`Error::LimitExceeded`](crate::Error::LimitExceeded) past the degree limit.
    #[cfg(test)]
    pub fn try_shared(m: u64) -> crate::Result<std::sync::Arc<RealCyclotomic>> {
        let limit = crate::scalar::Limits::current().max_degree;
        let degree = real_degree(m.max(1));
        if degree > limit as u64 {
            return Err(crate::Error::LimitExceeded {
                value: format!("2cos(2π/{m})"),
                field: format!("ℚ(2cos(2π/{m}))"),
                limit: crate::error::Limit::Degree {
                    needed: usize::try_from(degree).ok(),
                    max: limit,
                },
                needed: format!("degree {degree}"),
            });
        }
        Ok(RealCyclotomic::shared(m))
    }

    /// ℚ(θ_M) from a process-wide cache (built once per `M`; the table costs M·degree
    /// operations, so repeated users share it).
    #[must_use]
    pub fn shared(m: u64) -> std::sync::Arc<RealCyclotomic> {
        use std::collections::HashMap;
        use std::sync::{Arc, Mutex, OnceLock};
        static CACHE: OnceLock<Mutex<HashMap<u64, Arc<RealCyclotomic>>>> = OnceLock::new();
        let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
        let m = m.max(1);
        if let Some(f) = cache
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .get(&m)
        {
            return f.clone();
        }
        // built outside the lock; a concurrent duplicate is harmless
        let f = Arc::new(RealCyclotomic::new(m));
        cache
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .entry(m)
            .or_insert(f)
            .clone()
    }

    /// The conductor `M`.
    #[must_use]
    pub fn order(&self) -> u64 {
        self.m
    }

    /// The degree of the field, deg Ψ_M.
    #[must_use]
    pub fn degree(&self) -> usize {
        self.psi.len() - 1
    }

    /// Ψ_M, monic, low to high.
    #[must_use]
    pub fn psi(&self) -> &IntPoly {
        &self.psi
    }

    /// 2cos(2πa/M) = D_a(θ_M) mod Ψ_M, for any integer `a`.
    #[must_use]
    pub fn two_cos(&self, a: i64) -> IntPoly {
        let m = self.m as i64;
        let mut a = a.rem_euclid(m);
        if a > m / 2 {
            a = m - a;
        }
        self.two_cos[a as usize].clone()
    }

    /// The value of a **real** element x = Σ c_k ζ^k of ℤ\[ζ_M\] (see [`CyclicInt::is_real`]) in
    /// ℚ(θ_M): x = (x + x̄)/2 = Σ c_k D_k(θ)/2, as `(numerator polynomial, denominator 1 or 2)`.
    /// For a non-real x this is its real part. `None` when the orders differ.
    #[must_use]
    pub fn embed_cyclic(&self, x: &CyclicInt) -> Option<(IntPoly, BigInt)> {
        if x.order() as u64 != self.m {
            return None;
        }
        let mut num: IntPoly = Vec::new();
        for (k, c) in x.coefficients.iter().enumerate() {
            if !c.is_zero() {
                num = add(&num, &scale(&self.two_cos(k as i64), c));
            }
        }
        let two = BigInt::from(2);
        if num.iter().all(|c| c.is_even()) {
            Some((num.iter().map(|c| c / &two).collect(), BigInt::one()))
        } else {
            Some((num, two))
        }
    }

    /// √m for a square-free `m ≥ 1` as an integer polynomial in θ_M (reduced mod Ψ_M), when the
    /// conductor of ℚ(√m) divides `M`; `None` otherwise. √5 = 2θ_5 + 1, √2 = θ_8, √3 = θ_12.
    #[must_use]
    pub fn sqrt_int(&self, m: u64) -> Option<IntPoly> {
        let x = sqrt_cyclic(m, self.m as usize)?;
        let (num, den) = self.embed_cyclic(&x)?;
        // √m is an algebraic integer and ℤ[θ_M] the ring of integers: the denominator is 1
        debug_assert!(den.is_one(), "√{m} lies in ℤ[θ]");
        if den.is_one() { Some(num) } else { None }
    }

    /// Every square-free m > 1 with √m in the field (the conductor of ℚ(√m) divides M),
    /// ascending, with √m as an integer polynomial in θ_M; computed once.
    #[must_use]
    pub fn quadratic_subfields(&self) -> &[(u64, IntPoly)] {
        self.quadratic.get_or_init(|| {
            let primes: Vec<u64> = factorize(self.m).into_iter().map(|(p, _)| p).collect();
            let mut out: Vec<(u64, IntPoly)> = (1u64..1 << primes.len().min(20))
                .filter_map(|mask| {
                    let m: u64 = primes
                        .iter()
                        .enumerate()
                        .filter(|(i, _)| mask >> i & 1 == 1)
                        .map(|(_, p)| *p)
                        .product();
                    self.sqrt_int(m).map(|r| (m, r))
                })
                .collect();
            out.sort_by_key(|(m, _)| *m);
            out
        })
    }

    /// `p · q` in the field (reduced mod Ψ_M).
    #[must_use]
    #[cfg(test)]
    pub fn mul(&self, p: &[BigInt], q: &[BigInt]) -> IntPoly {
        mul_mod(p, q, &self.psi)
    }

    /// The numerical value of θ_M.
    #[must_use]
    #[cfg(test)]
    pub fn theta_f64(&self) -> f64 {
        2.0 * (std::f64::consts::TAU / self.m as f64).cos()
    }
}

/// The expression of θ_N in ℚ(θ_L) for N | L: θ_N = D_{L/N}(θ_L), reduced mod Ψ_L. `None` when
/// `N` does not divide `L`.
#[must_use]
pub fn embed_theta(n: u64, field: &RealCyclotomic) -> Option<IntPoly> {
    let l = field.order();
    if n == 0 || l % n != 0 {
        return None;
    }
    Some(field.two_cos((l / n) as i64))
}

#[cfg(test)]
mod examples;
#[cfg(test)]
mod tests;

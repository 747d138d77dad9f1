//! Polynomials over the prime field 𝔽ₚ (`u64` coefficients, `p < 2³¹`), and their factorisation:
//! distinct-degree, then Cantor–Zassenhaus equal-degree splitting (odd `p`).

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;

/// A dense polynomial over 𝔽ₚ, lowest degree first, no trailing zeros.
pub(crate) type Fp = Vec<u64>;

/// Arithmetic modulo a prime `p` (odd, below 2³¹).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Zp {
    pub p: u64,
}

/// A small deterministic pseudo-random generator (splitmix64), so factorisations are
/// reproducible.
pub(crate) struct Rng(u64);

impl Rng {
    pub(crate) fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub(crate) fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

fn trim(a: &mut Fp) {
    while a.last() == Some(&0) {
        a.pop();
    }
}

impl Zp {
    /// `x mod p`, in `0..p`.
    pub(crate) fn reduce(self, x: &BigInt) -> u64 {
        let r = x.mod_floor(&BigInt::from(self.p));
        u64::try_from(r).unwrap_or(0)
    }
    pub(crate) fn mul(self, a: u64, b: u64) -> u64 {
        a * b % self.p
    }

    pub(crate) fn sub(self, a: u64, b: u64) -> u64 {
        if a >= b { a - b } else { a + self.p - b }
    }

    pub(crate) fn pow(self, mut a: u64, mut e: u64) -> u64 {
        let mut r = 1;
        a %= self.p;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, a);
            }
            a = self.mul(a, a);
            e >>= 1;
        }
        r
    }

    /// The inverse of a non-zero element (Fermat).
    pub(crate) fn inv(self, a: u64) -> u64 {
        self.pow(a, self.p - 2)
    }

    pub(crate) fn poly_sub(self, a: &[u64], b: &[u64]) -> Fp {
        let n = a.len().max(b.len());
        let mut c: Fp = (0..n)
            .map(|i| {
                self.sub(
                    a.get(i).copied().unwrap_or(0),
                    b.get(i).copied().unwrap_or(0),
                )
            })
            .collect();
        trim(&mut c);
        c
    }

    pub(crate) fn poly_mul(self, a: &[u64], b: &[u64]) -> Fp {
        crate::budget::check("multiplying polynomials modulo a prime");
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        // Accumulate in u128 and reduce once per coefficient.
        let mut c = vec![0u128; a.len() + b.len() - 1];
        for (i, &x) in a.iter().enumerate() {
            if x == 0 {
                continue;
            }
            for (j, &y) in b.iter().enumerate() {
                c[i + j] += u128::from(x * y);
            }
        }
        let p = u128::from(self.p);
        let mut c: Fp = c.into_iter().map(|v| (v % p) as u64).collect();
        trim(&mut c);
        c
    }

    pub(crate) fn poly_scale(self, a: &[u64], k: u64) -> Fp {
        let mut c: Fp = a.iter().map(|&x| self.mul(x, k)).collect();
        trim(&mut c);
        c
    }

    pub(crate) fn monic(self, a: &[u64]) -> Fp {
        match a.last() {
            None => Vec::new(),
            Some(&l) => self.poly_scale(a, self.inv(l)),
        }
    }

    /// `(q, r)` with `a = q b + r`; `b` non-zero.
    pub(crate) fn divrem(self, a: &[u64], b: &[u64]) -> (Fp, Fp) {
        crate::budget::check("dividing polynomials modulo a prime");
        let Some(&lb) = b.last() else {
            return (Vec::new(), a.to_vec());
        };
        if a.len() < b.len() {
            return (Vec::new(), a.to_vec());
        }
        let inv = self.inv(lb);
        let db = b.len() - 1;
        let mut r = a.to_vec();
        let mut q = vec![0u64; a.len() - db];
        for i in (0..q.len()).rev() {
            let t = r[i + db];
            if t == 0 {
                continue;
            }
            let f = self.mul(t, inv);
            q[i] = f;
            for (j, &bj) in b.iter().enumerate() {
                r[i + j] = self.sub(r[i + j], self.mul(f, bj));
            }
        }
        r.truncate(db);
        trim(&mut r);
        trim(&mut q);
        (q, r)
    }

    pub(crate) fn rem(self, a: &[u64], b: &[u64]) -> Fp {
        self.divrem(a, b).1
    }

    /// The monic gcd.
    pub(crate) fn gcd(self, a: &[u64], b: &[u64]) -> Fp {
        let mut a = a.to_vec();
        let mut b = b.to_vec();
        while !b.is_empty() {
            crate::budget::check("computing a gcd modulo a prime");
            let r = self.rem(&a, &b);
            a = b;
            b = r;
        }
        self.monic(&a)
    }

    /// `(g, s, t)` with `s a + t b = g` monic.
    pub(crate) fn xgcd(self, a: &[u64], b: &[u64]) -> (Fp, Fp, Fp) {
        let (mut r0, mut s0, mut t0) = (a.to_vec(), vec![1u64], Vec::new());
        let (mut r1, mut s1, mut t1) = (b.to_vec(), Vec::new(), vec![1u64]);
        while !r1.is_empty() {
            crate::budget::check("computing a gcd modulo a prime");
            let (q, r) = self.divrem(&r0, &r1);
            let s = self.poly_sub(&s0, &self.poly_mul(&q, &s1));
            let t = self.poly_sub(&t0, &self.poly_mul(&q, &t1));
            r0 = std::mem::replace(&mut r1, r);
            s0 = std::mem::replace(&mut s1, s);
            t0 = std::mem::replace(&mut t1, t);
        }
        match r0.last() {
            None => (r0, s0, t0),
            Some(&l) => {
                let i = self.inv(l);
                (
                    self.poly_scale(&r0, i),
                    self.poly_scale(&s0, i),
                    self.poly_scale(&t0, i),
                )
            }
        }
    }

    pub(crate) fn derivative(self, a: &[u64]) -> Fp {
        let mut c: Fp = a
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, &x)| self.mul(x, i as u64 % self.p))
            .collect();
        trim(&mut c);
        c
    }

    pub(crate) fn mulmod(self, a: &[u64], b: &[u64], m: &[u64]) -> Fp {
        self.rem(&self.poly_mul(a, b), m)
    }

    /// `aᵉ mod m` for a big exponent.
    pub(crate) fn powmod_big(self, a: &[u64], e: &BigUint, m: &[u64]) -> Fp {
        let mut r = self.rem(&[1], m);
        let base = self.rem(a, m);
        for i in (0..e.bits()).rev() {
            r = self.mulmod(&r, &r, m);
            if e.bit(i) {
                r = self.mulmod(&r, &base, m);
            }
        }
        r
    }

    /// `aᵖ mod m`.
    pub(crate) fn powp_mod(self, a: &[u64], m: &[u64]) -> Fp {
        self.powmod_big(a, &BigUint::from(self.p), m)
    }

    /// Whether `f` (degree ≥ 1) is square-free over 𝔽ₚ.
    pub(crate) fn is_squarefree(self, f: &[u64]) -> bool {
        let d = self.derivative(f);
        !d.is_empty() && self.gcd(f, &d).len() == 1
    }

    /// Distinct-degree factorisation of a monic square-free `f`: pairs `(g, d)`, `g` the product
    /// of the irreducible factors of degree `d`.
    pub(crate) fn ddf(self, f: &[u64]) -> Vec<(Fp, usize)> {
        let mut out = Vec::new();
        let mut f = f.to_vec();
        let x: Fp = vec![0, 1];
        let mut h = self.rem(&x, &f);
        let mut d = 0;
        while f.len() > 1 {
            crate::budget::check("factoring a polynomial modulo a prime");
            d += 1;
            if 2 * d > f.len() - 1 {
                let deg = f.len() - 1;
                out.push((f, deg));
                break;
            }
            h = self.powp_mod(&h, &f);
            let g = self.gcd(&self.poly_sub(&h, &x), &f);
            if g.len() > 1 {
                f = self.divrem(&f, &g).0;
                h = self.rem(&h, &f);
                out.push((g, d));
            }
        }
        out
    }

    /// Splits a monic square-free `f` whose irreducible factors all have degree `d` (Cantor–
    /// Zassenhaus); the factors are monic, sorted. `None` only if the (bounded) random search
    /// failed, which has probability below 2⁻⁶⁴.
    pub(crate) fn edf(self, f: &[u64], d: usize, rng: &mut Rng) -> Option<Vec<Fp>> {
        let n = f.len() - 1;
        if n == d {
            return Some(vec![f.to_vec()]);
        }
        // (pᵈ − 1)/2.
        let e = (BigUint::from(self.p).pow(d as u32) - 1u32) / 2u32;
        let mut todo = vec![f.to_vec()];
        let mut done = Vec::new();
        // Each attempt splits with probability ≥ 1/2; the bound only guards against a bad
        // generator.
        let mut budget = 64 * n + 1000;
        while let Some(g) = todo.pop() {
            crate::budget::check("factoring a polynomial modulo a prime");
            if g.len() - 1 == d {
                done.push(g);
                continue;
            }
            let mut split = None;
            while budget > 0 {
                crate::budget::check("factoring a polynomial modulo a prime");
                budget -= 1;
                let a: Fp = {
                    let mut a: Fp = (0..g.len() - 1).map(|_| rng.next() % self.p).collect();
                    trim(&mut a);
                    a
                };
                if a.len() < 2 {
                    continue;
                }
                let b = self.poly_sub(&self.powmod_big(&a, &e, &g), &[1]);
                let h = self.gcd(&b, &g);
                if h.len() > 1 && h.len() < g.len() {
                    split = Some(h);
                    break;
                }
            }
            match split {
                Some(h) => {
                    let q = self.divrem(&g, &h).0;
                    todo.push(h);
                    todo.push(q);
                }
                None => return None,
            }
        }
        done.sort();
        Some(done)
    }

    /// The monic irreducible factors of a monic square-free `f` (degree ≥ 1), given its
    /// distinct-degree factorisation.
    pub(crate) fn factor_from_ddf(self, ddf: &[(Fp, usize)], rng: &mut Rng) -> Option<Vec<Fp>> {
        let mut out = Vec::new();
        for (g, d) in ddf {
            out.extend(self.edf(g, *d, rng)?);
        }
        Some(out)
    }
}

/// Odd primes from 3 upwards below `2³¹`, by trial division (only a few dozen are ever used).
pub(crate) fn primes_from(start: u64) -> impl Iterator<Item = u64> {
    (start.max(3)..(1u64 << 31)).filter(|&n| {
        if n % 2 == 0 {
            return false;
        }
        let mut d = 3;
        while d * d <= n {
            if n % d == 0 {
                return false;
            }
            d += 2;
        }
        true
    })
}

//! The inverse of R′ modulo R by word-size primes and the Chinese remainder theorem, with the
//! number of primes from a bound on the result (not Hadamard's, which is several times larger
//! here) and an exact check of the result.

use crate::scalar::poly::{Zp, large_primes, reduce_mod as reduce};
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// `(s, res)` over 𝔽ₚ for `deg a < deg b` (true degrees): `res = Res(b, a)`, and `s` with
/// `s·a ≡ 1 (mod b)` when `res ≠ 0` — one Euclidean remainder sequence of `b` and `a`, keeping
/// the resultant's factors and the cofactor of `a` (not that of `b`). `None` when `res = 0`.
fn inverse_and_resultant(zp: Zp, a: &[u64], b: &[u64]) -> Option<(Vec<u64>, u64)> {
    let (mut r0, mut r1) = (b.to_vec(), a.to_vec());
    let (mut u0, mut u1): (Vec<u64>, Vec<u64>) = (Vec::new(), vec![1]);
    let mut acc = 1u64;
    loop {
        crate::budget::check("reconstructing a value from its residues");
        let (m, n) = (r0.len().checked_sub(1)?, r1.len().checked_sub(1)?);
        if n == 0 {
            let c = r1[0];
            let res = zp.mul(acc, zp.pow(c, m as u64));
            let ci = zp.inv(c);
            return Some((u1.iter().map(|&x| zp.mul(x, ci)).collect(), res));
        }
        let (q, r) = zp.divrem(&r0, &r1);
        if r.is_empty() {
            return None;
        }
        let k = r.len() - 1;
        if m % 2 == 1 && n % 2 == 1 {
            acc = zp.sub(0, acc);
        }
        acc = zp.mul(acc, zp.pow(r1[n], (m - k) as u64));
        let u = zp.poly_sub(&u0, &zp.poly_mul(&q, &u1));
        r0 = std::mem::replace(&mut r1, r);
        u0 = std::mem::replace(&mut u1, u);
    }
}

/// Residues combined by Garner's method: values modulo the product of the primes so far.
struct Crt {
    values: Vec<BigInt>,
    modulus: BigInt,
}

impl Crt {
    fn add(&mut self, zp: Zp, residues: impl Iterator<Item = u64>) {
        // the values stay in 0..modulus, non-negative: remainders by one machine word
        let rem = |x: &BigInt| u64::try_from(x % zp.p).unwrap_or(0);
        let minv = zp.inv(rem(&self.modulus));
        for (v, r) in self.values.iter_mut().zip(residues) {
            let t = zp.mul(zp.sub(r, rem(v)), minv);
            if t != 0 {
                *v += &self.modulus * t;
            }
        }
        self.modulus *= zp.p;
    }

    /// The values in the balanced range (−modulus/2, modulus/2].
    fn balanced(&self) -> Vec<BigInt> {
        let half: BigInt = &self.modulus >> 1u32;
        self.values
            .iter()
            .map(|v| {
                if v > &half {
                    v - &self.modulus
                } else {
                    v.clone()
                }
            })
            .collect()
    }
}

/// `(V, D)` with `V·a ≡ D (mod m)`, `D = Res(m, a) ≠ 0`, `deg V < deg m`, for integer `a` and
/// monic `m` with `deg a < deg m` and no common factor; `bits` is the expected size of the
/// coefficients of V and of D. The result is checked exactly (`V·a mod m` is the constant
/// D); when the bound was too small, more primes are taken (up to eight times the bound),
/// then `None`.
pub(super) fn inverse(a: &[BigInt], m: &[BigInt], bits: u64) -> Option<(Vec<BigInt>, BigInt)> {
    let dm = m.len().checked_sub(1)?;
    if a.is_empty() || a.len() > dm || !m.last().is_some_and(One::is_one) {
        return None;
    }
    // values[0] = D, values[1..] = V
    let mut crt = Crt {
        values: vec![BigInt::zero(); dm + 1],
        modulus: BigInt::one(),
    };
    let mut target = bits + 2;
    let last = a.last()?;
    let mut primes = large_primes();
    let mut skipped = 0u64;
    for _ in 0..4 {
        while crt.modulus.bits() <= target {
            crate::budget::check("reconstructing a value from its residues");
            let p = primes.next()?;
            if (last % p).is_zero() {
                continue;
            }
            let zp = Zp { p };
            let (ap, mp) = (reduce(a, p), reduce(m, p));
            let Some((s, res)) = inverse_and_resultant(zp, &ap, &mp) else {
                // a prime factor of D (at most bits/30 of them), or D = 0
                skipped += 1;
                if skipped > bits / 30 + 8 {
                    return None;
                }
                continue;
            };
            let vs = (0..dm).map(|i| zp.mul(s.get(i).copied().unwrap_or(0), res));
            crt.add(zp, std::iter::once(res).chain(vs));
        }
        let values = crt.balanced();
        let (d, v) = (values[0].clone(), values[1..].to_vec());
        if !d.is_zero() && is_inverse(&v, a, m, &d) {
            return Some((v, d));
        }
        target = target.saturating_mul(2);
    }
    None
}

/// Whether `v·a mod m` is the constant `d` (`m` monic).
fn is_inverse(v: &[BigInt], a: &[BigInt], m: &[BigInt], d: &BigInt) -> bool {
    let mut t = super::kronecker::mul(v, a);
    crate::scalar::real::arith::reduce_mod_monic(&mut t, m);
    let dm = m.len() - 1;
    t.first().unwrap_or(&BigInt::zero()) == d && t.iter().take(dm).skip(1).all(Zero::is_zero)
}

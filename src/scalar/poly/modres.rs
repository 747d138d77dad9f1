//! Resultants of integer polynomials by the Chinese remainder theorem over word-size primes,
//! with Hadamard's bound deciding how many primes are needed.

use super::modp::Zp;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use std::sync::OnceLock;

/// Deterministic Miller–Rabin for `n < 2³²` (bases 2, 7, 61).
fn is_prime_u32(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    for p in [2u64, 3, 5, 7, 11, 13, 61] {
        if n % p == 0 {
            return n == p;
        }
    }
    let mut d = n - 1;
    let mut s = 0;
    while d % 2 == 0 {
        d /= 2;
        s += 1;
    }
    let zp = Zp { p: n };
    'bases: for a in [2u64, 7, 61] {
        let mut x = zp.pow(a, d);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = zp.mul(x, x);
            if x == n - 1 {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

/// Primes just below 2³¹, descending.
fn large_primes_uncached() -> impl Iterator<Item = u64> {
    (1u64 << 30..(1u64 << 31) - 1)
        .rev()
        .filter(|&n| n % 2 == 1 && is_prime_u32(n))
}

/// How many of the primes are computed once and kept (enough for a bound of ~16000 bits).
const CACHED: usize = 512;

/// Primes just below 2³¹, descending: the first [`CACHED`] from a process-wide cache.
pub(crate) fn large_primes() -> impl Iterator<Item = u64> {
    static CACHE: OnceLock<Vec<u64>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| large_primes_uncached().take(CACHED).collect());
    let last = cache.last().copied().unwrap_or(1 << 31);
    cache
        .iter()
        .copied()
        .chain(large_primes_uncached().skip_while(move |&p| p >= last))
}

/// `Res(a, b)` over 𝔽ₚ, with `deg a`, `deg b` the true degrees (leading coefficients non-zero
/// mod p), by the Euclidean recurrence.
fn resultant_mod(zp: Zp, a: &[u64], b: &[u64]) -> u64 {
    let mut a = a.to_vec();
    let mut b = b.to_vec();
    let mut acc = 1u64;
    loop {
        crate::budget::check("computing a resultant modulo a prime");
        let (m, n) = (a.len() - 1, b.len() - 1);
        if n == 0 {
            return zp.mul(acc, zp.pow(b[0], m as u64));
        }
        if m == 0 {
            return zp.mul(acc, zp.pow(a[0], n as u64));
        }
        let r = zp.rem(&a, &b);
        if r.is_empty() {
            return 0;
        }
        let k = r.len() - 1;
        if m % 2 == 1 && n % 2 == 1 {
            acc = zp.sub(0, acc);
        }
        acc = zp.mul(acc, zp.pow(b[n], (m - k) as u64));
        a = b;
        b = r;
    }
}

/// `x mod p` for every entry, without trailing zeros.
pub(crate) fn reduce(a: &[BigInt], p: u64) -> Vec<u64> {
    let pb = BigInt::from(p);
    let mut v: Vec<u64> = a
        .iter()
        .map(|c| u64::try_from(c.mod_floor(&pb)).unwrap_or(0))
        .collect();
    while v.last() == Some(&0) {
        v.pop();
    }
    v
}

/// `Res(a, b)` for integer polynomials of degree ≥ 1 (lowest degree first, no trailing zeros).
pub(crate) fn resultant_ints(a: &[BigInt], b: &[BigInt]) -> BigInt {
    let (m, n) = (a.len() - 1, b.len() - 1);
    // Hadamard: |Res| ≤ ‖a‖₂ⁿ ‖b‖₂ᵐ.
    let norm_bits = |p: &[BigInt]| (p.iter().map(|c| c * c).sum::<BigInt>().sqrt() + 1u32).bits();
    let bound = norm_bits(a) * n as u64 + norm_bits(b) * m as u64 + 2;
    let mut modulus = BigInt::one();
    let mut value = BigInt::zero();
    for p in large_primes() {
        if (&a[m] % p).is_zero() || (&b[n] % p).is_zero() {
            continue;
        }
        let zp = Zp { p };
        let r = resultant_mod(zp, &reduce(a, p), &reduce(b, p));
        let pb = BigInt::from(p);
        let mm = u64::try_from(modulus.mod_floor(&pb)).unwrap_or(1);
        crt_step(&mut value, &modulus, r, zp, zp.inv(mm));
        modulus *= pb;
        if modulus.bits() > bound {
            break;
        }
    }
    balance(value, &modulus)
}

/// Garner's step for one residue: `value ← value + modulus·((r − value)/modulus mod p)`.
fn crt_step(value: &mut BigInt, modulus: &BigInt, r: u64, zp: Zp, minv: u64) {
    let pb = BigInt::from(zp.p);
    let vm = u64::try_from(value.mod_floor(&pb)).unwrap_or(0);
    let t = zp.mul(zp.sub(r, vm), minv);
    if t != 0 {
        *value += modulus * BigInt::from(t);
    }
}

fn balance(value: BigInt, modulus: &BigInt) -> BigInt {
    let half: BigInt = modulus >> 1u32;
    if value > half { value - modulus } else { value }
}

/// For integer polynomials `a` (degree ≥ 1) and `m` (degree > deg a): `Some((V, D))` with
/// `V·a ≡ D (mod m)`, `D = Res(a, m) ≠ 0` and `deg V < deg m`; `None` if `Res(a, m) = 0` (a
/// common factor). Multi-modular: the coefficients of `V` and `D` are minors of the Sylvester
/// matrix, bounded by Hadamard's bound, which fixes the number of primes.
pub(crate) fn inverse_ints(a: &[BigInt], m: &[BigInt]) -> Option<(Vec<BigInt>, BigInt)> {
    let (da, dm) = (a.len() - 1, m.len() - 1);
    let norm_bits = |p: &[BigInt]| (p.iter().map(|c| c * c).sum::<BigInt>().sqrt() + 1u32).bits();
    let bound = norm_bits(a) * dm as u64 + norm_bits(m) * da as u64 + 2;
    // A non-zero resultant below 2^bound has at most bound/30 prime factors above 2³⁰.
    let max_zero = bound / 30 + 2;
    let mut zeros = 0;
    let mut modulus = BigInt::one();
    let mut res = BigInt::zero();
    let mut v = vec![BigInt::zero(); dm];
    for p in large_primes() {
        if (&a[da] % p).is_zero() || (&m[dm] % p).is_zero() {
            continue;
        }
        let zp = Zp { p };
        let (ap, mp) = (reduce(a, p), reduce(m, p));
        let r = resultant_mod(zp, &ap, &mp);
        if r == 0 {
            zeros += 1;
            if zeros > max_zero {
                return None;
            }
            continue;
        }
        let (g, s, _) = zp.xgcd(&ap, &mp);
        if g.len() != 1 {
            continue;
        }
        let mm = u64::try_from(modulus.mod_floor(&BigInt::from(p))).unwrap_or(1);
        let minv = zp.inv(mm);
        crt_step(&mut res, &modulus, r, zp, minv);
        for (i, vi) in v.iter_mut().enumerate() {
            let si = s.get(i).copied().unwrap_or(0);
            crt_step(vi, &modulus, zp.mul(si, r), zp, minv);
        }
        modulus *= BigInt::from(p);
        if modulus.bits() > bound {
            break;
        }
    }
    let v = v.into_iter().map(|x| balance(x, &modulus)).collect();
    Some((v, balance(res, &modulus)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primes_and_resultants() {
        assert!(is_prime_u32(2_147_483_647));
        assert!(!is_prime_u32(2_147_483_645));
        assert!(!is_prime_u32(1_073_741_827 * 3));
        let ps: Vec<u64> = large_primes().take(3).collect();
        let many: Vec<u64> = large_primes().take(CACHED + 3).collect();
        assert!(many.windows(2).all(|w| w[0] > w[1]));
        assert!(is_prime_u32(many[CACHED + 2]));
        assert!(ps[0] < 1 << 31 && ps[1] < ps[0] && is_prime_u32(ps[2]));
        let a: Vec<BigInt> = [-2, 0, 1].iter().map(|&x| BigInt::from(x)).collect();
        let b: Vec<BigInt> = [-3, 0, 1].iter().map(|&x| BigInt::from(x)).collect();
        assert_eq!(resultant_ints(&a, &b), BigInt::one());
        let c: Vec<BigInt> = [5, 0, 0, 0, 0, 0, 7]
            .iter()
            .map(|&x| BigInt::from(x))
            .collect();
        // Res(x² − 2, 7x⁶ + 5) = (7·8 + 5)² = 3721.
        assert_eq!(resultant_ints(&a, &c), BigInt::from(3721));
        assert!(resultant_ints(&a, &a).is_zero());
    }
}

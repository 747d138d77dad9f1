//! Taking the square out of an integer, `n = k²·m` with `m` square-free, in time close to
//! linear in the size of `n`.
//!
//! Integers of at most 64 bits are split completely in machine words. Beyond 64 bits:
//!
//! * the power of 2 is read off the trailing zeros (one shift, not one division per factor);
//! * a square cofactor is recognised by an integer square root, after a residue test that
//!   rejects almost every non-square with a few remainders by a machine word;
//! * the odd primes below [`TRIAL_BOUND`] are tried in batches: one remainder by the product
//!   of about sixty primes, then sixty remainders of that small number;
//! * a prime that divides is removed with its whole power at once, dividing by p, p², p⁴, …
//!   and back down (O(log v) divisions for p^v, not v of them);
//! * as soon as the cofactor fits in 64 bits, the machine-word split finishes it exactly.
//!
//! What is left beyond 64 bits after all that is reported, unfactored: its square-free part
//! is unknown (it has no prime factor below the bound and is not a square).

use super::cyclotomic::factorize;
use num_bigint::{BigInt, BigUint, Sign};
use num_integer::{Integer, Roots};
use num_traits::{One, Zero};
use std::sync::OnceLock;

/// The odd primes below this bound are tried on integers beyond 64 bits.
pub(crate) const TRIAL_BOUND: u32 = 100_000;

/// `n = sign·root²·∏primes·unfactored`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct SquareSplit {
    /// `k`, the square root of the square taken out (≥ 0; 0 for n = 0).
    pub(crate) root: BigInt,
    /// The primes of the square-free part, ascending, each once.
    pub(crate) primes: Vec<u64>,
    /// 1 when the split is complete; otherwise a factor beyond 64 bits with no prime factor
    /// below [`TRIAL_BOUND`] that is not a square, whose own square-free part is unknown.
    pub(crate) unfactored: BigUint,
    /// Whether `n` is negative (the sign stays in the square-free part).
    pub(crate) negative: bool,
}

impl SquareSplit {
    /// The square-free part as far as it is known: `sign·∏primes·unfactored`.
    pub(crate) fn free_part(&self) -> BigInt {
        let m = self.primes.iter().fold(BigUint::one(), |m, &p| m * p) * &self.unfactored;
        BigInt::from_biguint(
            if self.negative {
                Sign::Minus
            } else {
                Sign::Plus
            },
            m,
        )
    }

    /// Whether the split is complete (nothing is left unfactored).
    pub(crate) fn is_complete(&self) -> bool {
        self.unfactored.is_one()
    }
}

/// The square taken out of an integer and what is left: `n = k²·m`, with `m` square-free when
/// the split is complete (see [`split_square`]; otherwise `m` keeps the unfactored part, and
/// `k²·m = n` still holds).
pub(crate) fn square_free_part(n: &BigInt) -> (BigInt, BigInt) {
    let s = split_square(n);
    let m = s.free_part();
    (s.root, m)
}

/// `n = k²·m` split as far as this module reaches (see the module docs).
pub(crate) fn split_square(n: &BigInt) -> SquareSplit {
    let negative = n.sign() == Sign::Minus;
    let mut out = SquareSplit {
        root: BigInt::one(),
        primes: Vec::new(),
        unfactored: BigUint::one(),
        negative,
    };
    let mag = n.magnitude();
    if mag.is_zero() {
        out.root = BigInt::zero();
        return out;
    }
    let mut root = BigUint::one();
    let mut rest = mag.clone();
    let twos = rest.trailing_zeros().unwrap_or(0);
    if twos > 0 {
        rest >>= twos;
        root <<= twos / 2;
        if twos % 2 == 1 {
            out.primes.push(2);
        }
    }
    let mut tested_square = false;
    'trial: for batch in prime_batches() {
        if rest.bits() <= 64 {
            break;
        }
        if !tested_square {
            if let Some(s) = exact_sqrt(&rest) {
                root *= s;
                rest = BigUint::one();
                break;
            }
            tested_square = true;
        }
        let r = &rest % &batch.product;
        for &p in &batch.primes {
            if !(&r % p).is_zero() {
                continue;
            }
            let v = remove_power(&mut rest, p);
            root *= BigUint::from(p).pow(v / 2);
            if v % 2 == 1 {
                out.primes.push(p);
            }
            // the cofactor changed: test it for a square again
            tested_square = false;
            if rest.bits() <= 64 {
                break 'trial;
            }
        }
    }
    match u64::try_from(&rest) {
        Ok(small) => {
            let (k, m) = split_u64(small);
            root *= k;
            out.primes.extend(factorize(m).into_iter().map(|(p, _)| p));
        }
        Err(_) => match exact_sqrt(&rest) {
            Some(s) => root *= s,
            None => out.unfactored = rest,
        },
    }
    out.primes.sort_unstable();
    out.root = BigInt::from(root);
    out
}

/// `n = k²·m` for a machine word, exactly: trial division removes every prime `p` with `p³` at
/// most the cofactor, and what is left then has at most two prime factors (1, a prime, two
/// primes or a square), which a square root test tells apart.
fn split_u64(n: u64) -> (u64, u64) {
    let (mut rest, mut k, mut m) = (n, 1u64, 1u64);
    let mut p = 2u64;
    while p.saturating_mul(p).saturating_mul(p) <= rest {
        crate::budget::check("factoring a radicand");
        if rest % p == 0 {
            let mut odd = false;
            while rest % p == 0 {
                rest /= p;
                if odd {
                    k *= p;
                }
                odd = !odd;
            }
            if odd {
                m *= p;
            }
        }
        p += if p == 2 { 1 } else { 2 };
    }
    let r = rest.sqrt();
    if r * r == rest {
        (k * r, m)
    } else {
        (k, m * rest)
    }
}

/// Removes the whole power of the prime `p` from `n` (which `p` divides) and returns its
/// exponent: divisions by p, p², p⁴, … while they go, then back down through the same powers.
fn remove_power(n: &mut BigUint, p: u64) -> u32 {
    let mut powers = vec![BigUint::from(p)];
    let mut v = 0u32;
    while let Some(top) = powers.last() {
        let (q, r) = n.div_rem(top);
        if !r.is_zero() {
            break;
        }
        *n = q;
        v += 1 << (powers.len() - 1);
        let next = top * top;
        if next.bits() > n.bits() {
            break;
        }
        powers.push(next);
    }
    for (j, power) in powers.iter().enumerate().rev() {
        let (q, r) = n.div_rem(power);
        if r.is_zero() {
            *n = q;
            v += 1 << j;
        }
    }
    v
}

/// `√n` when `n` is a perfect square. Squares modulo 64, 63, 65 and 11 are tested first (less
/// than 1 % of non-squares pass), so most non-squares cost one remainder by a machine word.
fn exact_sqrt(n: &BigUint) -> Option<BigUint> {
    const MODULI: [u64; 4] = [64, 63, 65, 11];
    let r = n % MODULI.iter().product::<u64>();
    let r = u64::try_from(&r).ok()?;
    let residue = |m: u64| (0..m).any(|x| x * x % m == r % m);
    if !MODULI.into_iter().all(residue) {
        return None;
    }
    let s = n.sqrt();
    (&s * &s == *n).then_some(s)
}

/// Odd primes below [`TRIAL_BOUND`] in batches, with each batch's product.
struct Batch {
    primes: Vec<u64>,
    product: BigUint,
}

/// The batches of odd primes below [`TRIAL_BOUND`] (made once).
fn prime_batches() -> &'static [Batch] {
    static BATCHES: OnceLock<Vec<Batch>> = OnceLock::new();
    BATCHES.get_or_init(|| {
        let n = TRIAL_BOUND as usize;
        let mut composite = vec![false; n];
        let mut primes = Vec::new();
        for i in 3..n {
            if i % 2 == 0 || composite[i] {
                continue;
            }
            primes.push(i as u64);
            for j in (i * i..n).step_by(2 * i) {
                composite[j] = true;
            }
        }
        primes
            .chunks(64)
            .map(|c| Batch {
                primes: c.to_vec(),
                product: c.iter().fold(BigUint::one(), |m, &p| m * p),
            })
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn split(n: &BigInt) -> (BigInt, BigInt) {
        square_free_part(n)
    }

    #[test]
    fn small_integers_are_split_completely() {
        assert_eq!(split(&BigInt::from(72)), (BigInt::from(6), BigInt::from(2)));
        assert_eq!(split(&BigInt::from(49)), (BigInt::from(7), BigInt::from(1)));
        assert_eq!(split(&BigInt::from(12)), (BigInt::from(2), BigInt::from(3)));
        assert_eq!(split(&BigInt::from(1)), (BigInt::from(1), BigInt::from(1)));
        assert_eq!(split(&BigInt::from(0)).0, BigInt::from(0));
        assert_eq!(
            split(&BigInt::from(-12)),
            (BigInt::from(2), BigInt::from(-3))
        );
        // 2^3 · 3^5 · 1000003^2 = (2·9·1000003)^2 · (2·3)
        let n = BigInt::from(8 * 243) * BigInt::from(1_000_003u64) * BigInt::from(1_000_003u64);
        assert_eq!(
            split(&n),
            (BigInt::from(18 * 1_000_003u64), BigInt::from(6))
        );
        for n in 1..3000u32 {
            let (k, m) = split(&BigInt::from(n));
            assert_eq!(&k * &k * &m, BigInt::from(n));
            let mm: u32 = m.try_into().unwrap();
            assert!(
                (2..mm).all(|p| mm % (p * p) != 0),
                "{n}: {mm} is not square-free"
            );
        }
    }

    #[test]
    fn beyond_64_bits() {
        // 2^70 · 3 = (2^35)^2 · 3
        let big = BigInt::from(3) << 70u32;
        assert_eq!(split(&big), (BigInt::from(1u64 << 35), BigInt::from(3)));
        // 2^70 · P² · Q with P, Q primes above the trial bound: the 64-bit cofactor P²·Q is
        // finished exactly, so P comes out of the root
        let (p, q) = (1_048_573u64, 1_048_583u64);
        let n = (BigInt::from(p * p) * q) << 70u32;
        let s = split_square(&n);
        assert_eq!(s.root, BigInt::from(p) << 35u32);
        assert_eq!(s.primes, vec![q]);
        assert!(s.is_complete());
        // 3^101 · 5^2 · 7 · (a square of a 70-bit prime): exponents found by doubling
        let big_prime = BigInt::from(1_180_591_620_717_411_303_449u128); // 2^70 + 25
        let n = BigInt::from(3).pow(101) * 25 * 7 * &big_prime * &big_prime;
        let s = split_square(&n);
        assert_eq!(s.root, BigInt::from(3).pow(50) * 5 * &big_prime);
        assert_eq!(s.primes, vec![3, 7]);
        assert!(s.is_complete());
        // a product of two primes beyond 64 bits is left unfactored, with the small primes out
        let n = BigInt::from(12) * &big_prime * (BigInt::from(1u128 << 80) + 13);
        let s = split_square(&n);
        assert_eq!(s.root, BigInt::from(2));
        assert_eq!(s.primes, vec![3]);
        assert!(!s.is_complete());
        assert_eq!(
            BigInt::from(s.unfactored.clone()),
            &big_prime * (BigInt::from(1u128 << 80) + 13)
        );
        // the power of every prime comes out whole: 2^k, 3^k, 7^k for many k
        for k in [1u32, 2, 3, 31, 64, 65, 127, 128, 129, 1000, 1001] {
            for p in [2u32, 3, 7, 99_991] {
                let n = BigInt::from(p).pow(k) * 11;
                let (root, m) = split(&n);
                assert_eq!(root, BigInt::from(p).pow(k / 2), "{p}^{k}");
                let want = if k % 2 == 1 { 11 * p } else { 11 };
                assert_eq!(m, BigInt::from(want), "{p}^{k}");
            }
        }
    }

    /// 3·2^900000, 3^400000·5 and a 900000-bit square: near-linear, so this is quick even in a
    /// debug build (a prime at a time was quadratic: over a minute for the first).
    #[test]
    fn huge_powers_come_out_at_once() {
        let n = BigInt::from(3) << 900_000u32;
        assert_eq!(split(&n), (BigInt::one() << 450_000u32, BigInt::from(3)));
        let n = BigInt::from(3).pow(400_000) * 5;
        assert_eq!(split(&n), (BigInt::from(3).pow(200_000), BigInt::from(5)));
        let s = (BigInt::one() << 450_000u32) + 1;
        let (root, m) = split(&(&s * &s));
        assert_eq!((root, m), (s, BigInt::one()));
    }
}

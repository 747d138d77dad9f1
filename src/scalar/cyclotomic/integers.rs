//! Integers for the cyclotomic module: primality and factorisation of 64-bit words, Euler's φ,
//! conductors of quadratic fields, constructibility, Legendre and Möbius symbols.

use num_integer::Integer;

/// `a·b mod m` without overflow.
fn mul_mod_u64(a: u64, b: u64, m: u64) -> u64 {
    ((a as u128 * b as u128) % m as u128) as u64
}

/// `a^e mod m`.
fn pow_mod_u64(mut a: u64, mut e: u64, m: u64) -> u64 {
    let mut r = 1 % m;
    a %= m;
    while e > 0 {
        if e & 1 == 1 {
            r = mul_mod_u64(r, a, m);
        }
        a = mul_mod_u64(a, a, m);
        e >>= 1;
    }
    r
}

/// Whether `n` is prime: deterministic Miller–Rabin for every `u64` (the first twelve primes as
/// bases suffice below 3.3·10²⁴).
#[must_use]
pub fn is_prime(n: u64) -> bool {
    const BASES: [u64; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    if n < 2 {
        return false;
    }
    for p in BASES {
        if n % p == 0 {
            return n == p;
        }
    }
    let s = (n - 1).trailing_zeros();
    let d = (n - 1) >> s;
    'bases: for a in BASES {
        let mut x = pow_mod_u64(a, d, n);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = mul_mod_u64(x, x, n);
            if x == n - 1 {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

/// A non-trivial factor of the odd composite `n` (Pollard's rho with Brent's cycle search).
fn rho_factor(n: u64) -> u64 {
    for c in 1..n {
        let f = |x: u64| (mul_mod_u64(x, x, n) + c) % n;
        let (mut x, mut y, mut d) = (2u64, 2u64, 1u64);
        while d == 1 {
            x = f(x);
            y = f(f(y));
            d = x.abs_diff(y).gcd(&n);
        }
        if d != n {
            return d;
        }
    }
    // unreachable for composite n: some c always succeeds
    n
}

/// The prime factorisation of `n ≥ 1` as `(prime, exponent)` pairs, primes ascending
/// (`factorize(1)` is empty, `factorize(0)` too). Fast for every `u64`: small primes by trial
/// division, the rest by Pollard's rho.
#[must_use]
pub fn factorize(n: u64) -> Vec<(u64, u32)> {
    let mut primes = Vec::new();
    if n == 0 {
        return Vec::new();
    }
    let mut n = n;
    let mut p = 2u64;
    while p < 1000 && p * p <= n {
        while n % p == 0 {
            primes.push(p);
            n /= p;
        }
        p += if p == 2 { 1 } else { 2 };
    }
    let mut stack = vec![n];
    while let Some(m) = stack.pop() {
        crate::budget::check("factoring a conductor");
        if m == 1 {
            continue;
        }
        if is_prime(m) {
            primes.push(m);
        } else {
            let d = rho_factor(m);
            stack.push(d);
            stack.push(m / d);
        }
    }
    primes.sort_unstable();
    let mut out: Vec<(u64, u32)> = Vec::new();
    for p in primes {
        match out.last_mut() {
            Some((q, e)) if *q == p => *e += 1,
            _ => out.push((p, 1)),
        }
    }
    out
}

/// Euler's φ(n): how many of `1..=n` are coprime to `n` (φ(1) = 1; φ(0) is 0 here).
#[must_use]
pub fn totient(n: u64) -> u64 {
    if n == 0 {
        return 0;
    }
    factorize(n)
        .into_iter()
        .fold(1, |acc, (p, e)| acc * (p - 1) * p.pow(e - 1))
}

/// The degree of θ_M = 2cos(2π/M) over ℚ: φ(M)/2 for M ≥ 3, and 1 for M = 1, 2.
#[must_use]
#[cfg(test)]
pub fn real_degree(m: u64) -> u64 {
    if m <= 2 { 1 } else { totient(m) / 2 }
}

/// Whether `n ≥ 1` is square-free.
#[must_use]
pub fn is_square_free(n: u64) -> bool {
    n >= 1 && factorize(n).iter().all(|&(_, e)| e == 1)
}

/// The conductor of ℚ(√m) for a square-free `m ≥ 1`: the least `M` with √m ∈ ℚ(ζ_M), which is
/// `m` when m ≡ 1 (mod 4) and `4m` otherwise (1 for m = 1). `None` when `m` is zero or not
/// square-free, or when 4m does not fit in 64 bits.
#[must_use]
pub fn conductor(m: u64) -> Option<u64> {
    if !is_square_free(m) {
        return None;
    }
    if m % 4 == 1 {
        Some(m)
    } else {
        m.checked_mul(4)
    }
}

/// The Fermat primes 2^(2^k) + 1 that fit in 64 bits (no other Fermat number below 2⁶⁴ is
/// prime).
pub const FERMAT_PRIMES: [u64; 5] = [3, 5, 17, 257, 65537];

/// Whether cos(2π/M) (equivalently ℚ(ζ_M)⁺) is constructible by square roots: φ(M) is a power
/// of two, that is, the odd part of `M` is a product of distinct Fermat primes.
/// `is_constructible(0)` is `false`.
#[must_use]
pub fn is_constructible(m: u64) -> bool {
    if m == 0 {
        return false;
    }
    let mut odd = m >> m.trailing_zeros();
    for f in FERMAT_PRIMES {
        if odd % f == 0 {
            odd /= f;
        }
    }
    odd == 1
}

/// The Legendre symbol (a/p) for an odd prime `p`: 0, 1 or −1.
#[must_use]
pub fn legendre(a: i64, p: u64) -> i32 {
    let a = a.rem_euclid(p as i64) as u64;
    if a == 0 {
        return 0;
    }
    if pow_mod_u64(a, (p - 1) / 2, p) == 1 {
        1
    } else {
        -1
    }
}

/// The Möbius function μ(n) for n ≥ 1.
pub(super) fn mobius(n: u64) -> i32 {
    let f = factorize(n);
    if f.iter().any(|&(_, e)| e > 1) {
        0
    } else if f.len() % 2 == 0 {
        1
    } else {
        -1
    }
}

/// The divisors of `n ≥ 1`, ascending.
pub(super) fn divisors(n: u64) -> Vec<u64> {
    let mut out = vec![1u64];
    for (p, e) in factorize(n) {
        let len = out.len();
        let mut pk = 1;
        for _ in 0..e {
            pk *= p;
            for i in 0..len {
                out.push(out[i] * pk);
            }
        }
    }
    out.sort_unstable();
    out
}

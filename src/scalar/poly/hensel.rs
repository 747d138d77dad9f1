//! Hensel lifting of a factorisation modulo `p` to one modulo `p^(2^j)` (quadratic lifting,
//! von zur Gathen–Gerhard, with a balanced factor tree).

use super::modp::{Fp, Zp};
use super::zpoly::zx_mul;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};

/// A dense integer polynomial, lowest degree first.
pub(crate) type Zx = Vec<BigInt>;

fn trim(a: &mut Zx) {
    while a.last().is_some_and(Zero::is_zero) {
        a.pop();
    }
}

/// Reduces every coefficient into `[0, m)`.
pub(crate) fn reduce(a: &[BigInt], m: &BigInt) -> Zx {
    let mut c: Zx = a.iter().map(|x| x.mod_floor(m)).collect();
    trim(&mut c);
    c
}

/// Reduces every coefficient into the symmetric range `(−m/2, m/2]`.
pub(crate) fn symmetric(a: &[BigInt], m: &BigInt) -> Zx {
    let half: BigInt = m >> 1u32;
    let mut c: Zx = a
        .iter()
        .map(|x| {
            let r = x.mod_floor(m);
            if r > half { r - m } else { r }
        })
        .collect();
    trim(&mut c);
    c
}

fn zx_add(a: &[BigInt], b: &[BigInt]) -> Zx {
    let n = a.len().max(b.len());
    let z = BigInt::zero();
    let mut c: Zx = (0..n)
        .map(|i| a.get(i).unwrap_or(&z) + b.get(i).unwrap_or(&z))
        .collect();
    trim(&mut c);
    c
}

fn zx_sub(a: &[BigInt], b: &[BigInt]) -> Zx {
    let n = a.len().max(b.len());
    let z = BigInt::zero();
    let mut c: Zx = (0..n)
        .map(|i| a.get(i).unwrap_or(&z) - b.get(i).unwrap_or(&z))
        .collect();
    trim(&mut c);
    c
}

/// `(q, r)` with `a ≡ q b + r (mod m)`, `b` monic modulo `m`; results reduced into `[0, m)`.
fn divrem_monic_mod(a: &[BigInt], b: &[BigInt], m: &BigInt) -> (Zx, Zx) {
    crate::budget::check("lifting a factorisation modulo a prime power");
    let mut r = reduce(a, m);
    let db = b.len() - 1;
    if r.len() < b.len() {
        return (Vec::new(), r);
    }
    let mut q = vec![BigInt::zero(); r.len() - db];
    for i in (0..q.len()).rev() {
        let t = r[i + db].mod_floor(m);
        if t.is_zero() {
            continue;
        }
        for (j, bj) in b.iter().enumerate().take(db) {
            r[i + j] = (&r[i + j] - &t * bj).mod_floor(m);
        }
        r[i + db] = BigInt::zero();
        q[i] = t;
    }
    r.truncate(db);
    trim(&mut r);
    trim(&mut q);
    (q, r)
}

fn to_zx(a: &[u64]) -> Zx {
    a.iter().map(|&x| BigInt::from(x)).collect()
}

/// One quadratic Hensel step: from `f ≡ g h`, `s g + t h ≡ 1 (mod m)`, `h` monic, to the same
/// modulo `m²`.
fn step(f: &[BigInt], g: &Zx, h: &Zx, s: &Zx, t: &Zx, m: &BigInt) -> (Zx, Zx, Zx, Zx) {
    crate::budget::check("lifting a factorisation modulo a prime power");
    let m2 = m * m;
    let e = reduce(&zx_sub(f, &zx_mul(g, h)), &m2);
    let (q, r) = divrem_monic_mod(&zx_mul(s, &e), h, &m2);
    let g2 = reduce(&zx_add(&zx_add(g, &zx_mul(t, &e)), &zx_mul(&q, g)), &m2);
    let h2 = reduce(&zx_add(h, &r), &m2);
    let b = reduce(
        &zx_sub(&zx_add(&zx_mul(s, &g2), &zx_mul(t, &h2)), &[BigInt::one()]),
        &m2,
    );
    let (c, d) = divrem_monic_mod(&zx_mul(s, &b), &h2, &m2);
    let s2 = reduce(&zx_sub(s, &d), &m2);
    let t2 = reduce(&zx_sub(&zx_sub(t, &zx_mul(t, &b)), &zx_mul(&c, &g2)), &m2);
    (g2, h2, s2, t2)
}

/// Lifts `f ≡ lc(f) · ∏ fᵢ (mod p)` (the `fᵢ` monic, pairwise coprime mod p, `lc(f)` a unit mod
/// p) to monic `uᵢ` with `f ≡ lc(f) · ∏ uᵢ (mod M)`, where `M = p^(2^j)`.
pub(crate) fn lift(f: &[BigInt], factors: &[Fp], zp: Zp, big_m: &BigInt) -> Zx2 {
    let p = BigInt::from(zp.p);
    let lc = f.last().cloned().unwrap_or_else(BigInt::one);
    if factors.len() == 1 {
        // u = f / lc (mod M).
        let inv = mod_inverse(&lc, big_m);
        let u: Zx = f.iter().map(|c| (c * &inv).mod_floor(big_m)).collect();
        return vec![u];
    }
    let (left, right) = factors.split_at(factors.len() / 2);
    let prod = |fs: &[Fp]| fs.iter().fold(vec![1u64], |acc, x| zp.poly_mul(&acc, x));
    let h0 = prod(left);
    let lcp = lc.mod_floor(&p);
    let lcp = u64::try_from(&lcp).unwrap_or(0);
    let g0 = zp.poly_scale(&prod(right), lcp);
    let (_, s0, t0) = zp.xgcd(&g0, &h0);
    let (mut g, mut h, mut s, mut t) = (to_zx(&g0), to_zx(&h0), to_zx(&s0), to_zx(&t0));
    let mut m = p;
    while &m < big_m {
        crate::budget::check("lifting a factorisation modulo a prime power");
        (g, h, s, t) = step(f, &g, &h, &s, &t, &m);
        m = &m * &m;
    }
    let g = reduce(&g, big_m);
    let h = reduce(&h, big_m);
    let mut out = lift(&h, left, zp, big_m);
    out.extend(lift(&g, right, zp, big_m));
    out
}

/// A list of integer polynomials.
pub(crate) type Zx2 = Vec<Zx>;

/// The inverse of `a` modulo `m` (they are coprime by construction); 1 if not.
pub(crate) fn mod_inverse(a: &BigInt, m: &BigInt) -> BigInt {
    let e = a.extended_gcd(m);
    if e.gcd.is_one() {
        e.x.mod_floor(m)
    } else {
        BigInt::one()
    }
}

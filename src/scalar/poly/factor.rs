//! Factorisation over ℚ by Zassenhaus' algorithm: square-free decomposition, a good prime,
//! factorisation modulo p, Hensel lifting past the Mignotte bound, and recombination of the
//! lifted factors with trial division in ℤ\[x\].

use super::Poly;
use super::hensel::{Zx, lift, symmetric};
use super::modp::{Fp, Rng, Zp, primes_from};
use super::roots::root_bound_exponent;
use super::zpoly::zx_mul;
use crate::error::{Error, Result};
use crate::scalar::Limits;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// How many factor subsets recombination may test before giving up with a typed error.
const MAX_SUBSETS: u64 = 1 << 22;
/// How many good primes are tried when choosing the one with fewest modular factors.
const GOOD_PRIMES: usize = 8;
/// How many candidate primes are looked at in all (bad primes divide the discriminant).
const MAX_PRIMES: usize = 20_000;

/// The monic irreducible factors of `f` over ℚ with their multiplicities:
/// `f = lc(f) · ∏ hᵢ^eᵢ`. Sorted by degree, then coefficients. Constants give an empty list.
///
/// Uses the limits in force ([`Limits::current`]); see [`factor_with_limits`].
///
/// # Errors
/// [`Error::InvalidPolynomial`] for the zero polynomial; [`Error::LimitExceeded`] if the degree
/// or the coefficient size passes the limits, or recombination would need too many subsets.
pub fn factor(f: &Poly) -> Result<Vec<(Poly, usize)>> {
    let l = Limits::current();
    factor_with_limits(f, l.max_degree, l.max_coefficient_bits)
}

/// [`factor`] with explicit bounds on the degree and on the bit length of the coefficients of
/// the primitive integer form of `f`.
///
/// # Errors
/// As [`factor`].
pub fn factor_with_limits(
    f: &Poly,
    max_degree: usize,
    max_coefficient_bits: u64,
) -> Result<Vec<(Poly, usize)>> {
    let n = match f.degree() {
        None => {
            return Err(Error::InvalidPolynomial {
                poly: "0".into(),
                reason: "the zero polynomial has no factorisation; give a non-zero polynomial"
                    .into(),
            });
        }
        Some(n) => n,
    };
    if n == 0 {
        return Ok(Vec::new());
    }
    check_limits(f, max_degree, max_coefficient_bits)?;
    let mut out = Vec::new();
    for (a, e) in f.squarefree_factorization() {
        let ints = a.primitive_ints().1;
        for h in factor_squarefree_ints(&ints, &f.short_text(), None)? {
            out.push((Poly::from_bigints(&h).monic(), e));
        }
    }
    out.sort_by(|(a, _), (b, _)| {
        a.degree()
            .cmp(&b.degree())
            .then_with(|| a.coeffs().iter().rev().cmp(b.coeffs().iter().rev()))
    });
    Ok(out)
}

fn check_limits(f: &Poly, max_degree: usize, max_bits: u64) -> Result<()> {
    let n = f.degree().unwrap_or(0);
    if n > max_degree {
        return Err(Error::LimitExceeded {
            value: format!("the factorisation of {}", f.short_text()),
            field: "ℚ[x]".into(),
            limit: crate::error::Limit::Degree {
                needed: Some(n),
                max: max_degree,
            },
            needed: format!("degree {n}"),
        });
    }
    let bits = f
        .primitive_ints()
        .1
        .iter()
        .map(BigInt::bits)
        .max()
        .unwrap_or(0);
    if bits > max_bits {
        return Err(Error::LimitExceeded {
            value: format!("the factorisation of a polynomial of degree {n}"),
            field: "ℚ[x]".into(),
            limit: crate::error::Limit::CoefficientBits {
                needed: Some(bits),
                max: max_bits,
            },
            needed: format!("{bits} bits"),
        });
    }
    Ok(())
}

/// Whether `f` is irreducible over ℚ (degree ≥ 1 and no non-trivial factorisation).
///
/// # Errors
/// As [`factor`].
#[cfg(test)]
pub fn is_irreducible(f: &Poly) -> Result<bool> {
    if f.is_constant() {
        return Ok(false);
    }
    if !f.is_squarefree() {
        return Ok(false);
    }
    let l = Limits::current();
    check_limits(f, l.max_degree, l.max_coefficient_bits)?;
    let ints = f.primitive_ints().1;
    Ok(factor_squarefree_ints(&ints, &f.short_text(), None)?.len() == 1)
}

/// Exact division in ℤ\[x\]: `Some(q)` with `a = q b`, or `None`.
pub(crate) fn zx_div_exact(a: &[BigInt], b: &[BigInt]) -> Option<Zx> {
    let db = b.len().checked_sub(1)?;
    if a.len() < b.len() {
        return if a.is_empty() { Some(Vec::new()) } else { None };
    }
    let lb = &b[db];
    let mut r = a.to_vec();
    let mut q = vec![BigInt::zero(); a.len() - db];
    for i in (0..q.len()).rev() {
        let t = &r[i + db];
        if t.is_zero() {
            continue;
        }
        let (c, rem) = t.div_rem(lb);
        if !rem.is_zero() {
            return None;
        }
        for (j, bj) in b.iter().enumerate() {
            r[i + j] -= &c * bj;
        }
        q[i] = c;
    }
    if r.iter().all(Zero::is_zero) {
        Some(q)
    } else {
        None
    }
}

fn primitive(mut a: Zx) -> Zx {
    let mut g = BigInt::zero();
    for c in &a {
        g = g.gcd(c);
    }
    if a.last().is_some_and(Signed::is_negative) {
        g = -g;
    }
    if !g.is_zero() && !g.is_one() {
        for c in &mut a {
            *c = &*c / &g;
        }
    }
    a
}

/// The irreducible factors (primitive, positive leading coefficient) of a square-free primitive
/// integer polynomial of degree ≥ 1. `what` names the polynomial in errors. `degrees`, if
/// given, says which degrees a factor of `f` can have (known from elsewhere, as for norms in
/// [`sqrt_mod`](super::sqrt_mod)); recombination skips the others.
pub(crate) fn factor_squarefree_ints(
    f: &[BigInt],
    what: &str,
    degrees: Option<&dyn Fn(usize) -> bool>,
) -> Result<Vec<Zx>> {
    let mut f = f.to_vec();
    let mut out = Vec::new();
    if f.first().is_some_and(Zero::is_zero) {
        out.push(vec![BigInt::zero(), BigInt::one()]);
        f.remove(0);
    }
    let n = f.len().saturating_sub(1);
    match n {
        0 => return Ok(out),
        1 => {
            out.push(primitive(f));
            return Ok(out);
        }
        2 => {
            // Rational roots of a quadratic: the discriminant is a square.
            let (c, b, a) = (&f[0], &f[1], &f[2]);
            let disc: BigInt = b * b - 4 * a * c;
            if !disc.is_negative() {
                let r = disc.sqrt();
                if &r * &r == disc {
                    let two_a: BigInt = 2 * a;
                    out.push(primitive(vec![b - &r, two_a.clone()]));
                    out.push(primitive(vec![b + &r, two_a]));
                    return Ok(out);
                }
            }
            out.push(f);
            return Ok(out);
        }
        _ => {}
    }
    out.extend(zassenhaus(&f, what, degrees)?);
    Ok(out)
}

/// The modular data for one prime.
struct PrimeChoice {
    zp: Zp,
    ddf: Vec<(Fp, usize)>,
    count: usize,
}

/// Zassenhaus for a square-free primitive `f` of degree ≥ 3 with `f(0) ≠ 0`.
fn zassenhaus(
    f: &[BigInt],
    what: &str,
    degrees: Option<&dyn Fn(usize) -> bool>,
) -> Result<Vec<Zx>> {
    crate::budget::check("factoring a polynomial over ℚ");
    let n = f.len() - 1;
    let lc = &f[n];
    // Degrees a factor can have, from every prime tried (subset sums of modular degrees).
    let mut allowed: Vec<bool> = (0..=n)
        .map(|d| d == 0 || d == n || degrees.is_none_or(|ok| ok(d)))
        .collect();
    let mut best: Option<PrimeChoice> = None;
    let mut good = 0;
    for p in primes_from(3).take(MAX_PRIMES) {
        if (lc % p).is_zero() {
            continue;
        }
        let zp = Zp { p };
        let fp = to_fp(f, zp);
        if fp.len() != n + 1 || !zp.is_squarefree(&fp) {
            continue;
        }
        let ddf = zp.ddf(&zp.monic(&fp));
        let count: usize = ddf.iter().map(|(g, d)| (g.len() - 1) / d).sum();
        let mut sums = vec![false; n + 1];
        sums[0] = true;
        for (g, d) in &ddf {
            for _ in 0..(g.len() - 1) / d {
                for s in (*d..=n).rev() {
                    if sums[s - d] {
                        sums[s] = true;
                    }
                }
            }
        }
        for (a, s) in allowed.iter_mut().zip(&sums) {
            *a &= *s;
        }
        if best.as_ref().is_none_or(|b| count < b.count) {
            best = Some(PrimeChoice { zp, ddf, count });
        }
        good += 1;
        if count <= 2 || allowed[1..n].iter().all(|a| !a) || good >= GOOD_PRIMES {
            break;
        }
    }
    let Some(best) = best else {
        return Err(Error::Internal {
            what: format!("no prime keeps {what} square-free among the first {MAX_PRIMES}"),
        });
    };
    if best.count == 1 || allowed[1..n].iter().all(|a| !a) {
        return Ok(vec![f.to_vec()]);
    }
    let zp = best.zp;
    let mut rng = Rng::new(0x5eed ^ zp.p);
    let Some(mod_factors) = zp.factor_from_ddf(&best.ddf, &mut rng) else {
        return Err(Error::Internal {
            what: format!("equal-degree splitting of {what} modulo {} failed", zp.p),
        });
    };
    // Mignotte: a factor h of f has |hᵢ| ≤ 2ⁿ ‖f‖₂; the lifted candidates carry lc(f).
    let norm2: BigInt = f.iter().map(|c| c * c).sum::<BigInt>().sqrt() + 1u32;
    let bound_bits = norm2.bits() + lc.bits() + n as u64 + 2;
    let p = BigInt::from(zp.p);
    let mut m = p.clone();
    while m.bits() <= bound_bits {
        crate::budget::check("lifting modular factors");
        m = &m * &m;
    }
    let lifted = lift(f, &mod_factors, zp, &m);
    recombine(f, lifted, &m, &allowed, what)
}

fn to_fp(f: &[BigInt], zp: Zp) -> Fp {
    let p = BigInt::from(zp.p);
    let mut v: Fp = f
        .iter()
        .map(|c| u64::try_from(c.mod_floor(&p)).unwrap_or(0))
        .collect();
    while v.last() == Some(&0) {
        v.pop();
    }
    v
}

/// Recombination: subsets of the lifted factors by increasing size; a subset whose product
/// (times the leading coefficient, balanced mod M) divides `f` in ℤ\[x\] is a true factor.
fn recombine(
    f: &[BigInt],
    lifted: Vec<Zx>,
    m: &BigInt,
    allowed: &[bool],
    what: &str,
) -> Result<Vec<Zx>> {
    let mut f = f.to_vec();
    let mut remaining: Vec<Zx> = lifted;
    let mut out = Vec::new();
    let mut tested: u64 = 0;
    let mut s = 1;
    let half: BigInt = m >> 1u32;
    while 2 * s <= remaining.len() {
        crate::budget::check("recombining modular factors");
        let r = remaining.len();
        let lc = f.last().cloned().unwrap_or_else(BigInt::one);
        let lcf0 = &lc * &f[0];
        let lcf0_bits = lcf0.bits();
        // Every root of f has modulus < 2^b, so a true candidate's x^(deg−1) coefficient,
        // −lc·(sum of its roots), has fewer than bits(lc) + bits(deg f) + b bits.
        let b = root_bound_exponent(&f).max(0) as u64;
        let trace_bits = lc.bits() + (usize::BITS - f.len().leading_zeros()) as u64 + b;
        let mut idx: Vec<usize> = (0..s).collect();
        // prefix[j] = lc · ∏_{t < j} (constant term of factor idx[t]) mod M.
        let mut prefix: Vec<BigInt> = vec![lc.mod_floor(m); s + 1];
        let mut changed = 0;
        let mut found: Option<(Vec<usize>, Zx, Zx)> = None;
        loop {
            crate::budget::check("recombining modular factors");
            for j in changed..s {
                prefix[j + 1] = (&prefix[j] * &remaining[idx[j]][0]).mod_floor(m);
            }
            let deg: usize = idx.iter().map(|&i| remaining[i].len() - 1).sum();
            if allowed.get(deg).copied().unwrap_or(false) {
                tested += 1;
                if tested > MAX_SUBSETS {
                    return Err(Error::LimitExceeded {
                        value: format!("the factorisation of {what}"),
                        field: "ℚ[x]".into(),
                        limit: crate::error::Limit::RecombinationSubsets {
                            modular_factors: remaining.len(),
                            max: MAX_SUBSETS,
                        },
                        needed: format!("subsets of {} modular factors", remaining.len()),
                    });
                }
                // Constant-term test: the candidate's constant term divides lc·f(0).
                let mut c0 = prefix[s].clone();
                if c0 > half {
                    c0 -= m;
                }
                let passes = !c0.is_zero()
                    && c0.bits() <= lcf0_bits
                    && lcf0.is_multiple_of(&c0)
                    && trace_ok(&lc, &remaining, &idx, m, &half, trace_bits);
                if passes {
                    if let Some((g, q)) = try_subset(&f, &remaining, &idx, m) {
                        found = Some((idx.clone(), g, q));
                        break;
                    }
                }
            }
            match next_combination(&mut idx, r) {
                Some(i) => changed = i,
                None => break,
            }
        }
        match found {
            Some((idx, g, q)) => {
                out.push(g);
                f = q;
                for &i in idx.iter().rev() {
                    remaining.remove(i);
                }
            }
            None => s += 1,
        }
    }
    if f.len() > 1 {
        out.push(primitive(f));
    }
    Ok(out)
}

/// The trace test: the x^(deg−1) coefficient of `lc · ∏ uᵢ` (balanced mod M) is `lc` times the
/// sum of the uᵢ's; it must be small for a true factor.
fn trace_ok(lc: &BigInt, fs: &[Zx], idx: &[usize], m: &BigInt, half: &BigInt, bits: u64) -> bool {
    let mut t = BigInt::zero();
    for &i in idx {
        let u = &fs[i];
        t += &u[u.len() - 2];
    }
    let mut t = (t * lc).mod_floor(m);
    if &t > half {
        t -= m;
    }
    t.bits() <= bits
}

/// Tests the subset `idx` (which passed the constant-term test): `Some((g, f/g))` if its
/// product, times `lc(f)` and balanced mod M, gives a true factor `g`.
fn try_subset(f: &[BigInt], fs: &[Zx], idx: &[usize], m: &BigInt) -> Option<(Zx, Zx)> {
    crate::budget::check("recombining modular factors");
    let lc = f.last()?;
    let mut v: Zx = vec![lc.clone()];
    for &i in idx {
        v = symmetric(&zx_mul(&v, &fs[i]), m);
    }
    let g = primitive(symmetric(&v, m));
    let q = zx_div_exact(f, &g)?;
    Some((g, q))
}

/// The next `k`-subset of `0..n` in lexicographic order, and the first position that changed;
/// `None` after the last.
fn next_combination(idx: &mut [usize], n: usize) -> Option<usize> {
    let k = idx.len();
    let mut i = k;
    while i > 0 {
        i -= 1;
        if idx[i] < n - k + i {
            idx[i] += 1;
            for j in i + 1..k {
                idx[j] = idx[j - 1] + 1;
            }
            return Some(i);
        }
    }
    None
}

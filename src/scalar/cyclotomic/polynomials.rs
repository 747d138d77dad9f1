//! Integer polynomials, low to high degree: Φ_M, Ψ_M, the Dickson polynomials, and arithmetic modulo a monic polynomial.

use super::*;

/// Removes trailing zero coefficients.
pub fn trim(p: &mut IntPoly) {
    while p.last().is_some_and(Zero::is_zero) {
        p.pop();
    }
}

/// The polynomial from small integer coefficients, low to high (trimmed).
#[must_use]
pub fn int_poly(coefficients: &[i64]) -> IntPoly {
    let mut p: IntPoly = coefficients.iter().map(|&c| BigInt::from(c)).collect();
    trim(&mut p);
    p
}

/// `p · (x^d − 1)`.
fn mul_xd_minus_1(p: &[BigInt], d: usize) -> IntPoly {
    let mut out = vec![BigInt::zero(); p.len() + d];
    for (i, c) in p.iter().enumerate() {
        out[i + d] += c;
        out[i] -= c;
    }
    trim(&mut out);
    out
}

/// `p / (x^d − 1)`, for a `p` that the divisor divides exactly.
fn div_xd_minus_1(p: &[BigInt], d: usize) -> IntPoly {
    if p.len() <= d {
        return Vec::new();
    }
    let mut rem = p.to_vec();
    let mut q = vec![BigInt::zero(); p.len() - d];
    for i in (d..p.len()).rev() {
        let c = std::mem::take(&mut rem[i]);
        rem[i - d] += &c;
        q[i - d] = c;
    }
    debug_assert!(rem.iter().all(Zero::is_zero), "x^d − 1 divides exactly");
    trim(&mut q);
    q
}

/// The cyclotomic polynomial Φ_M (monic, degree φ(M)), the minimal polynomial of e^{2πi/M},
/// from Φ_M = ∏_{d | M} (x^d − 1)^{μ(M/d)} (Φ_0 is empty). Its degree is φ(M): check
/// [`totient`] before calling it with a large `M`.
#[must_use]
pub fn cyclotomic_poly(m: u64) -> IntPoly {
    if m == 0 {
        return Vec::new();
    }
    // Φ_M(x) = Φ_rad(M)(x^{M / rad(M)}): build Φ_rad, then spread it
    let rad: u64 = factorize(m).iter().map(|&(p, _)| p).product();
    let ds = divisors(rad);
    let mut p = int_poly(&[1]);
    for &d in &ds {
        if mobius(rad / d) == 1 {
            p = mul_xd_minus_1(&p, d as usize);
        }
    }
    for &d in &ds {
        if mobius(rad / d) == -1 {
            p = div_xd_minus_1(&p, d as usize);
        }
    }
    // Φ_1 = x − 1 comes out as −(1 − x)·… only for rad = 1: the product formula gives x − 1
    let spread = (m / rad) as usize;
    if spread == 1 {
        return p;
    }
    let mut out = vec![BigInt::zero(); (p.len() - 1) * spread + 1];
    for (i, c) in p.into_iter().enumerate() {
        out[i * spread] = c;
    }
    out
}

/// The Dickson polynomial D_k (with parameter 1), D_k(x + 1/x) = x^k + x^{−k}, so
/// D_k(2cos t) = 2cos(kt): D_0 = 2, D_1 = x, D_{k+1} = x·D_k − D_{k−1}. Monic of degree `k` for
/// k ≥ 1 (its size grows like k², so keep k moderate).
#[must_use]
#[cfg(test)]
pub fn dickson(k: usize) -> IntPoly {
    let mut prev = int_poly(&[2]);
    if k == 0 {
        return prev;
    }
    let mut cur = int_poly(&[0, 1]);
    for _ in 1..k {
        dickson_step(&mut prev, &mut cur);
    }
    cur
}

/// One step of the Dickson recurrence D_{k+1} = x·D_k − D_{k−1}: `(prev, cur)` = (D_{k−1}, D_k)
/// becomes (D_k, D_{k+1}).
fn dickson_step(prev: &mut IntPoly, cur: &mut IntPoly) {
    let mut next = vec![BigInt::zero(); cur.len() + 1];
    for (i, c) in cur.iter().enumerate() {
        next[i + 1] += c;
    }
    for (i, c) in prev.iter().enumerate() {
        next[i] -= c;
    }
    trim(&mut next);
    *prev = std::mem::replace(cur, next);
}

/// The minimal polynomial Ψ_M of θ_M = 2cos(2π/M) over ℚ: monic with integer coefficients, of
/// degree φ(M)/2 (M ≥ 3); Ψ_1 = x − 2 and Ψ_2 = x + 2. Ψ_7 = x³ + x² − 2x − 1.
///
/// From the palindromic Φ_M of degree 2n: x^{−n}Φ_M(x) = c_n + Σ_{k≥1} c_{n+k}(x^k + x^{−k}),
/// and x^k + x^{−k} = D_k(x + 1/x), so Ψ_M = c_n + Σ_{k=1}^{n} c_{n+k}·D_k.
#[must_use]
pub fn psi(m: u64) -> IntPoly {
    match m {
        0 => return Vec::new(),
        1 => return int_poly(&[-2, 1]),
        2 => return int_poly(&[2, 1]),
        _ => {}
    }
    let phi = cyclotomic_poly(m);
    let n = (phi.len() - 1) / 2;
    let mut out = vec![phi[n].clone()];
    out.resize(n + 1, BigInt::zero());
    let mut prev = int_poly(&[2]);
    let mut cur = int_poly(&[0, 1]);
    for k in 1..=n {
        for (i, c) in cur.iter().enumerate() {
            out[i] += c * &phi[n + k];
        }
        dickson_step(&mut prev, &mut cur);
    }
    trim(&mut out);
    out
}

/// `p mod f` for a monic `f` of degree ≥ 1 (the remainder has degree below deg f).
#[must_use]
pub fn reduce_mod(p: &[BigInt], f: &[BigInt]) -> IntPoly {
    let mut r = p.to_vec();
    trim(&mut r);
    let d = f.len().saturating_sub(1);
    if d == 0 {
        return Vec::new();
    }
    debug_assert!(f[d].is_one(), "the modulus is monic");
    while r.len() > d {
        let top = r.len() - 1;
        let c = std::mem::take(&mut r[top]);
        if !c.is_zero() {
            for (i, fi) in f[..d].iter().enumerate() {
                r[top - d + i] -= &c * fi;
            }
        }
        r.pop();
        trim(&mut r);
    }
    r
}

/// `p + q`.
#[must_use]
pub fn add(p: &[BigInt], q: &[BigInt]) -> IntPoly {
    let (long, short) = if p.len() >= q.len() { (p, q) } else { (q, p) };
    let mut out = long.to_vec();
    for (o, c) in out.iter_mut().zip(short) {
        *o += c;
    }
    trim(&mut out);
    out
}

/// `c · p`.
#[must_use]
pub fn scale(p: &[BigInt], c: &BigInt) -> IntPoly {
    let mut out: IntPoly = p.iter().map(|x| x * c).collect();
    trim(&mut out);
    out
}

/// `p · q` (no reduction).
#[must_use]
pub fn mul(p: &[BigInt], q: &[BigInt]) -> IntPoly {
    crate::scalar::poly::zx_mul(p, q)
}

/// `p · q mod f` for a monic `f`.
#[must_use]
pub fn mul_mod(p: &[BigInt], q: &[BigInt], f: &[BigInt]) -> IntPoly {
    reduce_mod(&mul(p, q), f)
}

/// `p(x)` evaluated at the `f64` point `x` (Horner), for numerical checks.
#[must_use]
#[cfg(test)]
pub fn eval_f64(p: &[BigInt], x: f64) -> f64 {
    use num_traits::ToPrimitive;
    p.iter()
        .rev()
        .fold(0.0, |acc, c| acc * x + c.to_f64().unwrap_or(f64::NAN))
}

/// `p(q(x))` for integer polynomials (Horner over `q`), optionally reduced mod a monic `f`
/// after each step.
#[must_use]
#[cfg(test)]
pub fn compose_mod(p: &[BigInt], q: &[BigInt], f: Option<&[BigInt]>) -> IntPoly {
    let mut acc: IntPoly = Vec::new();
    for c in p.iter().rev() {
        acc = mul(&acc, q);
        acc = add(&acc, std::slice::from_ref(c));
        if let Some(f) = f {
            acc = reduce_mod(&acc, f);
        }
    }
    acc
}

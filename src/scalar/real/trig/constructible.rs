//! The units e^{2πia/M} of constructible M, by radicals: half angles from i, Gauss periods for the Fermat primes, and their products over the coprime parts of M.

use super::*;

/// A point on the unit circle, cos x + i sin x, with exact coordinates.
#[derive(Clone, Debug)]
pub(crate) struct Unit<T> {
    pub(crate) cos: T,
    pub(crate) sin: T,
}

impl<T: Ring> Unit<T> {
    /// The angle 0.
    pub(crate) fn one() -> Self {
        Unit {
            cos: T::one(),
            sin: T::zero(),
        }
    }

    /// The sum of the angles: (c₁c₂ − s₁s₂) + i(c₁s₂ + s₁c₂).
    pub(crate) fn mul(&self, other: &Unit<T>) -> Unit<T> {
        Unit {
            cos: self.cos.mul_ref(&other.cos) - self.sin.mul_ref(&other.sin),
            sin: self.cos.mul_ref(&other.sin) + self.sin.mul_ref(&other.cos),
        }
    }

    /// `k` times the angle (binary powering).
    pub(crate) fn pow(&self, mut k: u128) -> Unit<T> {
        let mut result = Unit::one();
        let mut base = self.clone();
        while k > 0 {
            if k & 1 == 1 {
                result = result.mul(&base);
            }
            k >>= 1;
            if k > 0 {
                base = base.mul(&base);
            }
        }
        result
    }
}

/// e^{2πi/2^e} by half angles from e^{iπ/2} = i.
pub(crate) fn two_power_unit<T: Sqrt>(e: u32) -> Result<Unit<T>> {
    match e {
        0 => return Ok(Unit::one()),
        1 => {
            return Ok(Unit {
                cos: T::from_i64(-1),
                sin: T::zero(),
            });
        }
        _ => {}
    }
    let mut w = Unit {
        cos: T::zero(),
        sin: T::one(),
    };
    for _ in 2..e {
        // cos(x/2) = √((1 + cos x)/2) > 0, sin(x/2) = sin x / (2cos(x/2)), for 0 < x ≤ π/2
        let cos = (T::one() + &w.cos).half().try_sqrt()?;
        let sin = w.sin.half().try_div(&cos)?;
        w = Unit { cos, sin };
    }
    Ok(w)
}

/// θ_F = 2cos(2π/F) for a Fermat prime F (3, 5, 17, 257, 65537), by Gauss periods.
///
/// The multiplicative group mod F is cyclic of order 2^n with generator g = 3. The periods of
/// level j are η_{j,i} = Σ_{t ≡ i (mod 2^j)} ζ^{g^t} (i < 2^j); η_{0,0} = −1, and each pair
/// η_{j,i}, η_{j,i+2^{j−1}} are the roots of X² − η_{j−1,i}X + P with P = η_{j,i}·η_{j,i+2^{j−1}},
/// computed in ℤ\[ζ_F\] and rewritten in the periods of level j − 1 (it is invariant under their
/// group). The larger root takes +√. Level n − 1 holds η = ζ^a + ζ^{−a}, and θ_F = η_{n−1,0}.
pub(crate) fn fermat_theta<T: Sqrt>(f: u64) -> Result<T> {
    if !FERMAT_PRIMES.contains(&f) {
        return Err(Error::Internal {
            what: format!("{f} is not a Fermat prime"),
        });
    }
    if f == 3 {
        return Ok(T::from_i64(-1));
    }
    let order = f as usize;
    let n = (f - 1).trailing_zeros(); // f − 1 = 2^n
    let mut powers = Vec::with_capacity(order - 1); // g^t mod f
    let mut x = 1u64;
    for _ in 0..f - 1 {
        powers.push(x);
        x = x * 3 % f;
    }
    let period = |level: u32, i: usize| {
        let mut p = CyclicInt::zero(order);
        let step = 1usize << level;
        for &e in powers.iter().skip(i).step_by(step) {
            p.add_term(e as i64, &BigInt::from(1));
        }
        p
    };
    let numeric = |level: u32, i: usize| -> f64 {
        let step = 1usize << level;
        powers
            .iter()
            .skip(i)
            .step_by(step)
            .map(|&e| (std::f64::consts::TAU * e as f64 / f as f64).cos())
            .sum()
    };
    let mut values: Vec<T> = vec![T::from_i64(-1)];
    for level in 1..n {
        let half = 1usize << (level - 1);
        let last = level == n - 1;
        let mut next: Vec<Option<T>> = (0..2 * half).map(|_| None).collect();
        for i in 0..if last { 1 } else { half } {
            let prod = period(level, i).mul(&period(level, i + half));
            let c0 = prod.coefficient(0).clone();
            let mut product = T::zero();
            for (k, value) in values.iter().enumerate() {
                let a = prod.coefficient(powers[k] as i64) - &c0;
                if !a.is_zero() {
                    product = product + &(T::from_rational(&Rational::from_integer(a)) * value);
                }
            }
            let sum = &values[i];
            let disc = sum.mul_ref(sum) - &(product * &T::from_i64(4));
            let root = disc.try_sqrt()?;
            let big = (sum.clone() + &root).half();
            let small = (sum.clone() - &root).half();
            if numeric(level, i) > numeric(level, i + half) {
                next[i] = Some(big);
                next[i + half] = Some(small);
            } else {
                next[i] = Some(small);
                next[i + half] = Some(big);
            }
        }
        if last {
            return next[0].take().ok_or_else(|| Error::Internal {
                what: "a Gauss period was not computed".into(),
            });
        }
        values = next
            .into_iter()
            .map(|v| v.unwrap_or_else(T::zero))
            .collect();
    }
    // n = 1 only for f = 3, handled above; n = 2 (f = 5) returns at level 1
    Err(Error::Internal {
        what: format!("no Gauss period level for {f}"),
    })
}

/// e^{2πi/F} for a Fermat prime F: cos = θ_F/2, sin = √(1 − cos²) > 0 (the [`Real`] path
/// uses the cached `fermat_unit_cached`).
#[cfg(test)]
pub(crate) fn fermat_unit<T: Sqrt>(f: u64) -> Result<Unit<T>> {
    let cos = fermat_theta::<T>(f)?.half();
    let sin = (T::one() - &cos.mul_ref(&cos)).try_sqrt()?;
    Ok(Unit { cos, sin })
}

/// e^{2πia/M} for a constructible M, from the coprime parts of M (2^e and Fermat primes):
/// a/M ≡ Σ b_j/m_j (mod 1) with b_j = a·(M/m_j)^{−1} mod m_j.
#[cfg(test)]
pub(crate) fn constructible_unit<T: Sqrt>(a: u128, m: u128) -> Result<Unit<T>> {
    constructible_unit_with(a, m, &fermat_unit::<T>)
}

/// [`constructible_unit`] with the units e^{2πi/F} of the Fermat primes from `fermat`.
pub(crate) fn constructible_unit_with<T: Sqrt>(
    a: u128,
    m: u128,
    fermat_base: &dyn Fn(u64) -> Result<Unit<T>>,
) -> Result<Unit<T>> {
    let mut parts: Vec<(u128, Option<u64>)> = Vec::new(); // (m_j, Fermat prime or None for 2^e)
    let e = m.trailing_zeros();
    if e > 0 {
        parts.push((1u128 << e, None));
    }
    let mut odd = m >> e;
    for f in FERMAT_PRIMES {
        if odd % f as u128 == 0 {
            parts.push((f as u128, Some(f)));
            odd /= f as u128;
        }
    }
    if odd != 1 {
        return Err(Error::Internal {
            what: format!("{m} is not constructible"),
        });
    }
    let mut result = Unit::one();
    for (mj, fermat) in parts {
        let rest = m / mj;
        // b_j = a·rest^{−1} mod m_j
        let inv = mod_inverse(rest % mj, mj).ok_or_else(|| Error::Internal {
            what: format!("{rest} has no inverse mod {mj}"),
        })?;
        let b = mul_mod_u128(a % mj, inv, mj);
        if b == 0 {
            continue;
        }
        let base = match fermat {
            Some(f) => fermat_base(f)?,
            None => two_power_unit::<T>(mj.trailing_zeros())?,
        };
        result = result.mul(&base.pow(b));
    }
    Ok(result)
}

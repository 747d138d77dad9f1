//! Products of integer polynomials with large coefficients by Kronecker substitution: both
//! polynomials evaluated at 2^W (W bits per coefficient, enough for every coefficient of the
//! product), one product of two big integers (num-bigint's Karatsuba and Toom-3 instead of n²
//! schoolbook products of coefficients), and the coefficients read back from the slots.
//!
//! For the images in a compositum of degree 90 with coefficients of 3000 bits this is about
//! ten times faster than the coefficient-wise product.

use num_bigint::{BigInt, BigUint, Sign};
use num_traits::Zero;

/// Below this many 32-bit digits per coefficient (of the larger operand) the schoolbook
/// product is used.
const MIN_DIGITS: usize = 8;

/// `a · b` for integer polynomials (lowest degree first); the result has
/// `a.len() + b.len() − 1` entries (no trimming), empty when either is.
pub(crate) fn mul(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let bits = |p: &[BigInt]| p.iter().map(BigInt::bits).max().unwrap_or(0);
    let (ba, bb) = (bits(a), bits(b));
    let len = a.len() + b.len() - 1;
    if ba.max(bb) < 32 * MIN_DIGITS as u64 || a.len().min(b.len()) < 4 {
        let mut c = crate::scalar::poly::zx_mul(a, b);
        c.resize(len, BigInt::zero());
        return c;
    }
    // |c_k| ≤ min(len a, len b)·2^(ba + bb) < 2^(W − 1)
    let terms = a.len().min(b.len()) as u64;
    let w_bits = ba + bb + (64 - terms.leading_zeros()) as u64 + 2;
    let k = usize::try_from(w_bits.div_ceil(32)).unwrap_or(usize::MAX);
    let product = pack(a, k) * pack(b, k);
    unpack(&product, k, len)
}

/// Σ a_i·2^(32·k·i) as a signed integer (each |a_i| below 2^(32k − 1)).
fn pack(a: &[BigInt], k: usize) -> BigInt {
    let mut pos = vec![0u32; a.len() * k];
    let mut neg = vec![0u32; a.len() * k];
    for (i, c) in a.iter().enumerate() {
        let (sign, digits) = c.to_u32_digits();
        let buf = if sign == Sign::Minus {
            &mut neg
        } else {
            &mut pos
        };
        buf[i * k..i * k + digits.len()].copy_from_slice(&digits);
    }
    BigInt::from(BigUint::new(pos)) - BigInt::from(BigUint::new(neg))
}

/// The coefficients c_0 … c_{len−1} of `p = Σ c_i·2^(32·k·i)`, each |c_i| < 2^(32k − 1): the
/// offset 2^(32k − 1) added to every slot makes them all non-negative, so the slots of
/// `p + offset` are the c_i + 2^(32k − 1).
fn unpack(p: &BigInt, k: usize, len: usize) -> Vec<BigInt> {
    let mut offset = vec![0u32; len * k];
    for i in 0..len {
        offset[i * k + k - 1] = 1 << 31;
    }
    let shifted = p + BigInt::from(BigUint::new(offset));
    let (_, digits) = shifted.to_u32_digits();
    let half = BigInt::from(BigUint::new({
        let mut v = vec![0u32; k];
        v[k - 1] = 1 << 31;
        v
    }));
    (0..len)
        .map(|i| {
            let lo = (i * k).min(digits.len());
            let hi = ((i + 1) * k).min(digits.len());
            BigInt::from(BigUint::from_slice(&digits[lo..hi])) - &half
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_agree_with_the_schoolbook_product() {
        let big = |seed: u64, bits: u32| {
            let mut x = BigInt::from(seed | 1);
            for i in 0..bits / 60 {
                x = (x << 60u32)
                    + BigInt::from(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ i as u64);
            }
            if seed % 3 == 0 { -x } else { x }
        };
        for (n, m, bits) in [(5, 7, 400), (30, 30, 3000), (1, 12, 900), (17, 4, 2000)] {
            let a: Vec<BigInt> = (0..n).map(|i| big(i * 7 + 1, bits)).collect();
            let mut b: Vec<BigInt> = (0..m).map(|i| big(i * 13 + 2, bits / 2)).collect();
            b[1] = BigInt::zero();
            let mut want = crate::scalar::poly::zx_mul(&a, &b);
            want.resize(a.len() + b.len() - 1, BigInt::zero());
            assert_eq!(mul(&a, &b), want, "{n}×{m} at {bits} bits");
        }
    }
}

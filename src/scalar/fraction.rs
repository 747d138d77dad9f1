//! Lazy common denominators, shared by [`Quadratic`](super::Quadratic) and
//! [`Real`](super::Real): a value is integer numerators over one positive denominator, and
//! groups of values (the coefficients of a quaternion) are brought to one shared, reduced
//! denominator with a single gcd chain.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};

/// A value stored as integer numerators over one positive denominator.
pub(crate) trait CommonDenominator {
    /// The denominator (positive).
    fn den(&self) -> &BigInt;
    /// The numerators.
    fn numerators(&self) -> impl Iterator<Item = &BigInt>;
    /// Multiplies every numerator and the denominator by `f` (the value is unchanged).
    fn rescale(&mut self, f: &BigInt);
    /// Divides every numerator and the denominator by `g`, which divides them all exactly.
    fn divide(&mut self, g: &BigInt);
    /// As [`Self::divide`] for a machine word.
    fn divide_word(&mut self, g: u64);
    /// Replaces the denominator of a value whose numerators are all zero.
    fn set_zero_den(&mut self, den: &BigInt);
}

/// Whether every numerator is zero.
fn is_zero_value<T: CommonDenominator>(v: &T) -> bool {
    v.numerators().all(Zero::is_zero)
}

/// Brings the values to one shared denominator and cancels common factors.
///
/// While the denominator fits in a machine word the result is in lowest terms (a gcd in
/// machine words). Beyond that, a full gcd of big integers would dominate the cost of a chain
/// of products, so only common factors made of primes below 100 are cancelled, using only
/// remainders by machine words (no allocation).
pub(crate) fn normalize_group<T: CommonDenominator>(values: &mut [T]) {
    let Some(common) = share_denominator(values) else {
        return;
    };
    match u64::try_from(&common) {
        Ok(1) => {}
        Ok(small) => cancel_word_gcd(values, small),
        Err(_) => cancel_small_primes(values),
    }
}

/// Brings the values to lowest terms over one shared denominator.
pub(crate) fn reduce_group<T: CommonDenominator>(values: &mut [T]) {
    if let Some(common) = share_denominator(values) {
        cancel_gcd(values, common);
    }
}

/// Rewrites the values over their least common denominator and returns it (`None` for an empty
/// slice).
/// Zero values take the common denominator as it is.
pub(crate) fn share_denominator<T: CommonDenominator>(values: &mut [T]) -> Option<BigInt> {
    let first = values.first()?;
    let mut common: Option<BigInt> = None;
    for v in values.iter() {
        if is_zero_value(v) {
            continue;
        }
        match &mut common {
            None => common = Some(v.den().clone()),
            Some(c) if c != v.den() => *c = c.lcm(v.den()),
            Some(_) => {}
        }
    }
    let common = common.unwrap_or_else(|| first.den().clone());
    for v in values.iter_mut() {
        if *v.den() != common {
            if is_zero_value(v) {
                v.set_zero_den(&common);
            } else {
                let f = &common / v.den();
                v.rescale(&f);
            }
        }
    }
    Some(common)
}

/// Divides values that share the denominator `common` by the gcd of it and every numerator:
/// lowest terms.
pub(crate) fn cancel_gcd<T: CommonDenominator>(values: &mut [T], common: BigInt) {
    if common.is_one() {
        return;
    }
    let mut nums: Vec<&BigInt> = values
        .iter()
        .flat_map(|v| v.numerators())
        .filter(|n| !n.is_zero())
        .collect();
    // smallest numerators first: the gcd shrinks fastest and usually reaches 1 at once
    nums.sort_by_key(|n| n.bits());
    let mut g = common;
    for n in nums {
        g = g.gcd(n);
        if g.is_one() {
            return;
        }
    }
    for v in values.iter_mut() {
        v.divide(&g);
    }
}

/// Like [`cancel_gcd`] for a denominator that fits in a machine word: every numerator is
/// reduced modulo the running gcd first, so no big-integer gcd is needed.
pub(crate) fn cancel_word_gcd<T: CommonDenominator>(values: &mut [T], common: u64) {
    let mut g = common;
    for v in values.iter() {
        for n in v.numerators() {
            if g == 1 {
                return;
            }
            if !n.is_zero() {
                g = gcd_u64(g, rem_u64(n, g));
            }
        }
    }
    if g == 1 {
        return;
    }
    for v in values.iter_mut() {
        v.divide_word(g);
    }
}

/// The products of the primes below 100, in four numbers below 2³² (so that a remainder by one
/// takes machine-word divisions only, see [`rem_u64`]).
pub(crate) const SMALL_PRIME_PRODUCTS: [u64; 4] = [
    2 * 3 * 5 * 7 * 11 * 13 * 17 * 19 * 23,
    29 * 31 * 37 * 41 * 43 * 47,
    53 * 59 * 61 * 67 * 71,
    73 * 79 * 83 * 89 * 97,
];

/// Cancels every common factor of the shared denominator and all numerators that is made of
/// primes below 100, using only remainders by machine words.
pub(crate) fn cancel_small_primes<T: CommonDenominator>(values: &mut [T]) {
    let Some(first) = values.first() else {
        return;
    };
    let mut den = first.den().clone();
    for modulus in SMALL_PRIME_PRODUCTS {
        loop {
            // the primes of `modulus` that divide the denominator …
            let mut g = gcd_u64(modulus, rem_u64(&den, modulus));
            // … and every numerator
            for v in values.iter() {
                for n in v.numerators() {
                    if g == 1 {
                        break;
                    }
                    if !n.is_zero() {
                        g = gcd_u64(g, rem_u64(n, g));
                    }
                }
            }
            if g == 1 {
                break;
            }
            for v in values.iter_mut() {
                v.divide_word(g);
            }
            den /= g;
        }
    }
}

/// `|n| mod m` for a machine-word modulus, digit by digit from the top (no allocation). A
/// modulus below 2³² (every one [`cancel_small_primes`] uses) takes no division at all
/// ([`HalfWordModulus`]); a larger one 128-bit remainders.
pub(crate) fn rem_u64(n: &BigInt, m: u64) -> u64 {
    if let Some(hm) = HalfWordModulus::new(m) {
        return hm.rem_digits(n.magnitude().iter_u64_digits());
    }
    let m = u128::from(m);
    n.magnitude()
        .iter_u64_digits()
        .rev()
        .fold(0u128, |r, digit| ((r << 64) | u128::from(digit)) % m) as u64
}

/// A modulus `0 < m < 2³²` with its reciprocal `⌊(2⁶⁴ − 1)/m⌋`: remainders of 64-bit numbers by
/// two multiplications and a correction (Barrett), instead of a division, which costs ten times
/// more on common processors.
#[derive(Clone, Copy)]
pub(crate) struct HalfWordModulus {
    m: u64,
    reciprocal: u64,
}

impl HalfWordModulus {
    /// `None` for 0 and for moduli of 2³² and above.
    pub(crate) fn new(m: u64) -> Option<Self> {
        (m != 0 && m <= u64::from(u32::MAX)).then(|| HalfWordModulus {
            m,
            reciprocal: u64::MAX / m,
        })
    }

    /// `x mod m`.
    #[inline]
    pub(crate) fn rem(self, x: u64) -> u64 {
        // q ≤ ⌊x/m⌋ and ⌊x/m⌋ − q ≤ 2, so r < 3m
        let q = ((u128::from(x) * u128::from(self.reciprocal)) >> 64) as u64;
        let mut r = x - q * self.m;
        while r >= self.m {
            r -= self.m;
        }
        r
    }

    /// The remainder of the number whose 64-bit digits (least significant first) are `digits`.
    #[inline]
    pub(crate) fn rem_digits(self, digits: impl DoubleEndedIterator<Item = u64>) -> u64 {
        digits.rev().fold(0u64, |r, digit| {
            // r < m < 2³², so each step's number fits in 64 bits
            let r = self.rem((r << 32) | (digit >> 32));
            self.rem((r << 32) | (digit & 0xffff_ffff))
        })
    }
}

/// `*n /= g` for a `g` that divides `n` exactly: in place, without allocating, when `g` fits
/// in 32 bits (num-bigint's division by a `u64` makes a big integer of it first).
pub(crate) fn divide_exact_word(n: &mut BigInt, g: u64) {
    match u32::try_from(g) {
        Ok(g) => *n /= g,
        Err(_) => *n /= g,
    }
}

/// `n/d` in lowest terms with a positive denominator, the value `Ratio::new` makes (`d ≠ 0`,
/// as there). When both fit in a machine word they are reduced by a gcd of words: num-bigint's
/// binary gcd costs thousands of instructions even on one-limb numbers, and printing a value
/// makes one such fraction per coefficient.
pub(crate) fn ratio(n: BigInt, d: BigInt) -> super::Rational {
    use num_traits::ToPrimitive;
    if let (Some(a), Some(b)) = (n.to_i64(), d.to_i64()) {
        if b != 0 {
            let g = gcd_u64(a.unsigned_abs(), b.unsigned_abs());
            // g ≥ 1 divides both; the sign goes to the numerator
            let (a, b) = (i128::from(a) / i128::from(g), i128::from(b) / i128::from(g));
            let (a, b) = if b < 0 { (-a, -b) } else { (a, b) };
            return super::Rational::new_raw(a.into(), b.into());
        }
    }
    super::Rational::new(n, d)
}

/// The gcd of two machine words.
pub(crate) fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_of_words_is_the_reduced_fraction() {
        for (n, d) in [
            (2i64, 3i64),
            (6, -4),
            (-6, -4),
            (0, -5),
            (7, 1),
            (i64::MIN, -1),
            (i64::MIN, 2),
            (i64::MAX, i64::MIN),
        ] {
            let want = super::super::Rational::new(n.into(), d.into());
            let got = ratio(n.into(), d.into());
            assert_eq!(
                (got.numer(), got.denom()),
                (want.numer(), want.denom()),
                "{n}/{d}"
            );
        }
        // past a machine word, Ratio::new
        let big = BigInt::from(10).pow(30);
        let got = ratio(big.clone() * 6, BigInt::from(-4));
        assert_eq!(got, super::super::Rational::new(big * -3, BigInt::from(2)));
    }

    #[test]
    fn remainders_by_words_agree_with_big_integer_remainders() {
        let n: BigInt = (BigInt::from(3) << 1400) - BigInt::from(987_654_321_987_654_321_u64);
        for m in [
            1u64,
            2,
            3,
            97,
            SMALL_PRIME_PRODUCTS[0],
            SMALL_PRIME_PRODUCTS[3],
            u64::from(u32::MAX),
            u64::from(u32::MAX) + 2,
            u64::MAX,
        ] {
            let want = u64::try_from(&n % BigInt::from(m)).unwrap();
            assert_eq!(rem_u64(&n, m), want, "m = {m}");
            assert_eq!(rem_u64(&-n.clone(), m), want, "m = {m}, negative");
        }
        let hm = HalfWordModulus::new(u64::from(u32::MAX)).unwrap();
        for x in [0, 1, u64::MAX, u64::MAX - 1, 1 << 63] {
            assert_eq!(hm.rem(x), x % u64::from(u32::MAX));
        }
        assert!(HalfWordModulus::new(0).is_none());
        assert!(HalfWordModulus::new(1 << 32).is_none());
    }

    #[test]
    fn exact_division_by_words() {
        let n: BigInt = BigInt::from(-7) * ((BigInt::from(1) << 300) + 5);
        for g in [7u64, (1 << 40) * 7] {
            let mut m = &n * BigInt::from(g) / 7;
            divide_exact_word(&mut m, g);
            assert_eq!(m * 7, n.clone(), "g = {g}");
        }
    }
}

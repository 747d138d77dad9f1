//! Sums of signed products of big integers, accumulated in place.
//!
//! A quaternion product's coefficient is a sum of four signed products (eight for the dual part
//! of a dual-quaternion product). Computed with num-bigint's operators, every product and every
//! partial sum is a new heap allocation; in a long chain one side is small (a motion) and the
//! other large (the composite), so the allocations cost more than the arithmetic. An
//! [`Accumulator`] instead adds each product straight into one buffer of 64-bit limbs, in two's
//! complement modulo `2^(64·width)` (addition, subtraction and scaling are ring operations there,
//! so the order and the signs of intermediate results do not matter), and the sum becomes a
//! `BigInt` once, at the end. The width is chosen from the operands' sizes so that the true sum
//! always fits; the result is then exact. The buffers are one per thread and reused, so a sum
//! allocates only its result.

use super::fraction;
use num_bigint::{BigInt, BigUint, Sign};
use num_traits::One;
use std::cell::RefCell;

/// A signed integer being summed, in two's complement over the limbs of a borrowed buffer.
pub(crate) struct Accumulator<'s> {
    limbs: &'s mut [u64],
}

/// The number of 64-bit limbs that hold, with a sign bit, any sum of `terms` products of
/// integers of at most `bits_x` and `bits_y` bits, scaled by at most `scale_bits` bits.
pub(crate) fn width_for(bits_x: u64, bits_y: u64, terms: usize, scale_bits: u64) -> usize {
    let log_terms = u64::from(usize::BITS - terms.leading_zeros());
    let bits = bits_x + bits_y + log_terms + scale_bits + 1;
    usize::try_from(bits.div_ceil(64))
        .unwrap_or(usize::MAX)
        .max(1)
}

impl<'s> Accumulator<'s> {
    /// Zero, over the limbs of `buffer` (which it clears).
    pub(crate) fn over(buffer: &'s mut [u64]) -> Self {
        buffer.fill(0);
        Accumulator { limbs: buffer }
    }

    /// `self += x·y`, or `self −= x·y` when `subtract`.
    #[inline]
    pub(crate) fn add_product(&mut self, x: &BigInt, y: &BigInt, subtract: bool) {
        let negative = match (x.sign(), y.sign()) {
            (Sign::NoSign, _) | (_, Sign::NoSign) => return,
            (sx, sy) => (sx == sy) == subtract,
        };
        let (xm, ym) = (x.magnitude(), y.magnitude());
        // the shorter operand drives the outer loop
        let (long, short) = if xm.bits() >= ym.bits() {
            (xm, ym)
        } else {
            (ym, xm)
        };
        for (offset, d) in short.iter_u64_digits().enumerate() {
            self.mac_digit(long, d, offset, negative);
        }
    }

    /// `self ±= m·x·y` when one of `x`, `y` is a single limb whose product with `m` fits in
    /// one (the usual case: a motion's small numbers); `false`, and nothing done, otherwise.
    pub(crate) fn add_product_times(
        &mut self,
        x: &BigInt,
        y: &BigInt,
        m: u64,
        subtract: bool,
    ) -> bool {
        let negative = match (x.sign(), y.sign()) {
            (Sign::NoSign, _) | (_, Sign::NoSign) => return true,
            (sx, sy) => (sx == sy) == subtract,
        };
        let (xm, ym) = (x.magnitude(), y.magnitude());
        let (long, short) = if xm.bits() >= ym.bits() {
            (xm, ym)
        } else {
            (ym, xm)
        };
        let mut digits = short.iter_u64_digits();
        match (digits.next(), digits.next()) {
            (Some(s), None) => match s.checked_mul(m) {
                Some(sm) => {
                    self.mac_digit(long, sm, 0, negative);
                    true
                }
                None => false,
            },
            _ => false,
        }
    }

    /// `self ±= long·d·2^(64·offset)` for one limb `d`.
    #[inline]
    fn mac_digit(&mut self, long: &BigUint, d: u64, offset: usize, negative: bool) {
        if d == 0 {
            return;
        }
        // the width holds the whole sum, so the buffer from `offset` is at least as long as
        // `long`: the zip below stops with `long`, and `rest` goes on where it stopped
        let mut rest = self.limbs[offset..].iter_mut();
        let d = u128::from(d);
        let mut carry: u128 = 0;
        if negative {
            // subtract the product limb by limb: borrow is 0 or 1, carry the product's high part
            let mut borrow = false;
            for (x, a) in long.iter_u64_digits().zip(&mut rest) {
                let p = u128::from(x) * d + carry;
                carry = p >> 64;
                let (r, b1) = a.overflowing_sub(p as u64);
                let (r, b2) = r.overflowing_sub(u64::from(borrow));
                *a = r;
                borrow = b1 | b2;
            }
            let mut owed = carry + u128::from(borrow);
            for a in rest {
                if owed == 0 {
                    break;
                }
                let (r, b) = a.overflowing_sub(owed as u64);
                *a = r;
                owed = (owed >> 64) + u128::from(b);
            }
        } else {
            for (x, a) in long.iter_u64_digits().zip(&mut rest) {
                let s = u128::from(x) * d + u128::from(*a) + carry;
                *a = s as u64;
                carry = s >> 64;
            }
            for a in rest {
                if carry == 0 {
                    break;
                }
                let s = u128::from(*a) + carry;
                *a = s as u64;
                carry = s >> 64;
            }
        }
    }

    /// `self += other·m` for a machine integer `m ≥ 0`, modulo the width (the same for both).
    pub(crate) fn add_scaled(&mut self, other: &Accumulator<'_>, m: u64) {
        let m = u128::from(m);
        let mut carry: u128 = 0;
        for (a, &b) in self.limbs.iter_mut().zip(other.limbs.iter()) {
            let s = u128::from(b) * m + u128::from(*a) + carry;
            *a = s as u64;
            carry = s >> 64;
        }
    }

    /// Turns the sum into sign and magnitude in place: `(negative, number of limbs)`, the
    /// magnitude being the limbs up to that number.
    pub(crate) fn make_magnitude(&mut self) -> (bool, usize) {
        let mag = &mut *self.limbs;
        let negative = mag.last().is_some_and(|top| top >> 63 == 1);
        if negative {
            // two's complement: invert and add one
            let mut carry = true;
            for l in mag.iter_mut() {
                let (r, c) = (!*l).overflowing_add(u64::from(carry));
                *l = r;
                carry = c;
            }
        }
        let len = mag.iter().rposition(|&l| l != 0).map_or(0, |i| i + 1);
        (negative, len)
    }

    /// The sum as a `BigInt`; `halves` is scratch space. (The limbs are left as
    /// [`Self::make_magnitude`] leaves them.)
    pub(crate) fn take_bigint(&mut self, halves: &mut Vec<u32>) -> BigInt {
        let (negative, len) = self.make_magnitude();
        from_magnitude(negative, &self.limbs[..len], halves)
    }
}

/// The per-thread buffers of [`quadratic_sum`]: limbs, and 32-bit digits for the results.
struct Scratch {
    limbs: Vec<u64>,
    halves: Vec<u32>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = const {
        RefCell::new(Scratch {
            limbs: Vec::new(),
            halves: Vec::new(),
        })
    };
}

/// `Σ ±(x · y)` for `n` terms `x = x₀ + x₁g`, `y = y₀ + y₁g` with `g² = d` (a quadratic
/// field's numerators, or `x₁ = y₁ = 0` for rationals): the two numerators
/// `(Σ ±(x₀y₀ + d·x₁y₁), Σ ±(x₀y₁ + x₁y₀))`, each summed in one [`Accumulator`].
/// `term(i)` gives `([x₀, x₁], [y₀, y₁], subtract)`.
pub(crate) fn quadratic_sum<'a>(
    n: usize,
    term: impl Fn(usize) -> ([&'a BigInt; 2], [&'a BigInt; 2], bool),
    d: u64,
) -> (BigInt, BigInt) {
    let (mut bx, mut by) = (0, 0);
    for i in 0..n {
        let (x, y, _) = term(i);
        bx = bx.max(x[0].bits()).max(x[1].bits());
        by = by.max(y[0].bits()).max(y[1].bits());
    }
    let d_bits = u64::from(u64::BITS - d.leading_zeros());
    let width = width_for(bx, by, 2 * n, d_bits);
    let sum = |scratch: &mut Scratch| {
        scratch.limbs.resize(3 * width, 0);
        let (a, rest) = scratch.limbs.split_at_mut(width);
        let (ad, b) = rest.split_at_mut(width);
        let (mut a, mut ad, mut b) = (
            Accumulator::over(a),
            Accumulator::over(ad),
            Accumulator::over(b),
        );
        for i in 0..n {
            let ([x0, x1], [y0, y1], neg) = term(i);
            a.add_product(x0, y0, neg);
            ad.add_product(x1, y1, neg);
            b.add_product(x0, y1, neg);
            b.add_product(x1, y0, neg);
        }
        a.add_scaled(&ad, d);
        let halves = &mut scratch.halves;
        (a.take_bigint(halves), b.take_bigint(halves))
    };
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut scratch) => sum(&mut scratch),
        // never in practice (nothing here calls back into a sum); a fresh buffer is as exact
        Err(_) => sum(&mut Scratch {
            limbs: Vec::new(),
            halves: Vec::new(),
        }),
    })
}

/// One coefficient's numerators `x₀ + x₁g` (see [`quadratic_sum`]).
pub(crate) type Pair<'a> = [&'a BigInt; 2];

/// The Hamilton product's terms: for each coefficient `w, x, y, z` of `p·q`, the four
/// `(index into p, index into q, subtract)`.
const HAMILTON: [[(usize, usize, bool); 4]; 4] = [
    [(0, 0, false), (1, 1, true), (2, 2, true), (3, 3, true)],
    [(0, 1, false), (1, 0, false), (2, 3, false), (3, 2, true)],
    [(0, 2, false), (1, 3, true), (2, 0, false), (3, 1, false)],
    [(0, 3, false), (1, 2, false), (2, 1, true), (3, 0, false)],
];

/// The product of two dual quaternions `(r₁ + εd₁)(r₂ + εd₂) = r₁r₂ + ε(r₁d₂ + d₁r₂)` over a
/// field of degree ≤ 2 (`g² = d`; `d = 0` for ℚ), each given by its eight coefficients'
/// numerators over one shared denominator (`da`, `db`): the eight numerator pairs of the product
/// over one denominator, with the common factors cancelled that
/// [`normalize_group`](super::fraction::normalize_group) cancels.
///
/// Everything happens in one buffer of limbs: the sixteen sums, the remainders that find the
/// common factors and the exact divisions by them; big integers are made once, at the end.
pub(crate) fn dual_quaternion_product(
    a: &[Pair<'_>; 8],
    da: &BigInt,
    b: &[Pair<'_>; 8],
    db: &BigInt,
    d: u64,
) -> ([[BigInt; 2]; 8], BigInt) {
    // small values straight to their results, without a `Product` in between
    let (bits_a, bits_b, d_bits) = sizes(a, b, d);
    match small_product(a, da, b, db, d, bits_a + bits_b + d_bits) {
        Some(done) => done,
        None => Product::Limbs(limb_sums(a, da, b, db, d, (bits_a, bits_b, d_bits))).into_parts(),
    }
}

/// The largest numerator's bits of `a` and of `b`, and the bits of `d`.
fn sizes(a: &[Pair<'_>; 8], b: &[Pair<'_>; 8], d: u64) -> (u64, u64, u64) {
    let bits = |v: &[Pair<'_>; 8]| {
        v.iter()
            .map(|[x0, x1]| x0.bits().max(x1.bits()))
            .max()
            .unwrap_or(0)
    };
    (bits(a), bits(b), u64::from(u64::BITS - d.leading_zeros()))
}

/// The product of [`dual_quaternion_product`], before its numerators become big integers: they
/// can be written into integers that exist already ([`Product::write`]), whose memory is then
/// reused.
// a product is a value on the stack that is consumed at once; boxing the larger variant would
// allocate for every product of small values
#[allow(clippy::large_enum_variant)]
pub(crate) enum Product {
    /// Computed in machine words (small values): the numerators and the denominator.
    Words([[BigInt; 2]; 8], BigInt),
    /// Summed and reduced in limbs.
    Limbs(Reduced),
}

/// The sixteen numerators of a product in limbs, reduced, and its denominator; the buffers go
/// back to the thread's scratch space when it is dropped.
pub(crate) struct Reduced {
    limbs: Vec<u64>,
    halves: Vec<u32>,
    signs: [bool; 16],
    lens: [usize; 16],
    width: usize,
    den: BigInt,
}

impl Reduced {
    /// Numerator `k`'s sign and magnitude.
    fn numerator(&self, k: usize) -> (bool, &[u64]) {
        let at = start(k, self.width);
        (self.signs[k], &self.limbs[at..at + self.lens[k]])
    }
}

impl Drop for Reduced {
    fn drop(&mut self) {
        let (limbs, halves) = (
            std::mem::take(&mut self.limbs),
            std::mem::take(&mut self.halves),
        );
        SCRATCH.with(|cell| {
            if let Ok(mut scratch) = cell.try_borrow_mut() {
                if scratch.limbs.capacity() < limbs.capacity() {
                    scratch.limbs = limbs;
                }
                if scratch.halves.capacity() < halves.capacity() {
                    scratch.halves = halves;
                }
            }
        });
    }
}

impl Product {
    /// The numerators as big integers, and the denominator.
    pub(crate) fn into_parts(self) -> ([[BigInt; 2]; 8], BigInt) {
        match self {
            Product::Words(nums, den) => (nums, den),
            Product::Limbs(mut r) => {
                let mut halves = std::mem::take(&mut r.halves);
                let nums = std::array::from_fn(|c| {
                    std::array::from_fn(|h| {
                        let (negative, mag) = r.numerator(2 * c + h);
                        from_magnitude(negative, mag, &mut halves)
                    })
                });
                r.halves = halves;
                (nums, std::mem::take(&mut r.den))
            }
        }
    }

    /// Writes coefficient `c`'s two numerators into the `c`-th item's first two integers and
    /// the denominator into every item's third, reusing the integers' memory.
    pub(crate) fn write<'o>(
        self,
        out: impl IntoIterator<Item = (&'o mut BigInt, &'o mut BigInt, &'o mut BigInt)>,
    ) {
        match self {
            Product::Words(nums, den) => {
                for ((x0, x1, d), [n0, n1]) in out.into_iter().zip(nums) {
                    (*x0, *x1) = (n0, n1);
                    d.clone_from(&den);
                }
            }
            Product::Limbs(mut r) => {
                let mut halves = std::mem::take(&mut r.halves);
                for (c, (x0, x1, d)) in out.into_iter().enumerate() {
                    for (h, x) in [x0, x1].into_iter().enumerate() {
                        let (negative, mag) = r.numerator(2 * c + h);
                        assign_magnitude(x, negative, mag, &mut halves);
                    }
                    d.clone_from(&r.den);
                }
                r.halves = halves;
            }
        }
    }
}

/// [`dual_quaternion_product`] as a [`Product`].
///
/// Everything happens in one buffer of limbs: the sixteen sums, the remainders that find the
/// common factors and the exact divisions by them.
pub(crate) fn dual_quaternion_sums(
    a: &[Pair<'_>; 8],
    da: &BigInt,
    b: &[Pair<'_>; 8],
    db: &BigInt,
    d: u64,
) -> Product {
    let (bits_a, bits_b, d_bits) = sizes(a, b, d);
    match small_product(a, da, b, db, d, bits_a + bits_b + d_bits) {
        Some((nums, den)) => Product::Words(nums, den),
        None => Product::Limbs(limb_sums(a, da, b, db, d, (bits_a, bits_b, d_bits))),
    }
}

/// The sums and the reduction of [`dual_quaternion_sums`] in limbs (`sizes` as [`sizes`]
/// gives them).
fn limb_sums(
    a: &[Pair<'_>; 8],
    da: &BigInt,
    b: &[Pair<'_>; 8],
    db: &BigInt,
    d: u64,
    (bits_a, bits_b, d_bits): (u64, u64, u64),
) -> Reduced {
    let width = width_for(bits_a, bits_b, 16, d_bits);
    // the thread's buffers, taken for the product's lifetime (given back when it is dropped)
    let (mut limbs, halves) = SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut scratch) => (
            std::mem::take(&mut scratch.limbs),
            std::mem::take(&mut scratch.halves),
        ),
        Err(_) => (Vec::new(), Vec::new()),
    });
    // each sum clears its own limbs (`Accumulator::over`)
    limbs.resize(24 * width, 0);
    let mut signs = [false; 16];
    let mut lens = [0usize; 16];
    for (c, chunk) in limbs.chunks_exact_mut(3 * width).enumerate() {
        let (ra, rest) = chunk.split_at_mut(width);
        let (rad, rb) = rest.split_at_mut(width);
        let (mut sa, mut sad, mut sb) = (
            Accumulator::over(ra),
            Accumulator::over(rad),
            Accumulator::over(rb),
        );
        // the real part from r₁r₂; the dual part from r₁d₂ and d₁r₂
        let parts: &[(usize, usize)] = if c < 4 { &[(0, 0)] } else { &[(0, 4), (4, 0)] };
        let mut scaled = false;
        for &(pa, pb) in parts {
            for &(i, j, neg) in &HAMILTON[c % 4] {
                let ([x0, x1], [y0, y1]) = (a[pa + i], b[pb + j]);
                sa.add_product(x0, y0, neg);
                // d·x₁y₁ straight into the first sum when d·(the short factor) is one limb
                if !sa.add_product_times(x1, y1, d, neg) {
                    sad.add_product(x1, y1, neg);
                    scaled = true;
                }
                sb.add_product(x0, y1, neg);
                sb.add_product(x1, y0, neg);
            }
        }
        if scaled {
            sa.add_scaled(&sad, d);
        }
        (signs[2 * c], lens[2 * c]) = sa.make_magnitude();
        (signs[2 * c + 1], lens[2 * c + 1]) = sb.make_magnitude();
    }
    let mut den = if da.is_one() {
        db.clone()
    } else if db.is_one() {
        da.clone()
    } else {
        da * db
    };
    match u64::try_from(&den) {
        Ok(1) => {}
        Ok(small) => {
            let g = gcd_with(small, &limbs, &lens, width);
            if g > 1 {
                divide_all(g, &mut limbs, &mut lens, width, &mut den);
            }
        }
        Err(_) => {
            for modulus in fraction::SMALL_PRIME_PRODUCTS {
                loop {
                    let g = fraction::gcd_u64(modulus, fraction::rem_u64(&den, modulus));
                    let g = gcd_with(g, &limbs, &lens, width);
                    if g == 1 {
                        break;
                    }
                    divide_all(g, &mut limbs, &mut lens, width, &mut den);
                }
            }
        }
    }
    Reduced {
        limbs,
        halves,
        signs,
        lens,
        width,
        den,
    }
}

/// [`dual_quaternion_product`] in machine words, for the everyday case of small values (the
/// paper's motions): every numerator in an `i64`, the sums (`bits` bounds a product's size) in
/// an `i128`, both denominators and their product in a `u64`, so the result is reduced to
/// lowest terms with a gcd of machine words, as `normalize_group` does for such denominators.
/// `None` when the values are larger.
fn small_product(
    a: &[Pair<'_>; 8],
    da: &BigInt,
    b: &[Pair<'_>; 8],
    db: &BigInt,
    d: u64,
    bits: u64,
) -> Option<([[BigInt; 2]; 8], BigInt)> {
    // 16 products of at most `bits` bits and a sign fit in 127 bits
    if bits > 121 {
        return None;
    }
    let den = u64::try_from(da)
        .ok()?
        .checked_mul(u64::try_from(db).ok()?)?;
    let word = |v: &[Pair<'_>; 8]| -> Option<[[i64; 2]; 8]> {
        let mut out = [[0i64; 2]; 8];
        for (o, [x0, x1]) in out.iter_mut().zip(v) {
            *o = [small(x0)?, small(x1)?];
        }
        Some(out)
    };
    let (a, b) = (word(a)?, word(b)?);
    let d = i128::from(d);
    // a product of two words is one machine multiplication into 128 bits
    let mul = |x: i64, y: i64| i128::from(x) * i128::from(y);
    let mut nums = [[0i128; 2]; 8];
    for (c, num) in nums.iter_mut().enumerate() {
        let parts: &[(usize, usize)] = if c < 4 { &[(0, 0)] } else { &[(0, 4), (4, 0)] };
        for &(pa, pb) in parts {
            for &(i, j, neg) in &HAMILTON[c % 4] {
                let ([x0, x1], [y0, y1]) = (a[pa + i], b[pb + j]);
                let (p, q) = (mul(x0, y0) + d * mul(x1, y1), mul(x0, y1) + mul(x1, y0));
                if neg {
                    num[0] -= p;
                    num[1] -= q;
                } else {
                    num[0] += p;
                    num[1] += q;
                }
            }
        }
    }
    let mut g = den;
    for n in nums.iter().flatten() {
        if g == 1 {
            break;
        }
        if *n != 0 {
            g = fraction::gcd_u64(g, (n.unsigned_abs() % u128::from(g)) as u64);
        }
    }
    // the two arms differ in type: `From<i64>` builds one limb, `From<i128>` goes through u128
    let big = |n: i128| match i64::try_from(n) {
        Ok(n) => BigInt::from(n),
        Err(_) => BigInt::from(n),
    };
    if g == 1 {
        // (`from_fn` over indices: the numbers are `Copy`, and `map` compiles to a drain)
        let out = std::array::from_fn(|c| [big(nums[c][0]), big(nums[c][1])]);
        return Some((out, BigInt::from(den)));
    }
    let gi = i128::from(g);
    let out = std::array::from_fn(|c| [big(nums[c][0] / gi), big(nums[c][1] / gi)]);
    Some((out, BigInt::from(den / g)))
}

/// `x` as an `i64` when it is one, read from its limbs (`None` otherwise).
#[inline]
fn small(x: &BigInt) -> Option<i64> {
    let mut digits = x.magnitude().iter_u64_digits();
    let m = match (digits.next(), digits.next()) {
        (None, _) => return Some(0),
        (Some(m), None) => i64::try_from(m).ok()?,
        _ => return None,
    };
    Some(if x.sign() == Sign::Minus { -m } else { m })
}

/// Where numerator `k` (coefficient `k / 2`, part `k % 2`) of [`dual_quaternion_product`]
/// starts in its buffer: each coefficient has three sums of `width` limbs (`x₀`-part,
/// `d·x₁`-part, `x₁`-part), the first and the third being its two numerators.
fn start(k: usize, width: usize) -> usize {
    (k / 2) * 3 * width + if k % 2 == 0 { 0 } else { 2 * width }
}

/// `gcd(g, every non-zero numerator)`, stopping at 1.
///
/// The remainders are taken by the first `g` (the later, smaller ones divide it, so
/// `gcd(g', n) = gcd(g', n mod g)`), each as one sum `Σ limbᵢ·(2⁶⁴ⁱ mod g)` in 128 bits and a
/// single division at the end: the products are independent of one another, where a
/// remainder limb by limb waits for the previous one at every step.
fn gcd_with(mut g: u64, limbs: &[u64], lens: &[usize; 16], width: usize) -> u64 {
    if g <= 1 {
        return g;
    }
    let longest = lens.iter().copied().max().unwrap_or(0);
    let mut stack = [0u64; 64];
    let mut heap = Vec::new();
    let weights: &mut [u64] = if longest <= stack.len() {
        &mut stack[..longest]
    } else {
        heap.resize(longest, 0);
        &mut heap
    };
    powers_of_the_base(g, weights);
    let m = g;
    for (k, &len) in lens.iter().enumerate() {
        if g == 1 {
            break;
        }
        if len > 0 {
            let at = start(k, width);
            g = fraction::gcd_u64(g, weighted_rem(&limbs[at..at + len], weights, m));
        }
    }
    g
}

/// `out[i] = 2⁶⁴ⁱ mod m` for a modulus `m ≥ 1`, each reduced, so each fits in a word.
fn powers_of_the_base(m: u64, out: &mut [u64]) {
    let m128 = u128::from(m);
    let base = ((1u128 << 64) % m128) as u64;
    let mut w = 1 % m;
    if base == 1 {
        // m divides 2⁶⁴ − 1 (3, 5, 15, 17, …): every weight is 1
        out.fill(w);
    } else if m <= u64::from(u32::MAX) {
        // w·base < m² fits in a word: a division of words, not of 128 bits
        for o in out.iter_mut() {
            *o = w;
            w = w * base % m;
        }
    } else {
        for o in out.iter_mut() {
            *o = w;
            w = ((u128::from(w) * u128::from(base)) % m128) as u64;
        }
    }
}

/// `n mod m` for a magnitude in limbs (least significant first), from the limbs' weights
/// `2⁶⁴ⁱ mod m` ([`powers_of_the_base`]): the products are summed in 128 bits, folded back
/// below 2⁶⁴·m whenever the sum would overflow, and divided once.
fn weighted_rem(n: &[u64], weights: &[u64], m: u64) -> u64 {
    let m128 = u128::from(m);
    let mut acc: u128 = 0;
    for (&limb, &w) in n.iter().zip(weights) {
        let p = u128::from(limb) * u128::from(w);
        acc = match acc.checked_add(p) {
            Some(a) => a,
            None => (acc % m128) + p,
        };
    }
    (acc % m128) as u64
}

/// Divides every numerator and the denominator by their common factor `g`.
fn divide_all(g: u64, limbs: &mut [u64], lens: &mut [usize; 16], width: usize, den: &mut BigInt) {
    for (k, len) in lens.iter_mut().enumerate() {
        let at = start(k, width);
        divide_exact_limbs(&mut limbs[at..at + *len], g);
        while *len > 0 && limbs[at + *len - 1] == 0 {
            *len -= 1;
        }
    }
    fraction::divide_exact_word(den, g);
}

/// `n /= g` in place for a magnitude in limbs that `g > 0` divides exactly: the power of two
/// by a shift, the odd part by multiplying with its inverse modulo 2⁶⁴ from the lowest limb up
/// (exact division needs no division instruction).
fn divide_exact_limbs(n: &mut [u64], g: u64) {
    let shift = g.trailing_zeros();
    let odd = g >> shift;
    if shift > 0 {
        for i in 0..n.len() {
            let high = n.get(i + 1).copied().unwrap_or(0);
            n[i] = (n[i] >> shift) | (high << (64 - shift));
        }
    }
    if odd > 1 {
        // the inverse of `odd` modulo 2⁶⁴ by Newton's iteration (each step doubles the bits)
        let mut inv = odd;
        for _ in 0..5 {
            inv = inv.wrapping_mul(2u64.wrapping_sub(odd.wrapping_mul(inv)));
        }
        let mut carry = 0u64;
        for l in n.iter_mut() {
            let (s, borrow) = l.overflowing_sub(carry);
            let q = s.wrapping_mul(inv);
            *l = q;
            carry = ((u128::from(q) * u128::from(odd)) >> 64) as u64 + u64::from(borrow);
        }
    }
}

/// The `BigInt` of sign `negative` and magnitude `mag` (limbs, no high zero limbs).
fn from_magnitude(negative: bool, mag: &[u64], halves: &mut Vec<u32>) -> BigInt {
    let sign = match (mag.is_empty(), negative) {
        (true, _) => return BigInt::ZERO,
        (false, true) => Sign::Minus,
        (false, false) => Sign::Plus,
    };
    let magnitude = if let [one] = *mag {
        BigUint::from(one)
    } else {
        // num-bigint builds from 32-bit digits (one allocation, the result's)
        split_limbs(mag, halves);
        BigUint::from_slice(halves)
    };
    BigInt::from_biguint(sign, magnitude)
}

/// `halves` = the limbs `mag` as 32-bit digits, least significant first.
fn split_limbs(mag: &[u64], halves: &mut Vec<u32>) {
    halves.resize(2 * mag.len(), 0);
    for (pair, &l) in halves.chunks_exact_mut(2).zip(mag) {
        pair[0] = l as u32;
        pair[1] = (l >> 32) as u32;
    }
}

/// `*out = ±mag` ([`from_magnitude`]), in the memory `out` already has when it is enough.
fn assign_magnitude(out: &mut BigInt, negative: bool, mag: &[u64], halves: &mut Vec<u32>) {
    let sign = match (mag.is_empty(), negative) {
        (true, _) => {
            *out = BigInt::ZERO;
            return;
        }
        (false, true) => Sign::Minus,
        (false, false) => Sign::Plus,
    };
    let (_, mut magnitude) = std::mem::take(out).into_parts();
    split_limbs(mag, halves);
    magnitude.assign_from_slice(halves);
    *out = BigInt::from_biguint(sign, magnitude);
}

#[cfg(test)]
mod tests;

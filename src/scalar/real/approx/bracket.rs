//! The refinement of a bottom generator θ: a rational bracket of the simple root of its
//! minimal polynomial, narrowed by bisection at dyadic points while it is wide and by Newton's
//! method (in fixed point, checked by exact signs) after.

use crate::error::{Error, Result};
use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// The refinement state of a bottom generator θ: a rational isolating interval `(lo, hi)` and
/// the sign of the minimal polynomial at `lo`.
#[derive(Clone, Debug)]
pub(super) struct Bracket {
    pub(super) lo: BigRational,
    pub(super) hi: BigRational,
    /// The sign of `f(lo)`; `NoSign` when `lo = hi` is θ itself.
    lo_sign: Sign,
}

/// The sign of the integral polynomial `f` (lowest degree first) at the rational `c`.
fn poly_sign_at(f: &[BigInt], c: &BigRational) -> Sign {
    // b^deg · f(a/b) = Σ f_i a^i b^(deg − i), by Horner's rule
    let (a, b) = (c.numer(), c.denom());
    let mut acc = BigInt::zero();
    let mut b_pow = BigInt::one();
    for (k, fi) in f.iter().rev().enumerate() {
        if k == 0 {
            acc = fi.clone();
        } else {
            b_pow *= b;
            acc = acc * a + fi * &b_pow;
        }
    }
    acc.sign()
}

/// `2^(k·deg f) · f(x / 2^k)` for the integral polynomial `f` (lowest degree first).
fn eval_fixed(f: &[BigInt], x: &BigInt, k: u64) -> BigInt {
    let deg = f.len().saturating_sub(1) as u64;
    let mut acc = BigInt::zero();
    for (i, fi) in f.iter().enumerate().rev() {
        if i as u64 == deg {
            acc = fi.clone();
        } else {
            acc = acc * x + (fi << (k * (deg - i as u64)));
        }
    }
    acc
}

/// The bracket is bisected (exactly, in rationals) down to this width, `2^(−NEWTON_START)`,
/// before Newton's method takes over.
const NEWTON_START: u64 = 64;

impl Bracket {
    /// The bracket of θ from its isolating interval.
    pub(super) fn new(f: &[BigInt], lo: &BigRational, hi: &BigRational) -> Result<Bracket> {
        let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        let lo_sign = poly_sign_at(f, lo);
        let hi_sign = poly_sign_at(f, hi);
        if lo_sign == Sign::NoSign {
            Ok(Bracket::point(lo.clone()))
        } else if hi_sign == Sign::NoSign {
            Ok(Bracket::point(hi.clone()))
        } else if lo_sign == hi_sign {
            Err(Error::Internal {
                what: format!(
                    "the interval ({lo}, {hi}) does not isolate a simple root of {}",
                    crate::scalar::real::describe::poly_text(f, "x")
                ),
            })
        } else {
            Ok(Bracket {
                lo: lo.clone(),
                hi: hi.clone(),
                lo_sign,
            })
        }
    }

    /// θ = c exactly.
    fn point(c: BigRational) -> Bracket {
        Bracket {
            lo: c.clone(),
            hi: c,
            lo_sign: Sign::NoSign,
        }
    }

    /// Whether `hi − lo ≤ 2^(−bits)`.
    fn narrow(&self, bits: u64) -> bool {
        let w = &self.hi - &self.lo;
        w.is_zero() || (w.numer() << bits) <= *w.denom()
    }

    /// A lower bound on `−log2(hi − lo)`.
    fn width_bits(&self) -> u64 {
        let w = &self.hi - &self.lo;
        if w.is_zero() {
            return u64::MAX;
        }
        w.denom().bits().saturating_sub(w.numer().bits() + 1)
    }

    /// Bisects at dyadic points until `hi − lo ≤ 2^(−bits)`.
    fn bisect(&mut self, f: &[BigInt], bits: u64) {
        while !self.narrow(bits) {
            crate::budget::check("narrowing a value's interval");
            let c = dyadic_middle(&self.lo, &self.hi);
            let s = poly_sign_at(f, &c);
            if s == Sign::NoSign {
                *self = Bracket::point(c);
            } else if s == self.lo_sign {
                self.lo = c;
            } else {
                self.hi = c;
            }
        }
    }

    /// Newton's method in fixed point from the middle of the bracket, doubling the precision
    /// each step, then a check by signs that `[x − 4·2^(−k), x + 4·2^(−k)]` still brackets θ.
    /// On success the bracket is at most `2^(−bits)` wide; on failure it is unchanged.
    fn newton(&mut self, f: &[BigInt], bits: u64) -> bool {
        let df: Vec<BigInt> = f.iter().enumerate().skip(1).map(|(i, c)| c * i).collect();
        let final_k = bits + 3;
        let mut k = self.width_bits().min(final_k);
        let mid = (&self.lo + &self.hi) / BigInt::from(2);
        let mut x = (mid * BigRational::from(BigInt::one() << k))
            .floor()
            .to_integer();
        let step = |x: &mut BigInt, k: u64| -> bool {
            let fx = eval_fixed(f, x, k);
            let dfx = eval_fixed(&df, x, k);
            if dfx.is_zero() {
                return false;
            }
            // f(x)/f'(x) in units of 2^(−k) is fx / dfx
            *x -= fx.div_floor(&dfx);
            true
        };
        loop {
            crate::budget::check("narrowing a value's interval");
            let next = k.saturating_mul(2).min(final_k).max(k + 1).min(final_k);
            x <<= next - k;
            k = next;
            if !step(&mut x, k) {
                return false;
            }
            if k >= final_k {
                break;
            }
        }
        let den = BigRational::from(BigInt::one() << k);
        for _ in 0..2 {
            let a = BigRational::from(&x - 4u32) / &den;
            let b = BigRational::from(&x + 4u32) / &den;
            let (a, sa) = if a <= self.lo {
                (self.lo.clone(), self.lo_sign)
            } else {
                let s = poly_sign_at(f, &a);
                (a, s)
            };
            let (b, sb) = if b >= self.hi {
                (self.hi.clone(), -self.lo_sign)
            } else {
                let s = poly_sign_at(f, &b);
                (b, s)
            };
            if sa == Sign::NoSign {
                *self = Bracket::point(a);
                return true;
            }
            if sb == Sign::NoSign {
                *self = Bracket::point(b);
                return true;
            }
            if sa != sb && a < b {
                *self = Bracket {
                    lo: a,
                    hi: b,
                    lo_sign: sa,
                };
                return self.narrow(bits);
            }
            if !step(&mut x, k) {
                return false;
            }
        }
        false
    }

    /// Narrows the bracket to at most `2^(−bits)`: bisection while it is wide, Newton's method
    /// after; when Newton's check fails, some more bisection and Newton again.
    pub(super) fn refine(&mut self, f: &[BigInt], bits: u64) {
        self.bisect(f, bits.min(NEWTON_START));
        while !self.narrow(bits) {
            crate::budget::check("narrowing a value's interval");
            if self.newton(f, bits) {
                continue;
            }
            let more = self.width_bits().saturating_add(32).min(bits);
            self.bisect(f, more);
        }
    }
}

/// A dyadic number in the middle half of `(lo, hi)`, with as few bits as that allows.
fn dyadic_middle(lo: &BigRational, hi: &BigRational) -> BigRational {
    let w = hi - lo;
    let mid = (lo + hi) / BigInt::from(2);
    // 2^(−j) ≤ w/4 ⇔ 2^j ≥ 4/w; t = ⌈4/w⌉ < 2^bits(t)
    let t = (w.denom() << 2u32).div_ceil(w.numer());
    let j = t.bits();
    let scaled = (mid * BigRational::from(BigInt::one() << j)).floor();
    scaled / BigRational::from(BigInt::one() << j)
}

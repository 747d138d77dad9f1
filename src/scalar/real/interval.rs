//! Rigorous dyadic interval arithmetic on big integers.
//!
//! An [`Interval`] is the set `[lo, hi] · 2^(−prec)` with `lo ≤ hi` big integers and a shared
//! precision of `prec` bits after the binary point. Every operation returns an interval that
//! contains every exact result of the operation applied to points of its inputs: additions,
//! negations, products by integers and powers of two are exact; products of intervals,
//! divisions by integers, conversions from rationals and square roots round `lo` down and `hi`
//! up ("outward"), so the enclosure property survives any chain of operations.
//!
//! This is the evaluation layer under the exact sign, order, `to_f64` and decimal expansion of
//! [`Real`](super::Real): a value is enclosed at a precision `p`, and `p` grows until the
//! enclosure answers the question (excludes zero, rounds both ends to the same `f64`, …).
//! Nothing here is ever used to *decide* an equality: that is exact arithmetic's job.

use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed as _, Zero};
use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

use crate::scalar::ratio_to_f64;

/// The closed interval `[lo, hi] · 2^(−prec)`, with `lo ≤ hi`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Interval {
    lo: BigInt,
    hi: BigInt,
    prec: u64,
}

/// `floor(x / 2^k)`.
fn shr_floor(x: &BigInt, k: u64) -> BigInt {
    // num-bigint's `>>` on a negative BigInt rounds towards −∞, like the primitive integers.
    x >> k
}

/// `ceil(x / 2^k)`.
fn shr_ceil(x: &BigInt, k: u64) -> BigInt {
    -(-x >> k)
}

impl Interval {
    /// `[lo, hi] · 2^(−prec)`; the ends are swapped if given in the wrong order.
    pub(crate) fn new(lo: BigInt, hi: BigInt, prec: u64) -> Self {
        if lo <= hi {
            Interval { lo, hi, prec }
        } else {
            Interval {
                lo: hi,
                hi: lo,
                prec,
            }
        }
    }

    /// The single point `m · 2^(−prec)`.
    pub(crate) fn point(m: BigInt, prec: u64) -> Self {
        Interval {
            hi: m.clone(),
            lo: m,
            prec,
        }
    }

    /// The integer `n`, exactly (precision 0).
    pub(crate) fn from_int(n: BigInt) -> Self {
        Self::point(n, 0)
    }

    /// The tightest interval at precision `prec` around `num / den`: `[floor, ceil]` of
    /// `num·2^prec / den`. `None` when `den` is zero.
    pub(crate) fn from_ratio(num: &BigInt, den: &BigInt, prec: u64) -> Option<Self> {
        if den.is_zero() {
            return None;
        }
        let (num, den) = if den.is_negative() {
            (-num, -den)
        } else {
            (num.clone(), den.clone())
        };
        let scaled = num << prec;
        let (q, r) = scaled.div_mod_floor(&den);
        let hi = if r.is_zero() { q.clone() } else { &q + 1u32 };
        Some(Interval { lo: q, hi, prec })
    }

    /// The tightest interval at precision `prec` around the rational `r`.
    pub(crate) fn from_rational(r: &BigRational, prec: u64) -> Self {
        // a BigRational's denominator is never zero
        Self::from_ratio(r.numer(), r.denom(), prec)
            .unwrap_or_else(|| Self::from_int(r.to_integer()))
    }

    /// An interval at precision `prec` containing `[lo, hi]` (the ends may come in any order).
    pub(crate) fn from_rational_bounds(lo: &BigRational, hi: &BigRational, prec: u64) -> Self {
        let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        let a = Self::from_rational(lo, prec);
        let b = Self::from_rational(hi, prec);
        Interval {
            lo: a.lo,
            hi: b.hi,
            prec,
        }
    }

    /// The lower end's mantissa (the lower end is `lo() · 2^(−prec())`).
    pub(crate) fn lo(&self) -> &BigInt {
        &self.lo
    }

    /// The upper end's mantissa.
    pub(crate) fn hi(&self) -> &BigInt {
        &self.hi
    }

    /// The precision: the number of bits after the binary point.
    pub(crate) fn prec(&self) -> u64 {
        self.prec
    }

    /// The lower end as an exact rational.
    #[cfg(test)]
    pub(crate) fn lo_rational(&self) -> BigRational {
        BigRational::new(self.lo.clone(), BigInt::one() << self.prec)
    }

    /// The upper end as an exact rational.
    #[cfg(test)]
    pub(crate) fn hi_rational(&self) -> BigRational {
        BigRational::new(self.hi.clone(), BigInt::one() << self.prec)
    }

    /// The same set of numbers (or, when `prec` is smaller, the smallest enclosing interval) at
    /// precision `prec`.
    pub(crate) fn with_prec(&self, prec: u64) -> Self {
        match prec.cmp(&self.prec) {
            Ordering::Equal => self.clone(),
            Ordering::Greater => {
                let k = prec - self.prec;
                Interval {
                    lo: &self.lo << k,
                    hi: &self.hi << k,
                    prec,
                }
            }
            Ordering::Less => {
                let k = self.prec - prec;
                Interval {
                    lo: shr_floor(&self.lo, k),
                    hi: shr_ceil(&self.hi, k),
                    prec,
                }
            }
        }
    }

    /// Both intervals at the larger of their two precisions (exact).
    fn aligned<'a>(
        a: &'a Interval,
        b: &'a Interval,
    ) -> (
        std::borrow::Cow<'a, Interval>,
        std::borrow::Cow<'a, Interval>,
    ) {
        use std::borrow::Cow;
        match a.prec.cmp(&b.prec) {
            Ordering::Equal => (Cow::Borrowed(a), Cow::Borrowed(b)),
            Ordering::Less => (Cow::Owned(a.with_prec(b.prec)), Cow::Borrowed(b)),
            Ordering::Greater => (Cow::Borrowed(a), Cow::Owned(b.with_prec(a.prec))),
        }
    }

    /// The width `hi − lo` in units of `2^(−prec)`.
    pub(crate) fn width(&self) -> BigInt {
        &self.hi - &self.lo
    }

    /// Whether the width is at most `2^(−bits)`.
    pub(crate) fn width_at_most(&self, bits: u64) -> bool {
        let w = self.width();
        if w.is_zero() {
            return true;
        }
        // w · 2^(−prec) ≤ 2^(−bits)  ⇔  w ≤ 2^(prec − bits)
        if bits > self.prec {
            return false;
        }
        w <= BigInt::one() << (self.prec - bits)
    }

    /// An upper bound `m` on the magnitude: every point `x` has `|x| < 2^m`. For `0` it is `0`.
    pub(crate) fn magnitude_bits(&self) -> i64 {
        let m = self.lo.magnitude().max(self.hi.magnitude());
        // |x| ≤ m · 2^(−prec) < 2^(bits(m) − prec)
        m.bits() as i64 - self.prec as i64
    }

    /// Whether `0` lies in the interval.
    pub(crate) fn contains_zero(&self) -> bool {
        !self.lo.is_positive() && !self.hi.is_negative()
    }

    /// The sign shared by every point, if there is one: `Greater` when `lo > 0`, `Less` when
    /// `hi < 0`, `Equal` for the point `0`; `None` when the interval straddles or touches zero.
    pub(crate) fn sign(&self) -> Option<Ordering> {
        if self.lo.is_positive() {
            Some(Ordering::Greater)
        } else if self.hi.is_negative() {
            Some(Ordering::Less)
        } else if self.lo.is_zero() && self.hi.is_zero() {
            Some(Ordering::Equal)
        } else {
            None
        }
    }

    /// `self · n`, exact.
    pub(crate) fn mul_int(&self, n: &BigInt) -> Self {
        let a = &self.lo * n;
        let b = &self.hi * n;
        Self::new(a, b, self.prec)
    }

    /// `self / n`, rounded outward at the same precision. `None` when `n` is zero.
    pub(crate) fn div_int(&self, n: &BigInt) -> Option<Self> {
        if n.is_zero() {
            return None;
        }
        let (lo, hi) = if n.is_negative() {
            (-&self.hi, -&self.lo)
        } else {
            (self.lo.clone(), self.hi.clone())
        };
        let d = n.abs();
        let lo = lo.div_floor(&d);
        let hi = hi.div_ceil(&d);
        Some(Interval {
            lo,
            hi,
            prec: self.prec,
        })
    }

    /// `self · 2^k`, exact.
    pub(crate) fn mul_pow2(&self, k: u64) -> Self {
        if k <= self.prec {
            Interval {
                lo: self.lo.clone(),
                hi: self.hi.clone(),
                prec: self.prec - k,
            }
        } else {
            let s = k - self.prec;
            Interval {
                lo: &self.lo << s,
                hi: &self.hi << s,
                prec: 0,
            }
        }
    }

    /// The product, rounded outward to the larger of the two precisions.
    pub(crate) fn mul_interval(&self, rhs: &Interval) -> Self {
        let (a, b, c, d) = (&self.lo, &self.hi, &rhs.lo, &rhs.hi);
        let sa = (a.sign(), b.sign());
        let sc = (c.sign(), d.sign());
        let nonneg = |s: (Sign, Sign)| s.0 != Sign::Minus;
        let nonpos = |s: (Sign, Sign)| s.1 != Sign::Plus;
        // the exact product of the mantissas, at precision prec_a + prec_b
        let (lo, hi) = if nonneg(sa) {
            if nonneg(sc) {
                (a * c, b * d)
            } else if nonpos(sc) {
                (b * c, a * d)
            } else {
                (b * c, b * d)
            }
        } else if nonpos(sa) {
            if nonneg(sc) {
                (a * d, b * c)
            } else if nonpos(sc) {
                (b * d, a * c)
            } else {
                (a * d, a * c)
            }
        } else if nonneg(sc) {
            (a * d, b * d)
        } else if nonpos(sc) {
            (b * c, a * c)
        } else {
            // both straddle zero
            let (p, q) = (a * d, b * c);
            let (r, s) = (a * c, b * d);
            (p.min(q), r.max(s))
        };
        let prec = self.prec.max(rhs.prec);
        let k = self.prec.min(rhs.prec);
        Interval {
            lo: shr_floor(&lo, k),
            hi: shr_ceil(&hi, k),
            prec,
        }
    }

    /// The square root `{√x : x ∈ self, x ≥ 0}` at this precision, rounded outward.
    ///
    /// For the enclosure of a value known to be non-negative, a negative lower end (from
    /// rounding) is read as 0. `None` when the whole interval is negative.
    pub(crate) fn sqrt(&self) -> Option<Self> {
        if self.hi.is_negative() {
            return None;
        }
        let p = self.prec;
        // √(m·2^(−p)) = √(m·2^p) · 2^(−p)
        let lo = if self.lo.is_positive() {
            (&self.lo << p).sqrt()
        } else {
            BigInt::zero()
        };
        let h = &self.hi << p;
        let s = h.sqrt();
        let hi = if &s * &s == h { s } else { s + 1u32 };
        Some(Interval { lo, hi, prec: p })
    }

    /// Each end rounded to the nearest `f64` (ties to even). As rounding is monotone, when the
    /// two agree every point of the interval rounds to that same `f64`.
    pub(crate) fn ends_to_f64(&self) -> (f64, f64) {
        let den = BigInt::one() << self.prec;
        (ratio_to_f64(&self.lo, &den), ratio_to_f64(&self.hi, &den))
    }

    /// The `f64` that every point of the interval rounds to, if there is one.
    pub(crate) fn to_f64(&self) -> Option<f64> {
        let (a, b) = self.ends_to_f64();
        // compare bit patterns so that −0 and +0 are told apart (a value that rounds to −0 is
        // negative); both ends NaN never happens, the ends are finite rationals.
        (a.to_bits() == b.to_bits()).then_some(a)
    }

    /// `floor` of both ends: `(floor(lo·2^(−prec)), floor(hi·2^(−prec)))`.
    pub(crate) fn floor_ends(&self) -> (BigInt, BigInt) {
        (
            shr_floor(&self.lo, self.prec),
            shr_floor(&self.hi, self.prec),
        )
    }

    /// The integer `floor(x)` shared by every point `x` of the interval, if there is one.
    pub(crate) fn floor(&self) -> Option<BigInt> {
        let (a, b) = self.floor_ends();
        (a == b).then_some(a)
    }
}

impl Neg for &Interval {
    type Output = Interval;
    fn neg(self) -> Interval {
        Interval {
            lo: -&self.hi,
            hi: -&self.lo,
            prec: self.prec,
        }
    }
}

impl Neg for Interval {
    type Output = Interval;
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
            prec: self.prec,
        }
    }
}

impl Add for &Interval {
    type Output = Interval;
    /// Exact, at the larger precision.
    fn add(self, rhs: &Interval) -> Interval {
        let (a, b) = Interval::aligned(self, rhs);
        Interval {
            lo: &a.lo + &b.lo,
            hi: &a.hi + &b.hi,
            prec: a.prec,
        }
    }
}

impl Sub for &Interval {
    type Output = Interval;
    /// Exact, at the larger precision.
    fn sub(self, rhs: &Interval) -> Interval {
        let (a, b) = Interval::aligned(self, rhs);
        Interval {
            lo: &a.lo - &b.hi,
            hi: &a.hi - &b.lo,
            prec: a.prec,
        }
    }
}

impl Mul for &Interval {
    type Output = Interval;
    /// Rounded outward to the larger precision.
    fn mul(self, rhs: &Interval) -> Interval {
        self.mul_interval(rhs)
    }
}

#[cfg(test)]
mod tests;

//! Elements of a tower's sub-fields (the bottom and the first `k` generators) as numerator
//! vectors over one denominator: the working type of union and square roots.

use super::Tower;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// `num / den` over the basis of a level of a tower (`den ≠ 0`, kept positive).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct El {
    pub(crate) num: Vec<BigInt>,
    pub(crate) den: BigInt,
}

impl El {
    /// Zero with `n` coefficients.
    pub(crate) fn zero(n: usize) -> El {
        El {
            num: vec![BigInt::zero(); n],
            den: BigInt::one(),
        }
    }

    /// The rational `p/q` (q ≠ 0) with `n` coefficients.
    pub(crate) fn rational(p: BigInt, q: BigInt, n: usize) -> El {
        let mut e = El::zero(n);
        e.num[0] = p;
        e.den = q;
        e.fix_sign();
        e
    }

    /// The basis element with index `j`.
    pub(crate) fn unit(j: usize, n: usize) -> El {
        let mut e = El::zero(n);
        e.num[j] = BigInt::one();
        e
    }

    pub(crate) fn is_zero(&self) -> bool {
        self.num.iter().all(Zero::is_zero)
    }

    /// Whether only the constant coefficient is non-zero.
    pub(crate) fn is_rational(&self) -> bool {
        self.num.iter().skip(1).all(Zero::is_zero)
    }

    fn fix_sign(&mut self) {
        if self.den.is_negative() {
            self.den = -std::mem::take(&mut self.den);
            for c in &mut self.num {
                *c = -std::mem::take(c);
            }
        }
    }

    /// Lowest terms.
    pub(crate) fn reduced(mut self) -> El {
        let mut g = self.den.clone();
        for c in &self.num {
            if g.is_one() {
                return self;
            }
            if !c.is_zero() {
                g = g.gcd(c);
            }
        }
        if !g.is_one() {
            for c in &mut self.num {
                *c /= &g;
            }
            self.den /= &g;
        }
        self
    }

    pub(crate) fn neg(&self) -> El {
        El {
            num: self.num.iter().map(|c| -c).collect(),
            den: self.den.clone(),
        }
    }

    pub(crate) fn add(&self, o: &El) -> El {
        if self.den == o.den {
            return El {
                num: self.num.iter().zip(&o.num).map(|(a, b)| a + b).collect(),
                den: self.den.clone(),
            };
        }
        El {
            num: self
                .num
                .iter()
                .zip(&o.num)
                .map(|(a, b)| a * &o.den + b * &self.den)
                .collect(),
            den: &self.den * &o.den,
        }
        .reduced()
    }

    pub(crate) fn sub(&self, o: &El) -> El {
        self.add(&o.neg())
    }

    /// `self · p/q`.
    pub(crate) fn scale(&self, p: &BigInt, q: &BigInt) -> El {
        let mut e = El {
            num: self.num.iter().map(|c| c * p).collect(),
            den: &self.den * q,
        };
        e.fix_sign();
        e.reduced()
    }

    /// The first `n` coefficients (the part in a lower level), which is the value when the
    /// others are zero.
    pub(crate) fn lower(&self, n: usize) -> El {
        El {
            num: self.num[..n].to_vec(),
            den: self.den.clone(),
        }
    }

    /// The element of a higher level with the same value (`n ≥ len` coefficients).
    pub(crate) fn widened(mut self, n: usize) -> El {
        self.num.resize(n, BigInt::zero());
        self
    }
}

impl Tower {
    /// `x·y` at level `k`.
    pub(crate) fn el_mul(&self, k: usize, x: &El, y: &El) -> El {
        El {
            num: self.mul_level(&x.num, &y.num, k),
            den: &x.den * &y.den,
        }
        .reduced()
    }

    /// `1/x` at level `k`, `None` for zero.
    pub(crate) fn el_inv(&self, k: usize, x: &El) -> Option<El> {
        let (v, e) = self.inv_level_pub(&x.num, k)?;
        let mut r = El {
            num: v.into_iter().map(|c| c * &x.den).collect(),
            den: e,
        };
        r.fix_sign();
        Some(r.reduced())
    }
}

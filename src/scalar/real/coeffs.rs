//! The numerator vector of a [`Real`](super::Real): stored inline for fields of degree ≤ 2 (ℚ
//! and ℚ(√d), the common case), on the heap otherwise — so that arithmetic in small fields
//! allocates no vector at all.

use num_bigint::BigInt;
use std::ops::{Deref, DerefMut};

/// Integer coefficients over a tower basis; dereferences to a slice.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Coeffs {
    /// At most two coefficients, `data[..len]`.
    Inline { len: u8, data: [BigInt; 2] },
    /// Any number of coefficients.
    Heap(Vec<BigInt>),
}

impl Default for Coeffs {
    fn default() -> Self {
        Coeffs::Inline {
            len: 0,
            data: Default::default(),
        }
    }
}

impl Coeffs {
    /// One coefficient.
    pub(crate) fn one(a: BigInt) -> Coeffs {
        Coeffs::Inline {
            len: 1,
            data: [a, BigInt::default()],
        }
    }

    /// Two coefficients.
    pub(crate) fn two(a: BigInt, b: BigInt) -> Coeffs {
        Coeffs::Inline {
            len: 2,
            data: [a, b],
        }
    }
}

impl Deref for Coeffs {
    type Target = [BigInt];
    #[inline]
    fn deref(&self) -> &[BigInt] {
        match self {
            Coeffs::Inline { len, data } => &data[..usize::from(*len)],
            Coeffs::Heap(v) => v,
        }
    }
}

impl DerefMut for Coeffs {
    #[inline]
    fn deref_mut(&mut self) -> &mut [BigInt] {
        match self {
            Coeffs::Inline { len, data } => &mut data[..usize::from(*len)],
            Coeffs::Heap(v) => v,
        }
    }
}

impl From<Vec<BigInt>> for Coeffs {
    fn from(v: Vec<BigInt>) -> Self {
        if v.len() > 2 {
            return Coeffs::Heap(v);
        }
        v.into_iter().collect()
    }
}

impl FromIterator<BigInt> for Coeffs {
    fn from_iter<I: IntoIterator<Item = BigInt>>(iter: I) -> Self {
        let mut it = iter.into_iter();
        let Some(a) = it.next() else {
            return Coeffs::default();
        };
        let Some(b) = it.next() else {
            return Coeffs::one(a);
        };
        let Some(c) = it.next() else {
            return Coeffs::two(a, b);
        };
        let mut v = Vec::with_capacity(3 + it.size_hint().0);
        v.extend([a, b, c]);
        v.extend(it);
        Coeffs::Heap(v)
    }
}

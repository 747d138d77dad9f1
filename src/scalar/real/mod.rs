//! The general exact real scalar [`Real`]: elements of real number fields built at run time.
//!
//! # Representation (shared with the helpers that work on it)
//!
//! A [`Real`] is an element of a real number field `K` given as a **tower**
//!
//! ```text
//! K = B(g_1)(g_2)…(g_k)      B = ℚ or ℚ(θ) ("the bottom"),  g_i = √r_i,  g_i² = r_i
//! ```
//!
//! * [`Tower`] (always behind an `Arc`, interned in a global registry, so equal towers are the
//!   same `Arc` and "same field" is a pointer comparison):
//!   - `bottom: Option<Bottom>`: θ, a real algebraic integer with monic integral minimal
//!     polynomial `minpoly` (degree `d`, coefficients **low → high**, last one 1) and an
//!     isolating interval `(lo, hi)` of rationals. [`BottomKind::Cyclotomic`]`(M)` is
//!     θ = 2cos(2π/M); [`BottomKind::Root`]` { poly, index }` is `lc·α` for the `index`-th real
//!     root α (ascending, from 0) of the user's polynomial `poly` with leading coefficient `lc`
//!     (after making it primitive with a positive leading coefficient).
//!   - `gens: Vec<QuadGen>`: the quadratic generators g_i in order. `QuadGen::radicand` holds
//!     the integral coefficients of r_i over the basis of the field *below* g_i (length
//!     `d·2^i`). [`QuadKind::Prime`]`(p)` has radicand `p` (a rational prime; primes come first,
//!     ascending); [`QuadKind::Nested`] is any other radicand.
//!   - `degree = d·2^k`, `id` a unique number (the registry's key for caches).
//! * **Basis**: the monomials θ^e·∏ g_i^{b_i} (e < d, b_i ∈ {0, 1}); the monomial with exponent
//!   `e` and generator bitmask `m` (bit i set ⇔ b_i = 1) has **index `e + d·m`**.
//! * [`Real`] is `Repr::Value { tower, num, den }` — `num` has `tower.degree()` integers over the
//!   basis (a `Coeffs`, which dereferences to `[BigInt]`; inline for degree ≤ 2), `den > 0`
//!   one common denominator, the value is `Σ num[j]·basis[j] / den` (not necessarily in lowest
//!   terms: reduction is lazy) — or `Repr::Invalid(Arc<Error>)`, the result
//!   of an infallible operator that could not be carried out (for example a field past
//!   [`Limits`]). Invalid values propagate through every operation.
//!
//! # What it does
//!
//! * Arithmetic (`arith`, `ops`): Karatsuba-style products over the quadratic levels, the bottom
//!   modulo its monic minimal polynomial, one lazy common denominator per value (the helpers
//!   shared with [`Quadratic`](crate::Quadratic) in `scalar::fraction`); `+` and `−` by value
//!   work in place. Inverses `1/(a + bg) = (a − bg)/(a² − b²r)` down to the extended Euclidean
//!   algorithm at the bottom.
//! * Compositum (`union`): values of two fields are mapped into their compositum, built once
//!   per pair of towers and cached: bottoms equal, one absent, both composita of real
//!   cyclotomic fields (`abelian`: ℚ(θ_lcm) when the conductors share a prime, a primitive
//!   element of the product degree when they are coprime, the degree known first), one a
//!   subfield of the other (`subfield`: a primitive element's bottom records the bottoms it was
//!   built from, with their exact embeddings), or a primitive element (the `poly` module's
//!   `compositum`); generators re-adjoined in canonical
//!   order (primes ascending, then nested), each tested for membership first.
//! * Square roots (`sqrt`): [`Real::sqrt`] denests by the recursion over the top generator
//!   (complete: a root in the field is always found), otherwise denests through a simpler
//!   radicand, otherwise adjoins a new generator over the smallest sub-tower that holds the
//!   value (its generators and those their radicands need). Rationals use primes: √12 = 2√3,
//!   √6 = √2·√3.
//! * Equality is exact across fields; [`Hash`] agrees with it (reduced rational, or the exact
//!   `floor(x·2⁶⁴)` from `approx`); sign, `to_f64`, decimals come from `approx`. Values whose
//!   fields cannot be combined are compared by `compare`: enclosures, then the minimal
//!   polynomial ([`Real::minimal_polynomial`], `minpoly`) and which of its real roots each is.
//!   `Ord` is total: invalid values sort after all numbers, by their errors.
//! * [`Limits`] bound the field degree and the coefficient size; infallible operators that hit
//!   them return an invalid value ([`Real::check`]) that propagates.
//! * User number fields: [`Real::root_of`] (irreducible polynomials; reducible ones are refused
//!   with their factorisation) and [`Real::root_of_factored`] (factors first and uses the
//!   factor that has the chosen root).
//!
//! # Examples
//! ```
//! use exactdq::{Field, Real};
//! let x = Real::sqrt_of(2) + Real::sqrt_of(3);
//! assert_eq!(&x * &x, Real::from(5) + Real::from(2) * Real::sqrt_of(6));
//! let y = Real::sqrt_of(2) + Real::sqrt_of(3) + Real::sqrt_of(5);
//! assert_eq!(y.try_inv()? * &y, Real::from(1));
//! assert_eq!((Real::from(3) + Real::from(2) * Real::sqrt_of(2)).sqrt()?, Real::from(1) + Real::sqrt_of(2));
//! # Ok::<(), exactdq::Error>(())
//! ```
//!
//! Accessors for the other modules (`pub(crate)`): `Real::tower`, `Real::coefficients`,
//! `Real::from_tower_coefficients`, `Real::invalid_error`, `Real::repr`, `Tower::bottom`,
//! `Tower::generators`, `Tower::bottom_degree`, `Tower::degree`, `Tower::id`,
//! `Tower::with_bottom`, `Tower::truncated`, `Tower::rationals`.

mod abelian;
mod api;
mod approx;
mod arith;
mod coeffs;
mod compare;
mod describe;
mod elem;
mod express;
mod interval;
mod limits;
mod minpoly;
mod ops;
mod reduce;
mod root;
mod sqrt;
mod subfield;
mod tower;
mod traits;
mod trig;
mod union;
mod view;

pub use api::Term;
pub(crate) use describe::rational_text;
pub use express::{AngleBasis, AnglePower, AngleTerm, MAX_ANGLE_DEGREE};
pub use limits::Limits;
pub use view::{FieldView, Generator, RealView, RootOf, SquareRoot};

use crate::error::Error;
use num_bigint::BigInt;
use num_rational::BigRational;
use std::sync::Arc;

use super::poly::Poly;

/// An exact real algebraic number: an element of a real number field that is built as values
/// need it (ℚ, ℚ(√2, √3), ℚ(√2)(√(2 + √2)), ℚ(2cos(2π/7)), …).
///
/// Values from different fields combine in their compositum; the user never declares a field.
#[derive(Clone)]
pub struct Real {
    repr: Repr,
}

/// The two states of a [`Real`]: a value in a field, or the error that prevented computing it.
#[derive(Clone)]
pub(crate) enum Repr {
    /// `Σ num[j]·basis[j] / den` in `tower`, `den > 0`, `num.len() == tower.degree()`.
    Value {
        tower: Arc<Tower>,
        num: coeffs::Coeffs,
        den: BigInt,
    },
    /// The operation that produced this value failed with this error.
    Invalid(Arc<Error>),
}

/// A real number field as a tower `B(√r_1)…(√r_k)` over a bottom `B = ℚ` or `ℚ(θ)`.
///
/// Towers are interned: two equal towers are the same `Arc`.
#[derive(Debug)]
pub struct Tower {
    bottom: Option<Bottom>,
    gens: Vec<QuadGen>,
    /// `d`, the degree of the bottom (1 without a bottom).
    bottom_degree: usize,
    /// `d·2^k`.
    degree: usize,
    id: u64,
}

/// The bottom field ℚ(θ) of a tower: θ a real algebraic integer.
#[derive(Clone, Debug)]
pub struct Bottom {
    /// What θ is.
    pub(crate) kind: BottomKind,
    /// The monic integral minimal polynomial of θ, lowest degree first (last entry 1).
    pub(crate) minpoly: Vec<BigInt>,
    /// An isolating interval `(lo, hi)` of θ among the real roots of `minpoly`.
    pub(crate) interval: (BigRational, BigRational),
}

/// What the generator θ of a bottom field is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BottomKind {
    /// θ = 2cos(2π/M), minimal polynomial Ψ_M of degree φ(M)/2.
    Cyclotomic(u64),
    /// θ = lc·α for the `index`-th real root α (ascending, from 0) of the irreducible `poly`
    /// (primitive integral with positive leading coefficient `lc`).
    Root {
        /// The user's polynomial, as given (after making it primitive).
        poly: Poly,
        /// Which real root, counted from the smallest (0).
        index: usize,
        /// For the primitive element of a compositum, what it is made of (see [`Origin`]).
        origin: Origin,
    },
}

/// What the primitive element γ of a compositum ℚ(θ_a, θ_b) is made of: γ = θ_a + k·θ_b, for
/// the generators of the two bottoms it combines (`None` for a user's own root), and the
/// bottoms known to lie in ℚ(γ) with their exact embeddings (`Subfields`).
///
/// It describes the field and does not identify it (the minimal polynomial and the root index
/// do), so any two compare equal: equal fields stay equal whatever they were built from.
#[derive(Clone, Debug, Default)]
pub struct Origin(
    pub(crate) Option<Arc<(BottomKind, BottomKind, i64)>>,
    pub(crate) Subfields,
);

/// The bottoms a compositum's bottom ℚ(γ) was built from — both parts and, transitively,
/// everything they were known to contain — each with θ_part as a polynomial in γ.
///
/// A value over one of them meets a value over ℚ(γ) inside ℚ(γ) itself, by this embedding
/// (`subfield::known_image`), instead of through a new primitive element of ℚ(γ) and its own
/// subfield.
#[derive(Clone, Debug, Default)]
pub(crate) struct Subfields(pub(crate) Arc<Vec<Subfield>>);

/// One bottom contained in a compositum's bottom ℚ(γ).
#[derive(Clone, Debug)]
pub(crate) struct Subfield {
    /// The contained bottom ℚ(θ).
    pub(crate) bottom: Bottom,
    /// θ = `image`(γ), of degree below `[ℚ(γ) : ℚ]`.
    pub(crate) image: Poly,
}

impl PartialEq for Origin {
    fn eq(&self, _: &Origin) -> bool {
        true
    }
}

impl Eq for Origin {}

/// A quadratic generator g = √r > 0 of a tower, over the field below it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct QuadGen {
    /// Prime or nested.
    pub(crate) kind: QuadKind,
    /// The integral coefficients of r over the basis of the field below g.
    pub(crate) radicand: Vec<BigInt>,
}

/// The kind of a quadratic generator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QuadKind {
    /// √p for a rational prime p.
    Prime(u64),
    /// The root of any other radicand (an element of the field below that is not rational).
    Nested,
}

impl Real {
    /// The value's tower, or `None` for an invalid value.
    pub(crate) fn tower(&self) -> Option<&Arc<Tower>> {
        match &self.repr {
            Repr::Value { tower, .. } => Some(tower),
            Repr::Invalid(_) => None,
        }
    }

    /// The numerators over the tower basis and the common denominator (`den > 0`), or `None`
    /// for an invalid value.
    pub(crate) fn coefficients(&self) -> Option<(&[BigInt], &BigInt)> {
        match &self.repr {
            Repr::Value { num, den, .. } => Some((num, den)),
            Repr::Invalid(_) => None,
        }
    }

    /// The error an invalid value carries, or `None` for a valid one.
    pub(crate) fn invalid_error(&self) -> Option<&Arc<Error>> {
        match &self.repr {
            Repr::Value { .. } => None,
            Repr::Invalid(e) => Some(e),
        }
    }

    /// The value `Σ num[j]·basis[j] / den` of `tower`.
    ///
    /// `num` must have `tower.degree()` entries and `den` must be non-zero (a negative `den`
    /// is moved into the numerators). Violations give an invalid value, never a panic.
    pub(crate) fn from_tower_coefficients(
        tower: Arc<Tower>,
        num: Vec<BigInt>,
        den: BigInt,
    ) -> Real {
        use num_traits::{Signed as _, Zero as _};
        if num.len() != tower.degree || den.is_zero() {
            return Real::invalid(Error::Internal {
                what: format!(
                    "a value with {} coefficients and denominator {den} in a field of degree {}",
                    num.len(),
                    tower.degree
                ),
            });
        }
        if den.is_negative() {
            let num: Vec<BigInt> = num.into_iter().map(|n| -n).collect();
            return Real::raw(tower, num, -den);
        }
        Real::raw(tower, num, den)
    }

    /// A value from its parts, trusting the invariants.
    pub(crate) fn raw(tower: Arc<Tower>, num: impl Into<coeffs::Coeffs>, den: BigInt) -> Real {
        Real {
            repr: Repr::Value {
                tower,
                num: num.into(),
                den,
            },
        }
    }

    /// The invalid value carrying `e`.
    pub(crate) fn invalid(e: Error) -> Real {
        Real {
            repr: Repr::Invalid(Arc::new(e)),
        }
    }

    /// The representation.
    pub(crate) fn repr(&self) -> &Repr {
        &self.repr
    }
}

impl Tower {
    /// The bottom field's generator, if there is one.
    pub(crate) fn bottom(&self) -> Option<&Bottom> {
        self.bottom.as_ref()
    }

    /// The quadratic generators, lowest first.
    pub(crate) fn generators(&self) -> &[QuadGen] {
        &self.gens
    }

    /// The degree `d` of the bottom (1 for ℚ).
    pub(crate) fn bottom_degree(&self) -> usize {
        self.bottom_degree
    }

    /// The degree of the field over ℚ, `d·2^k`: the length of the numerator vectors.
    pub(crate) fn degree(&self) -> usize {
        self.degree
    }

    /// The tower's unique number (stable for the life of the process).
    pub(crate) fn id(&self) -> u64 {
        self.id
    }
}

#[cfg(test)]
mod tests;

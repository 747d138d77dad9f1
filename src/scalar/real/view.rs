//! A read-only view of a [`Real`]'s representation: its coefficients over its field's basis,
//! and that field's generators with their defining data. The presentation layer
//! (`formula::real`) writes a value from this view alone; the numeric work it needs (a square
//! inside a sub-field, the generator's value, the count of real roots) is done here.

use super::{Bottom, BottomKind, QuadGen, QuadKind, Real, Repr, Tower};
use crate::scalar::poly::real_root_intervals;
use crate::scalar::{Rational, Ring, Signed, ToF64};
use num_bigint::BigInt;
use num_traits::{One, Zero};
use std::cmp::Ordering;
use std::sync::Arc;

/// A valid [`Real`] as stored: `Σ numerators[j]·basis[j] / denominator` over the basis of its
/// [`FieldView`] (see [`Real::view`]).
///
/// # Examples
/// ```
/// use exactdq::Real;
/// let x = Real::rational(1, 2) + Real::sqrt_of(3);
/// let v = x.view().expect("a valid value");
/// assert_eq!(v.field().square_roots().len(), 1);
/// assert_eq!(v.field().square_roots()[0].prime(), Some(3));
/// let over = |c: &num_bigint::BigInt| format!("{c}/{}", v.denominator());
/// let terms: Vec<String> = v.numerators().iter().map(over).collect();
/// assert_eq!(terms, ["1/2", "2/2"]); // 1/2 + (2/2)·√3, not reduced
/// ```
#[derive(Clone, Copy, Debug)]
pub struct RealView<'a> {
    tower: &'a Arc<Tower>,
    num: &'a [BigInt],
    den: &'a BigInt,
}

/// The field of a [`RealView`]: a bottom ℚ or ℚ(θ) ([`FieldView::generator`]), then square
/// roots √r₁, √r₂, … each over the field below it ([`FieldView::square_roots`]).
///
/// The basis is θ^e·∏ √r_i^{b_i} (e below [`FieldView::bottom_degree`], each b_i 0 or 1); the
/// basis element with exponent `e` and square-root mask `m` (bit i set: √r_i is a factor) has
/// index `e + bottom_degree·m`.
#[derive(Clone, Copy, Debug)]
pub struct FieldView<'a> {
    tower: &'a Arc<Tower>,
}

/// What the bottom generator θ of a field is.
#[derive(Clone, Copy, Debug)]
pub enum Generator<'a> {
    /// θ = 2cos(2π/n).
    Cyclotomic(u64),
    /// θ = lc·α for a real root α of a polynomial (see [`RootOf`]).
    Root(RootOf<'a>),
}

/// The bottom generator θ = lc·α, α the [`RootOf::index`]-th real root (from the smallest, 0)
/// of the irreducible polynomial [`RootOf::polynomial`] with leading coefficient lc.
#[derive(Clone, Copy, Debug)]
pub struct RootOf<'a> {
    kind: &'a BottomKind,
}

/// A square root √r of a field, over the field below it.
#[derive(Clone, Copy, Debug)]
pub struct SquareRoot<'a> {
    generator: &'a QuadGen,
}

impl Real {
    /// The value's representation, read-only; `None` for an invalid value.
    #[must_use]
    pub fn view(&self) -> Option<RealView<'_>> {
        match self.repr() {
            Repr::Value { tower, num, den } => Some(RealView { tower, num, den }),
            Repr::Invalid(_) => None,
        }
    }
}

impl<'a> RealView<'a> {
    /// The numerators over the field's basis (one per basis element).
    #[must_use]
    pub fn numerators(&self) -> &'a [BigInt] {
        self.num
    }

    /// The common denominator (positive; the value need not be in lowest terms).
    #[must_use]
    pub fn denominator(&self) -> &'a BigInt {
        self.den
    }

    /// The field the value is stored in.
    #[must_use]
    pub fn field(&self) -> FieldView<'a> {
        FieldView { tower: self.tower }
    }
}

impl<'a> FieldView<'a> {
    fn bottom(&self) -> Option<&'a Bottom> {
        self.tower.bottom()
    }

    /// The bottom generator θ, or `None` when the bottom is ℚ.
    #[must_use]
    pub fn generator(&self) -> Option<Generator<'a>> {
        self.bottom().map(|b| Generator::of(&b.kind))
    }

    /// The monic integral minimal polynomial of θ, lowest degree first (empty without θ).
    #[must_use]
    pub fn minimal_polynomial(&self) -> &'a [BigInt] {
        self.bottom().map_or(&[], |b| &b.minpoly)
    }

    /// The degree d of the bottom over ℚ (1 for ℚ).
    #[must_use]
    pub fn bottom_degree(&self) -> usize {
        self.tower.bottom_degree()
    }

    /// The square roots, lowest first.
    #[must_use]
    pub fn square_roots(&self) -> Vec<SquareRoot<'a>> {
        self.tower
            .generators()
            .iter()
            .map(|generator| SquareRoot { generator })
            .collect()
    }

    /// Whether the two fields have the same bottom generator (the same θ).
    #[must_use]
    pub fn same_generator(&self, other: &FieldView<'_>) -> bool {
        match (self.bottom(), other.bottom()) {
            (Some(a), Some(b)) => a.kind == b.kind && a.minpoly == b.minpoly,
            (None, None) => true,
            _ => false,
        }
    }

    /// θ/`den` rounded to the nearest `f64` (NaN without θ or when the bottom cannot be built).
    #[must_use]
    pub fn generator_to_f64(&self, den: &BigInt) -> f64 {
        self.tower
            .truncated(0, "rendering")
            .map_or(f64::NAN, |bottom| {
                let mut unit = vec![BigInt::zero(); bottom.degree()];
                if let Some(x) = unit.get_mut(1) {
                    *x = BigInt::one();
                }
                Real::from_tower_coefficients(bottom, unit, den.clone()).to_f64()
            })
    }

    /// B²·r_i for the element B = `num/den` of the field below the square root √r_i (index
    /// `i`), with the sign of B: `(sign, numerators, denominator)` over the basis of that
    /// field, not reduced. `None` when that field cannot be built or the product leaves it.
    #[must_use]
    pub fn square_times_radicand(
        &self,
        i: usize,
        num: &[BigInt],
        den: &BigInt,
    ) -> Option<(Ordering, Vec<BigInt>, BigInt)> {
        let r = &self.tower.generators().get(i)?.radicand;
        let below = self.tower.truncated(i, "rendering").ok()?;
        let bv = Real::from_tower_coefficients(below.clone(), num.to_vec(), den.clone());
        let rv = Real::from_tower_coefficients(below.clone(), r.clone(), BigInt::one());
        let b2r = bv.mul_ref(&bv).mul_ref(&rv);
        let (tower, (n2, d2)) = (b2r.tower()?, b2r.coefficients()?);
        if !Arc::ptr_eq(tower, &below) {
            return None;
        }
        Some((bv.sign(), n2.to_vec(), d2.clone()))
    }
}

impl<'a> Generator<'a> {
    fn of(kind: &'a BottomKind) -> Generator<'a> {
        match kind {
            BottomKind::Cyclotomic(n) => Generator::Cyclotomic(*n),
            BottomKind::Root { .. } => Generator::Root(RootOf { kind }),
        }
    }
}

impl<'a> RootOf<'a> {
    fn parts_of(&self) -> Option<(&'a crate::scalar::poly::Poly, usize, &'a super::Origin)> {
        match self.kind {
            BottomKind::Root {
                poly,
                index,
                origin,
            } => Some((poly, *index, origin)),
            BottomKind::Cyclotomic(_) => None,
        }
    }

    /// The polynomial, primitive and integral, lowest degree first.
    #[must_use]
    pub fn polynomial(&self) -> Vec<BigInt> {
        self.parts_of()
            .map(|(p, _, _)| p.primitive_ints().1)
            .unwrap_or_default()
    }

    /// The polynomial's leading coefficient as stored.
    #[must_use]
    pub fn leading(&self) -> Rational {
        self.parts_of()
            .map_or_else(Rational::zero, |(p, _, _)| p.leading())
    }

    /// Which real root of the polynomial, from the smallest (0).
    #[must_use]
    pub fn index(&self) -> usize {
        self.parts_of().map_or(0, |(_, i, _)| i)
    }

    /// How many real roots the polynomial has (all of them for the generator of a compositum
    /// of real cyclotomic fields, which is totally real).
    #[must_use]
    pub fn real_roots(&self) -> usize {
        self.parts_of().map_or(0, |(p, _, _)| {
            if super::abelian::signature(self.kind).is_some() {
                p.degree().unwrap_or(0)
            } else {
                real_root_intervals(p).len()
            }
        })
    }

    /// For the generator of a compositum of real cyclotomic fields, the conductors of its
    /// components, pairwise coprime and ascending (`[7, 9]` for ℚ(2cos(2π/7), 2cos(2π/9)));
    /// `None` for a user's own root or a compositum with one.
    #[must_use]
    pub fn conductors(&self) -> Option<Vec<u64>> {
        super::abelian::signature(self.kind)
    }

    /// For the generator γ of a compositum of real cyclotomic fields, γ = Σ c·2cos(2π/m) as the
    /// pairs `(m, c)` (the cosines of its components, or of divisors of them); `None` for a
    /// user's own root or a compositum with one.
    #[must_use]
    pub fn cyclotomic_form(&self) -> Option<Vec<(u64, i64)>> {
        super::abelian::signature(self.kind)?;
        super::abelian::linear_form(self.kind)?
            .into_iter()
            .map(|(m, c)| i64::try_from(c).ok().map(|c| (m, c)))
            .collect()
    }

    /// For the primitive element γ = θ_a + k·θ_b of a compositum, `(θ_a, θ_b, k)`; `None` for
    /// a user's own root.
    #[must_use]
    pub fn parts(&self) -> Option<(Generator<'a>, Generator<'a>, i64)> {
        let (_, _, origin) = self.parts_of()?;
        let (a, b, k) = &**origin.0.as_ref()?;
        Some((Generator::of(a), Generator::of(b), *k))
    }
}

impl<'a> SquareRoot<'a> {
    /// `Some(p)` for √p with p a rational prime; `None` for a nested root.
    #[must_use]
    pub fn prime(&self) -> Option<u64> {
        match self.generator.kind {
            QuadKind::Prime(p) => Some(p),
            QuadKind::Nested => None,
        }
    }

    /// The radicand r: integral coefficients over the basis of the field below √r.
    #[must_use]
    pub fn radicand(&self) -> &'a [BigInt] {
        &self.generator.radicand
    }
}

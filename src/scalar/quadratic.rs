//! ℚ(√D): numbers `a + b√D` with `a`, `b` rational, for a square-free integer `D > 1`.
//!
//! # Representation
//! A value is three big integers, `(a + b√D) / den` with `den > 0`: **one common denominator per
//! value** instead of two separate fractions. Arithmetic is *lazy*: `×` multiplies denominators
//! and `+` of values with the same denominator just adds numerators, neither computes a gcd.
//! Reduction to lowest terms happens where it pays:
//! [`Ring::normalize_many`] (called by the algebra after every quaternion and dual quaternion
//! product) brings a whole group of coefficients to one shared, reduced denominator with a single
//! gcd chain; [`Quadratic::reduce`] does the same for one value, and inversion, printing and
//! hashing use the reduced form. Equality is exact whatever the representation (`==` compares
//! by value), and [`Hash`] agrees with it.
//!
//! The radicand is a const parameter, so mixing ℚ(√2) and ℚ(√3) is a compile-time error, not a
//! run-time surprise; fields chosen at run time (and their composita) are the general scalar's
//! job.

use super::accumulate;
use super::fraction::{CommonDenominator, divide_exact_word, normalize_group, reduce_group};
use super::rational::Rational;
use super::round::ratio_to_f64;
use super::square_free::square_free_part;
use super::trig::cos_sin_in;
use super::{Field, Ring, Signed, Sqrt, ToF64, Trig};
use crate::error::{Error, Result};
use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_traits::{One, Signed as _, Zero};
use std::cmp::Ordering;
use std::hash::{Hash, Hasher};

/// An element `a + b√D` of the real quadratic field ℚ(√D).
///
/// `D` must be a square-free integer greater than 1 ([`Quadratic::check_radicand`] says why
/// another value is refused). Values with `b = 0` are rationals and exist for every `D`.
///
/// # Examples
/// ```
/// use exactdq::{Q3, rational};
/// let s = Q3::sqrt_d(); // √3
/// let x = Q3::new(rational(1, 3), rational(1, 1)); // 1/3 + √3
/// assert_eq!(&s * &s, Q3::from(rational(3, 1)));
/// assert_eq!(x.rational_part(), rational(1, 3));
/// assert_eq!(x.surd_part(), rational(1, 1));
/// ```
#[derive(Clone, Debug)]
pub struct Quadratic<const D: i64> {
    a: BigInt,
    b: BigInt,
    den: BigInt,
}

/// ℚ(√3), the field of the paper's example.
pub type Q3 = Quadratic<3>;

/// # Construction
impl<const D: i64> Quadratic<D> {
    /// Whether `D` defines a real quadratic field: `Ok` for square-free `D > 1`, otherwise an
    /// [`Error::InvalidRadicand`] that says why and what to use instead.
    ///
    /// # Examples
    /// ```
    /// use exactdq::Quadratic;
    /// assert!(Quadratic::<5>::check_radicand().is_ok());
    /// let e = Quadratic::<8>::check_radicand().unwrap_err().to_string();
    /// assert!(e.contains("ℚ(√2)"), "{e}");
    /// ```
    pub fn check_radicand() -> Result<()> {
        let reason = if D == 0 || D == 1 {
            format!("√{D} = {D} is rational; use Rational")
        } else if D < 0 {
            format!(
                "√{D} is not a real number; exactdq's fields are real (ordered, with exact signs and f64 values)"
            )
        } else {
            let (k, m) = square_free_part(&BigInt::from(D));
            if m.is_one() {
                format!("{D} = {k}², so √{D} = {k} is rational; use Rational")
            } else if !k.is_one() {
                format!("{D} = {k}²·{m} is not square-free; use ℚ(√{m}), where √{D} = {k}√{m}")
            } else {
                return Ok(());
            }
        };
        Err(Error::InvalidRadicand { d: D, reason })
    }

    /// The radicand `D`.
    pub fn radicand() -> i64 {
        D
    }

    /// `a + b√D`.
    ///
    /// # Panics
    /// **Panics if `b ≠ 0` and `D` is not a valid radicand** (see [`Self::check_radicand`]).
    /// Use [`Self::try_new`] when `D` or the values come from users.
    pub fn new(a: Rational, b: Rational) -> Self {
        match Self::try_new(a, b) {
            Ok(x) => x,
            Err(e) => panic!("{e}"),
        }
    }

    /// `a + b√D`, or an error when `b ≠ 0` and `D` is not a valid radicand.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Quadratic, rational};
    /// assert!(Quadratic::<4>::try_new(rational(1, 1), rational(1, 1)).is_err());
    /// assert!(Quadratic::<4>::try_new(rational(1, 2), rational(0, 1)).is_ok()); // a rational
    /// ```
    pub fn try_new(a: Rational, b: Rational) -> Result<Self> {
        if !b.is_zero() {
            Self::check_radicand()?;
        }
        // (p/q + r/s·√D) = (p·s + r·q·√D)/(q·s), then reduced
        let (p, q) = a.into_raw();
        let (r, s) = b.into_raw();
        let mut x = if q == s {
            Quadratic { a: p, b: r, den: q }
        } else {
            Quadratic {
                a: p * &s,
                b: r * &q,
                den: q * s,
            }
        };
        x.reduce();
        Ok(x)
    }

    /// `√D` itself.
    ///
    /// # Panics
    /// **Panics if `D` is not a valid radicand.** Use [`Self::try_sqrt_d`] otherwise.
    pub fn sqrt_d() -> Self {
        Self::new(Rational::zero(), Rational::one())
    }

    /// `√D`, or an error when `D` is not a valid radicand.
    pub fn try_sqrt_d() -> Result<Self> {
        Self::try_new(Rational::zero(), Rational::one())
    }

    fn from_parts_unreduced(a: BigInt, b: BigInt, den: BigInt) -> Self {
        Quadratic { a, b, den }
    }

    /// Whether a dual-quaternion product of `a` and `b` can be summed in machine words
    /// (`accumulate`): a real quadratic field, and one denominator shared by each operand's
    /// eight coefficients (normalized dual quaternions).
    fn summable(a: &[&Self; 8], b: &[&Self; 8]) -> bool {
        let shared = |v: &[&Self; 8]| v.iter().all(|x| x.den == v[0].den);
        D > 0 && shared(a) && shared(b)
    }
}

/// # Parts and field operations
impl<const D: i64> Quadratic<D> {
    /// The rational part `a` of `a + b√D`, reduced.
    pub fn rational_part(&self) -> Rational {
        Rational::new(self.a.clone(), self.den.clone())
    }

    /// The coefficient `b` of `√D` in `a + b√D`, reduced.
    pub fn surd_part(&self) -> Rational {
        Rational::new(self.b.clone(), self.den.clone())
    }

    /// Whether the value is rational (`b = 0`).
    pub fn is_rational(&self) -> bool {
        self.b.is_zero()
    }

    /// The Galois conjugate `a − b√D`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Q3, rational};
    /// let x = Q3::new(rational(1, 2), rational(1, 1));
    /// assert_eq!(x.conjugate(), Q3::new(rational(1, 2), rational(-1, 1)));
    /// ```
    pub fn conjugate(&self) -> Self {
        Quadratic {
            a: self.a.clone(),
            b: -&self.b,
            den: self.den.clone(),
        }
    }

    /// The field norm `(a + b√D)(a − b√D) = a² − D·b²`, a rational.
    ///
    /// # Examples
    /// ```
    /// use exactdq::{Q3, rational};
    /// assert_eq!(Q3::new(rational(2, 1), rational(1, 1)).norm(), rational(1, 1));
    /// ```
    pub fn norm(&self) -> Rational {
        let n = &self.a * &self.a - &self.b * &self.b * D;
        Rational::new(n, &self.den * &self.den)
    }

    /// Brings the value to lowest terms: `gcd(a, b, den) = 1`. Values are equal whether or not
    /// they are reduced; this only makes the numbers smaller.
    pub fn reduce(&mut self) {
        reduce_group(std::slice::from_mut(self));
    }

    /// The value in lowest terms.
    pub fn reduced(mut self) -> Self {
        self.reduce();
        self
    }

    /// Numerators and common denominator `(a, b, den)` of `(a + b√D)/den`, in lowest terms.
    pub fn to_integers(&self) -> (BigInt, BigInt, BigInt) {
        let r = self.clone().reduced();
        (r.a, r.b, r.den)
    }

    /// The size of the value: the largest bit length among numerators and denominator (reduced).
    pub fn bits(&self) -> u64 {
        let (a, b, d) = self.to_integers();
        a.bits().max(b.bits()).max(d.bits())
    }
}

impl<const D: i64> From<Rational> for Quadratic<D> {
    fn from(r: Rational) -> Self {
        let (a, den) = r.into_raw();
        Quadratic {
            a,
            b: BigInt::zero(),
            den,
        }
    }
}

impl<const D: i64> From<i64> for Quadratic<D> {
    fn from(n: i64) -> Self {
        Quadratic {
            a: BigInt::from(n),
            b: BigInt::zero(),
            den: BigInt::one(),
        }
    }
}

// ---------------------------------------------------------------- equality, hashing, order

impl<const D: i64> PartialEq for Quadratic<D> {
    /// Exact equality by value, whatever the representation.
    fn eq(&self, other: &Self) -> bool {
        if self.den == other.den {
            self.a == other.a && self.b == other.b
        } else {
            // a1/n1 = a2/n2 and b1/n1 = b2/n2
            &self.a * &other.den == &other.a * &self.den
                && &self.b * &other.den == &other.b * &self.den
        }
    }
}

impl<const D: i64> Eq for Quadratic<D> {}

impl<const D: i64> Hash for Quadratic<D> {
    /// Hashes the reduced form, so that equal values hash equally.
    fn hash<H: Hasher>(&self, state: &mut H) {
        let (a, b, den) = self.to_integers();
        a.hash(state);
        b.hash(state);
        den.hash(state);
    }
}

impl<const D: i64> PartialOrd for Quadratic<D> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl<const D: i64> Ord for Quadratic<D> {
    /// The exact order of the real numbers, decided without floating point.
    fn cmp(&self, other: &Self) -> Ordering {
        (self - other).sign()
    }
}

// ---------------------------------------------------------------- arithmetic

impl<const D: i64> Zero for Quadratic<D> {
    fn zero() -> Self {
        Quadratic {
            a: BigInt::zero(),
            b: BigInt::zero(),
            den: BigInt::one(),
        }
    }
    fn is_zero(&self) -> bool {
        self.a.is_zero() && self.b.is_zero()
    }
}

impl<const D: i64> One for Quadratic<D> {
    fn one() -> Self {
        Quadratic {
            a: BigInt::one(),
            b: BigInt::zero(),
            den: BigInt::one(),
        }
    }
}

/// `x·m` for a big integer and a machine integer, skipping the work for `m = 1`.
fn times(x: &BigInt, m: i64) -> BigInt {
    if m == 1 { x.clone() } else { x * m }
}

// (a1 + b1√D)/n1 + (a2 + b2√D)/n2: with equal denominators just add the numerators;
// otherwise bring both over lcm(n1, n2).
macro_rules! add_like {
    ($imp:ident, $method:ident, $op:tt) => {
        impl<'a, 'b, const D: i64> std::ops::$imp<&'b Quadratic<D>> for &'a Quadratic<D> {
            type Output = Quadratic<D>;
            fn $method(self, rhs: &'b Quadratic<D>) -> Quadratic<D> {
                if self.den == rhs.den {
                    return Quadratic::from_parts_unreduced(
                        &self.a $op &rhs.a,
                        &self.b $op &rhs.b,
                        self.den.clone(),
                    );
                }
                let g = self.den.gcd(&rhs.den);
                let (l, r) = if g.is_one() {
                    (rhs.den.clone(), self.den.clone())
                } else {
                    (&rhs.den / &g, &self.den / &g)
                };
                Quadratic::from_parts_unreduced(
                    &self.a * &l $op &rhs.a * &r,
                    &self.b * &l $op &rhs.b * &r,
                    &self.den * &l,
                )
            }
        }
    };
}
add_like!(Add, add, +);
add_like!(Sub, sub, -);

// (a1 + b1√D)(a2 + b2√D) / (n1·n2) = (a1·a2 + D·b1·b2 + (a1·b2 + a2·b1)√D) / (n1·n2)
impl<'b, const D: i64> std::ops::Mul<&'b Quadratic<D>> for &Quadratic<D> {
    type Output = Quadratic<D>;
    fn mul(self, rhs: &'b Quadratic<D>) -> Quadratic<D> {
        let den = if self.den.is_one() {
            rhs.den.clone()
        } else if rhs.den.is_one() {
            self.den.clone()
        } else {
            &self.den * &rhs.den
        };
        let (a, b) = match (self.b.is_zero(), rhs.b.is_zero()) {
            (true, true) => (&self.a * &rhs.a, BigInt::zero()),
            (true, false) => (&self.a * &rhs.a, &self.a * &rhs.b),
            (false, true) => (&self.a * &rhs.a, &self.b * &rhs.a),
            (false, false) => (
                &self.a * &rhs.a + times(&(&self.b * &rhs.b), D),
                &self.a * &rhs.b + &self.b * &rhs.a,
            ),
        };
        Quadratic::from_parts_unreduced(a, b, den)
    }
}

impl<const D: i64> std::ops::Neg for &Quadratic<D> {
    type Output = Quadratic<D>;
    fn neg(self) -> Quadratic<D> {
        Quadratic::from_parts_unreduced(-&self.a, -&self.b, self.den.clone())
    }
}

forward_binop!([const D: i64] Quadratic<D>, Quadratic<D>, Add, add, AddAssign, add_assign;);
forward_binop!([const D: i64] Quadratic<D>, Quadratic<D>, Sub, sub, SubAssign, sub_assign;);
forward_binop!([const D: i64] Quadratic<D>, Quadratic<D>, Mul, mul, MulAssign, mul_assign;);
forward_neg!([const D: i64] Quadratic<D>;);

// ---------------------------------------------------------------- the scalar traits

impl<const D: i64> Ring for Quadratic<D> {
    fn from_i64(n: i64) -> Self {
        Self::from(n)
    }
    fn from_rational(r: &Rational) -> Self {
        Self::from(r.clone())
    }
    fn is_exact() -> bool {
        true
    }

    fn mul_ref(&self, rhs: &Self) -> Self {
        self * rhs
    }

    /// Sums the products into one buffer per numerator (the accumulator of
    /// `scalar::accumulate`) when every left operand carries one denominator and every right
    /// operand another (the coefficients of two normalized quaternions), so no intermediate
    /// value is allocated; the denominator is their product. Otherwise multiplies and adds one product at a time.
    fn sum_of_products(terms: &[(&Self, &Self, bool)]) -> Self {
        let Some(&(x0, y0, _)) = terms.first() else {
            return Self::zero();
        };
        // (D > 1 for every value with a surd part; other D only hold rationals)
        let shared = D > 0
            && terms
                .iter()
                .all(|(x, y, _)| x.den == x0.den && y.den == y0.den);
        if !shared {
            return super::fold_products(terms);
        }
        let (a, b) = accumulate::quadratic_sum(
            terms.len(),
            |i| {
                let (x, y, neg) = terms[i];
                ([&x.a, &x.b], [&y.a, &y.b], neg)
            },
            D.unsigned_abs(),
        );
        let den = if x0.den.is_one() {
            y0.den.clone()
        } else if y0.den.is_one() {
            x0.den.clone()
        } else {
            &x0.den * &y0.den
        };
        Quadratic::from_parts_unreduced(a, b, den)
    }

    /// With one denominator shared by each operand's eight coefficients (normalized dual
    /// quaternions), the whole product is summed, reduced and divided in machine words
    /// (`accumulate::dual_quaternion_product`); otherwise the algebra's formula.
    fn dual_quaternion_product(a: [&Self; 8], b: [&Self; 8]) -> Option<[Self; 8]> {
        if !Self::summable(&a, &b) {
            return None;
        }
        let (nums, den) = accumulate::dual_quaternion_product(
            &a.map(|x| [&x.a, &x.b]),
            &a[0].den,
            &b.map(|y| [&y.a, &y.b]),
            &b[0].den,
            D.unsigned_abs(),
        );
        Some(nums.map(|[p, q]| Quadratic::from_parts_unreduced(p, q, den.clone())))
    }

    /// The same product, written into the owned operand's integers.
    fn dual_quaternion_product_into(
        other: [&Self; 8],
        owned: [&mut Self; 8],
        owned_on_left: bool,
    ) -> bool {
        let product = {
            let mine: [&Self; 8] = owned.each_ref().map(|x| &**x);
            if !Self::summable(&mine, &other) {
                return false;
            }
            let (a, b) = if owned_on_left {
                (mine, other)
            } else {
                (other, mine)
            };
            accumulate::dual_quaternion_sums(
                &a.map(|x| [&x.a, &x.b]),
                &a[0].den,
                &b.map(|y| [&y.a, &y.b]),
                &b[0].den,
                D.unsigned_abs(),
            )
        };
        product.write(owned.map(|x| {
            let Quadratic { a, b, den } = x;
            (a, b, den)
        }));
        true
    }

    /// `3 + 2·√2`, `-1/2·√3`.
    fn describe(&self) -> String {
        use crate::scalar::real::rational_text as text;
        let (a, b) = (self.rational_part(), self.surd_part());
        match (a.is_zero(), b.is_zero()) {
            (_, true) => text(&a),
            (true, false) => format!("{}·√{D}", text(&b)),
            (false, false) if b.is_negative() => format!("{} - {}·√{D}", text(&a), text(&-b)),
            _ => format!("{} + {}·√{D}", text(&a), text(&b)),
        }
    }

    /// Brings the values to **one shared denominator** and cancels common factors: afterwards
    /// all carry the same `den`. Sums of products of such values then need no gcd at all, which
    /// is what makes long exact chains fast.
    ///
    /// While the denominator fits in a machine word the result is in lowest terms (a gcd in
    /// machine words). Beyond that, a full gcd of big integers would dominate the cost of a chain
    /// of products, so only common factors made of primes below 100 are cancelled, using only
    /// remainders by machine words. Values are exact and equal either way (`==` and `Hash` go by
    /// value); [`Quadratic::reduce`] always reaches lowest terms.
    fn normalize_many(values: &mut [Self]) {
        normalize_group(values);
    }
}

impl<const D: i64> CommonDenominator for Quadratic<D> {
    fn den(&self) -> &BigInt {
        &self.den
    }
    fn numerators(&self) -> impl Iterator<Item = &BigInt> {
        [&self.a, &self.b].into_iter()
    }
    fn rescale(&mut self, f: &BigInt) {
        self.a *= f;
        self.b *= f;
        self.den *= f;
    }
    fn divide(&mut self, g: &BigInt) {
        self.a /= g;
        self.b /= g;
        self.den /= g;
    }
    fn divide_word(&mut self, g: u64) {
        divide_exact_word(&mut self.a, g);
        divide_exact_word(&mut self.b, g);
        divide_exact_word(&mut self.den, g);
    }
    fn set_zero_den(&mut self, den: &BigInt) {
        self.den = den.clone();
    }
}

impl<const D: i64> Field for Quadratic<D> {
    /// `1/(a + b√D) = (a − b√D)/(a² − D·b²)`; zero has no inverse.
    fn try_inv(&self) -> Result<Self> {
        if self.is_zero() {
            return Err(Error::DivisionByZero {
                what: format!("1/0 (0 in ℚ(√{D}) has no inverse)"),
            });
        }
        // ((a + b√D)/n)⁻¹ = n(a − b√D)/(a² − D b²); a² − D b² ≠ 0 as D is not a square
        let norm = &self.a * &self.a - times(&(&self.b * &self.b), D);
        let mut r =
            Quadratic::from_parts_unreduced(&self.den * &self.a, -(&self.den * &self.b), norm);
        if r.den.is_negative() {
            r = Quadratic::from_parts_unreduced(-r.a, -r.b, -r.den);
        }
        r.reduce();
        Ok(r)
    }
}

impl<const D: i64> Signed for Quadratic<D> {
    /// The exact sign of `a + b√D`: when `a` and `b` have opposite signs, compares `a²` with
    /// `D·b²` in integers.
    fn sign(&self) -> Ordering {
        let sa = self.a.sign();
        let sb = self.b.sign();
        let ord = |s: Sign| match s {
            Sign::Minus => Ordering::Less,
            Sign::NoSign => Ordering::Equal,
            Sign::Plus => Ordering::Greater,
        };
        if sb == Sign::NoSign || sa == sb {
            return ord(sa);
        }
        if sa == Sign::NoSign {
            return ord(sb);
        }
        // opposite signs: the larger of |a| and |b|√D wins
        if &self.a * &self.a > times(&(&self.b * &self.b), D) {
            ord(sa)
        } else {
            ord(sb)
        }
    }
}

mod functions;

#[cfg(test)]
mod tests;

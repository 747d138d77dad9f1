//! Univariate polynomials over ℚ, for the number-field scalar.
//!
//! [`Poly`] is a dense polynomial with [`BigRational`] coefficients, lowest degree first, with no
//! trailing zeros (the zero polynomial has no coefficients). On top of the field arithmetic
//! (`+ − ×`, [`Poly::div_rem`], [`Poly::gcd`], [`Poly::xgcd`], [`Poly::inverse_mod`],
//! [`Poly::resultant`]) the module gives
//!
//! * square-free decomposition ([`Poly::squarefree_part`], [`Poly::squarefree_factorization`]);
//! * real roots: isolating intervals ([`real_root_intervals`]), refinement ([`refine`]), exact
//!   signs ([`sign_at`]), a root bound ([`cauchy_bound`]);
//! * factorisation over ℚ by Zassenhaus' algorithm ([`factor`], [`is_irreducible`]);
//! * square roots in a number field ℚ\[t\]/(f) by Trager's norm method ([`sqrt_mod`]);
//! * a primitive element of the compositum of two real algebraic numbers ([`compositum`]).
//!
//! # How
//! | task | method | file |
//! |---|---|---|
//! | `×`, `div_rem` | integer arithmetic on a common denominator (one gcd per coefficient) | `arith.rs` |
//! | `resultant`, `inverse_mod` | word-size primes + CRT, the number of primes fixed by Hadamard's bound | `modres.rs` |
//! | `gcd`, `xgcd`, square-free parts | Euclid over ℚ, Yun | `gcd.rs` |
//! | real roots | Descartes' rule with bisection (Vincent–Collins–Akritas) on the primitive integer form, `p(2ᵇx)` in (0, 1) | `roots.rs` |
//! | refinement | Newton steps on a dyadic grid, each checked by exact signs, bisection otherwise (quadratic convergence) | `roots.rs` |
//! | factoring mod p | distinct-degree, Cantor–Zassenhaus equal-degree (`u64`) | `modp.rs` |
//! | lifting | quadratic Hensel lifting on a balanced factor tree | `hensel.rs` |
//! | over ℚ | good prime (fewest factors of up to 8 primes, degree sets intersected), Mignotte bound, recombination with constant-term and trace tests, trial division in ℤ\[x\] | `factor.rs` |
//! | square roots mod f | Trager: square-free norm, its factors reduced mod `x² − s` over the field, result checked | `trager.rs` |
//! | compositum | `γ = α + kβ` with square-free `Res_y(f(y), g(x − ky))`, β by the rational univariate representation | `compositum.rs` |
//!
//! Everything is exact. Every loop is bounded (by the degree, by a root-separation bound, or by
//! the limits in force, [`Limits`](crate::scalar::Limits)), so no input makes these functions
//! run forever; what would pass a limit is an [`Error::LimitExceeded`](crate::Error::LimitExceeded).

mod arith;
mod compositum;
mod factor;
mod gcd;
mod hensel;
mod modp;
mod modres;
mod roots;
mod trager;
mod zpoly;

#[cfg(test)]
mod examples;
#[cfg(test)]
mod tests;

pub use compositum::compositum;
pub use factor::factor;
#[cfg(test)]
pub(crate) use factor::{factor_with_limits, is_irreducible};
pub(crate) use modp::Zp;
pub(crate) use modres::{large_primes, reduce as reduce_mod};
pub use roots::{RootInterval, real_root_intervals, sign_at};
#[cfg(test)]
pub(crate) use roots::{cauchy_bound, count_real_roots, refine};
pub use trager::sqrt_mod;
pub(crate) use zpoly::zx_mul;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt;

/// A polynomial in one variable with rational coefficients.
///
/// Coefficients are stored lowest degree first, without trailing zeros, so equal polynomials
/// have equal representations and `==` is equality of polynomials.
///
/// ```
/// use exactdq::scalar::Poly;
/// let p = Poly::from_ints(&[-2, 0, 0, 1]); // x³ − 2
/// assert_eq!(p.degree(), Some(3));
/// assert_eq!(p.to_string(), "x^3 - 2");
/// let q = &p * &p;
/// assert_eq!(q, Poly::from_ints(&[4, 0, 0, -4, 0, 0, 1])); // x⁶ − 4x³ + 4
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct Poly {
    c: Vec<BigRational>,
}

impl Poly {
    /// The zero polynomial.
    #[must_use]
    pub fn zero() -> Poly {
        Poly { c: Vec::new() }
    }

    /// The constant polynomial 1.
    #[must_use]
    pub fn one() -> Poly {
        Poly::constant(BigRational::one())
    }

    /// The polynomial `x`.
    #[must_use]
    pub fn x() -> Poly {
        Poly::from_ints(&[0, 1])
    }

    /// The constant polynomial `c`.
    #[must_use]
    pub fn constant(c: BigRational) -> Poly {
        Poly::from_coeffs(vec![c])
    }

    /// The monomial `c·xⁿ`.
    #[must_use]
    pub fn monomial(c: BigRational, n: usize) -> Poly {
        if c.is_zero() {
            return Poly::zero();
        }
        let mut v = vec![BigRational::zero(); n + 1];
        v[n] = c;
        Poly { c: v }
    }

    /// The polynomial with the given coefficients, lowest degree first (trailing zeros dropped).
    #[must_use]
    pub fn from_coeffs(c: Vec<BigRational>) -> Poly {
        let mut p = Poly { c };
        p.trim();
        p
    }

    /// The polynomial with the given integer coefficients, lowest degree first.
    #[must_use]
    pub fn from_ints(c: &[i64]) -> Poly {
        Poly::from_coeffs(
            c.iter()
                .map(|&a| BigRational::from_integer(BigInt::from(a)))
                .collect(),
        )
    }

    /// The polynomial with the given big-integer coefficients, lowest degree first.
    #[must_use]
    pub fn from_bigints(c: &[BigInt]) -> Poly {
        Poly::from_coeffs(
            c.iter()
                .map(|a| BigRational::from_integer(a.clone()))
                .collect(),
        )
    }

    /// The coefficients, lowest degree first; empty for the zero polynomial.
    #[must_use]
    pub fn coeffs(&self) -> &[BigRational] {
        &self.c
    }

    /// The coefficient of `xⁱ` (zero past the degree).
    #[must_use]
    pub fn coeff(&self, i: usize) -> BigRational {
        self.c.get(i).cloned().unwrap_or_else(BigRational::zero)
    }

    /// The degree, `None` for the zero polynomial.
    #[must_use]
    pub fn degree(&self) -> Option<usize> {
        self.c.len().checked_sub(1)
    }

    /// Whether this is the zero polynomial.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.c.is_empty()
    }

    /// Whether this is a constant (including zero).
    #[must_use]
    pub(crate) fn is_constant(&self) -> bool {
        self.c.len() <= 1
    }

    /// Whether this is the constant polynomial 1.
    #[must_use]
    pub(crate) fn is_one(&self) -> bool {
        self.c.len() == 1 && self.c[0].is_one()
    }

    /// The leading coefficient (zero for the zero polynomial).
    #[must_use]
    pub fn leading(&self) -> BigRational {
        self.c.last().cloned().unwrap_or_else(BigRational::zero)
    }

    /// Whether the leading coefficient is 1.
    #[must_use]
    #[cfg(test)]
    pub(crate) fn is_monic(&self) -> bool {
        self.c.last().is_some_and(One::is_one)
    }

    /// The polynomial as text for messages: in full up to 80 characters, otherwise its degree
    /// and its leading and trailing terms.
    pub(crate) fn short_text(&self) -> String {
        let full = self.to_string();
        if full.chars().count() <= 80 {
            return full;
        }
        let head: String = full.chars().take(40).collect();
        let tail: String = {
            let v: Vec<char> = full.chars().collect();
            v[v.len() - 20..].iter().collect()
        };
        let n = self.degree().unwrap_or(0);
        format!("{head} … {tail} (degree {n})")
    }

    /// Drops trailing zero coefficients (restores the invariant).
    fn trim(&mut self) {
        while self.c.last().is_some_and(Zero::is_zero) {
            self.c.pop();
        }
    }
}

impl fmt::Display for Poly {
    /// Writes the polynomial in `x`, highest degree first: `x^3 - 2`, `(1/2)x^2 + x`, `0`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return write!(f, "0");
        }
        let mut first = true;
        for (i, a) in self.c.iter().enumerate().rev() {
            if a.is_zero() {
                continue;
            }
            let neg = a.is_negative();
            let m = a.abs();
            if first {
                if neg {
                    write!(f, "-")?;
                }
            } else {
                write!(f, " {} ", if neg { '-' } else { '+' })?;
            }
            first = false;
            if i == 0 || !m.is_one() {
                if m.is_integer() || i == 0 {
                    write!(f, "{m}")?;
                } else {
                    write!(f, "({m})")?;
                }
            }
            match i {
                0 => {}
                1 => write!(f, "x")?,
                _ => write!(f, "x^{i}")?,
            }
        }
        Ok(())
    }
}

impl fmt::Debug for Poly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Poly({self})")
    }
}

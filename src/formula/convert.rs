//! The conversion of every value type into a [`Formula`]: scalars, dual numbers, quaternions,
//! and dual quaternions in each [`Layout`].

use super::definition::stated_definitions;
use super::{Delim, Formula, GeneratorDefinition, Symbol};
use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::scalar::{Quadratic, Rational, Ring};
use num_bigint::BigInt;
use num_traits::{FromPrimitive, One, Signed as _};

/// Conversion of a value into its presentation.
///
/// Implemented for the scalars ([`Rational`], [`Quadratic`], `f64`, [`Real`](crate::Real)),
/// the algebras ([`Dual`], [`Quaternion`], [`DualQuaternion`]) over any `T: ToFormula`, the
/// geometry's values (a vector or point `[T; 3]`, a matrix `[[T; C]; R]`,
/// [`Angle`](crate::geometry::Angle), [`Line`](crate::geometry::Line),
/// [`Plane`](crate::geometry::Plane), [`Pitch`](crate::geometry::Pitch)), and [`Formula`]
/// itself. Every backend ([`latex`](fn@crate::render::latex), [`plain`](fn@crate::render::plain), `Display`) goes
/// through it, so a value looks the same, rule for rule, in every format.
pub trait ToFormula {
    /// The presentation of `self`.
    fn to_formula(&self) -> Formula;

    /// The definitions of the named symbols that the presentation uses and a reader must be
    /// told — a number field's generator `c`, with `c = cos(2π/7)` and its minimal polynomial —
    /// each once. None by default; [`Real`](crate::scalar::Real) gives its generators', and the
    /// algebras collect their coefficients'. Every output of a derivation states them.
    ///
    /// The symbols are the ones [`to_formula`](Self::to_formula) writes: every field's
    /// generator is `c` (or `θ`), so the definitions of values from different fields may share
    /// a symbol. Whoever shows such values together renames them apart
    /// ([`GeneratorNames`](super::GeneratorNames), which a derivation uses: `c_1`, `c_2`, …).
    fn definitions(&self) -> Vec<GeneratorDefinition> {
        Vec::new()
    }
}

impl ToFormula for Formula {
    fn to_formula(&self) -> Formula {
        self.clone()
    }
}

impl<T: ToFormula + ?Sized> ToFormula for &T {
    fn to_formula(&self) -> Formula {
        (**self).to_formula()
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        (**self).definitions()
    }
}

/// `n/d` for a non-negative reduced fraction, `n` alone when `d = 1`.
fn fraction(num: &BigInt, den: &BigInt) -> Formula {
    if den.is_one() {
        Formula::Int(num.clone())
    } else {
        Formula::frac(Formula::Int(num.clone()), Formula::Int(den.clone()))
    }
}

/// A rational number: `0`, `n`, `\frac{n}{d}`, with a leading minus when negative.
impl ToFormula for Rational {
    fn to_formula(&self) -> Formula {
        let magnitude = fraction(&self.numer().abs(), self.denom());
        if self.is_negative() {
            magnitude.negate()
        } else {
            magnitude
        }
    }
}

/// `b√D` as a single signed term: `√D`, `p√D`, `√D/q`, `p√D/q`.
fn surd_term<const D: i64>(b: &Rational) -> Formula {
    let root = Formula::sqrt(Formula::int(D));
    let num = Formula::product([Formula::Int(b.numer().abs()), root]);
    let magnitude = if b.denom().is_one() {
        num
    } else {
        Formula::frac(num, Formula::Int(b.denom().clone()))
    };
    if b.is_negative() {
        magnitude.negate()
    } else {
        magnitude
    }
}

/// `a + b√D`: the rational part, then the surd term, each omitted when zero.
impl<const D: i64> ToFormula for Quadratic<D> {
    fn to_formula(&self) -> Formula {
        Formula::sum([
            self.rational_part().to_formula(),
            surd_term::<D>(&self.surd_part()),
        ])
    }
}

/// An `f64`: integral values as integers, others as Rust's shortest round-trip decimal;
/// a value with `|x| < 1e-5` or `|x| ≥ 1e16` as the shortest round-trip digits with an exponent
/// (`1.2e-300`, which LaTeX sets as `1.2 \times 10^{-300}`), never as hundreds of digits;
/// `-0.0` is `0`; NaN and the infinities as symbols.
impl ToFormula for f64 {
    fn to_formula(&self) -> Formula {
        let x = *self;
        if x.is_nan() {
            return Formula::Sym(Symbol::from_static(r"\mathrm{NaN}", "NaN"));
        }
        if x < 0.0 {
            return (-x).to_formula().negate();
        }
        if x.is_infinite() {
            return Formula::Sym(Symbol::from_static(r"\infty", "inf"));
        }
        if x != 0.0 && !(1e-5..1e16).contains(&x) {
            // `{:e}` keeps the shortest digits that round-trip, as `{}` does
            return Formula::Decimal(format!("{x:e}"));
        }
        let integral = if x.fract() == 0.0 {
            BigInt::from_f64(x)
        } else {
            None
        };
        if let Some(n) = integral {
            return Formula::Int(n);
        }
        Formula::Decimal(format!("{x}"))
    }
}

/// `a + bε`.
impl<T: ToFormula> ToFormula for Dual<T> {
    fn to_formula(&self) -> Formula {
        Formula::dual(self.real.to_formula(), self.dual.to_formula())
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        stated_definitions([&self.real, &self.dual])
    }
}

/// `w + x i + y j + z k`.
impl<T: ToFormula> ToFormula for Quaternion<T> {
    fn to_formula(&self) -> Formula {
        Formula::quaternion(
            self.w.to_formula(),
            self.x.to_formula(),
            self.y.to_formula(),
            self.z.to_formula(),
        )
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        stated_definitions(self.coefficient_refs())
    }
}

/// The paper's layout, [`Layout::Paper`].
impl<T: ToFormula> ToFormula for DualQuaternion<T> {
    fn to_formula(&self) -> Formula {
        dual_quaternion_formula(self, Layout::Paper)
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        stated_definitions(self.coefficient_refs())
    }
}

/// A vector or point `[x, y, z]` (what [`transform_point`](crate::geometry::transform_point),
/// [`point_coords`](crate::geometry::point_coords) and the other geometry functions return):
/// `(x, y, z)`, in the plain syntax the language reads back and prints for a vector
/// (`\left(x, y, z\right)` in LaTeX). Any scalar's array of three has it, so `plain`, `latex`,
/// `text` and the `Display` adapters `.plain()` and `.latex()` take a point as they take every
/// other value (an array cannot implement `Display` itself: neither the trait nor the type is
/// this crate's).
///
/// # Examples
/// ```
/// use exactdq::render::{latex, plain, text, ToPlain};
/// use exactdq::{Q3, rational};
/// let p = [Q3::from(rational(-1, 3)), Q3::new(rational(1, 3), rational(1, 1)), Q3::from(rational(2, 1))];
/// assert_eq!(plain(&p), "(-1/3, 1/3 + sqrt(3), 2)");
/// assert_eq!(latex(&p), r"\left(-\frac{1}{3}, \frac{1}{3} + \sqrt{3}, 2\right)");
/// assert_eq!(text(&p), "(−1/3, 1/3 + √3, 2)");
/// assert_eq!(format!("X̃ = {}", p.plain()), "X̃ = (-1/3, 1/3 + sqrt(3), 2)");
/// ```
impl<T: Ring + ToFormula> ToFormula for [T; 3] {
    fn to_formula(&self) -> Formula {
        Formula::tuple(Delim::Round, self.iter().map(ToFormula::to_formula))
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        stated_definitions(self)
    }
}

/// A matrix given by its rows (what [`to_matrix`](crate::geometry::to_matrix) and
/// [`rotation_matrix`](crate::geometry::rotation_matrix) return): `[[a, b, …], [c, d, …], …]`,
/// row by row, in the syntax the language reads back (`from_matrix([[…], …])`) and prints.
///
/// # Examples
/// ```
/// use exactdq::render::{latex, plain};
/// use exactdq::rational;
/// let m = [[rational(0, 1), rational(-1, 1)], [rational(1, 2), rational(0, 1)]];
/// assert_eq!(plain(&m), "[[0, -1], [1/2, 0]]");
/// assert_eq!(latex(&m), r"\begin{pmatrix} 0 & -1 \\ \frac{1}{2} & 0 \end{pmatrix}");
/// ```
impl<T: Ring + ToFormula, const C: usize, const R: usize> ToFormula for [[T; C]; R] {
    fn to_formula(&self) -> Formula {
        matrix_formula(self.iter().map(<[T; C]>::as_slice))
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        stated_definitions(self.iter().flatten())
    }
}

/// A matrix given by its rows as a formula: a [`Delim::Matrix`] tuple of the rows, each a
/// [`Delim::Square`] tuple.
pub(crate) fn matrix_formula<'a, T: ToFormula + 'a>(
    rows: impl Iterator<Item = &'a [T]>,
) -> Formula {
    Formula::tuple(
        Delim::Matrix,
        rows.map(|row| Formula::tuple(Delim::Square, row.iter().map(ToFormula::to_formula))),
    )
}

/// The angle `p·π/q` as a formula: `\frac{\pi}{3}`, `\frac{2\pi}{5}`, `-\frac{\pi}{2}`,
/// `\pi`, `0` (plain `pi/3`, `2*pi/5`, `-pi/2`, `pi`, `0`).
pub(crate) fn angle_formula(numer: impl Into<BigInt>, denom: impl Into<BigInt>) -> Formula {
    const PI: Symbol = Symbol::spelled(r"\pi", "pi", "π");
    let (numer, denom) = (numer.into(), denom.into());
    let top = Formula::product([Formula::int(numer.abs()), Formula::sym(PI)]);
    let magnitude = if denom.is_one() {
        top
    } else {
        Formula::frac(top, Formula::int(denom))
    };
    if num_traits::Zero::is_zero(&numer) {
        Formula::zero()
    } else if numer.is_negative() {
        magnitude.negate()
    } else {
        magnitude
    }
}

/// How a dual quaternion `r + εd` is laid out.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Layout {
    /// The paper's layout (the default): the scalar part as a dual number, then for each unit
    /// a dual-number coefficient, `(a + bε) + (c + dε) i + …`.
    #[default]
    Paper,
    /// Eight separate terms in the order `1, i, j, k, ε, εi, εj, εk`:
    /// `a + b i + c j + d k + eε + fε i + gε j + hε k`.
    Terms,
    /// Two quaternions, `r + ε(d)`; the parentheses are dropped when `d` is a single literal
    /// or symbol.
    Parts,
    /// Scalar plus vector, each a dual number: `(s, (v₁, v₂, v₃))` with `s = r_w + d_w ε` and
    /// `vₙ` the dual coefficient of the n-th unit, as in the pair notation (s, v⃗) of
    /// quaternion texts.
    ScalarVector,
}

/// The presentation of `dq` in the chosen `layout`.
#[must_use]
pub fn dual_quaternion_formula<T: ToFormula>(dq: &DualQuaternion<T>, layout: Layout) -> Formula {
    let (r, d) = (&dq.real, &dq.dual);
    let eps = || Formula::Sym(Symbol::EPSILON);
    match layout {
        Layout::Paper => Formula::quaternion(
            Formula::dual(r.w.to_formula(), d.w.to_formula()),
            Formula::dual(r.x.to_formula(), d.x.to_formula()),
            Formula::dual(r.y.to_formula(), d.y.to_formula()),
            Formula::dual(r.z.to_formula(), d.z.to_formula()),
        ),
        Layout::Terms => {
            let eps_unit =
                |coef: Formula, unit: Symbol| Formula::product([coef, eps(), Formula::Sym(unit)]);
            Formula::sum([
                r.to_formula(),
                Formula::product([d.w.to_formula(), eps()]),
                eps_unit(d.x.to_formula(), Symbol::I),
                eps_unit(d.y.to_formula(), Symbol::J),
                eps_unit(d.z.to_formula(), Symbol::K),
            ])
        }
        Layout::Parts => {
            let d = d.to_formula();
            let dual_part = match d.clone().into_sign().1 {
                // a number: coefficient first, as in a dual number (`\frac{1}{2}\varepsilon`)
                Formula::Int(_) | Formula::Decimal(_) | Formula::Frac { .. } | Formula::Sqrt(_) => {
                    Formula::product([d, eps()])
                }
                // a single unit: `\varepsilon i`
                Formula::Sym(_) => Formula::product([eps(), d]),
                _ => Formula::Product(vec![eps(), Formula::group(d)]),
            };
            Formula::sum([r.to_formula(), dual_part])
        }
        Layout::ScalarVector => Formula::tuple(
            Delim::Round,
            [
                Formula::dual(r.w.to_formula(), d.w.to_formula()),
                Formula::tuple(
                    Delim::Round,
                    [
                        Formula::dual(r.x.to_formula(), d.x.to_formula()),
                        Formula::dual(r.y.to_formula(), d.y.to_formula()),
                        Formula::dual(r.z.to_formula(), d.z.to_formula()),
                    ],
                ),
            ],
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{latex, plain, text};
    use crate::scalar::{Q3, Real, rational};

    #[test]
    fn arrays_of_every_scalar_are_tuples() {
        assert_eq!(plain(&[1.5, -0.0, f64::NAN]), "(1.5, 0, NaN)");
        assert_eq!(
            text(&[rational(-1, 2), rational(0, 1), rational(3, 1)]),
            "(−1/2, 0, 3)"
        );
        let q = [
            Q3::sqrt_d(),
            Q3::from(rational(1, 2)),
            Q3::new(rational(1, 1), rational(-2, 1)),
        ];
        assert_eq!(
            latex(&q),
            r"\left(\sqrt{3}, \frac{1}{2}, 1 - 2\sqrt{3}\right)"
        );
        // a negative entry is not parenthesised: the commas separate
        assert_eq!(plain(&[-1.0, -2.0, -3.0]), "(-1, -2, -3)");
    }

    #[test]
    fn matrices_are_rows_and_state_each_generator_once() {
        let c7 = Real::cos_pi(2, 7).unwrap();
        let c9 = Real::cos_pi(2, 9).unwrap();
        let m = [[c7.clone(), c9.clone()], [c9, c7]];
        let defs: Vec<String> = m
            .definitions()
            .iter()
            .map(|d| plain(&d.formulas()[0]))
            .collect();
        assert_eq!(defs, ["c = cos(2*pi/7)", "c = cos(2*pi/9)"]);
        let empty: [[f64; 0]; 2] = [[], []];
        assert_eq!(plain(&empty), "[[], []]");
        assert_eq!(plain(&[[1.0, 2.0, 3.0]]), "[[1, 2, 3]]");
        // a 3×3 matrix is a matrix, not a vector of vectors
        let r = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(plain(&r), "[[0, -1, 0], [1, 0, 0], [0, 0, 1]]");
    }
}

//! What a named symbol in a presentation stands for: the generator `c` of a number field, with
//! `c = cos(2π/7)` and its minimal polynomial, or a root θ of a polynomial named by its index
//! among the real roots and its value. [`ToFormula::definitions`](super::ToFormula::definitions)
//! says which a value needs, so that every output of a derivation can say what its symbols mean.

use super::{Delim, Formula, Symbol};

/// What a named symbol that appears in rendered values stands for: for the generator of
/// ℚ(cos(2π/7)), `c = cos(2π/7)` and `8c³ + 4c² − 4c − 1 = 0`; for the root of a polynomial with
/// no closed form, which real root it is (`θ = root_of(θ³ − 4θ + 1, 1)`, the second smallest)
/// and its value, so that a definition never leaves open which root is meant.
#[derive(Clone, Debug, PartialEq)]
pub struct GeneratorDefinition {
    /// The symbol as it appears in values (`c`, `θ`).
    pub symbol: Symbol,
    /// Its value in closed form when it has one: `c = cos(2π/7)`.
    pub value: Option<Formula>,
    /// Its minimal polynomial equation with integer coefficients: `8c³ + 4c² − 4c − 1 = 0`.
    pub equation: Formula,
    /// Which real root of the equation it is, counting from the smallest (0).
    pub root_index: usize,
    /// How many real roots the equation has (so `root_index + 1 == real_roots` is the largest).
    pub real_roots: usize,
    /// Its value, rounded to `f64`.
    pub approximation: f64,
}

/// The function name of [`GeneratorDefinition::root_formula`]: `root_of(p, k)` is the `k`-th
/// real root of `p`, counted from the smallest (0), as in `Real::root_of`.
pub(crate) const ROOT_OF: Symbol =
    Symbol::spelled(r"\operatorname{root\_of}", "root_of", "root_of");

impl GeneratorDefinition {
    /// The definition as formulas: the closed form (or, for a root without one,
    /// [`root_formula`](Self::root_formula)), then the equation.
    ///
    /// # Examples
    /// ```
    /// use exactdq::render::plain;
    /// use exactdq::scalar::{Poly, Real};
    /// // x³ − 4x + 1 has three real roots; the second smallest is ≈ 0.2541
    /// let t = Real::root_of(&Poly::from_ints(&[1, -4, 0, 1]), 1)?;
    /// let text: Vec<String> = t.definitions()[0].formulas().iter().map(plain).collect();
    /// assert_eq!(text, ["theta = root_of(theta^3 - 4*theta + 1, 1)", "theta^3 - 4*theta + 1 = 0"]);
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn formulas(&self) -> Vec<Formula> {
        vec![
            self.value.clone().unwrap_or_else(|| self.root_formula()),
            self.equation.clone(),
        ]
    }

    /// The polynomial of the equation (its left side: `θ³ − 4θ + 1`).
    #[must_use]
    pub fn polynomial(&self) -> Formula {
        match &self.equation {
            Formula::Equals(sides) if !sides.is_empty() => sides[0].clone(),
            other => other.clone(),
        }
    }

    /// The symbol as the root it is, `θ = root_of(θ³ − 4θ + 1, 1)`: in plain syntax
    /// `theta = root_of(theta^3 - 4*theta + 1, 1)`, which names the root unambiguously and
    /// parses back (the index counts the real roots from the smallest, from 0).
    #[must_use]
    pub fn root_formula(&self) -> Formula {
        Formula::equals([
            Formula::sym(self.symbol.clone()),
            Formula::Call {
                name: ROOT_OF,
                arg: Box::new(Formula::Tuple {
                    delim: Delim::Round,
                    items: vec![self.polynomial(), Formula::int(self.root_index as u64)],
                }),
            },
        ])
    }

    /// Which real root it is, in words: `the real root` (the only one), `the smallest of the 3
    /// real roots`, `the 2nd smallest of the 3 real roots`, `the largest of the 3 real roots`.
    #[must_use]
    pub fn which_root(&self) -> String {
        let (k, n) = (self.root_index, self.real_roots.max(self.root_index + 1));
        if n == 1 {
            return "the real root".into();
        }
        let place = if k == 0 {
            "smallest".to_string()
        } else if k + 1 == n {
            "largest".to_string()
        } else {
            format!("{} smallest", ordinal(k + 1))
        };
        format!("the {place} of the {n} real roots")
    }

    /// Whether `self` and `other` define the same symbol the same way (the approximations
    /// compared bit for bit, so that a NaN equals itself).
    pub(crate) fn same_as(&self, other: &GeneratorDefinition) -> bool {
        self.symbol == other.symbol
            && self.value == other.value
            && self.equation == other.equation
            && self.root_index == other.root_index
            && self.real_roots == other.real_roots
            && self.approximation.to_bits() == other.approximation.to_bits()
    }
}

/// Appends to `into` each definition of `more` that it does not hold yet, keeping the order of
/// first appearance.
///
/// The symbols stay as the values write them, so two different generators may share one
/// (`c`); [`GeneratorNames`](super::GeneratorNames) numbers them apart.
pub(crate) fn merge_definitions(
    into: &mut Vec<GeneratorDefinition>,
    more: impl IntoIterator<Item = GeneratorDefinition>,
) {
    for d in more {
        if !into.iter().any(|x| x.same_as(&d)) {
            into.push(d);
        }
    }
}

/// The definitions the presentations of `values` need, each once, in order of first appearance,
/// under the symbols they are shown with together: when two or more different generators share
/// a symbol (the `c` of ℚ(cos(π/14)) and of ℚ(cos(2π/7))), they are numbered `c_1`, `c_2`, …
/// (see [`GeneratorNames`](super::GeneratorNames), whose
/// [`formula_of`](super::GeneratorNames::formula_of) shows the values under the same names).
///
/// # Examples
/// ```
/// use exactdq::formula::definitions_of;
/// use exactdq::render::plain;
/// use exactdq::Real;
/// let (a, b) = (Real::cos_pi(2, 7)?, Real::cos_pi(2, 9)?);
/// let defs = definitions_of([&a, &b, &a]);
/// let shown: Vec<String> = defs.iter().map(|d| plain(&d.formulas()[0])).collect();
/// assert_eq!(shown, ["c_1 = cos(2*pi/7)", "c_2 = cos(2*pi/9)"]);
/// assert_eq!(plain(&definitions_of([&b])[0].formulas()[0]), "c = cos(2*pi/9)");
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn definitions_of<'a, X: super::ToFormula + 'a>(
    values: impl IntoIterator<Item = &'a X>,
) -> Vec<GeneratorDefinition> {
    super::GeneratorNames::new(stated_definitions(values)).definitions()
}

/// The definitions that `values` state, each once, in order of first appearance, under the
/// symbols their presentations write (several generators may share one: see
/// [`definitions_of`]).
pub(crate) fn stated_definitions<'a, X: super::ToFormula + 'a>(
    values: impl IntoIterator<Item = &'a X>,
) -> Vec<GeneratorDefinition> {
    let mut out = Vec::new();
    for v in values {
        merge_definitions(&mut out, v.definitions());
    }
    out
}

/// `1st`, `2nd`, `3rd`, `4th`, …, `11th`, `12th`, `13th`, `21st`.
fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

#[cfg(test)]
mod tests {
    use super::{GeneratorDefinition, ordinal};
    use crate::formula::{Formula, Symbol};

    fn root(index: usize, real_roots: usize) -> GeneratorDefinition {
        let x = Formula::sym(Symbol::from_static("x", "x"));
        GeneratorDefinition {
            symbol: Symbol::from_static("x", "x"),
            value: None,
            equation: Formula::equals([Formula::sum([x, Formula::int(-2)]), Formula::zero()]),
            root_index: index,
            real_roots,
            approximation: 2.0,
        }
    }

    #[test]
    fn ordinals_and_root_names() {
        let got: Vec<String> = [1, 2, 3, 4, 11, 12, 13, 21, 22, 23, 101, 111]
            .map(ordinal)
            .into();
        assert_eq!(
            got,
            [
                "1st", "2nd", "3rd", "4th", "11th", "12th", "13th", "21st", "22nd", "23rd",
                "101st", "111th"
            ]
        );
        assert_eq!(root(0, 1).which_root(), "the real root");
        assert_eq!(root(0, 3).which_root(), "the smallest of the 3 real roots");
        assert_eq!(
            root(1, 3).which_root(),
            "the 2nd smallest of the 3 real roots"
        );
        assert_eq!(root(2, 3).which_root(), "the largest of the 3 real roots");
        assert_eq!(
            root(2, 9).which_root(),
            "the 3rd smallest of the 9 real roots"
        );
        // an inconsistent count never names a root that does not exist
        assert_eq!(root(1, 0).which_root(), "the largest of the 2 real roots");
        assert_eq!(
            root(0, 1).polynomial(),
            Formula::sum([
                Formula::sym(Symbol::from_static("x", "x")),
                Formula::int(-2)
            ])
        );
    }
}

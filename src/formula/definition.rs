//! What a named symbol in a presentation stands for: the generator `c` of a number field, with
//! `c = cos(2π/7)` and its minimal polynomial. [`ToFormula::definitions`](super::ToFormula::definitions)
//! says which a value needs, so that every output of a derivation can say what its symbols mean.

use super::{Formula, Symbol};

/// What a named symbol that appears in rendered values stands for: for the generator of
/// ℚ(cos(2π/7)), `c = cos(2π/7)` and `8c³ + 4c² − 4c − 1 = 0`.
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
    /// Its value, rounded to `f64`.
    pub approximation: f64,
}

impl GeneratorDefinition {
    /// The definition as formulas: the closed form (if any), then the equation.
    #[must_use]
    pub fn formulas(&self) -> Vec<Formula> {
        self.value
            .iter()
            .cloned()
            .chain(std::iter::once(self.equation.clone()))
            .collect()
    }

    /// Whether `self` and `other` define the same symbol the same way (the approximations
    /// compared bit for bit, so that a NaN equals itself).
    fn same_as(&self, other: &GeneratorDefinition) -> bool {
        self.symbol == other.symbol
            && self.value == other.value
            && self.equation == other.equation
            && self.root_index == other.root_index
            && self.approximation.to_bits() == other.approximation.to_bits()
    }
}

/// Appends to `into` each definition of `more` that it does not hold yet, keeping the order of
/// first appearance.
pub fn merge_definitions(
    into: &mut Vec<GeneratorDefinition>,
    more: impl IntoIterator<Item = GeneratorDefinition>,
) {
    for d in more {
        if !into.iter().any(|x| x.same_as(&d)) {
            into.push(d);
        }
    }
}

/// The definitions the presentations of `values` need, each once, in order of first appearance.
pub fn definitions_of<'a, X: super::ToFormula + 'a>(
    values: impl IntoIterator<Item = &'a X>,
) -> Vec<GeneratorDefinition> {
    let mut out = Vec::new();
    for v in values {
        merge_definitions(&mut out, v.definitions());
    }
    out
}

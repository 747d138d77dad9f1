//! Symbol substitution on [`Formula`] trees, and distinct names for the generators of several
//! number fields shown together.
//!
//! A value of a number field with no radical form is written over its field's generator, and
//! every field's generator is called `c` (or `θ`): one value alone is unambiguous, but a
//! derivation that shows values of ℚ(cos(π/14)) and ℚ(cos(π/18)) would call two different
//! numbers `c`. [`GeneratorNames`] numbers the generators that share a symbol, in order of first
//! appearance (`c_1`, `c_2`, …), and renames them in the values' formulas
//! ([`Formula::substitute`]) and in their definitions; a symbol that only one generator uses
//! keeps its name. The scalars know nothing of this: they write `c` and say which generator it
//! is ([`ToFormula::definitions`]), and whoever shows several values together renames.

use super::definition::merge_definitions;
use super::{Formula, GeneratorDefinition, Symbol, ToFormula};

impl Formula {
    /// The formula with every symbol (a [`Formula::Sym`] leaf) that is the first of a pair in
    /// `pairs` replaced by the second, all at once (so `[(a, b), (b, a)]` swaps `a` and `b`).
    /// A function's name ([`Formula::Call`]) is not a symbol and stays as it is.
    ///
    /// # Examples
    /// ```
    /// use exactdq::formula::{Formula, Symbol};
    /// use exactdq::render::plain;
    /// let (c, d) = (Symbol::from_static("c", "c"), Symbol::from_static("d", "d"));
    /// let f = Formula::sum([Formula::sym(c.clone()), Formula::pow(Formula::sym(d.clone()), Formula::int(2))]);
    /// assert_eq!(plain(&f.substitute(&[(c.clone(), d.clone()), (d, c)])), "d + c^2");
    /// ```
    #[must_use]
    pub fn substitute(&self, pairs: &[(Symbol, Symbol)]) -> Formula {
        if pairs.is_empty() {
            return self.clone();
        }
        let go = |f: &Formula| f.substitute(pairs);
        let boxed = |f: &Formula| Box::new(go(f));
        let all = |v: &[Formula]| v.iter().map(go).collect::<Vec<_>>();
        match self {
            Formula::Sym(s) => pairs
                .iter()
                .find(|(from, _)| from == s)
                .map_or_else(|| self.clone(), |(_, to)| Formula::Sym(to.clone())),
            Formula::Int(_) | Formula::Decimal(_) => self.clone(),
            Formula::Sum(v) => Formula::Sum(all(v)),
            Formula::Product(v) => Formula::Product(all(v)),
            Formula::Dot(v) => Formula::Dot(all(v)),
            Formula::Equals(v) => Formula::Equals(all(v)),
            Formula::Neg(x) => Formula::Neg(boxed(x)),
            Formula::Sqrt(x) => Formula::Sqrt(boxed(x)),
            Formula::Group(x) => Formula::Group(boxed(x)),
            Formula::Accent(a, x) => Formula::Accent(*a, boxed(x)),
            Formula::Frac { num, den } => Formula::Frac {
                num: boxed(num),
                den: boxed(den),
            },
            Formula::Pow { base, exp } => Formula::Pow {
                base: boxed(base),
                exp: boxed(exp),
            },
            Formula::Sub { base, script } => Formula::Sub {
                base: boxed(base),
                script: boxed(script),
            },
            Formula::Call { name, arg } => Formula::Call {
                name: name.clone(),
                arg: boxed(arg),
            },
            Formula::Tuple { delim, items } => Formula::Tuple {
                delim: *delim,
                items: all(items),
            },
        }
    }

    /// Whether the symbol `s` occurs in the formula (as a [`Formula::Sym`] leaf).
    #[must_use]
    pub fn mentions(&self, s: &Symbol) -> bool {
        match self {
            Formula::Sym(x) => x == s,
            Formula::Int(_) | Formula::Decimal(_) => false,
            Formula::Sum(v) | Formula::Product(v) | Formula::Dot(v) | Formula::Equals(v) => {
                v.iter().any(|x| x.mentions(s))
            }
            Formula::Tuple { items, .. } => items.iter().any(|x| x.mentions(s)),
            Formula::Neg(x) | Formula::Sqrt(x) | Formula::Accent(_, x) | Formula::Group(x) => {
                x.mentions(s)
            }
            Formula::Call { arg, .. } => arg.mentions(s),
            Formula::Frac { num: a, den: b }
            | Formula::Pow { base: a, exp: b }
            | Formula::Sub { base: a, script: b } => a.mentions(s) || b.mentions(s),
        }
    }
}

/// `s` with the subscript `k`: LaTeX `c_{1}`, text `c₁`, plain `c_1` (still an identifier of the
/// expression language); `\theta_{2}`, `θ₂`, `theta_2`.
///
/// # Examples
/// ```
/// use exactdq::formula::{numbered, Symbol};
/// let t = numbered(&Symbol::spelled(r"\theta", "theta", "θ"), 12);
/// assert_eq!((t.latex(), t.text(), t.plain()), (r"\theta_{12}", "θ₁₂", "theta_12"));
/// ```
#[must_use]
pub fn numbered(s: &Symbol, k: usize) -> Symbol {
    let digits = k.to_string();
    let sub: String = digits
        .chars()
        .map(|d| {
            d.to_digit(10)
                .and_then(|n| char::from_u32(0x2080 + n))
                .unwrap_or(d)
        })
        .collect();
    Symbol::new(
        format!("{}_{{{digits}}}", s.latex()),
        format!("{}_{digits}", s.plain()),
    )
    .with_text(format!("{}{sub}", s.text()))
}

/// The names under which the generators of several values are shown together: each distinct
/// generator once, in order of first appearance, with the symbol it is shown as. When two or more
/// distinct generators share a symbol (`c` for cos(π/14) and for cos(π/18)), they are numbered in
/// that order (`c_1`, `c_2`; LaTeX `c_{1}`, text `c₁`); a symbol that one generator alone uses
/// keeps its name, so a single field still reads `c`.
///
/// Equal generators share one name: definitions are the same generator when they are equal,
/// which for `Real` means the same bottom field.
///
/// # Examples
/// ```
/// use exactdq::formula::GeneratorNames;
/// use exactdq::render::plain;
/// use exactdq::Real;
/// let (a, b) = (Real::sin_pi(1, 7)?, Real::cos_pi(2, 7)?);
/// // sin(π/7) = cos(5π/14) lies in ℚ(cos(π/14)), cos(2π/7) in ℚ(cos(2π/7)): both write `c`
/// assert_eq!((plain(&a), plain(&b)), ("5*c - 20*c^3 + 16*c^5".into(), "c".into()));
/// let names = GeneratorNames::of([&a, &b, &a]);
/// assert_eq!(names.len(), 2);
/// assert_eq!(plain(&names.formula_of(&a)), "5*c_1 - 20*c_1^3 + 16*c_1^5");
/// assert_eq!(plain(&names.formula_of(&b)), "c_2");
/// let defs = names.definitions();
/// assert_eq!(plain(&defs[0].formulas()[0]), "c_1 = cos(pi/14)");
/// assert_eq!(plain(&defs[1].formulas()[0]), "c_2 = cos(2*pi/7)");
/// // one generator alone keeps its name
/// assert_eq!(plain(&GeneratorNames::of([&b]).formula_of(&b)), "c");
/// # Ok::<(), exactdq::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GeneratorNames {
    /// Each distinct generator's definition as its value states it, and the symbol it is shown as.
    entries: Vec<(GeneratorDefinition, Symbol)>,
}

impl GeneratorNames {
    /// The names for the generators that `definitions` state (in the symbols the values write),
    /// each distinct one once, in order of first appearance.
    #[must_use]
    pub fn new(definitions: impl IntoIterator<Item = GeneratorDefinition>) -> Self {
        let mut distinct = Vec::new();
        merge_definitions(&mut distinct, definitions);
        let entries = distinct
            .iter()
            .map(|d| {
                let same: Vec<&GeneratorDefinition> =
                    distinct.iter().filter(|x| x.symbol == d.symbol).collect();
                let shown = if same.len() < 2 {
                    d.symbol.clone()
                } else {
                    let place = same.iter().position(|x| std::ptr::eq(*x, d)).unwrap_or(0);
                    numbered(&d.symbol, place + 1)
                };
                (d.clone(), shown)
            })
            .collect();
        GeneratorNames { entries }
    }

    /// The names for the generators that the presentations of `values` use.
    #[must_use]
    pub fn of<'a, X: ToFormula + 'a>(values: impl IntoIterator<Item = &'a X>) -> Self {
        GeneratorNames::new(values.into_iter().flat_map(ToFormula::definitions))
    }

    /// How many distinct generators there are.
    #[must_use]
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether there are none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Whether every generator keeps its own symbol (no two share one): then no formula changes.
    #[must_use]
    pub fn is_identity(&self) -> bool {
        self.entries.iter().all(|(d, s)| d.symbol == *s)
    }

    /// The symbol the generator that `definition` states is shown as; `None` for a generator
    /// these names do not hold.
    #[must_use]
    pub fn symbol_of(&self, definition: &GeneratorDefinition) -> Option<&Symbol> {
        self.entries
            .iter()
            .find(|(d, _)| d.same_as(definition))
            .map(|(_, s)| s)
    }

    /// `definition` under its shown symbol (its symbol, closed form and equation renamed); a
    /// generator these names do not hold stays as it is.
    #[must_use]
    pub fn rename_definition(&self, definition: &GeneratorDefinition) -> GeneratorDefinition {
        match self.symbol_of(definition) {
            Some(to) if *to != definition.symbol => {
                let pairs = [(definition.symbol.clone(), to.clone())];
                GeneratorDefinition {
                    symbol: to.clone(),
                    value: definition.value.as_ref().map(|v| v.substitute(&pairs)),
                    equation: definition.equation.substitute(&pairs),
                    ..definition.clone()
                }
            }
            _ => definition.clone(),
        }
    }

    /// Every generator's definition under its shown symbol, in order of first appearance.
    #[must_use]
    pub fn definitions(&self) -> Vec<GeneratorDefinition> {
        self.entries
            .iter()
            .map(|(d, _)| self.rename_definition(d))
            .collect()
    }

    /// The definitions of a part of the values (say, one block of a derivation), each once,
    /// under their shown symbols.
    #[must_use]
    pub fn rename_definitions(
        &self,
        definitions: &[GeneratorDefinition],
    ) -> Vec<GeneratorDefinition> {
        let mut distinct = Vec::new();
        merge_definitions(&mut distinct, definitions.iter().cloned());
        distinct.iter().map(|d| self.rename_definition(d)).collect()
    }

    /// `f`, the presentation of a value whose generators `uses` states (in the symbols `f`
    /// writes), with each generator under its shown symbol. `f` must write each symbol for one
    /// generator, as a scalar does; an algebra value whose coefficients lie in different fields
    /// is renamed coefficient by coefficient ([`GeneratorNames::named`]).
    #[must_use]
    pub fn rename(&self, f: &Formula, uses: &[GeneratorDefinition]) -> Formula {
        let pairs: Vec<(Symbol, Symbol)> = uses
            .iter()
            .filter_map(|d| {
                let to = self.symbol_of(d)?;
                (*to != d.symbol).then(|| (d.symbol.clone(), to.clone()))
            })
            .collect();
        f.substitute(&pairs)
    }

    /// The presentation of the scalar `x` with its generator under its shown symbol.
    #[must_use]
    pub fn formula_of<X: ToFormula + ?Sized>(&self, x: &X) -> Formula {
        let f = x.to_formula();
        if self.is_identity() {
            return f;
        }
        self.rename(&f, &x.definitions())
    }

    /// `x` shown under these names: a scalar that can stand in for `x` in a [`Dual`], a
    /// [`Quaternion`] or a [`DualQuaternion`], so that every coefficient of an algebra value
    /// is renamed by its own generator.
    ///
    /// [`Dual`]: crate::algebra::Dual
    /// [`Quaternion`]: crate::algebra::Quaternion
    /// [`DualQuaternion`]: crate::algebra::DualQuaternion
    #[must_use]
    pub fn named<'a, X: ToFormula + ?Sized>(&'a self, x: &'a X) -> Named<'a, X> {
        Named {
            value: x,
            names: self,
        }
    }
}

/// A scalar shown under [`GeneratorNames`] (see [`GeneratorNames::named`]).
#[derive(Debug)]
pub struct Named<'a, X: ?Sized> {
    value: &'a X,
    names: &'a GeneratorNames,
}

impl<X: ToFormula + ?Sized> ToFormula for Named<'_, X> {
    fn to_formula(&self) -> Formula {
        self.names.formula_of(self.value)
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        self.names.rename_definitions(&self.value.definitions())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formula::{Accent, Delim};

    fn sym(s: &'static str) -> Symbol {
        Symbol::from_static(s, s)
    }

    fn def(s: Symbol, approximation: f64) -> GeneratorDefinition {
        let x = Formula::sym(s.clone());
        GeneratorDefinition {
            value: Some(Formula::equals([
                x.clone(),
                Formula::Decimal(format!("{approximation}")),
            ])),
            equation: Formula::equals([
                Formula::sum([Formula::pow(x, Formula::int(2)), Formula::int(-2)]),
                Formula::zero(),
            ]),
            symbol: s,
            root_index: 1,
            real_roots: 2,
            approximation,
        }
    }

    #[test]
    fn substitution_reaches_every_kind_of_node_and_only_symbols() {
        let (c, d) = (sym("c"), sym("d"));
        let x = || Formula::sym(c.clone());
        let f = Formula::equals([
            Formula::sum([
                Formula::product([Formula::int(3), x()]),
                Formula::negate(Formula::frac(x(), Formula::sqrt(x()))),
                Formula::pow(Formula::group(x()), Formula::Decimal("2".into())),
                Formula::subscript(x(), x()),
                Formula::accent(Accent::Bar, x()),
                Formula::dot([x(), Formula::sym(sym("e"))]),
                Formula::call(
                    c.clone(),
                    Formula::tuple(Delim::Round, [x(), Formula::one()]),
                ),
            ]),
            Formula::zero(),
        ]);
        let g = f.substitute(&[(c.clone(), d.clone())]);
        assert!(f.mentions(&c) && !f.mentions(&d));
        assert!(!g.mentions(&c) && g.mentions(&d));
        assert!(g.mentions(&sym("e")));
        // the function's name is not a symbol of the formula
        let Formula::Equals(sides) = &g else {
            panic!("{g:?}")
        };
        let Formula::Sum(terms) = &sides[0] else {
            panic!("{g:?}")
        };
        assert!(matches!(terms.last(), Some(Formula::Call { name, .. }) if *name == c));
        // substituting back gives the formula again; no pairs change nothing
        assert_eq!(g.substitute(&[(d, c)]), f);
        assert_eq!(f.substitute(&[]), f);
    }

    #[test]
    fn generators_that_share_a_symbol_are_numbered_in_order_of_first_appearance() {
        let (c, t) = (sym("c"), Symbol::spelled(r"\theta", "theta", "θ"));
        let (a, b, e) = (
            def(c.clone(), 0.5),
            def(t.clone(), 0.25),
            def(c.clone(), 0.75),
        );
        let names = GeneratorNames::new([a.clone(), b.clone(), a.clone(), e.clone()]);
        assert_eq!(names.len(), 3);
        assert!(!names.is_identity());
        assert_eq!(names.symbol_of(&a).map(Symbol::plain), Some("c_1"));
        assert_eq!(names.symbol_of(&b).map(Symbol::plain), Some("theta"));
        assert_eq!(names.symbol_of(&e).map(Symbol::latex), Some("c_{2}"));
        assert_eq!(names.symbol_of(&e).map(Symbol::text), Some("c₂"));
        let defs = names.definitions();
        assert_eq!(defs.len(), 3);
        assert_eq!(defs[0].symbol.plain(), "c_1");
        assert!(defs[0].equation.mentions(&defs[0].symbol) && !defs[0].equation.mentions(&c));
        assert!(
            defs[0]
                .value
                .as_ref()
                .is_some_and(|v| v.mentions(&defs[0].symbol))
        );
        assert_eq!(defs[1], b);
        assert_eq!(defs[2].approximation, 0.75);
        // a value's formula is renamed by the generator it uses, whatever the others
        let x = Formula::product([Formula::int(2), Formula::sym(c.clone())]);
        let renamed = names.rename(&x, std::slice::from_ref(&e));
        assert!(renamed.mentions(&defs[2].symbol) && !renamed.mentions(&c));
        assert_eq!(names.rename(&x, &[]), x);
        // a part's definitions, each once
        assert_eq!(
            names.rename_definitions(&[e.clone(), e.clone()]),
            [defs[2].clone()]
        );
        // an unknown generator stays as it is
        let other = def(c.clone(), 0.125);
        assert_eq!(names.symbol_of(&other), None);
        assert_eq!(names.rename_definition(&other), other);
        assert_eq!(names.rename(&x, &[other]), x);
        // one generator per symbol: nothing changes
        let single = GeneratorNames::new([a.clone(), b.clone()]);
        assert!(single.is_identity());
        assert_eq!(single.definitions(), [a, b]);
        assert!(GeneratorNames::default().is_empty());
    }

    #[test]
    fn numbered_symbols_keep_their_spellings_apart() {
        let c = numbered(&sym("c"), 10);
        assert_eq!((c.latex(), c.text(), c.plain()), ("c_{10}", "c₁₀", "c_10"));
        assert_ne!(numbered(&sym("c"), 1), numbered(&sym("c"), 2));
    }
}

//! The names of a derivation's steps and which step each input is: what JSON writes as
//! `name`, `inputs` and `input_steps` (the README's schema).
//!
//! Labels need not be unique (two traced inverses each record a norm `N`; a user may call two
//! quantities `x_2`), so a step's name is its label's [`id`](super::Label::id), made unique by
//! a suffix `_2`, `_3`, … (one no other step's id uses); and an input is the latest earlier step
//! with that label (or with it among its [`aliases`](super::Step::aliases)).

use super::{Derivation, Label, Step};
use std::collections::HashSet;

impl<T> Derivation<T> {
    /// The steps' names, in order, unique within the derivation: each label's
    /// [`id`](Label::id), and for a later step whose id an earlier one has, the id with the
    /// first suffix `_2`, `_3`, … that no step uses.
    ///
    /// # Examples
    /// ```
    /// use exactdq::trace::{Derivation, Label, Value};
    /// let mut d = Derivation::new();
    /// for name in ["N", "N", "N_2", "вектор"] {
    ///     d.given(Label::user(name), Value::Scalar(1));
    /// }
    /// assert_eq!(
    ///     d.step_names(),
    ///     ["N", "N_3", "N_2", "_u0432_u0435_u043a_u0442_u043e_u0440"]
    /// );
    /// ```
    #[must_use]
    pub fn step_names(&self) -> Vec<String> {
        let ids: Vec<String> = self.steps().iter().map(|s| s.label.id()).collect();
        let taken: HashSet<&str> = ids.iter().map(String::as_str).collect();
        let mut used: HashSet<String> = HashSet::new();
        ids.iter()
            .map(|id| {
                let name = if used.contains(id) {
                    (2u64..)
                        .map(|k| format!("{id}_{k}"))
                        .find(|n| !taken.contains(n.as_str()) && !used.contains(n))
                        .unwrap_or_default() // the range is endless: always found
                } else {
                    id.clone()
                };
                used.insert(name.clone());
                name
            })
            .collect()
    }

    /// For each step, the index of the step that holds each of its inputs: the latest earlier
    /// step whose label is the input's (or has it among its aliases), or failing that whose
    /// label has the same [`id`](Label::id); `None` for an input that no earlier step records
    /// (a value the caller gave the algorithm without recording it).
    ///
    /// # Examples
    /// ```
    /// use exactdq::geometry::{names, translation_with};
    /// use exactdq::trace::{Derivation, Label, Value};
    /// use exactdq::rational;
    /// let v = [rational(1, 1), rational(0, 1), rational(0, 1)];
    /// let mut d = Derivation::new();
    /// translation_with(v.clone(), &names::TRANSLATION, &mut d); // v is not recorded
    /// d.given(Label::user("v"), Value::Vector(v.clone()));
    /// translation_with(v, &names::TRANSLATION, &mut d); // now it is: step 1
    /// assert_eq!(d.input_steps(), [vec![None], vec![], vec![Some(1)]]);
    /// ```
    #[must_use]
    pub fn input_steps(&self) -> Vec<Vec<Option<usize>>> {
        let steps = self.steps();
        steps
            .iter()
            .enumerate()
            .map(|(i, step)| {
                step.inputs
                    .iter()
                    .map(|input| holder(&steps[..i], input))
                    .collect()
            })
            .collect()
    }
}

/// The index of the latest step in `earlier` that holds `input`.
fn holder<T>(earlier: &[Step<T>], input: &Label) -> Option<usize> {
    let same = |s: &Step<T>| s.label == *input || s.aliases.contains(input);
    earlier.iter().rposition(same).or_else(|| {
        let id = input.id();
        earlier
            .iter()
            .rposition(|s| s.label.id() == id || s.aliases.iter().any(|a| a.id() == id))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::{Operation, Value};

    #[test]
    fn names_are_unique_and_inputs_find_the_latest_step() {
        let mut d = Derivation::new();
        let l = Label::user;
        d.given(l("x_2"), Value::Scalar(1));
        d.given(l("x^2"), Value::Scalar(2));
        d.given(l("a"), Value::Scalar(3));
        d.push(Step::new(l("a"), Operation::Product, Value::Scalar(4)).with_inputs([l("a")]));
        d.push(
            Step::new(l("b"), Operation::Product, Value::Scalar(5))
                .with_inputs([l("a"), l("x^2"), l("x_2"), l("c")])
                .with_alias(l("b_alias")),
        );
        d.push(Step::new(l("d"), Operation::Product, Value::Scalar(6)).with_inputs([l("b_alias")]));
        let names = d.step_names();
        assert_eq!(names, ["x_2", "x_u005e2", "a", "a_2", "b", "d"]);
        assert_eq!(
            d.input_steps(),
            [
                vec![],
                vec![],
                vec![],
                vec![Some(2)], // a = f(a): the earlier a, not itself
                vec![Some(3), Some(1), Some(0), None],
                vec![Some(4)],
            ]
        );
    }
}

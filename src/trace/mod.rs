//! The trace layer: derivation steps recorded as data, pushed to a sink that does nothing unless
//! asked.
//!
//! An algorithm is written once, as `*_with(…, names, trace)` (in [`geometry`](crate::geometry)),
//! and reports each value it produces to a [`Trace`] sink through a closure:
//!
//! - [`NoTrace`] is zero-sized and never calls the closure, so the untraced path (every plain
//!   function such as [`first_then`](crate::geometry::first_then)) records nothing and clones nothing;
//! - [`Derivation`] calls it and keeps the [`Step`]s, in order.
//!
//! A step holds the quantity's [`Label`] (`\tilde{\alpha}`, `α̃`), the rule that produced it as a
//! [`Formula`] over the labels of its inputs (`\alpha_t \cdot \alpha_r`), the [`Operation`]
//! (which conjugate, which product), the exact [`Value`] and an optional [`Note`]. Nothing here
//! formats: [`render`](crate::render) turns a derivation into LaTeX, text or JSON.
//!
//! ```
//! use exactdq::geometry::{first_then_with, translation};
//! use exactdq::trace::{Derivation, Label, Names, Value};
//! use exactdq::formula::Symbol;
//! use exactdq::rational;
//!
//! let a = translation([rational(1, 1), rational(0, 1), rational(0, 1)]);
//! let b = translation([rational(0, 1), rational(2, 1), rational(0, 1)]);
//! let names = Names::new(Label::user("c"), [Label::user("a"), Label::user("b")]);
//! let mut d = Derivation::new();
//! let c = first_then_with(&a, &b, &names, &mut d);
//! assert_eq!(d.len(), 1);
//! assert_eq!(d.steps()[0].value, Value::DualQuaternion(c));
//! ```

mod label;
mod resolve;
mod step;

pub use label::{Label, Names};
pub use step::{Note, NotePart, Operation, Step, Value};

use crate::formula::Formula;

/// A sink for derivation steps.
///
/// Algorithms call [`step`](Trace::step) with a closure that builds the step; a sink that does
/// not record ([`NoTrace`]) never calls it, so building labels, rules and cloning values costs
/// nothing on the untraced path.
pub trait Trace<T> {
    /// Whether this sink records steps. Algorithms may skip work that only a derivation needs.
    fn enabled(&self) -> bool;

    /// Reports a step; `make` builds it, and is called only by a recording sink.
    fn step(&mut self, make: impl FnOnce() -> Step<T>);
}

/// The sink that records nothing: zero-sized, and its [`step`](Trace::step) never calls the
/// closure.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NoTrace;

impl<T> Trace<T> for NoTrace {
    #[inline(always)]
    fn enabled(&self) -> bool {
        false
    }

    #[inline(always)]
    fn step(&mut self, _make: impl FnOnce() -> Step<T>) {}
}

impl<T, S: Trace<T> + ?Sized> Trace<T> for &mut S {
    #[inline(always)]
    fn enabled(&self) -> bool {
        (**self).enabled()
    }

    #[inline(always)]
    fn step(&mut self, make: impl FnOnce() -> Step<T>) {
        (**self).step(make);
    }
}

/// A derivation: the steps of one or more traced algorithms, in the order they were taken.
///
/// Render it with the methods in [`render`](crate::render) (`latex_fragments`, `to_align`,
/// `to_text`, `to_json`, `to_document`).
#[derive(Clone, Debug, PartialEq)]
pub struct Derivation<T> {
    steps: Vec<Step<T>>,
}

impl<T> Default for Derivation<T> {
    fn default() -> Self {
        Derivation { steps: Vec::new() }
    }
}

impl<T> Derivation<T> {
    /// An empty derivation.
    #[must_use]
    pub fn new() -> Self {
        Derivation::default()
    }

    /// The steps, in order.
    #[must_use]
    pub fn steps(&self) -> &[Step<T>] {
        &self.steps
    }

    /// The steps, consuming the derivation.
    #[must_use]
    pub fn into_steps(self) -> Vec<Step<T>> {
        self.steps
    }

    /// The number of steps.
    #[must_use]
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Whether there are no steps.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// Appends a step.
    pub fn push(&mut self, step: Step<T>) {
        self.steps.push(step);
    }

    /// Records a given quantity (data, not computed): `label = value`.
    pub fn given(&mut self, label: Label, value: Value<T>) {
        self.push(Step::new(label, Operation::Given, value));
    }

    /// The last step whose label's [`id`](Label::id) is `id`.
    #[must_use]
    pub fn find(&self, id: &str) -> Option<&Step<T>> {
        self.steps.iter().rev().find(|s| s.label.id() == id)
    }

    /// The last step, if any, for adding a note or a rule after the fact.
    pub fn last_mut(&mut self) -> Option<&mut Step<T>> {
        self.steps.last_mut()
    }

    /// The steps, mutably (to attach notes after the fact).
    pub fn steps_mut(&mut self) -> &mut [Step<T>] {
        &mut self.steps
    }

    /// Replaces the label of the last step (an algorithm's default name with the caller's) and,
    /// when given, its rule.
    pub fn rename_last(&mut self, label: Label, rule: Option<Formula>) {
        if let Some(step) = self.steps.last_mut() {
            step.label = label;
            if rule.is_some() {
                step.rule = rule;
            }
        }
    }
}

impl<T> Trace<T> for Derivation<T> {
    #[inline]
    fn enabled(&self) -> bool {
        true
    }

    #[inline]
    fn step(&mut self, make: impl FnOnce() -> Step<T>) {
        self.steps.push(make());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    #[test]
    fn no_trace_never_builds_a_step() {
        let called = Cell::new(false);
        let mut sink = NoTrace;
        Trace::<i32>::step(&mut sink, || {
            called.set(true);
            Step::new(Label::user("x"), Operation::Given, Value::Scalar(1))
        });
        assert!(!called.get());
        assert_eq!(std::mem::size_of::<NoTrace>(), 0);
        assert!(!Trace::<i32>::enabled(&sink));
    }

    #[test]
    fn a_derivation_keeps_steps_in_order() {
        let mut d = Derivation::new();
        d.given(Label::user("a"), Value::Scalar(1));
        d.step(|| Step::new(Label::user("b"), Operation::Product, Value::Scalar(2)));
        let mut r = &mut d; // through the blanket impl for `&mut S`
        assert!(Trace::<i32>::enabled(&r));
        Trace::step(&mut r, || {
            Step::new(Label::user("c"), Operation::Product, Value::Scalar(3))
        });
        assert_eq!(d.len(), 3);
        assert_eq!(d.find("b").map(|s| &*s.value), Some(&Value::Scalar(2)));
        d.rename_last(Label::user("z"), None);
        assert!(d.find("c").is_none());
        assert!(d.find("z").is_some());
    }
}

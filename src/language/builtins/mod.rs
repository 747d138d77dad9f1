//! The built-in functions as data: one [`Spec`] per builtin — its name and aliases, how a call
//! is written, what it gives, how many arguments it takes, whether a derivation shows its own
//! rule, and the function that runs it — grouped by concern: numbers and vectors
//! (`scalars.rs`), the algebra of quaternions and dual quaternions (`algebra.rs`), motions
//! (`motions.rs`), powers and interpolation (`powers.rs`), lines and planes (`figures.rs`), and
//! what they share (`args.rs`). The evaluator, `--help`'s function list, arity errors, "did you
//! mean" and the README's table (a test) all read the one table, [`Table::ALL`].
//!
//! A spec's function is generic over the scalar `T` and the trace sink `S`, and a `static`
//! cannot hold a generic function; so the table is an associated constant of
//! `Table<T, S>`, one per instantiation (its data, the same in each, are read at one,
//! [`specs`]), and a [`Builtin`] is a place in it.

mod algebra;
mod args;
mod figures;
mod motions;
mod powers;
mod scalars;
#[cfg(test)]
mod tests;
mod trig;

use std::marker::PhantomData;

use super::error::{ErrorKind, LangError};
use super::limits::LanguageLimits;
use super::span::Span;
use super::value::{LangScalar, Value};
use crate::formula::Formula;
use crate::trace::{Derivation, Label, Names, NoTrace, Trace};

pub(crate) use args::Labels;

/// One built-in function: everything the language knows about it.
pub(crate) struct Spec<T, S> {
    /// The name a program calls it by (the signature's, before the bracket).
    pub(crate) name: &'static str,
    /// Other names for it (`rotate` for `rotation`), listed after every main name.
    pub(crate) aliases: &'static [&'static str],
    /// How a call is written, an optional argument in brackets:
    /// `rotation(axis, angle[, through])`.
    pub(crate) signature: &'static str,
    /// What it gives, in one line.
    pub(crate) doc: &'static str,
    /// How many arguments it takes: (fewest, most), as the signature writes them.
    pub(crate) arity: (usize, usize),
    /// Whether a derivation shows its own rule.
    pub(crate) traced: Traced,
    /// Runs it on arguments as many as [`arity`](Self::arity) allows.
    pub(crate) run: Run<T, S>,
}

impl<T, S> Spec<T, S> {
    /// The untraced builtin written `signature` (its name and arity are read from it), which
    /// gives `doc` and runs `run`; a signature that does not read is a compile error.
    pub(super) const fn new(signature: &'static str, doc: &'static str, run: Run<T, S>) -> Self {
        let (name, arity) = read_signature(signature);
        Spec {
            name,
            aliases: &[],
            signature,
            doc,
            arity,
            traced: Traced::No,
            run,
        }
    }

    /// The same, also called by `aliases`.
    pub(super) const fn aliases(mut self, aliases: &'static [&'static str]) -> Self {
        self.aliases = aliases;
        self
    }

    /// The same, traced: `defaults` is as in [`Traced::Yes`].
    pub(super) const fn traced(mut self, defaults: fn(usize) -> Defaults) -> Self {
        self.traced = Traced::Yes(defaults);
        self
    }
}

/// The name of `name(a, b[, c])` and how many arguments it takes, (2, 3): one more than the
/// commas before the bracket, and as many more as the commas in it.
const fn read_signature(signature: &'static str) -> (&'static str, (usize, usize)) {
    let bytes = signature.as_bytes();
    let mut open = 0;
    while open < bytes.len() && bytes[open] != b'(' {
        open += 1;
    }
    let (head, _) = bytes.split_at(open);
    let Ok(name) = std::str::from_utf8(head) else {
        panic!("a builtin's name is text");
    };
    let (mut fewest, mut optional, mut in_brackets) = (1, 0, false);
    let mut i = open;
    while i < bytes.len() {
        match bytes[i] {
            b'[' => in_brackets = true,
            b']' => in_brackets = false,
            b',' if in_brackets => optional += 1,
            b',' => fewest += 1,
            _ => {}
        }
        i += 1;
    }
    assert!(
        open + 2 < bytes.len() && bytes[bytes.len() - 1] == b')',
        "a builtin's signature is name(arguments)"
    );
    (name, (fewest, fewest + optional))
}

// by hand: a derive would ask `T: Copy`
impl<T, S> Clone for Spec<T, S> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T, S> Copy for Spec<T, S> {}

impl<T, S> std::fmt::Debug for Spec<T, S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Spec")
            .field("name", &self.name)
            .field("aliases", &self.aliases)
            .field("signature", &self.signature)
            .field("doc", &self.doc)
            .field("arity", &self.arity)
            .finish_non_exhaustive()?;
        // the default labels of a call with the fewest arguments
        if let Traced::Yes(defaults) = self.traced {
            let d = defaults(self.arity.0);
            write!(f, ", traced as {:?} from {:?}", d.out, d.inputs)?;
        }
        Ok(())
    }
}

/// How a builtin runs: on a call whose argument count is within the spec's arity, recording
/// its steps in `S`.
pub(crate) type Run<T, S> = fn(&Call<'_, T>, &mut S) -> Out<T>;

/// What a builtin gives: its value, or the error at the call.
pub(crate) type Out<T> = Result<Value<T>, LangError>;

/// Whether a derivation shows a builtin's own rule.
#[derive(Clone, Copy)]
pub(crate) enum Traced {
    /// No: a `let` of a call is one step, the call as written, evaluated (`sqrt`, `dot`).
    No,
    /// Yes: a `let` of a call runs the geometry's traced twin (`rotation_with`, …) under the
    /// `let`'s name. The function gives, for a call with that many arguments, the default labels
    /// the run passes to the twin: the result's when nothing names it (α_r for a rotation, α_t
    /// for a translation), and each input's when it is written as an expression.
    Yes(fn(usize) -> Defaults),
}

/// The labels a traced builtin's steps have when the program gives none: a view of one of the
/// geometry's (or the builtin's own) `Names`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Defaults {
    /// The result's label.
    pub(crate) out: &'static Label,
    /// The inputs' labels, in the twin's order.
    pub(crate) inputs: &'static [Label],
}

impl Defaults {
    /// The labels of `names`.
    pub(crate) fn of<const N: usize>(names: &'static Names<N>) -> Self {
        Defaults {
            out: &names.out,
            inputs: &names.inputs,
        }
    }
}

/// A call of a builtin, its arguments evaluated.
pub(crate) struct Call<'a, T> {
    /// The whole call (where an error about an argument points).
    pub(crate) span: Span,
    /// The arguments' values.
    pub(crate) args: &'a [Value<T>],
    /// The labels of a traced call (`None`: untraced).
    pub(crate) labels: Option<&'a Labels<'a>>,
    /// The caller's limits.
    pub(crate) limits: &'a LanguageLimits,
}

/// The table of builtins over the scalar `T`, recording steps in `S`.
pub(crate) struct Table<T, S>(PhantomData<fn() -> (T, S)>);

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    /// Every builtin, in the order `--help` lists them (each group's specs are in its file).
    const ALL: [Spec<T, S>; 36] = [
        Self::SQRT,
        Self::COS,
        Self::SIN,
        Self::TAN,
        Self::COT,
        Self::SEC,
        Self::CSC,
        Self::ACOS,
        Self::ASIN,
        Self::ATAN,
        Self::EXP,
        Self::POINT,
        Self::COORDS,
        Self::ROTATION,
        Self::TRANSLATION,
        Self::TRANSFORM,
        Self::CONJ1,
        Self::CONJ2,
        Self::CONJ3,
        Self::NORM,
        Self::INV,
        Self::REAL,
        Self::DUAL,
        Self::MATRIX,
        Self::DOT,
        Self::CROSS,
        Self::SCREW,
        Self::SCREW_PARAMS,
        Self::LINE,
        Self::PLUCKER,
        Self::TRANSFORM_LINE,
        Self::PLANE,
        Self::TRANSFORM_PLANE,
        Self::FROM_MATRIX,
        Self::POW,
        Self::SCLERP,
    ];
}

/// The table over `T`, recording in `S` (a constant, so this is free).
fn table<'a, T: LangScalar, S: Trace<T>>() -> &'a [Spec<T, S>] {
    &Table::<T, S>::ALL
}

/// The table's data (names, signatures, arities), which are the same over every scalar: read
/// at one.
pub(crate) fn specs() -> &'static [Spec<f64, NoTrace>] {
    table()
}

/// A built-in function: its place in the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Builtin(usize);

impl Builtin {
    fn spec<T: LangScalar, S: Trace<T>>(self) -> Option<Spec<T, S>> {
        table().get(self.0).copied()
    }

    /// Whether a derivation shows this function's own rule (rotation, translation, …).
    pub(crate) fn traced(self) -> bool {
        specs()
            .get(self.0)
            .is_some_and(|s| matches!(s.traced, Traced::Yes(_)))
    }

    /// Whether this function makes a motion of its angle argument, whose coefficients are
    /// cos and sin of half the angle (`rotation`, `screw`).
    pub(crate) fn uses_half_angles(self) -> bool {
        specs()
            .get(self.0)
            .is_some_and(|s| matches!(s.name, "rotation" | "screw"))
    }

    /// The label a traced call with `n` arguments gives its result when nothing names it
    /// (α_r for a rotation, α_t for a translation, ξ̃ for a moved point).
    pub(crate) fn default_out(self, n: usize) -> Label {
        match specs().get(self.0).map(|s| s.traced) {
            Some(Traced::Yes(defaults)) => defaults(n).out.clone(),
            _ => Label::user("value"),
        }
    }
}

/// The builtin called `name` (or an alias).
pub(crate) fn find(name: &str) -> Option<Builtin> {
    specs()
        .iter()
        .position(|s| s.name == name || s.aliases.contains(&name))
        .map(Builtin)
}

/// Every function name, aliases last.
pub(crate) fn names() -> impl Iterator<Item = &'static str> {
    let all = specs();
    let aliases = all.iter().flat_map(|s| s.aliases.iter().copied());
    all.iter().map(|s| s.name).chain(aliases)
}

/// An error unless `spec` takes `got` arguments (at the function's name).
fn check_arity<T, S>(spec: &Spec<T, S>, span: Span, got: usize) -> Result<(), LangError> {
    let (lo, hi) = spec.arity;
    if (lo..=hi).contains(&got) {
        return Ok(());
    }
    let words = match spec.arity {
        (1, 1) => "1 argument".to_string(),
        (m, n) if m == n => format!("{m} arguments"),
        (m, n) => format!("{m} or {n} arguments"),
    };
    Err(LangError::new(
        ErrorKind::Type,
        span,
        format!(
            "{} takes {words}; it was given {got} argument{}",
            spec.signature,
            if got == 1 { "" } else { "s" }
        ),
    )
    .with_expected(spec.signature.to_string()))
}

/// Runs `spec` on `call`, after checking its argument count.
fn run<T: LangScalar, S: Trace<T>>(
    spec: Option<Spec<T, S>>,
    name_span: Span,
    call: &Call<'_, T>,
    trace: &mut S,
) -> Result<Value<T>, LangError> {
    let spec = spec.ok_or_else(|| {
        LangError::new(ErrorKind::Name, name_span, "the evaluator lost a builtin")
    })?;
    check_arity(&spec, name_span, call.args.len())?;
    (spec.run)(call, trace)
}

/// Runs `b` on `args` (untraced), within `limits`.
pub(crate) fn call<T: LangScalar>(
    b: Builtin,
    name_span: Span,
    span: Span,
    args: &[Value<T>],
    limits: &LanguageLimits,
) -> Result<Value<T>, LangError> {
    let call = Call {
        span,
        args,
        labels: None,
        limits,
    };
    run(b.spec(), name_span, &call, &mut NoTrace)
}

/// How a traced call names things: the label of each argument (its name, or the formula of the
/// expression it was written as), the label of the result, and the identifiers the program has
/// bound.
pub(crate) struct Naming<'a> {
    /// Each argument's name (`Ok`) or expression (`Err`).
    pub(crate) inputs: &'a [Result<Label, Formula>],
    /// The result's label.
    pub(crate) out: Label,
    /// The identifiers of the bound names.
    pub(crate) taken: &'a [String],
}

/// Runs `b` on `args` within `limits`, recording its steps under `naming` in `derivation`
/// (when there is one).
pub(crate) fn call_traced<T: LangScalar>(
    b: Builtin,
    (name_span, span): (Span, Span),
    args: &[Value<T>],
    naming: Naming<'_>,
    limits: &LanguageLimits,
    derivation: Option<&mut Derivation<T>>,
) -> Result<Value<T>, LangError> {
    let labels = Labels {
        given: std::borrow::Cow::Borrowed(naming.inputs),
        out: naming.out,
        taken: naming.taken,
    };
    let call = Call {
        span,
        args,
        labels: Some(&labels),
        limits,
    };
    match derivation {
        Some(d) => run(b.spec(), name_span, &call, d),
        None => run(b.spec(), name_span, &call, &mut NoTrace),
    }
}

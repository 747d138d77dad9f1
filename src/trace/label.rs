//! Labels: the names of quantities in a derivation (`\alpha_t`, `\tilde{\xi}`, a user's name).

use crate::formula::{Accent, Formula, Symbol};

/// The name of a quantity: a base symbol, an optional accent over it and an optional
/// subscript, e.g. `\hat{\alpha}_t` (α̂_t).
///
/// Labels from the program are `const` ([`Label::new`], [`Label::sub`], [`Label::accented`]);
/// labels from users are escaped ([`Label::user`]), so a name such as `\input{secrets.tex}`
/// appears as text in every output.
///
/// # Examples
/// ```
/// use exactdq::formula::{Accent, Symbol};
/// use exactdq::render::{latex, text};
/// use exactdq::trace::Label;
/// const ALPHA: Symbol = Symbol::spelled(r"\alpha", "alpha", "α");
/// const T: Symbol = Symbol::from_static("t", "t");
/// let hat_t = Label::accented(Accent::Hat, ALPHA, Some(T));
/// assert_eq!(latex(&hat_t.formula()), r"\hat{\alpha}_t");
/// assert_eq!(text(&hat_t.formula()), "α̂_t");
/// assert_eq!(hat_t.id(), "alpha_t_hat");
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Label {
    base: Symbol,
    accent: Option<Accent>,
    sub: Option<Symbol>,
}

impl Label {
    /// The label `base`.
    #[must_use]
    pub const fn new(base: Symbol) -> Self {
        Label {
            base,
            accent: None,
            sub: None,
        }
    }

    /// The label `base_sub`, e.g. `\alpha_r`.
    #[must_use]
    pub const fn sub(base: Symbol, sub: Symbol) -> Self {
        Label {
            base,
            accent: None,
            sub: Some(sub),
        }
    }

    /// The label `accent(base)_sub`, e.g. `\bar{\alpha}_r`.
    #[must_use]
    pub const fn accented(accent: Accent, base: Symbol, sub: Option<Symbol>) -> Self {
        Label {
            base,
            accent: Some(accent),
            sub,
        }
    }

    /// A label from user text, escaped for every output (see [`Symbol::user`]).
    #[must_use]
    pub fn user(name: &str) -> Self {
        Label::new(Symbol::user(name))
    }

    /// The same label with `accent` over the base (replacing any accent it had).
    #[must_use]
    pub fn with_accent(&self, accent: Accent) -> Self {
        Label {
            accent: Some(accent),
            ..self.clone()
        }
    }

    /// The accent over the base, if any.
    #[must_use]
    pub fn accent(&self) -> Option<Accent> {
        self.accent
    }

    /// The label as a formula: `Sub(Accent(base), sub)`.
    #[must_use]
    pub fn formula(&self) -> Formula {
        let base = Formula::sym(self.base.clone());
        let base = match self.accent {
            Some(a) => Formula::accent(a, base),
            None => base,
        };
        match &self.sub {
            Some(s) => Formula::subscript(base, Formula::sym(s.clone())),
            None => base,
        }
    }

    /// The label's component `n` (1-based) as a formula, e.g. `u_1` for the label `u`, or
    /// `X_{t,1}` for `X_t`.
    #[must_use]
    pub fn component(&self, n: u8) -> Formula {
        let base = Label {
            sub: None,
            ..self.clone()
        }
        .formula();
        let index = Formula::int(n);
        let script = match &self.sub {
            Some(s) => Formula::Sym(Symbol::new(
                format!("{},{n}", s.latex()),
                format!("{}{n}", s.plain()),
            )),
            None => index,
        };
        Formula::subscript(base, script)
    }

    /// A machine name in the plain syntax's identifier characters: the base's plain spelling,
    /// then `_` and the subscript, then `_` and the accent (`alpha_t_hat`, `xi_tilde`).
    #[must_use]
    pub fn id(&self) -> String {
        let mut id = self.base.plain().to_owned();
        if let Some(s) = &self.sub {
            id.push('_');
            id.push_str(s.plain());
        }
        if let Some(a) = self.accent {
            id.push('_');
            id.push_str(a.plain());
        }
        id
    }
}

/// The labels of one traced call: the result's and its inputs'.
///
/// The untraced functions pass `static` defaults; a derivation passes its own.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Names<const N: usize> {
    /// The label of the result.
    pub out: Label,
    /// The labels of the inputs, in the order of the function's parameters.
    pub inputs: [Label; N],
}

impl<const N: usize> Names<N> {
    /// Labels for a call with `N` inputs.
    #[must_use]
    pub const fn new(out: Label, inputs: [Label; N]) -> Self {
        Names { out, inputs }
    }
}

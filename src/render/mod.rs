//! Presentation: LaTeX, plain syntax, Unicode text and JSON, all from one format-neutral
//! [`Formula`] tree; and derivations in all of them.
//!
//! Every value converts to a [`Formula`] through [`ToFormula`]; a backend then spells the tree:
//! [`latex`](fn@latex) / [`ToLatex::latex`] for LaTeX ([`latex_with`] for inline fractions),
//! [`plain`](fn@plain) / `Display` / [`ToPlain::plain`] for plain text in the expression
//! language's syntax, [`text`](fn@text) for Unicode text a reader sees in a terminal. The number
//! and algebra layers know nothing of this module (their `Display` impls are in `plain.rs`).
//!
//! A [`Derivation`](crate::trace::Derivation) renders as LaTeX fragments (one per step,
//! `latex_fragments`), one `align*` block (`to_align`), Unicode text (`to_text`) and JSON
//! (`to_json`); a [`Report`] adds a title, a summary and the f64 cross-check, and renders as a
//! standalone LaTeX document (`to_document`). [`RenderOptions`] picks the layout, the fractions
//! and the line width. The JSON is built from the typed schema in [`json`] and written by
//! `serde_json`, so a program reads it back into the same types.
//!
//! ```
//! use exactdq::render::{ToLatex, latex};
//! use exactdq::{Dual, rational};
//!
//! let x = Dual { real: rational(1, 6), dual: rational(-3, 2) };
//! assert_eq!(latex(&x), r"\frac{1}{6} - \frac{3}{2}\varepsilon");
//! assert_eq!(format!("{}", x.latex()), r"\frac{1}{6} - \frac{3}{2}\varepsilon");
//! assert_eq!(x.to_string(), "1/6 - 3/2*eps");
//! ```
//!
//! # Layout rules (the paper's, the same in every backend)
//!
//! 1. **Zeros are omitted**: a zero term is dropped; a value with no terms left is `0`.
//! 2. **Unit coefficients are omitted**: `i`, not `1 i`; `\varepsilon j`, not `1\varepsilon j`;
//!    a coefficient `-1` leaves just the sign (`- k`).
//! 3. **Signs are folded**: a negative term is subtracted (`a - b`, never `a + -b`); a leading
//!    negative term starts with `-`. Signs of factors are lifted in front of the product.
//! 4. **Rationals** are `n` or `\frac{n}{d}` (`n/d`). **A surd** `b√D` with `b = ±p/q` is one
//!    term: `\sqrt{3}`, `2\sqrt{3}`, `\frac{\sqrt{3}}{2}`, `\frac{3\sqrt{3}}{4}`
//!    (`sqrt(3)`, `2*sqrt(3)`, `sqrt(3)/2`, `3*sqrt(3)/4`), with the sign in front. An element
//!    `a + b√D` of ℚ(√D) is the rational part, then the surd term.
//! 5. **`f64`** values are integers when integral, otherwise Rust's shortest round-trip decimal
//!    (`0.8660254037844386`); with an exponent when `|x| < 1e-5` or `|x| ≥ 1e16` (LaTeX
//!    `1.2 \times 10^{-300}`, text and plain `1.2e-300`, the same shortest digits); `-0.0` is `0`.
//! 6. **A dual number** `a + bε` is `a`, then `b` times `ε` (`\frac{3}{4}\varepsilon`). **A
//!    quaternion** is `w`, then `x i`, `y j`, `z k`.
//! 7. **A dual quaternion** (the default [`Layout::Paper`]) is the scalar part as a dual number,
//!    then, for each unit `i`, `j`, `k`, its dual-number coefficient times the unit. Other
//!    layouts: [`Layout::Terms`] (eight terms, `… + 4\varepsilon i`), [`Layout::Parts`]
//!    (`r + \varepsilon\left(d\right)`) and [`Layout::ScalarVector`] (`(s, (v₁, v₂, v₃))`, each
//!    a dual number), through [`dual_quaternion_formula`].
//! 8. **Coefficient times unit** (rules 6 and 7): the coefficient comes first. A coefficient
//!    that is a sum of two or more terms is parenthesised (`\left(\frac{1}{3} + \sqrt{3}\right)
//!    i`, `\left(\frac{5}{12} - \frac{\sqrt{3}}{2}\right)\varepsilon`). A single-term
//!    coefficient is not: a product merges into one product (`4\varepsilon i`,
//!    `\left(\frac{1}{3} + \sqrt{3}\right)\varepsilon j`), and a negative one folds into the
//!    surrounding sum (`1 - \frac{1}{3}\varepsilon i`, where the paper prints
//!    `1 + \left(-\frac{1}{3}\varepsilon\right) i`).
//! 9. **Parentheses only where precedence needs them**, decided in one place for every
//!    backend (from loosest to tightest: `=`, sum, unary minus, product, power, atom; a
//!    LaTeX `\frac` binds like a power, a plain `a/b` like a product). LaTeX writes
//!    `\left(…\right)`, plain text `(…)`.
//! 10. **LaTeX spacing** in a product: a space before a factor that starts with a letter
//!     (`\frac{1}{6} i`, `\varepsilon i`, `\right) i`), ` \cdot ` before one that starts with a
//!     digit, nothing otherwise (`3\sqrt{3}`, `\frac{3}{4}\varepsilon`).
//!
//! So the paper's α renders as
//! `\frac{\sqrt{3}}{2} + \frac{3}{4}\varepsilon + \left(\frac{1}{6} + \left(-\frac{1}{6} -
//! \frac{3\sqrt{3}}{4}\right)\varepsilon\right) i + …`, and in plain text as
//! `sqrt(3)/2 + 3/4*eps + (1/6 + (-1/6 - 3*sqrt(3)/4)*eps)*i + …`.
//!
//! [`Formula`]: crate::formula::Formula
//! [`ToFormula`]: crate::formula::ToFormula
//! [`Layout::Paper`]: crate::formula::Layout::Paper
//! [`Layout::Terms`]: crate::formula::Layout::Terms
//! [`Layout::Parts`]: crate::formula::Layout::Parts
//! [`Layout::ScalarVector`]: crate::formula::Layout::ScalarVector
//! [`dual_quaternion_formula`]: crate::formula::dual_quaternion_formula

mod breaking;
mod derivation;
mod document;
pub mod json;
mod latex;
mod plain;
#[cfg(test)]
mod tests;
mod text;
mod walk;

pub use derivation::{
    RenderOptions, definitions_latex, definitions_text, note_latex, note_text, step_formula,
    value_formula,
};
pub(crate) use derivation::{closed_formula, closed_value_formula};
pub use document::Report;
pub use latex::{Latex, ToLatex, latex, latex_with};
pub(crate) use plain::write_plain;
pub use plain::{Plain, ToPlain, plain};
pub use text::text;

//! The paper's Example 1 (Kureš, *A very quick introduction to moving in space using dual
//! quaternions*) as one generic computation, and as a derivation.
//!
//! The point X = (4, 2, 2) is rotated about the unit axis u = (1/3, 2/3, 2/3) through the
//! origin by φ = π/3, then translated by v = (−3, −2, −1). [`example_1_with`] computes every
//! quantity the paper prints, in the paper's order and notation (ξ, α_r, ᾱ_r, α_t, α̂_t,
//! α = α_t·α_r, α̃ = α̃_r·α̂_t, ξ̃ = α ξ α̃, X̃), over any scalar that has the needed cosines —
//! exactly in ℚ(√3), approximately in `f64`, the same code for both — and reports each step to a
//! [`Trace`] sink: [`example_1`] records nothing, [`example_1_derivation`] keeps the steps.
//!
//! The paper calls α̂_t "the conjugate of the second kind" but prints 1 − 3/2 εi − εj − 1/2 εk,
//! which is the *combined* conjugate r̄ − εd̄ of α_t (equal to α_t itself for a translation), not
//! the dual-number conjugate r − εd. The derivation computes it with the combined conjugate,
//! shows the rule `α̂_t = α̃_t`, and adds a note; [`PaperExample::alpha_t_hat`] says the same.
//!
//! [`example_1_report`] is the derivation with its title and the f64 cross-check of X̃, which
//! writes itself as LaTeX, text, JSON or a standalone document ([`example_1_document`]). The
//! main job, `exactdq paper` (or `exactdq verify examples/paper-example-1.tex --steps`), is the
//! language's: it verifies the paper's own text against the same computation.

use crate::algebra::{Conjugate, DualQuaternion};
use crate::check::cross_check;
use crate::error::Result;
use crate::formula::{Accent, Formula, ToFormula};
use crate::geometry::{
    Angle, Vector3, conjugate, conjugate_with, first_then_with, point_coords_with, point_with,
    product_with, rotation_with, sandwich_with, translation_with,
};
use crate::render::{RenderOptions, Report};
use crate::scalar::{Q3, Rational, Sqrt, Trig, rational};
use crate::trace::{Derivation, Label, Names, NoTrace, Note, Operation, Step, Trace, Value};

/// Every quantity of Example 1, named as the paper names it.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperExample<T> {
    /// ξ = 1 + 4εi + 2εj + 2εk, the point X = (4, 2, 2).
    pub xi: DualQuaternion<T>,
    /// α_r, the rotation by π/3 about (1/3, 2/3, 2/3).
    pub alpha_r: DualQuaternion<T>,
    /// ᾱ_r, its conjugate of the first kind (r̄ + εd̄).
    pub alpha_r_bar: DualQuaternion<T>,
    /// α_t, the translation by (−3, −2, −1).
    pub alpha_t: DualQuaternion<T>,
    /// α̂_t as the paper prints it: the **combined** (third-kind) conjugate r̄ − εd̄ of α_t, which
    /// the paper labels "second kind".
    pub alpha_t_hat: DualQuaternion<T>,
    /// α = α_t · α_r, rotation followed by translation.
    pub alpha: DualQuaternion<T>,
    /// α̃ = α̃_r · α̂_t, the combined conjugate of α.
    pub alpha_tilde: DualQuaternion<T>,
    /// ξ̃ = α ξ α̃, the moved point as a dual quaternion.
    pub xi_tilde: DualQuaternion<T>,
    /// X̃, the moved point: (−1/3, 1/3 + √3, 4/3 − √3).
    pub x_tilde: Vector3<T>,
}

/// The paper's data: the point X, the axis u, the angle φ and the translation v.
pub fn example_1_data() -> (
    Vector3<Rational>,
    Vector3<Rational>,
    Angle,
    Vector3<Rational>,
) {
    (
        [rational(4, 1), rational(2, 1), rational(2, 1)],
        [rational(1, 3), rational(2, 3), rational(2, 3)],
        Angle::degrees(60),
        [rational(-3, 1), rational(-2, 1), rational(-1, 1)],
    )
}

/// The paper's labels.
pub mod labels {
    use crate::formula::Accent;
    use crate::geometry::names as n;
    use crate::trace::Label;

    /// X, the point.
    pub const X: Label = Label::new(n::X);
    /// u, the axis.
    pub const U: Label = Label::new(n::U);
    /// φ, the angle.
    pub const PHI: Label = Label::new(n::PHI);
    /// v, the translation.
    pub const V: Label = Label::new(n::V);
    /// ξ.
    pub const XI: Label = Label::new(n::XI);
    /// α_r.
    pub const ALPHA_R: Label = Label::sub(n::ALPHA, n::SUB_R);
    /// ᾱ_r.
    pub const ALPHA_R_BAR: Label = Label::accented(Accent::Bar, n::ALPHA, Some(n::SUB_R));
    /// α̃_r.
    pub const ALPHA_R_TILDE: Label = Label::accented(Accent::Tilde, n::ALPHA, Some(n::SUB_R));
    /// α_t.
    pub const ALPHA_T: Label = Label::sub(n::ALPHA, n::SUB_T);
    /// α̂_t.
    pub const ALPHA_T_HAT: Label = Label::accented(Accent::Hat, n::ALPHA, Some(n::SUB_T));
    /// α.
    pub const ALPHA: Label = Label::new(n::ALPHA);
    /// α̃.
    pub const ALPHA_TILDE: Label = Label::accented(Accent::Tilde, n::ALPHA, None);
    /// ξ̃.
    pub const XI_TILDE: Label = Label::accented(Accent::Tilde, n::XI, None);
    /// X̃.
    pub const X_TILDE: Label = Label::accented(Accent::Tilde, n::X, None);
}

/// Computes Example 1 over the scalar `T`, recording nothing.
///
/// # Errors
/// The field's error when cos(π/6) or sin(π/6) is not in it (for example over [`Rational`]:
/// "rotation by π/3 about (1/3, 2/3, 2/3): cos(π/6) is not in ℚ; it needs √3").
///
/// # Examples
/// The paper's result, exactly, and the same function in `f64`:
/// ```
/// use exactdq::paper::example_1;
/// use exactdq::check::cross_check;
/// use exactdq::{Q3, rational};
/// let exact = example_1::<Q3>()?;
/// assert_eq!(
///     exact.x_tilde,
///     [
///         Q3::from(rational(-1, 3)),
///         Q3::new(rational(1, 3), rational(1, 1)),  // 1/3 + √3
///         Q3::new(rational(4, 3), rational(-1, 1)), // 4/3 − √3
///     ]
/// );
/// let float = example_1::<f64>()?;
/// assert!(cross_check(&exact.x_tilde, &float.x_tilde).agrees_within(1e-12));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn example_1<T: Trig + Sqrt>() -> Result<PaperExample<T>> {
    example_1_with(&mut NoTrace)
}

/// Computes Example 1 over the scalar `T`, reporting every step to `trace` in the paper's order:
/// the given X, u, φ, v, then ξ, α_r, ᾱ_r, α_t, α̂_t, α, α̃, ξ̃, X̃.
///
/// # Errors
/// As [`example_1`].
pub fn example_1_with<T: Trig + Sqrt>(trace: &mut impl Trace<T>) -> Result<PaperExample<T>> {
    use labels::*;
    let (x, u, phi, v) = example_1_data();
    let lift = |c: &Vector3<Rational>| c.clone().map(|r| T::from_rational(&r));
    let (x, u, v) = (lift(&x), lift(&u), lift(&v));
    trace.step(|| Step::new(X, Operation::Given, Value::Point(x.clone())));
    trace.step(|| Step::new(U, Operation::Given, Value::Vector(u.clone())));
    trace.step(|| Step::new(PHI, Operation::Given, Value::Angle(phi)));
    trace.step(|| Step::new(V, Operation::Given, Value::Vector(v.clone())));

    let xi = point_with(x, &Names::new(XI, [X]), trace);
    let alpha_r = rotation_with(u, phi, &Names::new(ALPHA_R, [U, PHI]), trace)?;
    let alpha_r_bar = conjugate_with(
        Conjugate::Quaternion,
        &alpha_r,
        &Names::new(ALPHA_R_BAR, [ALPHA_R]),
        trace,
    );
    let alpha_t = translation_with(v, &Names::new(ALPHA_T, [V]), trace);
    // the paper's "second kind" label on the value of the combined conjugate
    let alpha_t_hat = conjugate_with(
        Conjugate::Combined,
        &alpha_t,
        &Names::new(ALPHA_T_HAT, [ALPHA_T]),
        trace,
    );
    let alpha = first_then_with(
        &alpha_r,
        &alpha_t,
        &Names::new(ALPHA, [ALPHA_R, ALPHA_T]),
        trace,
    );
    let alpha_r_tilde = conjugate(Conjugate::Combined, &alpha_r);
    let alpha_tilde = product_with(
        &alpha_r_tilde,
        &alpha_t_hat,
        &Names::new(ALPHA_TILDE, [ALPHA_R_TILDE, ALPHA_T_HAT]),
        trace,
    );
    let xi_tilde = sandwich_with(
        &alpha,
        &xi,
        &alpha_tilde,
        &Names::new(XI_TILDE, [ALPHA, XI, ALPHA_TILDE]),
        trace,
    );
    let x_tilde = point_coords_with(&xi_tilde, &Names::new(X_TILDE, [XI_TILDE]), trace);
    Ok(PaperExample {
        xi,
        alpha_r,
        alpha_r_bar,
        alpha_t,
        alpha_t_hat,
        alpha,
        alpha_tilde,
        xi_tilde,
        x_tilde,
    })
}

/// Example 1 as a [`Derivation`] over `T`: the steps of [`example_1_with`], with the notes on
/// the paper's conjugate labels (DESIGN.md §1) attached to ᾱ_r, α̂_t and α̃.
///
/// # Errors
/// As [`example_1`].
///
/// # Examples
/// ```
/// use exactdq::paper::example_1_derivation;
/// use exactdq::algebra::Conjugate;
/// use exactdq::trace::Operation;
/// use exactdq::Q3;
/// let d = example_1_derivation::<Q3>()?;
/// let hat = d.find("alpha_t_hat").expect("the step α̂_t");
/// assert_eq!(hat.operation, Operation::Conjugate(Conjugate::Combined)); // not Conjugate::Dual
/// assert!(hat.note.is_some());
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn example_1_derivation<T: Trig + Sqrt + ToFormula>() -> Result<Derivation<T>> {
    let mut d = Derivation::new();
    let ex = example_1_with(&mut d)?;
    let label = |l: &Label| l.formula();
    let value = |dq: &DualQuaternion<T>| dq.to_formula();
    let notes = [
        (
            "alpha_r_bar",
            Note::new()
                .text("as ")
                .math(label(&labels::ALPHA_R))
                .text(" has no dual part, this is also its combined conjugate ")
                .math(label(&labels::ALPHA_R_TILDE))
                .text(", used for the conjugate of the motion below"),
        ),
        (
            "alpha_t_hat",
            Note::new()
                .text("the paper calls ")
                .math(label(&labels::ALPHA_T_HAT))
                .text(" the conjugate of the second kind, but the value it prints is the combined conjugate ")
                .math(label(&labels::ALPHA_T.with_accent(Accent::Tilde)))
                .text(" (third kind), which for a translation equals ")
                .math(label(&labels::ALPHA_T))
                .text(" itself; the dual-number conjugate (second kind) would be ")
                .math(value(&ex.alpha_t.conjugate_dual())),
        ),
        ("alpha_tilde", {
            let direct = ex.alpha_tilde == ex.alpha.conjugate_combined();
            Note::new()
                .text("with ")
                .math(Formula::equals([
                    label(&labels::ALPHA_R_TILDE),
                    label(&labels::ALPHA_R_BAR),
                ]))
                .text(" and the combined conjugate ")
                .math(label(&labels::ALPHA_T_HAT))
                .text(
                    if direct {
                        ", this is the combined conjugate of the motion (checked: it equals the combined conjugate of "
                    } else {
                        ", this is the combined conjugate of the motion up to rounding (computed directly from "
                    },
                )
                .math(label(&labels::ALPHA))
                .text("), the conjugate the sandwich needs")
        }),
    ];
    for (id, note) in notes {
        if let Some(step) = d.steps_mut().iter_mut().find(|s| s.label.id() == id) {
            step.note = Some(note);
        }
    }
    // ᾱ_r is also α̃_r (α_r has no dual part): the name the product α̃ = α̃_r · α̂_t takes it by
    if ex.alpha_r_bar == ex.alpha_r.conjugate_combined() {
        if let Some(step) = d
            .steps_mut()
            .iter_mut()
            .find(|s| s.label == labels::ALPHA_R_BAR)
        {
            step.aliases.push(labels::ALPHA_R_TILDE);
        }
    }
    Ok(d)
}

/// The title of Example 1's report.
pub const TITLE: &str = "Example 1 (Kureš): moving a point by a dual quaternion";

/// The summary of Example 1's report.
pub const SUMMARY: &str = "The point X is rotated about the unit axis u through the origin by the angle φ, then translated by v. Every value is exact, in the field ℚ(√3), and the steps follow the paper's order and notation.";

/// Example 1 as a [`Report`] over ℚ(√3): the derivation, and the cross-check of X̃ against the
/// same generic derivation run in `f64`.
///
/// # Errors
/// None in practice (ℚ(√3) holds every value); the type allows the scalar layer's errors.
///
/// # Examples
/// ```
/// use exactdq::render::RenderOptions;
/// let report = exactdq::paper::example_1_report()?;
/// let opts = RenderOptions::default();
/// assert!(report.to_latex(&opts).contains(r"\tilde{X} &= \left[-\frac{1}{3}, \frac{1}{3} + \sqrt{3}, \frac{4}{3} - \sqrt{3}\right]"));
/// assert!(report.to_text(&opts).contains("X̃ = [−1/3, 1/3 + √3, 4/3 − √3]"));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn example_1_report() -> Result<Report<Q3>> {
    let exact = example_1::<Q3>()?;
    let float = example_1::<f64>()?;
    let check = cross_check(&exact.x_tilde, &float.x_tilde);
    Ok(Report {
        title: TITLE.to_owned(),
        summary: SUMMARY.to_owned(),
        derivation: example_1_derivation::<Q3>()?,
        cross_check: Some((labels::X_TILDE, check)),
    })
}

/// The standalone LaTeX document of Example 1 (article + amsmath): the title, the given data,
/// the steps, the result and the f64 cross-check. `pdflatex` compiles it with no errors and no
/// overfull boxes.
///
/// It cannot fail in practice; if the scalar layer ever reported an error, the document would
/// say so in its text.
///
/// # Examples
/// ```
/// let doc = exactdq::paper::example_1_document();
/// assert!(doc.starts_with("\\documentclass"));
/// assert!(doc.contains("\\allowdisplaybreaks"));
/// ```
#[must_use]
pub fn example_1_document() -> String {
    match example_1_report() {
        Ok(report) => report.to_document(&RenderOptions::default()),
        Err(e) => format!(
            "\\documentclass{{article}}\n\\begin{{document}}\n{}\n\\end{{document}}\n",
            crate::escape::latex_text(&e.to_string())
        ),
    }
}

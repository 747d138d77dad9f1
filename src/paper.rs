//! The paper's Example 1 (Kureš, *A very quick introduction to moving in space using dual
//! quaternions*) as one generic computation.
//!
//! The point X = (4, 2, 2) is rotated about the unit axis u = (1/3, 2/3, 2/3) through the
//! origin by φ = π/3, then translated by v = (−3, −2, −1). [`example_1`] computes every quantity
//! the paper prints, in the paper's order, over any scalar that has the needed cosines: exactly
//! in ℚ(√3), approximately in `f64` — the same code for both.
//!
//! The paper calls α̂_t "the conjugate of the second kind" but prints 1 − 3/2 εi − εj − 1/2 εk,
//! which is the *combined* conjugate r̄ − εd̄ of α_t (equal to α_t itself for a translation), not
//! the dual-number conjugate r − εd. [`PaperExample::alpha_t_hat`] follows the printed value and
//! says which conjugate it is.
//!
//! [`report`] lays the whole example out step by step, in LaTeX or plain text: the main job
//! (`cargo run --release --example paper`, or the `exactdq` binary) prints it.

use crate::algebra::DualQuaternion;
use crate::check::cross_check;
use crate::error::Result;
use crate::geometry::{Angle, Vector3, point, point_coords, rotation, transform, translation};
use crate::render::{Formula, ToFormula, latex, plain};
use crate::scalar::{Q3, Rational, Sqrt, ToF64, Trig, rational};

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

/// Computes Example 1 over the scalar `T`.
///
/// # Errors
/// The field's error when cos(π/6) or sin(π/6) is not in it (for example over [`Rational`]:
/// "cos(π/6) is not in ℚ; it needs √3").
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
    let (x, u, phi, v) = example_1_data();
    let lift = |c: Vector3<Rational>| c.map(|r| T::from_rational(&r));
    let xi = point(lift(x));
    let alpha_r = rotation(lift(u), phi)?;
    let alpha_r_bar = alpha_r.conjugate_quaternion();
    let alpha_t = translation(lift(v));
    let alpha_t_hat = alpha_t.conjugate_combined();
    let alpha = &alpha_t * &alpha_r;
    let alpha_tilde = &alpha_r.conjugate_combined() * &alpha_t_hat;
    let xi_tilde = transform(&alpha, &xi);
    let x_tilde = point_coords(&xi_tilde);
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

/// The notation of a [`report`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notation {
    /// LaTeX math lines (`\alpha_r = …`), comments after `%`.
    Latex,
    /// Plain text in the expression syntax (`alpha_r = …`), comments after `#`.
    Plain,
}

/// Example 1 step by step, exactly in ℚ(√3), in the paper's order and notation: the data, ξ,
/// α_r, ᾱ_r, α_t, α̂_t, α = α_t·α_r, α̃ = α̃_r·α̂_t, ξ̃ = α ξ α̃, X̃; then the same generic
/// computation in `f64` and its largest absolute error. One line per step.
///
/// # Errors
/// None in practice (ℚ(√3) holds every value); the type allows the scalar layer's errors.
///
/// # Examples
/// ```
/// use exactdq::paper::{report, Notation};
/// let text = report(Notation::Latex)?;
/// assert!(text.contains(r"\tilde{X} = \left[-\frac{1}{3}, \frac{1}{3} + \sqrt{3}, \frac{4}{3} - \sqrt{3}\right]"));
/// let text = report(Notation::Plain)?;
/// assert!(text.contains("tilde(X) = [-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3)]"));
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn report(notation: Notation) -> Result<String> {
    let show = |x: &dyn ToFormulaDyn| match notation {
        Notation::Latex => latex(&x.formula()),
        Notation::Plain => plain(&x.formula()),
    };
    let vector = |v: &[&dyn ToFormulaDyn], round: bool| {
        let parts: Vec<String> = v.iter().map(|c| show(*c)).collect();
        match (notation, round) {
            (Notation::Latex, true) => format!(r"\left({}\right)", parts.join(", ")),
            (Notation::Latex, false) => format!(r"\left[{}\right]", parts.join(", ")),
            (Notation::Plain, true) => format!("({})", parts.join(", ")),
            (Notation::Plain, false) => format!("[{}]", parts.join(", ")),
        }
    };
    let (x, u, phi, v) = example_1_data();
    let ex = example_1::<Q3>()?;
    let float = example_1::<f64>()?;
    let check = cross_check(&ex.x_tilde, &float.x_tilde);
    let (latex_names, plain_names) = (
        [
            r"X",
            r"\vec{u}",
            r"\varphi",
            r"\vec{v}",
            r"\xi",
            r"\alpha_r",
            r"\bar{\alpha}_r",
            r"\alpha_t",
            r"\hat{\alpha}_t",
            r"\alpha = \alpha_t \cdot \alpha_r",
            r"\tilde{\alpha} = \tilde{\alpha}_r \cdot \hat{\alpha}_t",
            r"\tilde{\xi} = \alpha \cdot \xi \cdot \tilde{\alpha}",
            r"\tilde{X}",
        ],
        [
            "X",
            "u",
            "phi",
            "v",
            "xi",
            "alpha_r",
            "bar(alpha_r)",
            "alpha_t",
            "hat(alpha_t)",
            "alpha = alpha_t*alpha_r",
            "tilde(alpha) = tilde(alpha_r)*hat(alpha_t)",
            "tilde(xi) = alpha*xi*tilde(alpha)",
            "tilde(X)",
        ],
    );
    let names = match notation {
        Notation::Latex => latex_names,
        Notation::Plain => plain_names,
    };
    let comment = match notation {
        Notation::Latex => "%",
        Notation::Plain => "#",
    };
    let angle = match notation {
        Notation::Latex => match phi.numer() {
            1 => format!(r"\frac{{\pi}}{{{}}}", phi.denom()),
            p => format!(r"\frac{{{p}\pi}}{{{}}}", phi.denom()),
        },
        Notation::Plain => format!("{}*pi/{}", phi.numer(), phi.denom()).replacen("1*pi", "pi", 1),
    };
    let q3 = |r: &[Rational; 3]| -> [Q3; 3] { r.clone().map(Q3::from) };
    let (xq, uq, vq) = (q3(&x), q3(&u), q3(&v));
    let lines = [
        format!(
            "{comment} Example 1 (Kureš): rotate X about the unit axis u through the origin by φ, then translate by v; exact in ℚ(√3)"
        ),
        format!(
            "{} = {}",
            names[0],
            vector(&[&xq[0], &xq[1], &xq[2]], false)
        ),
        format!("{} = {}", names[1], vector(&[&uq[0], &uq[1], &uq[2]], true)),
        format!("{} = {angle}", names[2]),
        format!("{} = {}", names[3], vector(&[&vq[0], &vq[1], &vq[2]], true)),
        format!("{} = {}", names[4], show(&ex.xi)),
        format!("{} = {}", names[5], show(&ex.alpha_r)),
        format!(
            "{} = {}  {comment} conjugate of the first kind, r̄ + εd̄",
            names[6],
            show(&ex.alpha_r_bar)
        ),
        format!("{} = {}", names[7], show(&ex.alpha_t)),
        format!(
            "{} = {}  {comment} the paper says \"second kind\"; this value is the combined conjugate r̄ − εd̄ (the dual-number conjugate r − εd would be {})",
            names[8],
            show(&ex.alpha_t_hat),
            show(&ex.alpha_t.conjugate_dual())
        ),
        format!("{} = {}", names[9], show(&ex.alpha)),
        format!("{} = {}", names[10], show(&ex.alpha_tilde)),
        format!("{} = {}", names[11], show(&ex.xi_tilde)),
        format!(
            "{} = {}",
            names[12],
            vector(&[&ex.x_tilde[0], &ex.x_tilde[1], &ex.x_tilde[2]], false)
        ),
        format!(
            "{comment} f64 cross-check: the same generic code in f64 gives {:?}; the exact X̃ rounds to {:?}; largest absolute error {:.1e}",
            float.x_tilde,
            ex.x_tilde.iter().map(ToF64::to_f64).collect::<Vec<_>>(),
            check.max_abs_error
        ),
    ];
    Ok(lines.join("\n") + "\n")
}

/// Object-safe access to [`ToFormula`], so the report can list values of different types.
trait ToFormulaDyn {
    fn formula(&self) -> Formula;
}

impl<X: ToFormula> ToFormulaDyn for X {
    fn formula(&self) -> Formula {
        self.to_formula()
    }
}

//! The default labels of the traced algorithms (what the untraced functions pass), and the
//! symbols they are made of.

use crate::formula::{Accent, Symbol};
use crate::trace::{Label, Names};

/// α.
pub const ALPHA: Symbol = Symbol::spelled(r"\alpha", "alpha", "α");
/// β.
pub const BETA: Symbol = Symbol::spelled(r"\beta", "beta", "β");
/// γ.
pub const GAMMA: Symbol = Symbol::spelled(r"\gamma", "gamma", "γ");
/// ξ, a point as a dual quaternion.
pub const XI: Symbol = Symbol::spelled(r"\xi", "xi", "ξ");
/// φ, an angle.
pub const PHI: Symbol = Symbol::spelled(r"\varphi", "phi", "φ");
/// X, a point.
pub const X: Symbol = Symbol::from_static("X", "X");
/// u, an axis.
pub const U: Symbol = Symbol::from_static("u", "u");
/// v, a translation vector.
pub const V: Symbol = Symbol::from_static("v", "v");
/// N, a dual-number norm.
pub const N: Symbol = Symbol::from_static("N", "N");
/// M, a dual-number magnitude.
pub const M: Symbol = Symbol::from_static("M", "M");
/// p, a point on a rotation axis.
pub const P: Symbol = Symbol::from_static("p", "p");
/// C, the cosine of a half-angle.
pub const C: Symbol = Symbol::from_static("C", "C");
/// S, the sine of a half-angle.
pub const S: Symbol = Symbol::from_static("S", "S");
/// The subscript p (the translation by p).
pub const SUB_P: Symbol = Symbol::from_static("p", "p");
/// The subscript −p (the translation by −p).
pub const SUB_MINUS_P: Symbol = Symbol::spelled("-p", "minus_p", "−p");
/// The subscript r (rotation).
pub const SUB_R: Symbol = Symbol::from_static("r", "r");
/// The subscript t (translation).
pub const SUB_T: Symbol = Symbol::from_static("t", "t");
/// The subscript 1.
pub const SUB_1: Symbol = Symbol::from_static("1", "1");
/// The subscript 2.
pub const SUB_2: Symbol = Symbol::from_static("2", "2");
/// The subscript u (unit).
pub const SUB_U: Symbol = Symbol::from_static("u", "u");
/// H, a homogeneous 4×4 matrix.
pub const H: Symbol = Symbol::from_static("H", "H");
/// R, a 3×3 rotation matrix.
pub const R: Symbol = Symbol::from_static("R", "R");
/// t, the translation of a motion.
pub const VECTOR_T: Symbol = Symbol::from_static("t", "t");
/// L, a Plücker line.
pub const L: Symbol = Symbol::from_static("L", "L");
/// Π, a plane.
pub const PLANE: Symbol = Symbol::spelled(r"\Pi", "Pi", "Π");
/// α⁻¹.
pub const ALPHA_INV: Symbol = Symbol::spelled(r"\alpha^{-1}", "alpha_inv", "α⁻¹");

const fn l(s: Symbol) -> Label {
    Label::new(s)
}

/// `point`: ξ from X.
pub static POINT: Names<1> = Names::new(l(XI), [l(X)]);
/// `point_coords`: X̃ from ξ̃.
pub static READ_BACK: Names<1> = Names::new(
    Label::accented(Accent::Tilde, X, None),
    [Label::accented(Accent::Tilde, XI, None)],
);
/// `rotation`: α_r from u and φ.
pub static ROTATION: Names<2> = Names::new(Label::sub(ALPHA, SUB_R), [l(U), l(PHI)]);
/// `translation`: α_t from v.
pub static TRANSLATION: Names<1> = Names::new(Label::sub(ALPHA, SUB_T), [l(V)]);
/// `product`: γ = α · β.
pub static PRODUCT: Names<2> = Names::new(l(GAMMA), [l(ALPHA), l(BETA)]);
/// `first_then`: α = α₂ · α₁ ("first α₁, then α₂").
pub static FIRST_THEN: Names<2> = Names::new(
    l(ALPHA),
    [Label::sub(ALPHA, SUB_1), Label::sub(ALPHA, SUB_2)],
);
/// `conjugate`: α̃ of α (the accent follows the kind when a derivation names it).
pub static CONJUGATE: Names<1> =
    Names::new(Label::accented(Accent::Tilde, ALPHA, None), [l(ALPHA)]);
/// `transform`: ξ̃ = α ξ α̃.
pub static TRANSFORM: Names<2> =
    Names::new(Label::accented(Accent::Tilde, XI, None), [l(ALPHA), l(XI)]);
/// `transform_point`: X̃ from α and X.
pub static TRANSFORM_POINT: Names<2> =
    Names::new(Label::accented(Accent::Tilde, X, None), [l(ALPHA), l(X)]);
/// `inverse`: α⁻¹ of α.
pub static INVERSE: Names<1> = Names::new(l(ALPHA_INV), [l(ALPHA)]);
/// `normalize`: α_u = α / ‖α‖.
pub static NORMALIZE: Names<1> = Names::new(Label::sub(ALPHA, SUB_U), [l(ALPHA)]);
/// `rotation_cos_sin_half`: α_r from u and the half-angle's cosine C and sine S.
pub static ROTATION_COS_SIN_HALF: Names<3> =
    Names::new(Label::sub(ALPHA, SUB_R), [l(U), l(C), l(S)]);
/// `rotation_about`: α from u, φ and the point p on the axis; the steps between are named
/// α_r (the rotation about the axis through the origin), α_p and α_{−p} (the translations by p
/// and −p).
pub static ROTATION_ABOUT: Names<3> = Names::new(l(ALPHA), [l(U), l(PHI), l(P)]);
/// `to_matrix`: H from α; the steps inside are named R (the rotation matrix) and t (the
/// translation).
pub static TO_MATRIX: Names<1> = Names::new(l(H), [l(ALPHA)]);
/// `transform_line`: L̃ from α and L.
pub static TRANSFORM_LINE: Names<2> =
    Names::new(Label::accented(Accent::Tilde, L, None), [l(ALPHA), l(L)]);
/// `transform_plane`: Π̃ from α and Π.
pub static TRANSFORM_PLANE: Names<2> = Names::new(
    Label::accented(Accent::Tilde, PLANE, None),
    [l(ALPHA), l(PLANE)],
);

/// h, a displacement along a screw axis.
pub const H_DISPLACEMENT: Symbol = Symbol::from_static("h", "h");
/// m, a Plücker moment.
pub const MOMENT: Symbol = Symbol::from_static("m", "m");
/// αⁿ, an integer power.
pub const ALPHA_POW_N: Symbol = Symbol::spelled(r"\alpha^{n}", "alpha_pow_n", "αⁿ");
/// αᵗ, a rational power.
pub const ALPHA_POW_T: Symbol = Symbol::spelled(r"\alpha^{t}", "alpha_pow_t", "αᵗ");

/// `screw`: α from the direction u, the point p on the axis, the angle φ and the displacement h.
pub static SCREW: Names<4> = Names::new(l(ALPHA), [l(U), l(PHI), l(H_DISPLACEMENT), l(P)]);
/// `screw_from_moment`: α from the direction u, the moment m, the angle φ and the displacement h.
pub static SCREW_FROM_MOMENT: Names<4> =
    Names::new(l(ALPHA), [l(U), l(PHI), l(H_DISPLACEMENT), l(MOMENT)]);
/// `pow_int`: αⁿ from α.
pub static POW_INT: Names<1> = Names::new(l(ALPHA_POW_N), [l(ALPHA)]);
/// `pow_rational`: αᵗ from α.
pub static POW_RATIONAL: Names<1> = Names::new(l(ALPHA_POW_T), [l(ALPHA)]);

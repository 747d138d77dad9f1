//! The algebra layer: dual numbers, quaternions and dual quaternions over any scalar [`Ring`].
//!
//! | type | value | product |
//! |---|---|---|
//! | [`Dual<T>`] | `a + bε`, ε² = 0 | `(a + bε)(c + dε) = ac + (ad + bc)ε` |
//! | [`Quaternion<T>`] | `w + xi + yj + zk` | Hamilton: i² = j² = k² = ijk = −1 |
//! | [`DualQuaternion<T>`] | `r + εd`, `r`, `d` quaternions | `r₁r₂ + ε(r₁d₂ + d₁r₂)` |
//!
//! # Conventions
//! - Quaternion components are always in the order `(w, x, y, z)`, the coefficients of
//!   `(1, i, j, k)`: in constructors, fields and [`Quaternion::coefficients`].
//! - The eight coefficients of a dual quaternion are ordered `[1, i, j, k, ε, εi, εj, εk]`
//!   ([`DualQuaternion::coefficients`]).
//! - A dual quaternion has three conjugates, each with its own name (the paper's three kinds):
//!   [`DualQuaternion::conjugate_quaternion`] (first kind, ᾱ = r̄ + εd̄),
//!   [`DualQuaternion::conjugate_dual`] (second kind, α̂ = r − εd) and
//!   [`DualQuaternion::conjugate_combined`] (third kind, α̃ = r̄ − εd̄, the one a point
//!   transform ξ' = α ξ α̃ uses).
//!
//! # Bounds
//! Each method lives under the weakest bound it needs: construction and accessors need nothing,
//! conjugates, norms and products need [`Ring`], inverses need [`Field`]. So everything except
//! division works over any ring, exact or `f64`.
//!
//! # Operators
//! `+`, `-`, `*` and unary `-` come in all four forms (`a op b`, `a op &b`, `&a op b`,
//! `&a op &b`) and as `op=`; `*` by a scalar `T` scales every coefficient. Products of exact
//! values are computed exactly and handed to [`Ring::normalize_many`] once per result.
//!
//! [`Ring`]: crate::Ring
//! [`Field`]: crate::Field
//! [`Ring::normalize_many`]: crate::Ring::normalize_many

mod dual;
mod dual_quaternion;
mod dual_quaternion_ops;
mod quaternion;
mod quaternion_ops;

#[cfg(test)]
mod tests;

pub use dual::Dual;
pub use dual_quaternion::{Conjugate, DualQuaternion};
pub use quaternion::Quaternion;

/// Names a value for an error message: `the quaternion (0, 0, 0, 0)`, its coefficients in their
/// canonical order, each in the scalar's short text ([`Ring::describe`]). The algebra layer does
/// not render (that is `render/`'s job).
///
/// [`Ring::describe`]: crate::Ring::describe
fn describe<T: crate::Ring>(kind: &str, coefficients: &[&T]) -> String {
    let parts: Vec<String> = coefficients.iter().map(|c| c.describe()).collect();
    format!("the {kind} ({})", parts.join(", "))
}

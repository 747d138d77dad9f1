//! Values printed in the angles a user wrote: within [`with_angles`], a [`Real`] of a number
//! field is shown as the polynomial of least degree in cos and sin of those angles that equals
//! it ([`Real::in_angles`]) — `cos(pi/9)`, `2 - 18/5*cos(23*pi/180) - 7/10*sin(23*pi/180)`,
//! `\cos\frac{23\pi}{180}` — instead of over its field's generator.
//!
//! The angles are a scope, not a property of values: a value does not remember how it was
//! made, so two equal values of one field print alike, and the same program prints the same
//! way in every format. The language opens the scope with the angles of the program it runs
//! (every exact angle given to a builtin: `cos`, `sin`, `rotation`, `screw`, …); a library
//! user opens it with the angles of their own computation. Outside a scope, or when a value
//! has no such form (a value of a field none of the angles lies in, or one that would need
//! more than [`MAX_ANGLE_TERMS`] terms), the value prints as before.

use super::{Formula, Symbol};
use crate::scalar::{AngleBasis, AngleTerm, Rational, Real};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed as _};
use std::cell::RefCell;
use std::collections::HashMap;

/// The most terms a value written in angles may have; a longer form is not shown.
pub const MAX_ANGLE_TERMS: usize = 32;

/// The least degree of a radical's field for which the angles are tried: below it radical
/// forms are short (`sqrt(3)/2`, `(sqrt(6) + sqrt(2))/4`) and stay.
const MIN_RADICAL_DEGREE: usize = 8;

/// The angles in force, what each field needs to write values in them, and what was already
/// written.
struct Scope {
    basis: AngleBasis,
    cache: HashMap<Real, Option<Formula>>,
}

thread_local! {
    static SCOPE: RefCell<Option<Scope>> = const { RefCell::new(None) };
}

/// Runs `f` with values of number fields printed in `angles` (each pπ/q as `(p, q)`), on this
/// thread; the previous scope (if any) is restored afterwards.
///
/// # Examples
/// ```
/// use exactdq::formula::with_angles;
/// use exactdq::scalar::{Real, Trig};
/// use exactdq::plain;
/// // cos(π/9) computed from the half angle π/18
/// let c = Real::cos_pi(1, 18)?;
/// let x = Real::from(2) * &c * &c - Real::from(1);
/// // over its field's generator c = cos(π/18) (which x.definitions() defines) …
/// assert_eq!(plain(&x), "-1 + 2*c^2");
/// // … or in the angle π/9, and then with nothing to define
/// assert!(with_angles(&[(1, 9)], || x.definitions()).is_empty());
/// assert_eq!(with_angles(&[(1, 9)], || plain(&x)), "cos(pi/9)");
/// # Ok::<(), exactdq::Error>(())
/// ```
pub fn with_angles<R>(angles: &[(i64, i64)], f: impl FnOnce() -> R) -> R {
    let scope = Scope {
        basis: AngleBasis::new(angles),
        cache: HashMap::new(),
    };
    /// Puts the enclosing scope back, also when `f` unwinds (a spent budget).
    struct Restore(Option<Option<Scope>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            if let Some(previous) = self.0.take() {
                SCOPE.with(|s| *s.borrow_mut() = previous);
            }
        }
    }
    let _restore = Restore(Some(SCOPE.with(|s| s.replace(Some(scope)))));
    f()
}

/// Empties the scope in force (nothing outside a scope): the language's evaluator does so at
/// each statement, whose values are printed in the statement's own angles.
pub(crate) fn clear_angles() {
    SCOPE.with(|s| {
        if let Some(scope) = s.borrow_mut().as_mut() {
            if !scope.basis.angles().is_empty() {
                scope.basis = AngleBasis::new(&[]);
                scope.cache.clear();
            }
        }
    });
}

/// Adds the angle pπ/q to the scope in force (nothing outside a scope, or when it is there).
pub(crate) fn note_angle(p: i64, q: i64) {
    SCOPE.with(|s| {
        if let Some(scope) = s.borrow_mut().as_mut() {
            if !scope.basis.angles().contains(&(p, q)) {
                let mut angles = scope.basis.angles().to_vec();
                angles.push((p, q));
                scope.basis = AngleBasis::new(&angles);
                scope.cache.clear();
            }
        }
    });
}

/// The angles in force (empty outside a scope).
#[must_use]
pub fn angles_in_scope() -> Vec<(i64, i64)> {
    SCOPE.with(|s| {
        s.borrow()
            .as_ref()
            .map(|s| s.basis.angles().to_vec())
            .unwrap_or_default()
    })
}

/// `x` written in the angles in force, when there is such a form.
pub(crate) fn angle_formula(x: &Real) -> Option<Formula> {
    SCOPE.with(|s| {
        let mut scope = s.borrow_mut();
        let scope = scope.as_mut()?;
        if scope.basis.angles().is_empty() {
            return None;
        }
        if let Some(known) = scope.cache.get(x) {
            return known.clone();
        }
        // a radical keeps its form unless it is long (a field of degree 8 or more) and the
        // angles write it shorter: cos(π/60) rather than four nested roots
        let radical = x.view().is_some_and(|v| v.field().generator().is_none());
        if radical && x.degree() < MIN_RADICAL_DEGREE {
            return None;
        }
        let formula = scope
            .basis
            .express(x)
            .filter(|t| t.len() <= MAX_ANGLE_TERMS)
            .map(|t: Vec<AngleTerm>| terms_formula(&t, scope.basis.angles()))
            .filter(|f| {
                !radical
                    || super::real::plain_len(f)
                        < super::real::plain_len(&super::real::canonical_formula(x))
            });
        scope.cache.insert(x.clone(), formula.clone());
        formula
    })
}

/// The sum of the terms, each `coefficient·√surd·cos…·sin…`.
fn terms_formula(terms: &[AngleTerm], angles: &[(i64, i64)]) -> Formula {
    Formula::sum(terms.iter().map(|t| term_formula(t, angles)))
}

fn term_formula(t: &AngleTerm, angles: &[(i64, i64)]) -> Formula {
    let q: &Rational = &t.coefficient;
    let mut top = Vec::new();
    let numer = q.numer().abs();
    if !numer.is_one() || (t.surd == 1 && t.powers.is_empty()) {
        top.push(Formula::Int(numer));
    }
    if t.surd != 1 {
        top.push(Formula::sqrt(Formula::Int(BigInt::from(t.surd))));
    }
    let mut magnitude = Formula::product(top);
    if !q.denom().is_one() {
        magnitude = Formula::frac(magnitude, Formula::Int(q.denom().clone()));
    }
    let mut factors = vec![magnitude];
    for pw in &t.powers {
        let (p, qq) = angles[pw.angle];
        if pw.cos > 0 {
            factors.push(Formula::sym(trig_symbol("cos", p, qq, pw.cos)));
        }
        if pw.sin > 0 {
            factors.push(Formula::sym(trig_symbol("sin", p, qq, pw.sin)));
        }
    }
    let f = Formula::product(factors);
    if q.is_negative() { f.negate() } else { f }
}

/// pπ/q reduced into (−π, π], as `(p, q)` with `q > 0`.
fn reduced(p: i64, q: i64) -> (i128, i128) {
    let (mut p, mut q) = (i128::from(p), i128::from(q));
    if q < 0 {
        (p, q) = (-p, -q);
    }
    let g = p.gcd(&q).max(1);
    (p, q) = (p / g, q / g);
    // into (−q, q]
    p = p.rem_euclid(2 * q);
    if p > q {
        p -= 2 * q;
    }
    (p, q)
}

/// `cos(23*pi/180)^2` / `\cos^{2}\frac{23\pi}{180}` / `cos²(23π/180)` as one symbol (a power
/// after the LaTeX `\cos\frac{…}{…}` would read as a power of the argument).
fn trig_symbol(f: &str, p: i64, q: i64, exp: u32) -> Symbol {
    let (p, q) = reduced(p, q);
    let negative = p < 0;
    let a = p.abs();
    let (plain_num, latex_num, text_num) = if a == 1 {
        ("pi".to_string(), r"\pi".to_string(), "π".to_string())
    } else {
        (format!("{a}*pi"), format!(r"{a}\pi"), format!("{a}π"))
    };
    let sign = if negative { "-" } else { "" };
    let (plain_arg, text_arg) = if q == 1 {
        (format!("{sign}{plain_num}"), format!("{sign}{text_num}"))
    } else {
        (
            format!("{sign}{plain_num}/{q}"),
            format!("{sign}{text_num}/{q}"),
        )
    };
    let latex_arg = match (q == 1, negative) {
        (true, false) => format!(" {latex_num}"),
        (true, true) => format!(r"\left(-{latex_num}\right)"),
        (false, false) => format!(r"\frac{{{latex_num}}}{{{q}}}"),
        (false, true) => format!(r"\left(-\frac{{{latex_num}}}{{{q}}}\right)"),
    };
    let (plain, latex, text) = if exp == 1 {
        (
            format!("{f}({plain_arg})"),
            format!(r"\{f}{latex_arg}"),
            format!("{f}({text_arg})"),
        )
    } else {
        (
            format!("{f}({plain_arg})^{exp}"),
            format!(r"\{f}^{{{exp}}}{latex_arg}"),
            format!("{f}{}({text_arg})", superscript(exp)),
        )
    };
    Symbol::new(latex, plain).with_text(text)
}

/// `exp` in superscript digits.
fn superscript(exp: u32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    exp.to_string()
        .chars()
        .filter_map(|c| c.to_digit(10).and_then(|d| DIGITS.get(d as usize).copied()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{latex, plain, text};

    #[test]
    fn angles_print_as_books_write_them() {
        let x = Real::from(2)
            - Real::from(crate::scalar::rational(18, 5)) * Real::cos_pi(23, 180).unwrap()
            - Real::from(crate::scalar::rational(7, 10)) * Real::sin_pi(23, 180).unwrap();
        let angles = [(23, 180)];
        assert_eq!(
            with_angles(&angles, || plain(&x)),
            "2 - 18/5*cos(23*pi/180) - 7/10*sin(23*pi/180)"
        );
        assert_eq!(
            with_angles(&angles, || latex(&x)),
            r"2 - \frac{18}{5}\cos\frac{23\pi}{180} - \frac{7}{10}\sin\frac{23\pi}{180}"
        );
        assert_eq!(
            with_angles(&angles, || text(&x)),
            "2 − 18/5 cos(23π/180) − 7/10 sin(23π/180)"
        );
        assert!(with_angles(&angles, || x.definitions()).is_empty());
        // outside the scope, over the field's generator c = cos(2π/360)
        assert!(plain(&x).contains("c^3"), "{}", plain(&x));
    }

    #[test]
    fn powers_and_negative_angles() {
        let c = Real::cos_pi(1, 9).unwrap();
        let x = &c * &c;
        assert_eq!(with_angles(&[(1, 9)], || plain(&x)), "cos(pi/9)^2");
        assert_eq!(
            with_angles(&[(1, 9)], || latex(&x)),
            r"\cos^{2}\frac{\pi}{9}"
        );
        let s = Real::sin_pi(-1, 9).unwrap();
        assert_eq!(with_angles(&[(-1, 9)], || plain(&s)), "sin(-pi/9)");
        assert_eq!(
            with_angles(&[(-1, 9)], || latex(&s)),
            r"\sin\left(-\frac{\pi}{9}\right)"
        );
    }
}

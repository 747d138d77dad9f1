//! Values as text: plain syntax that reads back in (and that SymPy's `sympify` reads), with a
//! number-field generator written through its closed form (`2*cos(2*pi/7)^2 - 1`), never
//! through a name defined elsewhere; and LaTeX.

use crate::formula::{Formula, Symbol, ToFormula};
use crate::render::{latex, plain};

use super::value::Value;

/// The formula of `x` with every generator that has a closed form replaced by it.
fn closed_formula<X: ToFormula + ?Sized>(x: &X) -> Formula {
    let f = x.to_formula();
    let pairs: Vec<(Symbol, Symbol)> = x
        .definitions()
        .iter()
        .filter_map(|d| match d.value.as_ref()? {
            Formula::Equals(sides) if sides.len() == 2 => {
                let rhs = &sides[1];
                Some((d.symbol.clone(), closed_symbol(rhs)))
            }
            _ => None,
        })
        .collect();
    if pairs.is_empty() {
        f
    } else {
        f.substitute(&pairs)
    }
}

/// A generator's closed form as one symbol: plain as it is (`cos(2*pi/7)`, a call, so `^2`
/// after it is its power); LaTeX with the argument in brackets (`\cos\left(\frac{2\pi}{7}\right)`),
/// so that a power after it reads as the power of the cosine, not of its argument.
fn closed_symbol(rhs: &Formula) -> Symbol {
    let tex = match rhs {
        Formula::Call { name, arg } => {
            format!(r"{}\left({}\right)", name.latex(), latex(arg.as_ref()))
        }
        other => format!(r"\left({}\right)", latex(other)),
    };
    Symbol::new(tex, plain(rhs))
}

/// The scalar `x` in self-contained plain syntax.
///
/// # Examples
/// ```
/// use exactdq::language::plain_closed;
/// use exactdq::Real;
/// let c = Real::cos_pi(2, 7)?;
/// assert_eq!(plain_closed(&(c.clone() * &c)), "cos(2*pi/7)^2");
/// assert_eq!(plain_closed(&(Real::rational(4, 3) - Real::sqrt_of(3))), "4/3 - sqrt(3)");
/// # Ok::<(), exactdq::Error>(())
/// ```
#[must_use]
pub fn plain_closed<X: ToFormula + ?Sized>(x: &X) -> String {
    plain(&closed_formula(x))
}

/// The scalar `x` in LaTeX, generators through their closed forms.
#[must_use]
pub fn latex_closed<X: ToFormula + ?Sized>(x: &X) -> String {
    latex(&closed_formula(x))
}

/// The exact coefficients of a value, each in self-contained plain syntax (an angle as
/// `pi/3`).
#[must_use]
pub fn exact_strings<T: super::value::LangScalar>(v: &Value<T>) -> Vec<String> {
    match v {
        Value::Angle(r) => vec![angle_plain(r)],
        Value::Expression { plain, .. } => vec![plain.clone()],
        Value::Record(fields) => fields.iter().flat_map(|(_, v)| exact_strings(v)).collect(),
        Value::Approx(_) => Vec::new(),
        _ => v
            .coefficients()
            .into_iter()
            .map(|c| c.quick_plain().unwrap_or_else(|| plain_closed(c)))
            .collect(),
    }
}

/// `r·π` in plain syntax: `pi/3`, `-2*pi/5`, `0`.
#[must_use]
pub fn angle_plain(r: &crate::Rational) -> String {
    use num_traits::{One, Zero};
    let (n, d) = (r.numer(), r.denom());
    if n.is_zero() {
        return "0".into();
    }
    let num = if n.is_one() {
        "pi".to_string()
    } else if *n == -num_bigint::BigInt::one() {
        "-pi".to_string()
    } else {
        format!("{n}*pi")
    };
    if d.is_one() {
        num
    } else {
        format!("{num}/{d}")
    }
}

/// The whole value in plain syntax that reads back in: `4/3 - sqrt(3)`,
/// `(1, 2, 3)`, `sqrt(3)/2 + 1/6*i + …`, a matrix as `[[…], […]]` rows.
#[must_use]
pub fn value_plain<T: super::value::LangScalar>(v: &Value<T>) -> String {
    match v {
        Value::Scalar(x, _) => plain_closed(x),
        Value::Angle(r) => angle_plain(r),
        Value::Vector(c) => format!(
            "({})",
            c.iter()
                .map(|x| plain_closed(x))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Value::Dual(_) | Value::Quaternion(_) | Value::DualQuaternion(_) => {
            plain(&algebra_formula(v))
        }
        Value::Matrix { cols, entries, .. } => {
            let rows: Vec<String> = entries
                .chunks((*cols).max(1))
                .map(|r| {
                    format!(
                        "[{}]",
                        r.iter()
                            .map(|x| plain_closed(x))
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                })
                .collect();
            format!("[{}]", rows.join(", "))
        }
        Value::Line { direction, moment } => {
            format!(
                "plucker({}, {})",
                vector_plain(direction),
                vector_plain(moment)
            )
        }
        Value::Plane { normal, offset } => {
            format!("plane({}, {})", vector_plain(normal), plain_closed(offset))
        }
        Value::Record(fields) => format!(
            "{{{}}}",
            fields
                .iter()
                .map(|(n, v)| format!("{n}: {}", value_plain(v)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Value::Expression { plain, .. } => plain.clone(),
        // never mistaken for an exact value: `≈` does not read back in
        Value::Approx(v) => format!("≈ {}", value_plain(v.as_ref())),
    }
}

fn vector_plain<T: ToFormula>(c: &[T; 3]) -> String {
    format!(
        "({})",
        c.iter()
            .map(|x| plain_closed(x))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

fn vector_latex<T: ToFormula>(c: &[T; 3]) -> String {
    format!(
        r"\left({}\right)",
        c.iter()
            .map(|x| latex_closed(x))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// The whole value in LaTeX (the paper's layout for dual quaternions), generators through
/// their closed forms.
#[must_use]
pub fn value_latex<T: super::value::LangScalar>(v: &Value<T>) -> String {
    match v {
        Value::Scalar(x, _) => latex_closed(x),
        Value::Angle(r) => {
            use num_traits::Signed as _;
            let (n, d) = (r.numer().abs(), r.denom().clone());
            let pi = Formula::sym(Symbol::new(r"\pi", "pi"));
            let top = if num_traits::One::is_one(&n) {
                pi
            } else {
                Formula::product([Formula::int(n), pi])
            };
            let f = if num_traits::One::is_one(&d) {
                top
            } else {
                Formula::frac(top, Formula::int(d))
            };
            latex(&if r.is_negative() { f.negate() } else { f })
        }
        Value::Vector(c) => format!(
            r"\left({}\right)",
            c.iter()
                .map(|x| latex_closed(x))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Value::Dual(_) | Value::Quaternion(_) | Value::DualQuaternion(_) => {
            latex(&algebra_formula(v))
        }
        Value::Matrix { cols, entries, .. } => {
            let rows: Vec<String> = entries
                .chunks((*cols).max(1))
                .map(|r| {
                    r.iter()
                        .map(|x| latex_closed(x))
                        .collect::<Vec<_>>()
                        .join(" & ")
                })
                .collect();
            format!(r"\begin{{pmatrix}} {} \end{{pmatrix}}", rows.join(r" \\ "))
        }
        Value::Line { direction, moment } => {
            format!(
                r"\left({}, {}\right)",
                vector_latex(direction),
                vector_latex(moment)
            )
        }
        Value::Plane { normal, offset } => {
            format!(
                r"\left({}, {}\right)",
                vector_latex(normal),
                latex_closed(offset)
            )
        }
        Value::Record(fields) => format!(
            r"\left\{{{}\right\}}",
            fields
                .iter()
                .map(|(n, v)| format!(r"\text{{{}}} = {}", n.replace('_', r"\_"), value_latex(v)))
                .collect::<Vec<_>>()
                .join(r",\ ")
        ),
        Value::Expression { latex, .. } => latex.clone(),
        Value::Approx(v) => format!(r"\approx {}", value_latex(v.as_ref())),
    }
}

/// A scalar shown with its generators in closed form (so an algebra value built of these is
/// shown coefficient by coefficient, each through its own generator).
struct Closed<'a, X: ?Sized>(&'a X);

impl<X: ToFormula + ?Sized> ToFormula for Closed<'_, X> {
    fn to_formula(&self) -> Formula {
        closed_formula(self.0)
    }
}

/// An algebra value's formula, every coefficient through its own generators' closed forms.
fn algebra_formula<T: ToFormula>(v: &Value<T>) -> Formula {
    fn q<T>(q: &crate::algebra::Quaternion<T>) -> crate::algebra::Quaternion<Closed<'_, T>> {
        crate::algebra::Quaternion::new(Closed(&q.w), Closed(&q.x), Closed(&q.y), Closed(&q.z))
    }
    use crate::algebra::{Dual, DualQuaternion};
    match v {
        Value::Dual(d) => Dual::new(Closed(&d.real), Closed(&d.dual)).to_formula(),
        Value::Quaternion(x) => q(x).to_formula(),
        Value::DualQuaternion(x) => DualQuaternion::new(q(&x.real), q(&x.dual)).to_formula(),
        _ => Formula::zero(),
    }
}

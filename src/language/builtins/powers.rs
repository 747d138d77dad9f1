//! Powers and interpolation: `pow` (exact for integer and, at angles that are rational
//! multiples of π, rational exponents) and `sclerp` (exact when algebraic, else an `f64`
//! approximation).

use crate::trace::Value as Shared;
use num_traits::{One, Zero};

use super::args::{Labels, math, names_for, want_motion};
use super::{Call, Defaults, Out, Spec, Table};
use crate::algebra::DualQuaternion;
use crate::formula::{Formula, Symbol, ToFormula};
use crate::geometry::{self, names as default_names};
use crate::language::error::{ErrorKind, LangError};
use crate::language::span::Span;
use crate::language::value::{LangScalar, Value, at};
use crate::scalar::Rational;
use crate::trace::{Label, Names, Operation, Step, Trace};

/// δ, the relative motion a⁻¹b of a ScLERP.
const DELTA: Symbol = Symbol::spelled(r"\delta", "delta", "δ");
/// δᵗ, its power.
const DELTA_POW_T: Symbol = Symbol::spelled(r"\delta^{t}", "delta_pow_t", "δᵗ");

/// `sclerp`: γ from α, β (and t).
static SCLERP: Names<2> = Names::new(
    Label::new(default_names::GAMMA),
    [
        Label::new(default_names::ALPHA),
        Label::new(default_names::BETA),
    ],
);

impl<T: LangScalar, S: Trace<T>> Table<T, S> {
    // a rational power relabels αⁿ as αᵗ (`pow`)
    pub(super) const POW: Spec<T, S> = Spec::new(
        "pow(q, t)",
        "qᵗ: exact for integer t, and for rational t when q's angle is a rational multiple \
         of π",
        pow,
    )
    .traced(|_| Defaults::of(&default_names::POW_INT));
    pub(super) const SCLERP: Spec<T, S> = Spec::new(
        "sclerp(a, b, t)",
        "screw-linear interpolation a(a⁻¹b)ᵗ: exact when algebraic, otherwise an f64 \
         approximation",
        sclerp,
    )
    .traced(|_| Defaults::of(&SCLERP));
}

/// `pow(q, t)`: an integer power exactly, a rational power exactly when the angle is a rational
/// multiple of π (in `f64`: any real t).
fn pow<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    // the caller's limit, as `^` reads it
    let max_exponent = c.limits.max_exponent;
    let q = want_motion(&args[0], "pow's first argument", span)?;
    let t = match &args[1] {
        Value::Trace(Shared::Scalar(_), Some(t)) => t.clone(),
        Value::Trace(Shared::Scalar(x), None) if !T::is_exact() => {
            // the f64 run: any real exponent
            let r = geometry::pow_f64(&to_f64(&q), x.to_f64()).map_err(math(span))?;
            return from_f64(&r, span).map(Value::dual_quaternion);
        }
        Value::Trace(Shared::Scalar(x), None) => {
            return Err(LangError::new(
                ErrorKind::Math,
                span,
                format!(
                    "the exponent t ≈ {} is irrational, and for an irrational t the power qᵗ of a \
                     motion that rotates is not algebraic (its angle t·θ is not a rational \
                     multiple of π), so it has no exact value",
                    x.to_f64()
                ),
            )
            .with_suggestion(
                "use a rational exponent, or sclerp(1, q, t), which gives qᵗ as an f64 \
                 approximation",
            ));
        }
        other => {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!(
                    "the exponent must be a rational number, not {}",
                    other.kind_words()
                ),
            ));
        }
    };
    // a number to a fractional power is a real number (or no real number), not a motion's power
    if !t.is_integer() && args[0].as_scalar().is_some() {
        let value = scalar_power(&args[0], &t, max_exponent, span)?;
        if trace.enabled()
            && let Some(v) = value.to_trace()
        {
            let mut names = names_for(&default_names::POW_RATIONAL, labels, args, trace);
            if names.out == default_names::POW_INT.out {
                names.out = default_names::POW_RATIONAL.out.clone();
            }
            let [input] = &names.inputs;
            trace.step(|| {
                Step::new(names.out.clone(), Operation::Power, v)
                    .with_rule(Formula::pow(input.formula(), t.to_formula()))
                    .with_inputs([input.clone()])
            });
        }
        return Ok(value);
    }
    let names_int = |trace: &mut _| names_for(&default_names::POW_INT, labels, args, trace);
    if t.is_integer() {
        let n = num_traits::ToPrimitive::to_i64(&t.to_integer())
            .filter(|n| n.unsigned_abs() <= u64::from(max_exponent))
            .ok_or_else(|| {
                LangError::new(
                    ErrorKind::Limit,
                    span,
                    format!(
                        "the exponent {} is past the limit LanguageLimits::max_exponent = {max_exponent}",
                        crate::scalar::real::rational_text(&t)
                    ),
                )
                .with_limit(crate::language::LanguageLimit::Exponent {
                    needed: num_traits::ToPrimitive::to_u64(t.to_integer().magnitude()),
                    max: max_exponent,
                })
            })?;
        let names = names_int(trace);
        return Ok(Value::dual_quaternion(
            geometry::pow_int_with(&q, n, &names, trace).map_err(math(span))?,
        ));
    }
    if !T::is_exact() {
        let f = to_f64(&q);
        let t64 = num_traits::ToPrimitive::to_f64(&t).unwrap_or(f64::NAN);
        let r = geometry::pow_f64(&f, t64).map_err(math(span))?;
        return from_f64(&r, span).map(Value::dual_quaternion);
    }
    let mut names = names_for(&default_names::POW_RATIONAL, labels, args, trace);
    // a print of `pow(q, 1/3)` is labelled by the integer power's default, αⁿ: here it is αᵗ
    if names.out == default_names::POW_INT.out {
        names.out = default_names::POW_RATIONAL.out.clone();
    }
    Ok(Value::dual_quaternion(
        geometry::pow_rational_with(&q, &t, &names, trace).map_err(math(span))?,
    ))
}

/// x^(p/q) for a number x and a rational p/q that is not an integer: the real power, decided
/// on x's rational when it has one (so both runs take the same branch). A negative x has a
/// real power only for an odd q ((−8)^(1/3) = −2); `pow(-1, 1/2)` is a math error (not real).
/// Exact for q = 2 (a square root) and when x is the q-th power of a rational.
fn scalar_power<T: LangScalar>(
    x: &Value<T>,
    t: &Rational,
    max_exponent: u32,
    span: Span,
) -> Out<T> {
    use num_integer::Integer;
    use num_traits::{Signed as _, ToPrimitive};
    let sign = match (x.as_rational(), x.as_scalar()) {
        (Some(r), _) => r.numer().sign(),
        (None, Some(v)) => match v.sign() {
            std::cmp::Ordering::Less => num_bigint::Sign::Minus,
            std::cmp::Ordering::Equal => num_bigint::Sign::NoSign,
            std::cmp::Ordering::Greater => num_bigint::Sign::Plus,
        },
        (None, None) => num_bigint::Sign::NoSign,
    };
    let (p, q) = (t.numer(), t.denom());
    let fail = |kind, message: String| Err(LangError::new(kind, span, message));
    if sign == num_bigint::Sign::NoSign {
        return if p.is_negative() {
            fail(
                ErrorKind::Math,
                format!("0 has no power {t}: a negative power of 0 divides by zero"),
            )
        } else {
            Ok(Value::rational(Rational::zero()))
        };
    }
    let negative = sign == num_bigint::Sign::Minus;
    if negative && q.is_even() {
        return Err(LangError::new(
            ErrorKind::Math,
            span,
            format!(
                "a negative number to the power {t} is not real: its denominator {q} is even, \
                 and an even root of a negative number is imaginary"
            ),
        )
        .with_suggestion(
            "for the rotation by an angle, use pow(rotation(axis, angle), t); for a real \
             power take a positive base",
        ));
    }
    let magnitude = if negative { x.neg() } else { x.clone() };
    let exponent = p
        .to_i64()
        .filter(|n| n.unsigned_abs() <= u64::from(max_exponent))
        .ok_or_else(|| {
            LangError::new(
                ErrorKind::Limit,
                span,
                format!(
                    "the numerator {p} of the exponent is past the limit \
                     LanguageLimits::max_exponent = {max_exponent}"
                ),
            )
        })?;
    // the q-th root of |x|
    let root = if let Some(r) = magnitude.as_rational().filter(|r| !r.is_one()) {
        let root = q.to_u32().and_then(|k| {
            let (n, d) = (r.numer().nth_root(k), r.denom().nth_root(k));
            (num_traits::Pow::pow(&n, k) == *r.numer() && num_traits::Pow::pow(&d, k) == *r.denom())
                .then(|| Rational::new(n, d))
        });
        match root {
            Some(root) => Value::rational(root),
            None if q == &num_bigint::BigInt::from(2) => at(span, magnitude.sqrt())?,
            None => {
                return fail(
                    ErrorKind::Math,
                    format!(
                        "{r} to the power {t} is not exact here: a number's fractional power is \
                         exact for a square root (denominator 2) or when the number is a {q}th \
                         power of a rational"
                    ),
                );
            }
        }
    } else if magnitude.as_rational().is_some_and(One::is_one) {
        Value::rational(Rational::one())
    } else if q == &num_bigint::BigInt::from(2) {
        at(span, magnitude.sqrt())?
    } else {
        return fail(
            ErrorKind::Math,
            format!(
                "an irrational number to the power {t} is not exact here: a number's fractional \
                 power is exact for a square root (denominator 2)"
            ),
        );
    };
    let power = at(span, root.pow(exponent))?;
    // an odd root of a negative number is negative; its p-th power has the sign (−1)ᵖ
    Ok(if negative && p.is_odd() {
        power.neg()
    } else {
        power
    })
}

/// `sclerp(a, b, t)`: exact when the result is algebraic (a·(a⁻¹b)ᵗ with the angle of a⁻¹b a
/// rational multiple of π and t rational), otherwise the `f64` ScLERP as an approximation (also
/// when the exact value would pass a field limit). a and b must be unit dual quaternions, for
/// every t.
fn sclerp<T: LangScalar, S: Trace<T>>(c: &Call<'_, T>, trace: &mut S) -> Out<T> {
    let (args, span, labels) = (c.args, c.span, c.labels);
    let a = want_motion(&args[0], "sclerp's first argument", span)?;
    let b = want_motion(&args[1], "sclerp's second argument", span)?;
    let t = match &args[2] {
        Value::Trace(Shared::Scalar(x), r) => (x.to_f64(), r.clone()),
        other => {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!(
                    "the parameter t must be a number, not {}",
                    other.kind_words()
                ),
            ));
        }
    };
    if T::is_exact() {
        for (q, which) in [(&a, "first"), (&b, "second")] {
            if !q.is_unit() {
                let c: Vec<String> = q.coefficient_refs().iter().map(|c| c.describe()).collect();
                return Err(LangError::from_math(
                    span,
                    crate::Error::NotUnit {
                        value: format!("sclerp's {which} argument ({})", c.join(", ")),
                    },
                ));
            }
        }
        if let Some(r) = &t.1 {
            match exact_sclerp(&a, &b, r, args, labels, trace) {
                Ok(v) => return Ok(Value::dual_quaternion(v)),
                Err(e)
                    if matches!(
                        e.root(),
                        crate::Error::NoExactPower { .. } | crate::Error::LimitExceeded { .. }
                    ) => {}
                Err(e) => return Err(LangError::from_math(span, e)),
            }
        }
    }
    let r = geometry::sclerp(&to_f64(&a), &to_f64(&b), t.0).map_err(math(span))?;
    if T::is_exact() {
        let v = Value::Approx(Box::new(Value::dual_quaternion(r)));
        // the derivation shows the approximation as what it is, `γ ≈ …`
        if trace.enabled() {
            if let Some(tv) = v.to_trace() {
                let names = names_for(&SCLERP, labels, &args[..2], trace);
                let [la, lb] = names.inputs.clone();
                trace.step(|| {
                    Step::new(names.out.clone(), Operation::Sclerp, tv)
                        .with_rule(Formula::call(
                            crate::formula::Symbol::new(r"\operatorname{sclerp}", "sclerp"),
                            Formula::tuple(
                                crate::formula::Delim::Round,
                                [
                                    la.formula(),
                                    lb.formula(),
                                    Formula::Decimal(format!("{}", t.0)),
                                ],
                            ),
                        ))
                        .with_inputs([la, lb])
                });
            }
        }
        return Ok(v);
    }
    from_f64(&r, span).map(Value::dual_quaternion)
}

/// a·(a⁻¹b)ᵗ exactly, recording δ = a⁻¹b, δᵗ and the result (a and b units).
fn exact_sclerp<T: LangScalar>(
    a: &DualQuaternion<T>,
    b: &DualQuaternion<T>,
    t: &Rational,
    args: &[Value<T>],
    labels: Option<&Labels<'_>>,
    trace: &mut impl Trace<T>,
) -> crate::Result<DualQuaternion<T>> {
    // the shorter path (δ or −δ, the same motion) for 0 < t < 1; at t = 1 δ itself, so that
    // a·δ is b exactly (a⁻¹ = ā for a unit a)
    let raw = &a.conjugate_quaternion() * b;
    let delta = if t.is_one() { raw } else { shortest(&raw) };
    let power = if t.is_zero() {
        DualQuaternion::identity()
    } else if t.is_one() {
        delta.clone()
    } else {
        geometry::pow_rational(&delta, t)?
    };
    let out = a * &power;
    if trace.enabled() {
        let names = names_for(&SCLERP, labels, &args[..2], trace);
        let [la, lb] = &names.inputs;
        let (l_delta, l_power) = (Label::new(DELTA), Label::new(DELTA_POW_T));
        trace.step(|| {
            let rule = Formula::dot([Formula::pow(la.formula(), Formula::int(-1)), lb.formula()]);
            Step::new(
                l_delta.clone(),
                Operation::Product,
                crate::trace::Value::DualQuaternion(delta.clone()),
            )
            .with_rule(rule)
            .with_inputs([la.clone(), lb.clone()])
        });
        trace.step(|| {
            Step::new(
                l_power.clone(),
                Operation::Power,
                crate::trace::Value::DualQuaternion(power.clone()),
            )
            .with_rule(Formula::pow(l_delta.formula(), t.to_formula()))
            .with_inputs([l_delta.clone()])
        });
        trace.step(|| {
            Step::new(
                names.out.clone(),
                Operation::Sclerp,
                crate::trace::Value::DualQuaternion(out.clone()),
            )
            .with_rule(Formula::dot([la.formula(), l_power.formula()]))
            .with_inputs([la.clone(), l_power.clone()])
        });
    }
    Ok(out)
}

/// Of ±d, the one whose real part has a non-negative scalar part (the shorter path).
fn shortest<T: LangScalar>(d: &DualQuaternion<T>) -> DualQuaternion<T> {
    if d.real.w.sign() == std::cmp::Ordering::Less {
        -d.clone()
    } else {
        d.clone()
    }
}

fn to_f64<T: LangScalar>(q: &DualQuaternion<T>) -> DualQuaternion<f64> {
    DualQuaternion::from_coefficients(q.coefficients().map(|c| c.to_f64()))
}

fn from_f64<T: LangScalar>(
    q: &DualQuaternion<f64>,
    span: Span,
) -> Result<DualQuaternion<T>, LangError> {
    let c = q.coefficients().map(T::from_f64);
    if c.iter().any(Option::is_none) {
        return Err(LangError::new(
            ErrorKind::Type,
            span,
            "an f64 result cannot become an exact value",
        ));
    }
    Ok(DualQuaternion::from_coefficients(
        c.map(|x| x.unwrap_or_else(T::zero)),
    ))
}

//! Unit tests of the formula constructors, the precedence rule and both backends.

use super::latex::write_latex;
use super::*;
use crate::algebra::{Dual, DualQuaternion, Quaternion};
use crate::formula::{
    Accent, Formula, FracLayout, Layout, Slot, Symbol, ToFormula, dual_quaternion_formula,
    needs_parens,
};
use crate::scalar::{Q3, Rational, rational};

fn int(n: i64) -> Formula {
    Formula::int(n)
}

fn sym(latex: &'static str, plain: &'static str) -> Formula {
    Formula::sym(Symbol::from_static(latex, plain))
}

fn eps() -> Formula {
    Formula::sym(Symbol::EPSILON)
}

fn q3(a: (i64, i64), b: (i64, i64)) -> Q3 {
    Q3::new(rational(a.0, a.1), rational(b.0, b.1))
}

fn r(n: i64, d: i64) -> Rational {
    rational(n, d)
}

/// Both spellings of `f`.
fn both(f: &Formula) -> (String, String) {
    (latex(f), plain(f))
}

// ---- constructors -------------------------------------------------------------------------

#[test]
fn int_keeps_sign_outside() {
    assert_eq!(int(-3), Formula::Neg(Box::new(Formula::Int(3.into()))));
    assert_eq!(int(0), Formula::zero());
    assert!(int(1).is_one());
}

#[test]
fn negate_simplifies() {
    assert_eq!(int(0).negate(), int(0));
    assert_eq!(int(2).negate().negate(), int(2));
    assert_eq!(Formula::Int((-2).into()).negate(), int(2));
    assert_eq!(-eps(), Formula::Neg(Box::new(eps())));
}

#[test]
fn sum_drops_zeros_and_flattens() {
    assert_eq!(Formula::sum([]), Formula::zero());
    assert_eq!(Formula::sum([int(0), int(0)]), Formula::zero());
    assert_eq!(Formula::sum([int(0), eps()]), eps());
    assert_eq!(
        Formula::sum([Formula::sum([int(1), eps()]), int(2)]),
        Formula::Sum(vec![int(1), eps(), int(2)])
    );
}

#[test]
fn product_drops_units_lifts_signs_and_flattens() {
    assert_eq!(Formula::product([]), Formula::one());
    assert_eq!(Formula::product([int(1), eps()]), eps());
    assert_eq!(Formula::product([eps(), int(0)]), Formula::zero());
    assert_eq!(Formula::product([int(-1), eps()]), -eps());
    assert_eq!(Formula::product([int(-1), int(-1)]), Formula::one());
    assert_eq!(
        Formula::product([Formula::product([int(4), eps()]), sym("i", "i")]),
        Formula::Product(vec![int(4), eps(), sym("i", "i")])
    );
    assert_eq!(
        Formula::product([-Formula::product([int(2), eps()]), sym("i", "i")]),
        -Formula::Product(vec![int(2), eps(), sym("i", "i")])
    );
}

// ---- precedence -----------------------------------------------------------------------------

#[test]
fn parens_follow_precedence() {
    let sum = Formula::sum([int(1), eps()]);
    let frac = Formula::frac(int(1), int(2));
    for layout in [FracLayout::Stacked, FracLayout::Inline] {
        assert!(needs_parens(&sum, Slot::Factor, layout));
        assert!(needs_parens(&-eps(), Slot::Factor, layout));
        assert!(needs_parens(&sum, Slot::SumTerm, layout));
        assert!(!needs_parens(&-eps(), Slot::SumTerm, layout));
        assert!(needs_parens(&sum, Slot::NegOperand, layout));
        assert!(!needs_parens(&frac, Slot::Factor, layout));
        assert!(needs_parens(&frac, Slot::Base, layout));
        assert!(!needs_parens(&sum, Slot::Top, layout));
    }
    assert!(!needs_parens(&sum, Slot::FracDen, FracLayout::Stacked));
    assert!(needs_parens(&sum, Slot::FracDen, FracLayout::Inline));
    assert!(needs_parens(&frac, Slot::FracDen, FracLayout::Inline));
    assert!(!needs_parens(&frac, Slot::FracNum, FracLayout::Inline));
}

// ---- scalars --------------------------------------------------------------------------------

#[test]
fn rationals() {
    assert_eq!((latex(&r(0, 1)), plain(&r(0, 1))), ("0".into(), "0".into()));
    assert_eq!(
        (latex(&r(-7, 1)), plain(&r(-7, 1))),
        ("-7".into(), "-7".into())
    );
    assert_eq!(latex(&r(6, 4)), r"\frac{3}{2}");
    assert_eq!(plain(&r(-6, 4)), "-3/2");
}

#[test]
fn quadratic_surd_terms() {
    let cases = [
        ((0, 1), (0, 1), "0", "0"),
        ((0, 1), (1, 1), r"\sqrt{3}", "sqrt(3)"),
        ((0, 1), (-1, 1), r"-\sqrt{3}", "-sqrt(3)"),
        ((0, 1), (2, 1), r"2\sqrt{3}", "2*sqrt(3)"),
        ((0, 1), (1, 2), r"\frac{\sqrt{3}}{2}", "sqrt(3)/2"),
        ((0, 1), (-1, 2), r"-\frac{\sqrt{3}}{2}", "-sqrt(3)/2"),
        ((0, 1), (-3, 4), r"-\frac{3\sqrt{3}}{4}", "-3*sqrt(3)/4"),
        ((5, 2), (0, 1), r"\frac{5}{2}", "5/2"),
        ((1, 3), (1, 1), r"\frac{1}{3} + \sqrt{3}", "1/3 + sqrt(3)"),
        ((4, 3), (-1, 1), r"\frac{4}{3} - \sqrt{3}", "4/3 - sqrt(3)"),
        (
            (-1, 6),
            (-3, 4),
            r"-\frac{1}{6} - \frac{3\sqrt{3}}{4}",
            "-1/6 - 3*sqrt(3)/4",
        ),
    ];
    for (a, b, tex, text) in cases {
        let x = q3(a, b);
        assert_eq!(latex(&x), tex, "{a:?} {b:?}");
        assert_eq!(plain(&x), text, "{a:?} {b:?}");
        assert_eq!(x.to_string(), text);
    }
}

#[test]
fn floats() {
    assert_eq!(latex(&0.0_f64), "0");
    assert_eq!(latex(&-0.0_f64), "0");
    assert_eq!(latex(&1.0_f64), "1");
    assert_eq!(latex(&-2.0_f64), "-2");
    assert_eq!(latex(&0.1_f64), "0.1");
    assert_eq!(latex(&-0.8660254037844386_f64), "-0.8660254037844386");
    assert_eq!(latex(&1e-7_f64), r"1 \times 10^{-7}");
    assert_eq!(latex(&1e20_f64), r"1 \times 10^{20}");
    assert_eq!(latex(&1.5e15_f64), "1500000000000000");
    assert_eq!(latex(&f64::NAN), r"\mathrm{NaN}");
    assert_eq!(plain(&f64::NEG_INFINITY), "-inf");
    assert_eq!(latex(&f64::INFINITY), r"\infty");
}

// ---- algebra --------------------------------------------------------------------------------

#[test]
fn dual_numbers() {
    let d = |a: Rational, b: Rational| Dual { real: a, dual: b };
    assert_eq!(latex(&d(r(0, 1), r(0, 1))), "0");
    assert_eq!(latex(&d(r(0, 1), r(1, 1))), r"\varepsilon");
    assert_eq!(latex(&d(r(0, 1), r(-1, 1))), r"-\varepsilon");
    assert_eq!(latex(&d(r(2, 1), r(-1, 1))), r"2 - \varepsilon");
    assert_eq!(latex(&d(r(3, 4), r(0, 1))), r"\frac{3}{4}");
    assert_eq!(latex(&d(r(-1, 2), r(5, 1))), r"-\frac{1}{2} + 5\varepsilon");
    assert_eq!(plain(&d(r(-1, 2), r(5, 1))), "-1/2 + 5*eps");
    let x = Dual {
        real: q3((1, 6), (0, 1)),
        dual: q3((-1, 6), (-3, 4)),
    };
    assert_eq!(
        latex(&x),
        r"\frac{1}{6} + \left(-\frac{1}{6} - \frac{3\sqrt{3}}{4}\right)\varepsilon"
    );
    assert_eq!(x.to_string(), "1/6 + (-1/6 - 3*sqrt(3)/4)*eps");
}

#[test]
fn quaternions() {
    let q = |w: i64, x: i64, y: i64, z: i64| Quaternion {
        w: r(w, 1),
        x: r(x, 1),
        y: r(y, 1),
        z: r(z, 1),
    };
    assert_eq!(latex(&q(0, 0, 0, 0)), "0");
    assert_eq!(latex(&q(1, 0, 0, 0)), "1");
    assert_eq!(latex(&q(0, 1, -1, 0)), "i - j");
    assert_eq!(latex(&q(0, -1, 0, 2)), "-i + 2 k");
    assert_eq!(q(-3, -1, -2, -1).to_string(), "-3 - i - 2*j - k");
    let surd = Quaternion {
        w: q3((0, 1), (0, 1)),
        x: q3((1, 3), (1, 1)),
        y: q3((0, 1), (3, 1)),
        z: q3((0, 1), (-1, 2)),
    };
    assert_eq!(
        latex(&surd),
        r"\left(\frac{1}{3} + \sqrt{3}\right) i + 3\sqrt{3} j - \frac{\sqrt{3}}{2} k"
    );
    assert_eq!(
        surd.to_string(),
        "(1/3 + sqrt(3))*i + 3*sqrt(3)*j - sqrt(3)/2*k"
    );
}

fn point(x: i64, y: i64, z: i64) -> DualQuaternion<Rational> {
    DualQuaternion {
        real: Quaternion {
            w: r(1, 1),
            x: r(0, 1),
            y: r(0, 1),
            z: r(0, 1),
        },
        dual: Quaternion {
            w: r(0, 1),
            x: r(x, 1),
            y: r(y, 1),
            z: r(z, 1),
        },
    }
}

#[test]
fn dual_quaternion_layouts() {
    let xi = point(4, 2, 2);
    let paper = r"1 + 4\varepsilon i + 2\varepsilon j + 2\varepsilon k";
    assert_eq!(latex(&xi), paper);
    assert_eq!(latex(&dual_quaternion_formula(&xi, Layout::Terms)), paper);
    assert_eq!(
        latex(&dual_quaternion_formula(&xi, Layout::Parts)),
        r"1 + \varepsilon\left(4 i + 2 j + 2 k\right)"
    );
    assert_eq!(
        plain(&dual_quaternion_formula(&xi, Layout::Parts)),
        "1 + eps*(4*i + 2*j + 2*k)"
    );
    let mut both_parts = point(0, 1, 0);
    both_parts.real.x = r(1, 2);
    both_parts.dual.w = r(-3, 1);
    assert_eq!(
        latex(&both_parts),
        r"1 - 3\varepsilon + \frac{1}{2} i + \varepsilon j"
    );
    assert_eq!(
        latex(&dual_quaternion_formula(&both_parts, Layout::Terms)),
        r"1 + \frac{1}{2} i - 3\varepsilon + \varepsilon j"
    );
    let mut scalar_dual = point(0, 0, 0);
    scalar_dual.dual.w = r(1, 2);
    assert_eq!(
        latex(&dual_quaternion_formula(&scalar_dual, Layout::Parts)),
        r"1 + \frac{1}{2}\varepsilon"
    );
    let mut unit_dual = point(0, 0, -1);
    unit_dual.real.w = r(0, 1);
    assert_eq!(
        latex(&dual_quaternion_formula(&unit_dual, Layout::Parts)),
        r"-\varepsilon k"
    );
}

// ---- general trees --------------------------------------------------------------------------

#[test]
fn scripts_accents_and_relations() {
    let alpha = || sym(r"\alpha", "alpha");
    let t = || sym("t", "t");
    let r_ = || sym("r", "r");
    let alpha_t = Formula::subscript(alpha(), t());
    let tilde_alpha_r = Formula::subscript(Formula::accent(Accent::Tilde, alpha()), r_());
    let step = Formula::equals([
        sym(r"\alpha", "alpha"),
        Formula::dot([alpha_t.clone(), Formula::subscript(alpha(), r_())]),
    ]);
    assert_eq!(
        both(&step),
        (
            r"\alpha = \alpha_t \cdot \alpha_r".into(),
            "alpha = alpha_t*alpha_r".into()
        )
    );
    assert_eq!(
        both(&tilde_alpha_r),
        (r"\tilde{\alpha}_r".into(), "tilde(alpha)_r".into())
    );
    assert_eq!(
        both(&Formula::subscript(alpha(), int(12))),
        (r"\alpha_{12}".into(), "alpha_12".into())
    );
    assert_eq!(
        both(&Formula::subscript(alpha_t.clone(), int(2))),
        (r"{\alpha_t}_2".into(), "alpha_t_2".into())
    );
    assert_eq!(
        both(&Formula::pow(alpha_t, int(2))),
        (r"\alpha_t^2".into(), "alpha_t^2".into())
    );
}

#[test]
fn powers_and_fractions_parenthesise_by_layout() {
    let half = Formula::frac(int(1), int(2));
    let x = || sym("x", "x");
    assert_eq!(
        both(&Formula::pow(half.clone(), int(3))),
        (r"\left(\frac{1}{2}\right)^3".into(), "(1/2)^3".into())
    );
    assert_eq!(
        both(&Formula::pow(x(), -int(1))),
        (r"x^{-1}".into(), "x^(-1)".into())
    );
    assert_eq!(
        both(&Formula::pow(Formula::pow(x(), int(2)), int(3))),
        (r"\left(x^2\right)^3".into(), "(x^2)^3".into())
    );
    let nested = Formula::frac(Formula::sum([x(), int(1)]), Formula::product([int(2), x()]));
    assert_eq!(
        both(&nested),
        (r"\frac{x + 1}{2 x}".into(), "(x + 1)/(2*x)".into())
    );
    assert_eq!(
        both(&Formula::frac(int(1), half.clone())),
        (r"\frac{1}{\frac{1}{2}}".into(), "1/(1/2)".into())
    );
    assert_eq!(
        both(&Formula::frac(half, int(3))),
        (r"\frac{\frac{1}{2}}{3}".into(), "1/2/3".into())
    );
    assert_eq!(
        both(&Formula::sqrt(Formula::sum([
            int(2),
            Formula::sqrt(int(2))
        ]))),
        (r"\sqrt{2 + \sqrt{2}}".into(), "sqrt(2 + sqrt(2))".into())
    );
}

#[test]
fn hand_built_trees_render_safely() {
    let x = || sym("x", "x");
    // A negative factor, a nested sum term, a negated sum, a double negation, explicit groups.
    assert_eq!(
        both(&Formula::Product(vec![x(), int(-2)])),
        (r"x\left(-2\right)".into(), "x*(-2)".into())
    );
    assert_eq!(
        both(&Formula::Product(vec![int(2), int(3)])),
        (r"2 \cdot 3".into(), "2*3".into())
    );
    assert_eq!(
        both(&Formula::Sum(vec![x(), Formula::Sum(vec![x(), int(1)])])),
        (r"x + \left(x + 1\right)".into(), "x + (x + 1)".into())
    );
    assert_eq!(
        both(&Formula::Sum(vec![x(), -Formula::sum([x(), int(1)])])),
        (r"x - \left(x + 1\right)".into(), "x - (x + 1)".into())
    );
    assert_eq!(
        both(&Formula::Neg(Box::new(-x()))),
        (r"-\left(-x\right)".into(), "-(-x)".into())
    );
    assert_eq!(
        both(&Formula::group(x())),
        (r"\left(x\right)".into(), "(x)".into())
    );
    assert_eq!(both(&Formula::Sum(vec![])), ("0".into(), "0".into()));
    assert_eq!(both(&Formula::Product(vec![])), ("1".into(), "1".into()));
    assert_eq!(
        both(&Formula::Product(vec![
            Formula::Decimal("0.5".into()),
            eps(),
            sym("i", "i")
        ])),
        (r"0.5\varepsilon i".into(), "0.5*eps*i".into())
    );
}

#[test]
fn adapters_and_writers_agree() {
    let x = q3((4, 3), (-1, 1));
    assert_eq!(format!("{}", x.latex()), latex(&x));
    assert_eq!(format!("{}", Latex::new(&x)), latex(&x));
    assert_eq!(format!("{}", x.plain()), plain(&x));
    assert_eq!(format!("{}", Plain::new(&x)), x.to_string());
    assert_eq!(x.to_formula().to_string(), "4/3 - sqrt(3)");
    let mut s = String::from("x = ");
    assert!(write_latex(&mut s, &x.to_formula()).is_ok());
    assert_eq!(s, r"x = \frac{4}{3} - \sqrt{3}");
    let mut s = String::new();
    assert!(write_plain(&mut s, &x.to_formula()).is_ok());
    assert_eq!(s, "4/3 - sqrt(3)");
    assert_eq!(2.5_f64.plain().to_string(), "2.5");
    assert_eq!(latex(&&&x), latex(&x));
}

mod derivations {
    use crate::formula::{Formula, FracLayout};
    use crate::render::breaking::{split_sum, width};
    use crate::render::derivation::angle_formula;
    use crate::render::{RenderOptions, latex, note_latex, text};
    use crate::trace::{Derivation, Label, Note, Operation, Step, Value};
    use crate::{DualQuaternion, rational};

    #[test]
    fn angles_are_fractions_of_pi() {
        assert_eq!(latex(&angle_formula(1, 3)), r"\frac{\pi}{3}");
        assert_eq!(latex(&angle_formula(-2, 5)), r"-\frac{2\pi}{5}");
        assert_eq!(latex(&angle_formula(1, 1)), r"\pi");
        assert_eq!(latex(&angle_formula(0, 1)), "0");
        assert_eq!(text(&angle_formula(3, 4)), "3π/4");
    }

    #[test]
    fn widths_grow_with_the_formula_and_sums_split_within_the_budget() {
        let n = |k: i64| Formula::int(k);
        let small = Formula::frac(n(1), n(2));
        let big = Formula::sum([small.clone(), Formula::sqrt(n(3))]);
        assert!(width(&big, FracLayout::Stacked) > width(&small, FracLayout::Stacked));
        assert!(width(&small, FracLayout::Inline) > width(&small, FracLayout::Stacked));
        let long = Formula::sum(
            (1..=30).map(|k| Formula::product([n(k), Formula::sym(crate::formula::Symbol::I)])),
        );
        let lines = split_sum(&long, 20.0, FracLayout::Stacked);
        assert!(lines.len() > 3);
        assert_eq!(lines.iter().map(Vec::len).sum::<usize>(), 30);
        for line in &lines {
            let w: f64 = line
                .iter()
                .map(|t| width(t, FracLayout::Stacked) + 2.6)
                .sum();
            assert!(w <= 20.0 || line.len() == 1, "{w}");
        }
        // not a sum: one line
        assert_eq!(split_sum(&small, 1.0, FracLayout::Stacked).len(), 1);
    }

    #[test]
    fn notes_escape_their_text_and_set_their_math() {
        let note = Note::new()
            .text("50% of {x} & ")
            .math(Formula::frac(Formula::int(1), Formula::int(2)));
        assert_eq!(
            note_latex(&note, FracLayout::Stacked),
            r"50\% of \{x\} \& $\frac{1}{2}$"
        );
        assert_eq!(
            note_latex(&note, FracLayout::Inline),
            r"50\% of \{x\} \& $1/2$"
        );
    }

    #[test]
    fn a_small_derivation_in_every_output() {
        let mut d = Derivation::new();
        let t = DualQuaternion::from_coefficients([1, 0, 0, 0, 0, 1, 0, 0].map(|n| rational(n, 1)));
        d.push(
            Step::new(
                Label::user("t"),
                Operation::Translation,
                Value::DualQuaternion(t),
            )
            .with_note(Note::new().text("a note")),
        );
        d.given(Label::user("s"), Value::Scalar(rational(-1, 2)));
        let opts = RenderOptions::default();
        assert_eq!(
            d.latex_fragments(),
            [r"t = 1 + \varepsilon i", r"s = -\frac{1}{2}"]
        );
        assert_eq!(
            d.to_align(&opts),
            "\\begin{align*}\nt &= 1 + \\varepsilon i \\\\\ns &= -\\frac{1}{2}\n\\end{align*}\n"
        );
        assert_eq!(d.to_text(&opts), "t = 1 + εi\n    note: a note\ns = −1/2\n");
        let doc = d.json_document();
        assert_eq!(doc.steps[0].exact, ["1", "0", "0", "0", "0", "1", "0", "0"]);
        assert_eq!(doc.steps[0].note.as_deref(), Some("a note"));
        assert_eq!(
            (doc.steps[1].exact.as_slice(), doc.steps[1].float.as_slice()),
            (&["-1/2".to_owned()][..], &[Some(-0.5)][..])
        );
        let json = d.to_json();
        assert!(
            json.contains(
                "\"exact\": [\n        \"-1/2\"\n      ],\n      \"f64\": [\n        -0.5\n      ]"
            ),
            "{json}"
        );
    }
}

/// A spent time budget stops the walker and the line breaker at their next term, with the
/// error naming what they were doing; outside a budget they run to the end.
#[test]
fn a_spent_budget_stops_rendering_and_breaking() {
    use crate::budget::Budget;
    use std::time::{Duration, Instant};
    let big =
        Formula::sum((1..200_000).map(|k| Formula::product([int(k), Formula::sym(Symbol::I)])));
    let quick = Budget {
        time: Some(Duration::from_millis(20)),
        ..Budget::unlimited()
    };
    let whats = [
        "rendering a formula",
        "printing a number",
        "breaking a formula into lines",
        "rendering the steps",
    ];
    for (kind, work) in [
        ("plain", Box::new(|| drop(plain(&big))) as Box<dyn Fn()>),
        ("latex", Box::new(|| drop(latex(&big)))),
        (
            "rows",
            Box::new(|| {
                drop(super::derivation::formula_rows(
                    "x &= ",
                    &big,
                    52.0,
                    FracLayout::Stacked,
                ))
            }),
        ),
    ] {
        let start = Instant::now();
        // many times over, which would take minutes without the budget
        let e = quick
            .run(|| {
                for _ in 0..10_000 {
                    work();
                }
            })
            .unwrap_err();
        assert!(start.elapsed() < Duration::from_secs(5), "{kind}");
        let crate::Error::BudgetExceeded { what, .. } = &e else {
            panic!("{kind}: {e}")
        };
        assert!(whats.contains(&what.as_str()), "{kind}: {what}");
    }
    assert!(plain(&big).ends_with(" + 199999*i"));
}

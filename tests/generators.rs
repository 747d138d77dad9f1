//! One derivation, several number fields: each field's generator gets its own symbol.
//!
//! A rotation by 2π/7 about (0, 0, 1) (its coefficients in ℚ(cos(π/14))), one by 2π/9 about
//! (1, 2, 2) (in ℚ(cos(π/18))) and their composition (in the compositum) are written over three
//! different generators. Every output — the LaTeX fragments, the `align*`, the text, the JSON,
//! the report's LaTeX lines and its standalone document — numbers them `c_1`, `c_2`, `c_3` in
//! order of first appearance, in the values and in their definitions; every exact coefficient,
//! evaluated with the definitions' values, is the step's `f64`; KaTeX and pdflatex accept it all.
//! A derivation of one field still says plain `c`.

use crate::real_derivation::{array, field, number, string};
use crate::validators::check::{
    fragments_of_report, json_latex_fields, katex_check_named, pdflatex_compile,
};
use crate::workloads::workload::Json;
use exactdq::ToF64;
use exactdq::formula::{FracLayout, GeneratorNames, Layout, definitions_of};
use exactdq::geometry::names::{self, ALPHA, PHI, SUB_1, SUB_2, U};
use exactdq::geometry::{Angle, first_then_with, rotation_with};
use exactdq::render::{RenderOptions, Report, plain};
use exactdq::scalar::Real;
use exactdq::trace::{Derivation, Label, Names, Operation, Step, Trace, Value};
use std::collections::HashMap;

/// The two rotations (given their axes and angles) and their composition, traced into `trace`.
fn two_fields(trace: &mut impl Trace<Real>) {
    let r = |n: i64| Real::from(n);
    let (u1, u2) = ([r(0), r(0), r(1)], [r(1), r(2), r(2)]);
    let phi1 = Angle::pi_fraction(2, 7).expect("2π/7");
    let phi2 = Angle::pi_fraction(2, 9).expect("2π/9");
    let (l_u1, l_u2) = (Label::sub(U, SUB_1), Label::sub(U, SUB_2));
    let (l_phi1, l_phi2) = (Label::sub(PHI, SUB_1), Label::sub(PHI, SUB_2));
    for (label, value) in [
        (l_u1.clone(), Value::Vector(u1.clone())),
        (l_phi1.clone(), angle(phi1)),
        (l_u2.clone(), Value::Vector(u2.clone())),
        (l_phi2.clone(), angle(phi2)),
    ] {
        trace.step(|| Step::new(label, Operation::Given, value));
    }
    let a1 = rotation_with(
        u1,
        phi1,
        &Names::new(Label::sub(ALPHA, SUB_1), [l_u1, l_phi1]),
        trace,
    )
    .expect("a rotation by 2π/7");
    let a2 = rotation_with(
        u2,
        phi2,
        &Names::new(Label::sub(ALPHA, SUB_2), [l_u2, l_phi2]),
        trace,
    )
    .expect("a rotation by 2π/9");
    first_then_with(&a1, &a2, &names::FIRST_THEN, trace);
}

fn angle<T>(a: Angle) -> Value<T> {
    Value::Angle(a)
}

fn derivation() -> Derivation<Real> {
    let mut d = Derivation::new();
    two_fields(&mut d);
    d
}

fn report() -> Report<Real> {
    Report {
        title: "Two rotations, three fields".to_owned(),
        summary: "A rotation by 2π/7 about (0, 0, 1), one by 2π/9 about (1, 2, 2), and their \
                  composition: three number fields, three generators."
            .to_owned(),
        derivation: derivation(),
        cross_check: None,
    }
}

/// The distinct fields' generators of the derivation's values, by value: the f64 of each
/// coefficient's field generator, collected with `Real::definitions` one value at a time.
fn distinct_generators(d: &Derivation<Real>) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for step in d.steps() {
        for c in step.value.coefficients() {
            for def in c.definitions() {
                if !out.contains(&def.approximation) {
                    out.push(def.approximation);
                }
            }
        }
    }
    out
}

/// Whether `s` holds the identifier `name` standing alone (not part of a longer name such as
/// `\cos`, nor with a subscript, `c_1`, `c_{1}`, `c₁`).
fn has_bare(s: &str, name: &str) -> bool {
    s.match_indices(name).any(|(at, _)| {
        let before = s[..at].chars().next_back();
        let after = s[at + name.len()..].chars().next();
        let word = |c: char| c.is_alphanumeric() || c == '\\' || c == '_';
        let sub = |c: char| c == '_' || ('\u{2080}'..='\u{2089}').contains(&c);
        !before.is_some_and(word) && !after.is_some_and(|c| word(c) || sub(c))
    })
}

#[test]
fn three_fields_give_three_numbered_generators_in_order_of_first_appearance() {
    let d = derivation();
    let generators = distinct_generators(&d);
    // ℚ(cos(π/14)), ℚ(cos(π/18)) and their compositum: three generators, all different
    assert_eq!(generators.len(), 3, "{generators:?}");
    let defs = d.definitions();
    assert_eq!(defs.len(), generators.len());
    for (k, (def, g)) in defs.iter().zip(&generators).enumerate() {
        assert_eq!(def.approximation, *g, "generator {}", k + 1);
        assert_eq!(def.symbol.plain(), format!("c_{}", k + 1));
        assert_eq!(def.symbol.latex(), format!("c_{{{}}}", k + 1));
        assert_eq!(def.symbol.text(), ["c₁", "c₂", "c₃"][k]);
        // its closed form and its equation are written over its own symbol
        let value = def.value.as_ref().expect("a closed form");
        assert!(plain(value).starts_with(&format!("c_{} = cos(", k + 1)));
        assert!(plain(&def.equation).contains(&format!("c_{}^", k + 1)));
        assert!(!has_bare(&plain(&def.equation), "c"));
    }
    assert_eq!(plain(defs[0].value.as_ref().unwrap()), "c_1 = cos(pi/14)");
    assert_eq!(plain(defs[1].value.as_ref().unwrap()), "c_2 = cos(pi/18)");
    assert!((defs[0].approximation - (std::f64::consts::PI / 14.0).cos()).abs() < 1e-15);
    assert!((defs[1].approximation - (std::f64::consts::PI / 18.0).cos()).abs() < 1e-15);
    // the names, from the values themselves, agree with the derivation's
    let names = d.generator_names();
    assert_eq!(names.definitions(), defs);
    let values: Vec<&Real> = d
        .steps()
        .iter()
        .flat_map(|s| s.value.coefficients())
        .collect();
    assert_eq!(definitions_of(values.iter().copied()), defs);
    assert_eq!(GeneratorNames::of(values.iter().copied()), names);
}

#[test]
fn every_output_names_each_generator_apart_and_defines_it() {
    let report = report();
    let d = &report.derivation;
    let opts = RenderOptions::default();
    let (text, align) = (d.to_text(&opts), d.to_align(&opts));
    let doc = report.to_document(&opts);
    let lines = report.to_latex(&opts);
    let fragments = d.latex_fragments().join("\n");
    for k in 1..=3 {
        let (t, l) = (["c₁", "c₂", "c₃"][k - 1], format!("c_{{{k}}}"));
        assert!(text.contains(t), "{t} in\n{text}");
        assert!(report.to_text(&opts).contains(t));
        for (what, latex) in [
            ("align*", &align),
            ("document", &doc),
            ("report lines", &lines),
            ("fragments", &fragments),
        ] {
            assert!(latex.contains(&l), "{l} in the {what}:\n{latex}");
        }
    }
    for (what, out) in [
        ("text", &text),
        ("align*", &align),
        ("document", &doc),
        ("fragments", &fragments),
    ] {
        assert!(!has_bare(out, "c"), "a bare c in the {what}:\n{out}");
    }
    // one where line, each definition once, in order
    let where_text = text.lines().last().expect("a where line");
    assert!(
        where_text.starts_with("where c₁ = cos(π/14), "),
        "{where_text}"
    );
    let (one, two, three) = (
        where_text.find("c₁ = cos(π/14)"),
        where_text.find("; c₂ = cos(π/18)"),
        where_text.find("; c₃ = cos("),
    );
    assert!(one < two && two < three && one.is_some(), "{where_text}");
    assert_eq!(text.matches("where").count(), 1);
    let where_latex = align.lines().last().expect("a where line");
    assert!(
        where_latex.starts_with(r"where $c_{1} = \cos\frac{\pi}{14}$, "),
        "{where_latex}"
    );
    assert!(where_latex.contains(r"; $c_{2} = \cos\frac{\pi}{18}$"));
    assert!(where_latex.contains(r"; $c_{3} = \cos"));
    // the document: the steps' block defines all three, the result (the composition) c₃ alone,
    // under the same name
    assert!(
        doc.contains(&format!("{{\\sloppy {where_latex}\\par}}")),
        "{doc}"
    );
    let result = doc.split(r"\section*{Result}").nth(1).expect("a result");
    assert!(result.contains(r"where $c_{3} = \cos"), "{result}");
    assert!(!result.contains("c_{1}") && !result.contains("c_{2}"));
    let result_latex = report.result_latex(&opts).expect("a result");
    assert!(result_latex.contains("c_{3}") && !has_bare(&result_latex, "c"));
    // every layout renames every coefficient
    for layout in [Layout::Terms, Layout::Parts, Layout::ScalarVector] {
        let o = RenderOptions { layout, ..opts };
        let t = d.to_text(&o);
        assert!(!has_bare(&t, "c") && t.contains("c₃"), "{layout:?}:\n{t}");
    }
}

/// `cos(p*pi/q)` (plain syntax, as a definition writes it) as the exact `Real`.
fn exact_cosine(closed: &str) -> Real {
    let arg = closed
        .strip_prefix("cos(")
        .and_then(|a| a.strip_suffix(')'))
        .unwrap_or_else(|| panic!("not a cosine: {closed}"));
    let (top, q) = arg.split_once('/').unwrap_or((arg, "1"));
    let p = match top.strip_suffix("*pi") {
        Some(p) => p.parse().expect("an integer"),
        None => {
            assert_eq!(top, "pi", "{closed}");
            1
        }
    };
    Real::cos_pi(p, q.parse().expect("an integer")).expect("a cosine")
}

#[test]
fn the_json_carries_the_renamed_symbols_and_every_exact_string_evaluates_to_its_f64() {
    let report = report();
    let doc = Json::parse(&report.to_json()).unwrap_or_else(|e| panic!("{e}"));
    let defs = array(field(&doc, "definitions"));
    assert_eq!(defs.len(), 3);
    let mut floats: HashMap<String, f64> = HashMap::from([("pi".into(), std::f64::consts::PI)]);
    let mut exact: HashMap<String, Real> = HashMap::new();
    for (k, def) in defs.iter().enumerate() {
        let symbol = field(def, "symbol");
        let name = string(field(symbol, "plain"));
        assert_eq!(name, format!("c_{}", k + 1));
        assert_eq!(string(field(symbol, "latex")), format!("c_{{{}}}", k + 1));
        assert_eq!(string(field(symbol, "text")), ["c₁", "c₂", "c₃"][k]);
        let value = number(field(def, "f64"));
        // the definition's closed form is its f64, and its equation holds for it exactly
        let closed = string(field(field(def, "definition"), "plain"));
        let (lhs, rhs) = closed.split_once(" = ").expect("c_k = cos(…)");
        assert_eq!(lhs, name);
        assert!((eval(rhs, &floats) - value).abs() < 1e-15, "{closed}");
        let generator = exact_cosine(rhs);
        assert_eq!(generator.to_f64(), value, "{closed}");
        let equation = string(field(field(def, "equation"), "plain"));
        let poly = equation.strip_suffix(" = 0").expect("p = 0");
        let with = HashMap::from([(name.to_owned(), generator.clone())]);
        assert_eq!(eval(poly, &with), Real::from(0), "{equation}");
        floats.insert(name.to_owned(), value);
        exact.insert(name.to_owned(), generator);
    }
    let steps = array(field(&doc, "steps"));
    assert_eq!(steps.len(), report.derivation.steps().len());
    let mut seen = [false; 3];
    for (step, j) in report.derivation.steps().iter().zip(steps) {
        let strings = array(field(j, "exact"));
        let float: Vec<f64> = array(field(j, "f64")).iter().map(number).collect();
        assert_eq!(strings.len(), float.len());
        if let Value::Angle { .. } = *step.value {
            continue;
        }
        for ((e, f), c) in strings.iter().zip(&float).zip(step.value.coefficients()) {
            let e = string(e);
            assert!(!has_bare(e, "c"), "{}: {e}", step.label.id());
            for (k, s) in seen.iter_mut().enumerate() {
                *s |= e.contains(&format!("c_{}", k + 1));
            }
            // the exact string, evaluated with the definitions' generators, is the value, and
            // its rounding the step's f64
            let v = eval(e, &exact);
            assert_eq!(v, *c, "{}: {e}", step.label.id());
            assert_eq!(v.to_f64(), *f, "{}: {e}", step.label.id());
        }
    }
    assert_eq!(seen, [true; 3], "every generator appears in some value");
    // a generator mistaken for another is noticed: the check can fail
    let composed = report.derivation.steps().last().expect("a step");
    let w = composed.value.coefficients()[0];
    let e = plain(&report.derivation.generator_names().formula_of(w));
    let mut wrong = exact.clone();
    wrong.insert("c_3".into(), exact["c_1"].clone());
    assert_ne!(eval(&e, &wrong), *w, "{e}");
}

#[test]
fn katex_accepts_every_fragment_and_pdflatex_the_document() {
    let report = report();
    let d = &report.derivation;
    let mut all = Vec::new();
    let inline = RenderOptions {
        fractions: FracLayout::Inline,
        width: 40.0,
        ..RenderOptions::default()
    };
    for opts in [RenderOptions::default(), inline] {
        let tag = |kind: &str, i: usize| format!("{kind} {i} ({opts:?})");
        for (kind, group) in [
            ("step", d.latex_fragments_with(&opts)),
            ("align*", fragments_of_report(&d.to_align(&opts))),
            ("report line", fragments_of_report(&report.to_latex(&opts))),
            ("JSON latex field", json_latex_fields(&report.to_json())),
            ("document fragment", report.latex_fragments(&opts)),
        ] {
            assert!(!group.is_empty(), "no {kind}");
            all.extend(
                group
                    .into_iter()
                    .enumerate()
                    .map(|(i, f)| (tag(kind, i), f)),
            );
        }
    }
    assert!(all.iter().any(|(_, f)| f.contains("c_{3}")));
    katex_check_named(&all);
    // no errors and no overfull boxes
    pdflatex_compile(&report.to_document(&RenderOptions::default()));
}

#[test]
fn separate_scalars_of_two_fields_are_told_apart_and_one_field_keeps_plain_c() {
    let (s, c) = (
        Real::sin_pi(1, 7).expect("sin(π/7)"),
        Real::cos_pi(2, 7).expect("cos(2π/7)"),
    );
    let mut d = Derivation::new();
    for (name, x) in [("s", &s), ("c", &c), ("t", &s)] {
        d.push(Step::new(
            Label::user(name),
            Operation::Given,
            Value::Scalar(x.clone()),
        ));
    }
    let defs = d.definitions();
    // sin(π/7) is in ℚ(cos(π/14)), cos(2π/7) in ℚ(cos(2π/7)): two generators
    assert_eq!(defs.len(), 2, "{defs:?}");
    let text = d.to_text(&RenderOptions::default());
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        lines[0].starts_with("s = ") && lines[0].contains("c₁"),
        "{text}"
    );
    assert_eq!(lines[1], "c = c₂", "{text}");
    assert!(
        lines[2].contains("c₁") && !lines[2].contains("c₂"),
        "{text}"
    );
    assert!(lines[3].starts_with("where c₁ = cos(π/14), "), "{text}");
    assert!(
        lines[3].contains("; c₂ = cos(2π/7), 8 c₂³ + 4 c₂² − 4 c₂ − 1 = 0"),
        "{text}"
    );

    // one value whose coefficients lie in different fields is renamed coefficient by
    // coefficient, in every format
    let mut mixed = Derivation::new();
    let (a, b) = (
        Real::cos_pi(2, 7).expect("cos"),
        Real::cos_pi(2, 9).expect("cos"),
    );
    mixed.push(Step::new(
        Label::user("v"),
        Operation::Given,
        // (a·b would lie in ℚ(cos 2π/7, cos 2π/9), whose generator is θ: a third cyclotomic
        // field instead)
        Value::Vector([
            a.clone(),
            b.clone(),
            &a * &Real::cos_pi(2, 21).expect("cos"),
        ]),
    ));
    let text = mixed.to_text(&RenderOptions::default());
    assert!(text.starts_with("v = (c₁, c₂, "), "{text}");
    assert!(text.contains("c₃") && !has_bare(&text, "c"), "{text}");
    assert_eq!(mixed.definitions().len(), 3);
    let json = mixed.to_json();
    let doc: exactdq::render::json::Document =
        serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}\n{json}"));
    assert_eq!(doc.steps[0].exact[..2], ["c_1", "c_2"], "{json}");
    assert_eq!(
        doc.definitions
            .iter()
            .map(|d| d.symbol.plain.as_str())
            .collect::<Vec<_>>(),
        ["c_1", "c_2", "c_3"]
    );
    let latex = &mixed.latex_fragments()[0];
    assert!(latex.starts_with(r"v = \left(c_{1}, c_{2}, "), "{latex}");
    assert!(latex.contains("c_{3}") && !has_bare(latex, "c"), "{latex}");

    // one field alone: plain c everywhere, as before
    let mut one = Derivation::new();
    rotation_with(
        [0, 0, 1].map(Real::from),
        Angle::pi_fraction(2, 7).expect("2π/7"),
        &names::ROTATION,
        &mut one,
    )
    .expect("a rotation");
    let opts = RenderOptions::default();
    let text = one.to_text(&opts);
    assert!(text.contains("where c = cos(π/14), "), "{text}");
    assert!(has_bare(&text, "c") && !text.contains("c₁"), "{text}");
    let align = one.to_align(&opts);
    assert!(align.contains(r"where $c = \cos\frac{\pi}{14}$") && !align.contains("c_{"));
    let json = one.to_json();
    assert!(
        json.contains(r#""plain": "c = cos(pi/14)""#) && !json.contains("c_1"),
        "{json}"
    );
    assert!(one.generator_names().is_identity());
}

// ---------------------------------------------------------------- a tiny evaluator

/// What the evaluator computes with: `f64`, and `Real` (exactly).
trait Num: Clone {
    fn int(n: u64) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn div(&self, o: &Self) -> Self;
    fn neg(&self) -> Self {
        Self::int(0).sub(self)
    }
    fn sqrt(&self) -> Self;
    /// `self^n` for a non-negative integer exponent.
    fn pow(&self, n: u64) -> Self {
        (0..n).fold(Self::int(1), |p, _| p.mul(self))
    }
    fn function(name: &str, x: &Self) -> Self;
}

impl Num for f64 {
    fn int(n: u64) -> Self {
        n as f64
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn div(&self, o: &Self) -> Self {
        self / o
    }
    fn sqrt(&self) -> Self {
        f64::sqrt(*self)
    }
    fn function(name: &str, x: &Self) -> Self {
        match name {
            "cos" => x.cos(),
            "sin" => x.sin(),
            other => panic!("unknown function {other}"),
        }
    }
}

impl Num for Real {
    fn int(n: u64) -> Self {
        Real::from(i64::try_from(n).expect("a small integer"))
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn div(&self, o: &Self) -> Self {
        self / o
    }
    fn sqrt(&self) -> Self {
        Real::sqrt(self).expect("a square root")
    }
    fn function(name: &str, _: &Self) -> Self {
        panic!("no exact {name} in the evaluator: give the generators as variables")
    }
}

/// The value of a plain-syntax expression (`-4*c_1^3 + 3*c_1`, `sqrt(2 + sqrt(2))/2`,
/// `cos(pi/14)`) with the identifiers in `vars`.
fn eval<N: Num>(s: &str, vars: &HashMap<String, N>) -> N {
    let tokens = tokens(s);
    let mut p = Parser {
        tokens: &tokens,
        at: 0,
        vars,
    };
    let v = p.sum();
    assert_eq!(p.at, tokens.len(), "trailing input in {s:?}");
    v
}

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Num(u64),
    Name(String),
    Op(char),
}

fn tokens(s: &str) -> Vec<Token> {
    let chars: Vec<char> = s.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let start = i;
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() {
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            let n: String = chars[start..i].iter().collect();
            out.push(Token::Num(n.parse().unwrap_or_else(|e| panic!("{n}: {e}"))));
        } else if c.is_ascii_alphabetic() || c == '_' {
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Token::Name(chars[start..i].iter().collect()));
        } else {
            assert!("+-*/^()".contains(c), "unexpected {c:?} in {s:?}");
            out.push(Token::Op(c));
            i += 1;
        }
    }
    out
}

struct Parser<'a, N> {
    tokens: &'a [Token],
    at: usize,
    vars: &'a HashMap<String, N>,
}

impl<N: Num> Parser<'_, N> {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.at)
    }

    fn eat(&mut self, op: char) -> bool {
        let hit = self.peek() == Some(&Token::Op(op));
        self.at += usize::from(hit);
        hit
    }

    fn sum(&mut self) -> N {
        let mut v = self.product();
        loop {
            if self.eat('+') {
                v = v.add(&self.product());
            } else if self.eat('-') {
                v = v.sub(&self.product());
            } else {
                return v;
            }
        }
    }

    fn product(&mut self) -> N {
        let mut v = self.unary();
        loop {
            if self.eat('*') {
                v = v.mul(&self.unary());
            } else if self.eat('/') {
                v = v.div(&self.unary());
            } else {
                return v;
            }
        }
    }

    fn unary(&mut self) -> N {
        if self.eat('-') {
            self.unary().neg()
        } else {
            self.power()
        }
    }

    /// `base^n`: the plain syntax writes only integer exponents.
    fn power(&mut self) -> N {
        let base = self.atom();
        if !self.eat('^') {
            return base;
        }
        match self.peek().cloned() {
            Some(Token::Num(n)) => {
                self.at += 1;
                base.pow(n)
            }
            other => panic!("exponent {other:?}: only integers"),
        }
    }

    fn atom(&mut self) -> N {
        let token = self.peek().cloned();
        self.at += 1;
        match token {
            Some(Token::Num(n)) => N::int(n),
            Some(Token::Op('(')) => {
                let v = self.sum();
                assert!(self.eat(')'), "missing )");
                v
            }
            Some(Token::Name(f)) if self.peek() == Some(&Token::Op('(')) => {
                self.at += 1;
                let x = self.sum();
                assert!(self.eat(')'), "missing ) after {f}(");
                if f == "sqrt" {
                    x.sqrt()
                } else {
                    N::function(&f, &x)
                }
            }
            Some(Token::Name(n)) => self
                .vars
                .get(&n)
                .cloned()
                .unwrap_or_else(|| panic!("unknown identifier {n}")),
            other => panic!("unexpected {other:?}"),
        }
    }
}

#[test]
fn the_evaluator_reads_the_plain_syntax() {
    let mut vars = HashMap::new();
    vars.insert("c_1".to_owned(), 0.5);
    assert_eq!(eval("-4*c_1^3 + 3*c_1", &vars), 1.0);
    assert_eq!(eval("sqrt(2 + 2)/2 - (1 - 3)", &vars), 3.0);
    assert_eq!(eval("-2^2 + 3/4", &vars), -3.25);
    assert_eq!(eval("cos(0)", &vars), 1.0);
    let exact = HashMap::from([("c".to_owned(), Real::cos_pi(2, 7).expect("cos(2π/7)"))]);
    // 8c³ + 4c² − 4c − 1 = 0 for c = cos(2π/7), exactly
    assert_eq!(eval("8*c^3 + 4*c^2 - 4*c - 1", &exact), Real::from(0));
    assert_eq!(eval("sqrt(8)/2", &exact), Real::sqrt_of(2));
}

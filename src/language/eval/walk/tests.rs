//! The values of the notation books print, evaluated from syntax trees made by rewriting plain
//! programs (so that these tests do not wait for the LaTeX reader): `·` and `×` become
//! `MulOp::Dot` and `MulOp::Cross`, `pmatrix(…)` / `vmatrix(…)` of row tuples a matrix and a
//! determinant, `abs(x)` a norm, and a call of a name that is no builtin an `Apply`. Every
//! program runs exactly and in `f64`, and both runs must agree on every verdict.

use crate::Real;
use crate::language::ast::{Expr, ExprKind, MulOp, Program, StmtKind};
use crate::language::builtins;
use crate::language::names::Name;
use crate::language::{
    EvalOptions, Evaluation, LanguageLimits, Value, Verdict, evaluate, parse_file,
};

fn rewrite(e: &mut Expr, src: &str) {
    let span = e.span;
    match &mut e.kind {
        ExprKind::Product(first, rest) => {
            rewrite(first, src);
            let mut end = first.span.end;
            for (op, f) in rest.iter_mut() {
                let between = src.get(end..f.span.start).unwrap_or("");
                if between.contains('·') {
                    *op = MulOp::Dot;
                } else if between.contains('×') {
                    *op = MulOp::Cross;
                }
                end = f.span.end;
                rewrite(f, src);
            }
        }
        ExprKind::Sum(first, rest) => {
            rewrite(first, src);
            rest.iter_mut().for_each(|(_, t)| rewrite(t, src));
        }
        ExprKind::Neg(x) => rewrite(x, src),
        ExprKind::Pow(a, b) => {
            rewrite(a, src);
            rewrite(b, src);
        }
        ExprKind::Tuple(items) => items.iter_mut().for_each(|x| rewrite(x, src)),
        // a book line applies a name to its group: the test words are calls again
        ExprKind::Apply {
            name,
            name_span,
            args,
        } if ["abs", "pmatrix", "vmatrix"].contains(&name.plain().as_str()) => {
            e.kind = ExprKind::Call {
                name: name.plain(),
                name_span: *name_span,
                args: std::mem::take(args),
            };
            rewrite(e, src);
        }
        ExprKind::Call {
            name,
            name_span,
            args,
        } => {
            args.iter_mut().for_each(|x| rewrite(x, src));
            let rows = || -> Vec<Vec<Expr>> {
                args.iter()
                    .map(|r| match &r.kind {
                        ExprKind::Tuple(items) => items.clone(),
                        _ => vec![r.clone()],
                    })
                    .collect()
            };
            let kind = match name.as_str() {
                "pmatrix" => ExprKind::Matrix(rows()),
                "vmatrix" => ExprKind::Det(rows()),
                "abs" => ExprKind::Norm(Box::new(args[0].clone())),
                n if builtins::find(n).is_none() => ExprKind::Apply {
                    name: Box::new(Name::from_plain(n)),
                    name_span: *name_span,
                    args: args.clone(),
                },
                _ => return,
            };
            *e = Expr::new(kind, span);
        }
        _ => {}
    }
}

fn book(src: &str) -> Program {
    let mut p = parse_file(src, &LanguageLimits::default()).unwrap_or_else(|e| panic!("{e}"));
    for s in &mut p.stmts {
        match &mut s.kind {
            StmtKind::Let { value, .. } | StmtKind::Print(value) | StmtKind::Expr(value) => {
                rewrite(value, src);
            }
            StmtKind::Claim(parts) | StmtKind::Chain(parts) => {
                parts.iter_mut().for_each(|x| rewrite(x, src));
            }
            _ => {}
        }
    }
    p
}

/// Runs `src` exactly and in `f64`; the verdicts agree (holds / fails / not checked / error).
fn run(src: &str) -> Evaluation<Real> {
    let p = book(src);
    let exact =
        evaluate::<Real>(src, &p, &EvalOptions::default()).unwrap_or_else(|e| panic!("{src}: {e}"));
    let float = evaluate::<f64>(src, &p, &EvalOptions::default())
        .unwrap_or_else(|e| panic!("{src} (f64): {e}"));
    let ids = |c: &[crate::language::ClaimResult]| -> Vec<&'static str> {
        c.iter()
            .map(|c| match c.verdict {
                Verdict::Holds => "holds",
                Verdict::Fails(_) => "fails",
                Verdict::NotChecked(_) => "not checked",
                Verdict::Error(_) => "error",
                Verdict::Ambiguous(_) => "ambiguous",
            })
            .collect()
    };
    // an f64 value that is not exactly the exact one can fail where the exact run holds
    let exact_ids: Vec<_> = ids(&exact.claims);
    let float_ids: Vec<_> = ids(&float.claims)
        .into_iter()
        .zip(&exact_ids)
        .map(|(f, e)| {
            if f == "fails" && *e == "holds" {
                "holds"
            } else {
                f
            }
        })
        .collect();
    assert_eq!(exact_ids, float_ids, "{src}");
    assert_eq!(exact.entries.len(), float.entries.len(), "{src}");
    for (a, b) in exact.entries.iter().zip(&float.entries) {
        let (x, y) = (a.value.f64_coefficients(), b.value.f64_coefficients());
        assert_eq!(x.len(), y.len(), "{src}: {:?}", a.name);
        for (x, y) in x.iter().zip(&y) {
            assert!((x - y).abs() < 1e-9, "{src}: {:?} {x} {y}", a.name);
        }
    }
    exact
}

/// The verdicts of `src`, as "holds", "fails", "not checked: …", "error: …".
fn verdicts(src: &str) -> Vec<String> {
    run(src)
        .claims
        .iter()
        .map(|c| match &c.verdict {
            Verdict::Holds => "holds".to_string(),
            Verdict::Fails(_) => "fails".to_string(),
            Verdict::NotChecked(n) => format!("not checked: {}", n.join(", ")),
            Verdict::Error(m) => format!("error: {m}"),
            Verdict::Ambiguous(r) => format!("ambiguous: {r:?}"),
        })
        .collect()
}

fn value(src: &str) -> Value<Real> {
    run(src)
        .entries
        .last()
        .map(|e| Value::clone(&e.value))
        .unwrap_or_else(|| panic!("{src}: no value"))
}

fn all_hold(src: &str) {
    let v = verdicts(src);
    assert!(
        !v.is_empty() && v.iter().all(|v| v == "holds"),
        "{src}: {v:?}"
    );
}

#[test]
fn dot_and_cross_between_vectors() {
    all_hold("let a = (1, 2, 3)\nlet b = (4, 5, 6)\nclaim a · b = 32\nclaim a × b = (-3, 6, -3)\n");
    all_hold(
        "let a = (1, 2, 3)\nlet b = (4, 5, 6)\nclaim a · (a × b) = 0\nclaim 2 × a = (2, 4, 6)\n",
    );
    // between quaternions both are the product
    all_hold("claim i × j = k\nclaim (1 + i) · (1 - i) = 2\nclaim (1 + i) · j = j + k\n");
    // between two pure quaternions the readings (dot product, product) differ
    let v = verdicts("A = i · j\n");
    assert!(v[0].contains("ambiguous"), "{v:?}");
    assert_eq!(
        value("let a = (1, 2, 3)\nlet b = (4, 5, 6)\nprint a × b\n").kind(),
        "vector"
    );
}

#[test]
fn a_vector_and_a_quaternion_are_ambiguous() {
    let v = verdicts("let v = (1, 0, 0)\nA = v · j\nclaim 1 = 1\n");
    assert!(
        v[0].contains("ambiguous") && v[0].contains("product"),
        "{v:?}"
    );
    assert_eq!(v[1], "holds");
}

#[test]
fn quaternions_written_as_tuples() {
    all_hold("claim (1, 2, 3, 4) = 1 + 2*i + 3*j + 4*k\n");
    // a bracket around one value is that value
    // (a bracket of one bracket, `[[1, 2, 3]]`, stays the 1×3 matrix it prints as)
    let src = "let v = (1, 2, 3)\nclaim v = (1, 2, 3)\n";
    let mut p = book(src);
    if let StmtKind::Claim(parts) = &mut p.stmts[1].kind {
        let inner = parts[0].clone();
        parts[0] = Expr::new(ExprKind::Tuple(vec![inner]), parts[0].span);
    }
    let one = evaluate::<Real>(src, &p, &EvalOptions::default()).unwrap();
    assert_eq!(one.claims[0].verdict, Verdict::Holds);
    all_hold("let v = (1, 2, 3)\nclaim [5, v] = 5 + v = v + 5 = (5, 1, 2, 3)\n");
    all_hold("let v = (1, 2, 3)\nclaim (1 + i) + v = (1, 2, 2, 3)\n");
    all_hold("claim ((1, 0, 0, 0), (0, 1, 2, 3)) = 1 + e*(i + 2*j + 3*k)\n");
    all_hold("claim (1, 0, 0, 0, 0, 1, 2, 3) = 1 + e*(i + 2*j + 3*k)\n");
    all_hold("claim (i, j) = i + e*j\nclaim (i, 0) = i\n");
    // a pair of numbers is the dual number, of two vectors the dual vector
    all_hold("claim (2, 3) = 2 + 3*eps\nlet (a, b) = (2, 3)\nclaim a + b*eps = (2, 3)\n");
    all_hold(
        "let s = (1, 0, 2)\nlet v = (0, 3, -1)\nclaim (s, v) = s + eps*v = i + 2*k + eps*(3*j - k)\n",
    );
    // a pure quaternion is the vector it holds; any other quaternion differs from it
    all_hold("let a = (1, 2, 3)\nclaim i + 2*j + 3*k = a\n");
    assert_eq!(
        verdicts("let a = (1, 2, 3)\nA = 1 + i + 2*j + 3*k = a\n"),
        vec!["fails"]
    );
    // a vector times a quaternion: the pure quaternion it holds times it
    all_hold("let a = (1, 2, 3)\nclaim a*i = -1 + 3*j - 2*k\nclaim i*a*i = -i + 2*j + 3*k\n");
    let v = verdicts("A = (1, 2, 3, 4, 5)\n");
    assert!(v[0].contains("none of the values"), "{v:?}");
}

#[test]
fn matrices_columns_and_determinants() {
    all_hold("claim pmatrix((1), (2), (3)) = (1, 2, 3)\nclaim pmatrix((1, 2, 3)) = (1, 2, 3)\n");
    all_hold("claim pmatrix((1), (2), (3), (4)) = (1, 2, 3, 4)\n");
    all_hold(
        "let R = pmatrix((0, -1, 0), (1, 0, 0), (0, 0, 1))\n\
         claim R * (1, 2, 3) = (-2, 1, 3)\n\
         claim R*R = pmatrix((-1, 0, 0), (0, -1, 0), (0, 0, 1))\n\
         claim R + R = 2*R\n",
    );
    all_hold(
        "claim vmatrix((1, 2), (3, 4)) = -2\nclaim vmatrix((2, 0, 1), (1, 3, 2), (1, 1, 1)) = 0\n",
    );
    all_hold(
        "let a = (1, 2, 3)\nlet b = (4, 5, 6)\n\
         claim a × b = vmatrix((i, j, k), (1, 2, 3), (4, 5, 6))\n",
    );
    assert_eq!(value("print pmatrix((1, 2), (3, 4))\n").kind(), "matrix");
}

#[test]
fn norms() {
    all_hold("claim abs(-3) = 3\nclaim abs((1, 2, 2)) = 3\nclaim abs(1 + i + j + k) = 2\n");
    all_hold("claim abs(i + j) = sqrt(2)\nclaim abs(-2 + 5*e) = 2 - 5*e\n");
    all_hold("let q = rotation((0, 0, 1), pi/3) * translation((1, 2, 3))\nclaim abs(q) = 1\n");
    let v = verdicts("A = abs(e)\n");
    assert!(v[0].starts_with("error"), "{v:?}");
}

#[test]
fn functions_a_book_defines() {
    let src = "f(x) = x^2 + 1 = (x + 1)^2 - 2*x\nclaim f(2) = 5\nclaim f(f(1)) = 5\n";
    assert_eq!(verdicts(src), vec!["not checked: x", "holds", "holds"]);
    all_hold("R(t) = rotation((0, 0, 1), t)\nclaim R(pi/3) * R(pi/6) = R(pi/2)\n");
    all_hold("g(x, y) = x*y - y*x\nclaim g(i, j) = 2*k\n");
    // the parameter is the function's own, not a bound name of the same spelling
    all_hold("let x = 10\nf(x) = x + 1\nclaim f(1) = 2\nclaim x = 10\n");
    // a body sees its own parameters only
    all_hold("let y = 100\ng(z) = z + y\nf(y) = g(y)\nclaim f(1) = 101\n");
    // a bound name before a group multiplies it; a builtin's name is the builtin
    all_hold("let a = 3\nclaim a(1 + 2) = 9\nclaim sqrt(4) = 2\n");
    // an unknown function is not checked
    assert_eq!(verdicts("h(2) = 4\n"), vec!["not checked: h"]);
    let v = verdicts("f(x) = x\nA = f(1, 2)\n");
    assert!(v.iter().any(|v| v.contains("takes 1 argument")), "{v:?}");
}

#[test]
fn trigonometry_of_angles() {
    all_hold(
        "claim tan(pi/4) = 1\nclaim sec(pi/3) = 2\nclaim cot(pi/6) = sqrt(3)\nclaim csc(pi/6) = 2\n",
    );
    all_hold("claim acos(1/2) = pi/3\nclaim acos(-sqrt(2)/2) = 3*pi/4\nclaim atan(1) = pi/4\n");
    all_hold("claim atan(sqrt(3)) = pi/3\nclaim asin(-1/2) = -pi/6\nclaim arccos(0) = pi/2\n");
    all_hold("claim cos(acos(1/2)) = 1/2\n");
    let v = verdicts("A = tan(pi/2)\nB = exp(1)\n");
    assert!(v[0].contains("not defined"), "{v:?}");
    assert!(v[1].contains("no exponentials"), "{v:?}");
    let Value::Expression { plain, .. } = value("print acos(1/3)\n") else {
        panic!("a closed form");
    };
    assert_eq!(plain, "acos(1/3)");
}

#[test]
fn rules_show_the_new_notation_as_written() {
    use crate::language::rule::expr_formula;
    use crate::render::latex;
    let src = "print a × b · c\nprint pmatrix((1, 2), (3, 4))\nprint vmatrix((1, 2), (3, 4))\nprint abs(q)\nprint f(x, y)\n";
    let p = book(src);
    let shown: Vec<String> = p
        .stmts
        .iter()
        .filter_map(|s| match &s.kind {
            StmtKind::Print(e) => Some(latex(&expr_formula(e))),
            _ => None,
        })
        .collect();
    assert_eq!(shown[0], r"a \times b \cdot c");
    assert!(
        shown[1].contains("pmatrix") || shown[1].contains('['),
        "{}",
        shown[1]
    );
    assert_eq!(shown[2], r"\begin{vmatrix} 1 & 2 \\ 3 & 4 \end{vmatrix}");
    assert_eq!(shown[3], r"\left\lVert q \right\rVert");
    assert!(shown[4].starts_with('f'), "{}", shown[4]);
}

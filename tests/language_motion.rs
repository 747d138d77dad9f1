//! Issue 6's toolkit in the language: screws and their Chasles decomposition, lines, planes,
//! matrices back to motions, powers and ScLERP — exact values through `run`, the JSON forms,
//! and the typed errors, through the library and the real binary.

use exactdq::Real;
use exactdq::language::{EvalOptions, LanguageLimits, Value, Verdict, evaluate, parse_file};

use crate::verify::exactdq_with_input;

fn run(src: &str) -> exactdq::language::Evaluation<Real> {
    let program = parse_file(src, &LanguageLimits::default())
        .unwrap_or_else(|e| panic!("{}", e.render("t", src)));
    evaluate::<Real>(src, &program, &EvalOptions::default())
        .unwrap_or_else(|e| panic!("{}", e.render("t", src)))
}

fn all_hold(src: &str) {
    let r = run(src);
    assert!(!r.claims.is_empty());
    for c in &r.claims {
        assert_eq!(
            c.verdict,
            Verdict::Holds,
            "line {}: {:?}",
            c.line,
            c.verdict
        );
    }
}

#[test]
fn screws_are_rotations_about_an_axis_then_a_slide_along_it() {
    all_hold(
        "claim screw((0, 0, 2), pi/2, 3, (1, 0, 0)) = translation((0, 0, 3)) * rotation((0, 0, 1), pi/2, (1, 0, 0))\n\
         claim screw((1, 2, 2), 2*pi/5, 0) = rotation((1, 2, 2), 2*pi/5)\n\
         claim screw((1, 0, 0), 0, 5) = translation((5, 0, 0))\n",
    );
}

/// The record's fields, in order, as (name, plain value).
fn fields(v: &Value<Real>) -> Vec<(String, String)> {
    let Value::Record(f) = v else {
        panic!("not a record: {v:?}")
    };
    f.iter()
        .map(|(n, v)| (n.clone(), exactdq::language::value_plain(v)))
        .collect()
}

#[test]
fn screw_params_reads_textbook_screws_back() {
    // a quarter turn about the z axis through (1, 0, 0) with a slide of 3: the axis is that
    // line (moment p × u = (1, 0, 0) × (0, 0, 1) = (0, −1, 0)), pitch h/θ = 3/(π/2) = 6/π
    let r = run("print screw_params(screw((0, 0, 1), pi/2, 3, (1, 0, 0)))\n\
                 print screw_params(-screw((0, 0, 1), pi/2, 3, (1, 0, 0)))\n\
                 print screw_params(translation((0, 3, 4)))\n\
                 print screw_params(rotation((1, 0, 0), pi/2) * rotation((0, 1, 0), pi/3))\n");
    let expect =
        |d: &str, m: &str, p: &str, a: &str, h: &str, pitch: &str| -> Vec<(String, String)> {
            [
                ("direction", d),
                ("moment", m),
                ("point", p),
                ("angle", a),
                ("displacement", h),
                ("pitch", pitch),
            ]
            .iter()
            .map(|(n, v)| ((*n).to_string(), (*v).to_string()))
            .collect()
        };
    let quarter = expect("(0, 0, 1)", "(0, -1, 0)", "(1, 0, 0)", "pi/2", "3", "6/pi");
    assert_eq!(fields(&r.entries[0].value), quarter);
    // q and −q are one motion: the same screw
    assert_eq!(fields(&r.entries[1].value), quarter);
    // a pure translation: direction along it, no angle, infinite pitch
    assert_eq!(
        fields(&r.entries[2].value),
        expect("(0, 3/5, 4/5)", "(0, 0, 0)", "(0, 0, 0)", "0", "5", "oo")
    );
    // two quarter/sixth turns about x and y: cos(θ/2) = cos(π/4)·cos(π/6) = √6/4, so cos θ = 2·6/16 − 1 = −1/4
    let f = fields(&r.entries[3].value);
    assert_eq!(f[3], ("angle".to_string(), "acos(-1/4)".to_string()));
    assert_eq!(f[5], ("pitch".to_string(), "0".to_string()));
}

#[test]
fn lines_and_planes_move_exactly() {
    all_hold(
        "let q = translation((1, 2, 3)) * rotation((0, 0, 1), pi/2)\n\
         claim transform_line(q, line((0, 0, 0), (1, 0, 0))) = line((1, 2, 3), (0, 1, 0))\n\
         claim transform_plane(q, plane((0, 0, 1), 0)) = plane((0, 0, 1), 3)\n\
         claim line((1, 1, 0), (0, 0, 2)) = plucker((0, 0, 2), (2, -2, 0))\n",
    );
}

#[test]
fn matrices_go_back_to_motions() {
    all_hold(
        "let a = translation((-3, -2, -1)) * rotation((1/3, 2/3, 2/3), pi/3)\n\
         claim from_matrix(matrix(a)) = a\n\
         claim from_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]) = real(rotation((0, 0, 1), pi/2))\n\
         claim from_matrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]) = translation((1, 2, 3))\n",
    );
}

#[test]
fn powers_are_exact_where_the_angle_allows() {
    all_hold(
        "let q = screw((1, 2, 2), 2*pi/5, 3, (1, 0, 0))\n\
         claim pow(pow(q, 1/3), 3) = q\n\
         claim pow(q, 5) * pow(q, -5) = 1\n\
         claim pow(q, 2) = q * q\n\
         claim sclerp(1, q, 1/2) = pow(q, 1/2)\n\
         claim sclerp(q, q, 1/3) = q\n\
         claim sclerp(1, q, 0) = 1\n",
    );
}

#[test]
fn sclerp_where_no_exact_value_is_algebraic_is_an_f64_approximation() {
    let (code, out, err) = exactdq_with_input(
        &["run", "-", "--format", "json"],
        "print sclerp(1, rotation((1, 0, 0), pi/2) * rotation((0, 1, 0), pi/3), 1/2)\n",
    );
    assert_eq!((code, err.as_str()), (0, ""));
    assert!(
        out.contains(
            "\"kind\": \"dual_quaternion\",\n      \"exact\": null,\n      \"approximate\": true,"
        ),
        "{out}"
    );
    // and it is never claimed exactly
    let (code, out, _) = exactdq_with_input(
        &["run", "-"],
        "let s = sclerp(1, rotation((1, 0, 0), pi/2) * rotation((0, 1, 0), pi/3), 1/2)\nclaim s = s\n",
    );
    assert_eq!(code, 2);
    assert!(
        out.contains("≈ ") && out.contains("cannot be checked exactly"),
        "{out}"
    );
}

#[test]
fn the_json_forms_of_records_lines_and_planes() {
    let (code, out, _) = exactdq_with_input(
        &["run", "-", "--format", "json"],
        "print screw_params(screw((0, 0, 1), pi/2, 3, (1, 0, 0)))\nprint line((0, 0, 0), (1, 0, 0))\nprint plane((0, 0, 1), 2)\n",
    );
    assert_eq!(code, 0);
    for needle in [
        "\"kind\": \"record\",\n      \"fields\": {\n        \"direction\": {\n          \"kind\": \"vector\",\n          \"exact\": [\"0\", \"0\", \"1\"],",
        "\"pitch\": {\n          \"kind\": \"expression\",\n          \"exact\": [\"6/pi\"],",
        "\"kind\": \"line\",\n      \"exact\": [\"1\", \"0\", \"0\", \"0\", \"0\", \"0\"],",
        "\"kind\": \"plane\",\n      \"exact\": [\"0\", \"0\", \"1\", \"2\"],",
    ] {
        assert!(out.contains(needle), "{needle}\n---\n{out}");
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    for (src, needle) in [
        (
            "print from_matrix([[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])",
            "determinant -1",
        ),
        ("print from_matrix([[1, 0], [0, 1]])", "4×4 or a 3×3"),
        ("print line((1, 2, 3), (0, 0, 0))", "zero vector"),
        (
            "print plucker((1, 0, 0), (1, 0, 0))",
            "use line(point, direction)",
        ),
        (
            "print screw_params(2 * rotation((1, 0, 0), pi/2))",
            "not a unit",
        ),
        (
            "print pow(rotation((1, 0, 0), pi/2) * rotation((0, 1, 0), pi/3), 1/2)",
            "cannot be computed exactly",
        ),
        ("print screw((0, 0, 0), pi, 1)", "zero vector"),
        (
            "print transform_line(1, plane((0, 0, 1), 0))",
            "transform_plane",
        ),
        ("print pow(1, pi)", "rational number"),
    ] {
        let (code, out, err) = exactdq_with_input(&["run", "-"], &format!("{src}\n"));
        assert_eq!((code, out.as_str()), (2, ""), "{src}");
        assert!(
            err.contains(needle) && err.contains("-->") && err.contains('^'),
            "{src}\n{err}"
        );
    }
}

#[test]
fn screw_steps_appear_in_derivations() {
    let (code, out, _) = exactdq_with_input(
        &["run", "-", "--steps"],
        "let q = screw((0, 0, 1), pi/2, 3, (1, 0, 0))\nlet l = transform_line(q, line((0, 0, 0), (1, 0, 0)))\nlet p = pow(q, 2)\n",
    );
    assert_eq!(code, 0);
    assert!(out.contains("q = cos(Θ/2) + sin(Θ/2)("), "{out}");
    assert!(
        out.contains("\nl = q·L·q̄ = ((0, 1, 0), (−3, 0, 1))\n"),
        "{out}"
    );
    assert!(out.contains("\np = q² = "), "{out}");
}

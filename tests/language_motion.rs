//! Issue 6's toolkit in the language: screws and their Chasles decomposition, lines, planes,
//! matrices back to motions, powers and ScLERP — exact values through `run`, the JSON forms,
//! and the typed errors, through the library and the real binary.

use exactdq::Real;
use exactdq::language::{EvalOptions, LanguageLimits, Value, Verdict, evaluate, parse_file};
use exactdq::render::json as schema;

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
    f.iter().map(|(n, v)| (n.clone(), v.to_plain())).collect()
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
    let run: schema::Run = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}\n{out}"));
    let schema::ValueBody::Coefficients {
        exact: None,
        approximate: true,
        float,
        ..
    } = &run.values[0].value.body
    else {
        panic!("an approximation: {out}")
    };
    assert_eq!(float.len(), 8);
    assert!(float.iter().all(Option::is_some), "{out}");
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
    let run: schema::Run = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}\n{out}"));
    // a value as `kind: exact, …`
    let summary = |v: &schema::Value| match &v.body {
        schema::ValueBody::Coefficients { exact, .. } => {
            format!(
                "{}: {}",
                v.kind,
                exact.as_deref().unwrap_or_default().join(", ")
            )
        }
        schema::ValueBody::Record { .. } => format!("{}: …", v.kind),
    };
    let schema::ValueBody::Record { fields } = &run.values[0].value.body else {
        panic!("a record: {out}")
    };
    // the record's fields in its own order, each a value with its kind
    assert_eq!(
        fields
            .iter()
            .map(|(name, v)| format!("{name} = {}", summary(v)))
            .collect::<Vec<_>>(),
        [
            "direction = vector: 0, 0, 1",
            "moment = vector: 0, -1, 0",
            "point = vector: 1, 0, 0",
            "angle = angle: pi/2",
            "displacement = scalar: 3",
            "pitch = expression: 6/pi",
        ]
    );
    assert_eq!(summary(&run.values[1].value), "line: 1, 0, 0, 0, 0, 0");
    assert_eq!(summary(&run.values[2].value), "plane: 0, 0, 1, 2");
    assert!(
        out.contains("\"kind\": \"record\",\n      \"fields\": {\n        \"direction\": {\n          \"kind\": \"vector\",\n          \"exact\": [\n"),
        "{out}"
    );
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

/// The `--steps` text of `src` (run through the binary), which must succeed.
fn steps_text(src: &str) -> String {
    let (code, out, err) = exactdq_with_input(&["run", "-", "--steps"], src);
    assert_eq!((code, err.as_str()), (0, ""), "{src}");
    out
}

#[test]
fn screw_params_is_a_step_with_a_record_value() {
    let out =
        steps_text("let q = screw((0, 0, 1), pi/3, 5/2, (1, 0, 0))\nlet s = screw_params(q)\n");
    // the moment (1, 0, 0) × (0, 0, 1) = (0, −1, 0); pitch (5/2)/(π/3) = 15/(2π)
    assert!(
        out.contains(
            "\ns = screw_params(q) = (direction = (0, 0, 1), moment = (0, −1, 0), \
             point = (1, 0, 0), angle = π/3, displacement = 5/2, pitch = 15/(2*pi))\n"
        ),
        "{out}"
    );
    // a print is labelled σ, and an angle that is no multiple of π is its arccos
    let out =
        steps_text("print screw_params(rotation((1, 0, 0), pi/2) * rotation((0, 1, 0), pi/3))\n");
    assert!(out.contains("σ = screw_params("), "{out}");
    assert!(out.contains("angle = acos(-1/4)"), "{out}");
}

#[test]
fn record_steps_in_latex_and_json() {
    let src = "print screw_params(screw((0, 0, 1), pi/2, 3, (1, 0, 0)))\n";
    let (code, out, _) = exactdq_with_input(&["run", "-", "--steps", "--format", "latex"], src);
    assert_eq!(code, 0);
    assert!(
        out.contains(r"\sigma &= \operatorname{screw\_params}"),
        "{out}"
    );
    assert!(out.contains(r"\mathrm{pitch} = \frac{6}{\pi}"), "{out}");
    let (code, out, _) = exactdq_with_input(&["run", "-", "--steps", "--format", "json"], src);
    assert_eq!(code, 0);
    let run: schema::Run = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}\n{out}"));
    let steps = run.steps.unwrap_or_else(|| panic!("--steps: {out}"));
    let sigma = steps.last().unwrap_or_else(|| panic!("{out}"));
    assert_eq!(
        (sigma.operation.as_str(), sigma.kind.as_str()),
        ("chasles", "record")
    );
    assert_eq!(
        sigma.exact,
        [
            "0", "0", "1", "0", "-1", "0", "1", "0", "0", "pi/2", "3", "6/pi"
        ]
    );
    let fields: Vec<(&str, &str, usize)> = sigma
        .fields
        .iter()
        .flatten()
        .map(|f| (f.name.as_str(), f.kind.as_str(), f.count))
        .collect();
    assert_eq!(
        fields,
        [
            ("direction", "vector", 3),
            ("moment", "vector", 3),
            ("point", "vector", 3),
            ("angle", "angle", 1),
            ("displacement", "scalar", 1),
            ("pitch", "formula", 1)
        ]
    );
    assert!(
        out.contains(
            "\"name\": \"pitch\",\n          \"kind\": \"formula\",\n          \"count\": 1"
        ),
        "{out}"
    );
}

#[test]
fn lines_planes_matrices_and_sclerp_record_their_own_steps() {
    let (code, out, _) = exactdq_with_input(
        &["run", "-", "--steps", "--format", "json"],
        "let p = (1, 1, 0)\nlet u = (0, 0, 2)\nlet l = line(p, u)\nlet l2 = plucker(u, (2, -2, 0))\n\
         let n = (0, 0, 1)\nlet e1 = plane(n, 2)\nlet q = translation((1, 2, 3))\n\
         let a = from_matrix(matrix(q))\nlet r = from_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])\n\
         let s = sclerp(1, rotation((0, 0, 1), pi/2), 1/2)\n",
    );
    assert_eq!(code, 0);
    assert!(!out.contains("\"operation\": \"evaluated\",\n      \"description\": \"the expression evaluated as written\",\n      \"kind\": \"line\""), "{out}");
    for op in ["line", "plane", "from_matrix", "sclerp"] {
        assert!(
            out.contains(&format!("\"operation\": \"{op}\",")),
            "{op}\n{out}"
        );
    }
    let text = steps_text(
        "let p = (1, 1, 0)\nlet u = (0, 0, 2)\nlet l = line(p, u)\nlet n = (0, 0, 1)\nlet e1 = plane(n, 2)\n\
         let q = translation((1, 2, 3))\nlet f = transform_plane(q, e1)\nlet a = from_matrix(matrix(q))\n\
         let s = sclerp(1, rotation((0, 0, 1), pi/2), 1/2)\n",
    );
    for needle in [
        "\nl = (u, cross(p, u)) = ((0, 0, 2), (2, −2, 0))\n",
        "\ne1 = ((0, 0, 1), 2)\n",
        // the plane n·x = 2 moved up by 3: n·x = 5, by the sandwich of n − ε·offset
        "\nf = q·e1·q̃ = ((0, 0, 1), 5)\n",
        "\na = from_matrix(H) = 1 + 1/2εi + εj + 3/2εk\n",
        "\nδ = α^(−1)·β = √2/2 + √2/2 k\n",
        // half of a quarter turn: cos(π/8) = √(2 + √2)/2
        "\nδᵗ = δ^(1/2) = √(2 + √2)/2 + √(2 − √2)/2 k\n",
        "\ns = α·δᵗ = √(2 + √2)/2 + √(2 − √2)/2 k\n",
    ] {
        assert!(text.contains(needle), "{needle}\n---\n{text}");
    }
}

#[test]
fn a_rational_power_is_labelled_alpha_to_the_t() {
    let out = steps_text(
        "print pow(rotation((0, 0, 1), pi/2), 1/3)\nprint pow(rotation((0, 0, 1), pi/2), 3)\n",
    );
    assert!(out.contains("\nαᵗ = α^(1/3) = "), "{out}");
    assert!(out.contains("\nαⁿ = α³ = "), "{out}");
}

#[test]
fn sclerp_falls_back_to_f64_past_the_limits_and_checks_units_for_every_t() {
    // (π/2)·371/1000 needs cos(371π/4000), of degree 1600, past the degree limit: an f64
    // approximation, not an error
    let (code, out, err) = exactdq_with_input(
        &["run", "-"],
        "print sclerp(1, rotation((0, 0, 1), pi/2), 0.371)\n",
    );
    assert_eq!((code, err.as_str()), (0, ""), "{out}");
    let angle = 0.371 * std::f64::consts::FRAC_PI_4;
    let want = format!("{} + {}*k", angle.cos(), angle.sin());
    // an approximation is marked `≈`, so it never reads back as an exact value
    let approx = out
        .trim()
        .strip_prefix("≈ ")
        .unwrap_or_else(|| panic!("not marked: {out}"));
    let got: Vec<f64> = approx
        .trim_end_matches("*k")
        .split(" + ")
        .map(|x| x.parse().unwrap_or(f64::NAN))
        .collect();
    assert!(
        (got[0] - angle.cos()).abs() < 1e-12 && (got[1] - angle.sin()).abs() < 1e-12,
        "{out} vs {want}"
    );
    for src in [
        "print sclerp(2, 1, 0)",
        "print sclerp(2, 1, 1)",
        "print sclerp(1, 2, 1)",
        "print sclerp(1, 2, 0)",
        "print sclerp(1, 2, 1/2)",
    ] {
        let (code, _, err) = exactdq_with_input(&["run", "-"], &format!("{src}\n"));
        assert_eq!(code, 2, "{src}");
        assert!(err.contains("is not a unit"), "{src}\n{err}");
    }
}

#[test]
fn the_pitch_is_always_a_closed_form() {
    let r = run(
        "print screw_params(screw((0, 0, 1), pi/3, 5/2))\nprint screw_params(rotation((0, 0, 1), pi/3))\n",
    );
    let pitch = |i: usize| match &*r.entries[i].value {
        Value::Record(f) => f[5].1.clone(),
        other => panic!("{other:?}"),
    };
    assert!(
        matches!(pitch(0), Value::Expression { ref plain, ref latex, .. } if plain == "15/(2*pi)" && latex == r"\frac{15}{2\pi}"),
        "{:?}",
        pitch(0)
    );
    assert!(
        matches!(pitch(1), Value::Expression { ref plain, approx, .. } if plain == "0" && approx == 0.0),
        "{:?}",
        pitch(1)
    );
}

#[test]
fn irrational_and_unrecognised_exponents_say_why() {
    let (code, _, err) = exactdq_with_input(
        &["run", "-"],
        "print pow(rotation((0, 0, 1), pi/2), sqrt(2))\n",
    );
    assert_eq!(code, 2);
    assert!(
        err.contains("irrational") && err.contains("not algebraic"),
        "{err}"
    );
    assert!(err.contains("f64"), "{err}");
    let (code, _, err) = exactdq_with_input(
        &["run", "-"],
        "print pow(rotation((1, 0, 0), pi/2) * rotation((0, 1, 0), pi/3), 1/2)\n",
    );
    assert_eq!(code, 2);
    assert!(
        err.contains("exactdq computes qᵗ exactly only when t is an integer or the angle θ of q is a rational multiple of π"),
        "{err}"
    );
}

#[test]
fn sclerp_ends_at_its_endpoints_and_its_steps_multiply_out() {
    // b = −rotation: a⁻¹b has a negative scalar part, yet t = 1 gives b itself, and t = 0 a
    all_hold(
        "let a = rotation((0, 0, 1), pi/3)\nlet b = -rotation((0, 0, 1), pi/2)\n\
         claim sclerp(a, b, 1) = b\nclaim sclerp(a, b, 0) = a\n\
         claim sclerp(a, b, 1/2) = sclerp(a, -b, 1/2)\n\
         claim sclerp(a, b, 1/2) = rotation((0, 0, 1), 5*pi/12)\n",
    );
    let out = steps_text(
        "let a = rotation((0, 0, 1), pi/3)\nlet b = -rotation((0, 0, 1), pi/2)\nlet s = sclerp(a, b, 1)\n",
    );
    // δ is a⁻¹b itself (not −a⁻¹b, the shorter path), so that a·δᵗ is b as shown
    assert!(out.contains("\nδ = a^(−1)·b = −√2/4 − √6/4 + "), "{out}");
    assert!(out.contains("\nδᵗ = δ¹ = −√2/4 − √6/4 + "), "{out}");
    assert!(out.contains("\ns = a·δᵗ = −√2/2 − √2/2 k\n"), "{out}");
}

/// The default labels of a builtin's inputs given as expressions are numbered apart from the
/// names the program bound, so a step never shadows a user's `p` or `h`; the inputs are
/// recorded in the order they are written (the library's `screw` takes the builtin's order).
#[test]
fn input_labels_never_shadow_the_users_names() {
    let (code, out, _) = exactdq_with_input(
        &["run", "-", "--steps"],
        "let p = 5\nlet h = 7\nlet s = screw((0, 0, 1), pi/2, 3, (1, 0, 0))\n",
    );
    assert_eq!(code, 0);
    assert!(
        out.starts_with("p = 5\nh = 7\nu = (0, 0, 1)\nφ = π/2\nh_1 = 3\np_1 = (1, 0, 0)\n"),
        "{out}"
    );
}

/// An f64 ScLERP (no exact value is algebraic for t = √2) is a step of the derivation too,
/// shown as the approximation it is.
#[test]
fn an_f64_sclerp_is_a_step_marked_as_an_approximation() {
    let (code, out, _) = exactdq_with_input(
        &["run", "-", "--steps"],
        "let x = sclerp(1, rotation((1, 0, 0), pi/3), sqrt(2))\n",
    );
    assert_eq!(code, 0);
    assert!(
        out.contains(
            "\nx = sclerp(α, β, 1.4142135623730951) = ≈ 0.7381444851051175 + 0.6746426603090713*i\n"
        ),
        "{out}"
    );
}

//! The expression language through its library API (`parse_file` + `evaluate`): every builtin
//! and the algebra against values built with the library itself, exact `==`; values printed in
//! plain syntax read back as the same value; errors typed and placed. The limits are in
//! `language_limits.rs`.

use exactdq::geometry::{self, Angle, Matrix};
use exactdq::language::{
    ErrorKind, EvalOptions, Evaluation, LangError, LanguageLimits, Value, Verdict, evaluate,
    parse_file,
};
use exactdq::{Dual, DualQuaternion, Quaternion, Real};

fn r(n: i64, d: i64) -> Real {
    Real::rational(n, d)
}

fn quat(w: Real, x: Real, y: Real, z: Real) -> Quaternion<Real> {
    Quaternion::new(w, x, y, z)
}

fn qr(c: [i64; 4]) -> Quaternion<Real> {
    quat(r(c[0], 1), r(c[1], 1), r(c[2], 1), r(c[3], 1))
}

/// Runs `src` exactly.
pub(crate) fn run(src: &str) -> Result<Evaluation<Real>, LangError> {
    let program = parse_file(src, &LanguageLimits::default())?;
    evaluate::<Real>(src, &program, &EvalOptions::default())
}

/// The value of one expression (printed by a `print` statement).
fn val(expr: &str) -> Value<Real> {
    let run = run(&format!("print {expr}\n")).unwrap_or_else(|e| panic!("{expr}: {e}"));
    run.entries
        .last()
        .unwrap_or_else(|| panic!("{expr}: no value"))
        .value
        .as_ref()
        .clone()
}

/// The kind and exact coefficients of one expression.
fn coeffs(expr: &str) -> (&'static str, Vec<Real>) {
    let v = val(expr);
    (v.kind(), v.coefficients().into_iter().cloned().collect())
}

fn dq_coeffs(q: &DualQuaternion<Real>) -> Vec<Real> {
    q.coefficient_refs().into_iter().cloned().collect()
}

fn q_coeffs(q: &Quaternion<Real>) -> Vec<Real> {
    q.coefficient_refs().into_iter().cloned().collect()
}

/// One expression's value as a dual quaternion (a quaternion or number promoted).
fn as_motion(expr: &str) -> DualQuaternion<Real> {
    val(expr)
        .to_dual_quaternion()
        .unwrap_or_else(|| panic!("{expr} is not an algebra value"))
}

/// The error of `src` (a file).
pub(crate) fn error(src: &str) -> LangError {
    match run(src) {
        Ok(_) => panic!("`{src}` was accepted"),
        Err(e) => e,
    }
}

// ---------------------------------------------------------------- builtins

#[test]
fn sqrt_cos_sin_are_exact() {
    assert_eq!(
        coeffs("sqrt(12)"),
        ("scalar", vec![Real::sqrt_of(3) * &r(2, 1)])
    );
    assert_eq!(coeffs("sqrt(9/4)"), ("scalar", vec![r(3, 2)]));
    assert_eq!(coeffs("cos(pi/3)"), ("scalar", vec![r(1, 2)]));
    assert_eq!(coeffs("sin(pi/6)"), ("scalar", vec![r(1, 2)]));
    assert_eq!(
        coeffs("sin(pi/4)"),
        ("scalar", vec![Real::sqrt_of(2) * &r(1, 2)])
    );
    assert_eq!(coeffs("cos(pi)"), ("scalar", vec![r(-1, 1)]));
    assert_eq!(coeffs("cos(0)"), ("scalar", vec![r(1, 1)]));
    assert_eq!(
        coeffs("cos(2*pi/7)"),
        ("scalar", vec![Real::cos_pi(2, 7).unwrap()])
    );
    // degrees written as a fraction of π, in every spelling
    assert_eq!(coeffs("cos(60*pi/180)"), coeffs("cos(pi/3)"));
    assert_eq!(
        coeffs("cos(23*pi/180)"),
        ("scalar", vec![Real::cos_pi(23, 180).unwrap()])
    );
    assert_eq!(
        coeffs("sin(2*pi/7)^2 + cos(2*pi/7)^2"),
        ("scalar", vec![r(1, 1)])
    );
}

#[test]
fn points_coords_and_translations() {
    let p = geometry::point([r(1, 1), r(-2, 1), r(1, 2)]);
    assert_eq!(
        coeffs("point((1, -2, 1/2))"),
        ("dual_quaternion", dq_coeffs(&p))
    );
    assert_eq!(
        dq_coeffs(&p),
        [1, 0, 0, 0, 0, 1, -2, 0]
            .iter()
            .map(|&n| r(n, 1))
            .enumerate()
            .map(|(i, x)| if i == 7 { r(1, 2) } else { x })
            .collect::<Vec<_>>()
    );
    assert_eq!(
        coeffs("coords(point((1, -2, 1/2)))"),
        ("vector", vec![r(1, 1), r(-2, 1), r(1, 2)])
    );
    let t = geometry::translation([r(2, 1), r(4, 1), r(-6, 1)]);
    assert_eq!(
        coeffs("translation((2, 4, -6))"),
        ("dual_quaternion", dq_coeffs(&t))
    );
    assert_eq!(
        coeffs("translation((2, 4, -6))"),
        coeffs("1 + e*(1*i + 2*j - 3*k)")
    );
}

#[test]
fn rotations_with_two_and_three_arguments() {
    let axis = [r(1, 1), r(1, 1), r(1, 1)];
    let q = geometry::rotation(axis.clone(), Angle::pi_fraction(2, 3).unwrap()).unwrap();
    assert_eq!(
        coeffs("rotation((1, 1, 1), 2*pi/3)"),
        ("dual_quaternion", dq_coeffs(&q))
    );
    // the axis is normalised exactly: (2, 2, 2) is the same axis
    assert_eq!(
        as_motion("rotation((2, 2, 2), 2*pi/3)"),
        as_motion("1/2 + 1/2*i + 1/2*j + 1/2*k")
    );
    let through = [r(1, 1), r(2, 1), r(3, 1)];
    let q3 = geometry::rotation_about(
        [r(0, 1), r(0, 1), r(1, 1)],
        Angle::pi_fraction(1, 2).unwrap(),
        through,
    )
    .unwrap();
    assert_eq!(
        coeffs("rotation((0, 0, 1), pi/2, (1, 2, 3))"),
        ("dual_quaternion", dq_coeffs(&q3))
    );
    // about an axis through P: translate P to the origin, rotate, translate back
    assert_eq!(
        coeffs("rotation((0, 0, 1), pi/2, (1, 2, 3))"),
        coeffs("translation((1, 2, 3)) * rotation((0, 0, 1), pi/2) * translation((-1, -2, -3))")
    );
    // the point the axis goes through stays where it is
    assert_eq!(
        coeffs("transform(rotation((0, 0, 1), pi/2, (1, 2, 3)), (1, 2, 7))"),
        ("vector", vec![r(1, 1), r(2, 1), r(7, 1)])
    );
    // aliases
    assert_eq!(
        coeffs("rotate((1, 0, 0), pi)"),
        coeffs("rotation((1, 0, 0), pi)")
    );
    assert_eq!(
        coeffs("translate((1, 0, 0))"),
        coeffs("translation((1, 0, 0))")
    );
}

#[test]
fn transform_takes_a_vector_or_a_point_dual_quaternion() {
    // the paper's motion: (4, 2, 2) ↦ (2/3, 1/3, 5/3)… computed independently with the library
    let rot = geometry::rotation(
        [r(1, 3), r(2, 3), r(2, 3)],
        Angle::pi_fraction(1, 3).unwrap(),
    )
    .unwrap();
    let tr = geometry::translation([r(-3, 1), r(-2, 1), r(-1, 1)]);
    let alpha = geometry::first_then(&rot, &tr);
    let image = geometry::transform_point(&alpha, [r(4, 1), r(2, 1), r(2, 1)]).unwrap();
    let src = "let alpha = translation((-3, -2, -1)) * rotation((1/3, 2/3, 2/3), pi/3)\n\
               print transform(alpha, (4, 2, 2))\n\
               print transform(alpha, point((4, 2, 2)))\n";
    let out = run(src).unwrap();
    assert_eq!(*out.entries[1].value, Value::vector(image.clone()));
    let Some(xi) = out.entries[2].value.as_dual_quaternion() else {
        panic!("{:?}", out.entries[2].value)
    };
    assert_eq!(xi, &geometry::point(image));
    // a quaternion is accepted where a dual quaternion is, a number where a quaternion is
    assert_eq!(
        coeffs("transform(k, (1, 0, 0))"),
        ("vector", vec![r(-1, 1), r(0, 1), r(0, 1)])
    );
    assert_eq!(
        coeffs("transform(1, (1, 2, 3))"),
        ("vector", vec![r(1, 1), r(2, 1), r(3, 1)])
    );
}

#[test]
fn the_three_conjugates_norm_and_the_parts() {
    // q = (1 + 2i + 3j + 4k) + ε(5 + 6i + 7j + 8k)
    let q = "(1 + 2*i + 3*j + 4*k) + e*(5 + 6*i + 7*j + 8*k)";
    let c = |v: [i64; 8]| v.iter().map(|&n| r(n, 1)).collect::<Vec<_>>();
    assert_eq!(
        coeffs(&format!("conj1({q})")).1,
        c([1, -2, -3, -4, 5, -6, -7, -8])
    );
    assert_eq!(
        coeffs(&format!("conj2({q})")).1,
        c([1, 2, 3, 4, -5, -6, -7, -8])
    );
    assert_eq!(
        coeffs(&format!("conj3({q})")).1,
        c([1, -2, -3, -4, -5, 6, 7, 8])
    );
    assert_eq!(
        coeffs(&format!("conj_quaternion({q})")),
        coeffs(&format!("conj1({q})"))
    );
    assert_eq!(
        coeffs(&format!("conj_dual({q})")),
        coeffs(&format!("conj2({q})"))
    );
    assert_eq!(
        coeffs(&format!("conj_combined({q})")),
        coeffs(&format!("conj3({q})"))
    );
    // norm = q·conj1(q): 30 + ε·2(1·5 + 2·6 + 3·7 + 4·8) = 30 + 140ε
    assert_eq!(
        coeffs(&format!("norm({q})")),
        ("dual", vec![r(30, 1), r(140, 1)])
    );
    assert_eq!(coeffs("norm(3 + 4*i)"), ("scalar", vec![r(25, 1)]));
    assert_eq!(
        coeffs(&format!("real({q})")),
        ("quaternion", q_coeffs(&qr([1, 2, 3, 4])))
    );
    assert_eq!(
        coeffs(&format!("dual({q})")),
        ("quaternion", q_coeffs(&qr([5, 6, 7, 8])))
    );
    assert_eq!(coeffs("real(2 + 3*e)"), ("scalar", vec![r(2, 1)]));
    assert_eq!(coeffs("dual(2 + 3*e)"), ("scalar", vec![r(3, 1)]));
    // on a quaternion and a dual number
    assert_eq!(coeffs("conj1(1 + i)").1, q_coeffs(&qr([1, -1, 0, 0])));
    assert_eq!(coeffs("conj2(1 + i)").1, q_coeffs(&qr([1, 1, 0, 0])));
    assert_eq!(coeffs("conj2(1 + 2*e)"), ("dual", vec![r(1, 1), r(-2, 1)]));
    assert_eq!(coeffs("conj1(1 + 2*e)"), ("dual", vec![r(1, 1), r(2, 1)]));
}

#[test]
fn norm_is_the_product_with_the_first_conjugate() {
    let q = "(1 + 2*i + 3*j + 4*k) + e*(5 + 6*i + 7*j + 8*k)";
    let out = run(&format!("let q = {q}\nclaim norm(q) = q * conj1(q)\n")).unwrap();
    assert_eq!(out.claims[0].verdict, Verdict::Holds);
}

#[test]
fn inverses_of_every_algebra_kind() {
    assert_eq!(coeffs("inv(4/3)"), ("scalar", vec![r(3, 4)]));
    assert_eq!(coeffs("inv(2 + 3*e)"), ("dual", vec![r(1, 2), r(-3, 4)]));
    assert_eq!(
        coeffs("inv(1 + i + j + k)").1,
        coeffs("(1 - i - j - k)/4").1
    );
    let q = DualQuaternion::new(qr([1, 2, 0, 0]), qr([0, 3, 1, 0]));
    let inv = q.try_inverse().unwrap();
    assert_eq!(
        coeffs("inv((1 + 2*i) + e*(3*i + j))"),
        ("dual_quaternion", dq_coeffs(&inv))
    );
    assert_eq!(coeffs("inverse(2)"), coeffs("1/2"));
    for x in [
        "4/3",
        "2 + 3*e",
        "1 + i + j + k",
        "(1 + 2*i) + e*(3*i + j)",
        "rotation((1, 2, 2), pi/5)",
    ] {
        let src = format!("let x = {x}\nclaim x * inv(x) = inv(x) * x = 1\n");
        let out = run(&src).unwrap();
        assert!(
            out.claims.iter().all(|c| c.verdict == Verdict::Holds),
            "{x}: {:?}",
            out.claims
        );
    }
}

#[test]
fn the_matrix_acts_on_points_as_transform_does() {
    let motion = "translation((1, -2, 5)) * rotation((1, 2, 2), pi/3)";
    let m = val(&format!("matrix({motion})"));
    let Some(matrix) = m.as_matrix() else {
        panic!("{m:?}")
    };
    let (rows, cols, entries) = (matrix.rows(), matrix.cols(), matrix.entries());
    assert_eq!((rows, cols, entries.len()), (4, 4, 16));
    for p in [[1, 0, 0], [0, 1, 0], [0, 0, 1], [4, 2, 2], [-3, 7, 1]] {
        let h = [r(p[0], 1), r(p[1], 1), r(p[2], 1), r(1, 1)];
        let image: Vec<Real> = (0..4)
            .map(|row| {
                (0..4).fold(r(0, 1), |acc, c| {
                    acc + &(entries[row * 4 + c].clone() * &h[c])
                })
            })
            .collect();
        let expected = coeffs(&format!(
            "transform({motion}, ({}, {}, {}))",
            p[0], p[1], p[2]
        ))
        .1;
        assert_eq!(image[..3], expected[..], "{p:?}");
        assert_eq!(image[3], r(1, 1));
    }
    // the bottom row is (0, 0, 0, 1); the rotation block of a rotation about z by π/2
    assert_eq!(
        coeffs("matrix(rotation((0, 0, 1), pi/2))").1,
        [0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
            .iter()
            .map(|&n| r(n, 1))
            .collect::<Vec<_>>()
    );
    // the product of matrices is the matrix of the product
    let out = run(
        "let a = rotation((1, 0, 0), pi/2)\nlet b = translation((1, 2, 3))\n\
         claim matrix(a * b) = matrix(a) * matrix(b)\nclaim matrix(a) * matrix(inv(a)) = matrix(1)\n"
    )
    .unwrap();
    assert!(
        out.claims.iter().all(|c| c.verdict == Verdict::Holds),
        "{:?}",
        out.claims
    );
}

#[test]
fn dot_and_cross() {
    assert_eq!(
        coeffs("dot((1, 2, 3), (4, 5, 6))"),
        ("scalar", vec![r(32, 1)])
    );
    assert_eq!(
        coeffs("cross((1, 2, 3), (4, 5, 6))"),
        ("vector", vec![r(-3, 1), r(6, 1), r(-3, 1)])
    );
    assert_eq!(coeffs("cross((1, 0, 0), (0, 1, 0))"), coeffs("(0, 0, 1)"));
    assert_eq!(
        coeffs("dot(cross((1, 2, 3), (4, 5, 6)), (1, 2, 3))"),
        ("scalar", vec![r(0, 1)])
    );
}

// ---------------------------------------------------------------- the algebra

#[test]
fn the_algebra_of_the_constants() {
    assert_eq!(coeffs("i*j"), coeffs("k"));
    assert_eq!(coeffs("j*i"), coeffs("-k"));
    assert_eq!(
        coeffs("i*j*k"),
        ("quaternion", q_coeffs(&qr([-1, 0, 0, 0])))
    );
    assert_eq!(coeffs("i^2").1, q_coeffs(&qr([-1, 0, 0, 0])));
    assert_eq!(coeffs("j^2"), coeffs("k^2"));
    assert_eq!(coeffs("e^2"), ("dual", vec![r(0, 1), r(0, 1)]));
    assert_eq!(coeffs("eps"), coeffs("e"));
    assert_eq!(coeffs("ε"), coeffs("e"));
    assert_eq!(coeffs("e*i"), coeffs("i*e"));
    assert_eq!(coeffs("(e*i)^2").1, vec![r(0, 1); 8]);
    assert_eq!(coeffs("0.5"), ("scalar", vec![r(1, 2)]));
    assert_eq!(coeffs("3.25"), ("scalar", vec![r(13, 4)]));
    assert_eq!(coeffs("0.1 + 0.2"), coeffs("3/10"));
    assert_eq!(coeffs("2^10"), ("scalar", vec![r(1024, 1)]));
    assert_eq!(coeffs("2^-3"), ("scalar", vec![r(1, 8)]));
    assert_eq!(coeffs("(2/3)^(-2)"), ("scalar", vec![r(9, 4)]));
    assert_eq!(coeffs("(1 + i)^-2"), coeffs("inv((1 + i)^2)"));
    assert_eq!(coeffs("(1 + e)^5"), ("dual", vec![r(1, 1), r(5, 1)]));
    assert_eq!(coeffs("sqrt(2)^2"), ("scalar", vec![r(2, 1)]));
    assert_eq!(
        coeffs("-(1, 2, 3)"),
        ("vector", vec![r(-1, 1), r(-2, 1), r(-3, 1)])
    );
    assert_eq!(coeffs("-(1 + i)").1, q_coeffs(&qr([-1, -1, 0, 0])));
    assert_eq!(coeffs("(2, 4, 6)/2"), coeffs("(1, 2, 3)"));
    assert_eq!(coeffs("(2 + 4*i + 6*e*k)/2"), coeffs("1 + 2*i + 3*e*k"));
    assert_eq!(coeffs("(1 + i)/sqrt(2)"), coeffs("sqrt(2)/2 + sqrt(2)/2*i"));
    assert_eq!(coeffs("(4 + 2*e)/(2 + e)"), coeffs("2 + 0*e"));
}

#[test]
fn angles_are_exact_rational_multiples_of_pi() {
    assert_eq!(val("23*pi/180"), val("pi*23/180"));
    assert_eq!(val("2*pi/7").kind(), "angle");
    assert_eq!(val("pi/3 + pi/6"), val("pi/2"));
    assert_eq!(coeffs("(pi/3)/(pi/6)"), ("scalar", vec![r(2, 1)]));
    assert_eq!(coeffs("cos(pi/3 + 2*pi)"), coeffs("cos(pi/3)"));
    assert_eq!(coeffs("cos(-pi/3)"), coeffs("cos(pi/3)"));
    assert_eq!(coeffs("sin(-pi/3)"), coeffs("-sin(pi/3)"));
}

#[test]
fn values_built_two_ways_are_exactly_equal() {
    let pairs = [
        (
            "rotation((0, 0, 1), pi/2) * rotation((0, 0, 1), pi/2)",
            "rotation((0, 0, 1), pi)",
        ),
        ("rotation((1, 1, 1), 2*pi/3)^3", "-1"),
        ("rotation((1, 2, 2), 2*pi/5)^5", "-1"),
        ("cos(pi/5)", "(1 + sqrt(5))/4"),
        ("cos(2*pi/5)", "(sqrt(5) - 1)/4"),
        ("cos(pi/12)", "(sqrt(6) + sqrt(2))/4"),
        ("2*cos(2*pi/7)^2 - 1", "cos(4*pi/7)"),
        ("sqrt(8)", "2*sqrt(2)"),
        (
            "translation((1, 0, 0)) * translation((0, 2, 0))",
            "translation((1, 2, 0))",
        ),
        (
            "transform(rotation((1, 0, 0), pi/2), (0, 1, 0))",
            "(0, 0, 1)",
        ),
        (
            "coords(transform(translation((1, 2, 3)), point((1, 1, 1))))",
            "(2, 3, 4)",
        ),
        (
            "conj3(rotation((1, 1, 0), pi/3))",
            "inv(rotation((1, 1, 0), pi/3))",
        ),
        (
            "norm(rotation((3, 4, 12), pi/7) * translation((5, 6, 7)))",
            "1",
        ),
    ];
    for (a, b) in pairs {
        let out = run(&format!("claim {a} = {b}\n")).unwrap_or_else(|e| panic!("{a}: {e}"));
        assert_eq!(out.claims[0].verdict, Verdict::Holds, "{a} = {b}");
    }
    // and a claim that must fail, naming the component
    let out = run("claim rotation((0, 0, 1), pi/2) = rotation((0, 0, 1), -pi/2)\n").unwrap();
    let Verdict::Fails(d) = &out.claims[0].verdict else {
        panic!("{:?}", out.claims[0].verdict)
    };
    assert_eq!(
        d.iter()
            .map(|d| (
                d.component.as_str(),
                d.as_written.as_str(),
                d.computed.as_str()
            ))
            .collect::<Vec<_>>(),
        [("k", "-sqrt(2)/2", "sqrt(2)/2")]
    );
}

#[test]
fn a_number_and_a_quaternion_stand_for_a_dual_quaternion() {
    for (a, b) in [
        ("conj3(i)", "-i"),
        ("inv(i)", "-i"),
        ("matrix(1)", "matrix(translation((0, 0, 0)))"),
        ("matrix(k)", "matrix(rotation((0, 0, 1), pi))"),
        ("k * point((1, 0, 0)) * conj3(k)", "point((-1, 0, 0))"),
        ("2 * rotation((1, 0, 0), pi/2)", "sqrt(2) + sqrt(2)*i"),
    ] {
        let out = run(&format!("claim {a} = {b}\n")).unwrap_or_else(|e| panic!("{a}: {e}"));
        assert_eq!(out.claims[0].verdict, Verdict::Holds, "{a} = {b}");
    }
}

// ---------------------------------------------------------------- plain syntax reads back

const ROUND_TRIP: &[&str] = &[
    "0",
    "-7/3",
    "0.125",
    "sqrt(2)/3 - 5",
    "sqrt(2) + sqrt(3) + sqrt(6)",
    "cos(2*pi/7)",
    "cos(2*pi/7)^2 - 1/3",
    "sin(2*pi/5)",
    "cos(pi/180)",
    "cos(23*pi/180)",
    "2*pi/7",
    "-pi/3",
    "3 - 2*e",
    "(1, -1/2, sqrt(5))",
    "(cos(2*pi/9), 0, -1)",
    "1 - i/2 + sqrt(3)*j - k",
    "rotation((1, 1, 1), 2*pi/3)",
    "rotation((1, 2, 3), pi/5)",
    "rotation((1, 2, 2), 2*pi/7, (1, 0, -1))",
    "translation((-3, -2, -1)) * rotation((1/3, 2/3, 2/3), pi/3)",
    "point((1/2, -3, 4))",
    "rotation((0, 1, 0), pi/9) * translation((1, 1, 0))",
    "matrix(rotation((1, 2, 2), pi/3) * translation((1, 2, 3)))",
    "norm((1 + 2*i) + e*(3 + j))",
    "inv(2 + 5*e)",
    "e*i*sqrt(7)",
];

#[test]
fn printed_values_read_back_as_the_same_value() {
    for expr in ROUND_TRIP {
        let v = val(expr);
        let printed = v.to_plain();
        let again = val(&printed);
        // a dual quaternion whose dual part is 0 prints (and reads back) as a quaternion
        match (v.to_dual_quaternion(), again.to_dual_quaternion()) {
            (Some(a), Some(b)) => assert_eq!(a, b, "{expr} printed as {printed}"),
            _ => assert_eq!(again, v, "{expr} printed as {printed}"),
        }
        // and through the language: the claim reads both
        let out = run(&format!("let v = {expr}\nclaim v = {printed}\n"))
            .unwrap_or_else(|e| panic!("{printed}: {e}"));
        assert_eq!(
            out.claims[0].verdict,
            Verdict::Holds,
            "{expr} printed as {printed}"
        );
    }
}

// ---------------------------------------------------------------- f64 agrees

#[test]
fn the_f64_run_agrees_with_the_exact_run() {
    for expr in ROUND_TRIP {
        let src = format!("print {expr}\n");
        let program = parse_file(&src, &LanguageLimits::default()).unwrap();
        let exact = evaluate::<Real>(&src, &program, &EvalOptions::default()).unwrap();
        let float = evaluate::<f64>(&src, &program, &EvalOptions::default()).unwrap();
        let (e, f) = (&exact.entries[0].value, &float.entries[0].value);
        assert_eq!(e.kind(), f.kind(), "{expr}");
        for (x, y) in e.coefficients().iter().zip(f.coefficients()) {
            let d = (exactdq::ToF64::to_f64(*x) - y).abs();
            assert!(d < 1e-12, "{expr}: {d}");
        }
    }
}

// ---------------------------------------------------------------- errors

#[test]
fn errors_are_typed_and_placed() {
    let cases: &[(&str, ErrorKind, &str)] = &[
        (
            "print rotatoin((1, 0, 0), pi)\n",
            ErrorKind::Name,
            "rotatoin",
        ),
        ("let alpha = 1\nprint alpah\n", ErrorKind::Name, "alpah"),
        (
            "print rotation((0, 0, 0), pi)\n",
            ErrorKind::Math,
            "rotation((0, 0, 0), pi)",
        ),
        (
            "print rotation((1, 0, 0), 1)\n",
            ErrorKind::Type,
            "rotation((1, 0, 0), 1)",
        ),
        ("print 1/(2 - 2)\n", ErrorKind::Math, "(2 - 2)"),
        ("print sqrt(-1)\n", ErrorKind::Math, "sqrt(-1)"),
        ("print matrix(2)\n", ErrorKind::Math, "matrix(2)"),
        ("print matrix(1 + i)\n", ErrorKind::Math, "matrix(1 + i)"),
        (
            "print coords(rotation((1, 0, 0), pi))\n",
            ErrorKind::Type,
            "coords(rotation((1, 0, 0), pi))",
        ),
        (
            "print coords(2*point((1, 2, 3)))\n",
            ErrorKind::Type,
            "coords(2*point((1, 2, 3)))",
        ),
        ("print inv(e)\n", ErrorKind::Math, "inv(e)"),
        ("print inv(0*i)\n", ErrorKind::Math, "inv(0*i)"),
        (
            "print (1, 2, 3, 4, 5)\n",
            ErrorKind::Type,
            "(1, 2, 3, 4, 5)",
        ),
        (
            "print (1, 2, 3) * (1, 2, 3)\n",
            ErrorKind::Type,
            "(1, 2, 3)",
        ),
        ("print 2^(1/2)\n", ErrorKind::Type, "(1/2)"),
        ("print sin(1)\n", ErrorKind::Type, "sin(1)"),
        ("print pi*pi\n", ErrorKind::Type, "pi"),
        ("print i/j\n", ErrorKind::Ambiguous, "j"),
        ("print point(1)\n", ErrorKind::Type, "point(1)"),
        ("print rotation((1, 0, 0))\n", ErrorKind::Type, "rotation"),
        ("print 1 +\n", ErrorKind::Syntax, ""),
        ("print ((1)\n", ErrorKind::Syntax, "("),
    ];
    for (src, kind, text) in cases {
        let e = error(src);
        assert_eq!(e.kind, *kind, "{src}: {e}");
        assert!(e.span.end <= src.len(), "{src}: {:?}", e.span);
        assert_eq!(e.span.text(src), *text, "{src}: {e}");
        let shown = e.render("in.dq", src);
        assert!(shown.contains(" --> in.dq:"), "{shown}");
        assert!(shown.contains('^'), "{shown}");
    }
}

#[test]
fn suggestions_name_the_likely_typo() {
    let e = error("print rotatoin((1, 0, 0), pi)\n");
    assert_eq!(e.suggestion.as_deref(), Some("did you mean `rotation`?"));
    let e = error("let alpha_r = 1\nprint alpha_t + alpah_r\n");
    assert_eq!(
        e.span.text("let alpha_r = 1\nprint alpha_t + alpah_r\n"),
        "alpha_t"
    );
    assert_eq!(e.suggestion.as_deref(), Some("did you mean `alpha_r`?"));
    let e = error("print sqtr(2)\n");
    assert_eq!(e.suggestion.as_deref(), Some("did you mean `sqrt`?"));
    let e = error("print conj4(i)\n");
    assert_eq!(e.suggestion.as_deref(), Some("did you mean `conj1`?"));
}

#[test]
fn dual_numbers_and_parts_taken_apart() {
    let out =
        run("let (x, y, z) = (1, 2, 3)\nlet (a, b) = 2 + 3*e\nprint x + y*z + a*b\n").unwrap();
    assert_eq!(
        out.entries.last().unwrap().value.coefficients(),
        [&r(13, 1)]
    );
    assert_eq!(out.entries.len(), 6);
    let d = Dual::new(r(2, 1), r(3, 1));
    assert_eq!(val("2 + 3*e"), Value::dual(d));
}

#[test]
fn a_matrix_reads_back_from_its_rows() {
    let m = val("[[1, 2], [3, 4]] * [[0, 1], [1, 0]]");
    assert_eq!(
        m,
        Value::matrix(Matrix::new(2, 2, vec![r(2, 1), r(1, 1), r(4, 1), r(3, 1)]).unwrap())
    );
    assert_eq!(m.to_plain(), "[[2, 1], [4, 3]]");
    let e = error("print [[1, 2], [3]]\n");
    assert_eq!(
        (e.kind, e.span.text("print [[1, 2], [3]]\n")),
        (ErrorKind::Type, "[[1, 2], [3]]")
    );
    let e = error("print [[1, i], [3, 4]]\n");
    assert_eq!(
        (e.kind, e.span.text("print [[1, i], [3, 4]]\n")),
        (ErrorKind::Type, "i")
    );
}

//! Issue 11's library ergonomics: the geometry's values print in every format and read back
//! through the language, the library's `screw` takes the builtin's arguments in the builtin's
//! order, `first_then` composes in the order the motions happen, and literal angles need no
//! `Result`.

use exactdq::geometry::{
    Angle, Line, Plane, first_then, point, point_coords, rotation, rotation_about, screw,
    screw_from_moment, to_matrix, transform, transform_line, transform_plane, transform_point,
    translation,
};
use exactdq::language::{EvalOptions, LanguageLimits, Value, evaluate, parse_file};
use exactdq::render::{ToLatex, ToPlain, latex, plain, text};
use exactdq::trace::Value as TraceValue;
use exactdq::{Field, Q3, Real, rational};

fn r(n: i64) -> Real {
    Real::from(n)
}

fn v(c: [i64; 3]) -> [Real; 3] {
    c.map(r)
}

/// The value of the last statement of `src`, evaluated over `Real`.
fn last_value(src: &str) -> Value<Real> {
    let program = parse_file(src, &LanguageLimits::default())
        .unwrap_or_else(|e| panic!("{}", e.render("t", src)));
    let e = evaluate::<Real>(src, &program, &EvalOptions::default())
        .unwrap_or_else(|e| panic!("{}", e.render("t", src)));
    e.entries
        .last()
        .map(|entry| Value::clone(&entry.value))
        .unwrap_or_else(|| panic!("no value in {src}"))
}

/// A motion in a field of several roots (√2, √3, √(2 + √2)), every value of it in radicals, so
/// its plain text is self-contained.
fn motion() -> exactdq::DualQuaternion<Real> {
    let turn = rotation(v([1, 2, 2]), Angle::frac_pi::<2, 3>()).expect("an exact rotation");
    let tilt = rotation(v([1, 1, 0]), Angle::frac_pi::<1, 4>()).expect("an exact rotation");
    first_then(
        &first_then(&turn, &tilt),
        &translation([r(1), Real::sqrt_of(3), r(-2)]),
    )
}

#[test]
fn a_moved_point_prints_and_reads_back_through_the_language() {
    let m = motion();
    let p = transform_point(&m, v([1, 0, 3])).expect("a unit motion");
    // the plain text is the language's vector syntax: evaluated, it is the same point
    let written = plain(&p);
    assert!(
        written.starts_with('(') && written.ends_with(')'),
        "{written}"
    );
    let Value::Trace(TraceValue::Vector(back), _) = last_value(&format!("print {written}\n"))
    else {
        panic!("not a vector: {written}")
    };
    assert_eq!(back, p, "{written}");
    assert!(exactdq::formula::ToFormula::definitions(&p).is_empty());
    // a point over a generator names it, and states its definition once for the whole point
    let c = Real::cos_pi(2, 7).unwrap();
    let q = [c.clone(), &c * &c, r(1)];
    assert_eq!(plain(&q), "(c, c^2, 1)");
    let defs: Vec<String> = exactdq::formula::ToFormula::definitions(&q)
        .iter()
        .map(|d| plain(&d.formulas()[0]))
        .collect();
    assert_eq!(defs, ["c = cos(2*pi/7)"]);
    // the Display adapters are the same strings
    assert_eq!(p.plain().to_string(), written);
    assert_eq!(p.latex().to_string(), latex(&p));
    crate::validators::check::katex_check(&[latex(&p)]);
}

#[test]
fn matrices_lines_planes_and_angles_print_as_the_language_does() {
    let m = motion();
    let h = to_matrix(&m).expect("a unit motion");
    let line = transform_line(&m, &Line::through(v([0, 0, 0]), v([1, 0, 0])).unwrap()).unwrap();
    let plane = transform_plane(&m, &Plane::new(v([0, 0, 1]), r(2)).unwrap()).unwrap();
    // each plain string is what the language evaluates back to the same value
    let back = last_value(&format!("print {}\n", plain(&h)));
    let Some(m) = back.as_matrix() else {
        panic!("not a matrix: {}", plain(&h))
    };
    assert_eq!(m.entries(), h.iter().flatten().cloned().collect::<Vec<_>>());
    let Value::Trace(TraceValue::Line(back), _) = last_value(&format!("print {}\n", plain(&line)))
    else {
        panic!("not a line: {line}")
    };
    assert_eq!(back, line);
    let Value::Trace(TraceValue::Plane(back), _) =
        last_value(&format!("print {}\n", plain(&plane)))
    else {
        panic!("not a plane: {plane}")
    };
    assert_eq!(back, plane);
    assert_eq!(line.to_string(), plain(&line));
    assert_eq!(plane.to_string(), plain(&plane));
    // an angle reads back as the same multiple of π
    let a = Angle::frac_pi::<{ -5 }, 12>();
    assert_eq!(plain(&a), "-5*pi/12");
    let Some(back) = last_value(&format!("print {}\n", plain(&a))).as_angle() else {
        panic!("not an angle")
    };
    assert_eq!(back, a);
    // and every LaTeX form is valid
    crate::validators::check::katex_check(&[latex(&h), latex(&line), latex(&plane), latex(&a)]);
    assert_eq!(text(&a), "−5π/12");
}

#[test]
fn the_readme_function_prints_its_point_in_every_scalar() {
    // the README's generic function, whose result is an array of any scalar
    fn move_the_point<T: exactdq::Trig + exactdq::Sqrt>() -> exactdq::Result<[T; 3]> {
        let q = |n, d| T::from_rational(&rational(n, d));
        let alpha_r = rotation([q(1, 3), q(2, 3), q(2, 3)], Angle::frac_pi::<1, 3>())?;
        let alpha_t = translation([q(-3, 1), q(-2, 1), q(-1, 1)]);
        let alpha = first_then(&alpha_r, &alpha_t);
        Ok(point_coords(&transform(
            &alpha,
            &point([q(4, 1), q(2, 1), q(2, 1)]),
        )))
    }
    let exact = "(-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3))";
    assert_eq!(plain(&move_the_point::<Q3>().unwrap()), exact);
    assert_eq!(plain(&move_the_point::<Real>().unwrap()), exact);
    // the f64 run prints each coordinate as its shortest round-trip decimal
    let float = move_the_point::<f64>().unwrap();
    let want = format!(
        "({}, {}, {})",
        exactdq::render::plain(&float[0]),
        exactdq::render::plain(&float[1]),
        exactdq::render::plain(&float[2])
    );
    assert_eq!(plain(&float), want);
    assert!(want.starts_with("(-0.33333333333333"), "{want}");
}

#[test]
fn the_library_screw_takes_the_builtins_arguments_in_the_builtins_order() {
    // the builtin's arguments as written, then the axis, angle, displacement and point
    type Case = (&'static str, [i64; 3], Angle, i64, Option<[i64; 3]>);
    let cases: [Case; 4] = [
        (
            "(0, 0, 2), pi/2, 3, (1, 0, 0)",
            [0, 0, 2],
            Angle::frac_pi::<1, 2>(),
            3,
            Some([1, 0, 0]),
        ),
        (
            "(1, 2, 2), 2*pi/5, 0",
            [1, 2, 2],
            Angle::frac_pi::<2, 5>(),
            0,
            None,
        ),
        ("(1, 0, 0), 0, 5", [1, 0, 0], Angle::zero(), 5, None),
        (
            "(0, 1, 1), -pi/3, -2, (1, 2, 3)",
            [0, 1, 1],
            Angle::frac_pi::<{ -1 }, 3>(),
            -2,
            Some([1, 2, 3]),
        ),
    ];
    for (args, axis, angle, h, through) in cases {
        let Value::Trace(TraceValue::DualQuaternion(lang), _) =
            last_value(&format!("print screw({args})\n"))
        else {
            panic!("screw({args}) is not a dual quaternion")
        };
        // the same arguments in the same places; the builtin's missing point is the origin
        let lib = screw(v(axis), angle, r(h), v(through.unwrap_or([0, 0, 0]))).unwrap();
        assert_eq!(lang, lib, "screw({args})");
        // the moment form keeps the order, with the axis's moment in the point's place
        let p = v(through.unwrap_or([0, 0, 0]));
        let d = v(axis);
        let moment = [
            &p[1] * &d[2] - &p[2] * &d[1],
            &p[2] * &d[0] - &p[0] * &d[2],
            &p[0] * &d[1] - &p[1] * &d[0],
        ];
        assert_eq!(
            screw_from_moment(v(axis), angle, r(h), moment).unwrap(),
            lib
        );
        // and it is the rotation about that axis, then the slide along it
        let slide = {
            let len = (&d[0] * &d[0] + &d[1] * &d[1] + &d[2] * &d[2])
                .sqrt()
                .unwrap();
            d.clone().map(|c| (c * r(h)).try_div(&len).unwrap())
        };
        let about = rotation_about(v(axis), angle, p).unwrap();
        assert_eq!(
            first_then(&about, &translation(slide)),
            lib,
            "screw({args})"
        );
    }
}

#[test]
fn first_then_composes_in_the_order_the_motions_happen() {
    let turn = rotation(v([0, 0, 1]), Angle::degrees(90)).unwrap();
    let shift = translation(v([1, 0, 0]));
    let x = v([1, 0, 0]);
    // first the turn, (1, 0, 0) ↦ (0, 1, 0), then the shift ↦ (1, 1, 0)
    let m = first_then(&turn, &shift);
    assert_eq!(m, &shift * &turn);
    assert_eq!(transform_point(&m, x.clone()).unwrap(), v([1, 1, 0]));
    let step_by_step = transform_point(&shift, transform_point(&turn, x.clone()).unwrap()).unwrap();
    assert_eq!(transform_point(&m, x.clone()).unwrap(), step_by_step);
    // the other order is another motion
    assert_eq!(
        transform_point(&first_then(&shift, &turn), x).unwrap(),
        v([0, 2, 0])
    );
    // transform of a point dual quaternion agrees
    assert_eq!(
        point_coords(&transform(&m, &point(v([1, 0, 0])))),
        v([1, 1, 0])
    );
}

#[test]
fn literal_angles_equal_the_checked_ones() {
    const SIXTH: Angle = Angle::frac_pi::<1, 6>();
    const RIGHT: Angle = Angle::degrees(90);
    assert_eq!(SIXTH, Angle::pi_fraction(1, 6).unwrap());
    assert_eq!(RIGHT, Angle::pi_fraction(1, 2).unwrap());
    assert_eq!(
        Angle::frac_pi::<14, 21>(),
        Angle::pi_fraction(2, 3).unwrap()
    );
    assert_eq!(
        Angle::frac_pi::<{ -9 }, 6>(),
        Angle::pi_fraction(-3, 2).unwrap()
    );
    // a rotation by a literal angle needs one `?` fewer, and is the same value
    let a = rotation(v([1, 1, 1]), SIXTH).unwrap();
    let b = rotation(v([1, 1, 1]), Angle::pi_fraction(2, 12).unwrap()).unwrap();
    assert_eq!(a, b);
}

//! Results in the smallest field (issue 14, "half angles without doubling the field"): a
//! rotation by θ is made of cos(θ/2) and sin(θ/2), but the point it moves, its matrix and the
//! coordinates read back live in the field of cos θ and sin θ, and are returned there — through
//! the library and through the binary.

use exactdq::geometry::{Angle, point, point_coords, rotation, to_matrix, transform};
use exactdq::{Limits, Real, ToF64, transform_point};

use crate::verify::exactdq_with_input;

/// `f` with number fields up to degree 256 allowed: the rotation by 23° about (1, 2, 3) is
/// built in ℚ(cos(π/360), √7), of degree 192.
fn wide<R>(f: impl FnOnce() -> R) -> R {
    let limits = Limits {
        max_degree: 256,
        ..Limits::current()
    };
    Limits::with(limits, f)
}

fn r(n: i64) -> Real {
    Real::from(n)
}

/// The rotation by 23° about (1, 2, 3).
fn rotation_23() -> exactdq::DualQuaternion<Real> {
    let angle = Angle::pi_fraction(23, 180).expect("23π/180");
    rotation([r(1), r(2), r(3)], angle).expect("the rotation")
}

/// Rodrigues' formula for the image of (4, 2, 2), u = (1, 2, 3)/√14:
/// p cos θ + (u × p) sin θ + u (u·p)(1 − cos θ) = (1 + 3c − 2s/√14, 2 + 10s/√14, 3 − c − 6s/√14).
fn expected_image() -> [Real; 3] {
    let c = Real::cos_pi(23, 180).expect("cos 23°");
    let s = Real::sin_pi(23, 180).expect("sin 23°");
    let w = s * Real::sqrt_of(14) * Real::rational(1, 14); // s/√14
    [
        r(1) + r(3) * &c - r(2) * &w,
        r(2) + r(10) * &w,
        r(3) - &c - r(6) * &w,
    ]
}

#[test]
fn a_point_moved_by_23_degrees_lives_in_the_field_of_the_full_angle() {
    wide(|| {
        let alpha = rotation_23();
        // the motion itself needs the half angle: ℚ(cos(π/360), √7)
        assert_eq!(alpha.real.w.degree(), 192);
        let moved = transform_point(&alpha, [r(4), r(2), r(2)]).expect("moved");
        let degrees: Vec<usize> = moved.iter().map(Real::degree).collect();
        // ℚ(cos(π/180), √7) for x and z; y = 2 + 10 sin 23°/√14 even lies in ℚ(cos(π/90), √7)
        assert_eq!(degrees, [96, 48, 96]);
        assert!(moved[0].field_description().contains("2cos(2π/360)"));
        assert_eq!(moved, expected_image());
        // the sandwich and its coordinates agree, in the same fields
        let xi = transform(&alpha, &point([r(4), r(2), r(2)]));
        let read = point_coords(&xi);
        assert_eq!(read, moved);
        assert_eq!(read.iter().map(Real::degree).collect::<Vec<_>>(), degrees);
        // and f64 agrees
        let want = [1.0f64, 2.0, 3.0];
        let (c, s) = (23f64.to_radians().cos(), 23f64.to_radians().sin());
        let w = s / 14f64.sqrt();
        let f = [
            want[0] + 3.0 * c - 2.0 * w,
            want[1] + 10.0 * w,
            want[2] - c - 6.0 * w,
        ];
        for (x, y) in moved.iter().zip(f) {
            assert!((x.to_f64() - y).abs() < 1e-12, "{} vs {y}", x.to_f64());
        }
    });
}

#[test]
fn the_matrix_of_a_23_degree_rotation_holds_cos_and_sin_of_23_degrees() {
    wide(|| {
        let h = to_matrix(&rotation_23()).expect("the matrix");
        let c = Real::cos_pi(23, 180).expect("cos 23°");
        let s = Real::sin_pi(23, 180).expect("sin 23°");
        let u = [r(1), r(2), r(3)];
        let k = Real::sqrt_of(14) * Real::rational(1, 14); // 1/√14
        // R = c·I + s·[u]ₓ + (1 − c)·u uᵀ for the unit axis u/√14
        let cross = [
            [r(0), -u[2].clone(), u[1].clone()],
            [u[2].clone(), r(0), -u[0].clone()],
            [-u[1].clone(), u[0].clone(), r(0)],
        ];
        for i in 0..3 {
            for j in 0..3 {
                let delta = if i == j { c.clone() } else { r(0) };
                let want = delta
                    + &s * &k * &cross[i][j]
                    + (r(1) - &c) * &u[i] * &u[j] * Real::rational(1, 14);
                assert_eq!(h[i][j], want, "entry {i}, {j}");
                assert!(h[i][j].degree() <= 96, "{i}, {j}: {:?}", h[i][j]);
            }
            assert_eq!(h[i][3], r(0));
            assert_eq!(h[i][3].degree(), 1);
        }
        // the diagonal is rational plus a multiple of cos 23°: ℚ(cos(π/180)), degree 48
        assert_eq!(h[0][0].degree(), 48);
    });
}

#[test]
fn the_binary_prints_the_image_in_the_full_angle() {
    let args = [
        "transform",
        "--point",
        "4,2,2",
        "--rotate",
        "1,2,3:23deg",
        "--max-degree",
        "256",
    ];
    let (code, out, err) = exactdq_with_input(&args, "");
    assert_eq!((code, err.as_str()), (0, ""));
    assert!(out.contains("cos(23*pi/180)"), "{out}");
    assert!(!out.contains("pi/360"), "{out}");
    // about a third of the 8.5 KB it was in ℚ(cos(π/360), √7)
    assert!(out.len() < 4000, "{} bytes", out.len());

    // the language: transform of a vector and of a point, coords, matrix
    let program = "let p = transform(rotation((1, 2, 3), 23deg), (4, 2, 2))\n\
                   let xi = transform(rotation((1, 2, 3), 23deg), point((4, 2, 2)))\n\
                   let q = coords(xi)\n\
                   let m = matrix(rotation((1, 2, 3), 23deg))\n";
    let (code, out, err) = exactdq_with_input(&["run", "-", "--max-degree", "256"], program);
    assert_eq!((code, err.as_str()), (0, ""));
    assert!(!out.contains("pi/360"), "{out}");
    let lines: Vec<&str> = out.lines().collect();
    let value = |name: &str| {
        lines
            .iter()
            .find_map(|l| l.strip_prefix(&format!("{name} = ")))
            .unwrap_or_else(|| panic!("no {name} in {out}"))
    };
    assert_eq!(value("p"), value("q"));
    assert!(value("m").contains("cos(23*pi/180)"), "{out}");
}

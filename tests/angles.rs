//! Values printed in the user's angles (issue 14), through the real binary: the moved points
//! of rotations by 20°, π/7 and 23° in the forms a book writes, each exact string read back by
//! SymPy and proven equal to the closed form SymPy computes itself (Rodrigues' formula); the
//! same forms in LaTeX, in `--steps` and in JSON.

use crate::verify::exactdq_with_input;

fn exactdq(args: &[&str]) -> (i32, String, String) {
    exactdq_with_input(args, "")
}

/// `transform ARGS` in plain text: the moved point's line.
fn transform(args: &[&str]) -> String {
    let mut all = vec!["transform"];
    all.extend_from_slice(args);
    let (code, out, err) = exactdq(&all);
    assert_eq!((code, err.as_str()), (0, ""), "{args:?}\n{out}");
    out.trim_end().to_string()
}

/// The three coordinates of a printed point `(x, y, z)` (split at the top-level commas).
fn coordinates(point: &str) -> Vec<String> {
    let inner = point
        .strip_prefix('(')
        .and_then(|s| s.strip_suffix(')'))
        .unwrap_or_else(|| panic!("not a point: {point}"));
    let (mut depth, mut start, mut out) = (0i32, 0, Vec::new());
    for (i, c) in inner.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => {
                out.push(inner[start..i].trim().to_string());
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(inner[start..].trim().to_string());
    out
}

/// SymPy's own computation of the motions, in the script before the checks: `rot(axis,
/// degrees, p)` (Rodrigues' formula with u = axis/|axis|) and `move(p, *steps)`.
const SYMPY_MOTIONS: &str = r#"
import sympy
from sympy import sqrt, cos, sin, pi, Rational, Matrix
def rot(axis, deg, p):
    a = Matrix(axis)
    u = a / sqrt(a.dot(a))
    t = deg * pi / 180
    p = Matrix(p)
    return p * cos(t) + u.cross(p) * sin(t) + u * u.dot(p) * (1 - cos(t))
"#;

/// Whether SymPy proves each printed string equal to its expected SymPy expression; skipped
/// (with a note) when python3 has no SymPy. `cases` are (printed, Python expression).
fn sympy_proves(cases: &[(String, String)]) {
    let ok = std::process::Command::new("python3")
        .args(["-c", "import sympy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        println!("note: python3 with sympy is not installed; the SymPy proof is skipped");
        return;
    }
    let mut script = String::from(SYMPY_MOTIONS);
    script.push_str("bad = []\n");
    for (printed, expected) in cases {
        script.push_str(&format!(
            "d = sympy.simplify(sympy.expand(sympy.sympify({printed:?}) - ({expected})))\n\
             if d != 0: bad.append(({printed:?}, str(d)))\n"
        ));
    }
    script.push_str("print(bad)\n");
    let run = std::process::Command::new("python3")
        .args(["-c", &script])
        .output()
        .expect("python3");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert_eq!(String::from_utf8_lossy(&run.stdout).trim(), "[]");
}

#[test]
fn a_rotation_by_20_degrees_moves_a_point_to_cos_and_sin_of_20_degrees() {
    let out = transform(&["--point", "1,0,0", "--rotate", "0,0,1:20deg"]);
    assert_eq!(out, "(cos(pi/9), sin(pi/9), 0)");
    let out7 = transform(&["--point", "1,0,0", "--rotate", "0,0,1:pi/7"]);
    assert_eq!(out7, "(cos(pi/7), sin(pi/7), 0)");
    let mut cases: Vec<(String, String)> = coordinates(&out)
        .into_iter()
        .zip(["rot((0,0,1), 20, (1,0,0))[i]"; 3])
        .enumerate()
        .map(|(i, (s, e))| (s, e.replace("[i]", &format!("[{i}]"))))
        .collect();
    cases.extend(
        coordinates(&out7)
            .into_iter()
            .enumerate()
            .map(|(i, s)| (s, format!("rot((0,0,1), Rational(180, 7), (1,0,0))[{i}]"))),
    );
    sympy_proves(&cases);
}

#[test]
fn a_23_degree_motion_prints_in_cos_and_sin_of_23_degrees() {
    let out = transform(&[
        "--point",
        "-18/5,7/10,0",
        "--rotate",
        "0,0,1:23deg",
        "--translate",
        "2,0,0",
    ]);
    assert_eq!(
        out,
        "(2 - 18/5*cos(23*pi/180) - 7/10*sin(23*pi/180), \
         7/10*cos(23*pi/180) - 18/5*sin(23*pi/180), 0)"
    );
    let cases: Vec<(String, String)> = coordinates(&out)
        .into_iter()
        .enumerate()
        .map(|(i, s)| {
            (
                s,
                format!("(rot((0,0,1), 23, (Rational(-18,5), Rational(7,10), 0)) + Matrix([2,0,0]))[{i}]"),
            )
        })
        .collect();
    sympy_proves(&cases);
}

#[test]
fn a_rotation_about_an_axis_with_a_root_prints_the_root_as_a_coefficient() {
    let out = transform(&["--point", "4,2,2", "--rotate", "1,2,3:23deg"]);
    assert_eq!(
        out,
        "(1 + 3*cos(23*pi/180) - sqrt(14)/7*sin(23*pi/180), 2 + 5*sqrt(14)/7*sin(23*pi/180), \
         3 - cos(23*pi/180) - 3*sqrt(14)/7*sin(23*pi/180))"
    );
    let cases: Vec<(String, String)> = coordinates(&out)
        .into_iter()
        .enumerate()
        .map(|(i, s)| (s, format!("rot((1,2,3), 23, (4,2,2))[{i}]")))
        .collect();
    sympy_proves(&cases);
}

#[test]
fn two_rotations_by_whole_degrees_compose_at_the_default_limits() {
    let out = transform(&[
        "--point",
        "4,2,2",
        "--rotate",
        "1,2,3:23deg",
        "--rotate",
        "0,1,1:37deg",
    ]);
    let xyz = coordinates(&out);
    assert_eq!(xyz.len(), 3);
    assert!(
        xyz.iter()
            .all(|c| c.contains("cos(23*pi/180)*cos(37*pi/180)")),
        "{out}"
    );
    let cases: Vec<(String, String)> = xyz
        .into_iter()
        .enumerate()
        .map(|(i, s)| {
            (
                s,
                format!("rot((0,1,1), 37, rot((1,2,3), 23, (4,2,2)))[{i}]"),
            )
        })
        .collect();
    sympy_proves(&cases);
}

#[test]
fn latex_steps_and_json_use_the_same_forms() {
    let args = ["transform", "--point", "4,2,2", "--rotate", "1,2,3:23deg"];
    let (code, latex, _) = exactdq(&[&args[..], &["--format", "latex"]].concat());
    assert_eq!(code, 0);
    assert_eq!(
        latex.trim_end(),
        r"\left(1 + 3\cos\frac{23\pi}{180} - \frac{\sqrt{14}}{7}\sin\frac{23\pi}{180}, 2 + \frac{5\sqrt{14}}{7}\sin\frac{23\pi}{180}, 3 - \cos\frac{23\pi}{180} - \frac{3\sqrt{14}}{7}\sin\frac{23\pi}{180}\right)"
    );
    // the rotation is made of the half angle, and its step says so
    let (code, steps, _) = exactdq(&[&args[..], &["--steps"]].concat());
    assert_eq!(code, 0);
    assert!(
        steps.contains("= cos(23π/360) + √14/14 sin(23π/360)i + √14/7 sin(23π/360)j"),
        "{steps}"
    );
    assert!(
        !steps.contains("where"),
        "no generator needs a definition:\n{steps}"
    );
    let (code, tex_steps, _) = exactdq(&[&args[..], &["--steps", "--format", "latex"]].concat());
    assert_eq!(code, 0);
    assert!(tex_steps.contains(r"\cos\frac{23\pi}{360}"), "{tex_steps}");
    let (code, json, _) = exactdq(&[&args[..], &["--format", "json"]].concat());
    assert_eq!(code, 0);
    assert!(
        json.contains(r#""2 + 5*sqrt(14)/7*sin(23*pi/180)""#),
        "{json}"
    );
}

#[test]
fn a_claim_in_the_angles_holds() {
    let src = "let p = transform(rotation((0, 0, 1), 20deg), (1, 0, 0))\n\
               claim p = (cos(pi/9), sin(pi/9), 0)\n\
               claim cos(20deg)^2 = (1 + cos(40deg))/2\n";
    let (code, out, err) = exactdq_with_input(&["verify", "-"], src);
    assert_eq!(code, 0, "{out}{err}");
    // a failing claim shows its values in the angles too
    let bad =
        "let p = transform(rotation((0, 0, 1), 20deg), (1, 0, 0))\nclaim p = (cos(pi/9), 0, 0)\n";
    let (code, out, _) = exactdq_with_input(&["verify", "-"], bad);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("sin(pi/9)"), "{out}");
}

//! Consistent input, through the real binary: an angle in degrees reads the same in `eval`,
//! in plain statements, in book lines (LaTeX) and in `transform`'s `--rotate`, exactly; the
//! misplaced forms are errors with carets that say what to write; and under a ✗ the report
//! says which value is this part's *as written* and which exactdq *computed*.

use crate::validators::check::{fragments_of_report, katex_check};
use crate::verify::exactdq_with_input;

fn exactdq(args: &[&str]) -> (i32, String, String) {
    exactdq_with_input(args, "")
}

/// `eval -- EXPR` (the `--` lets an expression start with `-`): its one line of output.
fn eval(expr: &str) -> String {
    let (code, out, err) = exactdq(&["eval", "--", expr]);
    assert_eq!((code, err.as_str()), (0, ""), "{expr}");
    out.trim_end().to_string()
}

/// `eval -- EXPR` that fails: its standard error, after checking the exit status and that
/// nothing was printed.
fn eval_error(expr: &str) -> String {
    let (code, out, err) = exactdq(&["eval", "--", expr]);
    assert_eq!((code, out.as_str()), (2, ""), "{expr}: {err}");
    err
}

// ---------------------------------------------------------------- degrees in eval

#[test]
fn every_degree_form_is_the_exact_angle() {
    for (expr, value) in [
        ("30deg", "pi/6"),
        ("30°", "pi/6"),
        ("30*deg", "pi/6"),
        ("-30deg", "-pi/6"),
        ("-30°", "-pi/6"),
        ("22.5deg", "pi/8"),
        ("22.5°", "pi/8"),
        ("0.5deg", "pi/360"),
        ("(1/2)*deg", "pi/360"),
        ("2*30deg", "pi/3"),
        ("deg", "pi/180"),
        ("sin(30deg)", "1/2"),
        ("sin(30°)", "1/2"),
        ("sin(30*deg)", "1/2"),
        ("cos(-60deg)", "1/2"),
        ("cos(22.5°) - cos(pi/8)", "0"),
        ("30deg - pi/6", "0"),
        ("360deg", "2*pi"),
        // a rotation by 90° is the one by π/2, component for component
        (
            "rotation((0, 0, 1), 90deg) - rotation((0, 0, 1), pi/2)",
            "0",
        ),
    ] {
        assert_eq!(eval(expr), value, "{expr}");
    }
}

#[test]
fn degrees_read_the_same_in_plain_statements() {
    let src = "let a = 30°\nlet b = 22.5deg\nlet c = (1 + 2)*deg\n\
               claim a = 30deg = 30*deg = pi/6\nclaim sin(a) = 1/2\nclaim b = pi/8\n\
               claim cos(2*b) = sqrt(2)/2\nclaim c = 3°\nprint -30deg\n";
    let (code, out, err) = exactdq_with_input(&["run", "-"], src);
    assert_eq!((code, err.as_str()), (0, ""), "{out}");
    assert!(
        out.starts_with("a = pi/6\nb = pi/8\nc = pi/60\n-pi/6\n"),
        "{out}"
    );
    let (code, out, _) = exactdq_with_input(&["verify", "-"], src);
    assert_eq!(code, 0, "{out}");
    assert!(
        out.ends_with("7 claims: 7 hold, 0 fail, 0 not checked\n"),
        "{out}"
    );
}

/// `--steps` shows an angle as it was written, in text and in LaTeX that KaTeX accepts.
#[test]
fn a_definition_shows_its_degrees_as_written() {
    let src =
        "let a = 30deg\nlet b = -22.5°\nlet c = (1 + 2)*deg\nlet d = rotation((0, 0, 1), 90deg)\n";
    let (code, text, _) = exactdq_with_input(&["run", "-", "--steps"], src);
    assert_eq!(code, 0, "{text}");
    for line in [
        "a = 30° = π/6",
        "b = −22.5° = −π/8",
        "c = (1 + 2)° = π/60",
        "φ = 90° = π/2",
    ] {
        assert!(text.lines().any(|l| l == line), "{line}\n{text}");
    }
    let (code, latex, _) = exactdq_with_input(&["run", "-", "--steps", "--format", "latex"], src);
    assert_eq!(code, 0, "{latex}");
    assert!(
        latex.contains(r"a &= 30{}^{\circ} = \frac{\pi}{6} \\"),
        "{latex}"
    );
    assert!(
        latex.contains(r"b &= -22.5{}^{\circ} = -\frac{\pi}{8} \\"),
        "{latex}"
    );
    let book = "$$\\alpha = 30^\\circ$$\n$$\\beta = \\ang{22.5}$$\n";
    let (code, steps, _) =
        exactdq_with_input(&["verify", "-", "--steps", "--format", "latex"], book);
    assert_eq!(code, 0, "{steps}");
    assert!(
        steps.contains(r"\alpha &= 30{}^{\circ} = \frac{\pi}{6}"),
        "{steps}"
    );
    assert!(
        steps.contains(r"\beta &= 22.5{}^{\circ} = \frac{\pi}{8}"),
        "{steps}"
    );
    let mut fragments = fragments_of_report(&latex);
    fragments.extend(fragments_of_report(&steps));
    katex_check(&fragments);
}

// ---------------------------------------------------------------- degrees in book lines

#[test]
fn degrees_read_the_same_in_book_lines() {
    let src = "let a = 30deg\n\
               $\\sin 30^\\circ = \\frac12$, $\\sin 30^{\\circ} = \\frac12$, $\\sin 30° = \\frac12$.\n\
               $\\sin \\ang{30} = \\frac12$ and $\\cos 60\\degree = \\frac{1}{2}$.\n\
               $22.5^\\circ = \\ang{22.5} = 22.5° = \\frac{\\pi}{8}$\n\
               $-30^\\circ = \\ang{-30} = -\\frac{\\pi}{6}$\n\
               $\\ang{12;30;0} = 12.5^\\circ = \\frac{5\\pi}{72}$\n\
               $a = 30^\\circ = \\frac{\\pi}{6}$\n";
    let (code, out, err) = exactdq_with_input(&["verify", "-"], src);
    assert_eq!((code, err.as_str()), (0, ""), "{out}");
    assert!(!out.contains('✗') && !out.contains('!'), "{out}");
    assert!(
        out.ends_with("14 claims: 14 hold, 0 fail, 0 not checked\n"),
        "{out}"
    );
    // a wrong angle fails, and says by how much
    let (code, out, _) = exactdq_with_input(&["verify", "-"], "$\\sin 31^\\circ = \\frac12$\n");
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("✗ -:1  \\sin 31^\\circ ≠ \\frac12  [part 2 of 2]"),
        "{out}"
    );
}

#[test]
fn misplaced_degree_signs_in_book_lines_are_reported_in_place() {
    for (math, says) in [
        (
            "30°° = 1",
            "a second degree sign (at 1:6); write the degree sign once: `30^\\circ`",
        ),
        ("30^\\circ^2 = 1", "a superscript after a degree sign"),
        ("\\ang{} = 1", "an empty angle"),
        ("\\ang{1;2;3;4} = 1", "a fourth field in `\\ang`"),
    ] {
        let (code, out, _) = exactdq_with_input(&["verify", "-"], &format!("$${math}$$\n"));
        assert_eq!(code, 2, "{math}: {out}");
        let line = out.lines().next().unwrap_or_default();
        // only the part that cannot be read is lost: it is reported where it is
        assert!(line.starts_with("! -:1  "), "{math}: {out}");
        assert!(line.contains("[part 1 of 2]"), "{math}: {out}");
        assert!(line.contains(says), "{math}: {out}");
    }
    // `\circ` between two names is the composition (a product), not a misplaced degree sign
    let (code, out, _) = exactdq_with_input(&["verify", "-"], "$$f \\circ g = 1$$\n");
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("it uses f, g, which nobody bound"), "{out}");
}

// ---------------------------------------------------------------- degrees in transform

#[test]
fn degrees_read_the_same_in_transform() {
    let image = |angle: &str| {
        let rotate = format!("0,0,1:{angle}");
        let (code, out, err) = exactdq(&["transform", "--point", "1,0,0", "--rotate", &rotate]);
        assert_eq!((code, err.as_str()), (0, ""), "{angle}");
        out
    };
    let thirty = "(sqrt(3)/2, 1/2, 0)\n";
    for angle in ["pi/6", "30deg", "30°", "30*deg", "60deg/2", "0.5*60°"] {
        assert_eq!(image(angle), thirty, "{angle}");
    }
    for angle in ["-30deg", "-30°", "-pi/6", "330deg"] {
        assert_eq!(image(angle), "(sqrt(3)/2, -1/2, 0)\n", "{angle}");
    }
    let eighth = image("pi/8");
    assert_eq!(eighth, "(sqrt(2 + sqrt(2))/2, sqrt(2 - sqrt(2))/2, 0)\n");
    assert_eq!(image("22.5deg"), eighth);
    assert_eq!(image("22.5°"), eighth);
    // through a point, and in the generated program: the angle as written
    let (code, steps, _) = exactdq(&[
        "transform",
        "--point",
        "2,0,0",
        "--rotate",
        "0,0,1:90°@1,0,0",
        "--steps",
    ]);
    assert_eq!(code, 0, "{steps}");
    assert!(steps.lines().any(|l| l == "φ = 90° = π/2"), "{steps}");
    assert!(steps.ends_with("(1, 1, 0)\n"), "{steps}");
}

#[test]
fn a_misplaced_degree_unit_in_transform_points_at_its_argument() {
    let (code, out, err) = exactdq(&["transform", "--point", "1,0,0", "--rotate", "0,0,1:30 deg"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert_eq!(
        err,
        "syntax error: `deg` follows `30` with no operator: the plain syntax has no implicit multiplication\n \
         --> <command line>:1:19\n  |\n1 | --rotate 0,0,1:30 deg\n  |                   ^^^\n  \
         = expected an operator\n  = help: write 30deg with no space: a degree unit stands directly after its number\n"
    );
    for (angle, says) in [
        ("30°°", "syntax error: `30°°` has two degree units"),
        ("deg30", "unknown name: `deg30` is not bound"),
        ("1/2deg", "type error: cannot divide a number by an angle"),
    ] {
        let rotate = format!("0,0,1:{angle}");
        let (code, out, err) = exactdq(&["transform", "--point", "1,0,0", "--rotate", &rotate]);
        assert_eq!((code, out.as_str()), (2, ""), "{angle}");
        assert!(err.starts_with(says), "{angle}: {err}");
        // shown in the argument as typed
        assert!(
            err.contains(&format!("1 | --rotate {rotate}\n")),
            "{angle}: {err}"
        );
    }
}

// ---------------------------------------------------------------- misplaced degrees

/// Each misplaced form is an input error with a caret under it and what to write, pinned
/// whole; `2pi` keeps its own advice (there is no implicit multiplication).
#[test]
fn misplaced_degree_units_say_what_to_write() {
    assert_eq!(
        eval_error("30°°"),
        "syntax error: `30°°` has two degree units\n --> <expression>:1:3\n  |\n1 | 30°°\n  |   ^^\n  \
         = expected one degree unit\n  = help: write 30°\n"
    );
    assert_eq!(
        eval_error("deg30"),
        "unknown name: `deg30` is not bound\n --> <expression>:1:1\n  |\n1 | deg30\n  | ^^^^^\n  \
         = expected a name bound by `let` or a definition, a constant (i, j, k, e, pi, deg) or a number\n  \
         = help: for 30 degrees write 30deg (or 30°): the unit follows its number\n"
    );
    assert_eq!(
        eval_error("2pi"),
        "syntax error: `pi` follows `2` with no operator: the plain syntax has no implicit multiplication\n \
         --> <expression>:1:2\n  |\n1 | 2pi\n  |  ^^\n  = expected an operator\n  = help: write 2*pi\n"
    );
    assert_eq!(
        eval_error("sin(x°)"),
        "syntax error: a degree sign `°` stands directly after a number, as in 30°\n \
         --> <expression>:1:6\n  |\n1 | sin(x°)\n  |      ^\n  = expected an expression or an operator\n  \
         = help: for an angle in degrees that is not a number, multiply by the degree `deg`: x*deg, (a + b)*deg\n"
    );
    assert_eq!(
        eval_error("1/2deg"),
        "type error: cannot divide a number by an angle\n --> <expression>:1:3\n  |\n1 | 1/2deg\n  |   ^^^^\n  \
         = help: the degree unit belongs to `2deg` alone, so this divides by that angle; for a fraction of a degree write a decimal, 0.5deg, or (1/2)*deg\n"
    );
    for (expr, help) in [
        ("30 deg", "= help: write 30deg with no space"),
        ("30 °", "= help: write 30° without the space"),
        ("(1 + 2)deg", "= help: write (1 + 2)*deg"),
        ("30degrees", "= help: write 30deg for 30 degrees"),
        ("30deg°", "= help: write 30deg"),
        (
            "30^\\circ",
            "= help: in plain syntax the degree unit follows its number: 30deg or 30°",
        ),
    ] {
        let err = eval_error(expr);
        assert!(err.starts_with("syntax error: "), "{expr}: {err}");
        assert!(err.contains(help), "{expr}: {err}");
        assert!(err.contains('^'), "{expr}: {err}");
    }
    // `deg` is a constant, as `pi` is
    let (code, _, err) = exactdq_with_input(&["run", "-"], "let deg = 1\n");
    assert_eq!(code, 2);
    assert!(
        err.starts_with("syntax error: `deg` is the degree, the angle π/180, not a name to bind"),
        "{err}"
    );
}

// ---------------------------------------------------------------- the ✗ wording

/// Under a ✗, each differing component says this part's value *as written* and the value
/// exactdq *computed* for the part it is checked against, never "expected", whichever side is
/// a plain expression; the LaTeX report says the same in its comments.
#[test]
fn a_failing_claim_says_which_value_is_which() {
    let src = "let a = pi/6\nclaim sin(a) = 1/3\nclaim 1/3 = sin(a)\nclaim (1, 2, 3) = (1, 2, 4)\n\
               claim 30deg = pi/6 = 31°\n";
    let (code, out, err) = exactdq_with_input(&["verify", "-"], src);
    assert_eq!((code, err.as_str()), (1, ""));
    assert_eq!(
        out,
        "✗ -:2  sin(a) ≠ 1/3  [part 2 of 2]\n    value: as written 1/3 (this part), computed 1/2 (sin(a))\n\
         ✗ -:3  1/3 ≠ sin(a)  [part 2 of 2]\n    value: as written 1/2 (this part), computed 1/3 (1/3)\n\
         ✗ -:4  (1, 2, 3) ≠ (1, 2, 4)  [part 2 of 2]\n    z: as written 4 (this part), computed 3 ((1, 2, 3))\n\
         ✓ -:5  30deg = pi/6  [part 2 of 3]\n\
         ✗ -:5  30deg ≠ 31°  [part 3 of 3]\n    angle/π: as written 31/180 (this part), computed 1/6 (30deg)\n\
         5 claims: 1 holds, 4 fail, 0 not checked\n"
    );
    let (code, latex, _) = exactdq_with_input(&["verify", "-", "--format", "latex"], src);
    assert_eq!(code, 1);
    assert!(
        latex.contains("%     value: as written 1/3 (this part), computed 1/2 (sin(a))\n"),
        "{latex}"
    );
    for report in [&out, &latex] {
        assert!(!report.contains("expected"), "{report}");
    }
    // a book's part against a value exactdq computed (the accent's conjugate)
    let book = "let q = 1 + 2*i + 3*e\n$$\\bar{q} = 1 + 2i + 3\\varepsilon$$\n";
    let (code, out, _) = exactdq_with_input(&["verify", "-"], book);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("    i: as written 2 (this part), computed -2 (\\bar{q})\n"),
        "{out}"
    );
}

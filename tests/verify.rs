//! `exactdq verify` on the paper's Example 1, through the real binary: every line verifies
//! with `\hat` bound to the conjugate the paper used, the mislabel shows with the dual-number
//! conjugate, and a changed coefficient is found.

use std::io::Write as _;
use std::process::{Command, Stdio};

const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper-example-1.tex");

/// Runs the binary with `args`, `stdin` on standard input.
pub(crate) fn exactdq_with_input(args: &[&str], stdin: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_exactdq"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run the exactdq binary");
    if let Some(mut input) = child.stdin.take() {
        input.write_all(stdin.as_bytes()).expect("write stdin");
    }
    let out = child.wait_with_output().expect("wait for exactdq");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn example() -> String {
    std::fs::read_to_string(EXAMPLE).expect("read the example")
}

/// The verdict lines (✓, ✗, ?) of a text report, each with its line number and part.
fn verdicts(stdout: &str) -> Vec<(char, usize, String)> {
    stdout
        .lines()
        .filter_map(|l| {
            let mark = l.chars().next()?;
            if !"✓✗?".contains(mark) {
                return None;
            }
            let (at, tail) = l.split_once("  ")?;
            let line = at.rsplit(':').next()?.parse().ok()?;
            let part = tail.split("[part ").nth(1)?.split(']').next()?.to_string();
            Some((mark, line, format!("part {part}")))
        })
        .collect()
}

fn line_of(source: &str, needle: &str) -> usize {
    source
        .lines()
        .position(|l| l.contains(needle))
        .map(|i| i + 1)
        .unwrap_or_else(|| panic!("`{needle}` not in the example"))
}

#[test]
fn every_line_of_the_paper_verifies() {
    let (code, stdout, stderr) = exactdq_with_input(&["verify", EXAMPLE], "");
    assert_eq!((code, stderr.as_str()), (0, ""), "{stdout}");
    let v = verdicts(&stdout);
    let src = example();
    // every claim holds, except the ξ̃ components nobody bound
    for (mark, line, part) in &v {
        assert!(
            *mark == '✓'
                || (*mark == '?'
                    && src
                        .lines()
                        .nth(line - 1)
                        .unwrap()
                        .contains(r"\tilde{\Xi}_1")),
            "{mark} {line} {part}\n{stdout}"
        );
    }
    // the lines the issue names: α_r, ᾱ_r, α_t, α̂_t, α, α̃, ξ̃ and X̃ each have a checked claim
    for needle in [
        r"$$\alpha_r =",
        r"$$\bar{\alpha}_r",
        r"$$\alpha_t =",
        r"$$\hat{\alpha}_t",
        r"\alpha &= \alpha_t",
        r"$$\tilde{\alpha} =",
        r"\tilde{\xi} &=",
        r"$\tilde{X} = [",
    ] {
        let line = line_of(&src, needle);
        assert!(
            v.iter()
                .any(|(m, l, _)| *m == '✓' && *l >= line && *l < line + 2),
            "no ✓ for {needle} (line {line})\n{stdout}"
        );
    }
    let not_checked: Vec<_> = v.iter().filter(|(m, ..)| *m == '?').collect();
    assert_eq!(not_checked.len(), 1, "{stdout}");
    assert!(
        stdout.contains(r"\tilde{\Xi}_1"),
        "the unbound names are listed\n{stdout}"
    );
    assert!(
        stdout.lines().last().unwrap().contains("0 fail"),
        "{stdout}"
    );
}

#[test]
fn the_dual_number_conjugate_finds_the_papers_mislabel() {
    let src = example().replace(r"accent \hat = conj3", r"accent \hat = conj2");
    let (code, stdout, stderr) = exactdq_with_input(&["verify", "-"], &src);
    assert_eq!((code, stderr.as_str()), (1, ""), "{stdout}");
    let failed: Vec<(usize, String)> = verdicts(&stdout)
        .into_iter()
        .filter(|(m, ..)| *m == '✗')
        .map(|(_, l, p)| (l, p))
        .collect();
    let hat = line_of(&src, r"$$\hat{\alpha}_t");
    let tilde = line_of(&src, r"$$\tilde{\alpha} =");
    assert_eq!(
        failed,
        [
            (hat, "part 2 of 3".to_string()),
            (hat, "part 3 of 3".to_string()),
            (tilde, "part 2 of 3".to_string())
        ],
        "{stdout}"
    );
    // the α̂_t line: the dual-number conjugate 1 + 3/2 εi + εj + 1/2 εk against the paper's value
    assert!(stdout.contains("    εi: as written -3/2 (this part), computed 3/2 (\\hat{\\alpha}_t)\n    εj: as written -1 (this part), computed 1 (\\hat{\\alpha}_t)\n    εk: as written -1/2 (this part), computed 1/2 (\\hat{\\alpha}_t)\n"), "{stdout}");
    // the α̃ chain's middle: only the dual part differs
    let block = stdout.split(&format!("-:{tilde}  ")).nth(1).unwrap();
    let comps: Vec<&str> = block
        .lines()
        .skip(1)
        .take_while(|l| l.starts_with("    "))
        .map(|l| l.trim().split(':').next().unwrap())
        .collect();
    assert_eq!(comps, ["ε", "εi", "εj", "εk"], "{stdout}");
}

#[test]
fn a_changed_coefficient_is_found() {
    // α's ε coefficient 3/4 becomes 5/4 in the paper's α line
    let src = example();
    let line = line_of(&src, r"\alpha &= \alpha_t");
    let changed: String = src
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                l.replacen(r"\frac{3}{4}\varepsilon", r"\frac{5}{4}\varepsilon", 1)
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_ne!(changed, src);
    let (code, stdout, _) = exactdq_with_input(&["verify", "-"], &changed);
    assert_eq!(code, 1, "{stdout}");
    let failed: Vec<_> = verdicts(&stdout)
        .into_iter()
        .filter(|(m, ..)| *m == '✗')
        .collect();
    assert_eq!(failed.len(), 1, "{stdout}");
    assert!(
        stdout.contains("    ε: as written 5/4 (this part), computed 3/4 (\\alpha)\n"),
        "{stdout}"
    );
}

#[test]
fn the_json_report_lists_every_claim() {
    let (code, stdout, _) = exactdq_with_input(&["verify", EXAMPLE, "--format", "json"], "");
    assert_eq!(code, 0);
    assert!(stdout.starts_with("{\n  \"values\": ["), "{stdout}");
    assert!(stdout.contains("\"verdict\": \"holds\""));
    assert!(stdout.contains("\"verdict\": \"not checked\""));
    assert!(!stdout.contains("\"verdict\": \"fails\""));
}

/// The README's copy of the main job's output is the real output: every line it shows (apart
/// from the `…` that stands for the lines it leaves out) is a line the command prints, in order.
#[test]
fn the_readme_shows_the_real_output() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let after = readme
        .split("it is — and then one verdict per claim:\n\n```text\n")
        .nth(1)
        .expect("the README shows the main job's output");
    let shown = after.split("```").next().unwrap();
    let (code, stdout, _) =
        exactdq_with_input(&["verify", "examples/paper-example-1.tex", "--steps"], "");
    assert_eq!(code, 0);
    if let Err(e) = crate::readme::shown_with_cuts(shown, &stdout) {
        panic!("{e}\n---\n{stdout}");
    }
}

/// The README's report of the paper's mislabel is the real one: the ✗ lines of the output,
/// each with every component that differs (as written, computed), and the summary line; the ✓
/// and ? lines it leaves out are marked with `…` lines, as every cut in the README is.
#[test]
fn the_readme_shows_the_real_mislabel_report() {
    let readme = crate::readme::readme();
    let command = "sed 's/accent \\\\hat = conj3/accent \\\\hat = conj2/' examples/paper-example-1.tex | cargo run --release -- verify -";
    let after = readme
        .split(&format!("{command}\n```\n```text\n"))
        .nth(1)
        .expect("the README shows the mislabel's report");
    let shown = after.split("```").next().unwrap_or_default();
    let src = example().replace(r"accent \hat = conj3", r"accent \hat = conj2");
    let (code, stdout, _) = exactdq_with_input(&["verify", "-"], &src);
    assert_eq!(code, 1, "{stdout}");
    if let Err(e) = crate::readme::shown_with_cuts(shown, &stdout) {
        panic!("{e}\n---\n{stdout}");
    }
    let failing = stdout.lines().filter(|l| l.starts_with('✗')).count();
    let shown_failing = shown.lines().filter(|l| l.starts_with('✗')).count();
    assert_eq!((failing, shown_failing), (3, 3), "{stdout}");
    assert!(shown.contains(": as written "), "{stdout}");
}

/// A whole page pastes: the preamble, a line of the paper's introduction that is not a claim
/// (a set), and Example 1 through Remark 4. The set is listed as not a claim, every other claim
/// is checked (Remark 1's v = (0, 0, 0) and Remark 2's φ = 0 are about other motions, so they
/// fail against this preamble's v and φ), and the exit status is 1 (claims fail).
#[test]
fn a_whole_page_is_checked_around_what_cannot_be_read() {
    let preamble: String = example()
        .lines()
        .take_while(|l| !l.starts_with("EXAMPLE 1."))
        .map(|l| format!("{l}\n"))
        .collect();
    let page = include_str!("fixtures/paper-example-1-page.md");
    let intro = "are dual numbers (over \\mathbb{R}).\n\n$$\\mathbb{D} = \\{\\mathbf{x} = x + X\\varepsilon; x, X \\in \\mathbb{R}, \\varepsilon^2 = 0\\}$$\n\n";
    let (code, stdout, stderr) =
        exactdq_with_input(&["verify", "-"], &format!("{preamble}{intro}{page}"));
    assert_eq!((code, stderr.as_str()), (1, ""), "{stdout}");
    let marks: Vec<char> = stdout
        .lines()
        .filter_map(|l| l.chars().next())
        .filter(|c| "✓✗?!".contains(*c))
        .collect();
    assert_eq!(marks.iter().filter(|c| **c == '!').count(), 0, "{stdout}");
    assert_eq!(marks.iter().filter(|c| **c == '✗').count(), 2, "{stdout}");
    assert!(
        marks.iter().filter(|c| **c == '✓').count() >= 17,
        "{stdout}"
    );
    assert!(
        stdout.contains("line 29: not a claim (`\\mathbb{D}` is not an equality)"),
        "{stdout}"
    );
    assert!(
        stdout.contains("\\varphi ≠ 0")
            && stdout.contains("value: as written 0 (this part), computed pi/3 (\\varphi)"),
        "{stdout}"
    );
    assert!(
        stdout
            .lines()
            .last()
            .unwrap()
            .ends_with("2 fail, 1 not checked"),
        "{stdout}"
    );
}

/// Two equations in one row of an `align` environment used as a delimiter, and a book line past
/// the field limits: the row defines both names, the limit is reported in place, and every
/// other claim is still checked.
#[test]
fn align_rows_and_limits_in_book_lines() {
    let src = "\\begin{align}\na &= 1 & b &= 2\n\\end{align}\n$a = 1$, $b = 2$\n\n$1 + 1 = 3$\n\n$\\cos\\frac{\\pi}{1009} = 1$\n\n$2 = 2$\n";
    let (code, out, err) = exactdq_with_input(&["verify", "-"], src);
    assert_eq!((code, err.as_str()), (2, ""), "{out}");
    let marks: String = out
        .lines()
        .filter_map(|l| l.chars().next())
        .filter(|c| "✓✗?!".contains(*c))
        .collect();
    assert_eq!(marks, "✓✓✗!✓", "{out}");
    assert!(
        out.contains(
            "! -:8  \\cos\\frac{\\pi}{1009}  [part 1 of 2]  not checked: limit exceeded: "
        ),
        "{out}"
    );
}

/// The library's `verify`, `run` and `eval` are what the binary prints: the report of the
/// paper's file, written as text, LaTeX and JSON, is the binary's output byte for byte, and its
/// outcome is the exit status.
#[test]
fn the_library_api_prints_what_the_binary_prints() {
    use exactdq::language::{Document, Format, Options, Outcome, Verdict, verify};
    let doc = Document::new(EXAMPLE, example());
    let options = Options {
        trace: true,
        check_f64: true,
        ..Options::default()
    };
    let report = verify(&doc, &options).expect("the paper's file reads and evaluates");
    assert!(report.passed());
    assert_eq!(report.outcome(), Outcome::Passed);
    assert_eq!(report.claims().len(), 18);
    let unchecked = report
        .claims()
        .iter()
        .filter(|c| matches!(c.verdict, Verdict::NotChecked(_)))
        .count();
    assert_eq!(unchecked, 1);
    assert!(report.steps().is_some_and(|d| !d.is_empty()));
    let check = report.f64_check().expect("the f64 check");
    assert!(check.failure.is_none() && check.max() < 1e-14);
    for (format, flag) in [
        (Format::Text, "text"),
        (Format::Latex, "latex"),
        (Format::Json, "json"),
    ] {
        let args = [
            "verify",
            EXAMPLE,
            "--steps",
            "--check-f64",
            "--format",
            flag,
        ];
        let (code, stdout, stderr) = exactdq_with_input(&args, "");
        assert_eq!((code, stderr.as_str()), (0, ""), "{flag}");
        assert_eq!(report.write(format), stdout, "{flag}");
    }
    // the mislabel: a failed claim, exit status 1
    let mislabel = Document::new(
        "-",
        example().replace("accent \\hat = conj3", "accent \\hat = conj2"),
    );
    let report = verify(&mislabel, &Options::default()).unwrap();
    assert_eq!(report.outcome(), Outcome::Failed);
    assert!(!report.passed());
    let (code, stdout, _) = exactdq_with_input(&["verify", "-"], &mislabel.source);
    assert_eq!((code, report.to_text()), (1, stdout));
}

/// The field limits of [`Options`](exactdq::language::Options) hold for the call only: the
/// process-wide limits are the same before and after, whatever the call's were.
#[test]
fn the_field_limits_are_scoped_to_the_call() {
    use exactdq::language::{Document, Options, eval, run};
    let before = exactdq::Limits::current();
    // nine square roots, ℚ(√2, √3, …, √23) of degree 512: past the default limit, 256
    let sum = "sqrt(2) + sqrt(3) + sqrt(5) + sqrt(7) + sqrt(11) + sqrt(13) + sqrt(17) + sqrt(19)";
    let x = format!("{sum} + sqrt(23)");
    let e = eval(&x, &Options::default()).unwrap_err();
    assert!(e.message.contains("needs degree 512"), "{}", e.message);
    assert!(
        e.message.contains("Limits::max_degree = 256"),
        "{}",
        e.message
    );
    let raised = Options {
        limits: exactdq::Limits {
            max_degree: 512,
            ..exactdq::Limits::default()
        },
        ..Options::default()
    };
    let doc = Document::new(
        "r.txt",
        format!("let x = {x}\nclaim x - sqrt(23) = {sum}\n"),
    );
    let report = run(&doc, &raised).expect("degree 512 is allowed");
    assert!(report.passed());
    assert_eq!(exactdq::Limits::current(), before);
    // a tighter limit, too, for this call only
    let tight = Options {
        limits: exactdq::Limits {
            max_degree: 2,
            ..exactdq::Limits::default()
        },
        ..Options::default()
    };
    let e = eval("sqrt(2) + sqrt(3)", &tight).unwrap_err();
    assert!(
        e.message.contains("Limits::max_degree = 2"),
        "{}",
        e.message
    );
    assert_eq!(exactdq::Limits::current(), before);
    assert!(eval("sqrt(2) + sqrt(3)", &Options::default()).is_ok());
}

/// The language's limits and the time limit are the caller's, too.
#[test]
fn the_language_limits_are_the_callers() {
    use exactdq::language::{Document, LanguageLimits, Options, eval, verify};
    let small = Options {
        language_limits: LanguageLimits {
            max_depth: 3,
            ..LanguageLimits::default()
        },
        ..Options::default()
    };
    let e = eval("((((1))))", &small).unwrap_err();
    assert!(e.message.contains("max_depth = 3"), "{}", e.message);
    let e = verify(&Document::new("d", "claim ((((1)))) = 1\n"), &small).unwrap_err();
    assert!(e.render("d", "claim ((((1)))) = 1\n").contains(" --> d:1:"));
    assert!(eval("((((1))))", &Options::default()).is_ok());
}

#[test]
fn an_error_from_the_library_api_owns_its_text_and_shows_its_caret() {
    use exactdq::language::{Document, Options, eval, run};
    // an evaluation error (not a reading one): the name is unbound on line 2
    let doc = Document::new(
        "motion.dq",
        "let q = rotation((0, 0, 1), pi/2)\nprint q * r\n",
    );
    let e = run(&doc, &Options::default()).expect_err("r is not bound");
    assert_eq!(e.text(), Some(doc.source.as_str()));
    assert_eq!(e.document(), Some("motion.dq"));
    let shown = e.to_string();
    assert!(shown.contains("--> motion.dq:2:11"), "{shown}");
    assert!(shown.contains("print q * r"), "{shown}");
    assert_eq!(shown, e.render("motion.dq", &doc.source));
    // a reading error of one expression names `<expression>`
    let e = eval("1 +", &Options::default()).expect_err("incomplete");
    assert_eq!(e.document(), Some("<expression>"));
    assert!(e.to_string().contains("--> <expression>:1:"), "{e}");
}

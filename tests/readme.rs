//! The README's command examples are the real thing: every `$ exactdq …` line in its code
//! blocks is run (through the real binary) and must print exactly the lines that follow it — a
//! line that is `…` alone marks where the README cuts the output, and stands for one line or
//! more — and the JSON example is what `run --format json` prints for the file shown above it.

use crate::verify::exactdq_with_input;

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("read README.md")
}

/// Splits a shell line into words, honouring double quotes.
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ' ' if !quoted => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// The line that marks a cut in an output block.
const CUT: &str = "…";

/// Whether `got` is `want`, each [`CUT`] line of `want` standing for one or more lines of `got`.
fn fits(got: &[&str], want: &[&str]) -> bool {
    match want.iter().position(|l| *l == CUT) {
        None => got == want,
        Some(cut) => {
            let (head, tail) = (&want[..cut], &want[cut + 1..]);
            got.starts_with(head) && (cut + 1..=got.len()).any(|from| fits(&got[from..], tail))
        }
    }
}

#[test]
fn a_cut_stands_for_one_line_or_more() {
    let got = ["a", "b", "c", "d"];
    assert!(fits(&got, &["a", "b", "c", "d"]));
    assert!(fits(&got, &["a", CUT]));
    assert!(fits(&got, &["a", CUT, "d"]));
    assert!(fits(&got, &[CUT, "c", "d"]));
    assert!(fits(&got, &["a", CUT, "c", CUT]));
    assert!(
        !fits(&got, &["a", "b", "c", "d", CUT]),
        "a cut is at least one line"
    );
    assert!(!fits(&got, &["a", CUT, "b", "c", "d"]));
    assert!(!fits(&got, &["a", CUT, "x"]));
    assert!(!fits(&got, &["a", "b"]), "no cut, no shortening");
}

#[test]
fn every_shell_example_prints_what_the_readme_shows() {
    let text = readme();
    let mut checked = 0;
    for block in text.split("```").skip(1).step_by(2) {
        let lines: Vec<&str> = block.lines().skip(1).collect();
        let mut i = 0;
        while i < lines.len() {
            let Some(cmd) = lines[i].strip_prefix("$ exactdq ") else {
                i += 1;
                continue;
            };
            let expected: Vec<&str> = lines[i + 1..]
                .iter()
                .take_while(|l| !l.starts_with("$ "))
                .copied()
                .collect();
            let args = words(cmd);
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let (_, stdout, stderr) = exactdq_with_input(&args, "");
            let got = format!("{stdout}{stderr}");
            let want = expected.join("\n");
            let got_lines: Vec<&str> = got.trim_end().lines().collect();
            let want_lines: Vec<&str> = want.trim_end().lines().collect();
            if !fits(&got_lines, &want_lines) {
                // the whole of both, to see where they part
                assert_eq!(got.trim_end(), want.trim_end(), "`exactdq {cmd}`");
            }
            checked += 1;
            i += 1 + expected.len();
        }
    }
    assert!(checked >= 5, "only {checked} examples found");
}

#[test]
fn the_json_example_is_what_run_prints() {
    let text = readme();
    let after = text
        .split("machine contract. For the file\n\n```text\n")
        .nth(1)
        .expect("the JSON example");
    let program = after.split("```").next().unwrap();
    let json = after
        .split("```json\n")
        .nth(1)
        .unwrap()
        .split("```")
        .next()
        .unwrap();
    let (code, stdout, stderr) = exactdq_with_input(&["run", "-", "--format", "json"], program);
    assert_eq!((code, stderr.as_str()), (0, ""));
    assert_eq!(stdout, json);
}

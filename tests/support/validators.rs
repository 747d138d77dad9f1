//! Real validators for the LaTeX that exactdq writes: KaTeX in strict mode for math fragments,
//! pdflatex for standalone documents, pdftotext to read a compiled document back.
//!
//! `scripts/test` installs all three (KaTeX from npm into `scripts/katex/node_modules`, Debian's
//! texlive and poppler-utils). A validator that is missing fails the test with a message that says
//! to run `scripts/test`: nothing is skipped silently.

#![allow(dead_code)] // each test binary module uses its own subset

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};

/// The hint every "validator missing" failure ends with.
const RUN_SCRIPTS_TEST: &str =
    "run scripts/test (the README's test command), which installs the validators when missing";

/// The project root (where `Cargo.toml` and `scripts/` are).
pub fn project_root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

// ---------------------------------------------------------------- KaTeX

/// Parses every fragment with KaTeX (`strict: "error"`, `throwOnError: true`), all in one `node`
/// process, and panics with every rejected fragment, the mode and KaTeX's message.
///
/// A fragment with an environment that KaTeX allows only in display mode (`align*`, `gather`, …)
/// is checked in display mode; every other fragment in inline *and* display mode.
pub fn katex_check(fragments: &[String]) {
    let named: Vec<(String, String)> = fragments
        .iter()
        .enumerate()
        .map(|(i, tex)| (format!("#{i}"), tex.clone()))
        .collect();
    katex_check_named(&named);
}

/// [`katex_check`] with a name per fragment (shown in the failure report).
pub fn katex_check_named(fragments: &[(String, String)]) {
    assert!(
        !fragments.is_empty(),
        "katex_check: no fragments to check (a vacuous check would pass anything)"
    );
    let mut input = String::from("[");
    for (i, (name, tex)) in fragments.iter().enumerate() {
        if i > 0 {
            input.push(',');
        }
        let _ = write!(
            input,
            "{{\"name\":{},\"tex\":{},\"mode\":\"auto\"}}",
            json_string(name),
            json_string(tex)
        );
    }
    input.push(']');
    let (code, stdout, stderr) = katex_run(&input);
    match code {
        Some(0) => {}
        Some(1) => panic!("KaTeX (strict mode) rejects fragments:\n{stdout}{stderr}"),
        Some(3) => panic!("KaTeX is not installed: {} ({stderr})", RUN_SCRIPTS_TEST),
        other => panic!("the KaTeX checker failed (exit {other:?}):\n{stdout}{stderr}"),
    }
}

/// Runs `scripts/katex/check.js` with `input` on standard input: (exit code, stdout, stderr).
fn katex_run(input: &str) -> (Option<i32>, String, String) {
    let script = project_root().join("scripts/katex/check.js");
    let katex = project_root().join("scripts/katex/node_modules/katex/package.json");
    if !katex.is_file() {
        panic!(
            "KaTeX is not installed ({} is missing): {RUN_SCRIPTS_TEST}",
            katex.display()
        );
    }
    let mut child = match Command::new("node")
        .arg(&script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
    {
        Ok(child) => child,
        Err(e) => panic!("cannot run node ({e}): {RUN_SCRIPTS_TEST}"),
    };
    // Write from a thread so that a large report on stdout cannot deadlock against our write.
    let mut stdin = child.stdin.take().expect("piped stdin");
    let input = input.to_owned();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let out = child.wait_with_output().expect("wait for node");
    writer
        .join()
        .expect("the writer thread")
        .expect("write the fragments to node");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `s` as a JSON string literal.
pub fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Every string value of `json` whose key is `latex` (or ends in `_latex`), unescaped: the LaTeX
/// fragments inside a JSON output. Panics on a malformed string.
pub fn json_latex_fields(json: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = json;
    while let Some(start) = rest.find('"') {
        let (key, after) = json_string_at(&rest[start..]);
        let after = after.trim_start();
        match after.strip_prefix(':') {
            Some(value) if key == "latex" || key.ends_with("_latex") => {
                let value = value.trim_start();
                if value.starts_with('"') {
                    let (latex, tail) = json_string_at(value);
                    out.push(latex);
                    rest = tail;
                } else {
                    rest = value; // null
                }
            }
            Some(value) => rest = value,
            None => rest = after,
        }
    }
    out
}

/// The JSON string literal at the start of `s` (which starts with `"`), unescaped, and the rest.
fn json_string_at(s: &str) -> (String, &str) {
    let mut value = String::new();
    let mut chars = s.char_indices().skip(1);
    while let Some((i, c)) = chars.next() {
        match c {
            '"' => return (value, &s[i + 1..]),
            '\\' => match chars.next().map(|(_, e)| e) {
                Some('n') => value.push('\n'),
                Some('t') => value.push('\t'),
                Some('r') => value.push('\r'),
                Some('b') => value.push('\u{8}'),
                Some('f') => value.push('\u{c}'),
                Some('u') => {
                    let hex: String = (0..4)
                        .filter_map(|_| chars.next().map(|(_, h)| h))
                        .collect();
                    let code = u32::from_str_radix(&hex, 16).expect("a \\u escape");
                    value.push(char::from_u32(code).unwrap_or('\u{fffd}'));
                }
                Some(e) => value.push(e),
                None => break,
            },
            c => value.push(c),
        }
    }
    panic!("an unterminated JSON string: {s:.80}")
}

// ---------------------------------------------------------------- LaTeX fragments of a text

/// The math fragments of a LaTeX report text such as `paper::example_1_report()?.to_latex(…)` or a golden
/// `*.latex*` file: every `\begin{align*}` … `\end{align*}` block (or another display
/// environment) as one fragment, the `$…$` pieces of a line of text with inline math (the
/// `where $c = …$` line after a block), every other non-blank line as one fragment with its
/// trailing `%` comment removed; lines that are only a comment are skipped. A standalone document
/// (`\documentclass`) is not a fragment text: this panics on one.
pub fn fragments_of_report(text: &str) -> Vec<String> {
    assert!(
        !text.contains("\\documentclass"),
        "fragments_of_report: this is a standalone document; compile it with pdflatex_compile"
    );
    let mut fragments = Vec::new();
    let mut block: Option<(String, String)> = None; // (end marker, text so far)
    for line in text.lines() {
        let code = strip_comment(line);
        if let Some((end, mut body)) = block.take() {
            body.push('\n');
            body.push_str(code);
            if code.contains(&end) {
                fragments.push(body.trim().to_owned());
            } else {
                block = Some((end, body));
            }
            continue;
        }
        let trimmed = code.trim();
        if trimmed.is_empty() {
            continue;
        }
        if let Some(env) = display_environment(trimmed) {
            let end = format!("\\end{{{env}}}");
            if trimmed.contains(&end) {
                fragments.push(trimmed.to_owned());
            } else {
                block = Some((end, trimmed.to_owned()));
            }
            continue;
        }
        if let Some(math) = inline_math(trimmed) {
            fragments.extend(math);
            continue;
        }
        fragments.push(trimmed.to_owned());
    }
    if let Some((end, _)) = block {
        panic!("fragments_of_report: a block is not closed by {end}");
    }
    fragments
}

/// For a line of text with inline math (`where $c = \cos\frac{2\pi}{7}$, $…$.`), the pieces
/// between unescaped `$` pairs; `None` for a line without `$`. Panics on an unpaired `$`.
fn inline_math(line: &str) -> Option<Vec<String>> {
    let mut pieces = Vec::new();
    let mut current: Option<String> = None;
    let mut escaped = false;
    for c in line.chars() {
        match c {
            '$' if !escaped => match current.take() {
                Some(math) => pieces.push(math),
                None => current = Some(String::new()),
            },
            c => {
                escaped = c == '\\' && !escaped;
                if let Some(math) = current.as_mut() {
                    math.push(c);
                }
            }
        }
    }
    assert!(current.is_none(), "an unpaired $ in {line:?}");
    (!pieces.is_empty()).then_some(pieces)
}

/// The name of the display environment `line` opens (`align*`, …), if it opens one.
fn display_environment(line: &str) -> Option<&str> {
    let rest = line.strip_prefix("\\begin{")?;
    let env = &rest[..rest.find('}')?];
    let base = env.trim_end_matches('*');
    matches!(
        base,
        "align" | "alignat" | "gather" | "equation" | "multline" | "flalign"
    )
    .then_some(env)
}

/// `line` without its comment: everything from the first `%` that no backslash escapes.
pub fn strip_comment(line: &str) -> &str {
    let mut escaped = false;
    for (i, c) in line.char_indices() {
        match c {
            '%' if !escaped => return line[..i].trim_end(),
            '\\' => escaped = !escaped,
            _ => escaped = false,
        }
    }
    line
}

// ---------------------------------------------------------------- pdflatex

/// A directory under the system's temporary directory, removed on drop — unless
/// `EXACTDQ_KEEP_TEMP` is set, to inspect a failed compilation (its path is then printed).
pub struct TempDir(PathBuf);

impl TempDir {
    /// A new empty directory whose name says which test made it.
    pub fn new(label: &str) -> TempDir {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.subsec_nanos())
            .unwrap_or(0);
        let path = std::env::temp_dir().join(format!(
            "exactdq-{label}-{}-{}-{nanos}",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        std::fs::create_dir_all(&path).unwrap_or_else(|e| panic!("create {}: {e}", path.display()));
        TempDir(path)
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if std::env::var_os("EXACTDQ_KEEP_TEMP").is_some() {
            eprintln!("kept {} (EXACTDQ_KEEP_TEMP)", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// The result of one pdflatex run.
pub struct Compiled {
    /// The whole log (`doc.log`).
    pub log: String,
    /// The PDF.
    pub pdf: PathBuf,
    /// Every file pdflatex opened for reading (`INPUT` lines of `-recorder`'s `doc.fls`).
    pub inputs: Vec<String>,
}

/// Compiles `tex` with pdflatex in a fresh temporary directory and returns the log; panics on
/// an error and on any `Overfull \hbox` or `Overfull \vbox` in the log.
pub fn pdflatex_compile(tex: &str) -> String {
    let dir = TempDir::new("pdflatex");
    pdflatex_compile_in(dir.path(), tex).log
}

/// [`pdflatex_compile`] in `dir` (which may hold other files), keeping the PDF and the list of
/// files read. The document is written to `dir/doc.tex`.
pub fn pdflatex_compile_in(dir: &Path, tex: &str) -> Compiled {
    compile(dir, tex, true)
}

/// [`pdflatex_compile_in`] that fails on errors but lets overfull boxes pass (for documents
/// whose content is deliberately unbreakable, such as absurdly long names).
pub fn pdflatex_compile_allowing_overfull_in(dir: &Path, tex: &str) -> Compiled {
    compile(dir, tex, false)
}

fn compile(dir: &Path, tex: &str, overfull_fails: bool) -> Compiled {
    let source = dir.join("doc.tex");
    std::fs::write(&source, tex).unwrap_or_else(|e| panic!("write {}: {e}", source.display()));
    let out = match Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            "-recorder",
            "doc.tex",
        ])
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
    {
        Ok(out) => out,
        Err(e) => {
            panic!("cannot run pdflatex ({e}; Debian texlive-latex-base): {RUN_SCRIPTS_TEST}")
        }
    };
    // The log is not always UTF-8 (TeX writes some characters as ^^xx or raw bytes).
    let log = std::fs::read(dir.join("doc.log"))
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    let problems: Vec<String> = log_problems(&log)
        .into_iter()
        .filter(|p| overfull_fails || !p.contains("Overfull \\"))
        .collect();
    if !out.status.success() || !problems.is_empty() {
        panic!(
            "pdflatex fails on {} (exit {:?}; EXACTDQ_KEEP_TEMP=1 keeps the directory):\n{}\n--- the document ---\n{}\n--- the end of the output ---\n{}",
            source.display(),
            out.status.code(),
            problems.join("\n"),
            numbered(tex),
            tail(&String::from_utf8_lossy(&out.stdout), 30),
        );
    }
    let inputs = std::fs::read_to_string(dir.join("doc.fls"))
        .unwrap_or_default()
        .lines()
        .filter_map(|l| l.strip_prefix("INPUT "))
        .map(str::to_owned)
        .collect();
    Compiled {
        log,
        pdf: dir.join("doc.pdf"),
        inputs,
    }
}

/// The errors and overfull boxes in a pdflatex log, each with the lines that say where.
pub fn log_problems(log: &str) -> Vec<String> {
    let lines: Vec<&str> = log.lines().collect();
    let mut problems = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let is_problem = line.starts_with("! ")
            || line.contains("Overfull \\hbox")
            || line.contains("Overfull \\vbox")
            || line.contains("Missing character:")
            || line.contains("LaTeX Error");
        if is_problem {
            let context = lines[i..(i + 3).min(lines.len())].join("\n    ");
            problems.push(format!("  {context}"));
        }
    }
    problems
}

/// `tex` with line numbers, for a failure report.
fn numbered(tex: &str) -> String {
    tex.lines()
        .enumerate()
        .map(|(n, l)| format!("{:4} {l}\n", n + 1))
        .collect()
}

/// The last `n` lines of `text`.
fn tail(text: &str, n: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

// ---------------------------------------------------------------- pdftotext

/// The text of a PDF, as `pdftotext` (poppler-utils) reads it.
pub fn pdftotext(pdf: &Path) -> String {
    let out = match Command::new("pdftotext")
        .arg(pdf)
        .arg("-")
        .stdin(Stdio::null())
        .output()
    {
        Ok(out) => out,
        Err(e) => panic!("cannot run pdftotext ({e}; Debian poppler-utils): {RUN_SCRIPTS_TEST}"),
    };
    assert!(
        out.status.success(),
        "pdftotext {} failed: {}",
        pdf.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

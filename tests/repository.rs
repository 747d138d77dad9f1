//! The repository is self-contained: no file in it reads or points at anything outside it.
//!
//! A fresh clone in an empty folder must pass its own tests, so every path that a test, a bench,
//! a script or a document names has to stay inside the clone. These tests walk the repository's
//! text files (everything but `target/`, `.git/` and installed `node_modules/`) and check:
//! - every relative path with `..` in it stays inside the repository (and, where it is only
//!   meaningful from the crate root, names a file that exists);
//! - no environment variable redirects the tests to a folder beside the clone;
//! - every relative link of a Markdown file names a file of the repository, and every `#anchor`
//!   into a Markdown file names one of its headings.

use std::path::{Component, Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The folders that are not the repository's own text: build output, git's store, installed
/// packages.
const SKIPPED: [&str; 3] = ["target", ".git", "node_modules"];

/// Every file under `dir`, depth first, in name order.
fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.filter_map(Result::ok).map(|e| e.path()).collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() {
            if !SKIPPED.contains(&name) {
                files(&path, out);
            }
        } else {
            out.push(path);
        }
    }
}

/// The repository's text files, as `(path relative to the root, text)`.
fn text_files() -> Vec<(PathBuf, String)> {
    let mut all = Vec::new();
    files(&root(), &mut all);
    all.into_iter()
        .filter_map(|p| {
            let text = std::fs::read_to_string(&p).ok()?; // binary files (PNG) are skipped
            let rel = p.strip_prefix(root()).ok()?.to_path_buf();
            Some((rel, text))
        })
        .collect()
}

/// Resolves `path` (a `/`-separated relative path) against the folder `base` (relative to the
/// root): `None` when it climbs out of the repository.
fn resolve(base: &Path, path: &str) -> Option<PathBuf> {
    let mut parts: Vec<String> = base
        .components()
        .filter_map(|c| match c {
            Component::Normal(s) => s.to_str().map(String::from),
            _ => None,
        })
        .collect();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p.to_owned()),
        }
    }
    Some(parts.iter().collect())
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '.' | '/' | '_' | '-' | '*' | '{' | '}' | ',')
}

/// Every path-like token of `text` that has a `..` component.
fn parent_paths(text: &str) -> Vec<String> {
    let bytes: Vec<(usize, char)> = text.char_indices().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let (pos, c) = bytes[i];
        if c == '.' && text[pos..].starts_with("../") {
            let mut start = i;
            while start > 0 && is_path_char(bytes[start - 1].1) {
                start -= 1;
            }
            let mut end = i;
            while end < bytes.len() && is_path_char(bytes[end].1) {
                end += 1;
            }
            let from = bytes[start].0;
            let to = bytes.get(end).map_or(text.len(), |b| b.0);
            out.push(text[from..to].trim_start_matches(',').to_owned());
            i = end;
        } else {
            i += 1;
        }
    }
    out
}

/// The problems with the paths of the file `rel` (its text `text`).
fn path_problems(rel: &Path, text: &str) -> Vec<String> {
    let dir = rel.parent().unwrap_or(Path::new(""));
    let mut problems = Vec::new();
    for token in parent_paths(text) {
        // a glob or brace pattern (`chain-{10,100}`) is checked up to its first wildcard
        let literal = token.split(['*', '{']).next().unwrap_or("");
        let from_file = resolve(dir, literal);
        let from_root = resolve(Path::new(""), literal);
        let exists = |p: &Option<PathBuf>| p.as_ref().is_some_and(|p| root().join(p).exists());
        let ok = match (&from_file, &from_root) {
            (None, _) => false,
            (Some(_), None) => exists(&from_file),
            (Some(_), Some(_)) => true,
        };
        if !ok {
            problems.push(format!(
                "{}: `{token}` leads out of the repository",
                rel.display()
            ));
        }
    }
    // a variable that points the tests at a folder outside the clone
    let variable = ["EXACTDQ", "_WORKLOADS"].concat();
    if text.contains(&variable) {
        problems.push(format!("{}: names {variable}", rel.display()));
    }
    let beside = ["shared", "/bench"].concat();
    if text.contains(&beside) {
        problems.push(format!(
            "{}: names {beside}, a folder beside the clone",
            rel.display()
        ));
    }
    problems
}

#[test]
fn no_file_points_outside_the_repository() {
    let files = text_files();
    assert!(
        files
            .iter()
            .any(|(p, _)| p == Path::new("tests/workloads.rs")),
        "the walk found the tests"
    );
    let problems: Vec<String> = files
        .iter()
        .filter(|(rel, _)| rel != Path::new("tests/repository.rs")) // its examples are bad on purpose
        .flat_map(|(rel, text)| path_problems(rel, text))
        .collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_path_check_catches_what_it_should() {
    let test = Path::new("tests/support/loader.rs");
    let bad = [
        r#"PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../elsewhere/workloads")"#,
        "see `../../../outside.md`",
        r#"#[path = "../../../x.rs"]"#,
    ];
    for text in bad {
        assert_eq!(path_problems(test, text).len(), 1, "{text}");
    }
    let good = [
        r#"#[path = "../workloads.rs"]"#, // tests/workloads.rs, which exists
        "include_str!(\"../../README.md\")",
        "a path with no parent: tests/fixtures/workloads/chain-10.json",
    ];
    for text in good {
        assert_eq!(path_problems(test, text), Vec::<String>::new(), "{text}");
    }
    // from the crate root, `../x` leaves the repository even though from tests/ it would not
    assert_eq!(
        path_problems(Path::new("README.md"), "[x](../x.md)").len(),
        1
    );
    assert_eq!(
        path_problems(test, &["EXACTDQ", "_WORKLOADS=/somewhere"].concat()).len(),
        1
    );
}

// ---------------------------------------------------------------- Markdown links

/// GitHub's anchor of a heading: lower case, spaces to `-`, punctuation other than `-` and `_`
/// dropped.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of the headings of a Markdown text (outside code blocks).
fn anchors(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        if let Some(h) = line.strip_prefix('#') {
            let h = h.trim_start_matches('#');
            if h.starts_with(' ') {
                let base = slug(h);
                // repeated headings get -1, -2, … as GitHub does
                let n = out
                    .iter()
                    .filter(|a| *a == &base || a.starts_with(&format!("{base}-")))
                    .count();
                out.push(if n == 0 { base } else { format!("{base}-{n}") });
            }
        }
    }
    out
}

/// The link targets `](target)` of a Markdown text, outside code blocks and code spans.
fn links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        // drop code spans
        let mut plain = String::new();
        let mut in_code = false;
        for c in line.chars() {
            if c == '`' {
                in_code = !in_code;
            } else if !in_code {
                plain.push(c);
            }
        }
        let mut rest = plain.as_str();
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let Some(end) = after.find(')') else { break };
            out.push(after[..end].to_owned());
            rest = &after[end..];
        }
    }
    out
}

#[test]
fn every_markdown_link_names_a_file_of_the_repository() {
    let files = text_files();
    let markdown: Vec<&(PathBuf, String)> = files
        .iter()
        .filter(|(p, _)| p.extension().is_some_and(|e| e == "md"))
        .collect();
    assert!(markdown.len() >= 4, "README, ARCHITECTURE, BENCHMARKS, …");
    let mut problems = Vec::new();
    let mut checked = 0;
    for (rel, text) in &markdown {
        let dir = rel.parent().unwrap_or(Path::new(""));
        for target in links(text) {
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            checked += 1;
            let (path, anchor) = target.split_once('#').unwrap_or((&target, ""));
            let file = if path.is_empty() {
                Some(rel.clone())
            } else {
                resolve(dir, path)
            };
            let Some(file) = file.filter(|f| root().join(f).exists()) else {
                problems.push(format!(
                    "{}: the link `{target}` names no file of the repository",
                    rel.display()
                ));
                continue;
            };
            if !anchor.is_empty() && file.extension().is_some_and(|e| e == "md") {
                let linked = std::fs::read_to_string(root().join(&file)).unwrap_or_default();
                if !anchors(&linked).iter().any(|a| a == anchor) {
                    problems.push(format!(
                        "{}: the link `{target}` names no heading of {}",
                        rel.display(),
                        file.display()
                    ));
                }
            }
        }
    }
    assert!(checked >= 10, "only {checked} links checked");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn anchors_and_links_are_read_as_github_does() {
    assert_eq!(
        anchors(
            "# exactdq\n## The `exactdq` command\n```\n# not a heading\n```\n## JSON schema\n## JSON schema"
        ),
        [
            "exactdq",
            "the-exactdq-command",
            "json-schema",
            "json-schema-1"
        ]
    );
    assert_eq!(
        links("see [a](A.md#x) and `[b](not-a-link)` or [c](https://x.org)"),
        ["A.md#x", "https://x.org"]
    );
}

//! The crate's public API is the list in ARCHITECTURE.md, no more and no less.
//!
//! Rustdoc's JSON output needs a nightly compiler, so this test reads the sources instead: it
//! parses `src/lib.rs` with `syn`, follows every module (public or not, test modules left out)
//! and lists each path a user of the crate can name — a `pub` item of a module reached through
//! `pub mod`, and each name a `pub use` brings in (followed to what it names, so a re-exported
//! module is listed with its contents). Methods and fields are not listed. The list is one line
//! per module and kind (`exactdq::geometry  fn  rotation, rotation_with, …`), the names
//! comma-separated and wrapped at 100 columns, a continuation line indented under the names.
//!
//! When the test fails it prints the items that are public but not listed and the listed ones
//! that are gone (`kind exactdq::path`), then the whole expected block, ready to paste into
//! ARCHITECTURE.md.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use syn::{Item, UseTree, Visibility};

/// One module of the crate: its items, by name.
#[derive(Default)]
struct Module {
    /// Items defined here: name → (kind, public).
    defs: Vec<(String, &'static str, bool)>,
    /// Names brought in by `use`: name → (absolute path of what it names, public). A glob
    /// import is stored under the name `*`.
    uses: Vec<(String, Vec<String>, bool)>,
}

/// The crate: every module by its path (`["scalar", "real"]`).
struct Crate {
    modules: BTreeMap<Vec<String>, Module>,
}

/// Whether the attributes hold `#[cfg(test)]`.
fn is_test(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| {
        a.path().is_ident("cfg") && a.parse_args::<syn::Ident>().is_ok_and(|id| id == "test")
    })
}

/// Whether the attributes hold `#[macro_export]`.
fn is_exported_macro(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| a.path().is_ident("macro_export"))
}

/// The file that holds module `name` declared in `file` (`dir/name.rs` or `dir/name/mod.rs`).
fn module_file(file: &Path, name: &str) -> PathBuf {
    let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    let parent = file.parent().unwrap_or(Path::new("."));
    let dir = if matches!(stem, "lib" | "mod" | "main") {
        parent.to_path_buf()
    } else {
        parent.join(stem)
    };
    let flat = dir.join(format!("{name}.rs"));
    if flat.exists() {
        flat
    } else {
        dir.join(name).join("mod.rs")
    }
}

/// The absolute paths a use tree brings in, each with the name it is bound to.
fn use_paths(
    tree: &UseTree,
    prefix: &[String],
    here: &[String],
    out: &mut Vec<(String, Vec<String>)>,
) {
    let absolute = |mut segs: Vec<String>| -> Vec<String> {
        // `crate::a`, `super::a`, `self::a`, or a name that a later lookup resolves
        let mut path = Vec::new();
        let mut rest = segs.drain(..).peekable();
        match rest.peek().map(String::as_str) {
            Some("crate") => {
                rest.next();
            }
            Some("self") => {
                rest.next();
                path.extend(here.iter().cloned());
            }
            Some("super") => {
                path.extend(here.iter().cloned());
                while rest.peek().map(String::as_str) == Some("super") {
                    rest.next();
                    path.pop();
                }
            }
            _ => {
                path.extend(here.iter().cloned());
                path.push("<relative>".into());
            }
        }
        path.extend(rest);
        path
    };
    match tree {
        UseTree::Path(p) => {
            let mut prefix = prefix.to_vec();
            prefix.push(p.ident.to_string());
            use_paths(&p.tree, &prefix, here, out);
        }
        UseTree::Name(n) => {
            let name = n.ident.to_string();
            let mut segs = prefix.to_vec();
            if name == "self" {
                let bound = segs.last().cloned().unwrap_or_default();
                out.push((bound, absolute(segs)));
            } else {
                segs.push(name.clone());
                out.push((name, absolute(segs)));
            }
        }
        UseTree::Rename(r) => {
            let mut segs = prefix.to_vec();
            if r.ident != "self" {
                segs.push(r.ident.to_string());
            }
            out.push((r.rename.to_string(), absolute(segs)));
        }
        UseTree::Glob(_) => out.push(("*".into(), absolute(prefix.to_vec()))),
        UseTree::Group(g) => {
            for t in &g.items {
                use_paths(t, prefix, here, out);
            }
        }
    }
}

impl Crate {
    fn load(src: &Path) -> Crate {
        let mut krate = Crate {
            modules: BTreeMap::new(),
        };
        let lib = src.join("lib.rs");
        let items = parse(&lib);
        krate.add(&lib, Vec::new(), &items);
        krate
    }

    /// Adds the module at `path` with `items` (from `file`), and its submodules.
    fn add(&mut self, file: &Path, path: Vec<String>, items: &[Item]) {
        let mut m = Module::default();
        for item in items {
            let (name, kind, vis, attrs) = match item {
                Item::Const(i) => (i.ident.to_string(), "const", &i.vis, &i.attrs),
                Item::Enum(i) => (i.ident.to_string(), "enum", &i.vis, &i.attrs),
                Item::Fn(i) => (i.sig.ident.to_string(), "fn", &i.vis, &i.attrs),
                Item::Static(i) => (i.ident.to_string(), "static", &i.vis, &i.attrs),
                Item::Struct(i) => (i.ident.to_string(), "struct", &i.vis, &i.attrs),
                Item::Trait(i) => (i.ident.to_string(), "trait", &i.vis, &i.attrs),
                Item::Type(i) => (i.ident.to_string(), "type", &i.vis, &i.attrs),
                Item::Union(i) => (i.ident.to_string(), "union", &i.vis, &i.attrs),
                Item::Macro(i) => {
                    if let Some(id) = &i.ident {
                        let public = is_exported_macro(&i.attrs);
                        m.defs.push((id.to_string(), "macro", public));
                    }
                    continue;
                }
                Item::Mod(i) => {
                    if is_test(&i.attrs) {
                        continue;
                    }
                    let name = i.ident.to_string();
                    let mut sub = path.clone();
                    sub.push(name.clone());
                    match &i.content {
                        Some((_, inner)) => self.add(file, sub, inner),
                        None => {
                            let f = module_file(file, &name);
                            let inner = parse(&f);
                            self.add(&f, sub, &inner);
                        }
                    }
                    m.defs.push((name, "mod", is_pub(&i.vis)));
                    continue;
                }
                Item::Use(u) => {
                    if is_test(&u.attrs) {
                        continue;
                    }
                    let mut found = Vec::new();
                    use_paths(&u.tree, &[], &path, &mut found);
                    for (name, target) in found {
                        m.uses.push((name, target, is_pub(&u.vis)));
                    }
                    continue;
                }
                _ => continue,
            };
            if !is_test(attrs) {
                m.defs.push((name, kind, is_pub(vis)));
            }
        }
        self.modules.insert(path, m);
    }

    /// What `path` names: the kinds of the items (a name may be a type and a value at once),
    /// each with the module path when it is a module. `public_only`: only `pub` items and
    /// `pub use` names at the last step (what another module can import). Names from outside
    /// the crate are `extern`.
    fn resolve(
        &self,
        path: &[String],
        public_only: bool,
        depth: usize,
    ) -> Vec<(&'static str, Option<Vec<String>>)> {
        if depth > 32 {
            return Vec::new();
        }
        // a relative first segment: a name of that module, else another crate
        if let Some(pos) = path.iter().position(|s| s == "<relative>") {
            let (here, rest) = (&path[..pos], &path[pos + 1..]);
            let Some(first) = rest.first() else {
                return Vec::new();
            };
            let known = self.modules.get(here).is_some_and(|m| {
                m.defs.iter().any(|(n, _, _)| n == first)
                    || m.uses.iter().any(|(n, _, _)| n == first)
            });
            if !known {
                return vec![("extern", None)];
            }
            let mut p = here.to_vec();
            p.extend(rest.iter().cloned());
            return self.resolve(&p, public_only, depth + 1);
        }
        let Some((last, parents)) = path.split_last() else {
            return vec![("mod", Some(Vec::new()))];
        };
        // the module that holds `last`: follow the parents through modules and re-exports
        let mut module = Vec::new();
        for seg in parents {
            let mut p = module.clone();
            p.push(seg.clone());
            let next = self
                .resolve(&p, false, depth + 1)
                .into_iter()
                .find_map(|(k, m)| {
                    if k == "mod" {
                        m
                    } else if k == "extern" {
                        Some(vec!["<extern>".into()])
                    } else {
                        None
                    }
                });
            match next {
                Some(m) if m.first().map(String::as_str) == Some("<extern>") => {
                    return vec![("extern", None)];
                }
                Some(m) => module = m,
                None => return Vec::new(),
            }
        }
        let Some(m) = self.modules.get(&module) else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for (n, kind, public) in &m.defs {
            if n == last && (*public || !public_only) {
                let sub = (*kind == "mod").then(|| {
                    let mut p = module.clone();
                    p.push(n.clone());
                    p
                });
                out.push((*kind, sub));
            }
        }
        for (n, target, public) in &m.uses {
            if n == last && (*public || !public_only) {
                out.extend(self.resolve(target, true, depth + 1));
            }
        }
        out
    }

    /// The public paths of the module at `module`, seen at `shown` (its public name), into
    /// `out` as `path → kind`.
    fn public(
        &self,
        module: &[String],
        shown: &[String],
        out: &mut BTreeMap<String, String>,
        seen: &mut BTreeSet<Vec<String>>,
    ) {
        if !seen.insert(shown.to_vec()) {
            return;
        }
        let Some(m) = self.modules.get(module) else {
            return;
        };
        let name = |n: &str| {
            let mut p = vec!["exactdq".to_string()];
            p.extend(shown.iter().cloned());
            p.push(n.to_string());
            p.join("::")
        };
        let mut add = |path: String, kind: &str| {
            let entry = out.entry(path).or_default();
            if !entry.split('/').any(|k| k == kind) {
                if !entry.is_empty() {
                    entry.push('/');
                }
                entry.push_str(kind);
            }
        };
        let mut submodules = Vec::new();
        for (n, kind, public) in &m.defs {
            // exported macros live at the crate root, whatever module defines them
            if *kind == "macro" {
                if *public {
                    add(format!("exactdq::{n}"), "macro");
                }
                continue;
            }
            if !public {
                continue;
            }
            add(name(n), kind);
            if *kind == "mod" {
                let (mut p, mut s) = (module.to_vec(), shown.to_vec());
                p.push(n.clone());
                s.push(n.clone());
                submodules.push((p, s));
            }
        }
        for (n, target, public) in &m.uses {
            if !public || n == "*" || n == "_" {
                continue;
            }
            for (kind, sub) in self.resolve(target, true, 0) {
                add(name(n), kind);
                if let Some(p) = sub {
                    let mut s = shown.to_vec();
                    s.push(n.clone());
                    submodules.push((p, s));
                }
            }
        }
        for (p, s) in submodules {
            self.public(&p, &s, out, seen);
        }
    }
}

fn is_pub(vis: &Visibility) -> bool {
    matches!(vis, Visibility::Public(_))
}

fn parse(file: &Path) -> Vec<Item> {
    let text = std::fs::read_to_string(file)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
    syn::parse_file(&text)
        .unwrap_or_else(|e| panic!("cannot parse {}: {e}", file.display()))
        .items
}

/// The public API: `(module, kind, name)` for every path a user can name, e.g.
/// `("exactdq::geometry", "fn", "rotation")`.
fn expected() -> BTreeSet<(String, String, String)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let krate = Crate::load(&root.join("src"));
    let mut out = BTreeMap::new();
    krate.public(&[], &[], &mut out, &mut BTreeSet::new());
    out.into_iter()
        .map(|(path, kind)| {
            let (module, name) = path.rsplit_once("::").unwrap_or(("", &path));
            (module.to_string(), kind, name.to_string())
        })
        .collect()
}

/// The column the kinds start at, and the one the names start at (fixed, so that a new module
/// or kind does not shift every line).
const KIND_COLUMN: usize = 26;
const NAMES_COLUMN: usize = KIND_COLUMN + 7;
/// The width the lines are wrapped at.
const WIDTH: usize = 100;

/// The order of the kinds within a module: modules first, then the traits and types, the
/// values, the functions.
fn kind_rank(kind: &str) -> (usize, &str) {
    let order = [
        "mod", "trait", "struct", "enum", "union", "type", "const", "static", "fn",
    ];
    (
        order.iter().position(|k| *k == kind).unwrap_or(order.len()),
        kind,
    )
}

/// The block ARCHITECTURE.md holds: one line per module and kind, `module  kind  names`, the
/// names comma-separated and wrapped at [`WIDTH`] columns, a continuation indented to the names.
fn block(items: &BTreeSet<(String, String, String)>) -> String {
    let mut groups: BTreeMap<(&str, (usize, &str)), Vec<&str>> = BTreeMap::new();
    for (module, kind, name) in items {
        groups
            .entry((module.as_str(), kind_rank(kind)))
            .or_default()
            .push(name.as_str());
    }
    let mut out = String::new();
    for ((module, (_, kind)), names) in groups {
        let mut line = format!("{module:<w$} {kind:<6} ", w = KIND_COLUMN - 1);
        while line.chars().count() < NAMES_COLUMN {
            line.push(' ');
        }
        let mut first = true;
        for (i, name) in names.iter().enumerate() {
            let word = if i + 1 < names.len() {
                format!("{name},")
            } else {
                (*name).to_string()
            };
            let fits = line.chars().count() + usize::from(!first) + word.chars().count() <= WIDTH;
            if !first && !fits {
                out.push_str(line.trim_end());
                out.push('\n');
                line = " ".repeat(NAMES_COLUMN);
                first = true;
            }
            if !first {
                line.push(' ');
            }
            line.push_str(&word);
            first = false;
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// The fenced block after the heading `## Public API` in ARCHITECTURE.md (empty when the
/// section or its block is missing, so the failure prints the whole block).
fn listed_block() -> String {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("ARCHITECTURE.md")).unwrap_or_default();
    text.split_once("\n## Public API")
        .and_then(|(_, rest)| rest.split_once("```text\n"))
        .and_then(|(_, rest)| rest.split_once("```"))
        .map_or(String::new(), |(block, _)| block.to_string())
}

/// The items a block lists: a line `module kind names…`, or a continuation line (indented) of
/// more names of the line before.
fn parse_block(block: &str) -> BTreeSet<(String, String, String)> {
    let mut out = BTreeSet::new();
    let mut current: Option<(String, String)> = None;
    for line in block.lines() {
        let mut words = line.split_whitespace();
        if !line.starts_with(char::is_whitespace) {
            let (module, kind) = (words.next().unwrap_or(""), words.next().unwrap_or(""));
            current = Some((module.to_string(), kind.to_string()));
        }
        let Some((module, kind)) = &current else {
            continue;
        };
        let names = words.collect::<Vec<_>>().join(" ");
        for name in names.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            out.insert((module.clone(), kind.clone(), name.to_string()));
        }
    }
    out
}

/// `kind path` of each item, one a line.
fn item_lines<'a>(items: impl Iterator<Item = &'a (String, String, String)>) -> String {
    items
        .map(|(module, kind, name)| format!("  {kind:<6} {module}::{name}\n"))
        .collect()
}

#[test]
fn the_block_lists_what_it_reads() {
    let items: BTreeSet<_> = [
        ("exactdq", "fn", "rotation"),
        ("exactdq", "fn", "screw"),
        ("exactdq", "mod", "geometry"),
        ("exactdq::geometry", "fn", "rotation"),
    ]
    .into_iter()
    .map(|(m, k, n)| (m.to_string(), k.to_string(), n.to_string()))
    .collect();
    let text = block(&items);
    assert!(
        text.starts_with("exactdq                   mod    geometry\n"),
        "{text}"
    );
    assert_eq!(parse_block(&text), items);
    // a long list wraps at the width, each continuation under the names
    let many: BTreeSet<_> = (0..40)
        .map(|i| {
            (
                "exactdq".to_string(),
                "fn".to_string(),
                format!("name_{i:02}"),
            )
        })
        .collect();
    let text = block(&many);
    assert!(text.lines().count() > 1, "{text}");
    assert!(text.lines().all(|l| l.chars().count() <= WIDTH), "{text}");
    assert!(
        text.lines()
            .skip(1)
            .all(|l| l.starts_with(&" ".repeat(NAMES_COLUMN))),
        "{text}"
    );
    assert_eq!(parse_block(&text), many);
}

#[test]
fn architecture_lists_the_public_api() {
    let expected = expected();
    let want = block(&expected);
    let have = listed_block();
    if want == have {
        return;
    }
    let listed = parse_block(&have);
    let missing = item_lines(expected.difference(&listed));
    let gone = item_lines(listed.difference(&expected));
    panic!(
        "ARCHITECTURE.md's `## Public API` block is out of date{}.\n\
         public but not listed ({}):\n{missing}\
         listed but not public ({}):\n{gone}\
         the whole block, to paste between ```text and ```:\n{want}",
        if missing.is_empty() && gone.is_empty() {
            " (the items agree, the layout does not)"
        } else {
            ""
        },
        expected.difference(&listed).count(),
        listed.difference(&expected).count(),
    );
}

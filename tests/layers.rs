//! The crate's layers, and a test that no code path points up them or goes round in a
//! circle inside a folder.
//!
//! The checker parses every file of `src/` with `syn` and reads the module graph off the
//! code: every `use` tree (grouped and nested, over any number of lines), every path in
//! the code (`crate::x::f(…)`, `super::y::T`, `self::z`, or a path starting with a child
//! module), and the `crate::`/`super::`/`self::` paths inside macro calls. Each path is
//! resolved to the deepest module of `src/` it names (the module tree is the file tree:
//! `src/a/b.rs` and `src/a/b/mod.rs` are `a::b`). Comments and doc comments are not code
//! and may link anywhere. Two rules:
//!
//! 1. **Ranks.** Each top-level module has a rank ([`LAYERS`]); code in a module may name
//!    only modules of a strictly lower rank, or its own. So there are no circles between
//!    top-level modules, and a layer can be understood (and tested) without the ones above
//!    it. The README's layout table states the same order.
//! 2. **No circles inside a folder.** Inside each module, its child modules (files and
//!    folders, a folder counting as one node with everything in it) form a graph: `x → y`
//!    when code anywhere in `x` names something in its sibling `y`. The graph must have no
//!    cycle. A module naming its own parent or child (`super::Setting` from a child, `pub
//!    mod checks` and `checks::CHECKS` from the parent) is not an edge: the parent is the
//!    folder's interface. (A sibling reached through the parent's `pub use` re-export is not
//!    seen.)

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use syn::visit::Visit;

/// The layers, lowest first. Modules of one rank may not name each other.
const LAYERS: &[(&str, u32)] = &[
    ("scalar", 0),
    ("error", 0),
    ("numfmt", 0),
    ("frames", 1),
    ("coefficients", 2),
    ("setting", 3),
    ("check", 4),
    ("formulation", 5),
    ("flutter", 6),
    ("modal", 7),
    ("bridge", 7),
    ("windtunnel", 7),
    ("wind", 7),
    ("record", 8),
    ("compare", 8),
    ("approaches", 8),
    ("response", 8),
    ("nonlinearity", 8),
    ("figures", 8),
    ("stability", 9),
    ("golden", 10),
    ("audit", 11),
    ("cli", 12),
];

/// Crate-root items that are not modules (the re-exports of `error`).
const ROOT_ITEMS: &[&str] = &["Error", "Result"];

fn rank(module: &str) -> Option<u32> {
    LAYERS.iter().find(|(m, _)| *m == module).map(|(_, r)| *r)
}

/// A module path, `["formulation", "costa3d", "motion"]`; empty for the crate root.
type ModPath = Vec<String>;

/// One source file: its module, a name to report it by, its text.
struct Source {
    module: ModPath,
    name: String,
    text: String,
}

/// A path named by the code: the line it is on and its segments, resolved to the crate
/// root (`crate::`, `super::`, `self::` and child-module prefixes expanded).
#[derive(Debug, Clone, PartialEq, Eq)]
struct Reference {
    line: usize,
    path: Vec<String>,
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("src is readable") {
        let p = e.expect("entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module of a source file (`src/a/b.rs` and `src/a/b/mod.rs` → `a::b`), or `None` for
/// the crate roots `lib.rs` and `main.rs`.
fn module_of(src: &Path, file: &Path) -> Option<ModPath> {
    let rel = file.strip_prefix(src).ok()?;
    let mut segs: ModPath = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    let last = segs.pop()?;
    if segs.is_empty() && (last == "lib.rs" || last == "main.rs") {
        return None;
    }
    if last != "mod.rs" {
        segs.push(last.trim_end_matches(".rs").to_string());
    }
    Some(segs)
}

/// Every file of the crate's `src/`.
fn crate_sources() -> Vec<Source> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    files
        .iter()
        .filter_map(|f| {
            Some(Source {
                module: module_of(&src, f)?,
                name: f.strip_prefix(&src).unwrap_or(f).display().to_string(),
                text: std::fs::read_to_string(f).expect("readable"),
            })
        })
        .collect()
}

/// Collects the references of one file, tracking inline `mod x { … }` blocks so that
/// `super::` inside them resolves from where it is written.
struct Collector<'a> {
    scope: ModPath,
    modules: &'a BTreeSet<ModPath>,
    out: Vec<Reference>,
}

impl Collector<'_> {
    /// `segs` resolved to the crate root, or `None` for a path outside the crate (another
    /// crate, a local name).
    fn resolve(&self, segs: &[String]) -> Option<Vec<String>> {
        let first = segs.first()?;
        let mut base: Vec<String>;
        let mut rest = segs;
        match first.as_str() {
            "crate" => {
                base = Vec::new();
                rest = &segs[1..];
            }
            "self" => {
                base = self.scope.clone();
                rest = &segs[1..];
            }
            "super" => {
                base = self.scope.clone();
                while rest.first().is_some_and(|s| s == "super") {
                    base.pop()?;
                    rest = &rest[1..];
                }
            }
            _ => {
                // A path starting with a child module of the current one (2018 paths).
                let mut child = self.scope.clone();
                child.push(first.clone());
                if segs.len() < 2 || !self.modules.contains(&child) {
                    return None;
                }
                base = self.scope.clone();
            }
        }
        base.extend(rest.iter().filter(|s| *s != "*").cloned());
        Some(base)
    }

    fn push(&mut self, line: usize, segs: &[String]) {
        if let Some(path) = self.resolve(segs) {
            self.out.push(Reference { line, path });
        }
    }

    /// Every full path of a `use` tree (`a::{b, c::{d, e}}` → `a::b`, `a::c::d`, `a::c::e`).
    fn use_tree(&mut self, prefix: &mut Vec<String>, tree: &syn::UseTree) {
        match tree {
            syn::UseTree::Path(p) => {
                prefix.push(p.ident.to_string());
                self.use_tree(prefix, &p.tree);
                prefix.pop();
            }
            syn::UseTree::Name(n) => {
                let line = n.ident.span().start().line;
                let mut full = prefix.clone();
                if n.ident != "self" {
                    full.push(n.ident.to_string());
                }
                self.push(line, &full);
            }
            syn::UseTree::Rename(r) => {
                let line = r.ident.span().start().line;
                let mut full = prefix.clone();
                if r.ident != "self" {
                    full.push(r.ident.to_string());
                }
                self.push(line, &full);
            }
            syn::UseTree::Glob(g) => {
                let line = g.star_token.span.start().line;
                self.push(line, &prefix.clone());
            }
            syn::UseTree::Group(g) => {
                for t in &g.items {
                    self.use_tree(prefix, t);
                }
            }
        }
    }

    /// The `crate::`/`super::`/`self::` paths in a macro's tokens (which `syn` does not parse).
    fn tokens(&mut self, tokens: proc_macro2::TokenStream) {
        let toks: Vec<proc_macro2::TokenTree> = tokens.into_iter().collect();
        let mut i = 0;
        while i < toks.len() {
            match &toks[i] {
                proc_macro2::TokenTree::Group(g) => self.tokens(g.stream()),
                proc_macro2::TokenTree::Ident(id)
                    if id == "crate" || id == "super" || id == "self" =>
                {
                    let line = id.span().start().line;
                    let mut segs = vec![id.to_string()];
                    let mut j = i + 1;
                    while let (
                        Some(proc_macro2::TokenTree::Punct(a)),
                        Some(proc_macro2::TokenTree::Punct(b)),
                        Some(proc_macro2::TokenTree::Ident(next)),
                    ) = (toks.get(j), toks.get(j + 1), toks.get(j + 2))
                    {
                        if a.as_char() != ':' || b.as_char() != ':' {
                            break;
                        }
                        segs.push(next.to_string());
                        j += 3;
                    }
                    if segs.len() > 1 {
                        self.push(line, &segs);
                    }
                    i = j;
                    continue;
                }
                _ => {}
            }
            i += 1;
        }
    }
}

impl<'ast> Visit<'ast> for Collector<'_> {
    fn visit_item_use(&mut self, u: &'ast syn::ItemUse) {
        self.use_tree(&mut Vec::new(), &u.tree);
    }
    fn visit_item_mod(&mut self, m: &'ast syn::ItemMod) {
        self.scope.push(m.ident.to_string());
        syn::visit::visit_item_mod(self, m);
        self.scope.pop();
    }
    fn visit_path(&mut self, p: &'ast syn::Path) {
        let segs: Vec<String> = p.segments.iter().map(|s| s.ident.to_string()).collect();
        if let Some(first) = p.segments.first() {
            self.push(first.ident.span().start().line, &segs);
        }
        syn::visit::visit_path(self, p);
    }
    fn visit_macro(&mut self, m: &'ast syn::Macro) {
        self.visit_path(&m.path);
        self.tokens(m.tokens.clone());
    }
    // `pub(crate)`, `pub(super)`: a visibility, not a use of the module.
    fn visit_visibility(&mut self, _: &'ast syn::Visibility) {}
    // Attributes (doc comments among them) are not code.
    fn visit_attribute(&mut self, _: &'ast syn::Attribute) {}
}

/// The references of one source file of module `module`.
fn references(text: &str, module: &ModPath, modules: &BTreeSet<ModPath>) -> Vec<Reference> {
    let file = syn::parse_file(text).expect("the source parses");
    let mut c = Collector {
        scope: module.clone(),
        modules,
        out: Vec::new(),
    };
    c.visit_file(&file);
    c.out
}

/// The deepest module of `modules` that `path` is in (the crate root if none).
fn target_module(path: &[String], modules: &BTreeSet<ModPath>) -> ModPath {
    (0..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|p| p.is_empty() || modules.contains(p))
        .unwrap_or_default()
}

/// Every module of the sources, with their ancestors (a folder without `mod.rs` still is one).
fn module_set(sources: &[Source]) -> BTreeSet<ModPath> {
    let mut set = BTreeSet::new();
    for s in sources {
        for n in 1..=s.module.len() {
            set.insert(s.module[..n].to_vec());
        }
    }
    set
}

/// Rule 1: the references that point up (or across) the layers, and the top-level
/// modules without a rank.
fn rank_violations(sources: &[Source]) -> (Vec<String>, BTreeMap<String, String>) {
    let modules = module_set(sources);
    let mut violations = Vec::new();
    let mut unranked = BTreeMap::new();
    for s in sources {
        let Some(top) = s.module.first() else {
            continue;
        };
        let Some(own) = rank(top) else {
            unranked.insert(top.clone(), s.name.clone());
            continue;
        };
        for r in references(&s.text, &s.module, &modules) {
            let Some(name) = r.path.first() else {
                continue;
            };
            if name == top || ROOT_ITEMS.contains(&name.as_str()) {
                continue;
            }
            let line = r.line;
            match rank(name) {
                Some(k) if k < own => {}
                Some(k) => violations.push(format!(
                    "{}:{line}: {top} (rank {own}) names crate::{} (rank {k})",
                    s.name,
                    r.path.join("::")
                )),
                None => violations.push(format!(
                    "{}:{line}: crate::{name} is not a ranked module",
                    s.name
                )),
            }
        }
    }
    (violations, unranked)
}

/// Rule 2: every cycle between sibling modules, as `folder: a → b → a` with, for each
/// edge, where it is named.
fn folder_cycles(sources: &[Source]) -> Vec<String> {
    let modules = module_set(sources);
    // folder → (from sibling, to sibling) → first place the edge is named
    let mut graphs: BTreeMap<ModPath, BTreeMap<(String, String), String>> = BTreeMap::new();
    for s in sources {
        for r in references(&s.text, &s.module, &modules) {
            let to = target_module(&r.path, &modules);
            let common = s.module.iter().zip(&to).take_while(|(a, b)| a == b).count();
            if common == s.module.len() || common == to.len() {
                continue; // own module, an ancestor or a descendant
            }
            let folder = s.module[..common].to_vec();
            let edge = (s.module[common].clone(), to[common].clone());
            graphs
                .entry(folder)
                .or_default()
                .entry(edge)
                .or_insert_with(|| format!("{}:{} names {}", s.name, r.line, r.path.join("::")));
        }
    }
    let mut out = Vec::new();
    for (folder, edges) in &graphs {
        let folder_name = if folder.is_empty() {
            "src".to_string()
        } else {
            format!("src/{}", folder.join("/"))
        };
        for (members, cycle) in cycles(edges.keys().cloned().collect()) {
            let steps: Vec<String> = edges
                .iter()
                .filter(|((a, b), _)| members.contains(a) && members.contains(b))
                .map(|((a, b), at)| format!("  {a} → {b}: {at}"))
                .collect();
            out.push(format!(
                "{folder_name}: {}\n{}",
                cycle.join(" → "),
                steps.join("\n")
            ));
        }
    }
    out
}

/// Each strongly connected component of more than one node: its members, and a shortest
/// cycle through its first member (the node list with the first node repeated at the end).
fn cycles(edges: BTreeSet<(String, String)>) -> Vec<(BTreeSet<String>, Vec<String>)> {
    let mut next: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (a, b) in &edges {
        next.entry(a).or_default().push(b);
        next.entry(b).or_default();
    }
    // The components by reachability both ways (the graphs are small).
    let reach = |from: &str| -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.to_string()];
        while let Some(n) = stack.pop() {
            for m in next.get(n.as_str()).into_iter().flatten() {
                if seen.insert(m.to_string()) {
                    stack.push(m.to_string());
                }
            }
        }
        seen
    };
    let reaches: BTreeMap<&str, BTreeSet<String>> = next.keys().map(|n| (*n, reach(n))).collect();
    let mut done = BTreeSet::new();
    let mut out = Vec::new();
    for n in next.keys() {
        if done.contains(*n) || !reaches[n].contains(*n) {
            continue;
        }
        let component: BTreeSet<&str> = next
            .keys()
            .copied()
            .filter(|m| reaches[n].contains(*m) && reaches[m].contains(*n))
            .collect();
        done.extend(component.iter().map(|s| s.to_string()));
        // A shortest cycle through n inside the component, by breadth-first search.
        let mut prev: BTreeMap<&str, &str> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([*n]);
        'search: while let Some(a) = queue.pop_front() {
            for b in &next[a] {
                if !component.contains(b) {
                    continue;
                }
                if b == n {
                    prev.insert(n, a);
                    break 'search;
                }
                if !prev.contains_key(b) {
                    prev.insert(b, a);
                    queue.push_back(b);
                }
            }
        }
        let mut path = vec![n.to_string()];
        let mut at = prev[n];
        while at != *n {
            path.push(at.to_string());
            at = prev[at];
        }
        path.push(n.to_string());
        path.reverse();
        out.push((component.iter().map(|s| s.to_string()).collect(), path));
    }
    out
}

#[test]
fn no_path_points_up_the_layers() {
    let (violations, unranked) = rank_violations(&crate_sources());
    assert!(
        unranked.is_empty(),
        "modules without a layer (add them to LAYERS and the README): {unranked:?}"
    );
    assert!(
        violations.is_empty(),
        "paths pointing up the layers:\n{}",
        violations.join("\n")
    );
}

#[test]
fn no_folder_has_a_cycle() {
    let cycles = folder_cycles(&crate_sources());
    assert!(
        cycles.is_empty(),
        "cycles between sibling modules:\n{}",
        cycles.join("\n")
    );
}

fn synthetic(files: &[(&str, &str)]) -> Vec<Source> {
    files
        .iter()
        .map(|(m, text)| Source {
            module: m.split("::").map(str::to_string).collect(),
            name: m.to_string(),
            text: text.to_string(),
        })
        .collect()
}

#[test]
fn the_checker_sees_grouped_nested_and_inline_paths_and_skips_comments() {
    let text = "\
use crate::{
    frames::x,
    scalar::{
        c,
        Real,
    },
};
// crate::cli
/// [`crate::audit`]
fn f() {
    let a = crate::golden::f(); // crate::cli
    let b = format!(\"{}\", crate::figures::g());
}
#[cfg(test)]
mod tests {
    use super::super::setting::S;
}
";
    let sources = synthetic(&[("compare", text), ("frames", ""), ("scalar", "")]);
    let modules = module_set(&sources);
    let refs = references(text, &vec!["compare".to_string()], &modules);
    let names: Vec<(usize, String)> = refs.iter().map(|r| (r.line, r.path.join("::"))).collect();
    assert_eq!(
        names,
        [
            (2, "frames::x".to_string()),
            (4, "scalar::c".to_string()),
            (5, "scalar::Real".to_string()),
            (11, "golden::f".to_string()),
            (12, "figures::g".to_string()),
            (16, "setting::S".to_string()),
        ]
    );
    let (violations, _) = rank_violations(&sources);
    assert_eq!(violations.len(), 2, "{violations:?}"); // golden and figures
    assert!(violations[0].starts_with("compare:11: compare (rank 8) names crate::golden::f"));
}

#[test]
fn the_checker_flags_a_cycle_through_a_grouped_import_and_super() {
    // a/x names its sibling a/y through a grouped import split over lines; a/y/z names
    // a/x back through `super::super::`. The parent `a` naming both is no edge.
    let sources = synthetic(&[
        (
            "a",
            "pub mod x;\npub mod y;\nuse x::X;\nfn f() { y::g(); }\n",
        ),
        (
            "a::x",
            "use crate::{\n    a::{\n        y::g,\n    },\n};\n",
        ),
        ("a::y", "pub mod z;\nuse super::Shared;\n"),
        ("a::y::z", "fn h() { super::super::x::X::new(); }\n"),
        ("b", "use crate::a::x::X;\n"),
    ]);
    let cycles = folder_cycles(&sources);
    assert_eq!(cycles.len(), 1, "{cycles:?}");
    assert!(cycles[0].starts_with("src/a: x → y → x"), "{}", cycles[0]);
    assert!(cycles[0].contains("a::x:3 names a::y::g"), "{}", cycles[0]);
    assert!(
        cycles[0].contains("a::y::z:1 names a::x::X::new"),
        "{}",
        cycles[0]
    );
    // Without the way back there is no cycle.
    let acyclic = synthetic(&[
        (
            "a::x",
            "use crate::{\n    a::{\n        y::g,\n    },\n};\n",
        ),
        ("a::y", "use super::Shared;\n"),
    ]);
    assert!(folder_cycles(&acyclic).is_empty());
}

#[test]
fn every_layer_is_in_the_readme() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    for (m, _) in LAYERS {
        let exists = src.join(format!("{m}.rs")).exists() || src.join(m).is_dir();
        if exists {
            assert!(
                readme.contains(&format!("`src/{m}")),
                "README layout table lacks src/{m}"
            );
        }
    }
}

//! No two modules of the crate import each other: neither two top-level
//! modules (`case`, `structure`, `result`, …, and `lib.rs`) nor two files;
//! and the top-level modules import each other in no loop at all. The
//! layering in README.md ("Layout") and `src/lib.rs` is only a claim unless
//! something checks it; this test reads `src/` as text, so it needs nothing
//! but the standard library.
//!
//! What counts as an import of file A by file B: every path in B's code (not
//! its comments or strings) that names something of the crate — `use`
//! declarations (with their `{…}` groups expanded), and paths written inline
//! that start with `crate::`, `super::`, `self::` or a child module of the
//! current module. A path resolves to the deepest file that exists along it
//! (`crate::structure::Airflow` is in `src/structure/mod.rs`,
//! `crate::case::limits::MAX_MODES` in `src/case/limits.rs`). `mod x;`
//! declarations are not imports; `pub use` re-exports are. Inline modules
//! (`mod tests { use super::*; }`) are tracked, so their `super` is the file
//! itself. `src/bin/` is another crate and is left out.
//!
//! So a module's `mod.rs` may re-export or call its files, or define what
//! they use, not both: the types its files share live in a file of their
//! own (`case/types.rs`, `derivatives/values.rs`, `structure/groups.rs`,
//! `uncertainty/model.rs`, …).
//!
//! `detects_a_planted_cycle` runs the same reader on a small tree written to
//! a temporary directory, so the check is shown to fail when it should.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Colons,
    Open,
    Close,
    Semi,
    Other(char),
}

/// Tokens of Rust source with their line numbers; comments, strings, char
/// literals and numbers are skipped.
fn lex(src: &str) -> Vec<(Tok, usize)> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0usize, 1usize);
    let at = |k: usize| c.get(k).copied().unwrap_or('\0');
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && at(i + 1) == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            }
        } else if ch == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                if at(i) == '\n' {
                    line += 1;
                }
                i += 1;
            }
            i += 1;
        } else if ch == '\'' {
            if at(i + 1) == '\\' {
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if at(i + 2) == '\'' {
                i += 3;
            } else {
                // a lifetime
                i += 1;
            }
        } else if ch.is_ascii_digit() {
            while i < c.len() && (c[i].is_ascii_alphanumeric() || c[i] == '_' || c[i] == '.') {
                i += 1;
            }
        } else if ch.is_alphabetic() || ch == '_' {
            let start = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            let word: String = c[start..i].iter().collect();
            if (word == "r" || word == "br") && (at(i) == '#' || at(i) == '"') {
                // raw string r#"…"#
                let mut hashes = 0;
                while at(i) == '#' {
                    hashes += 1;
                    i += 1;
                }
                i += 1;
                loop {
                    if i >= c.len() {
                        break;
                    }
                    if c[i] == '"' && (1..=hashes).all(|k| at(i + k) == '#') {
                        i += 1 + hashes;
                        break;
                    }
                    if c[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            } else if word == "b" && (at(i) == '"' || at(i) == '\'') {
                // b"…" and b'…': the next round reads the literal
            } else {
                out.push((Tok::Ident(word), line));
            }
        } else if ch == ':' && at(i + 1) == ':' {
            out.push((Tok::Colons, line));
            i += 2;
        } else {
            out.push((
                match ch {
                    '{' => Tok::Open,
                    '}' => Tok::Close,
                    ';' => Tok::Semi,
                    other => Tok::Other(other),
                },
                line,
            ));
            i += 1;
        }
    }
    out
}

/// One `use` tree from token `*i`, expanded into full paths (segments as
/// written; `self` in the middle of a group means the group's prefix).
fn use_tree(t: &[(Tok, usize)], i: &mut usize, prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    let mut path = prefix;
    while *i < t.len() {
        match &t[*i].0 {
            Tok::Ident(s) if s == "as" => {
                *i += 2;
                break;
            }
            Tok::Ident(s) => {
                path.push(s.clone());
                *i += 1;
            }
            Tok::Colons => *i += 1,
            Tok::Open => {
                *i += 1;
                loop {
                    if *i >= t.len() {
                        return;
                    }
                    match &t[*i].0 {
                        Tok::Close => {
                            *i += 1;
                            return;
                        }
                        Tok::Other(',') => *i += 1,
                        _ => use_tree(t, i, path.clone(), out),
                    }
                }
            }
            Tok::Other('*') => {
                *i += 1;
                break;
            }
            _ => break,
        }
    }
    out.push(path);
}

/// A path as written, where it was written (module path of the enclosing
/// module, inline ones included) and its line.
struct Reference {
    segments: Vec<String>,
    module: Vec<String>,
    line: usize,
}

/// Every path of the crate that `tokens` (of a file of module `module`)
/// writes; `children` tells whether a name is a child module (file) of a
/// module, so that `child::item` and `use child::item` count.
fn references(
    tokens: &[(Tok, usize)],
    module: &[String],
    is_child: &dyn Fn(&[String], &str) -> bool,
) -> Vec<Reference> {
    let mut out = Vec::new();
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let mut pending_mod: Option<String> = None;
    let current = |inline: &[(String, usize)]| -> Vec<String> {
        let mut m = module.to_vec();
        m.extend(inline.iter().map(|(n, _)| n.clone()));
        m
    };
    let mut i = 0;
    while i < tokens.len() {
        let (tok, line) = (&tokens[i].0, tokens[i].1);
        let next = tokens.get(i + 1).map(|t| &t.0);
        let prev_colons = i > 0 && tokens[i - 1].0 == Tok::Colons;
        match tok {
            Tok::Open => {
                depth += 1;
                if let Some(name) = pending_mod.take() {
                    inline.push((name, depth));
                }
                i += 1;
            }
            Tok::Close => {
                if inline.last().is_some_and(|(_, d)| *d == depth) {
                    inline.pop();
                }
                depth = depth.saturating_sub(1);
                i += 1;
            }
            Tok::Semi => {
                pending_mod = None;
                i += 1;
            }
            Tok::Ident(w) if w == "mod" => {
                if let Some(Tok::Ident(name)) = next {
                    pending_mod = Some(name.clone());
                }
                i += 2;
            }
            Tok::Ident(w) if w == "use" => {
                i += 1;
                let mut paths = Vec::new();
                use_tree(tokens, &mut i, Vec::new(), &mut paths);
                let here = current(&inline);
                for segments in paths {
                    out.push(Reference {
                        segments,
                        module: here.clone(),
                        line,
                    });
                }
            }
            Tok::Ident(w) if !prev_colons && next == Some(&Tok::Colons) => {
                let here = current(&inline);
                let internal = w == "crate" || w == "super" || w == "self" || is_child(&here, w);
                let mut segments = vec![w.clone()];
                i += 1;
                while i + 1 < tokens.len() && tokens[i].0 == Tok::Colons {
                    match &tokens[i + 1].0 {
                        Tok::Ident(s) => {
                            segments.push(s.clone());
                            i += 2;
                        }
                        _ => break,
                    }
                }
                if internal {
                    out.push(Reference {
                        segments,
                        module: here,
                        line,
                    });
                }
            }
            _ => i += 1,
        }
    }
    out
}

/// The absolute module path a reference names, or None when it leaves the
/// crate (`std::…`, `serde_json::…`).
fn absolute(r: &Reference, is_child: &dyn Fn(&[String], &str) -> bool) -> Option<Vec<String>> {
    let mut segs = r.segments.iter();
    let first = segs.next()?;
    let mut path: Vec<String> = match first.as_str() {
        "crate" => Vec::new(),
        "self" => r.module.clone(),
        "super" => {
            let mut m = r.module.clone();
            m.pop();
            m
        }
        child if is_child(&r.module, child) => {
            let mut m = r.module.clone();
            m.push(child.to_string());
            m
        }
        _ => return None,
    };
    for s in segs {
        match s.as_str() {
            "super" => {
                path.pop();
            }
            "self" => {}
            _ => path.push(s.clone()),
        }
    }
    Some(path)
}

/// The crate's files: module path → file (relative to `src`).
fn files(src: &Path) -> BTreeMap<Vec<String>, PathBuf> {
    fn walk(dir: &Path, src: &Path, out: &mut BTreeMap<Vec<String>, PathBuf>) {
        let mut entries: Vec<_> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            let rel = p.strip_prefix(src).unwrap().to_path_buf();
            if p.is_dir() {
                if rel != Path::new("bin") {
                    walk(&p, src, out);
                }
            } else if p.extension().is_some_and(|e| e == "rs") {
                let mut module: Vec<String> = rel
                    .with_extension("")
                    .iter()
                    .map(|s| s.to_string_lossy().into_owned())
                    .collect();
                if module.last().is_some_and(|l| l == "mod") || module == ["lib"] {
                    module.pop();
                }
                out.insert(module, rel);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(src, src, &mut out);
    out
}

/// Who imports whom: (importing file, imported file) → the first line of
/// the importer that does it.
fn file_edges(src: &Path) -> BTreeMap<(PathBuf, PathBuf), usize> {
    let files = files(src);
    let is_child = |m: &[String], name: &str| {
        let mut p = m.to_vec();
        p.push(name.to_string());
        files.contains_key(&p)
    };
    let mut edges = BTreeMap::new();
    for (module, file) in &files {
        let text = fs::read_to_string(src.join(file)).unwrap();
        for r in references(&lex(&text), module, &is_child) {
            let Some(path) = absolute(&r, &is_child) else {
                continue;
            };
            // the deepest file along the path
            let target = (0..=path.len())
                .rev()
                .find_map(|n| files.get(&path[..n]))
                .unwrap();
            if target != file {
                edges
                    .entry((file.clone(), target.clone()))
                    .or_insert(r.line);
            }
        }
    }
    edges
}

/// A file's top-level module: its first path component, `lib` for lib.rs.
fn top(file: &Path) -> String {
    let first = file.iter().next().unwrap().to_string_lossy();
    first.trim_end_matches(".rs").to_string()
}

/// Pairs (a, b) with a < b that import each other, with the evidence.
fn mutual<K: Ord + Clone + std::fmt::Debug>(edges: &BTreeMap<(K, K), String>) -> Vec<String> {
    edges
        .iter()
        .filter(|((a, b), _)| a < b)
        .filter_map(|((a, b), why)| {
            edges
                .get(&(b.clone(), a.clone()))
                .map(|back| format!("{a:?} ↔ {b:?}: {why}; {back}"))
        })
        .collect()
}

/// Every mutual import of the tree at `src`: between files, and between
/// top-level modules.
fn cycles(src: &Path) -> (Vec<String>, Vec<String>) {
    let edges = file_edges(src);
    let by_file: BTreeMap<(PathBuf, PathBuf), String> = edges
        .iter()
        .map(|((a, b), line)| {
            (
                (a.clone(), b.clone()),
                format!("{}:{line} imports {}", a.display(), b.display()),
            )
        })
        .collect();
    let mut by_top: BTreeMap<(String, String), String> = BTreeMap::new();
    for ((a, b), line) in &edges {
        let (ta, tb) = (top(a), top(b));
        if ta != tb {
            by_top
                .entry((ta, tb))
                .or_insert_with(|| format!("{}:{line} imports {}", a.display(), b.display()));
        }
    }
    (mutual(&by_file), mutual(&by_top))
}

/// A cycle of any length among the top-level modules, if there is one: the
/// modules along it, the first repeated at the end.
fn top_level_cycle(edges: &BTreeMap<(PathBuf, PathBuf), usize>) -> Option<Vec<String>> {
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (a, b) in edges.keys() {
        let (ta, tb) = (top(a), top(b));
        if ta != tb {
            graph.entry(ta).or_default().insert(tb);
        }
    }
    fn visit(
        n: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        done: &mut BTreeSet<String>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = path.iter().position(|m| m == n) {
            let mut cycle = path[i..].to_vec();
            cycle.push(n.to_string());
            return Some(cycle);
        }
        if done.contains(n) {
            return None;
        }
        path.push(n.to_string());
        for m in graph.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, graph, done, path) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(n.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|n| visit(n, &graph, &mut done, &mut Vec::new()))
}

#[test]
fn no_two_modules_import_each_other() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let edges = file_edges(&src);
    // the reader sees the crate: imports any reader must find
    let tops: BTreeSet<(String, String)> = edges.keys().map(|(a, b)| (top(a), top(b))).collect();
    for (a, b) in [
        ("analysis", "case"),
        ("lib", "analysis"),
        ("structure", "aero"),
    ] {
        assert!(
            tops.contains(&(a.to_string(), b.to_string())),
            "the reader missed {a} → {b}"
        );
    }
    assert!(edges.len() > 200, "only {} imports found", edges.len());
    let (files, modules) = cycles(&src);
    assert!(
        modules.is_empty(),
        "top-level modules that import each other:\n{}",
        modules.join("\n")
    );
    assert!(
        files.is_empty(),
        "files that import each other:\n{}",
        files.join("\n")
    );
    // nor in a longer loop: the top-level modules are layered
    let cycle = top_level_cycle(&edges);
    assert!(cycle.is_none(), "top-level modules in a cycle: {cycle:?}");
}

#[test]
fn detects_a_planted_cycle() {
    let dir = std::env::temp_dir().join(format!("pkflutter-cycles-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    let write = |rel: &str, text: &str| {
        let p = dir.join(rel);
        fs::create_dir_all(p.parent().unwrap()).unwrap();
        fs::write(p, text).unwrap();
    };
    write("lib.rs", "pub mod a;\npub mod b;\npub mod c;\n");
    write("a/mod.rs", "pub mod inner;\npub mod other;\n");
    // a/inner.rs → b (a `use` group); b → a/inner.rs (an inline path)
    write(
        "a/inner.rs",
        "use crate::{b::Thing, c};\n#[cfg(test)]\nmod tests {\n    use super::*;\n}\n",
    );
    write(
        "b.rs",
        "pub struct Thing;\nfn f() { crate::a::inner::g(); }\n",
    );
    // files within a: other ↔ a/mod.rs through super:: and a child path;
    // comments and strings are not imports
    write(
        "a/other.rs",
        "// use crate::c;\nconst S: &str = \"crate::c::X\";\nfn h() { super::f() }\n",
    );
    write(
        "a/mod.rs",
        "pub mod inner;\npub mod other;\nfn f() {}\nfn k() { other::h() }\n",
    );
    write("c.rs", "pub fn x() {}\n");
    let (files, modules) = cycles(&dir);
    assert!(top_level_cycle(&file_edges(&dir)).is_some());
    // a loop of three, no pair: c → d → e → c
    write("c.rs", "pub fn x() { crate::d::y() }\n");
    write("d.rs", "use crate::e::z;\npub fn y() { z() }\n");
    write("e.rs", "pub fn z() { super::c::x() }\n");
    write(
        "lib.rs",
        "pub mod a;\npub mod b;\npub mod c;\npub mod d;\npub mod e;\n",
    );
    write("b.rs", "pub struct Thing;\n");
    let loop3 = top_level_cycle(&file_edges(&dir));
    let _ = fs::remove_dir_all(&dir);
    assert_eq!(
        loop3,
        Some(["c", "d", "e", "c"].map(String::from).to_vec()),
        "no pair, but a loop"
    );
    assert_eq!(modules.len(), 1, "{modules:?}");
    assert!(modules[0].starts_with("\"a\" ↔ \"b\""), "{modules:?}");
    assert_eq!(files.len(), 2, "{files:?}");
    assert!(files
        .iter()
        .any(|f| f.contains("a/mod.rs") && f.contains("a/other.rs")));
    assert!(files
        .iter()
        .any(|f| f.contains("a/inner.rs") && f.contains("b.rs")));
}

//! The import graph of the library's sources: every `crate::` and `super::`
//! path in code (not comments, not test modules) points down the declared
//! layer order, never up or sideways, so there is no cycle between units;
//! and no two sibling files import each other (directly or round a loop).
//!
//! `cargo test -p brushfire --test layers -- --nocapture` prints the graph.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The units, bottom first: each may use only units listed before it. A
/// unit is a module path; a file belongs to the longest unit that prefixes
/// its module path.
const LAYERS: &[&str] = &[
    "par",
    "exact",
    "ids",
    "seeded",
    "csr",
    "sparse",
    "error",
    "frame",
    "cells",
    "topology",
    "shapes",
    "io",
    "walls",
    "fire",
    "complex",
    "reduce",
    "validate",
    "search",
    "pipeline",
    "hex",
    "param",
    "render",
    "io::write",
    "view",
    "hexmesh",
    "tmesh",
    "stats",
    "api",
    "generate",
    "lib",
];

/// A source file's module path (`validate::arcs`, `io::write`, `lib`).
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

/// The unit a module path belongs to.
fn unit_of(module: &[String]) -> &'static str {
    LAYERS
        .iter()
        .copied()
        .filter(|u| {
            let u: Vec<&str> = u.split("::").collect();
            u.len() <= module.len() && u.iter().zip(module).all(|(a, b)| *a == b)
        })
        .max_by_key(|u| u.len())
        .unwrap_or_else(|| panic!("module {} is in no declared unit", module.join("::")))
}

/// The code of a file: comments dropped, and everything from a
/// `#[cfg(test)]` module on (test modules may use anything).
fn code(text: &str) -> String {
    let mut out = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        let t = line.trim_start();
        if t.starts_with("#[cfg(test)]")
            && lines
                .peek()
                .is_some_and(|next| module_name(next.trim_start()).is_some())
        {
            break;
        }
        if t.starts_with("//") {
            continue;
        }
        out.push_str(line.split(" // ").next().unwrap_or(line));
        out.push('\n');
    }
    out
}

/// The module paths a file's code names: `crate::a::b…` and `super::…`
/// (resolved against the file's module), each cut to its module part as
/// far as files go.
fn references(module: &[String], code: &str, modules: &BTreeSet<Vec<String>>) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let words = |s: &str| -> Vec<String> {
        s.split("::")
            .map(|w| {
                w.chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect::<String>()
            })
            .take_while(|w| !w.is_empty())
            .collect()
    };
    for (i, _) in code.match_indices("crate::") {
        if code[..i].ends_with('$')
            || code[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_')
        {
            continue;
        }
        out.push(words(&code[i + "crate::".len()..]));
    }
    for (i, _) in code.match_indices("super::") {
        if code[..i].ends_with("::") {
            continue;
        }
        // `super` of a file `a/b.rs` (module a::b) is `a`; chains go further.
        let mut base: Vec<String> = module.to_vec();
        let mut rest = &code[i..];
        while let Some(r) = rest.strip_prefix("super::") {
            base.pop();
            rest = r;
        }
        base.extend(words(rest));
        out.push(base);
    }
    // Cut each path to the longest prefix that is a module with a file.
    out.into_iter()
        .map(|p| {
            (0..=p.len())
                .rev()
                .map(|k| p[..k].to_vec())
                .find(|q| modules.contains(q))
                .unwrap_or_default()
        })
        .collect()
}

/// What follows `mod ` in a module declaration, of any visibility.
fn module_name(line: &str) -> Option<&str> {
    ["mod ", "pub(crate) mod ", "pub(super) mod ", "pub mod "]
        .iter()
        .find_map(|p| line.strip_prefix(p))
}

/// The modules a file declares as test modules (`#[cfg(test)]` before
/// `mod name;`), as module paths below `module`.
fn test_modules(module: &[String], text: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut lines = text.lines().map(str::trim).peekable();
    while let Some(line) = lines.next() {
        if line != "#[cfg(test)]" {
            continue;
        }
        let Some(next) = lines.peek() else { break };
        if let Some(name) = module_name(next).and_then(|n| n.strip_suffix(';')) {
            let mut m = module.to_vec();
            m.push(name.to_string());
            out.push(m);
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn the_import_graph_points_down_the_layers_and_has_no_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    // Test modules (any file declared under `#[cfg(test)]`, the crate's own
    // test tree among them) may use anything.
    let mut tests: Vec<Vec<String>> = Vec::new();
    for f in &files {
        let mut m = module_of(&src, f);
        if m == ["lib"] {
            m.clear();
        }
        tests.extend(test_modules(&m, &std::fs::read_to_string(f).unwrap()));
    }
    files.retain(|f| {
        let m = module_of(&src, f);
        !tests.iter().any(|t| m.starts_with(t))
    });
    let modules: BTreeSet<Vec<String>> = files
        .iter()
        .map(|f| {
            let m = module_of(&src, f);
            if m == ["lib"] {
                Vec::new()
            } else {
                m
            }
        })
        .collect();
    let rank = |u: &str| LAYERS.iter().position(|x| *x == u).unwrap();
    let mut unit_edges: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    let mut file_edges: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    let mut upward = Vec::new();
    for f in &files {
        let mut module = module_of(&src, f);
        if module == ["lib"] {
            module.clear();
        }
        let from = if module.is_empty() {
            "lib"
        } else {
            unit_of(&module)
        };
        let text = std::fs::read_to_string(f).unwrap();
        for target in references(&module, &code(&text), &modules) {
            let to = if target.is_empty() {
                "lib"
            } else {
                unit_of(&target)
            };
            if to == "lib" || target == module {
                continue;
            }
            if to != from {
                unit_edges.entry(from).or_default().insert(to);
                if rank(to) > rank(from) {
                    upward.push(format!("{} → {}", module.join("::"), target.join("::")));
                }
            }
            // Sibling files: neither is an ancestor of the other.
            let related = target.starts_with(&module) || module.starts_with(&target);
            if !related {
                file_edges.entry(module.clone()).or_default().insert(target);
            }
        }
    }
    println!("units, bottom first, each with the units it imports:");
    for u in LAYERS {
        let deps: Vec<&str> = unit_edges
            .get(u)
            .map(|d| d.iter().copied().collect())
            .unwrap_or_default();
        println!("  {u:<10} → {}", deps.join(", "));
    }
    assert!(
        upward.is_empty(),
        "imports that point up the layers:\n{}",
        upward.join("\n")
    );
    // No cycle among files (ancestors aside): depth-first search.
    fn visit(
        n: &Vec<String>,
        edges: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        state: &mut BTreeMap<Vec<String>, u8>,
        path: &mut Vec<Vec<String>>,
    ) -> Option<Vec<Vec<String>>> {
        match state.get(n) {
            Some(1) => {
                let start = path.iter().position(|p| p == n).unwrap();
                let mut cycle = path[start..].to_vec();
                cycle.push(n.clone());
                return Some(cycle);
            }
            Some(_) => return None,
            None => {}
        }
        state.insert(n.clone(), 1);
        path.push(n.clone());
        for m in edges.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, edges, state, path) {
                return Some(c);
            }
        }
        path.pop();
        state.insert(n.clone(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in file_edges.keys() {
        if let Some(cycle) = visit(n, &file_edges, &mut state, &mut Vec::new()) {
            let names: Vec<String> = cycle.iter().map(|m| m.join("::")).collect();
            panic!("a cycle of imports: {}", names.join(" → "));
        }
    }
    println!(
        "{} files, {} file-level edges between non-nested modules: no upward edge, no cycle",
        files.len(),
        file_edges.values().map(BTreeSet::len).sum::<usize>()
    );
}

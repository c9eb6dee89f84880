//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use brushfire::{run, Complexes, Input, Options};

/// The dev data folder: `$BRUSHFIRE_DATA`, else `../shared/data` beside the
/// repository. Tests that need it are `#[ignore = "needs dev data"]` (`.ci/run`
/// runs them): run without it, they fail rather than pass unseen.
pub fn data_dir() -> PathBuf {
    let dir = match std::env::var_os("BRUSHFIRE_DATA") {
        Some(d) => PathBuf::from(d),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"),
    };
    assert!(
        dir.join("MANIFEST.tsv").is_file(),
        "no dev data at {} (set BRUSHFIRE_DATA)",
        dir.display()
    );
    dir
}

/// Every file below `dir` whose extension is one of `extensions`, in
/// sorted path order (folders included, `negative/` ones too).
pub fn files_below(dir: &Path, extensions: &[&str]) -> Vec<PathBuf> {
    let mut out = Vec::new();
    collect(dir, extensions, &mut out);
    out
}

fn collect(dir: &Path, extensions: &[&str], out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            collect(&p, extensions, out);
        } else if p
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| extensions.contains(&e))
        {
            out.push(p);
        }
    }
}

/// All five complexes.
pub fn all_five() -> Options {
    Options {
        base_complex: true,
        ..Options::default()
    }
}

/// Run all five complexes (validated by the pipeline) and check the
/// invariants every run must keep.
pub fn run_checked(input: &Input) -> Complexes {
    let out = run(input, &all_five()).unwrap_or_else(|e| panic!("{}: {e}", input.name()));
    assert!(
        out.bc().is_some(),
        "{}: base complex computed",
        input.name()
    );
    out.check_invariants(false).unwrap();
    out
}

/// Block counts: BC, BC⁻, raw, MC⁺, MC.
pub fn counts(c: &Complexes) -> [usize; 5] {
    let b = &c.statistics().blocks;
    [
        b.bc.expect("base complex"),
        b.bc_reduced.expect("reduced base complex"),
        b.raw,
        b.mc_plus,
        b.mc,
    ]
}

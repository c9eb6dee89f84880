//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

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

//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

use brushfire::hex::{self, HexMesh};
use brushfire::pipeline::{Complexes, Options};
use brushfire::reduce::{removable_walls, ReductionRule};

/// The dev data folder: `$BRUSHFIRE_DATA`, else `../shared/data` beside the
/// repository. `None` (after saying so) when it is absent.
pub fn data_dir(test: &str) -> Option<PathBuf> {
    let dir = match std::env::var_os("BRUSHFIRE_DATA") {
        Some(d) => PathBuf::from(d),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"),
    };
    if dir.join("MANIFEST.tsv").is_file() {
        Some(dir)
    } else {
        eprintln!(
            "{test}: skipped, no dev data at {} (set BRUSHFIRE_DATA)",
            dir.display()
        );
        None
    }
}

/// Run all five complexes (validated by the pipeline) and check the
/// invariants every run must keep.
pub fn run_checked(mesh: &HexMesh) -> Complexes {
    let out = hex::run(
        mesh,
        &Options {
            base_complex: true,
            ..Options::default()
        },
    )
    .unwrap_or_else(|e| panic!("{}: {e}", mesh.path().display()));
    check_invariants(&out, &mesh.path().display().to_string());
    out
}

/// MC ≤ MC⁺ ≤ raw, BC⁻ ≤ BC, raw ≤ BC without torus cuts, and the reduced
/// complexes irreducible under their rules.
pub fn check_invariants(c: &Complexes, name: &str) {
    assert!(
        c.bc.is_some() && c.bc_reduced.is_some(),
        "{name}: base complex computed"
    );
    check_invariants_param(c, name);
}

/// As [`check_invariants`], where the base complex may be missing (a
/// parametrization's base-complex fire may exceed the tet limit).
pub fn check_invariants_param(c: &Complexes, name: &str) {
    check_invariants_with(c, name, false);
}

/// As [`check_invariants`], for complexes reduced without making any block
/// meet itself (`Options::split_self_adjacent`).
pub fn check_invariants_kept_apart(c: &Complexes, name: &str) {
    assert!(
        c.bc.is_some() && c.bc_reduced.is_some(),
        "{name}: base complex computed"
    );
    check_invariants_with(c, name, true);
}

fn check_invariants_with(c: &Complexes, name: &str, keep_apart: bool) {
    let [raw, plus, mc] = [&c.raw, &c.mc_plus, &c.mc].map(|x| x.blocks.len());
    assert!(
        mc <= plus && plus <= raw,
        "{name}: MC {mc} ≤ MC+ {plus} ≤ raw {raw}"
    );
    if let (Some(bc), Some(bcr)) = (&c.bc, &c.bc_reduced) {
        let (b, br) = (bc.blocks.len(), bcr.blocks.len());
        assert!(br <= b, "{name}: BC- {br} ≤ BC {b}");
        if c.raw.torus_splits == 0 && bc.torus_splits == 0 {
            assert!(raw <= b, "{name}: raw {raw} ≤ BC {b}");
        }
        assert!(
            removable_walls(bcr, ReductionRule::Full, keep_apart).is_empty(),
            "{name}: BC- irreducible"
        );
    }
    assert!(
        removable_walls(&c.mc, ReductionRule::Full, keep_apart).is_empty(),
        "{name}: MC irreducible"
    );
    assert!(
        removable_walls(&c.mc_plus, ReductionRule::KeepSingularWalls, keep_apart).is_empty(),
        "{name}: MC+ irreducible"
    );
}

/// Block counts: BC, BC⁻, raw, MC⁺, MC.
pub fn counts(c: &Complexes) -> [usize; 5] {
    [
        c.bc.as_ref().expect("base complex").blocks.len(),
        c.bc_reduced
            .as_ref()
            .expect("reduced base complex")
            .blocks
            .len(),
        c.raw.blocks.len(),
        c.mc_plus.blocks.len(),
        c.mc.blocks.len(),
    ]
}

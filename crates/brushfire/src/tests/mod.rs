//! End-to-end tests that look inside the complexes and the tet arena (the
//! integration tests beside the crate use only its public API).

mod hexmesh_check;
mod hexmesh_dataset;
mod hexmesh_smooth;
mod hexmesh_write;
mod param;
mod render;
mod renumber;
mod sanitize;
mod serial;
mod synthetic;
mod validator;

use crate::complex::Complex;
use crate::hex::HexMesh;
use crate::pipeline::{Options, Run};

/// All five complexes.
pub(crate) fn all_five() -> Options {
    Options {
        base_complex: true,
        ..Options::default()
    }
}

impl<M> Run<M> {
    /// The base complex, when computed.
    pub(crate) fn bc(&self) -> Option<&Complex> {
        self.base.as_ref().map(|b| &b.1)
    }

    /// The reduced base complex, when computed.
    pub(crate) fn bc_reduced(&self) -> Option<&Complex> {
        self.base.as_ref().map(|b| &b.2)
    }

    /// Check the invariants every run keeps (see [`crate::api::invariants`]).
    pub(crate) fn check_invariants(&self, name: &str, keep_apart: bool) {
        let base = self.base.as_ref().map(|b| (&b.1, &b.2));
        crate::api::invariants::check(
            name,
            [&self.raw, &self.mc_plus, &self.mc],
            base,
            crate::McPlusRule::Arc,
            keep_apart,
        )
        .unwrap();
    }
}

/// Run all five complexes of a hex mesh (validated by the pipeline) and
/// check the invariants.
pub(crate) fn run_checked(mesh: &HexMesh) -> Run<&HexMesh> {
    let out = crate::pipeline::run(mesh, &all_five())
        .unwrap_or_else(|e| panic!("{}: {e}", mesh.path().display()));
    assert!(out.base.is_some(), "base complex computed");
    out.check_invariants(&mesh.path().display().to_string(), false);
    out
}

/// The dev data folder: `$BRUSHFIRE_DATA`, else `../shared/data` beside the
/// repository. Tests that need it are `#[ignore = "needs dev data"]`: run
/// without it, they fail rather than pass unseen.
pub(crate) fn data_dir() -> std::path::PathBuf {
    let dir = match std::env::var_os("BRUSHFIRE_DATA") {
        Some(d) => std::path::PathBuf::from(d),
        None => std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"),
    };
    assert!(
        dir.join("MANIFEST.tsv").is_file(),
        "no dev data at {} (set BRUSHFIRE_DATA)",
        dir.display()
    );
    dir
}

/// Block counts: BC, BC⁻, raw, MC⁺, MC.
pub(crate) fn counts<M>(c: &Run<M>) -> [usize; 5] {
    [
        c.bc().expect("base complex").blocks.len(),
        c.bc_reduced().expect("reduced base complex").blocks.len(),
        c.raw.blocks.len(),
        c.mc_plus.blocks.len(),
        c.mc.blocks.len(),
    ]
}

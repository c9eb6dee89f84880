//! What every run must keep, checked from the outside (for tests).

use super::run::Complexes;
use crate::reduce::{removable_walls, ReductionRule};

/// MC ≤ MC⁺ ≤ raw, BC⁻ ≤ BC, raw ≤ BC without torus cuts, and the reduced
/// complexes irreducible under their rules (with `keep_apart`, under the
/// rule that no removal makes a block meet itself).
pub(super) fn check(c: &Complexes, keep_apart: bool) -> Result<(), String> {
    let name = c.input().name();
    let [raw, plus, mc] = [c.raw(), c.mc_plus(), c.mc()].map(|x| x.complex().blocks.len());
    if !(mc <= plus && plus <= raw) {
        return Err(format!("{name}: MC {mc} ≤ MC+ {plus} ≤ raw {raw} fails"));
    }
    if let (Some(bc), Some(bcr)) = (c.bc(), c.bc_reduced()) {
        let (bc, bcr) = (bc.complex(), bcr.complex());
        let (b, br) = (bc.blocks.len(), bcr.blocks.len());
        if br > b {
            return Err(format!("{name}: BC- {br} > BC {b}"));
        }
        if c.raw().complex().torus_splits == 0 && bc.torus_splits == 0 && raw > b {
            return Err(format!("{name}: raw {raw} > BC {b}"));
        }
        if !removable_walls(bcr, ReductionRule::Full, keep_apart).is_empty() {
            return Err(format!("{name}: BC- is reducible"));
        }
    }
    let irreducible = |x: super::MeshComplex<'_>, rule| {
        removable_walls(x.complex(), rule, keep_apart).is_empty()
    };
    if !irreducible(c.mc(), ReductionRule::Full) {
        return Err(format!("{name}: MC is reducible"));
    }
    if !irreducible(c.mc_plus(), ReductionRule::KeepSingularWalls) {
        return Err(format!("{name}: MC+ is reducible"));
    }
    Ok(())
}

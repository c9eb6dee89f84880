//! What every run must keep, checked from the outside (for tests).

use crate::complex::Complex;
use crate::reduce::{removable_walls, McPlusRule, ReductionRule};

/// MC ≤ MC⁺ ≤ raw, BC⁻ ≤ BC, raw ≤ BC without torus cuts, and the reduced
/// complexes irreducible under their rules (the MC⁺ under `mc_plus_rule`) (with `keep_apart`, under the
/// rule that no removal makes a block meet itself).
pub(crate) fn check(
    name: &str,
    [raw, plus, mc]: [&Complex; 3],
    base: Option<(&Complex, &Complex)>,
    mc_plus_rule: McPlusRule,
    keep_apart: bool,
) -> Result<(), String> {
    let [r, p, m] = [raw, plus, mc].map(|x| x.blocks.len());
    if !(m <= p && p <= r) {
        return Err(format!("{name}: MC {m} ≤ MC+ {p} ≤ raw {r} fails"));
    }
    if let Some((bc, bcr)) = base {
        let (b, br) = (bc.blocks.len(), bcr.blocks.len());
        if br > b {
            return Err(format!("{name}: BC- {br} > BC {b}"));
        }
        if raw.torus_splits == 0 && bc.torus_splits == 0 && r > b {
            return Err(format!("{name}: raw {r} > BC {b}"));
        }
        if !removable_walls(bcr, ReductionRule::Full, keep_apart).is_empty() {
            return Err(format!("{name}: BC- is reducible"));
        }
    }
    if !removable_walls(mc, ReductionRule::Full, keep_apart).is_empty() {
        return Err(format!("{name}: MC is reducible"));
    }
    if !removable_walls(plus, ReductionRule::McPlus(mc_plus_rule), keep_apart).is_empty() {
        return Err(format!("{name}: MC+ is reducible"));
    }
    Ok(())
}

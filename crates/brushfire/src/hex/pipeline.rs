//! The hex pipeline: fires, torus cuts, discovery and reduction on a hex mesh.

use std::collections::HashMap;
use std::time::Instant;

use super::mesh::HexMesh;
use crate::cells::CellMesh;
use crate::complex::{Complex, ToroidalBlock};
use crate::error::InternalError;
use crate::fire::{FireRule, Ignition};
use crate::frame::Transition;
use crate::ids::{CellId, FacetId};
use crate::pipeline::{build_cutting_tori, reduce_base, reduce_both, Complexes, Options, Stages};
use crate::reduce::TieBreak;
use crate::walls::Walls;

/// Cut every toroidal block along a cross-section orthogonal to its winding
/// axis. A cut that reaches another torus of the same round through a flat
/// wall goes on through it, so that nested tori are cut in one plane and the
/// walls between them stay whole. Returns how many tori were cut.
fn cut_tori(
    mesh: &HexMesh,
    walls: &mut Walls,
    tori: &[ToroidalBlock],
) -> Result<usize, InternalError> {
    // Per cell: which torus it belongs to, and its chart there.
    let mut owner: HashMap<CellId, (usize, &Transition)> = HashMap::new();
    for (t, torus) in tori.iter().enumerate() {
        for (c, chart) in torus.cells.iter().zip(&torus.charts) {
            owner.insert(*c, (t, chart));
        }
    }
    let across_axis = |c: CellId, f: FacetId| -> Option<usize> {
        let &(t, chart) = owner.get(&c)?;
        let local = mesh.cell_facets(c).iter().position(|&g| g == f)?;
        let normal = mesh.half_facet_normal(mesh.half_facet(c, local))?;
        (chart.apply_dir(normal).axis() == tori[t].axis).then_some(t)
    };
    let mut cut = vec![false; tori.len()];
    for t in 0..tori.len() {
        if cut[t] {
            continue;
        }
        let seed = tori[t].cells.iter().find_map(|&c| {
            mesh.cell_facets(c)
                .iter()
                .copied()
                .find(|&f| !walls.is_tagged(f) && across_axis(c, f) == Some(t))
        });
        let seed = seed.ok_or_else(|| {
            InternalError::new(
                "torus splitting",
                format!(
                    "toroidal block {} has no facet across its axis",
                    tori[t].block
                ),
            )
        })?;
        let into_uncut_torus = |f: FacetId| {
            let [a, b] = mesh.facet_half_facets(f);
            [a, b].into_iter().flatten().all(|h| {
                let c = mesh.half_facet_cell(h);
                across_axis(c, f).is_some_and(|u| !cut[u])
            })
        };
        for f in mesh.burn_cut(walls, seed, into_uncut_torus) {
            for h in mesh.facet_half_facets(f).into_iter().flatten() {
                if let Some(&(u, _)) = owner.get(&mesh.half_facet_cell(h)) {
                    cut[u] = true;
                }
            }
        }
    }
    Ok(tori.len())
}

/// Burn, discover (cutting tori) and time it.
fn complex_of(
    mesh: &HexMesh,
    rule: FireRule,
    ignition: Ignition,
    split_self_adjacent: bool,
    stages: &mut Stages,
) -> Result<(Complex, Walls), InternalError> {
    let t = Instant::now();
    let mut walls = mesh.burn(rule, ignition);
    stages.trace += t.elapsed();
    let t = Instant::now();
    let complex = build_cutting_tori(mesh, &mut walls, split_self_adjacent, |w, tori| {
        cut_tori(mesh, w, tori)
    })?;
    stages.build += t.elapsed();
    Ok((complex, walls))
}

/// Compute the raw motorcycle complex, its reductions MC⁺ and MC, and (when
/// asked) the base complex and its reduction, validating each.
///
/// With `options.search`, the fire runs in both ignition orders and each
/// reduction tries every tie order; the raw complex, the MC⁺ and the MC
/// reported are each the smallest found (so the MC⁺ and MC may come from
/// different raw complexes).
pub fn run(mesh: &HexMesh, options: &Options) -> Result<Complexes, InternalError> {
    let mut stages = Stages::default();
    let ignitions: &[Ignition] = if options.search {
        &[Ignition::Forward, Ignition::Reverse]
    } else {
        &[Ignition::Forward]
    };
    let ties: &[TieBreak] = if options.search {
        &TieBreak::ALL
    } else {
        &[TieBreak::ReachLowId]
    };
    let mut raws = Vec::with_capacity(ignitions.len());
    for &ignition in ignitions {
        raws.push(complex_of(
            mesh,
            FireRule::Motorcycle,
            ignition,
            options.split_self_adjacent,
            &mut stages,
        )?);
    }
    let refs: Vec<(&Complex, &Walls)> = raws.iter().map(|(c, w)| (c, w)).collect();
    let (mc_plus, mc) = reduce_both(mesh, &refs, ties, options, &mut stages)?;
    let smallest = (0..raws.len())
        .min_by_key(|&i| raws[i].0.blocks.len())
        .expect("one fire at least");
    let (raw, fire) = raws.swap_remove(smallest);
    let (bc, bc_reduced) = if options.base_complex {
        let (bc, walls) = complex_of(
            mesh,
            FireRule::BaseComplex,
            Ignition::Forward,
            options.split_self_adjacent,
            &mut stages,
        )?;
        let bcr = reduce_base(mesh, &bc, &walls, ties, options, &mut stages)?;
        (Some(bc), Some(bcr))
    } else {
        (None, None)
    };
    Ok(Complexes {
        raw,
        mc_plus,
        mc,
        bc,
        bc_reduced,
        facets_tagged: fire.burnt_count(),
        stages,
    })
}

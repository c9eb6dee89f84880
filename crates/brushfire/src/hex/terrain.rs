//! A hex mesh as the pipeline's terrain: the fire of paper Alg. 1 burns its
//! facets, and a torus is cut by a confined fire through one of its cells.

use std::path::Path;

use rustc_hash::FxHashMap;

use super::mesh::HexMesh;
use crate::cells::CellMesh;
use crate::complex::ToroidalBlock;
use crate::error::InternalError;
use crate::fire::{FireRule, Ignition, SerialCount};
use crate::frame::Transition;
use crate::ids::{CellId, FacetId};
use crate::pipeline::Terrain;
use crate::walls::Walls;

impl Terrain for HexMesh {
    type Cells = HexMesh;
    type Mesh<'a> = &'a HexMesh;
    /// What a sparse serial fire did (nothing else is kept).
    type Fire<'a> = Option<SerialCount>;
    const REFINES: bool = false;

    fn path(&self) -> &Path {
        HexMesh::path(self)
    }

    fn burn(
        &self,
        rule: FireRule,
        ignition: Ignition,
        _max_cells: usize,
    ) -> Result<Option<(Option<SerialCount>, &HexMesh, Walls)>, InternalError> {
        if ignition == Ignition::Serial && rule == FireRule::Motorcycle {
            let (walls, count) = self.burn_serial();
            return Ok(Some((Some(count), self, walls)));
        }
        Ok(Some((None, self, HexMesh::burn(self, rule, ignition))))
    }

    fn before_parallel_fires(&self) {
        self.canonical();
    }

    fn serial_count(&self, fire: &Option<SerialCount>) -> Option<SerialCount> {
        *fire
    }

    fn cut_tori<'a>(
        &'a self,
        _fire: &mut Option<SerialCount>,
        _mesh: &mut &'a HexMesh,
        walls: &mut Walls,
        tori: &[ToroidalBlock],
    ) -> Result<usize, InternalError> {
        cut_tori(self, walls, tori)
    }
}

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
    let mut owner: FxHashMap<CellId, (usize, &Transition)> = FxHashMap::default();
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
        // The seed is the torus's facet across its axis of lowest canonical
        // rank, so that the cut does not depend on the mesh's numbering.
        let rank = &mesh.canonical().facet_rank;
        let tagged = &*walls;
        let seed = tori[t]
            .cells
            .iter()
            .flat_map(|&c| {
                mesh.cell_facets(c)
                    .iter()
                    .copied()
                    .filter(move |&f| !tagged.is_tagged(f) && across_axis(c, f) == Some(t))
            })
            .min_by_key(|f| rank[f.index()]);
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

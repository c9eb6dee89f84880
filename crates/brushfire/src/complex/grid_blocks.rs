//! Blocks developed in machine integers, for meshes whose charts are
//! integral ([`CellMesh::GRID_CHARTS`]: hex meshes). The same blocks,
//! charts, holonomy test and box check as [`super::blocks::develop`], on
//! [`GridTransition`]s, with the cells joined by a union-find over the
//! facets in memory order: no exact rational is made until the charts are
//! handed over.

use super::blocks::{facing, flood, off_face, torus, BlockCharts};
use super::union_find::Labelled;
use super::ToroidalBlock;
use crate::cells::CellMesh;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::GridTransition;
use crate::ids::{BlockId, CellId};
use crate::walls::Walls;

fn not_integral() -> InternalError {
    InternalError::new("discovery", "a mesh with grid charts gave no integer chart")
}

/// Develop each block's chart in integers: blocks numbered, and developed
/// from, their lowest cell in the canonical order, as
/// [`super::blocks::develop`] does, with the same charts.
///
/// Instead of a flood fill from each block's root, one pass over the facets
/// joins the cells across every untagged interior facet in a union-find
/// that keeps, per cell, the map into its set's representative (the facets
/// are read in memory order, which a breadth-first walk is not). A facet
/// closing a cycle whose maps disagree is holonomy: its block is a torus,
/// and is developed again by the flood fill, so that a torus's charts are
/// the ones a walk from its root gives (the torus cut reads them). In every
/// other block the development does not depend on the path, so the chart of
/// cell `c` is its map into the representative followed by the inverse of
/// the root's.
pub(super) fn develop<M: CellMesh>(mesh: &M, walls: &Walls) -> Result<BlockCharts, InternalError> {
    let nc = mesh.cell_count();
    let mut sets = Labelled::<GridTransition>::new(nc);
    // Representatives whose sets have holonomy.
    let mut winding = vec![false; nc];
    for f in 0..mesh.facet_count() {
        let f = crate::ids::FacetId::new(f);
        if walls.is_tagged(f) {
            continue;
        }
        let [Some(ha), Some(hb)] = mesh.facet_half_facets(f) else {
            continue;
        };
        let step = mesh.grid_transition(ha).ok_or_else(not_integral)?;
        let (a, b) = (mesh.half_facet_cell(ha), mesh.half_facet_cell(hb));
        if let Some(root) = sets.join(a.index(), b.index(), step) {
            winding[root] = true;
        }
    }
    // A set found winding may have been joined under another representative
    // since: carry the mark to the one it has now.
    for x in 0..nc {
        if winding[x] {
            let r = sets.find(x);
            winding[r] = true;
        }
    }
    let canonical = mesh.canonical();
    let mut cell_block = vec![BlockId(u32::MAX); nc];
    // Per representative: its block.
    let mut block_of = vec![u32::MAX; nc];
    // Per block: its root cell and whether it winds.
    let mut roots: Vec<(CellId, bool)> = Vec::new();
    for &c in &canonical.cells {
        let r = sets.find(c.index());
        if block_of[r] == u32::MAX {
            block_of[r] = roots.len() as u32;
            roots.push((c, winding[r]));
        }
        cell_block[c.index()] = BlockId(block_of[r]);
    }
    drop(block_of);
    drop(winding);
    let mut up = sets.into_labels();
    // `up[c]` is now cell c's map into its representative; a block's chart
    // is that followed by the inverse of its root's map.
    let root_inverse: Vec<GridTransition> = roots
        .iter()
        .map(|&(r, _)| up[r.index()].inverse())
        .collect();
    for (c, map) in up.iter_mut().enumerate() {
        *map = map.then(&root_inverse[cell_block[c].index()]);
    }
    let mut chart = up;
    let mut shapes = Vec::with_capacity(roots.len());
    let mut tori = Vec::new();
    let mut members: Vec<CellId> = Vec::new();
    let block_cells = crate::csr::Csr::build(
        roots.len(),
        (0..nc).map(|c| (cell_block[c].index(), c as u32)),
    );
    for (b, &(root, winds)) in roots.iter().enumerate() {
        let b = BlockId::new(b);
        if winds {
            let cells = block_cells.row(b.index());
            let torus = develop_torus(
                mesh,
                walls,
                root,
                cells,
                &mut cell_block,
                &mut members,
                &mut chart,
            )?;
            tori.push(torus);
            shapes.push((
                [Rational::ZERO, Rational::ZERO, Rational::ZERO],
                members.len(),
            ));
            continue;
        }
        members.clear();
        members.extend(block_cells.row(b.index()).iter().map(|&c| CellId(c)));
        let dims = normalize(mesh, walls, &members, &mut chart, b)?;
        shapes.push((
            dims.map(|x| Rational::from_int(i64::from(x))),
            members.len(),
        ));
    }
    drop(block_cells);
    Ok(BlockCharts {
        cell_block,
        cell_chart: super::CellCharts::integral(chart),
        shapes,
        tori,
    })
}

/// Develop the toroidal block of `root` (its cells `cells`) from `root` by
/// the flood fill (its cells into `members`, in the order reached), as
/// [`super::blocks::develop`] walks it, and describe it.
fn develop_torus<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    root: CellId,
    cells: &[u32],
    cell_block: &mut [BlockId],
    members: &mut Vec<CellId>,
    chart: &mut [GridTransition],
) -> Result<ToroidalBlock, InternalError> {
    let b = cell_block[root.index()];
    // The flood marks the cells it reaches: unmark the block's cells first.
    for &c in cells {
        cell_block[c as usize] = BlockId(u32::MAX);
    }
    chart[root.index()] = GridTransition::IDENTITY;
    let mut holonomy: Option<GridTransition> = None;
    flood(
        mesh,
        walls,
        root,
        b,
        cell_block,
        members,
        |c, h, _, d, new| {
            // Across from `d` into `c`: the inverse of the step out of
            // `c`, read from `c`'s own half-facets.
            let step = mesh.grid_transition(h).ok_or_else(not_integral)?.inverse();
            let via = step.then(&chart[c.index()]);
            if new {
                chart[d.index()] = via;
            } else if holonomy.is_none() && via != chart[d.index()] {
                holonomy = Some(chart[d.index()].inverse().then(&via));
            }
            Ok(())
        },
    )?;
    let h = holonomy.ok_or_else(|| {
        InternalError::new(
            "discovery",
            format!("block {b} winds in one development only"),
        )
    })?;
    torus(b, &h.to_exact(), members, mesh.canonical(), |c| {
        chart[c.index()].to_exact()
    })
}

/// [`super::blocks`]' normalization in integers: shift the block's box to
/// the origin, check that every boundary facet lies on the box face its
/// outward normal points to, and return the box's extent.
fn normalize<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    members: &[CellId],
    chart: &mut [GridTransition],
    b: BlockId,
) -> Result<[i32; 3], InternalError> {
    let mut lo = [i32::MAX; 3];
    let mut hi = [i32::MIN; 3];
    for &c in members {
        // The image of an axis-aligned box is the box of its two corners' images.
        let (mut own_lo, mut own_hi) = ([i32::MAX; 3], [i32::MIN; 3]);
        for k in 0..M::CORNERS_PER_CELL {
            let p = mesh.grid_corner_param(c, k).ok_or_else(not_integral)?;
            for i in 0..3 {
                own_lo[i] = own_lo[i].min(p[i]);
                own_hi[i] = own_hi[i].max(p[i]);
            }
        }
        for p in [own_lo, own_hi].map(|p| chart[c.index()].apply(p)) {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
    }
    for &c in members {
        check_faces(mesh, walls, c, chart[c.index()], [lo, hi], b)?;
    }
    let shift = lo.map(|x| -x);
    for &c in members {
        chart[c.index()] = chart[c.index()].shifted(shift);
    }
    Ok(std::array::from_fn(|i| hi[i] - lo[i]))
}

/// Check that each boundary facet of cell `c` (developed by `map`) lies on
/// the face of the box `[lo, hi]` its outward normal points to.
fn check_faces<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    c: CellId,
    map: GridTransition,
    [lo, hi]: [[i32; 3]; 2],
    b: BlockId,
) -> Result<(), InternalError> {
    for (local, &f) in mesh.cell_facets(c).iter().enumerate() {
        if !walls.is_tagged(f) {
            continue;
        }
        let (i, positive, corner) = facing(mesh, c, local, map.rotation, b)?;
        let x = map.apply(mesh.grid_corner_param(c, corner).ok_or_else(not_integral)?)[i];
        let face = if positive { hi[i] } else { lo[i] };
        if x != face {
            return Err(off_face(mesh, b, f, &x, i, &face));
        }
    }
    Ok(())
}

/// [`develop`]'s blocks for walls that tag exactly the facets of some of
/// `earlier`'s walls (checked; a reduction's), as unions of `earlier`'s
/// blocks: `None` when the tagging is another, or a union has holonomy or
/// is not a cuboid, for [`develop`] to decide and report.
///
/// The union-find holds the earlier blocks, each labelled by the map from
/// its chart into its representative's, and joins them across every facet
/// of every removed wall (a cycle whose maps disagree is holonomy). Earlier
/// blocks are numbered, and developed from, their lowest cell in the
/// canonical order, as [`develop`] numbers its blocks, so a union's root is
/// its lowest earlier block's root, whose chart there is a translation: a
/// union's chart is each earlier block's followed by its map into the
/// lowest one's, shifted to the box of the earlier boxes' images. Each
/// boundary facet is then checked on its box face, as [`normalize`] does,
/// except in an earlier block left alone, whose charts, box and (fewer)
/// boundary facets stay as they were checked.
pub(super) fn merge<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    earlier: &super::Complex,
) -> Option<BlockCharts> {
    let nc = mesh.cell_count();
    let old_chart = &earlier.cell_chart;
    if earlier.cell_block.len() != nc || old_chart.len() != nc || old_chart.grid(0).is_none() {
        return None;
    }
    let nb_old = earlier.blocks.len();
    let mut sets = Labelled::<GridTransition>::new(nb_old);
    let mut surviving_facets = 0;
    for wall in &earlier.walls {
        let alive = walls.is_tagged(*wall.facets.first()?);
        if wall.facets.iter().any(|&f| walls.is_tagged(f) != alive) {
            return None;
        }
        if alive {
            surviving_facets += wall.facets.len();
            continue;
        }
        for &f in &wall.facets {
            let [Some(ha), Some(hb)] = mesh.facet_half_facets(f) else {
                continue;
            };
            let (a, b) = (mesh.half_facet_cell(ha), mesh.half_facet_cell(hb));
            // From a's block chart to b's: back to a's chart, across, on.
            let step = (old_chart.grid(a.index())?.inverse())
                .then(&mesh.grid_transition(ha)?)
                .then(&old_chart.grid(b.index())?);
            let (x, y) = (earlier.cell_block[a.index()], earlier.cell_block[b.index()]);
            if sets.join(x.index(), y.index(), step).is_some() {
                return None;
            }
        }
    }
    if walls.tagged().ones().count() != surviving_facets {
        return None;
    }
    // Per earlier block: its new block; per new block: its lowest earlier one.
    let mut new_of_root = vec![u32::MAX; nb_old];
    let mut new_of_old = Vec::with_capacity(nb_old);
    let mut lowest = Vec::new();
    for x in 0..nb_old {
        let r = sets.find(x);
        if new_of_root[r] == u32::MAX {
            new_of_root[r] = lowest.len() as u32;
            lowest.push(x);
        }
        new_of_old.push(new_of_root[r] as usize);
    }
    let up = sets.into_labels();
    let mut maps: Vec<GridTransition> = (0..nb_old)
        .map(|x| up[x].then(&up[lowest[new_of_old[x]]].inverse()))
        .collect();
    // Each new block's box from its earlier blocks' boxes `[0, dims]`.
    let nb = lowest.len();
    let mut boxes = vec![([i32::MAX; 3], [i32::MIN; 3]); nb];
    let mut counts = vec![0usize; nb];
    let mut alone = vec![true; nb];
    for (x, block) in earlier.blocks.iter().enumerate() {
        let b = new_of_old[x];
        counts[b] += block.cell_count;
        if lowest[b] != x {
            alone[b] = false;
        }
        let mut dims = [0i32; 3];
        for (d, exact) in dims.iter_mut().zip(&block.dims) {
            *d = i32::try_from(exact.to_i64()?).ok()?;
        }
        let (lo, hi) = &mut boxes[b];
        for p in [[0; 3], dims].map(|p| maps[x].apply(p)) {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
    }
    for (x, map) in maps.iter_mut().enumerate() {
        *map = map.shifted(boxes[new_of_old[x]].0.map(|c| -c));
    }
    let shapes: Vec<([Rational; 3], usize)> = (boxes.iter().zip(&counts))
        .map(|((lo, hi), &n)| {
            let dims = std::array::from_fn(|i| Rational::from_int(i64::from(hi[i] - lo[i])));
            (dims, n)
        })
        .collect();
    let mut cell_block = Vec::with_capacity(nc);
    let mut chart = Vec::with_capacity(nc);
    for c in (0..nc).map(CellId::new) {
        let x = earlier.cell_block[c.index()].index();
        let b = new_of_old[x];
        let old = old_chart.grid(c.index())?;
        let kept = alone[b] && maps[x] == GridTransition::IDENTITY;
        let map = if kept { old } else { old.then(&maps[x]) };
        if !kept {
            let (lo, hi) = boxes[b];
            let dims = std::array::from_fn(|i| hi[i] - lo[i]);
            check_faces(mesh, walls, c, map, [[0; 3], dims], BlockId::new(b)).ok()?;
        }
        cell_block.push(BlockId::new(b));
        chart.push(map);
    }
    Some(BlockCharts {
        cell_block,
        cell_chart: super::CellCharts::integral(chart),
        shapes,
        tori: Vec::new(),
    })
}

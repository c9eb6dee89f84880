//! Blocks developed in machine integers, for meshes whose charts are
//! integral ([`CellMesh::GRID_CHARTS`]: hex meshes). The same flood fill,
//! holonomy test and box check as [`super::blocks::develop`], on
//! [`GridTransition`]s: no exact rational is made until the charts are
//! handed over.

use super::blocks::{facing, flood, off_face, torus, BlockCharts};
use crate::cells::CellMesh;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::GridTransition;
use crate::ids::{BlockId, CellId};
use crate::walls::Walls;

fn not_integral() -> InternalError {
    InternalError::new("discovery", "a mesh with grid charts gave no integer chart")
}

/// Flood-fill the cells across untagged facets and develop each block's
/// chart in integers; blocks numbered and developed from their lowest cell
/// in the canonical order, as [`super::blocks::develop`] does.
pub(super) fn develop<M: CellMesh>(mesh: &M, walls: &Walls) -> Result<BlockCharts, InternalError> {
    let nc = mesh.cell_count();
    let mut cell_block = vec![BlockId(u32::MAX); nc];
    let mut chart = vec![GridTransition::IDENTITY; nc];
    let mut shapes = Vec::new();
    let mut tori = Vec::new();
    let mut members: Vec<CellId> = Vec::new();
    let canonical = mesh.canonical();
    for &root in &canonical.cells {
        if cell_block[root.index()].0 != u32::MAX {
            continue;
        }
        let b = BlockId::new(shapes.len());
        let mut holonomy: Option<GridTransition> = None;
        flood(
            mesh,
            walls,
            root,
            b,
            &mut cell_block,
            &mut members,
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
        if let Some(h) = holonomy {
            let torus = torus(b, &h.to_exact(), &members, canonical, |c| {
                chart[c.index()].to_exact()
            })?;
            tori.push(torus);
            shapes.push((
                [Rational::ZERO, Rational::ZERO, Rational::ZERO],
                members.len(),
            ));
            continue;
        }
        let dims = normalize(mesh, walls, &members, &mut chart, b)?;
        shapes.push((
            dims.map(|x| Rational::from_int(i64::from(x))),
            members.len(),
        ));
    }
    Ok(BlockCharts {
        cell_block,
        cell_chart: super::CellCharts::Grid(chart),
        shapes,
        tori,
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
        for k in 0..M::CORNERS_PER_CELL {
            let p = chart[c.index()].apply(mesh.grid_corner_param(c, k).ok_or_else(not_integral)?);
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
    }
    for &c in members {
        let map = chart[c.index()];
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
    }
    let shift = lo.map(|x| -x);
    for &c in members {
        chart[c.index()] = chart[c.index()].shifted(shift);
    }
    Ok(std::array::from_fn(|i| hi[i] - lo[i]))
}

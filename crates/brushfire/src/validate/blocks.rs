//! Validation of blocks (cells, charts, boxes) and walls (facets, sides, faces).

use super::{Report, Violation};
use crate::cells::CellMesh;
use crate::complex::{BlockFace, CellCharts, Complex, WallSide};
use crate::exact::Rational;
use crate::frame::Dir;
use crate::ids::{BlockId, CellId, FacetId, HalfFacetId, WallId};

/// Cells, charts and boxes.
pub(super) fn check_cells<M: CellMesh>(mesh: &M, c: &Complex, r: &mut Report) {
    let nb = c.blocks.len();
    super::in_chunks(
        r,
        mesh.cell_count(),
        super::chunk(mesh.cell_count()),
        || (),
        |_, cell, r| check_cell(mesh, c, CellId::new(cell), r),
    );
    let mut count = vec![0usize; nb];
    for b in &c.cell_block {
        if let Some(n) = count.get_mut(b.index()) {
            *n += 1;
        }
    }
    let mut boxes = crate::exact::Sum::default();
    for (b, block) in c.blocks.iter().enumerate() {
        if block.cell_count != count[b] || count[b] == 0 {
            r.fail(Violation::CellCount {
                block: BlockId::new(b),
                claimed: block.cell_count,
                found: count[b],
            });
        }
        let d = &block.dims;
        if d.iter().any(|x| x.signum() <= 0) {
            r.fail(Violation::DegenerateBlock {
                block: BlockId::new(b),
                dims: d.clone(),
            });
        }
        boxes.add(&(&(&d[0] * &d[1]) * &d[2]));
    }
    // With every cell inside its block's box, positive, and every boundary
    // facet on its box's face (checked with the walls), each block covers its
    // box once; the boxes must then add up to the mesh's volume.
    let total = mesh.total_volume();
    if !boxes.equals(&total) {
        r.fail(Violation::VolumeMismatch {
            boxes: boxes.value(),
            mesh: total.into_owned(),
        });
    }
    super::in_chunks(
        r,
        mesh.facet_count(),
        super::chunk(mesh.facet_count()),
        || (),
        |_, f, r| check_facet(mesh, c, FacetId::new(f), r),
    );
}

/// Cell `id`: in a block, positive, inside its block's box, with its corners
/// and edges on the box's corners and edges at nodes and arcs.
fn check_cell<M: CellMesh>(mesh: &M, c: &Complex, id: CellId, r: &mut Report) {
    let b = c.cell_block[id.index()];
    if b.index() >= c.blocks.len() {
        r.fail(Violation::CellWithoutBlock { cell: id });
        return;
    }
    if mesh.cell_orientation(id) <= 0 {
        r.fail(Violation::InvertedCell { cell: id });
    }
    let dims = &c.blocks[b.index()].dims;
    match super::corners::corner_bounds(mesh, &c.cell_chart, id, dims) {
        Ok(bounds) => {
            super::corners::check_cell_on_box(mesh, c, id, &bounds[..M::CORNERS_PER_CELL], r)
        }
        Err((k, p)) => r.fail(Violation::CornerOutsideBlock {
            cell: id,
            corner: k,
            at: p,
            block: b,
            dims: dims.clone(),
        }),
    }
}

/// Facet `f`: a wall on the boundary; elsewhere, when no wall, between cells
/// of one block whose charts agree.
fn check_facet<M: CellMesh>(mesh: &M, c: &Complex, f: FacetId, r: &mut Report) {
    match mesh.facet_half_facets(f) {
        [Some(_), None] => {
            if c.facet_wall.get(f.index()).is_none() {
                r.fail(Violation::BoundaryFacetNotWall { facet: f });
            }
        }
        [Some(a), Some(b)] => {
            if c.facet_wall.get(f.index()).is_some() {
                return;
            }
            let (ca, cb) = (mesh.half_facet_cell(a), mesh.half_facet_cell(b));
            if c.cell_block[ca.index()] != c.cell_block[cb.index()] {
                r.fail(Violation::BlocksMeetWithoutWall {
                    facet: f,
                    cells: [ca, cb],
                });
            } else if !chart_agrees(mesh, &c.cell_chart, b, ca, cb) {
                r.fail(Violation::ChartMismatch {
                    facet: f,
                    cells: [ca, cb],
                });
            }
        }
        _ => r.fail(Violation::FacetWithoutCells { facet: f }),
    }
}

/// True when cell `cb`'s chart is cell `ca`'s composed after the transition
/// across `b` (`cb`'s half of their shared facet): in integers when both
/// charts and the transition are, exactly otherwise.
fn chart_agrees<M: CellMesh>(
    mesh: &M,
    charts: &CellCharts,
    b: HalfFacetId,
    ca: CellId,
    cb: CellId,
) -> bool {
    if let (Some(step), Some(from), Some(to)) = (
        mesh.grid_transition(b),
        charts.grid(ca.index()),
        charts.grid(cb.index()),
    ) {
        return step.then(&from) == to;
    }
    mesh.transition(b)
        .then_is(&charts.get(ca.index()), &charts.get(cb.index()))
}

/// Walls: membership, sides, block faces.
///
/// Face coverage needs no sums of areas: with every cell inside its box and
/// positive, charts agreeing across every other facet and every wall facet
/// on the face its side names ([`check_cells`] and [`check_wall`]), each
/// block's development is a covering of its box, hence one-to-one, so its
/// wall facets tile the box's faces (and the boxes' volumes, checked in
/// [`check_cells`], add up to the mesh's).
pub(super) fn check_walls<M: CellMesh>(mesh: &M, c: &Complex, r: &mut Report) {
    // A wall a task: walls are few, some large.
    super::in_chunks(
        r,
        c.walls.len(),
        1,
        || (),
        |_, w, r| check_wall(mesh, c, WallId::new(w), r),
    );
    for (b, block) in c.blocks.iter().enumerate() {
        for face in Dir::ALL {
            for ws in block.face(face) {
                let listed = c
                    .walls
                    .get(ws.wall.index())
                    .and_then(|w| w.sides[ws.side as usize]);
                if listed
                    != Some(BlockFace {
                        block: BlockId::new(b),
                        face,
                    })
                {
                    r.fail(Violation::BlockFaceList {
                        block: BlockId::new(b),
                        face: face.name(),
                        wall: ws.wall,
                        side: ws.side,
                    });
                }
            }
        }
    }
}

/// Wall `wid`: its facets mapped to it, on the block faces its sides name,
/// each side listed once on its block face.
#[inline]
fn check_wall<M: CellMesh>(mesh: &M, c: &Complex, wid: WallId, r: &mut Report) {
    let wall = &c.walls[wid.index()];
    if wall.facets.is_empty() {
        r.fail(Violation::EmptyWall { wall: wid });
    }
    for &f in &wall.facets {
        if c.facet_wall.get(f.index()) != Some(wid) {
            r.fail(Violation::FacetMapping {
                facet: f,
                wall: wid,
                mapped: c.facet_wall.get(f.index()),
            });
        }
        let flip = c.facet_flip.get(f.index());
        for (k, h) in mesh.facet_half_facets(f).into_iter().enumerate() {
            let Some(h) = h else {
                if wall.sides[1].is_some() {
                    r.fail(Violation::BoundaryFacetInInteriorWall {
                        facet: f,
                        wall: wid,
                    });
                }
                continue;
            };
            let side = usize::from((k == 1) != flip);
            let cell = mesh.half_facet_cell(h);
            let Some(normal) = mesh.half_facet_normal(h) else {
                r.fail(Violation::UnalignedWallFacet {
                    facet: f,
                    wall: wid,
                });
                continue;
            };
            let block = c.cell_block[cell.index()];
            let chart = c.cell_chart.get(cell.index());
            let here = BlockFace {
                block,
                face: chart.apply_dir(normal),
            };
            if wall.sides[side] != Some(here) {
                r.fail(Violation::WrongWallSide {
                    facet: f,
                    wall: wid,
                    side: side as u8,
                    block,
                    face: here.face.name(),
                });
                continue;
            }
            let dims = &c.blocks[block.index()].dims;
            let axis = here.face.axis().index();
            let level = if here.face.is_positive() {
                dims[axis].clone()
            } else {
                Rational::ZERO
            };
            let corners = mesh.local_facet_corners(mesh.half_facet_local(h));
            let local_axis = normal.axis().index();
            let first = mesh.corner_param(cell, corners[0]);
            let flat = (corners[1..].iter())
                .all(|&k| mesh.corner_param(cell, k)[local_axis] == first[local_axis]);
            if !flat || chart.apply_coordinate(&first, axis) != level {
                r.fail(Violation::WallFacetOffFace {
                    facet: f,
                    wall: wid,
                    block,
                    face: here.face.name(),
                });
            }
        }
    }
    for (s, side) in wall.sides.iter().enumerate() {
        if let Some(bf) = side {
            let listed = c.blocks[bf.block.index()]
                .face(bf.face)
                .iter()
                .filter(|x| {
                    **x == WallSide {
                        wall: wid,
                        side: s as u8,
                    }
                })
                .count();
            if listed != 1 {
                r.fail(Violation::WallSideListed {
                    wall: wid,
                    side: s as u8,
                    block: bf.block,
                    face: bf.face.name(),
                    times: listed,
                });
            }
        }
    }
}

//! Blocks: the components of cells between walls, each developed into one
//! chart by composing transitions across its facets.

use super::ToroidalBlock;
use crate::cells::{widen_box, Canonical, CellMesh};
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::{Axis, Transition};
use crate::ids::{BlockId, CellId, HalfFacetId};
use crate::walls::Walls;

/// The blocks of a wall tagging, each with its chart.
pub(super) struct BlockCharts {
    pub cell_block: Vec<BlockId>,
    pub cell_chart: super::CellCharts,
    /// Per block: dims and cell count.
    pub shapes: Vec<([Rational; 3], usize)>,
    pub tori: Vec<ToroidalBlock>,
}

/// The axis a holonomy translates or turns about.
pub(super) fn holonomy_axis(h: &Transition) -> Option<Axis> {
    if let Some(a) = h.rotation.fixed_axis() {
        return Some(a);
    }
    if h.rotation != crate::frame::Rotation::IDENTITY {
        return None;
    }
    let moving: Vec<usize> = (0..3).filter(|&i| !h.shift[i].is_zero()).collect();
    match moving[..] {
        [i] => Some(Axis::from_index(i)),
        _ => None,
    }
}

/// Flood-fill the cells across untagged facets and develop each block's chart.
pub(super) fn develop<M: CellMesh>(mesh: &M, walls: &Walls) -> Result<BlockCharts, InternalError> {
    let nc = mesh.cell_count();
    let mut cell_block = vec![BlockId(u32::MAX); nc];
    let mut cell_chart = vec![Transition::identity(); nc];
    let mut shapes = Vec::new();
    let mut tori = Vec::new();
    let mut members: Vec<CellId> = Vec::new();
    // Blocks are numbered, and developed from, the lowest cell in the
    // canonical order, so that neither depends on the mesh's numbering.
    let canonical = mesh.canonical();
    for &root in &canonical.cells {
        if cell_block[root.index()].0 != u32::MAX {
            continue;
        }
        let b = BlockId::new(shapes.len());
        let mut holonomy: Option<Transition> = None;
        flood(
            mesh,
            walls,
            root,
            b,
            &mut cell_block,
            &mut members,
            |c, _, other, d, new| {
                let step = mesh.transition(other);
                if new {
                    cell_chart[d.index()] = step.then(&cell_chart[c.index()]);
                } else if holonomy.is_none()
                    && !step.then_is(&cell_chart[c.index()], &cell_chart[d.index()])
                {
                    let via = step.then(&cell_chart[c.index()]);
                    holonomy = Some(cell_chart[d.index()].inverse().then(&via));
                }
                Ok(())
            },
        )?;
        if let Some(h) = holonomy {
            let torus = torus(b, &h, &members, canonical, |c| {
                cell_chart[c.index()].clone()
            })?;
            tori.push(torus);
            shapes.push((
                [Rational::ZERO, Rational::ZERO, Rational::ZERO],
                members.len(),
            ));
            continue;
        }
        let dims = normalize(mesh, walls, &members, &mut cell_chart, b)?;
        shapes.push((dims, members.len()));
    }
    Ok(BlockCharts {
        cell_block,
        cell_chart: super::CellCharts::Exact(cell_chart),
        shapes,
        tori,
    })
}

/// Flood-fill block `b` from `root` across untagged facets, breadth first,
/// into `members` (cleared first), marking `cell_block`. `step(c, h, other,
/// d, new)` sees every step from a member `c` through its half-facet `h`
/// into the cell `d` across (`other` the half-facet on `d`'s side); `new`
/// when `d` joins the block by that step.
pub(super) fn flood<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    root: CellId,
    b: BlockId,
    cell_block: &mut [BlockId],
    members: &mut Vec<CellId>,
    mut step: impl FnMut(CellId, HalfFacetId, HalfFacetId, CellId, bool) -> Result<(), InternalError>,
) -> Result<(), InternalError> {
    members.clear();
    members.push(root);
    cell_block[root.index()] = b;
    let mut next = 0;
    while next < members.len() {
        let c = members[next];
        next += 1;
        for (local, &f) in mesh.cell_facets(c).iter().enumerate() {
            if walls.is_tagged(f) {
                continue;
            }
            let h = mesh.half_facet(c, local);
            let [h0, h1] = mesh.facet_half_facets(f);
            let other = if h0 == Some(h) { h1 } else { h0 };
            let Some(other) = other else { continue };
            let d = mesh.half_facet_cell(other);
            let new = cell_block[d.index()] != b;
            if new {
                cell_block[d.index()] = b;
                members.push(d);
            }
            step(c, h, other, d, new)?;
        }
    }
    Ok(())
}

/// The toroidal block `b` of `members` with holonomy `h`: its cells in
/// canonical order (torus cuts seed from the first) with their charts.
pub(super) fn torus(
    b: BlockId,
    h: &Transition,
    members: &[CellId],
    canonical: &Canonical,
    chart: impl Fn(CellId) -> Transition,
) -> Result<ToroidalBlock, InternalError> {
    let axis = holonomy_axis(h).ok_or_else(|| {
        InternalError::new(
            "discovery",
            format!("block {b} has a holonomy {h:?} that is not a torus's"),
        )
    })?;
    let mut cells = members.to_vec();
    cells.sort_unstable_by_key(|c| canonical.cell_rank[c.index()]);
    let charts = cells.iter().map(|&c| chart(c)).collect();
    Ok(ToroidalBlock {
        block: b,
        cells,
        charts,
        axis,
    })
}

/// Shift a block's charts so that its box starts at the origin; check that
/// the cells fill the box; return the box's extent.
///
/// The cells fill their bounding box exactly when every facet on the
/// block's boundary (a wall or the mesh boundary) lies on a face of the box,
/// on the side its outward normal points to: the development is then a
/// local homeomorphism of the block onto the box that maps boundary to
/// boundary, hence a covering of the box, hence one-to-one. This costs one
/// exact coordinate per boundary facet instead of an exact sum of all the
/// cells' volumes (which the validator still checks).
fn normalize<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    members: &[CellId],
    cell_chart: &mut [Transition],
    b: BlockId,
) -> Result<[Rational; 3], InternalError> {
    let mut lo: Option<[Rational; 3]> = None;
    let mut hi: Option<[Rational; 3]> = None;
    // The image of an axis-aligned box is the box of its two corners'
    // images. Cells that follow one another with the same chart (most of
    // a block's, in the order they were reached) are boxed together in
    // their own frame first, so that a run of them costs two images.
    let mut add_image = |chart: &Transition, cell: &[[Rational; 3]; 2]| {
        for corner in cell {
            widen_box(&mut lo, &mut hi, &chart.apply(corner));
        }
    };
    let charts: &[Transition] = cell_chart;
    let mut run: Option<(&Transition, [[Rational; 3]; 2])> = None;
    for &c in members {
        let chart = &charts[c.index()];
        let cell = mesh.cell_box(c);
        match &mut run {
            Some((same, [l, h])) if *same == chart => {
                for i in 0..3 {
                    if cell[0][i] < l[i] {
                        l[i] = cell[0][i].clone();
                    }
                    if cell[1][i] > h[i] {
                        h[i] = cell[1][i].clone();
                    }
                }
            }
            _ => {
                if let Some((chart, boxed)) = run.take() {
                    add_image(chart, &boxed);
                }
                run = Some((chart, cell.into_owned()));
            }
        }
    }
    if let Some((chart, boxed)) = run {
        add_image(chart, &boxed);
    }
    let (lo, hi) = (lo.expect("non-empty block"), hi.expect("non-empty block"));
    for &c in members {
        check_boundary_facets(mesh, walls, c, &cell_chart[c.index()], [&lo, &hi], b)?;
    }
    let dims: [Rational; 3] = std::array::from_fn(|i| &hi[i] - &lo[i]);
    let shift = lo.map(|x| -x);
    for &c in members {
        cell_chart[c.index()] = cell_chart[c.index()].shifted(&shift);
    }
    Ok(dims)
}

/// Check that each boundary facet of cell `c` (developed by `chart`) lies on
/// the face of the box `[lo, hi]` its outward normal points to.
pub(super) fn check_boundary_facets<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    c: CellId,
    chart: &Transition,
    [lo, hi]: [&[Rational; 3]; 2],
    b: BlockId,
) -> Result<(), InternalError> {
    for (local, &f) in mesh.cell_facets(c).iter().enumerate() {
        if !walls.is_tagged(f) {
            continue;
        }
        let (i, positive, corner) = facing(mesh, c, local, chart.rotation, b)?;
        let x = chart.apply_coordinate(&mesh.corner_param(c, corner), i);
        let face = if positive { &hi[i] } else { &lo[i] };
        if x != *face {
            return Err(off_face(mesh, b, f, &x, i, face));
        }
    }
    Ok(())
}

/// The box face a boundary facet of cell `c` (its local facet `local`)
/// must lie on, under a chart turning by `rotation`: the axis, whether the
/// face is the high one, and a corner of the facet.
pub(super) fn facing<M: CellMesh>(
    mesh: &M,
    c: CellId,
    local: usize,
    rotation: crate::frame::Rotation,
    b: BlockId,
) -> Result<(usize, bool, usize), InternalError> {
    let normal = mesh
        .half_facet_normal(mesh.half_facet(c, local))
        .ok_or_else(|| not_cuboid(mesh, b, mesh.cell_facets(c)[local], "is not an iso-facet"))?;
    let d = rotation.apply_dir(normal);
    Ok((
        d.axis().index(),
        d.is_positive(),
        mesh.local_facet_corners(local)[0],
    ))
}

/// A boundary facet inside its block's box: at `x` on axis `i`, where the
/// box's face is at `face`.
pub(super) fn off_face<M: CellMesh>(
    mesh: &M,
    b: BlockId,
    f: crate::ids::FacetId,
    x: &dyn std::fmt::Display,
    i: usize,
    face: &dyn std::fmt::Display,
) -> InternalError {
    not_cuboid(
        mesh,
        b,
        f,
        &format!("lies inside its box (at {x} on axis {i}, the box's face is at {face})"),
    )
}

fn not_cuboid<M: CellMesh>(
    mesh: &M,
    b: BlockId,
    f: crate::ids::FacetId,
    what: &str,
) -> InternalError {
    InternalError::new(
        "discovery",
        format!(
            "block {b} is not a cuboid: its boundary facet {} {what}",
            super::facet_name(mesh, f)
        ),
    )
}

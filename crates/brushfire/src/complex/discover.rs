//! Discovery: from burnt facets to a complex.

use super::blocks::BlockCharts;
use super::{arcs, blocks, carry, grid_blocks, merge, walls, Block, Complex, Moved};
use crate::cells::CellMesh;
use crate::error::InternalError;
use crate::frame::Rotation;
use crate::frame::{Axis, Transition};
use crate::ids::{BlockId, CellId, EdgeId, WallId};
use crate::sparse::Sparse;
use crate::walls::Walls;

/// A block with non-trivial holonomy: a solid torus, to be cut.
#[derive(Clone, Debug)]
pub struct ToroidalBlock {
    /// Its id in this discovery.
    pub block: BlockId,
    /// Its cells, in the order they were reached.
    pub cells: Vec<CellId>,
    /// Per cell (same order), its chart in the block's development.
    pub charts: Vec<Transition>,
    /// The axis the block winds along (in the development's chart).
    pub axis: Axis,
}

/// What discovery found.
#[derive(Debug)]
pub enum Discovered {
    /// A complex of cuboid blocks.
    Complex(Box<Complex>),
    /// Some blocks are tori and must be cut first.
    Tori(Vec<ToroidalBlock>),
}

/// True for a convex boundary edge: a quarter turn of cells around it.
/// It is singular, but it bounds one block in every complex, so a point on
/// it is always on a block edge and never ends up inside a block's face.
fn is_convex_boundary<M: CellMesh>(mesh: &M, e: EdgeId) -> bool {
    let fan = mesh.edge_fan(e);
    fan.is_boundary() && mesh.sector_quarter_turns(e, 0, fan.cells.len()) == 1
}

/// Per vertex: true when other than 0 or 2 singular edges meet there, not
/// counting convex boundary edges (nor does MC3D when it leaves them out of
/// its singular edges): a corner of the boundary is no singular node, nor is
/// a point where a chain of concave edges bends at a convex edge.
fn singular_vertices<M: CellMesh>(mesh: &M) -> Vec<bool> {
    let mut count = vec![0u32; mesh.vertex_count()];
    for e in 0..mesh.edge_count() {
        let e = EdgeId::new(e);
        if mesh.is_singular(e) && !is_convex_boundary(mesh, e) {
            for v in mesh.edge_vertices(e) {
                count[v.index()] += 1;
            }
        }
    }
    count.iter().map(|&c| c != 0 && c != 2).collect()
}

/// Per block of `earlier`, the block of `charts` its cells are in (a
/// reduction's blocks are unions of the earlier complex's) and the
/// rotation of the map from its chart into that block's.
fn new_blocks(earlier: &Complex, charts: &BlockCharts) -> Vec<(BlockId, Rotation)> {
    let mut new = vec![None; earlier.blocks.len()];
    for (c, old) in earlier.cell_block.iter().enumerate() {
        new[old.index()].get_or_insert_with(|| {
            let turn =
                (earlier.cell_chart.rotation(c).inverse()).then(charts.cell_chart.rotation(c));
            (charts.cell_block[c], turn)
        });
    }
    (new.into_iter())
        .map(|b| b.unwrap_or((BlockId::new(0), Rotation::IDENTITY)))
        .collect()
}

/// Discover the complex that `walls` cut `mesh` into.
pub fn discover<M: CellMesh>(mesh: &M, walls: &Walls) -> Result<Discovered, InternalError> {
    discover_over(mesh, walls, None)
}

/// [`discover`] for walls that are some of `earlier`'s (a reduction's
/// survivors): the blocks are merged from `earlier`'s where the merge can
/// tell, and a wall made of whole walls of `earlier` takes the sum of
/// their areas instead of adding up its facets' again.
pub fn rediscover<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    earlier: &Complex,
) -> Result<Discovered, InternalError> {
    discover_over(mesh, walls, Some(earlier))
}

/// [`discover`], with the walls of `earlier` to take areas from.
fn discover_over<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    earlier: Option<&Complex>,
) -> Result<Discovered, InternalError> {
    // A reduction's blocks are unions of the earlier complex's: merged
    // from those when the merge can tell, walked cell by cell otherwise.
    let develop = || {
        if M::GRID_CHARTS {
            match earlier.and_then(|e| grid_blocks::merge(mesh, walls, e)) {
                Some(charts) => Ok(charts),
                None => grid_blocks::develop(mesh, walls),
            }
        } else if let Some(charts) = earlier.and_then(|e| merge::merge(mesh, walls, e)) {
            Ok(charts)
        } else {
            blocks::develop(mesh, walls)
        }
    };
    // A reduction's arc edges and walls carry over from the earlier
    // complex's where only the removed walls' edges change; found by
    // passes over every edge and wall facet otherwise.
    let edges_and_walls = || -> Result<_, InternalError> {
        let singular = singular_vertices(mesh);
        if let Some(c) = earlier.and_then(|e| carry::carry(mesh, walls, e)) {
            return Ok((
                c.arc_edges,
                c.parts,
                Some((c.touched, c.new_wall, c.flips)),
                singular,
            ));
        }
        let (is_arc, joins) = walls::classify_edges(mesh, walls)?;
        let arc_edges = (is_arc.iter().enumerate())
            .filter(|(_, &a)| a)
            .map(|(e, _)| e as u32)
            .collect();
        let parts = walls::components(mesh, walls, joins)?;
        Ok((arc_edges, parts, None, singular))
    };
    // The blocks (a walk on one thread) and the arc edges and wall
    // components (parallel chunks) read only the mesh and the walls: with a
    // thread to spare they run side by side (the second is wasted on a
    // round that finds tori). The canonical order both read, and the cell
    // boxes the walk reads, are filled first: neither may wait on a cache
    // the other's thread is filling; they read neither each other nor any
    // other cache, so they are filled side by side (the canonical order of
    // a small mesh is one sort on one thread).
    let (charts, edges) = if rayon::current_num_threads() > 1 {
        rayon::join(|| mesh.canonical(), || mesh.fill_cell_boxes());
        let (charts, edges) = rayon::join(develop, edges_and_walls);
        (charts?, Some(edges))
    } else {
        (develop()?, None)
    };
    if !charts.tori.is_empty() {
        return Ok(Discovered::Tori(charts.tori));
    }
    let (arc_edges, mut parts, carried, singular_vertex) = match edges {
        Some(edges) => edges?,
        None => edges_and_walls()?,
    };
    let wall_facets = std::mem::take(&mut parts.wall_facets);
    let blocks = earlier
        .filter(|_| carried.is_some())
        .map(|e| new_blocks(e, &charts));
    let moved = match (earlier, &carried, &blocks) {
        (Some(earlier), Some((touched, new_wall, flips)), Some(blocks)) => Some(Moved {
            earlier,
            touched,
            new_wall,
            flips,
            blocks,
        }),
        _ => None,
    };
    let mut wall_list = walls::assemble(
        mesh,
        walls,
        &parts,
        wall_facets,
        &charts.cell_block,
        &charts.cell_chart,
        &singular_vertex,
        earlier,
        moved.as_ref(),
    )?;
    let arc_parts = arcs::chain(
        mesh,
        walls,
        &arc_edges,
        &parts.facet_wall,
        &charts.cell_block,
        &singular_vertex,
        moved.as_ref(),
    )?;
    // Lists made at their sizes (at most, for a wall's arcs), then filled.
    let mut arc_count = vec![0usize; wall_list.len()];
    for arc in &arc_parts.arcs {
        for &w in &arc.walls {
            arc_count[w.index()] += 1;
        }
    }
    for (wall, &n) in wall_list.iter_mut().zip(&arc_count) {
        wall.arcs.reserve_exact(n);
    }
    for (a, arc) in arc_parts.arcs.iter().enumerate() {
        for &w in &arc.walls {
            let list = &mut wall_list[w.index()].arcs;
            let id = crate::ids::ArcId::new(a);
            if !list.contains(&id) {
                list.push(id);
            }
        }
    }
    let mut face_sizes = vec![[0usize; 6]; charts.shapes.len()];
    for side in wall_list.iter().flat_map(|w| w.sides.iter().flatten()) {
        face_sizes[side.block.index()][side.face.index()] += 1;
    }
    let mut block_list: Vec<Block> = (charts.shapes.into_iter().zip(&face_sizes))
        .map(|((dims, cell_count), sizes)| Block {
            dims,
            cell_count,
            faces: sizes.map(Vec::with_capacity),
        })
        .collect();
    for (w, wall) in wall_list.iter().enumerate() {
        for (s, side) in wall.sides.iter().enumerate() {
            if let Some(bf) = side {
                block_list[bf.block.index()].faces[bf.face.index()].push(super::WallSide {
                    wall: WallId::new(w),
                    side: s as u8,
                });
            }
        }
    }
    Ok(Discovered::Complex(Box::new(Complex {
        blocks: block_list,
        walls: wall_list,
        arcs: arc_parts.arcs,
        nodes: arc_parts.nodes,
        cell_block: charts.cell_block,
        cell_chart: charts.cell_chart,
        facet_wall: parts.facet_wall,
        facet_flip: parts.facet_flip,
        edge_arc: arc_parts.edge_arc,
        vertex_node: Sparse::from_dense(&arc_parts.vertex_node),
        torus_splits: 0,
        facet_cut: Vec::new(),
    })))
}

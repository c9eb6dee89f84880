//! A block mesh as drawable [`Geometry`] for `render` and `view`: the quads
//! on every block's box surface, once per block (so an exploded view shows
//! each block closed), coloured by block; every hex edge on a block's
//! surface, the block edges (the box's edges, and lines where the walls on a
//! box face change) as arcs and the others as fine lines.

use std::collections::HashMap;

use super::connectivity::{sorted_pair, Connectivity, NONE};
use super::failure::CheckFailure;
use super::mesh::BlockMesh;
use crate::render::{BlockInfo, Face, Geometry, Segment};
use crate::shapes::hex::{CORNER_PARAMS, FACE_DIRS, FACE_EDGES, HEX_EDGES};

/// The drawable geometry of `mesh`. Walls are numbered per pair of blocks
/// (or block and boundary) in order of first appearance; segments carry no
/// arc id (`u32::MAX`).
pub fn geometry(mesh: &BlockMesh) -> Result<Geometry, CheckFailure> {
    let c = Connectivity::build(mesh)?;
    let blocks = mesh.block_count();
    let extent = mesh.block_extents();
    // Hex `h`'s face `f` lies on its block's box surface.
    let on_surface = |h: usize, f: usize| {
        let d = FACE_DIRS[f].vector();
        let b = mesh.hex_block[h] as usize;
        (0..3).any(|i| {
            let x = i64::from(mesh.hex_grid[h][i]) + d[i];
            x < 0 || x >= i64::from(extent[b][i])
        })
    };
    let mut walls: HashMap<[u32; 2], u32> = HashMap::new();
    let mut neighbours = vec![Vec::new(); blocks];
    let mut faces = Vec::new();
    let mut face_sides = Vec::new();
    for (q, cycle) in c.quads.iter().enumerate() {
        let sides: Vec<(usize, usize)> = c.quad_halves[q]
            .iter()
            .filter(|&&half| half != NONE)
            .map(|&half| (half as usize / 6, half as usize % 6))
            .collect();
        let side_blocks: Vec<u32> = sides.iter().map(|&(h, _)| mesh.hex_block[h]).collect();
        let key = match side_blocks[..] {
            [a] => [a, NONE],
            [a, b] => sorted_pair(a, b),
            _ => continue,
        };
        if key[1] != NONE && key[0] != key[1] {
            neighbours[key[0] as usize].push(key[1]);
            neighbours[key[1] as usize].push(key[0]);
        }
        let next = walls.len() as u32;
        for (i, &(h, f)) in sides.iter().enumerate() {
            if !on_surface(h, f) || (i == 1 && side_blocks[0] == side_blocks[1]) {
                continue;
            }
            let wall = *walls.entry(key).or_insert(next);
            faces.push(Face {
                corners: *cycle,
                len: 4,
                block: side_blocks[i],
                wall,
                boundary: sides.len() == 1,
                reach: 0.0,
            });
            face_sides.push((h, f));
        }
    }
    // Per (block, edge) on a block's surface: its first wall, and whether
    // another wall meets it there.
    let mut edge_walls: HashMap<[u32; 2], (u32, bool)> = HashMap::new();
    for (face, &(h, f)) in faces.iter().zip(&face_sides) {
        for le in FACE_EDGES[f] {
            let e = c.hex_edges[h][le];
            edge_walls
                .entry([face.block, e])
                .and_modify(|(w, differ)| *differ |= *w != face.wall)
                .or_insert((face.wall, false));
        }
    }
    let mut segments = Vec::new();
    for (face, &(h, f)) in faces.iter().zip(&face_sides) {
        for le in FACE_EDGES[f] {
            let e = c.hex_edges[h][le] as usize;
            let on_box_edge = box_edge(mesh, &extent, h, le);
            let walls_meet = edge_walls[&[face.block, e as u32]].1;
            segments.push(Segment {
                ends: c.edges[e],
                block: face.block,
                arc: u32::MAX,
                singular: c.is_irregular(e),
                boundary: c.is_boundary_edge(e),
                fine: !(on_box_edge || walls_meet),
            });
        }
    }
    segments.sort_by_key(|s| (s.block, s.ends));
    segments.dedup_by_key(|s| (s.block, s.ends));
    let mut sums = vec![([0.0; 3], 0usize); blocks];
    let mut total = [0.0; 3];
    for h in 0..mesh.hex_count() {
        let corners = mesh.corners(h);
        let s = &mut sums[mesh.hex_block[h] as usize];
        for i in 0..3 {
            let centre = corners.iter().map(|p| p[i]).sum::<f64>() / 8.0;
            s.0[i] += centre;
            total[i] += centre;
        }
        s.1 += 1;
    }
    let n = mesh.hex_count().max(1) as f64;
    let infos = sums
        .into_iter()
        .zip(neighbours)
        .zip(&extent)
        .map(|(((sum, count), mut nb), ext)| {
            nb.sort_unstable();
            nb.dedup();
            BlockInfo {
                centroid: sum.map(|s| s / count.max(1) as f64),
                dims: ext.map(f64::from),
                cells: count,
                neighbours: nb,
            }
        })
        .collect();
    Ok(Geometry {
        points: mesh.positions.clone(),
        faces,
        segments,
        blocks: infos,
        centroid: total.map(|t| t / n),
        max_distance: 1.0,
    })
}

/// True when hex `h`'s local edge `le` lies on an edge of its block's box:
/// on the box's boundary along both axes across the edge.
fn box_edge(mesh: &BlockMesh, extent: &[[u32; 3]], h: usize, le: usize) -> bool {
    let [a, b] = HEX_EDGES[le];
    let (pa, pb) = (CORNER_PARAMS[a], CORNER_PARAMS[b]);
    let ext = extent[mesh.hex_block[h] as usize];
    (0..3).filter(|&i| pa[i] == pb[i]).all(|i| {
        let x = i64::from(mesh.hex_grid[h][i]) + pa[i];
        x == 0 || x == i64::from(ext[i])
    })
}

//! The block-structured hex mesh: hexes grouped into blocks, each block an
//! integer grid of unit cells.

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::InternalError;
use crate::hex::HexMesh;
use crate::ids::{CellId, EdgeId};
use crate::shapes::hex::CORNER_PARAMS;

/// A hex mesh made from a block complex: every block is an `L_u × L_v × L_w`
/// grid of hexes, and every hex knows its block and its place in it.
///
/// Corner `k` of hex `h` (VTK order: 0–3 the bottom counter-clockwise seen
/// from above, 4–7 above them) sits at the grid point
/// `hex_grid[h] + CORNER_PARAMS[k]` of block `hex_block[h]`, so the corner
/// order follows the block's axes and every hex is positively oriented in
/// the parametrization.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BlockMesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// The hexes' corners, in VTK order.
    pub hexes: Vec<[u32; 8]>,
    /// Per hex, its block.
    pub hex_block: Vec<u32>,
    /// Per hex, the integer position of its lowest corner in its block.
    pub hex_grid: Vec<[u32; 3]>,
    /// Per vertex, true when it lies on a singular arc.
    pub vertex_singular: Vec<bool>,
}

impl BlockMesh {
    /// Number of hexes.
    pub fn hex_count(&self) -> usize {
        self.hexes.len()
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of blocks: one more than the largest block id (0 when empty).
    pub fn block_count(&self) -> usize {
        self.hex_block.iter().max().map_or(0, |&b| b as usize + 1)
    }

    /// Per block, one more than its hexes' largest grid position along
    /// each axis: its box's extent, when its hexes fill a box.
    pub fn block_extents(&self) -> Vec<[u32; 3]> {
        let mut extent = vec![[0u32; 3]; self.block_count()];
        for (&b, grid) in self.hex_block.iter().zip(&self.hex_grid) {
            for (e, &x) in extent[b as usize].iter_mut().zip(grid) {
                *e = (*e).max(x.saturating_add(1));
            }
        }
        extent
    }

    /// The positions of a hex's corners.
    pub fn corners(&self, h: usize) -> [[f64; 3]; 8] {
        self.hexes[h].map(|v| self.positions[v as usize])
    }

    /// One block of `dims[0] × dims[1] × dims[2]` unit cubes (lowest corner
    /// at the origin), vertices numbered x fastest; the box's edges are its
    /// singular arcs.
    pub fn box_grid(dims: [u32; 3]) -> BlockMesh {
        let [nx, ny, nz] = dims.map(|n| n as usize);
        let id = |i: usize, j: usize, k: usize| (i + (nx + 1) * (j + (ny + 1) * k)) as u32;
        let mut out = BlockMesh::default();
        for k in 0..=nz {
            for j in 0..=ny {
                for i in 0..=nx {
                    out.positions.push([i as f64, j as f64, k as f64]);
                    let on_faces = [(i, nx), (j, ny), (k, nz)]
                        .iter()
                        .filter(|&&(x, n)| x == 0 || x == n)
                        .count();
                    out.vertex_singular.push(on_faces >= 2);
                }
            }
        }
        for k in 0..nz {
            for j in 0..ny {
                for i in 0..nx {
                    out.hexes.push(
                        CORNER_PARAMS
                            .map(|d| id(i + d[0] as usize, j + d[1] as usize, k + d[2] as usize)),
                    );
                    out.hex_block.push(0);
                    out.hex_grid.push([i as u32, j as u32, k as u32]);
                }
            }
        }
        out
    }

    /// The hex mesh `mesh` seen through a complex of it: each hex keeps its
    /// vertices, takes its block from `complex` and its grid position from
    /// its block chart, and its corners are reordered to follow the block's
    /// axes. This is what extraction at scale 1 must give back for a hex
    /// mesh, and a ready source of valid block meshes for tests.
    pub fn from_hex_complex(mesh: &HexMesh, complex: &Complex) -> Result<BlockMesh, InternalError> {
        let stage = "block mesh from a hex complex";
        let mut out = BlockMesh {
            positions: mesh.positions.clone(),
            hexes: Vec::with_capacity(mesh.hex_count()),
            hex_block: Vec::with_capacity(mesh.hex_count()),
            hex_grid: Vec::with_capacity(mesh.hex_count()),
            vertex_singular: vec![false; mesh.vertex_count()],
        };
        for c in 0..mesh.hex_count() {
            let chart = complex.cell_chart.get(c);
            let mut at = [[0i64; 3]; 8];
            for (k, p) in at.iter_mut().enumerate() {
                let q = chart.apply_int(CORNER_PARAMS[k]);
                for i in 0..3 {
                    p[i] = q[i].to_i64().ok_or_else(|| {
                        InternalError::new(stage, format!("hex {c}: corner {k} is not on the grid"))
                    })?;
                }
            }
            let low: [i64; 3] = std::array::from_fn(|i| at.iter().map(|p| p[i]).min().unwrap_or(0));
            let vertices = mesh.cell_vertices(CellId::new(c));
            let mut hex = [0u32; 8];
            for (t, slot) in hex.iter_mut().enumerate() {
                let want: [i64; 3] = std::array::from_fn(|i| low[i] + CORNER_PARAMS[t][i]);
                let k = at.iter().position(|p| *p == want).ok_or_else(|| {
                    InternalError::new(stage, format!("hex {c} is not a unit cube of its block"))
                })?;
                *slot = vertices[k].0;
            }
            let grid = low.map(|x| u32::try_from(x).unwrap_or(u32::MAX));
            if grid.contains(&u32::MAX) {
                return Err(InternalError::new(
                    stage,
                    format!("hex {c} lies outside its block"),
                ));
            }
            out.hexes.push(hex);
            out.hex_block.push(complex.cell_block[c].0);
            out.hex_grid.push(grid);
        }
        for e in 0..mesh.edge_count() {
            let e = EdgeId::new(e);
            if mesh.is_singular(e) {
                for v in mesh.edge_vertices(e) {
                    out.vertex_singular[v.index()] = true;
                }
            }
        }
        Ok(out)
    }
}

//! What a picture is made of: the boundary of every block (its wall facets,
//! each as seen from the block), the arc edges on each block's boundary, and
//! per block its centre, dimensions and neighbours. A block mesh's geometry
//! (`hexmesh::geometry`) adds the hex edges on block faces as fine lines.

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::ids::{CellId, VertexId};

/// A facet on a block's boundary, as seen from that block.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Face {
    /// Its corners (indices into [`Geometry::points`]); `len` of them are used.
    pub corners: [u32; 4],
    /// 3 for a triangle, 4 for a quadrilateral.
    pub len: u8,
    /// The block it bounds.
    pub block: u32,
    /// Its wall.
    pub wall: u32,
    /// True when it lies on the model's boundary.
    pub boundary: bool,
    /// How far its wall's fire spread (the largest distance over its facets).
    pub reach: f64,
}

impl Face {
    /// Its corners.
    pub(crate) fn corners(&self) -> &[u32] {
        &self.corners[..usize::from(self.len)]
    }
}

/// An arc edge on a block's boundary.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Segment {
    /// Its two ends.
    pub ends: [u32; 2],
    /// The block it is drawn with.
    pub block: u32,
    /// Its arc.
    pub arc: u32,
    /// True on a singular arc.
    pub singular: bool,
    /// True on an arc on the model's boundary.
    pub boundary: bool,
    /// True for a hex edge inside a block's face (a block mesh's grid
    /// lines, drawn thin), false for an arc edge.
    pub fine: bool,
}

/// What the pictures say about a block.
#[derive(Clone, Debug)]
pub(crate) struct BlockInfo {
    /// The mean of its cells' centres.
    pub centroid: [f64; 3],
    /// Its extent along u, v, w in the parametrization.
    pub dims: [f64; 3],
    /// Its number of cells.
    pub cells: usize,
    /// The other blocks it shares a wall with, ascending.
    pub neighbours: Vec<u32>,
}

/// A complex flattened for drawing: its blocks' boundaries, arcs and
/// centres, shared by the pictures and the viewer page.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// Vertex positions of the mesh.
    pub(crate) points: Vec<[f64; 3]>,
    /// Block boundary facets, by wall, then facet, then side.
    pub(crate) faces: Vec<Face>,
    /// Arc edges per block, by block, then edge.
    pub(crate) segments: Vec<Segment>,
    /// Per block.
    pub(crate) blocks: Vec<BlockInfo>,
    /// The mean of all cells' centres: the centre of the explosion.
    pub(crate) centroid: [f64; 3],
    /// The largest wall fire distance or reach (at least 1).
    pub(crate) max_distance: f64,
}

impl Geometry {
    /// The number of blocks.
    pub fn block_count(&self) -> usize {
        self.blocks.len()
    }

    /// Flatten `complex` over `mesh`.
    pub(crate) fn new<M: CellMesh>(mesh: &M, complex: &Complex) -> Geometry {
        let points: Vec<[f64; 3]> = (0..mesh.vertex_count())
            .map(|v| mesh.position(VertexId::new(v)))
            .collect();
        let mut sums = vec![([0.0; 3], 0usize); complex.blocks.len()];
        let mut total = [0.0; 3];
        for c in 0..mesh.cell_count() {
            let vs = mesh.cell_vertices(CellId::new(c));
            let mut centre = [0.0; 3];
            for v in vs {
                let p = points[v.index()];
                for k in 0..3 {
                    centre[k] += p[k] / vs.len() as f64;
                }
            }
            let s = &mut sums[complex.cell_block[c].index()];
            for k in 0..3 {
                s.0[k] += centre[k];
                total[k] += centre[k];
            }
            s.1 += 1;
        }
        let n = mesh.cell_count().max(1) as f64;
        let centroid = total.map(|t| t / n);
        let mut neighbours = vec![Vec::new(); complex.blocks.len()];
        let mut faces = Vec::new();
        let mut segments = Vec::new();
        let mut max_distance: f64 = 1.0;
        for (w, wall) in complex.walls.iter().enumerate() {
            let distance = wall.distance.to_f64();
            let reach = wall.reach.to_f64();
            max_distance = max_distance.max(reach).max(distance);
            if let [Some(a), Some(b)] = wall.sides {
                if a.block != b.block {
                    neighbours[a.block.index()].push(b.block.0);
                    neighbours[b.block.index()].push(a.block.0);
                }
            }
            for &f in &wall.facets {
                let vs = mesh.facet_vertices(f);
                let mut corners = [0; 4];
                for (c, v) in corners.iter_mut().zip(vs.iter()) {
                    *c = v.0;
                }
                let halves = mesh.facet_half_facets(f);
                let blocks: Vec<u32> = halves
                    .iter()
                    .flatten()
                    .map(|&h| complex.cell_block[mesh.half_facet_cell(h).index()].0)
                    .collect();
                for (i, &block) in blocks.iter().enumerate() {
                    if i == 1 && blocks[0] == block {
                        break;
                    }
                    faces.push(Face {
                        corners,
                        len: vs.len().min(4) as u8,
                        block,
                        wall: w as u32,
                        boundary: wall.is_boundary(),
                        reach,
                    });
                    for &e in mesh.facet_edges(f).iter() {
                        if let Some(a) = complex.edge_arc.get(e.index()) {
                            let [p, q] = mesh.edge_vertices(e);
                            let arc = &complex.arcs[a.index()];
                            segments.push(Segment {
                                ends: [p.0, q.0],
                                block,
                                arc: a.index() as u32,
                                singular: arc.singular,
                                boundary: arc.boundary,
                                fine: false,
                            });
                        }
                    }
                }
            }
        }
        segments.sort_by_key(|s| (s.block, s.ends));
        segments.dedup_by_key(|s| (s.block, s.ends));
        let blocks = complex
            .blocks
            .iter()
            .zip(sums)
            .zip(neighbours)
            .map(|((b, (sum, count)), mut nb)| {
                nb.sort_unstable();
                nb.dedup();
                BlockInfo {
                    centroid: sum.map(|s| s / count.max(1) as f64),
                    dims: [0, 1, 2].map(|k| b.dims[k].to_f64()),
                    cells: b.cell_count,
                    neighbours: nb,
                }
            })
            .collect();
        Geometry {
            points,
            faces,
            segments,
            blocks,
            centroid,
            max_distance,
        }
    }

    /// How far block `b` moves in an explosion by `factor`.
    pub(crate) fn offset(&self, b: u32, factor: f64) -> [f64; 3] {
        let c = self.blocks[b as usize].centroid;
        [0, 1, 2].map(|k| factor * (c[k] - self.centroid[k]))
    }

    /// The position of point `p` of block `b` in an explosion by `factor`.
    pub(crate) fn exploded(&self, p: u32, b: u32, factor: f64) -> [f64; 3] {
        let o = self.offset(b, factor);
        let q = self.points[p as usize];
        [q[0] + o[0], q[1] + o[1], q[2] + o[2]]
    }

    /// The corners of every face, exploded by `factor`.
    pub(crate) fn exploded_corners(&self, factor: f64) -> impl Iterator<Item = [f64; 3]> + '_ {
        self.faces.iter().flat_map(move |f| {
            f.corners()
                .iter()
                .map(move |&p| self.exploded(p, f.block, factor))
        })
    }

    /// The axis-aligned bounding box `[low, high]` of the exploded faces.
    pub(crate) fn bounds(&self, factor: f64) -> [[f64; 3]; 2] {
        let mut b = [[f64::INFINITY; 3], [f64::NEG_INFINITY; 3]];
        for p in self.exploded_corners(factor) {
            for k in 0..3 {
                b[0][k] = b[0][k].min(p[k]);
                b[1][k] = b[1][k].max(p[k]);
            }
        }
        b
    }
}

//! What every writer writes: points, then cells, wall facets and arc edges,
//! each with the ids and values a viewer colours by.

use std::collections::HashMap;

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::ids::{CellId, VertexId};
use crate::render::Geometry;

/// One element to write.
pub struct Item {
    /// Vertex indices.
    pub vertices: Vec<u32>,
    /// VTK cell type.
    pub vtk_type: u8,
    /// Block id, or −1.
    pub block: i64,
    /// Wall id, or −1.
    pub wall: i64,
    /// Arc id, or −1.
    pub arc: i64,
    /// 1 for singular arcs and walls touching a singularity, else 0.
    pub singular: i64,
    /// Fire distance of a wall (its minimum), else 0.
    pub distance: f64,
    /// A cell's block's extent along u, v, w; else zeros.
    pub dims: [f64; 3],
}

/// The flattened complex: points and elements in writing order.
pub struct Scene {
    /// Vertex positions.
    pub points: Vec<[f64; 3]>,
    /// Cells first, then wall facets, then arc edges.
    pub items: Vec<Item>,
    /// Number of cells, wall facets and arc edges.
    pub counts: [usize; 3],
    /// Corners per cell.
    pub cell_corners: usize,
}

const VTK_LINE: u8 = 3;
const VTK_TRIANGLE: u8 = 5;
const VTK_QUAD: u8 = 9;
const VTK_TETRA: u8 = 10;
const VTK_HEXAHEDRON: u8 = 12;

impl Scene {
    /// Flatten `complex` over `mesh`.
    pub fn new<M: CellMesh>(mesh: &M, complex: &Complex) -> Scene {
        let points = (0..mesh.vertex_count())
            .map(|v| mesh.position(VertexId::new(v)))
            .collect();
        let mut items = cell_items(mesh, complex, |v, _| v);
        for (w, wall) in complex.walls.iter().enumerate() {
            for &f in &wall.facets {
                let vs: Vec<u32> = mesh.facet_vertices(f).iter().map(|v| v.0).collect();
                items.push(wall_item(vs, complex, w));
            }
        }
        for (a, arc) in complex.arcs.iter().enumerate() {
            for &e in &arc.edges {
                let vs = mesh.edge_vertices(e).iter().map(|v| v.0).collect();
                items.push(arc_item(vs, a as i64, arc.singular));
            }
        }
        Scene::of(points, items, mesh.cell_count(), M::CORNERS_PER_CELL)
    }

    /// Flatten `complex` over `mesh` in an exploded view: each block moves
    /// by `factor` times the vector from the model's centre to its own, with
    /// its own copy of its vertices; wall facets and arc edges are written
    /// once per block they bound, moved with it.
    pub fn exploded<M: CellMesh>(mesh: &M, complex: &Complex, factor: f64) -> Scene {
        let g = Geometry::new(mesh, complex);
        let mut points = Vec::new();
        let mut copies: HashMap<(u32, u32), u32> = HashMap::new();
        let mut copy = |v: u32, b: u32| {
            *copies.entry((v, b)).or_insert_with(|| {
                points.push(g.exploded(v, b, factor));
                (points.len() - 1) as u32
            })
        };
        let mut items = cell_items(mesh, complex, &mut copy);
        for f in &g.faces {
            let vs = f.corners().iter().map(|&v| copy(v, f.block)).collect();
            items.push(wall_item(vs, complex, f.wall as usize));
        }
        for s in &g.segments {
            let vs = s.ends.iter().map(|&v| copy(v, s.block)).collect();
            items.push(arc_item(vs, i64::from(s.arc), s.singular));
        }
        Scene::of(points, items, mesh.cell_count(), M::CORNERS_PER_CELL)
    }

    /// Count the kinds of items (cells first, then facets, then edges).
    fn of(points: Vec<[f64; 3]>, items: Vec<Item>, cells: usize, corners: usize) -> Scene {
        let facets = items
            .iter()
            .filter(|i| matches!(i.vtk_type, VTK_QUAD | VTK_TRIANGLE))
            .count();
        let edges = items.len() - cells - facets;
        Scene {
            points,
            items,
            counts: [cells, facets, edges],
            cell_corners: corners,
        }
    }

    /// The integer fields per item, by name.
    pub fn int_fields(&self) -> [(&'static str, Vec<i64>); 4] {
        [
            ("block", self.items.iter().map(|i| i.block).collect()),
            ("wall", self.items.iter().map(|i| i.wall).collect()),
            ("arc", self.items.iter().map(|i| i.arc).collect()),
            ("singular", self.items.iter().map(|i| i.singular).collect()),
        ]
    }
}

/// The cells with their blocks; `vertex(v, block)` names the point written
/// for mesh vertex `v` of a cell of `block`.
fn cell_items<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    mut vertex: impl FnMut(u32, u32) -> u32,
) -> Vec<Item> {
    let cell_type = if M::CORNERS_PER_CELL == 8 {
        VTK_HEXAHEDRON
    } else {
        VTK_TETRA
    };
    (0..mesh.cell_count())
        .map(|c| {
            let b = complex.cell_block[c];
            let block = &complex.blocks[b.index()];
            Item {
                vertices: mesh
                    .cell_vertices(CellId::new(c))
                    .iter()
                    .map(|v| vertex(v.0, b.0))
                    .collect(),
                vtk_type: cell_type,
                block: i64::from(b.0),
                wall: -1,
                arc: -1,
                singular: 0,
                distance: 0.0,
                dims: [0, 1, 2].map(|k| block.dims[k].to_f64()),
            }
        })
        .collect()
}

/// A facet of wall `w`.
fn wall_item(vertices: Vec<u32>, complex: &Complex, w: usize) -> Item {
    let wall = &complex.walls[w];
    Item {
        vtk_type: if vertices.len() == 4 {
            VTK_QUAD
        } else {
            VTK_TRIANGLE
        },
        vertices,
        block: -1,
        wall: w as i64,
        arc: -1,
        singular: i64::from(wall.touches_singularity),
        distance: wall.distance.to_f64(),
        dims: [0.0; 3],
    }
}

/// An edge of arc `arc`.
fn arc_item(vertices: Vec<u32>, arc: i64, singular: bool) -> Item {
    Item {
        vertices,
        vtk_type: VTK_LINE,
        block: -1,
        wall: -1,
        arc,
        singular: i64::from(singular),
        distance: 0.0,
        dims: [0.0; 3],
    }
}

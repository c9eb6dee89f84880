//! What every writer writes: points, then cells, wall facets and arc edges,
//! each with the ids and values a viewer colours by.

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::ids::{CellId, VertexId};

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
        let cell_type = if M::CORNERS_PER_CELL == 8 {
            VTK_HEXAHEDRON
        } else {
            VTK_TETRA
        };
        let mut items = Vec::new();
        for c in 0..mesh.cell_count() {
            let c = CellId::new(c);
            items.push(Item {
                vertices: mesh.cell_vertices(c).iter().map(|v| v.0).collect(),
                vtk_type: cell_type,
                block: complex.cell_block[c.index()].0 as i64,
                wall: -1,
                arc: -1,
                singular: 0,
                distance: 0.0,
            });
        }
        for (w, wall) in complex.walls.iter().enumerate() {
            for &f in &wall.facets {
                let vs: Vec<u32> = mesh.facet_vertices(f).iter().map(|v| v.0).collect();
                items.push(Item {
                    vtk_type: if vs.len() == 4 {
                        VTK_QUAD
                    } else {
                        VTK_TRIANGLE
                    },
                    vertices: vs,
                    block: -1,
                    wall: w as i64,
                    arc: -1,
                    singular: i64::from(wall.touches_singularity),
                    distance: wall.distance.to_f64(),
                });
            }
        }
        let facets = items.len() - mesh.cell_count();
        for (a, arc) in complex.arcs.iter().enumerate() {
            for &e in &arc.edges {
                items.push(Item {
                    vertices: mesh.edge_vertices(e).iter().map(|v| v.0).collect(),
                    vtk_type: VTK_LINE,
                    block: -1,
                    wall: -1,
                    arc: a as i64,
                    singular: i64::from(arc.singular),
                    distance: 0.0,
                });
            }
        }
        let edges = items.len() - mesh.cell_count() - facets;
        Scene {
            points,
            items,
            counts: [mesh.cell_count(), facets, edges],
            cell_corners: M::CORNERS_PER_CELL,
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

//! The mesh a complex lives on, as plain arrays: for programs that keep
//! meshes as arrays (the Python bindings, numpy, meshio).

use super::run::{with_mesh, MeshComplex};
use crate::cells::CellMesh;
use crate::ids::{CellId, VertexId};

/// Vertex positions and cells of the mesh a complex lives on: the input's
/// hex mesh as brushfire holds it (unused vertices dropped, hexes
/// reoriented where needed), or a parametrization's tet mesh refined where
/// walls cross it. Cell `c` here is cell `c` of
/// [`Complex::cell_blocks`](crate::Complex::cell_blocks).
///
/// ```
/// use brushfire::{generate, run, Options};
///
/// let complexes = run(&generate::staircase().input(2)?, &Options::default())?;
/// let mc = complexes.mc();
/// let arrays = mc.mesh_arrays();
/// assert_eq!(arrays.corners, 8);
/// assert_eq!(arrays.cells.len(), 8 * mc.complex().cell_blocks().len());
/// assert!(arrays.cells.iter().all(|&v| (v as usize) < arrays.positions.len()));
/// # Ok::<(), brushfire::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshArrays {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Vertices per cell: 8 for hexes (VTK order), 4 for tets.
    pub corners: usize,
    /// The cells' vertices, `corners` per cell, cell after cell.
    pub cells: Vec<u32>,
}

impl MeshComplex<'_> {
    /// The mesh this complex lives on, as arrays.
    pub fn mesh_arrays(&self) -> MeshArrays {
        with_mesh!(self.mesh(), m => arrays(m))
    }
}

fn arrays<M: CellMesh>(mesh: &M) -> MeshArrays {
    let positions = (0..mesh.vertex_count())
        .map(|v| mesh.position(VertexId::new(v)))
        .collect();
    let corners = if mesh.cell_count() == 0 {
        0
    } else {
        mesh.cell_vertices(CellId::new(0)).len()
    };
    let mut cells = Vec::with_capacity(corners * mesh.cell_count());
    for c in 0..mesh.cell_count() {
        cells.extend(mesh.cell_vertices(CellId::new(c)).iter().map(|v| v.0));
    }
    MeshArrays {
        positions,
        corners,
        cells,
    }
}

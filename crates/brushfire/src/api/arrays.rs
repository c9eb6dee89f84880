//! The mesh a complex lives on, as plain arrays: for programs that keep
//! meshes as arrays (the Python bindings, numpy, meshio).

use super::run::{with_mesh, MeshComplex};
use crate::cells::CellMesh;
use crate::ids::{CellId, FacetId, VertexId};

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

    /// The vertices of facet `f` of the mesh it lives on (indices into
    /// [`MeshArrays::positions`]), in cyclic order as its first cell sees
    /// it: 4 for a hex mesh, 3 for tets. The facets of a wall are in
    /// [`Structure`](crate::Structure)'s `Wall::facets`.
    ///
    /// ```
    /// use brushfire::{generate, run, Options};
    ///
    /// let complexes = run(&generate::staircase().input(2)?, &Options::default())?;
    /// let mc = complexes.mc();
    /// let wall = &mc.structure()?.walls[0];
    /// assert_eq!(mc.facet_vertices(wall.facets[0]).len(), 4);
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    ///
    /// Panics when `f` is not a facet of the mesh.
    pub fn facet_vertices(&self, f: FacetId) -> Vec<u32> {
        with_mesh!(self.mesh(), m => m.facet_vertices(f).iter().map(|v| v.0).collect())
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

//! The SHA-256 of a mesh as Brushfire holds it, in a fixed byte layout, so
//! that a complex's file names the mesh it lives on whatever format the
//! mesh came in.

use sha2::{Digest, Sha256};

use crate::cells::CellMesh;
use crate::ids::CellId;

/// Lowercase hex SHA-256 of `mesh`: the cell kind, the counts, every
/// vertex position (little-endian `f64` bits), then per cell its corners
/// (little-endian `u32`) and its corners' exact parameters as text, each
/// followed by a separator byte.
pub(crate) fn mesh_sha256<M: CellMesh>(mesh: &M) -> String {
    let mut h = Sha256::new();
    h.update(M::KIND.as_bytes());
    for n in [mesh.vertex_count(), mesh.cell_count()] {
        h.update((n as u64).to_le_bytes());
    }
    for v in 0..mesh.vertex_count() {
        for x in mesh.position(crate::ids::VertexId::new(v)) {
            h.update(x.to_bits().to_le_bytes());
        }
    }
    for c in 0..mesh.cell_count() {
        let c = CellId::new(c);
        for (k, v) in mesh.cell_vertices(c).iter().enumerate() {
            h.update(v.0.to_le_bytes());
            for x in mesh.corner_param(c, k).iter() {
                h.update(x.to_string().as_bytes());
                h.update([0]);
            }
        }
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

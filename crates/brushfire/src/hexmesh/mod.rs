//! Hex meshes made from a complex, as values: the block-structured mesh
//! type, its combinatorial checks, its quality, smoothing, writers and
//! drawing.

mod check;
mod connectivity;
mod mesh;

pub use check::{
    check, euler_characteristics, singular_edges, Check, CheckFailure, CheckReport, EdgeValence,
    EulerCharacteristics, Expected,
};
pub use mesh::BlockMesh;

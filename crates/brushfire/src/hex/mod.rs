//! Hexahedral meshes: connectivity, the brush fire of paper Alg. 1, and the
//! hex pipeline.

mod cells;
mod fire;
mod mesh;
mod orient;
mod pipeline;

pub use mesh::HexMesh;
pub use pipeline::run;
pub use crate::io::RawHexMesh;

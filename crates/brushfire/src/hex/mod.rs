//! Hexahedral meshes: connectivity, the brush fire of paper Alg. 1, and the
//! torus cuts that make a hex mesh the pipeline's terrain.

mod cells;
mod fire;
mod mesh;
mod orient;
mod serial;
mod terrain;

pub use crate::io::RawHexMesh;
pub use mesh::HexMesh;

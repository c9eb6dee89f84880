//! Hexahedral meshes: connectivity, the brush fire of paper Alg. 1, and the
//! hex pipeline.

mod cells;
mod fire;
mod mesh;
mod orient;
mod pipeline;
mod raw;
pub(crate) mod tables;

pub use fire::{FireRule, Ignition};
pub use mesh::HexMesh;
pub use pipeline::run;
pub use raw::RawHexMesh;
pub use tables::HEX_FACES;

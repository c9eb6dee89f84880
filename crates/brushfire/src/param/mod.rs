//! Seamless parametrizations on tet meshes: the input checks, the refinable
//! tet arena, the exact brush fire of paper Alg. 2, and the param pipeline.

pub mod geom;
pub(crate) mod tables;
pub mod mesh;
pub mod turns;
pub mod input;

//! Seamless parametrizations on tet meshes: the input checks, the refinable
//! tet arena, the exact brush fire of paper Alg. 2, and the param pipeline.

pub mod arena;
pub mod fire;
pub mod geom;
pub mod input;
pub mod mesh;
pub mod output;
pub mod pipeline;
pub mod sanitize;
pub mod turns;

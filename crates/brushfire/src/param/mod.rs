//! Seamless parametrizations on tet meshes: the input checks, the refinable
//! tet arena, the exact brush fire of paper Alg. 2, and the torus cuts that make a
//! parametrization the pipeline's terrain.

pub mod arena;
mod cut;
pub mod fire;
pub mod geom;
pub mod input;
mod lineage;
pub mod mesh;
pub mod output;
mod rounded;
pub mod sanitize;
mod serial;
mod terrain;
mod transitions;
pub mod turns;
mod wall_area;

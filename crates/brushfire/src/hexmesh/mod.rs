//! Hex meshes made from a complex, as values: the block-structured mesh
//! type ([`BlockMesh`]), its combinatorial checks ([`check`]), its quality
//! ([`QualityStats`]), smoothing ([`smooth`]), writers ([`write`]) and
//! drawing ([`geometry`]).

mod check;
mod connectivity;
mod geometry;
mod mesh;
mod nearest;
mod quality;
mod smooth;
pub mod write;

pub use check::{
    check, euler_characteristics, singular_edges, Check, CheckFailure, CheckReport, EdgeValence,
    EulerCharacteristics, Expected,
};
pub use geometry::geometry;
pub use mesh::BlockMesh;
pub use quality::{scaled_jacobian, scaled_jacobians, QualityStats};
pub use smooth::{smooth, BoundarySurface, SmoothReport};

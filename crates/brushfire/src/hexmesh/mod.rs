//! Hex meshes from the motorcycle complex (paper Sec. 7.1): one integer
//! length per arc (quantization), a per-block reparametrization σ onto the
//! quantized boxes, and the hexes extracted through φ⁻¹∘σ⁻¹; or ψ = σ∘φ
//! materialized on a refinement of the tet mesh as an exact integer-grid map.
//! The result is a value, a block-structured mesh ([`BlockMesh`]) with its
//! combinatorial checks ([`check`]), quality ([`QualityStats`]), smoothing
//! ([`smooth`]), writers ([`write`](mod@write)) and drawing ([`geometry`]).

mod check;
mod clip;
mod collapse;
mod connectivity;
mod cutting;
mod embed;
mod extract;
mod failure;
mod geometry;
mod igm;
mod igm_check;
mod igm_map;
mod layout;
mod mesh;
mod nearest;
mod parametric;
mod quality;
pub mod quantize;
mod run;
mod sigma;
mod smooth;
mod tiles;
pub mod write;

#[cfg(test)]
mod igm_tests;
#[cfg(test)]
mod igm_timing;
#[cfg(test)]
mod test_lengths;
#[cfg(test)]
pub(crate) mod tests;

#[cfg(test)]
use crate::complex::Complex;
#[cfg(test)]
use crate::error::InternalError;

pub use check::{
    check, euler_characteristics, singular_edges, CheckReport, EulerCharacteristics, Expected,
};
pub(crate) use embed::{BlockCells, Embedded};
#[cfg(test)]
use extract::Extracted;
pub use failure::{Check, CheckFailure, EdgeValence};
pub use geometry::geometry;
pub(crate) use igm::igm_text;
#[cfg(test)]
use igm::materialize;
#[cfg(test)]
use igm_map::{Igm, IgmDefect};
#[cfg(test)]
use layout::Layout;
pub use mesh::BlockMesh;
pub use parametric::ParametricViolation;
pub use quality::{scaled_jacobian, scaled_jacobians, QualityStats};
pub(crate) use run::hexmesh_of;
pub use run::{
    HexMeshOptions, HexMeshResult, HexMeshSeconds, HexMeshStatistics, QuantizedComplex, Sizing,
};
#[cfg(test)]
use sigma::BlockSigma;
pub(crate) use sigma::Combination;
pub use smooth::{smooth, BoundarySurface, SmoothReport};

/// The hexes of `complex` over `mesh` when its segments are `lengths` long
/// (each at least 1, satisfying Eq. 3 on every tile), after P1 and P3.
#[cfg(test)]
pub(crate) fn realize<M: Embedded>(
    mesh: &M,
    complex: &Complex,
    layout: &Layout,
    lengths: &[u64],
) -> Result<Extracted, InternalError> {
    run::Quantized::new(complex, layout.clone(), lengths.to_vec())?.extract(mesh, complex)
}

//! Hex meshes from the motorcycle complex (paper Sec. 7.1): one integer
//! length per arc (quantization), a per-block reparametrization σ onto the
//! quantized boxes, and the hexes extracted through φ⁻¹∘σ⁻¹.

mod embed;
mod extract;
mod layout;
mod parametric;
pub mod quantize;
mod sigma;
mod tiles;

#[cfg(test)]
mod tests;

use crate::complex::Complex;
use crate::error::InternalError;

pub(crate) use embed::Embedded;
pub(crate) use extract::Extracted;
pub(crate) use layout::Layout;
pub use parametric::ParametricViolation;
pub(crate) use sigma::BlockSigma;

/// The hexes of `complex` over `mesh` when its arcs are `lengths` long
/// (each at least 1, satisfying Eq. 3 on every wall).
pub(crate) fn realize<M: Embedded>(
    mesh: &M,
    complex: &Complex,
    layout: &Layout,
    lengths: &[u64],
) -> Result<Extracted, InternalError> {
    let failed = |v: ParametricViolation| InternalError::new("hex meshing", v.to_string());
    parametric::check_lengths(layout, lengths).map_err(failed)?;
    let sigmas = (0..complex.blocks.len())
        .map(|b| BlockSigma::new(complex, layout, b, lengths))
        .collect::<Result<Vec<_>, _>>()?;
    let out = extract::extract(mesh, complex, layout, &sigmas, lengths)?;
    parametric::check_counts(complex, layout, &sigmas, lengths, &out).map_err(failed)?;
    Ok(out)
}

//! Brushfire computes the 3D motorcycle complex of a solid (Brückler et al.,
//! *The 3D Motorcycle Complex for Structured Volume Decomposition*,
//! Eurographics 2022): a partition of a hex mesh, or of a tet mesh with a
//! seamless parametrization, into few regular cuboid blocks.
//!
//! Read an [`Input`], [`run`] the pipeline, and look at the [`Complexes`]:
//! the raw motorcycle complex, its reductions MC⁺ and MC, and the base
//! complex BC and its reduction BC⁻, each a [`Complex`] on the mesh it lives
//! on ([`MeshComplex`]), to [`validate()`] and [`write()`].
//!
//! ```
//! use brushfire::{run, Input, Options, ReadOptions};
//!
//! // A parametrization shipped with the crate: five wedges of tets around
//! // a singular edge of valence 5.
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
//! let input = Input::read(path, &ReadOptions::default())?;
//! let complexes = run(&input, &Options::default())?;
//! assert_eq!(complexes.raw().complex().block_count(), 5);
//! assert_eq!(complexes.mc().complex().block_count(), 3);
//! # Ok::<(), brushfire::Error>(())
//! ```
//!
//! A complex becomes a hex mesh with [`Complexes::hex_mesh`] (paper
//! Sec. 7.1): integer arc lengths, one grid of hexes per block, every check
//! run on the result ([`HexMeshOptions`], [`BlockMesh`]).
//!
//! The parts beyond the front door: [`error`] (what can go wrong, typed),
//! [`stats`] (the statistics' parts), [`generate`] (built-in models),
//! [`render`] (PNG pictures), [`view`] (an HTML viewer page), [`ids`]
//! (the element ids violations name) and [`hexmesh`] (the mesher's parts:
//! checks, quality, smoothing, writers, the quantization).

#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

mod api;
mod cells;
mod complex;
mod csr;
pub mod error;
mod exact;
mod fire;
mod frame;
pub mod generate;
mod hex;
pub mod hexmesh;
pub mod ids;
mod io;
mod par;
mod param;
mod pipeline;
mod reduce;
pub mod render;
mod search;
mod seeded;
mod shapes;
mod sparse;
pub mod stats;
mod tmesh;
mod topology;
mod validate;
pub mod view;
mod walls;

#[cfg(test)]
mod tests;

pub use api::structure;
pub use api::structure::Structure;
pub use api::{
    run, validate, write, write_file, write_to, Complexes, Format, Input, MeshArrays, MeshComplex,
    Outputs, Parametrization, ReadOptions, Sanitize, Which, WriteOptions, INPUT_EXTENSIONS,
};
pub use complex::Complex;
pub use error::{Error, Result};
pub use exact::Rational;
pub use hexmesh::{
    BlockMesh, HexMeshOptions, HexMeshResult, HexMeshStatistics, QuantizedComplex, Sizing,
};
pub use param::sanitize::SanitizeReport;
pub use pipeline::Options;
pub use reduce::McPlusRule;
pub use search::Effort;
pub use stats::Statistics;
pub use tmesh::{Conformity, TMesh, TMeshCell, TMeshComplex, TMeshOptions, TMeshStatistics};
pub use validate::{Validation, Violation};

#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
struct ReadmeDoctests;

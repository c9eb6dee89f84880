//! Brushfire computes the 3D motorcycle complex of a solid (Brückler et al.,
//! *The 3D Motorcycle Complex for Structured Volume Decomposition*,
//! Eurographics 2022): a partition of a hex mesh, or of a tet mesh with a
//! seamless parametrization, into few regular cuboid blocks.
//!
//! The pipeline runs in stages, each a type: a mesh ([`hex::HexMesh`]) is
//! burnt into [`walls::Walls`], discovered into a [`complex::Complex`],
//! reduced ([`reduce`]) and checked ([`validate`]).
//!
//! ```
//! use brushfire::{generate, hex, pipeline::Options};
//!
//! // Five wedges of hex grid around an edge: one singular edge of valence 5.
//! let mesh = generate::wedges(5, 1).hex_mesh(2).unwrap();
//! let out = hex::run(&mesh, &Options::default()).unwrap();
//! assert_eq!(out.raw.blocks.len(), 5);
//! assert_eq!(out.mc.blocks.len(), 3);
//! ```

#![warn(missing_docs)]

pub mod analysis;
pub mod cells;
pub mod complex;
mod csr;
pub mod error;
pub mod exact;
mod fire;
pub mod frame;
pub mod generate;
pub mod hex;
pub mod ids;
pub mod io;
pub mod param;
pub mod pipeline;
pub mod reduce;
pub mod render;
mod shapes;
pub mod stats;
mod topology;
pub mod validate;
pub mod view;
pub mod walls;

pub use error::{Error, Result};

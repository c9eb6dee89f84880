//! Generated inputs: models with known complexes for tests, examples and
//! the demo, built in code so that nothing depends on files.
//!
//! ```
//! use brushfire::{generate, run, Options};
//!
//! // An L of three coarse hexes, each refined into 2 × 2 × 2.
//! let input = generate::l_shape().input(2)?;
//! assert_eq!(input.cell_count(), 24);
//! let complexes = run(&input, &Options::default())?;
//! assert_eq!(complexes.mc().complex().block_count(), 2);
//! # Ok::<(), brushfire::Error>(())
//! ```

mod file;
mod layout;
mod models;
mod noise;
mod tets;

pub use file::{parse_only, GENERATED_EXTENSIONS, MAX_GENERATED_HEXES};
pub use layout::Layout;
pub use models::{bracket, cube, l_shape, model, polycube, staircase, torus, wedges, MODELS};
pub use noise::perturbed;
#[cfg(test)]
pub(crate) use tets::tetrahedralize_mesh;
pub use tets::{tetrahedralize, MAX_GENERATED_TETS, TETS_PER_HEX};

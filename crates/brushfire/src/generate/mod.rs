//! Generated inputs: models with known complexes for tests and the demo,
//! built in code so that nothing depends on files.

mod layout;
mod models;
mod noise;
mod tets;

pub use layout::Layout;
pub use models::{bracket, cube, l_shape, polycube, staircase, torus, wedges};
pub use noise::perturbed;
pub use tets::tetrahedralize;

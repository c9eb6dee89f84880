//! The front door: read an input, run the pipeline, validate and write the
//! complexes. Everything a caller needs is re-exported at the crate root.

mod input;
mod invariants;
mod output;
pub(crate) mod run;

pub use input::{Input, Parametrization, ReadOptions, Sanitize, INPUT_EXTENSIONS};
pub(crate) use input::Source;
pub use output::{write, write_to, Format, WriteOptions};
pub use run::{run, Complexes, MeshComplex, Which};

use crate::validate::Validation;

/// Check that `complex` is a valid block complex over its mesh (see
/// [`Validation`]). The pipeline already runs this on every complex it
/// builds (unless [`Options::validate`](crate::Options::validate) is off).
///
/// ```
/// use brushfire::{generate, run, validate, Options};
///
/// let input = generate::staircase().input(2)?;
/// let options = Options { validate: false, ..Options::default() };
/// let complexes = run(&input, &options)?;
/// let report = validate(&complexes.mc());
/// assert!(report.is_valid(), "{report}");
/// # Ok::<(), brushfire::Error>(())
/// ```
pub fn validate(complex: &MeshComplex<'_>) -> Validation {
    run::with_mesh!(complex.mesh(), m => crate::validate::validate(m, complex.complex()))
}

//! The front door: read an input, run the pipeline, validate and write the
//! complexes. Everything a caller needs is re-exported at the crate root.

mod arrays;
mod hexmesh;
mod input;
pub(crate) mod invariants;
mod output;
pub(crate) mod run;
mod statistics;
pub mod structure;
mod tmesh;

pub use arrays::MeshArrays;
pub(crate) use input::Source;
pub use input::{Input, Parametrization, ReadOptions, Sanitize, INPUT_EXTENSIONS};
pub use output::{write, write_file, write_to, Format, Outputs, WriteOptions};
pub use run::{run, Complexes, MeshComplex, Which};

use crate::render::Geometry;
use crate::validate::Validation;

impl Geometry {
    /// Flatten a complex on its mesh for drawing.
    pub fn of(complex: &MeshComplex<'_>) -> Geometry {
        run::with_mesh!(complex.mesh(), m => Geometry::new(m, complex.complex()))
    }
}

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
///
/// On the raw complex, the MC⁺ (both unless built by sparse serial
/// construction) and the base complex of a run it also checks that every
/// singular arc and singular node lies on block edges, never inside a
/// block's face (the MC and the BC⁻ may put them there). On a
/// parametrization's refined mesh it also checks that the pieces of every
/// input tet tile it exactly (they are the leaves of its recorded splits,
/// each at a point inside its edge), so they add up to its exact parametric
/// volume.
pub fn validate(complex: &MeshComplex<'_>) -> Validation {
    let mut report = run::with_mesh!(complex.mesh(), m => if complex.singular_on_edges() {
        crate::validate::validate_singular_on_edges(m, complex.complex())
    } else {
        crate::validate::validate(m, complex.complex())
    });
    if let (run::MeshRef::Tet(refined), Source::Param(input)) =
        (complex.mesh(), complex.input().source())
    {
        if let Some(tet) = refined.refinement_mismatch(&input.mesh) {
            report.fail(crate::validate::Violation::RefinementVolume { tet });
        }
    }
    report
}

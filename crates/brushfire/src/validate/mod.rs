//! The validator: checks that a complex is a valid cuboid block complex over
//! its mesh. It runs in release builds, from the library and the CLI, and
//! every test that builds a complex calls it.
//!
//! What it checks:
//! - every cell is in exactly one block; cells meet across a non-wall facet
//!   only inside one block and only with consistent charts;
//! - every block is the box `[0, dims]` in its chart: its cells lie inside
//!   and their parametric volumes add up to the box's;
//! - every wall facet lies on the face of each adjacent block that its wall
//!   side names, the block faces' wall lists match the walls' sides, and each
//!   face is covered exactly (areas add up);
//! - mesh edges on block edges belong to arcs, block corners are nodes;
//! - arcs are chains of edges between nodes with the same walls and sectors
//!   all along, exactly the singular, branching or bent edges are arc edges,
//!   and every singular edge lies on a singular arc;
//! - every cell is positively oriented in the parametrization;
//! - in the raw complex, the MC⁺ and the base complex (not in the MC or the
//!   BC⁻): every singular arc is an edge of each block around it and every
//!   singular node lies on an edge of each block around it, never inside a
//!   block's face ([`validate_singular_on_edges`]).

mod arcs;
mod blocks;
mod corners;
mod singular;
mod violation;

pub use violation::Violation;

use rayon::prelude::*;

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::InternalError;

/// How many violations a report keeps in full.
const KEPT: usize = 20;

/// What the validator found: the first violations (up to 20) and how many
/// there were in all.
///
/// ```
/// use brushfire::{generate, run, validate, Options};
///
/// let complexes = run(&generate::l_shape().input(2)?, &Options::default())?;
/// let report = validate(&complexes.raw());
/// assert!(report.is_valid());
/// assert_eq!(report.count(), 0);
/// assert!(report.violations().is_empty());
/// # Ok::<(), brushfire::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Validation {
    violations: Vec<Violation>,
    count: usize,
}

/// The validator's report, by its role inside the crate.
pub(crate) type Report = Validation;

impl Validation {
    /// True when nothing is wrong.
    pub fn is_valid(&self) -> bool {
        self.count == 0
    }

    /// The first violations found, in the order found.
    pub fn violations(&self) -> &[Violation] {
        &self.violations
    }

    /// How many violations there were in all.
    pub fn count(&self) -> usize {
        self.count
    }

    pub(crate) fn fail(&mut self, violation: Violation) {
        if self.violations.len() < KEPT {
            self.violations.push(violation);
        }
        self.count += 1;
    }

    /// Add the violations of `later`, found after this report's: the same
    /// report as if they had been found here.
    fn absorb(&mut self, later: Validation) {
        let room = KEPT.saturating_sub(self.violations.len());
        self.violations
            .extend(later.violations.into_iter().take(room));
        self.count += later.count;
    }

    /// `Ok` for a valid complex, otherwise an internal error naming what is
    /// broken (a complex the engine built must be valid).
    pub(crate) fn into_result(self, what: &str) -> Result<(), InternalError> {
        if self.is_valid() {
            return Ok(());
        }
        Err(InternalError::new(
            "validation",
            format!("the {what} has {self}"),
        ))
    }
}

impl std::fmt::Display for Validation {
    /// `valid`, or the count and the first violations.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.is_valid() {
            return write!(f, "valid");
        }
        write!(f, "{} violations; first: ", self.count)?;
        for (i, v) in self.violations.iter().enumerate() {
            if i > 0 {
                write!(f, "; ")?;
            }
            write!(f, "{v}")?;
        }
        Ok(())
    }
}

/// The most elements per parallel task in the validator's passes over
/// cells, facets and edges.
const CHUNK: usize = 1 << 14;

/// About what a cell's or an edge's checks cost, in instructions: 1.5–4 K
/// (FEMUR_SHELL0; see [`crate::par`]).
const ELEMENT_COST: usize = 1_500;

/// Elements per parallel task in a pass over `n` cells, facets or edges:
/// [`CHUNK`], or fewer on a small mesh ([`crate::par::per_task`]). The
/// reports are merged in order, so the tasks' sizes do not change them.
fn chunk(n: usize) -> usize {
    crate::par::per_task(n, ELEMENT_COST, CHUNK)
}

/// Run `check` on every element of `0..n` in parallel chunks of `chunk`,
/// each with a scratch state from `scratch` and a report of its own, and
/// add the reports to `r` in order: the same report as one pass in order,
/// with any number of threads.
fn in_chunks<S>(
    r: &mut Report,
    n: usize,
    chunk: usize,
    scratch: impl Fn() -> S + Sync,
    check: impl Fn(&mut S, usize, &mut Report) + Sync,
) {
    let parts: Vec<Report> = (0..n.div_ceil(chunk))
        .into_par_iter()
        .map(|k| {
            let (mut state, mut part) = (scratch(), Report::default());
            for i in k * chunk..((k + 1) * chunk).min(n) {
                check(&mut state, i, &mut part);
            }
            part
        })
        .collect();
    for part in parts {
        r.absorb(part);
    }
}

/// Check `complex` against `mesh`.
pub(crate) fn validate<M: CellMesh>(mesh: &M, complex: &Complex) -> Report {
    let mut report = Report::default();
    if complex.cell_block.len() != mesh.cell_count()
        || complex.cell_chart.len() != mesh.cell_count()
        || complex.facet_wall.len() != mesh.facet_count()
        || complex.facet_flip.len() != mesh.facet_count()
        || complex.edge_arc.len() != mesh.edge_count()
        || complex.vertex_node.len() != mesh.vertex_count()
    {
        report.fail(Violation::MapSizes);
        return report;
    }
    blocks::check_cells(mesh, complex, &mut report);
    blocks::check_walls(mesh, complex, &mut report);
    arcs::check_edges(mesh, complex, &mut report);
    arcs::check_arcs(mesh, complex, &mut report);
    report
}

/// Check `complex` against `mesh` like [`validate`], and that its
/// singularities lie on block edges: the raw complex, the MC⁺ and the base
/// complex must pass this.
pub(crate) fn validate_singular_on_edges<M: CellMesh>(mesh: &M, complex: &Complex) -> Report {
    let mut report = validate(mesh, complex);
    if report.violations.first() != Some(&Violation::MapSizes) {
        singular::check_on_block_edges(mesh, complex, &mut report);
    }
    report
}

//! T-meshes for solid T-splines (paper Sec. 7.2): ring refinement of depth
//! `L` around every singular arc of a cuboid complex, non-conforming (cuts
//! stop at block boundaries, for the MC⁺) or conforming (cuts go on as
//! sheets, for the base complex).
//!
//! - `faces`: each block face's wall pieces and arc lines in the block's chart;
//! - `rings`: the walls emanating from singular arcs, their distances `D`,
//!   the cuts at `i·D/(L+1)` and the ring fix-up;
//! - `sheets`: conforming propagation across walls;
//! - `check`: the refined complex is a cuboid complex, consistent across walls;
//! - `output`: placing the cells in space, `.vtu`, JSON and a drawing.

mod check;
mod faces;
mod output;
mod rings;
mod sheets;
#[cfg(test)]
mod tests;

use serde::Serialize;

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::{Error, InternalError};
use crate::exact::Rational;
use crate::hexmesh::Embedded;
use faces::Faces;
use rings::{Cuts, RingWall};

pub(crate) use output::{geometry, json, vtu};

/// Which complex is refined.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TMeshComplex {
    /// The regular-irreducible MC⁺: every singular arc on block edges.
    McPlus,
    /// The base complex.
    Bc,
}

impl TMeshComplex {
    /// `mc-plus` or `bc`.
    pub fn name(self) -> &'static str {
        match self {
            TMeshComplex::McPlus => "mc-plus",
            TMeshComplex::Bc => "bc",
        }
    }
}

/// Whether cuts stop at block boundaries or go on as sheets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Conformity {
    /// NC: cuts span their block and stop there; their traces on other
    /// blocks' faces are T-junctions (outside the rings).
    NonConforming,
    /// CF: a cut whose trace crosses a wall goes on into the block across,
    /// until it reaches the boundary or closes: no T-junction anywhere.
    Conforming,
}

/// What T-mesh to make.
#[derive(Clone, Debug)]
pub struct TMeshOptions {
    /// `L`: the rings per emanating wall, at `i·D/(L+1)`, `i = 1..=L`
    /// (default 2).
    pub layers: u32,
    /// The complex refined (default the MC⁺).
    pub complex: TMeshComplex,
    /// NC or CF; `None` (the default) is NC on the MC⁺ and CF on the base
    /// complex, as the paper's Fig. 15 compares them.
    pub conformity: Option<Conformity>,
    /// The most cells to make; more is an error (default 50 million).
    pub max_cells: u64,
}

impl Default for TMeshOptions {
    fn default() -> TMeshOptions {
        TMeshOptions {
            layers: 2,
            complex: TMeshComplex::McPlus,
            conformity: None,
            max_cells: 50_000_000,
        }
    }
}

impl TMeshOptions {
    /// The conformity asked for, or the complex's default.
    pub fn conformity(&self) -> Conformity {
        self.conformity.unwrap_or(match self.complex {
            TMeshComplex::McPlus => Conformity::NonConforming,
            TMeshComplex::Bc => Conformity::Conforming,
        })
    }
}

/// One cell of a T-mesh: a box in its block's chart.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TMeshCell {
    /// Its block in the unrefined complex.
    pub block: usize,
    /// Its grid position in the block (cut intervals along u, v, w).
    pub grid: [usize; 3],
    /// Its lowest corner in the block's chart.
    pub lo: [Rational; 3],
    /// Its highest corner.
    pub hi: [Rational; 3],
}

impl TMeshCell {
    /// Its knot intervals: its extent along u, v and w.
    pub fn knots(&self) -> [Rational; 3] {
        std::array::from_fn(|i| &self.hi[i] - &self.lo[i])
    }
}

/// The counts of a T-mesh (the paper's Fig. 15 statistic is `added`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct TMeshStatistics {
    /// The complex refined.
    pub complex: TMeshComplex,
    /// NC or CF.
    pub conformity: Conformity,
    /// `L`.
    pub layers: u32,
    /// Blocks before refinement.
    pub blocks: usize,
    /// Cells after.
    pub cells: usize,
    /// `+X = cells − blocks`: the refinement-induced cells.
    pub added: usize,
    /// The singular arcs refined around.
    pub ring_arcs: usize,
    /// The walls emanating from them (boundary facets included).
    pub ring_walls: usize,
}

/// A T-mesh: a cuboid complex refined around its singular arcs, each block
/// a tensor grid of cells (see [`crate::Complexes::t_mesh`]).
#[derive(Clone, Debug)]
pub struct TMesh {
    complex: TMeshComplex,
    conformity: Conformity,
    layers: u32,
    /// Per block, its extent.
    dims: Vec<[Rational; 3]>,
    /// Per block and axis, the cuts across it, ascending.
    cuts: Cuts,
    faces: Faces,
    rings: Vec<RingWall>,
    /// Per block, its grid's vertices in space, u fastest.
    points: Vec<Vec<[f64; 3]>>,
}

impl TMesh {
    /// The counts.
    pub fn statistics(&self) -> TMeshStatistics {
        let cells = self.cell_count();
        let arcs: std::collections::BTreeSet<_> = self.rings.iter().map(|w| w.arc).collect();
        TMeshStatistics {
            complex: self.complex,
            conformity: self.conformity,
            layers: self.layers,
            blocks: self.dims.len(),
            cells,
            added: cells - self.dims.len(),
            ring_arcs: arcs.len(),
            ring_walls: self.rings.len(),
        }
    }

    /// The number of cells.
    pub fn cell_count(&self) -> usize {
        self.cuts.iter().map(grid_cells).sum()
    }

    /// Per block, the cut coordinates across u, v and w, ascending.
    pub fn block_cuts(&self, block: usize) -> [Vec<Rational>; 3] {
        self.cuts[block]
            .each_ref()
            .map(|s| s.iter().cloned().collect())
    }

    /// The cells, block by block, u fastest.
    pub fn cells(&self) -> impl Iterator<Item = TMeshCell> + '_ {
        (0..self.dims.len()).flat_map(move |b| {
            let lines = self.lines(b);
            let n = lines.each_ref().map(|l| l.len() - 1);
            (0..n[2]).flat_map(move |z| {
                let lines = lines.clone();
                (0..n[1]).flat_map(move |y| {
                    let lines = lines.clone();
                    (0..n[0]).map(move |x| {
                        let g = [x, y, z];
                        TMeshCell {
                            block: b,
                            grid: g,
                            lo: std::array::from_fn(|i| lines[i][g[i]].clone()),
                            hi: std::array::from_fn(|i| lines[i][g[i] + 1].clone()),
                        }
                    })
                })
            })
        })
    }

    /// Check the refined complex: every cell a box of positive size, the
    /// cells tiling their blocks, wall pieces matching across, no
    /// T-junction inside a ring, and none at all when conforming. `Err`
    /// names the first problem.
    pub fn check(&self) -> Result<(), String> {
        check::check(self)
    }

    /// Block `b`'s grid lines per axis: 0, the cuts, its extent.
    fn lines(&self, b: usize) -> [Vec<Rational>; 3] {
        std::array::from_fn(|i| {
            std::iter::once(Rational::ZERO)
                .chain(self.cuts[b][i].iter().cloned())
                .chain(std::iter::once(self.dims[b][i].clone()))
                .collect()
        })
    }
}

/// The cells of one block's tensor grid.
fn grid_cells(axes: &[std::collections::BTreeSet<Rational>; 3]) -> usize {
    axes.iter().map(|s| s.len() + 1).product()
}

/// The limit error for a T-mesh of at least `cells` cells, more than `max`
/// (the input is named by the front door).
pub(super) fn too_many(cells: u64, max: u64) -> Error {
    Error::TMeshLimit {
        path: std::path::PathBuf::new(),
        cells,
        max_cells: max,
    }
}

/// Refine `complex` over `mesh` as `options` ask, and check the result.
pub(crate) fn t_mesh_of<M: CellMesh + Embedded>(
    mesh: &M,
    complex: &Complex,
    options: &TMeshOptions,
) -> Result<TMesh, Error> {
    let faces = Faces::of(mesh, complex);
    let rings = rings::ring_walls(mesh, complex, &faces);
    let dims: Vec<[Rational; 3]> = complex.blocks.iter().map(|b| b.dims.clone()).collect();
    let limit = usize::try_from(options.max_cells).unwrap_or(usize::MAX);
    let mut cuts = rings::ring_cuts(&dims, &rings, options.layers, limit)?;
    let conformity = options.conformity();
    if conformity == Conformity::Conforming {
        sheets::propagate(&faces, &mut cuts, limit)?;
    }
    let cells: u64 = cuts.iter().map(|c| grid_cells(c) as u64).sum();
    if cells > options.max_cells {
        return Err(too_many(cells, options.max_cells));
    }
    let mut t = TMesh {
        complex: options.complex,
        conformity,
        layers: options.layers,
        dims,
        cuts,
        faces,
        rings,
        points: Vec::new(),
    };
    t.points = output::place(mesh, complex, &t)?;
    t.check()
        .map_err(|m| InternalError::new("T-mesh check", m))?;
    Ok(t)
}

//! Per cell, the map from its chart to its block's chart: exact transitions,
//! or, on a mesh with integral charts (hex meshes), rotations with integer
//! shifts at a fifth of the memory.

use std::borrow::Cow;

use crate::frame::{Dir, GridTransition, Rotation, Transition};

/// The charts of a complex's cells, cell for cell.
#[derive(Clone, Debug)]
pub(crate) enum CellCharts {
    /// Exact transitions (a parametrization's cells).
    Exact(Vec<Transition>),
    /// Integer transitions (a hex mesh's unit cubes).
    Grid(Vec<GridTransition>),
}

impl CellCharts {
    /// Number of cells.
    pub fn len(&self) -> usize {
        match self {
            CellCharts::Exact(v) => v.len(),
            CellCharts::Grid(v) => v.len(),
        }
    }

    /// Cell `c`'s map, exact.
    #[inline]
    pub fn get(&self, c: usize) -> Cow<'_, Transition> {
        match self {
            CellCharts::Exact(v) => Cow::Borrowed(&v[c]),
            CellCharts::Grid(v) => Cow::Owned(v[c].to_exact()),
        }
    }

    /// Cell `c`'s map in integers, when the charts are integral.
    #[inline]
    pub fn grid(&self, c: usize) -> Option<GridTransition> {
        match self {
            CellCharts::Exact(_) => None,
            CellCharts::Grid(v) => Some(v[c]),
        }
    }

    /// The rotational part of cell `c`'s map.
    #[inline]
    pub fn rotation(&self, c: usize) -> Rotation {
        match self {
            CellCharts::Exact(v) => v[c].rotation,
            CellCharts::Grid(v) => v[c].rotation,
        }
    }

    /// The image of a direction under cell `c`'s map.
    #[inline]
    pub fn apply_dir(&self, c: usize, d: Dir) -> Dir {
        self.rotation(c).apply_dir(d)
    }

    /// The exact transitions, made so first when the charts are integral
    /// (for tests that break a complex on purpose).
    #[cfg(test)]
    pub fn exact_mut(&mut self) -> &mut Vec<Transition> {
        if let CellCharts::Grid(v) = self {
            *self = CellCharts::Exact(v.iter().copied().map(GridTransition::to_exact).collect());
        }
        match self {
            CellCharts::Exact(v) => v,
            CellCharts::Grid(_) => unreachable!("made exact above"),
        }
    }
}

//! Per cell, the map from its chart to its block's chart: exact transitions,
//! or, on a mesh with integral charts (hex meshes), rotations with integer
//! shifts at a fifth of the memory (a tenth when every shift fits 16 bits).

use std::borrow::Cow;

use crate::frame::{Dir, GridTransition, Rotation, Transition};

/// The charts of a complex's cells, cell for cell.
#[derive(Clone, Debug)]
pub(crate) enum CellCharts {
    /// Exact transitions (a parametrization's cells).
    Exact(Vec<Transition>),
    /// Integer transitions (a hex mesh's unit cubes).
    Grid(Vec<GridTransition>),
    /// Integer transitions whose shifts all fit 16 bits (8 bytes a cell).
    Short(Vec<ShortTransition>),
}

/// A [`GridTransition`] with 16-bit shifts.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ShortTransition {
    rotation: Rotation,
    shift: [i16; 3],
}

impl ShortTransition {
    #[inline]
    fn widen(self) -> GridTransition {
        GridTransition {
            rotation: self.rotation,
            shift: self.shift.map(i32::from),
        }
    }
}

impl CellCharts {
    /// Integer charts, kept in 16 bits when every shift fits.
    pub fn integral(charts: Vec<GridTransition>) -> CellCharts {
        let short = |t: GridTransition| {
            let [x, y, z] = t.shift.map(i16::try_from);
            Some(ShortTransition {
                rotation: t.rotation,
                shift: [x.ok()?, y.ok()?, z.ok()?],
            })
        };
        if !charts.iter().all(|&t| short(t).is_some()) {
            return CellCharts::Grid(charts);
        }
        // Converted in the charts' own allocation (the standard library
        // collects in place into a smaller element), then shrunk: the two
        // are not held at once.
        let mut v: Vec<ShortTransition> = (charts.into_iter())
            .map(|t| short(t).expect("checked above"))
            .collect();
        v.shrink_to_fit();
        CellCharts::Short(v)
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        match self {
            CellCharts::Exact(v) => v.len(),
            CellCharts::Grid(v) => v.len(),
            CellCharts::Short(v) => v.len(),
        }
    }

    /// Cell `c`'s map, exact.
    #[inline]
    pub fn get(&self, c: usize) -> Cow<'_, Transition> {
        match self {
            CellCharts::Exact(v) => Cow::Borrowed(&v[c]),
            CellCharts::Grid(v) => Cow::Owned(v[c].to_exact()),
            CellCharts::Short(v) => Cow::Owned(v[c].widen().to_exact()),
        }
    }

    /// Cell `c`'s map in integers, when the charts are integral.
    #[inline]
    pub fn grid(&self, c: usize) -> Option<GridTransition> {
        match self {
            CellCharts::Exact(_) => None,
            CellCharts::Grid(v) => Some(v[c]),
            CellCharts::Short(v) => Some(v[c].widen()),
        }
    }

    /// The rotational part of cell `c`'s map.
    #[inline]
    pub fn rotation(&self, c: usize) -> Rotation {
        match self {
            CellCharts::Exact(v) => v[c].rotation,
            CellCharts::Grid(v) => v[c].rotation,
            CellCharts::Short(v) => v[c].rotation,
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
        if !matches!(self, CellCharts::Exact(_)) {
            let exact = (0..self.len()).map(|c| self.get(c).into_owned()).collect();
            *self = CellCharts::Exact(exact);
        }
        match self {
            CellCharts::Exact(v) => v,
            _ => unreachable!("made exact above"),
        }
    }
}

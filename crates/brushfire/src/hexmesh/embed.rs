//! Where a parametric point lies in space: φ⁻¹ per cell (barycentric in a
//! tet, trilinear in a hex), and point location among a block's cells in
//! the block's chart, decided exactly.

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::exact::Rational;
use crate::frame::Transition;
use crate::hex::HexMesh;
use crate::ids::CellId;
use crate::param::geom::{volume6, P3};
use crate::param::mesh::TetMesh;

/// A cell mesh whose charts can be inverted pointwise.
pub(crate) trait Embedded: CellMesh + Sync {
    /// The position in space of the point with parameters `u` in cell `c`'s
    /// chart, when the closed cell holds it.
    fn place(&self, c: CellId, u: &P3) -> Option<[f64; 3]>;
}

/// `Σ w_k x_k` for exact weights, skipping zero weights so that a corner
/// comes out exactly where it is.
fn combine(weights: impl Iterator<Item = (Rational, [f64; 3])>) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (w, x) in weights {
        if w.is_zero() {
            continue;
        }
        let w = w.to_f64();
        for i in 0..3 {
            out[i] += w * x[i];
        }
    }
    out
}

impl Embedded for TetMesh {
    fn place(&self, c: CellId, u: &P3) -> Option<[f64; 3]> {
        let corners: [P3; 4] = std::array::from_fn(|k| self.corner_param(c, k).into_owned());
        let whole = volume6(&corners);
        let mut weights = Vec::with_capacity(4);
        for k in 0..4 {
            let mut with = corners.clone();
            with[k] = u.clone();
            let w = &volume6(&with) / &whole;
            if w.signum() < 0 {
                return None;
            }
            weights.push(w);
        }
        let vertices = self.cell_vertices(c);
        Some(combine(
            weights
                .into_iter()
                .enumerate()
                .map(|(k, w)| (w, self.position(vertices[k]))),
        ))
    }
}

impl Embedded for HexMesh {
    fn place(&self, c: CellId, u: &P3) -> Option<[f64; 3]> {
        if u.iter().any(|x| x.signum() < 0 || *x > Rational::ONE) {
            return None;
        }
        let vertices = self.cell_vertices(c);
        let weights = (0..8).map(|k| {
            let corner = self.corner_param(c, k);
            let w = (0..3)
                .map(|i| {
                    if corner[i].is_zero() {
                        &Rational::ONE - &u[i]
                    } else {
                        u[i].clone()
                    }
                })
                .fold(Rational::ONE, |a, b| &a * &b);
            (w, self.position(vertices[k]))
        });
        Some(combine(weights))
    }
}

/// The cells of one block, binned by their boxes in the block's chart.
pub(crate) struct BlockCells<'a, M> {
    mesh: &'a M,
    charts: &'a [Transition],
    /// The block's cells.
    cells: Vec<CellId>,
    /// Bins per axis.
    bins: [usize; 3],
    /// The block's extent, as doubles.
    extent: [f64; 3],
    /// Per bin, indices into `cells`.
    bin_cells: Vec<Vec<u32>>,
}

impl<'a, M: Embedded> BlockCells<'a, M> {
    /// Bin the cells of every block of `complex`: one entry per block.
    pub fn all(mesh: &'a M, complex: &'a Complex) -> Vec<BlockCells<'a, M>> {
        let mut members: Vec<Vec<CellId>> = vec![Vec::new(); complex.blocks.len()];
        for (c, b) in complex.cell_block.iter().enumerate() {
            members[b.index()].push(CellId::new(c));
        }
        members
            .into_iter()
            .enumerate()
            .map(|(b, cells)| {
                let extent = complex.blocks[b].dims.each_ref().map(Rational::to_f64);
                BlockCells::new(mesh, &complex.cell_chart, cells, extent)
            })
            .collect()
    }

    fn new(mesh: &'a M, charts: &'a [Transition], cells: Vec<CellId>, extent: [f64; 3]) -> Self {
        let n = cells.len().max(1) as f64;
        let volume: f64 = extent.iter().product::<f64>().max(f64::MIN_POSITIVE);
        let side = (volume / n).cbrt();
        let bins = extent.map(|e| ((e / side).ceil() as usize).clamp(1, 256));
        let mut bin_cells = vec![Vec::new(); bins.iter().product()];
        let mut this = BlockCells {
            mesh,
            charts,
            cells,
            bins,
            extent,
            bin_cells: Vec::new(),
        };
        for (k, &c) in this.cells.iter().enumerate() {
            let chart = &charts[c.index()];
            let cell = mesh.cell_box(c);
            let [a, b] = [chart.apply(&cell[0]), chart.apply(&cell[1])];
            let lo: [usize; 3] =
                std::array::from_fn(|i| this.bin(i, a[i].to_f64().min(b[i].to_f64())));
            let hi: [usize; 3] =
                std::array::from_fn(|i| this.bin(i, a[i].to_f64().max(b[i].to_f64())));
            for x in lo[0]..=hi[0] {
                for y in lo[1]..=hi[1] {
                    for z in lo[2]..=hi[2] {
                        bin_cells[this.bin_index([x, y, z])].push(k as u32);
                    }
                }
            }
        }
        this.bin_cells = bin_cells;
        this
    }

    /// The bin along axis `i` of coordinate `x`, widened by a rounding margin.
    fn bin(&self, i: usize, x: f64) -> usize {
        let t = x / self.extent[i].max(f64::MIN_POSITIVE) * self.bins[i] as f64;
        (t.floor().max(0.0) as usize).min(self.bins[i] - 1)
    }

    fn bin_index(&self, [x, y, z]: [usize; 3]) -> usize {
        (x * self.bins[1] + y) * self.bins[2] + z
    }

    /// Where in space the point `p` of the block's chart lies: the first
    /// cell (in id order among its bin, then its neighbours, then all) that
    /// holds it.
    pub fn place(&self, p: &P3) -> Option<[f64; 3]> {
        let at: [usize; 3] = std::array::from_fn(|i| self.bin(i, p[i].to_f64()));
        let try_cell = |k: u32| {
            let c = self.cells[k as usize];
            let u = self.charts[c.index()].inverse().apply(p);
            self.mesh.place(c, &u)
        };
        if let Some(x) = self.bin_cells[self.bin_index(at)]
            .iter()
            .find_map(|&k| try_cell(k))
        {
            return Some(x);
        }
        let near = |i: usize| at[i].saturating_sub(1)..=(at[i] + 1).min(self.bins[i] - 1);
        for x in near(0) {
            for y in near(1) {
                for z in near(2) {
                    let found = self.bin_cells[self.bin_index([x, y, z])]
                        .iter()
                        .find_map(|&k| try_cell(k));
                    if found.is_some() {
                        return found;
                    }
                }
            }
        }
        (0..self.cells.len() as u32).find_map(try_cell)
    }
}

//! Where a parametric point lies in space: φ⁻¹ per cell (barycentric in a
//! tet, trilinear in a hex), and point location among a block's cells in
//! the block's chart. This is geometry output, in floating point: the cell
//! a point lies deepest in is found in doubles, with an exact search when
//! no cell holds it in doubles, and a point at a cell's corner gets that
//! corner's position exactly (so a mesh at its own unit comes back bit for
//! bit).

use super::sigma::Combination;
use crate::cells::CellMesh;
use crate::complex::{CellCharts, Complex};
use crate::exact::Rational;
use crate::frame::Transition;
use crate::hex::HexMesh;
use crate::ids::CellId;
use crate::param::geom::{volume6, P3};
use crate::param::mesh::TetMesh;
use crate::shapes::hex::CORNER_PARAMS;

/// A cell mesh whose charts can be inverted pointwise.
pub(crate) trait Embedded: CellMesh + Sync {
    /// The position in space of the point with parameters `u` in cell `c`'s
    /// chart, when the closed cell holds it.
    fn place(&self, c: CellId, u: &P3) -> Option<[f64; 3]>;

    /// How far inside cell `c` the point `u` (its chart, in doubles) lies:
    /// the smallest of its weights there (negative outside), roughly.
    fn depth(&self, c: CellId, u: [f64; 3]) -> f64;

    /// The position in space of point `u` of cell `c`'s chart, in doubles,
    /// and the corner it lies nearest with that corner's weight.
    fn interpolate(&self, c: CellId, u: [f64; 3]) -> ([f64; 3], usize, f64);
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

fn det3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

fn minus(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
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

    fn depth(&self, c: CellId, u: [f64; 3]) -> f64 {
        tet_weights(self, c, u)
            .into_iter()
            .fold(f64::INFINITY, f64::min)
    }

    fn interpolate(&self, c: CellId, u: [f64; 3]) -> ([f64; 3], usize, f64) {
        let w = tet_weights(self, c, u);
        let vertices = self.cell_vertices(c);
        blend(&w, |k| self.position(vertices[k]))
    }
}

/// The barycentric weights of `u` in tet `c`, in doubles.
fn tet_weights(mesh: &TetMesh, c: CellId, u: [f64; 3]) -> [f64; 4] {
    let p: [[f64; 3]; 4] = std::array::from_fn(|k| mesh.corner_param_f64(c, k));
    let (a, b, d) = (minus(p[1], p[0]), minus(p[2], p[0]), minus(p[3], p[0]));
    let whole = det3(a, b, d);
    let x = minus(u, p[0]);
    let w1 = det3(x, b, d) / whole;
    let w2 = det3(a, x, d) / whole;
    let w3 = det3(a, b, x) / whole;
    [1.0 - w1 - w2 - w3, w1, w2, w3]
}

/// `Σ w_k x_k`, with the corner of the largest weight and that weight.
fn blend<const N: usize>(w: &[f64; N], x: impl Fn(usize) -> [f64; 3]) -> ([f64; 3], usize, f64) {
    let mut out = [0.0; 3];
    let mut best = 0;
    for k in 0..N {
        let p = x(k);
        for i in 0..3 {
            out[i] += w[k] * p[i];
        }
        if w[k] > w[best] {
            best = k;
        }
    }
    (out, best, w[best])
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

    fn depth(&self, _c: CellId, u: [f64; 3]) -> f64 {
        u.iter()
            .map(|&x| x.min(1.0 - x))
            .fold(f64::INFINITY, f64::min)
    }

    fn interpolate(&self, c: CellId, u: [f64; 3]) -> ([f64; 3], usize, f64) {
        let w: [f64; 8] = std::array::from_fn(|k| {
            let corner = CORNER_PARAMS[k];
            (0..3)
                .map(|i| if corner[i] == 0 { 1.0 - u[i] } else { u[i] })
                .product()
        });
        let vertices = self.cell_vertices(c);
        blend(&w, |k| self.position(vertices[k]))
    }
}

/// A block's cell with the map from the block chart back to its own.
struct Member {
    cell: CellId,
    back: Transition,
    /// `back` in doubles: signed axis permutation and shift.
    back_f64: ([(usize, f64); 3], [f64; 3]),
}

impl Member {
    fn local_f64(&self, p: [f64; 3]) -> [f64; 3] {
        let (m, s) = &self.back_f64;
        std::array::from_fn(|i| m[i].1 * p[m[i].0] + s[i])
    }
}

/// The cells of one block, binned by their boxes in the block's chart.
pub(crate) struct BlockCells<'a, M> {
    mesh: &'a M,
    members: Vec<Member>,
    /// Bins per axis.
    bins: [usize; 3],
    /// The block's extent, as doubles.
    extent: [f64; 3],
    /// Per bin, indices into `members`.
    bin_cells: Vec<Vec<u32>>,
}

/// How far outside a cell, in weights, a point may seem in doubles and
/// still be placed in it.
const SLACK: f64 = 1e-6;

/// How near its weight must be to 1 for a point to be checked against a
/// corner exactly.
const CORNER: f64 = 1e-9;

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

    fn new(mesh: &'a M, charts: &CellCharts, cells: Vec<CellId>, extent: [f64; 3]) -> Self {
        let n = cells.len().max(1) as f64;
        let volume: f64 = extent.iter().product::<f64>().max(f64::MIN_POSITIVE);
        let side = (volume / n).cbrt();
        let bins = extent.map(|e| ((e / side).ceil() as usize).clamp(1, 256));
        let members = cells
            .into_iter()
            .map(|cell| {
                let back = charts.get(cell.index()).inverse();
                let image = back.rotation.apply_int([0, 1, 2].map(|i| 10 + i));
                let m = image.map(|x| ((x.unsigned_abs() - 10) as usize, x.signum() as f64));
                let s = back.shift.each_ref().map(Rational::to_f64);
                Member {
                    cell,
                    back,
                    back_f64: (m, s),
                }
            })
            .collect();
        let mut this = BlockCells {
            mesh,
            members,
            bins,
            extent,
            bin_cells: vec![Vec::new(); bins.iter().product()],
        };
        for k in 0..this.members.len() {
            let c = this.members[k].cell;
            let chart = charts.get(c.index());
            let cell = mesh.cell_box(c);
            let [a, b] = [chart.apply(&cell[0]), chart.apply(&cell[1])];
            let lo: [usize; 3] =
                std::array::from_fn(|i| this.bin(i, a[i].to_f64().min(b[i].to_f64())));
            let hi: [usize; 3] =
                std::array::from_fn(|i| this.bin(i, a[i].to_f64().max(b[i].to_f64())));
            for x in lo[0]..=hi[0] {
                for y in lo[1]..=hi[1] {
                    for z in lo[2]..=hi[2] {
                        let i = this.bin_index([x, y, z]);
                        this.bin_cells[i].push(k as u32);
                    }
                }
            }
        }
        this
    }

    /// The bin along axis `i` of coordinate `x`.
    fn bin(&self, i: usize, x: f64) -> usize {
        let t = x / self.extent[i].max(f64::MIN_POSITIVE) * self.bins[i] as f64;
        (t.floor().max(0.0) as usize).min(self.bins[i] - 1)
    }

    fn bin_index(&self, [x, y, z]: [usize; 3]) -> usize {
        (x * self.bins[1] + y) * self.bins[2] + z
    }

    /// The exact position of `p` if member `k` holds it.
    fn exact(&self, k: u32, p: &P3) -> Option<[f64; 3]> {
        let m = &self.members[k as usize];
        self.mesh.place(m.cell, &m.back.apply(p))
    }

    /// Where in space the point `p` of the block's chart lies: interpolated
    /// in the cell of its bin (else of the bins around it) that holds it
    /// deepest in doubles; at a corner of that cell, the corner's position
    /// when `p` is exactly there; exactly in every cell when no cell holds
    /// it in doubles.
    pub fn place(&self, p: &Combination) -> Option<[f64; 3]> {
        let pf = p.approx();
        let at: [usize; 3] = std::array::from_fn(|i| self.bin(i, pf[i]));
        let deepest = |bins: &mut dyn Iterator<Item = usize>| {
            let mut best: Option<(f64, u32)> = None;
            for bin in bins {
                for &k in &self.bin_cells[bin] {
                    let m = &self.members[k as usize];
                    let d = self.mesh.depth(m.cell, m.local_f64(pf));
                    if d >= -SLACK && best.is_none_or(|(e, j)| d > e || (d == e && k < j)) {
                        best = Some((d, k));
                    }
                }
            }
            best
        };
        let near = |i: usize| at[i].saturating_sub(1)..=(at[i] + 1).min(self.bins[i] - 1);
        let found = deepest(&mut std::iter::once(self.bin_index(at))).or_else(|| {
            let mut around =
                near(0).flat_map(|x| near(1).flat_map(move |y| near(2).map(move |z| [x, y, z])));
            deepest(&mut std::iter::from_fn(|| {
                around.next().map(|b| self.bin_index(b))
            }))
        });
        let Some((_, k)) = found else {
            let exact = p.exact();
            return (0..self.members.len() as u32).find_map(|k| self.exact(k, &exact));
        };
        let m = &self.members[k as usize];
        let (at, corner, weight) = self.mesh.interpolate(m.cell, m.local_f64(pf));
        if weight > 1.0 - CORNER {
            let exact = m.back.apply(&p.exact());
            if *self.mesh.corner_param(m.cell, corner) == exact {
                return Some(self.mesh.position(self.mesh.cell_vertices(m.cell)[corner]));
            }
        }
        Some(at)
    }
}

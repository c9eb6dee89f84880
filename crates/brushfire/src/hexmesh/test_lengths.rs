//! Quantizations derived by hand for the tests: polycubes stretched along
//! space axes (every segment as long as its stretched extent), and lengths
//! moved along the kernel of Eq. 3. Both satisfy Eq. 3 on every wall by
//! construction, and the tests check that they do.

use num_traits::ToPrimitive;

use super::igm_tests::ParamRun;
use super::tests::lengths;
use super::Layout;
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::exact::{over_common_denominator, Rational};
use crate::hex::HexMesh;
use crate::param::geom::P3;

/// A stretch of a polycube along space axes: `(axis, lo, hi, factor)`
/// makes the slab `lo ≤ x_axis ≤ hi` `factor` times as long.
pub(super) type Stretch = [(usize, f64, f64, u64)];

/// Where the stretch moves coordinate `x` along `axis`.
pub(super) fn stretched(stretch: &Stretch, axis: usize, x: f64) -> f64 {
    let extra: f64 = stretch
        .iter()
        .filter(|s| s.0 == axis)
        .map(|&(_, lo, hi, f)| (f - 1) as f64 * (x - lo).clamp(0.0, hi - lo))
        .sum();
    x + extra
}

/// Per block, the map from its chart back into space (affine for a
/// polycube, whose blocks are boxes along the space axes), from one of its tets.
fn chart_to_space(run: &ParamRun, complex: &Complex, b: usize) -> impl Fn(&P3) -> [f64; 3] {
    let c = complex
        .cell_block
        .iter()
        .position(|x| x.index() == b)
        .expect("blocks have cells");
    let cell = crate::ids::CellId::new(c);
    let x: [[f64; 3]; 4] =
        std::array::from_fn(|k| run.mesh.position(run.mesh.cell_vertices(cell)[k]));
    let u: [[f64; 3]; 4] = std::array::from_fn(|k| {
        complex
            .cell_chart
            .get(c)
            .apply(&run.mesh.corner_param(cell, k))
            .map(|r| r.to_f64())
    });
    let d = |p: &[[f64; 3]; 4], k: usize| -> [f64; 3] {
        std::array::from_fn(|i| p[k + 1][i] - p[0][i])
    };
    let (e, f) = (
        [d(&x, 0), d(&x, 1), d(&x, 2)],
        [d(&u, 0), d(&u, 1), d(&u, 2)],
    );
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // F⁻¹ has rows (f1×f2, f2×f0, f0×f1) / det; space = x0 + E F⁻¹ (u − u0).
    let rows = [cross(f[1], f[2]), cross(f[2], f[0]), cross(f[0], f[1])];
    let det = dot(f[0], rows[0]);
    move |p: &P3| {
        let w: [f64; 3] = std::array::from_fn(|i| p[i].to_f64() - u[0][i]);
        let coef: [f64; 3] = std::array::from_fn(|k| dot(rows[k], w) / det);
        std::array::from_fn(|i| x[0][i] + (0..3).map(|k| coef[k] * e[k][i]).sum::<f64>())
    }
}

/// Segment lengths of a polycube refined `n` times (each hex 1/n wide)
/// stretched by `stretch`: every segment as long as its stretched extent
/// in space. Opposite sides of a wall span the same interval, so Eq. 3
/// holds on every wall; where a stretch ends inside a block, σ bends.
pub(super) fn stretched_lengths<'a>(
    run: &'a ParamRun,
    complex: &'a Complex,
    n: u32,
    stretch: &'a Stretch,
) -> impl Fn(&Layout) -> Vec<u64> + 'a {
    move |layout: &Layout| {
        let mut out: Vec<Option<u64>> = vec![None; layout.segments.len()];
        for (b, tiles) in layout.block_tiles.iter().enumerate() {
            let space = chart_to_space(run, complex, b);
            for e in tiles.iter().flat_map(|t| &t.edges) {
                let (p, q) = (space(&e.from), space(&e.to));
                let moving: Vec<usize> = (0..3).filter(|&i| (p[i] - q[i]).abs() > 1e-9).collect();
                let &[axis] = &moving[..] else {
                    panic!("segment {} is not along a space axis", e.segment)
                };
                let extent = stretched(stretch, axis, p[axis]) - stretched(stretch, axis, q[axis]);
                let l = (extent.abs() * f64::from(n)).round() as u64;
                assert_eq!(
                    *out[e.segment].get_or_insert(l),
                    l,
                    "segment {} in two blocks",
                    e.segment
                );
            }
        }
        let out: Vec<u64> = out
            .into_iter()
            .map(|l| l.expect("every segment bounds a tile"))
            .collect();
        for [a, b] in &layout.equalities {
            let sum = |side: &[usize]| side.iter().map(|&s| out[s]).sum::<u64>();
            assert_eq!(sum(a), sum(b), "Eq. 3 on {a:?} and {b:?}");
        }
        out
    }
}

/// The hexes of a polycube of voxels `mesh` refined `n` times and
/// stretched: per voxel, the product of its stretched extents, n³ times.
pub(super) fn stretched_hexes(voxels: &HexMesh, n: u32, stretch: &Stretch) -> u64 {
    (0..voxels.cell_count())
        .map(|c| {
            let vs = voxels.cell_vertices(crate::ids::CellId::new(c));
            let low: [f64; 3] = std::array::from_fn(|i| {
                vs.iter()
                    .map(|&v| voxels.position(v)[i])
                    .fold(f64::INFINITY, f64::min)
            });
            (0..3)
                .map(|i| stretched(stretch, i, low[i] + 1.0) - stretched(stretch, i, low[i]))
                .product::<f64>()
        })
        .sum::<f64>() as u64
        * u64::from(n).pow(3)
}

/// An integer direction in which the lengths may move keeping Eq. 3 on
/// every wall: the sum of a basis of the equalities' kernel (from their
/// exact reduced row echelon form), each basis vector scaled to integers.
pub(super) fn kernel_direction(layout: &Layout) -> Vec<i64> {
    let n = layout.segments.len();
    let mut rows: Vec<Vec<Rational>> = layout
        .equalities
        .iter()
        .map(|[a, b]| {
            let mut row = vec![Rational::ZERO; n];
            for &s in a {
                row[s] = &row[s] + &Rational::ONE;
            }
            for &s in b {
                row[s] = &row[s] - &Rational::ONE;
            }
            row
        })
        .collect();
    let mut pivots = Vec::new();
    let mut r = 0;
    for col in 0..n {
        let Some(p) = (r..rows.len()).find(|&i| !rows[i][col].is_zero()) else {
            continue;
        };
        rows.swap(r, p);
        let inv = &Rational::ONE / &rows[r][col];
        rows[r] = rows[r].iter().map(|x| x * &inv).collect();
        for i in (0..rows.len()).filter(|&i| i != r) {
            let f = rows[i][col].clone();
            if !f.is_zero() {
                rows[i] = rows[i]
                    .iter()
                    .zip(&rows[r])
                    .map(|(x, y)| x - &(&f * y))
                    .collect();
            }
        }
        pivots.push(col);
        r += 1;
    }
    let mut out = vec![0i64; n];
    for free in (0..n).filter(|c| !pivots.contains(c)) {
        let mut v = vec![Rational::ZERO; n];
        v[free] = Rational::ONE;
        for (row, &p) in rows.iter().zip(&pivots) {
            v[p] = -&row[free];
        }
        let (scaled, _) = over_common_denominator(&v.iter().collect::<Vec<_>>());
        for (o, x) in out.iter_mut().zip(&scaled) {
            *o += x.to_i64().expect("a small kernel vector");
        }
    }
    for [a, b] in &layout.equalities {
        let sum = |side: &[usize]| side.iter().map(|&s| out[s]).sum::<i64>();
        assert_eq!(sum(a), sum(b));
    }
    out
}

/// Lengths `m·unit + v` for the kernel direction `v`, with `m` just large
/// enough to keep every length at least 1.
pub(super) fn moved_lengths(layout: &Layout) -> Vec<u64> {
    let v = kernel_direction(layout);
    let m = 1 + v.iter().map(|x| x.unsigned_abs()).max().unwrap_or(0);
    lengths(layout, 1)
        .iter()
        .zip(&v)
        .map(|(&l, &d)| (m * l).checked_add_signed(d).expect("at least 1"))
        .collect()
}

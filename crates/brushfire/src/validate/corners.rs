//! Where a cell's corners lie in its block's box, and what that implies:
//! corners on the box's corners are nodes, edges on its edges lie on arcs.

use super::{Report, Violation};
use crate::cells::CellMesh;
use crate::complex::{CellCharts, Complex};
use crate::exact::Rational;
use crate::ids::CellId;

/// Where a corner's coordinate lies in its block's extent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Bound {
    /// At 0.
    Low,
    /// Strictly between 0 and the extent.
    Inside,
    /// At the extent.
    High,
}

/// A rigorous bound on the error of `x̃ = ±p̃ + s̃` computed from rounded
/// inputs (each within a few units in the last place) in floating point.
fn error_bound(p: f64, s: f64, x: f64) -> f64 {
    8.0 * f64::EPSILON * (p.abs() + s.abs() + x.abs()) + f64::MIN_POSITIVE
}

/// Each corner's bound per axis, or the first corner outside the box with
/// its coordinates.
pub(super) type CornerBounds = Result<[[Bound; 3]; 8], (usize, [Rational; 3])>;

/// The bounds of cell `id`'s corners in its block's chart: decided in
/// floating point where the margin is clear, exactly where it is not (on
/// the box's faces). `Err` names a corner outside the box.
pub(super) fn corner_bounds<M: CellMesh>(
    mesh: &M,
    charts: &CellCharts,
    id: CellId,
    dims: &[Rational; 3],
) -> CornerBounds {
    if let Some(bounds) = grid_corner_bounds(mesh, charts, id, dims) {
        return bounds;
    }
    let chart = &*charts.get(id.index());
    let shift = chart.shift.each_ref().map(Rational::to_f64);
    let extent = dims.each_ref().map(Rational::to_f64);
    let mut out = [[Bound::Inside; 3]; 8];
    for (k, bounds) in out.iter_mut().enumerate().take(M::CORNERS_PER_CELL) {
        let p = mesh.corner_param_f64(id, k);
        let moved = chart.rotation.apply_to(&p);
        for i in 0..3 {
            let x = moved[i] + shift[i];
            let err = error_bound(moved[i], shift[i], x);
            let extent_err = error_bound(extent[i], 0.0, 0.0);
            if x > err && x < extent[i] - err - extent_err {
                continue;
            }
            let exact = chart.apply_coordinate(&mesh.corner_param(id, k), i);
            bounds[i] = if exact.signum() < 0 || exact > dims[i] {
                return Err((k, chart.apply(&mesh.corner_param(id, k))));
            } else if exact.is_zero() {
                Bound::Low
            } else if exact == dims[i] {
                Bound::High
            } else {
                Bound::Inside
            };
        }
    }
    Ok(out)
}

/// [`corner_bounds`] in integers, when the cell's chart and corners and the
/// block's extent are integral; `None` otherwise.
fn grid_corner_bounds<M: CellMesh>(
    mesh: &M,
    charts: &CellCharts,
    id: CellId,
    dims: &[Rational; 3],
) -> Option<CornerBounds> {
    let chart = charts.grid(id.index())?;
    let mut extent = [0i64; 3];
    for i in 0..3 {
        extent[i] = dims[i].to_i64()?;
    }
    let mut out = [[Bound::Inside; 3]; 8];
    for (k, bounds) in out.iter_mut().enumerate().take(M::CORNERS_PER_CELL) {
        let p = chart.apply(mesh.grid_corner_param(id, k)?);
        for i in 0..3 {
            let x = i64::from(p[i]);
            bounds[i] = if x < 0 || x > extent[i] {
                return Some(Err((k, p.map(|x| Rational::from_int(i64::from(x))))));
            } else if x == 0 {
                Bound::Low
            } else if x == extent[i] {
                Bound::High
            } else {
                Bound::Inside
            };
        }
    }
    Some(Ok(out))
}

/// Corners of a cell on corners of its block's box must be nodes, and its
/// edges along the box's edges must lie on arcs. `bounds` say where each
/// corner's coordinates lie in the block's extent.
pub(super) fn check_cell_on_box<M: CellMesh>(
    mesh: &M,
    c: &Complex,
    id: CellId,
    bounds: &[[Bound; 3]],
    r: &mut Report,
) {
    let block = c.cell_block[id.index()];
    let at_bound = |k: usize, i: usize| bounds[k][i] != Bound::Inside;
    for (k, &v) in mesh.cell_vertices(id).iter().enumerate() {
        if (0..3).all(|i| at_bound(k, i)) && c.vertex_node.get(v.index()).is_none() {
            r.fail(Violation::CornerNotNode { vertex: v, block });
        }
    }
    for (l, &e) in mesh.cell_edges(id).iter().enumerate() {
        let [a, b] = mesh.local_edge_corners(l);
        // On a box edge: two coordinates at the same bound at both ends.
        let fixed = (0..3)
            .filter(|&i| at_bound(a, i) && bounds[a][i] == bounds[b][i])
            .count();
        if fixed >= 2 && c.edge_arc.get(e.index()).is_none() {
            r.fail(Violation::BlockEdgeNotArc { edge: e, block });
        }
    }
}

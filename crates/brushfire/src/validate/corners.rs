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
/// the box's faces, [`Faces`]). `Err` names a corner outside the box.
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
    let mut faces: [Option<Faces>; 3] = [None, None, None];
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
            let (j, kept) = chart.rotation.source(i);
            let faces = faces[i].get_or_insert_with(|| Faces::new(kept, &chart.shift[i], &dims[i]));
            let Some(bound) = faces.bound(&mesh.corner_param(id, k)[j]) else {
                return Err((k, chart.apply(&mesh.corner_param(id, k))));
            };
            bounds[i] = bound;
        }
    }
    Ok(out)
}

/// The two faces of a block's box across one axis `i`, as values of the
/// source coordinate `c` of a cell's corner whose coordinate in the block
/// is `x = ±c + s` (the cell's chart: `kept` for `+`, the shift `s`): `x =
/// 0` exactly when `c` is `low`, `x = d` (the extent) when it is `high`.
/// A corner on a face (most corners the floating-point filter leaves)
/// then costs an equality of two canonical values, not a sum; the two are
/// made once per cell and axis, when first needed.
struct Faces {
    kept: bool,
    low: Rational,
    high: Rational,
    /// Whether the extent is at least 0 (a box of negative extent holds no
    /// corner, not even one at 0).
    extent_nonnegative: bool,
}

impl Faces {
    fn new(kept: bool, s: &Rational, d: &Rational) -> Faces {
        let (low, high) = if kept {
            (-s, d - s)
        } else {
            (s.clone(), s - d)
        };
        Faces {
            kept,
            low,
            high,
            extent_nonnegative: d.signum() >= 0,
        }
    }

    /// Where `x = ±c + s` lies in `[0, d]`; `None` outside it.
    fn bound(&self, c: &Rational) -> Option<Bound> {
        if *c == self.low {
            return self.extent_nonnegative.then_some(Bound::Low);
        }
        if *c == self.high {
            return self.extent_nonnegative.then_some(Bound::High);
        }
        // `x` grows with `c` when kept, falls when negated: strictly inside
        // exactly when `c` lies strictly between the two faces' values.
        let (below, above) = if self.kept {
            (&self.low, &self.high)
        } else {
            (&self.high, &self.low)
        };
        (below < c && c < above).then_some(Bound::Inside)
    }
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

#[cfg(test)]
mod tests {
    use super::{Bound, Faces};
    use crate::exact::Rational;
    use proptest::prelude::*;

    /// Where `x` lies in `[0, d]`, from `x` itself: the definition.
    fn expected(x: &Rational, d: &Rational) -> Option<Bound> {
        if x.signum() < 0 || x > d {
            None
        } else if x.is_zero() {
            Some(Bound::Low)
        } else if x == d {
            Some(Bound::High)
        } else {
            Some(Bound::Inside)
        }
    }

    /// A value from a small numerator over a small denominator, or a wide
    /// one (a denominator past 64 bits).
    fn value(num: i64, den: i64, wide: bool) -> Rational {
        let small = Rational::new(num, den).expect("a nonzero denominator");
        if wide {
            let big = Rational::new(1, 1 << 62).expect("nonzero");
            &small + &(&big * &big)
        } else {
            small
        }
    }

    proptest! {
        /// The faces' comparisons agree with computing `x = ±c + s`, for
        /// corners on, near and beyond both faces, extents zero and
        /// negative included, narrow and wide values.
        #[test]
        fn bounds_match_the_sum(
            kept: bool,
            (s, sd, sw) in (-6i64..6, 1i64..4, any::<bool>()),
            (d, dd) in (-3i64..8, 1i64..4),
            (c, cd, cw) in (-12i64..12, 1i64..4, any::<bool>()),
        ) {
            let (s, d, c) = (value(s, sd, sw), value(d, dd, false), value(c, cd, cw));
            let x = if kept { &c + &s } else { &s - &c };
            prop_assert_eq!(Faces::new(kept, &s, &d).bound(&c), expected(&x, &d));
        }
    }

    /// A corner exactly on each face, and the faces of an empty box.
    #[test]
    fn corners_on_the_faces() {
        let int = Rational::from_int;
        for kept in [true, false] {
            let (s, d) = (int(3), int(2));
            let faces = Faces::new(kept, &s, &d);
            let on = |x: i64| if kept { &int(x) - &s } else { &s - &int(x) };
            assert_eq!(faces.bound(&on(0)), Some(Bound::Low));
            assert_eq!(faces.bound(&on(2)), Some(Bound::High));
            assert_eq!(faces.bound(&on(1)), Some(Bound::Inside));
            assert_eq!(faces.bound(&on(3)), None);
            assert_eq!(faces.bound(&on(-1)), None);
            let empty = Faces::new(kept, &s, &Rational::ZERO);
            assert_eq!(empty.bound(&on(0)), Some(Bound::Low));
            let negative = Faces::new(kept, &s, &int(-1));
            assert_eq!(negative.bound(&on(0)), None);
            assert_eq!(negative.bound(&on(-1)), None);
        }
    }
}

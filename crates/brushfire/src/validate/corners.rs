//! Where a cell's corners lie in its block's box, and what that implies:
//! corners on the box's corners are nodes, edges on its edges lie on arcs.

use super::{Report, Violation};
use crate::cells::CellMesh;
use crate::complex::{CellCharts, Complex};
use crate::exact::Rational;
use crate::frame::Transition;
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

/// True when `x = moved + shift`, from rounded inputs, lies strictly inside
/// `(0, extent)` by more than the rounding errors ([`error_bound`]): the
/// filter's answer; false when it cannot tell.
fn clearly_inside(moved: f64, shift: f64, extent: f64) -> bool {
    let x = moved + shift;
    let err = error_bound(moved, shift, x);
    x > err && x < extent - err - error_bound(extent, 0.0, 0.0)
}

/// Each corner's bound per axis, or the first corner outside the box with
/// its coordinates.
pub(super) type CornerBounds = Result<[[Bound; 3]; 8], (usize, [Rational; 3])>;

/// The bounds of cell `id`'s corners in its block's chart, decided exactly:
/// in `i128` when every value is inline ([`fixed_corner_bounds`]),
/// otherwise through a floating-point filter where the margin is clear and
/// exactly where it is not (on the box's faces, [`Faces`]). `Err` names a
/// corner outside the box.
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
    if let Some(bounds) = fixed_corner_bounds(mesh, chart, id, dims) {
        return bounds;
    }
    let shift = chart.shift.each_ref().map(Rational::to_f64);
    let extent = dims.each_ref().map(Rational::to_f64);
    let mut faces: [Option<Faces>; 3] = [None, None, None];
    let mut out = [[Bound::Inside; 3]; 8];
    for (k, bounds) in out.iter_mut().enumerate().take(M::CORNERS_PER_CELL) {
        let p = mesh.corner_param_f64(id, k);
        let moved = chart.rotation.apply_to(&p);
        for i in 0..3 {
            if clearly_inside(moved[i], shift[i], extent[i]) {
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

/// [`corner_bounds`] in machine integers, when the chart's shift and the
/// block's extent are inline and the box's faces fit ([`FixedFaces`]);
/// `None` otherwise. A corner's coordinate that is wide takes the filter
/// ([`filtered_bound`]).
fn fixed_corner_bounds<M: CellMesh>(
    mesh: &M,
    chart: &Transition,
    id: CellId,
    dims: &[Rational; 3],
) -> Option<CornerBounds> {
    let mut axes = [(0, false, FixedFaces::NONE); 3];
    for (i, axis) in axes.iter_mut().enumerate() {
        let (j, kept) = chart.rotation.source(i);
        *axis = (j, kept, FixedFaces::new(kept, &chart.shift[i], &dims[i])?);
    }
    let mut out = [[Bound::Inside; 3]; 8];
    for (k, bounds) in out.iter_mut().enumerate().take(M::CORNERS_PER_CELL) {
        let p = mesh.corner_param(id, k);
        for (i, (bound, &(j, kept, faces))) in bounds.iter_mut().zip(&axes).enumerate() {
            let b = match p[j].inline_parts() {
                Some(c) => faces.bound(c),
                None => filtered_bound(kept, &chart.shift[i], &dims[i], &p[j]),
            };
            let Some(b) = b else {
                return Some(Err((k, chart.apply(&p))));
            };
            *bound = b;
        }
    }
    Some(Ok(out))
}

/// Where `x = ±c + s` lies in `[0, d]` (`+` when `kept`): through the
/// floating-point filter, exactly on the faces ([`Faces`]) when it cannot
/// tell. Out of line: most coordinates take the fixed faces.
#[inline(never)]
fn filtered_bound(kept: bool, s: &Rational, d: &Rational, c: &Rational) -> Option<Bound> {
    let (shift, extent) = (s.to_f64(), d.to_f64());
    let moved = if kept { c.to_f64() } else { -c.to_f64() };
    if clearly_inside(moved, shift, extent) {
        return Some(Bound::Inside);
    }
    Faces::new(kept, s, d).bound(c)
}

/// A fraction `n / m` with `m > 0` in machine integers, not necessarily
/// reduced.
type Fixed = (i64, i64);

/// [`Faces`] in machine integers: the values of `c` at the box's two faces
/// as unreduced fractions (no gcd to make them), ordered, with what each
/// means. A corner's coordinate, inline, then costs two comparisons of
/// cross products in `i128`.
#[derive(Clone, Copy)]
struct FixedFaces {
    /// The face with the smaller value of `c` (when `d ≥ 0`).
    below: Fixed,
    /// The face with the larger value.
    above: Fixed,
    /// What `c = below` means: `Low` or `High`, or `None` when the extent
    /// is negative (a box of negative extent holds no corner, not even one
    /// at 0).
    at_below: Option<Bound>,
    /// What `c = above` means.
    at_above: Option<Bound>,
}

impl FixedFaces {
    /// Faces no corner lies between (a placeholder until made).
    const NONE: FixedFaces = FixedFaces {
        below: (0, 1),
        above: (0, 1),
        at_below: None,
        at_above: None,
    };

    /// The faces for `x = ±c + s` in `[0, d]` (`+` when `kept`); `None`
    /// when `s` or `d` is wide or a face's fraction would not fit `i64`.
    fn new(kept: bool, s: &Rational, d: &Rational) -> Option<FixedFaces> {
        let ((p, q), (e, f)) = (s.inline_parts()?, d.inline_parts()?);
        // `d − s = (e q − p f) / (f q)`, or over `q` when the denominators
        // agree (the usual case).
        let d_minus_s = if q == f {
            (e.checked_sub(p)?, q)
        } else {
            let n = e.checked_mul(q)?.checked_sub(p.checked_mul(f)?)?;
            (n, f.checked_mul(q)?)
        };
        let nonnegative = e >= 0;
        let bound = |b: Bound| nonnegative.then_some(b);
        // At `d = 0` both faces are one value, `x = 0`: `Low`.
        let at_high = if e == 0 { Bound::Low } else { Bound::High };
        Some(if kept {
            // `x = 0` at `c = −s`, `x = d` at `c = d − s`.
            FixedFaces {
                below: (p.checked_neg()?, q),
                above: d_minus_s,
                at_below: bound(Bound::Low),
                at_above: bound(at_high),
            }
        } else {
            // `x = s − c`: `x = d` at `c = s − d`, `x = 0` at `c = s`.
            FixedFaces {
                below: (d_minus_s.0.checked_neg()?, d_minus_s.1),
                above: (p, q),
                at_below: bound(at_high),
                at_above: bound(Bound::Low),
            }
        })
    }

    /// Where `x = ±c + s` lies in `[0, d]` for `c = a / b`; `None` outside
    /// it. With `d < 0` no `c` lies above `below` and below `above`; with
    /// `d = 0` the two are equal and `c` there is `Low`.
    #[inline(always)]
    fn bound(&self, (a, b): Fixed) -> Option<Bound> {
        // The sign of `c − n / m` is that of `a m − n b` (`b, m > 0`): each
        // product of two `i64`s is below 2¹²⁶ in magnitude, their
        // difference below 2¹²⁷.
        let side = |(n, m): Fixed| i128::from(a) * i128::from(m) - i128::from(n) * i128::from(b);
        let below = side(self.below);
        if below <= 0 {
            return if below == 0 { self.at_below } else { None };
        }
        let above = side(self.above);
        if above < 0 {
            Some(Bound::Inside)
        } else if above == 0 {
            self.at_above
        } else {
            None
        }
    }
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
    // Per corner, a bit per axis and bound it lies at (two per axis: `Low`
    // and `High`): a box corner has three, and an edge lies on a box edge
    // when its ends share two.
    let mut at = [0u8; 8];
    for (mask, corner) in at.iter_mut().zip(bounds) {
        for (i, b) in corner.iter().enumerate() {
            *mask |= match b {
                Bound::Low => 1 << (2 * i),
                Bound::High => 2 << (2 * i),
                Bound::Inside => 0,
            };
        }
    }
    for (k, &v) in mesh.cell_vertices(id).iter().enumerate() {
        if at[k].count_ones() == 3 && c.vertex_node.get(v.index()).is_none() {
            r.fail(Violation::CornerNotNode { vertex: v, block });
        }
    }
    for (l, &e) in mesh.cell_edges(id).iter().enumerate() {
        let [a, b] = mesh.local_edge_corners(l);
        if (at[a] & at[b]).count_ones() >= 2 && c.edge_arc.get(e.index()).is_none() {
            r.fail(Violation::BlockEdgeNotArc { edge: e, block });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{filtered_bound, Bound, Faces, FixedFaces};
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

    /// A value from a small numerator over a small denominator (kind 0),
    /// moved by a tiny wide one (a denominator past 64 bits, kind 1) or by
    /// an inline one with a 42-bit denominator (kind 2: the cross products
    /// of two such values pass 64 bits, and a face's fraction of two of
    /// them does not fit `i64`).
    fn value(num: i64, den: i64, kind: u8) -> Rational {
        let small = Rational::new(num, den).expect("a nonzero denominator");
        match kind {
            1 => {
                let big = Rational::new(1, 1 << 62).expect("nonzero");
                &small + &(&big * &big)
            }
            2 => &small + &Rational::new(1, 3 << 40).expect("nonzero"),
            _ => small,
        }
    }

    /// Where `x = ±c + s` lies in `[0, d]`, as the validator decides it,
    /// with the exact faces and, when they can be made, the fixed ones.
    fn decided(kept: bool, s: &Rational, d: &Rational, c: &Rational) -> Option<Bound> {
        let exact = Faces::new(kept, s, d).bound(c);
        if let (Some(fixed), Some(parts)) = (FixedFaces::new(kept, s, d), c.inline_parts()) {
            assert_eq!(fixed.bound(parts), exact, "fixed and exact faces disagree");
        }
        assert_eq!(
            filtered_bound(kept, s, d, c),
            exact,
            "the filter and the faces disagree"
        );
        exact
    }

    proptest! {
        /// The faces' comparisons agree with computing `x = ±c + s`, for
        /// corners on, near and beyond both faces, extents zero and
        /// negative included, narrow, wide and inline values with wide
        /// products, with the exact faces, the fixed ones and the filter.
        #[test]
        fn bounds_match_the_sum(
            kept: bool,
            (s, sd, sk) in (-6i64..6, 1i64..4, 0u8..3),
            (d, dd, dk) in (-3i64..8, 1i64..4, 0u8..3),
            (c, cd, ck) in (-12i64..12, 1i64..4, 0u8..3),
        ) {
            let (s, d, c) = (value(s, sd, sk), value(d, dd, dk), value(c, cd, ck));
            let x = if kept { &c + &s } else { &s - &c };
            prop_assert_eq!(decided(kept, &s, &d, &c), expected(&x, &d));
        }
    }

    /// A corner exactly on each face, and the faces of an empty box and of
    /// a box of negative extent, with an inline and a wide shift.
    #[test]
    fn corners_on_the_faces() {
        let int = Rational::from_int;
        let wide = &int(3) + &value(0, 1, 1);
        for (kept, s) in [
            (true, int(3)),
            (false, int(3)),
            (true, wide.clone()),
            (false, wide),
        ] {
            let d = int(2);
            let on = |x: i64| if kept { &int(x) - &s } else { &s - &int(x) };
            let at = |d: &Rational, x: i64| decided(kept, &s, d, &on(x));
            assert_eq!(at(&d, 0), Some(Bound::Low));
            assert_eq!(at(&d, 2), Some(Bound::High));
            assert_eq!(at(&d, 1), Some(Bound::Inside));
            assert_eq!(at(&d, 3), None);
            assert_eq!(at(&d, -1), None);
            assert_eq!(at(&Rational::ZERO, 0), Some(Bound::Low));
            assert_eq!(at(&int(-1), 0), None);
            assert_eq!(at(&int(-1), -1), None);
        }
    }

    /// Inline values with numerators and denominators near `i64`'s limits:
    /// the fixed faces are made when their fractions fit (and compared in
    /// `i128`), left to the exact ones when they do not.
    #[test]
    fn inline_values_near_the_limits() {
        let big = (1i64 << 62) - 1;
        let r = |n: i64, m: i64| Rational::new(n, m).expect("nonzero");
        let values = [
            r(big, 3),
            r(-big, 3),
            r(big, big - 2),
            r(1, big),
            r(-1, big),
            r(big - 1, 7),
            Rational::ZERO,
            r(i64::MAX, 1),
            r(i64::MIN + 1, 1),
        ];
        let mut made = 0;
        for s in &values {
            for d in &values {
                for kept in [true, false] {
                    made += usize::from(FixedFaces::new(kept, s, d).is_some());
                    let faces = [&Rational::ZERO, d];
                    let on = faces.map(|x| if kept { x - s } else { s - x });
                    for c in values.iter().chain(&on) {
                        let x = if kept { c + s } else { s - c };
                        assert_eq!(decided(kept, s, d, c), expected(&x, d), "{s} {d} {c}");
                    }
                }
            }
        }
        assert!(made > 0 && made < 2 * values.len() * values.len());
    }
}

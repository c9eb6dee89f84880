//! The parametric angle swept around an edge, counted exactly in quarter
//! turns, and the rotation accumulated on the way.

use super::geom::{difference_rounded, frame, quadrant_of_signs, small_units, V3};
use super::rounded::RoundedCorners;
use crate::cells::CellMesh;
use crate::exact::{over_common_denominator, Approx, Field, Rational};
use crate::frame::{Axis, Dir, Rotation};
use crate::ids::{CellId, EdgeId, FacetId, VertexId};
use num_bigint::{BigInt, Sign};

/// What a sweep around an edge found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sweep {
    /// Quarter turns swept.
    pub turns: u32,
    /// The chart rotation picked up on the way: maps the chart of the last
    /// cell reached (after crossing the final facet back, for a full turn)
    /// to the chart of the first.
    pub rotation: Rotation,
    /// The quarter-turn boundaries each of the first [`MAX_STEPS`] cells
    /// swept crosses (cell `i` at bits `2 i` and `2 i + 1`), all counted in
    /// the first cell's frame: see [`stepped_turns`].
    pub steps: u64,
}

/// The most cells whose steps a [`Sweep`] keeps.
pub const MAX_STEPS: usize = 32;

/// The quarter turns of the `count` cells from `cells[first]` of an edge's
/// fan of `n` cells, from the `steps` of a sweep of the whole fan from
/// `cells[0]`, when the sector's angle is a whole number of quarter turns
/// (as between two aligned facets): `None` for a fan of more than
/// [`MAX_STEPS`] cells.
///
/// Each step counts the boundaries of the whole sweep's quadrants (its
/// first cell's frame) that its cell's angle, below a half turn, crosses,
/// so a run of steps counts those in the run's angular interval: half-open
/// quadrants `[θ₀ + 90° k, θ₀ + 90° (k + 1))` meet an interval of `m`
/// quarter turns in exactly `m` boundaries, whatever `θ₀`, so any frame
/// gives the sweep of the sector itself (past the first cell of an
/// interior fan too: the charts come back turned about the edge by whole
/// quarter turns, which keep the quadrants' boundaries where they were).
pub fn stepped_turns(steps: u64, n: usize, first: usize, count: usize) -> Option<u32> {
    (n <= MAX_STEPS).then(|| {
        (0..count)
            .map(|i| (steps >> (2 * ((first + i) % n)) & 3) as u32)
            .sum()
    })
}

fn corner_of<M: CellMesh>(mesh: &M, c: CellId, v: VertexId) -> usize {
    mesh.cell_vertices(c)
        .iter()
        .position(|&x| x == v)
        .expect("vertex of cell")
}

/// The corners of cell `c` at the third corner of facet `f` (which contains
/// the edge `v0 v1`) and at `v0`: the spoke of `f` runs from the second to
/// the first.
fn spoke_corners<M: CellMesh>(
    mesh: &M,
    c: CellId,
    f: FacetId,
    [v0, v1]: [VertexId; 2],
) -> (usize, usize) {
    let w = *mesh
        .facet_vertices(f)
        .iter()
        .find(|&&x| x != v0 && x != v1)
        .expect("a facet has a third corner");
    (corner_of(mesh, c, w), corner_of(mesh, c, v0))
}

/// The spoke from corner `k0` to corner `kw` of cell `c`, in its chart.
fn spoke<M: CellMesh, T: Field>(mesh: &M, c: CellId, (kw, k0): (usize, usize)) -> V3<T> {
    difference_rounded(
        &mesh.corner_param(c, kw),
        &mesh.corner_param(c, k0),
        mesh.corner_param_f64(c, kw),
        mesh.corner_param_f64(c, k0),
    )
}

/// `a × b` in integers.
fn int_cross(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `a · b` in integers.
fn int_dot(a: [i64; 3], b: [i64; 3]) -> i64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// [`frame`] of a direction `t` given in integers (below `2^16` in
/// magnitude): the same vectors, exactly, scaled by positive factors.
fn int_frame(t: [i64; 3], least: usize) -> ([i64; 3], [i64; 3]) {
    let mut e = [0; 3];
    e[least] = 1;
    let x = int_cross(t, e);
    let y = int_cross(t, x);
    (x, y)
}

/// `geom::quadrant` of an integer direction (below `2^16` in magnitude) in an
/// [`int_frame`], exactly.
fn int_quadrant(d: [i64; 3], (x, y): &([i64; 3], [i64; 3])) -> u32 {
    quadrant_of_signs(
        int_dot(d, *x).signum() as i32,
        int_dot(d, *y).signum() as i32,
    )
}

/// `a − b` times a positive integer, in integers: both points over their
/// common denominator, whose numerators are then subtracted. Scaling a
/// direction by a positive factor keeps every sign `geom::quadrant` reads, so
/// the exact fallback needs no reduced rational at each operation.
fn scaled_difference(a: &[Rational; 3], b: &[Rational; 3]) -> [BigInt; 3] {
    let (n, _) = over_common_denominator(&[&a[0], &a[1], &a[2], &b[0], &b[1], &b[2]]);
    std::array::from_fn(|i| &n[i] - &n[i + 3])
}

/// `a × b` in big integers.
fn big_cross(a: &[BigInt; 3], b: &[BigInt; 3]) -> [BigInt; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// The sign of `a · b` in big integers.
fn big_dot_sign(a: &[BigInt; 3], b: &[BigInt; 3]) -> i32 {
    match (&a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]).sign() {
        Sign::Minus => -1,
        Sign::NoSign => 0,
        Sign::Plus => 1,
    }
}

/// [`frame`] of an edge direction `t` in big integers: the same vectors.
fn big_frame(t: &[BigInt; 3], least: usize) -> ([BigInt; 3], [BigInt; 3]) {
    let e: [BigInt; 3] = std::array::from_fn(|i| BigInt::from(u8::from(i == least)));
    let x = big_cross(t, &e);
    let y = big_cross(t, &x);
    (x, y)
}

/// `geom::quadrant` of a direction in a [`big_frame`], exactly.
fn big_quadrant(d: &[BigInt; 3], (x, y): &([BigInt; 3], [BigInt; 3])) -> u32 {
    quadrant_of_signs(big_dot_sign(d, x), big_dot_sign(d, y))
}

/// `geom::quadrant` in the filter, each sign by [`Approx::dot_sign`]; `None`
/// when a sign is unknown.
fn filtered_quadrant(d: &V3<Approx>, (x, y): &(V3<Approx>, V3<Approx>)) -> Option<u32> {
    Some(quadrant_of_signs(
        Approx::dot_sign(d, x)?,
        Approx::dot_sign(d, y)?,
    ))
}

/// Sweep `count` consecutive cells of `e`'s fan from `cells[first]`,
/// counter-clockwise. A full turn around an interior edge (`count` = all its
/// cells) also crosses the last facet back into the first cell. Each cell's
/// angle is below a half turn, so the quadrant of its exit spoke, minus that
/// of its entry spoke, counts the quarter-turn boundaries it crosses; since
/// the sweep starts and ends on facets related by a cube rotation, those
/// counts add up to the swept angle exactly. Each spoke's quadrant is found
/// exactly in integers when the edge and the spoke have small dyadic
/// parameters ([`small_units`]: files quantized to integers and halves);
/// otherwise through the floating-point filter first, and exactly (in an
/// exact frame, made once) only where the filter cannot tell.
pub fn sweep<M: CellMesh>(mesh: &M, e: EdgeId, first: usize, count: usize) -> Sweep {
    sweep_with(
        mesh,
        e,
        first,
        count,
        &|c, k| {
            let p = mesh.corner_param(c, k);
            Some([
                small_units(&p[0])?,
                small_units(&p[1])?,
                small_units(&p[2])?,
            ])
        },
        None,
    )
}

/// [`sweep`], given what the caller may have at hand: `small(c, k)`, the
/// parameters of corner `k` of cell `c` in [`small_units`] when all three
/// are (`None` otherwise), and the cells' corners rounded for the filter
/// (`rounded`, by cell index), which then replace the mesh's roundings.
pub fn sweep_with<M: CellMesh>(
    mesh: &M,
    e: EdgeId,
    first: usize,
    count: usize,
    small: &impl Fn(CellId, usize) -> Option<[i64; 3]>,
    rounded: Option<&RoundedCorners>,
) -> Sweep {
    let fan = mesh.edge_fan(e);
    let (n, nf) = (fan.cells.len(), fan.facets.len());
    let ends = mesh.edge_vertices(e);
    let c0 = fan.cells[first % n];
    let (k0, k1) = (corner_of(mesh, c0, ends[0]), corner_of(mesh, c0, ends[1]));
    let (p0, p1) = (mesh.corner_param(c0, k0), mesh.corner_param(c0, k1));
    let round = |c: CellId, k: usize| match rounded {
        Some(r) => r.corner(c.index(), k),
        None => mesh.corner_param_f64(c, k),
    };
    let (r0, r1) = (round(c0, k0), round(c0, k1));
    let least = least_aligned_axis(&p0, &p1, r0, r1);
    // The edge in small units, from the corners `small` gives (what
    // `small_difference` would find, without converting them again).
    let small_frame = match (small(c0, k0), small(c0, k1)) {
        (Some(a), Some(b)) => Some(int_frame(std::array::from_fn(|i| b[i] - a[i]), least)),
        _ => None,
    };
    let filtered = std::cell::OnceCell::new();
    let exact = std::cell::OnceCell::new();
    let quadrant_of = |c: CellId, f: FacetId, to_first: Rotation| {
        let corners = spoke_corners(mesh, c, f, ends);
        if let Some(axes) = &small_frame {
            let (kw, k0) = corners;
            if let (Some(w), Some(v)) = (small(c, kw), small(c, k0)) {
                let d = [w[0] - v[0], w[1] - v[1], w[2] - v[2]];
                return int_quadrant(to_first.apply_int(d), axes);
            }
        }
        let filtered = filtered.get_or_init(|| {
            let t = match rounded {
                Some(r) => r.difference(c0.index(), k1, k0),
                None => difference_rounded::<Approx>(&p1, &p0, r1, r0),
            };
            frame(&t, least)
        });
        let d = match rounded {
            Some(r) => r.difference(c.index(), corners.0, corners.1),
            None => spoke::<M, Approx>(mesh, c, corners),
        };
        filtered_quadrant(&to_first.apply_to(&d), filtered).unwrap_or_else(|| {
            let axes = exact.get_or_init(|| big_frame(&scaled_difference(&p1, &p0), least));
            let (kw, k0) = corners;
            let d = scaled_difference(&mesh.corner_param(c, kw), &mesh.corner_param(c, k0));
            big_quadrant(&to_first.apply_to(&d), axes)
        })
    };
    let mut to_first = Rotation::IDENTITY;
    let (mut turns, mut steps) = (0, 0u64);
    // The quadrant of the previous cell's exit spoke, which is this cell's
    // entry spoke: the transition across their facet maps the one onto the
    // other exactly, so both are the same vector in the first cell's chart.
    let mut carried = None;
    for i in 0..count {
        let j = (first + i) % n;
        let c = fan.cells[j];
        let (entry, exit) = (fan.facets[j], fan.facets[(j + 1) % nf]);
        let q_in = carried
            .take()
            .unwrap_or_else(|| quadrant_of(c, entry, to_first));
        let q_out = quadrant_of(c, exit, to_first);
        let step = (q_out + 4 - q_in) % 4;
        turns += step;
        if i < MAX_STEPS {
            steps |= u64::from(step) << (2 * i);
        }
        let wraps = !fan.is_boundary() && i + 1 == n;
        if i + 1 < count || wraps {
            let next = fan.cells[(j + 1) % n];
            let h = mesh.half_facet_of(exit, next);
            to_first = mesh.transition(h).rotation.then(to_first);
            carried = Some(q_out);
        }
    }
    Sweep {
        turns,
        rotation: to_first,
        steps,
    }
}

/// An axis the edge `p0 p1` does not run along, for a frame: the one it runs
/// least along, by magnitude in floating point (a choice, not a decision),
/// or exactly when the edge is too short for doubles to tell its direction.
/// `r0` and `r1` are the points rounded to doubles.
fn least_aligned_axis(p0: &[Rational; 3], p1: &[Rational; 3], r0: [f64; 3], r1: [f64; 3]) -> usize {
    let size = |i: usize| (r1[i] - r0[i]).abs();
    let scale = r0.iter().fold(1f64, |m, x| m.max(x.abs()));
    if (0..3).map(size).fold(0f64, f64::max) > 1e-9 * scale {
        return (0..3)
            .min_by(|&i, &j| size(i).total_cmp(&size(j)))
            .expect("three axes");
    }
    let exact: [Rational; 3] = std::array::from_fn(|i| (&p1[i] - &p0[i]).abs());
    (0..3)
        .min_by(|&i, &j| exact[i].cmp(&exact[j]))
        .expect("three axes")
}

/// The rotation by `turns` quarter turns counter-clockwise about `d`: the
/// rotation a full sweep around an edge along `d` brings back.
pub fn quarter_turns_about(d: Dir, turns: u32) -> Rotation {
    let a = d.axis().index();
    let (mut x, mut y) = (
        Dir::new(Axis::from_index((a + 1) % 3), true),
        Dir::new(Axis::from_index((a + 2) % 3), true),
    );
    if !d.is_positive() {
        std::mem::swap(&mut x, &mut y);
    }
    let quarter = Rotation::from_dir_map([x, y, d], [y, x.opposite(), d])
        .expect("a quarter turn is a rotation");
    (0..turns % 4).fold(Rotation::IDENTITY, |r, _| r.then(quarter))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate;
    use crate::param::geom::{quadrant, small_difference, sub};

    mod random {
        use super::*;
        use crate::param::geom::{SMALL_BITS, SMALL_TWOS};
        use proptest::prelude::*;

        /// A coordinate in units, often zero, equal to another or at the
        /// bound, as quantized files have them.
        fn units() -> impl Strategy<Value = i64> {
            let top = (1i64 << SMALL_BITS) - 1;
            prop_oneof![Just(0), Just(top), Just(-top), -4i64..=4, -top..=top,]
        }

        fn point() -> impl Strategy<Value = [i64; 3]> {
            [units(), units(), units()]
        }

        fn exact(p: [i64; 3]) -> [Rational; 3] {
            p.map(|x| Rational::new(x, 1 << SMALL_TWOS).unwrap())
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(2000))]

            #[test]
            fn integer_quadrants_match_exact_ones(
                // The integer frame is the exact one scaled: they agree for
                // any direction, degenerate ones included.
                a in point(), b in point(), v in point(), w in point(), least in 0usize..3
            ) {
                let t: [i64; 3] = std::array::from_fn(|i| b[i] - a[i]);
                let (pa, pb, pv, pw) = (exact(a), exact(b), exact(v), exact(w));
                let small_t = small_difference(&pb, &pa).expect("small units");
                prop_assert_eq!(small_t, t);
                let d = small_difference(&pw, &pv).expect("small units");
                let axes = frame::<Rational>(&crate::param::geom::sub(&pb, &pa), least);
                let want = quadrant(&crate::param::geom::sub(&pw, &pv), &axes).unwrap();
                prop_assert_eq!(int_quadrant(d, &int_frame(t, least)), want);
            }
        }
    }

    mod wide {
        use super::*;
        use proptest::prelude::*;

        /// Coordinates as wide parametrizations have them: zeros, small
        /// dyadics, thirds and ~90-bit non-dyadic values, often equal.
        fn coordinate() -> impl Strategy<Value = Rational> {
            let wide = |n: i64, twos: u32| {
                let den = num_bigint::BigInt::from(3u8).pow(20) << twos;
                Rational::from_big(num_bigint::BigInt::from(n) * (1i64 << 40) + 1, den).unwrap()
            };
            prop_oneof![
                Just(Rational::ZERO),
                Just(Rational::ONE),
                (-8i64..8).prop_map(|n| Rational::new(n, 4).unwrap()),
                (-64i64..64).prop_map(|n| Rational::new(n, 3).unwrap()),
                (-1000i64..1000, 20u32..60).prop_map(move |(n, t)| wide(n, t)),
            ]
        }

        fn point() -> impl Strategy<Value = [Rational; 3]> {
            [coordinate(), coordinate(), coordinate()]
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(2000))]

            /// The fallback's integer frame and quadrant are the exact
            /// rational ones scaled by positive factors: the same quadrant,
            /// for degenerate directions too (equal points, spokes along
            /// the frame's axes).
            #[test]
            fn big_integer_quadrants_match_rational_ones(
                a in point(), b in point(), v in point(), w in point(), least in 0usize..3,
            ) {
                let axes = frame::<Rational>(&crate::param::geom::sub(&b, &a), least);
                let want = quadrant(&crate::param::geom::sub(&w, &v), &axes).unwrap();
                let big = big_frame(&scaled_difference(&b, &a), least);
                prop_assert_eq!(big_quadrant(&scaled_difference(&w, &v), &big), want);
            }
        }
    }

    #[test]
    fn a_frame_axis_is_found_for_edges_too_short_for_doubles() {
        // Along u by 10^-30: doubles see no direction at all.
        let one = Rational::ONE;
        let tiny = Rational::from_big(1.into(), num_bigint::BigInt::from(10).pow(30)).unwrap();
        let p0 = [one.clone(), one.clone(), one.clone()];
        let p1 = [&one + &tiny, one.clone(), one];
        let rounded = |p: &[Rational; 3]| p.each_ref().map(Rational::to_f64);
        assert_ne!(least_aligned_axis(&p0, &p1, rounded(&p0), rounded(&p1)), 0);
    }

    #[test]
    fn sweeps_count_hexes_on_hex_meshes() {
        // On a hex mesh every hex spans a quarter turn at its edges; the
        // exact sweep must agree with counting them.
        for layout in [
            generate::wedges(3, 1),
            generate::wedges(5, 1),
            generate::torus(6, 1),
            generate::staircase(),
        ] {
            let mesh = layout.hex_mesh(2).unwrap();
            for e in 0..mesh.edge_count() {
                let e = EdgeId::new(e);
                let k = mesh.edge_fan(e).cells.len();
                let s = sweep(&mesh, e, 0, k);
                assert_eq!(s.turns as usize, k, "{}: edge {e}", layout.name);
                if !mesh.edge_fan(e).is_boundary() {
                    let c = mesh.edge_fan(e).cells[0];
                    let [v0, v1] = mesh.edge_vertices(e);
                    let d = sub(
                        &mesh.corner_param(c, corner_of(&mesh, c, v1)),
                        &mesh.corner_param(c, corner_of(&mesh, c, v0)),
                    );
                    let a = d.iter().position(|x| !x.is_zero()).unwrap();
                    let dir = Dir::new(Axis::from_index(a), d[a].signum() > 0);
                    assert_eq!(
                        s.rotation,
                        quarter_turns_about(dir, s.turns),
                        "{}: edge {e}",
                        layout.name
                    );
                }
            }
        }
    }

    /// The checked parametrization of the crate's `data/wedges-5.hexex`
    /// (quantized: its parameters are small units).
    fn wedges_5() -> crate::param::input::ParamInput {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
        let text = std::fs::read_to_string(path).unwrap();
        let raw = crate::io::hexex::parse(&text, path.as_ref()).unwrap();
        crate::param::input::ParamInput::build(raw).unwrap()
    }

    #[test]
    fn a_sector_sweeps_as_many_turns_as_its_cells_one_by_one() {
        // A sweep carries each exit spoke's quadrant into the next cell
        // through the transition; sweeping each cell on its own, in its own
        // chart, must count the same turns.
        let input = wedges_5();
        let mesh = &input.mesh;
        let mut turning = 0;
        for e in (0..mesh.edge_count()).map(EdgeId::new) {
            let fan = mesh.edge_fan(e);
            let n = fan.cells.len();
            let one: Vec<u32> = (0..n).map(|j| sweep(mesh, e, j, 1).turns).collect();
            // A boundary fan's sectors start at its first cell.
            let sectors = if fan.is_boundary() { 1 } else { n };
            for first in 0..sectors {
                for count in 1..=n {
                    let s = sweep(mesh, e, first, count);
                    let expected: u32 = (0..count).map(|i| one[(first + i) % n]).sum();
                    assert_eq!(s.turns, expected, "edge {e}, cells {first}+{count}");
                    turning += usize::from(s.rotation != Rotation::IDENTITY);
                }
            }
        }
        assert!(turning > 0, "no sweep crossed a transition that turns");
    }

    #[test]
    fn sweeps_on_kept_roundings_agree_with_the_mesh_roundings() {
        // Wide, non-dyadic parameters, which take the filter: `wedges-5`
        // scaled by 7/3 and moved by 3^-50 in every chart (still seamless,
        // with the same singularities).
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
        let text = std::fs::read_to_string(path).unwrap();
        let mut raw = crate::io::hexex::parse(&text, path.as_ref()).unwrap();
        let scale = Rational::new(7, 3).unwrap();
        let three = num_bigint::BigInt::from(3);
        let offset = Rational::from_big(1.into(), three.pow(50)).unwrap();
        for x in raw.params.iter_mut().flatten().flatten() {
            *x = &(&*x * &scale) + &offset;
        }
        let input = crate::param::input::ParamInput::build(raw).unwrap();
        assert_eq!(
            input.singular_edge_count(),
            wedges_5().singular_edge_count()
        );
        let mesh = &input.mesh;
        let rounded = RoundedCorners::of(&mesh.params);
        for e in (0..mesh.edge_count()).map(EdgeId::new) {
            for count in 1..=mesh.edge_fan(e).cells.len() {
                assert_eq!(
                    sweep_with(mesh, e, 0, count, &|_, _| None, Some(&rounded)),
                    sweep_with(mesh, e, 0, count, &|_, _| None, None),
                    "edge {e}, {count} cells"
                );
            }
        }
    }

    #[test]
    fn integer_sweeps_agree_with_filtered_ones() {
        // Without small units for any corner, every spoke takes the filter
        // (and the exact fallback); on a file quantized to integers and
        // halves the integer path must sweep the same turns and rotations.
        let input = wedges_5();
        let mesh = &input.mesh;
        let mut small = 0;
        for e in (0..mesh.edge_count()).map(EdgeId::new) {
            let n = mesh.edge_fan(e).cells.len();
            for count in 1..=n {
                let filtered = sweep_with(mesh, e, 0, count, &|_, _| None, None);
                assert_eq!(
                    sweep(mesh, e, 0, count),
                    filtered,
                    "edge {e}, {count} cells"
                );
            }
            let [v0, v1] = mesh.edge_vertices(e);
            let c = mesh.edge_fan(e).cells[0];
            let p = |v| mesh.corner_param(c, corner_of(mesh, c, v)).into_owned();
            small += usize::from(small_difference(&p(v1), &p(v0)).is_some());
        }
        assert!(small > 0, "no edge took the integer path");
    }
}

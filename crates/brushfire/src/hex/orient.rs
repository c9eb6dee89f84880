//! Consistent orientation of hexahedra.
//!
//! Files disagree on whether their hexes are positively oriented, and some
//! mix both. Orientation is made consistent combinatorially first (two hexes
//! sharing a face must see its corner cycle in opposite directions), then each
//! connected piece is turned so that its total spatial volume is positive.
//! Hexes that stay inverted in space after that are tangled: they are counted
//! for a warning, not refused, since the complex is combinatorial. Signs of
//! volumes and Jacobians go through the floating-point filter, exactly where
//! it cannot tell (coordinates are scaled by a power of two first, so that
//! tiny or huge ones neither underflow nor overflow).

use std::borrow::Cow;
use std::path::Path;

use rayon::prelude::*;

use crate::error::{InputError, InputErrorKind, Location};
use crate::exact::{Approx, Field, Rational};
use crate::ids::VertexId;
use crate::shapes::hex::HEX_FACES;
use crate::topology::NO_CELL;

/// Reorders corners so that the hex's orientation is reversed.
pub const FLIP: [usize; 8] = [4, 5, 6, 7, 0, 1, 2, 3];

/// True when the face at `slot_b` runs opposite to the face at `slot_a`
/// (the same corners, reversed cycle): the two hexes agree in orientation.
/// `None` when the corners are in an order that is neither.
fn opposite_cycles(hexes: &[VertexId], slot_a: u32, slot_b: u32) -> Option<bool> {
    let cyc = |s: u32| HEX_FACES[s as usize % 6].map(|i| hexes[8 * (s as usize / 6) + i]);
    let (a, b) = (cyc(slot_a), cyc(slot_b));
    let j = b.iter().position(|&v| v == a[0])?;
    let reversed = (0..4).all(|k| b[(j + 4 - k) % 4] == a[k]);
    let same = (0..4).all(|k| b[(j + k) % 4] == a[k]);
    match (reversed, same) {
        (true, _) => Some(true),
        (_, true) => Some(false),
        _ => None,
    }
}

/// For each corner of a hex, its three neighbours along u, v, w.
const NEIGHBOURS: [[usize; 3]; 8] = [
    [1, 3, 4],
    [2, 0, 5],
    [3, 1, 6],
    [0, 2, 7],
    [7, 5, 0],
    [4, 6, 1],
    [5, 7, 2],
    [6, 4, 3],
];

/// The Jacobian determinant of a hex at corner `c`, in any field.
fn corner_jacobian<T: Field>(p: &[[T; 3]; 8], c: usize) -> T {
    let o = &p[c];
    let [a, b, d] = NEIGHBOURS[c].map(|n| {
        let q = &p[n];
        [0, 1, 2].map(|i| q[i].clone() - o[i].clone())
    });
    let minor = |i: usize, j: usize| b[i].clone() * d[j].clone() - b[j].clone() * d[i].clone();
    a[0].clone() * minor(1, 2) - a[1].clone() * minor(0, 2) + a[2].clone() * minor(0, 1)
}

/// A hex's signed volume proxy (the sum of its eight corner Jacobians) in
/// doubles with a bound on its error (infinite when unknown), and the exact
/// sign of each corner Jacobian.
struct HexSigns {
    volume: f64,
    error: f64,
    corners: [i8; 8],
}

/// The unit roundoff of `f64`.
const UNIT: f64 = f64::EPSILON / 2.0;

/// Magnitudes between these (and zero) make no product of three of them
/// underflow or overflow.
const IN_RANGE: std::ops::RangeInclusive<f64> = 1e-75..=1e75;

/// A corner Jacobian in doubles and a bound on its error, when every
/// coordinate difference is zero or within [`IN_RANGE`]: the bound is
/// Shewchuk's for `orient3d` (`(7 + 56u) u` times the permanent, here
/// `8u`), which holds without underflow.
fn fast_jacobian(p: &[[f64; 3]; 8], c: usize) -> Option<(f64, f64)> {
    let o = p[c];
    let [a, b, d] = NEIGHBOURS[c].map(|n| [0, 1, 2].map(|i| p[n][i] - o[i]));
    if ![a, b, d]
        .iter()
        .flatten()
        .all(|&x| x == 0.0 || IN_RANGE.contains(&x.abs()))
    {
        return None;
    }
    let minor = |i: usize, j: usize| b[i] * d[j] - b[j] * d[i];
    let abs_minor = |i: usize, j: usize| (b[i] * d[j]).abs() + (b[j] * d[i]).abs();
    let det = a[0] * minor(1, 2) - a[1] * minor(0, 2) + a[2] * minor(0, 1);
    let permanent =
        a[0].abs() * abs_minor(1, 2) + a[1].abs() * abs_minor(0, 2) + a[2].abs() * abs_minor(0, 1);
    Some((det, 8.0 * UNIT * permanent))
}

impl HexSigns {
    fn of(p: &[[f64; 3]; 8]) -> HexSigns {
        let mut exact: Option<[[Rational; 3]; 8]> = None;
        let (mut volume, mut error, mut magnitude) = (0.0f64, 0.0f64, 0.0f64);
        let mut corners = [0i8; 8];
        for (c, sign) in corners.iter_mut().enumerate() {
            let fast = fast_jacobian(p, c);
            let filtered = match fast {
                Some((j, bound)) => {
                    volume += j;
                    error += bound;
                    magnitude += j.abs();
                    if j.abs() > bound {
                        Some(j.signum() as i8)
                    } else if bound == 0.0 {
                        // Every product had a zero factor: exactly zero.
                        Some(0)
                    } else {
                        None
                    }
                }
                None => {
                    error = f64::INFINITY;
                    let approx = p.map(|q| q.map(Approx::exact));
                    corner_jacobian(&approx, c).sign().map(|s| s as i8)
                }
            };
            *sign = filtered.unwrap_or_else(|| {
                let q = exact.get_or_insert_with(|| p.map(exact_point));
                corner_jacobian(q, c).signum() as i8
            });
        }
        // Eight terms summed: at most 7u of their magnitudes, with a margin.
        error += 8.0 * UNIT * magnitude;
        HexSigns {
            volume,
            error,
            corners,
        }
    }

    /// True when some corner is inverted or flat, with the corners as given
    /// (`flipped`: after reversing the hex, which negates every Jacobian).
    fn tangled(&self, flipped: bool) -> bool {
        self.corners
            .iter()
            .any(|&s| if flipped { s >= 0 } else { s <= 0 })
    }
}

fn exact_point(q: [f64; 3]) -> [Rational; 3] {
    q.map(|x| Rational::from_f64(x).unwrap_or(Rational::ZERO))
}

/// The exact volume proxy of hex `p` (for when the filter cannot tell a sign).
fn exact_volume(p: &[[f64; 3]; 8]) -> Rational {
    let q = p.map(exact_point);
    (0..8).map(|c| corner_jacobian(&q, c)).sum()
}

/// The positions scaled by a power of two so that the largest coordinate is
/// near 1 (scaling keeps every sign, and is exact unless it makes a
/// coordinate subnormal, in which case the positions are kept as they are):
/// Jacobians of coordinates near 1e-300 or 1e300 would underflow or overflow.
fn unit_scaled(positions: &[[f64; 3]]) -> Cow<'_, [[f64; 3]]> {
    let max = positions
        .iter()
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    if max == 0.0 || !max.is_finite() || (2f64.powi(-200)..2f64.powi(200)).contains(&max) {
        return Cow::Borrowed(positions);
    }
    let factor = 2f64.powi((-max.log2().round() as i32).clamp(-1000, 1000));
    let scaled: Vec<[f64; 3]> = positions.iter().map(|p| p.map(|x| x * factor)).collect();
    let exact = scaled
        .iter()
        .flatten()
        .all(|&x| x == 0.0 || x.abs() >= f64::MIN_POSITIVE);
    if exact {
        Cow::Owned(scaled)
    } else {
        Cow::Borrowed(positions)
    }
}

/// The outcome of orienting: how many hexes were turned, and how many remain
/// inverted in space at some corner (tangled).
pub struct Orientation {
    /// Hexes whose corner order was reversed.
    pub flipped: usize,
    /// Hexes with a non-positive corner Jacobian after orienting.
    pub tangled: usize,
}

/// The face a hex's face `f` becomes when the hex is reversed by [`FLIP`]
/// (the same corners).
fn flipped_face(f: usize) -> usize {
    let mut corners = HEX_FACES[f].map(|i| FLIP[i]);
    corners.sort_unstable();
    (0..6)
        .find(|&g| {
            let mut other = HEX_FACES[g];
            other.sort_unstable();
            other == corners
        })
        .expect("a reversed hex has the same faces")
}

/// Orient `hexes` (eight corners each) consistently and positively, in
/// place. `across` pairs their faces ([`crate::topology::pair_facets`]); it
/// is renumbered to the reoriented hexes' faces.
pub fn orient(
    hexes: &mut [VertexId],
    positions: &[[f64; 3]],
    across: &mut [u32],
    path: &Path,
) -> Result<Orientation, InputError> {
    let n = hexes.len() / 8;
    let positions = unit_scaled(positions);
    let corners =
        |hexes: &[VertexId], h: usize| std::array::from_fn(|i| positions[hexes[8 * h + i].index()]);
    // Independent per hex: in parallel, in order.
    let signs: Vec<HexSigns> = (0..n)
        .into_par_iter()
        .with_min_len(1024)
        .map(|h| HexSigns::of(&corners(hexes, h)))
        .collect();
    let mut flip = vec![false; n];
    let mut seen = vec![false; n];
    let mut stack = Vec::new();
    let mut flipped = 0;
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        stack.push(root);
        let mut component = vec![root];
        while let Some(h) = stack.pop() {
            for f in 0..6 {
                let other = across[6 * h + f];
                if other == NO_CELL {
                    continue;
                }
                let g = other as usize / 6;
                let agree = opposite_cycles(hexes, (6 * h + f) as u32, other).ok_or_else(|| {
                    InputError::new(
                        path,
                        Location::Element {
                            kind: "cell",
                            index: g,
                        },
                        InputErrorKind::DegenerateCell(format!(
                            "shares the corners of a face with cell {h} in a different cyclic order"
                        )),
                    )
                })?;
                let want = flip[h] ^ !agree;
                if seen[g] {
                    if flip[g] != want {
                        return Err(InputError::new(
                            path,
                            Location::File,
                            InputErrorKind::NonOrientable,
                        ));
                    }
                } else {
                    seen[g] = true;
                    flip[g] = want;
                    stack.push(g);
                    component.push(g);
                }
            }
        }
        // Turn the whole piece if its spatial volume is negative (reversing
        // a hex negates its volume).
        let (mut volume, mut error, mut magnitude) = (0.0f64, 0.0f64, 0.0f64);
        for &h in &component {
            let s = &signs[h];
            volume += if flip[h] { -s.volume } else { s.volume };
            error += s.error;
            magnitude += s.volume.abs();
        }
        // The sum's own rounding: at most (k - 1)u of its terms' magnitudes
        // for k terms; a margin for rounding the bound itself.
        let bound = 1.001 * (error + 2.0 * (component.len() as f64 + 2.0) * UNIT * magnitude);
        let negative = if volume.abs() > bound {
            volume < 0.0
        } else {
            let exact: Rational = component
                .iter()
                .map(|&h| {
                    let v = exact_volume(&corners(hexes, h));
                    if flip[h] {
                        -v
                    } else {
                        v
                    }
                })
                .sum();
            exact.signum() < 0
        };
        if negative {
            for &h in &component {
                flip[h] = !flip[h];
            }
        }
    }
    let mut tangled = 0;
    for (h, hex) in hexes.chunks_exact_mut(8).enumerate() {
        if flip[h] {
            let was: [VertexId; 8] = std::array::from_fn(|i| hex[i]);
            for (i, corner) in hex.iter_mut().enumerate() {
                *corner = was[FLIP[i]];
            }
            flipped += 1;
        }
        if signs[h].tangled(flip[h]) {
            tangled += 1;
        }
    }
    if flipped > 0 {
        let faces: [usize; 6] = std::array::from_fn(flipped_face);
        let moved = |s: u32| {
            let (h, f) = (s as usize / 6, s as usize % 6);
            if s == NO_CELL || !flip[h] {
                s
            } else {
                (6 * h + faces[f]) as u32
            }
        };
        across.par_iter_mut().for_each(|s| *s = moved(*s));
        for (h, halves) in across.chunks_exact_mut(6).enumerate() {
            if flip[h] {
                let was: [u32; 6] = std::array::from_fn(|f| halves[f]);
                for (f, &s) in was.iter().enumerate() {
                    halves[faces[f]] = s;
                }
            }
        }
    }
    Ok(Orientation { flipped, tangled })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::hex::SHAPE;
    use crate::topology::{cells_at_vertices, pair_facets};

    /// Pair the faces and orient, as the mesh build does; checks that the
    /// renumbered pairing is the pairing of the oriented hexes.
    fn orient_hexes(
        hexes: &mut [[u32; 8]],
        p: &[[f64; 3]],
        path: &Path,
    ) -> Result<Orientation, InputError> {
        let mut flat: Vec<VertexId> = hexes.iter().flatten().map(|&v| VertexId(v)).collect();
        let pair = |flat: &[VertexId]| {
            let at = cells_at_vertices(&SHAPE, flat, p.len());
            pair_facets(&SHAPE, flat, &at, path, &|v| v.index())
        };
        let mut across = pair(&flat)?;
        let o = orient(&mut flat, p, &mut across, path)?;
        assert_eq!(across, pair(&flat).unwrap());
        for (hex, corners) in hexes.iter_mut().zip(flat.chunks_exact(8)) {
            *hex = std::array::from_fn(|i| corners[i].0);
        }
        Ok(o)
    }

    fn two_cubes() -> (Vec<[f64; 3]>, Vec<[u32; 8]>) {
        let mut p = Vec::new();
        for z in 0..2 {
            for y in 0..2 {
                for x in 0..3 {
                    p.push([x as f64, y as f64, z as f64]);
                }
            }
        }
        let id = |x: u32, y: u32, z: u32| x + 3 * y + 6 * z;
        let hex = |x: u32| {
            [
                id(x, 0, 0),
                id(x + 1, 0, 0),
                id(x + 1, 1, 0),
                id(x, 1, 0),
                id(x, 0, 1),
                id(x + 1, 0, 1),
                id(x + 1, 1, 1),
                id(x, 1, 1),
            ]
        };
        (p, vec![hex(0), hex(1)])
    }

    #[test]
    fn mixed_orientations_become_positive() {
        let (p, mut hexes) = two_cubes();
        hexes[1] = FLIP.map(|i| hexes[1][i]);
        let o = orient_hexes(&mut hexes, &p, Path::new("t")).unwrap();
        assert_eq!(o.flipped, 1);
        assert_eq!(o.tangled, 0);
        let (_, expected) = two_cubes();
        assert_eq!(hexes, expected);
    }

    #[test]
    fn inverted_files_are_turned_whole() {
        let (p, mut hexes) = two_cubes();
        for h in &mut hexes {
            *h = FLIP.map(|i| h[i]);
        }
        let o = orient_hexes(&mut hexes, &p, Path::new("t")).unwrap();
        assert_eq!(o.flipped, 2);
        assert_eq!(o.tangled, 0);
    }

    #[test]
    fn tiny_and_huge_coordinates_orient_exactly() {
        for scale in [1e-300, 3e-310, 1e300, 8e307] {
            let (p, mut hexes) = two_cubes();
            let p: Vec<[f64; 3]> = p.iter().map(|q| q.map(|x| x * scale)).collect();
            let o = orient_hexes(&mut hexes, &p, Path::new("t")).unwrap();
            assert_eq!((o.flipped, o.tangled), (0, 0), "scale {scale}");
            for h in &mut hexes {
                *h = FLIP.map(|i| h[i]);
            }
            let o = orient_hexes(&mut hexes, &p, Path::new("t")).unwrap();
            assert_eq!((o.flipped, o.tangled), (2, 0), "inverted, scale {scale}");
        }
        // A flat hex is tangled at every scale.
        let (mut p, mut hexes) = two_cubes();
        for q in &mut p {
            q[2] *= 1e-300;
        }
        p[11][2] = 0.0;
        let o = orient_hexes(&mut hexes, &p, Path::new("t")).unwrap();
        assert_eq!(o.tangled, 1);
    }
}

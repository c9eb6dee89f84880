//! Consistent orientation of hexahedra.
//!
//! Files disagree on whether their hexes are positively oriented, and some
//! mix both. Orientation is made consistent combinatorially first (two hexes
//! sharing a face must see its corner cycle in opposite directions), then each
//! connected piece is turned so that its total spatial volume is positive.
//! Hexes that stay inverted in space after that are tangled: they are counted
//! for a warning, not refused, since the complex is combinatorial.

use std::path::Path;

use crate::csr::{group_by_key, Groups};
use crate::error::{InputError, InputErrorKind, Location};
use crate::shapes::hex::HEX_FACES;

/// Reorders corners so that the hex's orientation is reversed.
pub const FLIP: [usize; 8] = [4, 5, 6, 7, 0, 1, 2, 3];

/// Group the faces of `hexes` (slots `6 · hex + local face`) by their corner
/// sets. Fails on a face shared by more than two hexes. Groups are numbered
/// by their first slot.
pub fn group_faces(hexes: &[[u32; 8]], path: &Path) -> Result<Groups<[u32; 4]>, InputError> {
    let mut keyed: Vec<([u32; 4], u32)> = Vec::with_capacity(hexes.len() * 6);
    for (h, hex) in hexes.iter().enumerate() {
        for (f, cyc) in HEX_FACES.iter().enumerate() {
            let mut key = cyc.map(|i| hex[i]);
            key.sort_unstable();
            keyed.push((key, (6 * h + f) as u32));
        }
    }
    let groups = group_by_key(keyed);
    for g in 0..groups.slots.rows() {
        let slots = groups.slots.row(g);
        if slots.len() > 2 {
            return Err(InputError::new(
                path,
                Location::Element {
                    kind: "cell",
                    index: slots[0] as usize / 6,
                },
                InputErrorKind::NonManifoldFacet {
                    vertices: groups.keys[g].iter().map(|&v| v as usize).collect(),
                    cells: slots.len(),
                },
            ));
        }
    }
    Ok(groups)
}

/// True when the face at `slot_b` runs opposite to the face at `slot_a`
/// (the same corners, reversed cycle): the two hexes agree in orientation.
/// `None` when the corners are in an order that is neither.
fn opposite_cycles(hexes: &[[u32; 8]], slot_a: u32, slot_b: u32) -> Option<bool> {
    let cyc = |s: u32| HEX_FACES[s as usize % 6].map(|i| hexes[s as usize / 6][i]);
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

/// Signed volume proxy of a hex: the sum of its eight corner Jacobians.
fn corner_jacobians(p: &[[f64; 3]; 8]) -> [f64; 8] {
    // For each corner, its three neighbours along u, v, w.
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
    std::array::from_fn(|c| {
        let o = p[c];
        let [a, b, d] = NEIGHBOURS[c].map(|n| [p[n][0] - o[0], p[n][1] - o[1], p[n][2] - o[2]]);
        a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
            + a[2] * (b[0] * d[1] - b[1] * d[0])
    })
}

/// The outcome of orienting: how many hexes were turned, and how many remain
/// inverted in space at some corner (tangled).
pub struct Orientation {
    /// Hexes whose corner order was reversed.
    pub flipped: usize,
    /// Hexes with a non-positive corner Jacobian after orienting.
    pub tangled: usize,
}

/// Orient `hexes` consistently and positively, in place.
pub fn orient(
    hexes: &mut [[u32; 8]],
    positions: &[[f64; 3]],
    path: &Path,
) -> Result<Orientation, InputError> {
    let groups = group_faces(hexes, path)?;
    let n = hexes.len();
    // Per slot, the slot on the other side of its face.
    let mut across = vec![u32::MAX; 6 * n];
    for g in 0..groups.slots.rows() {
        if let &[a, b] = groups.slots.row(g) {
            across[a as usize] = b;
            across[b as usize] = a;
        }
    }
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
                if other == u32::MAX {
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
        // Turn the whole piece if its spatial volume is negative.
        let volume: f64 = component
            .iter()
            .map(|&h| {
                let mut p = hexes[h].map(|v| positions[v as usize]);
                if flip[h] {
                    p = FLIP.map(|i| p[i]);
                }
                corner_jacobians(&p).iter().sum::<f64>()
            })
            .sum();
        if volume < 0.0 {
            for &h in &component {
                flip[h] = !flip[h];
            }
        }
    }
    let mut tangled = 0;
    for (h, hex) in hexes.iter_mut().enumerate() {
        if flip[h] {
            *hex = FLIP.map(|i| hex[i]);
            flipped += 1;
        }
        let p = hex.map(|v| positions[v as usize]);
        if corner_jacobians(&p).iter().any(|&j| j <= 0.0) {
            tangled += 1;
        }
    }
    Ok(Orientation { flipped, tangled })
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let o = orient(&mut hexes, &p, Path::new("t")).unwrap();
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
        let o = orient(&mut hexes, &p, Path::new("t")).unwrap();
        assert_eq!(o.flipped, 2);
        assert_eq!(o.tangled, 0);
    }
}

//! Synthetic quantization problems for tests and benchmarks: random
//! guillotine tilings of a square or a cube, with dyadic split positions,
//! turned into arcs and walls the way a motorcycle complex has them.
//!
//! In 2D each tile is a wall; in 3D each maximal rectangle shared by two
//! boxes (or by a box and the boundary) is one. Nodes are the walls'
//! corners, arcs the segments between consecutive nodes along a wall's
//! edge (so T-junctions split the long side), and each wall gives one
//! equality per in-plane axis. The exact lengths are coordinate differences,
//! so they satisfy every equality.

use std::collections::{BTreeSet, HashMap};

use super::{Equality, Problem};
use crate::exact::Rational;

/// A deterministic xorshift stream.
struct Stream(u64);

impl Stream {
    fn below(&mut self, n: u64) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0 % n
    }
}

/// An axis-aligned box (or rectangle: some extents zero) by corners.
#[derive(Clone, Debug)]
struct Cuboid {
    lo: [Rational; 3],
    hi: [Rational; 3],
}

/// Splits `[0, extent]^dims` by `splits` guillotine cuts (fewer when the
/// grid runs out), each through a random tile along a random axis at a
/// random position on the grid of `2^-bits`; returns the tiles.
fn tiles(dims: usize, splits: usize, extent: i64, bits: u32, seed: u64) -> Vec<Cuboid> {
    let mut stream = Stream(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let unit = Rational::new(1, 1 << bits).expect("a power of two");
    let full = |k: usize| {
        if k < dims {
            Rational::from_int(extent)
        } else {
            Rational::ZERO
        }
    };
    let mut tiles = vec![Cuboid {
        lo: Default::default(),
        hi: [full(0), full(1), full(2)],
    }];
    let mut attempts = 10 * splits;
    while tiles.len() <= splits && attempts > 0 {
        attempts -= 1;
        let t = stream.below(tiles.len() as u64) as usize;
        let k = stream.below(dims as u64) as usize;
        let (lo, hi) = (tiles[t].lo[k].clone(), tiles[t].hi[k].clone());
        // Grid steps inside the tile along k, the cut in the middle 80%.
        let steps = ((&hi - &lo).to_f64() / unit.to_f64()).round() as u64;
        if steps < 2 {
            continue;
        }
        let margin = steps / 10;
        let at = 1 + margin + stream.below(steps - 1 - 2 * margin);
        let cut = &lo + &(&unit * &Rational::from_int(at as i64));
        let mut upper = tiles[t].clone();
        tiles[t].hi[k] = cut.clone();
        upper.lo[k] = cut;
        tiles.push(upper);
    }
    tiles
}

/// The walls of a 3D tiling: the shared face pieces and the boundary faces.
fn walls_3d(tiles: &[Cuboid], extent: i64) -> Vec<Cuboid> {
    let mut walls = Vec::new();
    let (zero, end) = (Rational::ZERO, Rational::from_int(extent));
    for (i, a) in tiles.iter().enumerate() {
        for k in 0..3 {
            for face in [&a.lo[k], &a.hi[k]] {
                if *face == zero || *face == end {
                    let mut w = a.clone();
                    (w.lo[k], w.hi[k]) = (face.clone(), face.clone());
                    walls.push(w);
                }
            }
            for b in &tiles[i + 1..] {
                let plane = if a.hi[k] == b.lo[k] {
                    &a.hi[k]
                } else if b.hi[k] == a.lo[k] {
                    &a.lo[k]
                } else {
                    continue;
                };
                let mut w = a.clone();
                let overlaps = (0..3).filter(|&m| m != k).all(|m| {
                    w.lo[m] = a.lo[m].clone().max(b.lo[m].clone());
                    w.hi[m] = a.hi[m].clone().min(b.hi[m].clone());
                    w.lo[m] < w.hi[m]
                });
                if overlaps {
                    (w.lo[k], w.hi[k]) = (plane.clone(), plane.clone());
                    walls.push(w);
                }
            }
        }
    }
    walls
}

/// The problem of walls (rectangles, one zero extent each), scale 1.
fn problem(walls: &[Cuboid]) -> Problem {
    // Per line (axis, the two other coordinates), the node positions on it.
    type Line = (usize, [Rational; 2]);
    let line = |corner: &[Rational; 3], k: usize| -> Line {
        let others: Vec<Rational> = (0..3)
            .filter(|&m| m != k)
            .map(|m| corner[m].clone())
            .collect();
        (k, [others[0].clone(), others[1].clone()])
    };
    let in_plane = |w: &Cuboid| -> Vec<usize> { (0..3).filter(|&m| w.lo[m] < w.hi[m]).collect() };
    let mut nodes: HashMap<Line, BTreeSet<Rational>> = HashMap::new();
    for w in walls {
        let axes = in_plane(w);
        for corner_bits in 0..4 {
            let mut corner = w.lo.clone();
            for (b, &m) in axes.iter().enumerate() {
                if corner_bits >> b & 1 == 1 {
                    corner[m] = w.hi[m].clone();
                }
            }
            for &k in &axes {
                nodes
                    .entry(line(&corner, k))
                    .or_default()
                    .insert(corner[k].clone());
            }
        }
    }
    let mut arc_id: HashMap<(Line, Rational), usize> = HashMap::new();
    let mut lengths = Vec::new();
    // The arcs along axis k from `corner` to its coordinate `end`.
    let mut side = |corner: &[Rational; 3], k: usize, end: &Rational| -> Vec<usize> {
        let key = line(corner, k);
        let positions: Vec<Rational> = nodes[&key]
            .range(corner[k].clone()..=end.clone())
            .cloned()
            .collect();
        positions
            .windows(2)
            .map(|p| {
                *arc_id
                    .entry((key.clone(), p[0].clone()))
                    .or_insert_with(|| {
                        lengths.push(&p[1] - &p[0]);
                        lengths.len() - 1
                    })
            })
            .collect()
    };
    let mut equalities = Vec::new();
    for w in walls {
        let axes = in_plane(w);
        for (k, other) in [(axes[0], axes[1]), (axes[1], axes[0])] {
            let mut far = w.lo.clone();
            far[other] = w.hi[other].clone();
            let lhs = side(&w.lo, k, &w.hi[k]);
            let rhs = side(&far, k, &w.hi[k]);
            equalities.push(Equality { lhs, rhs });
        }
    }
    Problem {
        lengths,
        scale: Rational::ONE,
        equalities,
    }
}

/// A random guillotine tiling of `[0, extent]^dims` (`dims` 2 or 3) by
/// `splits` cuts on the grid of `2^-bits`, as a problem with scale 1: the
/// same problem for the same arguments.
pub fn tiling(dims: usize, splits: usize, extent: i64, bits: u32, seed: u64) -> Problem {
    assert!(dims == 2 || dims == 3, "a tiling is 2D or 3D");
    let tiles = tiles(dims, splits, extent, bits, seed);
    if dims == 2 {
        problem(&tiles)
    } else {
        problem(&walls_3d(&tiles, extent))
    }
}

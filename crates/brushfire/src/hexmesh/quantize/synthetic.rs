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

/// Splits the box spanned by per-axis grid lines by `splits` guillotine
/// cuts (fewer when the grid runs out), each through the largest tile (one
/// time in four a random one) along a random axis at a random grid line
/// inside it; returns the tiles. The grid lines play the base complex's
/// walls: every cut lies on one, as every motorcycle wall lies on a base
/// complex wall.
fn tiles(
    dims: usize,
    splits: usize,
    grid: &[Vec<Rational>; 3],
    stream: &mut Stream,
) -> Vec<Cuboid> {
    let index = |k: usize, x: &Rational| grid[k].binary_search(x).expect("on a grid line");
    let last = |k: usize| grid[k].last().expect("a grid line").clone();
    let mut tiles = vec![Cuboid {
        lo: [grid[0][0].clone(), grid[1][0].clone(), grid[2][0].clone()],
        hi: [last(0), last(1), last(2)],
    }];
    let volume = |c: &Cuboid| {
        (0..dims)
            .map(|k| (&c.hi[k] - &c.lo[k]).to_f64())
            .product::<f64>()
    };
    let mut attempts = 10 * splits;
    while tiles.len() <= splits && attempts > 0 {
        attempts -= 1;
        let t = if stream.below(4) == 0 {
            stream.below(tiles.len() as u64) as usize
        } else {
            (0..tiles.len())
                .max_by(|&a, &b| {
                    volume(&tiles[a])
                        .total_cmp(&volume(&tiles[b]))
                        .then(b.cmp(&a))
                })
                .expect("a tile")
        };
        let k = stream.below(dims as u64) as usize;
        let (lo, hi) = (index(k, &tiles[t].lo[k]), index(k, &tiles[t].hi[k]));
        if hi - lo < 2 {
            continue;
        }
        let cut = grid[k][lo + 1 + stream.below((hi - lo - 1) as u64) as usize].clone();
        let mut upper = tiles[t].clone();
        tiles[t].hi[k] = cut.clone();
        upper.lo[k] = cut;
        tiles.push(upper);
    }
    tiles
}

/// The walls of a 3D tiling: the shared face pieces and the boundary faces.
fn walls_3d(tiles: &[Cuboid], ends: &[Rational; 3]) -> Vec<Cuboid> {
    let mut walls = Vec::new();
    for (i, a) in tiles.iter().enumerate() {
        for (k, end) in ends.iter().enumerate() {
            for face in [&a.lo[k], &a.hi[k]] {
                if face.is_zero() || face == end {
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

/// A random guillotine tiling (`dims` 2 or 3) by `splits` cuts on a grid of
/// `lines` intervals per axis, each of a random length in `[1/2, 5/2]` on
/// the dyadic grid of `2^-bits` (`bits ≥ 1`), as a problem with scale 1:
/// the same problem for the same arguments. Setting every arc to its number
/// of grid intervals is a feasible point with lengths at most `lines`.
pub fn tiling(dims: usize, splits: usize, lines: usize, bits: u32, seed: u64) -> Problem {
    assert!(dims == 2 || dims == 3, "a tiling is 2D or 3D");
    assert!(bits >= 1, "the interval lengths need a half");
    let mut stream = Stream(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let steps = 1u64 << bits;
    let axis = |k: usize, stream: &mut Stream| -> Vec<Rational> {
        let count = if k < dims { lines } else { 0 };
        let mut at = Rational::ZERO;
        let mut coordinates = vec![at.clone()];
        for _ in 0..count {
            let length = steps / 2 + stream.below(2 * steps + 1);
            at = &at + &Rational::new(length as i64, steps as i64).expect("a power of two");
            coordinates.push(at.clone());
        }
        coordinates
    };
    let grid = [
        axis(0, &mut stream),
        axis(1, &mut stream),
        axis(2, &mut stream),
    ];
    let tiles = tiles(dims, splits, &grid, &mut stream);
    if dims == 2 {
        problem(&tiles)
    } else {
        let ends = [0, 1, 2].map(|k| grid[k].last().expect("a grid line").clone());
        problem(&walls_3d(&tiles, &ends))
    }
}

//! Built-in models with known complexes, for tests and the demo.

use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

use super::Layout;
use crate::shapes::hex::CORNER_PARAMS;

/// A cube: one coarse hex. Its complex is a single block.
pub fn cube() -> Layout {
    polycube("cube", &[[0, 0, 0]])
}

/// A union of unit voxels at integer positions `cells`, glued where they
/// share faces. Concave edges are singular boundary edges.
pub fn polycube(name: &str, cells: &[[i32; 3]]) -> Layout {
    let mut l = Layout::new(name);
    let mut ids: HashMap<[i32; 3], u32> = HashMap::new();
    for c in cells {
        let corners = CORNER_PARAMS.map(|d| {
            let p = [c[0] + d[0] as i32, c[1] + d[1] as i32, c[2] + d[2] as i32];
            *ids.entry(p).or_insert_with(|| l.vertex(p.map(f64::from)))
        });
        l.hex(corners);
    }
    l
}

/// Three voxels in an L: one concave singular edge. BC = raw = MC⁺ = 3,
/// MC = BC⁻ = 2.
pub fn l_shape() -> Layout {
    polycube("l-shape", &[[0, 0, 0], [1, 0, 0], [0, 1, 0]])
}

/// Six voxels in a staircase of three steps: two concave singular edges
/// whose fronts cross, leaving a T-junction in the motorcycle complex.
/// BC = 6, raw = MC⁺ = 5, MC = 3.
pub fn staircase() -> Layout {
    polycube(
        "staircase",
        &[
            [0, 0, 0],
            [1, 0, 0],
            [2, 0, 0],
            [0, 1, 0],
            [1, 1, 0],
            [0, 2, 0],
        ],
    )
}

/// `k` wedges of hex grid around a vertical edge, `layers` coarse hexes high:
/// an interior singular edge of valence `k` (k ≥ 3). Its base complex and raw
/// motorcycle complex have `k` blocks; the MC⁺ keeps all of them; the MC has
/// ⌈k/2⌉ for k = 3 and 5.
pub fn wedges(k: usize, layers: usize) -> Layout {
    assert!(k >= 3, "a star needs at least three wedges");
    let mut l = Layout::new(&format!("wedges-{k}"));
    let ray = |i: usize| {
        let a = TAU * i as f64 / k as f64;
        [a.cos(), a.sin()]
    };
    let mut center = Vec::new();
    let mut rays = Vec::new();
    let mut corners = Vec::new();
    for z in 0..=layers {
        let h = z as f64;
        center.push(l.vertex([0.0, 0.0, h]));
        rays.push(
            (0..k)
                .map(|i| l.vertex([ray(i)[0], ray(i)[1], h]))
                .collect::<Vec<_>>(),
        );
        corners.push(
            (0..k)
                .map(|i| {
                    let (a, b) = (ray(i), ray((i + 1) % k));
                    l.vertex([a[0] + b[0], a[1] + b[1], h])
                })
                .collect::<Vec<_>>(),
        );
    }
    for z in 0..layers {
        for i in 0..k {
            let j = (i + 1) % k;
            l.hex([
                center[z],
                rays[z][i],
                corners[z][i],
                rays[z][j],
                center[z + 1],
                rays[z + 1][i],
                corners[z + 1][i],
                rays[z + 1][j],
            ]);
        }
    }
    l
}

/// A solid torus of `segments` coarse hexes around a ring, with a square
/// cross-section turned by `quarter_twists` quarter turns once around. No
/// edge is singular in its interior; its one block is toroidal and must be
/// cut (paper Sec. 5.3).
pub fn torus(segments: usize, quarter_twists: usize) -> Layout {
    assert!(segments >= 3, "a ring needs at least three segments");
    let mut l = Layout::new(&format!("torus-{segments}-{quarter_twists}"));
    let radius = (segments as f64 * 0.3).max(2.0);
    let ring: Vec<[u32; 4]> = (0..segments)
        .map(|s| {
            let theta = TAU * s as f64 / segments as f64;
            let phi = quarter_twists as f64 * FRAC_PI_2 * s as f64 / segments as f64;
            std::array::from_fn(|q| {
                let a = phi + FRAC_PI_4 + q as f64 * FRAC_PI_2;
                let (r, z) = (radius + 0.7 * a.cos(), 0.7 * a.sin());
                l.vertex([r * theta.cos(), r * theta.sin(), z])
            })
        })
        .collect();
    for s in 0..segments {
        let here = ring[s];
        let next: [u32; 4] = if s + 1 < segments {
            ring[s + 1]
        } else {
            std::array::from_fn(|q| ring[0][(q + quarter_twists) % 4])
        };
        l.hex([
            here[0], here[3], here[2], here[1], next[0], next[3], next[2], next[1],
        ]);
    }
    l
}

/// The demo model: a bracket of voxels with steps, an overhang and a
/// tunnel, so that its fires meet in T-junctions and one block winds around
/// the tunnel.
pub fn bracket() -> Layout {
    let mut cells = Vec::new();
    for x in 0..5 {
        for y in 0..4 {
            // A tunnel through the base along x at y = 1..3, z = 0 is left open.
            if !(y == 1 || y == 2) || x == 0 || x == 4 {
                cells.push([x, y, 0]);
            }
            cells.push([x, y, 1]);
        }
    }
    for y in 0..4 {
        for x in 0..2 {
            cells.push([x, y, 2]);
        }
    }
    cells.push([0, 0, 3]);
    cells.push([0, 1, 3]);
    polycube("bracket", &cells)
}

/// The built-in models by name, as `model` takes them.
pub const MODELS: &[&str] = &["bracket", "wedges", "torus", "staircase", "l-shape", "cube"];

/// A built-in model by name (one of [`MODELS`]): `bracket` (T-arcs and a
/// block winding around a tunnel), `wedges` (five wedges two coarse hexes
/// high: an interior singular edge of valence 5), `torus` (twelve segments
/// with a quarter twist: a torus to cut), `staircase`, `l-shape`, `cube`.
///
/// ```
/// let wedges = brushfire::generate::model("wedges").unwrap();
/// assert_eq!(wedges.hexes.len(), 10);
/// assert!(brushfire::generate::model("teapot").is_none());
/// ```
pub fn model(name: &str) -> Option<Layout> {
    Some(match name {
        "bracket" => bracket(),
        "wedges" => wedges(5, 2),
        "torus" => torus(12, 1),
        "staircase" => staircase(),
        "l-shape" => l_shape(),
        "cube" => cube(),
        _ => return None,
    })
}

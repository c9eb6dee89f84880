//! The scaled Jacobian of a hex as HexaLab (after Verdict) defines it: the
//! smallest of nine determinants of three normalized vectors, one at each
//! corner (its three edges, in the hex's orientation) and one at the centre
//! (the three principal axes). 1 for a cube, ≤ 0 for an inverted or
//! degenerate hex.

use serde::Serialize;

use super::mesh::BlockMesh;
use crate::shapes::hex::CORNER_PARAMS;

/// The corner reached from corner `k` along axis `a`.
const fn neighbour(k: usize, a: usize) -> usize {
    let mut target = CORNER_PARAMS[k];
    target[a] = 1 - target[a];
    let mut j = 0;
    while j < 8 {
        let p = CORNER_PARAMS[j];
        if p[0] == target[0] && p[1] == target[1] && p[2] == target[2] {
            return j;
        }
        j += 1;
    }
    panic!("a unit cube has every corner")
}

/// Per corner: its neighbours along u, v, w, and the sign that makes the
/// determinant of the three edge vectors positive on a cube.
const CORNER_FRAMES: [([usize; 3], f64); 8] = corner_frames();

const fn corner_frames() -> [([usize; 3], f64); 8] {
    let mut out = [([0; 3], 1.0); 8];
    let mut k = 0;
    while k < 8 {
        let p = CORNER_PARAMS[k];
        // Each axis along which the neighbour lies below flips the sign.
        let flips = p[0] + p[1] + p[2];
        out[k] = (
            [neighbour(k, 0), neighbour(k, 1), neighbour(k, 2)],
            if flips % 2 == 0 { 1.0 } else { -1.0 },
        );
        k += 1;
    }
    out
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The determinant of three vectors, each normalized; 0 when one is zero.
fn normalized_det(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let scale = len(a) * len(b) * len(c);
    if scale == 0.0 || !scale.is_finite() {
        return 0.0;
    }
    let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0]);
    det / scale
}

/// The scaled Jacobian of a hex with corners `p` in VTK order.
pub fn scaled_jacobian(p: &[[f64; 3]; 8]) -> f64 {
    let mut min = f64::INFINITY;
    for (k, &([u, v, w], sign)) in CORNER_FRAMES.iter().enumerate() {
        let j = sign * normalized_det(sub(p[u], p[k]), sub(p[v], p[k]), sub(p[w], p[k]));
        min = min.min(j);
    }
    // The principal axes: the sums of the four edges along u, v and w.
    let axis = |a: usize| {
        let mut s = [0.0; 3];
        for k in (0..8).filter(|&k| CORNER_PARAMS[k][a] == 0) {
            let d = sub(p[CORNER_FRAMES[k].0[a]], p[k]);
            for i in 0..3 {
                s[i] += d[i];
            }
        }
        s
    };
    min.min(normalized_det(axis(0), axis(1), axis(2)))
}

/// The scaled Jacobian of every hex.
pub fn scaled_jacobians(mesh: &BlockMesh) -> Vec<f64> {
    (0..mesh.hex_count())
        .map(|h| scaled_jacobian(&mesh.corners(h)))
        .collect()
}

/// Scaled Jacobian statistics over a mesh (HexaLab's conventions).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct QualityStats {
    /// The number of hexes.
    pub hexes: usize,
    /// The smallest scaled Jacobian (1 for an empty mesh).
    pub min: f64,
    /// The mean scaled Jacobian (1 for an empty mesh).
    pub mean: f64,
    /// Hexes with a scaled Jacobian ≤ 0: inverted or degenerate.
    pub non_positive: usize,
    /// Hexes with a scaled Jacobian < 0.1.
    pub below_0_1: usize,
}

impl QualityStats {
    /// The statistics of `mesh`.
    pub fn of(mesh: &BlockMesh) -> QualityStats {
        QualityStats::from_values(&scaled_jacobians(mesh))
    }

    /// The statistics of some scaled Jacobians.
    pub fn from_values(values: &[f64]) -> QualityStats {
        if values.is_empty() {
            return QualityStats {
                hexes: 0,
                min: 1.0,
                mean: 1.0,
                non_positive: 0,
                below_0_1: 0,
            };
        }
        QualityStats {
            hexes: values.len(),
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            mean: values.iter().sum::<f64>() / values.len() as f64,
            non_positive: values.iter().filter(|&&j| j <= 0.0).count(),
            below_0_1: values.iter().filter(|&&j| j < 0.1).count(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> [[f64; 3]; 8] {
        CORNER_PARAMS.map(|c| c.map(|x| x as f64))
    }

    #[test]
    fn a_cube_scores_one_whatever_its_size_and_place() {
        assert!((scaled_jacobian(&cube()) - 1.0).abs() < 1e-15);
        let moved = cube().map(|p| [3.0 * p[0] + 1.0, 0.5 * p[1] - 2.0, 7.0 * p[2]]);
        assert!((scaled_jacobian(&moved) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn a_sheared_hex_scores_the_sine_of_its_angle() {
        // Shearing x by z at 45°: the corner frames have one edge at 45°.
        let p = cube().map(|p| [p[0] + p[2], p[1], p[2]]);
        let want = std::f64::consts::FRAC_1_SQRT_2;
        assert!((scaled_jacobian(&p) - want).abs() < 1e-12);
    }

    #[test]
    fn inverted_and_collapsed_hexes_score_at_most_zero() {
        let c = cube();
        let mirrored = [c[4], c[5], c[6], c[7], c[0], c[1], c[2], c[3]];
        assert!((scaled_jacobian(&mirrored) + 1.0).abs() < 1e-15);
        let mut collapsed = c;
        collapsed[6] = collapsed[2];
        assert!(scaled_jacobian(&collapsed) <= 0.0);
        // One corner pushed through the opposite face.
        let mut dented = c;
        dented[6] = [0.2, 0.2, 0.2];
        assert!(scaled_jacobian(&dented) < 0.0);
    }

    #[test]
    fn statistics_count_bad_hexes() {
        let s = QualityStats::from_values(&[1.0, 0.05, 0.0, -0.5]);
        assert_eq!((s.hexes, s.non_positive, s.below_0_1), (4, 2, 3));
        assert_eq!(s.min, -0.5);
        assert!((s.mean - 0.1375).abs() < 1e-15);
    }
}

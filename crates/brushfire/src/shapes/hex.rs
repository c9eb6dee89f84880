//! The local topology of a hexahedron in VTK corner order, and its unit-cube
//! chart.
//!
//! Corners 0–3 are the bottom (w = 0) counter-clockwise seen from above,
//! 4–7 the top, 4 above 0. Corner `i` sits at [`CORNER_PARAMS`]`[i]` in the
//! hex's own chart, so a hex with positive spatial orientation has positive
//! parametric orientation too.

use crate::frame::Dir;
use crate::topology::Shape;

/// Corner parameters in the hex's unit-cube chart.
pub const CORNER_PARAMS: [[i64; 3]; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 0, 1],
    [1, 1, 1],
    [0, 1, 1],
];

/// The six faces as corner cycles, counter-clockwise seen from outside.
pub const HEX_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7],
];

/// The outward normal of each face in the hex's chart.
pub const FACE_DIRS: [Dir; 6] = [
    Dir::NegW,
    Dir::PosW,
    Dir::NegV,
    Dir::PosU,
    Dir::PosV,
    Dir::NegU,
];

/// The twelve edges as corner pairs.
pub const HEX_EDGES: [[usize; 2]; 12] = [
    [0, 1],
    [1, 2],
    [2, 3],
    [3, 0],
    [4, 5],
    [5, 6],
    [6, 7],
    [7, 4],
    [0, 4],
    [1, 5],
    [2, 6],
    [3, 7],
];

const fn local_edge(a: usize, b: usize) -> usize {
    let mut i = 0;
    while i < 12 {
        let e = HEX_EDGES[i];
        if (e[0] == a && e[1] == b) || (e[0] == b && e[1] == a) {
            return i;
        }
        i += 1;
    }
    panic!("not a hex edge")
}

const fn build_face_edges() -> [[usize; 4]; 6] {
    let mut out = [[0; 4]; 6];
    let mut f = 0;
    while f < 6 {
        let mut i = 0;
        while i < 4 {
            out[f][i] = local_edge(HEX_FACES[f][i], HEX_FACES[f][(i + 1) % 4]);
            i += 1;
        }
        f += 1;
    }
    out
}

/// The local edges of each face: entry `i` joins cycle corners `i` and `i + 1`.
pub const FACE_EDGES: [[usize; 4]; 6] = build_face_edges();

/// The face whose outward cycle runs `a → b`.
const fn face_with_step(a: usize, b: usize) -> usize {
    let mut f = 0;
    while f < 6 {
        let mut i = 0;
        while i < 4 {
            if HEX_FACES[f][i] == a && HEX_FACES[f][(i + 1) % 4] == b {
                return f;
            }
            i += 1;
        }
        f += 1;
    }
    panic!("no face has this step")
}

const fn build_edge_faces() -> [[usize; 2]; 12] {
    let mut out = [[0; 2]; 12];
    let mut e = 0;
    while e < 12 {
        let [a, b] = HEX_EDGES[e];
        out[e] = [face_with_step(b, a), face_with_step(a, b)];
        e += 1;
    }
    out
}

/// For local edge `e` directed from `HEX_EDGES[e][0]` to `[1]`: the faces
/// `[entry, exit]` met when turning counter-clockwise about that direction.
/// The hex lies between them; the exit face of one hex is the entry face of
/// the next around the edge.
pub const EDGE_FACES: [[usize; 2]; 12] = build_edge_faces();

/// The hexahedron's local topology, for the shared connectivity builder.
pub(crate) static SHAPE: Shape = Shape {
    corners: 8,
    facets: &[
        &HEX_FACES[0],
        &HEX_FACES[1],
        &HEX_FACES[2],
        &HEX_FACES[3],
        &HEX_FACES[4],
        &HEX_FACES[5],
    ],
    edges: &HEX_EDGES,
    facet_edges: &[
        &FACE_EDGES[0],
        &FACE_EDGES[1],
        &FACE_EDGES[2],
        &FACE_EDGES[3],
        &FACE_EDGES[4],
        &FACE_EDGES[5],
    ],
    edge_facets: &EDGE_FACES,
    facet_opposite_corner: false,
};

#[cfg(test)]
mod tests {
    use super::*;

    fn sub(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }

    fn cross(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }

    #[test]
    fn faces_point_outward() {
        for (f, cyc) in HEX_FACES.iter().enumerate() {
            let p = cyc.map(|i| CORNER_PARAMS[i]);
            let n = cross(sub(p[1], p[0]), sub(p[2], p[1]));
            assert_eq!(n, FACE_DIRS[f].vector(), "face {f}");
        }
    }

    #[test]
    fn entry_faces_precede_exit_faces_counter_clockwise() {
        for e in 0..12 {
            let [a, b] = HEX_EDGES[e];
            let d = sub(CORNER_PARAMS[b], CORNER_PARAMS[a]);
            let [entry, exit] = EDGE_FACES[e];
            // The entry face's outward normal, turned by +90° about d, is
            // the exit face's inward normal: d × n_entry = −n_exit.
            let n_in = FACE_DIRS[entry].vector();
            let n_out = FACE_DIRS[exit].vector().map(|x| -x);
            assert_eq!(cross(d, n_in), n_out, "edge {e}");
        }
    }
}

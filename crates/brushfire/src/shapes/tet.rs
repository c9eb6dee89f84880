//! The local topology of a tetrahedron: facet `i` is opposite corner `i`.

use crate::topology::Shape;

/// Each local facet's corners (facet `i` lacks corner `i`).
pub const TET_FACETS: [[usize; 3]; 4] = [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]];

/// The six edges as corner pairs.
pub const TET_EDGES: [[usize; 2]; 6] = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];

const fn local_edge(a: usize, b: usize) -> usize {
    let mut i = 0;
    while i < 6 {
        let e = TET_EDGES[i];
        if (e[0] == a && e[1] == b) || (e[0] == b && e[1] == a) {
            return i;
        }
        i += 1;
    }
    panic!("not a tet edge")
}

const fn build_facet_edges() -> [[usize; 3]; 4] {
    let mut out = [[0; 3]; 4];
    let mut f = 0;
    while f < 4 {
        let c = TET_FACETS[f];
        out[f] = [
            local_edge(c[0], c[1]),
            local_edge(c[1], c[2]),
            local_edge(c[0], c[2]),
        ];
        f += 1;
    }
    out
}

/// Each local facet's local edges.
pub const TET_FACET_EDGES: [[usize; 3]; 4] = build_facet_edges();

/// The parity of the permutation (a, b, c, d) of (0, 1, 2, 3).
const fn parity(p: [usize; 4]) -> bool {
    let mut inversions = 0;
    let mut i = 0;
    while i < 4 {
        let mut j = i + 1;
        while j < 4 {
            if p[i] > p[j] {
                inversions += 1;
            }
            j += 1;
        }
        i += 1;
    }
    inversions % 2 == 0
}

const fn build_edge_facets() -> [[usize; 2]; 6] {
    let mut out = [[0; 2]; 6];
    let mut e = 0;
    while e < 6 {
        let [a, b] = TET_EDGES[e];
        // The two other corners, c < d.
        let mut others = [0; 2];
        let mut k = 0;
        let mut v = 0;
        while v < 4 {
            if v != a && v != b {
                others[k] = v;
                k += 1;
            }
            v += 1;
        }
        let [c, d] = others;
        // Turning about a→b from c's direction towards d's is counter-clockwise
        // when (a, b, c, d) is an even permutation of a positive tet; the
        // entry facet then holds c (it lacks d).
        out[e] = if parity([a, b, c, d]) { [d, c] } else { [c, d] };
        e += 1;
    }
    out
}

/// For local edge `e` directed from `TET_EDGES[e][0]` to `[1]` in a
/// positively oriented tet: the facets `[entry, exit]` turning
/// counter-clockwise about it.
pub const TET_EDGE_FACETS: [[usize; 2]; 6] = build_edge_facets();

/// The tetrahedron's local topology, for the shared connectivity builder.
pub(crate) static SHAPE: Shape = Shape {
    corners: 4,
    facets: &[
        &TET_FACETS[0],
        &TET_FACETS[1],
        &TET_FACETS[2],
        &TET_FACETS[3],
    ],
    edges: &TET_EDGES,
    facet_edges: &[
        &TET_FACET_EDGES[0],
        &TET_FACET_EDGES[1],
        &TET_FACET_EDGES[2],
        &TET_FACET_EDGES[3],
    ],
    edge_facets: &TET_EDGE_FACETS,
    facet_opposite_corner: true,
};

#[cfg(test)]
mod tests {
    use super::*;

    const P: [[i64; 3]; 4] = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]];

    fn sub(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }

    fn det(a: [i64; 3], b: [i64; 3], c: [i64; 3]) -> i64 {
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0])
    }

    #[test]
    fn entry_and_exit_facets_turn_counter_clockwise() {
        for (e, [a, b]) in TET_EDGES.iter().enumerate() {
            let [entry, exit] = TET_EDGE_FACETS[e];
            // The entry facet's third corner is the exit facet's missing one.
            let third = |f: usize| *TET_FACETS[f].iter().find(|&&k| k != *a && k != *b).unwrap();
            assert_eq!(third(entry), exit);
            assert_eq!(third(exit), entry);
            let t = sub(P[*b], P[*a]);
            let (c, d) = (sub(P[third(entry)], P[*a]), sub(P[third(exit)], P[*a]));
            assert!(
                det(t, c, d) > 0,
                "edge {e}: from the entry corner to the exit corner is counter-clockwise"
            );
        }
    }

    #[test]
    fn facet_edges_lie_in_their_facets() {
        for f in 0..4 {
            for &e in &TET_FACET_EDGES[f] {
                assert!(TET_EDGES[e].iter().all(|c| TET_FACETS[f].contains(c)));
            }
        }
    }
}

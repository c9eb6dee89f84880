//! The quads and edges of a block mesh: sorted vertex tuples numbered by
//! bucketing at their lowest vertex (linear time).

use super::failure::CheckFailure;
use super::mesh::BlockMesh;
use crate::shapes::hex::{FACE_EDGES, HEX_EDGES, HEX_FACES};

/// No hex, quad or edge.
pub(crate) const NONE: u32 = u32::MAX;

/// Quads and edges with their incidences.
pub(crate) struct Connectivity {
    /// Per quad, its corner cycle as its first hex sees it (outward).
    pub quads: Vec<[u32; 4]>,
    /// Per quad, its first two half-quads (`6 · hex + local face`); the
    /// second is [`NONE`] on the boundary.
    pub quad_halves: Vec<[u32; 2]>,
    /// Per quad, how many hex faces lie on it (saturating).
    pub quad_uses: Vec<u8>,
    /// Per hex, its six quads in local face order.
    pub hex_quads: Vec<[u32; 6]>,
    /// Per edge, its two vertices, lower first.
    pub edges: Vec<[u32; 2]>,
    /// Per edge, the number of hexes around it (its valence).
    pub edge_valence: Vec<u32>,
    /// Per edge, the number of boundary quads on it.
    pub edge_boundary_quads: Vec<u32>,
    /// Per hex, its twelve edges in local edge order.
    pub hex_edges: Vec<[u32; 12]>,
}

impl Connectivity {
    /// The quads and edges of `mesh`, after checking that its fields agree
    /// in length and that every hex has eight distinct vertices in range.
    pub fn build(mesh: &BlockMesh) -> Result<Connectivity, CheckFailure> {
        check_shape(mesh)?;
        let n = mesh.hexes.len();
        let vertices = mesh.positions.len();
        let mut hex_quads = vec![[0u32; 6]; n];
        let quad_count =
            number_by_lowest_vertex(6 * n, vertices, hex_quads.as_flattened_mut(), |i| {
                let mut key = HEX_FACES[i % 6].map(|k| mesh.hexes[i / 6][k]);
                key.sort_unstable();
                key
            });
        let mut c = Connectivity {
            quads: vec![[0; 4]; quad_count],
            quad_halves: vec![[NONE; 2]; quad_count],
            quad_uses: vec![0; quad_count],
            hex_quads,
            edges: Vec::new(),
            edge_valence: Vec::new(),
            edge_boundary_quads: Vec::new(),
            hex_edges: vec![[0u32; 12]; n],
        };
        for (h, hex) in mesh.hexes.iter().enumerate() {
            for (f, face) in HEX_FACES.iter().enumerate() {
                let q = c.hex_quads[h][f] as usize;
                let uses = c.quad_uses[q];
                if uses < 2 {
                    c.quad_halves[q][usize::from(uses)] = (6 * h + f) as u32;
                }
                if uses == 0 {
                    c.quads[q] = face.map(|k| hex[k]);
                }
                c.quad_uses[q] = uses.saturating_add(1);
            }
        }
        let edge_count =
            number_by_lowest_vertex(12 * n, vertices, c.hex_edges.as_flattened_mut(), |i| {
                let [a, b] = HEX_EDGES[i % 12];
                let hex = &mesh.hexes[i / 12];
                sorted_pair(hex[a], hex[b])
            });
        c.edges = vec![[0; 2]; edge_count];
        c.edge_valence = vec![0; edge_count];
        for (hex, ids) in mesh.hexes.iter().zip(&c.hex_edges) {
            for (le, &e) in ids.iter().enumerate() {
                let [a, b] = HEX_EDGES[le];
                c.edges[e as usize] = sorted_pair(hex[a], hex[b]);
                c.edge_valence[e as usize] += 1;
            }
        }
        c.edge_boundary_quads = vec![0; edge_count];
        for q in 0..quad_count {
            if c.is_boundary_quad(q) {
                let (h, f) = c.first_side(q);
                for le in FACE_EDGES[f] {
                    c.edge_boundary_quads[c.hex_edges[h][le] as usize] += 1;
                }
            }
        }
        Ok(c)
    }

    /// The edge from corner `i` to corner `i + 1` of quad `q`'s cycle.
    pub fn quad_edge(&self, q: usize, i: usize) -> u32 {
        let (h, f) = self.first_side(q);
        self.hex_edges[h][FACE_EDGES[f][i]]
    }

    /// True for a quad in exactly one hex.
    pub fn is_boundary_quad(&self, q: usize) -> bool {
        self.quad_uses[q] == 1
    }

    /// The hex and local face of a quad's first side.
    pub fn first_side(&self, q: usize) -> (usize, usize) {
        split_half(self.quad_halves[q][0])
    }

    /// The hex and local face on the other side of hex `h`'s face `f`, if any.
    pub fn across(&self, h: usize, f: usize) -> Option<(usize, usize)> {
        let q = self.hex_quads[h][f] as usize;
        let [a, b] = self.quad_halves[q];
        let other = if a == (6 * h + f) as u32 { b } else { a };
        (other != NONE).then(|| split_half(other))
    }

    /// True for an edge on the boundary.
    pub fn is_boundary_edge(&self, e: usize) -> bool {
        self.edge_boundary_quads[e] > 0
    }

    /// True for an irregular edge: valence other than 4 inside, 2 on the boundary.
    pub fn is_irregular(&self, e: usize) -> bool {
        let regular = if self.is_boundary_edge(e) { 2 } else { 4 };
        self.edge_valence[e] != regular
    }

    /// Per vertex, true when it lies on a boundary quad.
    pub fn boundary_vertices(&self, vertex_count: usize) -> Vec<bool> {
        let mut on = vec![false; vertex_count];
        for (q, cycle) in self.quads.iter().enumerate() {
            if self.is_boundary_quad(q) {
                for &v in cycle {
                    on[v as usize] = true;
                }
            }
        }
        on
    }
}

/// Number `count` items by their keys (sorted vertex tuples), equal keys
/// alike, writing each item's number to `ids`; returns how many distinct
/// keys there are. Items are bucketed by their key's lowest vertex and
/// compared within the bucket, which holds only the items around one
/// vertex: linear time, no hashing, numbers in order of lowest vertex and
/// then of first item.
fn number_by_lowest_vertex<const K: usize>(
    count: usize,
    vertices: usize,
    ids: &mut [u32],
    key: impl Fn(usize) -> [u32; K],
) -> usize {
    let mut offsets = vec![0u32; vertices + 1];
    for i in 0..count {
        offsets[key(i)[0] as usize + 1] += 1;
    }
    for v in 0..vertices {
        offsets[v + 1] += offsets[v];
    }
    let mut fill = offsets.clone();
    let mut bucket = vec![0u32; count];
    for i in 0..count {
        let v = key(i)[0] as usize;
        bucket[fill[v] as usize] = i as u32;
        fill[v] += 1;
    }
    drop(fill);
    let mut next = 0u32;
    let mut seen: Vec<([u32; K], u32)> = Vec::new();
    for v in 0..vertices {
        seen.clear();
        for &i in &bucket[offsets[v] as usize..offsets[v + 1] as usize] {
            let k = key(i as usize);
            ids[i as usize] = match seen.iter().find(|(s, _)| *s == k) {
                Some(&(_, id)) => id,
                None => {
                    seen.push((k, next));
                    next += 1;
                    next - 1
                }
            };
        }
    }
    next as usize
}

/// A half-quad's hex and local face.
pub(crate) fn split_half(half: u32) -> (usize, usize) {
    (half as usize / 6, half as usize % 6)
}

/// Two vertices, lower first.
pub(crate) fn sorted_pair(a: u32, b: u32) -> [u32; 2] {
    if a < b {
        [a, b]
    } else {
        [b, a]
    }
}

/// Per vertex, the hex corners at it (`8 · hex + corner`), in hex order.
pub(crate) fn vertex_corners(mesh: &BlockMesh) -> (Vec<u32>, Vec<u32>) {
    let mut offsets = vec![0u32; mesh.positions.len() + 1];
    for hex in &mesh.hexes {
        for &v in hex {
            offsets[v as usize + 1] += 1;
        }
    }
    for i in 0..mesh.positions.len() {
        offsets[i + 1] += offsets[i];
    }
    let mut fill = offsets.clone();
    let mut corners = vec![0u32; 8 * mesh.hexes.len()];
    for (h, hex) in mesh.hexes.iter().enumerate() {
        for (k, &v) in hex.iter().enumerate() {
            corners[fill[v as usize] as usize] = (8 * h + k) as u32;
            fill[v as usize] += 1;
        }
    }
    (offsets, corners)
}

/// Field lengths, vertex ranges and distinct corners (check C1's first part).
fn check_shape(mesh: &BlockMesh) -> Result<(), CheckFailure> {
    let hexes = mesh.hexes.len();
    let vertices = mesh.positions.len();
    for (field, found, expected) in [
        ("hex_block", mesh.hex_block.len(), hexes),
        ("hex_grid", mesh.hex_grid.len(), hexes),
        ("vertex_singular", mesh.vertex_singular.len(), vertices),
    ] {
        if found != expected {
            return Err(CheckFailure::FieldLength {
                field,
                found,
                expected,
            });
        }
    }
    if hexes > (u32::MAX / 12) as usize || vertices >= u32::MAX as usize {
        return Err(CheckFailure::TooLarge { hexes, vertices });
    }
    for (h, hex) in mesh.hexes.iter().enumerate() {
        if let Some(&v) = hex.iter().find(|&&v| v as usize >= vertices) {
            return Err(CheckFailure::VertexOutOfRange {
                hex: h as u32,
                vertex: v,
                vertices,
            });
        }
        let mut s = *hex;
        s.sort_unstable();
        if let Some(w) = s.windows(2).find(|w| w[0] == w[1]) {
            return Err(CheckFailure::RepeatedCorner {
                hex: h as u32,
                vertex: w[0],
            });
        }
    }
    Ok(())
}

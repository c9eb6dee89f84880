//! The hexahedral mesh with full connectivity: facets, edges, and per edge
//! its fan of facets and hexes in cyclic order.

use std::path::{Path, PathBuf};

use super::orient::{group_faces, orient};
use super::raw::RawHexMesh;
use super::tables::{CORNER_PARAMS, EDGE_FACES, FACE_DIRS, FACE_EDGES, HEX_EDGES, HEX_FACES};
use crate::csr::{group_by_key, Csr};
use crate::error::{InputError, InputErrorKind, Location};
use crate::frame::{Dir, Rotation};
use crate::ids::{CellId, EdgeId, FacetId, HalfFacetId, VertexId};

/// Marks a missing second cell of a boundary facet.
pub(crate) const NO_CELL: u32 = u32::MAX;

/// An all-hexahedral mesh, consistently and positively oriented, with its
/// facets, edges and edge fans. Every hex is a unit cube in its own chart
/// ([`CORNER_PARAMS`]); the chart transition across each interior facet is
/// stored.
#[derive(Debug)]
pub struct HexMesh {
    pub(crate) path: PathBuf,
    pub(crate) positions: Vec<[f64; 3]>,
    /// For each vertex, its 0-based index in the file.
    pub(crate) file_vertex: Vec<u32>,
    pub(crate) hexes: Vec<[VertexId; 8]>,
    pub(crate) hex_facets: Vec<[FacetId; 6]>,
    pub(crate) hex_edges: Vec<[EdgeId; 12]>,
    /// Per facet its two half-facets; the second is `NO_CELL` on the boundary.
    pub(crate) facet_halves: Vec<[u32; 2]>,
    /// Per facet its corner cycle as seen (outward) from its first cell.
    pub(crate) facet_vertices: Vec<[VertexId; 4]>,
    pub(crate) facet_edges: Vec<[EdgeId; 4]>,
    /// Per interior facet: rotation and integer shift from the first cell's
    /// chart to the second's, and back (identity on boundary facets).
    pub(crate) facet_transition: Vec<[HexTransition; 2]>,
    pub(crate) edge_vertices: Vec<[VertexId; 2]>,
    /// Per edge, the start of its cells in `fan_cells` (CSR).
    pub(crate) fan_offsets: Vec<u32>,
    /// Per edge, the start of its facets in `fan_facets` (CSR).
    pub(crate) fan_facet_offsets: Vec<u32>,
    pub(crate) fan_facets: Vec<FacetId>,
    pub(crate) fan_cells: Vec<CellId>,
    pub(crate) edge_boundary: Vec<bool>,
    pub(crate) edge_singular: Vec<bool>,
    /// Things worth telling the user about the input (dropped vertices,
    /// reoriented or tangled hexes, relabelled cells).
    pub notes: Vec<String>,
}

impl HexMesh {
    /// Build the connectivity of a mesh as read. Refuses degenerate hexes,
    /// faces shared by more than two hexes, non-manifold edges and vertices,
    /// and non-orientable meshes.
    pub fn build(raw: RawHexMesh) -> Result<HexMesh, InputError> {
        let RawHexMesh { path, positions: file_positions, mut hexes, mut notes } = raw;
        if hexes.is_empty() {
            return Err(InputError::new(&path, Location::File, InputErrorKind::Empty));
        }
        if hexes.len() > (u32::MAX / 12) as usize {
            return Err(InputError::new(
                &path,
                Location::File,
                InputErrorKind::Unsupported(format!("{} hexahedra (too many)", hexes.len())),
            ));
        }
        check_distinct_corners(&hexes, &path)?;
        let (positions, file_vertex) = compact_vertices(&mut hexes, &file_positions, &mut notes);
        let orientation = orient(&mut hexes, &positions, &path)?;
        if orientation.flipped > 0 {
            notes.push(format!("{} hexahedra had their corner order reversed", orientation.flipped));
        }
        if orientation.tangled > 0 {
            notes.push(format!(
                "{} hexahedra are tangled in space (a non-positive corner Jacobian); \
                 the complex is combinatorial and does not depend on it",
                orientation.tangled
            ));
        }
        let mut mesh = HexMesh {
            path,
            positions,
            file_vertex,
            hexes: hexes.iter().map(|h| h.map(VertexId)).collect(),
            hex_facets: Vec::new(),
            hex_edges: Vec::new(),
            facet_halves: Vec::new(),
            facet_vertices: Vec::new(),
            facet_edges: Vec::new(),
            facet_transition: Vec::new(),
            edge_vertices: Vec::new(),
            fan_offsets: Vec::new(),
            fan_facet_offsets: Vec::new(),
            fan_facets: Vec::new(),
            fan_cells: Vec::new(),
            edge_boundary: Vec::new(),
            edge_singular: Vec::new(),
            notes,
        };
        mesh.build_facets(&hexes)?;
        mesh.build_edges();
        mesh.build_fans()?;
        mesh.check_vertex_manifold()?;
        mesh.build_transitions();
        Ok(mesh)
    }

    /// The file the mesh was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Number of hexahedra.
    pub fn hex_count(&self) -> usize {
        self.hexes.len()
    }

    /// Number of (referenced) vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of singular edges.
    pub fn singular_edge_count(&self) -> usize {
        self.edge_singular.iter().filter(|&&s| s).count()
    }

    /// The vertex's index in the input file.
    pub fn file_vertex(&self, v: VertexId) -> usize {
        self.file_vertex[v.index()] as usize
    }

    fn error(&self, location: Location, kind: InputErrorKind) -> InputError {
        InputError::new(&self.path, location, kind)
    }

    fn build_facets(&mut self, hexes: &[[u32; 8]]) -> Result<(), InputError> {
        let groups = group_faces(hexes, &self.path)?;
        let nf = groups.slots.rows();
        self.hex_facets = vec![[FacetId(0); 6]; hexes.len()];
        self.facet_halves = Vec::with_capacity(nf);
        self.facet_vertices = Vec::with_capacity(nf);
        for f in 0..nf {
            let slots = groups.slots.row(f);
            for &s in slots {
                self.hex_facets[s as usize / 6][s as usize % 6] = FacetId::new(f);
            }
            let first = slots[0] as usize;
            let cycle = HEX_FACES[first % 6].map(|i| VertexId(hexes[first / 6][i]));
            self.facet_vertices.push(cycle);
            self.facet_halves.push([slots[0], slots.get(1).copied().unwrap_or(NO_CELL)]);
        }
        Ok(())
    }

    fn build_edges(&mut self) {
        let n = self.hexes.len();
        let mut keyed: Vec<([u32; 2], u32)> = Vec::with_capacity(12 * n);
        for (h, hex) in self.hexes.iter().enumerate() {
            for (e, [a, b]) in HEX_EDGES.iter().enumerate() {
                let (x, y) = (hex[*a].0, hex[*b].0);
                keyed.push(([x.min(y), x.max(y)], (12 * h + e) as u32));
            }
        }
        let groups = group_by_key(keyed);
        self.hex_edges = vec![[EdgeId(0); 12]; n];
        self.edge_vertices = groups.keys.iter().map(|k| [VertexId(k[0]), VertexId(k[1])]).collect();
        for id in 0..groups.slots.rows() {
            for &k in groups.slots.row(id) {
                self.hex_edges[k as usize / 12][k as usize % 12] = EdgeId::new(id);
            }
        }
        self.facet_edges = self
            .facet_halves
            .iter()
            .map(|&[s, _]| {
                let (h, f) = (s as usize / 6, s as usize % 6);
                FACE_EDGES[f].map(|le| self.hex_edges[h][le])
            })
            .collect();
    }

    /// Order the facets and hexes around every edge, counter-clockwise about
    /// the edge's direction from its lower to its higher vertex.
    fn build_fans(&mut self) -> Result<(), InputError> {
        let ne = self.edge_vertices.len();
        // Hex slots per edge, in hex order.
        let slots = Csr::build(
            ne,
            self.hex_edges
                .iter()
                .enumerate()
                .flat_map(|(h, he)| he.iter().enumerate().map(move |(l, e)| (e.index(), (12 * h + l) as u32))),
        );
        self.fan_offsets = Vec::with_capacity(ne + 1);
        self.fan_offsets.push(0);
        self.fan_facet_offsets = Vec::with_capacity(ne + 1);
        self.fan_facet_offsets.push(0);
        self.edge_boundary = vec![false; ne];
        self.edge_singular = vec![false; ne];
        let mut items: Vec<(FacetId, CellId, FacetId)> = Vec::new();
        let mut order: Vec<usize> = Vec::new();
        for e in 0..ne {
            let [lo, _] = self.edge_vertices[e];
            items.clear();
            for &s in slots.row(e) {
                let (h, l) = (s as usize / 12, s as usize % 12);
                let forward = self.hexes[h][HEX_EDGES[l][0]] == lo;
                let [a, b] = EDGE_FACES[l];
                let (entry, exit) = if forward { (a, b) } else { (b, a) };
                items.push((self.hex_facets[h][entry], CellId::new(h), self.hex_facets[h][exit]));
            }
            let k = items.len();
            let next = |i: usize| items.iter().position(|it| it.0 == items[i].2);
            let starts: Vec<usize> =
                (0..k).filter(|&i| !items.iter().any(|it| it.2 == items[i].0)).collect();
            let start = match starts.len() {
                0 => 0,
                1 => starts[0],
                _ => return Err(self.non_manifold_edge(e)),
            };
            order.clear();
            let mut i = start;
            loop {
                order.push(i);
                match next(i) {
                    Some(j) if j == start => break,
                    Some(j) if order.len() < k => i = j,
                    Some(_) => return Err(self.non_manifold_edge(e)),
                    None => break,
                }
            }
            if order.len() != k {
                return Err(self.non_manifold_edge(e));
            }
            let boundary = !starts.is_empty();
            for &i in &order {
                self.fan_facets.push(items[i].0);
                self.fan_cells.push(items[i].1);
            }
            if boundary {
                self.fan_facets.push(items[order[k - 1]].2);
            }
            self.fan_offsets.push(self.fan_cells.len() as u32);
            self.fan_facet_offsets.push(self.fan_facets.len() as u32);
            self.edge_boundary[e] = boundary;
            self.edge_singular[e] = if boundary { k != 2 } else { k != 4 };
        }
        Ok(())
    }

    fn non_manifold_edge(&self, e: usize) -> InputError {
        let [a, b] = self.edge_vertices[e];
        self.error(
            Location::File,
            InputErrorKind::NonManifoldEdge { a: self.file_vertex(a), b: self.file_vertex(b) },
        )
    }

    /// Every vertex's hexes must be connected through faces at the vertex.
    fn check_vertex_manifold(&self) -> Result<(), InputError> {
        let nv = self.positions.len();
        let corners = Csr::build(
            nv,
            self.hexes
                .iter()
                .enumerate()
                .flat_map(|(h, hex)| hex.iter().enumerate().map(move |(c, v)| (v.index(), (8 * h + c) as u32))),
        );
        let mut stamp = vec![u32::MAX; self.hexes.len()];
        let mut stack = Vec::new();
        for v in 0..nv {
            let around = corners.row(v);
            let first = around[0] as usize / 8;
            stamp[first] = v as u32;
            stack.push(first);
            let mut reached = 1;
            while let Some(h) = stack.pop() {
                let c = self.hexes[h].iter().position(|x| x.index() == v).expect("corner");
                for (f, cyc) in HEX_FACES.iter().enumerate() {
                    if !cyc.contains(&c) {
                        continue;
                    }
                    if let Some(g) = self.neighbour(h, f) {
                        if stamp[g] != v as u32 {
                            stamp[g] = v as u32;
                            reached += 1;
                            stack.push(g);
                        }
                    }
                }
            }
            if reached != around.len() {
                return Err(self.error(
                    Location::Element { kind: "vertex", index: self.file_vertex[v] as usize },
                    InputErrorKind::NonManifoldVertex(self.file_vertex[v] as usize),
                ));
            }
        }
        Ok(())
    }

    /// The hex across local face `f` of hex `h`.
    fn neighbour(&self, h: usize, f: usize) -> Option<usize> {
        let [a, b] = self.facet_halves[self.hex_facets[h][f].index()];
        let me = (6 * h + f) as u32;
        let other = if a == me { b } else { a };
        (other != NO_CELL).then_some(other as usize / 6)
    }

    fn build_transitions(&mut self) {
        let table = transition_table();
        self.facet_transition = self
            .facet_halves
            .iter()
            .zip(&self.facet_vertices)
            .map(|(&[a, b], cycle)| {
                if b == NO_CELL {
                    return [(Rotation::IDENTITY, [0; 3]); 2];
                }
                let (hb, fb) = (b as usize / 6, b as usize % 6);
                let b_cycle = HEX_FACES[fb].map(|i| self.hexes[hb][i]);
                let j = b_cycle.iter().position(|v| *v == cycle[0]).expect("shared corner");
                let (rot, shift) = table[a as usize % 6][fb][j];
                let inv = rot.inverse();
                let back = inv.apply_int(shift.map(i64::from)).map(|x| -x as i8);
                [(rot, shift), (inv, back)]
            })
            .collect();
    }
}

fn check_distinct_corners(hexes: &[[u32; 8]], path: &Path) -> Result<(), InputError> {
    for (h, hex) in hexes.iter().enumerate() {
        let mut s = *hex;
        s.sort_unstable();
        if let Some(w) = s.windows(2).find(|w| w[0] == w[1]) {
            return Err(InputError::new(
                path,
                Location::Element { kind: "cell", index: h },
                InputErrorKind::DegenerateCell(format!("vertex {} appears twice", w[0])),
            ));
        }
    }
    Ok(())
}

/// Drop unreferenced vertices, renumbering the hexes.
fn compact_vertices(
    hexes: &mut [[u32; 8]],
    positions: &[[f64; 3]],
    notes: &mut Vec<String>,
) -> (Vec<[f64; 3]>, Vec<u32>) {
    let mut new_id = vec![u32::MAX; positions.len()];
    let mut kept = Vec::new();
    let mut file_vertex = Vec::new();
    for hex in hexes.iter_mut() {
        for v in hex.iter_mut() {
            let old = *v as usize;
            if new_id[old] == u32::MAX {
                new_id[old] = kept.len() as u32;
                kept.push(positions[old]);
                file_vertex.push(old as u32);
            }
            *v = new_id[old];
        }
    }
    let dropped = positions.len() - kept.len();
    if dropped > 0 {
        notes.push(format!("{dropped} unreferenced vertices dropped"));
    }
    (kept, file_vertex)
}

/// A transition between hex charts: rotation and integer shift.
type HexTransition = (Rotation, [i8; 3]);

/// Transition between the charts of two hexes sharing a face, for every pair
/// of local faces `(fa, fb)` and offset `j` such that corner 0 of `fa`'s cycle
/// is corner `j` of `fb`'s cycle (which runs the other way).
fn transition_table() -> [[[HexTransition; 4]; 6]; 6] {
    let dir_of = |v: [i64; 3]| -> Dir {
        let axis = v.iter().position(|&x| x != 0).expect("unit vector");
        Dir::new(crate::frame::Axis::from_index(axis), v[axis] > 0)
    };
    let sub = |a: [i64; 3], b: [i64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let mut out = [[[(Rotation::IDENTITY, [0i8; 3]); 4]; 6]; 6];
    for fa in 0..6 {
        for fb in 0..6 {
            for j in 0..4 {
                let pa = HEX_FACES[fa].map(|i| CORNER_PARAMS[i]);
                let pb = HEX_FACES[fb].map(|i| CORNER_PARAMS[i]);
                // Corner k of a's cycle is corner (j - k) of b's cycle.
                let b_of = |k: usize| pb[(j + 4 - k) % 4];
                let from = [
                    dir_of(sub(pa[1], pa[0])),
                    dir_of(sub(pa[3], pa[0])),
                    FACE_DIRS[fa],
                ];
                let to = [
                    dir_of(sub(b_of(1), b_of(0))),
                    dir_of(sub(b_of(3), b_of(0))),
                    FACE_DIRS[fb].opposite(),
                ];
                let r = Rotation::from_dir_map(from, to).expect("hex faces glue by a rotation");
                let moved = r.apply_int(pa[0]);
                let t = sub(b_of(0), moved);
                out[fa][fb][j] = (r, t.map(|x| x as i8));
            }
        }
    }
    out
}

/// Index of a half-facet's hex and local face.
pub(crate) fn split_half(h: HalfFacetId) -> (usize, usize) {
    (h.index() / 6, h.index() % 6)
}

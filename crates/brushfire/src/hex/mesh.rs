//! The hexahedral mesh with full connectivity: facets, edges, and per edge
//! its fan of facets and hexes in cyclic order.

use std::path::{Path, PathBuf};

use super::orient::orient;
use crate::error::{InputError, InputErrorKind, Location};
use crate::frame::{Dir, Rotation};
use crate::ids::{EdgeId, HalfFacetId, VertexId};
use crate::io::RawHexMesh;
use crate::shapes::hex::{CORNER_PARAMS, FACE_DIRS, HEX_FACES, SHAPE};
use crate::topology::{cells_at_vertices, pair_facets, Connectivity, NO_CELL};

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
    /// Corners, eight per hex.
    pub(crate) hexes: Vec<VertexId>,
    pub(crate) conn: Connectivity,
    /// Per half-facet (six per hex, in the hex's face order): which of the
    /// few transitions its local face can have ([`TransitionTable`]) leads
    /// from its hex's chart to the chart of the hex across (the identity on
    /// the boundary). A byte per half-facet, indexed by half-facet, so that
    /// a walk over a hex's faces reads one run of memory.
    pub(crate) half_transition: Vec<u8>,
    /// The transitions the codes in `half_transition` stand for.
    transitions: TransitionTable,
    pub(crate) edge_singular: Vec<bool>,
    /// The numbering-free order of the elements, computed when first asked for.
    pub(crate) canonical: std::sync::OnceLock<crate::cells::Canonical>,
    /// Things worth telling the user about the input (dropped vertices,
    /// reoriented or tangled hexes, relabelled cells).
    pub notes: Vec<String>,
}

impl HexMesh {
    /// Build the connectivity of a mesh as read. Refuses degenerate hexes,
    /// faces shared by more than two hexes, non-manifold edges and vertices,
    /// and non-orientable meshes.
    pub fn build(raw: RawHexMesh) -> Result<HexMesh, InputError> {
        let RawHexMesh {
            path,
            positions: file_positions,
            hexes,
            mut notes,
        } = raw;
        if hexes.is_empty() {
            return Err(InputError::new(
                &path,
                Location::File,
                InputErrorKind::Empty,
            ));
        }
        if hexes.len() > (u32::MAX / 12) as usize {
            return Err(InputError::new(
                &path,
                Location::File,
                InputErrorKind::Unsupported(format!("{} hexahedra (too many)", hexes.len())),
            ));
        }
        check_distinct_corners(&hexes, &path)?;
        let (positions, file_vertex, mut corners) =
            compact_vertices(hexes, file_positions, &mut notes);
        let file_index = |v: VertexId| file_vertex[v.index()] as usize;
        let at = cells_at_vertices(&SHAPE, &corners, positions.len());
        let mut across = pair_facets(&SHAPE, &corners, &at, &path, &file_index)?;
        let orientation = orient(&mut corners, &positions, &mut across, &path)?;
        if orientation.flipped > 0 {
            notes.push(format!(
                "{} hexahedra had their corner order reversed",
                orientation.flipped
            ));
        }
        if orientation.tangled > 0 {
            notes.push(format!(
                "{} hexahedra are tangled in space (a non-positive corner Jacobian); \
                 the complex is combinatorial and does not depend on it",
                orientation.tangled
            ));
        }
        let conn = Connectivity::from_pairs(&SHAPE, &corners, Ok(at), across, &path, &file_index)?;
        let edge_singular = (0..conn.edge_vertices.len())
            .map(|e| {
                let fan = conn.fan(EdgeId::new(e));
                if fan.is_boundary() {
                    fan.cells.len() != 2
                } else {
                    fan.cells.len() != 4
                }
            })
            .collect();
        let mut mesh = HexMesh {
            path,
            positions,
            file_vertex,
            hexes: corners,
            conn,
            half_transition: Vec::new(),
            transitions: transition_codes(),
            edge_singular,
            canonical: std::sync::OnceLock::new(),
            notes,
        };
        mesh.build_transitions();
        log::debug!(
            "{}: built the hex mesh ({} hexes, {} facets, {} edges)",
            mesh.path.display(),
            mesh.hex_count(),
            mesh.conn.facet_halves.len(),
            mesh.conn.edge_vertices.len()
        );
        Ok(mesh)
    }

    /// The file the mesh was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Number of hexahedra.
    pub fn hex_count(&self) -> usize {
        self.hexes.len() / 8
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
    pub(crate) fn file_vertex(&self, v: VertexId) -> usize {
        self.file_vertex[v.index()] as usize
    }

    /// The corners of hex `h`.
    pub(crate) fn hex(&self, h: usize) -> &[VertexId] {
        &self.hexes[8 * h..8 * h + 8]
    }

    /// The transition from half-facet `h`'s hex chart to the chart across.
    #[inline]
    pub(crate) fn half_transition(&self, h: HalfFacetId) -> HexTransition {
        let code = self.half_transition[h.index()];
        self.transitions[h.index() % 6][usize::from(code)]
    }

    fn build_transitions(&mut self) {
        let mut half = vec![BOUNDARY_CODE; self.conn.cell_facets.len()];
        for &[a, b] in &self.conn.facet_halves {
            if b == NO_CELL {
                continue;
            }
            let (hb, fb) = (b as usize / 6, b as usize % 6);
            let (ha, fa) = (a as usize / 6, a as usize % 6);
            let first_corner = self.hex(ha)[HEX_FACES[fa][0]];
            let b_cycle = HEX_FACES[fb].map(|i| self.hex(hb)[i]);
            let j = b_cycle
                .iter()
                .position(|v| *v == first_corner)
                .expect("shared corner");
            half[a as usize] = (4 * fb + j) as u8;
            half[b as usize] = (24 + 4 * fa + j) as u8;
        }
        self.half_transition = half;
    }
}

fn check_distinct_corners(hexes: &[[u32; 8]], path: &Path) -> Result<(), InputError> {
    for (h, hex) in hexes.iter().enumerate() {
        let mut s = *hex;
        s.sort_unstable();
        if let Some(w) = s.windows(2).find(|w| w[0] == w[1]) {
            return Err(InputError::new(
                path,
                Location::Element {
                    kind: "cell",
                    index: h,
                },
                InputErrorKind::DegenerateCell(format!("vertex {} appears twice", w[0])),
            ));
        }
    }
    Ok(())
}

/// Drop unreferenced vertices, renumbering the hexes: the kept positions,
/// each kept vertex's index in the file, and the hexes' corners (eight per
/// hex). The file's arrays are dropped on the way.
fn compact_vertices(
    hexes: Vec<[u32; 8]>,
    positions: Vec<[f64; 3]>,
    notes: &mut Vec<String>,
) -> (Vec<[f64; 3]>, Vec<u32>, Vec<VertexId>) {
    let mut new_id = vec![u32::MAX; positions.len()];
    let mut file_vertex = Vec::new();
    let mut corners = Vec::with_capacity(8 * hexes.len());
    for v in hexes.iter().flatten() {
        let old = *v as usize;
        if new_id[old] == u32::MAX {
            new_id[old] = file_vertex.len() as u32;
            file_vertex.push(old as u32);
        }
        corners.push(VertexId(new_id[old]));
    }
    drop((hexes, new_id));
    let kept: Vec<[f64; 3]> = file_vertex.iter().map(|&v| positions[v as usize]).collect();
    let dropped = positions.len() - kept.len();
    if dropped > 0 {
        notes.push(format!("{dropped} unreferenced vertices dropped"));
    }
    (kept, file_vertex, corners)
}

/// A transition between hex charts: rotation and integer shift.
type HexTransition = (Rotation, [i8; 3]);

/// Per local face `fa` of a half-facet, the transitions it can have, by
/// code: `4 fb + j` for a facet's first half-facet (the hex across meets it
/// with local face `fb`, corner 0 of `fa`'s cycle being corner `j` of
/// `fb`'s), `24 + 4 fb + j` for its second (the inverse of the first's),
/// and [`BOUNDARY_CODE`] (the identity) on the boundary.
type TransitionTable = [[HexTransition; 49]; 6];

/// The code of a boundary half-facet's transition, the identity.
const BOUNDARY_CODE: u8 = 48;

/// The [`TransitionTable`].
fn transition_codes() -> TransitionTable {
    let table = transition_table();
    let mut codes = [[(Rotation::IDENTITY, [0i8; 3]); 49]; 6];
    for (fa, row) in codes.iter_mut().enumerate() {
        for fb in 0..6 {
            for j in 0..4 {
                row[4 * fb + j] = table[fa][fb][j];
                // The second half-facet, on face fa, of a facet whose first
                // is on face fb of the hex across.
                let (rot, shift) = table[fb][fa][j];
                let inv = rot.inverse();
                let back = inv.apply_int(shift.map(i64::from)).map(|x| -x as i8);
                row[24 + 4 * fb + j] = (inv, back);
            }
        }
    }
    codes
}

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

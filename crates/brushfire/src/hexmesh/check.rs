//! The combinatorial checks of a block mesh (APPLICATIONS §1.9 C1–C5, plus
//! the consistency of block ids and grid positions), all linear in the
//! mesh size (no hashing of mesh elements), and the Euler characteristics of any cell mesh to compare with.
//!
//! - **C1** every hex has 8 distinct vertices in range (so 6 distinct quads,
//!   and no hex can meet itself across a quad), every vertex is in a hex,
//!   every quad lies in one or two hexes, two hexes sharing a quad see it in
//!   opposite orientations, no two hexes are the same.
//! - **grid** every block is a full box of grid positions, each taken once;
//!   hexes of one block that share a quad are grid neighbours with matching
//!   corners (or both on the box's boundary: a self-adjacent block), and all
//!   grid neighbours share a quad.
//! - **C2** every boundary edge lies in exactly two boundary quads, the
//!   boundary quads around each boundary vertex form one cycle, and the
//!   boundary's Euler characteristic is the expected one.
//! - **C3** the hexes around each edge form one fan (a cycle inside, a chain
//!   on the boundary); the hexes around each vertex are connected through
//!   quads, and its link has Euler characteristic 2 (a sphere) inside and 1
//!   (a disk) on the boundary.
//! - **C4** V − E + F − H is the expected volume Euler characteristic.
//! - **C5** the irregular edges (valence other than 4 inside, 2 on the
//!   boundary) are exactly the expected singular edges with their valences,
//!   and a vertex is flagged singular exactly when it is on one.

use std::collections::HashMap;

use serde::Serialize;

use super::connectivity::{sorted_pair, vertex_corners, Connectivity, NONE};
use super::failure::{CheckFailure, EdgeValence};
use super::mesh::BlockMesh;
use crate::cells::CellMesh;
use crate::error::InputError;
use crate::hex::{HexMesh, RawHexMesh};
use crate::ids::{CellId, EdgeId, FacetId, VertexId};
use crate::shapes::hex::{CORNER_PARAMS, EDGE_FACES, FACE_DIRS, FACE_EDGES, HEX_FACES};

/// What the checks compare the mesh with: the input's Euler characteristics
/// and the hex edges that must be irregular.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Expected {
    /// V − E + F − C of the volume.
    pub euler_volume: i64,
    /// V − E + F of the boundary surface (2 − 2g summed over components).
    pub euler_boundary: i64,
    /// The hex edges on singular arcs (vertex pairs, either order), each
    /// with its arc's valence; every other edge must be regular.
    pub singular_edges: Vec<([u32; 2], EdgeValence)>,
}

impl Expected {
    /// What a block mesh made from `mesh` at scale 1 must have: its Euler
    /// characteristics and singular edges (in `mesh`'s vertex numbers).
    pub fn of<M: CellMesh>(mesh: &M) -> Expected {
        let euler = euler_characteristics(mesh);
        Expected {
            euler_volume: euler.volume,
            euler_boundary: euler.boundary,
            singular_edges: singular_edges(mesh),
        }
    }

    /// What the checks expect of a block mesh with the vertices and hexes
    /// of `m`, from the crate's own hex mesh topology (its singular edges
    /// in `m`'s vertex numbers).
    pub fn of_hexes(m: &BlockMesh) -> Result<Expected, InputError> {
        let raw = RawHexMesh {
            positions: m.positions.clone(),
            hexes: m.hexes.clone(),
            ..RawHexMesh::default()
        };
        let mesh = HexMesh::build(raw)?;
        let back = |v: u32| mesh.file_vertex(VertexId(v)) as u32;
        let mut expected = Expected::of(&mesh);
        for ([a, b], _) in &mut expected.singular_edges {
            [*a, *b] = [back(*a), back(*b)];
        }
        Ok(expected)
    }
}

/// What a passing mesh is made of.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct CheckReport {
    /// Vertices.
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Quads.
    pub quads: usize,
    /// Hexes.
    pub hexes: usize,
    /// Quads on the boundary.
    pub boundary_quads: usize,
    /// Irregular edges.
    pub irregular_edges: usize,
    /// V − E + F − H.
    pub euler_volume: i64,
    /// The boundary's V − E + F.
    pub euler_boundary: i64,
}

/// The Euler characteristics of a cell mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct EulerCharacteristics {
    /// V − E + F − C.
    pub volume: i64,
    /// V − E + F of the boundary surface.
    pub boundary: i64,
}

/// The Euler characteristics of any cell mesh (the input hex or tet mesh),
/// for [`Expected`].
pub fn euler_characteristics<M: CellMesh>(mesh: &M) -> EulerCharacteristics {
    // Vertices no cell uses (files often carry some) are no part of the solid.
    let mut used = vec![false; mesh.vertex_count()];
    for c in 0..mesh.cell_count() {
        for v in mesh.cell_vertices(CellId::new(c)) {
            used[v.index()] = true;
        }
    }
    let vertices = used.iter().filter(|&&u| u).count() as i64;
    let volume =
        vertices - mesh.edge_count() as i64 + mesh.facet_count() as i64 - mesh.cell_count() as i64;
    let mut on_vertex = vec![false; mesh.vertex_count()];
    let mut on_edge = vec![false; mesh.edge_count()];
    let mut facets = 0i64;
    for f in 0..mesh.facet_count() {
        let f = FacetId::new(f);
        if mesh.facet_half_facets(f)[1].is_some() {
            continue;
        }
        facets += 1;
        for v in mesh.facet_vertices(f).iter() {
            on_vertex[v.index()] = true;
        }
        for e in mesh.facet_edges(f).iter() {
            on_edge[e.index()] = true;
        }
    }
    let count = |flags: &[bool]| flags.iter().filter(|&&b| b).count() as i64;
    EulerCharacteristics {
        volume,
        boundary: count(&on_vertex) - count(&on_edge) + facets,
    }
}

/// The singular edges of a cell mesh with their valences: what a block
/// mesh made from it at scale 1 must have as irregular edges.
pub fn singular_edges<M: CellMesh>(mesh: &M) -> Vec<([u32; 2], EdgeValence)> {
    (0..mesh.edge_count())
        .map(EdgeId::new)
        .filter(|&e| mesh.is_singular(e))
        .map(|e| {
            let fan = mesh.edge_fan(e);
            let [a, b] = mesh.edge_vertices(e).map(|v: VertexId| v.0);
            (
                [a, b],
                EdgeValence {
                    valence: fan.cells.len() as u32,
                    boundary: fan.is_boundary(),
                },
            )
        })
        .collect()
}

/// Run every check on `mesh`; the first failure found, in the order C1,
/// grid, C2, C3, C4, C5.
pub fn check(mesh: &BlockMesh, expected: &Expected) -> Result<CheckReport, CheckFailure> {
    let c = Connectivity::build(mesh)?;
    let (offsets, corners) = vertex_corners(mesh);
    check_hexes(mesh, &c, &offsets)?;
    check_grid(mesh, &c)?;
    let euler_boundary = check_boundary(mesh, &c, expected.euler_boundary)?;
    let on_boundary = c.boundary_vertices(mesh.vertex_count());
    check_fans(&c)?;
    check_links(mesh, &c, &offsets, &corners, &on_boundary)?;
    let euler_volume = mesh.vertex_count() as i64 - c.edges.len() as i64 + c.quads.len() as i64
        - mesh.hex_count() as i64;
    if euler_volume != expected.euler_volume {
        return Err(CheckFailure::VolumeEuler {
            found: euler_volume,
            expected: expected.euler_volume,
        });
    }
    let irregular_edges = check_singular(mesh, &c, &expected.singular_edges)?;
    Ok(CheckReport {
        vertices: mesh.vertex_count(),
        edges: c.edges.len(),
        quads: c.quads.len(),
        hexes: mesh.hex_count(),
        boundary_quads: (0..c.quads.len())
            .filter(|&q| c.is_boundary_quad(q))
            .count(),
        irregular_edges,
        euler_volume,
        euler_boundary,
    })
}

/// C1 after the shape: used vertices, quad multiplicity, duplicates, orientation.
fn check_hexes(mesh: &BlockMesh, c: &Connectivity, offsets: &[u32]) -> Result<(), CheckFailure> {
    if let Some(v) = (0..mesh.vertex_count()).find(|&v| offsets[v] == offsets[v + 1]) {
        return Err(CheckFailure::UnusedVertex { vertex: v as u32 });
    }
    if let Some(q) = (0..c.quads.len()).find(|&q| c.quad_uses[q] > 2) {
        return Err(CheckFailure::QuadInManyHexes {
            quad: c.quads[q],
            hexes: usize::from(c.quad_uses[q]),
        });
    }
    // A second hex on both the bottom and the top has all eight vertices.
    for h in 0..mesh.hex_count() {
        if let (Some((a, _)), Some((b, _))) = (c.across(h, 0), c.across(h, 1)) {
            if a == b {
                return Err(CheckFailure::DuplicateHex {
                    hexes: [h.min(a) as u32, h.max(a) as u32],
                });
            }
        }
    }
    for q in 0..c.quads.len() {
        let [first, second] = c.quad_halves[q];
        if second == NONE {
            continue;
        }
        let (g, fg) = super::connectivity::split_half(second);
        let a = c.quads[q];
        let b = HEX_FACES[fg].map(|k| mesh.hexes[g][k]);
        let j = b.iter().position(|&v| v == a[0]).unwrap_or(0);
        let opposite = (1..4).all(|i| b[(j + 4 - i) % 4] == a[i]);
        if !opposite {
            return Err(CheckFailure::QuadOrientation {
                quad: a,
                hexes: [first / 6, second / 6],
            });
        }
    }
    Ok(())
}

/// The corner of a unit cube at `p`, if `p` is one.
fn corner_at(p: [i64; 3]) -> Option<usize> {
    CORNER_PARAMS.iter().position(|&c| c == p)
}

/// The grid check: boxes, unique positions, neighbours across shared quads.
fn check_grid(mesh: &BlockMesh, c: &Connectivity) -> Result<(), CheckFailure> {
    let blocks = mesh.block_count();
    let extent = mesh.block_extents();
    let mut count = vec![0usize; blocks];
    for &b in &mesh.hex_block {
        count[b as usize] += 1;
    }
    let mut start = vec![0usize; blocks + 1];
    for b in 0..blocks {
        let cells: u64 = extent[b].iter().map(|&x| u64::from(x)).product();
        if cells != count[b] as u64 {
            return Err(CheckFailure::GridNotBox {
                block: b as u32,
                hexes: count[b],
                extent: extent[b],
            });
        }
        start[b + 1] = start[b] + count[b];
    }
    let mut slot = vec![NONE; mesh.hex_count()];
    for (h, &b) in mesh.hex_block.iter().enumerate() {
        let [i, j, k] = mesh.hex_grid[h].map(|x| x as usize);
        let [lu, lv, _] = extent[b as usize].map(|x| x as usize);
        let s = &mut slot[start[b as usize] + i + lu * (j + lv * k)];
        if *s != NONE {
            return Err(CheckFailure::GridDuplicate {
                block: b,
                grid: mesh.hex_grid[h],
                hexes: [*s, h as u32],
            });
        }
        *s = h as u32;
    }
    let inside =
        |b: u32, p: [i64; 3]| (0..3).all(|i| p[i] >= 0 && p[i] < i64::from(extent[b as usize][i]));
    let step = |h: usize, f: usize| -> [i64; 3] {
        let d = FACE_DIRS[f].vector();
        std::array::from_fn(|i| i64::from(mesh.hex_grid[h][i]) + d[i])
    };
    let mut shared = vec![0u64; blocks];
    for q in 0..c.quads.len() {
        let [first, second] = c.quad_halves[q];
        if second == NONE {
            continue;
        }
        let (h, f) = super::connectivity::split_half(first);
        let (g, fg) = super::connectivity::split_half(second);
        let b = mesh.hex_block[h];
        if mesh.hex_block[g] != b {
            continue;
        }
        let failure = CheckFailure::GridAdjacency {
            block: b,
            hexes: [h as u32, g as u32],
        };
        let p = step(h, f);
        if !inside(b, p) {
            // Both sides on the box's boundary: a block glued to itself.
            if inside(b, step(g, fg)) {
                return Err(failure);
            }
            continue;
        }
        let d = FACE_DIRS[f].vector();
        let matches = p == mesh.hex_grid[g].map(i64::from)
            && HEX_FACES[f].iter().all(|&k| {
                let back = std::array::from_fn(|i| CORNER_PARAMS[k][i] - d[i]);
                corner_at(back).is_some_and(|kg| mesh.hexes[g][kg] == mesh.hexes[h][k])
            });
        if !matches {
            return Err(failure);
        }
        shared[b as usize] += 1;
    }
    for b in 0..blocks {
        let [lu, lv, lw] = extent[b].map(u64::from);
        let expected = (lu - 1) * lv * lw + lu * (lv - 1) * lw + lu * lv * (lw - 1);
        if shared[b] != expected {
            return Err(CheckFailure::GridCut {
                block: b as u32,
                shared: shared[b],
                expected,
            });
        }
    }
    Ok(())
}

/// C2: returns the boundary's Euler characteristic.
fn check_boundary(mesh: &BlockMesh, c: &Connectivity, expected: i64) -> Result<i64, CheckFailure> {
    let mut edges = 0i64;
    for e in 0..c.edges.len() {
        let quads = c.edge_boundary_quads[e];
        if quads == 0 {
            continue;
        }
        if quads != 2 {
            return Err(CheckFailure::BoundaryEdge {
                edge: c.edges[e],
                quads,
            });
        }
        edges += 1;
    }
    let boundary: Vec<u32> = (0..c.quads.len())
        .filter(|&q| c.is_boundary_quad(q))
        .map(|q| q as u32)
        .collect();
    // Per boundary edge, its two boundary quads (local indices).
    let mut edge_quads = vec![[NONE; 2]; c.edges.len()];
    for (i, &q) in boundary.iter().enumerate() {
        for k in 0..4 {
            let slot = &mut edge_quads[c.quad_edge(q as usize, k) as usize];
            slot[usize::from(slot[0] != NONE)] = i as u32;
        }
    }
    let mut seen = vec![false; 4 * boundary.len()];
    let mut cycles = vec![false; mesh.vertex_count()];
    let mut vertices = 0i64;
    for start in 0..seen.len() {
        if seen[start] {
            continue;
        }
        let v = c.quads[boundary[start / 4] as usize][start % 4];
        if std::mem::replace(&mut cycles[v as usize], true) {
            return Err(CheckFailure::PinchedVertex { vertex: v });
        }
        vertices += 1;
        // Turn about v: across the edge leaving v to the other boundary
        // quad, where that edge enters v.
        let mut at = start;
        while !seen[at] {
            seen[at] = true;
            let (i, k) = (at / 4, at % 4);
            let [x, y] = edge_quads[c.quad_edge(boundary[i] as usize, k) as usize];
            let other = if x as usize == i { y } else { x } as usize;
            let cycle = c.quads[boundary[other] as usize];
            let Some(j) = cycle.iter().position(|&w| w == v) else {
                break;
            };
            at = 4 * other + j;
        }
    }
    let euler = vertices - edges + boundary.len() as i64;
    if euler != expected {
        return Err(CheckFailure::BoundaryEuler {
            found: euler,
            expected,
        });
    }
    Ok(euler)
}

/// C3, edges: the hexes around every edge form one fan.
fn check_fans(c: &Connectivity) -> Result<(), CheckFailure> {
    // Per edge a hex incidence to start from: on the boundary, one entering
    // from a boundary quad.
    let mut start = vec![(NONE, 0u8, 0u8); c.edges.len()];
    for (h, ids) in c.hex_edges.iter().enumerate() {
        for (le, &e) in ids.iter().enumerate() {
            if start[e as usize].0 == NONE {
                start[e as usize] = (h as u32, le as u8, EDGE_FACES[le][0] as u8);
            }
        }
    }
    for q in 0..c.quads.len() {
        if c.is_boundary_quad(q) {
            let (h, f) = c.first_side(q);
            for le in FACE_EDGES[f] {
                start[c.hex_edges[h][le] as usize] = (h as u32, le as u8, f as u8);
            }
        }
    }
    for (e, &(h0, le0, entry0)) in start.iter().enumerate() {
        let valence = c.edge_valence[e];
        let (mut h, mut le, mut entry) = (h0 as usize, usize::from(le0), usize::from(entry0));
        let mut reached = 0u32;
        while reached <= valence {
            reached += 1;
            let [f1, f2] = EDGE_FACES[le];
            let exit = if f1 == entry { f2 } else { f1 };
            let Some((g, fg)) = c.across(h, exit) else {
                break;
            };
            let Some(lg) = FACE_EDGES[fg]
                .into_iter()
                .find(|&x| c.hex_edges[g][x] as usize == e)
            else {
                break;
            };
            (h, le, entry) = (g, lg, fg);
            if h == h0 as usize && le == usize::from(le0) {
                break;
            }
        }
        if reached != valence {
            return Err(CheckFailure::EdgeFan {
                edge: c.edges[e],
                hexes: valence,
                reached,
            });
        }
    }
    Ok(())
}

/// The three faces of a hex at each corner.
const CORNER_FACES: [[usize; 3]; 8] = corner_faces();

const fn corner_faces() -> [[usize; 3]; 8] {
    let mut out = [[0; 3]; 8];
    let mut k = 0;
    while k < 8 {
        let mut n = 0;
        let mut f = 0;
        while f < 6 {
            let mut i = 0;
            while i < 4 {
                if HEX_FACES[f][i] == k {
                    out[k][n] = f;
                    n += 1;
                }
                i += 1;
            }
            f += 1;
        }
        k += 1;
    }
    out
}

/// C3, vertices: connected stars, links of the right Euler characteristic.
fn check_links(
    mesh: &BlockMesh,
    c: &Connectivity,
    offsets: &[u32],
    corners: &[u32],
    on_boundary: &[bool],
) -> Result<(), CheckFailure> {
    let mut seen = vec![false; corners.len()];
    let mut stack = Vec::new();
    for v in 0..mesh.vertex_count() {
        let mine = &corners[offsets[v] as usize..offsets[v + 1] as usize];
        let first = mine[0] as usize;
        seen[first] = true;
        stack.push(first);
        let mut reached = 1;
        while let Some(corner) = stack.pop() {
            let (h, k) = (corner / 8, corner % 8);
            for f in CORNER_FACES[k] {
                let Some((g, _)) = c.across(h, f) else {
                    continue;
                };
                if let Some(kg) = mesh.hexes[g].iter().position(|&w| w as usize == v) {
                    if !seen[8 * g + kg] {
                        seen[8 * g + kg] = true;
                        reached += 1;
                        stack.push(8 * g + kg);
                    }
                }
            }
        }
        if reached != mine.len() {
            return Err(CheckFailure::VertexLinkDisconnected { vertex: v as u32 });
        }
    }
    // The link of v: a vertex per edge at v, an edge per quad at v, a
    // triangle per hex corner at v.
    let mut euler: Vec<i64> = (0..mesh.vertex_count())
        .map(|v| i64::from(offsets[v + 1] - offsets[v]))
        .collect();
    for e in &c.edges {
        euler[e[0] as usize] += 1;
        euler[e[1] as usize] += 1;
    }
    for quad in &c.quads {
        for &v in quad {
            euler[v as usize] -= 1;
        }
    }
    for (v, &chi) in euler.iter().enumerate() {
        let boundary = on_boundary[v];
        if chi != if boundary { 1 } else { 2 } {
            return Err(CheckFailure::VertexLink {
                vertex: v as u32,
                boundary,
                euler: chi,
            });
        }
    }
    Ok(())
}

/// C5: returns the number of irregular edges.
fn check_singular(
    mesh: &BlockMesh,
    c: &Connectivity,
    expected: &[([u32; 2], EdgeValence)],
) -> Result<usize, CheckFailure> {
    let mut wanted: HashMap<[u32; 2], (EdgeValence, bool)> = HashMap::with_capacity(expected.len());
    for &([a, b], v) in expected {
        let edge = sorted_pair(a, b);
        if wanted.insert(edge, (v, false)).is_some() {
            return Err(CheckFailure::ExpectedTwice { edge });
        }
    }
    let mut on_irregular = vec![false; mesh.vertex_count()];
    let mut irregular = 0;
    for e in 0..c.edges.len() {
        let edge = c.edges[e];
        let here = EdgeValence {
            valence: c.edge_valence[e],
            boundary: c.is_boundary_edge(e),
        };
        let found = c.is_irregular(e).then_some(here);
        if found.is_some() {
            irregular += 1;
            on_irregular[edge[0] as usize] = true;
            on_irregular[edge[1] as usize] = true;
        }
        let want = wanted.get_mut(&edge).map(|(v, matched)| {
            *matched = true;
            *v
        });
        if found != want {
            return Err(CheckFailure::SingularEdge {
                edge,
                expected: want,
                found,
            });
        }
    }
    // An expected edge that is not an edge of the mesh: name the first.
    if let Some(&([a, b], v)) = expected
        .iter()
        .find(|([a, b], _)| !wanted[&sorted_pair(*a, *b)].1)
    {
        return Err(CheckFailure::SingularEdge {
            edge: sorted_pair(a, b),
            expected: Some(v),
            found: None,
        });
    }
    if let Some(v) = (0..mesh.vertex_count()).find(|&v| mesh.vertex_singular[v] != on_irregular[v])
    {
        return Err(CheckFailure::SingularFlag {
            vertex: v as u32,
            flagged: mesh.vertex_singular[v],
        });
    }
    Ok(irregular)
}

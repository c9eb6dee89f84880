//! Boundary-projected Laplacian smoothing that never lowers the smallest
//! scaled Jacobian and never adds an inverted hex.
//!
//! Each vertex gets a constraint from the mesh's own irregular edges (its
//! singular arcs): an end or junction of arcs is fixed; a vertex inside an
//! arc moves along the arc's initial polyline; another boundary vertex moves
//! on the boundary surface given (the input's boundary as triangles); an
//! interior vertex moves freely. One round visits the vertices in order and
//! moves each towards the mean of its neighbours (along its arc, on the
//! surface or in the volume), projected back onto its constraint, taking the
//! full step, a half or a quarter, whichever first keeps the smallest scaled
//! Jacobian of its hexes at least what it was and the number of them with
//! one ≤ 0 at most what it was. Other hexes do not change, so the mesh's
//! minimum never decreases and its count of hexes ≤ 0 never grows.
//! Sequential, hence deterministic.

use serde::Serialize;

use super::connectivity::{vertex_corners, Connectivity};
use super::failure::CheckFailure;
use super::mesh::BlockMesh;
use super::nearest::{NearestIndex, Segment, Triangle};
use super::quality::{scaled_jacobian, QualityStats};
use crate::cells::CellMesh;
use crate::ids::FacetId;

/// A surface to project boundary vertices onto: a soup of triangles with a
/// bucket grid for nearest-point queries.
#[derive(Clone, Debug)]
pub struct BoundarySurface {
    index: NearestIndex<Triangle>,
}

impl BoundarySurface {
    /// The surface made of `triangles`.
    pub fn new(triangles: Vec<[[f64; 3]; 3]>) -> BoundarySurface {
        BoundarySurface {
            index: NearestIndex::new(triangles.into_iter().map(Triangle).collect()),
        }
    }

    /// The boundary facets of a cell mesh (the input), quads split in two.
    pub fn of_cell_mesh<M: CellMesh>(mesh: &M) -> BoundarySurface {
        let mut triangles = Vec::new();
        for f in (0..mesh.facet_count()).map(FacetId::new) {
            if mesh.facet_half_facets(f)[1].is_none() {
                let p: Vec<[f64; 3]> = mesh
                    .facet_vertices(f)
                    .iter()
                    .map(|&v| mesh.position(v))
                    .collect();
                fan(&p, &mut triangles);
            }
        }
        BoundarySurface::new(triangles)
    }

    /// The boundary quads of a block mesh, each split in two.
    pub fn of_block_mesh(mesh: &BlockMesh) -> Result<BoundarySurface, CheckFailure> {
        let c = Connectivity::build(mesh)?;
        let mut triangles = Vec::new();
        for (q, cycle) in c.quads.iter().enumerate() {
            if c.is_boundary_quad(q) {
                fan(&cycle.map(|v| mesh.positions[v as usize]), &mut triangles);
            }
        }
        Ok(BoundarySurface::new(triangles))
    }

    /// The point of the surface nearest to `p`.
    pub fn nearest(&self, p: [f64; 3]) -> [f64; 3] {
        self.index.nearest(p)
    }
}

/// A polygon as a fan of triangles.
fn fan(p: &[[f64; 3]], out: &mut Vec<[[f64; 3]; 3]>) {
    for k in 1..p.len().saturating_sub(1) {
        out.push([p[0], p[k], p[k + 1]]);
    }
}

/// How a vertex may move.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Constraint {
    /// An end or a junction of singular arcs.
    Fixed,
    /// Inside a singular arc: along chain `.0`.
    Curve(u32),
    /// On the boundary, on no arc.
    Surface,
    /// Inside, on no arc.
    Free,
}

/// What smoothing did.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SmoothReport {
    /// Rounds run.
    pub rounds: usize,
    /// Vertex moves accepted over all rounds.
    pub moves: usize,
    /// Quality before.
    pub before: QualityStats,
    /// Quality after.
    pub after: QualityStats,
}

/// Run `rounds` rounds of smoothing on `mesh`, projecting boundary vertices
/// onto `surface`. The mesh's smallest scaled Jacobian never decreases, and
/// its count of inverted or degenerate hexes never grows.
pub fn smooth(
    mesh: &mut BlockMesh,
    rounds: usize,
    surface: &BoundarySurface,
) -> Result<SmoothReport, CheckFailure> {
    let c = Connectivity::build(mesh)?;
    let before = QualityStats::of(mesh);
    let (constraint, chains) = constraints(mesh, &c);
    let neighbours = neighbours(mesh, &c, &constraint);
    let (offsets, corners) = vertex_corners(mesh);
    // The smallest scaled Jacobian of the hexes around `v`, and how many
    // of them are not positive.
    let local = |mesh: &BlockMesh, v: usize| {
        corners[offsets[v] as usize..offsets[v + 1] as usize]
            .iter()
            .map(|&k| scaled_jacobian(&mesh.corners(k as usize / 8)))
            .fold((f64::INFINITY, 0usize), |(m, n), j| {
                (m.min(j), n + usize::from(j <= 0.0))
            })
    };
    let mut moves = 0;
    for _ in 0..rounds {
        for (v, &kind) in constraint.iter().enumerate() {
            let project = |p: [f64; 3]| match kind {
                Constraint::Curve(chain) => chains[chain as usize].nearest(p),
                Constraint::Surface => surface.nearest(p),
                Constraint::Free | Constraint::Fixed => p,
            };
            let around = &neighbours.1[neighbours.0[v] as usize..neighbours.0[v + 1] as usize];
            if kind == Constraint::Fixed || around.is_empty() {
                continue;
            }
            let mut target = [0.0; 3];
            for &w in around {
                for (t, x) in target.iter_mut().zip(mesh.positions[w as usize]) {
                    *t += x / around.len() as f64;
                }
            }
            let old = mesh.positions[v];
            let (floor, inverted) = local(mesh, v);
            for step in [1.0, 0.5, 0.25] {
                let p = project(std::array::from_fn(|i| {
                    old[i] + step * (target[i] - old[i])
                }));
                if p == old || p.iter().any(|x| !x.is_finite()) {
                    continue;
                }
                mesh.positions[v] = p;
                let (min, now_inverted) = local(mesh, v);
                if min >= floor && now_inverted <= inverted {
                    moves += 1;
                    break;
                }
                mesh.positions[v] = old;
            }
        }
    }
    Ok(SmoothReport {
        rounds,
        moves,
        before,
        after: QualityStats::of(mesh),
    })
}

/// Each vertex's constraint, and per chain of arc edges its polyline.
fn constraints(
    mesh: &BlockMesh,
    c: &Connectivity,
) -> (Vec<Constraint>, Vec<NearestIndex<Segment>>) {
    let n = mesh.vertex_count();
    let on_boundary = c.boundary_vertices(n);
    // Irregular edges at each vertex (at most two are kept: more means fixed).
    let mut arc_edges: Vec<Vec<u32>> = vec![Vec::new(); n];
    for e in 0..c.edges.len() {
        if c.is_irregular(e) {
            for v in c.edges[e] {
                arc_edges[v as usize].push(e as u32);
            }
        }
    }
    let mut constraint: Vec<Constraint> = (0..n)
        .map(|v| match arc_edges[v].as_slice() {
            [] if on_boundary[v] => Constraint::Surface,
            [] => Constraint::Free,
            [a, b]
                if c.is_boundary_edge(*a as usize) == c.is_boundary_edge(*b as usize)
                    && c.is_boundary_edge(*a as usize) == on_boundary[v] =>
            {
                Constraint::Curve(u32::MAX)
            }
            _ => Constraint::Fixed,
        })
        .collect();
    // Chains: arc edges connected through curve vertices.
    let mut chains = Vec::new();
    let mut edge_done = vec![false; c.edges.len()];
    for start in 0..n {
        if constraint[start] != Constraint::Curve(u32::MAX) {
            continue;
        }
        let id = chains.len() as u32;
        let mut segments = Vec::new();
        let mut stack = vec![start];
        constraint[start] = Constraint::Curve(id);
        while let Some(v) = stack.pop() {
            for &e in &arc_edges[v] {
                if std::mem::replace(&mut edge_done[e as usize], true) {
                    continue;
                }
                let [a, b] = c.edges[e as usize];
                segments.push(Segment([
                    mesh.positions[a as usize],
                    mesh.positions[b as usize],
                ]));
                let w = if a as usize == v { b } else { a } as usize;
                if constraint[w] == Constraint::Curve(u32::MAX) {
                    constraint[w] = Constraint::Curve(id);
                    stack.push(w);
                }
            }
        }
        chains.push(NearestIndex::new(segments));
    }
    (constraint, chains)
}

/// The neighbours a vertex is averaged over (CSR): along its arc, on the
/// boundary, or all, as its constraint says.
fn neighbours(
    mesh: &BlockMesh,
    c: &Connectivity,
    constraint: &[Constraint],
) -> (Vec<u32>, Vec<u32>) {
    let n = mesh.vertex_count();
    let counts = |v: usize, e: usize| match constraint[v] {
        Constraint::Curve(_) => c.is_irregular(e),
        Constraint::Surface => c.is_boundary_edge(e),
        Constraint::Free => true,
        Constraint::Fixed => false,
    };
    let mut offsets = vec![0u32; n + 1];
    for (e, &[a, b]) in c.edges.iter().enumerate() {
        offsets[a as usize + 1] += u32::from(counts(a as usize, e));
        offsets[b as usize + 1] += u32::from(counts(b as usize, e));
    }
    for v in 0..n {
        offsets[v + 1] += offsets[v];
    }
    let mut fill = offsets.clone();
    let mut list = vec![0u32; offsets[n] as usize];
    for (e, &[a, b]) in c.edges.iter().enumerate() {
        for (v, w) in [(a, b), (b, a)] {
            if counts(v as usize, e) {
                list[fill[v as usize] as usize] = w;
                fill[v as usize] += 1;
            }
        }
    }
    (offsets, list)
}

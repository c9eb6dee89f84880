//! Connectivity of a conforming cell mesh, for any cell shape: facets shared
//! by at most two cells, edges, and per edge its fan of facets and cells in
//! counter-clockwise order; with the manifold checks every input needs.
//!
//! Facets and edges are found around their lowest vertex (from the cells at
//! each vertex), in parallel tasks of vertices, so that grouping sorts only
//! the few facets or edges at one vertex; ids follow first appearance in the
//! cells, as the tasks' results are combined in order.

use std::path::Path;

use rayon::prelude::*;

use crate::cells::EdgeFan;
use crate::csr::Csr;
use crate::error::{InputError, InputErrorKind, Location};
use crate::ids::{CellId, EdgeId, FacetId, VertexId};
use crate::sparse::RankedBits;

mod pair;
mod walk;

pub(crate) use pair::pair_facets;
use pair::pair_tet_facets;

/// Marks a missing second cell of a boundary facet.
pub(crate) const NO_CELL: u32 = u32::MAX;

/// Refuse two cells that share more than one facet: the same cell listed
/// twice (in any corner order), or two cells folded onto each other; no
/// conforming mesh has them. `across` holds per half-facet (`cell ·
/// facets_per_cell + local`) the opposite half-facet, or [`NO_CELL`].
pub(crate) fn check_shared_facets(
    across: &[u32],
    facets_per_cell: usize,
    path: &Path,
) -> Result<(), InputError> {
    // The first cell (in order, whatever the thread count) with a neighbour
    // twice, and that neighbour.
    let shared = across
        .par_chunks(facets_per_cell)
        .with_min_len(1 << 12)
        .enumerate()
        .find_map_first(|(c, halves)| {
            let mut others = [NO_CELL; MAX_FACETS_PER_CELL];
            let mut n = 0;
            for &h in halves.iter().filter(|&&h| h != NO_CELL) {
                others[n] = h / facets_per_cell as u32;
                n += 1;
            }
            let others = &mut others[..n];
            others.sort_unstable();
            let w = others.windows(2).find(|w| w[0] == w[1])?;
            Some((c, w[0] as usize))
        });
    if let Some((c, other)) = shared {
        return Err(InputError::new(
            path,
            Location::Element {
                kind: "cell",
                index: c.max(other),
            },
            InputErrorKind::SharedFacets(c.min(other)),
        ));
    }
    Ok(())
}

/// The most facets a cell shape has (a hex's six).
const MAX_FACETS_PER_CELL: usize = 6;

/// The local topology of one cell shape.
pub(crate) struct Shape {
    /// Corners per cell.
    pub corners: usize,
    /// Each local facet's corners (for hexes, outward cycles).
    pub facets: &'static [&'static [usize]],
    /// Each local edge's corners.
    pub edges: &'static [[usize; 2]],
    /// Each local facet's local edges.
    pub facet_edges: &'static [&'static [usize]],
    /// For local edge `e` directed from `edges[e][0]` to `edges[e][1]` in a
    /// positively oriented cell: the local facets `[entry, exit]` met turning
    /// counter-clockwise about that direction.
    pub edge_facets: &'static [[usize; 2]],
    /// True for tets, whose facet `i` lacks corner `i`: [`pair_facets`]
    /// then reads a facet's key off how many corners lie below a vertex.
    pub facet_opposite_corner: bool,
}

/// The connectivity arrays.
#[derive(Clone, Debug, Default)]
pub(crate) struct Connectivity {
    /// Per cell (stride: facets per cell), its facets.
    pub cell_facets: Vec<FacetId>,
    /// Per cell (stride: edges per cell), its edges.
    pub cell_edges: Vec<EdgeId>,
    /// Per facet its half-facets (`cell · facets per cell + local`); the second
    /// is [`NO_CELL`] on the boundary.
    pub facet_halves: Vec<[u32; 2]>,
    /// Per facet (stride: corners per facet), its corners as seen from its
    /// first cell: made by [`Connectivity::build`] only (a hex mesh derives
    /// them from the first half-facet instead, saving 16 bytes a facet).
    pub facet_vertices: Vec<VertexId>,
    /// Per facet (same stride), its edges; made as `facet_vertices` are.
    pub facet_edges: Vec<EdgeId>,
    /// Per edge, its vertices, lower id first.
    pub edge_vertices: Vec<[VertexId; 2]>,
    fan_offsets: Vec<u32>,
    /// Which edges are on the boundary, counted: a boundary edge has one
    /// facet more than cells, so edge `e`'s facets start `rank(e)` after
    /// its cells.
    boundary_rank: RankedBits,
    fan_facets: Vec<FacetId>,
    fan_cells: Vec<CellId>,
    /// Per edge, true on the boundary.
    pub edge_boundary: Vec<bool>,
}

impl Connectivity {
    /// Build the connectivity of `cells` (flat, `shape.corners` per cell, all
    /// positively oriented). `file_vertex` maps vertex ids to the file's
    /// numbering for messages.
    pub(crate) fn build(
        shape: &Shape,
        cells: &[VertexId],
        vertex_count: usize,
        path: &Path,
        file_vertex: &dyn Fn(VertexId) -> usize,
    ) -> Result<Connectivity, InputError> {
        let tets = shape.facet_opposite_corner && !cells.chunks_exact(4).any(repeats_a_vertex);
        let paired = tets
            .then(|| pair_tet_facets(cells, vertex_count, path, file_vertex))
            .transpose()?
            .flatten();
        let (at, across) = match paired {
            Some(across) => (Err(vertex_count), across),
            None => {
                let at = cells_at_vertices(shape, cells, vertex_count);
                let across = pair_facets(shape, cells, &at, path, file_vertex)?;
                (Ok(at), across)
            }
        };
        let mut c = Connectivity::from_pairs(shape, cells, at, across, path, file_vertex)?;
        c.build_facet_lists(shape, cells);
        Ok(c)
    }

    /// [`Connectivity::build`] for cells whose facets are already paired:
    /// `across` as [`pair_facets`] would make it (a refinement that kept its
    /// cells' adjacency), for the same numbering without the pairing.
    pub(crate) fn build_paired(
        shape: &Shape,
        cells: &[VertexId],
        vertex_count: usize,
        across: Vec<u32>,
        path: &Path,
        file_vertex: &dyn Fn(VertexId) -> usize,
    ) -> Result<Connectivity, InputError> {
        let at = Err(vertex_count);
        let mut c = Connectivity::from_pairs(shape, cells, at, across, path, file_vertex)?;
        c.build_facet_lists(shape, cells);
        Ok(c)
    }

    /// The rest of the connectivity once facets are paired: `across` holds per
    /// half-facet the half-facet on the other side ([`pair_facets`], for the
    /// cells as they are now) and `at` the cells at each vertex
    /// ([`cells_at_vertices`]), or the vertex count, for them to be found
    /// when needed. Each is dropped once used, to keep the peak low. A
    /// non-manifold edge is reported before a non-manifold vertex. The
    /// facets' vertex and edge lists are left empty.
    ///
    /// Edges and fans are walked through the facet pairs
    /// ([`Connectivity::walk_fans`]); where the walk gives up (on a bad
    /// mesh: a non-manifold edge, a cell that repeats a vertex, cells
    /// turning opposite ways), the slots are grouped around each vertex
    /// instead, which names the error.
    pub(crate) fn from_pairs(
        shape: &Shape,
        cells: &[VertexId],
        at: Result<Csr, usize>,
        across: Vec<u32>,
        path: &Path,
        file_vertex: &dyn Fn(VertexId) -> usize,
    ) -> Result<Connectivity, InputError> {
        let vertex_count = match &at {
            Ok(at) => at.rows(),
            Err(n) => *n,
        };
        let cells_at =
            |at: Result<Csr, usize>| at.unwrap_or_else(|n| cells_at_vertices(shape, cells, n));
        let repeats = cells.chunks_exact(shape.corners).any(repeats_a_vertex);
        let (bad_vertex, at) = if shape.facet_opposite_corner && !repeats {
            (
                first_non_manifold_tet_vertex(cells, &across, vertex_count),
                at,
            )
        } else {
            let at = cells_at(at);
            (
                first_non_manifold_vertex(shape, cells, &at, &across),
                Ok(at),
            )
        };
        // The walk needs no rows of cells: they are found again if it gives up.
        drop(at);
        let mut c = Connectivity::default();
        c.number_facets(&across);
        let walked = !repeats && c.walk_fans(shape, cells, &across, vertex_count);
        drop(across);
        if !walked {
            let at = cells_at_vertices(shape, cells, vertex_count);
            let (by_vertex, order) = c.build_edges(shape, cells, &at);
            drop(at);
            c.build_fans(shape, cells, &by_vertex, &order)
                .map_err(|e| {
                    let [a, b] = c.edge_vertices[e];
                    InputError::new(
                        path,
                        Location::File,
                        InputErrorKind::NonManifoldEdge {
                            a: file_vertex(a),
                            b: file_vertex(b),
                        },
                    )
                })?;
        }
        if let Some(v) = bad_vertex {
            let fv = file_vertex(v);
            return Err(InputError::new(
                path,
                Location::Element {
                    kind: "vertex",
                    index: fv,
                },
                InputErrorKind::NonManifoldVertex(fv),
            ));
        }
        Ok(c)
    }

    /// Facets in the order of their first half-facet, from the pairing.
    fn number_facets(&mut self, across: &[u32]) {
        self.cell_facets = vec![FacetId(0); across.len()];
        // Reserved exactly: grown by doubling, a third of it stayed unused.
        let first = |(s, &other): (usize, &u32)| other == NO_CELL || other as usize > s;
        self.facet_halves =
            Vec::with_capacity(across.iter().enumerate().filter(|&x| first(x)).count());
        for (s, &other) in across.iter().enumerate() {
            if !first((s, &other)) {
                continue;
            }
            let f = FacetId::new(self.facet_halves.len());
            self.cell_facets[s] = f;
            if other != NO_CELL {
                self.cell_facets[other as usize] = f;
            }
            self.facet_halves.push([s as u32, other]);
        }
    }

    /// Edges in the order of their first slot (`cell · edges per cell +
    /// local`), found around each vertex. Returns the slots of each edge,
    /// ascending, in rows in the order the edges were found, and per edge id
    /// its row.
    fn build_edges(&mut self, shape: &Shape, cells: &[VertexId], at: &Csr) -> (Csr, Vec<u32>) {
        let epc = shape.edges.len();
        let corner_edges = corner_items(shape.corners, shape.edges.iter().map(|e| &e[..]));
        // Per task of vertices: each edge's vertices, slot count and slots,
        // edges ordered by their vertices.
        type Found = (Vec<[VertexId; 2]>, Vec<u32>, Vec<u32>);
        let found: Vec<Found> = vertex_tasks(at.rows())
            .map(|range| {
                let (mut keys, mut counts, mut slots) = (Vec::new(), Vec::new(), Vec::new());
                // The other vertex and the slot, packed high and low: sorted
                // as the pairs are, as one number.
                let mut near: Vec<u64> = Vec::new();
                for v in range {
                    near.clear();
                    for_corners_at(at, cells, shape.corners, v, |c, k| {
                        for &e in &corner_edges[k] {
                            let [a, b] = shape.edges[e];
                            let w = cells[c * shape.corners + a + b - k].0;
                            // An edge of a cell that repeats `v` is found once.
                            if w as usize > v || (w as usize == v && k == a) {
                                near.push(u64::from(w) << 32 | (c * epc + e) as u64);
                            }
                        }
                    });
                    near.sort_unstable();
                    for run in near.chunk_by(|x, y| x >> 32 == y >> 32) {
                        keys.push([VertexId::new(v), VertexId((run[0] >> 32) as u32)]);
                        counts.push(run.len() as u32);
                        slots.extend(run.iter().map(|&x| x as u32));
                    }
                }
                (keys, counts, slots)
            })
            .collect();
        let ne: usize = found.iter().map(|t| t.0.len()).sum();
        let mut start = Vec::with_capacity(ne + 1);
        start.push(0u32);
        let mut values = Vec::with_capacity(cells.len() / shape.corners * epc);
        let mut keys = Vec::with_capacity(ne);
        for (k, counts, slots) in found {
            keys.extend(k);
            for n in counts {
                start.push(start[start.len() - 1] + n);
            }
            values.extend(slots);
        }
        let by_vertex = Csr::from_parts(start, values);
        // Number edges by their first slot (every edge has one, distinct):
        // mark each edge at its first slot, then read the marks in order.
        let mut cell_edges = vec![0u32; by_vertex.values().len()];
        for t in 0..ne {
            cell_edges[by_vertex.row(t)[0] as usize] = t as u32 + 1;
        }
        let order: Vec<u32> = cell_edges
            .iter()
            .filter(|&&t| t > 0)
            .map(|&t| t - 1)
            .collect();
        self.edge_vertices = order.par_iter().map(|&t| keys[t as usize]).collect();
        drop(keys);
        for (e, &t) in order.iter().enumerate() {
            for &s in by_vertex.row(t as usize) {
                cell_edges[s as usize] = e as u32;
            }
        }
        self.cell_edges = cell_edges.into_iter().map(EdgeId).collect();
        (by_vertex, order)
    }

    /// Each facet's vertices and edges, from its first cell's (after the
    /// fans, so that they and the edge rows are not held at once).
    fn build_facet_lists(&mut self, shape: &Shape, cells: &[VertexId]) {
        let (epc, fpc) = (shape.edges.len(), shape.facets.len());
        // Every facet of a shape has as many corners (and edges).
        let n = shape.facets[0].len();
        debug_assert!(shape.facets.iter().all(|f| f.len() == n));
        let mut vertices = Vec::with_capacity(self.facet_halves.len() * n);
        let mut edges = Vec::with_capacity(vertices.capacity());
        for &[s, _] in &self.facet_halves {
            let (c, f) = (s as usize / fpc, s as usize % fpc);
            let corners = &cells[c * shape.corners..(c + 1) * shape.corners];
            vertices.extend(shape.facets[f].iter().map(|&i| corners[i]));
            let own = &self.cell_edges[c * epc..(c + 1) * epc];
            edges.extend(shape.facet_edges[f].iter().map(|&l| own[l]));
        }
        self.facet_vertices = vertices;
        self.facet_edges = edges;
    }

    /// Order the facets and cells around every edge, counter-clockwise about
    /// the edge's direction from its lower to its higher vertex. Row
    /// `row[e]` of `slots` holds edge `e`'s slots, ascending. Fails with the
    /// first edge whose cells do not form one fan.
    fn build_fans(
        &mut self,
        shape: &Shape,
        cells: &[VertexId],
        slots: &Csr,
        row: &[u32],
    ) -> Result<(), usize> {
        let (ne, epc, fpc) = (slots.rows(), shape.edges.len(), shape.facets.len());
        self.fan_offsets = Vec::with_capacity(ne + 1);
        self.fan_offsets.push(0);
        self.fan_cells = Vec::with_capacity(slots.values().len());
        // A boundary edge has one facet more than cells.
        self.fan_facets = Vec::with_capacity(slots.values().len() + ne);
        self.edge_boundary = Vec::with_capacity(ne);
        let cell_facets = &self.cell_facets;
        let edge_vertices = &self.edge_vertices;
        // One fan per edge, in parallel tasks; tasks are appended in order, a
        // few at a time, so that only those few are held twice.
        let per_task = items_per_task(ne, EDGES_PER_TASK);
        let batch = per_task * 4 * rayon::current_num_threads().max(1);
        for first in (0..ne).step_by(batch) {
            let last = (first + batch).min(ne);
            let tasks: Vec<Result<Fans, usize>> = (first..last)
                .step_by(per_task)
                .collect::<Vec<_>>()
                .into_par_iter()
                .map(|from| {
                    let mut out = Fans::default();
                    let mut items: Vec<(FacetId, CellId, FacetId)> = Vec::new();
                    let mut order: Vec<usize> = Vec::new();
                    for e in from..(from + per_task).min(last) {
                        let lo = edge_vertices[e][0];
                        items.clear();
                        for &s in slots.row(row[e] as usize) {
                            let (c, l) = (s as usize / epc, s as usize % epc);
                            let forward = cells[c * shape.corners + shape.edges[l][0]] == lo;
                            let [a, b] = shape.edge_facets[l];
                            let (entry, exit) = if forward { (a, b) } else { (b, a) };
                            items.push((
                                cell_facets[c * fpc + entry],
                                CellId::new(c),
                                cell_facets[c * fpc + exit],
                            ));
                        }
                        let boundary = fan_order(&items, &mut order).ok_or(e)?;
                        out.facets.extend(order.iter().map(|&i| items[i].0));
                        out.cells.extend(order.iter().map(|&i| items[i].1));
                        if boundary {
                            out.facets.push(items[order[order.len() - 1]].2);
                        }
                        out.sizes.push((order.len() as u32, boundary));
                    }
                    Ok(out)
                })
                .collect();
            for task in tasks {
                let task = task?;
                for (n, boundary) in task.sizes {
                    let cells_end = self.fan_offsets[self.fan_offsets.len() - 1] + n;
                    self.fan_offsets.push(cells_end);
                    self.edge_boundary.push(boundary);
                }
                self.fan_cells.extend(task.cells);
                self.fan_facets.extend(task.facets);
            }
        }
        // Room was made for a boundary facet at every edge.
        self.fan_facets.shrink_to_fit();
        self.boundary_rank = RankedBits::from_bools(&self.edge_boundary);
        Ok(())
    }

    /// The fan around edge `e`.
    pub(crate) fn fan(&self, e: EdgeId) -> EdgeFan<'_> {
        let i = e.index();
        let cells = self.fan_offsets[i] as usize..self.fan_offsets[i + 1] as usize;
        // The boundary edges before `e + 1` are those before `e`, and `e`
        // itself when it is one.
        let before = self.boundary_rank.rank(i);
        let through = before + usize::from(self.boundary_rank.get(i));
        let facets = cells.start + before..cells.end + through;
        EdgeFan {
            facets: &self.fan_facets[facets],
            cells: &self.fan_cells[cells],
        }
    }
}

/// The first vertex whose cells are not connected through facets at the
/// vertex (every vertex's must be); `across` pairs the half-facets, as
/// [`pair_facets`] makes it.
fn first_non_manifold_vertex(
    shape: &Shape,
    cells: &[VertexId],
    at: &Csr,
    across: &[u32],
) -> Option<VertexId> {
    let fpc = shape.facets.len();
    let corner_facets = corner_items(shape.corners, shape.facets.iter().copied());
    let connected = |v: usize, reached: &mut Vec<bool>, stack: &mut Vec<usize>| {
        let around = at.row(v);
        let Some(&first) = around.first() else {
            return true;
        };
        reached.clear();
        reached.resize(around.len(), false);
        reached[0] = true;
        let mut count = 1;
        stack.push(first as usize);
        while let Some(c) = stack.pop() {
            let corners = &cells[c * shape.corners..(c + 1) * shape.corners];
            for k in (0..shape.corners).filter(|&k| corners[k].index() == v) {
                for &f in &corner_facets[k] {
                    let other = across[c * fpc + f];
                    if other == NO_CELL {
                        continue;
                    }
                    let g = other as usize / fpc;
                    if let Ok(i) = around.binary_search(&(g as u32)) {
                        if !reached[i] {
                            reached[i] = true;
                            count += 1;
                            stack.push(g);
                        }
                    }
                }
            }
        }
        count == around.len()
    };
    let bad = vertex_tasks(at.rows())
        .filter_map(|mut range| {
            let (mut reached, mut stack) = (Vec::new(), Vec::new());
            range.find(|&v| !connected(v, &mut reached, &mut stack))
        })
        .min();
    bad.map(VertexId::new)
}

/// [`first_non_manifold_vertex`] for tets, from the facet pairs alone
/// (no rows of cells at vertices): per vertex, a search from one of its
/// tets across the paired facets at it (facet `i` lacks corner `i`), to a
/// tet that has it too, against the count of its tets. Each tet is met once
/// per corner. No tet may repeat a vertex (the general path takes those).
fn first_non_manifold_tet_vertex(
    cells: &[VertexId],
    across: &[u32],
    vertex_count: usize,
) -> Option<VertexId> {
    // Per vertex, how many tets have it, and the last of them.
    let (mut count, mut some) = (vec![0u32; vertex_count], vec![0u32; vertex_count]);
    for (t, q) in cells.chunks_exact(4).enumerate() {
        for v in q {
            count[v.index()] += 1;
            some[v.index()] = t as u32;
        }
    }
    // Per tet, the last vertex whose search reached it.
    let mut reached_at = vec![u32::MAX; cells.len() / 4];
    let mut stack: Vec<u32> = Vec::new();
    let bad = (0..vertex_count).find(|&v| {
        if count[v] == 0 {
            return false;
        }
        let (at, start) = (VertexId::new(v), some[v]);
        reached_at[start as usize] = v as u32;
        stack.push(start);
        let mut reached = 1;
        while let Some(t) = stack.pop() {
            let t = t as usize;
            for f in (0..4).filter(|&f| cells[4 * t + f] != at) {
                let other = across[4 * t + f];
                if other == NO_CELL {
                    continue;
                }
                let u = other as usize / 4;
                if reached_at[u] != v as u32 && cells[4 * u..4 * u + 4].contains(&at) {
                    reached_at[u] = v as u32;
                    reached += 1;
                    stack.push(u as u32);
                }
            }
        }
        reached != count[v]
    });
    bad.map(VertexId::new)
}

/// True when a cell's corners repeat a vertex.
fn repeats_a_vertex(corners: &[VertexId]) -> bool {
    (1..corners.len()).any(|k| corners[..k].contains(&corners[k]))
}

/// The most vertices a parallel task of the passes around vertices takes.
const VERTICES_PER_TASK: usize = 1 << 13;

/// The most edges a parallel task of the fan pass takes.
const EDGES_PER_TASK: usize = 1 << 14;

/// The least an item of the passes costs, in instructions: a vertex of the
/// passes around vertices costs a few thousand, an edge's fan some 750
/// (FEMUR_SHELL0; see [`crate::par`]).
const ITEM_COST: usize = 750;

/// Items per task when `n` items are split into parallel tasks of at most
/// `most` ([`crate::par::per_task`]). A function of `n` alone; the results
/// do not depend on it anyway, since tasks are combined in order.
fn items_per_task(n: usize, most: usize) -> usize {
    crate::par::per_task(n, ITEM_COST, most)
}

/// The fans of a run of edges: per edge its cell count and whether it is on
/// the boundary, and the facets and cells of all, edge after edge.
#[derive(Default)]
struct Fans {
    sizes: Vec<(u32, bool)>,
    facets: Vec<FacetId>,
    cells: Vec<CellId>,
}

/// The order of `items` (entry facet, cell, exit facet) around their edge,
/// into `order`: one cycle, or one path from the item whose entry is no
/// item's exit. `Some(true)` for a path (a boundary edge), `None` when the
/// items form neither (a non-manifold edge).
fn fan_order(items: &[(FacetId, CellId, FacetId)], order: &mut Vec<usize>) -> Option<bool> {
    let k = items.len();
    let next = |i: usize| items.iter().position(|it| it.0 == items[i].2);
    let mut starts = (0..k).filter(|&i| !items.iter().any(|it| it.2 == items[i].0));
    let start = starts.next();
    if starts.next().is_some() {
        return None;
    }
    let begin = start.unwrap_or(0);
    order.clear();
    let mut i = begin;
    loop {
        order.push(i);
        match next(i) {
            Some(j) if j == begin => break,
            Some(j) if order.len() < k => i = j,
            Some(_) => return None,
            None => break,
        }
    }
    (order.len() == k).then_some(start.is_some())
}

/// Ranges of vertices `0..n`, one per parallel task, in order.
fn vertex_tasks(n: usize) -> impl IndexedParallelIterator<Item = std::ops::Range<usize>> {
    let size = items_per_task(n, VERTICES_PER_TASK);
    (0..n.div_ceil(size))
        .into_par_iter()
        .map(move |t| t * size..((t + 1) * size).min(n))
}

/// Per local corner, the local items (facets or edges, by their corners)
/// that contain it.
fn corner_items<'a>(corners: usize, items: impl Iterator<Item = &'a [usize]>) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new(); corners];
    for (i, item) in items.enumerate() {
        for &k in item {
            out[k].push(i);
        }
    }
    out
}

/// Call `f(cell, local corner)` for every corner at vertex `v`.
fn for_corners_at(
    at: &Csr,
    cells: &[VertexId],
    corners: usize,
    v: usize,
    mut f: impl FnMut(usize, usize),
) {
    for &c in at.row(v) {
        let c = c as usize;
        for k in (0..corners).filter(|&k| cells[c * corners + k].index() == v) {
            f(c, k);
        }
    }
}

/// Per vertex (below `vertex_count`), the cells with it as a corner,
/// ascending, each once.
pub(crate) fn cells_at_vertices(shape: &Shape, cells: &[VertexId], vertex_count: usize) -> Csr {
    let n = shape.corners;
    // Written out rather than through `Csr::build`'s iterator, whose
    // inlining the compiler chooses differently from build to build: each
    // vertex a cell repeats counts once, at its first corner.
    let mut start = vec![0u32; vertex_count + 1];
    for corners in cells.chunks_exact(n) {
        for v in firsts(corners) {
            start[v + 1] += 1;
        }
    }
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    let mut fill = start[..vertex_count].to_vec();
    let mut values = vec![0u32; start[vertex_count] as usize];
    for (c, corners) in cells.chunks_exact(n).enumerate() {
        for v in firsts(corners) {
            values[fill[v] as usize] = c as u32;
            fill[v] += 1;
        }
    }
    Csr::from_parts(start, values)
}

/// The vertices of a cell's corners, each once (at its first corner).
fn firsts(corners: &[VertexId]) -> impl Iterator<Item = usize> + '_ {
    (0..corners.len())
        .filter(move |&k| !corners[..k].contains(&corners[k]))
        .map(move |k| corners[k].index())
}

#[cfg(test)]
mod tests {
    use crate::generate::bracket;
    use crate::hex::HexMesh;
    use crate::ids::VertexId;

    /// The tets of `mesh` tetrahedralized, with their vertex ids shuffled by
    /// a fixed xorshift from `seed` (so that a tet's lowest corner is at
    /// any position), and the vertex count.
    pub(super) fn renumbered_tets(mesh: &HexMesh, seed: u64) -> (Vec<VertexId>, usize) {
        let raw = crate::generate::tetrahedralize_mesh(mesh, "t.hexex".into());
        let nv = raw.positions.len();
        let mut ids: Vec<u32> = (0..nv as u32).collect();
        let mut x = seed;
        for i in (1..nv).rev() {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            ids.swap(i, (x % (i as u64 + 1)) as usize);
        }
        let cells = (raw.tets.iter().flatten())
            .map(|&v| VertexId(ids[v as usize]))
            .collect();
        (cells, nv)
    }

    /// The parallel passes give the same connectivity on one thread and on
    /// several, with the same ids as first appearance in the cells: on a
    /// mesh of many vertex tasks.
    #[test]
    fn the_same_connectivity_on_any_thread_count() {
        let layout = bracket();
        let build = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mesh = pool.install(|| layout.hex_mesh(10)).unwrap();
            assert!(mesh.vertex_count() > 4 * super::VERTICES_PER_TASK);
            format!("{:?}", mesh.conn)
        };
        let one = build(1);
        assert_eq!(one, build(3));
        assert_eq!(one, build(8));
    }

    /// The cells at each vertex, in cell order, each cell once even where
    /// it repeats the vertex, as grouping every (vertex, cell) pair gives;
    /// a vertex in no cell has an empty row.
    #[test]
    fn cells_at_vertices_lists_each_cell_once_in_order() {
        use crate::shapes::tet::SHAPE;
        let cells: Vec<VertexId> = [[0, 1, 2, 3], [3, 1, 4, 0], [4, 4, 1, 5], [5, 1, 5, 5]]
            .into_iter()
            .flatten()
            .map(VertexId)
            .collect();
        let at = super::cells_at_vertices(&SHAPE, &cells, 7);
        let rows: Vec<&[u32]> = (0..at.rows()).map(|v| at.row(v)).collect();
        let expected: [&[u32]; 7] = [&[0, 1], &[0, 1, 2, 3], &[0], &[0, 1], &[1, 2], &[2, 3], &[]];
        assert_eq!(rows, expected);
    }

    /// The tets' union-find finds the non-manifold vertex the general search
    /// around each vertex finds (the tet's tables without
    /// `facet_opposite_corner` take it): on a tetrahedralized mesh joined to
    /// a renumbered copy of itself at one vertex or two (lowest, highest,
    /// in between; two far apart or along an edge, a non-manifold edge
    /// instead), and with a tet that repeats a vertex.
    #[test]
    fn tets_find_non_manifold_vertices_as_the_general_path_does() {
        use crate::shapes::tet::SHAPE;
        use std::path::Path;
        let general = super::Shape {
            facet_opposite_corner: false,
            ..SHAPE
        };
        let mesh = bracket().hex_mesh(2).unwrap();
        let raw = crate::generate::tetrahedralize_mesh(&mesh, "t.hexex".into());
        let nv = raw.positions.len() as u32;
        let cells: Vec<VertexId> = raw.tets.iter().flatten().map(|&v| VertexId(v)).collect();
        let build = |shape: &super::Shape, cells: &[VertexId]| {
            let n = 1 + cells.iter().map(|v| v.index()).max().unwrap();
            super::Connectivity::build(shape, cells, n, Path::new("t"), &|v| v.index())
                .map(|c| format!("{c:?}"))
                .map_err(|e| e.to_string())
        };
        assert!(build(&SHAPE, &cells).is_ok());
        assert_eq!(build(&SHAPE, &cells), build(&general, &cells));
        // The copy's vertices run backwards from `2 nv`, but for those
        // shared with the original.
        let joined = |shared: &[u32]| {
            let mut all = cells.clone();
            all.extend(cells.iter().map(|&v| match shared.contains(&v.0) {
                true => v,
                false => VertexId(2 * nv - 1 - v.0),
            }));
            all
        };
        let far = *raw.tets.last().unwrap();
        let edge = raw.tets[0];
        let mut vertex_errors = 0;
        for shared in [
            vec![0],
            vec![nv - 1],
            vec![nv / 2],
            vec![raw.tets[0][0], far[3]],
            vec![edge[0], edge[1]],
        ] {
            let cells = joined(&shared);
            let error = build(&SHAPE, &cells);
            assert!(error.is_err(), "{shared:?}");
            vertex_errors += usize::from(error.as_ref().unwrap_err().contains("vertex"));
            assert_eq!(error, build(&general, &cells), "{shared:?}");
        }
        assert_eq!(vertex_errors, 4);
        let mut repeating = joined(&[nv / 2]);
        repeating[1] = repeating[0];
        assert_eq!(build(&SHAPE, &repeating), build(&general, &repeating));
    }

    /// The walk around edges and the grouping of slots around vertices:
    /// whether the walk went through, its connectivity, and the grouping's
    /// (or the first edge that is not one fan).
    fn walked_and_grouped(
        shape: &super::Shape,
        cells: &[crate::ids::VertexId],
        across: &[u32],
        vertex_count: usize,
    ) -> (bool, String, Result<String, usize>) {
        let mut walked = super::Connectivity::default();
        walked.number_facets(across);
        let went = walked.walk_fans(shape, cells, across, vertex_count);
        let mut grouped = super::Connectivity::default();
        grouped.number_facets(across);
        let at = super::cells_at_vertices(shape, cells, vertex_count);
        let (rows, order) = grouped.build_edges(shape, cells, &at);
        let fans = grouped.build_fans(shape, cells, &rows, &order);
        (
            went,
            format!("{walked:?}"),
            fans.map(|()| format!("{grouped:?}")),
        )
    }

    /// The facet pairs of `cells`, which must be conforming.
    fn paired(
        shape: &super::Shape,
        cells: &[crate::ids::VertexId],
        vertex_count: usize,
    ) -> Vec<u32> {
        let at = super::cells_at_vertices(shape, cells, vertex_count);
        super::pair_facets(shape, cells, &at, std::path::Path::new("t"), &|v| v.index()).unwrap()
    }

    /// Walking around each edge through the facet pairs gives the edges,
    /// ids and fans that grouping the slots around each vertex gives: on a
    /// hex mesh and on its tetrahedralization (renumbered at random, so that
    /// edges run both ways and first slots are anywhere), with boundary and
    /// interior edges.
    #[test]
    fn walked_fans_are_the_grouped_ones() {
        let mesh = bracket().hex_mesh(3).unwrap();
        let hex = &crate::shapes::hex::SHAPE;
        let nv = mesh.vertex_count();
        let (went, walked, grouped) =
            walked_and_grouped(hex, &mesh.hexes, &paired(hex, &mesh.hexes, nv), nv);
        assert!(went);
        assert_eq!(Ok(walked), grouped);
        let (cells, nv) = renumbered_tets(&mesh, 0x2545_f491);
        let tet = &crate::shapes::tet::SHAPE;
        let across = paired(tet, &cells, nv);
        let (went, walked, grouped) = walked_and_grouped(tet, &cells, &across, nv);
        assert!(went);
        assert!(walked.contains("true") && walked.contains("false"));
        assert_eq!(Ok(walked), grouped);
    }

    /// The walk gives up, and the grouping decides, where the pairs do not
    /// make one fan per edge: two meshes joined along an edge (two fans of
    /// one edge: the grouping's non-manifold edge), a tet turned inside out
    /// (its facets enter where its neighbours leave), pairs that are not
    /// mutual, and a pair of facets on different vertices.
    #[test]
    fn the_walk_gives_up_where_an_edge_is_not_one_fan() {
        let tet = &crate::shapes::tet::SHAPE;
        let mesh = bracket().hex_mesh(2).unwrap();
        let raw = crate::generate::tetrahedralize_mesh(&mesh, "t.hexex".into());
        let nv = raw.positions.len() as u32;
        let cells: Vec<VertexId> = raw.tets.iter().flatten().map(|&v| VertexId(v)).collect();
        let edge = raw.tets[0];
        let mut joined = cells.clone();
        joined.extend(
            cells
                .iter()
                .map(|&v| match v.0 == edge[0] || v.0 == edge[1] {
                    true => v,
                    false => VertexId(2 * nv - 1 - v.0),
                }),
        );
        let n = 2 * nv as usize;
        let (went, _, grouped) = walked_and_grouped(tet, &joined, &paired(tet, &joined, n), n);
        assert!(!went);
        assert!(grouped.is_err());
        let mut inverted = cells.clone();
        inverted.swap(4 * 7, 4 * 7 + 1);
        let n = nv as usize;
        let across = paired(tet, &inverted, n);
        let (went, _, _) = walked_and_grouped(tet, &inverted, &across, n);
        assert!(!went);
        let across = paired(tet, &cells, n);
        let (went, walked, grouped) = walked_and_grouped(tet, &cells, &across, n);
        assert!(went);
        assert_eq!(Ok(walked), grouped);
        let interior = (0..across.len())
            .find(|&h| across[h] != super::NO_CELL)
            .unwrap();
        let mut one_way = across.clone();
        one_way[across[interior] as usize] = super::NO_CELL;
        assert!(!walked_and_grouped(tet, &cells, &one_way, n).0);
        // Facet `interior` paired with a facet of a tet that lacks one of
        // its vertices: the first tet's other facets.
        let mut elsewhere = across.clone();
        let (a, b) = (interior, across[interior] as usize);
        let c = (a / 4) * 4 + (a + 1) % 4;
        let d = across[c];
        if d != super::NO_CELL && d as usize / 4 != b / 4 {
            elsewhere[a] = d;
            elsewhere[d as usize] = a as u32;
            elsewhere[b] = super::NO_CELL;
            elsewhere[c] = super::NO_CELL;
            assert!(!walked_and_grouped(tet, &cells, &elsewhere, n).0);
        } else {
            panic!("the first tet's next facet has no other neighbour");
        }
    }

    /// A hex mesh derives its facets' vertices and edges from their first
    /// cell instead of storing them: the same lists the builder stores (for
    /// tets), over the same connectivity, on one thread and on several.
    #[test]
    fn derived_facet_lists_are_the_stored_ones() {
        use crate::cells::CellMesh;
        use crate::ids::FacetId;
        let mesh = bracket().hex_mesh(3).unwrap();
        for threads in [1, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut stored = pool
                .install(|| {
                    super::Connectivity::build(
                        &crate::shapes::hex::SHAPE,
                        &mesh.hexes,
                        mesh.vertex_count(),
                        mesh.path(),
                        &|v| v.index(),
                    )
                })
                .unwrap();
            assert_eq!(stored.facet_vertices.len(), 4 * mesh.facet_count());
            assert_eq!(stored.facet_edges.len(), 4 * mesh.facet_count());
            for f in 0..mesh.facet_count() {
                let (lists, id) = (4 * f..4 * f + 4, FacetId::new(f));
                assert_eq!(
                    stored.facet_vertices[lists.clone()],
                    *mesh.facet_vertices(id)
                );
                assert_eq!(stored.facet_edges[lists], *mesh.facet_edges(id));
            }
            stored.facet_vertices.clear();
            stored.facet_edges.clear();
            assert_eq!(format!("{stored:?}"), format!("{:?}", mesh.conn));
        }
    }
}

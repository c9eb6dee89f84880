//! Edges and fans found by walking around each edge through the facet
//! pairs, for cells whose pairs agree on every edge's turning sense (every
//! conforming, consistently oriented mesh): each step crosses a facet, so
//! nothing is sorted or grouped by vertices.
//!
//! The walk gives exactly what grouping the edge slots around each vertex
//! gives ([`Connectivity::build_edges`] then [`Connectivity::build_fans`])
//! when every step checks out and no two fans join the same two vertices;
//! otherwise it gives up, and the grouping decides (and names the
//! non-manifold edge as it always did).

use super::{Connectivity, Shape, NO_CELL};
use crate::ids::{CellId, EdgeId, VertexId};
use crate::sparse::RankedBits;

/// The most corners a cell shape has (a hex's eight).
const MAX_CORNERS: usize = 8;

/// The most edges a cell shape has (a hex's twelve).
const MAX_EDGES: usize = 12;

/// No local edge joins the two corners.
const NOT_AN_EDGE: u8 = u8::MAX;

/// One cell of a fan: the cell, its local edge, and whether the edge runs
/// from its first corner to its second in the fan's direction.
#[derive(Clone, Copy)]
struct Step {
    cell: usize,
    edge: usize,
    forward: bool,
}

/// A shape's tables for the walk, for cells of `N` corners.
struct Tables<const N: usize> {
    /// Per pair of local corners (`8 a + b`), the local edge joining them.
    pair_edge: [u8; MAX_CORNERS * MAX_CORNERS],
    /// Per local edge, its first corner.
    edge_first: [u8; MAX_EDGES],
    /// Per local edge and direction (`2 e + forward`), its local facets
    /// `[entry, exit]` turning counter-clockwise about that direction.
    facets: [[u8; 2]; 2 * MAX_EDGES],
}

impl<const N: usize> Tables<N> {
    fn of(shape: &Shape) -> Tables<N> {
        let mut t = Tables {
            pair_edge: [NOT_AN_EDGE; MAX_CORNERS * MAX_CORNERS],
            edge_first: [0; MAX_EDGES],
            facets: [[0; 2]; 2 * MAX_EDGES],
        };
        for (l, (&[a, b], &[p, q])) in shape.edges.iter().zip(shape.edge_facets).enumerate() {
            t.pair_edge[a * MAX_CORNERS + b] = l as u8;
            t.pair_edge[b * MAX_CORNERS + a] = l as u8;
            t.edge_first[l] = a as u8;
            t.facets[2 * l] = [q as u8, p as u8];
            t.facets[2 * l + 1] = [p as u8, q as u8];
        }
        t
    }

    /// Local facets `[entry, exit]` of `step`'s edge, turning
    /// counter-clockwise about the fan's direction.
    #[inline]
    fn facets(&self, step: Step) -> [usize; 2] {
        self.facets[2 * step.edge + usize::from(step.forward)].map(usize::from)
    }

    /// The step of cell `cell` (corners `corners`) around the edge from
    /// `lo` to `hi`, when the cell has that edge.
    #[inline]
    fn step_in(
        &self,
        corners: &[VertexId; N],
        cell: usize,
        lo: VertexId,
        hi: VertexId,
    ) -> Option<Step> {
        let (mut a, mut b) = (MAX_CORNERS - 1, MAX_CORNERS - 1);
        let mut found = 0;
        for (k, &v) in corners.iter().enumerate() {
            if v == lo {
                a = k;
                found += 1;
            } else if v == hi {
                b = k;
                found += 2;
            }
        }
        let edge = self.pair_edge[a * MAX_CORNERS + b];
        (found == 3 && edge != NOT_AN_EDGE).then(|| Step {
            cell,
            edge: edge as usize,
            forward: usize::from(self.edge_first[edge as usize]) == a,
        })
    }
}

impl Connectivity {
    /// The edges, the cells' edges and the fans of `cells` (no cell
    /// repeating a vertex; facets numbered, `across` pairing the
    /// half-facets as [`super::pair_facets`] does) by walking from each
    /// edge's first slot (`cell · edges per cell + local`) across the
    /// facets around it. Every step checks that the pairing is mutual,
    /// that the cell beyond has the edge, and that it enters that cell
    /// through the facet the turning sense says. Returns false, with the
    /// edge arrays left empty, when a check fails or two fans join the
    /// same two vertices: [`Connectivity::build_edges`] then decides.
    ///
    /// When it returns true the result is that of the grouping: the fans
    /// are disjoint (each half-facet is paired with one other, so each
    /// cell follows at most one), so every edge's slots are one fan and
    /// the slots before its first belong to other edges; ids follow first
    /// slots, a closed fan starts at its first slot (the grouping's first
    /// item) and an open one at the cell whose entry facet is unpaired
    /// (the grouping's only start).
    pub(super) fn walk_fans(
        &mut self,
        shape: &Shape,
        cells: &[VertexId],
        across: &[u32],
        vertex_count: usize,
    ) -> bool {
        match shape.corners {
            4 => self.walk_fans_of::<4>(shape, cells, across, vertex_count),
            8 => self.walk_fans_of::<8>(shape, cells, across, vertex_count),
            _ => false,
        }
    }

    /// [`Connectivity::walk_fans`] for cells of `N` corners.
    fn walk_fans_of<const N: usize>(
        &mut self,
        shape: &Shape,
        cells: &[VertexId],
        across: &[u32],
        vertex_count: usize,
    ) -> bool {
        let (epc, fpc) = (shape.edges.len(), shape.facets.len());
        let slots = cells.len() / N * epc;
        if epc > MAX_EDGES || slots > u32::MAX as usize {
            return false;
        }
        let corners = |c: usize| -> &[VertexId; N] {
            <&[VertexId; N]>::try_from(&cells[c * N..c * N + N]).expect("N corners")
        };
        let tables = Tables::<N>::of(shape);
        let cell_facets = &self.cell_facets;
        let mut cell_edges = vec![u32::MAX; slots];
        // Edges are about a sixth of the slots of a tet mesh, a quarter of
        // a hex mesh's.
        let mut edge_vertices: Vec<[VertexId; 2]> = Vec::with_capacity(slots / 4);
        let mut fan_offsets: Vec<u32> = Vec::with_capacity(slots / 4 + 1);
        fan_offsets.push(0);
        let mut fan_cells: Vec<CellId> = Vec::with_capacity(slots);
        let mut fan_facets = Vec::with_capacity(slots + slots / 4);
        let mut edge_boundary: Vec<bool> = Vec::with_capacity(slots / 4);
        let (mut ahead, mut behind): (Vec<Step>, Vec<Step>) = (Vec::new(), Vec::new());
        for first in 0..slots {
            if cell_edges[first] != u32::MAX {
                continue;
            }
            let e = edge_vertices.len() as u32;
            let (c, l) = (first / epc, first % epc);
            let [a, b] = shape.edges[l].map(|k| corners(c)[k]);
            let (lo, hi) = (a.min(b), a.max(b));
            cell_edges[first] = e;
            ahead.clear();
            behind.clear();
            let start = Step {
                cell: c,
                edge: l,
                forward: a == lo,
            };
            ahead.push(start);
            // Turn forward (leaving each cell by its exit facet) until the
            // fan closes at its first cell or leaves through the boundary,
            // then, when open, backward from the first cell.
            let mut closed = false;
            for (fan, side) in [(&mut ahead, 1), (&mut behind, 0)] {
                if side == 0 && closed {
                    break;
                }
                let mut at = start;
                loop {
                    let h = at.cell * fpc + tables.facets(at)[side];
                    let beyond = across[h];
                    if beyond == NO_CELL {
                        break;
                    }
                    if across[beyond as usize] as usize != h {
                        return false;
                    }
                    let (cell, local) = (beyond as usize / fpc, beyond as usize % fpc);
                    let Some(next) = tables.step_in(corners(cell), cell, lo, hi) else {
                        return false;
                    };
                    if tables.facets(next)[1 - side] != local {
                        return false;
                    }
                    let slot = cell * epc + next.edge;
                    if slot == first {
                        closed = true;
                        break;
                    }
                    if cell_edges[slot] != u32::MAX {
                        return false;
                    }
                    cell_edges[slot] = e;
                    fan.push(next);
                    at = next;
                }
            }
            for step in behind.iter().rev().chain(&ahead) {
                fan_cells.push(CellId::new(step.cell));
                fan_facets.push(cell_facets[step.cell * fpc + tables.facets(*step)[0]]);
            }
            if !closed {
                let last = ahead[ahead.len() - 1];
                fan_facets.push(cell_facets[last.cell * fpc + tables.facets(last)[1]]);
            }
            fan_offsets.push(fan_cells.len() as u32);
            edge_boundary.push(!closed);
            edge_vertices.push([lo, hi]);
        }
        if joins_twice(&edge_vertices, vertex_count) {
            return false;
        }
        fan_facets.shrink_to_fit();
        self.cell_edges = cell_edges.into_iter().map(EdgeId).collect();
        self.edge_vertices = edge_vertices;
        self.fan_offsets = fan_offsets;
        self.fan_cells = fan_cells;
        self.fan_facets = fan_facets;
        self.boundary_rank = RankedBits::from_bools(&edge_boundary);
        self.edge_boundary = edge_boundary;
        true
    }
}

/// True when two of `edges` (vertex pairs, lower first) join the same two
/// vertices: the pairs grouped by their lower vertex, each group's higher
/// vertices marked.
fn joins_twice(edges: &[[VertexId; 2]], vertex_count: usize) -> bool {
    let mut start = vec![0u32; vertex_count + 1];
    for [lo, _] in edges {
        start[lo.index() + 1] += 1;
    }
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    let mut highs = vec![0u32; edges.len()];
    let mut fill = start.clone();
    for [lo, hi] in edges {
        highs[fill[lo.index()] as usize] = hi.0;
        fill[lo.index()] += 1;
    }
    drop(fill);
    // Per vertex, the last lower vertex it was seen with as the higher.
    let mut seen = vec![u32::MAX; vertex_count];
    for v in 0..vertex_count {
        for &w in &highs[start[v] as usize..start[v + 1] as usize] {
            if seen[w as usize] == v as u32 {
                return true;
            }
            seen[w as usize] = v as u32;
        }
    }
    false
}

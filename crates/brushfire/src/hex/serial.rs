//! Sparse serial construction on a hex mesh (paper Sec. 4.2 remark,
//! supplement part A; the design notes' §3): the fire sources are taken one
//! at a time and each is traced to exhaustion; a source is skipped unless it
//! is necessary to keep every sector at its singular edge at 180° or less.

use std::collections::VecDeque;

use super::mesh::HexMesh;
use crate::cells::CellMesh;
use crate::exact::Rational;
use crate::fire::serial::{necessary, source_order, SerialCount};
use crate::ids::{EdgeId, FacetId};
use crate::walls::Walls;

impl HexMesh {
    /// The sparse serial motorcycle fire: sources in canonical order
    /// (singular edges by rank, then the facets around each in
    /// [`source_order`] by rank),
    /// each traced to exhaustion (Alg. 1's spread with its `alive` rule)
    /// unless burnt already or not [`necessary`] (§3.2). Boundary facets count as
    /// burnt from the start and are tagged at the end.
    pub(crate) fn burn_serial(&self) -> (Walls, SerialCount) {
        let canonical = self.canonical();
        let facet_rank = |f: FacetId| canonical.facet_rank[f.index()];
        let mut walls = Walls::new(self.facet_count());
        let mut tags_at_edge = vec![0u8; self.edge_count()];
        let mut edges: Vec<EdgeId> = (0..self.edge_count())
            .map(EdgeId::new)
            .filter(|&e| self.is_singular(e))
            .collect();
        edges.sort_unstable_by_key(|e| canonical.edge_rank[e.index()]);
        let inner = |f: FacetId| self.facet_half_facets(f)[1].is_some();
        let mut count = SerialCount::default();
        let mut queue: VecDeque<(EdgeId, FacetId, u32)> = VecDeque::new();
        let mut pushes: Vec<(EdgeId, FacetId)> = Vec::new();
        for e in edges {
            let fan = self.edge_fan(e);
            let (n, open) = (fan.facets.len(), fan.is_boundary());
            for i in source_order(n, open, |i| facet_rank(fan.facets[i])) {
                let f = fan.facets[i];
                if !inner(f) {
                    continue;
                }
                let burnt = |g: FacetId| !inner(g) || walls.is_tagged(g);
                let needed = || necessary(n, open, i, |j| burnt(fan.facets[j]));
                if !count.take(walls.is_tagged(f), needed) {
                    continue;
                }
                queue.push_back((e, f, 0));
                while let Some((at, g, d)) = queue.pop_front() {
                    let alive = self.is_singular(at) || tags_at_edge[at.index()] <= 2;
                    if walls.is_tagged(g) || !alive {
                        continue;
                    }
                    walls.burn(g, Rational::from_int(i64::from(d)));
                    for &x in self.facet_edges(g).iter() {
                        tags_at_edge[x.index()] = tags_at_edge[x.index()].saturating_add(1);
                    }
                    for &next in self.facet_edges(g).iter() {
                        if next != at && self.is_regular_interior(next) {
                            let opp = self.opposite_facet(next, g);
                            if !walls.is_tagged(opp) {
                                pushes.push((next, opp));
                            }
                        }
                    }
                    pushes.sort_unstable_by_key(|&(_, h)| facet_rank(h));
                    queue.extend(pushes.drain(..).map(|(x, h)| (x, h, d + 1)));
                }
            }
        }
        walls.tag_boundary(self);
        (walls, count)
    }
}

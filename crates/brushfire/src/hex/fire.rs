//! The brush fire on a hexahedral mesh (paper Alg. 1), and the confined fire
//! that cuts a toroidal block (Sec. 5.3).

use std::collections::VecDeque;

use super::mesh::HexMesh;
use crate::cells::CellMesh;
use crate::exact::Rational;
use crate::fire::{chain_keys, longest_chains_first, FireRule, Fronts, Ignition};
use crate::ids::{EdgeId, FacetId};
use crate::walls::Walls;

impl HexMesh {
    /// True for an interior edge with four hexes.
    pub(super) fn is_regular_interior(&self, e: EdgeId) -> bool {
        !self.conn.edge_boundary[e.index()] && !self.edge_singular[e.index()]
    }

    /// The facet across regular interior edge `e` from `f`, in the same sheet.
    pub(super) fn opposite_facet(&self, e: EdgeId, f: FacetId) -> FacetId {
        let fan = self.edge_fan(e);
        let i = fan
            .facets
            .iter()
            .position(|&g| g == f)
            .expect("facet at edge");
        fan.facets[(i + 2) % 4]
    }

    /// Run the fire from every singular edge (paper Alg. 1). Entries are
    /// processed in order of distance, ties in order of insertion: a FIFO
    /// queue, since every push is one step farther than the entry that made
    /// it. Insertion follows the mesh's canonical order, not its numbering:
    /// singular edges by rank (in reverse for [`Ignition::Reverse`]), the
    /// facets one entry pushes by rank ([`Ignition::LongestFirst`]: chain
    /// by chain, the longest first). With [`Ignition::Delayed`], each
    /// chain of singular edges starts that many layers late (keyed by its
    /// lowest edge rank). Boundary facets are tagged at the end.
    pub fn burn(&self, rule: FireRule, ignition: Ignition) -> Walls {
        let canonical = self.canonical();
        let facet_rank = |f: FacetId| canonical.facet_rank[f.index()];
        let mut walls = Walls::new(self.facet_count());
        let mut tags_at_edge = vec![0u8; self.edge_count()];
        let mut queue: Fronts<(EdgeId, FacetId)> = Fronts::default();
        let mut sources: Vec<EdgeId> = (0..self.edge_count())
            .map(EdgeId::new)
            .filter(|&e| self.is_singular(e))
            .collect();
        sources.sort_unstable_by_key(|e| canonical.edge_rank[e.index()]);
        if ignition.is_reversed() {
            sources.reverse();
        }
        let ends: Vec<[u32; 2]> = (sources.iter())
            .map(|&e| self.edge_vertices(e).map(|v| v.0))
            .collect();
        let mut chains = chain_keys(&ends, |i| canonical.edge_rank[sources[i].index()]);
        if ignition == Ignition::LongestFirst {
            let order = longest_chains_first(&chains);
            sources = order.iter().map(|&i| sources[i]).collect();
            chains = order.iter().map(|&i| chains[i]).collect();
        }
        let mut pushes: Vec<(EdgeId, FacetId)> = Vec::new();
        for (e, chain) in sources.into_iter().zip(chains) {
            let delay = ignition.delay(u64::from(chain)) as u32;
            pushes.extend(
                self.edge_fan(e)
                    .facets
                    .iter()
                    .filter(|&&f| self.facet_half_facets(f)[1].is_some())
                    .map(|&f| (e, f)),
            );
            pushes.sort_unstable_by_key(|&(_, f)| facet_rank(f));
            for push in pushes.drain(..) {
                queue.push(delay, push);
            }
        }
        while let Some((d, (e, f))) = queue.pop() {
            if walls.is_tagged(f) {
                continue;
            }
            let alive = self.is_singular(e) || tags_at_edge[e.index()] <= 2;
            if rule == FireRule::Motorcycle && !alive {
                continue;
            }
            walls.burn(f, Rational::from_int(d as i64));
            for &g in self.facet_edges(f).iter() {
                tags_at_edge[g.index()] = tags_at_edge[g.index()].saturating_add(1);
            }
            for &next in self.facet_edges(f).iter() {
                if next == e || !self.is_regular_interior(next) {
                    continue;
                }
                let opp = self.opposite_facet(next, f);
                if !walls.is_tagged(opp) {
                    pushes.push((next, opp));
                }
            }
            pushes.sort_unstable_by_key(|&(_, g)| facet_rank(g));
            for push in pushes.drain(..) {
                queue.push(d + 1, push);
            }
        }
        walls.tag_boundary(self);
        walls
    }

    /// Burn the iso-plane through `seed` inside its block: spread across
    /// edges that touch no wall, so the fire stays within the block and ends
    /// on its faces. Where the plane meets a flat wall (an edge with two
    /// opposite wall facets) and `may_cross` accepts the facet beyond, the
    /// cut goes on through the wall. Returns the facets burnt.
    pub fn burn_cut(
        &self,
        walls: &mut Walls,
        seed: FacetId,
        may_cross: impl Fn(FacetId) -> bool,
    ) -> Vec<FacetId> {
        // Edges are judged against the walls before the cut, so the cut's
        // own facets do not stop it.
        let mut queue = VecDeque::from([seed]);
        let mut cut: Vec<FacetId> = Vec::new();
        let mut in_cut = std::collections::HashSet::from([seed]);
        while let Some(f) = queue.pop_front() {
            cut.push(f);
            for &e in self.facet_edges(f).iter() {
                if !self.is_regular_interior(e) {
                    continue;
                }
                let fan = self.edge_fan(e);
                let i = fan
                    .facets
                    .iter()
                    .position(|&g| g == f)
                    .expect("facet at edge");
                let opp = fan.facets[(i + 2) % 4];
                let wall_count = fan.facets.iter().filter(|&&g| walls.is_tagged(g)).count();
                let flat_wall = wall_count == 2
                    && walls.is_tagged(fan.facets[(i + 1) % 4])
                    && walls.is_tagged(fan.facets[(i + 3) % 4]);
                let go = wall_count == 0 || (flat_wall && !walls.is_tagged(opp) && may_cross(opp));
                if go && in_cut.insert(opp) {
                    queue.push_back(opp);
                }
            }
        }
        for &f in &cut {
            walls.burn_cut(f);
        }
        cut
    }
}

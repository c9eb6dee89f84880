//! Sparse serial construction on a hex mesh (paper Sec. 4.2 remark,
//! supplement part A; the design notes' §3): the fire sources are taken one
//! at a time and each is traced to exhaustion; a source is skipped unless it
//! is necessary to keep every sector at its singular edge at 180° or less.

use std::collections::VecDeque;

use super::mesh::HexMesh;
use crate::cells::{CellMesh, EdgeFan};
use crate::exact::Rational;
use crate::ids::{EdgeId, FacetId};
use crate::walls::Walls;

/// What a sparse serial fire did with its sources.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SerialCount {
    /// Sources (singular edge, inner facet at it) in all.
    pub sources: usize,
    /// Sources traced.
    pub traced: usize,
    /// Sources skipped as not necessary.
    pub skipped: usize,
    /// Sources already burnt by an earlier fire when their turn came.
    pub burnt: usize,
}

/// `necessary(f_i)` over the facets around a singular edge (§3.2): with
/// `b(k)` the burnt status of the facet `k` steps from `f_i` (cyclic around
/// an inner edge; around a boundary edge the boundary facets, and anything
/// beyond them, count as burnt), true iff both neighbours are unburnt, or
/// one neighbour is burnt and the facet two steps the other way is burnt
/// while the neighbour between is not.
pub(crate) fn necessary(fan: &EdgeFan, i: usize, burnt: impl Fn(FacetId) -> bool) -> bool {
    let n = fan.facets.len() as isize;
    let open = fan.is_boundary();
    let b = |k: isize| {
        let j = i as isize + k;
        if open && (j < 0 || j >= n) {
            return true;
        }
        burnt(fan.facets[j.rem_euclid(n) as usize])
    };
    (!b(-1) && !b(1)) || (b(-1) && b(2) && !b(1)) || (b(1) && b(-2) && !b(-1))
}

impl HexMesh {
    /// The sparse serial motorcycle fire: sources in canonical order
    /// (singular edges by rank, then the facets around each in fan order),
    /// each traced to exhaustion (Alg. 1's spread with its `alive` rule)
    /// unless burnt already or not [`necessary`]. Boundary facets count as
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
            for (i, &f) in fan.facets.iter().enumerate() {
                if !inner(f) {
                    continue;
                }
                count.sources += 1;
                if walls.is_tagged(f) {
                    count.burnt += 1;
                    continue;
                }
                if !necessary(&fan, i, |g| !inner(g) || walls.is_tagged(g)) {
                    count.skipped += 1;
                    continue;
                }
                count.traced += 1;
                queue.push_back((e, f, 0));
                while let Some((at, g, d)) = queue.pop_front() {
                    let alive = self.is_singular(at) || tags_at_edge[at.index()] <= 2;
                    if walls.is_tagged(g) || !alive {
                        continue;
                    }
                    walls.burn(g, Rational::from_int(i64::from(d)));
                    for &x in self.facet_edges(g) {
                        tags_at_edge[x.index()] = tags_at_edge[x.index()].saturating_add(1);
                    }
                    for &next in self.facet_edges(g) {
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

#[cfg(test)]
mod tests {
    use crate::generate::{self, Layout};
    use crate::{run, Options};

    /// The serial run of `layout`: validated (the pipeline's validator and
    /// the invariants), every sector at most 180°; returns the raw and
    /// reduced block counts and what the fire did with its sources.
    fn serial(layout: &Layout) -> ([usize; 3], super::SerialCount) {
        let input = layout.input(2).unwrap();
        let options = Options {
            serial: true,
            ..Options::default()
        };
        let c = run(&input, &options).unwrap();
        c.check_invariants(false).unwrap();
        for m in [c.raw(), c.mc_plus(), c.mc()] {
            assert!(crate::validate(&m).is_valid(), "{:?} invalid", m.which());
        }
        let raw = c.raw().complex();
        for arc in raw.arcs.iter().filter(|a| a.singular) {
            assert!(
                arc.sectors.iter().all(|s| s.quarter_turns <= 2),
                "{:?}",
                arc.sectors
            );
        }
        let count = layout.hex_mesh(2).unwrap().burn_serial().1;
        let blocks = [raw, c.mc_plus().complex(), c.mc().complex()].map(|x| x.block_count());
        (blocks, count)
    }

    #[test]
    fn valence_three_keeps_two_walls() {
        let (blocks, count) = serial(&generate::wedges(3, 1));
        // Two sources traced per curve; the third, between two burnt ones,
        // skipped: sectors of 90° and 180°, two blocks.
        assert_eq!(blocks[0], 2);
        assert!(count.skipped > 0 && count.traced > 0, "{count:?}");
    }

    #[test]
    fn valence_five_keeps_three_walls() {
        let (blocks, count) = serial(&generate::wedges(5, 1));
        // f0, f2, f3 traced; f1 and f4 skipped: sectors of 180°, 90°, 180°.
        assert_eq!(blocks[0], 3);
        assert!(count.skipped >= 2, "{count:?}");
    }

    #[test]
    fn concave_boundary_edge_traces_one_wall() {
        let (blocks, count) = serial(&generate::l_shape());
        // The first facet at the 270° edge is needed, the second is not.
        assert_eq!(blocks[0], 2);
        assert!(count.skipped > 0, "{count:?}");
        let (stairs, _) = serial(&generate::staircase());
        assert!(stairs[0] >= 1);
    }

    #[test]
    fn the_rule_on_hand_cases() {
        use crate::cells::EdgeFan;
        use crate::ids::{CellId, FacetId};
        let facets: Vec<FacetId> = (0..5).map(FacetId::new).collect();
        let cells: Vec<CellId> = (0..5).map(CellId::new).collect();
        let fan = EdgeFan {
            facets: &facets,
            cells: &cells,
        };
        let burnt = |set: &'static [usize]| move |f: FacetId| set.contains(&f.index());
        assert!(super::necessary(&fan, 0, burnt(&[])));
        assert!(!super::necessary(&fan, 1, burnt(&[0])));
        assert!(super::necessary(&fan, 1, burnt(&[0, 3])));
        assert!(!super::necessary(&fan, 4, burnt(&[0, 3])));
        // A boundary fan: s, f1, f2, s (a 270° edge).
        let open: Vec<FacetId> = (0..4).map(FacetId::new).collect();
        let fan = EdgeFan {
            facets: &open,
            cells: &cells[..3],
        };
        assert!(super::necessary(&fan, 1, burnt(&[0, 3])));
        assert!(!super::necessary(&fan, 2, burnt(&[0, 1, 3])));
    }
}

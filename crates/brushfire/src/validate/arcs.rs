//! Validation of arc edges, block edges and corners, arcs and nodes.

use super::{Report, Violation};
use crate::cells::{CellMesh, EdgeFan};
use crate::complex::Complex;
use crate::ids::{ArcId, BlockId, EdgeId, FacetId, NodeId, VertexId, WallId};
use crate::sparse::Bits;

/// What is around an edge: its walls (in fan order) and sectors
/// (block, quarter turns), from the complex's facet map. Kept between edges
/// to reuse its memory.
#[derive(Default)]
struct Around {
    tagged: Vec<usize>,
    walls: Vec<WallId>,
    sectors: Vec<(BlockId, u32)>,
}

impl Around {
    /// Read what is around `e`.
    fn read<M: CellMesh>(&mut self, mesh: &M, c: &Complex, e: EdgeId) {
        let fan = mesh.edge_fan(e);
        self.read_walls(&fan, c);
        self.read_sectors(mesh, &fan, c, e);
    }

    /// Read the sectors around `e` (whose fan is `fan`), after
    /// [`Around::read_walls`].
    fn read_sectors<M: CellMesh>(&mut self, mesh: &M, fan: &EdgeFan, c: &Complex, e: EdgeId) {
        let Around {
            tagged, sectors, ..
        } = self;
        sectors.extend(fan.sectors(tagged).map(|(a, cells)| {
            let block = c.cell_block[fan.cells[a].index()];
            (block, mesh.sector_quarter_turns(e, a, cells))
        }));
    }

    /// Read the walls around an edge whose fan is `fan`, and no sectors.
    fn read_walls(&mut self, fan: &EdgeFan, c: &Complex) {
        let Around {
            tagged,
            walls,
            sectors,
        } = self;
        tagged.clear();
        walls.clear();
        sectors.clear();
        for (i, f) in fan.facets.iter().enumerate() {
            if let Some(w) = c.facet_wall.get(f.index()) {
                tagged.push(i);
                walls.push(w);
            }
        }
    }
}

/// Arc edges are exactly the singular, feature, branching and bent ones; block
/// edges and corners are on arcs and nodes.
///
/// An edge of no wall facet (most edges, inside blocks) needs no walk
/// around its fan: it has no walls around it ([`check_bare_edge`]).
pub(super) fn check_edges<M: CellMesh>(mesh: &M, c: &Complex, r: &mut Report) {
    let mut walled = Bits::zeros(mesh.edge_count());
    for (f, _) in c.facet_wall.iter() {
        for e in mesh.facet_edges(FacetId::new(f)).iter() {
            walled.set(e.index());
        }
    }
    super::in_chunks(
        r,
        mesh.edge_count(),
        super::chunk(mesh.edge_count()),
        Around::default,
        |around, e, r| {
            if walled.get(e) {
                check_edge(mesh, c, EdgeId::new(e), around, r);
            } else {
                check_bare_edge(mesh, c, EdgeId::new(e), r);
            }
        },
    );
}

/// [`check_edge`] for an edge with no wall around it: never an arc edge,
/// and not singular (a singular edge would lie inside a block).
fn check_bare_edge<M: CellMesh>(mesh: &M, c: &Complex, e: EdgeId, r: &mut Report) {
    let singular = mesh.is_singular(e);
    if singular {
        r.fail(Violation::SingularEdgeInsideBlock { edge: e });
    }
    let arc = c.edge_arc.get(e.index());
    if arc.is_some() {
        r.fail(Violation::ArcMembership {
            edge: e,
            arc,
            expected: false,
        });
    }
    check_singular_arc(c, e, singular, arc, r);
}

/// Edge `e`: an arc edge exactly when singular, a feature, branching or
/// bent; never an open wall end nor a singular edge inside a block.
fn check_edge<M: CellMesh>(mesh: &M, c: &Complex, e: EdgeId, around: &mut Around, r: &mut Report) {
    let singular = mesh.is_singular(e);
    // Feature edges are arcs wherever walls meet them, as in discovery.
    let special = singular || mesh.is_feature_edge(e);
    // Between two walls at an edge that is not special, only whether the
    // sectors are half turns matters (the mesh may know without counting),
    // and the first tells: the fan spans four quarter turns inside the mesh
    // (two, in one sector, on its boundary).
    let fan = mesh.edge_fan(e);
    around.read_walls(&fan, c);
    let bent = if !special && around.walls.len() == 2 {
        fan.sectors(&around.tagged)
            .next()
            .is_some_and(|(a, cells)| !mesh.regular_sector_is_flat(e, a, cells))
    } else {
        around.read_sectors(mesh, &fan, c, e);
        around.sectors.iter().any(|s| s.1 != 2)
    };
    let walls = &around.walls;
    if walls.len() == 1 {
        r.fail(Violation::OpenWallEnd { edge: e });
    }
    if walls.is_empty() && singular {
        r.fail(Violation::SingularEdgeInsideBlock { edge: e });
    }
    let expected = !walls.is_empty() && (special || walls.len() >= 3 || bent);
    let arc = c.edge_arc.get(e.index());
    if expected != arc.is_some() {
        r.fail(Violation::ArcMembership {
            edge: e,
            arc,
            expected,
        });
    }
    check_singular_arc(c, e, singular, arc, r);
}

/// A singular edge `e` on an arc (`arc`) must be on a singular one.
fn check_singular_arc(c: &Complex, e: EdgeId, singular: bool, arc: Option<ArcId>, r: &mut Report) {
    if singular {
        if let Some(a) = arc {
            if !c.arcs[a.index()].singular {
                r.fail(Violation::SingularEdgeOnRegularArc { edge: e, arc: a });
            }
        }
    }
}

fn other_end(ends: [VertexId; 2], v: VertexId) -> Option<VertexId> {
    if ends[0] == v {
        Some(ends[1])
    } else if ends[1] == v {
        Some(ends[0])
    } else {
        None
    }
}

/// The most arcs a parallel task of [`check_arcs`] takes.
const ARC_CHUNK: usize = 1 << 10;

/// About what [`check_arc`] spends on an arc, in instructions: its edges'
/// surroundings compared along it (thousands; see [`crate::par`]).
const ARC_COST: usize = 5_000;

/// An arc's walls and sectors, sorted, and what is around one of its edges:
/// [`check_arc`]'s scratch, kept between arcs to reuse its memory.
#[derive(Default)]
struct ArcScratch {
    walls: Vec<WallId>,
    sectors: Vec<(BlockId, u32)>,
    around: Around,
}

/// Arcs are chains between nodes with constant surroundings; nodes are
/// where other than two arc edges meet.
pub(super) fn check_arcs<M: CellMesh>(mesh: &M, c: &Complex, r: &mut Report) {
    super::in_chunks(
        r,
        c.arcs.len(),
        crate::par::per_task(c.arcs.len(), ARC_COST, ARC_CHUNK),
        ArcScratch::default,
        |scratch, a, r| check_arc(mesh, c, ArcId::new(a), scratch, r),
    );
    let mut arc_edges_at = vec![0usize; mesh.vertex_count()];
    for e in 0..mesh.edge_count() {
        if c.edge_arc.get(e).is_some() {
            for v in mesh.edge_vertices(EdgeId::new(e)) {
                arc_edges_at[v.index()] += 1;
            }
        }
    }
    for (n, node) in c.nodes.iter().enumerate() {
        let nid = NodeId::new(n);
        if c.vertex_node.get(node.vertex.index()) != Some(nid) {
            r.fail(Violation::NodeMapping {
                node: nid,
                vertex: node.vertex,
            });
        }
        let closed = node
            .arcs
            .iter()
            .any(|a| c.arcs[a.index()].nodes == [nid, nid]);
        if arc_edges_at[node.vertex.index()] == 2 && !closed {
            r.fail(Violation::TwoArcEdgeNode { node: nid });
        }
    }
    for (v, &count) in arc_edges_at.iter().enumerate() {
        if count != 0 && count != 2 && c.vertex_node.get(v).is_none() {
            r.fail(Violation::MissingNode {
                vertex: VertexId::new(v),
                arc_edges: count,
            });
        }
    }
}

/// Arc `aid`: a chain of its edges from its first node to its second,
/// through no other node, each edge mapped to it and with the arc's walls
/// and sectors around it.
fn check_arc<M: CellMesh>(
    mesh: &M,
    c: &Complex,
    aid: ArcId,
    scratch: &mut ArcScratch,
    r: &mut Report,
) {
    let arc = &c.arcs[aid.index()];
    if arc.edges.is_empty() {
        r.fail(Violation::EmptyArc { arc: aid });
        return;
    }
    let mut at = c.nodes[arc.nodes[0].index()].vertex;
    for (i, &e) in arc.edges.iter().enumerate() {
        if c.edge_arc.get(e.index()) != Some(aid) {
            r.fail(Violation::EdgeMapping {
                edge: e,
                arc: aid,
                mapped: c.edge_arc.get(e.index()),
            });
        }
        let Some(next) = other_end(mesh.edge_vertices(e), at) else {
            r.fail(Violation::BrokenChain { arc: aid, edge: e });
            break;
        };
        at = next;
        if i + 1 < arc.edges.len() && c.vertex_node.get(at.index()).is_some() {
            r.fail(Violation::ArcThroughNode {
                arc: aid,
                vertex: at,
            });
        }
    }
    if at != c.nodes[arc.nodes[1].index()].vertex {
        r.fail(Violation::ArcEnd {
            arc: aid,
            node: arc.nodes[1],
        });
    }
    let ArcScratch {
        walls,
        sectors,
        around,
    } = scratch;
    walls.clear();
    walls.extend_from_slice(&arc.walls);
    sectors.clear();
    sectors.extend(arc.sectors.iter().map(|s| (s.block, s.quarter_turns)));
    walls.sort_unstable();
    sectors.sort_unstable();
    for &e in &arc.edges {
        around.read(mesh, c, e);
        around.walls.sort_unstable();
        around.sectors.sort_unstable();
        if around.walls != *walls || around.sectors != *sectors {
            r.fail(Violation::ArcChanges { arc: aid, edge: e });
            break;
        }
    }
    if arc.singular != arc.edges.iter().any(|&e| mesh.is_singular(e)) {
        r.fail(Violation::SingularFlag { arc: aid });
    }
}

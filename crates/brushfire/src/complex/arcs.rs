//! Arcs as chains of arc edges between nodes, and nodes as the vertices where
//! other than two arc edges meet.

use rayon::prelude::*;

use super::walls::tagged_into;
use super::{Arc, Moved, Node, Sector};
use crate::cells::CellMesh;
use crate::csr::Csr;
use crate::error::InternalError;
use crate::ids::{ArcId, BlockId, EdgeId, NodeId, VertexId, WallId};
use crate::sparse::{Bits, RankedBits, Sparse};
use crate::walls::Walls;

/// Arcs and nodes with the per-element maps into them.
pub(super) struct ArcParts {
    pub arcs: Vec<Arc>,
    pub nodes: Vec<Node>,
    pub edge_arc: Sparse<ArcId>,
    pub vertex_node: Vec<Option<NodeId>>,
}

/// The fewest arcs a parallel task describes: an arc (the fans of its
/// edges walked) costs thousands of instructions (see [`crate::par`]).
const ARC_CHUNK: usize = crate::par::min_len(5_000);

impl Moved<'_> {
    /// The arc of `edges` between `nodes` as the earlier complex describes
    /// it, its walls and blocks renamed, when the earlier complex has an
    /// arc of the same edges in the same order and the first edge's fan,
    /// which [`describe`] reads, has the same tagged facets.
    fn arc(&self, edges: &[EdgeId], nodes: [NodeId; 2]) -> Option<Arc> {
        let e = *edges.first()?;
        if self.touched.get(e.index()) {
            return None;
        }
        let old = &self.earlier.arcs[self.earlier.edge_arc.get(e.index())?.index()];
        if old.edges != edges {
            return None;
        }
        let walls = (old.walls.iter())
            .map(|w| self.new_wall[w.index()])
            .collect::<Option<_>>()?;
        let sectors = (old.sectors.iter())
            .map(|s| Sector {
                block: self.blocks[s.block.index()].0,
                quarter_turns: s.quarter_turns,
            })
            .collect();
        Some(Arc {
            edges: edges.to_vec(),
            nodes,
            walls,
            sectors,
            singular: old.singular,
            feature: old.feature,
            boundary: old.boundary,
        })
    }
}

/// Chain the arc edges (`edge_list`, ascending) into arcs (one after
/// another), then describe each arc (in parallel), reading an unchanged
/// arc's description from `reuse` when given.
pub(super) fn chain<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    edge_list: &[u32],
    facet_wall: &Sparse<WallId>,
    cell_block: &[BlockId],
    singular_vertex: &[bool],
    reuse: Option<&Moved>,
) -> Result<ArcParts, InternalError> {
    let nv = mesh.vertex_count();
    let ends = || {
        edge_list
            .iter()
            .flat_map(|&e| mesh.edge_vertices(EdgeId(e)).map(|v| (v.index(), e)))
    };
    let incident = Csr::build(nv, ends());
    let mut vertex_node = vec![None; nv];
    let mut nodes = Vec::new();
    for v in 0..nv {
        let vid = VertexId::new(v);
        match incident.row(v).len() {
            0 | 2 => {}
            1 => {
                return Err(InternalError::new(
                    "discovery",
                    format!("an arc ends without a node at vertex {vid}"),
                ))
            }
            _ => {
                vertex_node[v] = Some(NodeId::new(nodes.len()));
                nodes.push(Node {
                    vertex: vid,
                    // An arc ends at the node per arc edge there.
                    arcs: Vec::with_capacity(incident.row(v).len()),
                    singular: singular_vertex[v],
                });
            }
        }
    }

    let mut chains = Chains {
        mesh,
        singular_vertex,
        incident: &incident,
        nodes,
        vertex_node,
        on_arc: Bits::zeros(mesh.edge_count()),
        arc_edges: Vec::new(),
        arc_starts: vec![0],
        arc_nodes: Vec::new(),
    };
    for n in 0..chains.nodes.len() {
        let v = chains.nodes[n].vertex;
        for &e in incident.row(v.index()) {
            let e = EdgeId(e);
            if !chains.on_arc.get(e.index()) {
                chains.walk(v, e);
            }
        }
    }
    for &e in edge_list {
        let e = EdgeId(e);
        if !chains.on_arc.get(e.index()) {
            chains.walk(mesh.edge_vertices(e)[0], e);
        }
    }
    let Chains {
        nodes,
        on_arc,
        vertex_node,
        arc_edges,
        arc_starts,
        arc_nodes,
        ..
    } = chains;
    let arcs = (0..arc_nodes.len())
        .into_par_iter()
        .with_min_len(ARC_CHUNK)
        .map_init(Vec::new, |tagged, a| {
            let edges = &arc_edges[arc_starts[a] as usize..arc_starts[a + 1] as usize];
            if let Some(arc) = reuse.and_then(|r| r.arc(edges, arc_nodes[a])) {
                return arc;
            }
            describe(
                mesh,
                walls,
                edges.to_vec(),
                arc_nodes[a],
                facet_wall,
                cell_block,
                tagged,
            )
        })
        .collect();
    // Per arc edge, in edge order: its arc.
    let on_arc = RankedBits::from_bits(&on_arc);
    let mut values = vec![ArcId::new(0); on_arc.count()];
    for (a, run) in arc_starts.windows(2).enumerate() {
        for e in &arc_edges[run[0] as usize..run[1] as usize] {
            values[on_arc.rank(e.index())] = ArcId::new(a);
        }
    }
    Ok(ArcParts {
        arcs,
        nodes,
        edge_arc: Sparse::from_parts(on_arc, values),
        vertex_node,
    })
}

/// The state of chaining arc edges into arcs.
struct Chains<'a, M> {
    mesh: &'a M,
    singular_vertex: &'a [bool],
    incident: &'a Csr,
    nodes: Vec<Node>,
    vertex_node: Vec<Option<NodeId>>,
    /// Per edge, whether an arc holds it yet.
    on_arc: Bits,
    /// The edges of all arcs, arc after arc, in chain order: arc `a` holds
    /// `arc_edges[arc_starts[a]..arc_starts[a + 1]]`.
    arc_edges: Vec<EdgeId>,
    arc_starts: Vec<u32>,
    /// Per arc: its end nodes.
    arc_nodes: Vec<[NodeId; 2]>,
}

impl<M: CellMesh> Chains<'_, M> {
    fn around(&self, v: VertexId) -> impl Iterator<Item = EdgeId> + '_ {
        self.incident.row(v.index()).iter().map(|&e| EdgeId(e))
    }

    fn node_at(&mut self, v: VertexId) -> NodeId {
        if let Some(n) = self.vertex_node[v.index()] {
            return n;
        }
        let n = NodeId::new(self.nodes.len());
        self.nodes.push(Node {
            vertex: v,
            arcs: Vec::with_capacity(2),
            singular: self.singular_vertex[v.index()],
        });
        self.vertex_node[v.index()] = Some(n);
        n
    }

    /// Follow arc edges from vertex `from` along `first` to the next node.
    /// A closed chain without a node gets one at `from`.
    fn walk(&mut self, from: VertexId, first: EdgeId) {
        let id = ArcId::new(self.arc_nodes.len());
        let start = self.arc_edges.len();
        self.arc_edges.push(first);
        self.on_arc.set(first.index());
        let mut last = first;
        let mut at = other_end(self.mesh, first, from);
        while self.vertex_node[at.index()].is_none() {
            let next = self.around(at).find(|&e| e != last).expect("two arc edges");
            if self.on_arc.get(next.index()) {
                break;
            }
            self.on_arc.set(next.index());
            self.arc_edges.push(next);
            last = next;
            at = other_end(self.mesh, next, at);
        }
        let begin = self.node_at(from);
        let end = self.vertex_node[at.index()].unwrap_or(begin);
        self.nodes[begin.index()].arcs.push(id);
        if end != begin || self.arc_edges.len() - start > 1 {
            self.nodes[end.index()].arcs.push(id);
        }
        self.arc_starts.push(self.arc_edges.len() as u32);
        self.arc_nodes.push([begin, end]);
    }
}

fn other_end<M: CellMesh>(mesh: &M, e: EdgeId, v: VertexId) -> VertexId {
    let [a, b] = mesh.edge_vertices(e);
    if a == v {
        b
    } else {
        a
    }
}

/// An arc's walls and sectors, read off its first edge's fan (`tagged` a
/// scratch buffer).
fn describe<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    edges: Vec<EdgeId>,
    nodes: [NodeId; 2],
    facet_wall: &Sparse<WallId>,
    cell_block: &[BlockId],
    tagged: &mut Vec<usize>,
) -> Arc {
    let e = edges[0];
    let fan = mesh.edge_fan(e);
    tagged_into(&fan, walls, tagged);
    let tagged = &tagged[..];
    let walls_around = tagged
        .iter()
        .map(|&p| (facet_wall.get(fan.facets[p].index())).expect("tagged facets have walls"))
        .collect();
    let sectors_around = fan
        .sectors(tagged)
        .map(|(first, count)| Sector {
            block: cell_block[fan.cells[first].index()],
            quarter_turns: mesh.sector_quarter_turns(e, first, count),
        })
        .collect();
    Arc {
        singular: edges.iter().any(|&e| mesh.is_singular(e)),
        feature: edges.iter().any(|&e| mesh.is_feature_edge(e)),
        boundary: fan.is_boundary(),
        edges,
        nodes,
        walls: walls_around,
        sectors: sectors_around,
    }
}

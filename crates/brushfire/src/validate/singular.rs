//! Singularities on block edges: what the raw complex, the MC⁺ and the base
//! complex keep and the MC may give up (paper Sec. 4.2: singularities lie only
//! at block edges, not in the interior of block facets).

use super::corners::{corner_bounds, Bound};
use super::{Report, Violation};
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::ids::{ArcId, CellId, NodeId};

/// Every singular arc is an edge of each block around it (every sector one
/// quarter turn), and every singular node lies on an edge of each block
/// around it (at least two of its coordinates on the box's bounds).
pub(super) fn check_on_block_edges<M: CellMesh>(mesh: &M, c: &Complex, r: &mut Report) {
    for (a, arc) in c.arcs.iter().enumerate() {
        if !arc.singular {
            continue;
        }
        if let Some(s) = arc.sectors.iter().find(|s| s.quarter_turns != 1) {
            r.fail(Violation::SingularArcOffBlockEdge {
                arc: ArcId::new(a),
                block: s.block,
                quarter_turns: s.quarter_turns,
            });
        }
    }
    let mut singular_node = vec![None; mesh.vertex_count()];
    for (n, node) in c.nodes.iter().enumerate() {
        if node.singular {
            singular_node[node.vertex.index()] = Some(NodeId::new(n));
        }
    }
    if singular_node.iter().all(Option::is_none) {
        return;
    }
    let singular_node = &singular_node;
    super::in_chunks(
        r,
        mesh.cell_count(),
        super::chunk(mesh.cell_count()),
        || (),
        |_, cell, r| {
            let id = CellId::new(cell);
            let vertices = mesh.cell_vertices(id);
            if !vertices.iter().any(|v| singular_node[v.index()].is_some()) {
                return;
            }
            let block = c.cell_block[cell];
            let Some(dims) = c.blocks.get(block.index()).map(|b| &b.dims) else {
                return; // reported by the cell checks
            };
            let Ok(bounds) = corner_bounds(mesh, &c.cell_chart, id, dims) else {
                return; // reported by the cell checks
            };
            for (k, v) in vertices.iter().enumerate() {
                let Some(node) = singular_node[v.index()] else {
                    continue;
                };
                let on = bounds[k].iter().filter(|&&b| b != Bound::Inside).count();
                if on < 2 {
                    r.fail(Violation::SingularNodeOffBlockEdge {
                        node,
                        block,
                        bounds: on,
                    });
                }
            }
        },
    );
}

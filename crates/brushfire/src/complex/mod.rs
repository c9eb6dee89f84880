//! The block complex: blocks, walls, arcs and nodes with their incidences,
//! embedded in a cell mesh through per-element id maps.
//!
//! The same type holds the base complex, the raw motorcycle complex and their
//! reductions, for hexahedral and tetrahedral input alike.

mod arcs;
mod blocks;
mod carry;
mod charts;
mod discover;
mod grid_blocks;
mod merge;
mod union_find;
mod walls;

use carry::Moved;
pub(crate) use charts::CellCharts;
pub use discover::{discover, rediscover, Discovered, ToroidalBlock};

use crate::cells::CellMesh;
use crate::exact::Rational;
use crate::frame::{Dir, Rotation};
use crate::ids::{ArcId, BlockId, EdgeId, FacetId, NodeId, VertexId, WallId};

/// A facet for messages: its id and its vertices.
fn facet_name<M: CellMesh>(mesh: &M, f: FacetId) -> String {
    let vs: Vec<String> = mesh
        .facet_vertices(f)
        .iter()
        .map(|v| v.to_string())
        .collect();
    format!("{f} ({})", vs.join(" "))
}

/// An edge for messages: its id and its vertices.
fn edge_name<M: CellMesh>(mesh: &M, e: EdgeId) -> String {
    let [a, b] = mesh.edge_vertices(e);
    format!("{e} ({a} {b})")
}

/// One side of a wall: the wall and 0 or 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct WallSide {
    /// The wall.
    pub wall: WallId,
    /// Which side (0 or 1).
    pub side: u8,
}

/// A face of a block: the block and the outward normal of the face in the
/// block's chart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct BlockFace {
    /// The block.
    pub block: BlockId,
    /// The face's outward normal.
    pub face: Dir,
}

/// A cuboid block: a regular region of the mesh, a box `[0, dims]` in its chart.
#[derive(Clone, Debug)]
pub struct Block {
    /// Extent along u, v and w in the parametrization.
    pub dims: [Rational; 3],
    /// Number of cells.
    pub cell_count: usize,
    /// The wall sides on each of the six faces, indexed by [`Dir::index`].
    pub faces: [Vec<WallSide>; 6],
}

impl Block {
    /// The wall sides on face `d`.
    pub fn face(&self, d: Dir) -> &[WallSide] {
        &self.faces[d.index()]
    }

    /// True when some wall has this block on both sides.
    pub fn is_self_adjacent(&self, walls: &[Wall]) -> bool {
        self.faces.iter().flatten().any(|ws| {
            let w = &walls[ws.wall.index()];
            matches!(w.sides, [Some(a), Some(b)] if a.block == b.block)
        })
    }
}

/// A wall (patch): a maximal connected piece of burnt surface between arcs.
#[derive(Clone, Debug)]
pub struct Wall {
    /// Its facets, in increasing id order.
    pub facets: Vec<FacetId>,
    /// The block face on each side; side 1 is `None` for a boundary wall.
    pub sides: [Option<BlockFace>; 2],
    /// The rotation from the chart of side 1's block to that of side 0's.
    pub side_rotation: Rotation,
    /// The smallest fire distance over its facets.
    pub distance: Rational,
    /// The largest fire distance over its facets: how far its fire spread.
    pub reach: Rational,
    /// Its parametric area.
    pub area: Rational,
    /// True when it touches a singular arc or a singular node (a node where
    /// other than 0 or 2 singular edges meet, convex boundary edges not
    /// counted): such walls stay in the MC⁺.
    pub touches_singularity: bool,
    /// True when a singular arc bounds it (MC3D's rule for the MC⁺, which
    /// does not look at nodes).
    pub touches_singular_arc: bool,
    /// True when it holds a feature facet or touches a feature edge or
    /// vertex: such walls are never removed (as MC3D preserves features).
    pub feature: bool,
    /// The arcs on its boundary.
    pub arcs: Vec<ArcId>,
}

impl Wall {
    /// True for a wall on the mesh boundary.
    pub fn is_boundary(&self) -> bool {
        self.sides[1].is_none()
    }
}

/// The cells between two consecutive walls around an arc.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sector {
    /// The block the sector lies in.
    pub block: BlockId,
    /// Its parametric angle in quarter turns: 1 where the arc is an edge of
    /// the block, 2 where the arc lies inside a face of the block.
    pub quarter_turns: u32,
}

/// An arc: a chain of mesh edges where walls meet, between two nodes.
#[derive(Clone, Debug)]
pub struct Arc {
    /// Its edges, in order from `nodes[0]` to `nodes[1]`.
    pub edges: Vec<EdgeId>,
    /// Its end nodes (equal for a closed arc).
    pub nodes: [NodeId; 2],
    /// The walls around it, in cyclic order.
    pub walls: Vec<WallId>,
    /// The sectors between consecutive walls, in the same order.
    pub sectors: Vec<Sector>,
    /// True when it contains singular edges.
    pub singular: bool,
    /// True when it contains feature edges (it never disappears in reduction).
    pub feature: bool,
    /// True when it lies on the mesh boundary.
    pub boundary: bool,
}

impl Arc {
    /// True for a T-arc: some incident block is flat along it (the arc lies
    /// inside one of that block's faces).
    pub fn is_t_arc(&self) -> bool {
        self.sectors.iter().any(|s| s.quarter_turns == 2)
    }
}

/// A node: a vertex where three or more arc edges meet.
#[derive(Clone, Debug)]
pub struct Node {
    /// The mesh vertex.
    pub vertex: VertexId,
    /// The arcs that end here.
    pub arcs: Vec<ArcId>,
    /// True when other than 0 or 2 singular edges meet here, not counting
    /// convex boundary edges.
    pub singular: bool,
}

/// A complex of cuboid blocks over a cell mesh: blocks (each a box
/// `[0, dims]` in its own chart), the walls between them, the arcs where
/// walls meet, and the nodes where arcs meet, with per-element maps from
/// the mesh.
///
/// ```
/// use brushfire::{generate, run, Options};
///
/// // Three wedges around an edge of valence 3, each refined into 2 × 2 × 2.
/// let complexes = run(&generate::wedges(3, 1).input(2)?, &Options::default())?;
/// let raw = complexes.raw().complex();
/// assert_eq!(raw.block_count(), 3);
/// let two = brushfire::Rational::from_int(2);
/// assert!(raw.block_dims().all(|d| d == [two.clone(), two.clone(), two.clone()]));
/// // Fully reduced, two wedges merge into one block; the third cannot join.
/// assert_eq!(complexes.mc().complex().block_count(), 2);
/// # Ok::<(), brushfire::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Complex {
    /// The blocks, numbered by their lowest cell.
    pub(crate) blocks: Vec<Block>,
    /// The walls, numbered by their lowest facet.
    pub(crate) walls: Vec<Wall>,
    /// The arcs.
    pub(crate) arcs: Vec<Arc>,
    /// The nodes.
    pub(crate) nodes: Vec<Node>,
    /// Per cell, its block.
    pub(crate) cell_block: Vec<BlockId>,
    /// Per cell, the map from its chart to its block's chart.
    pub(crate) cell_chart: CellCharts,
    /// Per facet, its wall.
    pub(crate) facet_wall: crate::sparse::Sparse<WallId>,
    /// Per facet, true when its first half-facet lies on side 1 of its wall.
    pub(crate) facet_flip: crate::sparse::Bits,
    /// Per edge, its arc.
    pub(crate) edge_arc: crate::sparse::Sparse<ArcId>,
    /// Per vertex, its node.
    pub(crate) vertex_node: crate::sparse::Sparse<NodeId>,
    /// How many toroidal blocks were cut on the way to this complex.
    pub(crate) torus_splits: usize,
    /// Per facet, true when a torus cut tagged it (empty when none did).
    pub(crate) facet_cut: Vec<bool>,
}

impl Complex {
    /// The number of blocks.
    pub fn block_count(&self) -> usize {
        self.blocks.len()
    }

    /// The number of walls (boundary walls included).
    pub fn wall_count(&self) -> usize {
        self.walls.len()
    }

    /// The number of arcs.
    pub fn arc_count(&self) -> usize {
        self.arcs.len()
    }

    /// The number of nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The number of wall facets (mesh facets on walls).
    pub fn wall_facet_count(&self) -> usize {
        self.walls.iter().map(|w| w.facets.len()).sum()
    }

    /// The number of arc edges (mesh edges on arcs).
    pub fn arc_edge_count(&self) -> usize {
        self.arcs.iter().map(|a| a.edges.len()).sum()
    }

    /// Each block's extent along u, v and w, exact, in block order.
    pub fn block_dims(&self) -> impl ExactSizeIterator<Item = [Rational; 3]> + '_ {
        self.blocks.iter().map(|b| b.dims.clone())
    }

    /// Per cell of the mesh the complex lives on, its block's index.
    pub fn cell_blocks(&self) -> impl ExactSizeIterator<Item = usize> + '_ {
        self.cell_block.iter().map(|b| b.index())
    }

    /// How many toroidal blocks were cut on the way to this complex.
    pub fn torus_splits(&self) -> usize {
        self.torus_splits
    }

    /// The number of T-arcs.
    pub fn t_arc_count(&self) -> usize {
        self.arcs.iter().filter(|a| a.is_t_arc()).count()
    }

    /// The number of singular nodes: where other than 0 or 2 singular
    /// edges meet, convex boundary edges not counted.
    pub fn singular_node_count(&self) -> usize {
        self.nodes.iter().filter(|n| n.singular).count()
    }

    /// The number of singular arcs.
    pub fn singular_arc_count(&self) -> usize {
        self.arcs.iter().filter(|a| a.singular).count()
    }

    /// The number of self-adjacent blocks.
    pub fn self_adjacent_block_count(&self) -> usize {
        self.blocks
            .iter()
            .filter(|b| b.is_self_adjacent(&self.walls))
            .count()
    }

    /// True when a torus cut made facet `f` a wall facet.
    pub(crate) fn is_cut_facet(&self, f: FacetId) -> bool {
        self.facet_cut.get(f.index()).copied().unwrap_or(false)
    }

    /// The wall facets, as a tagging of all facets.
    pub fn wall_facets(&self) -> impl Iterator<Item = FacetId> + '_ {
        self.walls.iter().flat_map(|w| w.facets.iter().copied())
    }
}

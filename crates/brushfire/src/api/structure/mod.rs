//! The complex as data: its nodes, arcs, walls and blocks with who bounds
//! whom, positions, exact parametric sizes and the transitions between
//! block charts, as plain values a program can walk (or serialize: the
//! JSON that `brushfire complex --complex-json` writes is this type,
//! described by `docs/complex.schema.json`).
//!
//! Ids are positions in the lists (`nodes[i].id == i`). Mesh ids
//! (vertices, edges, facets, cells) are 0-based positions in the mesh the
//! complex lives on: the input as Brushfire reads it (vertices no cell uses
//! dropped), or, for a parametrization whose fire split tets, its refinement
//! ([`Mesh::refined`]).
//!
//! ```
//! use brushfire::{generate, run, Options};
//!
//! let complexes = run(&generate::staircase().input(2)?, &Options::default())?;
//! let s = complexes.mc().structure()?;
//! assert_eq!(s.blocks.len(), complexes.mc().complex().block_count());
//! for block in &s.blocks {
//!     // Every block is a box [0, dims] in its chart, with six faces.
//!     assert_eq!(block.faces.len(), 6);
//!     assert!(block.dims_f64.iter().all(|&d| d > 0.0));
//! }
//! // Every wall side names the block it bounds and the face it lies on.
//! for wall in &s.walls {
//!     for side in &wall.sides {
//!         let face = &s.blocks[side.block.index()].faces[side.face.index()];
//!         assert!(face.walls.iter().any(|w| w.wall == wall.id));
//!     }
//! }
//! # Ok::<(), brushfire::Error>(())
//! ```

mod build;
mod exact_str;
pub(crate) mod hash;
mod read;

pub use read::{load, parse, read, Collection, Loaded};

use serde::{Deserialize, Serialize};

use crate::exact::Rational;
use crate::ids::{ArcId, BlockId, CellId, FacetId, NodeId, VertexId, WallId};

/// The version of the layout below; a reader refuses other versions.
pub const SCHEMA_VERSION: u32 = 1;

/// A complex's structure: every node, arc, wall and block with its
/// incidences, over the mesh it lives on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Structure {
    /// [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// Which complex: `raw`, `MC+`, `MC`, `BC` or `BC-`.
    pub complex: String,
    /// The input it was computed from.
    pub input: InputInfo,
    /// The mesh it lives on.
    pub mesh: Mesh,
    /// How many solid tori were cut on the way to it.
    pub torus_splits: usize,
    /// The nodes.
    pub nodes: Vec<Node>,
    /// The arcs.
    pub arcs: Vec<Arc>,
    /// The walls, boundary walls included.
    pub walls: Vec<Wall>,
    /// The blocks.
    pub blocks: Vec<Block>,
}

/// The input a complex was computed from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputInfo {
    /// Its name (the file name, or the built-in model's).
    pub name: String,
    /// `hex` for a hex mesh, `tet` for a parametrization.
    pub kind: String,
    /// SHA-256 (lowercase hex) of the input mesh as Brushfire reads it:
    /// positions, cells and (for a parametrization) the exact corner
    /// parameters, in a fixed byte layout, so the same mesh in another file
    /// format has the same hash.
    pub sha256: String,
}

/// The mesh a complex lives on.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mesh {
    /// True when it is a refinement of the input (a parametrization whose
    /// fire split tets), false when it is the input itself.
    pub refined: bool,
    /// Its number of vertices.
    pub vertices: usize,
    /// Its number of edges.
    pub edges: usize,
    /// Its number of facets.
    pub facets: usize,
    /// Its number of cells.
    pub cells: usize,
    /// SHA-256 of this mesh, as [`InputInfo::sha256`] (the same value when
    /// it is not refined).
    pub sha256: String,
    /// True when the run left no block adjacent to itself
    /// ([`Options::split_self_adjacent`](crate::Options::split_self_adjacent)),
    /// which changes a refinement: a reader remakes it with the same option.
    pub split_self_adjacent: bool,
}

/// One of the six faces of a block, by its outward normal in the block's
/// chart; written `+u`, `-u`, `+v`, `-v`, `+w`, `-w`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Face {
    /// `+u`
    #[serde(rename = "+u")]
    PlusU,
    /// `-u`
    #[serde(rename = "-u")]
    MinusU,
    /// `+v`
    #[serde(rename = "+v")]
    PlusV,
    /// `-v`
    #[serde(rename = "-v")]
    MinusV,
    /// `+w`
    #[serde(rename = "+w")]
    PlusW,
    /// `-w`
    #[serde(rename = "-w")]
    MinusW,
}

impl Face {
    /// All six, in the order of [`Block::faces`].
    pub const ALL: [Face; 6] = [
        Face::PlusU,
        Face::MinusU,
        Face::PlusV,
        Face::MinusV,
        Face::PlusW,
        Face::MinusW,
    ];

    /// Its position in [`Face::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The axis it is normal to: 0 for u, 1 for v, 2 for w.
    pub fn axis(self) -> usize {
        self.index() / 2
    }

    /// True for `+u`, `+v`, `+w`.
    pub fn is_positive(self) -> bool {
        self.index() % 2 == 0
    }

    /// `+u`, `-u`, … as written in the JSON.
    pub fn name(self) -> &'static str {
        ["+u", "-u", "+v", "-v", "+w", "-w"][self.index()]
    }
}

impl std::fmt::Display for Face {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A node: a mesh vertex where arcs meet (or the one chosen on a closed
/// chain of arc edges).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Node {
    /// Its id (its position in [`Structure::nodes`]).
    pub id: NodeId,
    /// The mesh vertex.
    pub vertex: VertexId,
    /// The vertex's position.
    pub position: [f64; 3],
    /// True when other than 0 or 2 singular edges meet here (convex
    /// boundary edges not counted).
    pub singular: bool,
    /// True at a feature vertex or on a feature arc.
    pub feature: bool,
    /// The arcs that end here (a closed arc once).
    pub arcs: Vec<ArcId>,
}

/// The cells between two consecutive walls around an arc.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sector {
    /// The block they lie in.
    pub block: BlockId,
    /// Their parametric angle in quarter turns: 1 where the arc is an edge
    /// of the block, 2 where it lies inside a face of the block.
    pub quarter_turns: u32,
}

/// An arc: a chain of mesh edges where walls meet, from node to node.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arc {
    /// Its id.
    pub id: ArcId,
    /// Its end nodes (equal for a closed arc).
    pub nodes: [NodeId; 2],
    /// The mesh vertices along it, from `nodes[0]`'s to `nodes[1]`'s.
    pub vertices: Vec<VertexId>,
    /// The positions of those vertices: the arc as a polyline.
    pub polyline: Vec<[f64; 3]>,
    /// Its exact parametric length (`n/d`, or an integer).
    #[serde(with = "exact_str")]
    pub length: Rational,
    /// [`Arc::length`] as a double.
    pub length_f64: f64,
    /// For a singular arc, the quarter turns of cells around it (an inner
    /// arc of valence 5 has 5; a concave boundary arc 3); 0 for a regular
    /// arc.
    pub valence: u32,
    /// True when it holds singular edges.
    pub singular: bool,
    /// True when it holds feature edges.
    pub feature: bool,
    /// True when it lies on the mesh boundary.
    pub boundary: bool,
    /// True for a T-arc: it lies inside a face of some block around it.
    pub t_arc: bool,
    /// The walls around it, in cyclic order (around the arc's direction
    /// from `nodes[0]` to `nodes[1]`, as the mesh's edge fans turn).
    pub walls: Vec<WallId>,
    /// The sectors between consecutive walls: `sectors[i]` lies between
    /// `walls[i]` and `walls[i + 1]`, cyclically around an inner arc (as
    /// many sectors as walls); around a boundary arc the walls run from
    /// boundary wall to boundary wall (one sector fewer).
    pub sectors: Vec<Sector>,
}

/// A wall side on a block face, as a list on [`BlockFace::walls`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallRef {
    /// The wall.
    pub wall: WallId,
    /// Which of its sides (0 or 1) lies on the face.
    pub side: u8,
}

/// The arcs along one edge of a wall side's rectangle.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SideEdge {
    /// Which edge of the rectangle: the in-plane direction it bounds
    /// (`-v` is the edge at the rectangle's lowest v).
    pub at: Face,
    /// The arcs along it, in order of increasing coordinate.
    pub arcs: Vec<ArcId>,
}

/// One side of a wall: the block it bounds there, the face of that block
/// it lies on, and its bounding arcs as seen in the block's chart.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallSide {
    /// The block.
    pub block: BlockId,
    /// The face of the block the wall lies on.
    pub face: Face,
    /// The low corner of the wall's bounding rectangle in the block's chart.
    #[serde(with = "exact_str::triple")]
    pub lo: [Rational; 3],
    /// The high corner (equal to `lo` along the face's axis).
    #[serde(with = "exact_str::triple")]
    pub hi: [Rational; 3],
    /// The bounding arcs on each of the rectangle's four edges, in
    /// [`Face`] order of the two in-plane axes.
    pub edges: Vec<SideEdge>,
    /// Bounding arcs inside the rectangle (a boundary wall of a reduced
    /// complex need not be a rectangle).
    pub inner_arcs: Vec<ArcId>,
}

/// A wall: a maximal connected piece of wall facets between arcs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    /// Its id.
    pub id: WallId,
    /// Its sides: two for an inner wall (side 0, side 1), one for a wall
    /// on the mesh boundary.
    pub sides: Vec<WallSide>,
    /// All arcs on its boundary.
    pub arcs: Vec<ArcId>,
    /// The smallest fire distance over its facets (0 for boundary walls).
    #[serde(with = "exact_str")]
    pub distance: Rational,
    /// [`Wall::distance`] as a double.
    pub distance_f64: f64,
    /// Its exact parametric area.
    #[serde(with = "exact_str")]
    pub area: Rational,
    /// [`Wall::area`] as a double.
    pub area_f64: f64,
    /// True on the mesh boundary.
    pub boundary: bool,
    /// True when it touches a singular arc or a singular node.
    pub singular: bool,
    /// True when it holds a feature facet or touches a feature edge or
    /// vertex.
    pub feature: bool,
    /// True when a torus cut made it (some of its facets).
    pub torus_cut: bool,
    /// Its mesh facets, ascending.
    pub facets: Vec<FacetId>,
    /// The facets (ascending, a subset of `facets`) whose first cell lies on
    /// side 1: with the mesh, this fixes which cell is on which side.
    pub flipped: Vec<FacetId>,
}

/// A map `x ↦ R x + shift` between block charts.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Transition {
    /// The rotation as an index 0..24 (Brushfire's table; `matrix` spells
    /// it out).
    pub rotation: u8,
    /// The rotation's matrix, by rows: `(R x)[i] = Σ_j matrix[i][j] x[j]`.
    pub matrix: [[i8; 3]; 3],
    /// The exact shift.
    #[serde(with = "exact_str::triple")]
    pub shift: [Rational; 3],
}

/// A neighbour across one inner wall on a block's face.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Neighbour {
    /// The wall between them.
    pub wall: WallId,
    /// The face of this block the wall lies on.
    pub face: Face,
    /// The block on the other side (this block for a self-adjacent wall).
    pub block: BlockId,
    /// The face of that block the wall lies on.
    pub block_face: Face,
    /// The map from this block's chart to the neighbour's, across the wall.
    pub transition: Transition,
}

/// One face of a block with the wall sides on it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlockFace {
    /// The face.
    pub face: Face,
    /// The wall sides that cover it.
    pub walls: Vec<WallRef>,
}

/// A block: a region of cells that is the box `[0, dims]` in its chart.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Block {
    /// Its id.
    pub id: BlockId,
    /// Its exact extent along u, v and w.
    #[serde(with = "exact_str::triple")]
    pub dims: [Rational; 3],
    /// [`Block::dims`] as doubles.
    pub dims_f64: [f64; 3],
    /// The six faces in [`Face::ALL`] order, each with its wall sides.
    pub faces: Vec<BlockFace>,
    /// The nodes at the box's corners; corner `k` is at `u = dims[0]` when
    /// bit 0 of `k` is set (else 0), `v` by bit 1, `w` by bit 2.
    pub corners: [NodeId; 8],
    /// The neighbours across its inner walls, in face order, then wall
    /// order.
    pub neighbours: Vec<Neighbour>,
    /// True when some wall has this block on both sides.
    pub self_adjacent: bool,
    /// True when the block lies in a solid torus that was cut: a cut wall
    /// bounds it.
    pub torus_cut: bool,
    /// The map from the chart of its first cell (`cells[0]`) to the block's
    /// chart; the other cells' charts follow across the facets inside it.
    pub chart: Transition,
    /// Its cells, ascending.
    pub cells: Vec<CellId>,
}

impl Structure {
    /// The structure as JSON, two-space indented with a final newline: the
    /// same complex gives the same bytes.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("a structure always serializes");
        s.push('\n');
        s
    }
}

#[cfg(test)]
mod tests;

//! What the validator can find wrong, element by element.

use crate::exact::Rational;
use crate::ids::{ArcId, BlockId, CellId, EdgeId, FacetId, NodeId, VertexId, WallId};

/// One way a complex fails to be a valid block complex over its mesh,
/// naming the elements (mesh ids as the complex's mesh numbers them).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Violation {
    /// The complex's per-element maps do not have the mesh's sizes.
    #[error("the complex's element maps do not match the mesh's sizes")]
    MapSizes,
    /// A cell in no block.
    #[error("cell {cell} has no block")]
    CellWithoutBlock {
        /// The cell.
        cell: CellId,
    },
    /// A cell with non-positive parametric volume.
    #[error("cell {cell} is not positively oriented in the parametrization")]
    InvertedCell {
        /// The cell.
        cell: CellId,
    },
    /// A cell corner outside its block's box.
    #[error("cell {cell} corner {corner} at {at:?} lies outside block {block} of size {dims:?}")]
    CornerOutsideBlock {
        /// The cell.
        cell: CellId,
        /// The corner's local index.
        corner: usize,
        /// The corner in the block's chart.
        at: [Rational; 3],
        /// The block.
        block: BlockId,
        /// The block's size.
        dims: [Rational; 3],
    },
    /// A block whose cell count is not the number of cells mapped to it.
    #[error("block {block} claims {claimed} cells and has {found}")]
    CellCount {
        /// The block.
        block: BlockId,
        /// The count it states.
        claimed: usize,
        /// The cells mapped to it.
        found: usize,
    },
    /// A block with a size that is not positive along every axis.
    #[error("block {block} has a degenerate size {dims:?}")]
    DegenerateBlock {
        /// The block.
        block: BlockId,
        /// Its size.
        dims: [Rational; 3],
    },
    /// The blocks' boxes do not add up to the mesh's parametric volume.
    #[error("the blocks' boxes add up to volume {boxes}, the mesh has {mesh}")]
    VolumeMismatch {
        /// The boxes' volume.
        boxes: Rational,
        /// The mesh's.
        mesh: Rational,
    },
    /// A boundary facet in no wall.
    #[error("boundary facet {facet} is not a wall facet")]
    BoundaryFacetNotWall {
        /// The facet.
        facet: FacetId,
    },
    /// Two blocks meeting across a facet that is no wall facet.
    #[error("cells {} and {} of different blocks meet at non-wall facet {facet}", cells[0], cells[1])]
    BlocksMeetWithoutWall {
        /// The facet.
        facet: FacetId,
        /// The cells on its two sides.
        cells: [CellId; 2],
    },
    /// Charts inside a block that the facet's transition does not relate.
    #[error("the charts of cells {} and {} disagree across facet {facet}", cells[0], cells[1])]
    ChartMismatch {
        /// The facet.
        facet: FacetId,
        /// The cells on its two sides.
        cells: [CellId; 2],
    },
    /// A facet with no cells.
    #[error("facet {facet} has no cells")]
    FacetWithoutCells {
        /// The facet.
        facet: FacetId,
    },
    /// A wall with no facets.
    #[error("wall {wall} has no facets")]
    EmptyWall {
        /// The wall.
        wall: WallId,
    },
    /// A wall's facet that the facet map gives to another wall (or none).
    #[error("facet {facet} of wall {wall} is mapped to {mapped:?}")]
    FacetMapping {
        /// The facet.
        facet: FacetId,
        /// The wall listing it.
        wall: WallId,
        /// The wall the facet map names.
        mapped: Option<WallId>,
    },
    /// A boundary facet in a wall with two sides.
    #[error("boundary facet {facet} is in interior wall {wall}")]
    BoundaryFacetInInteriorWall {
        /// The facet.
        facet: FacetId,
        /// The wall.
        wall: WallId,
    },
    /// A wall facet not aligned with an iso-plane.
    #[error("facet {facet} of wall {wall} is not aligned")]
    UnalignedWallFacet {
        /// The facet.
        facet: FacetId,
        /// The wall.
        wall: WallId,
    },
    /// A wall facet on another block face than its wall's side names.
    #[error("facet {facet} of wall {wall} lies on face {face} of block {block}, not where its side {side} says")]
    WrongWallSide {
        /// The facet.
        facet: FacetId,
        /// The wall.
        wall: WallId,
        /// The side (0 or 1).
        side: u8,
        /// The block the facet's cell on that side lies in.
        block: BlockId,
        /// The face of that block the facet lies on (`+u`, `-u`, … `-w`).
        face: &'static str,
    },
    /// A wall facet that is not in the plane of its block face.
    #[error("facet {facet} of wall {wall} is not on face {face} of block {block}")]
    WallFacetOffFace {
        /// The facet.
        facet: FacetId,
        /// The wall.
        wall: WallId,
        /// The block.
        block: BlockId,
        /// The face (`+u`, `-u`, … `-w`).
        face: &'static str,
    },
    /// A wall side listed other than once on its block face.
    #[error("wall {wall} side {side} is listed {times} times on face {face} of block {block}")]
    WallSideListed {
        /// The wall.
        wall: WallId,
        /// The side.
        side: u8,
        /// The block.
        block: BlockId,
        /// The face (`+u`, `-u`, … `-w`).
        face: &'static str,
        /// How often it is listed there.
        times: usize,
    },
    /// A block face listing a wall side that lies elsewhere.
    #[error("face {face} of block {block} lists wall {wall} side {side}, which lies elsewhere")]
    BlockFaceList {
        /// The block.
        block: BlockId,
        /// The face (`+u`, `-u`, … `-w`).
        face: &'static str,
        /// The wall listed.
        wall: WallId,
        /// Its side.
        side: u8,
    },
    /// An edge with exactly one wall facet: a wall that ends in a block.
    #[error("edge {edge} is an open wall end")]
    OpenWallEnd {
        /// The edge.
        edge: EdgeId,
    },
    /// A singular edge inside a block.
    #[error("singular edge {edge} lies inside a block")]
    SingularEdgeInsideBlock {
        /// The edge.
        edge: EdgeId,
    },
    /// An edge on an arc that should not be, or the other way round.
    #[error("edge {edge}: arc membership {arc:?}, expected {expected}")]
    ArcMembership {
        /// The edge.
        edge: EdgeId,
        /// Its arc.
        arc: Option<ArcId>,
        /// Whether it should be an arc edge.
        expected: bool,
    },
    /// A singular edge on a regular arc.
    #[error("singular edge {edge} is on regular arc {arc}")]
    SingularEdgeOnRegularArc {
        /// The edge.
        edge: EdgeId,
        /// The arc.
        arc: ArcId,
    },
    /// An arc with no edges.
    #[error("arc {arc} has no edges")]
    EmptyArc {
        /// The arc.
        arc: ArcId,
    },
    /// An arc's edge that the edge map gives to another arc (or none).
    #[error("edge {edge} of arc {arc} is mapped to {mapped:?}")]
    EdgeMapping {
        /// The edge.
        edge: EdgeId,
        /// The arc listing it.
        arc: ArcId,
        /// The arc the edge map names.
        mapped: Option<ArcId>,
    },
    /// An arc whose edges do not form a chain.
    #[error("arc {arc} is not a chain at edge {edge}")]
    BrokenChain {
        /// The arc.
        arc: ArcId,
        /// Where the chain breaks.
        edge: EdgeId,
    },
    /// An arc running through a node.
    #[error("arc {arc} runs through node vertex {vertex}")]
    ArcThroughNode {
        /// The arc.
        arc: ArcId,
        /// The node's vertex.
        vertex: VertexId,
    },
    /// An arc that does not end at its last node.
    #[error("arc {arc} does not end at its node {node}")]
    ArcEnd {
        /// The arc.
        arc: ArcId,
        /// Its end node.
        node: NodeId,
    },
    /// An arc whose walls or sectors change along it.
    #[error("arc {arc} changes its walls or sectors at edge {edge}")]
    ArcChanges {
        /// The arc.
        arc: ArcId,
        /// Where they change.
        edge: EdgeId,
    },
    /// An arc whose singular flag disagrees with its edges.
    #[error("arc {arc} has a wrong singular flag")]
    SingularFlag {
        /// The arc.
        arc: ArcId,
    },
    /// A node whose vertex maps to another node (or none).
    #[error("node {node} at {vertex} is not mapped back")]
    NodeMapping {
        /// The node.
        node: NodeId,
        /// Its vertex.
        vertex: VertexId,
    },
    /// A node with exactly two arc edges (not closing a loop).
    #[error("node {node} has only two arc edges")]
    TwoArcEdgeNode {
        /// The node.
        node: NodeId,
    },
    /// A vertex where other than two arc edges meet that is no node.
    #[error("vertex {vertex} joins {arc_edges} arc edges but is no node")]
    MissingNode {
        /// The vertex.
        vertex: VertexId,
        /// Arc edges there.
        arc_edges: usize,
    },
    /// A block corner that is no node.
    #[error("vertex {vertex} is a corner of block {block} but no node")]
    CornerNotNode {
        /// The vertex.
        vertex: VertexId,
        /// The block.
        block: BlockId,
    },
    /// A refined tet mesh whose pieces of an input tet do not add up to its
    /// exact parametric volume.
    #[error("the pieces of input tet {tet} do not add up to its parametric volume")]
    RefinementVolume {
        /// The input tet.
        tet: usize,
    },
    /// A mesh edge on a block edge that is on no arc.
    #[error("edge {edge} lies on an edge of block {block} but on no arc")]
    BlockEdgeNotArc {
        /// The edge.
        edge: EdgeId,
        /// The block.
        block: BlockId,
    },
    /// A singular arc that is not an edge of some block around it (it lies
    /// inside the block's face): allowed in the MC, not in the raw complex,
    /// the MC⁺ or the base complex.
    #[error("singular arc {arc} is no edge of block {block} (a sector of {quarter_turns} quarter turns)")]
    SingularArcOffBlockEdge {
        /// The arc.
        arc: ArcId,
        /// The block.
        block: BlockId,
        /// The sector's angle in that block.
        quarter_turns: u32,
    },
    /// A singular node inside a face of a block, or inside the block:
    /// allowed in the MC, not in the raw complex, the MC⁺ or the base complex.
    #[error("singular node {node} lies inside a face or the inside of block {block} (on {bounds} of its box's bounds)")]
    SingularNodeOffBlockEdge {
        /// The node.
        node: NodeId,
        /// The block.
        block: BlockId,
        /// On how many of the box's bounds it lies (0 or 1).
        bounds: usize,
    },
}

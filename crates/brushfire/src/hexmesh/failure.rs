//! What a failed check of a block mesh says: the check it belongs to and
//! the elements at fault.

use std::fmt;

use serde::Serialize;

/// The valence of an edge and where it lies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct EdgeValence {
    /// The number of hexes around it.
    pub valence: u32,
    /// True on the boundary.
    pub boundary: bool,
}

impl fmt::Display for EdgeValence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let place = if self.boundary {
            "on the boundary"
        } else {
            "inside"
        };
        write!(f, "valence {} {place}", self.valence)
    }
}

/// The check a failure belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Check {
    /// Hexes, quads, orientation, duplicates.
    C1,
    /// Block ids and grid positions.
    Grid,
    /// The boundary is a closed 2-manifold with the expected Euler characteristic.
    C2,
    /// Edge fans and vertex links.
    C3,
    /// The volume Euler characteristic.
    C4,
    /// Irregular edges are exactly the singular ones.
    C5,
}

impl fmt::Display for Check {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = match self {
            Check::C1 => "C1",
            Check::Grid => "grid",
            Check::C2 => "C2",
            Check::C3 => "C3",
            Check::C4 => "C4",
            Check::C5 => "C5",
        };
        f.write_str(name)
    }
}

/// A failed check, naming the elements at fault (vertices and hexes by
/// 0-based index, edges and quads by their vertices).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum CheckFailure {
    /// A per-hex or per-vertex field of the wrong length.
    #[error("C1: {field} has {found} entries, expected {expected}")]
    FieldLength {
        /// The field.
        field: &'static str,
        /// Its length.
        found: usize,
        /// The number of hexes or vertices.
        expected: usize,
    },
    /// More hexes or vertices than 32-bit ids can number.
    #[error("C1: {hexes} hexes over {vertices} vertices are too many")]
    TooLarge {
        /// Hexes.
        hexes: usize,
        /// Vertices.
        vertices: usize,
    },
    /// A corner naming a vertex that does not exist.
    #[error("C1: hex {hex} names vertex {vertex}, but there are {vertices} vertices")]
    VertexOutOfRange {
        /// The hex.
        hex: u32,
        /// The vertex it names.
        vertex: u32,
        /// The number of vertices.
        vertices: usize,
    },
    /// A hex with a vertex at two corners.
    #[error("C1: hex {hex} has vertex {vertex} at two corners")]
    RepeatedCorner {
        /// The hex.
        hex: u32,
        /// The vertex.
        vertex: u32,
    },
    /// A vertex in no hex.
    #[error("C1: vertex {vertex} is in no hex")]
    UnusedVertex {
        /// The vertex.
        vertex: u32,
    },
    /// A quad in more than two hexes.
    #[error("C1: quad {quad:?} lies in {hexes} hexes")]
    QuadInManyHexes {
        /// The quad's vertices, as its first hex sees them.
        quad: [u32; 4],
        /// How many hexes (at least 3; 255 means 255 or more).
        hexes: usize,
    },
    /// Two hexes with the same vertices.
    #[error("C1: hexes {} and {} have the same vertices", hexes[0], hexes[1])]
    DuplicateHex {
        /// The two hexes.
        hexes: [u32; 2],
    },
    /// Two hexes that see their common quad in the same orientation (or
    /// with its corners in another cyclic order): one of them is inverted.
    #[error(
        "C1: hexes {} and {} do not see quad {quad:?} in opposite orientations",
        hexes[0],
        hexes[1]
    )]
    QuadOrientation {
        /// The quad's vertices, as the first hex sees them.
        quad: [u32; 4],
        /// The two hexes.
        hexes: [u32; 2],
    },
    /// A block whose grid positions do not fill a box.
    #[error("grid: block {block} has {hexes} hexes but spans {extent:?} grid cells")]
    GridNotBox {
        /// The block.
        block: u32,
        /// Its number of hexes.
        hexes: usize,
        /// One more than its largest grid position along each axis.
        extent: [u32; 3],
    },
    /// Two hexes at one grid position of a block.
    #[error("grid: hexes {} and {} both sit at {grid:?} in block {block}", hexes[0], hexes[1])]
    GridDuplicate {
        /// The block.
        block: u32,
        /// The position.
        grid: [u32; 3],
        /// The two hexes.
        hexes: [u32; 2],
    },
    /// Two hexes of a block that share a quad but are not grid neighbours
    /// with matching corners.
    #[error(
        "grid: hexes {} and {} of block {block} share a quad but are not grid neighbours",
        hexes[0],
        hexes[1]
    )]
    GridAdjacency {
        /// The block.
        block: u32,
        /// The two hexes.
        hexes: [u32; 2],
    },
    /// A block some of whose grid neighbours share no quad.
    #[error("grid: block {block} is cut inside: {shared} of its {expected} inner grid faces are shared quads")]
    GridCut {
        /// The block.
        block: u32,
        /// Inner grid faces that are quads between grid neighbours.
        shared: u64,
        /// Inner grid faces of its box.
        expected: u64,
    },
    /// A boundary edge in other than two boundary quads.
    #[error("C2: boundary edge {edge:?} lies in {quads} boundary quads (not a 2-manifold)")]
    BoundaryEdge {
        /// The edge.
        edge: [u32; 2],
        /// The number of boundary quads on it.
        quads: u32,
    },
    /// A boundary vertex whose boundary quads form several cycles.
    #[error("C2: the boundary is pinched at vertex {vertex}: its boundary quads form more than one disk")]
    PinchedVertex {
        /// The vertex.
        vertex: u32,
    },
    /// The boundary's Euler characteristic is not the expected one.
    #[error("C2: the boundary's Euler characteristic is {found}, expected {expected}")]
    BoundaryEuler {
        /// The mesh's.
        found: i64,
        /// The expected one.
        expected: i64,
    },
    /// The hexes around an edge form more than one fan.
    #[error(
        "C3: the {hexes} hexes around edge {edge:?} do not form one fan ({reached} in the first)"
    )]
    EdgeFan {
        /// The edge.
        edge: [u32; 2],
        /// Its valence.
        hexes: u32,
        /// How many hexes the first fan holds.
        reached: u32,
    },
    /// The hexes around a vertex are not connected through quads.
    #[error("C3: the hexes around vertex {vertex} are not connected through quads")]
    VertexLinkDisconnected {
        /// The vertex.
        vertex: u32,
    },
    /// A vertex link that is not a sphere (inside) or a disk (on the boundary).
    #[error(
        "C3: the link of vertex {vertex} has Euler characteristic {euler}, expected {}",
        if *boundary { "1 (a disk, on the boundary)" } else { "2 (a sphere, inside)" }
    )]
    VertexLink {
        /// The vertex.
        vertex: u32,
        /// True for a boundary vertex.
        boundary: bool,
        /// The link's Euler characteristic.
        euler: i64,
    },
    /// The volume Euler characteristic is not the expected one.
    #[error("C4: the Euler characteristic V − E + F − H is {found}, expected {expected}")]
    VolumeEuler {
        /// The mesh's.
        found: i64,
        /// The expected one.
        expected: i64,
    },
    /// An edge expected singular that is not (as expected), or an irregular
    /// edge that is not expected.
    #[error(
        "C5: edge {edge:?} is {}, expected {}",
        describe(found),
        describe(expected)
    )]
    SingularEdge {
        /// The edge.
        edge: [u32; 2],
        /// What was expected: `None` for a regular edge.
        expected: Option<EdgeValence>,
        /// What the mesh has: `None` for a regular edge, or no such edge.
        found: Option<EdgeValence>,
    },
    /// The same edge expected singular twice.
    #[error("C5: edge {edge:?} is listed twice among the expected singular edges")]
    ExpectedTwice {
        /// The edge.
        edge: [u32; 2],
    },
    /// A vertex whose singular flag disagrees with its edges.
    #[error(
        "C5: vertex {vertex} is {} singular but {} on an irregular edge",
        if *flagged { "flagged" } else { "not flagged" },
        if *flagged { "not" } else { "is" }
    )]
    SingularFlag {
        /// The vertex.
        vertex: u32,
        /// Its flag.
        flagged: bool,
    },
}

/// An edge's kind in a message.
fn describe(v: &Option<EdgeValence>) -> String {
    match v {
        Some(v) => v.to_string(),
        None => "regular (or absent)".into(),
    }
}

impl CheckFailure {
    /// The check that failed.
    pub fn check(&self) -> Check {
        use CheckFailure::*;
        match self {
            FieldLength { .. }
            | TooLarge { .. }
            | VertexOutOfRange { .. }
            | RepeatedCorner { .. }
            | UnusedVertex { .. }
            | QuadInManyHexes { .. }
            | DuplicateHex { .. }
            | QuadOrientation { .. } => Check::C1,
            GridNotBox { .. } | GridDuplicate { .. } | GridAdjacency { .. } | GridCut { .. } => {
                Check::Grid
            }
            BoundaryEdge { .. } | PinchedVertex { .. } | BoundaryEuler { .. } => Check::C2,
            EdgeFan { .. } | VertexLinkDisconnected { .. } | VertexLink { .. } => Check::C3,
            VolumeEuler { .. } => Check::C4,
            SingularEdge { .. } | ExpectedTwice { .. } | SingularFlag { .. } => Check::C5,
        }
    }
}

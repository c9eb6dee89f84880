//! An integer-grid map materialized on a refinement of a tet mesh, as
//! data: its tets with ψ at their corners, where each of its vertices lies
//! in the mesh, and what its checks can find wrong with it.

use crate::exact::Rational;
use crate::param::geom::P3;

/// Where a vertex of the refinement lies in the mesh: the lowest-dimensional
/// element holding it, by its vertices (sorted), or the tet it is inside.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Holder {
    /// A mesh vertex.
    Vertex(u32),
    /// Inside a mesh edge.
    Edge([u32; 2]),
    /// Inside a mesh facet.
    Facet([u32; 3]),
    /// Inside a mesh tet.
    Cell(u32),
}

impl Holder {
    /// The mesh vertices of the element.
    pub fn vertices(&self) -> &[u32] {
        match self {
            Holder::Vertex(v) => std::slice::from_ref(v),
            Holder::Edge(e) => e,
            Holder::Facet(f) => f,
            Holder::Cell(_) => &[],
        }
    }
}

/// An exact integer-grid map on a refinement of a tet mesh.
#[derive(Clone, Debug)]
pub(crate) struct Igm {
    /// Vertex positions: the mesh's vertices with their ids, then the new ones.
    pub positions: Vec<[f64; 3]>,
    /// Per vertex, where it lies in the mesh.
    pub holders: Vec<Holder>,
    /// Tets, positively oriented in ψ.
    pub tets: Vec<[u32; 4]>,
    /// ψ at each tet's corners, in its block's quantized box.
    pub params: Vec<[P3; 4]>,
    /// Per tet, its block.
    pub tet_block: Vec<u32>,
    /// The hex count, `Σ_b size_u·size_v·size_w`: ψ's volume.
    pub hexes: u64,
    /// Mesh tets cut into pieces.
    pub split_tets: usize,
    /// Blocks on which σ is affine and left uncut.
    pub whole_blocks: usize,
}

/// What is wrong with a materialized ψ: the check that failed and where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub(crate) enum IgmDefect {
    /// P2: a meta-tet of σ is not positive in one of its boxes.
    #[error("meta-tet {index} of block b{block} is not positive in the {} box", if *quantized { "quantized" } else { "continuous" })]
    MetaTet {
        /// The block.
        block: usize,
        /// The meta-tet, in `BlockSigma::meta_tets` order.
        index: usize,
        /// True for the quantized box.
        quantized: bool,
    },
    /// σ is not one affine map on a tile with four corners.
    #[error("σ of block b{block} bends inside its tile {tile}, which has four corners")]
    TileNotAffine {
        /// The block.
        block: usize,
        /// The tile, in the block's list.
        tile: usize,
    },
    /// A cell of the cutting is flat.
    #[error("block b{block} has a flat cell at its tile {tile}")]
    FlatCell {
        /// The block.
        block: usize,
        /// The tile, in the block's list.
        tile: usize,
    },
    /// Clipping a tet by a cell went wrong.
    #[error("clipping tet {tet}: {message}")]
    Clipping {
        /// The mesh tet.
        tet: usize,
        /// What went wrong.
        message: String,
    },
    /// A tet lies in no cell of its block.
    #[error("tet {tet} lies in no cell of its block")]
    Uncovered {
        /// The mesh tet.
        tet: usize,
    },
    /// A piece of a tet triangulated into a flat tet.
    #[error("a piece of tet {tet} has a flat tet")]
    Degenerate {
        /// The mesh tet.
        tet: usize,
    },
    /// P3: the pieces of a mesh tet do not add up to its φ volume.
    #[error("the pieces of tet {tet} do not add up to its parametric volume")]
    PieceVolume {
        /// The mesh tet.
        tet: usize,
    },
    /// A refined tet is not positive in ψ.
    #[error("refined tet {tet} is not positively oriented in ψ")]
    Inverted {
        /// The refined tet.
        tet: usize,
    },
    /// P3: ψ's volume is not the hex count.
    #[error("ψ has volume {volume}, but the blocks hold {hexes} hexes")]
    HexVolume {
        /// The hex count.
        hexes: u64,
        /// ψ's volume.
        volume: Rational,
    },
    /// P4: the refinement with ψ is no valid seamless parametrization.
    #[error("the refinement is no seamless parametrization: {0}")]
    NotSeamless(String),
    /// P4: a transition translates by a non-integer.
    #[error("the transition across face {facet:?} translates by {shift:?}, not by integers")]
    Translation {
        /// The face's vertices.
        facet: [u32; 3],
        /// The translation.
        shift: [Rational; 3],
    },
    /// P4: a boundary face lies on no integer plane.
    #[error("boundary face {facet:?} lies on no integer plane")]
    BoundaryOffGrid {
        /// The face's vertices.
        facet: [u32; 3],
    },
    /// A boundary face of the refinement is not on the mesh's boundary.
    #[error("boundary face {facet:?} of the refinement is not on the mesh's boundary (a hanging vertex?)")]
    BoundaryInside {
        /// The face's vertices.
        facet: [u32; 3],
    },
    /// P4: a singular edge lies on no integer line.
    #[error("singular edge {edge:?} lies on no integer line")]
    SingularOffGrid {
        /// The edge's vertices.
        edge: [u32; 2],
    },
    /// An edge is singular in the refinement and not in the mesh, or the other way.
    #[error("edge {edge:?} is {} in the refinement but not in the mesh", if *singular { "singular" } else { "regular" })]
    Singularity {
        /// The edge's vertices.
        edge: [u32; 2],
        /// Whether it is singular in the refinement.
        singular: bool,
    },
}

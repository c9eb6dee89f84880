//! Hexahedra as read from a file, before any connectivity is built.

use std::path::PathBuf;

/// A list of hexahedra over a list of points, in the VTK corner order
/// (0–3 bottom, 4–7 top, 4 above 0), as a reader produced it.
#[derive(Clone, Debug, Default)]
pub struct RawHexMesh {
    /// The file it came from (for error messages).
    pub path: PathBuf,
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Hexahedra as 0-based indices into `positions`.
    pub hexes: Vec<[u32; 8]>,
    /// Things the reader accepted but a user may want to know.
    pub notes: Vec<String>,
}

//! `u32` identifiers, one newtype per element kind, so that a facet id can
//! never be used where an edge id is meant.

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident, $prefix:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize)]
        #[serde(transparent)]
        pub struct $name(pub u32);

        impl $name {
            /// The id with index `i`.
            ///
            /// Panics if `i` does not fit in `u32`: meshes are limited to 2³² elements
            /// per kind, which readers check before building ids.
            #[inline]
            pub fn new(i: usize) -> Self {
                $name(u32::try_from(i).expect(concat!(stringify!($name), " overflow")))
            }

            /// The index of the element.
            #[inline]
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, concat!($prefix, "{}"), self.0)
            }
        }
    };
}

id_type!(
    /// A vertex of the cell mesh.
    VertexId, "v"
);
id_type!(
    /// An edge of the cell mesh.
    EdgeId, "e"
);
id_type!(
    /// A facet (a face shared by at most two cells) of the cell mesh.
    FacetId, "f"
);
id_type!(
    /// A cell (hexahedron or tetrahedron) of the cell mesh.
    CellId, "c"
);
id_type!(
    /// A facet as seen from one of its cells: `cell · facets_per_cell + local index`.
    HalfFacetId, "hf"
);
id_type!(
    /// A block of a complex.
    BlockId, "b"
);
id_type!(
    /// A wall (patch) of a complex.
    WallId, "w"
);
id_type!(
    /// An arc of a complex.
    ArcId, "a"
);
id_type!(
    /// A node of a complex.
    NodeId, "n"
);

//! `u32` identifiers, one newtype per element kind, so that a facet id can
//! never be used where an edge id is meant. The ids of walls, arcs and nodes
//! never hold `u32::MAX`, so that `Option<WallId>` (a facet's wall) is four
//! bytes, not eight.

use std::num::NonZeroU32;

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

/// An id stored as its index plus one in a `NonZeroU32`, so that an
/// `Option` of it takes four bytes (`None` is the zero the id never holds):
/// the complexes store an optional wall, arc or node per facet, edge or
/// vertex.
macro_rules! compact_id_type {
    ($(#[$doc:meta])* $name:ident, $prefix:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub struct $name(NonZeroU32);

        impl $name {
            /// The id with index `i`.
            ///
            /// Panics if `i` is `u32::MAX` or more: a complex has fewer elements
            /// of each kind than its mesh has facets, edges or vertices, which
            /// readers limit.
            #[inline]
            pub fn new(i: usize) -> Self {
                u32::try_from(i)
                    .ok()
                    .and_then(|i| i.checked_add(1))
                    .map(|n| $name(NonZeroU32::new(n).expect("one or more")))
                    .expect(concat!(stringify!($name), " overflow"))
            }

            /// The index of the element.
            #[inline]
            pub fn index(self) -> usize {
                (self.0.get() - 1) as usize
            }
        }

        impl std::fmt::Debug for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.debug_tuple(stringify!($name)).field(&self.index()).finish()
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, concat!($prefix, "{}"), self.index())
            }
        }

        impl serde::Serialize for $name {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_u32(self.0.get() - 1)
            }
        }

        impl<'de> serde::Deserialize<'de> for $name {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let i = u32::deserialize(d)?;
                if i == u32::MAX {
                    return Err(serde::de::Error::custom(concat!(
                        stringify!($name),
                        " out of range"
                    )));
                }
                Ok($name::new(i as usize))
            }
        }

        const _: () = assert!(std::mem::size_of::<Option<$name>>() == 4);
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
compact_id_type!(
    /// A wall (patch) of a complex.
    WallId, "w"
);
compact_id_type!(
    /// An arc of a complex.
    ArcId, "a"
);
compact_id_type!(
    /// A node of a complex.
    NodeId, "n"
);

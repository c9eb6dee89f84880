//! The local topology of the two cell shapes: corner, edge and facet tables
//! of the hexahedron (VTK order, with its unit-cube chart) and of the
//! tetrahedron, and each one's [`Shape`](crate::topology::Shape) for the
//! shared connectivity builder.

pub(crate) mod hex;
pub(crate) mod tet;

//! Small valid hex meshes of each format as text, and the files a careless
//! script makes of them by writing a huge count into a header. Shared by
//! `tests/memory.rs` and the binary's `tests/hostile.rs`.
#![allow(dead_code)]

/// A unit cube as MEDIT.
pub const MEDIT: &str = "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n\
1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n";

/// A unit cube as legacy VTK.
pub const VTK: &str = "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n\
POINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n\
CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";

/// A cube as OpenVolumeMesh ASCII.
pub const OVM: &str =
    "OVM ASCII\nVertices\n8\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n\
Edges\n12\n0 1\n1 2\n2 3\n3 0\n4 5\n5 6\n6 7\n7 4\n0 4\n1 5\n2 6\n3 7\n\
Faces\n6\n4 0 2 4 6\n4 8 10 12 14\n4 18 10 21 3\n4 16 15 23 6\n4 20 12 23 5\n4 0 18 9 17\n\
Polyhedra\n1\n6 1 2 5 6 9 10\n";

/// Every header count of the three meshes and of `hexex` (a parametrization
/// of `nv` vertices and `nt` tets) replaced by `huge`, one file each:
/// (file name, text).
pub fn huge_counts(huge: &str, hexex: &str, nv: usize, nt: usize) -> Vec<(&'static str, String)> {
    let first_tet = hexex.lines().nth(nv + 2).unwrap_or_default();
    vec![
        (
            "v.mesh",
            MEDIT.replace("Vertices\n8", &format!("Vertices\n{huge}")),
        ),
        (
            "h.mesh",
            MEDIT.replace("Hexahedra\n1", &format!("Hexahedra\n{huge}")),
        ),
        ("p.vtk", VTK.replace("POINTS 8", &format!("POINTS {huge}"))),
        (
            "c.vtk",
            VTK.replace("CELLS 1 9", &format!("CELLS {huge} 9")),
        ),
        (
            "s.vtk",
            VTK.replace("CELLS 1 9", &format!("CELLS 1 {huge}")),
        ),
        (
            "t.vtk",
            VTK.replace("CELL_TYPES 1", &format!("CELL_TYPES {huge}")),
        ),
        (
            "v.ovm",
            OVM.replace("Vertices\n8", &format!("Vertices\n{huge}")),
        ),
        ("e.ovm", OVM.replace("Edges\n12", &format!("Edges\n{huge}"))),
        ("f.ovm", OVM.replace("Faces\n6", &format!("Faces\n{huge}"))),
        (
            "k.ovm",
            OVM.replace("Faces\n6\n4 0", &format!("Faces\n6\n{huge} 0")),
        ),
        (
            "p.ovm",
            OVM.replace("Polyhedra\n1", &format!("Polyhedra\n{huge}")),
        ),
        (
            "q.ovm",
            OVM.replace("Polyhedra\n1\n6", &format!("Polyhedra\n1\n{huge}")),
        ),
        (
            "v.hexex",
            hexex.replacen(&format!("{nv}\n"), &format!("{huge}\n"), 1),
        ),
        (
            "t.hexex",
            hexex.replace(&format!("\n{nt}\n"), &format!("\n{huge}\n")),
        ),
        ("w.hexex", format!("{hexex}{huge}\n0 1 2 0\n")),
        ("f.hexex", format!("{hexex}{huge} 0 0\n0\n")),
        ("tail.hexex", format!("{hexex}{first_tet}\n")),
    ]
}

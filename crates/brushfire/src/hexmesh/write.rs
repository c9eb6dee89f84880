//! Writers for a block mesh: MEDIT `.mesh`, legacy VTK 3.0 `.vtk`, VTK XML
//! `.vtu` and OpenVolumeMesh ASCII `.ovm`, each with per hex its block and
//! grid position where the format can hold them, and per vertex whether it
//! lies on a singular arc. Doubles are written in their shortest exact form,
//! so the same mesh gives the same bytes and reads back to the same values.

use std::fmt::Write;
use std::path::Path;

use super::connectivity::Connectivity;
use super::mesh::BlockMesh;
use crate::error::{Error, InputError, InputErrorKind, InternalError, Location};
use crate::io::write::write_atomic;

/// The formats a block mesh is written in, by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlockMeshFormat {
    /// MEDIT ASCII (`.mesh`): hexes with their block id + 1 as reference,
    /// vertices with 1 (singular) or 0.
    Medit,
    /// Legacy VTK 3.0 ASCII (`.vtk`): cell data `block` and `grid` (3
    /// components), point data `singular`.
    Vtk,
    /// VTK XML unstructured grid (`.vtu`), with the same fields.
    Vtu,
    /// OpenVolumeMesh ASCII (`.ovm`): cell properties `block`, `grid_u`,
    /// `grid_v`, `grid_w`, vertex property `singular`.
    Ovm,
}

impl BlockMeshFormat {
    /// The format named by `path`'s extension.
    pub fn of(path: &Path) -> Result<BlockMeshFormat, Error> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("mesh") => Ok(BlockMeshFormat::Medit),
            Some("vtk") => Ok(BlockMeshFormat::Vtk),
            Some("vtu") => Ok(BlockMeshFormat::Vtu),
            Some("ovm") => Ok(BlockMeshFormat::Ovm),
            _ => Err(Error::Input(InputError::new(
                path,
                Location::File,
                InputErrorKind::Unsupported(
                    "hex mesh output extension (use .mesh, .vtk, .vtu or .ovm)".into(),
                ),
            ))),
        }
    }
}

/// `mesh` as the text of `format`. OVM needs the mesh's quads and edges, so
/// a mesh that fails check C1's shape part is refused.
pub fn to_string(mesh: &BlockMesh, format: BlockMeshFormat) -> Result<String, InternalError> {
    Ok(match format {
        BlockMeshFormat::Medit => medit(mesh),
        BlockMeshFormat::Vtk => vtk(mesh),
        BlockMeshFormat::Vtu => vtu(mesh),
        BlockMeshFormat::Ovm => {
            ovm(mesh).map_err(|f| InternalError::new("hex mesh output", f.to_string()))?
        }
    })
}

/// Write `mesh` to `path` in the format its extension names, atomically.
pub fn to_file(mesh: &BlockMesh, path: &Path) -> Result<(), Error> {
    let format = BlockMeshFormat::of(path)?;
    let text = to_string(mesh, format).map_err(Error::Internal)?;
    write_atomic(path, text.as_bytes())
}

fn medit(mesh: &BlockMesh) -> String {
    let mut s = String::with_capacity(64 * (mesh.vertex_count() + mesh.hex_count()));
    s.push_str("MeshVersionFormatted 2\nDimension 3\n");
    let _ = writeln!(s, "Vertices\n{}", mesh.vertex_count());
    for (p, &singular) in mesh.positions.iter().zip(&mesh.vertex_singular) {
        let _ = writeln!(s, "{} {} {} {}", p[0], p[1], p[2], u8::from(singular));
    }
    let _ = writeln!(s, "Hexahedra\n{}", mesh.hex_count());
    for (hex, &block) in mesh.hexes.iter().zip(&mesh.hex_block) {
        for v in hex {
            let _ = write!(s, "{} ", v + 1);
        }
        let _ = writeln!(s, "{}", u64::from(block) + 1);
    }
    s.push_str("End\n");
    s
}

fn vtk(mesh: &BlockMesh) -> String {
    let mut s = String::with_capacity(64 * (mesh.vertex_count() + mesh.hex_count()));
    s.push_str(
        "# vtk DataFile Version 3.0\nbrushfire hex mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n",
    );
    let _ = writeln!(s, "POINTS {} double", mesh.vertex_count());
    for p in &mesh.positions {
        let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
    }
    let h = mesh.hex_count();
    let _ = writeln!(s, "CELLS {h} {}", 9 * h);
    for hex in &mesh.hexes {
        s.push('8');
        for v in hex {
            let _ = write!(s, " {v}");
        }
        s.push('\n');
    }
    let _ = writeln!(s, "CELL_TYPES {h}");
    for _ in 0..h {
        s.push_str("12\n");
    }
    let _ = writeln!(
        s,
        "CELL_DATA {h}\nSCALARS block int 1\nLOOKUP_TABLE default"
    );
    for b in &mesh.hex_block {
        let _ = writeln!(s, "{b}");
    }
    s.push_str("SCALARS grid int 3\nLOOKUP_TABLE default\n");
    for [i, j, k] in &mesh.hex_grid {
        let _ = writeln!(s, "{i} {j} {k}");
    }
    let _ = writeln!(
        s,
        "POINT_DATA {}\nSCALARS singular int 1\nLOOKUP_TABLE default",
        mesh.vertex_count()
    );
    for &singular in &mesh.vertex_singular {
        let _ = writeln!(s, "{}", u8::from(singular));
    }
    s
}

/// One ASCII `DataArray` of a `.vtu` file.
fn data_array<T: std::fmt::Display>(
    s: &mut String,
    ty: &str,
    name: &str,
    components: usize,
    values: impl Iterator<Item = T>,
) {
    let _ = writeln!(
        s,
        "        <DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{components}\" format=\"ascii\">"
    );
    for (i, v) in values.enumerate() {
        s.push_str(if i % components == 0 {
            "          "
        } else {
            " "
        });
        let _ = write!(s, "{v}");
        if i % components == components - 1 {
            s.push('\n');
        }
    }
    s.push_str("        </DataArray>\n");
}

fn vtu(mesh: &BlockMesh) -> String {
    let mut s = String::with_capacity(80 * (mesh.vertex_count() + mesh.hex_count()));
    s.push_str("<?xml version=\"1.0\"?>\n");
    s.push_str("<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    s.push_str("  <UnstructuredGrid>\n");
    let _ = writeln!(
        s,
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        mesh.vertex_count(),
        mesh.hex_count()
    );
    s.push_str("      <Points>\n");
    data_array(
        &mut s,
        "Float64",
        "points",
        3,
        mesh.positions.iter().flatten(),
    );
    s.push_str("      </Points>\n      <Cells>\n");
    data_array(
        &mut s,
        "Int64",
        "connectivity",
        8,
        mesh.hexes.iter().flatten(),
    );
    data_array(
        &mut s,
        "Int64",
        "offsets",
        1,
        (1..=mesh.hex_count()).map(|i| 8 * i),
    );
    data_array(&mut s, "UInt8", "types", 1, mesh.hexes.iter().map(|_| 12));
    s.push_str("      </Cells>\n      <CellData Scalars=\"block\">\n");
    data_array(&mut s, "Int64", "block", 1, mesh.hex_block.iter());
    data_array(&mut s, "Int64", "grid", 3, mesh.hex_grid.iter().flatten());
    s.push_str("      </CellData>\n      <PointData Scalars=\"singular\">\n");
    data_array(
        &mut s,
        "UInt8",
        "singular",
        1,
        mesh.vertex_singular.iter().map(|&b| u8::from(b)),
    );
    s.push_str("      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    s
}

/// OVM: edges, quads as half-edge cycles (each as its first hex sees it),
/// hexes as six outward half-faces, then the properties.
fn ovm(mesh: &BlockMesh) -> Result<String, super::failure::CheckFailure> {
    let c = Connectivity::build(mesh)?;
    let mut s = String::with_capacity(
        40 * mesh.vertex_count() + 12 * c.edges.len() + 24 * c.quads.len() + 40 * mesh.hex_count(),
    );
    let _ = writeln!(s, "OVM ASCII\nVertices\n{}", mesh.vertex_count());
    for p in &mesh.positions {
        let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
    }
    let _ = writeln!(s, "Edges\n{}", c.edges.len());
    for [a, b] in &c.edges {
        let _ = writeln!(s, "{a} {b}");
    }
    let _ = writeln!(s, "Faces\n{}", c.quads.len());
    for (q, cycle) in c.quads.iter().enumerate() {
        s.push('4');
        for i in 0..4 {
            let e = c.quad_edge(q, i);
            let _ = write!(s, " {}", 2 * e + u32::from(cycle[i] > cycle[(i + 1) % 4]));
        }
        s.push('\n');
    }
    let _ = writeln!(s, "Polyhedra\n{}", mesh.hex_count());
    for (h, quads) in c.hex_quads.iter().enumerate() {
        s.push('6');
        for (f, &q) in quads.iter().enumerate() {
            let first = c.quad_halves[q as usize][0] == (6 * h + f) as u32;
            let _ = write!(s, " {}", 2 * q + u32::from(!first));
        }
        s.push('\n');
    }
    s.push_str("CProp int \"block\"\n");
    for b in &mesh.hex_block {
        let _ = writeln!(s, "{b}");
    }
    for (axis, name) in ["grid_u", "grid_v", "grid_w"].iter().enumerate() {
        let _ = writeln!(s, "CProp int \"{name}\"");
        for g in &mesh.hex_grid {
            let _ = writeln!(s, "{}", g[axis]);
        }
    }
    s.push_str("VProp bool \"singular\"\n");
    for &singular in &mesh.vertex_singular {
        let _ = writeln!(s, "{}", u8::from(singular));
    }
    Ok(s)
}

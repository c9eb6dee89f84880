//! VTK XML unstructured grid (`.vtu`, ASCII), for ParaView.

use std::io::{self, Write};

use super::scene::Scene;

/// Write a scene as `.vtu` text to `out`.
pub fn write(scene: &Scene, out: &mut dyn Write) -> io::Result<()> {
    let n_points = scene.points.len();
    let n_cells = scene.items.len();
    out.write_all("<?xml version=\"1.0\"?>\n".as_bytes())?;
    out.write_all(
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            .as_bytes(),
    )?;
    out.write_all("  <UnstructuredGrid>\n".as_bytes())?;
    writeln!(
        out,
        "    <Piece NumberOfPoints=\"{n_points}\" NumberOfCells=\"{n_cells}\">"
    )?;
    out.write_all("      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n".as_bytes())?;
    for p in &scene.points {
        writeln!(out, "          {} {} {}", p[0], p[1], p[2])?;
    }
    out.write_all("        </DataArray>\n      </Points>\n      <Cells>\n".as_bytes())?;
    out.write_all(
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n".as_bytes(),
    )?;
    for item in &scene.items {
        out.write_all("          ".as_bytes())?;
        let ids: Vec<String> = item.vertices.iter().map(u32::to_string).collect();
        out.write_all(ids.join(" ").as_bytes())?;
        out.write_all(b"\n")?;
    }
    out.write_all("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n".as_bytes())?;
    let mut offset = 0;
    for item in &scene.items {
        offset += item.vertices.len();
        writeln!(out, "          {offset}")?;
    }
    out.write_all("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n".as_bytes())?;
    for item in &scene.items {
        writeln!(out, "          {}", item.vtk_type)?;
    }
    out.write_all(
        "        </DataArray>\n      </Cells>\n      <CellData Scalars=\"block\">\n".as_bytes(),
    )?;
    for (name, values) in scene.int_fields() {
        writeln!(
            out,
            "        <DataArray type=\"Int64\" Name=\"{name}\" format=\"ascii\">"
        )?;
        for v in values {
            writeln!(out, "          {v}")?;
        }
        out.write_all("        </DataArray>\n".as_bytes())?;
    }
    out.write_all(
        "        <DataArray type=\"Float64\" Name=\"distance\" format=\"ascii\">\n".as_bytes(),
    )?;
    for item in &scene.items {
        writeln!(out, "          {}", item.distance)?;
    }
    out.write_all("        </DataArray>\n        <DataArray type=\"Float64\" Name=\"block_dims\" NumberOfComponents=\"3\" format=\"ascii\">\n".as_bytes())?;
    for item in &scene.items {
        let [u, v, w] = item.dims;
        writeln!(out, "          {u} {v} {w}")?;
    }
    out.write_all("        </DataArray>\n      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n".as_bytes())?;
    Ok(())
}

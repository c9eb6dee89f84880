//! VTK XML unstructured grid (`.vtu`, ASCII), for ParaView.

use std::fmt::Write;

use super::scene::Scene;

/// Render a scene as `.vtu` text.
pub fn render(scene: &Scene) -> String {
    let mut s = String::new();
    let n_points = scene.points.len();
    let n_cells = scene.items.len();
    s.push_str("<?xml version=\"1.0\"?>\n");
    s.push_str("<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    s.push_str("  <UnstructuredGrid>\n");
    let _ = writeln!(
        s,
        "    <Piece NumberOfPoints=\"{n_points}\" NumberOfCells=\"{n_cells}\">"
    );
    s.push_str("      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for p in &scene.points {
        let _ = writeln!(s, "          {} {} {}", p[0], p[1], p[2]);
    }
    s.push_str("        </DataArray>\n      </Points>\n      <Cells>\n");
    s.push_str("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for item in &scene.items {
        s.push_str("          ");
        let ids: Vec<String> = item.vertices.iter().map(u32::to_string).collect();
        s.push_str(&ids.join(" "));
        s.push('\n');
    }
    s.push_str("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    let mut offset = 0;
    for item in &scene.items {
        offset += item.vertices.len();
        let _ = writeln!(s, "          {offset}");
    }
    s.push_str("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for item in &scene.items {
        let _ = writeln!(s, "          {}", item.vtk_type);
    }
    s.push_str("        </DataArray>\n      </Cells>\n      <CellData Scalars=\"block\">\n");
    for (name, values) in scene.int_fields() {
        let _ = writeln!(
            s,
            "        <DataArray type=\"Int64\" Name=\"{name}\" format=\"ascii\">"
        );
        for v in values {
            let _ = writeln!(s, "          {v}");
        }
        s.push_str("        </DataArray>\n");
    }
    s.push_str("        <DataArray type=\"Float64\" Name=\"distance\" format=\"ascii\">\n");
    for item in &scene.items {
        let _ = writeln!(s, "          {}", item.distance);
    }
    s.push_str("        </DataArray>\n        <DataArray type=\"Float64\" Name=\"block_dims\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for item in &scene.items {
        let [u, v, w] = item.dims;
        let _ = writeln!(s, "          {u} {v} {w}");
    }
    s.push_str("        </DataArray>\n      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    s
}

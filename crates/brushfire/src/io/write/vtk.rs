//! Legacy VTK 3.0 ASCII (the version every viewer accepts).

use std::fmt::Write;

use super::scene::Scene;

/// Render a scene as legacy VTK text.
pub fn render(scene: &Scene) -> String {
    let mut s = String::new();
    s.push_str(
        "# vtk DataFile Version 3.0\nbrushfire block complex\nASCII\nDATASET UNSTRUCTURED_GRID\n",
    );
    let _ = writeln!(s, "POINTS {} double", scene.points.len());
    for p in &scene.points {
        let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
    }
    let size: usize = scene.items.iter().map(|i| i.vertices.len() + 1).sum();
    let _ = writeln!(s, "CELLS {} {size}", scene.items.len());
    for item in &scene.items {
        let _ = write!(s, "{}", item.vertices.len());
        for v in &item.vertices {
            let _ = write!(s, " {v}");
        }
        s.push('\n');
    }
    let _ = writeln!(s, "CELL_TYPES {}", scene.items.len());
    for item in &scene.items {
        let _ = writeln!(s, "{}", item.vtk_type);
    }
    let _ = writeln!(s, "CELL_DATA {}", scene.items.len());
    for (name, values) in scene.int_fields() {
        let _ = writeln!(s, "SCALARS {name} int 1\nLOOKUP_TABLE default");
        for v in values {
            let _ = writeln!(s, "{v}");
        }
    }
    s.push_str("SCALARS distance double 1\nLOOKUP_TABLE default\n");
    for item in &scene.items {
        let _ = writeln!(s, "{}", item.distance);
    }
    s.push_str("VECTORS block_dims double\n");
    for item in &scene.items {
        let [u, v, w] = item.dims;
        let _ = writeln!(s, "{u} {v} {w}");
    }
    s
}

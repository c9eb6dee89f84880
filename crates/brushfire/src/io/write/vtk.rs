//! Legacy VTK 3.0 ASCII (the version every viewer accepts).

use std::io::{self, Write};

use super::scene::Scene;

/// Write a scene as legacy VTK text to `out`.
pub fn write(scene: &Scene, out: &mut dyn Write) -> io::Result<()> {
    out.write_all(
        "# vtk DataFile Version 3.0\nbrushfire block complex\nASCII\nDATASET UNSTRUCTURED_GRID\n"
            .as_bytes(),
    )?;
    writeln!(out, "POINTS {} double", scene.points.len())?;
    for p in &scene.points {
        writeln!(out, "{} {} {}", p[0], p[1], p[2])?;
    }
    let size: usize = scene.items.iter().map(|i| i.vertices.len() + 1).sum();
    writeln!(out, "CELLS {} {size}", scene.items.len())?;
    for item in &scene.items {
        write!(out, "{}", item.vertices.len())?;
        for v in &item.vertices {
            write!(out, " {v}")?;
        }
        out.write_all(b"\n")?;
    }
    writeln!(out, "CELL_TYPES {}", scene.items.len())?;
    for item in &scene.items {
        writeln!(out, "{}", item.vtk_type)?;
    }
    writeln!(out, "CELL_DATA {}", scene.items.len())?;
    for (name, values) in scene.int_fields() {
        writeln!(out, "SCALARS {name} int 1\nLOOKUP_TABLE default")?;
        for v in values {
            writeln!(out, "{v}")?;
        }
    }
    out.write_all("SCALARS distance double 1\nLOOKUP_TABLE default\n".as_bytes())?;
    for item in &scene.items {
        writeln!(out, "{}", item.distance)?;
    }
    out.write_all("VECTORS block_dims double\n".as_bytes())?;
    for item in &scene.items {
        let [u, v, w] = item.dims;
        writeln!(out, "{u} {v} {w}")?;
    }
    Ok(())
}

//! MEDIT `.mesh` (ASCII): cells with their block as reference, wall facets
//! with their wall, arc edges with their arc (references are 1-based ids).

use std::io::{self, Write};

use super::scene::Scene;

/// Write a scene as MEDIT text to `out`.
pub fn write(scene: &Scene, out: &mut dyn Write) -> io::Result<()> {
    out.write_all("MeshVersionFormatted 2\nDimension 3\n".as_bytes())?;
    writeln!(out, "Vertices\n{}", scene.points.len())?;
    for p in &scene.points {
        writeln!(out, "{} {} {} 0", p[0], p[1], p[2])?;
    }
    let [cells, facets, edges] = scene.counts;
    let items = &scene.items;
    let cell_kw = if scene.cell_corners == 8 {
        "Hexahedra"
    } else {
        "Tetrahedra"
    };
    let section = |out: &mut dyn Write,
                   keyword: &str,
                   range: std::ops::Range<usize>,
                   reference: &dyn Fn(usize) -> i64|
     -> io::Result<()> {
        writeln!(out, "{keyword}\n{}", range.len())?;
        for i in range {
            for v in &items[i].vertices {
                write!(out, "{} ", v + 1)?;
            }
            writeln!(out, "{}", reference(i) + 1)?;
        }
        Ok(())
    };
    section(out, cell_kw, 0..cells, &|i| items[i].block)?;
    let facet_kw = if scene.cell_corners == 8 {
        "Quadrilaterals"
    } else {
        "Triangles"
    };
    section(out, facet_kw, cells..cells + facets, &|i| items[i].wall)?;
    section(out, "Edges", cells + facets..cells + facets + edges, &|i| {
        items[i].arc
    })?;
    out.write_all("End\n".as_bytes())?;
    Ok(())
}

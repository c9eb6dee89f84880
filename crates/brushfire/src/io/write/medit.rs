//! MEDIT `.mesh` (ASCII): cells with their block as reference, wall facets
//! with their wall, arc edges with their arc (references are 1-based ids).

use std::fmt::Write;

use super::scene::Scene;

/// Render a scene as MEDIT text.
pub fn render(scene: &Scene) -> String {
    let mut s = String::new();
    s.push_str("MeshVersionFormatted 2\nDimension 3\n");
    let _ = writeln!(s, "Vertices\n{}", scene.points.len());
    for p in &scene.points {
        let _ = writeln!(s, "{} {} {} 0", p[0], p[1], p[2]);
    }
    let [cells, facets, edges] = scene.counts;
    let items = &scene.items;
    let cell_kw = if scene.cell_corners == 8 {
        "Hexahedra"
    } else {
        "Tetrahedra"
    };
    let section = |s: &mut String,
                   keyword: &str,
                   range: std::ops::Range<usize>,
                   reference: &dyn Fn(usize) -> i64| {
        let _ = writeln!(s, "{keyword}\n{}", range.len());
        for i in range {
            for v in &items[i].vertices {
                let _ = write!(s, "{} ", v + 1);
            }
            let _ = writeln!(s, "{}", reference(i) + 1);
        }
    };
    section(&mut s, cell_kw, 0..cells, &|i| items[i].block);
    let facet_kw = if scene.cell_corners == 8 {
        "Quadrilaterals"
    } else {
        "Triangles"
    };
    section(&mut s, facet_kw, cells..cells + facets, &|i| items[i].wall);
    section(
        &mut s,
        "Edges",
        cells + facets..cells + facets + edges,
        &|i| items[i].arc,
    );
    s.push_str("End\n");
    s
}

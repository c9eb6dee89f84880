//! Writing a complex over a refined parametrization back as `.hexex`, in
//! MC3D's layout: the refined tets with their exact parameters, the wall
//! triangles with their walls' fire distances, and the features.

use super::input::ParamInput;
use super::mesh::TetMesh;
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::exact::Rational;
use crate::ids::{CellId, EdgeId, FacetId, VertexId};
use crate::io::hexex::{render, Features, Numbers};

/// The `.hexex` text of `complex` over `mesh` (which refines `input`):
/// every interior wall facet is listed with its wall's distance.
pub fn hexex_text(
    mesh: &TetMesh,
    complex: &Complex,
    input: &ParamInput,
    numbers: Numbers,
) -> String {
    let positions: Vec<[f64; 3]> = (0..mesh.vertex_count())
        .map(|v| mesh.position(VertexId::new(v)))
        .collect();
    let tets: Vec<[u32; 4]> = (0..mesh.cell_count())
        .map(|c| {
            let v = mesh.cell_vertices(CellId::new(c));
            [v[0].0, v[1].0, v[2].0, v[3].0]
        })
        .collect();
    let params: Vec<[[Rational; 3]; 4]> = (0..mesh.cell_count())
        .map(|c| std::array::from_fn(|k| mesh.corner_param(CellId::new(c), k).into_owned()))
        .collect();
    let triangle = |f: FacetId| {
        let v = mesh.facet_vertices(f);
        [v[0].0, v[1].0, v[2].0]
    };
    let mut walls: Vec<([u32; 3], Rational)> = Vec::new();
    for wall in complex.walls.iter().filter(|w| !w.is_boundary()) {
        for &f in &wall.facets {
            walls.push((triangle(f), wall.distance.clone()));
        }
    }
    walls.sort_by_key(|w| w.0);
    let features = input.features.as_ref().map(|given| Features {
        vertices: given.vertices.clone(),
        edges: (0..mesh.edge_count())
            .map(EdgeId::new)
            .filter(|&e| mesh.is_feature_edge(e))
            .map(|e| {
                let [a, b] = mesh.edge_vertices(e);
                [a.0, b.0]
            })
            .collect(),
        faces: (0..mesh.facet_count())
            .map(FacetId::new)
            .filter(|&f| mesh.is_feature_facet(f))
            .map(triangle)
            .collect(),
    });
    render(
        &positions,
        &tets,
        &params,
        Some(&walls),
        features.as_ref(),
        numbers,
    )
}

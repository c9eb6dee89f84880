//! A seamless parametrization as read and checked: the tet mesh, its
//! singular and feature edges, feature faces, and the walls the file gives.

use rustc_hash::FxHashSet as HashSet;
use std::path::Path;

use super::mesh::{Singularities, TetMesh, TetMeshParts};
use crate::cells::CellMesh;
use crate::error::{InputError, InputErrorKind, Location};
use crate::exact::Rational;
use crate::ids::{EdgeId, FacetId, VertexId};
use crate::io::hexex::{Features, RawParamMesh};

/// A checked parametrization.
#[derive(Debug)]
pub struct ParamInput {
    /// The input tet mesh, validated: exactly seamless, aligned.
    pub mesh: TetMesh,
    /// Feature edges (vertex pairs, lower id first).
    pub feature_edges: HashSet<[u32; 2]>,
    /// Feature faces (sorted vertex triples).
    pub feature_faces: HashSet<[u32; 3]>,
    /// Feature vertices.
    pub feature_vertices: HashSet<u32>,
    /// The features as read (for writing them back).
    pub features: Option<Features>,
    /// Wall triangles given in the file (sorted vertex triples) with their distances.
    pub walls: Option<Vec<([u32; 3], Rational)>>,
    /// Things worth telling the user.
    pub notes: Vec<String>,
}

fn sorted3(f: [u32; 3]) -> [u32; 3] {
    let mut f = f;
    f.sort_unstable();
    f
}

impl ParamInput {
    /// Check a parametrization as read.
    pub fn build(raw: RawParamMesh) -> Result<ParamInput, InputError> {
        ParamInput::check(raw).map_err(|(e, _)| e)
    }

    /// Check a parametrization as read, handing it back with the error
    /// when the check fails (the caller may sanitize it): its parameters
    /// move into the mesh, and back, without a copy.
    pub fn check(mut raw: RawParamMesh) -> Result<ParamInput, (InputError, Box<RawParamMesh>)> {
        let params = std::mem::take(&mut raw.params);
        let tets: Vec<VertexId> = raw.tets.iter().flatten().map(|&v| VertexId(v)).collect();
        let original: Vec<u32> = (0..raw.tets.len() as u32).collect();
        let built = TetMesh::build_or_return(TetMeshParts {
            path: &raw.path,
            positions: raw.positions.clone(),
            tets,
            params,
            original,
            singularities: Singularities::Compute,
            locate: &|t: usize| raw.tet_location(t),
        });
        let mut mesh = match built {
            Ok(mesh) => mesh,
            Err(rejected) => {
                let (e, params) = *rejected;
                raw.params = params;
                return Err((e, Box::new(raw)));
            }
        };
        match Listed::check(&mut mesh, &raw) {
            Ok(listed) => Ok(ParamInput {
                mesh,
                feature_edges: listed.feature_edges,
                feature_faces: listed.feature_faces,
                feature_vertices: listed.feature_vertices,
                features: raw.features,
                walls: listed.walls,
                notes: listed.notes,
            }),
            Err(e) => {
                raw.params = std::mem::take(&mut mesh.params);
                Err((e, Box::new(raw)))
            }
        }
    }
}

/// What a parametrization's file lists beside its mesh, checked against the
/// mesh: features (marked on the mesh), walls, and notes for the user.
struct Listed {
    feature_edges: HashSet<[u32; 2]>,
    feature_faces: HashSet<[u32; 3]>,
    feature_vertices: HashSet<u32>,
    walls: Option<Vec<([u32; 3], Rational)>>,
    notes: Vec<String>,
}

impl Listed {
    /// Check what `raw` lists against `mesh`, marking its features there.
    fn check(mesh: &mut TetMesh, raw: &RawParamMesh) -> Result<Listed, InputError> {
        let mut notes = Vec::new();
        let unused = mesh.vertex_count() - used_vertices(mesh);
        if unused > 0 {
            notes.push(format!("{unused} vertices are in no tet"));
        }
        // The mesh's edges and faces, to look listed features and walls up
        // in: only made when the file lists some (a million tets have
        // three million of them).
        let listed = raw.features.is_some() || raw.walls.is_some();
        let (edges, faces): (HashSet<[u32; 2]>, HashSet<[u32; 3]>) = if listed {
            let edges = mesh.conn.edge_vertices.iter();
            let faces = (0..mesh.facet_count()).map(|f| mesh.facet_vertices(FacetId::new(f)));
            (
                edges.map(|[a, b]| [a.0, b.0]).collect(),
                faces.map(|v| sorted3([v[0].0, v[1].0, v[2].0])).collect(),
            )
        } else {
            Default::default()
        };
        let mut feature_edges = HashSet::default();
        let mut feature_faces = HashSet::default();
        let mut feature_vertices = HashSet::default();
        if let Some(f) = &raw.features {
            for &[a, b] in &f.edges {
                let e = [a.min(b), a.max(b)];
                if !edges.contains(&e) {
                    return Err(not_in_mesh(
                        &raw.path,
                        format!("feature edge ({a}, {b}) is not an edge of the mesh"),
                    ));
                }
                feature_edges.insert(e);
            }
            for &t in &f.faces {
                let s = sorted3(t);
                if !faces.contains(&s) {
                    return Err(not_in_mesh(
                        &raw.path,
                        format!("feature face {t:?} is not a face of the mesh"),
                    ));
                }
                feature_faces.insert(s);
            }
            for &v in &f.vertices {
                if v as usize >= mesh.vertex_count() {
                    return Err(not_in_mesh(
                        &raw.path,
                        format!("feature vertex {v} is not a vertex of the mesh"),
                    ));
                }
                feature_vertices.insert(v);
            }
        }
        let walls = match &raw.walls {
            Some(list) => {
                let mut out = Vec::with_capacity(list.len());
                for (t, d) in list {
                    let s = sorted3(*t);
                    if !faces.contains(&s) {
                        return Err(not_in_mesh(
                            &raw.path,
                            format!("wall triangle {t:?} is not a face of the mesh"),
                        ));
                    }
                    out.push((s, d.clone()));
                }
                Some(out)
            }
            None => None,
        };
        mesh.mark_feature_edges(&feature_edges);
        mesh.mark_feature_faces(&feature_faces);
        mesh.mark_feature_vertices(&feature_vertices);
        check_feature_alignment(mesh, &raw.path)?;
        Ok(Listed {
            feature_edges,
            feature_faces,
            feature_vertices,
            walls,
            notes,
        })
    }
}

impl ParamInput {
    /// The number of feature faces, edges and vertices given.
    pub fn feature_count(&self) -> usize {
        self.feature_faces.len() + self.feature_edges.len() + self.feature_vertices.len()
    }

    /// The path of the input.
    pub fn path(&self) -> &Path {
        &self.mesh.path
    }

    /// The number of singular edges.
    pub fn singular_edge_count(&self) -> usize {
        (0..self.mesh.edge_count())
            .filter(|&e| self.mesh.is_singular(EdgeId::new(e)))
            .count()
    }
}

/// Feature edges must run along a parameter axis and feature faces lie in
/// an iso-plane, as walls and arcs do; a fire could not keep them otherwise.
fn check_feature_alignment(mesh: &TetMesh, path: &Path) -> Result<(), InputError> {
    for e in (0..mesh.edge_count()).map(EdgeId::new) {
        if !mesh.is_feature_edge(e) {
            continue;
        }
        let [a, b] = mesh.edge_vertices(e);
        let c = mesh.edge_fan(e).cells[0];
        let corner = |v: VertexId| mesh.cell_vertices(c).iter().position(|&x| x == v);
        let (Some(i), Some(j)) = (corner(a), corner(b)) else {
            continue;
        };
        let (p, q) = (mesh.corner_param(c, i), mesh.corner_param(c, j));
        if (0..3).filter(|&k| p[k] != q[k]).count() != 1 {
            return Err(InputError::new(
                path,
                Location::File,
                InputErrorKind::FeatureEdgeNotAligned { edge: [a.0, b.0] },
            ));
        }
    }
    for f in (0..mesh.facet_count()).map(FacetId::new) {
        let first = mesh.facet_half_facets(f)[0];
        if mesh.is_feature_facet(f) && first.and_then(|h| mesh.half_facet_normal(h)).is_none() {
            let v = mesh.facet_vertices(f);
            return Err(InputError::new(
                path,
                Location::File,
                InputErrorKind::FeatureFaceNotAligned {
                    face: [v[0].0, v[1].0, v[2].0],
                },
            ));
        }
    }
    Ok(())
}

fn used_vertices(mesh: &TetMesh) -> usize {
    let mut used = vec![false; mesh.vertex_count()];
    for v in &mesh.tets {
        used[v.index()] = true;
    }
    used.into_iter().filter(|&u| u).count()
}

fn not_in_mesh(path: &Path, what: String) -> InputError {
    InputError::new(
        path,
        Location::File,
        InputErrorKind::Syntax {
            expected: "elements of the tet mesh".into(),
            found: what,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{perturbed, tetrahedralize_mesh, wedges};

    /// A check that fails hands the parametrization back as it was given
    /// (sanitizing starts from it), and one that passes keeps every
    /// parameter in the mesh.
    #[test]
    fn a_failed_check_hands_the_parameters_back() {
        let hexes = wedges(5, 1).hex_mesh(1).unwrap();
        let raw = tetrahedralize_mesh(&hexes, "w.hexex".into());
        let input = ParamInput::check(raw.clone()).expect("seamless");
        assert_eq!(input.mesh.params, raw.params);
        let noisy = perturbed(&raw, 1e-3, 7);
        let (error, back) = ParamInput::check(noisy.clone()).expect_err("not seamless");
        assert!(error.kind.is_sanitizable(), "{error}");
        assert_eq!(back.params, noisy.params);
        assert_eq!(back.tets, noisy.tets);
    }
}

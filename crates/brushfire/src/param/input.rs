//! A seamless parametrization as read and checked: the tet mesh, its
//! singular and feature edges, feature faces, and the walls the file gives.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use super::mesh::{Singularities, TetMesh};
use crate::cells::CellMesh;
use crate::error::{Error, InputError, InputErrorKind, Location};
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
        ParamInput::check(&raw)
    }

    /// Check a parametrization as read, leaving it to the caller (who may
    /// sanitize it when the check fails).
    pub fn check(raw: &RawParamMesh) -> Result<ParamInput, InputError> {
        let locate = |t: usize| raw.tet_location(t);
        let tets: Vec<VertexId> = raw.tets.iter().flatten().map(|&v| VertexId(v)).collect();
        let original: Vec<u32> = (0..raw.tets.len() as u32).collect();
        let mesh = TetMesh::build(
            &raw.path,
            raw.positions.clone(),
            tets,
            raw.params.clone(),
            original,
            Singularities::Compute,
            &locate,
        )?;
        let mut notes = Vec::new();
        let unused = mesh.vertex_count() - used_vertices(&mesh);
        if unused > 0 {
            notes.push(format!("{unused} vertices are in no tet"));
        }
        let edges: HashSet<[u32; 2]> = mesh
            .conn
            .edge_vertices
            .iter()
            .map(|[a, b]| [a.0, b.0])
            .collect();
        let faces: HashSet<[u32; 3]> = (0..mesh.facet_count())
            .map(|f| {
                let v = mesh.facet_vertices(FacetId::new(f));
                sorted3([v[0].0, v[1].0, v[2].0])
            })
            .collect();
        let mut feature_edges = HashSet::new();
        let mut feature_faces = HashSet::new();
        let mut feature_vertices = HashSet::new();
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
        let mut mesh = mesh;
        mesh.mark_feature_edges(&feature_edges);
        mesh.mark_feature_faces(&feature_faces);
        mesh.mark_feature_vertices(&feature_vertices);
        check_feature_alignment(&mesh, &raw.path)?;
        Ok(ParamInput {
            mesh,
            feature_edges,
            feature_faces,
            feature_vertices,
            features: raw.features.clone(),
            walls,
            notes,
        })
    }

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
                InputErrorKind::MisalignedFeature(format!(
                    "feature edge ({}, {}) does not run along a parameter axis",
                    a.0, b.0
                )),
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
                InputErrorKind::MisalignedFeature(format!(
                    "feature face ({}, {}, {}) does not lie in a plane of constant u, v or w",
                    v[0].0, v[1].0, v[2].0
                )),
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

/// Read and check a `.hexex` file.
pub fn read(path: &Path) -> Result<ParamInput, Error> {
    Ok(read_with(path, Sanitize::Never)?.0)
}

/// When to sanitize a parametrization (paper Sec. 6) before using it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Sanitize {
    /// When it is not exactly seamless, aligned and positive as read.
    #[default]
    Auto,
    /// Always.
    Always,
    /// Never: refuse what is not exactly seamless.
    Never,
}

/// Read and check a `.hexex` file, sanitizing it as `when` says; with the
/// sanitizer's report when it ran.
pub fn read_with(
    path: &Path,
    when: Sanitize,
) -> Result<(ParamInput, Option<super::sanitize::Sanitized>), Error> {
    let text = crate::io::read_text(path)?;
    let raw = crate::io::hexex::parse(&text, path)?;
    let exact = match when {
        Sanitize::Always => None,
        Sanitize::Never => return Ok((ParamInput::build(raw)?, None)),
        Sanitize::Auto => match ParamInput::check(&raw) {
            Ok(input) => return Ok((input, None)),
            Err(e) if e.kind.is_sanitizable() => Some(e),
            Err(e) => return Err(e.into()),
        },
    };
    let report = super::sanitize::sanitize(&raw).map_err(|e| match exact {
        // The exact check's finding, with why sanitizing did not help.
        Some(mut first) => {
            first
                .kind
                .append(&format!("; sanitizing did not help: {}", e.kind));
            first
        }
        None => e,
    })?;
    let mut input = ParamInput::check(&report.raw).map_err(|mut e| {
        e.kind
            .append(" (after sanitizing, which keeps every boundary face on its plane)");
        e
    })?;
    input.notes.push(format!(
        "sanitized in {:.3} s: parameters moved by at most {:.3e}; {} cut sheets, {} boundary sheets, {} core constraints",
        report.seconds, report.max_change, report.cut_sheets, report.align_sheets, report.core_rank
    ));
    Ok((input, Some(report)))
}

/// A path's display name for statistics.
pub fn name(path: &Path) -> String {
    PathBuf::from(path).display().to_string()
}

//! The checks of a materialized ψ (APPLICATIONS §1.9 P2–P4), all exact:
//! every tet positive in ψ, ψ's volume the hex count, and the refinement a
//! valid integer-grid map as HexHex defines it — a seamless
//! parametrization (built and checked as any input is) whose transitions
//! translate by integers, whose boundary faces lie on integer planes and
//! whose singular edges lie on integer lines, and which keeps the mesh's
//! boundary and singular edges.

use std::collections::{HashMap, HashSet};

use super::igm_map::{Holder, Igm, IgmDefect};
use crate::cells::CellMesh;
use crate::error::Location;
use crate::exact::{Rational, Sum};
use crate::ids::{EdgeId, FacetId, HalfFacetId, VertexId};
use crate::param::geom::volume6;
use crate::param::mesh::{Singularities, TetMesh, TetMeshParts};
use crate::topology::NO_CELL;

/// Check a materialized ψ over the refinement of `mesh`.
pub(crate) fn verify(igm: &Igm, mesh: &TetMesh) -> Result<(), IgmDefect> {
    let mut volume = Sum::default();
    for (t, p) in igm.params.iter().enumerate() {
        let v = volume6(p);
        if v.signum() <= 0 {
            return Err(IgmDefect::Inverted { tet: t });
        }
        volume.add(&v);
    }
    let hexes = i64::try_from(igm.hexes).ok().and_then(|h| h.checked_mul(6));
    if !hexes.is_some_and(|h| volume.equals(&Rational::from_int(h))) {
        let volume = &volume.value() / &Rational::from_int(6);
        return Err(IgmDefect::HexVolume {
            hexes: igm.hexes,
            volume,
        });
    }
    let built = TetMesh::build(TetMeshParts {
        path: &mesh.path,
        positions: igm.positions.clone(),
        tets: igm.tets.iter().flatten().map(|&v| VertexId(v)).collect(),
        params: igm.params.clone(),
        original: (0..igm.tets.len() as u32).collect(),
        singularities: Singularities::Compute,
        locate: &|t| Location::Element {
            kind: "refined tet",
            index: t,
        },
    })
    .map_err(|e| match e.location {
        Location::File => IgmDefect::NotSeamless(e.kind.to_string()),
        at => IgmDefect::NotSeamless(format!("{at}: {}", e.kind)),
    })?;
    translations(&built)?;
    boundary(&built, igm, mesh)?;
    singular_edges(&built, igm, mesh)
}

fn facet_vertices(m: &TetMesh, f: usize) -> [u32; 3] {
    let v = m.facet_vertices(FacetId::new(f));
    [v[0].0, v[1].0, v[2].0]
}

/// Every transition translates by integers.
fn translations(built: &TetMesh) -> Result<(), IgmDefect> {
    for (f, t) in built.transitions.first_sides().enumerate() {
        if !t.shift.iter().all(Rational::is_integer) {
            return Err(IgmDefect::Translation {
                facet: facet_vertices(built, f),
                shift: t.shift.clone(),
            });
        }
    }
    Ok(())
}

/// Every boundary face on an integer plane, and on a boundary face of the mesh.
fn boundary(built: &TetMesh, igm: &Igm, mesh: &TetMesh) -> Result<(), IgmDefect> {
    let mut outside: HashSet<[u32; 3]> = HashSet::new();
    for f in 0..mesh.facet_count() {
        if mesh.conn.facet_halves[f][1] == NO_CELL {
            let mut v = facet_vertices(mesh, f);
            v.sort_unstable();
            outside.insert(v);
        }
    }
    for (f, &[h, other]) in built.conn.facet_halves.iter().enumerate() {
        if other != NO_CELL {
            continue;
        }
        let facet = facet_vertices(built, f);
        let axis = built
            .half_facet_normal(HalfFacetId(h))
            .ok_or(IgmDefect::BoundaryOffGrid { facet })?;
        let (t, local) = (h as usize / 4, h as usize % 4);
        let corner = crate::shapes::tet::TET_FACETS[local][0];
        if !built.params[t][corner][axis.axis().index()].is_integer() {
            return Err(IgmDefect::BoundaryOffGrid { facet });
        }
        match spanned(igm, &facet).as_deref() {
            Some(&[a, b, c]) if outside.contains(&[a, b, c]) => {}
            _ => return Err(IgmDefect::BoundaryInside { facet }),
        }
    }
    Ok(())
}

/// The mesh vertices of the elements holding refined vertices `vs`,
/// sorted; `None` when one lies inside a mesh tet. A refined edge or face
/// lies in the mesh element these span.
fn spanned(igm: &Igm, vs: &[u32]) -> Option<Vec<u32>> {
    let mut on = Vec::new();
    for &v in vs {
        match &igm.holders[v as usize] {
            Holder::Cell(_) => return None,
            h => on.extend_from_slice(h.vertices()),
        }
    }
    on.sort_unstable();
    on.dedup();
    Some(on)
}

/// Every singular edge on an integer line, and singular exactly where it
/// lies on a singular edge of the mesh.
fn singular_edges(built: &TetMesh, igm: &Igm, mesh: &TetMesh) -> Result<(), IgmDefect> {
    let input_edges: HashMap<[u32; 2], bool> = (0..mesh.edge_count())
        .map(|e| {
            let [a, b] = mesh.edge_vertices(EdgeId::new(e));
            (
                [a.0.min(b.0), a.0.max(b.0)],
                mesh.is_singular(EdgeId::new(e)),
            )
        })
        .collect();
    let mut covered: HashSet<[u32; 2]> = HashSet::new();
    for e in 0..built.edge_count() {
        let id = EdgeId::new(e);
        let [a, b] = built.edge_vertices(id);
        let edge = [a.0, b.0];
        let along = match spanned(igm, &edge).as_deref() {
            Some(&[x, y]) => input_edges.get(&[x, y]).map(|&s| ([x, y], s)),
            _ => None,
        };
        let singular = built.is_singular(id);
        if singular != along.is_some_and(|(_, s)| s) {
            return Err(IgmDefect::Singularity { edge, singular });
        }
        if !singular {
            continue;
        }
        covered.insert(along.expect("singular implies along").0);
        let c = built.edge_fan(id).cells[0];
        let param = |v: VertexId| {
            let k = built
                .cell_vertices(c)
                .iter()
                .position(|&x| x == v)
                .expect("edge of its fan's cell");
            built.corner_param(c, k).into_owned()
        };
        let (pa, pb) = (param(a), param(b));
        if (0..3).any(|i| pa[i] == pb[i] && !pa[i].is_integer()) {
            return Err(IgmDefect::SingularOffGrid { edge });
        }
    }
    for e in (0..mesh.edge_count())
        .map(EdgeId::new)
        .filter(|&e| mesh.is_singular(e))
    {
        let [a, b] = mesh.edge_vertices(e);
        let edge = [a.0.min(b.0), a.0.max(b.0)];
        if !covered.contains(&edge) {
            return Err(IgmDefect::Singularity {
                edge,
                singular: false,
            });
        }
    }
    Ok(())
}

//! The checks of a materialized ψ (APPLICATIONS §1.9 P2–P4), all exact:
//! every tet positive in ψ, ψ's volume the hex count, and the refinement a
//! valid integer-grid map as HexHex defines it — a seamless
//! parametrization (built and checked as any input is) whose transitions
//! translate by integers, whose boundary faces lie on integer planes and
//! whose singular edges lie on integer lines, and which keeps the mesh's
//! boundary and singular edges.

use std::collections::{HashMap, HashSet};

use super::igm::{Holder, Igm};
use crate::cells::CellMesh;
use crate::error::Location;
use crate::exact::{Rational, Sum};
use crate::ids::{EdgeId, FacetId, HalfFacetId, VertexId};
use crate::param::geom::volume6;
use crate::param::mesh::{Singularities, TetMesh};
use crate::topology::NO_CELL;

/// What is wrong with a materialized ψ: the check that failed and where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub(crate) enum IgmDefect {
    /// P2: a meta-tet of σ is not positive in one of its boxes.
    #[error("meta-tet {index} of block b{block} is not positive in the {} box", if *quantized { "quantized" } else { "continuous" })]
    MetaTet {
        /// The block.
        block: usize,
        /// The meta-tet, in `BlockSigma::meta_tets` order.
        index: usize,
        /// True for the quantized box.
        quantized: bool,
    },
    /// σ is not one affine map on a tile with four corners.
    #[error("σ of block b{block} bends inside its tile {tile}, which has four corners")]
    TileNotAffine {
        /// The block.
        block: usize,
        /// The tile, in the block's list.
        tile: usize,
    },
    /// A cell of the cutting is flat.
    #[error("block b{block} has a flat cell at its tile {tile}")]
    FlatCell {
        /// The block.
        block: usize,
        /// The tile, in the block's list.
        tile: usize,
    },
    /// Clipping a tet by a cell went wrong.
    #[error("clipping tet {tet}: {message}")]
    Clipping {
        /// The mesh tet.
        tet: usize,
        /// What went wrong.
        message: String,
    },
    /// A tet lies in no cell of its block.
    #[error("tet {tet} lies in no cell of its block")]
    Uncovered {
        /// The mesh tet.
        tet: usize,
    },
    /// A piece of a tet triangulated into a flat tet.
    #[error("a piece of tet {tet} has a flat tet")]
    Degenerate {
        /// The mesh tet.
        tet: usize,
    },
    /// P3: the pieces of a mesh tet do not add up to its φ volume.
    #[error("the pieces of tet {tet} do not add up to its parametric volume")]
    PieceVolume {
        /// The mesh tet.
        tet: usize,
    },
    /// A refined tet is not positive in ψ.
    #[error("refined tet {tet} is not positively oriented in ψ")]
    Inverted {
        /// The refined tet.
        tet: usize,
    },
    /// P3: ψ's volume is not the hex count.
    #[error("ψ has volume {volume}, but the blocks hold {hexes} hexes")]
    HexVolume {
        /// The hex count.
        hexes: u64,
        /// ψ's volume.
        volume: Rational,
    },
    /// P4: the refinement with ψ is no valid seamless parametrization.
    #[error("the refinement is no seamless parametrization: {0}")]
    NotSeamless(String),
    /// P4: a transition translates by a non-integer.
    #[error("the transition across face {facet:?} translates by {shift:?}, not by integers")]
    Translation {
        /// The face's vertices.
        facet: [u32; 3],
        /// The translation.
        shift: [Rational; 3],
    },
    /// P4: a boundary face lies on no integer plane.
    #[error("boundary face {facet:?} lies on no integer plane")]
    BoundaryOffGrid {
        /// The face's vertices.
        facet: [u32; 3],
    },
    /// A boundary face of the refinement is not on the mesh's boundary.
    #[error("boundary face {facet:?} of the refinement is not on the mesh's boundary (a hanging vertex?)")]
    BoundaryInside {
        /// The face's vertices.
        facet: [u32; 3],
    },
    /// P4: a singular edge lies on no integer line.
    #[error("singular edge {edge:?} lies on no integer line")]
    SingularOffGrid {
        /// The edge's vertices.
        edge: [u32; 2],
    },
    /// An edge is singular in the refinement and not in the mesh, or the other way.
    #[error("edge {edge:?} is {} in the refinement but not in the mesh", if *singular { "singular" } else { "regular" })]
    Singularity {
        /// The edge's vertices.
        edge: [u32; 2],
        /// Whether it is singular in the refinement.
        singular: bool,
    },
}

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
    let built = TetMesh::build(
        &mesh.path,
        igm.positions.clone(),
        igm.tets.iter().flatten().map(|&v| VertexId(v)).collect(),
        igm.params.clone(),
        (0..igm.tets.len() as u32).collect(),
        Singularities::Compute,
        &|t| Location::Element {
            kind: "refined tet",
            index: t,
        },
    )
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
    for (f, t) in built.transitions.iter().enumerate() {
        if !t[0].shift.iter().all(Rational::is_integer) {
            return Err(IgmDefect::Translation {
                facet: facet_vertices(built, f),
                shift: t[0].shift.clone(),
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
        let corner = crate::param::tables::TET_FACETS[local][0];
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

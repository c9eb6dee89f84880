//! A complex's block faces as the T-mesh needs them, in each block's chart:
//! the wall pieces on every face (their extent and the map into the block
//! across), and the arc lines on every face.

use std::collections::{BTreeMap, BTreeSet};

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::exact::Rational;
use crate::frame::{Dir, Transition};
use crate::ids::{CellId, FacetId, VertexId, WallId};

/// A point in a block's chart.
pub(super) type P3 = [Rational; 3];

/// One wall as seen from one block face.
#[derive(Clone, Debug)]
pub(super) struct Piece {
    /// The wall.
    pub wall: WallId,
    /// Its lowest corner on the face, in the block's chart.
    pub lo: P3,
    /// Its highest corner.
    pub hi: P3,
    /// The block across and the map from this block's chart to that
    /// block's; `None` on the boundary.
    pub across: Option<(usize, Transition)>,
}

/// Per block, per face ([`Dir::index`]), something.
pub(super) type PerFace<T> = Vec<[T; 6]>;

/// The faces of every block of a complex.
#[derive(Clone, Debug)]
pub(super) struct Faces {
    /// Per block face, its wall pieces, by wall.
    pub pieces: PerFace<Vec<Piece>>,
    /// Per block face and axis: where the arc lines on the face that run
    /// along that axis lie, as their coordinate on the face's third axis.
    pub lines: PerFace<[BTreeSet<Rational>; 3]>,
}

/// Where a facet lies in its block: the half-facet's cell, the block, the
/// face, and the facet's corners in the block's chart.
struct Seen {
    cell: CellId,
    block: usize,
    face: Dir,
    corners: Vec<(VertexId, P3)>,
}

fn seen<M: CellMesh>(mesh: &M, c: &Complex, f: FacetId) -> Vec<Seen> {
    mesh.facet_half_facets(f)
        .into_iter()
        .flatten()
        .filter_map(|h| {
            let cell = mesh.half_facet_cell(h);
            let chart = c.cell_chart.get(cell.index());
            let face = chart.apply_dir(mesh.half_facet_normal(h)?);
            let vertices = mesh.cell_vertices(cell);
            let corners = mesh
                .local_facet_corners(mesh.half_facet_local(h))
                .iter()
                .map(|&k| (vertices[k], chart.apply(&mesh.corner_param(cell, k))))
                .collect();
            Some(Seen {
                cell,
                block: c.cell_block[cell.index()].index(),
                face,
                corners,
            })
        })
        .collect()
}

impl Faces {
    /// Read the faces of `complex`'s blocks off its wall facets.
    pub fn of<M: CellMesh>(mesh: &M, complex: &Complex) -> Faces {
        let n = complex.blocks.len();
        let mut pieces: BTreeMap<(usize, usize, WallId), Piece> = BTreeMap::new();
        let mut lines: PerFace<[BTreeSet<Rational>; 3]> =
            vec![std::array::from_fn(|_| std::array::from_fn(|_| BTreeSet::new())); n];
        for (fi, wall) in complex.facet_wall.iter() {
            let f = FacetId::new(fi);
            let sides = seen(mesh, complex, f);
            for (k, s) in sides.iter().enumerate() {
                let across = sides.get(1 - k).map(|o| {
                    let h = mesh.half_facet_of(f, s.cell);
                    let map = complex
                        .cell_chart
                        .get(s.cell.index())
                        .inverse()
                        .then(&mesh.transition(h))
                        .then(&complex.cell_chart.get(o.cell.index()));
                    (o.block, map)
                });
                let piece = pieces
                    .entry((s.block, s.face.index(), wall))
                    .or_insert_with(|| Piece {
                        wall,
                        lo: s.corners[0].1.clone(),
                        hi: s.corners[0].1.clone(),
                        across,
                    });
                for (_, p) in &s.corners {
                    for ((x, lo), hi) in p.iter().zip(&mut piece.lo).zip(&mut piece.hi) {
                        if x < lo {
                            *lo = x.clone();
                        }
                        if x > hi {
                            *hi = x.clone();
                        }
                    }
                }
                let normal = s.face.axis().index();
                for &e in mesh.facet_edges(f).iter() {
                    if complex.edge_arc.get(e.index()).is_none() {
                        continue;
                    }
                    let ends = mesh.edge_vertices(e);
                    let at = |v: VertexId| s.corners.iter().find(|(w, _)| *w == v).map(|c| &c.1);
                    let (Some(a), Some(b)) = (at(ends[0]), at(ends[1])) else {
                        continue;
                    };
                    let differ: Vec<usize> = (0..3).filter(|&i| a[i] != b[i]).collect();
                    if let [along] = differ[..] {
                        if along != normal {
                            let third = 3 - along - normal;
                            lines[s.block][s.face.index()][along].insert(a[third].clone());
                        }
                    }
                }
            }
        }
        let mut per_face: PerFace<Vec<Piece>> = vec![std::array::from_fn(|_| Vec::new()); n];
        for ((b, d, _), p) in pieces {
            per_face[b][d].push(p);
        }
        Faces {
            pieces: per_face,
            lines,
        }
    }
}

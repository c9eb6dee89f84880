//! The quantized map ψ = σ∘φ made explicit (APPLICATIONS §1.2, way (i)):
//! the tet mesh refined so that ψ is affine on every tet, which makes it
//! an exact integer-grid map that any extractor (HexEx, HexHex) can read.
//!
//! Every tet is cut, in its block's chart, by the cells of
//! [`super::cutting`] it straddles (exact half-space clipping), and every
//! piece is triangulated by pulling from its lowest vertex. The cells form
//! a face-to-face complex per block with the same trace on both sides of
//! every wall, so the pieces meet face to face across tets and blocks, and
//! the pulling triangulation cuts every shared face the same way from both
//! sides: the result is a conforming tet mesh with no hanging vertex. A new
//! vertex is known by the lowest-dimensional mesh element holding it and
//! its exact barycentric coordinates there, which do not depend on the
//! chart, so the copies of a point computed in two blocks are one vertex.

use std::collections::HashMap;

use rayon::prelude::*;

use super::clip::{Bary, Clipped, Polytope};
use super::cutting::{cuttings, widened_box, Affine, Cutting};
use super::igm_check::verify;
use super::igm_map::{Holder, Igm, IgmDefect};
use super::layout::Layout;
use super::sigma::BlockSigma;
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::InternalError;
use crate::exact::{Approx, Rational, Sum};
use crate::ids::{CellId, VertexId};
use crate::io::hexex::{render, Numbers};
use crate::param::geom::{volume6, P3};
use crate::param::mesh::TetMesh;

/// A new vertex: its holder and its barycentric coordinates there, by
/// vertex id after the lowest (the same from every tet and chart).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct Key {
    holder: Holder,
    weights: Vec<Rational>,
}

/// What one mesh tet becomes, before its new vertices have ids.
enum Pieces<'a> {
    /// Kept whole, with σ this map on it.
    Whole(&'a Affine),
    /// Cut into pieces, each with σ's map on it.
    Cut(Vec<(&'a Affine, Polytope)>),
}

fn defect(d: IgmDefect) -> InternalError {
    InternalError::new("integer-grid map", d.to_string())
}

/// The corners of tet `c` in its block's chart.
fn block_corners(mesh: &TetMesh, complex: &Complex, c: usize) -> [P3; 4] {
    let chart = complex.cell_chart.get(c);
    std::array::from_fn(|k| chart.apply(&mesh.corner_param(CellId::new(c), k)))
}

/// The point with barycentric coordinates `b` over `corners`.
fn at(b: &Bary, corners: &[P3; 4]) -> P3 {
    std::array::from_fn(|i| {
        let mut s = Rational::ZERO;
        for k in 0..4 {
            if !b[k].is_zero() {
                s = &s + &(&b[k] * &corners[k][i]);
            }
        }
        s
    })
}

/// Materialize ψ = σ∘φ on a refinement of `mesh`, over the blocks of
/// `complex` with σ per block `sigmas` (from `layout`), and check it
/// ([`verify`]).
pub(crate) fn materialize(
    mesh: &TetMesh,
    complex: &Complex,
    layout: &Layout,
    sigmas: &[BlockSigma],
) -> Result<Igm, InternalError> {
    let igm = refine(mesh, complex, layout, sigmas).map_err(defect)?;
    verify(&igm, mesh).map_err(defect)?;
    Ok(igm)
}

/// The refinement, checked piece by piece (every input tet's pieces add up
/// to it) but not yet as a whole.
pub(crate) fn refine(
    mesh: &TetMesh,
    complex: &Complex,
    layout: &Layout,
    sigmas: &[BlockSigma],
) -> Result<Igm, IgmDefect> {
    let cutting = cuttings(complex, layout, sigmas)?;
    let cells: Vec<usize> = (0..mesh.tet_count()).collect();
    // In parallel, in order; the first failure by tet is the one reported.
    let pieces = cells
        .par_iter()
        .map(|&c| {
            let corners = block_corners(mesh, complex, c);
            cut(&corners, &cutting[complex.cell_block[c].index()], c)
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let numbered = number(mesh, &pieces);
    let tets = cells
        .par_iter()
        .map(|&c| {
            let corners = block_corners(mesh, complex, c);
            triangulate(
                &pieces[c],
                &numbered.ids[c],
                &corners,
                tet_vertices(mesh, c),
                c,
            )
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let mut igm = Igm {
        positions: numbered.positions,
        holders: numbered.holders,
        tets: Vec::new(),
        params: Vec::new(),
        tet_block: Vec::new(),
        hexes: sigmas
            .iter()
            .map(|s| s.size.iter().map(|&l| l as u64).product::<u64>())
            .sum(),
        split_tets: pieces
            .iter()
            .filter(|p| matches!(p, Pieces::Cut(_)))
            .count(),
        whole_blocks: cutting
            .iter()
            .filter(|c| matches!(c, Cutting::Whole(_)))
            .count(),
    };
    for (c, list) in tets.into_iter().enumerate() {
        for (t, psi) in list {
            igm.tets.push(t);
            igm.params.push(psi);
            igm.tet_block.push(complex.cell_block[c].0);
        }
    }
    Ok(igm)
}

fn tet_vertices(mesh: &TetMesh, c: usize) -> [u32; 4] {
    std::array::from_fn(|k| mesh.cell_vertices(CellId::new(c))[k].0)
}

/// The vertices of a refinement: the mesh's, then the new ones.
struct Numbered {
    positions: Vec<[f64; 3]>,
    holders: Vec<Holder>,
    /// Per mesh tet and piece, the ids of the piece's vertices.
    ids: Vec<Vec<Vec<u32>>>,
}

/// Give every vertex of the pieces an id, new vertices in order of first
/// appearance (the same on every run), each once however many tets and
/// blocks see it.
fn number(mesh: &TetMesh, pieces: &[Pieces]) -> Numbered {
    let mut out = Numbered {
        positions: (0..mesh.vertex_count())
            .map(|v| mesh.position(VertexId::new(v)))
            .collect(),
        holders: (0..mesh.vertex_count() as u32)
            .map(Holder::Vertex)
            .collect(),
        ids: Vec::with_capacity(pieces.len()),
    };
    let mut known: HashMap<Key, u32> = HashMap::new();
    for (c, p) in pieces.iter().enumerate() {
        let Pieces::Cut(parts) = p else {
            out.ids.push(Vec::new());
            continue;
        };
        let corners = tet_vertices(mesh, c);
        let mut here = Vec::with_capacity(parts.len());
        for (_, poly) in parts {
            let mut vs = Vec::with_capacity(poly.vertices.len());
            for b in &poly.vertices {
                vs.push(match locate(b, &corners, c as u32) {
                    Found::Vertex(v) => v,
                    Found::New(key) => *known.entry(key).or_insert_with_key(|key| {
                        out.positions.push(place(mesh, b, &corners));
                        out.holders.push(key.holder.clone());
                        (out.positions.len() - 1) as u32
                    }),
                });
            }
            here.push(vs);
        }
        out.ids.push(here);
    }
    out
}

/// The position in space of the point with barycentric coordinates `b`
/// over mesh vertices `corners`.
fn place(mesh: &TetMesh, b: &Bary, corners: &[u32; 4]) -> [f64; 3] {
    let mut x = [0.0; 3];
    for k in (0..4).filter(|&k| !b[k].is_zero()) {
        let (w, p) = (b[k].to_f64(), mesh.position(VertexId(corners[k])));
        for i in 0..3 {
            x[i] += w * p[i];
        }
    }
    x
}

/// A vertex of a piece: a mesh vertex, or a new one.
enum Found {
    Vertex(u32),
    New(Key),
}

/// What the point with barycentric coordinates `b` over the corners
/// `corners` of mesh tet `cell` is.
fn locate(b: &Bary, corners: &[u32; 4], cell: u32) -> Found {
    let mut support: Vec<(u32, &Rational)> = (0..4)
        .filter(|&k| !b[k].is_zero())
        .map(|k| (corners[k], &b[k]))
        .collect();
    support.sort_by_key(|&(v, _)| v);
    let weights = support[1..].iter().map(|&(_, w)| w.clone()).collect();
    let holder = match support.iter().map(|&(v, _)| v).collect::<Vec<_>>()[..] {
        [v] => return Found::Vertex(v),
        [a, b] => Holder::Edge([a, b]),
        [a, b, c] => Holder::Facet([a, b, c]),
        _ => Holder::Cell(cell),
    };
    Found::New(Key { holder, weights })
}

/// The pieces of the tet with block-chart corners `corners` (mesh tet `c`).
fn cut<'a>(corners: &[P3; 4], cutting: &'a Cutting, c: usize) -> Result<Pieces<'a>, IgmDefect> {
    let cells = match cutting {
        Cutting::Whole(map) => return Ok(Pieces::Whole(map)),
        Cutting::Cells(cells) => cells,
    };
    let (lo, hi) = widened_box(corners.iter());
    let fast: [[Approx; 3]; 4] = corners.each_ref().map(|x| x.each_ref().map(Approx::of));
    let mut straddled = Vec::new();
    for cell in cells {
        if (0..3).any(|i| cell.hi[i] < lo[i] || hi[i] < cell.lo[i]) {
            continue;
        }
        let signs: Vec<[i32; 4]> = cell
            .planes
            .iter()
            .map(|p| std::array::from_fn(|k| p.sign_at(&corners[k], &fast[k])))
            .collect();
        if signs.iter().any(|s| s.iter().all(|&x| x <= 0)) {
            continue;
        }
        if signs.iter().all(|s| s.iter().all(|&x| x >= 0)) {
            return Ok(Pieces::Whole(&cell.map));
        }
        straddled.push((cell, signs));
    }
    let mut parts = Vec::new();
    'cells: for (cell, signs) in straddled {
        let mut poly = Polytope::tet();
        // A plane the whole tet is on the inside of cuts nothing.
        for (plane, _) in cell
            .planes
            .iter()
            .zip(signs)
            .filter(|(_, s)| s.iter().any(|&x| x < 0))
        {
            let h: [Rational; 4] = std::array::from_fn(|k| plane.at(&corners[k]));
            match poly
                .clip(&h)
                .map_err(|m| IgmDefect::Clipping { tet: c, message: m })?
            {
                Clipped::Whole => {}
                Clipped::Empty => continue 'cells,
                Clipped::Part(p) => poly = p,
            }
        }
        parts.push((&cell.map, poly));
    }
    if parts.is_empty() {
        return Err(IgmDefect::Uncovered { tet: c });
    }
    Ok(Pieces::Cut(parts))
}

/// A refined tet: its vertices and ψ at its corners.
type Refined = ([u32; 4], [P3; 4]);

/// The output tets of mesh tet `c` (block-chart corners `corners`, vertex
/// ids `vertices`) with ψ at their corners, oriented positively in φ; its
/// pieces' φ volumes must add up to its own.
fn triangulate(
    pieces: &Pieces,
    ids: &[Vec<u32>],
    corners: &[P3; 4],
    vertices: [u32; 4],
    c: usize,
) -> Result<Vec<Refined>, IgmDefect> {
    let parts = match pieces {
        Pieces::Whole(map) => {
            return Ok(vec![(vertices, corners.each_ref().map(|x| map.apply(x)))])
        }
        Pieces::Cut(parts) => parts,
    };
    let mut out = Vec::new();
    let mut total = Sum::default();
    for ((map, poly), ids) in parts.iter().zip(ids) {
        for t in poly.pulling(ids) {
            let mut phi: [P3; 4] = t.map(|v| at(&poly.vertices[v], corners));
            let mut tet = t.map(|v| ids[v]);
            let mut v6 = volume6(&phi);
            match v6.signum() {
                0 => return Err(IgmDefect::Degenerate { tet: c }),
                -1 => {
                    phi.swap(2, 3);
                    tet.swap(2, 3);
                    v6 = -v6;
                }
                _ => {}
            }
            total.add(&v6);
            out.push((tet, phi.each_ref().map(|x| map.apply(x))));
        }
    }
    if !total.equals(&volume6(corners)) {
        return Err(IgmDefect::PieceVolume { tet: c });
    }
    Ok(out)
}

/// The `.hexex` text of an integer-grid map: positions, then the tets with
/// ψ at their corners (`numbers` says how; exact rationals keep it exact).
pub(crate) fn igm_text(igm: &Igm, numbers: Numbers) -> String {
    render(&igm.positions, &igm.tets, &igm.params, None, None, numbers)
}

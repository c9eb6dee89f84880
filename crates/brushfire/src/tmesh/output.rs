//! A T-mesh in space and in files: its cells' corners placed through the
//! inverse parametrization, `.vtu` (cells as hexes with their block, box and
//! knot intervals), JSON (exact), and a drawing for `render`.

use std::fmt::Write as _;

use serde_json::{json, Value};

use super::TMesh;
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::Dir;
use crate::hexmesh::{BlockCells, Combination, Embedded};
use crate::render::{BlockInfo, Face, Geometry, Segment};
use crate::shapes::hex::CORNER_PARAMS;

/// Place a point of block `b`'s chart in space.
fn placer<'a, M: CellMesh + Embedded>(
    cells: &'a [BlockCells<'a, M>],
) -> impl Fn(usize, &[Rational; 3]) -> Result<[f64; 3], InternalError> + 'a {
    move |b, p| {
        cells[b]
            .place(&Combination(vec![(Rational::from_int(1), p)]))
            .ok_or_else(|| {
                InternalError::new(
                    "T-mesh",
                    format!("block {b}: no cell holds the point {p:?}"),
                )
            })
    }
}

/// Per block, its grid's vertices in space, u fastest.
pub(super) fn place<M: CellMesh + Embedded>(
    mesh: &M,
    complex: &Complex,
    t: &TMesh,
) -> Result<Vec<Vec<[f64; 3]>>, InternalError> {
    let cells = BlockCells::all(mesh, complex);
    let at = placer(&cells);
    (0..t.dims.len())
        .map(|b| {
            let l = t.lines(b);
            let mut out = Vec::with_capacity(l.iter().map(Vec::len).product());
            for z in &l[2] {
                for y in &l[1] {
                    for x in &l[0] {
                        out.push(at(b, &[x.clone(), y.clone(), z.clone()])?);
                    }
                }
            }
            Ok(out)
        })
        .collect()
}

/// A field of a cell written to the `.vtu`.
type CellField = fn(&super::TMeshCell) -> [Rational; 3];

/// The `.vtu` text: per block its grid's vertices; per cell a hexahedron with
/// `block`, `grid`, `box_min`, `box_max` (in the block's chart) and `knots`
/// (its knot intervals along u, v, w).
pub(crate) fn vtu(t: &TMesh) -> String {
    let n_points: usize = t.points.iter().map(Vec::len).sum();
    let n_cells = t.cell_count();
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(
        s,
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"{n_points}\" NumberOfCells=\"{n_cells}\">"
    );
    s.push_str(
        "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
    );
    for p in t.points.iter().flatten() {
        let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
    }
    s.push_str("</DataArray>\n</Points>\n<Cells>\n");
    s.push_str("<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    let mut base = vec![0usize; t.dims.len()];
    for b in 1..t.dims.len() {
        base[b] = base[b - 1] + t.points[b - 1].len();
    }
    for cell in t.cells() {
        let n = t.cuts[cell.block].each_ref().map(|c| c.len() + 2);
        let ids: Vec<String> = CORNER_PARAMS
            .iter()
            .map(|o| {
                let g: [usize; 3] = std::array::from_fn(|i| cell.grid[i] + o[i] as usize);
                (base[cell.block] + (g[2] * n[1] + g[1]) * n[0] + g[0]).to_string()
            })
            .collect();
        let _ = writeln!(s, "{}", ids.join(" "));
    }
    s.push_str("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for k in 1..=n_cells {
        let _ = writeln!(s, "{}", 8 * k);
    }
    s.push_str("</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for _ in 0..n_cells {
        s.push_str("12\n");
    }
    s.push_str("</DataArray>\n</Cells>\n<CellData Scalars=\"block\">\n");
    let _ = writeln!(
        s,
        "<DataArray type=\"Int32\" Name=\"block\" format=\"ascii\">"
    );
    for cell in t.cells() {
        let _ = writeln!(s, "{}", cell.block);
    }
    s.push_str("</DataArray>\n");
    let _ = writeln!(
        s,
        "<DataArray type=\"Int32\" Name=\"grid\" NumberOfComponents=\"3\" format=\"ascii\">"
    );
    for cell in t.cells() {
        let g = cell.grid;
        let _ = writeln!(s, "{} {} {}", g[0], g[1], g[2]);
    }
    s.push_str("</DataArray>\n");
    let fields: [(&str, CellField); 3] = [
        ("box_min", |c| c.lo.clone()),
        ("box_max", |c| c.hi.clone()),
        ("knots", |c| c.knots()),
    ];
    for (name, field) in fields {
        let _ = writeln!(
            s,
            "<DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"3\" format=\"ascii\">"
        );
        for cell in t.cells() {
            let v = field(&cell).map(|x| x.to_f64());
            let _ = writeln!(s, "{} {} {}", v[0], v[1], v[2]);
        }
        s.push_str("</DataArray>\n");
    }
    s.push_str("</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    s
}

/// Exact numbers as strings (`n` or `n/d`).
fn exact(x: &[Rational]) -> Vec<String> {
    x.iter().map(Rational::to_string).collect()
}

/// The JSON document: the statistics, per block its extent and cuts, per
/// cell its block, grid position, box and knot intervals, all exact.
pub(crate) fn json(t: &TMesh) -> Value {
    let blocks: Vec<Value> = (0..t.dims.len())
        .map(|b| {
            let cuts = t.block_cuts(b);
            json!({
                "block": b,
                "dims": exact(&t.dims[b]),
                "cuts": cuts.each_ref().map(|c| exact(c)),
            })
        })
        .collect();
    let cells: Vec<Value> = t
        .cells()
        .map(|c| {
            json!({
                "block": c.block,
                "grid": c.grid,
                "box": [exact(&c.lo), exact(&c.hi)],
                "knots": exact(&c.knots()),
            })
        })
        .collect();
    json!({
        "statistics": t.statistics(),
        "blocks": blocks,
        "cells": cells,
    })
}

/// Subdivisions of a cell's edge of extent `x` for drawing (curved blocks).
fn steps(x: &Rational) -> usize {
    (x.to_f64().ceil() as usize).clamp(1, 8)
}

/// A drawing of `t` over `mesh`: each block's box surface as quads cut at
/// the cells (subdivided to follow curved blocks), coloured by block; the
/// cells' edges on it drawn as arcs (so the rings show), the block edges on
/// singular arcs singular.
pub(crate) fn geometry<M: CellMesh + Embedded>(
    mesh: &M,
    complex: &Complex,
    t: &TMesh,
) -> Result<Geometry, InternalError> {
    let cells = BlockCells::all(mesh, complex);
    let at = placer(&cells);
    let mut g = Geometry {
        points: Vec::new(),
        faces: Vec::new(),
        segments: Vec::new(),
        blocks: Vec::new(),
        centroid: [0.0; 3],
        max_distance: 1.0,
    };
    let singular_edges: std::collections::BTreeSet<(usize, [usize; 2])> = t
        .rings
        .iter()
        .flat_map(|w| w.sides.iter())
        .map(|s| {
            let (a, b) = (s.face.index(), s.from.index());
            (s.block, [a.min(b), a.max(b)])
        })
        .collect();
    let mut total = [0.0; 3];
    for b in 0..t.dims.len() {
        let lines = t.lines(b);
        let mut neighbours = Vec::new();
        let first_point = g.points.len();
        for d in Dir::ALL {
            let n = d.axis().index();
            let (p, q) = ((n + 1) % 3, (n + 2) % 3);
            let side = if d.is_positive() {
                t.dims[b][n].clone()
            } else {
                Rational::ZERO
            };
            let pieces = &t.faces.pieces[b][d.index()];
            let boundary = pieces.iter().all(|x| x.across.is_none());
            neighbours.extend(
                pieces
                    .iter()
                    .filter_map(|x| x.across.as_ref().map(|a| a.0 as u32)),
            );
            // The face's drawing grid: every cell line, subdivided.
            let fine = |axis: usize| -> Vec<(Rational, bool)> {
                let l = &lines[axis];
                let mut out = vec![(l[0].clone(), true)];
                for w in l.windows(2) {
                    let k = steps(&(&w[1] - &w[0]));
                    for j in 1..=k {
                        let x = &w[0]
                            + &(&(&w[1] - &w[0]) * &Rational::from_int(j as i64))
                                .checked_div(&Rational::from_int(k as i64))
                                .unwrap_or(Rational::ZERO);
                        out.push((x, j == k));
                    }
                }
                out
            };
            let (us, vs) = (fine(p), fine(q));
            let base = g.points.len() as u32;
            for (v, _) in &vs {
                for (u, _) in &us {
                    let mut x: [Rational; 3] = std::array::from_fn(|_| Rational::ZERO);
                    x[n] = side.clone();
                    x[p] = u.clone();
                    x[q] = v.clone();
                    g.points.push(at(b, &x)?);
                }
            }
            let id = |i: usize, j: usize| base + (j * us.len() + i) as u32;
            for j in 0..vs.len() - 1 {
                for i in 0..us.len() - 1 {
                    let mut corners = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
                    if !d.is_positive() {
                        corners.reverse();
                    }
                    g.faces.push(Face {
                        corners,
                        len: 4,
                        block: b as u32,
                        wall: (6 * b + d.index()) as u32,
                        boundary,
                        reach: 0.0,
                    });
                }
            }
            // Lines: along p at every cell line of q, and along q at every
            // cell line of p; those on the box's edges are block edges.
            let edge_dir = |axis: usize, at_high: bool| {
                Dir::new(crate::frame::Axis::from_index(axis), at_high).index()
            };
            let mut line = |ends: [u32; 2], on_edge: Option<usize>| {
                let singular = on_edge.is_some_and(|e| {
                    let (a, c) = (d.index(), e);
                    singular_edges.contains(&(b, [a.min(c), a.max(c)]))
                });
                g.segments.push(Segment {
                    ends,
                    block: b as u32,
                    arc: u32::MAX,
                    singular,
                    boundary: boundary && singular,
                    fine: false,
                });
            };
            for (j, (_, cell_line)) in vs.iter().enumerate() {
                if !cell_line {
                    continue;
                }
                let edge = (j == 0 || j == vs.len() - 1).then(|| edge_dir(q, j != 0));
                for i in 0..us.len() - 1 {
                    line([id(i, j), id(i + 1, j)], edge);
                }
            }
            for (i, (_, cell_line)) in us.iter().enumerate() {
                if !cell_line {
                    continue;
                }
                let edge = (i == 0 || i == us.len() - 1).then(|| edge_dir(p, i != 0));
                for j in 0..vs.len() - 1 {
                    line([id(i, j), id(i, j + 1)], edge);
                }
            }
        }
        let pts = &g.points[first_point..];
        let mut centroid = [0.0; 3];
        for p in pts {
            for i in 0..3 {
                centroid[i] += p[i] / pts.len() as f64;
            }
        }
        for i in 0..3 {
            total[i] += centroid[i] / t.dims.len() as f64;
        }
        neighbours.sort_unstable();
        neighbours.dedup();
        neighbours.retain(|&x| x != b as u32);
        g.blocks.push(BlockInfo {
            centroid,
            dims: t.dims[b].each_ref().map(Rational::to_f64),
            cells: super::grid_cells(&t.cuts[b]),
            neighbours,
        });
    }
    g.centroid = total;
    Ok(g)
}

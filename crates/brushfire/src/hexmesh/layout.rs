//! The complex seen as rectangles, which is what quantization (one integer
//! length per straight piece, Eq. 3 per rectangle) and the per-block
//! reparametrization σ need.
//!
//! Every side of a wall lies on a face of its block. An inner wall is a
//! rectangle there; a boundary wall of a reduced complex need not be (an L,
//! or a frame around a block standing on it), and is cut into rectangles
//! ([`super::tiles`]). Those cuts end on arcs, splitting them: the
//! quantization's unknowns are these straight *segments* (whole arcs
//! mostly, pieces of arcs, cuts), and an arc's length is its pieces' sum.
//! Positions are exact, in each block's chart.

use std::collections::HashMap;

use super::tiles::{self, Edge, Side, P2};
use crate::cells::{widen_box, CellMesh};
use crate::complex::Complex;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::Dir;
use crate::ids::{ArcId, WallId};
use crate::param::geom::P3;

/// Who a segment belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Owner {
    /// A piece of an arc.
    Arc(ArcId),
    /// A cut inside a boundary wall.
    Cut(WallId),
}

/// One unknown of the quantization: a straight piece of the complex's edges.
#[derive(Clone, Debug)]
pub(crate) struct Segment {
    /// Its exact parametric length.
    pub length: Rational,
    /// What it is a piece of.
    pub owner: Owner,
}

/// An edge of a tile: a segment with its ends in the block's chart.
#[derive(Clone, Debug)]
pub(crate) struct TileEdge {
    /// The segment.
    pub segment: usize,
    /// Where it starts, going counter-clockwise around the tile.
    pub from: P3,
    /// Where it ends.
    pub to: P3,
    /// For an arc's piece: true when `from → to` runs away from the arc's
    /// first node.
    pub forward: bool,
}

/// A rectangle on a block face: a wall side, or a piece of one.
#[derive(Clone, Debug)]
pub(crate) struct Tile {
    /// The wall.
    pub wall: WallId,
    /// Which side of the wall the block is on.
    pub side: u8,
    /// The block face it lies on.
    pub face: Dir,
    /// Its boundary counter-clockwise in its in-plane axes (ascending),
    /// from its low corner: bottom, right, top, left.
    pub edges: Vec<TileEdge>,
}

impl Tile {
    /// The two in-plane axes, ascending.
    pub fn plane_axes(&self) -> [usize; 2] {
        plane_axes(self.face)
    }
}

/// The two in-plane axes of a face, ascending.
pub(crate) fn plane_axes(face: Dir) -> [usize; 2] {
    let n = face.axis().index();
    let [i, j] = [(n + 1) % 3, (n + 2) % 3];
    [i.min(j), i.max(j)]
}

/// The complex as rectangles.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    /// The quantization's unknowns.
    pub segments: Vec<Segment>,
    /// Per arc, its segments in order from its first node.
    pub arc_segments: Vec<Vec<usize>>,
    /// Per block, the tiles on its faces.
    pub block_tiles: Vec<Vec<Tile>>,
    /// Per wall, the indices of its side-0 tiles in its block's list.
    pub wall_tiles: Vec<Vec<usize>>,
    /// Eq. 3 per side-0 tile (the side-1 tile of an inner wall is the same
    /// rectangle) and in-plane axis: the segments of opposite sides add up
    /// to the same length.
    pub equalities: Vec<[Vec<usize>; 2]>,
}

fn broken(message: String) -> InternalError {
    InternalError::new("hex meshing", message)
}

/// An arc along the boundary of a wall side, as it lies in its block's chart.
#[derive(Clone, Debug)]
struct ArcRun {
    arc: ArcId,
    axis: usize,
    start: P3,
    end: P3,
}

/// A wall side before it is tiled.
#[derive(Clone, Debug)]
struct Patch {
    wall: WallId,
    side: u8,
    face: Dir,
    block: usize,
    lo: P3,
    hi: P3,
    runs: Vec<ArcRun>,
    /// For a wall side that is no rectangle, its cuts (global ids with
    /// their ends).
    cuts: Vec<(usize, [P3; 2])>,
}

/// Every wall side of a complex with the arcs along it, as read from the
/// mesh (once: quantization may lay the complex out several times).
#[derive(Clone, Debug)]
pub(crate) struct Sides {
    patches: Vec<Patch>,
    /// Per arc, its exact parametric length.
    pub arc_length: Vec<Rational>,
}

impl Sides {
    /// Read every wall side of `complex` from `mesh`.
    pub fn new<M: CellMesh>(mesh: &M, complex: &Complex) -> Result<Sides, InternalError> {
        let mut patches = Vec::new();
        for (b, block) in complex.blocks.iter().enumerate() {
            for (d, sides) in block.faces.iter().enumerate() {
                for ws in sides {
                    patches.push(patch(
                        mesh,
                        complex,
                        ws.wall,
                        ws.side,
                        Dir::from_index(d),
                        b,
                    )?);
                }
            }
        }
        let arc_length = arc_lengths(complex, &patches)?;
        Ok(Sides {
            patches,
            arc_length,
        })
    }

    /// The longest arc (then the lowest id) along `axis` of block `b`.
    pub fn longest_arc(&self, b: usize, axis: usize) -> Option<ArcId> {
        self.patches
            .iter()
            .filter(|p| p.block == b)
            .flat_map(|p| &p.runs)
            .filter(|r| r.axis == axis)
            .map(|r| r.arc)
            .max_by(|x, y| {
                self.arc_length[x.index()]
                    .cmp(&self.arc_length[y.index()])
                    .then(y.cmp(x))
            })
    }
}

impl Layout {
    /// Read every wall of `complex` as rectangles in each block it bounds.
    #[cfg(test)]
    pub fn new<M: CellMesh>(mesh: &M, complex: &Complex) -> Result<Layout, InternalError> {
        Layout::of(
            &Sides::new(mesh, complex)?,
            complex,
            &vec![1; complex.arcs.len()],
        )
    }

    /// The rectangles of `complex`'s wall sides, with arc `a` cut into
    /// `pieces[a]` segments of nearly equal length (so that it quantizes to
    /// at least that much).
    pub fn of(sides: &Sides, complex: &Complex, pieces: &[u32]) -> Result<Layout, InternalError> {
        let arc_length = &sides.arc_length;
        let mut patches = sides.patches.clone();
        let mut splits: Vec<Vec<Rational>> = arc_length
            .iter()
            .zip(pieces)
            .map(|(l, &n)| (1..n).map(|k| inner_point(l, k.into(), n.into())).collect())
            .collect();
        // Cut the wall sides that are no rectangles; their cuts split arcs.
        let mut cut_segments = Vec::new();
        for p in &mut patches {
            if is_rectangle(p) {
                continue;
            }
            if complex.walls[p.wall.index()].sides[1].is_some() {
                return Err(broken(format!("inner wall {} is not a rectangle", p.wall)));
            }
            for [from, to] in cut(p, &mut splits)? {
                let length = (&to[plane_axes(p.face)[0]] - &from[plane_axes(p.face)[0]]).abs();
                p.cuts.push((cut_segments.len(), [from, to]));
                cut_segments.push(Segment {
                    length,
                    owner: Owner::Cut(p.wall),
                });
            }
        }
        let (mut segments, arc_segments, arc_cuts) = arc_pieces(arc_length, splits);
        let first_cut = segments.len();
        segments.extend(cut_segments);
        let mut block_tiles: Vec<Vec<Tile>> = vec![Vec::new(); complex.blocks.len()];
        let mut wall_tiles = vec![Vec::new(); complex.walls.len()];
        for p in &patches {
            let pieces = pieces_of(p, &arc_segments, &arc_cuts, arc_length);
            for edges in tile(p, &pieces, first_cut)? {
                if p.side == 0 {
                    wall_tiles[p.wall.index()].push(block_tiles[p.block].len());
                }
                block_tiles[p.block].push(Tile {
                    wall: p.wall,
                    side: p.side,
                    face: p.face,
                    edges,
                });
            }
        }
        let equalities = block_tiles
            .iter()
            .flatten()
            .filter(|t| t.side == 0)
            .flat_map(tile_equalities)
            .collect();
        Ok(Layout {
            segments,
            arc_segments,
            block_tiles,
            wall_tiles,
            equalities,
        })
    }
}

/// The side `side` of wall `w`, on face `face` of block `b`, with the arcs
/// along its boundary found from its facets' positions in the block chart.
fn patch<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    w: WallId,
    side: u8,
    face: Dir,
    b: usize,
) -> Result<Patch, InternalError> {
    let wall = &complex.walls[w.index()];
    if wall.sides[usize::from(side)].is_none_or(|bf| bf.block.index() != b || bf.face != face) {
        return Err(broken(format!(
            "wall {w} side {side} is listed on block b{b} but lies elsewhere"
        )));
    }
    let mut lo: Option<P3> = None;
    let mut hi: Option<P3> = None;
    // Per arc edge on this side's boundary: its ends (vertex, position),
    // once per facet that holds it.
    let mut along: HashMap<crate::ids::EdgeId, Vec<[(crate::ids::VertexId, P3); 2]>> =
        HashMap::new();
    for &f in &wall.facets {
        let halves = mesh.facet_half_facets(f);
        let first_on_side_1 = complex.facet_flip.get(f.index());
        let h = if (side == 1) == first_on_side_1 {
            halves[0]
        } else {
            halves[1]
        }
        .ok_or_else(|| broken(format!("wall {w} has no side {side} at facet {f}")))?;
        let c = mesh.half_facet_cell(h);
        let chart = complex.cell_chart.get(c.index());
        let corners = mesh.local_facet_corners(mesh.half_facet_local(h));
        let at: Vec<(crate::ids::VertexId, P3)> = corners
            .iter()
            .map(|&k| {
                (
                    mesh.cell_vertices(c)[k],
                    chart.apply(&mesh.corner_param(c, k)),
                )
            })
            .collect();
        for (_, p) in &at {
            widen_box(&mut lo, &mut hi, p);
        }
        for k in 0..at.len() {
            let (x, y) = (&at[k], &at[(k + 1) % at.len()]);
            let e = mesh
                .facet_edges(f)
                .iter()
                .copied()
                .find(|&e| {
                    let [a, b] = mesh.edge_vertices(e);
                    (a, b) == (x.0, y.0) || (a, b) == (y.0, x.0)
                })
                .ok_or_else(|| broken(format!("facet {f} has no edge between its corners")))?;
            if complex.edge_arc.get(e.index()).is_some() {
                along.entry(e).or_default().push([x.clone(), y.clone()]);
            }
        }
    }
    let (lo, hi) = (
        lo.expect("a wall has facets"),
        hi.expect("a wall has facets"),
    );
    if lo[face.axis().index()] != hi[face.axis().index()] {
        return Err(broken(format!("wall {w} side {side} is not flat")));
    }
    let mut runs = Vec::new();
    let mut used = 0;
    for &a in &wall.arcs {
        let found = arc_runs(complex, a, &along, w)?;
        used += found.len() * complex.arcs[a.index()].edges.len();
        runs.extend(found);
    }
    if used != along.values().map(Vec::len).sum::<usize>() {
        return Err(broken(format!(
            "wall {w} side {side} has arc edges off its arcs' runs"
        )));
    }
    Ok(Patch {
        wall: w,
        side,
        face,
        block: b,
        lo,
        hi,
        runs,
        cuts: Vec::new(),
    })
}

/// The runs of arc `a` along a wall side whose arc edges lie at `along`:
/// one per place the arc borders it (a wall that wraps around can meet
/// the same arc twice), each followed edge by edge from the arc's first node.
fn arc_runs(
    complex: &Complex,
    a: ArcId,
    along: &HashMap<crate::ids::EdgeId, Vec<[(crate::ids::VertexId, P3); 2]>>,
    w: WallId,
) -> Result<Vec<ArcRun>, InternalError> {
    let arc = &complex.arcs[a.index()];
    let first = complex.nodes[arc.nodes[0].index()].vertex;
    let missing = || broken(format!("arc {a} does not run along wall {w}"));
    let mut runs = Vec::new();
    for seg in along.get(&arc.edges[0]).ok_or_else(missing)? {
        let (start, mut at) = if seg[0].0 == first {
            (seg[0].1.clone(), seg[1].clone())
        } else {
            (seg[1].1.clone(), seg[0].clone())
        };
        for &e in &arc.edges[1..] {
            let next = along
                .get(&e)
                .and_then(|segs| segs.iter().find(|s| s[0] == at || s[1] == at))
                .ok_or_else(missing)?;
            at = if next[0] == at {
                next[1].clone()
            } else {
                next[0].clone()
            };
        }
        let end = at.1;
        let moving: Vec<usize> = (0..3).filter(|&i| start[i] != end[i]).collect();
        let &[axis] = &moving[..] else {
            return Err(broken(format!(
                "arc {a} is not a straight run along wall {w}"
            )));
        };
        runs.push(ArcRun {
            arc: a,
            axis,
            start,
            end,
        });
    }
    Ok(runs)
}

/// The point `k/n` of the way along an arc `length` long, moved down to a
/// whole distance when one lies on the same side of every other `j/n`
/// (so that on an integer grid the pieces stay whole and the mesh at its
/// own unit is the grid itself).
pub(crate) fn inner_point(length: &Rational, k: i64, n: i64) -> Rational {
    let exact = &(length * &Rational::from_int(k)) / &Rational::from_int(n);
    let whole = Rational::from_int(exact.to_f64().floor() as i64);
    let before = &(length * &Rational::from_int(k - 1)) / &Rational::from_int(n);
    if whole > before && whole <= exact && whole.is_integer() {
        whole
    } else {
        exact
    }
}

/// Per arc, its exact parametric length, the same wherever it runs.
fn arc_lengths(complex: &Complex, patches: &[Patch]) -> Result<Vec<Rational>, InternalError> {
    let mut length: Vec<Option<Rational>> = vec![None; complex.arcs.len()];
    for run in patches.iter().flat_map(|p| &p.runs) {
        let l = (&run.end[run.axis] - &run.start[run.axis]).abs();
        match &length[run.arc.index()] {
            None => length[run.arc.index()] = Some(l),
            Some(old) if *old != l => {
                return Err(broken(format!(
                    "arc {} has lengths {old} and {l} in two blocks",
                    run.arc
                )))
            }
            Some(_) => {}
        }
    }
    length
        .into_iter()
        .enumerate()
        .map(|(a, l)| l.ok_or_else(|| broken(format!("arc a{a} bounds no wall"))))
        .collect()
}

/// True when the runs cover the four sides of the patch's box exactly.
fn is_rectangle(p: &Patch) -> bool {
    let axes = plane_axes(p.face);
    let mut sums: [[Rational; 2]; 2] = Default::default();
    for run in &p.runs {
        let Some(k) = axes.iter().position(|&x| x == run.axis) else {
            return false;
        };
        let across = axes[1 - k];
        let s = if run.start[across] == p.lo[across] {
            0
        } else if run.start[across] == p.hi[across] {
            1
        } else {
            return false;
        };
        sums[k][s] = &sums[k][s] + &(&run.end[run.axis] - &run.start[run.axis]).abs();
    }
    axes.iter().enumerate().all(|(k, &axis)| {
        let extent = &p.hi[axis] - &p.lo[axis];
        sums[k].iter().all(|s| *s == extent)
    })
}

/// In-plane coordinates of a point.
fn flat(p: &P3, axes: [usize; 2]) -> P2 {
    [p[axes[0]].clone(), p[axes[1]].clone()]
}

/// Back to the block chart from in-plane coordinates on `p`'s plane.
fn lift(x: &P2, p: &Patch) -> P3 {
    let axes = plane_axes(p.face);
    let mut out = p.lo.clone();
    out[axes[0]] = x[0].clone();
    out[axes[1]] = x[1].clone();
    out
}

/// The cuts that make patch `p` rectangles; where a cut ends inside an
/// arc, the distance from the arc's first node is added to `splits`.
fn cut(p: &Patch, splits: &mut [Vec<Rational>]) -> Result<Vec<[P3; 2]>, InternalError> {
    let axes = plane_axes(p.face);
    let sides: Vec<Side<usize>> = p
        .runs
        .iter()
        .enumerate()
        .map(|(k, r)| Side {
            ends: [flat(&r.start, axes), flat(&r.end, axes)],
            tag: k,
        })
        .collect();
    let mut out = Vec::new();
    for [from, to] in tiles::cuts(&sides).cuts {
        let hit = lift(&to, p);
        let run = p
            .runs
            .iter()
            .find(|r| on_run(r, &hit))
            .ok_or_else(|| broken(format!("a cut in wall {} ends off its arcs", p.wall)))?;
        let d = (&hit[run.axis] - &run.start[run.axis]).abs();
        let length = (&run.end[run.axis] - &run.start[run.axis]).abs();
        if !d.is_zero() && d != length {
            splits[run.arc.index()].push(d);
        }
        out.push([lift(&from, p), hit]);
    }
    Ok(out)
}

/// True when `x` lies on the run (ends included).
fn on_run(r: &ArcRun, x: &P3) -> bool {
    (0..3).all(|i| {
        if i == r.axis {
            let (lo, hi) = if r.start[i] < r.end[i] {
                (&r.start[i], &r.end[i])
            } else {
                (&r.end[i], &r.start[i])
            };
            *lo <= x[i] && x[i] <= *hi
        } else {
            r.start[i] == x[i]
        }
    })
}

/// Per arc: its segments (cut at `splits`), and the distances from its
/// first node at which they start. Returns all arc segments too.
fn arc_pieces(
    arc_length: &[Rational],
    mut splits: Vec<Vec<Rational>>,
) -> (Vec<Segment>, Vec<Vec<usize>>, Vec<Vec<Rational>>) {
    let mut segments = Vec::new();
    let mut arc_segments = Vec::with_capacity(arc_length.len());
    let mut starts = Vec::with_capacity(arc_length.len());
    for (a, length) in arc_length.iter().enumerate() {
        let cuts = &mut splits[a];
        cuts.sort();
        cuts.dedup();
        let mut bounds = vec![Rational::ZERO];
        bounds.extend(cuts.iter().cloned());
        bounds.push(length.clone());
        let mut ids = Vec::new();
        for w in bounds.windows(2) {
            ids.push(segments.len());
            segments.push(Segment {
                length: &w[1] - &w[0],
                owner: Owner::Arc(ArcId::new(a)),
            });
        }
        bounds.pop();
        arc_segments.push(ids);
        starts.push(bounds);
    }
    (segments, arc_segments, starts)
}

/// A run's segments as straight pieces `(segment, start, end)`, each from
/// the arc's first node's side.
type Piece = (usize, P3, P3);

/// The pieces of every run of patch `p`.
fn pieces_of(
    p: &Patch,
    arc_segments: &[Vec<usize>],
    starts: &[Vec<Rational>],
    arc_length: &[Rational],
) -> Vec<Piece> {
    let mut out = Vec::new();
    for r in &p.runs {
        let a = r.arc.index();
        let sign = if r.end[r.axis] > r.start[r.axis] {
            Rational::ONE
        } else {
            -Rational::ONE
        };
        let point = |d: &Rational| {
            let mut x = r.start.clone();
            x[r.axis] = &x[r.axis] + &(&sign * d);
            x
        };
        for (k, &s) in arc_segments[a].iter().enumerate() {
            let next = starts[a].get(k + 1).unwrap_or(&arc_length[a]);
            out.push((s, point(&starts[a][k]), point(next)));
        }
    }
    out
}

/// The tiles of patch `p`: its edges counter-clockwise from the low corner.
fn tile(
    p: &Patch,
    pieces: &[Piece],
    first_cut: usize,
) -> Result<Vec<Vec<TileEdge>>, InternalError> {
    let axes = plane_axes(p.face);
    let sides: Vec<Side<usize>> = pieces
        .iter()
        .enumerate()
        .map(|(k, (_, a, b))| Side {
            ends: [flat(a, axes), flat(b, axes)],
            tag: k,
        })
        .collect();
    let cuts = tiles::Cuts {
        cuts: p
            .cuts
            .iter()
            .map(|(_, [a, b])| [flat(a, axes), flat(b, axes)])
            .collect(),
    };
    let rects = tiles::rectangles(&sides, &cuts).ok_or_else(|| {
        broken(format!(
            "wall {} side {} does not cut into rectangles",
            p.wall, p.side
        ))
    })?;
    Ok(rects
        .into_iter()
        .map(|r| {
            r.edges
                .into_iter()
                .map(|(edge, from, to)| {
                    let (segment, forward) = match edge {
                        Edge::Boundary(k) => (pieces[k].0, flat(&pieces[k].1, axes) == from),
                        Edge::Cut(k) => (first_cut + p.cuts[k].0, true),
                    };
                    TileEdge {
                        segment,
                        from: lift(&from, p),
                        to: lift(&to, p),
                        forward,
                    }
                })
                .collect()
        })
        .collect())
}

/// Eq. 3 on a tile: bottom against top, left against right.
fn tile_equalities(t: &Tile) -> [[Vec<usize>; 2]; 2] {
    let axes = t.plane_axes();
    let mut by_heading: [Vec<usize>; 4] = Default::default();
    for e in &t.edges {
        let h = if e.from[axes[1]] == e.to[axes[1]] {
            if e.to[axes[0]] > e.from[axes[0]] {
                0
            } else {
                2
            }
        } else if e.to[axes[1]] > e.from[axes[1]] {
            1
        } else {
            3
        };
        by_heading[h].push(e.segment);
    }
    let [bottom, right, top, left] = by_heading;
    [[bottom, top], [left, right]]
}

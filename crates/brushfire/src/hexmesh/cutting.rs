//! Per block, the convex cells its tets are cut by so that ψ = σ∘φ is
//! affine on every piece, all exact.
//!
//! σ is affine on each meta-tet, but cutting by every meta-tet would split
//! tets where σ does not bend. Two coarsenings keep the cells a
//! face-to-face complex whose trace on every wall is the same from both of
//! its sides, so that the refinement conforms across walls:
//! - A tile with four corners is a rectangle sent onto a rectangle, centre
//!   to centre: σ is one map on its four meta-tets, which make one pyramid
//!   from the block centre. Its side triangles are the meta-tets' (an edge
//!   without T-nodes is one segment on both tiles along it) and its base
//!   carries no line.
//! - A block on which σ is one affine map is not cut at all (whole), when
//!   every block that shares with it something a cut would show on is
//!   whole too: an inner wall with T-nodes (its fan lines lie on the wall)
//!   or an arc split into several segments (a split point may lie inside a
//!   mesh edge). A union-find closes these relations.
//!
//! Everything else is cut by the meta-tets of its tile's fan.

use super::igm_map::IgmDefect;
use super::layout::{Layout, Owner};
use super::sigma::{BlockSigma, MetaTet};
use crate::complex::Complex;
use crate::exact::{Approx, Rational};
use crate::param::geom::{cross, dot, sub, volume6, P3};
use crate::shapes::tet::TET_FACETS;

/// An affine map `x ↦ M x + t` of a block's chart into its quantized box.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Affine {
    /// The linear part, by rows.
    pub m: [P3; 3],
    /// The translation.
    pub t: P3,
}

impl Affine {
    /// The affine map sending the tet `from` onto `to` corner by corner
    /// (`None` when `from` is flat).
    pub fn between(from: &[P3; 4], to: &[P3; 4]) -> Option<Affine> {
        let e: [P3; 3] = std::array::from_fn(|k| sub(&from[k + 1], &from[0]));
        let f: [P3; 3] = std::array::from_fn(|k| sub(&to[k + 1], &to[0]));
        // With E's columns e_k, E⁻¹ has the rows (e1×e2, e2×e0, e0×e1) / det.
        let c = [
            cross(&e[1], &e[2]),
            cross(&e[2], &e[0]),
            cross(&e[0], &e[1]),
        ];
        let det = dot(&e[0], &c[0]);
        if det.is_zero() {
            return None;
        }
        let m: [P3; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let s: Rational = (0..3).map(|k| &f[k][i] * &c[k][j]).sum();
                &s / &det
            })
        });
        let moved = linear(&m, &from[0]);
        Some(Affine {
            t: sub(&to[0], &moved),
            m,
        })
    }

    /// The image of `x`.
    pub fn apply(&self, x: &P3) -> P3 {
        let y = linear(&self.m, x);
        std::array::from_fn(|i| &y[i] + &self.t[i])
    }

    /// True when it sends every corner of `meta` where σ does.
    fn agrees(&self, meta: &MetaTet) -> bool {
        meta.from
            .iter()
            .zip(&meta.to)
            .all(|(x, y)| self.apply(x) == *y)
    }
}

fn linear(m: &[P3; 3], x: &P3) -> P3 {
    std::array::from_fn(|i| dot(&m[i], x))
}

/// A plane, as the affine function `n·x + d` that is positive on the side
/// of the cell it bounds.
#[derive(Clone, Debug)]
pub(crate) struct Plane {
    n: P3,
    d: Rational,
    /// `n` and `d` through the floating-point filter.
    fast: [Approx; 4],
}

impl Plane {
    /// The plane through `a`, `b`, `c`, positive at `inside` (`None` when
    /// `inside` lies on it).
    fn through(a: &P3, b: &P3, c: &P3, inside: &P3) -> Option<Plane> {
        let mut n = cross(&sub(b, a), &sub(c, a));
        let mut d = -dot(&n, a);
        match (&dot(&n, inside) + &d).signum() {
            0 => return None,
            1 => {}
            _ => {
                n = n.map(|x| -x);
                d = -d;
            }
        }
        let fast = [
            Approx::of(&n[0]),
            Approx::of(&n[1]),
            Approx::of(&n[2]),
            Approx::of(&d),
        ];
        Some(Plane { n, d, fast })
    }

    /// The function's value at `x`.
    pub fn at(&self, x: &P3) -> Rational {
        &dot(&self.n, x) + &self.d
    }

    /// The sign of the function at `x` (given also through the filter as
    /// `fx`), exact.
    pub fn sign_at(&self, x: &P3, fx: &[Approx; 3]) -> i32 {
        let f = &self.fast;
        let v = f[0] * fx[0] + f[1] * fx[1] + f[2] * fx[2] + f[3];
        v.sign().unwrap_or_else(|| self.at(x).signum())
    }
}

/// A convex cell of a block's chart on which σ is one affine map.
#[derive(Clone, Debug)]
pub(crate) struct Cell {
    /// The half-spaces it is the intersection of.
    pub planes: Vec<Plane>,
    /// Its box, widened to hold every rounding (for a first filter).
    pub lo: [f64; 3],
    /// See `lo`.
    pub hi: [f64; 3],
    /// σ on it.
    pub map: Affine,
}

/// How one block's tets are cut.
#[derive(Clone, Debug)]
pub(crate) enum Cutting {
    /// Not at all: σ is this one map on the whole block.
    Whole(Box<Affine>),
    /// By these cells, which tile the block's box.
    Cells(Vec<Cell>),
}

/// A box around `points`, widened past the rounding of their coordinates.
pub(crate) fn widened_box<'a>(points: impl Iterator<Item = &'a P3>) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for i in 0..3 {
            let x = p[i].to_f64();
            lo[i] = lo[i].min(x);
            hi[i] = hi[i].max(x);
        }
    }
    let pad = |x: f64| 1e-9 * (1.0 + x.abs());
    (
        std::array::from_fn(|i| lo[i] - pad(lo[i])),
        std::array::from_fn(|i| hi[i] + pad(hi[i])),
    )
}

/// P2: every meta-tet exactly positive in both boxes.
fn check_meta_tets(sigmas: &[BlockSigma]) -> Result<(), IgmDefect> {
    for (b, sigma) in sigmas.iter().enumerate() {
        for (index, meta) in sigma.meta_tets().iter().enumerate() {
            for (quantized, corners) in [(false, &meta.from), (true, &meta.to)] {
                if volume6(corners).signum() <= 0 {
                    return Err(IgmDefect::MetaTet {
                        block: b,
                        index,
                        quantized,
                    });
                }
            }
        }
    }
    Ok(())
}

/// σ as one map, when it is affine on the whole block.
fn block_map(sigma: &BlockSigma) -> Option<Affine> {
    let metas = sigma.meta_tets();
    let map = Affine::between(&metas.first()?.from, &metas[0].to)?;
    metas.iter().all(|m| map.agrees(m)).then_some(map)
}

/// Union-find root.
fn root(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}

fn union(parent: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (root(parent, a), root(parent, b));
    if ra != rb {
        parent[ra.max(rb)] = ra.min(rb);
    }
}

/// How every block is cut, after checking P2 on every meta-tet.
pub(crate) fn cuttings(
    complex: &Complex,
    layout: &Layout,
    sigmas: &[BlockSigma],
) -> Result<Vec<Cutting>, IgmDefect> {
    check_meta_tets(sigmas)?;
    let maps: Vec<Option<Affine>> = sigmas.iter().map(block_map).collect();
    let mut parent: Vec<usize> = (0..sigmas.len()).collect();
    let mut arc_block: Vec<Option<usize>> = vec![None; complex.arcs.len()];
    for (b, sigma) in sigmas.iter().enumerate() {
        for fan in sigma.faces.iter().flatten() {
            let tile = &layout.block_tiles[b][fan.tile];
            let other = complex.walls[tile.wall.index()].sides[usize::from(1 - tile.side)];
            if let (true, Some(other)) = (fan.ring.len() > 4, other) {
                union(&mut parent, b, other.block.index());
            }
            for e in &tile.edges {
                if let Owner::Arc(a) = layout.segments[e.segment].owner {
                    if layout.arc_segments[a.index()].len() > 1 {
                        let first = *arc_block[a.index()].get_or_insert(b);
                        union(&mut parent, first, b);
                    }
                }
            }
        }
    }
    let mut class_affine = vec![true; sigmas.len()];
    for (b, map) in maps.iter().enumerate() {
        if map.is_none() {
            class_affine[root(&mut parent, b)] = false;
        }
    }
    let mut out = Vec::with_capacity(sigmas.len());
    for (b, (sigma, map)) in sigmas.iter().zip(maps).enumerate() {
        out.push(match map {
            Some(map) if class_affine[root(&mut parent, b)] => Cutting::Whole(Box::new(map)),
            _ => Cutting::Cells(cells(sigma, b)?),
        });
    }
    Ok(out)
}

/// The cells of block `b`: a pyramid per tile with four corners, the
/// meta-tets of every other tile.
fn cells(sigma: &BlockSigma, b: usize) -> Result<Vec<Cell>, IgmDefect> {
    let mut out = Vec::new();
    for fan in sigma.faces.iter().flatten() {
        let metas = sigma.fan_meta_tets(fan);
        let flat = || IgmDefect::FlatCell {
            block: b,
            tile: fan.tile,
        };
        if fan.ring.len() == 4 {
            let map = Affine::between(&metas[0].from, &metas[0].to).ok_or_else(flat)?;
            if !metas.iter().all(|m| map.agrees(m)) {
                return Err(IgmDefect::TileNotAffine {
                    block: b,
                    tile: fan.tile,
                });
            }
            let ring: Vec<&P3> = fan.ring.iter().map(|(p, _)| p).collect();
            out.push(pyramid(&metas[0].from[0], &ring, &fan.centre, map).ok_or_else(flat)?);
        } else {
            for m in &metas {
                let map = Affine::between(&m.from, &m.to).ok_or_else(flat)?;
                out.push(simplex(&m.from, map).ok_or_else(flat)?);
            }
        }
    }
    Ok(out)
}

/// The pyramid from `apex` over the rectangle `ring` (centre `centre`).
fn pyramid(apex: &P3, ring: &[&P3], centre: &P3, map: Affine) -> Option<Cell> {
    let inside: P3 = std::array::from_fn(|i| &(&apex[i] + &centre[i]) / &Rational::from_int(2));
    let mut planes = (0..4)
        .map(|k| Plane::through(apex, ring[k], ring[(k + 1) % 4], &inside))
        .collect::<Option<Vec<_>>>()?;
    planes.push(Plane::through(ring[0], ring[1], ring[2], &inside)?);
    let (lo, hi) = widened_box(ring.iter().copied().chain([apex]));
    Some(Cell {
        planes,
        lo,
        hi,
        map,
    })
}

/// The tet `p`.
fn simplex(p: &[P3; 4], map: Affine) -> Option<Cell> {
    let four = Rational::from_int(4);
    let centroid: P3 =
        std::array::from_fn(|i| &(&(&(&p[0][i] + &p[1][i]) + &p[2][i]) + &p[3][i]) / &four);
    let planes = TET_FACETS
        .iter()
        .map(|f| Plane::through(&p[f[0]], &p[f[1]], &p[f[2]], &centroid))
        .collect::<Option<Vec<_>>>()?;
    let (lo, hi) = widened_box(p.iter());
    Some(Cell {
        planes,
        lo,
        hi,
        map,
    })
}

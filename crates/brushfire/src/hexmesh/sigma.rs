//! The per-block reparametrization σ (paper Sec. 7.1; design in
//! APPLICATIONS §1.2): each block's box `[0, dims]` onto its quantized box
//! `[0, L]`, piecewise affine on meta-tets that cone the box centre over a
//! fan of each surface tile from the tile's centre. Both blocks of a wall
//! fan it the same way, so σ is conforming across walls; with every segment
//! at least 1 long every meta-tet is positive in both boxes, so σ is a
//! bijection.

use std::collections::{HashMap, VecDeque};

use super::layout::{plane_axes, Layout, Tile};
use crate::complex::Complex;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::{Axis, Dir};
use crate::param::geom::{area2, volume6, P3};

/// A point of a quantized box (integer coordinates).
pub(crate) type Q3 = [i64; 3];

/// An edge of a tile in the quantized box.
#[derive(Clone, Debug)]
pub(crate) struct FanEdge {
    /// The segment.
    pub segment: usize,
    /// Quantized ends, counter-clockwise.
    pub from: Q3,
    /// See `from`.
    pub to: Q3,
    /// True when `from → to` runs away from the arc's first node.
    pub forward: bool,
}

/// A tile with its quantized rectangle and its fan.
#[derive(Clone, Debug)]
pub(crate) struct Fan {
    /// The tile's index in its block's list.
    pub tile: usize,
    /// The centre of its continuous rectangle.
    pub centre: P3,
    /// Its quantized rectangle, low and high corners.
    pub qlo: Q3,
    /// See `qlo`.
    pub qhi: Q3,
    /// The points where its edges start, in order around it: continuous
    /// and quantized positions.
    pub ring: Vec<(P3, Q3)>,
    /// Its edges in the same order.
    pub edges: Vec<FanEdge>,
}

/// One block's σ.
#[derive(Clone, Debug)]
pub(crate) struct BlockSigma {
    /// The continuous box's extent.
    pub dims: P3,
    /// Its centre.
    pub centre: P3,
    /// The quantized box's extent.
    pub size: Q3,
    /// The fans of the tiles on its faces, by face (index of the `Dir`).
    pub faces: [Vec<Fan>; 6],
}

/// A point as an affine combination of exact points (weights adding up to
/// 1): σ⁻¹ of a grid point, formed exactly only where needed.
#[derive(Clone, Debug)]
pub(crate) struct Combination<'a>(pub Vec<(Rational, &'a P3)>);

impl Combination<'_> {
    /// The point, exactly.
    pub fn exact(&self) -> P3 {
        std::array::from_fn(|i| {
            self.0
                .iter()
                .filter(|(w, _)| !w.is_zero())
                .map(|(w, p)| w * &p[i])
                .sum()
        })
    }

    /// The point in doubles.
    pub fn approx(&self) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (w, p) in &self.0 {
            let w = w.to_f64();
            for i in 0..3 {
                out[i] += w * p[i].to_f64();
            }
        }
        out
    }
}

/// A meta-tet: its corners in the continuous box and in the quantized box.
#[derive(Clone, Debug)]
pub(crate) struct MetaTet {
    /// Continuous corners: block centre, tile centre, two ring points.
    pub from: [P3; 4],
    /// Their quantized images.
    pub to: [P3; 4],
}

fn broken(message: String) -> InternalError {
    InternalError::new("hex meshing", message)
}

fn to_rational(q: &Q3) -> P3 {
    q.map(Rational::from_int)
}

fn half() -> Rational {
    Rational::new(1, 2).expect("1/2")
}

fn mid(a: &P3, b: &P3) -> P3 {
    std::array::from_fn(|i| &(&a[i] + &b[i]) * &half())
}

impl BlockSigma {
    /// σ of block `b` when segment `s` is `lengths[s]` long: the quantized
    /// position of every point on the block's surface follows from its
    /// corner at the origin by adding lengths along tile edges.
    pub fn new(
        complex: &Complex,
        layout: &Layout,
        b: usize,
        lengths: &[u64],
    ) -> Result<BlockSigma, InternalError> {
        let tiles = &layout.block_tiles[b];
        let q = quantized_points(tiles, lengths, b)?;
        let dims = complex.blocks[b].dims.clone();
        let size = *q
            .get(&dims)
            .ok_or_else(|| broken(format!("block b{b} has no corner at {dims:?}")))?;
        if size.iter().any(|&l| l < 1) {
            return Err(broken(format!("block b{b} quantizes to {size:?}")));
        }
        let mut faces: [Vec<Fan>; 6] = Default::default();
        for (i, t) in tiles.iter().enumerate() {
            faces[t.face.index()].push(fan(t, i, &q, b)?);
        }
        let centre = dims.each_ref().map(|d| d * &half());
        Ok(BlockSigma {
            dims,
            centre,
            size,
            faces,
        })
    }

    /// The fan of tile `tile`.
    pub fn fan(&self, face: Dir, tile: usize) -> &Fan {
        self.faces[face.index()]
            .iter()
            .find(|f| f.tile == tile)
            .expect("every tile has a fan")
    }

    /// The continuous point σ maps to `x`, a point of the quantized box.
    pub fn preimage(&self, x: &P3) -> Result<Combination<'_>, InternalError> {
        let size = to_rational(&self.size);
        let centre: P3 = std::array::from_fn(|i| &size[i] * &half());
        // The largest normalized distance from the centre picks the face
        // the ray from the centre through x leaves by.
        let mut t = Rational::ZERO;
        let mut exit = 0;
        for i in 0..3 {
            let r = &(&x[i] - &centre[i]).abs() / &centre[i];
            if r > t {
                t = r;
                exit = i;
            }
        }
        if t.is_zero() {
            return Ok(Combination(vec![(Rational::ONE, &self.centre)]));
        }
        let face = Dir::new(Axis::from_index(exit), x[exit] > centre[exit]);
        // The exit point, its preimage on the surface, then back along the
        // ray: (1 − t)·centre + t·σ⁻¹(exit).
        let e: P3 = std::array::from_fn(|i| &centre[i] + &(&(&x[i] - &centre[i]) / &t));
        let mut terms = self.surface_preimage(face, &e)?.0;
        for term in &mut terms {
            term.0 = &term.0 * &t;
        }
        terms.push((&Rational::ONE - &t, &self.centre));
        Ok(Combination(terms))
    }

    /// σ⁻¹ of a point on face `face` of the quantized box.
    pub fn surface_preimage(&self, face: Dir, x: &P3) -> Result<Combination<'_>, InternalError> {
        self.faces[face.index()]
            .iter()
            .find_map(|fan| fan.preimage(x))
            .ok_or_else(|| {
                broken(format!(
                    "no tile of face {face:?} holds the quantized point {x:?}"
                ))
            })
    }

    /// The tile of face `face` whose closed quantized rectangle holds `q`.
    pub fn tile_at(&self, face: Dir, q: &Q3) -> Option<&Fan> {
        self.faces[face.index()]
            .iter()
            .find(|f| (0..3).all(|i| f.qlo[i] <= q[i] && q[i] <= f.qhi[i]))
    }

    /// The meta-tets, each oriented positively in the continuous box.
    pub fn meta_tets(&self) -> Vec<MetaTet> {
        self.faces
            .iter()
            .flatten()
            .flat_map(|fan| self.fan_meta_tets(fan))
            .collect()
    }

    /// The meta-tets over one tile's fan, in the order of its ring.
    pub fn fan_meta_tets(&self, fan: &Fan) -> Vec<MetaTet> {
        let c = self.dims.each_ref().map(|d| d * &half());
        let c2: P3 = self.size.map(|l| &Rational::from_int(l) * &half());
        let cq = mid(&to_rational(&fan.qlo), &to_rational(&fan.qhi));
        let m = fan.ring.len();
        (0..m)
            .map(|k| {
                let (a, b) = (&fan.ring[k], &fan.ring[(k + 1) % m]);
                let mut from = [c.clone(), fan.centre.clone(), a.0.clone(), b.0.clone()];
                let mut to = [c2.clone(), cq.clone(), to_rational(&a.1), to_rational(&b.1)];
                if volume6(&from).signum() < 0 {
                    from.swap(2, 3);
                    to.swap(2, 3);
                }
                MetaTet { from, to }
            })
            .collect()
    }
}

impl Fan {
    /// σ⁻¹ of `x` when it lies in this tile's quantized rectangle.
    fn preimage(&self, x: &P3) -> Option<Combination<'_>> {
        let lo = to_rational(&self.qlo);
        let hi = to_rational(&self.qhi);
        if (0..3).any(|i| x[i] < lo[i] || x[i] > hi[i]) {
            return None;
        }
        let n = (0..3).find(|&i| self.qlo[i] == self.qhi[i])?;
        let (i, j) = ((n + 1) % 3, (n + 2) % 3);
        let cq = mid(&lo, &hi);
        let m = self.ring.len();
        for k in 0..m {
            let (a, b) = (&self.ring[k], &self.ring[(k + 1) % m]);
            let (qa, qb) = (to_rational(&a.1), to_rational(&b.1));
            let whole = area2(&cq, &qa, &qb, i, j);
            if whole.is_zero() {
                continue;
            }
            let wa = &area2(&cq, x, &qb, i, j) / &whole;
            let wb = &area2(&cq, &qa, x, i, j) / &whole;
            let wc = &(&Rational::ONE - &wa) - &wb;
            if wa.signum() < 0 || wb.signum() < 0 || wc.signum() < 0 {
                continue;
            }
            return Some(Combination(vec![
                (wc, &self.centre),
                (wa, &a.0),
                (wb, &b.0),
            ]));
        }
        None
    }
}

/// The quantized position of every point where tile edges meet on a
/// block's surface, keyed by its continuous position, by a search over the
/// edges from the origin corner.
fn quantized_points(
    tiles: &[Tile],
    lengths: &[u64],
    b: usize,
) -> Result<HashMap<P3, Q3>, InternalError> {
    let mut next: HashMap<&P3, Vec<(&P3, usize, i64)>> = HashMap::new();
    for e in tiles.iter().flat_map(|t| &t.edges) {
        let l = i64::try_from(lengths[e.segment])
            .map_err(|_| broken(format!("segment {} is too long", e.segment)))?;
        let axis = (0..3)
            .find(|&i| e.from[i] != e.to[i])
            .expect("edges have length");
        let sign = if e.to[axis] > e.from[axis] { 1 } else { -1 };
        next.entry(&e.from)
            .or_default()
            .push((&e.to, axis, sign * l));
        next.entry(&e.to)
            .or_default()
            .push((&e.from, axis, -sign * l));
    }
    let origin: P3 = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    if !next.contains_key(&origin) {
        return Err(broken(format!("block b{b} has no corner at its origin")));
    }
    let mut q: HashMap<P3, Q3> = HashMap::from([(origin.clone(), [0, 0, 0])]);
    let mut queue: VecDeque<P3> = VecDeque::from([origin]);
    while let Some(p) = queue.pop_front() {
        let here = q[&p];
        for &(to, axis, step) in next.get(&p).map(Vec::as_slice).unwrap_or_default() {
            let mut there = here;
            there[axis] = there[axis]
                .checked_add(step)
                .ok_or_else(|| broken(format!("block b{b}'s quantized size overflows")))?;
            match q.get(to) {
                None => {
                    q.insert(to.clone(), there);
                    queue.push_back(to.clone());
                }
                Some(old) if *old != there => {
                    return Err(broken(format!(
                        "block b{b}: the lengths around its faces do not close \
                         (a point at {old:?} and at {there:?})"
                    )))
                }
                Some(_) => {}
            }
        }
    }
    if q.len() != next.len() {
        return Err(broken(format!(
            "block b{b}: some points on its surface are not connected to its corner"
        )));
    }
    Ok(q)
}

/// The fan of tile `t` (index `index` in its block).
fn fan(t: &Tile, index: usize, q: &HashMap<P3, Q3>, b: usize) -> Result<Fan, InternalError> {
    let quantized = |x: &P3| {
        q.get(x).copied().ok_or_else(|| {
            broken(format!(
                "block b{b}: a corner of wall {}'s tile is unreached",
                t.wall
            ))
        })
    };
    let mut lo = t.edges[0].from.clone();
    let mut hi = lo.clone();
    let [i, j] = plane_axes(t.face);
    for e in &t.edges {
        for k in [i, j] {
            if e.from[k] > hi[k] {
                hi[k] = e.from[k].clone();
            }
            if e.from[k] < lo[k] {
                lo[k] = e.from[k].clone();
            }
        }
    }
    let mut ring = Vec::with_capacity(t.edges.len());
    let mut edges = Vec::with_capacity(t.edges.len());
    for e in &t.edges {
        let (from, to) = (quantized(&e.from)?, quantized(&e.to)?);
        ring.push((e.from.clone(), from));
        edges.push(FanEdge {
            segment: e.segment,
            from,
            to,
            forward: e.forward,
        });
    }
    Ok(Fan {
        tile: index,
        centre: mid(&lo, &hi),
        qlo: quantized(&lo)?,
        qhi: quantized(&hi)?,
        ring,
        edges,
    })
}

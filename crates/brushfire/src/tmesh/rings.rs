//! Ring refinement around singular arcs (the design notes' §2.3): for every
//! wall emanating from a singular arc, `L` radii `i·D/(L+1)`, `D` its
//! distance along the wall to the nearest obstruction of the unrefined
//! complex; cuts across each incident block; then the ring fix-up that
//! makes the cuts' traces on every emanating wall agree from both sides.

use std::collections::BTreeSet;

use super::faces::Faces;
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::Error;
use crate::exact::Rational;
use crate::frame::Dir;
use crate::ids::{ArcId, FacetId};

/// A wall emanating from a singular arc as one incident block sees it.
#[derive(Clone, Debug)]
pub(super) struct Side {
    /// The block.
    pub block: usize,
    /// The block face the wall lies on.
    pub face: Dir,
    /// The block face the arc lies on besides `face`: distances along the
    /// wall are measured from it, along its axis.
    pub from: Dir,
}

/// A wall (or boundary facet) emanating from a singular arc.
#[derive(Clone, Debug)]
pub(super) struct RingWall {
    /// The arc.
    pub arc: ArcId,
    /// The blocks on either side (one on the boundary).
    pub sides: Vec<Side>,
    /// `D`: the distance along the wall to the nearest obstruction.
    pub reach: Rational,
}

/// Per block, per axis, the coordinates of the cuts across that axis.
pub(super) type Cuts = Vec<[BTreeSet<Rational>; 3]>;

impl Side {
    /// The distance from the arc, along the wall, of coordinate `x` on
    /// the measuring axis.
    pub fn distance(&self, dims: &[Rational; 3], x: &Rational) -> Rational {
        if self.from.is_positive() {
            &dims[self.from.axis().index()] - x
        } else {
            x.clone()
        }
    }

    /// The coordinate at distance `r` from the arc (the inverse of
    /// [`Side::distance`]).
    pub fn coordinate(&self, dims: &[Rational; 3], r: &Rational) -> Rational {
        self.distance(dims, r)
    }

    /// The measuring axis.
    pub fn axis(&self) -> usize {
        self.from.axis().index()
    }
}

/// True for an arc that gets rings: singular, and not a convex boundary
/// edge (one block in a quarter turn is a regular boundary corner).
fn is_ring_arc(c: &Complex, a: usize) -> bool {
    let arc = &c.arcs[a];
    let turns: u32 = arc.sectors.iter().map(|s| s.quarter_turns).sum();
    arc.singular && !(arc.boundary && turns == 1)
}

/// The walls emanating from every ring arc, with the blocks that see
/// them, their distances `D` still unset (zero).
fn emanating<M: CellMesh>(mesh: &M, c: &Complex) -> Vec<RingWall> {
    let mut out = Vec::new();
    for a in (0..c.arcs.len()).filter(|&a| is_ring_arc(c, a)) {
        let arc = &c.arcs[a];
        let fan = mesh.edge_fan(arc.edges[0]);
        let tagged: Vec<usize> = (0..fan.facets.len())
            .filter(|&i| c.facet_wall.get(fan.facets[i].index()).is_some())
            .collect();
        let n = fan.cells.len();
        let m = tagged.len();
        let open = fan.is_boundary();
        if m < 2 || (open && m != arc.sectors.len() + 1) {
            continue;
        }
        let mut walls: Vec<RingWall> = (0..m)
            .map(|_| RingWall {
                arc: ArcId::new(a),
                sides: Vec::new(),
                reach: Rational::ZERO,
            })
            .collect();
        let sectors = if open { m - 1 } else { m };
        for j in 0..sectors {
            let (first, next) = (tagged[j], tagged[(j + 1) % m]);
            let count = if open {
                next - first
            } else {
                (next + n - first - 1) % n + 1
            };
            let cells: Vec<_> = (0..count).map(|k| fan.cells[(first + k) % n]).collect();
            let face_of = |f: FacetId| {
                mesh.facet_half_facets(f)
                    .into_iter()
                    .flatten()
                    .find_map(|h| {
                        let cell = mesh.half_facet_cell(h);
                        cells.contains(&cell).then(|| {
                            let chart = c.cell_chart.get(cell.index());
                            mesh.half_facet_normal(h).map(|d| chart.apply_dir(d))
                        })?
                    })
            };
            let (Some(da), Some(db)) = (face_of(fan.facets[first]), face_of(fan.facets[next]))
            else {
                continue;
            };
            if da.axis() == db.axis() {
                continue;
            }
            let block = c.cell_block[cells[0].index()].index();
            walls[j].sides.push(Side {
                block,
                face: da,
                from: db,
            });
            walls[(j + 1) % m].sides.push(Side {
                block,
                face: db,
                from: da,
            });
        }
        out.extend(walls.into_iter().filter(|w| !w.sides.is_empty()));
    }
    out
}

/// The emanating walls of every ring arc of `c` with their distances `D`:
/// the nearest of each side's far face and the arc lines parallel to the
/// arc on the wall's face of each side.
pub(super) fn ring_walls<M: CellMesh>(mesh: &M, c: &Complex, faces: &Faces) -> Vec<RingWall> {
    let mut walls = emanating(mesh, c);
    for w in &mut walls {
        let mut reach: Option<Rational> = None;
        for s in &w.sides {
            let dims = &c.blocks[s.block].dims;
            let along = 3 - s.face.axis().index() - s.axis();
            let lines = &faces.lines[s.block][s.face.index()][along];
            let nearest = lines
                .iter()
                .map(|x| s.distance(dims, x))
                .filter(|d| d.signum() > 0)
                .fold(dims[s.axis()].clone(), Rational::min);
            reach = Some(match reach {
                Some(r) => r.min(nearest),
                None => nearest,
            });
        }
        w.reach = reach.unwrap_or(Rational::ZERO);
    }
    walls
}

/// The ring cuts of depth `layers` around every ring wall, with the fix-up
/// (every ring's traces made equal from both sides) run to a fixpoint; more
/// than `max_cuts` cuts in all (cells are at least cuts + 1) is a limit error.
pub(super) fn ring_cuts(
    dims: &[[Rational; 3]],
    walls: &[RingWall],
    layers: u32,
    max_cuts: usize,
) -> Result<Cuts, Error> {
    let mut cuts: Cuts = vec![std::array::from_fn(|_| BTreeSet::new()); dims.len()];
    let parts = Rational::from_int(i64::from(layers) + 1);
    for w in walls {
        for i in 1..=layers {
            let r = &(&w.reach * &Rational::from_int(i64::from(i))) / &parts;
            for s in &w.sides {
                cuts[s.block][s.axis()].insert(s.coordinate(&dims[s.block], &r));
            }
        }
    }
    loop {
        let mut changed = false;
        for w in walls {
            let traces = ring_traces(dims, &cuts, w);
            for s in &w.sides {
                for r in &traces {
                    changed |= cuts[s.block][s.axis()].insert(s.coordinate(&dims[s.block], r));
                }
            }
        }
        if !changed {
            return Ok(cuts);
        }
        let total: usize = cuts.iter().flatten().map(BTreeSet::len).sum();
        if total > max_cuts {
            return Err(super::too_many(total as u64 + 1, max_cuts as u64));
        }
    }
}

/// The distances from the arc of the cut traces strictly inside `(0, D)`
/// that the blocks of `w` leave on it.
fn ring_traces(dims: &[[Rational; 3]], cuts: &Cuts, w: &RingWall) -> BTreeSet<Rational> {
    w.sides
        .iter()
        .flat_map(|s| side_traces(dims, cuts, w, s))
        .collect()
}

/// The traces one side leaves on its ring wall (see [`ring_traces`]).
pub(super) fn side_traces(
    dims: &[[Rational; 3]],
    cuts: &Cuts,
    w: &RingWall,
    s: &Side,
) -> BTreeSet<Rational> {
    let dims = &dims[s.block];
    cuts[s.block][s.axis()]
        .iter()
        .map(|x| s.distance(dims, x))
        .filter(|d| d.signum() > 0 && *d < w.reach)
        .collect()
}

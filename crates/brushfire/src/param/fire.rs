//! The brush fire in a seamless parametrization (paper Alg. 2), refining the
//! tet mesh on the fly so that every wall is made of mesh faces.
//!
//! A front is a queue entry: an edge, the face it burns next, the distance
//! travelled, the direction of travel, and the iso-plane it burns in (axis
//! and value, in one input tet's chart). Entries whose edge lies inside one
//! input tet come first, so that a front crosses an input tet at once; then
//! nearer ones; ties go by insertion order, and entries made together (by one
//! ignited edge, one burnt face, one split) are inserted in the order of
//! their faces' and edges' positions, which renumbering does not change. An
//! entry naming an edge or face that has since been split is replaced by its
//! live pieces when it is taken.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use rustc_hash::FxHashSet;

use super::arena::{broken, edge, face, Arena, Edge, Face, Fan, Level};
use super::input::ParamInput;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::fire::{chain_keys, longest_chains_first, FireRule, Ignition, SerialCount};
use crate::frame::{Axis, Dir, Rotation};
use crate::topology::NO_CELL;

/// An integer that orders like `x` (IEEE 754's total order).
fn ordered(x: f64) -> i64 {
    let b = x.to_bits() as i64;
    b ^ (((b >> 63) as u64) >> 1) as i64
}

/// An iso-plane: coordinate `axis` equals `value`, in the chart of input tet `chart`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Plane {
    /// The constant coordinate.
    pub axis: Axis,
    /// Its value.
    pub value: Rational,
    /// The input tet in whose chart the plane is given.
    pub chart: u32,
}

/// A front's distance, exact, with an enclosure from its rounding: the
/// queue compares each entry's many times, and most comparisons are
/// decided by two integer comparisons.
#[derive(Clone, Debug)]
struct Distance {
    exact: Rational,
    /// Integers that order like doubles ([`ordered`]) with `lo ≤ exact ≤
    /// hi`: 2²³ steps (doubles) either side of the rounding, at least a
    /// relative 2⁻³⁰ beyond its error (below 2⁻⁵⁰: `Rational::to_f64`
    /// rounds the parts' top 64 bits); the whole range when the rounding is
    /// outside the normal doubles' safe range, and one point for zero.
    lo: i64,
    hi: i64,
}

/// A distance's enclosure's half-width, in steps between doubles.
const ENCLOSURE_STEPS: i64 = 1 << 23;

impl Distance {
    fn new(exact: Rational) -> Distance {
        let rounded = exact.to_f64();
        let safe = rounded.is_finite() && (1e-290..=1e290).contains(&rounded.abs());
        let (lo, hi) = if exact.is_zero() {
            (ordered(0.0), ordered(0.0))
        } else if safe {
            let at = ordered(rounded);
            (at - ENCLOSURE_STEPS, at + ENCLOSURE_STEPS)
        } else {
            (i64::MIN, i64::MAX)
        };
        Distance { exact, lo, hi }
    }
}

impl PartialEq for Distance {
    fn eq(&self, other: &Distance) -> bool {
        self.exact == other.exact
    }
}

impl Eq for Distance {}

impl Ord for Distance {
    fn cmp(&self, other: &Distance) -> std::cmp::Ordering {
        use std::cmp::Ordering;
        if self.hi < other.lo {
            return Ordering::Less;
        }
        if self.lo > other.hi {
            return Ordering::Greater;
        }
        // Overlapping enclosures: mostly equal distances (fronts that
        // travelled alike).
        if self.exact == other.exact {
            return Ordering::Equal;
        }
        self.exact.cmp(&other.exact)
    }
}

impl PartialOrd for Distance {
    fn partial_cmp(&self, other: &Distance) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

/// A queued entry's place in the queue's order (its rank, then distance,
/// then the order of insertion), and its slot in [`Fire::waiting`]: the
/// heap moves these few bytes, not the entries.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Key {
    rank: u8,
    distance: Distance,
    seq: u64,
    slot: u32,
}

/// A front waiting in the queue.
#[derive(Clone, Debug)]
pub(super) struct Entry {
    /// 0 when the edge lies inside one input tet, else 1.
    rank: u8,
    distance: Distance,
    /// The positions of the face's corners and then the edge's, each sorted:
    /// entries made together are inserted in this order, which renumbering
    /// the input does not change.
    pub(super) place: [[i64; 3]; 5],
    pub(super) edge: Edge,
    pub(super) face: Face,
    /// The direction of travel, in the plane's chart.
    dir: Dir,
    plane: Plane,
    /// A tet that had the face when the entry was made.
    pub(super) hint: u32,
}

/// The fire's state: the arena and the queue.
pub struct Fire<'a> {
    /// The refining mesh.
    pub arena: Arena,
    input: &'a ParamInput,
    rule: FireRule,
    queue: BinaryHeap<Reverse<Key>>,
    /// The queued entries, by slot (a slot is free again once its entry is
    /// taken).
    waiting: Vec<Option<Entry>>,
    free: Vec<u32>,
    /// Entries made since the last [`Fire::flush`], not yet numbered.
    pub(super) batch: Vec<Entry>,
    seq: u64,
    /// Edge splits made.
    pub splits: usize,
    /// What a sparse serial fire did with its sources ([`Fire::run_serial`]).
    pub serial: Option<SerialCount>,
}

impl<'a> Fire<'a> {
    /// A fire over `input` (nothing burnt yet; feature faces pre-tagged).
    pub fn new(input: &'a ParamInput, rule: FireRule) -> Result<Fire<'a>, InternalError> {
        Ok(Fire {
            arena: Arena::new(input)?,
            input,
            rule,
            queue: BinaryHeap::new(),
            waiting: Vec::new(),
            free: Vec::new(),
            batch: Vec::new(),
            seq: 0,
            splits: 0,
            serial: None,
        })
    }

    /// The rotation from chart `a` to chart `b` of input tets sharing a face
    /// (identity for the same tet).
    fn chart_rotation(&self, a: u32, b: u32) -> Result<Rotation, InternalError> {
        if a == b {
            return Ok(Rotation::IDENTITY);
        }
        Ok(self
            .input
            .mesh
            .input_transition(a, b)
            .ok_or_else(|| broken(format!("input tets {a} and {b} share no face")))?
            .rotation)
    }

    /// A tet that has all of `vertices` (see [`Arena::tet_with`]).
    fn tet_with(&self, vertices: &[u32], hint: u32) -> Result<u32, InternalError> {
        self.arena
            .tet_with(vertices, hint)
            .ok_or_else(|| broken(format!("no tet has the vertices {vertices:?}")))
    }

    /// The half-face of tet `t` holding face `f`, which it must have.
    fn half_of(&self, t: u32, f: &Face) -> Result<u32, InternalError> {
        self.arena
            .half_of(t, f)
            .ok_or_else(|| broken(format!("tet {t} does not have the face {f:?}")))
    }

    fn push(
        &mut self,
        edge: Edge,
        face: Face,
        distance: Rational,
        dir: Dir,
        plane: Plane,
        hint: u32,
    ) -> Result<(), InternalError> {
        let start = self.tet_with(&edge, hint)?;
        let rank = u8::from(!self.arena.fan_in_one_input_tet(edge, start)?);
        self.batch.push(Entry {
            rank,
            distance: Distance::new(distance),
            place: self.place(&edge, &face),
            edge,
            face,
            dir,
            plane,
            hint,
        });
        Ok(())
    }

    /// Number the entries made since the last flush in the order of their
    /// places, and queue them.
    fn flush(&mut self) {
        let mut batch = std::mem::take(&mut self.batch);
        batch.sort_by_key(|e| e.place);
        for e in batch {
            self.seq += 1;
            let slot = match self.free.pop() {
                Some(slot) => slot,
                None => {
                    self.waiting.push(None);
                    (self.waiting.len() - 1) as u32
                }
            };
            self.queue.push(Reverse(Key {
                rank: e.rank,
                distance: e.distance.clone(),
                seq: self.seq,
                slot,
            }));
            self.waiting[slot as usize] = Some(e);
        }
    }

    /// The next entry in the queue's order, taken out of it.
    fn pop(&mut self) -> Result<Option<Entry>, InternalError> {
        let Some(Reverse(key)) = self.queue.pop() else {
            return Ok(None);
        };
        self.free.push(key.slot);
        let entry = self.waiting[key.slot as usize].take();
        entry
            .map(Some)
            .ok_or_else(|| broken(format!("the queue's slot {} is empty", key.slot)))
    }

    /// In tet `t`, the face on edge `(a, b)` that lies in the plane
    /// `axis = value` of `t`'s chart, splitting the opposite edge where the
    /// plane crosses it. `None` when the plane misses the tet's interior and
    /// holds no face of it on the edge.
    pub(crate) fn iso_face(
        &mut self,
        t: u32,
        [a, b]: Edge,
        axis: Axis,
        value: &Rational,
    ) -> Result<Option<(Face, u32)>, InternalError> {
        let k = axis.index();
        let [x, y] = self.arena.others(t, [a, b])?;
        let (px, py) = (
            self.arena.param(t, x)?[k].clone(),
            self.arena.param(t, y)?[k].clone(),
        );
        let sign = |p: &Rational| p.cmp(value) as i32;
        let (sx, sy) = (sign(&px), sign(&py));
        Ok(match (sx, sy) {
            (0, 0) => None,
            (0, _) => Some((face(a, b, x), t)),
            (_, 0) => Some((face(a, b, y), t)),
            _ if sx != sy => {
                let lambda = &(value - &px) / &(&py - &px);
                let (lambda, e) = if x < y {
                    (lambda, [x, y])
                } else {
                    (&Rational::ONE - &lambda, [y, x])
                };
                let level = Level {
                    chart: self.arena.original[t as usize],
                    axis: k,
                    value,
                };
                let m = self.arena.split(e, &lambda, t, Some(level))?;
                self.splits += 1;
                Some((face(a, b, m), t))
            }
            _ => None,
        })
    }

    /// Start fronts at every singular and feature edge: in each tet around
    /// it, along each iso-plane that holds the edge.
    fn ignite(&mut self, ignition: Ignition) -> Result<(), InternalError> {
        // Ignite by place, not by id.
        let mut sources = self.sources_by_place();
        if ignition.is_reversed() {
            sources.reverse();
        }
        if ignition == Ignition::LongestFirst {
            let chains = chain_keys(&sources, |i| self.edge_place(&sources[i]));
            let order = longest_chains_first(&chains);
            sources = order.iter().map(|&i| sources[i]).collect();
        }
        let delays = self.delays(&sources, ignition, |e| self.edge_place(e));
        for (e, delay) in sources.into_iter().zip(delays) {
            self.ignite_edge(e, &delay)?;
            self.flush();
        }
        Ok(())
    }

    /// The singular and feature edges, by place (not by id).
    pub(super) fn sources_by_place(&self) -> Vec<Edge> {
        let mut sources: Vec<Edge> = self
            .arena
            .singular
            .iter()
            .chain(&self.arena.feature_edges)
            .copied()
            .collect();
        sources.sort_unstable();
        sources.dedup();
        sources.sort_by_cached_key(|e| self.edge_place(e));
        sources
    }

    /// An edge's corners by position, sorted, as integers that order like
    /// the coordinates.
    pub(super) fn edge_place(&self, e: &Edge) -> [[i64; 3]; 2] {
        let mut p = e.map(|v| self.arena.positions[v as usize].map(ordered));
        p.sort_unstable();
        p
    }

    /// Make the entries (unqueued, in [`Fire::batch`]) that start fronts at
    /// `e` at distance `delay`: one per iso-face on `e` in the tets around it.
    pub(super) fn ignite_edge(&mut self, e: Edge, delay: &Rational) -> Result<(), InternalError> {
        // A plane may split a tet around the edge, which the other plane
        // must then see in both pieces: go round again until nothing splits.
        let mut lit = FxHashSet::default();
        loop {
            let before = self.splits;
            let start = self.tet_with(&e, 0)?;
            for t in self.arena.fan(e, start)?.tets {
                self.ignite_in(e, t, &mut lit, delay)?;
            }
            if self.splits == before {
                return Ok(());
            }
        }
    }

    /// Per source, its start distance: 0, or with [`Ignition::Delayed`] its
    /// chain's delay in steps of the sources' mean parametric length rounded
    /// to a power of two (chains keyed by their lowest place).
    fn delays(
        &self,
        sources: &[Edge],
        ignition: Ignition,
        place: impl Fn(&Edge) -> [[i64; 3]; 2],
    ) -> Vec<Rational> {
        if !matches!(ignition, Ignition::Delayed(_)) {
            return vec![Rational::ZERO; sources.len()];
        }
        let mut length = 0.0;
        for e in sources {
            let t = self.arena.tet_with(e, 0);
            let p = t.and_then(|t| {
                Some((
                    self.arena.param(t, e[0]).ok()?,
                    self.arena.param(t, e[1]).ok()?,
                ))
            });
            if let Some((p, q)) = p {
                length += (0..3).map(|k| (&p[k] - &q[k]).to_f64().abs()).sum::<f64>();
            }
        }
        let mean = length / sources.len().max(1) as f64;
        let step = if mean > 0.0 && mean.is_finite() {
            Rational::from_f64(2f64.powi(mean.log2().round().clamp(-60.0, 60.0) as i32))
                .unwrap_or(Rational::ONE)
        } else {
            Rational::ONE
        };
        let keys = chain_keys(sources, |i| place(&sources[i]));
        keys.iter()
            .map(|k| {
                let key = crate::seeded::mix_all(0, k.iter().flatten().map(|&x| x as u64));
                &step * &Rational::from_int(ignition.delay(key) as i64)
            })
            .collect()
    }

    fn ignite_in(
        &mut self,
        e: Edge,
        t: u32,
        lit: &mut FxHashSet<Face>,
        delay: &Rational,
    ) -> Result<(), InternalError> {
        let (pa, pb) = (
            self.arena.param(t, e[0])?.clone(),
            self.arena.param(t, e[1])?.clone(),
        );
        for axis in Axis::ALL {
            let k = axis.index();
            if pa[k] != pb[k] {
                continue;
            }
            let Some(t) = self.arena.tet_with(&e, t) else {
                continue;
            };
            let Some((f, t)) = self.iso_face(t, e, axis, &pa[k])? else {
                continue;
            };
            let h = self.half_of(t, &f)?;
            if self.arena.opposite[h as usize] == NO_CELL || !lit.insert(f) {
                continue;
            }
            let w = *f
                .iter()
                .find(|v| !e.contains(v))
                .ok_or_else(|| broken(format!("face {f:?} has no corner off edge {e:?}")))?;
            let pw = self.arena.param(t, w)?.clone();
            // Travel across the edge within the plane: along the remaining axis
            // the edge runs least along (for an aligned edge, the one across it).
            // (The lower axis on a tie.)
            let (lo, hi) = (usize::from(k == 0), 2 - usize::from(k == 2));
            let run = |i: usize| (&pb[i] - &pa[i]).abs();
            let j = if run(hi) < run(lo) { hi } else { lo };
            let dir = Dir::new(Axis::from_index(j), pw[j] > pa[j]);
            let plane = Plane {
                axis,
                value: pa[k].clone(),
                chart: self.arena.original[t as usize],
            };
            self.push(e, f, delay.clone(), dir, plane, t)?;
        }
        Ok(())
    }

    /// Replace an entry whose edge or face was split by its live pieces: an
    /// entry per piece of the edge, and then the piece of the face that
    /// holds the edge. Returns true when the entry is live as it is.
    fn resolve(&mut self, e: &Entry) -> bool {
        let [u, v] = e.edge;
        if let Some(m) = self.arena.split_point(&e.edge) {
            for piece in [edge(u, m), edge(m, v)] {
                let mut child = e.clone();
                child.edge = piece;
                self.requeue(child);
            }
            return false;
        }
        let pieces = self.arena.pieces(e.face);
        if pieces.len() == 1 {
            return true;
        }
        if let Some(f) = pieces
            .into_iter()
            .find(|f| f.contains(&u) && f.contains(&v))
        {
            let mut child = e.clone();
            child.face = f;
            self.requeue(child);
        }
        false
    }

    fn requeue(&mut self, mut e: Entry) {
        e.place = self.place(&e.edge, &e.face);
        self.batch.push(e);
    }

    /// An entry's place: its face's corners and its edge's by position,
    /// each sorted, as integers that order like the coordinates.
    pub(super) fn place(&self, edge: &Edge, face: &Face) -> [[i64; 3]; 5] {
        let key = |v: u32| self.arena.positions[v as usize].map(ordered);
        let mut f = face.map(key);
        f.sort_unstable();
        let mut e = edge.map(key);
        e.sort_unstable();
        [f[0], f[1], f[2], e[0], e[1]]
    }

    /// The number of wall faces around an interior edge.
    fn walls_around(&self, e: Edge, fan: &Fan) -> usize {
        self.arena
            .faces_around(e, fan)
            .into_iter()
            .filter(|&h| self.arena.tagged[h as usize])
            .count()
    }

    /// Burn until the queue is empty; then tag the boundary. Returns false
    /// (leaving the fire unfinished) when the mesh would grow beyond
    /// `max_tets` tets.
    pub fn run(&mut self, ignition: Ignition, max_tets: usize) -> Result<bool, InternalError> {
        self.ignite(ignition)?;
        if !self.burn_queue(max_tets)? {
            return Ok(false);
        }
        self.arena.tag_boundary();
        Ok(true)
    }

    /// Burn until the queue (and the batch) is empty. Returns false when the
    /// mesh would grow beyond `max_tets` tets.
    pub(super) fn burn_queue(&mut self, max_tets: usize) -> Result<bool, InternalError> {
        loop {
            self.flush();
            let Some(entry) = self.pop()? else {
                break;
            };
            if self.arena.tet_count() > max_tets {
                return Ok(false);
            }
            if !self.resolve(&entry) {
                continue;
            }
            let Some(t) = self.arena.tet_with(&entry.face, entry.hint) else {
                continue;
            };
            let h = self.half_of(t, &entry.face)?;
            if self.arena.tagged[h as usize] {
                continue;
            }
            if self.rule == FireRule::Motorcycle && !self.arena.is_special(&entry.edge) {
                let fan = self.arena.fan(entry.edge, t)?;
                if self.walls_around(entry.edge, &fan) > 2 {
                    continue;
                }
            }
            self.arena.tag(h, entry.distance.exact.clone());
            self.spread(&entry, t)?;
        }
        Ok(true)
    }

    /// The faces that continue face `f`'s plane across edge `e` (an
    /// interior edge of `f`), found tet by tet around `e` with the plane
    /// carried from chart to chart; the rotation each was carried by.
    fn across(
        &mut self,
        e: Edge,
        f: Face,
        plane: &Plane,
        near: u32,
    ) -> Result<Vec<(Face, u32, Plane, Rotation)>, InternalError> {
        let mut out = Vec::new();
        let Some(first) = self.arena.tet_with(&[f[0], f[1], f[2]], near) else {
            return Ok(out);
        };
        let fan = self.arena.fan(e, first)?;
        if !fan.closed {
            return Ok(out);
        }
        let mut rotation = Rotation::IDENTITY;
        let mut chart = plane.chart;
        for &u in &fan.tets {
            let o = self.arena.original[u as usize];
            rotation = rotation.then(self.chart_rotation(chart, o)?);
            chart = o;
            let axis = rotation.apply_dir(Dir::new(plane.axis, true)).axis();
            let value = self.arena.param(u, e[0])?[axis.index()].clone();
            let Some((g, holder)) = self.iso_face(u, e, axis, &value)? else {
                continue;
            };
            if g != f {
                out.push((
                    g,
                    holder,
                    Plane {
                        axis,
                        value,
                        chart: o,
                    },
                    rotation,
                ));
            }
        }
        Ok(out)
    }

    /// From a burnt face, push the fronts across its other regular interior edges.
    fn spread(&mut self, from: &Entry, t: u32) -> Result<(), InternalError> {
        let f = from.face;
        // Parameters of the face's corners in the plane's chart (a tet of that
        // input tet has the face, since the face was found in it).
        let chart_tet = if self.arena.original[t as usize] == from.plane.chart {
            t
        } else {
            let o = self.arena.opposite[self.half_of(t, &f)? as usize];
            if o == NO_CELL {
                return Err(broken(format!(
                    "boundary face {f:?} burns in another chart"
                )));
            }
            o / 4
        };
        let n = from.dir;
        // The corners' coordinates along the direction, read before a split
        // across an edge can take a corner out of `chart_tet`.
        let k = n.axis().index();
        let mut along: [Rational; 3] = Default::default();
        for (a, &v) in along.iter_mut().zip(&f) {
            *a = self.arena.param(chart_tet, v)?[k].clone();
        }
        // An edge's rear end: its lower coordinate along the direction
        // (the higher one when the direction is negative).
        let rear = |(i, j): (usize, usize)| {
            let (a, b) = (&along[i], &along[j]);
            if (a <= b) == n.is_positive() {
                a
            } else {
                b
            }
        };
        let sides = [(0, 1), (1, 2), (0, 2)];
        let back = (sides.iter())
            .find(|&&(i, j)| edge(f[i], f[j]) == from.edge)
            .ok_or_else(|| broken(format!("edge {:?} is not on face {f:?}", from.edge)))?;
        // A step's extent is the travel along the direction counted either
        // way (MC3D counts it so too): a front that turns back towards its
        // source around an obstacle pays for the way back instead of running
        // it for free (clamped at 0) or gaining distance (signed), so it no
        // longer outruns the walls ahead of it. HAND: raw / MC⁺ / MC 112 /
        // 55 / 14 against 133 / 59 / 20 clamped and 134 / 59 / 19 signed
        // (MC3D: 111 / 55 / 14).
        let start = rear(*back);
        let mut reach: Vec<(Edge, &Rational)> = Vec::with_capacity(2);
        for &(i, j) in sides.iter().filter(|&s| s != back) {
            let e = edge(f[i], f[j]);
            if !self.arena.is_special(&e) {
                reach.push((e, rear((i, j))));
            }
        }
        for (e, r) in reach {
            // The distance beyond the edge, made when a front is pushed
            // across it (wide sums, often for nothing: the faces beyond are
            // burnt already where fronts meet).
            let mut beyond: Option<Rational> = None;
            for (g, holder, plane, rotation) in self.across(e, f, &from.plane, chart_tet)? {
                let hg = self.half_of(holder, &g)?;
                if !self.arena.tagged[hg as usize] {
                    let d = beyond.get_or_insert_with(|| {
                        let extent = if r < start { start - r } else { r - start };
                        &from.distance.exact + &extent
                    });
                    let d = d.clone();
                    self.push(e, g, d, rotation.apply_dir(n), plane, holder)?;
                }
            }
        }
        Ok(())
    }

    /// Burn a cut: the plane `plane` from the face `seed`, spreading across
    /// edges that touch no wall, and across flat walls where `may_cross`
    /// accepts the face beyond. Returns the faces burnt.
    pub fn cut(
        &mut self,
        seed: Face,
        plane: Plane,
        may_cross: &dyn Fn(&Arena, u32) -> bool,
    ) -> Result<Vec<Face>, InternalError> {
        // Faces are kept by name; a name split by a later split is resolved
        // to its pieces when used.
        let mut burnt: FxHashSet<Face> = FxHashSet::from_iter([seed]);
        let mut order = vec![seed];
        let mut queue = std::collections::VecDeque::from([(seed, plane, 0u32)]);
        while let Some((named, plane, hint)) = queue.pop_front() {
            for f in self.arena.pieces(named) {
                let Some(t) = self.arena.tet_with(&f, hint) else {
                    continue;
                };
                for e in [edge(f[0], f[1]), edge(f[1], f[2]), edge(f[0], f[2])] {
                    if self.arena.is_special(&e) {
                        continue;
                    }
                    let fan = self.arena.fan(e, t)?;
                    if !fan.closed {
                        continue;
                    }
                    let walls = self
                        .arena
                        .faces_around(e, &fan)
                        .into_iter()
                        .filter(|&h| self.arena.tagged[h as usize])
                        .count();
                    for (g, holder, next, _) in self.across(e, f, &plane, t)? {
                        if burnt.contains(&g) {
                            continue;
                        }
                        let h = self.half_of(holder, &g)?;
                        if self.arena.tagged[h as usize]
                            || (walls > 0 && !(walls == 2 && may_cross(&self.arena, holder)))
                        {
                            continue;
                        }
                        burnt.insert(g);
                        order.push(g);
                        queue.push_back((g, next, holder));
                    }
                }
            }
        }
        let live: Vec<Face> = order
            .into_iter()
            .flat_map(|g| self.arena.pieces(g))
            .collect();
        for g in &live {
            let h = self
                .arena
                .half_face(g, 0)
                .ok_or_else(|| broken(format!("the cut face {g:?} does not exist")))?;
            self.arena.tag_cut(h);
        }
        Ok(live)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;
    use std::cmp::Ordering;

    #[test]
    fn distances_order_exactly_through_their_enclosures() {
        let big = |n: BigInt, d: BigInt| Rational::from_big(n, d).expect("nonzero");
        let one = BigInt::from(1);
        let third = big(one.clone(), BigInt::from(3));
        // Values closer than any rounding tells apart, equal values made
        // apart, zero, values below and beyond the normal range.
        let values = [
            Rational::ZERO,
            third.clone(),
            &third + &big(one.clone(), one.clone() << 200u32),
            &third - &big(one.clone(), one.clone() << 200u32),
            &(&third * &Rational::from_int(3)) / &Rational::from_int(3),
            Rational::from_int(1),
            &Rational::from_int(1) + &big(one.clone(), one.clone() << 60u32),
            big(one.clone(), one.clone() << 1100u32),
            big(one.clone() << 1100u32, BigInt::from(3)),
            &big(one.clone() << 1100u32, BigInt::from(3)) + &Rational::ONE,
            Rational::new(5, 1 << 40).expect("nonzero"),
        ];
        for a in &values {
            for b in &values {
                let (da, db) = (Distance::new(a.clone()), Distance::new(b.clone()));
                assert_eq!(da.cmp(&db), a.cmp(b), "{a} against {b}");
                assert_eq!(da == db, a == b);
            }
        }
        assert_eq!(
            Distance::new(values[2].clone()).cmp(&Distance::new(values[1].clone())),
            Ordering::Greater
        );
    }
}

//! Sparse serial construction in a parametrization (paper Sec. 4.2 remark;
//! the design notes' §3.3, sparse Alg. 2): the fire sources are the
//! half-planes of iso-surfaces emanating from each singular edge, taken one
//! at a time, in cyclic order around the edge, and each traced to exhaustion
//! (with Alg. 2's queue, inside one input tet first) unless it is burnt
//! already or not needed to keep every sector at the edge at 180° or less
//! ([`necessary`]).

use rustc_hash::FxHashMap;

use super::arena::{broken, edge, face, Edge, Face};
use super::fire::{Entry, Fire};
use crate::error::InternalError;
use crate::exact::Rational;
use crate::fire::serial::{necessary, source_order, SerialCount};

/// The sources around one edge, in cyclic order.
struct Ring {
    /// Each half-plane's entry; `None` for the boundary at either end of an
    /// open fan (which counts as burnt).
    slots: Vec<Option<Entry>>,
    /// True around a boundary edge.
    open: bool,
}

impl Fire<'_> {
    /// The sparse serial motorcycle fire. The singular and feature edges are
    /// taken by place; around each, its half-planes in [`source_order`] by
    /// place (renumbering the input changes neither). A singular edge's
    /// half-plane is traced unless burnt or not [`necessary`]; a feature
    /// edge's unless burnt (features are never skipped, and not counted).
    /// An edge split before its turn is taken as its two pieces. The
    /// boundary is tagged at the end; the counts are left in
    /// [`Fire::serial`]. Returns false (the fire unfinished) when the mesh
    /// would grow beyond `max_tets` tets.
    pub fn run_serial(&mut self, max_tets: usize) -> Result<bool, InternalError> {
        let mut count = SerialCount::default();
        let mut todo = self.sources_by_place();
        todo.reverse();
        'edges: while let Some(e) = todo.pop() {
            if self.split_before(e, &mut todo) {
                continue;
            }
            let singular = self.arena.singular.contains(&e);
            self.ignite_edge(e, &Rational::ZERO)?;
            let ring = self.ring(e)?;
            let n = ring.slots.len();
            let place = |i: usize| ring.slots[i].as_ref().map(|x| x.place);
            for i in source_order(n, ring.open, place) {
                let Some(entry) = &ring.slots[i] else {
                    continue;
                };
                if self.split_before(e, &mut todo) {
                    continue 'edges;
                }
                let burnt = ring
                    .slots
                    .iter()
                    .map(|s| s.as_ref().map_or(Ok(true), |x| self.is_burnt(x)))
                    .collect::<Result<Vec<bool>, _>>()?;
                let trace = if singular {
                    count.take(burnt[i], || necessary(n, ring.open, i, |j| burnt[j]))
                } else {
                    !burnt[i]
                };
                if trace {
                    let mut entry = entry.clone();
                    entry.face = self.live_face(&entry)?;
                    entry.place = self.place(&entry.edge, &entry.face);
                    self.batch.push(entry);
                    if !self.burn_queue(max_tets)? {
                        return Ok(false);
                    }
                }
            }
        }
        self.arena.tag_boundary();
        self.serial = Some(count);
        Ok(true)
    }

    /// True when `e` has been split: its pieces, by place, are then taken next.
    fn split_before(&self, e: Edge, todo: &mut Vec<Edge>) -> bool {
        let Some(m) = self.arena.split_point(&e) else {
            return false;
        };
        let mut pieces = [edge(e[0], m), edge(m, e[1])];
        pieces.sort_by_cached_key(|p| self.edge_place(p));
        todo.extend(pieces.into_iter().rev());
        true
    }

    /// The entries [`Fire::ignite_edge`] just made for `e`, in cyclic order
    /// around it: the faces between consecutive tets of its fan that are
    /// iso-faces, between the boundary's two faces when the fan is open.
    fn ring(&mut self, e: Edge) -> Result<Ring, InternalError> {
        let mut by_face: FxHashMap<Face, Entry> = std::mem::take(&mut self.batch)
            .into_iter()
            .map(|x| (x.face, x))
            .collect();
        let start = self
            .arena
            .tet_with(&e, 0)
            .ok_or_else(|| broken(format!("no tet has the edge {e:?}")))?;
        let fan = self.arena.fan(e, start)?;
        let others = (fan.tets.iter())
            .map(|&t| self.arena.others(t, e))
            .collect::<Result<Vec<_>, _>>()?;
        let k = others.len();
        let steps = if fan.closed { k } else { k - 1 };
        let mut slots: Vec<Option<Entry>> = Vec::with_capacity(steps + 2);
        for i in 0..steps {
            let (a, b) = (others[i], others[(i + 1) % k]);
            let w = (a.iter().copied().find(|v| b.contains(v)))
                .ok_or_else(|| broken(format!("tets of the fan of {e:?} share no face")))?;
            if let Some(x) = by_face.remove(&face(e[0], e[1], w)) {
                slots.push(Some(x));
            }
        }
        if !by_face.is_empty() {
            return Err(broken(format!(
                "an iso-face at {e:?} lies between no two tets of its fan"
            )));
        }
        if !fan.closed {
            slots.insert(0, None);
            slots.push(None);
        }
        Ok(Ring {
            slots,
            open: !fan.closed,
        })
    }

    /// The live piece of an entry's face that holds its edge.
    fn live_face(&self, entry: &Entry) -> Result<Face, InternalError> {
        let [u, v] = entry.edge;
        (self.arena.pieces(entry.face).into_iter())
            .find(|f| f.contains(&u) && f.contains(&v))
            .ok_or_else(|| broken(format!("no piece of {:?} holds its edge", entry.face)))
    }

    /// True when an entry's face (its live piece at the edge) is tagged.
    fn is_burnt(&self, entry: &Entry) -> Result<bool, InternalError> {
        let f = self.live_face(entry)?;
        let h = (self.arena.half_face(&f, entry.hint))
            .ok_or_else(|| broken(format!("the face {f:?} does not exist")))?;
        Ok(self.arena.tagged[h as usize])
    }
}

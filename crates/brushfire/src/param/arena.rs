//! The refinable tet mesh the fire works on: a flat arena of tets with
//! half-face adjacency, split in place.
//!
//! Splitting an edge at an exact point splits every tet around it in two:
//! the first child keeps the parent's slot, the second is appended, so no
//! slot ever dies. Every tet keeps its input tet's chart (its corners'
//! parameters are in that chart) and remembers that input tet. Splits are
//! recorded per edge, so that anything that named a split edge or face can
//! be resolved to its live pieces later, and per tet (the tet it was split
//! off from): the [`Lineage`] a refined mesh's check replays.

use rustc_hash::{FxHashMap, FxHashSet};

use super::geom::P3;
use super::input::ParamInput;
use super::lineage::Lineage;
use super::mesh::TetMesh;
use crate::cells::CellMesh;
use crate::error::InternalError;
use crate::exact::{between, Rational};
use crate::ids::{EdgeId, VertexId};
use crate::shapes::tet::TET_FACETS;
use crate::topology::NO_CELL;

/// A coordinate known exactly at a split point: in the chart of input tet
/// `chart`, coordinate `axis` is `value` (the iso-plane that crosses the
/// split edge there).
#[derive(Clone, Copy, Debug)]
pub struct Level<'a> {
    /// The input tet whose chart the coordinate is in.
    pub chart: u32,
    /// The coordinate's index.
    pub axis: usize,
    /// Its value.
    pub value: &'a Rational,
}

/// A vertex pair, lower id first.
pub type Edge = [u32; 2];
/// A vertex triple, sorted.
pub type Face = [u32; 3];

/// A broken invariant of the arena or of a fire on it.
pub(crate) fn broken(what: impl Into<String>) -> InternalError {
    InternalError::new("tet refinement", what)
}

/// The edge between two vertices.
pub fn edge(a: u32, b: u32) -> Edge {
    [a.min(b), a.max(b)]
}

/// The face of three vertices.
pub fn face(a: u32, b: u32, c: u32) -> Face {
    let mut f = [a, b, c];
    f.sort_unstable();
    f
}

/// The tets around an edge, in order.
pub struct Fan {
    /// Tets, each sharing a face with the next.
    pub tets: Vec<u32>,
    /// True when the last tet shares a face with the first (an interior edge).
    pub closed: bool,
}

/// The arena.
#[derive(Clone, Debug)]
pub struct Arena {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Corners of each tet.
    pub tets: Vec<[u32; 4]>,
    /// Per tet, its corners' parameters in its input tet's chart.
    pub params: Vec<[P3; 4]>,
    /// Per tet, its input tet.
    pub original: Vec<u32>,
    /// Per half-face (`4 · tet + local`), the opposite half-face or `NO_CELL`.
    pub opposite: Vec<u32>,
    /// Per vertex, some tet that has it.
    pub vertex_tet: Vec<u32>,
    /// Per half-face, true when its face is a wall (both halves agree).
    pub tagged: Vec<bool>,
    /// Per half-face, the fire distance of its face (meaningful when tagged).
    pub distance: Vec<Rational>,
    /// Per half-face, true when its face is (a piece of) a feature face.
    pub feature: Vec<bool>,
    /// Per half-face, true when a torus cut tagged its face.
    pub cut: Vec<bool>,
    /// Singular edges.
    pub singular: FxHashSet<Edge>,
    /// Feature edges.
    pub feature_edges: FxHashSet<Edge>,
    /// The splits made: per tet the tet it was split off from, per split
    /// edge its new vertex. A snapshot borrows it (see [`Arena::reclaim`]).
    pub lineage: Lineage,
}

impl Arena {
    /// The arena of an input, its feature faces tagged (walls before any fire).
    pub fn new(input: &ParamInput) -> Result<Arena, InternalError> {
        let m = &input.mesh;
        let nt = m.tet_count();
        let mut opposite = vec![NO_CELL; 4 * nt];
        for f in 0..m.facet_count() {
            let [a, b] = m.conn.facet_halves[f];
            if b != NO_CELL {
                opposite[a as usize] = b;
                opposite[b as usize] = a;
            }
        }
        let tets: Vec<[u32; 4]> = (0..nt)
            .map(|t| std::array::from_fn(|k| m.tets[4 * t + k].0))
            .collect();
        let mut vertex_tet = vec![NO_CELL; m.positions.len()];
        for (t, tet) in tets.iter().enumerate() {
            for &v in tet {
                vertex_tet[v as usize] = t as u32;
            }
        }
        let singular = (0..m.edge_count())
            .filter(|&e| m.is_singular(EdgeId::new(e)))
            .map(|e| {
                let [a, b] = m.edge_vertices(EdgeId::new(e));
                [a.0, b.0]
            })
            .collect();
        let mut arena = Arena {
            positions: m.positions.clone(),
            params: m.params.clone(),
            original: (0..nt as u32).collect(),
            tagged: vec![false; 4 * nt],
            distance: vec![Rational::ZERO; 4 * nt],
            feature: vec![false; 4 * nt],
            cut: vec![false; 4 * nt],
            opposite,
            vertex_tet,
            tets,
            singular,
            feature_edges: input.feature_edges.clone(),
            lineage: Lineage {
                split_from: (0..nt as u32).collect(),
                split_at: FxHashMap::default(),
            },
        };
        for f in &input.feature_faces {
            let h = arena
                .half_face(f, 0)
                .ok_or_else(|| broken(format!("feature face {f:?} is not a face")))?;
            arena.tag_feature(h);
        }
        Ok(arena)
    }

    /// Number of tets.
    pub fn tet_count(&self) -> usize {
        self.tets.len()
    }

    /// The local index of vertex `v` in tet `t`.
    pub fn corner(&self, t: u32, v: u32) -> Option<usize> {
        self.tets[t as usize].iter().position(|&x| x == v)
    }

    /// The local index of vertex `v` in tet `t`, which must have it.
    fn corner_of(&self, t: u32, v: u32) -> Result<usize, InternalError> {
        self.corner(t, v)
            .ok_or_else(|| broken(format!("vertex {v} is not a corner of tet {t}")))
    }

    /// The parameters of vertex `v` in tet `t`'s chart.
    pub fn param(&self, t: u32, v: u32) -> Result<&P3, InternalError> {
        Ok(&self.params[t as usize][self.corner_of(t, v)?])
    }

    /// The half-face of tet `t` that is opposite its corner `local`.
    fn half(t: u32, local: usize) -> u32 {
        4 * t + local as u32
    }

    /// The half-face of tet `t` holding `f`, if `t` has that face.
    pub fn half_of(&self, t: u32, f: &Face) -> Option<u32> {
        let tet = self.tets[t as usize];
        let missing = (0..4).find(|&k| !f.contains(&tet[k]))?;
        f.iter()
            .all(|v| tet.contains(v))
            .then(|| Arena::half(t, missing))
    }

    /// A tet having all of `vertices`, searching the star of the first one
    /// from `hint` (which may be stale).
    pub fn tet_with(&self, vertices: &[u32], hint: u32) -> Option<u32> {
        let has = |t: u32| vertices.iter().all(|v| self.tets[t as usize].contains(v));
        if (hint as usize) < self.tets.len() && has(hint) {
            return Some(hint);
        }
        let v = vertices[0];
        let start = self.vertex_tet[v as usize];
        let mut seen = FxHashSet::from_iter([start]);
        let mut stack = vec![start];
        while let Some(t) = stack.pop() {
            if has(t) {
                return Some(t);
            }
            for local in 0..4 {
                if self.tets[t as usize][local] == v {
                    continue;
                }
                let o = self.opposite[Arena::half(t, local) as usize];
                if o != NO_CELL && seen.insert(o / 4) {
                    stack.push(o / 4);
                }
            }
        }
        None
    }

    /// From tet `t` around edge `(a, b)`, cross the face that lacks corner
    /// `lacking`: the tet beyond, and the corner its next face on the edge
    /// lacks (t's corner on the crossed face that is not on the edge).
    fn step(
        &self,
        t: u32,
        [a, b]: Edge,
        lacking: u32,
    ) -> Result<Option<(u32, u32)>, InternalError> {
        let local = self.corner_of(t, lacking)?;
        let o = self.opposite[Arena::half(t, local) as usize];
        if o == NO_CELL {
            return Ok(None);
        }
        let next = *self.tets[t as usize]
            .iter()
            .find(|&&x| x != a && x != b && x != lacking)
            .ok_or_else(|| broken(format!("tet {t} has no fourth corner")))?;
        Ok(Some((o / 4, next)))
    }

    /// The other two corners of tet `t`, which has edge `e`.
    pub fn others(&self, t: u32, e: Edge) -> Result<[u32; 2], InternalError> {
        let (mut others, mut count) = ([0; 2], 0);
        for &x in &self.tets[t as usize] {
            if !e.contains(&x) {
                if count == 2 {
                    count = 3;
                    break;
                }
                others[count] = x;
                count += 1;
            }
        }
        if count == 2 {
            Ok(others)
        } else {
            Err(broken(format!("tet {t} does not have edge {e:?}")))
        }
    }

    /// The tets around edge `e`, starting at `start` (which has it).
    pub fn fan(&self, e: Edge, start: u32) -> Result<Fan, InternalError> {
        let others = self.others(start, e)?;
        let mut tets = vec![start];
        let (mut t, mut lacking) = (start, others[0]);
        while let Some((n, next)) = self.step(t, e, lacking)? {
            if n == start {
                return Ok(Fan { tets, closed: true });
            }
            if tets.len() > self.tets.len() {
                return Err(broken(format!("the fan of edge {e:?} does not close")));
            }
            tets.push(n);
            (t, lacking) = (n, next);
        }
        // An open fan: collect the other side from the start, then join.
        let mut back = Vec::new();
        let (mut t, mut lacking) = (start, others[1]);
        while let Some((n, next)) = self.step(t, e, lacking)? {
            if back.len() > self.tets.len() {
                return Err(broken(format!("the fan of edge {e:?} does not end")));
            }
            back.push(n);
            (t, lacking) = (n, next);
        }
        back.reverse();
        back.extend(tets);
        Ok(Fan {
            tets: back,
            closed: false,
        })
    }

    /// True when every tet around edge `e` (from `start`, which has it)
    /// comes from one input tet: [`Arena::fan`]'s walk, stopped at the
    /// first tet from another, with no list made.
    pub fn fan_in_one_input_tet(&self, e: Edge, start: u32) -> Result<bool, InternalError> {
        let others = self.others(start, e)?;
        let o = self.original[start as usize];
        for lacking in others {
            let (mut t, mut lacking, mut steps) = (start, lacking, 0usize);
            while let Some((n, next)) = self.step(t, e, lacking)? {
                if n == start {
                    return Ok(true);
                }
                if self.original[n as usize] != o {
                    return Ok(false);
                }
                steps += 1;
                if steps > self.tets.len() {
                    return Err(broken(format!("the fan of edge {e:?} does not close")));
                }
                (t, lacking) = (n, next);
            }
        }
        Ok(true)
    }

    /// The live faces a face named before some splits has become.
    ///
    /// When several of its edges were split, the first split (the one with
    /// the oldest, i.e. smallest, new vertex) is the one that cut the face
    /// itself; later ones cut its pieces.
    pub fn pieces(&self, f: Face) -> Vec<Face> {
        let [a, b, c] = f;
        let first = [(a, b, c), (b, c, a), (a, c, b)]
            .into_iter()
            .filter_map(|(p, q, r)| Some((self.split_point(&edge(p, q))?, p, q, r)))
            .min();
        match first {
            Some((m, p, q, r)) => {
                let mut out = self.pieces(face(p, m, r));
                out.extend(self.pieces(face(m, q, r)));
                out
            }
            None => vec![f],
        }
    }

    /// The vertex edge `e` was split at, if it was.
    pub fn split_point(&self, e: &Edge) -> Option<u32> {
        self.lineage.split_at.get(e).copied()
    }

    /// True when edge `e` is singular or a feature edge: fire starts there
    /// and always crosses it.
    pub fn is_special(&self, e: &Edge) -> bool {
        self.singular.contains(e) || self.feature_edges.contains(e)
    }

    /// The faces around edge `e` (one per fan step), as half-faces of the fan's tets.
    pub fn faces_around(&self, e: Edge, fan: &Fan) -> Vec<u32> {
        let mut out = Vec::new();
        for &t in &fan.tets {
            for local in 0..4 {
                let v = self.tets[t as usize][local];
                if v == e[0] || v == e[1] {
                    continue;
                }
                let h = Arena::half(t, local);
                let o = self.opposite[h as usize];
                // Count each face once: from its lower half-face, or its only one.
                if o == NO_CELL || h < o {
                    out.push(h);
                }
            }
        }
        out
    }

    /// A half-face holding face `f`, searching from `hint` (see [`Arena::tet_with`]).
    pub fn half_face(&self, f: &Face, hint: u32) -> Option<u32> {
        let t = self.tet_with(f, hint)?;
        self.half_of(t, f)
    }

    /// Tag the face of half-face `h` (and its opposite) with `distance`.
    pub fn tag(&mut self, h: u32, distance: Rational) {
        let o = self.opposite[h as usize];
        self.tagged[h as usize] = true;
        self.distance[h as usize] = distance.clone();
        if o != NO_CELL {
            self.tagged[o as usize] = true;
            self.distance[o as usize] = distance;
        }
    }

    /// Tag the face of half-face `h` (and its opposite) as cut by a torus cut.
    pub fn tag_cut(&mut self, h: u32) {
        self.tag(h, Rational::ZERO);
        self.cut[h as usize] = true;
        let o = self.opposite[h as usize];
        if o != NO_CELL {
            self.cut[o as usize] = true;
        }
    }

    /// Tag the face of half-face `h` (and its opposite) as a feature face.
    pub fn tag_feature(&mut self, h: u32) {
        self.tag(h, Rational::ZERO);
        self.feature[h as usize] = true;
        let o = self.opposite[h as usize];
        if o != NO_CELL {
            self.feature[o as usize] = true;
        }
    }

    /// The faces that are (pieces of) feature faces.
    pub fn feature_faces(&self) -> FxHashSet<Face> {
        (0..self.feature.len())
            .filter(|&h| self.feature[h])
            .map(|h| {
                let t = self.tets[h / 4];
                let k = TET_FACETS[h % 4];
                face(t[k[0]], t[k[1]], t[k[2]])
            })
            .collect()
    }

    /// Give half-face `to` the tag of half-face `from`.
    fn copy_tag(&mut self, from: u32, to: u32) {
        let (from, to) = (from as usize, to as usize);
        self.tagged[to] = self.tagged[from];
        self.distance[to] = self.distance[from].clone();
        self.feature[to] = self.feature[from];
        self.cut[to] = self.cut[from];
    }

    /// Tag every boundary face (distance zero).
    pub fn tag_boundary(&mut self) {
        for h in 0..self.opposite.len() {
            if self.opposite[h] == NO_CELL {
                self.tagged[h] = true;
            }
        }
    }

    /// Split edge `(x, y)` at `x + λ (y − x)` (0 < λ < 1), splitting every tet
    /// around it. Returns the new vertex. `level`, when given, is a
    /// coordinate of the new point known exactly (the iso-plane that
    /// crosses the edge there), which is then not interpolated.
    pub fn split(
        &mut self,
        [x, y]: Edge,
        lambda: &Rational,
        hint: u32,
        level: Option<Level<'_>>,
    ) -> Result<u32, InternalError> {
        let start = self
            .tet_with(&[x, y], hint)
            .ok_or_else(|| broken(format!("the edge to split, {:?}, does not exist", [x, y])))?;
        let fan = self.fan([x, y], start)?;
        let m = self.positions.len() as u32;
        // The new position, interpolated from the lower end by position (not
        // by id), so that renumbering the input does not move it.
        let (px, py) = (self.positions[x as usize], self.positions[y as usize]);
        let ((pa, pb), l) = if lexicographic(&px, &py).is_le() {
            ((px, py), lambda.to_f64())
        } else {
            ((py, px), (&Rational::ONE - lambda).to_f64())
        };
        self.positions
            .push(std::array::from_fn(|i| pa[i] + l * (pb[i] - pa[i])));
        // Second children, appended in fan order: the `i`th tet of the fan's
        // is `first_new + i` (a fan is a few tets: found by a linear search).
        let first_new = self.tets.len() as u32;
        let second = |t: u32| {
            (fan.tets.iter())
                .position(|&u| u == t)
                .map(|i| first_new + i as u32)
        };
        // The new point's parameters, once per input tet's chart: the tets
        // of the fan that lie in one input tet give its ends the same
        // parameters, so they get the same point.
        let mut made: Vec<(u32, P3)> = Vec::with_capacity(2);
        for &t in &fan.tets {
            let (ix, iy) = (self.corner_of(t, x)?, self.corner_of(t, y)?);
            let chart = self.original[t as usize];
            let pm = match made.iter().find(|(c, _)| *c == chart) {
                Some((_, pm)) => pm.clone(),
                None => {
                    let (px, py) = (&self.params[t as usize][ix], &self.params[t as usize][iy]);
                    let pm: P3 = std::array::from_fn(|i| match level {
                        Some(l) if l.chart == chart && l.axis == i => l.value.clone(),
                        _ => between(&px[i], &py[i], lambda),
                    });
                    made.push((chart, pm.clone()));
                    pm
                }
            };
            let mut tet2 = self.tets[t as usize];
            tet2[iy] = m;
            let mut par2 = self.params[t as usize].clone();
            par2[iy] = pm.clone();
            self.tets.push(tet2);
            self.params.push(par2);
            self.original.push(self.original[t as usize]);
            self.lineage.split_from.push(t);
            self.tets[t as usize][ix] = m;
            self.params[t as usize][ix] = pm;
            // Half-faces of the second child, filled below.
            self.opposite.extend([NO_CELL; 4]);
            self.tagged.extend([false; 4]);
            self.distance.extend(std::iter::repeat_n(Rational::ZERO, 4));
            self.feature.extend([false; 4]);
            self.cut.extend([false; 4]);
        }
        for (i, &t) in fan.tets.iter().enumerate() {
            let t2 = first_new + i as u32;
            let (ix, iy) = (self.corner_of(t, m)?, self.corner_of(t2, m)?);
            // The first child is t with x → m (local ix), the second t with y → m (local iy).
            let (h1, h2) = (|k: usize| Arena::half(t, k), |k: usize| Arena::half(t2, k));
            // The face lacking y (local iy) now belongs to the second child.
            let outer = self.opposite[h1(iy) as usize];
            self.opposite[h2(iy) as usize] = outer;
            if outer != NO_CELL {
                self.opposite[outer as usize] = h2(iy);
            }
            self.copy_tag(h1(iy), h2(iy));
            // The new inner face between the children.
            self.opposite[h1(iy) as usize] = h2(ix);
            self.opposite[h2(ix) as usize] = h1(iy);
            for h in [h1(iy), h2(ix)] {
                self.tagged[h as usize] = false;
                self.feature[h as usize] = false;
                self.cut[h as usize] = false;
            }
            // Faces holding the edge split in two: the first child keeps its
            // neighbour's first child (same slots); the second child meets
            // the neighbour's second child.
            for k in 0..4 {
                if k == ix || k == iy {
                    continue;
                }
                self.copy_tag(h1(k), h2(k));
                let o = self.opposite[h1(k) as usize];
                self.opposite[h2(k) as usize] = if o == NO_CELL {
                    NO_CELL
                } else {
                    let n2 = second(o / 4).ok_or_else(|| {
                        broken(format!(
                            "a face on the split edge {:?} leaves its fan",
                            [x, y]
                        ))
                    })?;
                    Arena::half(n2, (o % 4) as usize)
                };
            }
        }
        // Every vertex keeps a tet that has it.
        let any = fan.tets[0];
        self.vertex_tet[x as usize] = first_new;
        self.vertex_tet[y as usize] = any;
        self.vertex_tet.push(any);
        for set in [&mut self.singular, &mut self.feature_edges] {
            if set.remove(&[x, y]) {
                set.insert(edge(x, m));
                set.insert(edge(m, y));
            }
        }
        self.lineage.split_at.insert([x, y], m);
        Ok(m)
    }

    /// Check the arena's adjacency and orientation (for the arena's tests): opposite half-faces are mutual and share their
    /// three vertices; every tet is positive in its chart.
    #[cfg(test)]
    pub fn check(&self) -> Result<(), String> {
        for (h, &o) in self.opposite.iter().enumerate() {
            if o == NO_CELL {
                continue;
            }
            if self.opposite[o as usize] != h as u32 {
                return Err(format!("half-face {h} → {o} is not mutual"));
            }
            let verts = |h: usize| {
                let t = self.tets[h / 4];
                face(
                    t[TET_FACETS[h % 4][0]],
                    t[TET_FACETS[h % 4][1]],
                    t[TET_FACETS[h % 4][2]],
                )
            };
            if verts(h) != verts(o as usize) {
                return Err(format!("half-faces {h} and {o} have different vertices"));
            }
            if self.tagged[h] != self.tagged[o as usize] {
                return Err(format!("half-faces {h} and {o} disagree on the tag"));
            }
        }
        for (t, p) in self.params.iter().enumerate() {
            if super::geom::orientation(p) <= 0 {
                return Err(format!("tet {t} is not positive"));
            }
        }
        Ok(())
    }

    /// The tet among the first `count` that `t` was split off from.
    pub fn ancestor(&self, mut t: u32, count: usize) -> u32 {
        while t as usize >= count {
            t = self.lineage.split_from[t as usize];
        }
        t
    }

    /// Give back the room the fire's growth left unused in the per-tet and
    /// per-half-face arrays (up to half of each): the arena is kept, idle,
    /// through discovery, and a torus cut grows it again if it splits.
    pub fn shrink_to_fit(&mut self) {
        self.positions.shrink_to_fit();
        self.tets.shrink_to_fit();
        self.params.shrink_to_fit();
        self.original.shrink_to_fit();
        self.lineage.split_from.shrink_to_fit();
        self.opposite.shrink_to_fit();
        self.vertex_tet.shrink_to_fit();
        self.tagged.shrink_to_fit();
        self.distance.shrink_to_fit();
        self.feature.shrink_to_fit();
        self.cut.shrink_to_fit();
    }

    /// Take back the parameters and the lineage a snapshot of this arena
    /// took (see [`super::terrain::snapshot`]); a snapshot of an arena that
    /// split nothing copied the input's parameters, and this arena kept its
    /// own.
    pub fn reclaim(&mut self, snapshot: &mut TetMesh) {
        if self.params.is_empty() {
            self.params = std::mem::take(&mut snapshot.params);
            self.lineage = std::mem::take(&mut snapshot.lineage);
        }
    }

    /// Lend this arena's lineage to its snapshot `mesh` (which holds the
    /// arena's parameters too, until [`Arena::reclaim`]).
    pub fn lend_lineage(&mut self, mesh: &mut TetMesh) {
        mesh.lineage = std::mem::take(&mut self.lineage);
    }

    /// The vertex ids as typed ids (for building meshes).
    pub fn flat_tets(&self) -> Vec<VertexId> {
        self.tets.iter().flatten().map(|&v| VertexId(v)).collect()
    }
}

/// Positions compared exactly, coordinate by coordinate.
pub(crate) fn lexicographic(p: &[f64; 3], q: &[f64; 3]) -> std::cmp::Ordering {
    (p[0].total_cmp(&q[0]))
        .then(p[1].total_cmp(&q[1]))
        .then(p[2].total_cmp(&q[2]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{self, tetrahedralize_mesh};
    use crate::param::terrain::snapshot;

    fn cube() -> ParamInput {
        let hexes = generate::cube().hex_mesh(1).expect("a valid model");
        ParamInput::build(tetrahedralize_mesh(&hexes, "cube.hexex".into())).expect("seamless")
    }

    #[test]
    fn a_split_arena_takes_back_the_parameters_its_snapshot_took() {
        let input = cube();
        let mut arena = Arena::new(&input).expect("an arena");
        let half = Rational::new(1, 2).expect("nonzero");
        let [a, b, c, _] = arena.tets[0];
        arena.split(edge(a, b), &half, 0, None).expect("a split");
        let params = arena.params.clone();
        let (mut mesh, _) = snapshot(&mut arena, &input.mesh).expect("a snapshot");
        assert!(
            arena.params.is_empty(),
            "the snapshot took them, not a copy"
        );
        assert_eq!(mesh.params, params);
        arena.reclaim(&mut mesh);
        assert_eq!(arena.params, params);
        assert!(mesh.params.is_empty(), "given back, not copied");
        // The arena splits on (as a torus cut does) and snapshots again.
        arena.split(edge(a, c), &half, 0, None).expect("a split");
        arena.check().expect("a consistent arena");
        let (again, _) = snapshot(&mut arena, &input.mesh).expect("a snapshot");
        assert_eq!(again.tet_count(), arena.tet_count());
        assert!(again.tet_count() > params.len());
    }

    #[test]
    fn a_snapshot_numbers_facets_and_edges_as_pairing_them_afresh_would() {
        // A snapshot takes the arena's pairing of half-faces instead of
        // pairing them again: the connectivity must be the same, ids and all.
        let hexes = generate::l_shape().hex_mesh(2).expect("a valid model");
        let input =
            ParamInput::build(tetrahedralize_mesh(&hexes, "l.hexex".into())).expect("seamless");
        let mut arena = Arena::new(&input).expect("an arena");
        let third = Rational::new(1, 3).expect("nonzero");
        for t in [0, 7, 7, 30] {
            let [a, b, c, _] = arena.tets[t];
            arena
                .split(edge(a, b), &third, t as u32, None)
                .expect("a split");
            arena
                .split(edge(b, c), &third, t as u32, None)
                .expect("a split");
        }
        arena.check().expect("a consistent arena");
        let (mesh, _) = snapshot(&mut arena, &input.mesh).expect("a snapshot");
        let fresh = crate::topology::Connectivity::build(
            &crate::shapes::tet::SHAPE,
            &arena.flat_tets(),
            arena.positions.len(),
            "l.hexex".as_ref(),
            &|v| v.index(),
        )
        .expect("a manifold mesh");
        assert!(mesh.tet_count() > input.mesh.tet_count() + 8);
        assert_eq!(format!("{:?}", mesh.conn), format!("{fresh:?}"));
    }

    #[test]
    fn an_arena_that_split_nothing_keeps_its_parameters() {
        let input = cube();
        let mut arena = Arena::new(&input).expect("an arena");
        let params = arena.params.clone();
        let (mut mesh, _) = snapshot(&mut arena, &input.mesh).expect("a snapshot");
        // The snapshot is the input as it is, with its own copy.
        assert_eq!(arena.params, params);
        arena.reclaim(&mut mesh);
        assert_eq!(arena.params, params);
        assert_eq!(mesh.params, params);
    }
}

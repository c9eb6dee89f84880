//! Reduction by wall retraction (paper Sec. 4.2, 5.4).
//!
//! Two blocks merge into a cuboid exactly when the wall between them is the
//! whole face of both. The reducer plays the greedy retraction on the
//! complex's block faces alone — farthest wall first, ties by lower wall id —
//! and then rediscovers the complex from the surviving walls, so that walls,
//! arcs and nodes that became trivial merge by the same rule discovery uses.
//!
//! After each removal, the removed wall leaves its arcs; an arc left with two
//! flat walls vanishes and its walls merge into one, whose distance is the
//! smaller of theirs.

use std::collections::BinaryHeap;

use crate::cells::CellMesh;
use crate::complex::{discover, BlockFace, Complex, Discovered, WallSide};
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::{Dir, Rotation};
use crate::ids::{ArcId, BlockId, WallId};
use crate::walls::Walls;

/// Which walls the MC⁺ keeps (paper Sec. 4.2: singularities lie only at
/// block edges, never inside a block's face).
///
/// Both rules keep every singular arc on block edges. A wall that touches a
/// singular node only at points, with no singular arc on its boundary, can
/// go without putting the node inside a face: the singular arcs at the node
/// stay edges of every block around them, and a node on block edges all
/// around lies on an edge of each of its blocks. The validator checks this
/// on every MC⁺ either rule builds.
///
/// ```
/// use brushfire::{generate, run, McPlusRule, Options};
///
/// let input = generate::wedges(5, 2).input(2)?;
/// for rule in [McPlusRule::Arc, McPlusRule::ArcOrNode] {
///     let options = Options { mc_plus_rule: rule, ..Options::default() };
///     let complexes = run(&input, &options)?;
///     assert!(brushfire::validate(&complexes.mc_plus()).is_valid());
/// }
/// # Ok::<(), brushfire::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum McPlusRule {
    /// Keep the walls a singular arc bounds (the default; MC3D's reducer
    /// does the same).
    #[default]
    Arc,
    /// Also keep the walls that touch a singular node (the paper's words
    /// taken literally: walls "incident to any singular node or arc").
    ArcOrNode,
}

impl McPlusRule {
    /// Both rules, the default first.
    pub const ALL: [McPlusRule; 2] = [McPlusRule::Arc, McPlusRule::ArcOrNode];

    /// The rule's name, as the command line spells it.
    pub fn name(self) -> &'static str {
        match self {
            McPlusRule::Arc => "arc",
            McPlusRule::ArcOrNode => "arc-or-node",
        }
    }
}

impl std::fmt::Display for McPlusRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for McPlusRule {
    type Err = String;
    fn from_str(s: &str) -> Result<McPlusRule, String> {
        McPlusRule::ALL
            .into_iter()
            .find(|r| r.name() == s)
            .ok_or_else(|| format!("expected arc or arc-or-node, found `{s}`"))
    }
}

/// Which walls reduction may remove.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReductionRule {
    /// Keep the walls the MC⁺'s rule keeps.
    McPlus(McPlusRule),
    /// Remove every removable wall (the MC, and BC⁻ from the base complex).
    Full,
}

/// How to order walls at the same distance. The paper orders by distance
/// only; walls ignited at singularities all have distance zero, so the order
/// among equals decides much of the result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TieBreak {
    /// Farthest reach first, then lower wall id.
    ReachLowId,
    /// Farthest reach first, then higher wall id.
    ReachHighId,
    /// Lower wall id.
    LowId,
    /// Smaller area first, then lower wall id.
    SmallArea,
    /// A pseudo-random order drawn from the seed and the lowest wall id
    /// (ids are canonical: discovery numbers walls by position); farthest
    /// reach first for even seeds.
    Random(u64),
}

impl TieBreak {
    /// All orders, in the order they are tried. (Measured on the dev hex
    /// meshes, these four find all but a handful of the blocks that larger
    /// sets of orders save.)
    pub const ALL: [TieBreak; 4] = [
        TieBreak::ReachLowId,
        TieBreak::ReachHighId,
        TieBreak::LowId,
        TieBreak::SmallArea,
    ];
}

/// Marks the gap outside the mesh in a boundary arc's cyclic list.
const OUTSIDE: u32 = u32::MAX;

/// The retraction game on block faces, walls and arcs.
///
/// Walls are pieces that merge (union-find) when the arc between them
/// becomes trivial: two walls left, flat on both sides, not singular.
struct Retraction {
    faces: Vec<[Vec<WallSide>; 6]>,
    sides: Vec<[Option<BlockFace>; 2]>,
    rotation: Vec<Rotation>,
    alive: Vec<bool>,
    /// Union-find over wall pieces; the root holds the merged wall's data.
    parent: Vec<u32>,
    protected: Vec<bool>,
    /// Per wall root: true when it holds feature facets (never removed).
    fixed: Vec<bool>,
    /// Never remove a wall whose removal would leave a block meeting itself.
    keep_apart: bool,
    /// Per wall root: the rank of its distance among all facet distances
    /// (ranks order like the distances and make keys cheap to compare).
    distance: Vec<u32>,
    /// Per wall root: the rank of its reach.
    reach: Vec<u32>,
    area: Vec<Rational>,
    /// Per block face: the key of the entry waiting in the heap for it.
    pending: Vec<[Option<Key>; 6]>,
    tie: TieBreak,
    wall_arcs: Vec<Vec<ArcId>>,
    /// Per arc, its walls in cyclic order, each with the quarter turns of
    /// the sector after it (`OUTSIDE` for the gap of a boundary arc).
    arcs: Vec<Vec<(WallId, u32)>>,
    /// Per arc: true when it never becomes trivial (singular or feature).
    arc_kept: Vec<bool>,
    blocks: usize,
    rule: ReductionRule,
}

/// A removable wall: its pieces, and its two block faces.
struct Group {
    walls: Vec<WallId>,
    near: BlockFace,
    far: BlockFace,
}

/// Heap order: distance rank, then the tie order's criterion, then wall id.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Key {
    distance: u32,
    second: Second,
    id: i64,
}

/// The tie order's criterion.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Second {
    Rank(i64),
    Area(Rational),
}

/// Ranks of `values`: equal values get equal ranks, larger values larger ones.
fn ranks<'a>(values: impl Iterator<Item = &'a Rational> + Clone) -> Vec<u32> {
    let mut sorted: Vec<&Rational> = values.clone().collect();
    sorted.sort_unstable();
    sorted.dedup();
    values
        .map(|v| sorted.binary_search(&v).expect("present") as u32)
        .collect()
}

impl Retraction {
    fn new(complex: &Complex, rule: ReductionRule, tie: TieBreak) -> Retraction {
        let arcs = complex
            .arcs
            .iter()
            .map(|a| {
                a.walls
                    .iter()
                    .enumerate()
                    .map(|(i, &w)| (w, a.sectors.get(i).map_or(OUTSIDE, |s| s.quarter_turns)))
                    .collect()
            })
            .collect();
        Retraction {
            faces: complex.blocks.iter().map(|b| b.faces.clone()).collect(),
            sides: complex.walls.iter().map(|w| w.sides).collect(),
            rotation: complex.walls.iter().map(|w| w.side_rotation).collect(),
            alive: vec![true; complex.walls.len()],
            parent: (0..complex.walls.len() as u32).collect(),
            protected: complex
                .walls
                .iter()
                .map(|w| match rule {
                    ReductionRule::McPlus(McPlusRule::ArcOrNode) => w.touches_singularity,
                    _ => w.touches_singular_arc,
                })
                .collect(),
            fixed: complex.walls.iter().map(|w| w.feature).collect(),
            keep_apart: false,
            distance: ranks(complex.walls.iter().map(|w| &w.distance)),
            reach: ranks(complex.walls.iter().map(|w| &w.reach)),
            area: complex.walls.iter().map(|w| w.area.clone()).collect(),
            pending: vec![[None, None, None, None, None, None]; complex.blocks.len()],
            tie,
            wall_arcs: complex.walls.iter().map(|w| w.arcs.clone()).collect(),
            arcs,
            arc_kept: complex
                .arcs
                .iter()
                .map(|a| a.singular || a.feature)
                .collect(),
            blocks: complex.blocks.len(),
            rule,
        }
    }

    fn root(&mut self, w: WallId) -> WallId {
        let mut r = w.index() as u32;
        while self.parent[r as usize] != r {
            r = self.parent[r as usize];
        }
        let mut x = w.index() as u32;
        while self.parent[x as usize] != r {
            let next = self.parent[x as usize];
            self.parent[x as usize] = r;
            x = next;
        }
        WallId::new(r as usize)
    }

    fn find(&self, w: WallId) -> WallId {
        let mut r = w.index() as u32;
        while self.parent[r as usize] != r {
            r = self.parent[r as usize];
        }
        WallId::new(r as usize)
    }

    /// The removable wall on face `d` of block `b`, if there is one: the
    /// face must be one wall, which must be the whole opposite face too.
    fn group(&self, b: BlockId, d: Dir) -> Option<Group> {
        let list = &self.faces[b.index()][d.index()];
        let first = list.first()?;
        let root = self.find(first.wall);
        let far = self.sides[first.wall.index()][1 - first.side as usize]?;
        if far.block == b {
            return None;
        }
        if self.fixed[root.index()]
            || (self.rule != ReductionRule::Full && self.protected[root.index()])
        {
            return None;
        }
        let far_list = &self.faces[far.block.index()][far.face.index()];
        if far_list.len() != list.len() {
            return None;
        }
        let one_wall = |l: &[WallSide]| l.iter().all(|ws| self.find(ws.wall) == root);
        if !one_wall(list) || !one_wall(far_list) {
            return None;
        }
        if self.keep_apart && self.meet_elsewhere(b, far.block, root) {
            return None;
        }
        let walls = list.iter().map(|ws| ws.wall).collect();
        Some(Group {
            walls,
            near: BlockFace { block: b, face: d },
            far,
        })
    }

    /// True when blocks `a` and `b` also meet across a wall other than `root`
    /// (merging them would make the union meet itself there).
    fn meet_elsewhere(&self, a: BlockId, b: BlockId, root: WallId) -> bool {
        self.faces[a.index()].iter().flatten().any(|ws| {
            self.find(ws.wall) != root
                && self.sides[ws.wall.index()][1 - ws.side as usize].is_some_and(|s| s.block == b)
        })
    }

    fn key(&self, g: &Group) -> Key {
        let r = self.find(g.walls[0]).index();
        let id = g.walls.iter().min().expect("non-empty").index() as i64;
        let (reach, low) = (self.reach[r] as i64, -id);
        let (second, id) = match self.tie {
            TieBreak::ReachLowId => (Second::Rank(reach), low),
            TieBreak::ReachHighId => (Second::Rank(reach), id),
            TieBreak::LowId => (Second::Rank(0), low),
            TieBreak::SmallArea => (Second::Area(-&self.area[r]), low),
            TieBreak::Random(seed) => {
                let first = if seed % 2 == 0 { reach } else { 0 };
                let shuffled = (crate::seeded::mix(seed, id as u64) >> 1) as i64;
                (Second::Rank(first), shuffled)
            }
        };
        Key {
            distance: self.distance[r],
            second,
            id,
        }
    }

    /// Queue the removable wall on face `d` of `b`, if any, unless the same
    /// entry is already waiting. A wall is queued under the lower of its two
    /// block faces.
    fn offer(&mut self, heap: &mut BinaryHeap<(Key, BlockId, Dir)>, b: BlockId, d: Dir) {
        let Some(g) = self.group(b, d) else {
            self.pending[b.index()][d.index()] = None;
            return;
        };
        let (b, d) = if (g.far.block, g.far.face) < (b, d) {
            (g.far.block, g.far.face)
        } else {
            (b, d)
        };
        let key = self.key(&g);
        let slot = &mut self.pending[b.index()][d.index()];
        if slot.as_ref() != Some(&key) {
            *slot = Some(key.clone());
            heap.push((key, b, d));
        }
    }

    /// Remove a wall, merging the higher-numbered block into the lower.
    /// Returns the blocks whose faces changed.
    fn remove(&mut self, g: &Group) -> Vec<BlockId> {
        let (keep, gone) = if g.near.block < g.far.block {
            (g.near, g.far)
        } else {
            (g.far, g.near)
        };
        let w = g.walls[0];
        // Q maps the chart of `gone` to the chart of `keep`.
        let q = match self.sides[w.index()][0] {
            Some(s0) if s0.block == keep.block => self.rotation[w.index()],
            _ => self.rotation[w.index()].inverse(),
        };
        for &w in &g.walls {
            self.alive[w.index()] = false;
        }
        let moved = std::mem::take(&mut self.faces[gone.block.index()]);
        self.faces[keep.block.index()][keep.face.index()].clear();
        for d in Dir::ALL {
            if d == gone.face {
                continue;
            }
            let d_keep = q.apply_dir(d);
            for ws in &moved[d.index()] {
                let (x, s) = (ws.wall.index(), ws.side as usize);
                self.sides[x][s] = Some(BlockFace {
                    block: keep.block,
                    face: d_keep,
                });
                self.rotation[x] = if s == 0 {
                    self.rotation[x].then(q)
                } else {
                    q.inverse().then(self.rotation[x])
                };
                self.faces[keep.block.index()][d_keep.index()].push(*ws);
            }
        }
        self.blocks -= 1;
        let mut touched = vec![keep.block];
        let root = self.root(w);
        for a in std::mem::take(&mut self.wall_arcs[root.index()]) {
            if let Some(merged) = self.retract_from_arc(a, root) {
                for side in self.sides[merged.index()].into_iter().flatten() {
                    touched.push(side.block);
                }
            }
        }
        touched
    }

    /// Take wall `root` out of arc `a`, joining the sectors on both sides of
    /// it. When the arc becomes trivial, merge its two walls; return the
    /// merged wall.
    fn retract_from_arc(&mut self, a: ArcId, root: WallId) -> Option<WallId> {
        let mut list = std::mem::take(&mut self.arcs[a.index()]);
        while let Some(i) = list.iter().position(|&(w, _)| self.find(w) == root) {
            let prev = (i + list.len() - 1) % list.len();
            let q = list[i].1;
            list[prev].1 = if q == OUTSIDE || list[prev].1 == OUTSIDE {
                OUTSIDE
            } else {
                list[prev].1 + q
            };
            list.remove(i);
            if list.is_empty() {
                break;
            }
        }
        let trivial = !self.arc_kept[a.index()]
            && list.len() == 2
            && matches!((list[0].1, list[1].1), (2, 2) | (2, OUTSIDE) | (OUTSIDE, 2));
        let merged = if trivial {
            let (x, y) = (self.root(list[0].0), self.root(list[1].0));
            if x != y {
                self.parent[y.index()] = x.index() as u32;
                self.protected[x.index()] |= self.protected[y.index()];
                self.fixed[x.index()] |= self.fixed[y.index()];
                self.distance[x.index()] = self.distance[x.index()].min(self.distance[y.index()]);
                self.reach[x.index()] = self.reach[x.index()].max(self.reach[y.index()]);
                self.area[x.index()] = &self.area[x.index()] + &self.area[y.index()];
                let arcs = std::mem::take(&mut self.wall_arcs[y.index()]);
                self.wall_arcs[x.index()].extend(arcs);
            }
            list.clear();
            Some(x)
        } else {
            None
        };
        self.arcs[a.index()] = list;
        merged
    }

    /// Play the game to the end; return how many blocks are left.
    fn run(&mut self) -> usize {
        let mut heap: BinaryHeap<(Key, BlockId, Dir)> = BinaryHeap::new();
        for b in 0..self.faces.len() {
            for d in Dir::ALL {
                self.offer(&mut heap, BlockId::new(b), d);
            }
        }
        while let Some((key, b, d)) = heap.pop() {
            if self.pending[b.index()][d.index()].as_ref() != Some(&key) {
                continue;
            }
            self.pending[b.index()][d.index()] = None;
            let Some(g) = self.group(b, d) else { continue };
            if self.key(&g) != key {
                continue;
            }
            for changed in self.remove(&g) {
                for d in Dir::ALL {
                    self.offer(&mut heap, changed, d);
                }
            }
        }
        self.blocks
    }
}

/// The walls that could be removed now under `rule` (empty for an
/// irreducible complex); with `keep_apart`, not those whose removal would
/// make a block meet itself.
pub fn removable_walls(complex: &Complex, rule: ReductionRule, keep_apart: bool) -> Vec<WallId> {
    let mut r = Retraction::new(complex, rule, TieBreak::ReachLowId);
    r.keep_apart = keep_apart;
    let mut out = Vec::new();
    for b in 0..complex.blocks.len() {
        for d in Dir::ALL {
            if let Some(g) = r.group(BlockId::new(b), d) {
                out.extend(g.walls);
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// The outcome of playing the retraction game once.
struct Plan {
    blocks: usize,
    alive: Vec<bool>,
}

fn plan(complex: &Complex, rule: ReductionRule, tie: TieBreak, keep_apart: bool) -> Plan {
    let mut game = Retraction::new(complex, rule, tie);
    game.keep_apart = keep_apart;
    let blocks = game.run();
    Plan {
        blocks,
        alive: game.alive,
    }
}

/// Rediscover the complex of the walls a plan keeps.
fn realize<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    fire: &Walls,
    plan: &Plan,
) -> Result<Complex, InternalError> {
    let mut walls = fire.clone();
    for (w, wall) in complex.walls.iter().enumerate() {
        if !plan.alive[w] {
            for &f in &wall.facets {
                walls.untag(f);
            }
        }
    }
    let mut reduced = match discover(mesh, &walls)? {
        Discovered::Complex(c) => *c,
        Discovered::Tori(t) => {
            return Err(InternalError::new(
                "reduction",
                format!("retraction left {} toroidal blocks", t.len()),
            ))
        }
    };
    if reduced.blocks.len() != plan.blocks {
        return Err(InternalError::new(
            "reduction",
            format!(
                "retraction predicted {} blocks, rediscovery found {}",
                plan.blocks,
                reduced.blocks.len()
            ),
        ));
    }
    reduced.torus_splits = complex.torus_splits;
    reduced.facet_cut = complex.facet_cut.clone();
    Ok(reduced)
}

/// Reduce each candidate (a complex with the fire that made it) under
/// `rule` with every tie order in `ties`, and keep the result with the fewest
/// blocks (the first such in candidate, then tie order). Only that one is
/// rediscovered.
pub fn reduce_best<M: CellMesh>(
    mesh: &M,
    candidates: &[(&Complex, &Walls)],
    rule: ReductionRule,
    ties: &[TieBreak],
    keep_apart: bool,
) -> Result<Complex, InternalError> {
    let mut best: Option<(usize, Plan)> = None;
    for (i, (complex, _)) in candidates.iter().enumerate() {
        for &tie in ties {
            let p = plan(complex, rule, tie, keep_apart);
            if best.as_ref().is_none_or(|(_, b)| p.blocks < b.blocks) {
                best = Some((i, p));
            }
        }
    }
    let (i, p) = best.ok_or_else(|| InternalError::new("reduction", "nothing to reduce"))?;
    realize(mesh, candidates[i].0, candidates[i].1, &p)
}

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
use std::sync::OnceLock;

use rayon::prelude::*;

use crate::cells::CellMesh;
use crate::complex::{rediscover, BlockFace, Complex, Discovered, Wall, WallSide};
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::{Dir, Rotation};
use crate::ids::{ArcId, BlockId, WallId};
use crate::walls::Walls;

mod lists;
use lists::Lists;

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

/// What every game on one complex starts from, whatever its rule and tie
/// order: the block faces as lists of wall sides, the walls' arcs, each
/// arc's walls in cyclic order, and the ranks of the walls' distances and
/// reaches. Made once per complex and copied into each game.
struct Board {
    /// The wall side of each face-list entry.
    entry: Vec<WallSide>,
    /// Per block face (`6 * block + face`): its wall sides.
    faces: Lists,
    sides: Vec<[Option<BlockFace>; 2]>,
    rotation: Vec<Rotation>,
    /// Per wall: true when a singular arc bounds it.
    at_singular_arc: Vec<bool>,
    /// Per wall: true when it touches a singular arc or node.
    at_singularity: Vec<bool>,
    /// Per wall: true when it holds feature facets (never removed).
    feature: Vec<bool>,
    /// Per wall: the rank of its distance among all walls' distances (ranks
    /// order like the distances and make keys cheap to compare).
    distance: Vec<u32>,
    /// Per wall: the rank of its reach.
    reach: Vec<u32>,
    /// Per wall: its area, negated (a smaller wall's key is larger), when
    /// a game orders ties by area.
    area: Areas,
    /// The arc of each wall-arc entry.
    arc_of: Vec<ArcId>,
    /// Per wall: its arcs.
    wall_arcs: Lists,
    /// Per arc, its walls in cyclic order, each with the quarter turns of
    /// the sector after it (`OUTSIDE` for the gap of a boundary arc): arc
    /// `a` holds `arc_walls[arc_start[a]..]`, `arc_len[a]` of them.
    arc_walls: Vec<(WallId, u32)>,
    arc_start: Vec<u32>,
    arc_len: Vec<u32>,
    /// Per arc: true when it never becomes trivial (singular or feature).
    arc_kept: Vec<bool>,
    blocks: usize,
}

/// The walls' negated areas a board keeps for [`TieBreak::SmallArea`].
enum Areas {
    /// No game orders ties by area.
    Unused,
    /// Whole numbers whose absolute values add up to an `i64` (every hex
    /// mesh's: a facet is a unit square), so every merged wall's fits too.
    Whole(Vec<i64>),
    /// Exact values.
    Exact(Vec<Rational>),
}

impl Areas {
    /// True when the areas are whole and add up to at most `u32::MAX` in
    /// absolute value, so that every merged wall's fits a [`Packed`] entry.
    fn fit_u32(&self) -> bool {
        match self {
            Areas::Whole(v) => {
                let total: u64 = v.iter().map(|a| a.unsigned_abs()).sum();
                total <= u64::from(u32::MAX)
            }
            _ => false,
        }
    }

    fn of(walls: &[Wall]) -> Areas {
        let whole: Option<Vec<i64>> = walls.iter().map(|w| w.area.to_i64()).collect();
        let fits =
            |v: &[i64]| (v.iter()).try_fold(0i64, |sum, a| sum.checked_add(a.checked_abs()?));
        match whole {
            Some(v) if fits(&v).is_some() => Areas::Whole(v.into_iter().map(|a| -a).collect()),
            _ => Areas::Exact(walls.iter().map(|w| -&w.area).collect()),
        }
    }
}

/// Offsets of consecutive runs of the given lengths (one more than runs).
fn starts(lengths: impl Iterator<Item = usize>) -> Vec<u32> {
    let mut out = vec![0u32];
    let mut at = 0u32;
    for n in lengths {
        at += n as u32;
        out.push(at);
    }
    out
}

/// Ranks of `values`: equal values get equal ranks, larger values larger ones.
/// Whole numbers that fit an `i64` (a hex mesh's fire distances) are ranked
/// as such, without comparing rationals.
fn ranks<'a>(values: impl Iterator<Item = &'a Rational> + Clone) -> Vec<u32> {
    if let Some(whole) = values
        .clone()
        .map(Rational::to_i64)
        .collect::<Option<Vec<i64>>>()
    {
        let mut sorted = whole.clone();
        sorted.sort_unstable();
        sorted.dedup();
        return (whole.iter())
            .map(|v| sorted.binary_search(v).expect("present") as u32)
            .collect();
    }
    let mut sorted: Vec<&Rational> = values.clone().collect();
    sorted.sort_unstable();
    sorted.dedup();
    values
        .map(|v| sorted.binary_search(&v).expect("present") as u32)
        .collect()
}

impl Board {
    /// The board of `complex`; with `small_area`, the walls' areas too.
    fn new(complex: &Complex, small_area: bool) -> Board {
        let face_lists = complex.blocks.iter().flat_map(|b| b.faces.iter());
        let walls = &complex.walls;
        let arcs = &complex.arcs;
        Board {
            entry: face_lists.clone().flatten().copied().collect(),
            faces: Lists::from_ranges(&starts(face_lists.map(Vec::len))),
            sides: walls.iter().map(|w| w.sides).collect(),
            rotation: walls.iter().map(|w| w.side_rotation).collect(),
            at_singular_arc: walls.iter().map(|w| w.touches_singular_arc).collect(),
            at_singularity: walls.iter().map(|w| w.touches_singularity).collect(),
            feature: walls.iter().map(|w| w.feature).collect(),
            distance: ranks(walls.iter().map(|w| &w.distance)),
            reach: ranks(walls.iter().map(|w| &w.reach)),
            area: if small_area {
                Areas::of(walls)
            } else {
                Areas::Unused
            },
            arc_of: walls.iter().flat_map(|w| w.arcs.iter().copied()).collect(),
            wall_arcs: Lists::from_ranges(&starts(walls.iter().map(|w| w.arcs.len()))),
            arc_walls: (arcs.iter())
                .flat_map(|a| {
                    (a.walls.iter().enumerate())
                        .map(|(i, &w)| (w, a.sectors.get(i).map_or(OUTSIDE, |s| s.quarter_turns)))
                })
                .collect(),
            arc_start: starts(arcs.iter().map(|a| a.walls.len())),
            arc_len: arcs.iter().map(|a| a.walls.len() as u32).collect(),
            arc_kept: arcs.iter().map(|a| a.singular || a.feature).collect(),
            blocks: complex.blocks.len(),
        }
    }

    fn blocks(&self) -> usize {
        self.blocks
    }
}

/// The list of face `d` of block `b`.
fn slot(b: BlockId, d: Dir) -> usize {
    6 * b.index() + d.index()
}

/// The removable walls at the start of a game, each with its block face's
/// slot, in slot order ([`Retraction::opening`]).
type Opening = Vec<(u32, Group)>;

/// A heap key's tie criterion ([`Key::second`]): a rank, or a wall's
/// negated area. A game plays in `i64` unless it orders by areas that are
/// not whole numbers.
trait Criterion: Ord + Clone {
    /// The criterion of a rank.
    fn rank(r: u32) -> Self;
    /// The negated area of two walls merged.
    fn plus(&self, other: &Self) -> Self;
    /// The board's negated areas in this type (empty when it keeps them in
    /// the other).
    fn areas(areas: &Areas) -> &[Self];
}

impl Criterion for i64 {
    fn rank(r: u32) -> i64 {
        i64::from(r)
    }
    fn plus(&self, other: &i64) -> i64 {
        self + other
    }
    fn areas(areas: &Areas) -> &[i64] {
        match areas {
            Areas::Whole(v) => v,
            _ => &[],
        }
    }
}

impl Criterion for Rational {
    fn rank(r: u32) -> Rational {
        Rational::from_int(i64::from(r))
    }
    fn plus(&self, other: &Rational) -> Rational {
        self + other
    }
    fn areas(areas: &Areas) -> &[Rational] {
        match areas {
            Areas::Exact(v) => v,
            _ => &[],
        }
    }
}

/// One play of the retraction game on block faces, walls and arcs.
///
/// Walls are pieces that merge (union-find) when the arc between them
/// becomes trivial: two walls left, flat on both sides, not singular.
/// A game keeps its memory when it restarts on another board.
struct Retraction<'a, S: Criterion, E: Entry<S>> {
    board: &'a Board,
    faces: Lists,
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
    /// Per wall root: the rank of its distance.
    distance: Vec<u32>,
    /// Per wall root: the rank of its reach.
    reach: Vec<u32>,
    /// Per wall root: its negated area (kept only for [`TieBreak::SmallArea`]).
    area: Vec<S>,
    /// Per block face: the entry waiting for it ([`Entry::none`] when there
    /// is none).
    pending: Vec<E>,
    /// The removable walls waiting from the opening, sorted (the next one
    /// last).
    opened: Vec<E>,
    /// The removable walls queued since.
    heap: BinaryHeap<E>,
    /// The criterion's type, which the entries hold.
    criterion: std::marker::PhantomData<S>,
    /// The blocks a removal touched, with their places (scratch).
    touched: Vec<(BlockId, u32)>,
    tie: TieBreak,
    /// Per wall root: its arcs (entries of `board.arc_of`).
    wall_arcs: Lists,
    /// Per arc: its walls and sectors, as in [`Board`], shrinking as walls go.
    arc_walls: Vec<(WallId, u32)>,
    arc_len: Vec<u32>,
    blocks: usize,
    rule: ReductionRule,
}

/// A removable wall: its first and lowest pieces on the near block face,
/// and its two block faces.
#[derive(Clone, Copy)]
struct Group {
    first: WallId,
    low: WallId,
    near: BlockFace,
    far: BlockFace,
}

/// Heap order: distance rank, then the tie order's criterion, then wall id.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Key<S> {
    distance: u32,
    second: S,
    id: i64,
}

impl<S: Criterion> Key<S> {
    /// No key: what a block face with no entry waiting holds (no wall's
    /// distance rank is `u32::MAX`).
    fn none() -> Key<S> {
        Key {
            distance: u32::MAX,
            second: S::rank(0),
            id: 0,
        }
    }
}

/// A waiting wall as a game compares it: its [`Key`] and its block face's
/// slot, in the order of the key, then the slot.
trait Entry<S>: Ord + Clone {
    /// The entry of `key` at slot `at` in a game of tie order `tie`.
    fn of(key: Key<S>, at: u32, tie: TieBreak) -> Self;
    /// No entry: what a block face with none waiting holds (equal to no
    /// entry made by [`Entry::of`]).
    fn none() -> Self;
    /// The slot.
    fn at(&self) -> u32;
}

impl<S: Criterion> Entry<S> for (Key<S>, u32) {
    fn of(key: Key<S>, at: u32, _: TieBreak) -> Self {
        (key, at)
    }
    fn none() -> Self {
        (Key::none(), 0)
    }
    fn at(&self) -> u32 {
        self.1
    }
}

/// An entry of a game that orders ties by reach ranks, wall ids or areas
/// that fit ([`TieBreak::ReachLowId`], [`TieBreak::ReachHighId`],
/// [`TieBreak::LowId`], [`TieBreak::SmallArea`] when [`Areas::fit_u32`])
/// in one `u128`: distance rank, reach rank (or 0, or the negated area),
/// the wall id, each mapped to a `u32` in the order the tie wants, then the
/// slot, 32 bits each, so that one integer comparison orders entries as the
/// fields in turn would.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Packed(u128);

impl Entry<i64> for Packed {
    fn of(key: Key<i64>, at: u32, tie: TieBreak) -> Packed {
        let second = match tie {
            TieBreak::SmallArea => u32::try_from(-key.second).map(|area| u32::MAX - area),
            _ => u32::try_from(key.second),
        };
        let second = second.expect("a rank or an area that fits");
        let id = match tie {
            TieBreak::ReachHighId => u32::try_from(key.id),
            _ => u32::try_from(-key.id).map(|low| u32::MAX - low),
        };
        let id = id.expect("a wall id");
        let fields = [key.distance, second, id, at];
        Packed(fields.iter().fold(0, |p, &f| p << 32 | u128::from(f)))
    }
    fn none() -> Packed {
        Packed(u128::MAX)
    }
    fn at(&self) -> u32 {
        self.0 as u32
    }
}

impl<'a, S: Criterion, E: Entry<S>> Retraction<'a, S, E> {
    fn new(board: &'a Board, rule: ReductionRule, tie: TieBreak) -> Retraction<'a, S, E> {
        let mut game = Retraction {
            board,
            faces: Lists::default(),
            sides: Vec::new(),
            rotation: Vec::new(),
            alive: Vec::new(),
            parent: Vec::new(),
            protected: Vec::new(),
            fixed: Vec::new(),
            keep_apart: false,
            distance: Vec::new(),
            reach: Vec::new(),
            area: Vec::new(),
            pending: Vec::new(),
            opened: Vec::new(),
            heap: BinaryHeap::new(),
            criterion: std::marker::PhantomData,
            touched: Vec::new(),
            tie,
            wall_arcs: Lists::default(),
            arc_walls: Vec::new(),
            arc_len: Vec::new(),
            blocks: 0,
            rule,
        };
        game.restart(board, tie);
        game
    }

    /// Set the game up at the start of `board` in tie order `tie`, reusing
    /// its memory.
    fn restart(&mut self, board: &'a Board, tie: TieBreak) {
        let walls = board.sides.len();
        self.board = board;
        self.tie = tie;
        self.faces.clone_from(&board.faces);
        self.sides.clone_from(&board.sides);
        self.rotation.clone_from(&board.rotation);
        self.alive.clear();
        self.alive.resize(walls, true);
        self.parent.clear();
        self.parent.extend(0..walls as u32);
        self.protected.clone_from(match self.rule {
            ReductionRule::McPlus(McPlusRule::ArcOrNode) => &board.at_singularity,
            _ => &board.at_singular_arc,
        });
        self.fixed.clone_from(&board.feature);
        self.distance.clone_from(&board.distance);
        self.reach.clone_from(&board.reach);
        self.area.clear();
        if self.tie == TieBreak::SmallArea {
            self.area.extend_from_slice(S::areas(&board.area));
        }
        self.pending.clear();
        self.pending.resize(6 * board.blocks(), E::none());
        self.opened.clear();
        self.heap.clear();
        self.wall_arcs.clone_from(&board.wall_arcs);
        self.arc_walls.clone_from(&board.arc_walls);
        self.arc_len.clone_from(&board.arc_len);
        self.blocks = board.blocks();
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

    /// The wall sides on face `slot`.
    fn face(&self, slot: usize) -> impl Iterator<Item = WallSide> + '_ {
        self.faces.iter(slot).map(|e| self.board.entry[e])
    }

    /// The removable wall on face `d` of block `b`, if there is one: the
    /// face must be one wall, which must be the whole opposite face too.
    fn group(&self, b: BlockId, d: Dir) -> Option<Group> {
        let near = slot(b, d);
        let first = self.board.entry[self.faces.first(near)?];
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
        let far_slot = slot(far.block, far.face);
        if self.faces.len(far_slot) != self.faces.len(near) {
            return None;
        }
        let mut low = first.wall;
        for ws in self.face(near) {
            if self.find(ws.wall) != root {
                return None;
            }
            low = low.min(ws.wall);
        }
        if !self.face(far_slot).all(|ws| self.find(ws.wall) == root) {
            return None;
        }
        if self.keep_apart && self.meet_elsewhere(b, far.block, root) {
            return None;
        }
        Some(Group {
            first: first.wall,
            low,
            near: BlockFace { block: b, face: d },
            far,
        })
    }

    /// True when blocks `a` and `b` also meet across a wall other than `root`
    /// (merging them would make the union meet itself there).
    fn meet_elsewhere(&self, a: BlockId, b: BlockId, root: WallId) -> bool {
        Dir::ALL
            .iter()
            .flat_map(|&d| self.face(slot(a, d)))
            .any(|ws| {
                self.find(ws.wall) != root
                    && self.sides[ws.wall.index()][1 - ws.side as usize]
                        .is_some_and(|s| s.block == b)
            })
    }

    fn key(&self, g: &Group) -> Key<S> {
        let r = self.find(g.first).index();
        let id = g.low.index() as i64;
        let (reach, low) = (S::rank(self.reach[r]), -id);
        let (second, id) = match self.tie {
            TieBreak::ReachLowId => (reach, low),
            TieBreak::ReachHighId => (reach, id),
            TieBreak::LowId => (S::rank(0), low),
            TieBreak::SmallArea => (self.area[r].clone(), low),
            TieBreak::Random(seed) => {
                let first = if seed % 2 == 0 { reach } else { S::rank(0) };
                let shuffled = (crate::seeded::mix(seed, id as u64) >> 1) as i64;
                (first, shuffled)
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
    fn offer(&mut self, b: BlockId, d: Dir) {
        let g = self.group(b, d);
        if let Some(entry) = self.queued(b, d, g) {
            self.heap.push(entry);
        }
    }

    /// [`Retraction::offer`] with the removable wall on face `d` of `b`
    /// already found (`None`: there is none): the heap entry to push, if
    /// any, its block face's waiting entry already set to it.
    fn queued(&mut self, b: BlockId, d: Dir, g: Option<Group>) -> Option<E> {
        let Some(g) = g else {
            self.pending[slot(b, d)] = E::none();
            return None;
        };
        let (b, d) = if (g.far.block, g.far.face) < (b, d) {
            (g.far.block, g.far.face)
        } else {
            (b, d)
        };
        let at = slot(b, d);
        let entry = E::of(self.key(&g), at as u32, self.tie);
        if self.pending[at] == entry {
            return None;
        }
        self.pending[at] = entry.clone();
        Some(entry)
    }

    /// Remove a wall, merging the higher-numbered block into the lower.
    /// Lists the blocks whose faces changed in `touched` (cleared first),
    /// each with its place in the list.
    fn remove(&mut self, g: &Group, touched: &mut Vec<(BlockId, u32)>) {
        let (keep, gone) = if g.near.block < g.far.block {
            (g.near, g.far)
        } else {
            (g.far, g.near)
        };
        let w = g.first;
        // Q maps the chart of `gone` to the chart of `keep`.
        let q = match self.sides[w.index()][0] {
            Some(s0) if s0.block == keep.block => self.rotation[w.index()],
            _ => self.rotation[w.index()].inverse(),
        };
        for e in self.faces.iter(slot(g.near.block, g.near.face)) {
            self.alive[self.board.entry[e].wall.index()] = false;
        }
        self.faces.take(slot(gone.block, gone.face));
        self.faces.take(slot(keep.block, keep.face));
        for d in Dir::ALL {
            if d == gone.face {
                continue;
            }
            let d_keep = q.apply_dir(d);
            let from = slot(gone.block, d);
            for e in self.faces.iter(from) {
                let ws = self.board.entry[e];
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
            }
            self.faces.append(slot(keep.block, d_keep), from);
        }
        self.blocks -= 1;
        touched.clear();
        touched.push((keep.block, 0));
        let root = self.root(w);
        let mut entry = self.wall_arcs.take(root.index());
        while let Some(e) = entry {
            entry = self.wall_arcs.next(e);
            if let Some(merged) = self.retract_from_arc(self.board.arc_of[e], root) {
                for side in self.sides[merged.index()].into_iter().flatten() {
                    touched.push((side.block, touched.len() as u32));
                }
            }
        }
    }

    /// Take wall `root` out of arc `a`, joining the sectors on both sides of
    /// it. When the arc becomes trivial, merge its two walls; return the
    /// merged wall.
    fn retract_from_arc(&mut self, a: ArcId, root: WallId) -> Option<WallId> {
        let start = self.board.arc_start[a.index()] as usize;
        let mut len = self.arc_len[a.index()] as usize;
        while let Some(i) =
            (self.arc_walls[start..start + len].iter()).position(|&(w, _)| self.find(w) == root)
        {
            let prev = start + (i + len - 1) % len;
            let q = self.arc_walls[start + i].1;
            let p = self.arc_walls[prev].1;
            self.arc_walls[prev].1 = if q == OUTSIDE || p == OUTSIDE {
                OUTSIDE
            } else {
                p + q
            };
            self.arc_walls
                .copy_within(start + i + 1..start + len, start + i);
            len -= 1;
            if len == 0 {
                break;
            }
        }
        let list = &self.arc_walls[start..start + len];
        let trivial = !self.board.arc_kept[a.index()]
            && len == 2
            && matches!((list[0].1, list[1].1), (2, 2) | (2, OUTSIDE) | (OUTSIDE, 2));
        let merged = if trivial {
            let (first, second) = (list[0].0, list[1].0);
            let (x, y) = (self.root(first), self.root(second));
            if x != y {
                let (x, y) = (x.index(), y.index());
                self.parent[y] = x as u32;
                self.protected[x] |= self.protected[y];
                self.fixed[x] |= self.fixed[y];
                self.distance[x] = self.distance[x].min(self.distance[y]);
                self.reach[x] = self.reach[x].max(self.reach[y]);
                if !self.area.is_empty() {
                    self.area[x] = self.area[x].plus(&self.area[y]);
                }
                self.wall_arcs.append(x, y);
            }
            len = 0;
            Some(x)
        } else {
            None
        };
        self.arc_len[a.index()] = len as u32;
        merged
    }

    /// The removable walls on the block faces at the start, the same for
    /// every tie order: what [`Retraction::run`] opens with.
    fn opening(&self) -> Opening {
        (0..6 * self.board.blocks())
            .filter_map(|at| {
                let g = self.group(BlockId::new(at / 6), Dir::ALL[at % 6])?;
                Some((at as u32, g))
            })
            .collect()
    }

    /// The greatest entry waiting, taken off its list.
    fn next_entry(&mut self) -> Option<E> {
        match (self.opened.last(), self.heap.peek()) {
            (Some(a), Some(b)) if a < b => self.heap.pop(),
            (Some(_), _) => self.opened.pop(),
            (None, _) => self.heap.pop(),
        }
    }

    /// Play the game to the end from `opening` (this board's and rule's,
    /// [`Retraction::opening`]); return how many blocks are left.
    fn run(&mut self, opening: &[(u32, Group)]) -> usize {
        // Every face offered in order, as after a removal, but the entries
        // sorted at once rather than pushed one by one: the greatest entry
        // of the two lists comes next, as it would from one heap (equal
        // entries are equal values). A face without a removable wall is
        // skipped: nothing is waiting for it yet (an entry goes to the lower
        // of its wall's two faces, so offering a face writes to no later
        // one).
        let mut opened = std::mem::take(&mut self.opened);
        opened.clear();
        for &(at, g) in opening {
            let at = at as usize;
            opened.extend(self.queued(BlockId::new(at / 6), Dir::ALL[at % 6], Some(g)));
        }
        opened.sort_unstable();
        self.opened = opened;
        while let Some(entry) = self.next_entry() {
            let at = entry.at() as usize;
            if self.pending[at] != entry {
                continue;
            }
            self.pending[at] = E::none();
            let (b, d) = (BlockId::new(at / 6), Dir::ALL[at % 6]);
            let Some(g) = self.group(b, d) else { continue };
            if E::of(self.key(&g), at as u32, self.tie) != entry {
                continue;
            }
            let mut touched = std::mem::take(&mut self.touched);
            self.remove(&g, &mut touched);
            last_occurrences(&mut touched);
            for &(changed, _) in &touched {
                for d in Dir::ALL {
                    self.offer(changed, d);
                }
            }
            self.touched = touched;
        }
        self.blocks
    }
}

/// Keep each of `blocks` (each with its place) only at its last place, in
/// the order of those places. Offering a
/// block's faces between two removals only rewrites each face's waiting
/// entry, the last write winning (older heap entries are skipped as stale),
/// and the faces of a block are all offered again at its last place, so the
/// earlier repeats change nothing.
/// Sorting keeps this `O(k log k)` in the `k` blocks a removal touches
/// (one wall with many arcs can touch many).
fn last_occurrences(places: &mut Vec<(BlockId, u32)>) {
    places.sort_unstable_by_key(|&(b, i)| (b, std::cmp::Reverse(i)));
    places.dedup_by_key(|&mut (b, _)| b);
    places.sort_unstable_by_key(|&(_, i)| i);
}

/// The walls that could be removed now under `rule` (empty for an
/// irreducible complex); with `keep_apart`, not those whose removal would
/// make a block meet itself.
pub fn removable_walls(complex: &Complex, rule: ReductionRule, keep_apart: bool) -> Vec<WallId> {
    let board = Board::new(complex, false);
    let mut r = Retraction::<i64, Packed>::new(&board, rule, TieBreak::ReachLowId);
    r.keep_apart = keep_apart;
    let mut out = Vec::new();
    for b in 0..complex.blocks.len() {
        for d in Dir::ALL {
            if r.group(BlockId::new(b), d).is_some() {
                out.extend(r.face(slot(BlockId::new(b), d)).map(|ws| ws.wall));
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// Complexes to reduce, each with the fire that made it, and the boards
/// their games start from (made once, for every rule).
pub struct Candidates<'a> {
    list: &'a [(&'a Complex, &'a Walls)],
    boards: Vec<Board>,
}

impl<'a> Candidates<'a> {
    /// The boards of `list`, made in parallel, for games in the tie orders
    /// `ties`.
    pub fn new(list: &'a [(&'a Complex, &'a Walls)], ties: &[TieBreak]) -> Candidates<'a> {
        let small_area = ties.contains(&TieBreak::SmallArea);
        Candidates {
            list,
            boards: list
                .par_iter()
                .map(|(c, _)| Board::new(c, small_area))
                .collect(),
        }
    }
}

/// The outcome of the best game: how many blocks it left, on which
/// candidate, and which walls it kept.
pub struct Plan {
    blocks: usize,
    candidate: usize,
    alive: Vec<bool>,
}

/// Play `game` (made on first use, else restarted) on `board` in tie
/// order `tie`; return the blocks left and the walls kept. The game opens
/// with `opening`, found by the first game on the board under this rule.
fn play<'a, 'g, S: Criterion, E: Entry<S>>(
    game: &'g mut Option<Retraction<'a, S, E>>,
    board: &'a Board,
    opening: &OnceLock<Opening>,
    rule: ReductionRule,
    tie: TieBreak,
    keep_apart: bool,
) -> (usize, &'g [bool]) {
    let game = match game {
        Some(g) => {
            g.restart(board, tie);
            g
        }
        None => game.insert(Retraction::new(board, rule, tie)),
    };
    game.keep_apart = keep_apart;
    // The opening is found without parallel work, so a game waiting for
    // another to find it cannot be waiting for itself.
    let opening = opening.get_or_init(|| game.opening());
    (game.run(opening), &game.alive)
}

/// A task's games' memory, one per kind of criterion, reused from game to
/// game.
#[derive(Default)]
struct Players<'a> {
    ranked: Option<Retraction<'a, i64, Packed>>,
    whole: Option<Retraction<'a, i64, (Key<i64>, u32)>>,
    exact: Option<Retraction<'a, Rational, (Key<Rational>, u32)>>,
}

impl<'a> Players<'a> {
    /// Play tie order `tie` on `board` (see [`play`]): the blocks left and
    /// the walls kept.
    fn play(
        &mut self,
        board: &'a Board,
        opening: &OnceLock<Opening>,
        rule: ReductionRule,
        tie: TieBreak,
        keep_apart: bool,
    ) -> (usize, Vec<bool>) {
        let (blocks, alive) = match (tie, &board.area) {
            (TieBreak::SmallArea, Areas::Exact(_)) => {
                play(&mut self.exact, board, opening, rule, tie, keep_apart)
            }
            (TieBreak::SmallArea, a) if !a.fit_u32() => {
                play(&mut self.whole, board, opening, rule, tie, keep_apart)
            }
            (TieBreak::Random(_), _) => {
                play(&mut self.whole, board, opening, rule, tie, keep_apart)
            }
            _ => play(&mut self.ranked, board, opening, rule, tie, keep_apart),
        };
        (blocks, alive.to_vec())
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
    let mut reduced = match rediscover(mesh, &walls, complex)? {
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

/// A reduction's result.
pub struct Reduced {
    /// The reduced complex.
    pub complex: Complex,
    /// The candidate it is, unchanged, when the best game retracted nothing.
    pub unchanged: Option<usize>,
}

/// The best game under `rule` over the candidates and every tie order in
/// `ties`: the fewest blocks, the first such in candidate, then tie order
/// ([`best_plans`] for one rule).
pub fn best_plan(
    candidates: &Candidates,
    rule: ReductionRule,
    ties: &[TieBreak],
    keep_apart: bool,
) -> Result<Plan, InternalError> {
    let ([plan], _) = best_plans(candidates, [rule], ties, keep_apart);
    plan
}

/// The best game under each of `rules` over the candidates and every tie
/// order in `ties` (per rule: the fewest blocks, the first such in
/// candidate, then tie order), and the games' time added up. Each game (a
/// rule and a tie order on a candidate) is a parallel task, so that the
/// games of all rules share the threads evenly; the games of one rule on
/// one candidate share their opening (the removable walls at the start,
/// the same for every tie order).
pub fn best_plans<const N: usize>(
    candidates: &Candidates,
    rules: [ReductionRule; N],
    ties: &[TieBreak],
    keep_apart: bool,
) -> ([Result<Plan, InternalError>; N], std::time::Duration) {
    let boards = &candidates.boards;
    let openings: Vec<OnceLock<Opening>> = (0..rules.len() * boards.len())
        .map(|_| OnceLock::new())
        .collect();
    // Rule by rule, candidate by candidate, tie order by tie order.
    let games: Vec<(usize, usize, usize)> = (0..rules.len())
        .flat_map(|r| (0..boards.len()).map(move |c| (r, c)))
        .flat_map(|(r, c)| (0..ties.len()).map(move |t| (r, c, t)))
        .collect();
    let played: Vec<(usize, Vec<bool>, std::time::Duration)> = games
        .par_iter()
        .map_init(Players::default, |players, &(r, c, t)| {
            let start = std::time::Instant::now();
            let opening = &openings[r * boards.len() + c];
            let (blocks, alive) = players.play(&boards[c], opening, rules[r], ties[t], keep_apart);
            (blocks, alive, start.elapsed())
        })
        .collect();
    let time = played.iter().map(|p| p.2).sum();
    let mut played = played.into_iter().map(Some).collect::<Vec<_>>();
    let plans = std::array::from_fn(|r| {
        // The first game of the rule with the fewest blocks.
        let of_rule = (0..games.len()).filter(|&g| games[g].0 == r);
        let best = of_rule.min_by_key(|&g| played[g].as_ref().map(|p| p.0));
        let best = best.ok_or_else(|| InternalError::new("reduction", "nothing to reduce"))?;
        let (blocks, alive, _) = played[best].take().expect("played once");
        Ok(Plan {
            blocks,
            candidate: games[best].1,
            alive,
        })
    });
    (plans, time)
}

/// The complex of `plan`, played on `candidates` (complexes with the fires
/// that made them): rediscovered from the walls it keeps, or its candidate
/// given back when it retracts nothing.
pub fn realize_plan<M: CellMesh>(
    mesh: &M,
    candidates: &[(&Complex, &Walls)],
    plan: Plan,
) -> Result<Reduced, InternalError> {
    let (complex, fire) = candidates[plan.candidate];
    if plan.alive.iter().all(|&a| a) {
        return Ok(Reduced {
            complex: complex.clone(),
            unchanged: Some(plan.candidate),
        });
    }
    Ok(Reduced {
        complex: realize(mesh, complex, fire, &plan)?,
        unchanged: None,
    })
}

/// Reduce each candidate under `rule` with every tie order in `ties`, and
/// keep the result with the fewest blocks ([`best_plan`], [`realize_plan`]).
pub fn reduce_best<M: CellMesh>(
    mesh: &M,
    candidates: &Candidates,
    rule: ReductionRule,
    ties: &[TieBreak],
    keep_apart: bool,
) -> Result<Reduced, InternalError> {
    let plan = best_plan(candidates, rule, ties, keep_apart)?;
    realize_plan(mesh, candidates.list, plan)
}

#[cfg(test)]
mod tests {
    use super::{
        last_occurrences, play, ranks, Areas, Board, Entry, Key, McPlusRule, Packed, ReductionRule,
        Retraction, TieBreak,
    };
    use crate::complex::{discover, Discovered};
    use crate::exact::Rational;
    use crate::fire::{FireRule, Ignition};
    use crate::ids::BlockId;
    use proptest::prelude::*;
    use std::sync::OnceLock;

    /// The key a game of tie order `tie` gives a wall (as `Retraction::key`
    /// does): reach rank, negated area or 0, then the lowest piece's id,
    /// negated unless higher ids go first.
    fn key(tie: TieBreak, distance: u32, reach: u32, low: u32) -> Key<i64> {
        let (second, id) = match tie {
            TieBreak::ReachLowId => (i64::from(reach), -i64::from(low)),
            TieBreak::ReachHighId => (i64::from(reach), i64::from(low)),
            // `reach` stands for the wall's area here.
            TieBreak::SmallArea => (-i64::from(reach), -i64::from(low)),
            _ => (0, -i64::from(low)),
        };
        Key {
            distance,
            second,
            id,
        }
    }

    /// Fields at the ends of their ranges, and random ones.
    fn field() -> impl Strategy<Value = u32> {
        prop_oneof![
            Just(0),
            Just(1),
            Just(u32::MAX - 1),
            Just(u32::MAX),
            any::<u32>()
        ]
    }

    proptest! {
        /// Packed entries order, and are equal, as the key and slot pairs
        /// they pack, in every tie order they serve; none is equal to no
        /// entry of a real wall (whose distance rank is below `u32::MAX`).
        #[test]
        fn packed_entries_order_as_keys(
            a in (0..u32::MAX, field(), 0..u32::MAX, field()),
            b in (0..u32::MAX, field(), 0..u32::MAX, field()),
            same_distance in any::<bool>(),
            tie in prop_oneof![
                Just(TieBreak::ReachLowId),
                Just(TieBreak::ReachHighId),
                Just(TieBreak::LowId),
                Just(TieBreak::SmallArea),
            ],
        ) {
            let b = (if same_distance { a.0 } else { b.0 }, b.1, b.2, b.3);
            let entry = |(d, r, low, at): (u32, u32, u32, u32)| {
                let wide = (key(tie, d, r, low), at);
                (Packed::of(wide.0.clone(), at, tie), wide)
            };
            let ((pa, wa), (pb, wb)) = (entry(a), entry(b));
            prop_assert_eq!(pa.cmp(&pb), wa.cmp(&wb));
            prop_assert_eq!(pa.at(), a.3);
            prop_assert!(pa != Packed::none());
        }
    }

    /// Whole numbers and fractions rank alike: equal values equal ranks,
    /// larger values larger ones, the ranks dense from zero.
    #[test]
    fn ranks_order_whole_numbers_and_fractions() {
        let int = Rational::from_int;
        let whole = [int(7), int(-2), int(7), int(0), int(i64::MAX)];
        assert_eq!(ranks(whole.iter()), [2, 0, 2, 1, 3]);
        let mixed = [int(1), Rational::new(1, 2).unwrap(), int(0), int(1)];
        assert_eq!(ranks(mixed.iter()), [2, 1, 0, 2]);
        assert!(ranks([].iter()).is_empty());
    }

    /// Games with packed entries play as games with key and slot pairs: the
    /// same walls kept, on the raw complexes of the built-in models, under
    /// both rules and in every tie order that packs.
    #[test]
    fn packed_games_play_as_wide_ones() {
        let mut reduced = 0;
        for name in crate::generate::MODELS {
            let mesh = crate::generate::model(name).unwrap().hex_mesh(2).unwrap();
            let walls = mesh.burn(FireRule::Motorcycle, Ignition::Forward);
            let Discovered::Complex(complex) = discover(&mesh, &walls).unwrap() else {
                continue;
            };
            let board = Board::new(&complex, true);
            assert!(board.area.fit_u32());
            for rule in [ReductionRule::Full, ReductionRule::McPlus(McPlusRule::Arc)] {
                let opening = OnceLock::new();
                for tie in [
                    TieBreak::ReachLowId,
                    TieBreak::ReachHighId,
                    TieBreak::LowId,
                    TieBreak::SmallArea,
                ] {
                    let mut packed: Option<Retraction<i64, Packed>> = None;
                    let mut wide: Option<Retraction<i64, (Key<i64>, u32)>> = None;
                    let (blocks, alive) = play(&mut packed, &board, &opening, rule, tie, false);
                    let (blocks, alive) = (blocks, alive.to_vec());
                    let (wide_blocks, wide_alive) =
                        play(&mut wide, &board, &opening, rule, tie, false);
                    assert_eq!((blocks, &alive[..]), (wide_blocks, wide_alive), "{name}");
                    reduced += usize::from(blocks < complex.blocks.len());
                }
            }
        }
        assert!(reduced > 0, "some game removes walls");
    }

    /// Areas pack while their absolute values add up to at most `u32::MAX`.
    #[test]
    fn areas_fit_up_to_u32_max_in_all() {
        let max = i64::from(u32::MAX);
        assert!(Areas::Whole(vec![]).fit_u32());
        assert!(Areas::Whole(vec![-max]).fit_u32());
        assert!(Areas::Whole(vec![-(max - 1), -1]).fit_u32());
        assert!(!Areas::Whole(vec![-max, -1]).fit_u32());
        assert!(!Areas::Exact(vec![Rational::new(-1, 2).unwrap()]).fit_u32());
        assert!(!Areas::Unused.fit_u32());
    }

    /// Each block stays once, at its last place, in the order of those places.
    #[test]
    fn blocks_stay_at_their_last_place() {
        let ids = |v: &[usize]| v.iter().map(|&i| BlockId::new(i)).collect::<Vec<_>>();
        let kept = |v: &[usize]| {
            let mut places = ids(v).into_iter().zip(0..).collect();
            last_occurrences(&mut places);
            places.into_iter().map(|(b, _)| b).collect::<Vec<_>>()
        };
        assert_eq!(kept(&[3, 1, 3, 2, 1, 5, 3]), ids(&[2, 1, 5, 3]));
        assert_eq!(kept(&[]), ids(&[]));
        assert_eq!(kept(&[4, 4, 4]), ids(&[4]));
    }
}

//! A union-find whose elements carry a label relative to their parent: a
//! chart map (cells developed into one chart) or a parity (facets on one
//! side of a wall). Joining two elements already in one set checks that the
//! labels agree around the cycle that closes.

use crate::frame::GridTransition;

/// What a label composes as: a group, `a.then(b)` applying `a` first.
pub(super) trait Group: Copy + PartialEq {
    /// The label of an element relative to itself.
    const IDENTITY: Self;
    /// `self`, then `next`.
    fn then(self, next: Self) -> Self;
    /// The inverse label.
    fn inverse(self) -> Self;
}

impl Group for GridTransition {
    const IDENTITY: Self = GridTransition::IDENTITY;
    #[inline]
    fn then(self, next: Self) -> Self {
        GridTransition::then(&self, &next)
    }
    #[inline]
    fn inverse(self) -> Self {
        GridTransition::inverse(&self)
    }
}

/// Parities: whether two facets' flip bits differ.
impl Group for bool {
    const IDENTITY: Self = false;
    #[inline]
    fn then(self, next: Self) -> Self {
        self != next
    }
    #[inline]
    fn inverse(self) -> Self {
        self
    }
}

/// Sets of `0..n` with, per element, the label from it to its parent (to
/// its representative once [`Labelled::find`] has passed it).
pub(super) struct Labelled<G> {
    parent: Vec<u32>,
    label: Vec<G>,
    size: Vec<u32>,
}

impl<G: Group> Labelled<G> {
    /// Every element alone.
    pub fn new(n: usize) -> Labelled<G> {
        Labelled {
            parent: (0..n as u32).collect(),
            label: vec![G::IDENTITY; n],
            size: vec![1; n],
        }
    }

    /// The representative of `x`, pointing `x` and the elements on its path
    /// straight at it, each with its label composed up to it.
    pub fn find(&mut self, x: usize) -> usize {
        let (mut root, mut to_root) = (x, G::IDENTITY);
        while self.parent[root] as usize != root {
            to_root = to_root.then(self.label[root]);
            root = self.parent[root] as usize;
        }
        let mut y = x;
        while y != root && self.parent[y] as usize != root {
            let (next, old) = (self.parent[y] as usize, self.label[y]);
            self.parent[y] = root as u32;
            self.label[y] = to_root;
            to_root = old.inverse().then(to_root);
            y = next;
        }
        root
    }

    /// The label from `x` to its representative.
    pub fn label(&mut self, x: usize) -> G {
        self.find(x);
        self.label[x]
    }

    /// Join the sets of `a` and `b`, where `step` is the label from `a` to
    /// `b`. When they are one set already and the labels around the cycle
    /// disagree, returns the representative.
    pub fn join(&mut self, a: usize, b: usize, step: G) -> Option<usize> {
        let (ra, rb) = (self.find(a), self.find(b));
        // From a to rb through the step, and directly from a to ra.
        let via = step.then(self.label[b]);
        if ra == rb {
            return (via != self.label[a]).then_some(ra);
        }
        // From ra to rb: back along a's label, then through the step.
        let link = self.label[a].inverse().then(via);
        if self.size[ra] <= self.size[rb] {
            self.parent[ra] = rb as u32;
            self.label[ra] = link;
            self.size[rb] += self.size[ra];
        } else {
            self.parent[rb] = ra as u32;
            self.label[rb] = link.inverse();
            self.size[ra] += self.size[rb];
        }
        None
    }

    /// Every element's label to its representative.
    pub fn into_labels(mut self) -> Vec<G> {
        for x in 0..self.parent.len() {
            self.find(x);
        }
        self.label
    }
}

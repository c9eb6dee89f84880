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
/// its representative once [`Labelled::find`] has passed it). Sets are
/// joined by rank (a byte per element: a rank is at most log2 n). Which
/// element represents a set depends on the order of the joins, but the
/// sets and the labels between two elements of one set do not.
pub(super) struct Labelled<G> {
    parent: Vec<u32>,
    label: Vec<G>,
    rank: Vec<u8>,
}

impl<G: Group> Labelled<G> {
    /// Every element alone.
    pub fn new(n: usize) -> Labelled<G> {
        Labelled {
            parent: (0..n as u32).collect(),
            label: vec![G::IDENTITY; n],
            rank: vec![0; n],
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
        if self.rank[ra] <= self.rank[rb] {
            self.parent[ra] = rb as u32;
            self.label[ra] = link;
            if self.rank[ra] == self.rank[rb] {
                self.rank[rb] += 1;
            }
        } else {
            self.parent[rb] = ra as u32;
            self.label[rb] = link.inverse();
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

#[cfg(test)]
mod tests {
    use super::{Group, Labelled};
    use crate::frame::{GridTransition, Rotation};
    use crate::seeded::mix;

    /// Elements with a chart each (`chart[x]`: from x's chart to a common
    /// one), joined along pseudo-random pairs with the step between their
    /// charts: the sets are the components of the pairs (checked against a
    /// flood fill), the labels between two elements of a set are those of
    /// their charts, whatever represents the set, and a step that
    /// contradicts the charts is reported.
    fn check<G: Group + Wrong + std::fmt::Debug>(chart: &[G], seed: u64) {
        let n = chart.len();
        let step = |a: usize, b: usize| chart[a].then(chart[b].inverse());
        let pairs: Vec<(usize, usize)> = (0..n as u64)
            .map(|k| {
                let a = mix(seed, 2 * k) as usize % n;
                (a, mix(seed, 2 * k + 1) as usize % n)
            })
            .collect();
        let mut sets = Labelled::<G>::new(n);
        for &(a, b) in &pairs {
            assert_eq!(sets.join(a, b, step(a, b)), None);
        }
        let mut component = vec![usize::MAX; n];
        for start in 0..n {
            if component[start] != usize::MAX {
                continue;
            }
            let mut stack = vec![start];
            component[start] = start;
            while let Some(x) = stack.pop() {
                for &(a, b) in &pairs {
                    for (p, q) in [(a, b), (b, a)] {
                        if p == x && component[q] == usize::MAX {
                            component[q] = start;
                            stack.push(q);
                        }
                    }
                }
            }
        }
        for x in 0..n {
            for y in 0..n {
                let same = sets.find(x) == sets.find(y);
                assert_eq!(same, component[x] == component[y], "{x} and {y}");
                if same {
                    let between = sets.label(x).then(sets.label(y).inverse());
                    assert_eq!(between, step(x, y), "{x} to {y}");
                }
            }
        }
        if let Some(&(a, b)) = pairs.iter().find(|(a, b)| a != b) {
            let wrong = step(a, b).then(G::wrong());
            assert_eq!(sets.join(a, b, wrong), Some(sets.find(a)));
        }
        let labels = sets.into_labels();
        for x in 0..n {
            for y in (0..n).filter(|&y| component[y] == component[x]) {
                assert_eq!(labels[x].then(labels[y].inverse()), step(x, y));
            }
        }
    }

    /// A label that is never the identity, to contradict a step.
    trait Wrong {
        fn wrong() -> Self;
    }
    impl Wrong for bool {
        fn wrong() -> bool {
            true
        }
    }
    impl Wrong for GridTransition {
        fn wrong() -> GridTransition {
            GridTransition::IDENTITY.shifted([1, 0, 0])
        }
    }

    #[test]
    fn parities_follow_the_joins() {
        for seed in 0..20 {
            let chart: Vec<bool> = (0..60).map(|x| mix(seed, 1000 + x) & 1 == 1).collect();
            check(&chart, seed);
        }
    }

    #[test]
    fn grid_charts_follow_the_joins() {
        let rotations: Vec<Rotation> = Rotation::all().collect();
        for seed in 0..20 {
            let chart: Vec<GridTransition> = (0..60)
                .map(|x| {
                    let r = mix(seed, 1000 + x) as usize % rotations.len();
                    let s = |k: u64| (mix(seed, 2000 + 3 * x + k) % 9) as i32 - 4;
                    GridTransition {
                        rotation: rotations[r],
                        shift: [s(0), s(1), s(2)],
                    }
                })
                .collect();
            check(&chart, seed);
        }
    }
}

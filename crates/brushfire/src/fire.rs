//! What every fire shares, whatever it burns: the stopping rule, the
//! order in which singularities are ignited, their start delays, and the
//! sparse serial rule ([`serial`]).

use std::collections::VecDeque;

use rustc_hash::FxHashMap;

use crate::seeded::mix;

pub mod serial;

pub use serial::SerialCount;

/// Which fire to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FireRule {
    /// Stop where a front meets burnt terrain (stopping rule (i)): the motorcycle complex.
    Motorcycle,
    /// Burn whole sheets, stopping only at singularities and the boundary: the base complex.
    BaseComplex,
}

/// The order in which singular edges are ignited. Fronts that meet at the
/// same distance are resolved by queue order, so the orders give equally
/// valid raw complexes (the structural argument of the paper's Sec. 4.1
/// never uses the queue order). All follow the mesh's canonical order
/// ([`crate::cells::Canonical`]: by position), never its numbering.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ignition {
    /// Singular edges in increasing canonical order.
    Forward,
    /// Singular edges in decreasing canonical order.
    Reverse,
    /// Sparse serial construction ([`crate::Options::serial`]): one source
    /// at a time, each traced to exhaustion, unnecessary ones skipped.
    Serial,
    /// Chain by chain, the chains of singular edges with the most edges
    /// first (then by their lowest canonical key; canonical order within a
    /// chain), so that fronts meeting at equal distance stop in favour of
    /// the longest singular arcs' walls ([`longest_chains_first`]).
    LongestFirst,
    /// Increasing canonical order, each chain of singular edges starting
    /// late by a pseudo-random number of steps (0 to [`MAX_DELAY`]) drawn
    /// from this seed and the chain's position ([`Ignition::delay`]).
    Delayed(u64),
}

/// The longest start delay, in steps: hex layers, or for a parametrization
/// the typical length of a singular edge.
pub const MAX_DELAY: u64 = 3;

impl Ignition {
    /// True when sources are ignited in decreasing canonical order.
    pub fn is_reversed(self) -> bool {
        self == Ignition::Reverse
    }

    /// The start delay, in steps, of the chain of singular edges whose
    /// key (a canonical rank or a position, never an id) is `key`.
    pub fn delay(self, key: u64) -> u64 {
        match self {
            Ignition::Delayed(seed) => mix(seed, key) % (MAX_DELAY + 1),
            _ => 0,
        }
    }
}

/// Per edge of `edges` (vertex pairs), the smallest `key` of its chain:
/// edges are chained where a vertex has exactly two of them, so that a
/// singular arc starts all at once and its walls never race themselves.
pub fn chain_keys<K: Ord + Copy>(edges: &[[u32; 2]], key: impl Fn(usize) -> K) -> Vec<K> {
    let mut at: FxHashMap<u32, Vec<usize>> = FxHashMap::default();
    for (i, e) in edges.iter().enumerate() {
        for &v in e {
            at.entry(v).or_default().push(i);
        }
    }
    let mut parent: Vec<usize> = (0..edges.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for list in at.values() {
        if let [a, b] = list[..] {
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            parent[ra.max(rb)] = ra.min(rb);
        }
    }
    let mut best: Vec<Option<K>> = vec![None; edges.len()];
    for i in 0..edges.len() {
        let r = root(&mut parent, i);
        let k = key(i);
        if best[r].is_none_or(|b| k < b) {
            best[r] = Some(k);
        }
    }
    (0..edges.len())
        .map(|i| best[root(&mut parent, i)].expect("every root has a key"))
        .collect()
}

/// The order in which to take items whose chains are `chains` (per item,
/// its chain's key, from [`chain_keys`]): the chains with the most items
/// first, then by key, each chain's items in their given order.
pub fn longest_chains_first<K: Ord + Copy + std::hash::Hash>(chains: &[K]) -> Vec<usize> {
    let mut size: FxHashMap<K, usize> = FxHashMap::default();
    for &k in chains {
        *size.entry(k).or_default() += 1;
    }
    let mut order: Vec<usize> = (0..chains.len()).collect();
    order.sort_by_key(|&i| (std::cmp::Reverse(size[&chains[i]]), chains[i]));
    order
}

/// A queue of fronts by whole distance, first in first out among equals:
/// with every source at distance 0 it pops exactly as one FIFO queue does
/// (every push is one step farther than the entry that made it), and with
/// start delays the fronts still burn in order of distance.
pub struct Fronts<T> {
    buckets: Vec<VecDeque<T>>,
    at: usize,
}

impl<T> Default for Fronts<T> {
    fn default() -> Self {
        Fronts {
            buckets: Vec::new(),
            at: 0,
        }
    }
}

impl<T> Fronts<T> {
    /// Queue `item` at distance `d` (never nearer than the last popped).
    pub fn push(&mut self, d: u32, item: T) {
        let d = (d as usize).max(self.at);
        if self.buckets.len() <= d {
            self.buckets.resize_with(d + 1, VecDeque::new);
        }
        self.buckets[d].push_back(item);
    }

    /// The nearest item, the first queued among equals, with its distance.
    pub fn pop(&mut self) -> Option<(u32, T)> {
        while self.at < self.buckets.len() {
            if let Some(item) = self.buckets[self.at].pop_front() {
                return Some((self.at as u32, item));
            }
            self.at += 1;
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chains_join_at_vertices_of_two_edges_only() {
        // 0-1-2 is a chain; 3 edges meet at 5 (no chain through it).
        let edges = [[0, 1], [1, 2], [4, 5], [5, 6], [5, 7]];
        let keys = chain_keys(&edges, |i| [10, 3, 7, 2, 9][i]);
        assert_eq!(keys, vec![3, 3, 7, 2, 9]);
    }

    #[test]
    fn longest_chains_go_first_in_their_own_order() {
        // Chains keyed 3 (two items), 7 (three) and 2 (one).
        let chains = [3, 7, 2, 7, 3, 7];
        assert_eq!(longest_chains_first(&chains), vec![1, 3, 5, 0, 4, 2]);
    }

    #[test]
    fn fronts_pop_by_distance_then_insertion() {
        let mut q = Fronts::default();
        q.push(2, 'c');
        q.push(0, 'a');
        q.push(0, 'b');
        assert_eq!(q.pop(), Some((0, 'a')));
        q.push(1, 'd');
        assert_eq!(q.pop(), Some((0, 'b')));
        assert_eq!(q.pop(), Some((1, 'd')));
        assert_eq!(q.pop(), Some((2, 'c')));
        assert_eq!(q.pop(), None);
    }

    #[test]
    fn only_delayed_ignitions_delay() {
        assert_eq!(Ignition::Forward.delay(5), 0);
        assert_eq!(Ignition::Reverse.delay(5), 0);
        let d: Vec<u64> = (0..64).map(|k| Ignition::Delayed(1).delay(k)).collect();
        assert!(d.iter().all(|&x| x <= MAX_DELAY));
        assert!((0..=MAX_DELAY).all(|x| d.contains(&x)));
    }
}

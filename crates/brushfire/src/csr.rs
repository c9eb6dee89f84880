//! Compressed sparse rows: values grouped by a dense key, in input order.

/// Values grouped by key: row `k` holds the values given with key `k`, in
/// the order they were given.
pub(crate) struct Csr {
    start: Vec<u32>,
    values: Vec<u32>,
}

impl Csr {
    /// Group `(key, value)` pairs with keys below `keys`. The iterator is
    /// walked twice: once to count, once to fill.
    pub(crate) fn build(keys: usize, pairs: impl Iterator<Item = (usize, u32)> + Clone) -> Csr {
        let mut start = vec![0u32; keys + 1];
        for (k, _) in pairs.clone() {
            start[k + 1] += 1;
        }
        for i in 0..keys {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut values = vec![0u32; start[keys] as usize];
        for (k, v) in pairs {
            values[fill[k] as usize] = v;
            fill[k] += 1;
        }
        Csr { start, values }
    }

    /// The number of rows.
    pub(crate) fn rows(&self) -> usize {
        self.start.len() - 1
    }

    /// The values of row `k`.
    pub(crate) fn row(&self, k: usize) -> &[u32] {
        &self.values[self.start[k] as usize..self.start[k + 1] as usize]
    }
}

/// Slots grouped by key.
pub(crate) struct Groups<K> {
    /// The key of each group.
    pub keys: Vec<K>,
    /// The slots of each group, ascending.
    pub slots: Csr,
}

/// Group `(key, slot)` pairs by key. Groups are numbered in the order of
/// their smallest slot, so ids follow first appearance in the input.
pub(crate) fn group_by_key<K: Ord + Copy>(mut keyed: Vec<(K, u32)>) -> Groups<K> {
    keyed.sort_unstable();
    // (first slot, start, end) of each run of equal keys.
    let mut runs: Vec<(u32, usize, usize)> = Vec::new();
    let mut i = 0;
    while i < keyed.len() {
        let mut j = i + 1;
        while j < keyed.len() && keyed[j].0 == keyed[i].0 {
            j += 1;
        }
        runs.push((keyed[i].1, i, j));
        i = j;
    }
    runs.sort_unstable();
    let keys = runs.iter().map(|&(_, s, _)| keyed[s].0).collect();
    let pairs = runs
        .iter()
        .enumerate()
        .flat_map(|(g, &(_, s, e))| keyed[s..e].iter().map(move |k| (g, k.1)));
    Groups {
        keys,
        slots: Csr::build(runs.len(), pairs),
    }
}

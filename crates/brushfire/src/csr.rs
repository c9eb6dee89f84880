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

/// Group `(key, slot)` pairs by key, keys being sorted vertex tuples (the
/// smallest first) and slots distinct. Groups are numbered in the order of
/// their smallest slot, so ids follow first appearance in the input; each
/// group's slots are ascending.
///
/// Linear work: the pairs are bucketed by their key's first vertex
/// (a counting sort), only each bucket's few pairs are sorted, and groups
/// are numbered by one pass over the slots.
pub(crate) fn group_by_key<const N: usize>(keyed: Vec<([u32; N], u32)>) -> Groups<[u32; N]> {
    let buckets = keyed
        .iter()
        .map(|(k, _)| k[0] as usize + 1)
        .max()
        .unwrap_or(0);
    let mut start = vec![0u32; buckets + 1];
    for (k, _) in &keyed {
        start[k[0] as usize + 1] += 1;
    }
    for b in 0..buckets {
        start[b + 1] += start[b];
    }
    let mut fill = start.clone();
    let mut sorted = vec![([0u32; N], 0u32); keyed.len()];
    for pair in &keyed {
        let at = &mut fill[pair.0[0] as usize];
        sorted[*at as usize] = *pair;
        *at += 1;
    }
    drop(keyed);
    for b in 0..buckets {
        sorted[start[b] as usize..start[b + 1] as usize].sort_unstable();
    }
    // (start, end) of each run of equal keys; its first entry has the smallest slot.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut i = 0;
    while i < sorted.len() {
        let mut j = i + 1;
        while j < sorted.len() && sorted[j].0 == sorted[i].0 {
            j += 1;
        }
        runs.push((i, j));
        i = j;
    }
    let slot_space = sorted.iter().map(|p| p.1 as usize + 1).max().unwrap_or(0);
    let mut run_at_slot = vec![u32::MAX; slot_space];
    for (r, &(s, _)) in runs.iter().enumerate() {
        run_at_slot[sorted[s].1 as usize] = r as u32;
    }
    let order: Vec<(usize, usize)> = run_at_slot
        .iter()
        .filter(|&&r| r != u32::MAX)
        .map(|&r| runs[r as usize])
        .collect();
    drop(run_at_slot);
    let keys = order.iter().map(|&(s, _)| sorted[s].0).collect();
    let pairs = order
        .iter()
        .enumerate()
        .flat_map(|(g, &(s, e))| sorted[s..e].iter().map(move |k| (g, k.1)));
    Groups {
        keys,
        slots: Csr::build(order.len(), pairs),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_follow_first_appearance_with_slots_ascending() {
        let keyed = vec![
            ([3, 4], 0),
            ([1, 2], 1),
            ([3, 4], 2),
            ([0, 5], 3),
            ([1, 2], 4),
            ([1, 3], 5),
        ];
        let g = group_by_key(keyed);
        assert_eq!(g.keys, vec![[3, 4], [1, 2], [0, 5], [1, 3]]);
        let rows: Vec<&[u32]> = (0..g.slots.rows()).map(|r| g.slots.row(r)).collect();
        assert_eq!(rows, vec![&[0, 2][..], &[1, 4], &[3], &[5]]);
    }
}

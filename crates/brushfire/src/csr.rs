//! Compressed sparse rows: values grouped by a dense key, in input order.

/// Values grouped by key: row `k` holds the values given with key `k`, in
/// the order they were given.
pub(crate) struct Csr {
    start: Vec<u32>,
    values: Vec<u32>,
}

impl Csr {
    /// Group `(key, value)` pairs with keys below `keys`. The iterator is
    /// walked twice: once to count, once to fill. Kept out of line: inlined
    /// into a caller (once `topology::cells_at_vertices`) it ran 1.8 times
    /// the instructions.
    #[inline(never)]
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

    /// Rows from their starts (`rows + 1` ascending offsets into `values`,
    /// the first 0, the last `values.len()`).
    pub(crate) fn from_parts(start: Vec<u32>, values: Vec<u32>) -> Csr {
        debug_assert_eq!(start.first(), Some(&0));
        debug_assert_eq!(start.last().map(|&e| e as usize), Some(values.len()));
        Csr { start, values }
    }

    /// Every row's values, row after row.
    pub(crate) fn values(&self) -> &[u32] {
        &self.values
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

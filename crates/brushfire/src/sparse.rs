//! Compact per-element maps over a mesh's large index ranges (every facet,
//! edge or vertex) where few elements carry something: a bit per element,
//! and values only where the bit is set. A complex's wall per facet, arc per
//! edge and node per vertex are such maps; dense, they took 28 bytes per
//! hex in each complex.

use rayon::prelude::*;

/// Per index below `len`, one bit.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Bits {
    words: Vec<u64>,
    len: usize,
}

impl Bits {
    /// `len` bits, none set.
    pub fn zeros(len: usize) -> Bits {
        Bits {
            words: vec![0; len.div_ceil(64)],
            len,
        }
    }

    /// Set bit `i`.
    #[inline]
    pub fn set(&mut self, i: usize) {
        assert!(i < self.len, "bit {i} of {}", self.len);
        self.words[i / 64] |= 1 << (i % 64);
    }

    /// The bits of `flags`, in order.
    pub fn from_bools(flags: &[bool]) -> Bits {
        Bits {
            words: (flags.par_chunks(64))
                .map(|run| word_of(run.iter().copied()))
                .collect(),
            len: flags.len(),
        }
    }

    /// The number of bits.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Bit `i`.
    #[inline]
    pub fn get(&self, i: usize) -> bool {
        assert!(i < self.len, "bit {i} of {}", self.len);
        self.words[i / 64] >> (i % 64) & 1 == 1
    }

    /// Clear bit `i`.
    #[inline]
    pub fn clear(&mut self, i: usize) {
        assert!(i < self.len, "bit {i} of {}", self.len);
        self.words[i / 64] &= !(1 << (i % 64));
    }

    /// The indices of the bits set, ascending.
    pub fn ones(&self) -> impl Iterator<Item = usize> + '_ {
        let words = self.words.iter().enumerate();
        words.flat_map(|(w, &word)| {
            // The word, then the word without its lowest bit, while bits remain.
            let rest = std::iter::successors((word != 0).then_some(word), |&x| {
                let y = x & (x - 1);
                (y != 0).then_some(y)
            });
            rest.map(move |x| 64 * w + x.trailing_zeros() as usize)
        })
    }
}

/// The bits of up to 64 flags, the first lowest.
fn word_of(flags: impl Iterator<Item = bool>) -> u64 {
    flags.enumerate().fold(0, |w, (k, f)| w | u64::from(f) << k)
}

/// [`Bits`] that also count the bits set before any index: the number set
/// before each run of 64, and a population count within it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct RankedBits {
    bits: Bits,
    before: Vec<u32>,
}

impl RankedBits {
    /// The bits of `words` (64 a word, the first lowest), `len` of them.
    fn of_words(words: Vec<u64>, len: usize) -> RankedBits {
        let mut before = Vec::with_capacity(words.len());
        let mut count = 0u32;
        for w in &words {
            before.push(count);
            count += w.count_ones();
        }
        RankedBits {
            bits: Bits { words, len },
            before,
        }
    }

    /// The bits of `flags`, in order.
    pub fn from_bools(flags: &[bool]) -> RankedBits {
        let bits = Bits::from_bools(flags);
        RankedBits::of_words(bits.words, bits.len)
    }

    /// A copy of `bits`, counted.
    pub fn from_bits(bits: &Bits) -> RankedBits {
        RankedBits::of_words(bits.words.clone(), bits.len)
    }

    /// Bit `i`.
    #[inline]
    pub fn get(&self, i: usize) -> bool {
        self.bits.get(i)
    }

    /// The number of bits set.
    pub fn count(&self) -> usize {
        self.rank(self.bits.len)
    }

    /// The number of bits set before index `i` (`i` up to the length).
    #[inline]
    pub fn rank(&self, i: usize) -> usize {
        assert!(i <= self.bits.len, "rank {i} of {}", self.bits.len);
        let (w, b) = (i / 64, i % 64);
        match self.before.get(w) {
            Some(&before) => {
                let below = self.bits.words[w] & ((1u64 << b) - 1);
                before as usize + below.count_ones() as usize
            }
            // `i` is the length, at a word boundary.
            None => self.before.last().map_or(0, |&n| {
                n as usize + self.bits.words[w - 1].count_ones() as usize
            }),
        }
    }
}

/// Per index below `len`, an optional value, stored only where there is
/// one: which indices have one ([`RankedBits`]) and the values in index
/// order. Reading one is a bit test and a population count.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Sparse<T> {
    present: RankedBits,
    values: Vec<T>,
}

impl<T: Copy + Send + Sync> Sparse<T> {
    /// The map of a dense one.
    pub fn from_dense(dense: &[Option<T>]) -> Sparse<T> {
        let words: Vec<u64> = dense
            .par_chunks(64)
            .map(|run| word_of(run.iter().map(Option::is_some)))
            .collect();
        Sparse {
            present: RankedBits::of_words(words, dense.len()),
            values: dense.iter().flatten().copied().collect(),
        }
    }

    /// The map with a value at each index `present` sets: `values`, in
    /// index order.
    pub fn from_parts(present: RankedBits, values: Vec<T>) -> Sparse<T> {
        assert_eq!(present.count(), values.len(), "one value per index set");
        Sparse { present, values }
    }

    /// The number of indices (with a value or not).
    pub fn len(&self) -> usize {
        self.present.bits.len
    }

    /// The value at index `i`, if any.
    #[inline]
    pub fn get(&self, i: usize) -> Option<T> {
        self.present
            .get(i)
            .then(|| self.values[self.present.rank(i)])
    }

    /// The indices with a value, ascending, with their values.
    pub fn iter(&self) -> impl Iterator<Item = (usize, T)> + '_ {
        self.present.bits.ones().zip(self.values.iter().copied())
    }

    /// Set the value at index `i` (by rebuilding the map: for tests that
    /// break a complex on purpose).
    #[cfg(test)]
    pub fn set(&mut self, i: usize, value: Option<T>) {
        let mut dense: Vec<Option<T>> = (0..self.len()).map(|j| self.get(j)).collect();
        dense[i] = value;
        *self = Sparse::from_dense(&dense);
    }
}

#[cfg(test)]
mod tests {
    use super::{Bits, RankedBits, Sparse};

    /// Every index reads back what the dense map held, across word
    /// boundaries and in a last, partial word.
    #[test]
    fn reads_back_the_dense_map() {
        for len in [0, 1, 63, 64, 65, 200, 1000] {
            let dense: Vec<Option<u32>> = (0..len)
                .map(|i: u32| (i % 3 == 0 || i % 64 == 63).then_some(i * 7))
                .collect();
            let sparse = Sparse::from_dense(&dense);
            assert_eq!(sparse.len(), dense.len());
            for (i, &d) in dense.iter().enumerate() {
                assert_eq!(sparse.get(i), d, "index {i} of {len}");
            }
            let listed: Vec<(usize, u32)> = sparse.iter().collect();
            let expected: Vec<(usize, u32)> = (dense.iter().enumerate())
                .filter_map(|(i, d)| d.map(|d| (i, d)))
                .collect();
            assert_eq!(listed, expected);
            let flags: Vec<bool> = dense.iter().map(Option::is_some).collect();
            let bits = Bits::from_bools(&flags);
            assert!((0..len as usize).all(|i| bits.get(i) == flags[i]));
            let ranked = RankedBits::from_bools(&flags);
            for i in 0..=flags.len() {
                let set = flags[..i].iter().filter(|&&f| f).count();
                assert_eq!(ranked.rank(i), set, "rank {i} of {len}");
            }
            assert_eq!(ranked.count(), listed.len());
            let mut set = Bits::zeros(flags.len());
            (0..flags.len()).for_each(|i| set.set(i));
            (0..flags.len())
                .filter(|&i| !flags[i])
                .for_each(|i| set.clear(i));
            assert_eq!(set, bits);
            assert_eq!(RankedBits::from_bits(&bits), ranked);
            let ones: Vec<usize> = bits.ones().collect();
            assert_eq!(
                ones,
                (0..flags.len()).filter(|&i| flags[i]).collect::<Vec<_>>()
            );
            let values = expected.iter().map(|&(_, v)| v).collect();
            assert_eq!(Sparse::from_parts(ranked, values), sparse);
        }
    }

    #[test]
    fn set_changes_one_index() {
        let mut sparse = Sparse::from_dense(&[Some(1u32), None, Some(3)]);
        sparse.set(1, Some(2));
        sparse.set(0, None);
        assert_eq!(
            (0..3).map(|i| sparse.get(i)).collect::<Vec<_>>(),
            [None, Some(2), Some(3)]
        );
    }

    #[test]
    #[should_panic(expected = "bit 3 of 3")]
    fn refuses_an_index_out_of_range() {
        Sparse::from_dense(&[Some(1u32), None, None]).get(3);
    }
}

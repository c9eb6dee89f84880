//! Linked lists over flat arrays that join in constant time: the retraction
//! game's block faces (lists of wall sides) and each wall's arcs. A game
//! starts from a copy of a few flat arrays instead of one allocation per
//! list, and merging two blocks or two walls moves whole lists at once.

/// No entry: the end of a list, or an empty list's head.
const END: u32 = u32::MAX;

/// Lists of entries `0..n`, each entry in at most one list.
#[derive(Debug, Default)]
pub(super) struct Lists {
    next: Vec<u32>,
    head: Vec<u32>,
    tail: Vec<u32>,
    len: Vec<u32>,
}

impl Clone for Lists {
    fn clone(&self) -> Lists {
        Lists {
            next: self.next.clone(),
            head: self.head.clone(),
            tail: self.tail.clone(),
            len: self.len.clone(),
        }
    }

    /// A copy of `source` in this one's memory (a game restarting).
    fn clone_from(&mut self, source: &Lists) {
        self.next.clone_from(&source.next);
        self.head.clone_from(&source.head);
        self.tail.clone_from(&source.tail);
        self.len.clone_from(&source.len);
    }
}

impl Lists {
    /// `starts.len() - 1` lists, list `i` holding the entries
    /// `starts[i]..starts[i + 1]` in order.
    pub(super) fn from_ranges(starts: &[u32]) -> Lists {
        let lists = starts.len().saturating_sub(1);
        let entries = starts.last().copied().unwrap_or(0);
        let mut next: Vec<u32> = (1..=entries).collect();
        let (mut head, mut tail, mut len) = (vec![END; lists], vec![END; lists], vec![0; lists]);
        for i in 0..lists {
            let (a, b) = (starts[i], starts[i + 1]);
            if a < b {
                head[i] = a;
                tail[i] = b - 1;
                next[(b - 1) as usize] = END;
                len[i] = b - a;
            }
        }
        Lists {
            next,
            head,
            tail,
            len,
        }
    }

    /// How many entries list `i` holds.
    pub(super) fn len(&self, i: usize) -> usize {
        self.len[i] as usize
    }

    /// The first entry of list `i`.
    pub(super) fn first(&self, i: usize) -> Option<usize> {
        (self.head[i] != END).then_some(self.head[i] as usize)
    }

    /// The entries of list `i`, in order.
    pub(super) fn iter(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        self.chain(self.first(i))
    }

    /// The entries from `entry` on, following the links (of a list, or of
    /// one taken off with [`Lists::take`]).
    pub(super) fn chain(&self, entry: Option<usize>) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(entry, |&e| self.next(e))
    }

    /// The entry after `entry`, in its list or taken chain.
    pub(super) fn next(&self, entry: usize) -> Option<usize> {
        let n = self.next[entry];
        (n != END).then_some(n as usize)
    }

    /// Empty list `i`, returning its first entry: its entries stay linked to
    /// each other (see [`Lists::chain`]) and belong to no list.
    pub(super) fn take(&mut self, i: usize) -> Option<usize> {
        let first = self.first(i);
        self.head[i] = END;
        self.tail[i] = END;
        self.len[i] = 0;
        first
    }

    /// Move every entry of list `from` to the end of list `to`, in order.
    pub(super) fn append(&mut self, to: usize, from: usize) {
        if to == from || self.head[from] == END {
            return;
        }
        if self.head[to] == END {
            self.head[to] = self.head[from];
        } else {
            self.next[self.tail[to] as usize] = self.head[from];
        }
        self.tail[to] = self.tail[from];
        self.len[to] += self.len[from];
        self.take(from);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_take_and_append_in_order() {
        let mut l = Lists::from_ranges(&[0, 2, 2, 5]);
        assert_eq!(l.iter(0).collect::<Vec<_>>(), [0, 1]);
        assert_eq!(l.len(1), 0);
        assert_eq!(l.first(1), None);
        l.append(1, 2);
        assert_eq!(
            (l.iter(1).collect::<Vec<_>>(), l.len(2)),
            (vec![2, 3, 4], 0)
        );
        l.append(1, 0);
        assert_eq!(l.iter(1).collect::<Vec<_>>(), [2, 3, 4, 0, 1]);
        assert_eq!(l.len(1), 5);
        let taken = l.take(1);
        assert_eq!(l.chain(taken).collect::<Vec<_>>(), [2, 3, 4, 0, 1]);
        assert_eq!((l.len(1), l.first(1)), (0, None));
        l.append(1, 1);
        l.append(0, 2);
        assert_eq!(l.iter(0).count(), 0);
    }
}

//! Sparse serial construction's rule, whatever the cells (paper Sec. 4.2
//! remark, supplement part A; the design notes' §3.2): the fire sources
//! around a singular edge, taken one at a time, and which of them are needed
//! to keep every sector at the edge at 180° or less.

/// What a sparse serial fire did with its sources (a singular edge and a
/// half-plane, or an inner facet, at it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SerialCount {
    /// Sources in all.
    pub sources: usize,
    /// Sources traced.
    pub traced: usize,
    /// Sources skipped as not necessary.
    pub skipped: usize,
    /// Sources already burnt by an earlier fire when their turn came.
    pub burnt: usize,
}

impl SerialCount {
    /// A source's turn, counted: true when it is to be traced, i.e. not
    /// `burnt` already and `necessary` (asked only when not burnt).
    pub fn take(&mut self, burnt: bool, necessary: impl FnOnce() -> bool) -> bool {
        self.sources += 1;
        if burnt {
            self.burnt += 1;
            false
        } else if necessary() {
            self.traced += 1;
            true
        } else {
            self.skipped += 1;
            false
        }
    }
}

/// `necessary(f_i)` over the `n` sources around a singular edge in cyclic
/// order (§3.2), `burnt(j)` telling whether the `j`-th is burnt. Around a
/// boundary edge (`open`) the sequence is linear, its two ends the boundary
/// (which the caller reports burnt) and anything beyond them counting as
/// burnt. True iff both neighbours are unburnt, or one neighbour is burnt and
/// the source two steps the other way is burnt while the neighbour between is
/// not. Small valences overlap cyclically (at valence 3, `f_{+2} = f_{−1}`).
pub fn necessary(n: usize, open: bool, i: usize, burnt: impl Fn(usize) -> bool) -> bool {
    let n = n as isize;
    let b = |k: isize| {
        let j = i as isize + k;
        if open && (j < 0 || j >= n) {
            return true;
        }
        burnt(j.rem_euclid(n) as usize)
    };
    (!b(-1) && !b(1)) || (b(-1) && b(2) && !b(1)) || (b(1) && b(-2) && !b(-1))
}

/// The order in which to take the `n` sources around an edge, as indices
/// into their cyclic sequence (around a boundary edge, `open`, the first and
/// the last are the boundary and are left out): from the source of lowest
/// `key` towards its neighbour of lower key, or from the end whose source has
/// the lower key. With keys that follow positions or canonical ranks, the
/// order does not depend on the numbering (nor on where a fan starts).
pub fn source_order<K: Ord>(n: usize, open: bool, key: impl Fn(usize) -> K) -> Vec<usize> {
    if open {
        let mut inner: Vec<usize> = (1..n.saturating_sub(1)).collect();
        if n > 3 && key(n - 2) < key(1) {
            inner.reverse();
        }
        return inner;
    }
    let Some(first) = (0..n).min_by_key(|&i| key(i)) else {
        return Vec::new();
    };
    let forward = n < 3 || key((first + 1) % n) < key((first + n - 1) % n);
    (0..n)
        .map(|k| (if forward { first + k } else { first + n - k }) % n)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn burnt(set: &'static [usize]) -> impl Fn(usize) -> bool {
        move |j| set.contains(&j)
    }

    #[test]
    fn the_rule_on_hand_cases() {
        // Valence 5, closed.
        assert!(necessary(5, false, 0, burnt(&[])));
        assert!(!necessary(5, false, 1, burnt(&[0])));
        assert!(necessary(5, false, 1, burnt(&[0, 3])));
        assert!(!necessary(5, false, 4, burnt(&[0, 3])));
        // Valence 3: skipped only between two burnt ones.
        assert!(necessary(3, false, 1, burnt(&[0])));
        assert!(!necessary(3, false, 2, burnt(&[0, 1])));
        // A boundary fan: s, f1, f2, s (a 270° edge).
        assert!(necessary(4, true, 1, burnt(&[0, 3])));
        assert!(!necessary(4, true, 2, burnt(&[0, 1, 3])));
    }

    #[test]
    fn sources_go_from_the_lowest_key_towards_its_lower_neighbour() {
        assert_eq!(
            source_order(5, false, |i| [3, 1, 4, 0, 2][i]),
            [3, 4, 0, 1, 2]
        );
        assert_eq!(
            source_order(5, false, |i| [3, 1, 4, 0, 5][i]),
            [3, 2, 1, 0, 4]
        );
        // Boundary, three sources, boundary: from the end of lower key.
        assert_eq!(source_order(5, true, |i| [0, 7, 5, 6, 0][i]), [3, 2, 1]);
        assert_eq!(source_order(5, true, |i| [0, 5, 7, 6, 0][i]), [1, 2, 3]);
        assert!(source_order(2, true, |i| i).is_empty());
    }

    #[test]
    fn counts_add_up() {
        let mut c = SerialCount::default();
        assert!(!c.take(true, || unreachable!("a burnt source is not asked")));
        assert!(c.take(false, || true));
        assert!(!c.take(false, || false));
        assert_eq!(
            c,
            SerialCount {
                sources: 3,
                traced: 1,
                skipped: 1,
                burnt: 1
            }
        );
    }
}

//! The transitions across a tet mesh's facets, stored compactly. Most
//! facets join two tets of one chart (the identity) and the others share
//! a few distinct maps, so each facet keeps only an index into a table of
//! the distinct pairs (4 bytes a facet instead of two transitions' 160).

use rustc_hash::FxHashMap;

use crate::frame::Transition;

/// Per facet, the transition from its first cell's chart to its second's
/// and back.
#[derive(Clone, Debug, Default)]
pub(crate) struct FacetTransitions {
    /// Per facet, the index of its pair in `pairs`.
    of: Vec<u32>,
    /// The distinct pairs; the first is the identity both ways.
    pairs: Vec<[Transition; 2]>,
}

impl FacetTransitions {
    /// One pair per facet, in facet order (`None` for the identity).
    pub(crate) fn new(per_facet: impl ExactSizeIterator<Item = Option<[Transition; 2]>>) -> Self {
        let identity = [Transition::identity(), Transition::identity()];
        let mut index: FxHashMap<[Transition; 2], u32> = FxHashMap::default();
        index.insert(identity.clone(), 0);
        let mut pairs = vec![identity];
        let mut of = Vec::with_capacity(per_facet.len());
        for pair in per_facet {
            of.push(match pair {
                None => 0,
                Some(pair) => *index.entry(pair).or_insert_with_key(|pair| {
                    pairs.push(pair.clone());
                    u32::try_from(pairs.len() - 1).expect("fewer pairs than facets")
                }),
            });
        }
        FacetTransitions { of, pairs }
    }

    /// Per facet in order, its transition from its first cell's chart.
    pub(crate) fn first_sides(&self) -> impl Iterator<Item = &Transition> {
        self.of.iter().map(|&i| &self.pairs[i as usize][0])
    }

    /// Facet `f`'s transition from the chart of its side `side` (0 for its
    /// first cell) to the other side's.
    pub(crate) fn get(&self, f: usize, side: usize) -> &Transition {
        &self.pairs[self.of[f] as usize][side]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;
    use crate::frame::Rotation;

    #[test]
    fn equal_pairs_are_stored_once_and_read_back_per_facet() {
        let half = Rational::new(1, 2).unwrap();
        let r = Rotation::all().nth(5).unwrap();
        let t = Transition::new(r, [half.clone(), Rational::ZERO, -&half]);
        let pair = [t.clone(), t.inverse()];
        let identity = [Transition::identity(), Transition::identity()];
        let per_facet = vec![
            None,
            Some(pair.clone()),
            Some(identity.clone()),
            Some(pair.clone()),
        ];
        let stored = FacetTransitions::new(per_facet.into_iter());
        assert_eq!(stored.pairs.len(), 2);
        assert_eq!(stored.of, [0, 1, 0, 1]);
        for f in [1, 3] {
            assert_eq!(stored.get(f, 0), &t);
            assert_eq!(stored.get(f, 1), &t.inverse());
        }
        assert!(stored.get(2, 1).is_identity());
        let firsts: Vec<&Transition> = stored.first_sides().collect();
        assert_eq!(firsts, [&identity[0], &t, &identity[0], &t]);
    }
}

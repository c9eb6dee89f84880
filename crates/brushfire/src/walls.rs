//! The burnt facets left by a fire: the stage between a fire and discovery.

use crate::cells::CellMesh;
use std::borrow::Cow;
use std::sync::Arc;

use crate::exact::Rational;
use crate::ids::FacetId;
use crate::sparse::{Bits, RankedBits, Sparse};

/// Which facets are walls, and for each wall facet its parametric distance
/// from the fire's origin (used to order reduction, farthest first).
#[derive(Clone, Debug, PartialEq)]
pub struct Walls {
    tagged: Bits,
    /// Feature facets: walls before any fire, never removed (empty until
    /// one is marked).
    feature: Vec<bool>,
    /// Shared by the copies the reductions make (which only untag facets),
    /// so that a copy costs a byte a facet, not five.
    distance: Arc<Distances>,
    /// Facets a torus cut tagged (empty until one does).
    cut: Vec<bool>,
    burnt: usize,
}

impl Walls {
    /// No facet tagged, on a mesh with `facets` facets.
    pub fn new(facets: usize) -> Walls {
        Walls {
            tagged: Bits::zeros(facets),
            feature: Vec::new(),
            distance: Arc::new(Distances::Short(vec![0; facets])),
            cut: Vec::new(),
            burnt: 0,
        }
    }

    /// Tag `f` as burnt by the fire at `distance`.
    pub fn burn(&mut self, f: FacetId, distance: Rational) {
        if !self.tagged.get(f.index()) {
            self.tagged.set(f.index());
            Arc::make_mut(&mut self.distance).set(f.index(), distance);
            self.burnt += 1;
        }
    }

    /// Tag `f` as a feature facet (a wall at distance zero that stays).
    pub fn mark_feature(&mut self, f: FacetId) {
        self.tagged.set(f.index());
        if self.feature.is_empty() {
            self.feature = vec![false; self.tagged.len()];
        }
        self.feature[f.index()] = true;
    }

    /// Tag `f` as burnt by a torus cut (at distance zero).
    pub fn burn_cut(&mut self, f: FacetId) {
        self.burn(f, Rational::ZERO);
        if self.cut.is_empty() {
            self.cut = vec![false; self.tagged.len()];
        }
        self.cut[f.index()] = true;
    }

    /// Per facet, true when a torus cut tagged it (empty when none did).
    pub fn cut_facets(&self) -> &[bool] {
        &self.cut
    }

    /// True when `f` is a feature facet.
    pub fn is_feature(&self, f: FacetId) -> bool {
        self.feature.get(f.index()).copied().unwrap_or(false)
    }

    /// Tag every boundary facet of `mesh` as a wall (distance zero); these do
    /// not count as burnt.
    pub fn tag_boundary<M: CellMesh>(&mut self, mesh: &M) {
        for f in 0..mesh.facet_count() {
            let f = FacetId::new(f);
            if mesh.facet_half_facets(f)[1].is_none() {
                self.tagged.set(f.index());
            }
        }
    }

    /// Remove a facet from the walls (used when walls are retracted).
    pub fn untag(&mut self, f: FacetId) {
        self.tagged.clear(f.index());
    }

    /// True when `f` is a wall facet.
    #[inline]
    pub fn is_tagged(&self, f: FacetId) -> bool {
        self.tagged.get(f.index())
    }

    /// Per facet, whether it is a wall facet.
    pub(crate) fn tagged(&self) -> &Bits {
        &self.tagged
    }

    /// Keep whole distances only where a facet is tagged now (once the fire
    /// and its torus cuts are done): a few bytes per wall facet instead of
    /// four per facet. The distances read the same at every facet.
    pub(crate) fn compact(&mut self) {
        if matches!(*self.distance, Distances::Short(_) | Distances::Whole(_)) {
            let d = &*self.distance;
            let values = (self.tagged.ones())
                .map(|f| d.whole(f).expect("whole distances"))
                .collect();
            let present = RankedBits::from_bits(&self.tagged);
            self.distance = Arc::new(Distances::Sparse(Sparse::from_parts(present, values)));
        }
    }

    /// The distance recorded for a wall facet.
    pub fn distance(&self, f: FacetId) -> Cow<'_, Rational> {
        match &*self.distance {
            Distances::Exact(d) => Cow::Borrowed(&d[f.index()]),
            whole => Cow::Owned(Rational::from_int(i64::from(
                whole.whole(f.index()).expect("whole distances"),
            ))),
        }
    }

    /// The number of facets the fire burnt (boundary facets excluded).
    pub fn burnt_count(&self) -> usize {
        self.burnt
    }
}

/// Per facet, the distance a fire reached it at: whole numbers in 2 bytes,
/// then 4, while every distance is one (a hex fire's), exact rationals from
/// the first that is not; whole numbers at some facets only, zero
/// elsewhere, once [`Walls::compact`] has run.
#[derive(Clone, Debug)]
enum Distances {
    Short(Vec<u16>),
    Whole(Vec<u32>),
    Exact(Vec<Rational>),
    Sparse(Sparse<u32>),
}

impl Distances {
    /// The whole distance at facet `f`, unless they are exact.
    fn whole(&self, f: usize) -> Option<u32> {
        match self {
            Distances::Short(d) => Some(u32::from(d[f])),
            Distances::Whole(d) => Some(d[f]),
            Distances::Sparse(d) => Some(d.get(f).unwrap_or(0)),
            Distances::Exact(_) => None,
        }
    }

    fn len(&self) -> usize {
        match self {
            Distances::Short(d) => d.len(),
            Distances::Whole(d) => d.len(),
            Distances::Sparse(d) => d.len(),
            Distances::Exact(d) => d.len(),
        }
    }

    fn set(&mut self, f: usize, x: Rational) {
        if let Distances::Sparse(d) = self {
            let mut whole = vec![0; d.len()];
            for (i, w) in d.iter() {
                whole[i] = w;
            }
            *self = Distances::Whole(whole);
        }
        if let Distances::Short(d) = self {
            if let Some(w) = x.to_i64().and_then(|w| u16::try_from(w).ok()) {
                d[f] = w;
                return;
            }
            *self = Distances::Whole(d.iter().map(|&w| u32::from(w)).collect());
        }
        if let Distances::Whole(d) = self {
            if let Some(w) = x.to_i64().and_then(|w| u32::try_from(w).ok()) {
                d[f] = w;
                return;
            }
            let exact = d
                .iter()
                .map(|&w| Rational::from_int(i64::from(w)))
                .collect();
            *self = Distances::Exact(exact);
        }
        if let Distances::Exact(d) = self {
            d[f] = x;
        }
    }
}

/// Equal when every facet's distance is: a compacted map equals the full one
/// it was made from.
impl PartialEq for Distances {
    fn eq(&self, other: &Distances) -> bool {
        match (self, other) {
            (Distances::Exact(a), Distances::Exact(b)) => a == b,
            (Distances::Exact(_), _) | (_, Distances::Exact(_)) => false,
            (Distances::Short(a), Distances::Short(b)) => a == b,
            (Distances::Whole(a), Distances::Whole(b)) => a == b,
            _ => {
                self.len() == other.len()
                    && (0..self.len()).all(|f| self.whole(f) == other.whole(f))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Walls;
    use crate::exact::Rational;
    use crate::ids::FacetId;

    /// Distances read back the same through every representation: two
    /// bytes, four (past 65535), exact (a fraction), and compacted; a
    /// compacted copy equals the walls it was made from, and a later burn
    /// still lands.
    #[test]
    fn distances_read_back_in_every_representation() {
        let burnt = [(3, Rational::from_int(7)), (64, Rational::from_int(70_000))];
        let mut walls = Walls::new(200);
        for (f, d) in &burnt {
            walls.burn(FacetId::new(*f), d.clone());
        }
        let reads = |w: &Walls| -> Vec<Rational> {
            (0..200)
                .map(|f| w.distance(FacetId::new(f)).into_owned())
                .collect()
        };
        let full = reads(&walls);
        assert_eq!(full[3], Rational::from_int(7));
        assert_eq!(full[64], Rational::from_int(70_000));
        assert!(full
            .iter()
            .enumerate()
            .all(|(f, d)| f == 3 || f == 64 || *d == Rational::ZERO));
        let mut compact = walls.clone();
        compact.compact();
        assert_eq!(reads(&compact), full);
        assert_eq!(compact, walls);
        assert_eq!(walls, compact);
        compact.burn(FacetId::new(100), Rational::from_int(5));
        assert_eq!(*compact.distance(FacetId::new(100)), Rational::from_int(5));
        assert_eq!(
            *compact.distance(FacetId::new(64)),
            Rational::from_int(70_000)
        );
        assert!(compact != walls);
        let half = Rational::new(1, 2).expect("a fraction");
        compact.burn(FacetId::new(101), half.clone());
        assert_eq!(*compact.distance(FacetId::new(101)), half);
        assert_eq!(*compact.distance(FacetId::new(3)), Rational::from_int(7));
    }
}

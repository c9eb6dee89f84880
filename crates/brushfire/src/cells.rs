//! The contract between a cell mesh and the mesh-independent stages
//! (discovery, reduction, validation, output).
//!
//! A [`CellMesh`] is a conforming mesh of cells (hexahedra or tetrahedra)
//! with a chart per cell: exact parameters for each corner, and exact chart
//! transitions across interior facets. Everything the complex needs from a
//! mesh goes through this trait, so the same code serves both kinds of input.

use std::borrow::Cow;

use rayon::prelude::*;

use crate::exact::{Fraction, Rational};
use crate::frame::{Dir, GridTransition, Transition};
use crate::ids::{CellId, EdgeId, FacetId, HalfFacetId, VertexId};

/// Widens the box `[lo, hi]` (both `None` while it is empty) to hold `p`.
pub fn widen_box(
    lo: &mut Option<[Rational; 3]>,
    hi: &mut Option<[Rational; 3]>,
    p: &[Rational; 3],
) {
    let (l, h) = (
        lo.get_or_insert_with(|| p.clone()),
        hi.get_or_insert_with(|| p.clone()),
    );
    for i in 0..3 {
        if p[i] < l[i] {
            l[i] = p[i].clone();
        }
        if p[i] > h[i] {
            h[i] = p[i].clone();
        }
    }
}

/// The facets and cells around an edge, in cyclic order.
///
/// `facets[i]` is the facet before `cells[i]` and `facets[(i + 1) % n]` the
/// one after it, turning counter-clockwise about the edge's direction from
/// its first to its second vertex. At an interior edge there are as many
/// facets as cells; at a boundary edge one more, and the first and last
/// facets are boundary facets.
#[derive(Clone, Copy, Debug)]
pub struct EdgeFan<'a> {
    /// Facets around the edge.
    pub facets: &'a [FacetId],
    /// Cells around the edge.
    pub cells: &'a [CellId],
}

impl EdgeFan<'_> {
    /// True for a boundary edge.
    pub fn is_boundary(&self) -> bool {
        self.facets.len() > self.cells.len()
    }

    /// The sectors between the facets at consecutive positions `tagged`
    /// (increasing) of this fan: (first cell, cell count) each. For a
    /// boundary fan, the gap outside the mesh is no sector.
    pub fn sectors<'t>(&self, tagged: &'t [usize]) -> impl Iterator<Item = (usize, usize)> + 't {
        let (n, boundary) = (self.cells.len(), self.is_boundary());
        let count = if boundary {
            tagged.len().saturating_sub(1)
        } else {
            tagged.len()
        };
        (0..count).map(move |i| {
            let (a, b) = (tagged[i], tagged[(i + 1) % tagged.len()]);
            if boundary {
                (a, b - a)
            } else {
                (a, (b + n - a - 1) % n + 1)
            }
        })
    }
}

/// A facet's parametric area as a mesh gives it: a whole number (a hex
/// mesh's unit squares), or an unreduced fraction over its corners'
/// denominators (a tet mesh's), so that a wall's sum reduces once.
#[derive(Clone, Debug)]
pub enum FacetArea {
    /// A whole number.
    Whole(i64),
    /// An exact value, not reduced.
    Fraction(Fraction),
}

/// The four vertices or edges of a quadrilateral facet, made on the fly
/// from its first cell rather than stored (a hex mesh's facets).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quad<T>(pub [T; 4]);

impl<T> std::ops::Deref for Quad<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.0
    }
}

/// A cell mesh with a parametrization, as seen by the mesh-independent stages.
pub trait CellMesh: Sync {
    /// Facets per cell: 6 for hexahedra, 4 for tetrahedra.
    const FACETS_PER_CELL: usize;
    /// Corners per cell: 8 or 4.
    const CORNERS_PER_CELL: usize;
    /// A short name of the cell kind ("hex", "tet").
    const KIND: &'static str;
    /// A facet's vertices as [`CellMesh::facet_vertices`] gives them: stored
    /// (a slice) or derived (a [`Quad`]).
    type FacetVertices<'a>: std::ops::Deref<Target = [VertexId]>
    where
        Self: 'a;
    /// A facet's edges as [`CellMesh::facet_edges`] gives them.
    type FacetEdges<'a>: std::ops::Deref<Target = [EdgeId]>
    where
        Self: 'a;

    /// Number of cells.
    fn cell_count(&self) -> usize;
    /// Number of facets.
    fn facet_count(&self) -> usize;
    /// Number of edges.
    fn edge_count(&self) -> usize;
    /// Number of vertices.
    fn vertex_count(&self) -> usize;

    /// The vertices of a cell, in its local corner order.
    fn cell_vertices(&self, c: CellId) -> &[VertexId];
    /// The facets of a cell, in its local facet order.
    fn cell_facets(&self, c: CellId) -> &[FacetId];
    /// The edges of a cell, in its local edge order.
    fn cell_edges(&self, c: CellId) -> &[EdgeId];
    /// The corners (local indices) of a local edge.
    fn local_edge_corners(&self, local: usize) -> [usize; 2];
    /// The corners (local indices) of a local facet.
    fn local_facet_corners(&self, local: usize) -> &'static [usize];

    /// The half-facet of `c` with local index `local`.
    fn half_facet(&self, c: CellId, local: usize) -> HalfFacetId {
        HalfFacetId::new(c.index() * Self::FACETS_PER_CELL + local)
    }
    /// The cell of a half-facet.
    fn half_facet_cell(&self, h: HalfFacetId) -> CellId {
        CellId::new(h.index() / Self::FACETS_PER_CELL)
    }
    /// The local facet index of a half-facet within its cell.
    fn half_facet_local(&self, h: HalfFacetId) -> usize {
        h.index() % Self::FACETS_PER_CELL
    }
    /// The facet of a half-facet.
    fn half_facet_facet(&self, h: HalfFacetId) -> FacetId {
        self.cell_facets(self.half_facet_cell(h))[self.half_facet_local(h)]
    }
    /// The one or two half-facets of a facet; the second is `None` on the boundary.
    fn facet_half_facets(&self, f: FacetId) -> [Option<HalfFacetId>; 2];
    /// The half-facet of `f` on the side of cell `c`.
    fn half_facet_of(&self, f: FacetId, c: CellId) -> HalfFacetId {
        let [a, b] = self.facet_half_facets(f);
        match (a, b) {
            (Some(a), _) if self.half_facet_cell(a) == c => a,
            (_, Some(b)) if self.half_facet_cell(b) == c => b,
            _ => panic!("cell {c} is not incident to facet {f}"),
        }
    }
    /// The vertices of a facet, in cyclic order as its first cell sees them.
    fn facet_vertices(&self, f: FacetId) -> Self::FacetVertices<'_>;
    /// The edges of a facet.
    fn facet_edges(&self, f: FacetId) -> Self::FacetEdges<'_>;
    /// The two vertices of an edge, lower id first.
    fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2];
    /// The fan around an edge.
    fn edge_fan(&self, e: EdgeId) -> EdgeFan<'_>;
    /// True for a singular edge (interior with other than 360°, boundary with
    /// other than 180° of parametric angle around it).
    fn is_singular(&self, e: EdgeId) -> bool;
    /// True for a feature edge: an arc of every complex, whose walls stay.
    fn is_feature_edge(&self, _e: EdgeId) -> bool {
        false
    }
    /// True for a feature vertex: walls through it stay.
    fn is_feature_vertex(&self, _v: VertexId) -> bool {
        false
    }
    /// A vertex's position in space.
    fn position(&self, v: VertexId) -> [f64; 3];

    /// The transition from the chart of `h`'s cell to the chart of the cell
    /// on the other side of its facet. Not defined for boundary half-facets.
    fn transition(&self, h: HalfFacetId) -> Cow<'_, Transition>;
    /// True when every chart of the mesh is integral (a hex mesh's unit
    /// cubes): [`CellMesh::grid_transition`] and
    /// [`CellMesh::grid_corner_param`] then answer, and discovery develops
    /// blocks in machine integers.
    const GRID_CHARTS: bool = false;
    /// [`CellMesh::transition`] with an integer shift, when
    /// [`CellMesh::GRID_CHARTS`]; `None` otherwise.
    fn grid_transition(&self, _h: HalfFacetId) -> Option<GridTransition> {
        None
    }
    /// [`CellMesh::corner_param`] in integers, when
    /// [`CellMesh::GRID_CHARTS`]; `None` otherwise.
    fn grid_corner_param(&self, _c: CellId, _local_corner: usize) -> Option<[i32; 3]> {
        None
    }
    /// The parameters of a cell's corner, in the cell's chart.
    fn corner_param(&self, c: CellId, local_corner: usize) -> Cow<'_, [Rational; 3]>;
    /// [`CellMesh::corner_param`] rounded to doubles, for filters.
    fn corner_param_f64(&self, c: CellId, local_corner: usize) -> [f64; 3] {
        self.corner_param(c, local_corner)
            .each_ref()
            .map(Rational::to_f64)
    }
    /// The smallest box containing a cell in its own chart: `[low, high]`.
    fn cell_box(&self, c: CellId) -> Cow<'_, [[Rational; 3]; 2]> {
        let mut lo = self.corner_param(c, 0).into_owned();
        let mut hi = lo.clone();
        for k in 1..Self::CORNERS_PER_CELL {
            let p = self.corner_param(c, k);
            for i in 0..3 {
                if p[i] < lo[i] {
                    lo[i] = p[i].clone();
                }
                if p[i] > hi[i] {
                    hi[i] = p[i].clone();
                }
            }
        }
        Cow::Owned([lo, hi])
    }
    /// The outward normal of a half-facet in its cell's chart, when the
    /// facet is aligned with an iso-plane.
    fn half_facet_normal(&self, h: HalfFacetId) -> Option<Dir>;
    /// The parametric volume of a cell in its own chart.
    fn cell_volume(&self, c: CellId) -> Cow<'_, Rational>;
    /// The sign of [`CellMesh::cell_volume`] (which a mesh may know without
    /// computing the volume).
    fn cell_orientation(&self, c: CellId) -> i32 {
        self.cell_volume(c).signum()
    }
    /// The parametric volume of the whole mesh.
    fn total_volume(&self) -> Cow<'_, Rational>;
    /// The parametric area of an aligned facet.
    fn facet_area(&self, h: HalfFacetId) -> FacetArea;
    /// The exact parametric area of a wall of aligned `facets`, when the
    /// mesh has a cheaper way to it than the sum of [`CellMesh::facet_area`]
    /// (`None`: add those up).
    fn wall_area(&self, _facets: &[FacetId]) -> Option<Rational> {
        None
    }
    /// The parametric angle, in quarter turns, spanned by `count` consecutive
    /// cells of `e`'s fan starting at `cells[first]`.
    fn sector_quarter_turns(&self, e: EdgeId, first: usize, count: usize) -> u32;
    /// True when the sector of [`CellMesh::sector_quarter_turns`] spans a
    /// half turn, for an edge that is not singular (whose fan spans four
    /// quarter turns inside the mesh, two on its boundary). A mesh may know
    /// this without counting the turns.
    fn regular_sector_is_flat(&self, e: EdgeId, first: usize, count: usize) -> bool {
        self.sector_quarter_turns(e, first, count) == 2
    }
    /// Fill the caches the validator reads that are computed in parallel,
    /// before jobs on several threads share the mesh (a job must never wait
    /// on a cache whose filling runs on the same thread pool).
    fn fill_caches(&self) {}
    /// Fill the cache [`CellMesh::cell_box`] reads, in parallel, before
    /// discovery's tasks share the mesh (the blocks' walk would fill it on
    /// one thread).
    fn fill_cell_boxes(&self) {}
    /// The mesh's elements in an order its numbering does not change (see
    /// [`Canonical`]), computed when first asked for.
    fn canonical(&self) -> &Canonical;
}

/// An order of a mesh's elements that renumbering the input does not
/// change, for the stages that must break ties (the fires, torus cuts,
/// discovery): vertices by position, compared exactly and lexicographically
/// (coincident vertices, which nothing else tells apart, by id); every
/// edge, facet and cell by the ranks of its corners, sorted, compared
/// lexicographically. A conforming mesh has no two such elements with the
/// same corners, so their order depends on positions alone.
#[derive(Clone, Debug)]
pub struct Canonical {
    /// Per edge, its rank.
    pub edge_rank: Vec<u32>,
    /// Per facet, its rank.
    pub facet_rank: Vec<u32>,
    /// Per cell, its rank.
    pub cell_rank: Vec<u32>,
    /// The facets in rank order.
    pub facets: Vec<FacetId>,
    /// The cells in rank order.
    pub cells: Vec<CellId>,
}

/// Below this many keys a sort runs on the calling thread: splitting it
/// into parallel jobs costs more than it saves. Every key is distinct, so
/// both sorts give the same order.
const SEQUENTIAL_SORT: usize = 1 << 16;

impl Canonical {
    /// The canonical order of `mesh`. The sorts run in parallel on keys
    /// stored beside the ids; every key is distinct (ties go by id), so
    /// the order is the same with any thread count.
    pub fn of<M: CellMesh + ?Sized>(mesh: &M) -> Canonical {
        let mut vertices: Vec<([f64; 3], u32)> = (0..mesh.vertex_count() as u32)
            .into_par_iter()
            .map(|v| (mesh.position(VertexId(v)), v))
            .collect();
        let by_position = |(p, a): &([f64; 3], u32), (q, b): &([f64; 3], u32)| {
            (p[0].total_cmp(&q[0]))
                .then(p[1].total_cmp(&q[1]))
                .then(p[2].total_cmp(&q[2]))
                .then(a.cmp(b))
        };
        if vertices.len() < SEQUENTIAL_SORT {
            vertices.sort_unstable_by(by_position);
        } else {
            vertices.par_sort_unstable_by(by_position);
        }
        let mut vertex_rank = vec![0u32; vertices.len()];
        for (r, &(_, v)) in vertices.iter().enumerate() {
            vertex_rank[v as usize] = r as u32;
        }
        drop(vertices);
        let rank_of = |sorted: &[u32]| {
            let mut rank = vec![0u32; sorted.len()];
            for (r, &x) in sorted.iter().enumerate() {
                rank[x as usize] = r as u32;
            }
            rank
        };
        let edges = by_corners::<2, _>(mesh.edge_count(), |e, key| {
            fill_key(&vertex_rank, &mesh.edge_vertices(EdgeId::new(e)), key)
        });
        let facets = by_corners::<4, _>(mesh.facet_count(), |f, key| {
            fill_key(&vertex_rank, &mesh.facet_vertices(FacetId::new(f)), key)
        });
        let cells = by_corners::<8, _>(mesh.cell_count(), |c, key| {
            fill_key(&vertex_rank, mesh.cell_vertices(CellId::new(c)), key)
        });
        Canonical {
            edge_rank: rank_of(&edges),
            facet_rank: rank_of(&facets),
            cell_rank: rank_of(&cells),
            facets: facets.into_iter().map(FacetId).collect(),
            cells: cells.into_iter().map(CellId).collect(),
        }
    }
}

/// Write the ranks of `corners` into `key` (unused slots stay `u32::MAX`).
fn fill_key(vertex_rank: &[u32], corners: &[VertexId], key: &mut [u32]) {
    assert!(corners.len() <= key.len(), "more corners than a key holds");
    for (slot, v) in key.iter_mut().zip(corners) {
        *slot = vertex_rank[v.index()];
    }
}

/// The ids `0..count` sorted by their elements' corners: the corners' ranks
/// (written by `corners` into a key of `K` slots, the rest `u32::MAX`)
/// sorted, compared lexicographically (then by id, for elements with the
/// same corners, which a conforming mesh does not have). Padding every key
/// with `u32::MAX` makes the order that of the corner ranks alone. Below
/// [`SEQUENTIAL_SORT`] keys by [`radix_order`] (a few passes over the keys
/// instead of `log n` comparisons of whole keys each), above by a parallel
/// comparison sort: the same order.
fn by_corners<const K: usize, F>(count: usize, corners: F) -> Vec<u32>
where
    F: Fn(usize, &mut [u32; K]) + Sync,
{
    let key = |i: usize| {
        let mut k = [u32::MAX; K];
        corners(i, &mut k);
        k.sort_unstable();
        k
    };
    if count < SEQUENTIAL_SORT {
        let keys: Vec<[u32; K]> = (0..count).into_par_iter().map(key).collect();
        return radix_order(&keys);
    }
    let mut keyed: Vec<([u32; K], u32)> = (0..count)
        .into_par_iter()
        .map(|i| (key(i), i as u32))
        .collect();
    keyed.par_sort_unstable();
    // Collected from a borrow, not in place: an in-place collect would keep
    // the keys' allocation (five to nine times the ids') for as long as the
    // order is cached.
    keyed.par_iter().map(|&(_, i)| i).collect()
}

/// The indices of `keys` in the lexicographic order of the keys, equal keys
/// by index: a least-significant-digit radix sort, one stable counting pass
/// per byte from the last slot's lowest byte to the first slot's highest,
/// skipping a byte that every key shares (the high bytes of small ranks,
/// padding slots).
fn radix_order<const K: usize>(keys: &[[u32; K]]) -> Vec<u32> {
    let n = keys.len();
    // Per slot, the bits that differ between keys: a byte without any is
    // shared by every key.
    let (mut any, mut all) = ([0u32; K], [u32::MAX; K]);
    for k in keys {
        for s in 0..K {
            any[s] |= k[s];
            all[s] &= k[s];
        }
    }
    let mut order: Vec<u32> = (0..n as u32).collect();
    let mut next = vec![0u32; n];
    for slot in (0..K).rev() {
        for shift in [0, 8, 16, 24] {
            if (any[slot] ^ all[slot]) >> shift & 0xff == 0 {
                continue;
            }
            let digit = |k: &[u32; K]| usize::from((k[slot] >> shift) as u8);
            let mut start = [0usize; 256];
            for k in keys {
                start[digit(k)] += 1;
            }
            let mut sum = 0;
            for s in &mut start {
                (*s, sum) = (sum, sum + *s);
            }
            for &i in &order {
                let d = digit(&keys[i as usize]);
                next[start[d]] = i;
                start[d] += 1;
            }
            std::mem::swap(&mut order, &mut next);
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The radix order is the comparison sort's of (key, index): keys
        /// with equal slots, padding, small and large ranks.
        #[test]
        fn radix_order_is_the_lexicographic_order(
            keys in proptest::collection::vec(
                proptest::array::uniform4(prop_oneof![
                    0u32..4,
                    0u32..70_000,
                    Just(u32::MAX),
                    any::<u32>(),
                ]),
                0..300,
            )
        ) {
            let mut keyed: Vec<([u32; 4], u32)> =
                keys.iter().enumerate().map(|(i, &k)| (k, i as u32)).collect();
            keyed.sort_unstable();
            let expected: Vec<u32> = keyed.iter().map(|&(_, i)| i).collect();
            prop_assert_eq!(radix_order(&keys), expected);
        }
    }
}

//! The exact parametric area of a wall of aligned tet facets, from the
//! facets' edges rather than a sum of their areas.
//!
//! Twice a triangle's area in the plane orthogonal to axis `k` is
//! `σ (a × b + b × c + c × a)_k` over its corners in order, `σ = ±1` the
//! sign that makes it positive. A facet's outward normal gives `σ` without
//! computing the area: the tets are positively oriented, and of the local
//! facets of `TET_FACETS` the even ones list their corners
//! counter-clockwise seen from outside, the odd ones clockwise. Summed over
//! a wall's facets (each in its own tet's chart), the term of an edge two
//! facets share with the same values and plane cancels; what is left are
//! the edges on the wall's boundary (and where the chart changes inside
//! it). Along an axis line `x_j = c` an edge's term is `c (p_i − q_i)`, so
//! a line's terms telescope to `c` times a sum over the ends of its runs.
//! Split points inherit wide denominators: a sum of every facet's area is
//! over the product of its corners' distinct denominators and costs
//! quadratically in the wall's size, where the ends of the boundary's runs
//! are few and lie on the planes of the sheets that bound the wall.

use rustc_hash::FxHashMap;

use super::geom::P3;
use crate::exact::{Rational, Sum};
use crate::frame::Dir;
use crate::ids::VertexId;
use crate::shapes::tet::TET_FACETS;

/// One facet of a wall as its first half-facet sees it: the tet's corners
/// (their ids and their parameters in the tet's chart), the facet's local
/// index in the tet and its outward normal there.
pub(super) struct HalfFacet<'a> {
    /// The tet's four vertices.
    pub vertices: &'a [VertexId],
    /// The tet's four corners' parameters.
    pub params: &'a [P3; 4],
    /// The facet's local index (opposite that corner).
    pub local: usize,
    /// The facet's outward normal, an axis direction.
    pub outward: Dir,
}

/// The in-plane coordinates of an edge's ends (`p_i, p_j, q_i, q_j`), its
/// lower vertex id first, with the plane's normal axis.
type EdgeKey<'a> = (usize, [&'a Rational; 4]);

/// The exact area of the wall whose facets are `facets` (each an aligned
/// facet of a positively oriented tet): equal to the sum of their areas.
pub(super) fn wall_area(facets: &[HalfFacet<'_>]) -> Rational {
    // Each edge's net coefficient of `(p × q)_k`, from its lower vertex.
    let mut edges: FxHashMap<EdgeKey<'_>, i64> = FxHashMap::default();
    for f in facets {
        let k = f.outward.axis().index();
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let counter_clockwise = f.local % 2 == 0;
        let sign = if f.outward.is_positive() == counter_clockwise {
            1
        } else {
            -1
        };
        let corners = TET_FACETS[f.local];
        for e in 0..3 {
            let (mut a, mut b) = (corners[e], corners[(e + 1) % 3]);
            let mut coefficient = sign;
            if f.vertices[b] < f.vertices[a] {
                (a, b) = (b, a);
                coefficient = -sign;
            }
            let (p, q) = (&f.params[a], &f.params[b]);
            *edges.entry((k, [&p[i], &p[j], &q[i], &q[j]])).or_default() += coefficient;
        }
    }
    // Per axis line (the plane's axis, which in-plane axis is constant, its
    // value): each end's net coefficient along the line.
    let mut lines: FxHashMap<(usize, usize, &Rational), FxHashMap<&Rational, i64>> =
        FxHashMap::default();
    let mut total = Sum::default();
    for ((k, [pi, pj, qi, qj]), coefficient) in edges {
        if coefficient == 0 {
            continue;
        }
        if pj == qj {
            // (p × q)_k = c (p_i − q_i), c = p_j = q_j.
            let line = lines.entry((k, 1, pj)).or_default();
            *line.entry(pi).or_default() += coefficient;
            *line.entry(qi).or_default() -= coefficient;
        } else if pi == qi {
            // (p × q)_k = c (q_j − p_j), c = p_i = q_i.
            let line = lines.entry((k, 0, pi)).or_default();
            *line.entry(qj).or_default() += coefficient;
            *line.entry(pj).or_default() -= coefficient;
        } else {
            let cross = &(pi * qj) - &(pj * qi);
            total.add(&(&Rational::from_int(coefficient) * &cross));
        }
    }
    for ((_, _, c), ends) in lines {
        let mut along = Sum::default();
        for (x, n) in ends {
            if n != 0 {
                along.add(&(&Rational::from_int(n) * x));
            }
        }
        total.add(&(c * &along.value()));
    }
    &total.value() / &Rational::from_int(2)
}

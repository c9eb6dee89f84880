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

/// One facet's edge as a term of the sum: the in-plane coordinates of its
/// ends (`p_i, p_j, q_i, q_j`), its coefficient of `(p × q)_k`, the
/// plane's normal axis `k`, and the next kept term of the same mesh edge
/// with other values ([`NO_TERM`] for none).
struct Term<'a> {
    ends: [&'a Rational; 4],
    coefficient: i64,
    axis: u8,
    next: u32,
}

/// No further term.
const NO_TERM: u32 = u32::MAX;

/// The exact area of the wall whose facets are `facets` (each an aligned
/// facet of a positively oriented tet): equal to the sum of their areas.
///
/// The terms are grouped by mesh edge (its plane's axis and its vertex
/// ids: no hash of a wide value), and those of one edge with equal values
/// combine: an edge inside the wall, seen from two facets in one chart,
/// cancels. Any grouping sums the same terms, so the exact value is the
/// same. (Grouping inline values by the values themselves, as before,
/// cancels more terms in files with a chart per tet, ROCKERARM_Q's 8.4 M
/// against 9.2 M, but costs the files of wide values more.)
pub(super) fn wall_area(facets: &[HalfFacet<'_>]) -> Rational {
    let mut terms: Vec<Term<'_>> = Vec::with_capacity(3 * facets.len());
    // Per mesh edge and axis, its first kept term.
    let mut first: FxHashMap<(u32, u32, u8), u32> = FxHashMap::default();
    first.reserve(3 * facets.len());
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
            let ends = [&p[i], &p[j], &q[i], &q[j]];
            let new = terms.len() as u32;
            let term = Term {
                ends,
                coefficient,
                axis: k as u8,
                next: NO_TERM,
            };
            let key = (f.vertices[a].0, f.vertices[b].0, k as u8);
            let mut at = *first.entry(key).or_insert(new);
            while at != new {
                let kept = &mut terms[at as usize];
                if kept.ends == ends {
                    kept.coefficient += coefficient;
                    break;
                }
                if kept.next == NO_TERM {
                    kept.next = new;
                }
                at = kept.next;
            }
            if at == new {
                terms.push(term);
            }
        }
    }
    // Per axis line (the plane's axis, which in-plane axis is constant, its
    // value): each end's net coefficient along the line.
    let mut lines: FxHashMap<(usize, usize, &Rational), FxHashMap<&Rational, i64>> =
        FxHashMap::default();
    let mut total = Sum::default();
    for term in &terms {
        let (k, [pi, pj, qi, qj], coefficient) =
            (usize::from(term.axis), term.ends, term.coefficient);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cells::{CellMesh, FacetArea};
    use crate::ids::FacetId;
    use num_bigint::BigInt;

    /// A mesh's parameters and corners, some of its half-facets with their
    /// outward normals, and the sum of those facets' areas.
    type Facets = (Vec<[P3; 4]>, Vec<VertexId>, Vec<(usize, Dir)>, Rational);

    /// The boundary facets of `wedges-5` (aligned) as half-facets, with
    /// each tet's parameters moved by `shift(t)`, and their areas' sum.
    fn boundary(shift: &dyn Fn(usize) -> Rational) -> Facets {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
        let text = std::fs::read_to_string(path).unwrap();
        let raw = crate::io::hexex::parse(&text, path.as_ref()).unwrap();
        let mesh = crate::param::input::ParamInput::build(raw).unwrap().mesh;
        let (mut halves, mut sum) = (Vec::new(), Rational::ZERO);
        for f in (0..mesh.facet_count()).map(FacetId::new) {
            if let [Some(h), None] = mesh.facet_half_facets(f) {
                let normal = mesh.half_facet_normal(h).expect("an aligned boundary");
                halves.push((h.index(), normal));
                sum = &sum
                    + &match mesh.facet_area(h) {
                        FacetArea::Whole(n) => Rational::from_int(n),
                        FacetArea::Fraction(x) => x.to_rational(),
                    };
            }
        }
        let params = (mesh.params.iter().enumerate())
            .map(|(t, p)| {
                let s = shift(t);
                p.each_ref().map(|q| q.each_ref().map(|x| x + &s))
            })
            .collect();
        (params, mesh.tets.clone(), halves, sum)
    }

    fn area_of(params: &[[P3; 4]], tets: &[VertexId], halves: &[(usize, Dir)]) -> Rational {
        let facets: Vec<HalfFacet<'_>> = (halves.iter())
            .map(|&(h, outward)| HalfFacet {
                vertices: &tets[4 * (h / 4)..4 * (h / 4) + 4],
                params: &params[h / 4],
                local: h % 4,
                outward,
            })
            .collect();
        wall_area(&facets)
    }

    /// Every set of aligned facets, not only a wall, has the sum of their
    /// areas: in one chart (most shared edges cancel), with every tet's
    /// chart moved by its own wide value (no two tets' terms cancel, and
    /// the ends are wide), and in reverse order.
    #[test]
    fn the_area_of_aligned_facets_is_their_sum_however_the_terms_group() {
        let (params, tets, mut halves, sum) = boundary(&|_| Rational::ZERO);
        assert!(halves.len() > 20 && sum > Rational::ZERO);
        assert_eq!(area_of(&params, &tets, &halves), sum);
        let wide = |t: usize| {
            let den = BigInt::from(3).pow(40) * BigInt::from(t + 1);
            Rational::from_big(BigInt::from(t as i64 * 7 + 1), den).unwrap()
        };
        let (moved, ..) = boundary(&wide);
        assert_eq!(area_of(&moved, &tets, &halves), sum);
        halves.reverse();
        assert_eq!(area_of(&moved, &tets, &halves), sum);
        assert_eq!(area_of(&params, &tets, &halves), sum);
    }
}

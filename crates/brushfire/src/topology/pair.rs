//! Facet pairing: per half-facet, the half-facet of another cell with the
//! same corners, grouped around each facet's lowest vertex; for tets that
//! repeat no vertex, counted and chained without rows of cells at vertices.

use std::path::Path;

use rayon::prelude::*;

use super::{check_shared_facets, corner_items, vertex_tasks, Shape, NO_CELL};
use crate::csr::Csr;
use crate::error::{InputError, InputErrorKind, Location};
use crate::ids::VertexId;

/// Pair the facets of `cells`: per half-facet (`cell · facets per cell +
/// local`), the half-facet with the same corners in another cell, or
/// [`NO_CELL`]. Facets are grouped around their lowest vertex (`at`: the
/// cells at each vertex, [`cells_at_vertices`]), in parallel. Refuses a facet
/// of more than two cells (the one whose first half-facet is lowest) and two
/// cells sharing more than one facet.
pub(crate) fn pair_facets(
    shape: &Shape,
    cells: &[VertexId],
    at: &Csr,
    path: &Path,
    file_vertex: &dyn Fn(VertexId) -> usize,
) -> Result<Vec<u32>, InputError> {
    let fpc = shape.facets.len();
    let corner_facets = corner_items(shape.corners, shape.facets.iter().copied());
    let tets = shape.facet_opposite_corner;
    type Crowded = (u32, usize, [u32; 4]);
    let tasks: Vec<(Vec<[u32; 2]>, Option<Crowded>)> = vertex_tasks(at.rows())
        .map(|range| {
            let mut pairs = Vec::new();
            let mut crowded: Option<Crowded> = None;
            // A facet at `v` as one number: its corners after `v` (its
            // lowest, so the first of the sorted corners), high to low, then
            // the half-facet; sorted as the (corners, half-facet) pairs are.
            let mut near: Vec<u128> = Vec::new();
            for v in range {
                near.clear();
                for &c in at.row(v) {
                    let c = c as usize;
                    let corners = &cells[c * shape.corners..(c + 1) * shape.corners];
                    if tets && tet_facets_at(corners, c, v as u32, &mut near) {
                        continue;
                    }
                    for k in (0..shape.corners).filter(|&k| corners[k].index() == v) {
                        for &f in &corner_facets[k] {
                            let local = shape.facets[f];
                            // Once per facet: at its lowest vertex, first corner there.
                            if local.iter().any(|&i| corners[i].index() < v)
                                || local.iter().find(|&&i| corners[i].index() == v) != Some(&k)
                            {
                                continue;
                            }
                            let mut key = [u32::MAX; 4];
                            for (x, &i) in key.iter_mut().zip(local) {
                                *x = corners[i].0;
                            }
                            key.sort_unstable();
                            let packed =
                                key[1..].iter().fold(0u128, |p, &x| p << 32 | u128::from(x));
                            near.push(packed << 32 | (c * fpc + f) as u128);
                        }
                    }
                }
                near.sort_unstable();
                for run in near.chunk_by(|x, y| x >> 32 == y >> 32) {
                    let half = |i: usize| run[i] as u32;
                    match run.len() {
                        1 => pairs.push([half(0), NO_CELL]),
                        2 => pairs.push([half(0), half(1)]),
                        n => {
                            if crowded.is_none_or(|(s, _, _)| half(0) < s) {
                                let corner = |i: u32| (run[0] >> (32 * i)) as u32;
                                let key = [v as u32, corner(3), corner(2), corner(1)];
                                crowded = Some((half(0), n, key));
                            }
                        }
                    }
                }
            }
            (pairs, crowded)
        })
        .collect();
    if let Some((first, count, key)) = tasks.iter().filter_map(|t| t.1).min() {
        return Err(InputError::new(
            path,
            Location::Element {
                kind: "cell",
                index: first as usize / fpc,
            },
            InputErrorKind::NonManifoldFacet {
                vertices: key
                    .iter()
                    .filter(|&&v| v != u32::MAX)
                    .map(|&v| file_vertex(VertexId(v)))
                    .collect(),
                cells: count,
            },
        ));
    }
    let mut across = vec![NO_CELL; cells.len() / shape.corners * fpc];
    for (pairs, _) in tasks {
        for [a, b] in pairs {
            across[a as usize] = b;
            if b != NO_CELL {
                across[b as usize] = a;
            }
        }
    }
    check_shared_facets(&across, fpc, path)?;
    Ok(across)
}

/// [`pair_facets`] for tets that repeat no vertex, without rows of cells at
/// vertices: the half-facets grouped by their lowest vertex (counted, in
/// half-facet order), then matched within each group through chains per
/// middle vertex. The same pairs and errors. `None` (nothing decided) when a
/// chain grows past [`MAX_CHAIN`], so that an edge with a huge fan costs no
/// more than the sorts of [`pair_facets`], which then decides.
pub(super) fn pair_tet_facets(
    cells: &[VertexId],
    vertex_count: usize,
    path: &Path,
    file_vertex: &dyn Fn(VertexId) -> usize,
) -> Result<Option<Vec<u32>>, InputError> {
    let halves = cells.len();
    let mut start = vec![0u32; vertex_count + 1];
    for_tet_facet_keys(cells, |_, [lo, _, _]| start[lo as usize + 1] += 1);
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    // Per group position: the half-facet and its two higher corners.
    let mut fill = start.clone();
    let mut entries = vec![(0u32, 0u32, 0u32); halves];
    for_tet_facet_keys(cells, |h, [lo, mid, hi]| {
        let at = &mut fill[lo as usize];
        entries[*at as usize] = (h, mid, hi);
        *at += 1;
    });
    drop(fill);
    let mut across = vec![NO_CELL; halves];
    // Per middle vertex, the last group that used it and that group's
    // first facet with it; per group position, the next facet (a first
    // half-facet) with the same middle vertex, and its half-facet count.
    let (mut used_by, mut head) = (vec![u32::MAX; vertex_count], vec![0u32; vertex_count]);
    let (mut next, mut count) = (vec![u32::MAX; halves], vec![0u32; halves]);
    let mut crowded: Option<(u32, usize, [u32; 3])> = None;
    for v in 0..vertex_count {
        let group = start[v] as usize..start[v + 1] as usize;
        for i in group.clone() {
            let (h, mid, hi) = entries[i];
            let m = mid as usize;
            if used_by[m] != v as u32 {
                used_by[m] = v as u32;
                head[m] = u32::MAX;
            }
            let mut j = head[m];
            let mut steps = 0;
            while j != u32::MAX && entries[j as usize].2 != hi {
                j = next[j as usize];
                steps += 1;
                if steps > MAX_CHAIN {
                    return Ok(None);
                }
            }
            if j == u32::MAX {
                // The facet's first half-facet.
                next[i] = head[m];
                head[m] = i as u32;
                count[i] = 1;
                continue;
            }
            let first = j as usize;
            count[first] += 1;
            if count[first] == 2 {
                let other = entries[first].0;
                across[h as usize] = other;
                across[other as usize] = h;
            }
        }
        for i in group.filter(|&i| count[i] > 2) {
            let (h, mid, hi) = entries[i];
            if crowded.is_none_or(|(s, _, _)| h < s) {
                crowded = Some((h, count[i] as usize, [v as u32, mid, hi]));
            }
        }
    }
    if let Some((first, cells, key)) = crowded {
        return Err(InputError::new(
            path,
            Location::Element {
                kind: "cell",
                index: first as usize / 4,
            },
            InputErrorKind::NonManifoldFacet {
                vertices: key.iter().map(|&v| file_vertex(VertexId(v))).collect(),
                cells,
            },
        ));
    }
    check_shared_facets(&across, 4, path)?;
    Ok(Some(across))
}

/// Call `f(half-facet, its corners ascending)` for every half-facet of
/// `cells` (tets, facet `i` lacking corner `i`), in order: each tet's
/// corners sorted once, each facet's key that order without its own.
fn for_tet_facet_keys(cells: &[VertexId], mut f: impl FnMut(u32, [u32; 3])) {
    for (t, q) in cells.chunks_exact(4).enumerate() {
        let q = [q[0].0, q[1].0, q[2].0, q[3].0];
        let mut s = q;
        for (a, b) in [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)] {
            if s[a] > s[b] {
                s.swap(a, b);
            }
        }
        for (k, &v) in q.iter().enumerate() {
            let key = if v == s[0] {
                [s[1], s[2], s[3]]
            } else if v == s[1] {
                [s[0], s[2], s[3]]
            } else if v == s[2] {
                [s[0], s[1], s[3]]
            } else {
                [s[0], s[1], s[2]]
            };
            f((4 * t + k) as u32, key);
        }
    }
}

/// The longest chain of facets with one lowest and one middle vertex that
/// [`pair_tet_facets`] walks (facets around the edge between the two).
const MAX_CHAIN: usize = 64;

/// [`pair_facets`]'s keys for the facets of tet `c` (facet `i` opposite
/// corner `i`) whose lowest vertex is `v`, one of its corners, pushed onto
/// `near` as the general path makes them: a facet's two other corners, low
/// then high, then `u32::MAX` for the missing fourth, then the half-facet.
/// Returns false, pushing nothing, for a tet that repeats a vertex, which
/// the general path takes.
fn tet_facets_at(corners: &[VertexId], c: usize, v: u32, near: &mut Vec<u128>) -> bool {
    let q = [corners[0].0, corners[1].0, corners[2].0, corners[3].0];
    if q[0] == q[1] || q[0] == q[2] || q[0] == q[3] || q[1] == q[2] || q[1] == q[3] || q[2] == q[3]
    {
        return false;
    }
    let mut push = |f: usize| {
        // The corners other than `f` and `v`.
        let mut others = (0..4).filter(|&i| i != f && q[i] != v).map(|i| q[i]);
        let (a, b) = (others.next().unwrap_or(0), others.next().unwrap_or(0));
        let (lo, hi) = (a.min(b), a.max(b));
        let key = u128::from(lo) << 64 | u128::from(hi) << 32 | u128::from(u32::MAX);
        near.push(key << 32 | (4 * c + f) as u128);
    };
    // The facets whose lowest vertex is `v` hold `v` and lack every corner
    // below it: all three (those not opposite `v`) when no corner is below,
    // the one opposite the only lower corner, none when two are below.
    let mut below = (0..4).filter(|&i| q[i] < v);
    match (below.next(), below.next()) {
        (None, _) => (0..4).filter(|&f| q[f] != v).for_each(&mut push),
        (Some(j), None) => push(j),
        _ => {}
    }
    true
}

#[cfg(test)]
mod tests {
    use crate::generate::bracket;

    /// The tets' own facet keys pair facets as the general path does (the
    /// tet's tables without `facet_opposite_corner` take it): on a
    /// tetrahedralized mesh, renumbered at random so that a tet's lowest
    /// corner is at any position, with a tet that repeats a vertex (the
    /// general path's) and with three tets on one facet (the same error).
    #[test]
    fn tets_pair_facets_as_the_general_path_does() {
        use crate::ids::VertexId;
        use crate::shapes::tet::SHAPE;
        use std::path::Path;
        let general = crate::topology::Shape {
            facet_opposite_corner: false,
            ..SHAPE
        };
        let mesh = bracket().hex_mesh(2).unwrap();
        let (cells, nv) = crate::topology::tests::renumbered_tets(&mesh, 0x9e37_79b9);
        let pair = |shape: &crate::topology::Shape, cells: &[VertexId]| {
            let at = crate::topology::cells_at_vertices(shape, cells, nv);
            super::pair_facets(shape, cells, &at, Path::new("t"), &|v| v.index())
                .map_err(|e| e.to_string())
        };
        let counted = |cells: &[VertexId]| {
            super::pair_tet_facets(cells, nv, Path::new("t"), &|v| v.index())
                .map(|a| a.expect("short chains"))
                .map_err(|e| e.to_string())
        };
        let paired = pair(&SHAPE, &cells);
        assert!(paired.is_ok());
        assert_eq!(paired, pair(&general, &cells));
        assert_eq!(paired, counted(&cells));
        let mut repeating = cells.clone();
        repeating[1] = repeating[0];
        assert_eq!(pair(&SHAPE, &repeating), pair(&general, &repeating));
        let mut crowded = cells.clone();
        let first: Vec<VertexId> = cells[..4].to_vec();
        let apexes = (0..nv as u32).map(VertexId).filter(|v| !first.contains(v));
        for apex in apexes.take(2) {
            crowded.extend([first[1], first[2], first[3], apex]);
        }
        let crowded_error = pair(&SHAPE, &crowded);
        assert!(crowded_error.is_err());
        assert_eq!(crowded_error, pair(&general, &crowded));
        assert_eq!(crowded_error, counted(&crowded));
        // Two tets folded onto each other (sharing all four facets).
        let mut folded = cells.clone();
        folded.extend([cells[1], cells[0], cells[2], cells[3]]);
        let folded_error = pair(&SHAPE, &folded);
        assert!(folded_error.is_err());
        assert_eq!(folded_error, counted(&folded));
    }

    /// A huge fan around one edge leaves the pairing to the sorts (its
    /// chain of facets is too long), with the same connectivity: a closed
    /// ring of tets around the edge from vertex 0 to vertex 1.
    #[test]
    fn a_huge_fan_is_paired_by_the_sorts() {
        use crate::ids::VertexId;
        use crate::shapes::tet::SHAPE;
        use std::path::Path;
        let ring = 2 * super::MAX_CHAIN as u32;
        let cells: Vec<VertexId> = (0..ring)
            .flat_map(|i| [0, 1, 2 + i, 2 + (i + 1) % ring])
            .map(VertexId)
            .collect();
        let nv = ring as usize + 2;
        let fv = |v: VertexId| v.index();
        let counted = super::pair_tet_facets(&cells, nv, Path::new("t"), &fv);
        assert!(matches!(counted, Ok(None)));
        let general = crate::topology::Shape {
            facet_opposite_corner: false,
            ..SHAPE
        };
        let build = |shape: &crate::topology::Shape| {
            crate::topology::Connectivity::build(shape, &cells, nv, Path::new("t"), &fv)
                .map(|c| format!("{c:?}"))
                .map_err(|e| e.to_string())
        };
        let built = build(&SHAPE);
        assert!(built.is_ok());
        assert_eq!(built, build(&general));
    }
}

//! How a refined mesh's tets came from its input's, split by split, and the
//! check that the pieces of every input tet tile it exactly.
//!
//! The arena records, per split, the parent tet of each new tet and the new
//! vertex of the split edge. The check replays the record backwards,
//! independently of the arena's code: from the refined mesh's pieces of an
//! input tet, each split (latest first) is undone by merging its two
//! children into their parent, verifying that
//!
//! 1. the children are exactly the parent's corners (ids and parameters)
//!    with one end of an edge `(x, y)` replaced by the new vertex `m`, the
//!    first child (the parent's slot) `x`, the second `y`, and the record
//!    names `m` as the split point of `(x, y)`;
//! 2. `m`'s parameters lie exactly on the open segment between `x`'s and
//!    `y`'s in the parent's chart;
//! 3. what is left when every split is undone is exactly the input tet
//!    (corners and parameters), every piece of it having been a leaf.
//!
//! A tet split at a point inside one of its edges is tiled by its two
//! children (each is the parent scaled towards the point along that edge,
//! by `λ` and `1 − λ`), so by induction from the input tet down, the pieces
//! tile their input tet. In particular their exact volumes add up to its
//! volume, which the check implies without summing them.

use rayon::prelude::*;
use rustc_hash::FxHashMap;

use super::geom::{on_open_segment, P3};
use crate::ids::VertexId;

/// The splits that made a refinement: enough to replay it backwards.
#[derive(Clone, Debug, Default)]
pub struct Lineage {
    /// Per tet, the tet it was split off from (itself for the input's tets
    /// and for first children, which keep their slot).
    pub split_from: Vec<u32>,
    /// Per split edge (its ends as the split named them), the vertex it was
    /// split at.
    pub split_at: FxHashMap<[u32; 2], u32>,
}

/// A tet mesh as the check reads it.
#[derive(Clone, Copy)]
pub struct Tets<'a> {
    /// Corners, four per tet.
    pub corners: &'a [VertexId],
    /// Per tet, its corners' parameters.
    pub params: &'a [[P3; 4]],
}

impl Tets<'_> {
    fn count(&self) -> usize {
        self.params.len()
    }

    fn corners(&self, t: usize) -> &[VertexId] {
        &self.corners[4 * t..4 * t + 4]
    }
}

/// The fewest input tets a parallel task takes: one kept whole costs some
/// hundred instructions, a split one thousands (see [`crate::par`]).
const PAR_CHUNK: usize = crate::par::min_len(1_000);

/// A tet while its splits are undone: corners and their parameters, the
/// latter borrowed from the refined mesh (a parent's corners are all some
/// child's).
#[derive(Clone, Copy)]
struct Node<'a> {
    corners: [u32; 4],
    params: [&'a P3; 4],
}

impl<'a> Node<'a> {
    fn of(corners: &[VertexId], params: &'a [P3; 4]) -> Node<'a> {
        Node {
            corners: std::array::from_fn(|k| corners[k].0),
            params: params.each_ref(),
        }
    }
}

/// The first input tet (of `input`, which `refined` refines by the splits
/// `lineage` records; `original` names each refined tet's input tet) whose
/// pieces in `refined` are not exactly the leaves of its split tree (see
/// the module's doc). An input tet kept whole, with the same corners and
/// parameters, is its own only leaf.
pub fn first_untiled(
    refined: Tets,
    original: &[u32],
    input: Tets,
    lineage: &Lineage,
) -> Option<usize> {
    // The pieces of each input tet, in increasing order, by a counting sort.
    let n = input.count();
    if original.len() != refined.count() {
        return Some(0);
    }
    let mut start = vec![0u32; n + 1];
    for &o in original {
        if o as usize >= n {
            return Some(0);
        }
        start[o as usize + 1] += 1;
    }
    for o in 0..n {
        start[o + 1] += start[o];
    }
    let mut next = start.clone();
    let mut pieces = vec![0u32; refined.count()];
    for (t, &o) in original.iter().enumerate() {
        pieces[next[o as usize] as usize] = t as u32;
        next[o as usize] += 1;
    }
    drop(next);
    (0..n)
        .into_par_iter()
        .with_min_len(PAR_CHUNK)
        .find_first(|&o| {
            let mine = &pieces[start[o] as usize..start[o + 1] as usize];
            !tiles(refined, input, lineage, o, mine)
        })
}

/// True when `pieces` (increasing) are exactly the leaves of input tet
/// `o`'s split tree.
fn tiles(refined: Tets, input: Tets, lineage: &Lineage, o: usize, pieces: &[u32]) -> bool {
    let n = input.count();
    // The input's tet keeps its slot; every other piece was split off later.
    if pieces.first() != Some(&(o as u32)) || pieces.get(1).is_some_and(|&t| (t as usize) < n) {
        return false;
    }
    let leaf = |t: usize| Node::of(refined.corners(t), &refined.params[t]);
    let root = Node::of(input.corners(o), &input.params[o]);
    if pieces.len() == 1 {
        return same(&leaf(o), &root);
    }
    let mut nodes: Vec<Node> = pieces.iter().map(|&t| leaf(t as usize)).collect();
    // Split points already found on their edges, with the parameters they
    // were found with (the pieces of a fan in one chart share them).
    let mut checked: FxHashMap<u32, [&P3; 3]> = FxHashMap::default();
    for i in (1..pieces.len()).rev() {
        let t = pieces[i];
        let Some(&s) = lineage.split_from.get(t as usize) else {
            return false;
        };
        let Ok(j) = pieces[..i].binary_search(&s) else {
            return false;
        };
        match merge(&nodes[j], &nodes[i], lineage, &mut checked) {
            Some(parent) => nodes[j] = parent,
            None => return false,
        }
    }
    same(&nodes[0], &root)
}

/// The parent of `first` (which kept its slot) and `second`, when they are
/// the two children of a recorded split of an edge at a point on it.
fn merge<'a>(
    first: &Node<'a>,
    second: &Node<'a>,
    lineage: &Lineage,
    checked: &mut FxHashMap<u32, [&'a P3; 3]>,
) -> Option<Node<'a>> {
    // Two corners differ: where the first child has the new vertex m (in
    // place of x) and where the second has it (in place of y).
    let mut differ = (0..4).filter(|&k| first.corners[k] != second.corners[k]);
    let (Some(a), Some(b), None) = (differ.next(), differ.next(), differ.next()) else {
        return None;
    };
    let (ix, iy) = [(a, b), (b, a)].into_iter().find(|&(ix, iy)| {
        let (m, x, y) = (first.corners[ix], second.corners[ix], first.corners[iy]);
        second.corners[iy] == m && lineage.split_at.get(&[x, y]) == Some(&m)
    })?;
    let m = first.corners[ix];
    let (pm, px, py) = (first.params[ix], second.params[ix], first.params[iy]);
    let kept = (0..4).all(|k| k == ix || k == iy || first.params[k] == second.params[k]);
    if !kept || second.params[iy] != pm {
        return None;
    }
    let known = checked
        .get(&m)
        .is_some_and(|&[kx, ky, km]| kx == px && ky == py && km == pm);
    if !known {
        if !on_open_segment(px, py, pm) {
            return None;
        }
        checked.insert(m, [px, py, pm]);
    }
    let mut parent = *first;
    parent.corners[ix] = second.corners[ix];
    parent.params[ix] = px;
    Some(parent)
}

/// True when two nodes have the same corners and parameters.
fn same(a: &Node, b: &Node) -> bool {
    a.corners == b.corners && (0..4).all(|k| a.params[k] == b.params[k])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{FractionSum, Rational};
    use crate::generate::{self, tetrahedralize_mesh};
    use crate::param::arena::{edge, Arena};
    use crate::param::geom::volume6_fraction;
    use crate::param::input::ParamInput;
    use crate::param::mesh::TetMesh;
    use crate::param::terrain::snapshot;

    fn input() -> ParamInput {
        let hexes = generate::l_shape().hex_mesh(1).expect("a valid model");
        ParamInput::build(tetrahedralize_mesh(&hexes, "l.hexex".into())).expect("seamless")
    }

    /// A refinement of `input` by splits at a third and at two fifths, some
    /// of them of edges made by earlier splits (nested): the mesh, and the
    /// new vertices (the first of an edge of the input's first tet, its
    /// first two corners).
    fn refined(input: &ParamInput) -> (TetMesh, Vec<u32>) {
        let mut arena = Arena::new(input).expect("an arena");
        let (third, fifths) = (Rational::new(1, 3).unwrap(), Rational::new(2, 5).unwrap());
        let mut made = Vec::new();
        for t in [0u32, 5, 5, 11] {
            let [a, b, ..] = arena.tets[t as usize];
            made.push(arena.split(edge(a, b), &third, t, None).expect("a split"));
            let [_, b, c, _] = arena.tets[t as usize];
            made.push(arena.split(edge(b, c), &fifths, t, None).expect("a split"));
            let [_, _, c, d] = arena.tets[t as usize];
            made.push(arena.split(edge(c, d), &third, t, None).expect("a split"));
        }
        arena.check().expect("a consistent arena");
        let (mesh, _) = snapshot(&mut arena, &input.mesh).expect("a snapshot");
        (mesh, made)
    }

    /// The pieces of each input tet add up to its volume (what the lineage
    /// check implies), by the exact sum.
    fn volumes_add_up(mesh: &TetMesh, input: &TetMesh) -> bool {
        (0..input.tet_count()).all(|o| {
            let mut sum = FractionSum::default();
            for t in (0..mesh.tet_count()).filter(|&t| mesh.original[t] as usize == o) {
                sum.add(volume6_fraction(&mesh.params[t]));
            }
            sum.total().equals(&volume6_fraction(&input.params[o]))
        })
    }

    /// The pieces holding vertex `v`.
    fn holding(mesh: &TetMesh, v: u32) -> Vec<(usize, usize)> {
        (0..mesh.tet_count())
            .filter_map(|t| {
                let k = mesh.tets[4 * t..4 * t + 4].iter().position(|x| x.0 == v)?;
                Some((t, k))
            })
            .collect()
    }

    #[test]
    fn a_refinement_by_splits_is_the_leaves_of_its_lineage() {
        let input = input();
        let (mesh, made) = refined(&input);
        assert!(made.len() >= 10, "{made:?}");
        assert!(mesh.tet_count() > input.mesh.tet_count() + 20);
        assert_eq!(mesh.refinement_mismatch(&input.mesh), None);
        assert!(volumes_add_up(&mesh, &input.mesh));
        // The input itself is its own refinement (no splits).
        assert_eq!(input.mesh.refinement_mismatch(&input.mesh), None);
    }

    #[test]
    fn a_split_point_moved_off_its_edge_is_caught() {
        let input = input();
        let (mesh, made) = refined(&input);
        // Moved alike in every piece (the pieces still agree on it), off the
        // line of its edge (whose direction is no multiple of these).
        let nudges =
            [[1, 2, 3], [-3, 1, 2]].map(|v: [i64; 3]| v.map(|x| Rational::new(x, 7).unwrap()));
        for &m in &made {
            let pieces = holding(&mesh, m);
            let o = pieces.iter().map(|&(t, _)| mesh.original[t] as usize).min();
            for nudge in &nudges {
                let mut off = mesh.duplicate();
                for &(t, k) in &pieces {
                    let p = &mut off.params[t][k];
                    *p = std::array::from_fn(|i| &p[i] + &nudge[i]);
                }
                assert_eq!(off.refinement_mismatch(&input.mesh), o, "vertex {m}");
            }
        }
        // Beyond an end: the first split's point at λ = 4/3 instead of 1/3,
        // on its edge's line, in the chart of each input tet it lies in.
        let m = made[0];
        let [a, b] = [0, 1].map(|k| input.mesh.tets[k]);
        let mut beyond = mesh.duplicate();
        let four_thirds = Rational::new(4, 3).unwrap();
        let pieces = holding(&mesh, m);
        for &(t, k) in &pieces {
            let o = mesh.original[t] as usize;
            let corner = |v| {
                input.mesh.tets[4 * o..4 * o + 4]
                    .iter()
                    .position(|&x| x == v)
            };
            let (pa, pb) = (corner(a).unwrap(), corner(b).unwrap());
            let (pa, pb) = (&input.mesh.params[o][pa], &input.mesh.params[o][pb]);
            beyond.params[t][k] =
                std::array::from_fn(|i| &pa[i] + &(&four_thirds * &(&pb[i] - &pa[i])));
        }
        let first = pieces.iter().map(|&(t, _)| mesh.original[t] as usize).min();
        assert_eq!(beyond.refinement_mismatch(&input.mesh), first);
    }

    #[test]
    fn a_split_beyond_its_edge_is_caught_though_the_snapshot_orients_no_piece() {
        // The snapshot does not orient a refinement's tets (their orientation
        // is implied by what this check verifies): a split at λ outside
        // (0, 1) inverts a child, and the snapshot builds, but the check
        // refuses the input tet it was made in.
        let input = input();
        for lambda in [Rational::new(4, 3).unwrap(), Rational::new(-1, 2).unwrap()] {
            let mut arena = Arena::new(&input).expect("an arena");
            let [a, b, ..] = arena.tets[5];
            let m = arena.split(edge(a, b), &lambda, 5, None).expect("a split");
            assert!(arena.check().is_err(), "λ = {lambda}: a child is inverted");
            let (mesh, _) = snapshot(&mut arena, &input.mesh).expect("a snapshot");
            // The first input tet around the split edge.
            let first = holding(&mesh, m)
                .iter()
                .map(|&(t, _)| mesh.original[t] as usize)
                .min();
            assert!(first.is_some());
            assert_eq!(mesh.refinement_mismatch(&input.mesh), first, "λ = {lambda}");
        }
    }

    #[test]
    fn an_altered_child_or_record_is_caught() {
        let input = input();
        let (mesh, made) = refined(&input);
        let n = input.mesh.tet_count();
        let child = n + 3;
        let o = mesh.original[child] as usize;
        // A corner's parameter changed in one piece only.
        for k in 0..4 {
            let mut altered = mesh.duplicate();
            altered.params[child][k][1] = &altered.params[child][k][1] + &Rational::ONE;
            assert_eq!(
                altered.refinement_mismatch(&input.mesh),
                Some(o),
                "corner {k}"
            );
        }
        // A corner's vertex changed.
        let mut renamed = mesh.duplicate();
        let other = (0..mesh.positions.len() as u32)
            .find(|v| {
                !renamed.tets[4 * child..4 * child + 4]
                    .iter()
                    .any(|x| x.0 == *v)
            })
            .unwrap();
        renamed.tets[4 * child + 2] = VertexId(other);
        assert_eq!(renamed.refinement_mismatch(&input.mesh), Some(o));
        // Two corners swapped (the same tet, turned inside out).
        let mut swapped = mesh.duplicate();
        swapped.tets.swap(4 * child, 4 * child + 1);
        swapped.params[child].swap(0, 1);
        assert_eq!(swapped.refinement_mismatch(&input.mesh), Some(o));
        // A piece dropped into another input tet.
        let mut moved = mesh.duplicate();
        moved.original[child] = ((o + 1) % n) as u32;
        assert!(moved.refinement_mismatch(&input.mesh).is_some());
        // The record: a wrong parent, a wrong split point.
        let mut orphan = mesh.duplicate();
        orphan.lineage.split_from[child] = child as u32;
        assert_eq!(orphan.refinement_mismatch(&input.mesh), Some(o));
        let mut misnamed = mesh.duplicate();
        let (&e, _) = misnamed
            .lineage
            .split_at
            .iter()
            .find(|(_, &m)| m == made[0])
            .unwrap();
        misnamed.lineage.split_at.insert(e, made[1]);
        assert!(misnamed.refinement_mismatch(&input.mesh).is_some());
        // An unsplit input tet whose parameters changed.
        let whole = (0..n).find(|&t| (n..mesh.tet_count()).all(|u| mesh.original[u] as usize != t));
        let whole = whole.expect("some input tet is not split");
        let mut shifted = mesh.duplicate();
        shifted.params[whole][0][0] = &shifted.params[whole][0][0] + &Rational::ONE;
        assert_eq!(shifted.refinement_mismatch(&input.mesh), Some(whole));
    }
}

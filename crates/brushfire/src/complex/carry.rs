//! The arc edges and wall components of a reduced complex from those of the
//! complex it was reduced from: a reduction removes whole walls, so only
//! the edges of the removed walls' facets can change their classification,
//! and each new wall is a union of surviving earlier walls joined across
//! the arc edges that became regular. The same arc edges, walls, numbering
//! and flip bits as [`super::walls::classify_edges`] and
//! [`super::walls::components`] give, without a pass over every edge or a
//! union-find over every wall facet.

use super::union_find::Labelled;
use super::walls::{classify_edge, WallParts};
use super::Complex;
use crate::cells::CellMesh;
use crate::frame::Rotation;
use crate::ids::{BlockId, FacetId, WallId};
use crate::sparse::{Bits, RankedBits, Sparse};
use crate::walls::Walls;

/// What a rediscovery carries over from the earlier complex.
pub(super) struct Carried {
    /// The arc edges, ascending.
    pub arc_edges: Vec<u32>,
    /// The walls, as [`super::walls::components`] gives them.
    pub parts: WallParts,
    /// Per edge, true when a removed wall's facet has it: the only edges
    /// whose fan's tagging changed.
    pub touched: Bits,
    /// Per earlier wall, its wall in the new complex (`None` once removed).
    pub new_wall: Vec<Option<WallId>>,
    /// Per earlier wall, whether its facets' flip bits changed (its sides
    /// swapped).
    pub flips: Vec<bool>,
}

/// What a rediscovery reads unchanged walls and arcs from: the earlier
/// complex, the edges whose fans' tagging changed ([`Carried::touched`]),
/// per earlier wall its new wall and whether its sides swapped, and per
/// earlier block its new block and the rotation of its chart into that
/// block's.
pub(super) struct Moved<'a> {
    pub earlier: &'a Complex,
    pub touched: &'a Bits,
    pub new_wall: &'a [Option<WallId>],
    pub flips: &'a [bool],
    pub blocks: &'a [(BlockId, Rotation)],
}

/// The arc edges and walls of `walls` on `mesh` from `earlier`'s, when
/// `walls` tags exactly the facets of some of `earlier`'s walls (checked);
/// `None` when it does not, or when some edge or wall is not as a complex
/// needs (an open wall end, a one-sided wall), for the full passes to
/// decide and report.
///
/// An edge without a removed facet around it sees the same tagged facets
/// as before, so it keeps its classification, and across it a join of two
/// facets of one earlier wall. An edge of a removed facet is classified
/// again: it was an arc edge or had only that wall's facets, so it stays an
/// arc edge, becomes a join of two surviving facets, or has no wall facet
/// left. The new walls are the surviving earlier walls joined across those
/// joins in a parity union-find, one element per earlier wall, whose label
/// is the change of the wall's flip bits; they are numbered by their
/// lowest earlier wall (earlier walls are numbered by their first facet in
/// the canonical order, and a union's first facet is its lowest wall's),
/// whose flip bits stay, so that its first facet keeps flip `false`.
pub(super) fn carry<M: CellMesh>(mesh: &M, walls: &Walls, earlier: &Complex) -> Option<Carried> {
    let (nf, ne) = (mesh.facet_count(), mesh.edge_count());
    if earlier.facet_wall.len() != nf || earlier.facet_flip.len() != nf {
        return None;
    }
    if earlier.edge_arc.len() != ne {
        return None;
    }
    // Each earlier wall tagged whole or not at all, and no other facet.
    let mut alive = vec![false; earlier.walls.len()];
    let mut surviving_facets = 0;
    for (w, wall) in earlier.walls.iter().enumerate() {
        alive[w] = walls.is_tagged(*wall.facets.first()?);
        if wall.facets.iter().any(|&f| walls.is_tagged(f) != alive[w]) {
            return None;
        }
        if alive[w] {
            surviving_facets += wall.facets.len();
        }
    }
    if walls.tagged().ones().count() != surviving_facets {
        return None;
    }
    // The edges of the removed facets, classified again.
    let mut touched = Bits::zeros(ne);
    let mut touched_list = Vec::new();
    for (_, wall) in (earlier.walls.iter().enumerate()).filter(|&(w, _)| !alive[w]) {
        for &f in &wall.facets {
            for e in mesh.facet_edges(f).iter() {
                if !touched.get(e.index()) {
                    touched.set(e.index());
                    touched_list.push(*e);
                }
            }
        }
    }
    let mut lost = Bits::zeros(ne);
    let mut sides = Labelled::<bool>::new(earlier.walls.len());
    let mut tagged = Vec::new();
    for &e in &touched_list {
        let (is_arc, join) = classify_edge(mesh, walls, e, &mut tagged).ok()?;
        if !is_arc {
            lost.set(e.index());
        }
        if let Some((f, g, differ)) = join {
            let (f, g) = (FacetId(f).index(), FacetId(g).index());
            let (a, b) = (earlier.facet_wall.get(f)?, earlier.facet_wall.get(g)?);
            let step = differ != (earlier.facet_flip.get(f) != earlier.facet_flip.get(g));
            if sides.join(a.index(), b.index(), step).is_some() {
                return None;
            }
        }
    }
    let arc_edges = (earlier.edge_arc.iter())
        .map(|(e, _)| e as u32)
        .filter(|&e| !lost.get(e as usize))
        .collect();
    // The new walls, numbered by their lowest earlier wall.
    let mut wall_of_root = vec![u32::MAX; earlier.walls.len()];
    let mut new_wall = vec![None; earlier.walls.len()];
    // Per earlier wall: whether its flip bits change.
    let mut flips = vec![false; earlier.walls.len()];
    let mut first_label = Vec::new();
    let mut sizes = Vec::new();
    for w in (0..earlier.walls.len()).filter(|&w| alive[w]) {
        let r = sides.find(w);
        if wall_of_root[r] == u32::MAX {
            wall_of_root[r] = first_label.len() as u32;
            first_label.push(sides.label(w));
            sizes.push(0);
        }
        let n = wall_of_root[r] as usize;
        new_wall[w] = Some(WallId::new(n));
        flips[w] = sides.label(w) != first_label[n];
        sizes[n] += earlier.walls[w].facets.len();
    }
    let mut facet_flip = Bits::zeros(nf);
    let mut values = Vec::with_capacity(surviving_facets);
    for f in walls.tagged().ones() {
        let w = earlier.facet_wall.get(f)?.index();
        values.push(new_wall[w]?);
        if earlier.facet_flip.get(f) != flips[w] {
            facet_flip.set(f);
        }
    }
    let mut wall_facets: Vec<Vec<FacetId>> = sizes.into_iter().map(Vec::with_capacity).collect();
    let mut merged = vec![false; wall_facets.len()];
    for w in (0..earlier.walls.len()).filter(|&w| alive[w]) {
        let n = new_wall[w]?.index();
        if !wall_facets[n].is_empty() {
            merged[n] = true;
        }
        wall_facets[n].extend_from_slice(&earlier.walls[w].facets);
    }
    for (list, _) in wall_facets.iter_mut().zip(&merged).filter(|(_, &m)| m) {
        list.sort_unstable();
    }
    let parts = WallParts {
        facet_wall: Sparse::from_parts(RankedBits::from_bits(walls.tagged()), values),
        facet_flip,
        wall_facets,
    };
    Some(Carried {
        arc_edges,
        parts,
        touched,
        new_wall,
        flips,
    })
}

#[cfg(test)]
mod tests {
    use super::super::merge::tests::{models, without};
    use super::super::{discover, rediscover, Complex, Discovered};
    use super::carry;
    use crate::cells::CellMesh;
    use crate::exact::Rational;
    use crate::generate;
    use crate::hex::HexMesh;
    use crate::ids::FacetId;
    use crate::walls::Walls;
    use proptest::prelude::*;
    use std::sync::OnceLock;

    /// The generated models as hex meshes, every facet between two hexes
    /// and on the boundary a wall: each hex a block.
    fn hex_models() -> &'static [(String, HexMesh, Walls)] {
        static MODELS: OnceLock<Vec<(String, HexMesh, Walls)>> = OnceLock::new();
        MODELS.get_or_init(|| {
            let layouts = [
                (generate::l_shape(), 2),
                (generate::wedges(5, 1), 1),
                (generate::torus(8, 1), 1),
            ];
            (layouts.into_iter())
                .map(|(layout, n)| {
                    let mesh = layout.hex_mesh(n).expect("a valid model");
                    let mut walls = Walls::new(mesh.facet_count());
                    walls.tag_boundary(&mesh);
                    for f in (0..mesh.facet_count()).map(FacetId::new) {
                        if mesh.facet_half_facets(f)[1].is_some() {
                            walls.burn(f, Rational::ZERO);
                        }
                    }
                    (layout.name.to_string(), mesh, walls)
                })
                .collect()
        })
    }

    /// Everything a complex holds, for comparing two.
    fn contents(c: &Complex) -> String {
        format!("{c:?}")
    }

    /// Rediscovery after each of two rounds of wall removals gives, byte for
    /// byte, the complex that discovery from scratch gives (the same error
    /// or the same tori otherwise), and it carried the arc edges and walls
    /// over (and, on a hex mesh, merged the blocks) whenever there was a
    /// complex.
    fn carries_as_discovered<M: CellMesh>(
        name: &str,
        mesh: &M,
        fire: &Walls,
        rounds: [&[bool]; 2],
    ) {
        let Ok(Discovered::Complex(raw)) = discover(mesh, fire) else {
            panic!("{name}: every hex a block");
        };
        let (mut earlier, mut walls) = (*raw, fire.clone());
        for removed in rounds {
            let removed: Vec<bool> = (0..earlier.walls.len())
                .map(|w| removed[w % removed.len()] && !earlier.walls[w].is_boundary())
                .collect();
            let reduced = without(&walls, &earlier, &removed);
            match (
                discover(mesh, &reduced),
                rediscover(mesh, &reduced, &earlier),
            ) {
                (Ok(Discovered::Complex(fresh)), Ok(Discovered::Complex(again))) => {
                    assert_eq!(contents(&fresh), contents(&again), "{name}");
                    assert!(carry(mesh, &reduced, &earlier).is_some(), "{name}");
                    if M::GRID_CHARTS {
                        let merged = super::super::grid_blocks::merge(mesh, &reduced, &earlier);
                        assert!(merged.is_some(), "{name}: the grid merge gave up");
                    }
                    let report = crate::validate::validate(mesh, &again);
                    assert!(report.is_valid(), "{name}: {report:?}");
                    (earlier, walls) = (*again, reduced);
                }
                (Ok(Discovered::Tori(a)), Ok(Discovered::Tori(b))) => {
                    assert_eq!(a.len(), b.len(), "{name}");
                    return;
                }
                (Err(a), Err(b)) => {
                    assert_eq!(a.to_string(), b.to_string(), "{name}");
                    return;
                }
                (a, b) => panic!("{name}: {a:?} from scratch, {b:?} carried over"),
            }
        }
    }

    /// A tagging that is not a union of earlier walls (a wall kept in part,
    /// a facet of no earlier wall) is not carried over, and rediscovery
    /// reports what discovery does.
    #[test]
    fn a_tagging_of_other_walls_is_not_carried_over() {
        let (name, mesh, fire) = &models()[0];
        let Ok(Discovered::Complex(raw)) = discover(mesh, fire) else {
            panic!("{name}: every hex a block");
        };
        let w = (raw.walls.iter())
            .position(|w| !w.is_boundary() && w.facets.len() > 1)
            .expect("an inner wall of several facets");
        let mut part = fire.clone();
        part.untag(raw.walls[w].facets[0]);
        assert!(carry(mesh, &part, &raw).is_none(), "{name}: a wall in part");
        let inside = (0..mesh.facet_count())
            .map(FacetId::new)
            .find(|&f| !fire.is_tagged(f))
            .expect("a facet inside a hex");
        let mut more = fire.clone();
        more.burn(inside, Rational::ZERO);
        assert!(carry(mesh, &more, &raw).is_none(), "{name}: a new facet");
        for walls in [&part, &more] {
            let (fresh, again) = (discover(mesh, walls), rediscover(mesh, walls, &raw));
            assert_eq!(format!("{fresh:?}"), format!("{again:?}"), "{name}");
        }
    }

    /// Every inner wall removed alone, on every model, tet and hex.
    #[test]
    fn each_inner_wall_removed_alone_is_carried_over() {
        for (name, mesh, fire) in models() {
            for k in 0..40 {
                let alone: Vec<bool> = (0..40).map(|x| x == k).collect();
                carries_as_discovered(name, mesh, fire, [&alone, &[false]]);
            }
        }
        for (name, mesh, fire) in hex_models() {
            for k in 0..40 {
                let alone: Vec<bool> = (0..40).map(|x| x == k).collect();
                carries_as_discovered(name, mesh, fire, [&alone, &[false]]);
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn carried_complexes_are_the_discovered_ones(
            model in 0..9usize,
            first in prop::collection::vec(prop::bool::weighted(0.3), 1..40),
            second in prop::collection::vec(prop::bool::weighted(0.3), 1..40),
        ) {
            let rounds = [&first[..], &second[..]];
            if let Some((name, mesh, fire)) = models().get(model) {
                carries_as_discovered(name, mesh, fire, rounds);
            } else {
                let (name, mesh, fire) = &hex_models()[model - models().len()];
                carries_as_discovered(name, mesh, fire, rounds);
            }
        }
    }
}

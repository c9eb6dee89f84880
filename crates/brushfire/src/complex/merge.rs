//! The blocks of a reduced complex from the blocks of the complex it was
//! reduced from: a reduction removes whole walls, so each new block is a
//! union of earlier blocks joined across the removed walls, and its chart
//! is theirs composed with one map per earlier block. The same blocks,
//! numbering and charts as [`super::blocks::develop`] gives, without a walk
//! over the cells or their boxes.

use super::blocks::{check_boundary_facets, BlockCharts};
use super::{CellCharts, Complex};
use crate::cells::{widen_box, CellMesh};
use crate::exact::Rational;
use crate::frame::Transition;
use crate::ids::{BlockId, CellId};
use crate::walls::Walls;

/// The blocks of `walls` on `mesh` as unions of `earlier`'s blocks, when
/// `walls` tags exactly the facets of some of `earlier`'s walls (checked)
/// and the result has no holonomy; `None` when it cannot tell (a torus, a
/// block that is not a cuboid, integer charts), for the walk to decide.
///
/// Blocks are numbered, and developed from, their lowest cell in the
/// canonical order as the walk does: the root's earlier block takes the map
/// that sends the root's chart to the identity, and each earlier block
/// reached across a removed wall the map that agrees with its neighbour's
/// across one facet of it. Every facet of every removed wall is then checked
/// to agree (the walk's holonomy test; facets inside an earlier block agree
/// already, and keep agreeing under one map per block). The box of a union
/// is the box of its earlier boxes' images, and, as in the walk, each of
/// its boundary facets is checked to lie on the box face its outward normal
/// points to, which makes the development one-to-one onto the box.
pub(super) fn merge<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    earlier: &Complex,
) -> Option<BlockCharts> {
    let CellCharts::Exact(old_chart) = &earlier.cell_chart else {
        return None;
    };
    let nc = mesh.cell_count();
    if M::GRID_CHARTS || old_chart.len() != nc || earlier.cell_block.len() != nc {
        return None;
    }
    // The tagging is the facets of the surviving earlier walls: each wall
    // is tagged whole or not at all, and the tagged facets are as many as
    // the surviving walls hold (every earlier tagged facet is in a wall).
    let mut removed = Vec::new();
    let mut surviving_facets = 0;
    for (w, wall) in earlier.walls.iter().enumerate() {
        let alive = walls.is_tagged(*wall.facets.first()?);
        if wall.facets.iter().any(|&f| walls.is_tagged(f) != alive) {
            return None;
        }
        if alive {
            surviving_facets += wall.facets.len();
        } else {
            removed.push(w);
        }
    }
    if walls.tagged().ones().count() != surviving_facets {
        return None;
    }
    // Earlier blocks meeting across a removed wall.
    let nb_old = earlier.blocks.len();
    let mut neighbours: Vec<Vec<(usize, usize)>> = vec![Vec::new(); nb_old];
    for &w in &removed {
        if let [Some(a), Some(b)] = earlier.walls[w].sides {
            let (a, b) = (a.block.index(), b.block.index());
            neighbours[a].push((b, w));
            neighbours[b].push((a, w));
        }
    }
    let old_block = |c: CellId| earlier.cell_block[c.index()].index();
    // Per earlier block: its new block and its map into that block's chart.
    let mut new_of_old = vec![u32::MAX; nb_old];
    let mut to_new: Vec<Option<Transition>> = vec![None; nb_old];
    let mut roots: Vec<usize> = Vec::new();
    let mut queue = Vec::new();
    for &root in &mesh.canonical().cells {
        let first = old_block(root);
        if new_of_old[first] != u32::MAX {
            continue;
        }
        let b = roots.len() as u32;
        roots.push(first);
        new_of_old[first] = b;
        to_new[first] = Some(old_chart[root.index()].inverse());
        queue.clear();
        queue.push(first);
        while let Some(x) = queue.pop() {
            for &(y, w) in &neighbours[x] {
                if new_of_old[y] != u32::MAX {
                    continue;
                }
                let map = across(mesh, earlier, old_chart, &to_new, w, x)?;
                new_of_old[y] = b;
                to_new[y] = Some(map);
                queue.push(y);
            }
        }
    }
    let to_new: Vec<Transition> = to_new.into_iter().collect::<Option<_>>()?;
    let chart = |c: CellId| old_chart[c.index()].then(&to_new[old_block(c)]);
    for &w in &removed {
        for &f in &earlier.walls[w].facets {
            let [Some(h0), Some(h1)] = mesh.facet_half_facets(f) else {
                continue;
            };
            let (c0, c1) = (mesh.half_facet_cell(h0), mesh.half_facet_cell(h1));
            if !mesh.transition(h1).then_is(&chart(c0), &chart(c1)) {
                return None;
            }
        }
    }
    // Each new block's box, from its earlier blocks' boxes `[0, dims]`.
    let nb = roots.len();
    let mut boxes: Vec<[Option<[Rational; 3]>; 2]> = vec![[None, None]; nb];
    let mut cell_counts = vec![0usize; nb];
    for (x, block) in earlier.blocks.iter().enumerate() {
        let b = new_of_old[x] as usize;
        cell_counts[b] += block.cell_count;
        let map = &to_new[x];
        let [lo, hi] = &mut boxes[b];
        for corner in [map.shift.clone(), map.apply(&block.dims)] {
            widen_box(lo, hi, &corner);
        }
    }
    let mut shapes = Vec::with_capacity(nb);
    let mut shift = Vec::with_capacity(nb);
    for (b, [lo, hi]) in boxes.into_iter().enumerate() {
        let (lo, hi) = (lo?, hi?);
        shapes.push((std::array::from_fn(|i| &hi[i] - &lo[i]), cell_counts[b]));
        shift.push(lo.map(|x| -x));
    }
    let to_new: Vec<Transition> = (to_new.iter().enumerate())
        .map(|(x, map)| map.shifted(&shift[new_of_old[x] as usize]))
        .collect();
    let zero = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    let mut cell_block = Vec::with_capacity(nc);
    let mut cell_chart = Vec::with_capacity(nc);
    // An earlier block that is a new block alone, with its chart and box,
    // keeps its cells' charts, and its boundary facets (some of those it
    // had) were checked on the same box faces before.
    let unchanged: Vec<bool> = (earlier.blocks.iter().enumerate())
        .map(|(x, block)| {
            let b = new_of_old[x] as usize;
            to_new[x].is_identity()
                && cell_counts[b] == block.cell_count
                && shapes[b].0 == block.dims
        })
        .collect();
    for c in (0..nc).map(CellId::new) {
        let x = old_block(c);
        let b = BlockId(new_of_old[x]);
        if unchanged[x] {
            cell_block.push(b);
            cell_chart.push(old_chart[c.index()].clone());
            continue;
        }
        let chart = old_chart[c.index()].then(&to_new[x]);
        let dims = &shapes[b.index()].0;
        check_boundary_facets(mesh, walls, c, &chart, [&zero, dims], b).ok()?;
        cell_block.push(b);
        cell_chart.push(chart);
    }
    Some(BlockCharts {
        cell_block,
        cell_chart: CellCharts::Exact(cell_chart),
        shapes,
        tori: Vec::new(),
    })
}

/// The map into the new chart of the earlier block across removed wall `w`
/// from earlier block `x` (whose map is known): the one under which the
/// cells on both sides of the wall's first facet agree, as a walk's step
/// across it makes them.
fn across<M: CellMesh>(
    mesh: &M,
    earlier: &Complex,
    old_chart: &[Transition],
    to_new: &[Option<Transition>],
    w: usize,
    x: usize,
) -> Option<Transition> {
    let f = *earlier.walls[w].facets.first()?;
    let [Some(h0), Some(h1)] = mesh.facet_half_facets(f) else {
        return None;
    };
    let (c0, c1) = (mesh.half_facet_cell(h0), mesh.half_facet_cell(h1));
    // From the cell in `x` (`c`) into the other (`d`, through its half-facet `h`).
    let (c, d, h) = if earlier.cell_block[c0.index()].index() == x {
        (c0, c1, h1)
    } else {
        (c1, c0, h0)
    };
    let map = to_new[x].as_ref()?;
    let chart_c = old_chart[c.index()].then(map);
    let chart_d = mesh.transition(h).then(&chart_c);
    Some(old_chart[d.index()].inverse().then(&chart_d))
}

#[cfg(test)]
pub(super) mod tests {
    use super::super::blocks::{develop, BlockCharts};
    use super::super::{discover, rediscover, CellCharts, Complex, Discovered};
    use super::merge;
    use crate::cells::CellMesh;
    use crate::exact::Rational;
    use crate::generate::{self, tetrahedralize_mesh};
    use crate::ids::FacetId;
    use crate::param::input::ParamInput;
    use crate::param::mesh::TetMesh;
    use crate::walls::Walls;
    use proptest::prelude::*;
    use std::sync::OnceLock;

    /// A generated model's 24-tet parametrization (a chart per hex; wedges
    /// turn between hexes; a torus of 8 hexes winds), as generated and
    /// moved by one affine map to wide, non-dyadic parameters, with every
    /// facet between two hexes and on the boundary a wall: each hex a block.
    pub(in crate::complex) fn models() -> &'static [(String, TetMesh, Walls)] {
        static MODELS: OnceLock<Vec<(String, TetMesh, Walls)>> = OnceLock::new();
        MODELS.get_or_init(|| {
            let third = |k: u32| {
                Rational::from_big(1.into(), num_bigint::BigInt::from(3).pow(k)).expect("nonzero")
            };
            let scale = Rational::new(2, 3).expect("nonzero");
            let shift = [third(45), -&third(45), third(2)];
            let mut out = Vec::new();
            for (layout, n) in [
                (generate::l_shape(), 2),
                (generate::wedges(5, 1), 1),
                (generate::torus(8, 1), 1),
            ] {
                let hexes = layout.hex_mesh(n).expect("a valid model");
                let plain = tetrahedralize_mesh(&hexes, "m.hexex".into());
                let mut moved = plain.clone();
                for corner in moved.params.iter_mut().flatten() {
                    for (x, s) in corner.iter_mut().zip(&shift) {
                        *x = &(&*x * &scale) + s;
                    }
                }
                for (what, raw) in [("plain", plain), ("moved", moved)] {
                    let mesh = ParamInput::build(raw).expect("seamless").mesh;
                    let mut walls = Walls::new(mesh.facet_count());
                    walls.tag_boundary(&mesh);
                    for f in (0..mesh.facet_count()).map(FacetId::new) {
                        if let [Some(a), Some(b)] = mesh.facet_half_facets(f) {
                            let hex = |h| mesh.half_facet_cell(h).index() / 24;
                            if hex(a) != hex(b) {
                                walls.burn(f, Rational::ZERO);
                            }
                        }
                    }
                    out.push((format!("{} {what}", layout.name), mesh, walls));
                }
            }
            out
        })
    }

    fn complex_of(mesh: &TetMesh, walls: &Walls, earlier: Option<&Complex>) -> Option<Complex> {
        let found = match earlier {
            Some(e) => rediscover(mesh, walls, e),
            None => discover(mesh, walls),
        };
        match found {
            Ok(Discovered::Complex(c)) => {
                let report = crate::validate::validate(mesh, &c);
                assert!(report.is_valid(), "{report:?}");
                Some(*c)
            }
            _ => None,
        }
    }

    /// `earlier`'s walls without those `removed` marks.
    pub(in crate::complex) fn without(walls: &Walls, earlier: &Complex, removed: &[bool]) -> Walls {
        let mut walls = walls.clone();
        for (wall, _) in earlier.walls.iter().zip(removed).filter(|(_, &r)| r) {
            for &f in &wall.facets {
                walls.untag(f);
            }
        }
        walls
    }

    fn same(merged: &BlockCharts, walked: &BlockCharts) -> bool {
        let (CellCharts::Exact(a), CellCharts::Exact(b)) = (&merged.cell_chart, &walked.cell_chart)
        else {
            return false;
        };
        a == b && merged.cell_block == walked.cell_block && merged.shapes == walked.shapes
    }

    /// The merge gives the walk's blocks, numbering, charts and boxes
    /// whenever the walk finds cuboids and no torus, and gives up (for the
    /// walk to report) otherwise; also from a complex that was itself
    /// reduced.
    fn merges_as_walked(model: usize, first: &[bool], second: &[bool]) {
        let (name, mesh, fire) = &models()[model];
        let raw = complex_of(mesh, fire, None).expect("every hex a block");
        assert_eq!(raw.blocks.len(), mesh.cell_count() / 24, "{name}");
        let mut earlier = raw;
        let mut walls = fire.clone();
        for removed in [first, second] {
            let removed: Vec<bool> = (0..earlier.walls.len())
                .map(|w| removed[w % removed.len()] && !earlier.walls[w].is_boundary())
                .collect();
            let reduced = without(&walls, &earlier, &removed);
            let walked = develop(mesh, &reduced);
            let merged = merge(mesh, &reduced, &earlier);
            match &walked {
                Ok(w) if w.tori.is_empty() => {
                    let m = merged.unwrap_or_else(|| panic!("{name}: the merge gave up"));
                    assert!(same(&m, w), "{name}: the merge differs from the walk");
                }
                _ => assert!(merged.is_none(), "{name}: merged what the walk refuses"),
            }
            match complex_of(mesh, &reduced, Some(&earlier)) {
                Some(next) => (earlier, walls) = (next, reduced),
                None => return,
            }
        }
    }

    /// A tagging that is not a union of earlier walls (a wall kept in part,
    /// a facet of no earlier wall) is left to the walk; one inner wall
    /// removed is merged.
    #[test]
    fn a_tagging_of_other_walls_is_left_to_the_walk() {
        let (name, mesh, fire) = &models()[0];
        let raw = complex_of(mesh, fire, None).expect("every hex a block");
        let w = (raw.walls.iter())
            .position(|w| !w.is_boundary() && w.facets.len() > 1)
            .expect("an inner wall of several facets");
        let mut walls = fire.clone();
        walls.untag(raw.walls[w].facets[0]);
        assert!(
            merge(mesh, &walls, &raw).is_none(),
            "{name}: a wall in part"
        );
        let inside = (0..mesh.facet_count())
            .map(FacetId::new)
            .find(|&f| !fire.is_tagged(f))
            .expect("a facet inside a hex");
        let mut walls = fire.clone();
        walls.burn(inside, Rational::ZERO);
        assert!(merge(mesh, &walls, &raw).is_none(), "{name}: a new facet");
        let removed: Vec<bool> = (0..raw.walls.len()).map(|x| x == w).collect();
        let merged = merge(mesh, &without(fire, &raw, &removed), &raw);
        assert!(merged.is_some(), "{name}: one inner wall removed merges");
    }

    /// Two hexes joined across any one inner wall make a box: merged as
    /// walked, on every model (turns between hexes, wide parameters).
    #[test]
    fn each_inner_wall_removed_alone_merges_as_walked() {
        for (name, mesh, fire) in models() {
            let raw = complex_of(mesh, fire, None).expect("every hex a block");
            let mut merged = 0;
            for w in (0..raw.walls.len()).filter(|&w| !raw.walls[w].is_boundary()) {
                let removed: Vec<bool> = (0..raw.walls.len()).map(|x| x == w).collect();
                let reduced = without(fire, &raw, &removed);
                let walked = develop(mesh, &reduced).expect("a box");
                let m = merge(mesh, &reduced, &raw).expect("merged");
                assert!(same(&m, &walked), "{name}: wall {w}");
                merged += 1;
            }
            assert!(merged > 0, "{name}");
        }
    }

    /// Removing the walls between a ring's hexes leaves a torus: the merge
    /// finds the holonomy and gives up, and the walk finds the torus.
    #[test]
    fn a_ring_merged_whole_is_left_to_the_walk() {
        for model in models().iter().filter(|m| m.0.starts_with("torus")) {
            let (name, mesh, fire) = model;
            let raw = complex_of(mesh, fire, None).expect("every hex a block");
            let removed: Vec<bool> = raw.walls.iter().map(|w| !w.is_boundary()).collect();
            let reduced = without(fire, &raw, &removed);
            assert!(merge(mesh, &reduced, &raw).is_none(), "{name}");
            let walked = develop(mesh, &reduced).expect("a torus, no error");
            assert_eq!(walked.tori.len(), 1, "{name}");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn merged_blocks_are_the_walked_ones(
            model in 0..6usize,
            first in prop::collection::vec(prop::bool::weighted(0.3), 1..40),
            second in prop::collection::vec(prop::bool::weighted(0.3), 1..40),
        ) {
            merges_as_walked(model, &first, &second);
        }
    }
}

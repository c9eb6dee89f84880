//! Arc edges, and walls as the components of burnt facets between them.

use rayon::prelude::*;

use super::union_find::Labelled;
use super::{BlockFace, Complex, Moved, Wall};
use crate::cells::{CellMesh, EdgeFan, FacetArea};
use crate::csr::Csr;
use crate::error::InternalError;
use crate::exact::{Fraction, FractionSum, Rational};
use crate::frame::Rotation;
use crate::ids::{BlockId, EdgeId, FacetId, HalfFacetId, WallId};
use crate::sparse::{Bits, RankedBits, Sparse};
use crate::walls::Walls;

/// The positions (indices into `fan.facets`) of the tagged facets around an
/// edge, into `out` (cleared first), reusing its memory.
pub(super) fn tagged_into(fan: &EdgeFan, walls: &Walls, out: &mut Vec<usize>) {
    out.clear();
    out.extend((0..fan.facets.len()).filter(|&i| walls.is_tagged(fan.facets[i])));
}

/// The most edges a parallel task of [`classify_edges`] takes.
const EDGE_CHUNK: usize = 1 << 14;

/// About what [`classify_edges`] spends on an edge, in instructions: an
/// edge inside a block is two flags read, an edge on a wall a walk around
/// its fan (FEMUR_SHELL0: a few hundred on average).
const EDGE_COST: usize = 300;

/// Per edge: true when a wall facet has it. Only such edges can be arc
/// edges or join two wall facets, so only their fans are looked at.
fn wall_edges<M: CellMesh>(mesh: &M, walls: &Walls) -> Vec<bool> {
    let mut out = vec![false; mesh.edge_count()];
    for f in 0..mesh.facet_count() {
        let f = FacetId::new(f);
        if walls.is_tagged(f) {
            for e in mesh.facet_edges(f).iter() {
                out[e.index()] = true;
            }
        }
    }
    out
}

/// Two wall facets across a non-arc edge, and whether their flip bits
/// differ ([`components`]).
type Join = (u32, u32, bool);

/// Classify every edge: an arc edge is singular or a feature edge, or has three or more wall
/// facets, or has two that meet at an angle. An edge with a single wall facet
/// would be an open wall end, which no fire leaves. Across a non-arc edge
/// with two wall facets, the two facets lie in one wall, and their flip bits
/// differ exactly when the sector between them leaves one through its first
/// half-facet and enters the other through its first (or neither): each
/// such edge gives a join of the two facets with that parity. Runs in
/// parallel chunks of edges; the error reported is the one at the lowest
/// edge, and the joins are in edge order.
pub(super) fn classify_edges<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
) -> Result<(Vec<bool>, Vec<Join>), InternalError> {
    let near_wall = wall_edges(mesh, walls);
    let mut is_arc = vec![false; mesh.edge_count()];
    let per_task = crate::par::per_task(is_arc.len(), EDGE_COST, EDGE_CHUNK);
    let outcomes: Vec<Result<Vec<Join>, InternalError>> = is_arc
        .par_chunks_mut(per_task)
        .enumerate()
        .map(|(k, chunk)| {
            let mut tagged = Vec::new();
            let mut joins = Vec::new();
            for (i, arc) in chunk.iter_mut().enumerate() {
                let e = EdgeId::new(k * per_task + i);
                if !near_wall[e.index()] {
                    inside_block(mesh, e)?;
                    continue;
                }
                let (is, join) = classify_edge(mesh, walls, e, &mut tagged)?;
                *arc = is;
                joins.extend(join);
            }
            Ok(joins)
        })
        .collect();
    let joins = outcomes.into_iter().collect::<Result<Vec<_>, _>>()?;
    Ok((is_arc, joins.concat()))
}

/// Refuse a singular or feature edge `e` with no wall facet around it.
fn inside_block<M: CellMesh>(mesh: &M, e: EdgeId) -> Result<(), InternalError> {
    if mesh.is_singular(e) || mesh.is_feature_edge(e) {
        return Err(InternalError::new(
            "discovery",
            format!(
                "singular or feature edge {} lies inside a block",
                super::edge_name(mesh, e)
            ),
        ));
    }
    Ok(())
}

/// Whether `e` is an arc edge ([`classify_edges`]), and its join when it is
/// not one and has wall facets; `tagged` a scratch buffer.
pub(super) fn classify_edge<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    e: EdgeId,
    tagged: &mut Vec<usize>,
) -> Result<(bool, Option<Join>), InternalError> {
    let fan = mesh.edge_fan(e);
    tagged_into(&fan, walls, tagged);
    match tagged.len() {
        0 => inside_block(mesh, e).map(|()| (false, None)),
        1 => Err(InternalError::new(
            "discovery",
            format!("edge {} is an open wall end", super::edge_name(mesh, e)),
        )),
        t => {
            if mesh.is_singular(e) || mesh.is_feature_edge(e) || t >= 3 {
                return Ok((true, None));
            }
            // The edge's fan spans four quarter turns inside the mesh (two
            // on its boundary, with one sector): when the first sector
            // spans two, so does the other.
            let bent = fan
                .sectors(tagged)
                .next()
                .is_some_and(|(first, count)| !mesh.regular_sector_is_flat(e, first, count));
            if bent {
                return Ok((true, None));
            }
            // Two wall facets: the sector that runs from facet p to facet q.
            let (p, q) = (tagged[0], tagged[1]);
            let n = fan.cells.len();
            let h_p = mesh.half_facet_of(fan.facets[p], fan.cells[p]);
            let h_q = mesh.half_facet_of(fan.facets[q], fan.cells[(q + n - 1) % n]);
            let differ = is_first(mesh, h_p) != is_first(mesh, h_q);
            Ok((false, Some((fan.facets[p].0, fan.facets[q].0, differ))))
        }
    }
}

/// True when half-facet `h` is its facet's first.
fn is_first<M: CellMesh>(mesh: &M, h: HalfFacetId) -> bool {
    mesh.facet_half_facets(mesh.half_facet_facet(h))[0] == Some(h)
}

/// Which side of its wall a half-facet is on, given its facet's flip bit.
fn side_of<M: CellMesh>(mesh: &M, h: HalfFacetId, flip: bool) -> u8 {
    u8::from(is_first(mesh, h) == flip)
}

/// Walls as components of tagged facets across non-arc edges, with a
/// consistent side for every half-facet.
pub(super) struct WallParts {
    pub facet_wall: Sparse<WallId>,
    pub facet_flip: Bits,
    pub wall_facets: Vec<Vec<FacetId>>,
}

/// Walls as the components of tagged facets joined across non-arc edges
/// ([`classify_edges`], consumed), in a parity union-find. Walls are numbered in the canonical
/// order of their first facets, so that ties broken by wall id do not
/// depend on the mesh's numbering; a wall's first facet has flip bit
/// `false`, and its facets are listed in increasing id order.
pub(super) fn components<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    joins: Vec<Join>,
) -> Result<WallParts, InternalError> {
    let nf = mesh.facet_count();
    // The union-find and the maps hold the tagged facets only, numbered in
    // id order: a few in a hundred of all facets on a fine mesh.
    let tagged = RankedBits::from_bits(walls.tagged());
    let nt = tagged.count();
    let mut sides = Labelled::<bool>::new(nt);
    for (f, g, differ) in joins {
        let (a, b) = (tagged.rank(f as usize), tagged.rank(g as usize));
        if sides.join(a, b, differ).is_some() {
            return Err(InternalError::new(
                "discovery",
                format!("a wall is not two-sided at facet {}", FacetId(g)),
            ));
        }
    }
    // Per representative: its wall.
    let mut wall_of = vec![u32::MAX; nt];
    // Per wall: the parity of its first facet.
    let mut first_parity = Vec::new();
    for &start in &mesh.canonical().facets {
        if !walls.is_tagged(start) {
            continue;
        }
        let t = tagged.rank(start.index());
        let r = sides.find(t);
        if wall_of[r] == u32::MAX {
            wall_of[r] = first_parity.len() as u32;
            first_parity.push(sides.label(t));
        }
    }
    let mut facet_wall = Vec::with_capacity(nt);
    let mut facet_flip = Bits::zeros(nf);
    let mut sizes = vec![0usize; first_parity.len()];
    for f in walls.tagged().ones() {
        let t = facet_wall.len();
        let w = wall_of[sides.find(t)] as usize;
        facet_wall.push(WallId::new(w));
        if sides.label(t) != first_parity[w] {
            facet_flip.set(f);
        }
        sizes[w] += 1;
    }
    // Each wall's list made at its size, then filled.
    let mut wall_facets: Vec<Vec<FacetId>> = sizes.into_iter().map(Vec::with_capacity).collect();
    for (f, w) in walls.tagged().ones().zip(&facet_wall) {
        wall_facets[w.index()].push(FacetId::new(f));
    }
    Ok(WallParts {
        facet_wall: Sparse::from_parts(tagged, facet_wall),
        facet_flip,
        wall_facets,
    })
}

/// About what [`assemble`] spends on a wall's facet, in instructions (its
/// exact area, its sides' charts; FEMUR_SHELL0: 5.7 M over some 2 K wall
/// facets).
const WALL_FACET_COST: usize = 2_500;

/// The most facets a parallel task of [`assemble`] takes.
const WALL_FACETS_PER_TASK: usize = 1 << 14;

/// `walls` (each given by its facets) cut into runs of consecutive walls
/// for parallel tasks of about equal work: a wall's work grows with its
/// facets, and a small mesh's few walls differ in size by orders of
/// magnitude, so runs are cut by facet count, not wall count. Each run
/// comes with the index of its first wall.
fn wall_runs(walls: Vec<Vec<FacetId>>) -> Vec<(usize, Vec<Vec<FacetId>>)> {
    let total: usize = walls.iter().map(Vec::len).sum();
    let per_task = crate::par::per_task(total, WALL_FACET_COST, WALL_FACETS_PER_TASK);
    let mut runs: Vec<(usize, Vec<Vec<FacetId>>)> = Vec::new();
    // The facets in the last run.
    let mut open = 0;
    for (w, wall) in walls.into_iter().enumerate() {
        let n = wall.len();
        match runs.last_mut() {
            Some((_, run)) if open < per_task => {
                run.push(wall);
                open += n;
            }
            _ => {
                runs.push((w, vec![wall]));
                open = n;
            }
        }
    }
    runs
}

/// Build each wall from its facets (`wall_facets`, taken from
/// [`WallParts`]): its block faces, the rotation between the charts of its
/// two sides, its distance and whether it touches a singularity. Walls are
/// built in parallel; the error reported is the one at the lowest wall.
#[allow(clippy::too_many_arguments)]
pub(super) fn assemble<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    parts: &WallParts,
    wall_facets: Vec<Vec<FacetId>>,
    cell_block: &[BlockId],
    cell_chart: &super::CellCharts,
    singular_vertex: &[bool],
    earlier: Option<&Complex>,
    moved: Option<&Moved>,
) -> Result<Vec<Wall>, InternalError> {
    // Per new wall, the earlier walls it is made of.
    let members = moved.map(|m| {
        let pairs =
            (m.new_wall.iter().enumerate()).filter_map(|(x, w)| w.map(|w| (w.index(), x as u32)));
        Csr::build(wall_facets.len(), pairs)
    });
    let build = |w: usize, facets: Vec<FacetId>| {
        let old = members.as_ref().map(|m| m.row(w));
        if let Some((m, old)) = moved.zip(old) {
            if let Some(wall) = m.wall(mesh, parts, old, &facets, cell_chart) {
                return Ok(wall);
            }
        }
        // Integral charts have whole areas, cheaper to add up again.
        let known = earlier
            .filter(|_| !M::GRID_CHARTS)
            .and_then(|c| area_of_whole_walls(c, &facets))
            .or_else(|| mesh.wall_area(&facets));
        assemble_wall(
            mesh,
            walls,
            parts,
            w,
            facets,
            cell_block,
            cell_chart,
            singular_vertex,
            known,
        )
    };
    let built: Vec<Result<Wall, InternalError>> = wall_runs(wall_facets)
        .into_par_iter()
        .flat_map_iter(|(first, run)| {
            (run.into_iter().enumerate()).map(move |(i, facets)| build(first + i, facets))
        })
        .collect();
    built.into_iter().collect()
}

/// The exact sum of a wall's facet areas: whole numbers (every hex mesh's)
/// add up in an `i64` while they fit, the rest as unreduced fractions over
/// the union of their denominators' factors ([`FractionSum`]), reduced once.
#[derive(Default)]
struct Area {
    /// The sum of the terms, while it is [`Area::exact`]'s only part.
    whole: i64,
    /// Every term, once one was not a whole number or the sum overflowed.
    exact: Option<FractionSum>,
}

impl Area {
    fn add(&mut self, x: FacetArea) {
        let exact = match &mut self.exact {
            Some(exact) => exact,
            None => {
                if let FacetArea::Whole(n) = x {
                    if let Some(sum) = self.whole.checked_add(n) {
                        self.whole = sum;
                        return;
                    }
                }
                let mut exact = FractionSum::default();
                exact.add(Fraction::from_int(self.whole));
                self.exact.insert(exact)
            }
        };
        exact.add(match x {
            FacetArea::Whole(n) => Fraction::from_int(n),
            FacetArea::Fraction(x) => x,
        });
    }

    fn value(self) -> Rational {
        self.exact.map_or(Rational::from_int(self.whole), |sum| {
            sum.total().to_rational()
        })
    }
}

/// The area of the wall of `facets` when they are exactly the facets of
/// some whole walls of `earlier`: the sum of those walls' areas. `None` when
/// a facet is on none of `earlier`'s walls, or some wall of `earlier` has
/// facets elsewhere (the walls of `earlier` are disjoint, so the facets
/// found on them add up to the wall's count only when each is whole).
fn area_of_whole_walls(earlier: &Complex, facets: &[FacetId]) -> Option<Rational> {
    let mut found: Vec<WallId> = Vec::new();
    for f in facets {
        found.push(earlier.facet_wall.get(f.index())?);
    }
    found.sort_unstable();
    found.dedup();
    let sizes: usize = (found.iter())
        .map(|w| earlier.walls.get(w.index()).map_or(0, |w| w.facets.len()))
        .sum();
    if sizes != facets.len() {
        return None;
    }
    let mut area = crate::exact::Sum::default();
    for w in &found {
        area.add(&earlier.walls[w.index()].area);
    }
    Some(area.value())
}

/// The rotation from the chart of side 1's block to side 0's, read at
/// facet `f` (of flip bit `flip`); the identity at a boundary facet.
fn side_rotation_at<M: CellMesh>(
    mesh: &M,
    f: FacetId,
    flip: bool,
    cell_chart: &super::CellCharts,
) -> Rotation {
    let [Some(a), Some(b)] = mesh.facet_half_facets(f) else {
        return Rotation::IDENTITY;
    };
    // Order the halves as side 0, side 1.
    let (s0, s1) = if side_of(mesh, a, flip) == 0 {
        (a, b)
    } else {
        (b, a)
    };
    let (c0, c1) = (mesh.half_facet_cell(s0), mesh.half_facet_cell(s1));
    cell_chart
        .rotation(c1.index())
        .inverse()
        .then(mesh.transition(s1).rotation)
        .then(cell_chart.rotation(c0.index()))
}

impl Moved<'_> {
    /// The wall of `facets`, the union of the earlier walls `old`, from
    /// theirs: each side the block face of the earlier sides it is made of
    /// (swapped where a wall's flip bits changed), renamed and turned into
    /// the new block's chart; the smallest distance, the largest reach, the
    /// flags of any, the sum of the areas. `None` when the sides do not
    /// agree, for [`assemble_wall`] to build and report.
    fn wall<M: CellMesh>(
        &self,
        mesh: &M,
        parts: &WallParts,
        old: &[u32],
        facets: &[FacetId],
        cell_chart: &super::CellCharts,
    ) -> Option<Wall> {
        let mut sides: [Option<BlockFace>; 2] = [None, None];
        let (mut distance, mut reach) = (None::<&Rational>, None::<&Rational>);
        let (mut touches, mut on_arc, mut feature) = (false, false, false);
        for &x in old {
            let wall = &self.earlier.walls[x as usize];
            for (s, side) in wall.sides.iter().enumerate() {
                let Some(side) = side else { continue };
                let (block, turn) = self.blocks[side.block.index()];
                let here = BlockFace {
                    block,
                    face: turn.apply_dir(side.face),
                };
                let t = s ^ usize::from(self.flips[x as usize]);
                match sides[t] {
                    None => sides[t] = Some(here),
                    Some(there) if there != here => return None,
                    Some(_) => {}
                }
            }
            if distance.is_none_or(|d| wall.distance < *d) {
                distance = Some(&wall.distance);
            }
            if reach.is_none_or(|r| wall.reach > *r) {
                reach = Some(&wall.reach);
            }
            touches |= wall.touches_singularity;
            on_arc |= wall.touches_singular_arc;
            feature |= wall.feature;
        }
        sides[0]?;
        let area = match old {
            [x] => self.earlier.walls[*x as usize].area.clone(),
            _ => {
                let mut sum = crate::exact::Sum::default();
                for &x in old {
                    sum.add(&self.earlier.walls[x as usize].area);
                }
                sum.value()
            }
        };
        let first = *facets.first()?;
        let flip = parts.facet_flip.get(first.index());
        Some(Wall {
            side_rotation: side_rotation_at(mesh, first, flip, cell_chart),
            facets: facets.to_vec(),
            sides,
            distance: distance?.clone(),
            reach: reach?.clone(),
            area,
            touches_singularity: touches,
            touches_singular_arc: on_arc,
            feature,
            arcs: Vec::new(),
        })
    }
}

/// Build wall `w` of `facets` ([`assemble`]); its area is `known` when
/// known (an earlier complex's walls', or the mesh's [`CellMesh::wall_area`]),
/// its facets' sum otherwise.
#[allow(clippy::too_many_arguments)]
fn assemble_wall<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    parts: &WallParts,
    w: usize,
    facets: Vec<FacetId>,
    cell_block: &[BlockId],
    cell_chart: &super::CellCharts,
    singular_vertex: &[bool],
    known: Option<Rational>,
) -> Result<Wall, InternalError> {
    let mut sides: [Option<BlockFace>; 2] = [None, None];
    let mut side_rotation = Rotation::IDENTITY;
    let mut distance: Option<Rational> = None;
    let mut reach = Rational::ZERO;
    let mut area = Area::default();
    let (mut touches, mut on_arc) = (false, false);
    for (k, &f) in facets.iter().enumerate() {
        let flip = parts.facet_flip.get(f.index());
        let halves = mesh.facet_half_facets(f);
        for h in halves.into_iter().flatten() {
            let c = mesh.half_facet_cell(h);
            let normal = mesh.half_facet_normal(h).ok_or_else(|| {
                InternalError::new("discovery", format!("wall facet {f} is not aligned"))
            })?;
            let here = BlockFace {
                block: cell_block[c.index()],
                face: cell_chart.apply_dir(c.index(), normal),
            };
            let s = side_of(mesh, h, flip) as usize;
            match sides[s] {
                None => sides[s] = Some(here),
                Some(there) if there != here => {
                    return Err(InternalError::new(
                        "discovery",
                        format!("wall {w} side {s} spans block faces {there:?} and {here:?}"),
                    ))
                }
                Some(_) => {}
            }
        }
        if k == 0 {
            side_rotation = side_rotation_at(mesh, f, flip, cell_chart);
        }
        let d = walls.distance(f);
        if distance.as_ref().is_none_or(|x| *d < *x) {
            distance = Some(d.clone().into_owned());
        }
        if *d > reach {
            reach = d.into_owned();
        }
        if known.is_none() {
            area.add(mesh.facet_area(halves[0].expect("a facet has a first half")));
        }
        on_arc = on_arc || mesh.facet_edges(f).iter().any(|&e| mesh.is_singular(e));
        touches = on_arc
            || touches
            || mesh
                .facet_vertices(f)
                .iter()
                .any(|v| singular_vertex[v.index()]);
    }
    if sides[0].is_none() {
        return Err(InternalError::new(
            "discovery",
            format!("wall {w} has no side 0"),
        ));
    }
    let feature = facets.iter().any(|&f| {
        walls.is_feature(f)
            || mesh.facet_edges(f).iter().any(|&e| mesh.is_feature_edge(e))
            || mesh
                .facet_vertices(f)
                .iter()
                .any(|&v| mesh.is_feature_vertex(v))
    });
    Ok(Wall {
        facets,
        sides,
        side_rotation,
        distance: distance.unwrap_or_default(),
        reach,
        area: known.unwrap_or_else(|| area.value()),
        touches_singularity: touches,
        touches_singular_arc: on_arc,
        feature,
        arcs: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::{wall_runs, Area, WALL_FACET_COST};
    use crate::cells::FacetArea;
    use crate::exact::{Denominator, Fraction, Rational};
    use crate::ids::FacetId;
    use num_bigint::{BigInt, BigUint};

    /// A term: a whole number, or `n / (2^twos · odd)` unreduced, as
    /// `(3 n) / (2^twos · 3 odd)` (a factor shared by both parts).
    enum Term {
        Whole(i64),
        Over(i64, u64, u64),
    }

    impl Term {
        fn area(&self) -> FacetArea {
            match *self {
                Term::Whole(n) => FacetArea::Whole(n),
                Term::Over(n, twos, odd) => FacetArea::Fraction(Fraction::new(
                    BigInt::from(n) * 3,
                    Denominator::power(twos, BigUint::from(odd) * 3u8, 1),
                )),
            }
        }

        fn value(&self) -> Rational {
            match *self {
                Term::Whole(n) => Rational::from_int(n),
                Term::Over(n, twos, odd) => {
                    Rational::from_big(BigInt::from(n), BigInt::from(odd) << twos).unwrap()
                }
            }
        }
    }

    /// The sum through [`Area`], checked against adding the values one by one.
    fn sum(terms: &[Term]) -> Rational {
        let mut area = Area::default();
        for t in terms {
            area.add(t.area());
        }
        let expected = terms.iter().fold(Rational::ZERO, |s, t| &s + &t.value());
        let value = area.value();
        assert_eq!(value, expected);
        value
    }

    /// Whole terms add in an `i64`; a fraction or an overflow moves the sum
    /// so far, and every later term, to the exact sum, with the same value.
    #[test]
    fn area_sums_exactly_whole_or_not() {
        use Term::{Over, Whole};
        let int = Rational::from_int;
        let half = || Over(1, 1, 1);
        assert_eq!(sum(&[]), Rational::ZERO);
        assert_eq!(sum(&[Whole(1), Whole(1), Whole(3)]), int(5));
        assert_eq!(sum(&[Whole(2), half(), Whole(3), half()]), int(6));
        assert_eq!(sum(&[half(), Whole(1)]), Rational::new(3, 2).unwrap());
        assert_eq!(sum(&[Over(1, 0, 3), Over(2, 0, 3)]), int(1));
        assert_eq!(sum(&[Over(-5, 3, 7), Over(5, 3, 7)]), int(0));
        let max = Whole(i64::MAX);
        let twice = &int(i64::MAX) + &int(i64::MAX);
        assert_eq!(sum(&[Whole(i64::MAX), Whole(i64::MAX)]), twice);
        assert_eq!(sum(&[max, Whole(i64::MAX), Whole(-1)]), &twice - &int(1));
        assert_eq!(
            sum(&[Whole(i64::MIN), Whole(-1), Over(i64::MAX, 62, 5)]),
            &(&int(i64::MIN) - &int(1))
                + &Rational::from_big(BigInt::from(i64::MAX), BigInt::from(5) << 62).unwrap()
        );
    }

    /// Walls of `sizes` facets (numbered in order) cut into runs.
    fn runs(sizes: &[usize]) -> Vec<(usize, Vec<Vec<FacetId>>)> {
        let mut next = 0;
        let walls = (sizes.iter())
            .map(|&n| {
                next += n;
                (next - n..next).map(FacetId::new).collect()
            })
            .collect();
        wall_runs(walls)
    }

    /// Runs keep every wall, in order, each run starting at its first
    /// wall's index; a run closes once it holds a task's facets, so a big
    /// wall ends its run and small ones gather.
    #[test]
    fn wall_runs_cut_by_facets_in_order() {
        assert!(runs(&[]).is_empty());
        let task = crate::par::min_len(WALL_FACET_COST);
        assert!(task > 1);
        let sizes = [1, task, 1, 1, 3 * task, 0, 2, task - 1, 1, 1];
        let cut = runs(&sizes);
        let starts: Vec<usize> = cut.iter().map(|(w, _)| *w).collect();
        assert_eq!(starts, [0, 2, 5, 8]);
        let mut w = 0;
        let mut facet = 0;
        for (first, run) in &cut {
            assert_eq!(*first, w);
            for wall in run {
                assert_eq!(wall.len(), sizes[w]);
                for f in wall {
                    assert_eq!(f.index(), facet);
                    facet += 1;
                }
                w += 1;
            }
        }
        assert_eq!(w, sizes.len());
        // One wall, however large, is one run.
        assert_eq!(runs(&[10 * task]).len(), 1);
    }
}

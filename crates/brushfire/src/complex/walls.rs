//! Arc edges, and walls as the components of burnt facets between them.

use super::{BlockFace, Wall};
use crate::cells::{CellMesh, EdgeFan};
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::Rotation;
use crate::ids::{BlockId, EdgeId, FacetId, HalfFacetId, WallId};
use crate::walls::Walls;

/// The positions (indices into `fan.facets`) of the tagged facets around an edge.
pub(super) fn tagged_positions(fan: &EdgeFan, walls: &Walls) -> Vec<usize> {
    (0..fan.facets.len())
        .filter(|&i| walls.is_tagged(fan.facets[i]))
        .collect()
}

/// The sectors between consecutive tagged facets: (first cell index, cell
/// count) each. For a boundary fan, the gap outside the mesh is no sector.
pub(super) fn sectors(fan: &EdgeFan, tagged: &[usize]) -> Vec<(usize, usize)> {
    let n = fan.cells.len();
    if fan.is_boundary() {
        tagged.windows(2).map(|w| (w[0], w[1] - w[0])).collect()
    } else {
        (0..tagged.len())
            .map(|i| {
                let (a, b) = (tagged[i], tagged[(i + 1) % tagged.len()]);
                (a, (b + n - a - 1) % n + 1)
            })
            .collect()
    }
}

/// Classify every edge: an arc edge is singular or a feature edge, or has three or more wall
/// facets, or has two that meet at an angle. An edge with a single wall facet
/// would be an open wall end, which no fire leaves.
pub(super) fn classify_edges<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
) -> Result<Vec<bool>, InternalError> {
    let mut is_arc = vec![false; mesh.edge_count()];
    for (e, arc) in is_arc.iter_mut().enumerate() {
        let e = EdgeId::new(e);
        let fan = mesh.edge_fan(e);
        let tagged = tagged_positions(&fan, walls);
        match tagged.len() {
            0 if mesh.is_singular(e) || mesh.is_feature_edge(e) => {
                return Err(InternalError::new(
                    "discovery",
                    format!(
                        "singular or feature edge {} lies inside a block",
                        super::edge_name(mesh, e)
                    ),
                ))
            }
            0 => {}
            1 => {
                return Err(InternalError::new(
                    "discovery",
                    format!("edge {} is an open wall end", super::edge_name(mesh, e)),
                ))
            }
            t => {
                let bent = sectors(&fan, &tagged)
                    .iter()
                    .any(|&(first, count)| mesh.sector_quarter_turns(e, first, count) != 2);
                *arc = mesh.is_singular(e) || mesh.is_feature_edge(e) || t >= 3 || bent;
            }
        }
    }
    Ok(is_arc)
}

/// Which side of its wall a half-facet is on, given its facet's flip bit.
fn side_of<M: CellMesh>(mesh: &M, h: HalfFacetId, flip: bool) -> u8 {
    let first = mesh.facet_half_facets(mesh.half_facet_facet(h))[0] == Some(h);
    u8::from(first == flip)
}

/// Walls as components of tagged facets across non-arc edges, with a
/// consistent side for every half-facet.
pub(super) struct WallParts {
    pub facet_wall: Vec<Option<WallId>>,
    pub facet_flip: Vec<bool>,
    pub wall_facets: Vec<Vec<FacetId>>,
}

pub(super) fn components<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    is_arc: &[bool],
) -> Result<WallParts, InternalError> {
    let nf = mesh.facet_count();
    let mut facet_wall = vec![None; nf];
    let mut facet_flip = vec![false; nf];
    let mut wall_facets = Vec::new();
    let mut stack = Vec::new();
    // Walls are numbered in the canonical order of their first facets, so
    // that ties broken by wall id do not depend on the mesh's numbering.
    for &start in &mesh.canonical().facets {
        if !walls.is_tagged(start) || facet_wall[start.index()].is_some() {
            continue;
        }
        let w = WallId::new(wall_facets.len());
        let mut members = vec![start];
        facet_wall[start.index()] = Some(w);
        stack.push(start);
        while let Some(f) = stack.pop() {
            for &e in mesh.facet_edges(f) {
                if is_arc[e.index()] {
                    continue;
                }
                let fan = mesh.edge_fan(e);
                let tagged = tagged_positions(&fan, walls);
                let &[p, q] = &tagged[..] else { continue };
                // The sector that runs from facet p to facet q.
                let n = fan.cells.len();
                let h_p = mesh.half_facet_of(fan.facets[p], fan.cells[p]);
                let h_q = mesh.half_facet_of(fan.facets[q], fan.cells[(q + n - 1) % n]);
                let (mine, theirs, g) = if fan.facets[p] == f {
                    (h_p, h_q, fan.facets[q])
                } else {
                    (h_q, h_p, fan.facets[p])
                };
                let side = side_of(mesh, mine, facet_flip[f.index()]);
                let g_first = mesh.facet_half_facets(g)[0] == Some(theirs);
                let g_flip = (side == 1) == g_first;
                match facet_wall[g.index()] {
                    None => {
                        facet_wall[g.index()] = Some(w);
                        facet_flip[g.index()] = g_flip;
                        members.push(g);
                        stack.push(g);
                    }
                    Some(_) if facet_flip[g.index()] != g_flip => {
                        return Err(InternalError::new(
                            "discovery",
                            format!("wall {w} is not two-sided at facet {g}"),
                        ))
                    }
                    Some(_) => {}
                }
            }
        }
        members.sort_unstable();
        wall_facets.push(members);
    }
    Ok(WallParts {
        facet_wall,
        facet_flip,
        wall_facets,
    })
}

/// Build each wall: its block faces, the rotation between the charts of its
/// two sides, its distance and whether it touches a singularity.
pub(super) fn assemble<M: CellMesh>(
    mesh: &M,
    walls: &Walls,
    parts: &WallParts,
    cell_block: &[BlockId],
    cell_chart: &super::CellCharts,
    singular_vertex: &[bool],
) -> Result<Vec<Wall>, InternalError> {
    let mut out = Vec::with_capacity(parts.wall_facets.len());
    for (w, facets) in parts.wall_facets.iter().enumerate() {
        let mut sides: [Option<BlockFace>; 2] = [None, None];
        let mut side_rotation = Rotation::IDENTITY;
        let mut distance: Option<Rational> = None;
        let mut reach = Rational::ZERO;
        let mut area = crate::exact::Sum::default();
        let (mut touches, mut on_arc) = (false, false);
        for (k, &f) in facets.iter().enumerate() {
            let flip = parts.facet_flip[f.index()];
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
                if let [Some(a), Some(b)] = halves {
                    // Order the halves as side 0, side 1.
                    let (s0, s1) = if side_of(mesh, a, flip) == 0 {
                        (a, b)
                    } else {
                        (b, a)
                    };
                    let (c0, c1) = (mesh.half_facet_cell(s0), mesh.half_facet_cell(s1));
                    side_rotation = cell_chart
                        .rotation(c1.index())
                        .inverse()
                        .then(mesh.transition(s1).rotation)
                        .then(cell_chart.rotation(c0.index()));
                }
            }
            let d = walls.distance(f);
            if distance.as_ref().is_none_or(|x| *d < *x) {
                distance = Some(d.clone().into_owned());
            }
            if *d > reach {
                reach = d.into_owned();
            }
            area.add(&mesh.facet_area(halves[0].expect("a facet has a first half")));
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
        out.push(Wall {
            facets: facets.clone(),
            sides,
            side_rotation,
            distance: distance.unwrap_or_default(),
            reach,
            area: area.value(),
            touches_singularity: touches,
            touches_singular_arc: on_arc,
            feature: facets.iter().any(|&f| {
                walls.is_feature(f)
                    || mesh.facet_edges(f).iter().any(|&e| mesh.is_feature_edge(e))
                    || mesh
                        .facet_vertices(f)
                        .iter()
                        .any(|&v| mesh.is_feature_vertex(v))
            }),
            arcs: Vec::new(),
        });
    }
    Ok(out)
}

//! A complex's [`Structure`], read off the complex and its mesh.

use std::collections::BTreeMap;

use super::{
    Arc, Block, BlockFace, Face, InputInfo, Mesh, Neighbour, Node, Sector, SideEdge, Structure,
    Transition, Wall, WallRef, WallSide, SCHEMA_VERSION,
};
use crate::api::input::Source;
use crate::api::run::{with_mesh, MeshComplex, MeshRef};
use crate::cells::{widen_box, CellMesh};
use crate::complex::Complex;
use crate::error::{InternalError, Result};
use crate::exact::Rational;
use crate::frame::{Dir, Rotation, Transition as Map};
use crate::ids::{ArcId, BlockId, CellId, FacetId, HalfFacetId, NodeId, VertexId, WallId};

impl MeshComplex<'_> {
    /// The complex's structure: nodes, arcs, walls and blocks with their
    /// incidences, positions, exact sizes and chart transitions (see
    /// [`structure`](crate::structure)).
    ///
    /// ```
    /// use brushfire::{generate, run, Options};
    ///
    /// // Five wedges around an edge of valence 5.
    /// let complexes = run(&generate::wedges(5, 1).input(1)?, &Options::default())?;
    /// let s = complexes.raw().structure()?;
    /// let arc = s.arcs.iter().find(|a| a.singular && !a.boundary).unwrap();
    /// assert_eq!((arc.valence, arc.walls.len()), (5, 5));
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    pub fn structure(&self) -> Result<Structure> {
        let input = self.input();
        let (kind, input_hash) = match input.source() {
            Source::Hex(m) => ("hex", super::hash::mesh_sha256(&**m)),
            Source::Param(p) => ("tet", super::hash::mesh_sha256(&p.mesh)),
        };
        let refined = matches!(
            (self.mesh(), input.source()),
            (MeshRef::Tet(t), Source::Param(p)) if t.cell_count() != p.mesh.cell_count()
        );
        let info = InputInfo {
            name: input.name().to_string(),
            kind: kind.to_string(),
            sha256: input_hash.clone(),
        };
        with_mesh!(self.mesh(), m => {
            let mesh_hash = if refined { super::hash::mesh_sha256(m) } else { input_hash };
            of(m, self.complex(), self.which().name(), info, refined, mesh_hash, self.split_self_adjacent())
        })
        .map_err(Into::into)
    }
}

fn broken(message: String) -> InternalError {
    InternalError::new("structure", message)
}

/// The public face of a direction.
pub(super) fn face(d: Dir) -> Face {
    Face::ALL[d.index()]
}

/// The direction of a public face.
pub(super) fn face_dir(f: Face) -> Dir {
    Dir::from_index(f.index())
}

/// A chart map as written.
pub(super) fn transition(t: &Map) -> Transition {
    let columns = [[1, 0, 0], [0, 1, 0], [0, 0, 1]].map(|e| t.rotation.apply_int(e));
    Transition {
        rotation: rotation_index(t.rotation),
        matrix: std::array::from_fn(|i| std::array::from_fn(|j| columns[j][i] as i8)),
        shift: t.shift.clone(),
    }
}

fn rotation_index(r: Rotation) -> u8 {
    // `Rotation::all` lists the rotations in table order.
    Rotation::all()
        .position(|x| x == r)
        .expect("every rotation has an index") as u8
}

/// The half-facet of wall facet `f` on side `side`.
pub(super) fn side_half<M: CellMesh>(
    mesh: &M,
    flipped: bool,
    f: FacetId,
    side: u8,
) -> Option<HalfFacetId> {
    let halves = mesh.facet_half_facets(f);
    if (side == 1) == flipped {
        halves[0]
    } else {
        halves[1]
    }
}

/// The parameters of `v`, a corner of `c`, in the chart of `c`'s block.
fn in_block<M: CellMesh>(mesh: &M, complex: &Complex, c: CellId, v: VertexId) -> [Rational; 3] {
    let k = mesh
        .cell_vertices(c)
        .iter()
        .position(|&x| x == v)
        .expect("a vertex of the cell");
    complex
        .cell_chart
        .get(c.index())
        .apply(&mesh.corner_param(c, k))
}

fn of<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    which: &str,
    input: InputInfo,
    refined: bool,
    sha256: String,
    split_self_adjacent: bool,
) -> std::result::Result<Structure, InternalError> {
    let arcs = arcs(mesh, complex);
    let nodes = complex
        .nodes
        .iter()
        .enumerate()
        .map(|(i, n)| Node {
            id: NodeId::new(i),
            vertex: n.vertex,
            position: mesh.position(n.vertex),
            singular: n.singular,
            feature: mesh.is_feature_vertex(n.vertex)
                || n.arcs.iter().any(|a| complex.arcs[a.index()].feature),
            arcs: n.arcs.clone(),
        })
        .collect();
    let walls = (0..complex.walls.len())
        .map(|w| wall(mesh, complex, WallId::new(w)))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    let mut cells: Vec<Vec<CellId>> = vec![Vec::new(); complex.blocks.len()];
    for (c, b) in complex.cell_block.iter().enumerate() {
        cells[b.index()].push(CellId::new(c));
    }
    let blocks = (cells.into_iter().enumerate())
        .map(|(b, cells)| block(mesh, complex, BlockId::new(b), &walls, cells))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    Ok(Structure {
        schema_version: SCHEMA_VERSION,
        complex: which.to_string(),
        input,
        mesh: Mesh {
            refined,
            vertices: mesh.vertex_count(),
            edges: mesh.edge_count(),
            facets: mesh.facet_count(),
            cells: mesh.cell_count(),
            sha256,
            split_self_adjacent,
        },
        torus_splits: complex.torus_splits,
        nodes,
        arcs,
        walls,
        blocks,
    })
}

fn arcs<M: CellMesh>(mesh: &M, complex: &Complex) -> Vec<Arc> {
    complex
        .arcs
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let mut at = complex.nodes[a.nodes[0].index()].vertex;
            let mut vertices = vec![at];
            let mut length = Rational::ZERO;
            for &e in &a.edges {
                let [x, y] = mesh.edge_vertices(e);
                at = if x == at { y } else { x };
                vertices.push(at);
                let c = mesh.edge_fan(e).cells[0];
                let (p, q) = (
                    complex.cell_chart.get(c.index()).apply(&corner(mesh, c, x)),
                    complex.cell_chart.get(c.index()).apply(&corner(mesh, c, y)),
                );
                for k in 0..3 {
                    length = &length + &(&p[k] - &q[k]).abs();
                }
            }
            let turns: u32 = a.sectors.iter().map(|s| s.quarter_turns).sum();
            Arc {
                id: ArcId::new(i),
                nodes: a.nodes,
                polyline: vertices.iter().map(|&v| mesh.position(v)).collect(),
                vertices,
                length_f64: length.to_f64(),
                length,
                valence: if a.singular { turns } else { 0 },
                singular: a.singular,
                feature: a.feature,
                boundary: a.boundary,
                t_arc: a.is_t_arc(),
                walls: a.walls.clone(),
                sectors: a
                    .sectors
                    .iter()
                    .map(|s| Sector {
                        block: s.block,
                        quarter_turns: s.quarter_turns,
                    })
                    .collect(),
            }
        })
        .collect()
}

/// The parameters of `v` in the chart of cell `c` (of which it is a corner).
fn corner<M: CellMesh>(mesh: &M, c: CellId, v: VertexId) -> [Rational; 3] {
    let k = mesh
        .cell_vertices(c)
        .iter()
        .position(|&x| x == v)
        .expect("a vertex of the cell");
    mesh.corner_param(c, k).into_owned()
}

fn wall<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    w: WallId,
) -> std::result::Result<Wall, InternalError> {
    let wall = &complex.walls[w.index()];
    let mut sides = Vec::new();
    for (s, bf) in wall.sides.iter().enumerate() {
        let Some(bf) = bf else { continue };
        sides.push(wall_side(mesh, complex, w, s as u8, bf.block, bf.face)?);
    }
    let mut arcs = wall.arcs.clone();
    arcs.sort();
    Ok(Wall {
        id: w,
        sides,
        arcs,
        distance_f64: wall.distance.to_f64(),
        distance: wall.distance.clone(),
        area_f64: wall.area.to_f64(),
        area: wall.area.clone(),
        boundary: wall.is_boundary(),
        singular: wall.touches_singularity,
        feature: wall.feature,
        torus_cut: wall.facets.iter().any(|f| complex.is_cut_facet(*f)),
        facets: wall.facets.clone(),
        flipped: (wall.facets.iter().copied())
            .filter(|f| complex.facet_flip.get(f.index()))
            .collect(),
    })
}

/// One side of a wall in its block's chart: its bounding rectangle, and
/// where each bounding arc runs along it.
fn wall_side<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    w: WallId,
    side: u8,
    block: BlockId,
    dir: Dir,
) -> std::result::Result<WallSide, InternalError> {
    let wall = &complex.walls[w.index()];
    let mut lo: Option<[Rational; 3]> = None;
    let mut hi: Option<[Rational; 3]> = None;
    // Arc edges on this side: (arc, ends in the block's chart).
    let mut runs: Vec<(ArcId, [[Rational; 3]; 2])> = Vec::new();
    for &f in &wall.facets {
        let h = side_half(mesh, complex.facet_flip.get(f.index()), f, side)
            .ok_or_else(|| broken(format!("wall {w} has no side {side} at facet {f}")))?;
        let c = mesh.half_facet_cell(h);
        for &v in mesh.facet_vertices(f).iter() {
            widen_box(&mut lo, &mut hi, &in_block(mesh, complex, c, v));
        }
        for &e in mesh.facet_edges(f).iter() {
            if let Some(a) = complex.edge_arc.get(e.index()) {
                let [x, y] = mesh.edge_vertices(e);
                runs.push((
                    a,
                    [in_block(mesh, complex, c, x), in_block(mesh, complex, c, y)],
                ));
            }
        }
    }
    let (lo, hi) = (
        lo.ok_or_else(|| broken(format!("wall {w} has no facets")))?,
        hi.ok_or_else(|| broken(format!("wall {w} has no facets")))?,
    );
    let n = dir.axis().index();
    let plane = [(n + 1) % 3, (n + 2) % 3];
    let [i, j] = [plane[0].min(plane[1]), plane[0].max(plane[1])];
    // Per rectangle edge (in Face order) the arcs with their lowest
    // coordinate along the edge; then the arcs inside.
    let mut on_edge: BTreeMap<Face, BTreeMap<ArcId, Rational>> = BTreeMap::new();
    let mut inner: Vec<ArcId> = Vec::new();
    for (a, [p, q]) in runs {
        // The in-plane axis the edge runs along, and the one it sits at.
        let (along, across) = if p[i] != q[i] { (i, j) } else { (j, i) };
        let at = if p[across] == lo[across] {
            Some(Dir::from_index(2 * across + 1))
        } else if p[across] == hi[across] {
            Some(Dir::from_index(2 * across))
        } else {
            None
        };
        match at {
            Some(d) => {
                let start = p[along].clone().min(q[along].clone());
                let slot = on_edge
                    .entry(face(d))
                    .or_default()
                    .entry(a)
                    .or_insert(start.clone());
                if start < *slot {
                    *slot = start;
                }
            }
            None if !inner.contains(&a) => inner.push(a),
            None => {}
        }
    }
    inner.sort();
    let edges = [2 * i, 2 * i + 1, 2 * j, 2 * j + 1]
        .map(|d| face(Dir::from_index(d)))
        .into_iter()
        .map(|at| {
            let mut arcs: Vec<(Rational, ArcId)> = on_edge
                .remove(&at)
                .unwrap_or_default()
                .into_iter()
                .map(|(a, s)| (s, a))
                .collect();
            arcs.sort();
            SideEdge {
                at,
                arcs: arcs.into_iter().map(|(_, a)| a).collect(),
            }
        })
        .collect();
    Ok(WallSide {
        block,
        face: face(dir),
        lo,
        hi,
        edges,
        inner_arcs: inner,
    })
}

fn block<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    b: BlockId,
    walls: &[Wall],
    cells: Vec<CellId>,
) -> std::result::Result<Block, InternalError> {
    let block = &complex.blocks[b.index()];
    let first = *cells
        .first()
        .ok_or_else(|| broken(format!("block {b} has no cells")))?;
    let mut corners: [Option<NodeId>; 8] = [None; 8];
    for &c in &cells {
        for (k, &v) in mesh.cell_vertices(c).iter().enumerate() {
            let Some(node) = complex.vertex_node.get(v.index()) else {
                continue;
            };
            let p = complex
                .cell_chart
                .get(c.index())
                .apply(&mesh.corner_param(c, k));
            let mut index = 0;
            let at_corner = (0..3).all(|i| {
                if p[i] == block.dims[i] {
                    index |= 1 << i;
                    true
                } else {
                    p[i].is_zero()
                }
            });
            if at_corner {
                corners[index].get_or_insert(node);
            }
        }
    }
    let corners = corners
        .into_iter()
        .enumerate()
        .map(|(k, n)| n.ok_or_else(|| broken(format!("block {b} has no node at corner {k}"))))
        .collect::<std::result::Result<Vec<_>, _>>()?
        .try_into()
        .expect("eight corners");
    let mut neighbours = Vec::new();
    let mut torus_cut = false;
    for d in Dir::ALL {
        for ws in block.face(d) {
            let wall = &complex.walls[ws.wall.index()];
            torus_cut |= walls[ws.wall.index()].torus_cut;
            let (Some(_), Some(_)) = (wall.sides[0], wall.sides[1]) else {
                continue;
            };
            let other = wall.sides[usize::from(1 - ws.side)].expect("an inner wall");
            neighbours.push(Neighbour {
                wall: ws.wall,
                face: face(d),
                block: other.block,
                block_face: face(other.face),
                transition: transition(&across(mesh, complex, ws.wall, ws.side)?),
            });
        }
    }
    Ok(Block {
        id: b,
        dims_f64: block.dims.clone().map(|d| d.to_f64()),
        dims: block.dims.clone(),
        faces: Dir::ALL
            .into_iter()
            .map(|d| BlockFace {
                face: face(d),
                walls: (block.face(d).iter())
                    .map(|ws| WallRef {
                        wall: ws.wall,
                        side: ws.side,
                    })
                    .collect(),
            })
            .collect(),
        corners,
        neighbours,
        self_adjacent: block.is_self_adjacent(&complex.walls),
        torus_cut,
        chart: transition(&complex.cell_chart.get(first.index())),
        cells,
    })
}

/// The map from the chart of the block on side `side` of inner wall `w` to
/// the chart of the block on its other side, through the wall's first facet.
fn across<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    w: WallId,
    side: u8,
) -> std::result::Result<Map, InternalError> {
    let f = complex.walls[w.index()].facets[0];
    let h = side_half(mesh, complex.facet_flip.get(f.index()), f, side)
        .ok_or_else(|| broken(format!("wall {w} has no side {side} at facet {f}")))?;
    let o = side_half(mesh, complex.facet_flip.get(f.index()), f, 1 - side)
        .ok_or_else(|| broken(format!("wall {w} has no side {} at facet {f}", 1 - side)))?;
    let (c, d) = (mesh.half_facet_cell(h), mesh.half_facet_cell(o));
    Ok(complex
        .cell_chart
        .get(c.index())
        .inverse()
        .then(&mesh.transition(h))
        .then(&complex.cell_chart.get(d.index())))
}

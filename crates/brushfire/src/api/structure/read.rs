//! Reading a complex's JSON back into a [`Complex`] over its mesh, strictly:
//! every id in range, every element listed once, every cross-reference
//! agreeing; what the mesh and the maps imply is left to the validator.

use std::path::Path;

use rustc_hash::FxHashMap;

use super::build::{face_dir, side_half};
use super::{Structure, SCHEMA_VERSION};
use crate::api::input::{Input, Source};
use crate::api::run::{run, with_mesh, Complexes, MeshComplex, MeshRef, Which};
use crate::cells::CellMesh;
use crate::complex::{self, BlockFace as Bf, Complex, WallSide as Ws};
use crate::error::{InputError, InputErrorKind, Location, Result};
use crate::frame::{Rotation, Transition as Map};
use crate::ids::{ArcId, BlockId, CellId, EdgeId, NodeId, VertexId, WallId};
use crate::pipeline::Options;
use crate::sparse::{Bits, Sparse};

/// What a complex's JSON file holds: one complex, or every complex of a run
/// (`brushfire complex --all`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Collection {
    /// [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// The complexes, in [`Which::ALL`] order.
    pub complexes: Vec<Structure>,
}

impl Collection {
    /// As JSON, as [`Structure::to_json`].
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("a collection always serializes");
        s.push('\n');
        s
    }
}

/// A complex read from a file, on the mesh it lives on.
#[derive(Debug)]
pub struct Loaded {
    input: Input,
    which: Which,
    complex: Complex,
    split_self_adjacent: bool,
    /// For a refined parametrization: the run that remade its mesh.
    rerun: Option<Complexes>,
}

impl Loaded {
    /// The complex with its mesh, for [`validate`](crate::validate),
    /// [`write`](crate::write) and pictures.
    pub fn get(&self) -> MeshComplex<'_> {
        let mesh = mesh_of(&self.input, self.rerun.as_ref(), self.which);
        MeshComplex::new(
            self.which,
            &self.complex,
            mesh,
            &self.input,
            self.split_self_adjacent,
        )
    }
}

/// The mesh a loaded complex lives on.
fn mesh_of<'a>(input: &'a Input, rerun: Option<&'a Complexes>, which: Which) -> MeshRef<'a> {
    match (rerun, input.source()) {
        (Some(run), _) => run.get(which).expect("checked when loaded").mesh(),
        (None, Source::Hex(m)) => MeshRef::Hex(m),
        (None, Source::Param(p)) => MeshRef::Tet(&p.mesh),
    }
}

/// Parse a complex file (one complex or a collection) without a mesh.
///
/// Errors name the line of a JSON error, or the element at fault.
pub fn parse(path: &Path, text: &str) -> Result<Vec<Structure>> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| json_error(path, &e))?;
    let list = if value.get("complexes").is_some() {
        let c: Collection = serde_json::from_value(value).map_err(|e| shape_error(path, &e))?;
        check_version(path, c.schema_version)?;
        c.complexes
    } else {
        vec![serde_json::from_value(value).map_err(|e| shape_error(path, &e))?]
    };
    for s in &list {
        check_version(path, s.schema_version)?;
    }
    Ok(list)
}

fn check_version(path: &Path, v: u32) -> Result<()> {
    if v == SCHEMA_VERSION {
        return Ok(());
    }
    Err(InputError::new(
        path,
        Location::File,
        InputErrorKind::Unsupported(format!(
            "schema_version {v} (this reader knows {SCHEMA_VERSION})"
        )),
    )
    .into())
}

fn json_error(path: &Path, e: &serde_json::Error) -> crate::Error {
    let kind = if e.is_eof() {
        InputErrorKind::Truncated {
            expected: "the rest of the JSON document".into(),
        }
    } else {
        InputErrorKind::Syntax {
            expected: "JSON".into(),
            found: e.to_string(),
        }
    };
    InputError::new(path, Location::Line(e.line().max(1)), kind).into()
}

fn shape_error(path: &Path, e: &serde_json::Error) -> crate::Error {
    InputError::new(
        path,
        Location::File,
        InputErrorKind::Syntax {
            expected: "a complex as docs/complex.schema.json describes".into(),
            found: e.to_string(),
        },
    )
    .into()
}

/// Read `path` and load each complex in it over `input`'s mesh (for a
/// parametrization whose complexes live on a refinement, the mesh is made
/// again by running the pipeline, and must have the hash the file names).
///
/// ```
/// use brushfire::{generate, run, structure, validate, Options};
///
/// let input = generate::staircase().input(2)?;
/// let complexes = run(&input, &Options::default())?;
/// let json = complexes.mc().structure()?.to_json();
/// let loaded = structure::load(&input, "mc.json".as_ref(), &json)?;
/// assert!(validate(&loaded[0].get()).is_valid());
/// # Ok::<(), brushfire::Error>(())
/// ```
pub fn load(input: &Input, path: &Path, text: &str) -> Result<Vec<Loaded>> {
    parse(path, text)?
        .iter()
        .map(|s| load_one(input, path, s))
        .collect()
}

/// Read the file at `path` and [`load`] it.
pub fn read(input: &Input, path: impl AsRef<Path>) -> Result<Vec<Loaded>> {
    let path = path.as_ref();
    let text = crate::io::read_text(path)?;
    load(input, path, &text)
}

fn which_of(name: &str) -> Option<Which> {
    Which::ALL.into_iter().find(|w| w.name() == name)
}

fn load_one(input: &Input, path: &Path, s: &Structure) -> Result<Loaded> {
    let file_err = |what: String| -> crate::Error {
        InputError::new(path, Location::File, InputErrorKind::BadComplex(what)).into()
    };
    let which = which_of(&s.complex).ok_or_else(|| {
        file_err(format!(
            "unknown complex `{}` (raw, MC+, MC, BC or BC-)",
            s.complex
        ))
    })?;
    let (kind, hash) = match input.source() {
        Source::Hex(m) => ("hex", super::hash::mesh_sha256(&**m)),
        Source::Param(p) => ("tet", super::hash::mesh_sha256(&p.mesh)),
    };
    if s.input.kind != kind || s.input.sha256 != hash {
        return Err(file_err(format!(
            "it is a complex of another input (a {} mesh with SHA-256 {}; this input is a {kind} mesh with {hash})",
            s.input.kind, s.input.sha256
        )));
    }
    let rerun = if s.mesh.refined {
        let Source::Param(_) = input.source() else {
            return Err(file_err("a hex mesh is never refined".into()));
        };
        let options = Options {
            validate: false,
            base_complex: matches!(which, Which::Bc | Which::BcReduced),
            split_self_adjacent: s.mesh.split_self_adjacent,
            ..Options::default()
        };
        let c = run(input, &options)?;
        let made = c
            .get(which)
            .map(|m| with_mesh!(m.mesh(), m => super::hash::mesh_sha256(m)));
        if made.as_deref() != Some(s.mesh.sha256.as_str()) {
            return Err(file_err(
                "its refined mesh is not the one Brushfire makes from this input".into(),
            ));
        }
        Some(c)
    } else {
        if s.mesh.sha256 != hash {
            return Err(file_err("its mesh is not this input's".into()));
        }
        None
    };
    let complex = with_mesh!(mesh_of(input, rerun.as_ref(), which), m => build(m, path, s))?;
    Ok(Loaded {
        input: input.clone(),
        which,
        complex,
        split_self_adjacent: s.mesh.split_self_adjacent,
        rerun,
    })
}

/// An error at element `index` of kind `kind`.
fn at(path: &Path, kind: &'static str, index: usize, what: String) -> crate::Error {
    InputError::new(
        path,
        Location::Element { kind, index },
        InputErrorKind::BadComplex(what),
    )
    .into()
}

/// Ids checked against a count.
struct Range<'a> {
    path: &'a Path,
    kind: &'static str,
}

impl Range<'_> {
    fn check(&self, index: usize, id: u32, what: &str, count: usize) -> Result<usize> {
        if (id as usize) < count {
            Ok(id as usize)
        } else {
            Err(at(
                self.path,
                self.kind,
                index,
                format!("{what} {id} is out of range (there are {count})"),
            ))
        }
    }
}

fn build<M: CellMesh>(mesh: &M, path: &Path, s: &Structure) -> Result<Complex> {
    let counts = [
        ("vertices", s.mesh.vertices, mesh.vertex_count()),
        ("edges", s.mesh.edges, mesh.edge_count()),
        ("facets", s.mesh.facets, mesh.facet_count()),
        ("cells", s.mesh.cells, mesh.cell_count()),
    ];
    for (what, file, ours) in counts {
        if file != ours {
            return Err(InputError::new(
                path,
                Location::File,
                InputErrorKind::BadComplex(format!(
                    "the file's mesh has {file} {what}, this one {ours}"
                )),
            )
            .into());
        }
    }
    let (nb, nw, na, nn) = (s.blocks.len(), s.walls.len(), s.arcs.len(), s.nodes.len());
    let ids = |kind: &'static str, ids: &mut dyn Iterator<Item = u32>| -> Result<()> {
        for (i, id) in ids.enumerate() {
            if id as usize != i {
                return Err(at(path, kind, i, format!("its id is {id}, not {i}")));
            }
        }
        Ok(())
    };
    ids("block", &mut s.blocks.iter().map(|b| b.id.0))?;
    ids("wall", &mut s.walls.iter().map(|w| w.id.index() as u32))?;
    ids("arc", &mut s.arcs.iter().map(|a| a.id.index() as u32))?;
    ids("node", &mut s.nodes.iter().map(|n| n.id.index() as u32))?;
    if nb == 0 {
        return Err(at(path, "block", 0, "the complex has no blocks".into()));
    }

    // Cells to blocks.
    let mut cell_block = vec![BlockId(u32::MAX); mesh.cell_count()];
    let r = Range {
        path,
        kind: "block",
    };
    for (b, block) in s.blocks.iter().enumerate() {
        if block.cells.is_empty() {
            return Err(at(path, "block", b, "it has no cells".into()));
        }
        for c in &block.cells {
            let c = r.check(b, c.0, "cell", mesh.cell_count())?;
            if cell_block[c].0 != u32::MAX {
                return Err(at(
                    path,
                    "block",
                    b,
                    format!("cell {c} is also in block {}", cell_block[c]),
                ));
            }
            cell_block[c] = BlockId::new(b);
        }
    }
    if let Some(c) = cell_block.iter().position(|b| b.0 == u32::MAX) {
        return Err(at(path, "cell", c, "it is in no block".into()));
    }

    // Facets to walls, and which side each half-facet is on.
    let mut facet_wall: Vec<Option<WallId>> = vec![None; mesh.facet_count()];
    let mut facet_flip = vec![false; mesh.facet_count()];
    let r = Range { path, kind: "wall" };
    for (w, wall) in s.walls.iter().enumerate() {
        if wall.facets.is_empty() {
            return Err(at(path, "wall", w, "it has no facets".into()));
        }
        for f in &wall.facets {
            let f = r.check(w, f.0, "facet", mesh.facet_count())?;
            if let Some(other) = facet_wall[f] {
                return Err(at(path, "wall", w, format!("facet {f} is also on {other}")));
            }
            facet_wall[f] = Some(WallId::new(w));
        }
        for f in &wall.flipped {
            let f = r.check(w, f.0, "flipped facet", mesh.facet_count())?;
            if facet_wall[f] != Some(WallId::new(w)) {
                return Err(at(
                    path,
                    "wall",
                    w,
                    format!("flipped facet {f} is not its own"),
                ));
            }
            facet_flip[f] = true;
        }
        let boundary = mesh.facet_half_facets(wall.facets[0])[1].is_none();
        let want = if boundary { 1 } else { 2 };
        if wall.sides.len() != want || wall.boundary != boundary {
            return Err(at(
                path,
                "wall",
                w,
                format!(
                    "it lists {} sides and boundary = {}, but its first facet is {}",
                    wall.sides.len(),
                    wall.boundary,
                    if boundary {
                        "on the boundary"
                    } else {
                        "inside"
                    }
                ),
            ));
        }
        for side in &wall.sides {
            r.check(w, side.block.0, "block", nb)?;
        }
        for a in &wall.arcs {
            r.check(w, a.index() as u32, "arc", na)?;
        }
    }

    // Cell charts: each block's first cell as the file says, the others
    // developed across the facets inside the block (then across its own
    // wall facets for cells those do not reach; the validator judges).
    let mut cell_chart = vec![Map::identity(); mesh.cell_count()];
    let mut reached = vec![false; mesh.cell_count()];
    for (b, block) in s.blocks.iter().enumerate() {
        let first = block.cells[0].index();
        cell_chart[first] = map(path, "block", b, &block.chart)?;
        reached[first] = true;
        for through_walls in [false, true] {
            let mut queue: Vec<CellId> = block
                .cells
                .iter()
                .copied()
                .filter(|c| reached[c.index()])
                .collect();
            while let Some(c) = queue.pop() {
                for local in 0..M::FACETS_PER_CELL {
                    let f = mesh.cell_facets(c)[local];
                    if facet_wall[f.index()].is_some() && !through_walls {
                        continue;
                    }
                    let h = mesh.half_facet(c, local);
                    let [h0, h1] = mesh.facet_half_facets(f);
                    let Some(other) = (if h0 == Some(h) { h1 } else { h0 }) else {
                        continue;
                    };
                    let d = mesh.half_facet_cell(other);
                    if reached[d.index()] || cell_block[d.index()].index() != b {
                        continue;
                    }
                    cell_chart[d.index()] = mesh.transition(other).then(&cell_chart[c.index()]);
                    reached[d.index()] = true;
                    queue.push(d);
                }
            }
        }
    }

    // Walls.
    let mut walls = Vec::with_capacity(nw);
    for (w, wall) in s.walls.iter().enumerate() {
        let mut sides: [Option<Bf>; 2] = [None, None];
        for (k, side) in wall.sides.iter().enumerate() {
            sides[k] = Some(Bf {
                block: side.block,
                face: face_dir(side.face),
            });
        }
        // The rotation from side 1's block chart to side 0's, through the
        // first facet.
        let side_rotation = match sides {
            [Some(_), Some(_)] => {
                let f = wall.facets[0];
                let flip = facet_flip[f.index()];
                let (h0, h1) = (side_half(mesh, flip, f, 0), side_half(mesh, flip, f, 1));
                let (Some(h0), Some(h1)) = (h0, h1) else {
                    return Err(at(path, "wall", w, "its first facet has one side".into()));
                };
                let (c0, c1) = (mesh.half_facet_cell(h0), mesh.half_facet_cell(h1));
                cell_chart[c1.index()]
                    .inverse()
                    .then(&mesh.transition(h1))
                    .then(&cell_chart[c0.index()])
                    .rotation
            }
            _ => Rotation::IDENTITY,
        };
        walls.push(complex::Wall {
            facets: wall.facets.clone(),
            sides,
            side_rotation,
            distance: wall.distance.clone(),
            reach: wall.distance.clone(),
            area: wall.area.clone(),
            touches_singularity: wall.singular,
            touches_singular_arc: wall
                .facets
                .iter()
                .any(|&f| mesh.facet_edges(f).iter().any(|&e| mesh.is_singular(e))),
            feature: wall.feature,
            arcs: wall.arcs.clone(),
        });
    }

    // Blocks, with every face list agreeing with the walls' sides.
    let mut blocks = Vec::with_capacity(nb);
    let r = Range {
        path,
        kind: "block",
    };
    for (b, block) in s.blocks.iter().enumerate() {
        let mut faces: [Vec<Ws>; 6] = Default::default();
        if block.faces.len() != 6 {
            return Err(at(
                path,
                "block",
                b,
                format!("it has {} faces, not 6", block.faces.len()),
            ));
        }
        for (k, face) in block.faces.iter().enumerate() {
            if face.face.index() != k {
                return Err(at(
                    path,
                    "block",
                    b,
                    format!("face {k} is `{}`, not `{}`", face.face, super::Face::ALL[k]),
                ));
            }
            for ws in &face.walls {
                let w = r.check(b, ws.wall.index() as u32, "wall", nw)?;
                let named = walls[w].sides.get(usize::from(ws.side)).copied().flatten();
                if named
                    != Some(Bf {
                        block: BlockId::new(b),
                        face: face_dir(face.face),
                    })
                {
                    return Err(at(
                        path,
                        "block",
                        b,
                        format!(
                            "its face {} lists side {} of wall {w}, which lies elsewhere",
                            face.face, ws.side
                        ),
                    ));
                }
                faces[k].push(Ws {
                    wall: ws.wall,
                    side: ws.side,
                });
            }
        }
        blocks.push(complex::Block {
            dims: block.dims.clone(),
            cell_count: block.cells.len(),
            faces,
        });
    }
    for (w, wall) in walls.iter().enumerate() {
        for (k, side) in wall.sides.iter().enumerate() {
            let Some(bf) = side else { continue };
            let listed = blocks[bf.block.index()].faces[bf.face.index()]
                .iter()
                .any(|ws| ws.wall.index() == w && usize::from(ws.side) == k);
            if !listed {
                return Err(at(
                    path,
                    "wall",
                    w,
                    format!(
                        "side {k} is on face {} of block {}, which does not list it",
                        bf.face, bf.block
                    ),
                ));
            }
        }
    }

    // Arcs: their edges from consecutive vertices.
    let mut edge_of: FxHashMap<(u32, u32), EdgeId> = FxHashMap::default();
    edge_of.reserve(mesh.edge_count());
    for e in 0..mesh.edge_count() {
        let [a, b] = mesh.edge_vertices(EdgeId::new(e));
        edge_of.insert((a.0.min(b.0), a.0.max(b.0)), EdgeId::new(e));
    }
    let mut edge_arc: Vec<Option<ArcId>> = vec![None; mesh.edge_count()];
    let mut arcs = Vec::with_capacity(na);
    let r = Range { path, kind: "arc" };
    for (a, arc) in s.arcs.iter().enumerate() {
        for n in arc.nodes {
            r.check(a, n.index() as u32, "node", nn)?;
        }
        for w in &arc.walls {
            r.check(a, w.index() as u32, "wall", nw)?;
        }
        for sector in &arc.sectors {
            r.check(a, sector.block.0, "block", nb)?;
        }
        let sectors_ok = arc.sectors.len() + usize::from(arc.boundary) == arc.walls.len();
        if arc.vertices.len() < 2 || !sectors_ok || arc.walls.is_empty() {
            return Err(at(
                path,
                "arc",
                a,
                format!(
                    "it has {} vertices, {} walls and {} sectors (at least 2 vertices, at least one wall, a sector between consecutive walls)",
                    arc.vertices.len(),
                    arc.walls.len(),
                    arc.sectors.len()
                ),
            ));
        }
        let mut edges = Vec::with_capacity(arc.vertices.len() - 1);
        for pair in arc.vertices.windows(2) {
            let (x, y) = (pair[0].0, pair[1].0);
            let e = *edge_of.get(&(x.min(y), x.max(y))).ok_or_else(|| {
                at(
                    path,
                    "arc",
                    a,
                    format!("vertices {x} and {y} share no edge"),
                )
            })?;
            if let Some(other) = edge_arc[e.index()] {
                return Err(at(path, "arc", a, format!("edge {e} is also on {other}")));
            }
            edge_arc[e.index()] = Some(ArcId::new(a));
            edges.push(e);
        }
        arcs.push(complex::Arc {
            edges,
            nodes: arc.nodes,
            walls: arc.walls.clone(),
            sectors: arc
                .sectors
                .iter()
                .map(|s| complex::Sector {
                    block: s.block,
                    quarter_turns: s.quarter_turns,
                })
                .collect(),
            singular: arc.singular,
            feature: arc.feature,
            boundary: arc.boundary,
        });
    }

    // Nodes.
    let mut vertex_node: Vec<Option<NodeId>> = vec![None; mesh.vertex_count()];
    let mut nodes = Vec::with_capacity(nn);
    let r = Range { path, kind: "node" };
    for (n, node) in s.nodes.iter().enumerate() {
        let v = r.check(n, node.vertex.0, "vertex", mesh.vertex_count())?;
        if let Some(other) = vertex_node[v] {
            return Err(at(path, "node", n, format!("vertex {v} is also {other}")));
        }
        vertex_node[v] = Some(NodeId::new(n));
        for a in &node.arcs {
            r.check(n, a.index() as u32, "arc", na)?;
        }
        nodes.push(complex::Node {
            vertex: VertexId::new(v),
            arcs: node.arcs.clone(),
            singular: node.singular,
        });
    }
    for (a, arc) in arcs.iter().enumerate() {
        let ends = [arc.nodes[0], arc.nodes[1]].map(|n| nodes[n.index()].vertex);
        let (first, last) = (
            s.arcs[a].vertices[0],
            *s.arcs[a].vertices.last().expect("two"),
        );
        if ends != [first, last] {
            return Err(at(
                path,
                "arc",
                a,
                "its vertices do not run from its first node to its second".into(),
            ));
        }
    }

    let facet_cut = if s.walls.iter().any(|w| w.torus_cut) {
        let mut cut = vec![false; mesh.facet_count()];
        for w in s.walls.iter().filter(|w| w.torus_cut) {
            for f in &w.facets {
                cut[f.index()] = true;
            }
        }
        cut
    } else {
        Vec::new()
    };
    Ok(Complex {
        blocks,
        walls,
        arcs,
        nodes,
        cell_block,
        cell_chart: crate::complex::CellCharts::Exact(cell_chart),
        facet_wall: Sparse::from_dense(&facet_wall),
        facet_flip: Bits::from_bools(&facet_flip),
        edge_arc: Sparse::from_dense(&edge_arc),
        vertex_node: Sparse::from_dense(&vertex_node),
        torus_splits: s.torus_splits,
        facet_cut,
    })
}

/// A transition as written, checked.
fn map(path: &Path, kind: &'static str, index: usize, t: &super::Transition) -> Result<Map> {
    let rotation = Rotation::all()
        .nth(usize::from(t.rotation))
        .ok_or_else(|| {
            at(
                path,
                kind,
                index,
                format!("rotation {} is not in 0..24", t.rotation),
            )
        })?;
    let written = super::build::transition(&Map::new(rotation, t.shift.clone()));
    if written.matrix != t.matrix {
        return Err(at(
            path,
            kind,
            index,
            format!(
                "rotation {} does not have the matrix {:?}",
                t.rotation, t.matrix
            ),
        ));
    }
    Ok(Map::new(rotation, t.shift.clone()))
}

/// Where the file's fields that follow from the loaded complex disagree
/// with what it implies: `None` when they all agree.
pub(crate) fn first_difference(file: &Structure, ours: &Structure) -> Option<String> {
    let (a, b) = (
        serde_json::to_value(file).expect("serializes"),
        serde_json::to_value(ours).expect("serializes"),
    );
    diff("", &a, &b)
}

fn diff(at: &str, a: &serde_json::Value, b: &serde_json::Value) -> Option<String> {
    use serde_json::Value as V;
    match (a, b) {
        (V::Object(x), V::Object(y)) => x.iter().find_map(|(k, v)| {
            let w = y.get(k).unwrap_or(&V::Null);
            diff(&format!("{at}.{k}"), v, w)
        }),
        (V::Array(x), V::Array(y)) if x.len() == y.len() => (x.iter().zip(y))
            .enumerate()
            .find_map(|(i, (v, w))| diff(&format!("{at}[{i}]"), v, w)),
        _ if a == b => None,
        _ => Some(format!(
            "{}: the file has {}, the complex it describes {}",
            at.trim_start_matches('.'),
            crate::error::abbreviate(&a.to_string()),
            crate::error::abbreviate(&b.to_string())
        )),
    }
}

impl Loaded {
    /// Check the fields the complex implies (positions, lengths, corners,
    /// neighbours, rectangles, flags) against the file's: `Ok` when they
    /// agree. Run it on a complex the validator accepts.
    pub fn check_derived(&self, file: &Structure, path: &Path) -> Result<()> {
        let ours = self.get().structure()?;
        match first_difference(file, &ours) {
            None => Ok(()),
            Some(d) => {
                Err(InputError::new(path, Location::File, InputErrorKind::BadComplex(d)).into())
            }
        }
    }
}

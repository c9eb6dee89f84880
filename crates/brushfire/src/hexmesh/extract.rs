//! Hex extraction through φ⁻¹∘σ⁻¹ (APPLICATIONS §1.7 step 5): the hex
//! vertices are made element by element of the complex — nodes, then the
//! points along arcs, then wall interiors, then block interiors — each
//! once, and every block's unit cells look their corners up in the same
//! maps, so the mesh is conforming across walls and at T-joints by
//! construction.

use std::collections::HashMap;

use super::embed::{BlockCells, Embedded};
use super::layout::{Layout, Owner};
use super::sigma::{BlockSigma, Combination, Fan, Q3};
use crate::complex::Complex;
use crate::error::InternalError;
use crate::exact::Rational;
use crate::frame::{Axis, Dir};
use crate::ids::{ArcId, BlockId, NodeId, WallId};

use crate::param::geom::P3;
use crate::shapes::hex::CORNER_PARAMS;

/// What a hex vertex is made for: the element of the complex whose inside
/// holds it, and where in that element.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Key {
    /// A node.
    Node(NodeId),
    /// The `k`-th grid point along an arc from its first node (0 < k < ℓ).
    Arc(ArcId, u64),
    /// A grid point inside a wall, in its side-0 patch's quantized
    /// rectangle, from its low corner along its two in-plane axes.
    Wall(WallId, [i64; 2]),
    /// A grid point inside a block's quantized box.
    Block(BlockId, Q3),
}

/// The hexes and vertices made from a complex.
#[derive(Clone, Debug, Default)]
pub(crate) struct Extracted {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Per vertex, true when it lies on a singular arc.
    pub vertex_singular: Vec<bool>,
    /// Hex corners in VTK order, positively oriented in the block's chart.
    pub hexes: Vec<[u32; 8]>,
    /// Per hex, its block.
    pub hex_block: Vec<u32>,
    /// Per hex, its unit cell's low corner in the block's quantized box.
    pub hex_grid: Vec<[u32; 3]>,
    /// Per singular arc, its hex edges in order (vertex pairs).
    pub singular_edges: Vec<(ArcId, [u32; 2])>,
}

fn broken(message: String) -> InternalError {
    InternalError::new("hex meshing", message)
}

fn rational(q: &Q3) -> P3 {
    q.map(Rational::from_int)
}

/// The state of one extraction.
struct Extraction<'a, M> {
    complex: &'a Complex,
    layout: &'a Layout,
    sigmas: &'a [BlockSigma],
    cells: Vec<BlockCells<'a, M>>,
    /// Per segment, its quantized length.
    lengths: &'a [u64],
    /// Per arc, its quantized length.
    arc_length: Vec<u64>,
    /// Per segment of an arc, the quantized length of the arc before it.
    offset: Vec<u64>,
    ids: HashMap<Key, u32>,
    out: Extracted,
}

/// Extract the hex mesh of `complex` over `mesh` whose segments are
/// `lengths` long, through the blocks' σ.
pub(crate) fn extract<M: Embedded>(
    mesh: &M,
    complex: &Complex,
    layout: &Layout,
    sigmas: &[BlockSigma],
    lengths: &[u64],
) -> Result<Extracted, InternalError> {
    let mut offset = vec![0; lengths.len()];
    let arc_length = layout
        .arc_segments
        .iter()
        .map(|segments| {
            let mut sum = 0;
            for &s in segments {
                offset[s] = sum;
                sum += lengths[s];
            }
            sum
        })
        .collect();
    let mut x = Extraction {
        complex,
        layout,
        sigmas,
        cells: BlockCells::all(mesh, complex),
        lengths,
        arc_length,
        offset,
        ids: HashMap::new(),
        out: Extracted::default(),
    };
    x.nodes(mesh);
    x.arcs()?;
    x.walls()?;
    x.block_interiors()?;
    x.hexes()?;
    x.singular_edges()?;
    Ok(x.out)
}

impl<M: Embedded> Extraction<'_, M> {
    fn add(&mut self, key: Key, at: [f64; 3], singular: bool) {
        let id = self.out.positions.len() as u32;
        self.out.positions.push(at);
        self.out.vertex_singular.push(singular);
        self.ids.insert(key, id);
    }

    /// The space position of continuous point `p` of block `b`.
    fn place(&self, b: usize, p: &Combination) -> Result<[f64; 3], InternalError> {
        self.cells[b].place(p).ok_or_else(|| {
            broken(format!(
                "no cell of block b{b} holds the point {:?}",
                p.exact()
            ))
        })
    }

    fn nodes(&mut self, mesh: &M) {
        for (n, node) in self.complex.nodes.iter().enumerate() {
            let singular = node
                .arcs
                .iter()
                .any(|a| self.complex.arcs[a.index()].singular);
            self.add(
                Key::Node(NodeId::new(n)),
                mesh.position(node.vertex),
                singular,
            );
        }
    }

    /// Points along arcs: σ is affine along each segment, so the points of
    /// a segment `ℓ` long lie at `k/ℓ` of its way.
    fn arcs(&mut self) -> Result<(), InternalError> {
        // Per segment, one place it lies: block, and its ends from the
        // arc's first node's side.
        let mut first: Vec<Option<(usize, P3, P3)>> = vec![None; self.lengths.len()];
        for (b, tiles) in self.layout.block_tiles.iter().enumerate() {
            for e in tiles.iter().flat_map(|t| &t.edges) {
                let (s, t) = if e.forward {
                    (&e.from, &e.to)
                } else {
                    (&e.to, &e.from)
                };
                first[e.segment].get_or_insert_with(|| (b, s.clone(), t.clone()));
            }
        }
        for (a, segments) in self.layout.arc_segments.iter().enumerate() {
            let singular = self.complex.arcs[a].singular;
            for &s in segments {
                let (b, start, end) = first[s]
                    .clone()
                    .ok_or_else(|| broken(format!("segment {s} of arc a{a} bounds no tile")))?;
                let l = self.lengths[s];
                let skip_start = usize::from(self.offset[s] == 0);
                for k in skip_start as u64..l {
                    let t = Rational::new(k as i64, l as i64).expect("ℓ > 0");
                    let p = Combination(vec![(&Rational::ONE - &t, &start), (t, &end)]);
                    let at = self.place(b, &p)?;
                    self.add(Key::Arc(ArcId::new(a), self.offset[s] + k), at, singular);
                }
            }
        }
        Ok(())
    }

    /// Grid points inside walls, through σ⁻¹ of their side-0 tiles.
    fn walls(&mut self) -> Result<(), InternalError> {
        for w in 0..self.complex.walls.len() {
            let b = self.complex.walls[w].sides[0]
                .expect("every wall has side 0")
                .block
                .index();
            for &t in &self.layout.wall_tiles[w] {
                let tile = &self.layout.block_tiles[b][t];
                let fan = self.sigmas[b].fan(tile.face, t);
                let [i, j] = tile.plane_axes();
                let mut points = Vec::new();
                for x in fan.qlo[i]..=fan.qhi[i] {
                    for y in fan.qlo[j]..=fan.qhi[j] {
                        let mut q = fan.qlo;
                        q[i] = x;
                        q[j] = y;
                        let key = self.key_in(b, fan, q)?;
                        if matches!(key, Key::Wall(..)) && !self.ids.contains_key(&key) {
                            let p = self.sigmas[b].surface_preimage(tile.face, &rational(&q))?;
                            points.push((key, self.place(b, &p)?));
                        }
                    }
                }
                for (key, at) in points {
                    if !self.ids.contains_key(&key) {
                        self.add(key, at, false);
                    }
                }
            }
        }
        Ok(())
    }

    /// Grid points inside blocks, through σ⁻¹ along rays from the centre.
    fn block_interiors(&mut self) -> Result<(), InternalError> {
        for b in 0..self.complex.blocks.len() {
            let size = self.sigmas[b].size;
            for x in 1..size[0] {
                for y in 1..size[1] {
                    for z in 1..size[2] {
                        let q = [x, y, z];
                        let p = self.sigmas[b].preimage(&rational(&q))?;
                        let at = self.place(b, &p)?;
                        self.add(Key::Block(BlockId::new(b), q), at, false);
                    }
                }
            }
        }
        Ok(())
    }

    /// Every block's unit cells, their corners looked up by what holds them.
    fn hexes(&mut self) -> Result<(), InternalError> {
        for b in 0..self.complex.blocks.len() {
            let size = self.sigmas[b].size;
            for x in 0..size[0] {
                for y in 0..size[1] {
                    for z in 0..size[2] {
                        let mut hex = [0u32; 8];
                        for (k, d) in CORNER_PARAMS.iter().enumerate() {
                            let q = [x + d[0], y + d[1], z + d[2]];
                            let key = self.key(b, q)?;
                            hex[k] = *self.ids.get(&key).ok_or_else(|| {
                                broken(format!(
                                    "block b{b}'s grid point {q:?} ({key:?}) has no vertex"
                                ))
                            })?;
                        }
                        self.out.hexes.push(hex);
                        self.out.hex_block.push(b as u32);
                        self.out.hex_grid.push([x, y, z].map(|c| c as u32));
                    }
                }
            }
        }
        Ok(())
    }

    /// What holds grid point `q` of block `b`.
    fn key(&self, b: usize, q: Q3) -> Result<Key, InternalError> {
        let sigma = &self.sigmas[b];
        let face = Axis::ALL.into_iter().find_map(|a| {
            let i = a.index();
            (q[i] == 0 || q[i] == sigma.size[i]).then(|| Dir::new(a, q[i] != 0))
        });
        let Some(face) = face else {
            return Ok(Key::Block(BlockId::new(b), q));
        };
        let fan = sigma
            .tile_at(face, &q)
            .ok_or_else(|| broken(format!("no tile of block b{b} holds grid point {q:?}")))?;
        self.key_in(b, fan, q)
    }

    /// What holds grid point `q` of tile `fan` of block `b`: a node or a
    /// point of an arc on its boundary, else a point of its wall.
    fn key_in(&self, b: usize, fan: &Fan, q: Q3) -> Result<Key, InternalError> {
        let on = |s: &Q3, e: &Q3| (0..3).all(|i| s[i].min(e[i]) <= q[i] && q[i] <= s[i].max(e[i]));
        let mut cut = None;
        for e in &fan.edges {
            if !on(&e.from, &e.to) {
                continue;
            }
            match self.layout.segments[e.segment].owner {
                Owner::Arc(a) => {
                    let start = if e.forward { e.from } else { e.to };
                    let d: u64 = (0..3).map(|i| (q[i] - start[i]).unsigned_abs()).sum();
                    let k = self.offset[e.segment] + d;
                    let arc = &self.complex.arcs[a.index()];
                    return Ok(if k == 0 {
                        Key::Node(arc.nodes[0])
                    } else if k == self.arc_length[a.index()] {
                        Key::Node(arc.nodes[1])
                    } else {
                        Key::Arc(a, k)
                    });
                }
                Owner::Cut(_) => cut = Some(()),
            }
        }
        let tile = &self.layout.block_tiles[b][fan.tile];
        let w = tile.wall;
        let [i, j] = tile.plane_axes();
        if cut.is_some() || tile.side == 0 {
            return Ok(Key::Wall(w, [q[i], q[j]]));
        }
        // Into the side-0 block's quantized box: centre to centre, turned.
        let wall = &self.complex.walls[w.index()];
        let b0 = wall.sides[0].expect("every wall has side 0").block.index();
        let &[t0] = &self.layout.wall_tiles[w.index()][..] else {
            return Err(broken(format!("inner wall {w} is not one rectangle")));
        };
        let own = self.sigmas[b0].fan(self.layout.block_tiles[b0][t0].face, t0);
        let twice: Q3 = std::array::from_fn(|k| 2 * q[k] - fan.qlo[k] - fan.qhi[k]);
        let turned = wall.side_rotation.apply_int(twice);
        let there: Q3 = std::array::from_fn(|k| (turned[k] + own.qlo[k] + own.qhi[k]) / 2);
        let [i0, j0] = self.layout.block_tiles[b0][t0].plane_axes();
        Ok(Key::Wall(w, [there[i0], there[j0]]))
    }

    /// The hex edges along every singular arc, from its first node on.
    fn singular_edges(&mut self) -> Result<(), InternalError> {
        for (a, arc) in self.complex.arcs.iter().enumerate() {
            if !arc.singular {
                continue;
            }
            let l = self.arc_length[a];
            let id = |key: &Key| {
                self.ids
                    .get(key)
                    .copied()
                    .ok_or_else(|| broken(format!("arc a{a} has no vertex {key:?}")))
            };
            let point = |k: u64| {
                if k == 0 {
                    id(&Key::Node(arc.nodes[0]))
                } else if k == l {
                    id(&Key::Node(arc.nodes[1]))
                } else {
                    id(&Key::Arc(ArcId::new(a), k))
                }
            };
            for k in 0..l {
                let edge = [point(k)?, point(k + 1)?];
                self.out.singular_edges.push((ArcId::new(a), edge));
            }
        }
        Ok(())
    }
}

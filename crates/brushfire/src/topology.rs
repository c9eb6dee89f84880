//! Connectivity of a conforming cell mesh, for any cell shape: facets shared
//! by at most two cells, edges, and per edge its fan of facets and cells in
//! counter-clockwise order; with the manifold checks every input needs.

use std::path::Path;

use crate::cells::EdgeFan;
use crate::csr::{group_by_key, Csr};
use crate::error::{InputError, InputErrorKind, Location};
use crate::ids::{CellId, EdgeId, FacetId, VertexId};

/// Marks a missing second cell of a boundary facet.
pub(crate) const NO_CELL: u32 = u32::MAX;

/// Refuse two cells that share more than one facet: the same cell listed
/// twice (in any corner order), or two cells folded onto each other; no
/// conforming mesh has them. `across` holds per half-facet (`cell ·
/// facets_per_cell + local`) the opposite half-facet, or [`NO_CELL`].
pub(crate) fn check_shared_facets(
    across: &[u32],
    facets_per_cell: usize,
    path: &Path,
) -> Result<(), InputError> {
    for (c, halves) in across.chunks(facets_per_cell).enumerate() {
        let mut others: Vec<u32> = halves
            .iter()
            .filter(|&&h| h != NO_CELL)
            .map(|&h| h / facets_per_cell as u32)
            .collect();
        others.sort_unstable();
        if let Some(w) = others.windows(2).find(|w| w[0] == w[1]) {
            let other = w[0] as usize;
            return Err(InputError::new(
                path,
                Location::Element {
                    kind: "cell",
                    index: c.max(other),
                },
                InputErrorKind::SharedFacets(c.min(other)),
            ));
        }
    }
    Ok(())
}

/// The local topology of one cell shape.
pub(crate) struct Shape {
    /// Corners per cell.
    pub corners: usize,
    /// Each local facet's corners (for hexes, outward cycles).
    pub facets: &'static [&'static [usize]],
    /// Each local edge's corners.
    pub edges: &'static [[usize; 2]],
    /// Each local facet's local edges.
    pub facet_edges: &'static [&'static [usize]],
    /// For local edge `e` directed from `edges[e][0]` to `edges[e][1]` in a
    /// positively oriented cell: the local facets `[entry, exit]` met turning
    /// counter-clockwise about that direction.
    pub edge_facets: &'static [[usize; 2]],
}

/// The connectivity arrays.
#[derive(Clone, Debug, Default)]
pub(crate) struct Connectivity {
    /// Per cell (stride: facets per cell), its facets.
    pub cell_facets: Vec<FacetId>,
    /// Per cell (stride: edges per cell), its edges.
    pub cell_edges: Vec<EdgeId>,
    /// Per facet its half-facets (`cell · facets per cell + local`); the second
    /// is [`NO_CELL`] on the boundary.
    pub facet_halves: Vec<[u32; 2]>,
    /// Per facet (stride: corners per facet), its corners as seen from its first cell.
    pub facet_vertices: Vec<VertexId>,
    /// Per facet (same stride), its edges.
    pub facet_edges: Vec<EdgeId>,
    /// Per edge, its vertices, lower id first.
    pub edge_vertices: Vec<[VertexId; 2]>,
    fan_offsets: Vec<u32>,
    fan_facet_offsets: Vec<u32>,
    fan_facets: Vec<FacetId>,
    fan_cells: Vec<CellId>,
    /// Per edge, true on the boundary.
    pub edge_boundary: Vec<bool>,
}

impl Connectivity {
    /// Build the connectivity of `cells` (flat, `shape.corners` per cell, all
    /// positively oriented). `file_vertex` maps vertex ids to the file's
    /// numbering for messages.
    pub(crate) fn build(
        shape: &Shape,
        cells: &[VertexId],
        vertex_count: usize,
        path: &Path,
        file_vertex: &dyn Fn(VertexId) -> usize,
    ) -> Result<Connectivity, InputError> {
        let mut c = Connectivity::default();
        c.build_facets(shape, cells, path, file_vertex)?;
        c.build_edges(shape, cells);
        c.build_fans(shape, cells, path, file_vertex)?;
        c.check_vertex_manifold(shape, cells, vertex_count, path, file_vertex)?;
        Ok(c)
    }

    fn build_facets(
        &mut self,
        shape: &Shape,
        cells: &[VertexId],
        path: &Path,
        file_vertex: &dyn Fn(VertexId) -> usize,
    ) -> Result<(), InputError> {
        let (nc, fpc) = (cells.len() / shape.corners, shape.facets.len());
        let mut keyed: Vec<([u32; 4], u32)> = Vec::with_capacity(nc * fpc);
        for c in 0..nc {
            let corners = &cells[c * shape.corners..(c + 1) * shape.corners];
            for (f, local) in shape.facets.iter().enumerate() {
                let mut key = [u32::MAX; 4];
                for (k, &i) in local.iter().enumerate() {
                    key[k] = corners[i].0;
                }
                key.sort_unstable();
                keyed.push((key, (c * fpc + f) as u32));
            }
        }
        let groups = group_by_key(keyed);
        let nf = groups.slots.rows();
        self.cell_facets = vec![FacetId(0); nc * fpc];
        self.facet_halves = Vec::with_capacity(nf);
        for f in 0..nf {
            let slots = groups.slots.row(f);
            if slots.len() > 2 {
                return Err(InputError::new(
                    path,
                    Location::Element {
                        kind: "cell",
                        index: slots[0] as usize / fpc,
                    },
                    InputErrorKind::NonManifoldFacet {
                        vertices: groups.keys[f]
                            .iter()
                            .filter(|&&v| v != u32::MAX)
                            .map(|&v| file_vertex(VertexId(v)))
                            .collect(),
                        cells: slots.len(),
                    },
                ));
            }
            for &s in slots {
                self.cell_facets[s as usize] = FacetId::new(f);
            }
            let first = slots[0] as usize;
            let corners = &cells[(first / fpc) * shape.corners..];
            self.facet_vertices
                .extend(shape.facets[first % fpc].iter().map(|&i| corners[i]));
            self.facet_halves
                .push([slots[0], slots.get(1).copied().unwrap_or(NO_CELL)]);
        }
        let mut across = vec![NO_CELL; nc * fpc];
        for &[a, b] in &self.facet_halves {
            if b != NO_CELL {
                across[a as usize] = b;
                across[b as usize] = a;
            }
        }
        check_shared_facets(&across, fpc, path)
    }

    fn build_edges(&mut self, shape: &Shape, cells: &[VertexId]) {
        let (nc, epc, fpc) = (
            cells.len() / shape.corners,
            shape.edges.len(),
            shape.facets.len(),
        );
        let mut keyed: Vec<([u32; 2], u32)> = Vec::with_capacity(nc * epc);
        for c in 0..nc {
            let corners = &cells[c * shape.corners..(c + 1) * shape.corners];
            for (e, [a, b]) in shape.edges.iter().enumerate() {
                let (x, y) = (corners[*a].0, corners[*b].0);
                keyed.push(([x.min(y), x.max(y)], (c * epc + e) as u32));
            }
        }
        let groups = group_by_key(keyed);
        self.cell_edges = vec![EdgeId(0); nc * epc];
        self.edge_vertices = groups
            .keys
            .iter()
            .map(|k| [VertexId(k[0]), VertexId(k[1])])
            .collect();
        for id in 0..groups.slots.rows() {
            for &s in groups.slots.row(id) {
                self.cell_edges[s as usize] = EdgeId::new(id);
            }
        }
        self.facet_edges = self
            .facet_halves
            .iter()
            .flat_map(|&[s, _]| {
                let (c, f) = (s as usize / fpc, s as usize % fpc);
                shape.facet_edges[f].iter().map(move |&le| (c, le))
            })
            .map(|(c, le)| self.cell_edges[c * epc + le])
            .collect();
    }

    /// Order the facets and cells around every edge, counter-clockwise about
    /// the edge's direction from its lower to its higher vertex.
    fn build_fans(
        &mut self,
        shape: &Shape,
        cells: &[VertexId],
        path: &Path,
        file_vertex: &dyn Fn(VertexId) -> usize,
    ) -> Result<(), InputError> {
        let (ne, epc, fpc) = (
            self.edge_vertices.len(),
            shape.edges.len(),
            shape.facets.len(),
        );
        let slots = Csr::build(
            ne,
            self.cell_edges
                .iter()
                .enumerate()
                .map(|(s, e)| (e.index(), s as u32)),
        );
        self.fan_offsets = vec![0];
        self.fan_facet_offsets = vec![0];
        self.edge_boundary = vec![false; ne];
        let mut items: Vec<(FacetId, CellId, FacetId)> = Vec::new();
        let mut order: Vec<usize> = Vec::new();
        let non_manifold = |e: usize| {
            let [a, b] = self.edge_vertices[e];
            InputError::new(
                path,
                Location::File,
                InputErrorKind::NonManifoldEdge {
                    a: file_vertex(a),
                    b: file_vertex(b),
                },
            )
        };
        for e in 0..ne {
            let [lo, _] = self.edge_vertices[e];
            items.clear();
            for &s in slots.row(e) {
                let (c, l) = (s as usize / epc, s as usize % epc);
                let forward = cells[c * shape.corners + shape.edges[l][0]] == lo;
                let [a, b] = shape.edge_facets[l];
                let (entry, exit) = if forward { (a, b) } else { (b, a) };
                items.push((
                    self.cell_facets[c * fpc + entry],
                    CellId::new(c),
                    self.cell_facets[c * fpc + exit],
                ));
            }
            let k = items.len();
            let next = |i: usize| items.iter().position(|it| it.0 == items[i].2);
            let starts: Vec<usize> = (0..k)
                .filter(|&i| !items.iter().any(|it| it.2 == items[i].0))
                .collect();
            let start = match starts.len() {
                0 => 0,
                1 => starts[0],
                _ => return Err(non_manifold(e)),
            };
            order.clear();
            let mut i = start;
            loop {
                order.push(i);
                match next(i) {
                    Some(j) if j == start => break,
                    Some(j) if order.len() < k => i = j,
                    Some(_) => return Err(non_manifold(e)),
                    None => break,
                }
            }
            if order.len() != k {
                return Err(non_manifold(e));
            }
            for &i in &order {
                self.fan_facets.push(items[i].0);
                self.fan_cells.push(items[i].1);
            }
            if !starts.is_empty() {
                self.fan_facets.push(items[order[k - 1]].2);
                self.edge_boundary[e] = true;
            }
            self.fan_offsets.push(self.fan_cells.len() as u32);
            self.fan_facet_offsets.push(self.fan_facets.len() as u32);
        }
        Ok(())
    }

    /// The cell across local facet `f` of cell `c`.
    pub(crate) fn neighbour(&self, fpc: usize, c: usize, f: usize) -> Option<usize> {
        let [a, b] = self.facet_halves[self.cell_facets[c * fpc + f].index()];
        let me = (c * fpc + f) as u32;
        let other = if a == me { b } else { a };
        (other != NO_CELL).then_some(other as usize / fpc)
    }

    /// Every vertex's cells must be connected through facets at the vertex.
    fn check_vertex_manifold(
        &self,
        shape: &Shape,
        cells: &[VertexId],
        vertex_count: usize,
        path: &Path,
        file_vertex: &dyn Fn(VertexId) -> usize,
    ) -> Result<(), InputError> {
        let (nc, fpc) = (cells.len() / shape.corners, shape.facets.len());
        let corners = Csr::build(
            vertex_count,
            cells.iter().enumerate().map(|(s, v)| (v.index(), s as u32)),
        );
        let mut stamp = vec![u32::MAX; nc];
        let mut stack = Vec::new();
        for v in 0..vertex_count {
            let around = corners.row(v);
            let Some(&first) = around.first() else {
                continue;
            };
            let first = first as usize / shape.corners;
            stamp[first] = v as u32;
            stack.push(first);
            let mut reached = 1;
            while let Some(c) = stack.pop() {
                let k = cells[c * shape.corners..(c + 1) * shape.corners]
                    .iter()
                    .position(|x| x.index() == v)
                    .expect("corner");
                for (f, local) in shape.facets.iter().enumerate() {
                    if !local.contains(&k) {
                        continue;
                    }
                    if let Some(g) = self.neighbour(fpc, c, f) {
                        if stamp[g] != v as u32 {
                            stamp[g] = v as u32;
                            reached += 1;
                            stack.push(g);
                        }
                    }
                }
            }
            if reached != around.len() {
                let fv = file_vertex(VertexId::new(v));
                return Err(InputError::new(
                    path,
                    Location::Element {
                        kind: "vertex",
                        index: fv,
                    },
                    InputErrorKind::NonManifoldVertex(fv),
                ));
            }
        }
        Ok(())
    }

    /// The fan around edge `e`.
    pub(crate) fn fan(&self, e: EdgeId) -> EdgeFan<'_> {
        let i = e.index();
        let cells = self.fan_offsets[i] as usize..self.fan_offsets[i + 1] as usize;
        let facets = self.fan_facet_offsets[i] as usize..self.fan_facet_offsets[i + 1] as usize;
        EdgeFan {
            facets: &self.fan_facets[facets],
            cells: &self.fan_cells[cells],
        }
    }
}

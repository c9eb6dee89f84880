//! [`CellMesh`] for hexahedral meshes: every hex is the unit cube in its own
//! chart.

use std::borrow::Cow;

use super::mesh::{split_half, HexMesh};
use crate::cells::{Canonical, CellMesh, EdgeFan, FacetArea, Quad};
use crate::exact::Rational;
use crate::frame::{Dir, GridTransition, Transition};
use crate::ids::{CellId, EdgeId, FacetId, HalfFacetId, VertexId};
use crate::shapes::hex::{CORNER_PARAMS, FACE_DIRS, FACE_EDGES, HEX_EDGES, HEX_FACES};
use crate::topology::NO_CELL;

impl CellMesh for HexMesh {
    const FACETS_PER_CELL: usize = 6;
    const CORNERS_PER_CELL: usize = 8;
    const KIND: &'static str = "hex";
    type FacetVertices<'a> = Quad<VertexId>;
    type FacetEdges<'a> = Quad<EdgeId>;

    fn cell_count(&self) -> usize {
        self.hex_count()
    }

    fn facet_count(&self) -> usize {
        self.conn.facet_halves.len()
    }

    fn edge_count(&self) -> usize {
        self.conn.edge_vertices.len()
    }

    fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    fn cell_vertices(&self, c: CellId) -> &[VertexId] {
        self.hex(c.index())
    }

    fn cell_facets(&self, c: CellId) -> &[FacetId] {
        &self.conn.cell_facets[6 * c.index()..6 * c.index() + 6]
    }

    fn cell_edges(&self, c: CellId) -> &[EdgeId] {
        &self.conn.cell_edges[12 * c.index()..12 * c.index() + 12]
    }

    fn local_edge_corners(&self, local: usize) -> [usize; 2] {
        HEX_EDGES[local]
    }

    fn local_facet_corners(&self, local: usize) -> &'static [usize] {
        &HEX_FACES[local]
    }

    fn facet_half_facets(&self, f: FacetId) -> [Option<HalfFacetId>; 2] {
        self.conn.facet_halves[f.index()].map(|s| (s != NO_CELL).then_some(HalfFacetId(s)))
    }

    fn facet_vertices(&self, f: FacetId) -> Quad<VertexId> {
        let (h, local) = split_half(HalfFacetId(self.conn.facet_halves[f.index()][0]));
        let hex = self.hex(h);
        Quad(HEX_FACES[local].map(|i| hex[i]))
    }

    fn facet_edges(&self, f: FacetId) -> Quad<EdgeId> {
        let (h, local) = split_half(HalfFacetId(self.conn.facet_halves[f.index()][0]));
        let edges = &self.conn.cell_edges[12 * h..12 * h + 12];
        Quad(FACE_EDGES[local].map(|e| edges[e]))
    }

    fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2] {
        self.conn.edge_vertices[e.index()]
    }

    fn edge_fan(&self, e: EdgeId) -> EdgeFan<'_> {
        self.conn.fan(e)
    }

    fn is_singular(&self, e: EdgeId) -> bool {
        self.edge_singular[e.index()]
    }

    fn position(&self, v: VertexId) -> [f64; 3] {
        self.positions[v.index()]
    }

    fn canonical(&self) -> &Canonical {
        self.canonical.get_or_init(|| Canonical::of(self))
    }

    fn transition(&self, h: HalfFacetId) -> Cow<'_, Transition> {
        let (rot, shift) = self.half_transition(h);
        Cow::Owned(Transition::from_int(rot, shift.map(i64::from)))
    }

    const GRID_CHARTS: bool = true;

    #[inline]
    fn grid_transition(&self, h: HalfFacetId) -> Option<GridTransition> {
        let (rotation, shift) = self.half_transition(h);
        Some(GridTransition {
            rotation,
            shift: shift.map(i32::from),
        })
    }

    fn grid_corner_param(&self, _c: CellId, local_corner: usize) -> Option<[i32; 3]> {
        Some(CORNER_PARAMS[local_corner].map(|x| x as i32))
    }

    fn corner_param(&self, _c: CellId, local_corner: usize) -> Cow<'_, [Rational; 3]> {
        Cow::Owned(CORNER_PARAMS[local_corner].map(Rational::from_int))
    }

    fn cell_box(&self, _c: CellId) -> Cow<'_, [[Rational; 3]; 2]> {
        Cow::Owned([
            [Rational::ZERO, Rational::ZERO, Rational::ZERO],
            [Rational::ONE, Rational::ONE, Rational::ONE],
        ])
    }

    fn half_facet_normal(&self, h: HalfFacetId) -> Option<Dir> {
        Some(FACE_DIRS[split_half(h).1])
    }

    fn cell_volume(&self, _c: CellId) -> Cow<'_, Rational> {
        Cow::Owned(Rational::ONE)
    }

    fn total_volume(&self) -> Cow<'_, Rational> {
        Cow::Owned(Rational::from_int(self.cell_count() as i64))
    }

    fn facet_area(&self, _h: HalfFacetId) -> FacetArea {
        FacetArea::Whole(1)
    }

    fn sector_quarter_turns(&self, _e: EdgeId, _first: usize, count: usize) -> u32 {
        count as u32
    }
}

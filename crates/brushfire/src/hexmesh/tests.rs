//! Round trips: a hex mesh is its own integer-grid map, so its complex
//! quantized at the parametrization's own unit gives the hex mesh back, and
//! so does the same mesh cut into tets with per-hex charts.

use std::collections::HashMap;
use std::path::PathBuf;

use super::{realize, Embedded, Extracted, Layout};
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::generate::{self, tetrahedralize_mesh as tetrahedralize};
use crate::hex::HexMesh;
use crate::ids::{CellId, VertexId};
use crate::param::input::ParamInput;
use crate::pipeline::Options;

fn options() -> Options {
    Options {
        split_self_adjacent: true,
        ..Options::default()
    }
}

/// The segments' exact lengths divided by `unit`, which must give integers.
fn lengths(layout: &Layout, unit: i64) -> Vec<u64> {
    layout
        .segments
        .iter()
        .map(|s| {
            let l = &s.length;
            let n = l.to_i64().expect("integer arc lengths");
            assert_eq!(n % unit, 0, "arc length {n} is not a multiple of {unit}");
            (n / unit) as u64
        })
        .collect()
}

/// The hexes of `out` as sets of `mesh`'s vertices, matched by position.
fn hexes_as_input_vertices(mesh: &HexMesh, out: &Extracted) -> Vec<[u32; 8]> {
    let by_position: HashMap<[u64; 3], u32> = (0..mesh.vertex_count())
        .map(|v| (mesh.position(VertexId::new(v)).map(f64::to_bits), v as u32))
        .collect();
    let mut hexes: Vec<[u32; 8]> = out
        .hexes
        .iter()
        .map(|h| {
            let mut s = h.map(|v| by_position[&out.positions[v as usize].map(f64::to_bits)]);
            s.sort_unstable();
            s
        })
        .collect();
    hexes.sort_unstable();
    hexes
}

fn input_hexes(mesh: &HexMesh) -> Vec<[u32; 8]> {
    let mut hexes: Vec<[u32; 8]> = (0..mesh.cell_count())
        .map(|c| {
            let vs = mesh.cell_vertices(CellId::new(c));
            let mut s: [u32; 8] = std::array::from_fn(|k| vs[k].0);
            s.sort_unstable();
            s
        })
        .collect();
    hexes.sort_unstable();
    hexes
}

/// Quantize every complex at the unit and compare the hexes with `mesh`'s.
fn comes_back<M: Embedded>(original: &HexMesh, mesh: &M, complexes: [&Complex; 2]) {
    for complex in complexes {
        let layout = Layout::new(mesh, complex).unwrap();
        let out = realize(mesh, complex, &layout, &lengths(&layout, 1)).unwrap();
        assert_eq!(out.positions.len(), original.vertex_count());
        assert_eq!(
            hexes_as_input_vertices(original, &out),
            input_hexes(original)
        );
    }
}

fn round_trip(mesh: &HexMesh) {
    let out = crate::pipeline::run(mesh, &options()).unwrap();
    comes_back(mesh, mesh, [&out.mc_plus, &out.mc]);
    let input = ParamInput::build(tetrahedralize(mesh, PathBuf::from("t.hexex"))).unwrap();
    let run = crate::pipeline::run(&input, &options()).unwrap();
    comes_back(mesh, &*run.mesh, [&run.mc_plus, &run.mc]);
}

#[test]
fn a_wedge_fan_comes_back() {
    round_trip(&generate::wedges(5, 1).hex_mesh(2).unwrap());
}

#[test]
fn the_bracket_comes_back() {
    round_trip(&generate::bracket().hex_mesh(2).unwrap());
}

#[test]
fn a_twisted_torus_comes_back() {
    round_trip(&generate::torus(8, 1).hex_mesh(2).unwrap());
}

#[test]
fn halving_every_arc_gives_the_coarser_mesh() {
    let model = generate::bracket();
    let (fine, coarse) = (model.hex_mesh(4).unwrap(), model.hex_mesh(2).unwrap());
    let out = crate::pipeline::run(&fine, &options()).unwrap();
    let layout = Layout::new(&fine, &out.mc_plus).unwrap();
    let hexes = realize(&fine, &out.mc_plus, &layout, &lengths(&layout, 2)).unwrap();
    assert_eq!(hexes.hexes.len(), coarse.cell_count());
    assert_eq!(hexes.positions.len(), coarse.vertex_count());
}

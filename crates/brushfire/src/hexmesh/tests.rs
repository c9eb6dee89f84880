//! Round trips: a hex mesh is its own integer-grid map, so its complex
//! quantized at the parametrization's own unit gives the hex mesh back, and
//! so does the same mesh cut into tets with per-hex charts.

use std::collections::HashMap;
use std::path::PathBuf;

use super::{
    hexmesh_of, realize, Embedded, Extracted, HexMeshOptions, Layout, QuantizedComplex, Sizing,
};
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::exact::Rational;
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

/// Segment lengths that quantize every arc to its exact length divided by
/// `unit`, which must be an integer: each piece gets its own length rounded
/// down, the last piece of an arc the rest (pieces split off by a cut
/// have integer lengths on an integer grid, so Eq. 3 holds).
pub(super) fn lengths(layout: &Layout, unit: i64) -> Vec<u64> {
    let int = |l: &Rational| {
        let x = &(l / &Rational::from_int(unit));
        let n = x.to_f64().floor() as i64;
        assert!(Rational::from_int(n) <= *x && *x < Rational::from_int(n + 1));
        (n, x.is_integer())
    };
    let mut out: Vec<u64> = layout
        .segments
        .iter()
        .map(|s| int(&s.length).0 as u64)
        .collect();
    for segments in &layout.arc_segments {
        let total: Rational = segments
            .iter()
            .map(|&s| layout.segments[s].length.clone())
            .sum();
        let (whole, exact) = int(&total);
        assert!(exact, "arc length {total} is not a multiple of {unit}");
        let rest = whole as u64 - segments.iter().map(|&s| out[s]).sum::<u64>();
        *out.get_mut(*segments.last().expect("an arc has a segment"))
            .unwrap() += rest;
    }
    out
}

/// The hexes `hexes` over `positions` as sorted sets of `mesh`'s vertices,
/// matched by the exact bits of their positions, sorted; `None` when a
/// position is not one of `mesh`'s.
pub(crate) fn hexes_by_position(
    mesh: &HexMesh,
    positions: &[[f64; 3]],
    hexes: &[[u32; 8]],
) -> Option<Vec<[u32; 8]>> {
    let by_position: HashMap<[u64; 3], u32> = (0..mesh.vertex_count())
        .map(|v| (mesh.position(VertexId::new(v)).map(f64::to_bits), v as u32))
        .collect();
    let mut out = Vec::with_capacity(hexes.len());
    for h in hexes {
        let mut s = [0u32; 8];
        for (k, &v) in h.iter().enumerate() {
            s[k] = *by_position.get(&positions[v as usize].map(f64::to_bits))?;
        }
        s.sort_unstable();
        out.push(s);
    }
    out.sort_unstable();
    Some(out)
}

/// The hexes of `out` as sets of `mesh`'s vertices, matched by position.
fn hexes_as_input_vertices(mesh: &HexMesh, out: &Extracted) -> Vec<[u32; 8]> {
    hexes_by_position(mesh, &out.positions, &out.hexes).expect("every position is an input vertex")
}

/// `mesh`'s hexes as sorted sets of their vertices, sorted.
pub(crate) fn input_hexes(mesh: &HexMesh) -> Vec<[u32; 8]> {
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

/// The hex mesh of a model's MC⁺ and MC at `sizing`, through the whole
/// chain with every check, for the hex mesh and its tetrahedralization.
fn both_ways(mesh: &HexMesh, sizing: Sizing) -> Vec<usize> {
    let mut counts = Vec::new();
    let out = crate::pipeline::run(mesh, &options()).unwrap();
    let input = ParamInput::build(tetrahedralize(mesh, PathBuf::from("t.hexex"))).unwrap();
    let run = crate::pipeline::run(&input, &options()).unwrap();
    for (complex, which) in [
        (&out.mc_plus, QuantizedComplex::McPlus),
        (&out.mc, QuantizedComplex::Mc),
    ] {
        let o = HexMeshOptions {
            sizing: sizing.clone(),
            complex: which,
            ..HexMeshOptions::default()
        };
        counts.push(
            hexmesh_of(mesh, None, complex, &o)
                .unwrap()
                .statistics
                .hexes,
        );
    }
    for complex in [&run.mc_plus, &run.mc] {
        let o = HexMeshOptions {
            sizing: sizing.clone(),
            igm: true,
            ..HexMeshOptions::default()
        };
        let r = hexmesh_of(&*run.mesh, Some(&*run.mesh), complex, &o).unwrap();
        assert_eq!(
            r.igm.as_ref().map(|g| g.hexes),
            Some(r.statistics.hexes as u64)
        );
        counts.push(r.statistics.hexes);
    }
    counts
}

#[test]
fn a_cube_is_one_hex_at_its_coarsest() {
    assert_eq!(
        both_ways(&generate::cube().hex_mesh(3).unwrap(), Sizing::Coarsest),
        [1, 1, 1, 1]
    );
}

#[test]
fn at_the_unit_the_whole_chain_gives_the_mesh_back() {
    let mesh = generate::bracket().hex_mesh(2).unwrap();
    let n = mesh.cell_count();
    assert_eq!(both_ways(&mesh, Sizing::Scale(Rational::ONE)), [n, n, n, n]);
}

#[test]
fn coarsest_keeps_the_singular_edge_and_stays_below_the_base_complex() {
    for model in [generate::wedges(5, 1), generate::bracket()] {
        let mesh = model.hex_mesh(2).unwrap();
        let bc = crate::pipeline::run(
            &mesh,
            &Options {
                base_complex: true,
                ..options()
            },
        )
        .unwrap();
        let bc_blocks = bc.bc().unwrap().blocks.len();
        for hexes in both_ways(&mesh, Sizing::Coarsest) {
            assert!(
                hexes <= bc_blocks,
                "{}: {hexes} hexes, {bc_blocks} base-complex blocks",
                model.name
            );
        }
    }
}

#[test]
fn a_ring_of_blocks_gets_three_hexes_at_least() {
    // The twisted torus is cut into two blocks, each meeting the other
    // across both its ends: at 1 each, two hexes would share all eight
    // vertices (its base complex has two blocks), so one block gets 2.
    assert_eq!(
        both_ways(
            &generate::torus(8, 1).hex_mesh(2).unwrap(),
            Sizing::Coarsest
        ),
        [3, 3, 3, 3]
    );
}

#[test]
fn a_target_lands_near_it() {
    let mesh = generate::bracket().hex_mesh(2).unwrap();
    let out = crate::pipeline::run(&mesh, &options()).unwrap();
    for target in [500u64, 4000] {
        let o = HexMeshOptions {
            sizing: Sizing::TargetHexes(target),
            ..HexMeshOptions::default()
        };
        let hexes = hexmesh_of(&mesh, None, &out.mc_plus, &o)
            .unwrap()
            .statistics
            .hexes as f64;
        assert!(
            hexes > 0.5 * target as f64 && hexes < 2.0 * target as f64,
            "{hexes} for {target}"
        );
    }
}

#[test]
fn smoothing_never_lowers_the_worst_hex() {
    let mesh = generate::bracket().hex_mesh(2).unwrap();
    let out = crate::pipeline::run(&mesh, &options()).unwrap();
    let o = HexMeshOptions {
        sizing: Sizing::Coarsest,
        smooth: 3,
        ..HexMeshOptions::default()
    };
    let s = hexmesh_of(&mesh, None, &out.mc_plus, &o)
        .unwrap()
        .statistics;
    assert_eq!(s.smooth_rounds, 3);
    assert!(s.smoothed.min >= s.quality.min);
}

#[test]
fn vertices_no_tet_uses_do_not_count_in_the_euler_characteristic() {
    // Found on fancy_ring.hexex, whose file lists 873 vertices no tet uses.
    let mesh = generate::cube().hex_mesh(2).unwrap();
    let mut raw = tetrahedralize(&mesh, PathBuf::from("t.hexex"));
    raw.positions.push([9.0, 9.0, 9.0]);
    let input = ParamInput::build(raw).unwrap();
    let run = crate::pipeline::run(&input, &options()).unwrap();
    assert_eq!(super::euler_characteristics(&*run.mesh).volume, 1);
    let o = HexMeshOptions {
        sizing: Sizing::Coarsest,
        ..HexMeshOptions::default()
    };
    assert_eq!(
        hexmesh_of(&*run.mesh, None, &run.mc_plus, &o)
            .unwrap()
            .statistics
            .hexes,
        1
    );
}

#[test]
fn a_block_that_meets_itself_gets_three_hexes_around() {
    // Without halving, the torus is one block glued to itself across its
    // cut: around it three hexes at least, or two would share their corners.
    let mesh = generate::torus(8, 0).hex_mesh(2).unwrap();
    let out = crate::pipeline::run(&mesh, &Options::default()).unwrap();
    assert_eq!(out.mc.self_adjacent_block_count(), 1);
    let o = HexMeshOptions {
        sizing: Sizing::Coarsest,
        complex: QuantizedComplex::Mc,
        ..HexMeshOptions::default()
    };
    assert_eq!(
        hexmesh_of(&mesh, None, &out.mc, &o)
            .unwrap()
            .statistics
            .hexes,
        3
    );
}

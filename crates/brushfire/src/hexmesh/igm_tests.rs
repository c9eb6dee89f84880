//! ψ = σ∘φ materialized on generated models: at the parametrization's unit
//! nothing is cut, halving every arc keeps σ affine, and a T-junction block
//! with unequal lengths bends σ and is cut. Every result is checked (P2–P4)
//! and read back through the param pipeline, whose complex at the IGM's
//! own unit must give the same hexes as the quantized extraction.

use std::path::{Path, PathBuf};

use super::igm::{igm_text, refine};
use super::igm_check::verify;
use super::tests::lengths;
use super::{materialize, realize, BlockSigma, Igm, IgmDefect, Layout};
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::exact::Rational;
use crate::generate::{self, tetrahedralize};
use crate::hex::HexMesh;
use crate::io::hexex::{parse, Numbers};
use crate::param::geom::P3;
use crate::param::input::ParamInput;
use crate::param::pipeline::{run, ParamRun};
use crate::pipeline::Options;

fn options() -> Options {
    Options {
        split_self_adjacent: true,
        ..Options::default()
    }
}

pub(super) fn param_run(mesh: &HexMesh) -> ParamRun {
    let input = ParamInput::build(tetrahedralize(mesh, PathBuf::from("t.hexex"))).unwrap();
    run(&input, &options()).unwrap()
}

pub(super) fn sigmas(complex: &Complex, layout: &Layout, lens: &[u64]) -> Vec<BlockSigma> {
    (0..complex.blocks.len())
        .map(|b| BlockSigma::new(complex, layout, b, lens).unwrap())
        .collect()
}

/// The hex count of `complex` over `mesh` at the parametrization's unit.
fn hexes_at_unit(run: &ParamRun, complex: &Complex) -> usize {
    let layout = Layout::new(&run.mesh, complex).unwrap();
    realize(&run.mesh, complex, &layout, &lengths(&layout, 1))
        .unwrap()
        .hexes
        .len()
}

/// The IGM written as `.hexex`, read back, and its complex's hexes at its
/// own unit.
fn read_back_hexes(igm: &Igm) -> usize {
    let raw = parse(&igm_text(igm, Numbers::Exact), Path::new("igm.hexex")).unwrap();
    let run = run(&ParamInput::build(raw).unwrap(), &options()).unwrap();
    hexes_at_unit(&run, &run.complexes.mc_plus)
}

/// ψ for `complex` with segment lengths `lens`, checked; the extraction
/// through φ⁻¹∘σ⁻¹ and the IGM read back must count its hexes alike.
fn materialized(run: &ParamRun, complex: &Complex, lens: &dyn Fn(&Layout) -> Vec<u64>) -> Igm {
    let layout = Layout::new(&run.mesh, complex).unwrap();
    let lens = lens(&layout);
    let igm = materialize(
        &run.mesh,
        complex,
        &layout,
        &sigmas(complex, &layout, &lens),
    )
    .unwrap();
    let extracted = realize(&run.mesh, complex, &layout, &lens).unwrap();
    assert_eq!(extracted.hexes.len() as u64, igm.hexes);
    assert_eq!(read_back_hexes(&igm) as u64, igm.hexes);
    igm
}

/// At the unit ψ is φ in the block charts: every tet kept, no vertex added.
fn unit_keeps_every_tet(mesh: &HexMesh) {
    let run = param_run(mesh);
    for complex in [&run.complexes.mc_plus, &run.complexes.mc] {
        let igm = materialized(&run, complex, &|l| lengths(l, 1));
        assert_eq!(igm.hexes, mesh.cell_count() as u64);
        assert_eq!(igm.tets.len(), run.mesh.tet_count());
        assert_eq!(igm.positions.len(), run.mesh.vertex_count());
        assert_eq!(
            (igm.split_tets, igm.whole_blocks),
            (0, complex.blocks.len())
        );
    }
}

#[test]
fn a_wedge_fan_at_the_unit_is_its_own_igm() {
    unit_keeps_every_tet(&generate::wedges(5, 1).hex_mesh(2).unwrap());
}

#[test]
fn the_bracket_at_the_unit_is_its_own_igm() {
    unit_keeps_every_tet(&generate::bracket().hex_mesh(2).unwrap());
}

#[test]
fn a_twisted_torus_at_the_unit_is_its_own_igm() {
    unit_keeps_every_tet(&generate::torus(8, 1).hex_mesh(2).unwrap());
}

#[test]
fn halving_every_arc_scales_psi_and_cuts_nothing() {
    let model = generate::bracket();
    let (fine, coarse) = (model.hex_mesh(4).unwrap(), model.hex_mesh(2).unwrap());
    let run = param_run(&fine);
    let igm = materialized(&run, &run.complexes.mc_plus, &|l| lengths(l, 2));
    assert_eq!(igm.hexes, coarse.cell_count() as u64);
    assert_eq!((igm.tets.len(), igm.split_tets), (run.mesh.tet_count(), 0));
    // ψ is φ halved in the block charts: half-integers where φ has integers.
    assert!(igm
        .params
        .iter()
        .flatten()
        .flatten()
        .any(|x| !x.is_integer()));
}

/// A stretch of a polycube along space axes: `(axis, lo, hi, factor)`
/// makes the slab `lo ≤ x_axis ≤ hi` `factor` times as long.
pub(super) type Stretch = [(usize, f64, f64, u64)];

/// Where the stretch moves coordinate `x` along `axis`.
fn stretched(stretch: &Stretch, axis: usize, x: f64) -> f64 {
    let extra: f64 = stretch
        .iter()
        .filter(|s| s.0 == axis)
        .map(|&(_, lo, hi, f)| (f - 1) as f64 * (x - lo).clamp(0.0, hi - lo))
        .sum();
    x + extra
}

/// Per block, the map from its chart back into space (affine for a
/// polycube, whose blocks are boxes along the space axes), from one of its tets.
fn chart_to_space(run: &ParamRun, complex: &Complex, b: usize) -> impl Fn(&P3) -> [f64; 3] {
    let c = complex
        .cell_block
        .iter()
        .position(|x| x.index() == b)
        .expect("blocks have cells");
    let cell = crate::ids::CellId::new(c);
    let x: [[f64; 3]; 4] =
        std::array::from_fn(|k| run.mesh.position(run.mesh.cell_vertices(cell)[k]));
    let u: [[f64; 3]; 4] = std::array::from_fn(|k| {
        complex.cell_chart[c]
            .apply(&run.mesh.corner_param(cell, k))
            .map(|r| r.to_f64())
    });
    let d = |p: &[[f64; 3]; 4], k: usize| -> [f64; 3] {
        std::array::from_fn(|i| p[k + 1][i] - p[0][i])
    };
    let (e, f) = (
        [d(&x, 0), d(&x, 1), d(&x, 2)],
        [d(&u, 0), d(&u, 1), d(&u, 2)],
    );
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // F⁻¹ has rows (f1×f2, f2×f0, f0×f1) / det; space = x0 + E F⁻¹ (u − u0).
    let rows = [cross(f[1], f[2]), cross(f[2], f[0]), cross(f[0], f[1])];
    let det = dot(f[0], rows[0]);
    move |p: &P3| {
        let w: [f64; 3] = std::array::from_fn(|i| p[i].to_f64() - u[0][i]);
        let coef: [f64; 3] = std::array::from_fn(|k| dot(rows[k], w) / det);
        std::array::from_fn(|i| x[0][i] + (0..3).map(|k| coef[k] * e[k][i]).sum::<f64>())
    }
}

/// Segment lengths of a polycube refined `n` times (each hex 1/n wide)
/// stretched by `stretch`: every segment as long as its stretched extent
/// in space. Opposite sides of a wall span the same interval, so Eq. 3
/// holds on every wall; where a stretch ends inside a block, σ bends.
pub(super) fn stretched_lengths<'a>(
    run: &'a ParamRun,
    complex: &'a Complex,
    n: u32,
    stretch: &'a Stretch,
) -> impl Fn(&Layout) -> Vec<u64> + 'a {
    move |layout: &Layout| {
        let mut out: Vec<Option<u64>> = vec![None; layout.segments.len()];
        for (b, tiles) in layout.block_tiles.iter().enumerate() {
            let space = chart_to_space(run, complex, b);
            for e in tiles.iter().flat_map(|t| &t.edges) {
                let (p, q) = (space(&e.from), space(&e.to));
                let moving: Vec<usize> = (0..3).filter(|&i| (p[i] - q[i]).abs() > 1e-9).collect();
                let &[axis] = &moving[..] else {
                    panic!("segment {} is not along a space axis", e.segment)
                };
                let extent = stretched(stretch, axis, p[axis]) - stretched(stretch, axis, q[axis]);
                let l = (extent.abs() * f64::from(n)).round() as u64;
                assert_eq!(
                    *out[e.segment].get_or_insert(l),
                    l,
                    "segment {} in two blocks",
                    e.segment
                );
            }
        }
        let out: Vec<u64> = out
            .into_iter()
            .map(|l| l.expect("every segment bounds a tile"))
            .collect();
        for [a, b] in &layout.equalities {
            let sum = |side: &[usize]| side.iter().map(|&s| out[s]).sum::<u64>();
            assert_eq!(sum(a), sum(b), "Eq. 3 on {a:?} and {b:?}");
        }
        out
    }
}

/// The hexes of a polycube of voxels `mesh` refined `n` times and
/// stretched: per voxel, the product of its stretched extents, n³ times.
fn stretched_hexes(voxels: &HexMesh, n: u32, stretch: &Stretch) -> u64 {
    (0..voxels.cell_count())
        .map(|c| {
            let vs = voxels.cell_vertices(crate::ids::CellId::new(c));
            let low: [f64; 3] = std::array::from_fn(|i| {
                vs.iter()
                    .map(|&v| voxels.position(v)[i])
                    .fold(f64::INFINITY, f64::min)
            });
            (0..3)
                .map(|i| stretched(stretch, i, low[i] + 1.0) - stretched(stretch, i, low[i]))
                .product::<f64>()
        })
        .sum::<f64>() as u64
        * u64::from(n).pow(3)
}

/// The staircase's complex has a block two voxels long with a T-node on
/// two of its faces, where the walls between the voxel columns x ∈ [0, 1]
/// and [1, 2] meet it. Twice as long across x ∈ [1, 2], the T-node sits at
/// a third of the block's quantized length instead of half of it.
const STAIRCASE: &Stretch = &[(0, 1.0, 2.0, 2)];

/// The bracket stretched along all three axes, across T-junctions on
/// inner walls and the cut torus.
pub(super) const BRACKET: &Stretch = &[(0, 1.0, 2.0, 2), (1, 2.0, 3.0, 3), (2, 0.0, 1.0, 2)];

fn bends_and_is_cut(model: &generate::Layout, n: u32, stretch: &Stretch) {
    let run = param_run(&model.hex_mesh(n).unwrap());
    let hexes = stretched_hexes(&model.hex_mesh(1).unwrap(), n, stretch);
    for complex in [&run.complexes.mc_plus, &run.complexes.mc] {
        let igm = materialized(&run, complex, &stretched_lengths(&run, complex, n, stretch));
        assert_eq!(igm.hexes, hexes);
        assert!(igm.split_tets > 0 && igm.whole_blocks < complex.blocks.len());
        assert!(igm.tets.len() > run.mesh.tet_count());
        assert!(igm.positions.len() > run.mesh.vertex_count());
    }
}

#[test]
fn a_t_junction_block_with_unequal_lengths_is_cut_where_sigma_bends() {
    bends_and_is_cut(&generate::staircase(), 2, STAIRCASE);
}

#[test]
fn the_bracket_stretched_three_ways_is_cut_where_sigma_bends() {
    bends_and_is_cut(&generate::bracket(), 2, BRACKET);
}

/// The staircase quantized as above, not yet checked.
fn staircase_igm() -> (ParamRun, Igm) {
    let run = param_run(&generate::staircase().hex_mesh(1).unwrap());
    let complex = &run.complexes.mc_plus;
    let layout = Layout::new(&run.mesh, complex).unwrap();
    let lens = stretched_lengths(&run, complex, 1, STAIRCASE)(&layout);
    let igm = refine(
        &run.mesh,
        complex,
        &layout,
        &sigmas(complex, &layout, &lens),
    )
    .unwrap();
    verify(&igm, &run.mesh).unwrap();
    (run, igm)
}

#[test]
fn an_inverted_tet_is_named() {
    let (run, mut igm) = staircase_igm();
    let t = igm.tets.len() / 2;
    igm.params[t].swap(0, 1);
    igm.tets[t].swap(0, 1);
    assert_eq!(verify(&igm, &run.mesh), Err(IgmDefect::Inverted { tet: t }));
}

#[test]
fn a_missing_tet_breaks_the_hex_volume() {
    let (run, mut igm) = staircase_igm();
    igm.tets.pop();
    igm.params.pop();
    assert!(matches!(
        verify(&igm, &run.mesh),
        Err(IgmDefect::HexVolume { hexes: 8, .. })
    ));
}

#[test]
fn a_block_off_the_grid_breaks_the_integer_transitions() {
    let (run, mut igm) = staircase_igm();
    let half = Rational::new(1, 2).unwrap();
    for (p, &b) in igm.params.iter_mut().zip(&igm.tet_block) {
        if b == 1 {
            for x in p.iter_mut().flatten() {
                *x = &*x + &half;
            }
        }
    }
    assert!(matches!(
        verify(&igm, &run.mesh),
        Err(IgmDefect::Translation { .. })
    ));
}

#[test]
fn a_vertex_moved_in_one_tet_breaks_seamlessness() {
    let (run, mut igm) = staircase_igm();
    // Slide a new vertex parallel to the opposite face in one of its tets
    // only: that tet keeps its volume, its neighbours no longer fit it.
    let v = run.mesh.vertex_count() as u32;
    let (t, k) = igm
        .tets
        .iter()
        .enumerate()
        .find_map(|(t, c)| c.iter().position(|&x| x == v).map(|k| (t, k)))
        .expect("the cut added vertices");
    let [a, b] = [(k + 1) % 4, (k + 2) % 4];
    let step = Rational::new(1, 1000).unwrap();
    let p = igm.params[t].clone();
    igm.params[t][k] = std::array::from_fn(|i| &p[k][i] + &(&step * &(&p[a][i] - &p[b][i])));
    let found = verify(&igm, &run.mesh);
    assert!(matches!(found, Err(IgmDefect::NotSeamless(_))), "{found:?}");
}

/// A 3×3 plate with a voxel standing on its middle: the fully reduced
/// complex has two blocks, and the plate's top is a frame around the
/// voxel, cut into rectangles whose cuts split the arcs they end on.
fn plate_with_a_voxel_on_top() -> generate::Layout {
    let plate = (0..3).flat_map(|x| (0..3).map(move |y| [x, y, 0]));
    generate::polycube("plate", &plate.chain([[1, 1, 1]]).collect::<Vec<_>>())
}

const PLATE: &Stretch = &[(0, 0.0, 1.0, 2), (1, 1.0, 2.0, 3)];

#[test]
fn a_frame_cut_into_rectangles_is_cut_where_sigma_bends() {
    bends_and_is_cut(&plate_with_a_voxel_on_top(), 2, PLATE);
}

#[test]
fn the_written_igm_is_exact_and_the_same_on_every_run() {
    let (run, igm) = staircase_igm();
    let (_, again) = staircase_igm();
    let dir = std::env::temp_dir().join(format!("brushfire-igm-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("staircase.hexex");
    super::write_igm(&igm, &path, Numbers::Exact).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(text, igm_text(&again, Numbers::Exact));
    let back = parse(&text, &path).unwrap();
    assert_eq!(back.params, igm.params);
    // Thirds where the T-node moved: not dyadic, so not representable as doubles.
    assert!(back
        .params
        .iter()
        .flatten()
        .flatten()
        .any(|x| x.exact_f64().is_none()));
    assert!(back.tets.len() > run.mesh.tet_count());
}

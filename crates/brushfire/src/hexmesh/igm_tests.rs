//! ψ = σ∘φ materialized on generated models: at the parametrization's unit
//! nothing is cut, halving every arc keeps σ affine, and lengths derived by
//! hand ([`super::test_lengths`]: stretched polycubes with T-junctions, a
//! frame cut into rectangles, lengths moved around a singular edge) bend σ,
//! and the tets are cut there. Every result is checked (P2–P4) and read
//! back through the param pipeline, whose complex at the IGM's own unit
//! must give the same hexes as the quantized extraction; planted defects
//! must be named.

use std::path::{Path, PathBuf};

use super::igm::igm_text;
use super::igm_check::verify;
use super::test_lengths::{moved_lengths, stretched_hexes, stretched_lengths, Stretch};
use super::tests::lengths;
use super::{materialize, realize, BlockSigma, Igm, IgmDefect, Layout};
use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::exact::Rational;
use crate::generate::{self, tetrahedralize_mesh};
use crate::hex::HexMesh;
use crate::io::hexex::{parse, Numbers};
use crate::param::input::ParamInput;
use crate::param::mesh::TetMesh;
use crate::pipeline::{run, Options, Run};

fn options() -> Options {
    Options {
        split_self_adjacent: true,
        ..Options::default()
    }
}

/// The param pipeline's result: the complexes on the refined tet mesh.
pub(super) type ParamRun = Run<Box<TetMesh>>;

pub(super) fn param_run(mesh: &HexMesh) -> ParamRun {
    let input = ParamInput::build(tetrahedralize_mesh(mesh, PathBuf::from("t.hexex"))).unwrap();
    run(&input, &options()).unwrap()
}

pub(super) fn sigmas(complex: &Complex, layout: &Layout, lens: &[u64]) -> Vec<BlockSigma> {
    (0..complex.blocks.len())
        .map(|b| BlockSigma::new(complex, layout, b, lens).unwrap())
        .collect()
}

/// The hex count of `complex` over `mesh` at the parametrization's unit.
fn hexes_at_unit(run: &ParamRun, complex: &Complex) -> usize {
    let layout = Layout::new(&*run.mesh, complex).unwrap();
    realize(&*run.mesh, complex, &layout, &lengths(&layout, 1))
        .unwrap()
        .hexes
        .len()
}

/// The IGM written as `.hexex`, read back, and its complex's hexes at its
/// own unit.
pub(super) fn read_back_hexes(igm: &Igm) -> usize {
    let raw = parse(&igm_text(igm, Numbers::Exact), Path::new("igm.hexex")).unwrap();
    let run = run(&ParamInput::build(raw).unwrap(), &options()).unwrap();
    hexes_at_unit(&run, &run.mc_plus)
}

/// ψ for `complex` with segment lengths `lens`, checked; the extraction
/// through φ⁻¹∘σ⁻¹ and the IGM read back must count its hexes alike.
fn materialized(run: &ParamRun, complex: &Complex, lens: &dyn Fn(&Layout) -> Vec<u64>) -> Igm {
    let layout = Layout::new(&*run.mesh, complex).unwrap();
    let lens = lens(&layout);
    let igm = materialize(
        &run.mesh,
        complex,
        &layout,
        &sigmas(complex, &layout, &lens),
    )
    .unwrap();
    let extracted = realize(&*run.mesh, complex, &layout, &lens).unwrap();
    assert_eq!(extracted.hexes.len() as u64, igm.hexes);
    assert_eq!(read_back_hexes(&igm) as u64, igm.hexes);
    igm
}

/// At the unit ψ is φ in the block charts: every tet kept, no vertex added.
fn unit_keeps_every_tet(mesh: &HexMesh) {
    let run = param_run(mesh);
    for complex in [&run.mc_plus, &run.mc] {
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
    let igm = materialized(&run, &run.mc_plus, &|l| lengths(l, 2));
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

/// The staircase's complex has a block two voxels long with a T-node on
/// two of its faces, where the walls between the voxel rows y ∈ [0, 1] and
/// [1, 2] meet it. Twice as long across y ∈ [1, 2], the T-node sits at a
/// third of the block's quantized length instead of half of it. (The
/// staircase is symmetric under x ↔ y; which of its two crossing fronts
/// goes on, and so which way the T points, is the fire's tie rule's choice.)
const STAIRCASE: &Stretch = &[(1, 1.0, 2.0, 2)];

/// The bracket stretched along all three axes, across T-junctions on
/// inner walls and the cut torus.
pub(super) const BRACKET: &Stretch = &[(0, 1.0, 2.0, 2), (1, 2.0, 3.0, 3), (2, 0.0, 1.0, 2)];

fn bends_and_is_cut(model: &generate::Layout, n: u32, stretch: &Stretch) {
    let run = param_run(&model.hex_mesh(n).unwrap());
    let hexes = stretched_hexes(&model.hex_mesh(1).unwrap(), n, stretch);
    for complex in [&run.mc_plus, &run.mc] {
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

/// The staircase quantized as above, checked and cross-checked.
fn staircase_igm() -> (ParamRun, Igm) {
    let run = param_run(&generate::staircase().hex_mesh(1).unwrap());
    let complex = &run.mc_plus;
    let igm = materialized(
        &run,
        complex,
        &stretched_lengths(&run, complex, 1, STAIRCASE),
    );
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
    crate::io::write::write_atomic(&path, igm_text(&igm, Numbers::Exact).as_bytes()).unwrap();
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

/// Around the valence-5 edge the fully reduced complex has T-nodes on
/// walls between blocks turned against each other: lengths moved along the
/// kernel of Eq. 3 bend σ there.
#[test]
fn lengths_moved_along_the_kernel_bend_sigma_around_a_singular_edge() {
    let run = param_run(&generate::wedges(5, 1).hex_mesh(2).unwrap());
    let complex = &run.mc;
    let igm = materialized(&run, complex, &moved_lengths);
    assert!(igm.whole_blocks < complex.blocks.len());
    assert!(igm.split_tets > 0 && igm.tets.len() > run.mesh.tet_count());
}

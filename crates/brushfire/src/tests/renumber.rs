//! Renumbering invariance: the five block counts of an input do not change
//! when its vertices and cells are renumbered at random and each cell's
//! corners are listed from another of its orientation-preserving symmetries.
//! Generated models in the fast suite; dev hex meshes and parametrizations
//! as `#[ignore = "needs dev data"]` tests.

use std::path::Path;

use super::data_dir;
use crate::frame::Rotation;
use crate::io::hexex::RawParamMesh;
use crate::io::RawHexMesh;
use crate::shapes::hex::CORNER_PARAMS;
use crate::{generate, run, Effort, Input, Options, ReadOptions};

/// How many renumberings each input gets.
const RENUMBERINGS: u64 = 5;

/// A small deterministic generator (Knuth's MMIX LCG, high bits out).
struct Lcg(u64);

impl Lcg {
    fn new(seed: u64) -> Lcg {
        Lcg(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 33) % n as u64) as usize
    }

    /// A uniformly random permutation of `0..n` (Fisher–Yates).
    fn permutation(&mut self, n: usize) -> Vec<u32> {
        let mut p: Vec<u32> = (0..n as u32).collect();
        for i in (1..n).rev() {
            p.swap(i, self.below(i + 1));
        }
        p
    }
}

/// The number of inversions of `p`, whose parity is the permutation's.
fn inversions(p: &[usize]) -> usize {
    (0..p.len())
        .flat_map(|i| (i + 1..p.len()).map(move |j| (i, j)))
        .filter(|&(i, j)| p[i] > p[j])
        .count()
}

/// The 24 rotations of the cube as corner maps: `map[j]` is the corner that
/// takes place `j` (each rotation applied about the cube's centre).
fn hex_rotations() -> Vec<[usize; 8]> {
    let centred = |c: [i64; 3]| c.map(|x| 2 * x - 1);
    Rotation::all()
        .map(|r| {
            std::array::from_fn(|j| {
                let image = r.apply_int(centred(CORNER_PARAMS[j]));
                (CORNER_PARAMS.iter())
                    .position(|&q| centred(q) == image)
                    .expect("a corner")
            })
        })
        .collect()
}

/// The 12 even permutations of a tet's four corners.
fn tet_rotations() -> Vec<[usize; 4]> {
    let mut out = Vec::new();
    for code in 0..256usize {
        let p: [usize; 4] = std::array::from_fn(|i| code >> (2 * i) & 3);
        let distinct = (0..4).all(|i| (i + 1..4).all(|j| p[i] != p[j]));
        if distinct && inversions(&p) % 2 == 0 {
            out.push(p);
        }
    }
    out
}

/// `positions` and `hexes` renumbered: vertices and hexes shuffled, each
/// hex's corners rotated by a random cube rotation.
pub(super) fn renumber_hexes(raw: &RawHexMesh, seed: u64) -> (Vec<[f64; 3]>, Vec<[u32; 8]>) {
    let mut rng = Lcg::new(seed);
    let rotations = hex_rotations();
    let new_of = rng.permutation(raw.positions.len());
    let mut positions = vec![[0.0; 3]; raw.positions.len()];
    for (old, &new) in new_of.iter().enumerate() {
        positions[new as usize] = raw.positions[old];
    }
    let order = rng.permutation(raw.hexes.len());
    let hexes = order
        .iter()
        .map(|&h| {
            let hex = raw.hexes[h as usize];
            let map = rotations[rng.below(rotations.len())];
            std::array::from_fn(|j| new_of[hex[map[j]] as usize])
        })
        .collect();
    (positions, hexes)
}

/// `raw` renumbered: vertices and tets shuffled, each tet's corners (with
/// their parameters) turned by a random even permutation; its walls and
/// features follow the vertices.
pub(super) fn renumber_param(raw: &RawParamMesh, seed: u64) -> RawParamMesh {
    let mut rng = Lcg::new(seed);
    let rotations = tet_rotations();
    let new_of = rng.permutation(raw.positions.len());
    let v = |x: u32| new_of[x as usize];
    let mut positions = vec![[0.0; 3]; raw.positions.len()];
    for (old, &new) in new_of.iter().enumerate() {
        positions[new as usize] = raw.positions[old];
    }
    let order = rng.permutation(raw.tets.len());
    let (mut tets, mut params) = (Vec::new(), Vec::new());
    for &t in &order {
        let p = rotations[rng.below(rotations.len())];
        let (tet, param) = (&raw.tets[t as usize], &raw.params[t as usize]);
        tets.push(std::array::from_fn(|j| v(tet[p[j]])));
        params.push(std::array::from_fn(|j| param[p[j]].clone()));
    }
    let mut out = RawParamMesh::new(positions, tets, params);
    out.path = raw.path.clone();
    out.walls = raw
        .walls
        .as_ref()
        .map(|w| w.iter().map(|(f, d)| (f.map(v), d.clone())).collect());
    out.features = raw.features.as_ref().map(|f| crate::io::hexex::Features {
        vertices: f.vertices.iter().map(|&x| v(x)).collect(),
        edges: f.edges.iter().map(|e| e.map(v)).collect(),
        faces: f.faces.iter().map(|t| t.map(v)).collect(),
    });
    out
}

fn options(effort: Effort) -> Options {
    Options {
        base_complex: true,
        max_tets: 1_000_000,
        effort,
        ..Options::default()
    }
}

/// BC, BC⁻, raw, MC⁺ and MC of `input` at `effort`, each complex validated.
fn counts(input: &Input, effort: Effort) -> [usize; 5] {
    let c = run(input, &options(effort)).unwrap_or_else(|e| panic!("{}: {e}", input.name()));
    c.check_invariants(false).unwrap();
    let b = &c.statistics().blocks;
    [
        b.bc.unwrap_or(usize::MAX),
        b.bc_reduced.unwrap_or(usize::MAX),
        b.raw,
        b.mc_plus,
        b.mc,
    ]
}

/// The counts of a hex mesh and of its renumberings, "" when they agree,
/// else a line naming what moved.
fn hex_mesh_moves(name: &str, raw: &RawHexMesh, effort: Effort) -> String {
    let input = Input::from_hexes(raw.positions.clone(), raw.hexes.clone()).unwrap();
    let first = counts(&input, effort);
    let others: Vec<[usize; 5]> = (1..=RENUMBERINGS)
        .map(|seed| {
            let (p, h) = renumber_hexes(raw, seed);
            counts(&Input::from_hexes(p, h).unwrap(), effort)
        })
        .collect();
    report(name, first, &others)
}

fn param_moves(name: &str, raw: &RawParamMesh, effort: Effort) -> String {
    let read = |p: RawParamMesh| {
        Input::from_parametrization(p, &ReadOptions::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"))
    };
    let first = counts(&read(raw.clone()), effort);
    let others: Vec<[usize; 5]> = (1..=RENUMBERINGS)
        .map(|seed| counts(&read(renumber_param(raw, seed)), effort))
        .collect();
    report(name, first, &others)
}

fn report(name: &str, first: [usize; 5], others: &[[usize; 5]]) -> String {
    eprintln!("{name}: {first:?} renumbered {others:?}");
    if others.iter().all(|c| *c == first) {
        String::new()
    } else {
        format!("{name}: {first:?}, renumbered {others:?}\n")
    }
}

fn assert_none_moved(moved: String) {
    assert!(
        moved.is_empty(),
        "block counts (BC, BC⁻, raw, MC⁺, MC) move under renumbering:\n{moved}"
    );
}

#[test]
fn the_helpers_make_proper_symmetries() {
    let hex = hex_rotations();
    assert_eq!(hex.len(), 24);
    assert!(hex.iter().all(|m| {
        let mut s = *m;
        s.sort_unstable();
        s == [0, 1, 2, 3, 4, 5, 6, 7]
    }));
    // A rotation keeps the cube's handedness: the edges from the image of
    // corner 0 to those of corners 1, 3 and 4 make a right-handed frame.
    for m in &hex {
        let c = |j: usize| CORNER_PARAMS[m[j]];
        let d = |j: usize| std::array::from_fn::<i64, 3, _>(|k| c(j)[k] - c(0)[k]);
        let (a, b, z) = (d(1), d(3), d(4));
        let det = a[0] * (b[1] * z[2] - b[2] * z[1]) - a[1] * (b[0] * z[2] - b[2] * z[0])
            + a[2] * (b[0] * z[1] - b[1] * z[0]);
        assert_eq!(det, 1, "{m:?}");
    }
    let tet = tet_rotations();
    assert_eq!(tet.len(), 12);
}

#[test]
fn generated_models_keep_their_counts_under_renumbering() {
    let mut moved = String::new();
    for (layout, n) in [
        (generate::bracket(), 2),
        (generate::staircase(), 2),
        (generate::l_shape(), 2),
        (generate::wedges(5, 2), 1),
        (generate::torus(8, 1), 1),
    ] {
        moved += &hex_mesh_moves(&layout.name, &layout.refine(n), Effort::Default);
    }
    for (layout, n) in [(generate::bracket(), 1), (generate::wedges(5, 1), 1)] {
        let p = layout.parametrization(n).unwrap();
        moved += &param_moves(&format!("{} (tets)", &layout.name), &p, Effort::Default);
    }
    assert_none_moved(moved);
}

/// The best effort's start delays and tie orders are keyed by positions and
/// canonical ranks, so its counts do not move either.
#[test]
fn the_best_effort_keeps_its_counts_under_renumbering() {
    let mut moved = String::new();
    for (layout, n) in [(generate::bracket(), 2), (generate::staircase(), 2)] {
        moved += &hex_mesh_moves(&layout.name, &layout.refine(n), Effort::Best);
    }
    let p = generate::bracket().parametrization(1).unwrap();
    moved += &param_moves("bracket (tets)", &p, Effort::Best);
    assert_none_moved(moved);
}

/// Small dev hex meshes and parametrizations, five renumberings each.
const DEV_HEX: &[&str] = &[
    "hex/hexalab/2016_gao_sweeping/cat_1.mesh",
    "hex/hexalab/2016_gao_sweeping/femur1_1.mesh",
    "hex/hexalab/2016_gao_sweeping/bunny_1.mesh",
    "hex/hexalab/2019_corman_smf/hex_ellipsoid_coarse.vtk",
    "hex/medialhex/double_beam.mesh",
    "hex/medialhex/dtorus.mesh",
    "hex/medialhex/hanger.mesh",
    "hex/hexalab/2012_li_srf/fandisk.vtk",
    "hex/hexalab/2019_takayama_dualsheet/rod.vtk",
    "hex/hexalab/2019_takayama_dualsheet/hanger.vtk",
    "hex/medialhex/genus3.mesh",
    "hex/medialhex/armchair.mesh",
    "hex/planarhexmeshes/pinion.mesh",
];
/// Dev hex meshes renumbered at the best effort too.
const DEV_BEST: &[&str] = &[
    "hex/medialhex/hanger.mesh",
    "hex/hexalab/2012_li_srf/fandisk.vtk",
];
const DEV_PARAM: &[&str] = &[
    "param/mc3d-samples/hex-me/s01c_cube.hexex",
    "param/mc3d-samples/hex-me/s02c_prism.hexex",
    "param/mc3d-samples/metamesh-guided-hexalab/2019_corman_smf__hex_brokenbullet.hexex",
    "param/mc3d-samples/metamesh-guided-hexalab/2012_li_srf__fandisk.hexex",
    "param/mc3d-samples/metamesh-guided-hexalab/2017_shang_cquad__fandisk.hexex",
    "param/mc3d-samples/metamesh-guided-hexalab/2017_livesu_cylmaps__femur_shell0.hexex",
    "param/mc3d-samples/metamesh-guided-hexalab/2019_takayama_dualsheet__double-torus.hexex",
    "param/mc3d-samples/metamesh-guided-hexalab/2019_takayama_dualsheet__hanger.hexex",
    "param/mc3d-tests/fancy_ring_q.hexex",
    "param/mc3d-tests/hand_q.hexex",
    "param/mc3d-tests/rockerarm_q.hexex",
];

#[test]
#[ignore = "needs dev data"]
fn dev_hex_meshes_keep_their_counts_under_renumbering() {
    let data = data_dir();
    let mut moved = String::new();
    for name in DEV_HEX {
        let raw = crate::io::read_hex_mesh(&data.join(name)).unwrap();
        moved += &hex_mesh_moves(name, &raw, Effort::Default);
    }
    for name in DEV_BEST {
        let raw = crate::io::read_hex_mesh(&data.join(name)).unwrap();
        moved += &hex_mesh_moves(&format!("{name} (best)"), &raw, Effort::Best);
    }
    assert_none_moved(moved);
}

#[test]
#[ignore = "needs dev data"]
fn dev_parametrizations_keep_their_counts_under_renumbering() {
    let data = data_dir();
    let mut moved = String::new();
    for name in DEV_PARAM {
        let raw = RawParamMesh::read(Path::new(&data.join(name))).unwrap();
        moved += &param_moves(name, &raw, Effort::Default);
    }
    for name in &DEV_PARAM[2..4] {
        let raw = RawParamMesh::read(Path::new(&data.join(name))).unwrap();
        moved += &param_moves(&format!("{name} (best)"), &raw, Effort::Best);
    }
    assert_none_moved(moved);
}

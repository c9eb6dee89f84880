//! The hex mesher on the dev data (`#[ignore = "needs dev data"]`): every
//! result passes the checks P1–P3 and C1–C5 inside `hex_mesh` (an error
//! otherwise). Hex meshes at scale 1 come back as themselves; the coarsest
//! meshes have no more hexes than the base complex has blocks (APPLICATIONS
//! §1.1 fact 4), with the exceptions listed and why; the paper's Table 3
//! counts for SPHERE and FANPART.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::data_dir;
use crate::api::Source;
use crate::cells::CellMesh;
use crate::hexmesh::tests::{hexes_by_position, input_hexes};
use crate::hexmesh::{BlockMesh, HexMeshOptions, HexMeshStatistics, Sizing};
use crate::{run, Complexes, Input, Options, Rational, ReadOptions};

/// Dev parametrizations the hex mesher does not take, with the reason.
const NOT_MESHED: &[(&str, &str)] = &[
    (
        "param/libhexex/sphere.hexex",
        "refused on reading: a tet of zero volume that sanitizing cannot fix",
    ),
    ("param/negative/", "invalid on purpose"),
];

fn options() -> Options {
    Options {
        split_self_adjacent: true,
        max_tets: 1_000_000,
        ..Options::default()
    }
}

fn sized(sizing: Sizing) -> HexMeshOptions {
    HexMeshOptions {
        sizing,
        ..HexMeshOptions::default()
    }
}

fn complexes(path: &Path) -> Complexes {
    let input = Input::read(path, &ReadOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    run(&input, &options()).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn mesh(c: &Complexes, sizing: Sizing) -> (BlockMesh, HexMeshStatistics) {
    let made = c
        .hex_mesh(&sized(sizing))
        .unwrap_or_else(|e| panic!("{}: {e}", c.input().name()));
    assert_eq!(made.statistics.hexes, made.mesh.hex_count());
    assert_eq!(made.statistics.check.hexes, made.mesh.hex_count());
    (made.mesh, made.statistics)
}

fn files(dir: &Path, extensions: &[&str], out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            files(&p, extensions, out);
        } else if p
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| extensions.contains(&e))
        {
            out.push(p);
        }
    }
}

/// The reference's base complex block counts by file.
fn reference_bc(data: &Path, table: &str) -> HashMap<String, usize> {
    let text = std::fs::read_to_string(data.join("../reference").join(table)).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let bc = header.iter().position(|h| *h == "bc_blocks").unwrap();
    lines
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            Some((f[0].to_string(), f.get(bc)?.parse().ok()?))
        })
        .collect()
}

/// Why a coarsest mesh may have more hexes than the base complex has
/// blocks, or `None`. The BC's walls contain the MC's, so the BC with every
/// arc 1 is a quantization of the MC⁺ with as many hexes as it has blocks,
/// except where (1) torus cuts, and the halving of blocks they leave
/// meeting themselves, add walls the BC does not have, or (2) lengths of 1
/// would glue hexes that are no neighbours (a ring of one or two blocks, a
/// closed arc, parallel unit arcs) and the repair cut arcs into pieces of
/// at least 1 each. A mesh above the BC with neither is a failure.
fn above_the_base_complex(c: &Complexes, s: &HexMeshStatistics) -> Option<&'static str> {
    match (c.statistics().torus_splits > 0, s.rounds > 1) {
        (true, true) => Some("torus cuts, and lengths that would glue hexes"),
        (true, false) => Some("torus cuts"),
        (false, true) => Some("lengths that would glue hexes"),
        (false, false) => None,
    }
}

/// The dev hex meshes that are refused on reading (`dataset_hex` checks why).
const REFUSED: &[&str] = &[
    "hex/negative/mixedElementMesh.vtk",
    "hex/negative/ref_elements.vtk",
    "hex/ovm/NonManifold.ovm",
];

/// The dev hex meshes but the refused ones, with all five complexes.
fn dev_hex_meshes(data: &Path) -> Vec<(String, Complexes)> {
    let mut paths = Vec::new();
    files(&data.join("hex"), &["mesh", "vtk", "ovm"], &mut paths);
    assert!(
        paths.len() > 100,
        "the dev data has {} hex files",
        paths.len()
    );
    let mut out = Vec::new();
    for p in &paths {
        let rel = p.strip_prefix(data).unwrap().display().to_string();
        let read = Input::read(p, &ReadOptions::default());
        assert_eq!(
            read.is_err(),
            REFUSED.contains(&rel.as_str()),
            "{rel}: {:?}",
            read.err()
        );
        let Ok(input) = read else { continue };
        let c = run(
            &input,
            &Options {
                base_complex: true,
                ..options()
            },
        )
        .unwrap_or_else(|e| panic!("{rel}: {e}"));
        out.push((rel, c));
    }
    out
}

/// Every dev hex mesh at scale 1 gives back its own hexes, and at the
/// coarsest at most its base complex's blocks (every singular edge's
/// valence kept: C5 runs inside).
#[test]
#[ignore = "needs dev data"]
fn dev_hex_meshes_come_back_at_scale_1_and_coarsen_to_at_most_the_base_complex() {
    let data = data_dir();
    let meshes = dev_hex_meshes(&data);
    assert!(meshes.len() > 100, "{} hex meshes read", meshes.len());
    let (mut above, mut unexplained) = (Vec::new(), Vec::new());
    for (rel, c) in &meshes {
        let Source::Hex(input) = c.input().source() else {
            unreachable!("a hex mesh")
        };
        let (back, _) = mesh(c, Sizing::Scale(Rational::ONE));
        assert_eq!(back.hex_count(), input.cell_count(), "{rel}");
        assert_eq!(back.vertex_count(), input.vertex_count(), "{rel}");
        assert_eq!(
            hexes_by_position(input, &back.positions, &back.hexes),
            Some(input_hexes(input)),
            "{rel}"
        );
        let (_, coarsest) = mesh(c, Sizing::Coarsest);
        let bc = c.bc().expect("base complex").complex().block_count();
        eprintln!(
            "{rel}: {} hexes, coarsest {} (BC {bc}, {} rounds, {} torus splits)",
            input.cell_count(),
            coarsest.hexes,
            coarsest.rounds,
            c.statistics().torus_splits
        );
        if coarsest.hexes > bc {
            let line = format!("{rel}: {} > {bc}", coarsest.hexes);
            match above_the_base_complex(c, &coarsest) {
                Some(why) => above.push(format!("{line} ({why})")),
                None => unexplained.push(line),
            }
        }
    }
    eprintln!("coarsest above the base complex: {above:#?}");
    assert!(
        unexplained.is_empty(),
        "coarsest above the base complex, unexplained: {unexplained:#?}"
    );
}

/// Every dev parametrization at the coarsest: no more hexes than the base
/// complex's blocks (MC3D's count) unless [`above_the_base_complex`] says
/// why; SPHERE and FANPART as in the paper's Table 3 (7 and 5).
#[test]
#[ignore = "needs dev data"]
fn dev_parametrizations_at_the_coarsest() {
    let data = data_dir();
    let reference = reference_bc(&data, "mc3d_param.csv");
    let mut paths = Vec::new();
    files(&data.join("param"), &["hexex"], &mut paths);
    assert!(
        paths.len() > 20,
        "the dev data has {} parametrizations",
        paths.len()
    );
    let mut checked = 0;
    for path in &paths {
        let rel = path.strip_prefix(&data).unwrap().display().to_string();
        if NOT_MESHED.iter().any(|(f, _)| rel.starts_with(f)) {
            continue;
        }
        let c = complexes(path);
        let (_, s) = mesh(&c, Sizing::Coarsest);
        checked += 1;
        let table3 = [
            ("fanpart.hexex", 5),
            ("singularity-constrained-fields/sphere.hexex", 7),
        ];
        if let Some((_, paper)) = table3.iter().find(|(f, _)| rel.ends_with(f)) {
            assert_eq!(s.hexes, *paper, "{rel}: the paper's Table 3 has {paper}");
        }
        let Some(&bc) = reference.get(&rel) else {
            eprintln!("{rel}: coarsest {} hexes (no reference BC)", s.hexes);
            continue;
        };
        let why = above_the_base_complex(&c, &s);
        eprintln!("{rel}: coarsest {} hexes, BC {bc} ({why:?})", s.hexes);
        assert!(
            s.hexes <= bc || why.is_some(),
            "{rel}: {} hexes against the BC's {bc}",
            s.hexes
        );
    }
    assert!(checked >= 20, "{checked} parametrizations meshed");
}

/// Coarser meshes of dev hex meshes, at about an eighth of the hexes and at
/// the coarsest, with every singular edge's valence kept (C5) and smoothing
/// never lowering the minimum scaled Jacobian nor adding inverted hexes
/// (the coarsest HANGER went from 7 to 15 with a guard on the minimum
/// alone).
#[test]
#[ignore = "needs dev data"]
fn dev_hex_meshes_coarsened_and_smoothed() {
    let data = data_dir();
    for rel in [
        "hex/hexalab/2012_li_srf/impeller.vtk",
        "hex/hexalab/2012_li_srf/hanger.vtk",
        "hex/planarhexmeshes/pinion.mesh",
        "hex/hexalab/2019_takayama_dualsheet/double-torus.vtk",
    ] {
        let c = complexes(&data.join(rel));
        let target = (c.input().cell_count() as u64 / 8).max(1);
        for sizing in [Sizing::TargetHexes(target), Sizing::Coarsest] {
            let made = c
                .hex_mesh(&HexMeshOptions {
                    sizing: sizing.clone(),
                    smooth: 10,
                    ..HexMeshOptions::default()
                })
                .unwrap_or_else(|e| panic!("{rel}: {e}"));
            let (q, sm) = (&made.statistics.quality, &made.statistics.smoothed);
            eprintln!(
                "{rel} {sizing:?}: {} hexes; scaled Jacobian min {:.3} mean {:.3}, {} ≤ 0; smoothed min {:.3} mean {:.3}, {} ≤ 0",
                made.statistics.hexes, q.min, q.mean, q.non_positive, sm.min, sm.mean, sm.non_positive
            );
            assert!(sm.min >= q.min, "{rel}");
            assert!(sm.non_positive <= q.non_positive, "{rel}");
            assert!(made.statistics.hexes <= c.input().cell_count(), "{rel}");
        }
    }
}

/// The quantized map of small dev parametrizations as an exact integer-grid
/// map (every refined tet positive in ψ, checked inside): written, it reads
/// back exactly seamless, with as many hexes of parametric volume.
#[test]
#[ignore = "needs dev data"]
fn dev_parametrizations_as_integer_grid_maps() {
    let data = data_dir();
    for (rel, sizing) in [
        (
            "param/mc3d-samples/singularity-constrained-fields/sphere.hexex",
            Sizing::Coarsest,
        ),
        (
            "param/mc3d-samples/singularity-constrained-fields/fanpart.hexex",
            Sizing::Coarsest,
        ),
        (
            "param/mc3d-samples/hex-me/n04c_transition_prism.hexex",
            Sizing::Scale(Rational::ONE),
        ),
    ] {
        let c = complexes(&data.join(rel));
        let made = c
            .hex_mesh(&HexMeshOptions {
                sizing,
                igm: true,
                ..HexMeshOptions::default()
            })
            .unwrap_or_else(|e| panic!("{rel}: {e}"));
        let s = &made.statistics;
        let dir =
            std::env::temp_dir().join(format!("brushfire-igm-dataset-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("igm.hexex");
        let mut files = crate::Outputs::new();
        files
            .integer_grid_map(&made, &path, &crate::WriteOptions::default())
            .unwrap();
        files.write().unwrap();
        let strict = ReadOptions {
            sanitize: crate::Sanitize::Never,
        };
        let map = Input::read(&path, &strict).unwrap_or_else(|e| panic!("{rel}: {e}"));
        std::fs::remove_dir_all(&dir).unwrap();
        let Source::Param(param) = map.source() else {
            unreachable!("a parametrization")
        };
        let volume = param.mesh.total_volume().into_owned();
        eprintln!(
            "{rel}: {} hexes, {} tets in ψ, {:.1} s",
            s.hexes,
            map.cell_count(),
            s.seconds.igm
        );
        assert_eq!(Some(map.cell_count()), s.igm_tets, "{rel}");
        assert_eq!(
            volume,
            Rational::from_int(s.hexes as i64),
            "{rel}: ψ's volume"
        );
    }
}

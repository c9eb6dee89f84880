//! The dev hex meshes in `../shared/data/hex` (or `$BRUSHFIRE_DATA/hex`).
//! Every test needs the data, so all are `#[ignore = "needs dev data"]`;
//! `.ci/run` runs them with `--include-ignored` (and fails without the data).

mod common;

use std::collections::HashMap;
use std::path::Path;

use brushfire::error::{Error, InputErrorKind, Location};
use brushfire::{Complexes, Input, ReadOptions};

/// Files that must be refused, with the reason.
const REFUSED: &[(&str, &str)] = &[
    ("hex/negative/mixedElementMesh.vtk", "tetrahedron"),
    ("hex/negative/ref_elements.vtk", "wedge"),
    ("hex/ovm/NonManifold.ovm", "polyhedron with 5 faces"),
];

fn load(path: &Path) -> Result<Input, Error> {
    Input::read(path, &ReadOptions::default())
}

fn run(path: &Path) -> Complexes {
    let input = load(path).unwrap_or_else(|e| panic!("{e}"));
    assert!(!input.is_parametrization());
    common::run_checked(&input)
}

#[test]
#[ignore = "needs dev data"]
fn refused_files_get_typed_errors() {
    let data = common::data_dir();
    for (file, reason) in REFUSED {
        match load(&data.join(file)) {
            Err(Error::Input(e)) => {
                assert!(
                    matches!(e.kind, InputErrorKind::NonHexCell(_)),
                    "{file}: {e}"
                );
                assert!(
                    matches!(e.location, Location::Element { kind: "cell", .. }),
                    "{file}: {e}"
                );
                assert!(e.to_string().contains(reason), "{file}: {e}");
            }
            other => panic!("{file}: expected an input error, got {other:?}"),
        }
    }
}

#[test]
#[ignore = "needs dev data"]
fn example_5_is_one_block_everywhere() {
    let data = common::data_dir();
    let c = run(&data.join("hex/hexalab/2018_wu_fuzzy/Example_5.mesh"));
    assert_eq!(common::counts(&c), [1; 5]);
}

#[test]
#[ignore = "needs dev data"]
fn impeller_stresstest_against_the_paper() {
    let data = common::data_dir();
    let c = run(&data.join("hex/hexalab/2015_livesu_ecr/impeller_stresstest_out.mesh"));
    let [bc, bcr, raw, plus, mc] = common::counts(&c);
    // Paper Table 1: 878 / 176 / 184 / 124 / 37. The base complex is unique;
    // raw and MC⁺ match the paper; MC3D itself gets 37–41 for the MC on
    // renumbered copies. (Our BC⁻ is fully reduced; see the issue note.)
    assert_eq!((bc, raw, plus), (878, 184, 124));
    assert!(mc <= 38, "MC {mc}");
    assert!(bcr <= 176, "BC- {bcr}");
}

#[test]
#[ignore = "needs dev data"]
fn dev_mesh_statistics_are_deterministic() {
    let data = common::data_dir();
    let path = data.join("hex/hexalab/2019_takayama_dualsheet/hanger.vtk");
    let json = || {
        let c = common::run_checked(&load(&path).unwrap());
        let mut s = c.statistics().clone();
        s.seconds = Default::default();
        s.peak_rss_bytes = None;
        s.to_json()
    };
    assert_eq!(json(), json());
}

/// Every hex mesh outside the refused list runs through all five complexes
/// with the validator and the invariants passing.
#[test]
#[ignore = "needs dev data"]
fn every_dev_hex_mesh() {
    let data = common::data_dir();
    let files = common::files_below(&data.join("hex"), &["mesh", "vtk", "ovm"]);
    assert!(
        files.len() > 100,
        "the dev data has {} hex files",
        files.len()
    );
    for path in &files {
        let rel = path
            .strip_prefix(&data)
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        if REFUSED.iter().any(|(f, _)| *f == rel) {
            assert!(load(path).is_err(), "{rel} must be refused");
            continue;
        }
        let c = run(path);
        eprintln!("{rel}: {:?}", common::counts(&c));
    }
}

/// Meshes where our raw complex or MC⁺ is above MC3D's, with our raw, MC⁺
/// and MC asserted exactly so that they cannot silently grow. Ties go by
/// position instead of by id (renumbering invariance, issue 13 item 3), and
/// the id order of this file happened to suit MC3D (with ids: raw 128 and
/// MC⁺ 121). Only the raw complex is above (129 against 128); MC⁺ 116 and
/// MC 33 are below MC3D's 123 and 47. (LEGO_L2 was here, at raw 251 and MC⁺
/// 185 against 215 and 167, until the default effort added the fire that
/// ignites the longest chains of singular edges first: 215 / 167 / 52.)
const ABOVE_THE_REFERENCE: &[(&str, [usize; 3])] = &[(
    "hex/hexalab/2016_cherchi_pcsimp/rockerarm_polycube_out.mesh",
    [129, 116, 33],
)];

/// The base complex is unique: ours equals MC3D's on every mesh it ran on,
/// and our raw, MC⁺ and MC are no larger than its (but on the files of
/// [`ABOVE_THE_REFERENCE`], whose counts are asserted instead).
#[test]
#[ignore = "needs dev data"]
fn against_the_reference_implementation() {
    let data = common::data_dir();
    let table = std::fs::read_to_string(data.join("../reference/mc3d_hex.csv")).unwrap();
    let mut lines = table.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (file, bc, raw, plus, mc) = (
        col("file"),
        col("bc_blocks"),
        col("raw_blocks"),
        col("mc_plus_blocks"),
        col("mc_blocks"),
    );
    let mut checked = 0;
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let want: HashMap<&str, usize> = [("bc", bc), ("raw", raw), ("mc+", plus), ("mc", mc)]
            .into_iter()
            .map(|(k, i)| (k, f[i].parse().unwrap()))
            .collect();
        let c = run(&data.join(f[file]));
        let [b, _, r, p, m] = common::counts(&c);
        eprintln!(
            "{}: BC {b}/{} raw {r}/{} MC+ {p}/{} MC {m}/{}",
            f[file], want["bc"], want["raw"], want["mc+"], want["mc"]
        );
        assert_eq!(b, want["bc"], "{}: base complex", f[file]);
        if let Some((_, ours)) = ABOVE_THE_REFERENCE.iter().find(|(n, _)| *n == f[file]) {
            assert_eq!([r, p, m], *ours, "{}: raw, MC⁺, MC", f[file]);
            checked += 1;
            continue;
        }
        assert!(
            r <= want["raw"] && p <= want["mc+"] && m <= want["mc"],
            "{}: more blocks than MC3D",
            f[file]
        );
        checked += 1;
    }
    assert_eq!(checked, 40);
}

//! The dev parametrizations in `../shared/data/param` (or
//! `$BRUSHFIRE_DATA/param`), against MC3D's numbers in
//! `../shared/reference/mc3d_param.csv`. Every test needs the data, so all
//! are `#[ignore = "needs dev data"]`; `.ci/run` runs them.

mod common;

use std::collections::HashMap;
use std::path::Path;

use brushfire::error::{Error, InputErrorKind, Location};
use brushfire::generate::tetrahedralize;
use brushfire::{run, Complexes, Effort, Input, McPlusRule, Options, ReadOptions, Sanitize};

fn load(path: &Path) -> Result<Input, Error> {
    Input::read(path, &ReadOptions::default())
}

fn analyze(path: &Path, options: &Options) -> Result<Complexes, Error> {
    run(&load(path)?, options)
}

/// Negative files, the line the error must name, and words of its reason.
const REFUSED: &[(&str, Option<usize>, &str)] = &[
    (
        "param/negative/minimal_invalid_charts.hexex",
        Some(11),
        "parametric volume",
    ),
    (
        "param/negative/minimal_missing_tets.hexex",
        None,
        "ends early",
    ),
    ("param/negative/minimal_missing_uvw.hexex", None, ""),
    ("param/negative/minimal_missing_vertices.hexex", None, ""),
    ("param/libhexex/sphere.hexex", None, "parametric volume 0"),
];

#[test]
#[ignore = "needs dev data"]
fn broken_parametrizations_get_typed_errors() {
    let data = common::data_dir();
    for (file, line, reason) in REFUSED {
        match load(&data.join(file)) {
            Err(Error::Input(e)) => {
                let msg = e.to_string();
                assert!(
                    msg.contains(file.rsplit('/').next().unwrap()),
                    "{file}: {msg}"
                );
                assert!(msg.contains(reason), "{file}: {msg}");
                if let Some(l) = line {
                    assert_eq!(e.location, Location::Line(*l), "{file}: {msg}");
                }
                if file.contains("sphere") {
                    // Not exactly seamless as written; sanitizing keeps the
                    // degenerate tet.
                    assert!(
                        matches!(&e.kind, InputErrorKind::AfterSanitizing(k) if matches!(**k, InputErrorKind::InvertedChart { .. })),
                        "{msg}"
                    );
                }
            }
            other => panic!("{file}: expected an input error, got {other:?}"),
        }
    }
}

/// One reference row: column name to value.
fn reference(data: &Path) -> Vec<HashMap<String, String>> {
    let table = std::fs::read_to_string(data.join("../reference/mc3d_param.csv")).unwrap();
    let mut lines = table.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines
        .map(|l| {
            header
                .iter()
                .cloned()
                .zip(l.split(',').map(String::from))
                .collect()
        })
        .collect()
}

fn options(input_walls: bool) -> Options {
    Options {
        base_complex: !input_walls,
        input_walls,
        max_tets: 1_000_000,
        ..Options::default()
    }
}

/// Every exact parametrization runs with the validator passing on every
/// complex; our MC⁺ is no larger than the smaller of MC3D's two MC⁺ counts
/// and our MC no larger than its MC (HANGER, HAND_Q and FANDISK (LI) reach
/// MC3D's MC⁺ by the default MC⁺ rule, [`McPlusRule::Arc`]; the float files
/// HAND and FANCY_RING are in the sanitized test below), our base complex (where both finished) is the same, and the walls stored in each
/// MC3D-samples file give the block count MC3D reports for them.
#[test]
#[ignore = "needs dev data"]
fn against_the_reference_implementation() {
    let data = common::data_dir();
    let mut checked = 0;
    for row in reference(&data) {
        let file = &row["file"];
        // The float files run sanitized, in the next test.
        if file.ends_with("/hand.hexex") || file.ends_with("/fancy_ring.hexex") {
            continue;
        }
        let path = data.join(file);
        let a = analyze(&path, &options(false)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let b = &a.statistics().blocks;
        let n = |k: &str| row[k].parse::<usize>().ok();
        eprintln!(
            "{file}: raw {}/{} MC+ {}/{} MC {}/{} BC {:?}/{}",
            b.raw,
            row["raw_blocks"],
            b.mc_plus,
            row["mc_plus_blocks"],
            b.mc,
            row["mc_blocks"],
            b.bc,
            row["bc_blocks"]
        );
        a.check_invariants(false).unwrap();
        let plus = n("mc_plus_blocks")
            .unwrap()
            .min(n("mc_plus_blocks_2025").unwrap());
        assert!(b.mc_plus <= plus, "{file}: MC+ above MC3D's {plus}");
        assert!(b.mc <= n("mc_blocks").unwrap(), "{file}: MC above MC3D's");
        if let (Some(ours), Some(theirs)) = (b.bc, n("bc_blocks")) {
            assert_eq!(ours, theirs, "{file}: the base complex is unique");
        }
        if let Some(given) = n("input_walls_blocks") {
            let w = analyze(&path, &options(true)).unwrap_or_else(|e| panic!("{file}: {e}"));
            assert_eq!(
                w.statistics().blocks.raw,
                given,
                "{file}: complex of the stored walls"
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 22);
}

/// The best effort's delayed fires and seeded tie orders bring FANDISK
/// (LI)'s MC⁺ from the reference's 25 (the default's) to 24.
#[test]
#[ignore = "needs dev data"]
fn the_best_effort_brings_fandisk_below_the_reference() {
    let data = common::data_dir();
    let file = "param/mc3d-samples/metamesh-guided-hexalab/2012_li_srf__fandisk.hexex";
    let best = Options {
        effort: Effort::Best,
        ..options(false)
    };
    let a = analyze(&data.join(file), &best).unwrap_or_else(|e| panic!("{file}: {e}"));
    a.check_invariants(false).unwrap();
    let b = &a.statistics().blocks;
    assert_eq!([b.raw, b.mc_plus, b.mc], [27, 24, 10]);
}

/// The paper's rule taken literally ([`McPlusRule::ArcOrNode`]: walls that
/// touch a singular node kept too) against the default ([`McPlusRule::Arc`],
/// MC3D's rule): the node rule alone keeps HANGER's and HAND_Q's MC⁺ above
/// MC3D's, and both MC⁺ pass the validator's check that singular arcs and
/// nodes lie on block edges.
#[test]
#[ignore = "needs dev data"]
fn the_mc_plus_rules_on_hanger_and_hand_q() {
    let data = common::data_dir();
    for (file, arc, arc_or_node) in [
        (
            "param/mc3d-samples/metamesh-guided-hexalab/2019_takayama_dualsheet__hanger.hexex",
            [28, 22, 7],
            [28, 25, 7],
        ),
        ("param/mc3d-tests/hand_q.hexex", [46, 40, 12], [46, 46, 12]),
    ] {
        for (rule, want) in [(McPlusRule::Arc, arc), (McPlusRule::ArcOrNode, arc_or_node)] {
            let options = Options {
                mc_plus_rule: rule,
                ..options(false)
            };
            let a = analyze(&data.join(file), &options).unwrap_or_else(|e| panic!("{file}: {e}"));
            let plus = a.mc_plus();
            let report = brushfire::validate(&plus);
            assert!(report.is_valid(), "{file} ({rule}): {report}");
            a.check_invariants(false).unwrap();
            let b = &a.statistics().blocks;
            assert_eq!([b.raw, b.mc_plus, b.mc], want, "{file} ({rule})");
        }
    }
}

/// The float files, sanitized first (as MC3D does), through the whole
/// pipeline with the validator on: raw, MC⁺ and MC. FANCY_RING matches
/// MC3D's counts; HAND's MC⁺ and MC are no larger than MC3D's.
#[test]
#[ignore = "needs dev data"]
fn sanitized_float_files_against_the_reference() {
    let data = common::data_dir();
    let rows = reference(&data);
    for file in [
        "param/mc3d-tests/fancy_ring.hexex",
        "param/mc3d-tests/hand.hexex",
    ] {
        let row = rows
            .iter()
            .find(|r| r["file"] == file)
            .expect("a reference row");
        let options = Options {
            max_tets: 1_000_000,
            ..Options::default()
        };
        let always = ReadOptions {
            sanitize: Sanitize::Always,
        };
        let input = Input::read(data.join(file), &always).unwrap_or_else(|e| panic!("{file}: {e}"));
        let a = run(&input, &options).unwrap_or_else(|e| panic!("{file}: {e}"));
        a.check_invariants(false).unwrap();
        let statistics = a.statistics();
        let b = &statistics.blocks;
        let n = |k: &str| row[k].parse::<usize>().unwrap();
        eprintln!(
            "{file} sanitized: raw {}/{} MC+ {}/{} MC {}/{}, tets after the fire {}/{}, sanitize {:.3} s",
            b.raw,
            n("raw_blocks"),
            b.mc_plus,
            n("mc_plus_blocks"),
            b.mc,
            n("mc_blocks"),
            statistics.tets_after_trace.unwrap_or(0),
            n("tets_after_trace"),
            statistics.seconds.sanitize.unwrap_or(0.0),
        );
        assert!(statistics.seconds.sanitize.is_some_and(|s| s > 0.0));
        if file.ends_with("fancy_ring.hexex") {
            assert_eq!(
                [b.raw, b.mc_plus, b.mc],
                [10, 9, 5],
                "{file}: MC3D's counts"
            );
        } else {
            // HAND: 112 / 55 / 14 against MC3D's 111 / 55 (2025) / 14. It
            // was 133 / 59 / 20 while a step of the tet fire back towards
            // its source cost nothing (see `param::fire`).
            let plus = n("mc_plus_blocks").min(n("mc_plus_blocks_2025"));
            assert!(b.mc_plus <= plus, "{file}: MC⁺ above MC3D's {plus}");
            assert!(b.mc <= n("mc_blocks"), "{file}: MC above MC3D's");
        }
    }
}

/// Dev hex meshes as 24-tet integer-grid parametrizations: the tet fire's
/// base complex is the hex fire's, and its reductions agree.
#[test]
#[ignore = "needs dev data"]
fn tet_fire_agrees_with_the_hex_fire_on_dev_meshes() {
    let data = common::data_dir();
    let files = [
        "hex/hexalab/2018_wu_fuzzy/Example_5.mesh",
        "hex/hexalab/2016_cherchi_pcsimp/rockerarm_polycube_out.mesh",
        "hex/hexalab/2015_livesu_ecr/impeller_stresstest_out.mesh",
    ];
    for file in files {
        let mesh = load(&data.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let hex = common::run_checked(&mesh);
        let never = ReadOptions {
            sanitize: Sanitize::Never,
        };
        let input = Input::from_parametrization(tetrahedralize(&mesh).expect("a hex mesh"), &never)
            .unwrap();
        let tets = run(&input, &options(false)).unwrap();
        let (h, t) = (common::counts(&hex), common::counts(&tets));
        eprintln!("{file}: hex {h:?} tet {t:?}");
        assert_eq!(t[0], h[0], "{file}: the base complex is unique");
        assert_eq!(
            tets.statistics().tets_after_trace,
            Some(input.cell_count()),
            "{file}: no splits"
        );
    }
}

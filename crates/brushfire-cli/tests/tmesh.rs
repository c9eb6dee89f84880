//! `brushfire tmesh` and `--serial`: files, counts, refusals.

use std::path::PathBuf;

mod common;

use common::{brushfire, text};

use brushfire::{generate, run, write, Options, TMeshOptions, WriteOptions};

fn dir(name: &str) -> PathBuf {
    common::dir("tmesh", name)
}

/// The staircase model as a MEDIT file, and its complexes.
fn staircase(at: &std::path::Path) -> (String, brushfire::Complexes) {
    let input = generate::staircase().input(2).unwrap();
    let c = run(&input, &Options::default()).unwrap();
    let path = at.join("staircase.mesh");
    write(&c.mc(), &path, &WriteOptions::default()).unwrap();
    let read = brushfire::Input::read(&path, &Default::default()).unwrap();
    (
        path.to_str().unwrap().to_string(),
        run(&read, &Options::default()).unwrap(),
    )
}

#[test]
fn tmesh_writes_vtu_json_and_picture_with_the_library_counts() {
    let d = dir("files");
    let (input, c) = staircase(&d);
    let expected = c.t_mesh(&TMeshOptions::default()).unwrap().statistics();
    let (vtu, json, png) = (d.join("t.vtu"), d.join("t.json"), d.join("t.png"));
    let out = brushfire(&[
        "tmesh",
        &input,
        "-o",
        vtu.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
        "--variants",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(t["statistics"]["cells"], expected.cells);
    assert_eq!(t["cells"].as_array().unwrap().len(), expected.cells);
    let v = std::fs::read_to_string(&vtu).unwrap();
    assert!(v.contains(&format!("NumberOfCells=\"{}\"", expected.cells)));
    assert!(v.contains("Name=\"knots\""));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    assert!(text(&out.stdout).contains("+MC (NC on MC⁺)"));
}

#[test]
fn tmesh_refuses_an_unknown_extension_before_work() {
    let d = dir("ext");
    let (input, _) = staircase(&d);
    let out = brushfire(&["tmesh", &input, "-o", d.join("t.obj").to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(!d.join("t.obj").exists());
}

#[test]
fn serial_runs_on_both_inputs_and_counts_its_sources() {
    let d = dir("serial");
    let (input, _) = staircase(&d);
    let hexex = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../brushfire/data/wedges-5.hexex"
    );
    let json = d.join("s.json");
    for file in [input.as_str(), hexex] {
        let out = brushfire(&[
            "complex",
            file,
            "--serial",
            "--json",
            json.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{file}: {}", text(&out.stderr));
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let n = |k: &str| {
            s["serial"][k]
                .as_u64()
                .unwrap_or_else(|| panic!("{file}: {k}"))
        };
        assert!(n("skipped") > 0 && n("traced") > 0, "{file}: {s}");
        assert_eq!(
            n("sources"),
            n("traced") + n("skipped") + n("already_burnt")
        );
    }
    let out = brushfire(&["complex", hexex, "--json", json.to_str().unwrap()]);
    assert!(out.status.success());
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(s["serial"]["skipped"].is_null(), "{s}");
}

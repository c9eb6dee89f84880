//! The `brushfire` binary: subcommands, files, exit codes.

use std::path::{Path, PathBuf};

mod common;

use common::{brushfire, text};

use brushfire::{generate, run, write, Options, WriteOptions};

fn dir(name: &str) -> PathBuf {
    common::dir("cli", name)
}

/// A valid input file: the staircase model written by our own MEDIT writer.
fn staircase(at: &Path) -> String {
    let input = generate::staircase().input(2).unwrap();
    let c = run(&input, &Options::default()).unwrap();
    let path = at.join("staircase.mesh");
    write(&c.mc(), &path, &WriteOptions::default()).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn help_names_commands_and_exit_codes() {
    let out = brushfire(&["--help"]);
    assert!(out.status.success());
    let s = text(&out.stdout);
    for word in ["complex", "stats", "validate", "demo", "Exit codes"] {
        assert!(s.contains(word), "{word} missing from --help:\n{s}");
    }
    for sub in ["complex", "stats", "validate", "demo"] {
        assert!(brushfire(&[sub, "--help"]).status.success(), "{sub} --help");
    }
    assert_eq!(
        brushfire(&["complex"]).status.code(),
        Some(2),
        "usage error"
    );
}

#[test]
fn complex_writes_statistics_and_the_mc() {
    let d = dir("complex");
    let input = staircase(&d);
    let json = d.join("s.json");
    let vtu = d.join("mc.vtu");
    let out = brushfire(&[
        "complex",
        &input,
        "--json",
        json.to_str().unwrap(),
        "-o",
        vtu.to_str().unwrap(),
        "--base-complex",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(s["kind"], "hex");
    assert_eq!(s["cells"], 48);
    assert_eq!(s["blocks"]["bc"], 6);
    assert_eq!(s["blocks"]["mc"], 3);
    for key in [
        "walls",
        "arcs",
        "t_arcs",
        "singular_arcs",
        "nodes",
        "torus_splits",
        "facets_tagged",
        "peak_rss_bytes",
    ] {
        assert!(s.get(key).is_some(), "{key}");
    }
    for key in ["read", "trace", "build", "reduce", "total"] {
        assert!(s["seconds"][key].is_number(), "seconds.{key}");
    }
    assert!(std::fs::read_to_string(&vtu)
        .unwrap()
        .contains("UnstructuredGrid"));

    let out = brushfire(&["complex", &input, "--json", json.to_str().unwrap()]);
    assert!(out.status.success());
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(s["blocks"]["bc"].is_null() && s["blocks"]["bc_reduced"].is_null());
}

#[test]
fn bad_inputs_get_distinct_exit_codes_and_one_line() {
    let d = dir("bad");
    let garbage = d.join("garbage.mesh");
    std::fs::write(
        &garbage,
        "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 zero 0\n",
    )
    .unwrap();
    let out = brushfire(&["complex", garbage.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(4));
    let err = text(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("garbage.mesh: line 5") && err.contains("`zero`"),
        "{err}"
    );

    let tet = d.join("tet.vtk");
    std::fs::write(
        &tet,
        "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n",
    )
    .unwrap();
    let out = brushfire(&["complex", tet.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(5), "{}", text(&out.stderr));
    assert!(text(&out.stderr).contains("cell 0: not a hexahedron"));

    let out = brushfire(&["complex", d.join("missing.mesh").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(3));

    let out = brushfire(&[
        "complex",
        &staircase(&d),
        "-o",
        d.join("out.obj").to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "an unknown output format is a usage error, refused up front"
    );
    assert!(text(&out.stderr).contains("-o "), "{}", text(&out.stderr));
}

#[test]
fn stats_goes_on_past_failures() {
    let d = dir("stats");
    staircase(&d);
    std::fs::write(
        d.join("broken.vtk"),
        "# vtk DataFile Version 3.0\nx\nBINARY\n",
    )
    .unwrap();
    let csv = d.join("out.csv");
    let out = brushfire(&["stats", d.to_str().unwrap(), "--csv", csv.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let table = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows.len(), 3, "{table}");
    // The columns are the library's, derived from its statistics struct.
    assert_eq!(rows[0], brushfire::Statistics::csv_header(false));
    assert!(rows[0].starts_with(
        "input,error,kind,vertices,cells,singular_edges,tets,tets_after_trace,tet_splits,features,sanitized,blocks_bc,"
    ));
    assert!(rows[1].contains("broken.vtk") && rows[1].contains("unsupported"));
    assert!(rows[2].contains("staircase.mesh,,hex,"), "{}", rows[2]);
}

#[test]
fn validate_reports_every_complex() {
    let d = dir("validate");
    let out = brushfire(&["validate", &staircase(&d)]);
    assert!(out.status.success());
    assert_eq!(
        text(&out.stdout).matches(": valid (").count(),
        5,
        "{}",
        text(&out.stdout)
    );
}

#[test]
fn demo_writes_its_files() {
    let d = dir("demo");
    let out = brushfire(&["demo", d.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    for f in [
        "bracket.mc.vtu",
        "bracket.bc.vtu",
        "bracket.stats.json",
        "wedges-5.mc.vtu",
        "torus-12-1.mc.vtu",
        "wedges-5-tets.hexex",
        "wedges-5-tets.mc.hexex",
        "wedges-5-tets.mc.vtu",
        "bracket.mc.png",
        "bracket.bc-mc.png",
        "bracket.html",
        "bracket.hexes-coarsest.vtu",
        "bracket.hexmesh.png",
        "wedges-5-tets.hexes.vtu",
    ] {
        assert!(d.join(f).is_file(), "{f}");
    }
    assert!(text(&out.stdout).contains("all complexes validated"));
    assert!(text(&out.stdout).contains("wedges-5-tets: MC+ 5 blocks, scale 1.0000: 40 hexes"));
    assert!(text(&out.stdout).contains("bracket.html in a browser"));
}

#[test]
fn parametrizations_run_and_their_walls_read_back() {
    let d = dir("param");
    assert!(brushfire(&["demo", d.to_str().unwrap()]).status.success());
    let input = d.join("wedges-5-tets.hexex");
    let json = d.join("stats.json");
    let out = brushfire(&[
        "complex",
        input.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "-o",
        d.join("again.mc.hexex").to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stats: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(stats["kind"], "param");
    assert_eq!(stats["tets"], 24 * 5 * 8);
    let mc = stats["blocks"]["mc"].as_u64().unwrap();
    // The MC written with its walls is its own raw complex when read back.
    let back = d.join("back.json");
    let out = brushfire(&[
        "complex",
        d.join("again.mc.hexex").to_str().unwrap(),
        "--input-walls",
        "--json",
        back.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let back: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&back).unwrap()).unwrap();
    assert_eq!(back["blocks"]["raw"].as_u64().unwrap(), mc);
    // Without a wall list, --input-walls is refused.
    let out = brushfire(&["complex", input.to_str().unwrap(), "--input-walls"]);
    assert_eq!(out.status.code(), Some(4), "{}", text(&out.stderr));
    assert!(text(&out.stderr).contains("lists no walls"));
    let out = brushfire(&["validate", input.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stdout));
    assert!(text(&out.stdout).contains("keeps every tet's exact parametric volume"));
}

#[test]
fn render_writes_a_png_and_refuses_bad_options() {
    let d = dir("render");
    let input = staircase(&d);
    let png = d.join("staircase.png");
    let out = brushfire(&[
        "render",
        &input,
        "-o",
        png.to_str().unwrap(),
        "--exploded",
        "0.4",
        "--view",
        "20,30",
        "--size",
        "200x150",
        "--show",
        "distance",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    // Width and height in the IHDR chunk.
    assert_eq!(&bytes[16..24], &[0, 0, 0, 200, 0, 0, 0, 150]);
    let pair = d.join("pair.png");
    let out = brushfire(&[
        "render",
        &input,
        "-o",
        pair.to_str().unwrap(),
        "--side-by-side",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    for bad in [
        ["--size", "10x10"],
        ["--view", "north"],
        ["--exploded", "-1"],
        ["--show", "all"],
    ] {
        let out = brushfire(&[
            "render",
            &input,
            "-o",
            png.to_str().unwrap(),
            bad[0],
            bad[1],
        ]);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
    }
}

#[test]
fn view_writes_one_self_contained_page() {
    let d = dir("view");
    let input = staircase(&d);
    let html = d.join("staircase.html");
    let out = brushfire(&["view", &input, "-o", html.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.starts_with("<!DOCTYPE html>"));
    assert!(!page.contains("/*BRUSHFIRE-DATA*/"));
    // Nothing fetched from elsewhere: no external scripts, styles or URLs.
    for external in ["src=", "href=", "http:", "https:", "@import"] {
        assert!(!page.contains(external), "{external}");
    }
    for name in ["\"MC\"", "\"BC\""] {
        assert!(page.contains(name), "{name}");
    }
}

#[test]
fn saved_complexes_render_and_view_and_explode_in_vtu() {
    let d = dir("saved");
    assert!(brushfire(&["demo", d.to_str().unwrap()]).status.success());
    let saved = d.join("wedges-5-tets.mc.hexex");
    let saved = saved.to_str().unwrap();
    let png = d.join("saved.png");
    let out = brushfire(&[
        "render",
        saved,
        "--input-walls",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    let html = d.join("saved.html");
    let out = brushfire(&["view", saved, "--input-walls", "-o", html.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    // The complex as an exploded .vtu, with the block dimensions.
    let vtu = d.join("exploded.vtu");
    let out = brushfire(&[
        "complex",
        saved,
        "--input-walls",
        "--exploded",
        "0.5",
        "-o",
        vtu.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let text_vtu = std::fs::read_to_string(&vtu).unwrap();
    assert!(text_vtu.contains("Name=\"block_dims\""));
    // An exploded view is not a parametrization: .hexex is refused.
    let out = brushfire(&[
        "complex",
        saved,
        "--input-walls",
        "--exploded",
        "0.5",
        "-o",
        d.join("x.hexex").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("--exploded"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn the_mc_plus_rule_is_chosen_by_name() {
    let d = dir("mc-plus-rule");
    let input = staircase(&d);
    for rule in ["arc", "arc-or-node"] {
        let out = brushfire(&["stats", &input, "--mc-plus-rule", rule]);
        assert!(out.status.success(), "{rule}: {}", text(&out.stderr));
    }
    let out = brushfire(&["stats", &input, "--mc-plus-rule", "node"]);
    assert_eq!(out.status.code(), Some(2), "a usage error");
    assert!(
        text(&out.stderr).contains("arc-or-node"),
        "{}",
        text(&out.stderr)
    );
}

//! `brushfire hexmesh`, and `--hexmesh` in `render`, `view` and `stats`:
//! the files written read back as what they claim to be, and bad requests
//! are refused before any work, with nothing written.

use std::path::{Path, PathBuf};

mod common;

use common::{brushfire, s};

use brushfire::{
    generate, run, validate, write, Input, Options, ReadOptions, Statistics, WriteOptions,
};

fn dir(name: &str) -> PathBuf {
    common::dir("hexmesh", name)
}

/// The crate's shipped five-wedge parametrization.
fn wedges_hexex() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../brushfire/data/wedges-5.hexex")
}

/// A hex mesh with a tunnel and concave edges: the bracket, written as
/// `.mesh` by our own MEDIT writer.
fn bracket(at: &Path) -> PathBuf {
    let input = generate::bracket().input(2).unwrap();
    let c = run(&input, &Options::default()).unwrap();
    let path = at.join("bracket.mesh");
    write(&c.mc(), &path, &WriteOptions::default()).unwrap();
    path
}

/// Raw, MC⁺ and MC block counts of a file, every complex validated.
fn counts(path: &Path) -> [usize; 3] {
    let input = Input::read(path, &ReadOptions::default()).unwrap();
    let c = run(&input, &Options::default()).unwrap();
    for complex in c.iter() {
        assert!(validate(&complex).is_valid(), "{}", path.display());
    }
    let b = &c.statistics().blocks;
    [b.raw, b.mc_plus, b.mc]
}

/// The hexes of a MEDIT file as sorted lists of their corners' positions.
fn medit_hexes(path: &Path) -> Vec<Vec<[u64; 3]>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines().map(str::trim);
    fn count<'a>(lines: &mut impl Iterator<Item = &'a str>, section: &str) -> usize {
        lines.find(|l| *l == section).unwrap();
        lines.next().unwrap().parse().unwrap()
    }
    let n = count(&mut lines, "Vertices");
    let positions: Vec<[u64; 3]> = (0..n)
        .map(|_| {
            let f: Vec<f64> = lines
                .next()
                .unwrap()
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            [f[0].to_bits(), f[1].to_bits(), f[2].to_bits()]
        })
        .collect();
    let m = count(&mut lines, "Hexahedra");
    let mut hexes: Vec<Vec<[u64; 3]>> = (0..m)
        .map(|_| {
            let ids: Vec<usize> = lines
                .next()
                .unwrap()
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            let mut corners: Vec<[u64; 3]> = ids[..8].iter().map(|&i| positions[i - 1]).collect();
            corners.sort_unstable();
            corners
        })
        .collect();
    hexes.sort_unstable();
    hexes
}

#[test]
fn a_hex_mesh_at_scale_1_comes_back_with_its_statistics() {
    let d = dir("unit");
    let input = bracket(&d);
    let out = d.join("back.mesh");
    let json = d.join("s.json");
    let run = brushfire(&["hexmesh", s(&input), "-o", s(&out), "--json", s(&json)]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let before = Input::read(&input, &ReadOptions::default()).unwrap();
    let after = Input::read(&out, &ReadOptions::default()).unwrap();
    assert_eq!(after.cell_count(), before.cell_count());
    assert_eq!(after.vertex_count(), before.vertex_count());
    assert_eq!(after.singular_edge_count(), before.singular_edge_count());
    // The same hexes: as sets of corner positions (the numbering differs).
    assert_eq!(medit_hexes(&out), medit_hexes(&input));
    let stats: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let h = &stats["hexmesh"];
    assert_eq!(h["hexes"], before.cell_count());
    assert_eq!(h["optimal"], true);
    assert_eq!(h["complex"], "mc-plus");
    assert_eq!(h["quality"]["non_positive"], 0);
    assert!(h["seconds"]["quantize"].is_number());
}

#[test]
fn a_parametrization_gives_hexes_and_an_integer_grid_map_that_reads_back() {
    let d = dir("igm");
    let (out, igm) = (d.join("coarse.ovm"), d.join("igm.hexex"));
    let run = brushfire(&[
        "hexmesh",
        s(&wedges_hexex()),
        "-o",
        s(&out),
        "--coarsest",
        "--igm",
        s(&igm),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let said = String::from_utf8_lossy(&run.stdout);
    assert!(said.contains("5 hexes"), "{said}");
    let hexes = Input::read(&out, &ReadOptions::default()).unwrap();
    assert_eq!(hexes.cell_count(), 5);
    // The map is exact and seamless as written: it reads without
    // sanitizing, and its complexes validate.
    let strict = ReadOptions {
        sanitize: brushfire::Sanitize::Never,
    };
    let map = Input::read(&igm, &strict).unwrap();
    assert!(map.is_parametrization());
    assert!(map.cell_count() >= 960);
    let c = brushfire::run(&map, &Options::default()).unwrap();
    assert!(c.iter().all(|m| validate(&m).is_valid()));
    assert!(c.statistics().singular_edges > 0);
}

#[test]
fn bad_requests_are_refused_before_any_work_and_write_nothing() {
    let d = dir("refused");
    let input = bracket(&d);
    let out = d.join("out.mesh");
    let cases: &[(&[&str], i32, &str)] = &[
        (&["--igm", "x.hexex"], 2, "needs a parametrization"),
        (&["--scale", "0"], 2, "--coarsest"),
        (&["--scale=-1"], 2, "positive"),
        (&["--scale", "2", "--coarsest"], 2, "cannot be used with"),
        (&["--scale", "1e99999999"], 2, "positive number"),
        (&["--scale", "50", "--max-hexes", "1000"], 6, "--max-hexes"),
        (&["--target-hexes", "0"], 2, "target-hexes"),
        (&["--solver-seconds", "nan"], 2, "seconds"),
        (&["--smooth", "100000"], 2, "--smooth"),
        (&["--max-hexes", "0"], 2, "--max-hexes"),
    ];
    for (extra, code, says) in cases {
        let mut args = vec!["hexmesh", s(&input), "-o", s(&out)];
        args.extend_from_slice(extra);
        let r = brushfire(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(*code), "{extra:?}: {err}");
        assert!(err.contains(says), "{extra:?}: {err}");
        assert!(!out.exists(), "{extra:?} wrote {}", out.display());
    }
    let txt = d.join("out.txt");
    let r = brushfire(&["hexmesh", s(&input), "-o", s(&txt)]);
    assert_eq!(r.status.code(), Some(2));
    let r = brushfire(&["hexmesh", s(&input), "-o", s(&input)]);
    assert_eq!(r.status.code(), Some(2), "the input as output");
    assert!(counts(&input)[0] > 0, "the input is untouched");
}

#[test]
fn stats_with_hexmesh_adds_its_columns_to_every_row() {
    let d = dir("stats");
    bracket(&d);
    std::fs::write(
        d.join("broken.mesh"),
        "MeshVersionFormatted 2\nDimension 3\nVertices\n2\n",
    )
    .unwrap();
    let csv = d.join("s.csv");
    let r = brushfire(&["stats", s(&d), "--hexmesh", "--coarsest", "--csv", s(&csv)]);
    assert_eq!(r.status.code(), Some(1), "one input fails");
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text.lines().collect();
    assert_eq!(rows[0], Statistics::csv_header(true));
    let columns = rows[0].split(',').count();
    assert_eq!(rows.len(), 3);
    let header: Vec<&str> = rows[0].split(',').collect();
    let hexes = header.iter().position(|c| *c == "hexmesh_hexes").unwrap();
    for row in &rows[1..] {
        assert_eq!(row.split(',').count(), columns, "{row}");
    }
    let bracket_row: Vec<&str> = rows
        .iter()
        .find(|r| r.contains("bracket"))
        .unwrap()
        .split(',')
        .collect();
    let coarsest: usize = bracket_row[hexes].parse().unwrap();
    assert!(coarsest > 0 && coarsest < 100, "{coarsest}");
}

#[test]
fn render_and_view_show_the_hex_mesh() {
    let d = dir("pictures");
    let input = bracket(&d);
    let (png, html) = (d.join("h.png"), d.join("h.html"));
    let r = brushfire(&[
        "render",
        s(&input),
        "--hexmesh",
        "--side-by-side",
        "-o",
        s(&png),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    let r = brushfire(&["view", s(&input), "--hexmesh", "--coarsest", "-o", s(&html)]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(std::fs::read_to_string(&html).unwrap().contains("hexes"));
}

//! The complex's JSON (`structure`): every file written is valid against
//! `docs/complex.schema.json`, reads back over its input, and validates;
//! the same input gives the same bytes. The dev-data round trips are
//! `#[ignore = "needs dev data"]` (`.ci/run` runs them).

mod common;

use std::path::{Path, PathBuf};

use brushfire::{generate, run, structure, validate, Input, Options, ReadOptions, Sanitize};

fn schema() -> jsonschema::Validator {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../docs/complex.schema.json"
    );
    let schema: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    jsonschema::validator_for(&schema).expect("the schema is a valid JSON Schema")
}

/// Write, check against the schema, read, validate, and compare what the
/// loaded complex implies with the file; every complex of `options`.
/// Returns how many complexes went through.
fn round_trip(input: &Input, options: &Options, schema: &jsonschema::Validator) -> usize {
    let c = run(input, options).unwrap_or_else(|e| panic!("{}: {e}", input.name()));
    let all = structure::Collection {
        schema_version: structure::SCHEMA_VERSION,
        complexes: c.iter().map(|m| m.structure().unwrap()).collect(),
    };
    let json = all.to_json();
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    let errors: Vec<String> = schema
        .iter_errors(&value)
        .map(|e| e.to_string())
        .take(3)
        .collect();
    assert!(errors.is_empty(), "{}: {errors:?}", input.name());
    let path = Path::new("complexes.json");
    let files = structure::parse(path, &json).unwrap();
    let loaded =
        structure::load(input, path, &json).unwrap_or_else(|e| panic!("{}: {e}", input.name()));
    for (file, l) in files.iter().zip(&loaded) {
        let got = l.get();
        let report = validate(&got);
        assert!(
            report.is_valid(),
            "{} {}: {report}",
            input.name(),
            file.complex
        );
        l.check_derived(file, path)
            .unwrap_or_else(|e| panic!("{} {}: {e}", input.name(), file.complex));
    }
    loaded.len()
}

#[test]
fn demo_models_round_trip_and_match_the_schema() {
    let schema = schema();
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    for (layout, n) in [
        (generate::bracket(), 2),
        (generate::torus(12, 1), 1),
        (generate::staircase(), 2),
        (generate::wedges(5, 2), 1),
    ] {
        let input = layout.input(n).unwrap();
        assert_eq!(round_trip(&input, &options, &schema), 5);
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
    let input = Input::read(path, &ReadOptions::default()).unwrap();
    assert!(round_trip(&input, &options, &schema) >= 3);
}

#[test]
fn the_same_input_gives_the_same_bytes() {
    let write = || {
        let input = generate::bracket().input(2).unwrap();
        run(&input, &Options::default())
            .unwrap()
            .mc()
            .structure()
            .unwrap()
            .to_json()
    };
    let a = write();
    assert_eq!(a, write());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    assert_eq!(a, pool.install(write), "one thread or many");
}

#[test]
fn the_bracket_mc_has_seven_blocks() {
    // The README's example.
    let input = generate::bracket().input(2).unwrap();
    let s = run(&input, &Options::default())
        .unwrap()
        .mc()
        .structure()
        .unwrap();
    assert_eq!(s.blocks.len(), 7);
    assert_eq!(s.complex, "MC");
}

/// The README's Python snippet, run on the bracket's MC: standard library
/// only, it prints one line per block with its size.
#[test]
fn the_readme_python_snippet_reads_the_file() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md")).unwrap();
    let section = readme
        .find("## The complex as data")
        .expect("the README's JSON section");
    let start = section
        + readme[section..]
            .find("```python\n")
            .expect("a Python snippet")
        + "```python\n".len();
    let snippet = &readme[start..start + readme[start..].find("```").unwrap()];
    let dir = std::env::temp_dir().join(format!("brushfire-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = generate::bracket().input(2).unwrap();
    let s = run(&input, &Options::default())
        .unwrap()
        .mc()
        .structure()
        .unwrap();
    std::fs::write(dir.join("bracket.mc.json"), s.to_json()).unwrap();
    let out = std::process::Command::new("python3")
        .arg("-c")
        .arg(snippet)
        .current_dir(&dir)
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 7, "{text}");
    for (line, b) in lines.iter().zip(&s.blocks) {
        let [u, v, w] = b.dims.clone().map(|d| d.to_string());
        assert_eq!(
            *line,
            format!("block {}: {u} x {v} x {w}, {} cells", b.id.0, b.cells.len())
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The dev files below `folder` with one of `extensions`, but those under
/// `negative/` (refused by design; the dataset tests check their errors).
fn dev_files(folder: &str, extensions: &[&str]) -> Vec<PathBuf> {
    let mut list = common::files_below(&common::data_dir().join(folder), extensions);
    list.retain(|p| !p.components().any(|c| c.as_os_str() == "negative"));
    list
}

#[test]
#[ignore = "needs dev data"]
fn every_dev_hex_mesh_round_trips() {
    let schema = schema();
    let mut list = dev_files("hex", &["mesh", "vtk", "ovm"]);
    let mut checked = 0;
    // The one refused file outside `negative/` (dataset_hex.rs checks its error).
    list.retain(|p| !p.ends_with("ovm/NonManifold.ovm"));
    for path in &list {
        let input = Input::read(path, &ReadOptions::default())
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        checked += round_trip(&input, &Options::default(), &schema);
    }
    assert!(
        checked >= 3 * 20,
        "{checked} complexes of {} files",
        list.len()
    );
}

#[test]
#[ignore = "needs dev data"]
fn every_exact_dev_parametrization_round_trips() {
    let schema = schema();
    let list = dev_files("param", &["hexex"]);
    let exact = ReadOptions {
        sanitize: Sanitize::Never,
    };
    let (mut checked, mut not_exact) = (0, Vec::new());
    for path in &list {
        let Ok(input) = Input::read(path, &exact) else {
            not_exact.push(path.display().to_string());
            continue;
        };
        let options = Options {
            max_tets: 1_000_000,
            ..Options::default()
        };
        checked += round_trip(&input, &options, &schema);
        eprintln!("{}: round trip of 3 complexes", path.display());
    }
    eprintln!("not exact (sanitized elsewhere): {not_exact:?}");
    assert!(
        checked >= 3 * 10,
        "{checked} complexes of {} files",
        list.len()
    );
}

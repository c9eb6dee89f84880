//! `brushfire complex --complex-json` and `brushfire validate --complex-json`:
//! the file written, read back and validated; an edited file refused or
//! found invalid, never accepted.

use std::path::{Path, PathBuf};

mod common;

use common::{brushfire, s, text};

use brushfire::{generate, run, write, Options, WriteOptions};

fn dir(name: &str) -> PathBuf {
    common::dir("complex-json", name)
}

/// The bracket model as a MEDIT file.
fn bracket(at: &Path) -> PathBuf {
    let input = generate::bracket().input(2).unwrap();
    let c = run(&input, &Options::default()).unwrap();
    let path = at.join("bracket.mesh");
    write(&c.raw(), &path, &WriteOptions::default()).unwrap();
    path
}

fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn the_mc_is_written_read_back_and_valid() {
    let d = dir("mc");
    let input = bracket(&d);
    let json = d.join("bracket.mc.json");
    let out = brushfire(&["complex", s(&input), "--complex-json", s(&json)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mc = read_json(&json);
    assert_eq!(mc["complex"], "MC");
    assert_eq!(mc["blocks"].as_array().unwrap().len(), 7);

    let out = brushfire(&["validate", s(&input), "--complex-json", s(&json)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        !text(&out.stdout).contains("INVALID"),
        "{}",
        text(&out.stdout)
    );
}

#[test]
fn all_complexes_go_in_one_file() {
    let d = dir("all");
    let input = bracket(&d);
    let json = d.join("bracket.all.json");
    let out = brushfire(&["complex", s(&input), "--complex-json", s(&json), "--all"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let all = read_json(&json);
    let names: Vec<&str> = all["complexes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["complex"].as_str().unwrap())
        .collect();
    assert!(names.contains(&"raw") && names.contains(&"MC+") && names.contains(&"MC"));
    let out = brushfire(&["validate", s(&input), "--complex-json", s(&json)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
}

#[test]
fn an_edited_block_is_not_accepted() {
    let d = dir("edited");
    let input = bracket(&d);
    let json = d.join("bracket.mc.json");
    let out = brushfire(&["complex", s(&input), "--complex-json", s(&json)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mut mc = read_json(&json);
    let dims = &mut mc["blocks"][0]["dims"];
    let u: i64 = dims[0].as_str().unwrap().parse().unwrap();
    dims[0] = serde_json::Value::String((u + 1).to_string());
    mc["blocks"][0]["dims_f64"][0] = serde_json::json!((u + 1) as f64);
    std::fs::write(&json, serde_json::to_string(&mc).unwrap()).unwrap();

    let out = brushfire(&["validate", s(&input), "--complex-json", s(&json)]);
    assert_eq!(out.status.code(), Some(5), "{}", text(&out.stderr));
}

#[test]
fn a_complex_of_another_input_is_refused() {
    let d = dir("other");
    let input = bracket(&d);
    let json = d.join("bracket.mc.json");
    let out = brushfire(&["complex", s(&input), "--complex-json", s(&json)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let other = d.join("wedges.mesh");
    let w = generate::wedges(5, 1).input(2).unwrap();
    let c = run(&w, &Options::default()).unwrap();
    write(&c.raw(), &other, &WriteOptions::default()).unwrap();

    let out = brushfire(&["validate", s(&other), "--complex-json", s(&json)]);
    assert_eq!(out.status.code(), Some(5), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("bracket.mc.json"),
        "{}",
        text(&out.stderr)
    );
}

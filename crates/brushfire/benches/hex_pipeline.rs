//! The hex pipeline end to end: all five complexes (BC, BC⁻, raw, MC⁺, MC)
//! with validation, on a generated 26,620-hex model and, when the dev data
//! is there, on the largest dev hex meshes.
//!
//! `cargo bench -p brushfire --bench hex_pipeline`

use std::path::PathBuf;
use std::time::Duration;

use brushfire::{generate, run, Effort, Input, Options, ReadOptions};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn data_dir() -> Option<PathBuf> {
    let dir = match std::env::var_os("BRUSHFIRE_DATA") {
        Some(d) => PathBuf::from(d),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"),
    };
    dir.join("MANIFEST.tsv").is_file().then_some(dir)
}

fn load(path: &std::path::Path) -> Input {
    Input::read(path, &ReadOptions::default()).unwrap()
}

fn inputs() -> Vec<(String, Input)> {
    let mut out = vec![(
        "wedges-5 26620 hexes".to_string(),
        generate::wedges(5, 4).input(11).unwrap(),
    )];
    match data_dir() {
        Some(data) => {
            for f in [
                "hex/hexalab/2016_gao_sweeping/cat_3.mesh",
                "hex/hexalab/2019_xu_singsimp/toy1_input.mesh",
                "hex/hexalab/2016_livesu_skeleton/rocker_arm.mesh",
            ] {
                out.push((
                    f.rsplit('/').next().unwrap().to_string(),
                    load(&data.join(f)),
                ));
            }
        }
        None => eprintln!("hex_pipeline: dev data absent, benchmarking generated input only"),
    }
    out
}

fn pipeline(c: &mut Criterion) {
    let mut g = c.benchmark_group("all five complexes");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    for (name, mesh) in inputs() {
        for (label, effort) in [("search", Effort::Default), ("one order", Effort::Fast)] {
            let options = Options {
                base_complex: true,
                validate: true,
                effort,
                ..Options::default()
            };
            g.bench_with_input(BenchmarkId::new(label, &name), &mesh, |b, m| {
                b.iter(|| run(m, &options).unwrap())
            });
        }
    }
    g.finish();
}

fn reading(c: &mut Criterion) {
    let Some(data) = data_dir() else { return };
    let path = data.join("hex/hexalab/2016_gao_sweeping/cat_3.mesh");
    let mut g = c.benchmark_group("read and connect");
    g.sample_size(10);
    g.bench_function("cat_3.mesh", |b| b.iter(|| load(&path)));
    g.finish();
}

criterion_group!(benches, pipeline, reading);
criterion_main!(benches);

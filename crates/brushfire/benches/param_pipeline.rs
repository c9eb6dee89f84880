//! The whole parametrization pipeline on four dev parametrizations (HAND_Q,
//! HANGER, FANCY_RING and S01B_CUBE): per input, `read` is `Input::read`
//! (parsing the exact numbers, the exact charts and transitions, singular
//! edges), `complex` is `run` with the default options (raw, MC⁺ and MC,
//! each validated, as `brushfire complex F` does), and `read + complex` is
//! both, as a user waits for them. The setup prints the stage seconds of one
//! run.
//!
//! The inputs come from the development data folder `$BRUSHFIRE_DATA`
//! (default: `shared/data` beside the repository). This benchmark needs
//! them: a missing file is an error, not a skipped case.
//!
//! `BRUSHFIRE_DATA=/path/to/data cargo bench -p brushfire --bench param_pipeline`

use std::path::PathBuf;
use std::time::Duration;

use brushfire::{run, Input, Options, ReadOptions};
use criterion::{criterion_group, criterion_main, Criterion};

const INPUTS: [&str; 4] = [
    "param/mc3d-tests/hand_q.hexex",
    "param/mc3d-samples/metamesh-guided-hexalab/2019_takayama_dualsheet__hanger.hexex",
    "param/mc3d-tests/fancy_ring.hexex",
    "param/mc3d-samples/hex-me/s01b_cube.hexex",
];

fn data_dir() -> PathBuf {
    std::env::var_os("BRUSHFIRE_DATA").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"),
        PathBuf::from,
    )
}

fn pipeline(c: &mut Criterion) {
    let options = Options::default();
    let read = ReadOptions::default();
    for file in INPUTS {
        let path = data_dir().join(file);
        assert!(
            path.is_file(),
            "param_pipeline needs the development data: {} is missing \
             (set BRUSHFIRE_DATA to the data folder)",
            path.display()
        );
        let name = file.rsplit('/').next().unwrap();
        let input = Input::read(&path, &read).unwrap();
        let complexes = run(&input, &options).unwrap();
        let s = complexes.statistics();
        let t = &s.seconds;
        eprintln!(
            "{name}: {} tets, {} after the fire; blocks raw {} / MC⁺ {} / MC {}; seconds: \
             read {:.4}, sanitize {:.4}, trace {:.4}, build {:.4}, reduce {:.4}, validate {:.4}",
            s.cells,
            s.tets_after_trace.unwrap_or(0),
            s.blocks.raw,
            s.blocks.mc_plus,
            s.blocks.mc,
            t.read,
            t.sanitize.unwrap_or(0.0),
            t.trace,
            t.build,
            t.reduce,
            t.validate
        );
        let mut g = c.benchmark_group(name);
        g.sample_size(10).measurement_time(Duration::from_secs(10));
        g.bench_function("read", |b| b.iter(|| Input::read(&path, &read).unwrap()));
        g.bench_function("complex", |b| b.iter(|| run(&input, &options).unwrap()));
        g.bench_function("read + complex", |b| {
            b.iter(|| run(&Input::read(&path, &read).unwrap(), &options).unwrap())
        });
        g.finish();
    }
}

criterion_group!(benches, pipeline);
criterion_main!(benches);

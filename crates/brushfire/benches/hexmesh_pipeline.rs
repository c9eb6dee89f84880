//! Hex meshing against the complex alone, on two dev parametrizations and
//! one dev hex mesh: per input, `complex` is `run` (with
//! `split_self_adjacent`, as `brushfire hexmesh` does), and `hexmesh
//! coarsest` and `hexmesh scale 1` are `run` followed by `hex_mesh` of the
//! MC⁺ at that sizing. The setup prints, once per case, the hex count and
//! the seconds of each step of one call. The inputs are read from
//! the development data folder `$BRUSHFIRE_DATA` (default: `shared/data`
//! beside the repository); a missing file is named and skipped.
//!
//! `cargo bench -p brushfire --bench hexmesh_pipeline`

use std::path::PathBuf;
use std::time::Duration;

use brushfire::{run, HexMeshOptions, Input, Options, ReadOptions, Sizing};
use criterion::{criterion_group, criterion_main, Criterion};

const INPUTS: [&str; 3] = [
    "param/mc3d-tests/hand_q.hexex",
    "param/mc3d-tests/rockerarm_q.hexex",
    "hex/hexalab/2012_li_srf/impeller.vtk",
];

fn data_dir() -> PathBuf {
    std::env::var_os("BRUSHFIRE_DATA").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"),
        PathBuf::from,
    )
}

fn pipeline(c: &mut Criterion) {
    let options = Options {
        split_self_adjacent: true,
        ..Options::default()
    };
    let sizings = [
        ("hexmesh coarsest", Sizing::Coarsest),
        ("hexmesh scale 1", HexMeshOptions::default().sizing),
    ];
    for file in INPUTS {
        let path = data_dir().join(file);
        if !path.is_file() {
            eprintln!("hexmesh_pipeline: {} missing, skipped", path.display());
            continue;
        }
        let name = file.rsplit('/').next().unwrap();
        let input = Input::read(&path, &ReadOptions::default()).unwrap();
        let complexes = run(&input, &options).unwrap();
        let mut g = c.benchmark_group(name);
        g.sample_size(10).measurement_time(Duration::from_secs(15));
        g.bench_function("complex", |b| b.iter(|| run(&input, &options).unwrap()));
        for (label, sizing) in &sizings {
            let hex_options = HexMeshOptions {
                sizing: sizing.clone(),
                ..HexMeshOptions::default()
            };
            let s = match complexes.hex_mesh(&hex_options) {
                Ok(made) => made.statistics,
                Err(e) => {
                    eprintln!("{name}: {label}: {e} (not benchmarked)");
                    continue;
                }
            };
            let t = s.seconds;
            eprintln!(
                "{name}: {label}: {} hexes, {} vertices; seconds: layout {:.4}, quantize {:.4}, \
                 extract {:.4}, check {:.4}, smooth {:.4}, igm {:.4}",
                s.hexes, s.vertices, t.layout, t.quantize, t.extract, t.check, t.smooth, t.igm
            );
            g.bench_function(*label, |b| {
                b.iter(|| {
                    run(&input, &options)
                        .unwrap()
                        .hex_mesh(&hex_options)
                        .unwrap()
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, pipeline);
criterion_main!(benches);

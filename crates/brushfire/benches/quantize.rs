//! Quantization (Eqs. 3–4) of synthetic 3D tilings shaped like a motorcycle
//! complex over a base complex grid (`hexmesh::quantize::synthetic`), at the
//! coarsest scale and at scale 1, from about 1,300 to 11,000 arcs.

use std::time::Duration;

use brushfire::hexmesh::quantize::{solve, synthetic::tiling, Problem, SolveOptions};
use brushfire::Rational;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("quantize");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for (splits, lines) in [(200, 8), (800, 12), (2000, 16)] {
        for scale in [0, 1] {
            let problem = Problem {
                scale: Rational::from_int(scale),
                ..tiling(3, splits, lines, 36, 1)
            };
            let q = solve(&problem, &SolveOptions::default()).expect("solvable");
            assert!(q.optimal);
            let name = format!("s={scale} arcs");
            g.bench_with_input(
                BenchmarkId::new(name, problem.lengths.len()),
                &problem,
                |b, p| b.iter(|| solve(p, &SolveOptions::default()).expect("solvable")),
            );
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

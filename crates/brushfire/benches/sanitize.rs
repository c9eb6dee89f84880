//! Sanitization (paper Sec. 6) of a generated parametrization with
//! solver-like noise of 1e-9, at growing sizes: the valence-5 wedges as 24
//! tets per hex with one chart per hex, the worst case for the core system
//! (every interior hex face is a cut facet).

use std::time::Duration;

use brushfire::generate::{self, perturbed};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("sanitize");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    for n in [1, 2, 4] {
        let raw = generate::wedges(5, 2)
            .parametrization(n)
            .expect("a generated mesh");
        let noisy = perturbed(&raw, 1e-9, 1);
        g.bench_with_input(
            BenchmarkId::new("wedges-5 tets", raw.tets.len()),
            &noisy,
            |b, noisy| b.iter(|| noisy.sanitize().expect("sanitizable")),
        );
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Block meshes of about a million hexes: the checks (C1–C5 and the grid
//! check), the scaled Jacobian statistics, the drawable geometry, and one
//! smoothing round on a smaller mesh.
//!
//! `cargo bench -p brushfire --bench hexmesh`

use std::time::Duration;

use brushfire::generate;
use brushfire::hexmesh::{self, check, smooth, BlockMesh, BoundarySurface, Expected, QualityStats};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn inputs() -> Vec<(String, BlockMesh, Expected)> {
    let mut out = Vec::new();
    let (m, e) = generate::wedges(5, 8).block_mesh(30).unwrap();
    out.push((format!("wedges-5 {} hexes", m.hex_count()), m, e));
    let (m, e) = generate::cube().block_mesh(100).unwrap();
    out.push((format!("cube {} hexes", m.hex_count()), m, e));
    out
}

fn checks(c: &mut Criterion) {
    let mut g = c.benchmark_group("hexmesh");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    for (name, mesh, expected) in inputs() {
        check(&mesh, &expected).unwrap();
        g.bench_with_input(BenchmarkId::new("check", &name), &mesh, |b, m| {
            b.iter(|| check(m, &expected).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("quality", &name), &mesh, |b, m| {
            b.iter(|| QualityStats::of(m))
        });
        g.bench_with_input(BenchmarkId::new("geometry", &name), &mesh, |b, m| {
            b.iter(|| hexmesh::geometry(m).unwrap())
        });
    }
    let (mesh, _) = generate::wedges(5, 2).block_mesh(20).unwrap();
    let surface = BoundarySurface::of_block_mesh(&mesh).unwrap();
    let name = format!("wedges-5 {} hexes", mesh.hex_count());
    g.bench_with_input(BenchmarkId::new("smooth 1 round", &name), &mesh, |b, m| {
        b.iter(|| smooth(&mut m.clone(), 1, &surface).unwrap())
    });
    g.finish();
}

criterion_group!(benches, checks);
criterion_main!(benches);

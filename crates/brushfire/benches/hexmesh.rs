//! Block meshes of about a million hexes: the checks (C1–C5 and the grid
//! check), the scaled Jacobian statistics, the drawable geometry, and one
//! smoothing round on a smaller mesh.
//!
//! `cargo bench -p brushfire --bench hexmesh`

use std::time::Duration;

use brushfire::generate::{self, Layout};
use brushfire::hex::HexMesh;
use brushfire::hexmesh::{
    self, check, euler_characteristics, singular_edges, smooth, BlockMesh, BoundarySurface,
    Expected, QualityStats,
};
use brushfire::ids::VertexId;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

/// `layout` refined `n` times as a block mesh, each coarse hex a block (the
/// refinement lists each coarse hex's hexes in grid order, corners along
/// its axes), with what its checks expect, from the crate's hex mesh.
fn refined(layout: &Layout, n: u32) -> (BlockMesh, Expected) {
    let raw = layout.refine(n);
    let per_block = (n * n * n) as usize;
    let hexes = raw.hexes.len();
    let mut m = BlockMesh {
        positions: raw.positions.clone(),
        hexes: raw.hexes.clone(),
        hex_block: (0..hexes).map(|h| (h / per_block) as u32).collect(),
        hex_grid: (0..hexes)
            .map(|h| {
                let i = (h % per_block) as u32;
                [i % n, (i / n) % n, i / (n * n)]
            })
            .collect(),
        vertex_singular: vec![false; raw.positions.len()],
    };
    let mesh = HexMesh::build(raw).unwrap();
    let back = |v: u32| mesh.file_vertex(VertexId(v)) as u32;
    let euler = euler_characteristics(&mesh);
    let singular: Vec<_> = singular_edges(&mesh)
        .into_iter()
        .map(|([a, b], v)| ([back(a), back(b)], v))
        .collect();
    for ([a, b], _) in &singular {
        m.vertex_singular[*a as usize] = true;
        m.vertex_singular[*b as usize] = true;
    }
    let expected = Expected {
        euler_volume: euler.volume,
        euler_boundary: euler.boundary,
        singular_edges: singular,
    };
    (m, expected)
}

fn inputs() -> Vec<(String, BlockMesh, Expected)> {
    let mut out = Vec::new();
    let (m, e) = refined(&generate::wedges(5, 8), 30);
    out.push((format!("wedges-5 {} hexes", m.hex_count()), m, e));
    let (m, e) = refined(&generate::cube(), 100);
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
    let (mesh, _) = refined(&generate::wedges(5, 2), 20);
    let surface = BoundarySurface::of_block_mesh(&mesh).unwrap();
    let name = format!("wedges-5 {} hexes", mesh.hex_count());
    g.bench_with_input(BenchmarkId::new("smooth 1 round", &name), &mesh, |b, m| {
        b.iter(|| smooth(&mut m.clone(), 1, &surface).unwrap())
    });
    g.finish();
}

criterion_group!(benches, checks);
criterion_main!(benches);

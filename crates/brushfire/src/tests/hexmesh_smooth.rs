//! Quality and smoothing of block meshes: a perturbed grid gets better, stays
//! on its boundary and keeps its fixed vertices; the checks still pass.

use crate::generate;
use crate::hexmesh::{
    check, singular_edges, smooth, BlockMesh, BoundarySurface, Expected, QualityStats,
};
use crate::pipeline::Options;

/// A deterministic stream of numbers in [−1, 1).
fn noise(seed: &mut u64) -> f64 {
    *seed ^= *seed << 13;
    *seed ^= *seed >> 7;
    *seed ^= *seed << 17;
    (*seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// The box faces a point of an `n`-grid lies on: per axis, whether it is at 0 or n.
fn faces(p: [f64; 3], n: f64) -> [bool; 3] {
    p.map(|x| x.abs() < 1e-9 || (x - n).abs() < 1e-9)
}

/// A 6³ grid with every vertex moved by up to 0.35 within the faces and
/// edges of the box it lies on.
fn perturbed_grid(n: u32) -> BlockMesh {
    let mut m = BlockMesh::box_grid([n; 3]);
    let mut seed = 11u64;
    for p in &mut m.positions {
        let on = faces(*p, f64::from(n));
        for i in 0..3 {
            let d = 0.35 * noise(&mut seed);
            if !on[i] {
                p[i] += d;
            }
        }
    }
    m
}

#[test]
fn smoothing_a_perturbed_grid_improves_it_on_its_boundary() {
    let n = 6;
    let straight = BlockMesh::box_grid([n; 3]);
    let surface = BoundarySurface::of_block_mesh(&straight).unwrap();
    let mut m = perturbed_grid(n);
    let start = m.clone();
    let before = QualityStats::of(&m);
    assert!(before.min < 0.8, "the noise matters: {before:?}");
    let report = smooth(&mut m, 5, &surface).unwrap();
    assert_eq!(report.before, before);
    let after = QualityStats::of(&m);
    assert_eq!(report.after, after);
    assert!(after.min >= before.min, "{before:?} → {after:?}");
    assert!(after.mean > before.mean + 0.02, "{before:?} → {after:?}");
    assert!(report.moves > 0);
    let nf = f64::from(n);
    for (v, (p, q)) in start.positions.iter().zip(&m.positions).enumerate() {
        let (was, is) = (faces(*p, nf), faces(*q, nf));
        let count = was.iter().filter(|&&b| b).count();
        // Boundary vertices stay on their faces, edge vertices on their edges.
        for i in 0..3 {
            if was[i] {
                assert!(is[i], "vertex {v} left its face: {p:?} → {q:?}");
            }
        }
        // Box corners do not move.
        if count == 3 {
            assert_eq!(p, q, "corner {v}");
        }
    }
    // Combinatorics untouched: the same checks pass.
    check(&m, &Expected::of_hexes(&straight).unwrap()).unwrap();
}

#[test]
fn smoothing_is_deterministic_and_never_lowers_the_minimum_on_a_model() {
    let mesh = generate::wedges(5, 1).hex_mesh(3).unwrap();
    let out = crate::pipeline::run(&mesh, &Options::default()).unwrap();
    let base = BlockMesh::from_hex_complex(&mesh, &out.mc).unwrap();
    let surface = BoundarySurface::of_cell_mesh(&mesh);
    let mut seed = 5u64;
    let mut noisy = base.clone();
    for p in &mut noisy.positions {
        for x in p.iter_mut() {
            *x += 0.05 * noise(&mut seed);
        }
    }
    let mut a = noisy.clone();
    let mut b = noisy.clone();
    let ra = smooth(&mut a, 3, &surface).unwrap();
    let rb = smooth(&mut b, 3, &surface).unwrap();
    assert_eq!(a, b);
    assert_eq!(ra, rb);
    assert!(ra.after.min >= ra.before.min, "{ra:?}");
    // Vertices where arcs end or meet stay where they were.
    let fixed_ends: Vec<usize> = (0..noisy.vertex_count())
        .filter(|&v| noisy.vertex_singular[v])
        .filter(|&v| {
            let arcs = singular_edges(&mesh)
                .iter()
                .filter(|(e, _)| e.contains(&(v as u32)))
                .count();
            arcs != 2
        })
        .collect();
    assert!(!fixed_ends.is_empty());
    for v in fixed_ends {
        assert_eq!(a.positions[v], noisy.positions[v], "vertex {v}");
    }
    check(&a, &Expected::of(&mesh)).unwrap();
}

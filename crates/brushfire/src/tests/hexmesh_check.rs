//! The block-mesh checks: meshes that must pass (grids, the generated
//! models seen through their complexes) and hand-broken ones, each of which
//! must fail the check named for its fault.

use std::collections::HashMap;

use crate::generate;
use crate::hex::HexMesh;
use crate::hexmesh::{
    check, euler_characteristics, BlockMesh, Check, CheckFailure, EdgeValence, Expected,
};
use crate::param::input::ParamInput;
use crate::pipeline::Options;

/// The irregular edges of a box grid, by hand: the hex edges along the
/// box's twelve edges, each in one hex.
fn box_expected(dims: [u32; 3]) -> Expected {
    let [nx, ny, nz] = dims;
    let id = |i: u32, j: u32, k: u32| i + (nx + 1) * (j + (ny + 1) * k);
    let one = EdgeValence {
        valence: 1,
        boundary: true,
    };
    let mut edges = Vec::new();
    for (a, b) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
        for i in 0..nx {
            edges.push(([id(i, a * ny, b * nz), id(i + 1, a * ny, b * nz)], one));
        }
        for j in 0..ny {
            edges.push(([id(a * nx, j, b * nz), id(a * nx, j + 1, b * nz)], one));
        }
        for k in 0..nz {
            edges.push(([id(a * nx, b * ny, k), id(a * nx, b * ny, k + 1)], one));
        }
    }
    Expected {
        euler_volume: 1,
        euler_boundary: 2,
        singular_edges: edges,
    }
}

/// `layout` refined `n` times, and its block mesh through its MC.
fn through_mc(layout: generate::Layout, n: u32) -> (HexMesh, BlockMesh) {
    let mesh = layout.hex_mesh(n).unwrap();
    let out = crate::pipeline::run(&mesh, &Options::default()).unwrap();
    let m = BlockMesh::from_hex_complex(&mesh, &out.mc).unwrap();
    (mesh, m)
}

/// Only Euler characteristics: no edge may be irregular.
fn euler_only(volume: i64, boundary: i64) -> Expected {
    Expected {
        euler_volume: volume,
        euler_boundary: boundary,
        singular_edges: Vec::new(),
    }
}

/// Unit cubes at integer positions, vertices shared where positions
/// coincide, each cube its own block.
fn cubes(cells: &[[u32; 3]]) -> BlockMesh {
    let mut ids: HashMap<[u32; 3], u32> = HashMap::new();
    let mut m = BlockMesh::default();
    for c in cells {
        let hex = BlockMesh::box_grid([1, 1, 1]).positions;
        let corners: Vec<u32> = [0, 1, 3, 2, 4, 5, 7, 6]
            .iter()
            .map(|&k| {
                let p = hex[k].map(|x| x as u32);
                let at = [c[0] + p[0], c[1] + p[1], c[2] + p[2]];
                *ids.entry(at).or_insert_with(|| {
                    m.positions.push(at.map(f64::from));
                    m.vertex_singular.push(true);
                    (m.positions.len() - 1) as u32
                })
            })
            .collect();
        m.hex_block.push(m.hexes.len() as u32);
        m.hexes.push(corners.try_into().unwrap());
        m.hex_grid.push([0, 0, 0]);
    }
    m
}

/// Every hex its own block (so that a mesh with holes keeps the grid check).
fn one_block_per_hex(mut m: BlockMesh) -> BlockMesh {
    m.hex_block = (0..m.hexes.len() as u32).collect();
    m.hex_grid = vec![[0, 0, 0]; m.hexes.len()];
    m
}

fn failure(m: &BlockMesh, e: &Expected) -> CheckFailure {
    let f = check(m, e).expect_err("the check must fail");
    assert!(f.to_string().starts_with(&format!("{}:", f.check())), "{f}");
    f
}

#[test]
fn a_box_grid_passes_with_hand_counted_expectations() {
    let dims = [3, 2, 2];
    let m = BlockMesh::box_grid(dims);
    let r = check(&m, &box_expected(dims)).unwrap();
    assert_eq!(r.hexes, 12);
    assert_eq!(r.vertices, 4 * 3 * 3);
    assert_eq!(r.quads, 4 * 2 * 2 + 3 * 3 * 2 + 3 * 2 * 3);
    assert_eq!(r.boundary_quads, 2 * (3 * 2 + 3 * 2 + 2 * 2));
    assert_eq!(r.irregular_edges, 4 * (3 + 2 + 2));
    assert_eq!((r.euler_volume, r.euler_boundary), (1, 2));
}

#[test]
fn generated_models_pass_through_their_complexes() {
    let models = [
        (generate::wedges(5, 1), 2),
        (generate::wedges(3, 2), 2),
        (generate::l_shape(), 2),
        (generate::staircase(), 2),
        (generate::bracket(), 1),
        (generate::torus(8, 1), 2),
    ];
    for (layout, n) in models {
        let mesh = layout.hex_mesh(n).unwrap();
        let out = crate::pipeline::run(&mesh, &Options::default()).unwrap();
        for (name, complex) in [("raw", &out.raw), ("mc+", &out.mc_plus), ("mc", &out.mc)] {
            let m = BlockMesh::from_hex_complex(&mesh, complex).unwrap();
            let r = check(&m, &Expected::of(&mesh))
                .unwrap_or_else(|f| panic!("{} {name}: {f}", layout.name));
            assert_eq!(r.hexes, mesh.hex_count());
            assert_eq!(m.block_count(), complex.blocks.len());
        }
    }
}

#[test]
fn euler_characteristics_agree_between_hexes_and_their_tets() {
    for (layout, volume, boundary) in [
        (generate::wedges(5, 1), 1, 2),
        (generate::torus(6, 0), 0, 0),
        (generate::bracket(), 1, 2),
    ] {
        let mesh = layout.hex_mesh(1).unwrap();
        let e = euler_characteristics(&mesh);
        assert_eq!(
            (e.volume, e.boundary),
            (volume, boundary),
            "{}",
            layout.name
        );
        let tets =
            ParamInput::build(generate::tetrahedralize_mesh(&mesh, "t.hexex".into())).unwrap();
        assert_eq!(
            euler_characteristics(&tets.mesh),
            e,
            "{} as tets",
            layout.name
        );
    }
}

#[test]
fn a_valence_five_edge_is_expected_with_its_valence() {
    let (mesh, m) = through_mc(generate::wedges(5, 1), 2);
    let mut e = Expected::of(&mesh);
    let inner: Vec<_> = e
        .singular_edges
        .iter()
        .filter(|(_, v)| !v.boundary)
        .collect();
    assert_eq!(inner.len(), 2, "two hex edges on the valence-5 arc");
    assert!(inner.iter().all(|(_, v)| v.valence == 5));
    // A wrong valence, a missing edge, an extra edge: each fails C5.
    let i = e
        .singular_edges
        .iter()
        .position(|(_, v)| !v.boundary)
        .unwrap();
    e.singular_edges[i].1.valence = 3;
    let f = failure(&m, &e);
    assert_eq!(f.check(), Check::C5);
    assert!(
        matches!(f, CheckFailure::SingularEdge { expected: Some(v), found: Some(w), .. }
        if v.valence == 3 && w.valence == 5),
        "{f}"
    );
    e.singular_edges.remove(i);
    let f = failure(&m, &e);
    assert!(
        matches!(
            f,
            CheckFailure::SingularEdge {
                expected: None,
                found: Some(_),
                ..
            }
        ),
        "{f}"
    );
    // Expecting a regular edge, or one that is not there, fails too.
    let with_extra = |pair: [u32; 2]| {
        let mut e = Expected::of(&mesh);
        let inner = EdgeValence {
            valence: 3,
            boundary: false,
        };
        e.singular_edges.push((pair, inner));
        failure(&m, &e)
    };
    let singular = Expected::of(&mesh).singular_edges;
    let regular = m
        .hexes
        .iter()
        .flat_map(|h| [[h[0], h[1]], [h[1], h[2]], [h[0], h[4]]])
        .find(|p| !singular.iter().any(|(q, _)| q == p || [q[1], q[0]] == *p))
        .unwrap();
    for pair in [regular, [0, 99_999]] {
        let f = with_extra(pair);
        assert!(
            matches!(f, CheckFailure::SingularEdge { found: None, .. }),
            "{f}"
        );
    }
    let mut e = Expected::of(&mesh);
    e.singular_edges.push(e.singular_edges[0]);
    assert!(matches!(
        failure(&m, &e),
        CheckFailure::ExpectedTwice { .. }
    ));
}

#[test]
fn a_wrong_singular_flag_fails_c5() {
    let dims = [3, 2, 2];
    let mut m = BlockMesh::box_grid(dims);
    m.vertex_singular[0] = false;
    assert_eq!(
        failure(&m, &box_expected(dims)),
        CheckFailure::SingularFlag {
            vertex: 0,
            flagged: false
        }
    );
}

#[test]
fn shape_faults_fail_c1() {
    let dims = [3, 2, 2];
    let e = box_expected(dims);
    let good = BlockMesh::box_grid(dims);
    let mut m = good.clone();
    m.hex_grid.pop();
    assert!(matches!(
        failure(&m, &e),
        CheckFailure::FieldLength {
            field: "hex_grid",
            ..
        }
    ));
    let mut m = good.clone();
    m.hexes[3][2] = 1000;
    assert!(matches!(
        failure(&m, &e),
        CheckFailure::VertexOutOfRange {
            hex: 3,
            vertex: 1000,
            ..
        }
    ));
    let mut m = good.clone();
    m.hexes[3][2] = m.hexes[3][0];
    assert!(matches!(
        failure(&m, &e),
        CheckFailure::RepeatedCorner { hex: 3, .. }
    ));
    let mut m = good.clone();
    m.positions.push([9.0; 3]);
    m.vertex_singular.push(false);
    assert_eq!(failure(&m, &e), CheckFailure::UnusedVertex { vertex: 36 });
}

#[test]
fn a_duplicated_hex_fails_c1() {
    // Alone, a copy (mirrored so that orientations agree) is a duplicate.
    let mut m = BlockMesh::box_grid([1, 1, 1]);
    let h = m.hexes[0];
    m.hexes
        .push([h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]]);
    m.hex_block.push(1);
    m.hex_grid.push([0, 0, 0]);
    assert_eq!(
        failure(&m, &Expected::default()),
        CheckFailure::DuplicateHex { hexes: [0, 1] }
    );
    // In a grid, the copy puts three hexes on its inner quads.
    let mut m = BlockMesh::box_grid([3, 2, 2]);
    m.hexes.push(m.hexes[5]);
    m.hex_block.push(1);
    m.hex_grid.push([0, 0, 0]);
    let f = failure(&m, &Expected::default());
    assert!(
        matches!(f, CheckFailure::QuadInManyHexes { hexes: 3, .. }),
        "{f}"
    );
}

#[test]
fn an_inverted_hex_fails_c1() {
    let dims = [3, 2, 2];
    let mut m = BlockMesh::box_grid(dims);
    let h = m.hexes[4];
    m.hexes[4] = [h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]];
    let f = failure(&m, &box_expected(dims));
    assert!(
        matches!(f, CheckFailure::QuadOrientation { hexes, .. } if hexes.contains(&4)),
        "{f}"
    );
}

#[test]
fn grid_faults_fail_the_grid_check() {
    let dims = [3, 2, 2];
    let e = box_expected(dims);
    let mut m = BlockMesh::box_grid(dims);
    m.hex_grid.swap(0, 1);
    assert!(matches!(
        failure(&m, &e),
        CheckFailure::GridAdjacency { block: 0, .. }
    ));
    let mut m = BlockMesh::box_grid(dims);
    m.hex_grid[1] = m.hex_grid[0];
    assert!(matches!(
        failure(&m, &e),
        CheckFailure::GridDuplicate { block: 0, .. }
    ));
    let mut m = BlockMesh::box_grid(dims);
    m.hex_grid[1] = [7, 0, 0];
    assert!(matches!(
        failure(&m, &e),
        CheckFailure::GridNotBox { block: 0, .. }
    ));
    // Two cubes side by side, each a 1×1×1 block, then claimed as one
    // 2×1×1 block without sharing a quad.
    let mut m = cubes(&[[0, 0, 0], [3, 0, 0]]);
    m.hex_block = vec![0, 0];
    m.hex_grid = vec![[0, 0, 0], [1, 0, 0]];
    assert!(matches!(
        failure(&m, &Expected::default()),
        CheckFailure::GridCut {
            block: 0,
            shared: 0,
            expected: 1
        }
    ));
}

#[test]
fn cubes_sharing_only_an_edge_fail_c2() {
    let m = cubes(&[[0, 0, 0], [1, 1, 0]]);
    let f = failure(&m, &Expected::default());
    assert!(
        matches!(f, CheckFailure::BoundaryEdge { quads: 4, .. }),
        "{f}"
    );
    assert_eq!(f.check(), Check::C2);
}

#[test]
fn cubes_sharing_only_a_vertex_fail_c2() {
    let m = cubes(&[[0, 0, 0], [1, 1, 1]]);
    let f = failure(&m, &Expected::default());
    let shared = m.positions.iter().position(|p| *p == [1.0; 3]).unwrap() as u32;
    assert_eq!(f, CheckFailure::PinchedVertex { vertex: shared });
}

#[test]
fn a_missing_hex_leaving_a_cavity_fails_c2() {
    let mut m = one_block_per_hex(BlockMesh::box_grid([3, 3, 3]));
    m.hexes.remove(13);
    m.hex_block.pop();
    m.hex_grid.pop();
    let expected = euler_only(1, 2);
    assert_eq!(
        failure(&m, &expected),
        CheckFailure::BoundaryEuler {
            found: 4,
            expected: 2
        }
    );
    // With the cavity's boundary expected, the volume count still differs.
    let expected = Expected {
        euler_boundary: 4,
        ..expected
    };
    assert_eq!(
        failure(&m, &expected),
        CheckFailure::VolumeEuler {
            found: 2,
            expected: 1
        }
    );
}

/// Two copies of a grid glued at some of their vertices (by position).
fn glued(dims: [u32; 3], at: &[[f64; 3]]) -> BlockMesh {
    let a = BlockMesh::box_grid(dims);
    let n = a.positions.len() as u32;
    let mut m = a.clone();
    let mut b = a.clone();
    for hex in &mut b.hexes {
        for v in hex.iter_mut() {
            *v += n;
        }
    }
    m.positions
        .extend(a.positions.iter().map(|p| [p[0] + 10.0, p[1], p[2]]));
    m.vertex_singular.extend(a.vertex_singular.iter());
    m.hexes.extend(b.hexes);
    m.hex_block.extend(b.hex_block.iter().map(|_| 1));
    m.hex_grid.extend(b.hex_grid);
    for p in at {
        let v = a.positions.iter().position(|q| q == p).unwrap() as u32;
        for hex in &mut m.hexes {
            for w in hex.iter_mut() {
                if *w == v + n {
                    *w = v;
                }
            }
        }
    }
    // Drop the copies' glued vertices, renumbering.
    let used: Vec<bool> = {
        let mut u = vec![false; m.positions.len()];
        m.hexes.iter().flatten().for_each(|&v| u[v as usize] = true);
        u
    };
    let mut new = vec![u32::MAX; used.len()];
    let mut out = BlockMesh {
        hexes: Vec::new(),
        ..BlockMesh::default()
    };
    for (v, &u) in used.iter().enumerate() {
        if u {
            new[v] = out.positions.len() as u32;
            out.positions.push(m.positions[v]);
            out.vertex_singular.push(m.vertex_singular[v]);
        }
    }
    out.hexes = m.hexes.iter().map(|h| h.map(|v| new[v as usize])).collect();
    out.hex_block = m.hex_block;
    out.hex_grid = m.hex_grid;
    out
}

#[test]
fn grids_glued_at_an_inner_vertex_fail_c3() {
    let m = glued([2, 2, 2], &[[1.0, 1.0, 1.0]]);
    let e = euler_only(1, 4);
    assert_eq!(
        failure(&m, &e),
        CheckFailure::VertexLinkDisconnected { vertex: 13 }
    );
}

#[test]
fn grids_glued_along_an_inner_edge_fail_c3() {
    let m = glued([2, 2, 3], &[[1.0, 1.0, 1.0], [1.0, 1.0, 2.0]]);
    let e = euler_only(1, 4);
    let f = failure(&m, &e);
    assert!(
        matches!(
            f,
            CheckFailure::EdgeFan {
                hexes: 8,
                reached: 4,
                ..
            }
        ),
        "{f}"
    );
}

#[test]
fn a_torus_passes_only_with_its_own_euler_characteristics() {
    let (mesh, m) = through_mc(generate::torus(8, 0), 2);
    let mut e = Expected::of(&mesh);
    assert_eq!((e.euler_volume, e.euler_boundary), (0, 0));
    check(&m, &e).unwrap();
    e.euler_boundary = 2;
    assert_eq!(
        failure(&m, &e),
        CheckFailure::BoundaryEuler {
            found: 0,
            expected: 2
        }
    );
    e.euler_boundary = 0;
    e.euler_volume = 1;
    assert_eq!(
        failure(&m, &e),
        CheckFailure::VolumeEuler {
            found: 0,
            expected: 1
        }
    );
}

#[test]
fn the_check_does_not_depend_on_hex_or_vertex_order() {
    let (mesh, m) = through_mc(generate::staircase(), 2);
    let e = Expected::of(&mesh);
    let r = check(&m, &e).unwrap();
    // Reverse the hexes and renumber the vertices backwards.
    let n = m.positions.len() as u32;
    let flip = |v: u32| n - 1 - v;
    let mut r2 = m.clone();
    r2.hexes = m.hexes.iter().rev().map(|h| h.map(flip)).collect();
    r2.hex_block = m.hex_block.iter().rev().copied().collect();
    r2.hex_grid = m.hex_grid.iter().rev().copied().collect();
    r2.positions = m.positions.iter().rev().copied().collect();
    r2.vertex_singular = m.vertex_singular.iter().rev().copied().collect();
    let e2 = Expected {
        singular_edges: e
            .singular_edges
            .iter()
            .map(|&([a, b], v)| ([flip(a), flip(b)], v))
            .collect(),
        ..e.clone()
    };
    assert_eq!(check(&r2, &e2).unwrap(), r);
}

//! Generated models whose complexes are derived by hand.

use crate::exact::Rational;
use crate::generate::{self, Layout};

/// The hex mesh of `layout` refined `n` times.
fn mesh(layout: &Layout, n: u32) -> crate::hex::HexMesh {
    layout.hex_mesh(n).expect("generated meshes are valid")
}

#[test]
fn cube_is_one_block() {
    for n in [1, 3] {
        let mesh = mesh(&generate::cube(), n);
        let c = super::run_checked(&mesh);
        assert_eq!(super::counts(&c), [1; 5]);
        assert_eq!(c.mc.walls.len(), 6);
        assert_eq!(c.mc.arcs.len(), 12);
        assert_eq!(c.mc.nodes.len(), 8);
        assert_eq!(
            c.mc.singular_arc_count(),
            12,
            "the cube's edges are convex, hence singular"
        );
        assert_eq!(c.mc.blocks[0].dims, [n as i64; 3].map(Rational::from_int));
    }
}

#[test]
fn three_wedges() {
    // Three 90° wedges around a valence-3 edge: every wall touches it, so the
    // MC⁺ keeps all three blocks; fully reduced, two wedges merge into one
    // 180° block and the third cannot join.
    let mesh = mesh(&generate::wedges(3, 2), 2);
    let c = super::run_checked(&mesh);
    assert_eq!(super::counts(&c), [3, 2, 3, 3, 2]);
    let central = c
        .raw
        .arcs
        .iter()
        .filter(|a| a.singular && a.walls.len() == 3)
        .count();
    assert_eq!(
        central, 1,
        "one singular arc with three walls around the centre"
    );
}

#[test]
fn five_wedges() {
    // Any first merge leaves a 180° block and three 90° ones; exactly one
    // more merge is possible, whichever it is.
    let mesh = mesh(&generate::wedges(5, 1), 3);
    let c = super::run_checked(&mesh);
    assert_eq!(super::counts(&c), [5, 3, 5, 5, 3]);
    let b = &c.raw.blocks[0];
    assert_eq!(b.dims, [3, 3, 3].map(Rational::from_int));
}

#[test]
fn l_shape() {
    // A concave edge sends two walls across; either one can go.
    let mesh = mesh(&generate::l_shape(), 2);
    let c = super::run_checked(&mesh);
    assert_eq!(super::counts(&c), [3, 2, 3, 3, 2]);
}

#[test]
fn staircase_has_a_t_junction() {
    // Two concave edges; their fronts cross at the same distance and one
    // stops at the other: a T-arc, and one block fewer than the base complex.
    let mesh = mesh(&generate::staircase(), 2);
    let c = super::run_checked(&mesh);
    let [bc, _, raw, plus, mc] = super::counts(&c);
    assert_eq!([bc, raw, plus, mc], [6, 5, 5, 3]);
    assert_eq!(
        c.bc().unwrap().t_arc_count(),
        0,
        "the base complex is conforming"
    );
    assert!(c.raw.t_arc_count() >= 1);
}

#[test]
fn torus_is_cut_once() {
    for twist in 0..4 {
        let mesh = mesh(&generate::torus(8, twist), 2);
        let c = super::run_checked(&mesh);
        assert_eq!(super::counts(&c), [1; 5], "twist {twist}");
        assert_eq!(c.raw.torus_splits, 1);
        assert_eq!(c.raw.self_adjacent_block_count(), 1);
        let dims = &c.raw.blocks[0].dims;
        let mut sorted: Vec<i64> = dims.iter().map(|d| d.to_i64().unwrap()).collect();
        sorted.sort();
        assert_eq!(
            sorted,
            vec![2, 2, 16],
            "twist {twist}: the ring cut open is 2 × 2 × 16"
        );
    }
}

#[test]
fn demo_model_reduces() {
    let mesh = mesh(&generate::bracket(), 2);
    let c = super::run_checked(&mesh);
    let [bc, bcr, raw, plus, mc] = super::counts(&c);
    assert!(
        mc < plus && plus <= raw && raw < bc && bcr < bc,
        "{:?}",
        super::counts(&c)
    );
}

#[test]
fn split_self_adjacent_halves_the_cut_torus() {
    let mesh = generate::torus(8, 1).hex_mesh(2).unwrap();
    let c = crate::pipeline::run(
        &mesh,
        &crate::pipeline::Options {
            base_complex: true,
            split_self_adjacent: true,
            ..crate::pipeline::Options::default()
        },
    )
    .unwrap();
    c.check_invariants("torus, split", true);
    // Two cuts make two blocks; merging them again would make one block
    // meet itself, so every complex keeps both.
    assert_eq!(super::counts(&c), [2; 5]);
    assert_eq!(c.raw.torus_splits, 2);
    for x in [
        &c.raw,
        &c.mc_plus,
        &c.mc,
        c.bc().unwrap(),
        c.bc_reduced().unwrap(),
    ] {
        assert_eq!(x.self_adjacent_block_count(), 0);
    }
}

//! Generated models whose complexes are derived by hand.

use brushfire::generate::{self, Layout};
use brushfire::hex;
use brushfire::pipeline::{Complexes, Options};
use brushfire::reduce::{removable_walls, ReductionRule};

fn run(layout: &Layout, n: u32) -> Complexes {
    let mesh = layout.hex_mesh(n).expect("generated meshes are valid");
    let out = hex::run(&mesh, &Options { base_complex: true, ..Options::default() }).expect("pipeline");
    assert!(removable_walls(&out.mc, ReductionRule::Full).is_empty(), "MC is irreducible");
    assert!(removable_walls(&out.mc_plus, ReductionRule::KeepSingularWalls).is_empty(), "MC+ is irreducible");
    assert!(removable_walls(out.bc_reduced.as_ref().unwrap(), ReductionRule::Full).is_empty());
    out
}

fn counts(c: &Complexes) -> [usize; 5] {
    [
        c.bc.as_ref().unwrap().blocks.len(),
        c.bc_reduced.as_ref().unwrap().blocks.len(),
        c.raw.blocks.len(),
        c.mc_plus.blocks.len(),
        c.mc.blocks.len(),
    ]
}

#[test]
fn cube_is_one_block() {
    for n in [1, 3] {
        let c = run(&generate::cube(), n);
        assert_eq!(counts(&c), [1; 5]);
        assert_eq!(c.mc.walls.len(), 6);
        assert_eq!(c.mc.arcs.len(), 12);
        assert_eq!(c.mc.nodes.len(), 8);
        assert_eq!(c.mc.blocks[0].dims, [n as i64; 3].map(brushfire::exact::Rational::from_int));
    }
}

#[test]
fn three_wedges() {
    let c = run(&generate::wedges(3, 2), 2);
    assert_eq!(counts(&c), [3, 2, 3, 3, 2]);
}

#[test]
fn five_wedges() {
    let c = run(&generate::wedges(5, 1), 3);
    assert_eq!(counts(&c), [5, 3, 5, 5, 3]);
}

#[test]
fn l_shape() {
    let c = run(&generate::l_shape(), 2);
    assert_eq!(counts(&c), [3, 2, 3, 3, 2]);
}

#[test]
fn staircase_has_a_t_junction() {
    let c = run(&generate::staircase(), 2);
    let [bc, _, raw, plus, mc] = counts(&c);
    assert_eq!([bc, raw, plus, mc], [6, 5, 5, 3]);
    assert!(c.raw.t_arc_count() >= 1);
}

#[test]
fn torus_is_cut_once() {
    for twist in 0..4 {
        let c = run(&generate::torus(8, twist), 2);
        assert_eq!(counts(&c), [1; 5], "twist {twist}");
        assert_eq!(c.raw.torus_splits, 1);
        assert_eq!(c.raw.self_adjacent_block_count(), 1);
    }
}

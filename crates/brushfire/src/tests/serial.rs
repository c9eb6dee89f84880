//! Sparse serial construction (`Options::serial`) on both kinds of input:
//! hand-derived counts of the sources traced and skipped at valence-3,
//! valence-5 and concave boundary singular edges, every sector at a
//! singular edge at most 180°, every complex validated, and the counts kept
//! under renumbering.

use crate::generate::{self, Layout};
use crate::stats::SerialSources;
use crate::{run, Options};
use crate::{Complexes, Input, ReadOptions};

use super::renumber::{renumber_hexes, renumber_param};

fn serial() -> Options {
    Options {
        serial: true,
        ..Options::default()
    }
}

/// The serial run of `input`: the invariants and the validator on every
/// complex, and every sector at a singular arc of the raw complex at most
/// 180°. Returns the raw, MC⁺ and MC block counts and the source counts.
fn checked(input: &Input) -> ([usize; 3], SerialSources) {
    let c: Complexes = run(input, &serial()).unwrap_or_else(|e| panic!("{e}"));
    c.check_invariants(false).unwrap();
    for m in [c.raw(), c.mc_plus(), c.mc()] {
        assert!(crate::validate(&m).is_valid(), "{:?} invalid", m.which());
    }
    let raw = c.raw().complex();
    for arc in raw.arcs.iter().filter(|a| a.singular) {
        assert!(
            arc.sectors.iter().all(|s| s.quarter_turns <= 2),
            "{}: a sector over 180°: {:?}",
            input.name(),
            arc.sectors
        );
    }
    let s = c.statistics();
    let blocks = [s.blocks.raw, s.blocks.mc_plus, s.blocks.mc];
    (blocks, s.serial.clone())
}

fn hexes(layout: &Layout, n: u32) -> ([usize; 3], SerialSources) {
    checked(&layout.input(n).unwrap())
}

fn tets(layout: &Layout, n: u32) -> ([usize; 3], SerialSources) {
    let p = layout.parametrization(n).unwrap();
    checked(&Input::from_parametrization(p, &ReadOptions::default()).unwrap())
}

/// Sources, traced, skipped, already burnt.
fn sources(s: &SerialSources) -> [usize; 4] {
    [s.sources, s.traced, s.skipped, s.already_burnt].map(|x| x.expect("a serial run counts"))
}

#[test]
fn valence_three_keeps_two_walls() {
    // Around the edge: f0 traced (both neighbours unburnt), f1 traced (f0
    // and f_{1+2} = f0 burnt, f2 not), f2 skipped between two burnt ones:
    // sectors of 90° and 180°, two blocks. The fires run along the whole
    // axis (n edges), so at the other n − 1 edges two sources are burnt
    // already and the third is skipped.
    let (blocks, count) = tets(&generate::wedges(3, 1), 2);
    assert_eq!(blocks[0], 2);
    assert_eq!(sources(&count), [6, 2, 2, 2]);
    let (blocks, count) = hexes(&generate::wedges(3, 1), 2);
    assert_eq!(blocks[0], 2);
    assert_eq!(sources(&count), [6, 2, 2, 2]);
}

#[test]
fn valence_five_keeps_three_walls() {
    // f0 traced; f1 skipped (f0 burnt, f3 not); f2 traced; f3 traced (f2
    // and f_{3+2} = f0 burnt, f4 not); f4 skipped: sectors of 180°, 90°,
    // 180°, three blocks; at the second edge three burnt, two skipped.
    let (blocks, count) = tets(&generate::wedges(5, 1), 2);
    assert_eq!(blocks[0], 3);
    assert_eq!(sources(&count), [10, 3, 4, 3]);
    let (blocks, count) = hexes(&generate::wedges(5, 1), 2);
    assert_eq!(blocks[0], 3);
    assert_eq!(sources(&count), [10, 3, 4, 3]);
}

#[test]
fn concave_boundary_edge_traces_one_wall() {
    // Around the 270° edge: boundary, f0, f1, boundary. f0 is needed (the
    // boundary before it and two steps after it is burnt, f1 not); f1 is
    // then between two burnt ones. One wall, two blocks; at the second
    // edge f0 is burnt and f1 skipped.
    let (blocks, count) = tets(&generate::l_shape(), 2);
    assert_eq!(blocks[0], 2);
    assert_eq!(sources(&count), [4, 1, 2, 1]);
    let (blocks, count) = hexes(&generate::l_shape(), 2);
    assert_eq!(blocks[0], 2);
    assert_eq!(sources(&count), [4, 1, 2, 1]);
    // Two concave edges whose fronts cross, and a bracket with many.
    for layout in [generate::staircase(), generate::bracket()] {
        let (blocks, count) = tets(&layout, 1);
        let [all, traced, skipped, burnt] = sources(&count);
        assert!(blocks[0] >= 1 && skipped > 0 && traced > 0, "{count:?}");
        assert_eq!(all, traced + skipped + burnt);
    }
}

#[test]
fn the_simultaneous_fire_counts_no_sources() {
    let input = generate::l_shape().input(1).unwrap();
    let c = run(&input, &Options::default()).unwrap();
    assert_eq!(c.statistics().serial, SerialSources::default());
}

/// Block and source counts of a serial run do not move when the input is
/// renumbered (the order of the sources follows positions).
#[test]
fn serial_counts_survive_renumbering() {
    for layout in [
        generate::bracket(),
        generate::staircase(),
        generate::wedges(5, 2),
    ] {
        let p = layout.parametrization(1).unwrap();
        let read = |p| Input::from_parametrization(p, &ReadOptions::default()).unwrap();
        let first = checked(&read(p.clone()));
        for seed in 1..=3 {
            let other = checked(&read(renumber_param(&p, seed)));
            assert_eq!(first, other, "{} (tets), renumbering {seed}", layout.name);
        }
        let raw = layout.refine(2);
        let first = checked(&Input::from_hexes(raw.positions.clone(), raw.hexes.clone()).unwrap());
        for seed in 1..=3 {
            let (positions, hexes) = renumber_hexes(&raw, seed);
            let other = checked(&Input::from_hexes(positions, hexes).unwrap());
            assert_eq!(first, other, "{}, renumbering {seed}", layout.name);
        }
    }
}

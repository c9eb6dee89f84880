//! The structure of the synthetic models, derived by hand, and the round
//! trip through JSON into the validator.

use super::{load, Face, Structure};
use crate::api::run::{run, Complexes};
use crate::generate;
use crate::pipeline::Options;
use crate::{validate, Input};

fn complexes(input: &Input, split_self_adjacent: bool) -> Complexes {
    let options = Options {
        base_complex: true,
        split_self_adjacent,
        ..Options::default()
    };
    run(input, &options).unwrap()
}

/// Write every complex, read it back, validate it, and check that the
/// loaded complex implies the same file.
fn round_trip(input: &Input, c: &Complexes) {
    for mc in c.iter() {
        let s = mc.structure().unwrap();
        let json = s.to_json();
        assert_eq!(json, mc.structure().unwrap().to_json(), "deterministic");
        let loaded = load(input, "c.json".as_ref(), &json).unwrap();
        let got = loaded[0].get();
        let report = validate(&got);
        assert!(
            report.is_valid(),
            "{} {}: {report}",
            input.name(),
            mc.which().name()
        );
        let file = &super::parse("c.json".as_ref(), &json).unwrap()[0];
        assert_eq!(file, &s, "read back as written");
        loaded[0].check_derived(file, "c.json".as_ref()).unwrap();
        assert_eq!(got.complex().block_count(), mc.complex().block_count());
    }
}

#[test]
fn synthetic_models_round_trip() {
    for (layout, n) in [
        (generate::staircase(), 2),
        (generate::wedges(5, 1), 1),
        (generate::torus(8, 1), 1),
        (generate::bracket(), 1),
    ] {
        let input = layout.input(n).unwrap();
        round_trip(&input, &complexes(&input, false));
        let p = layout.parametrization(n).unwrap();
        let input = Input::from_parametrization(p, &Default::default()).unwrap();
        round_trip(&input, &complexes(&input, false));
    }
}

#[test]
fn refined_parametrizations_round_trip() {
    // Tets split by the fire: the reader remakes the refinement.
    let input = generate::tetrahedralize(&generate::staircase().input(1).unwrap()).unwrap();
    let input = Input::from_parametrization(input, &Default::default()).unwrap();
    let c = complexes(&input, false);
    round_trip(&input, &c);
}

#[test]
fn staircase_has_one_t_arc_in_its_raw_complex() {
    // Two concave edges whose fronts cross: one front stops at the other's
    // wall, and the arc where it stops lies inside a face of the block
    // beyond (two quarter turns there): a T-arc. The base complex has none.
    let input = generate::staircase().input(2).unwrap();
    let c = complexes(&input, false);
    let raw = c.raw().structure().unwrap();
    let t: Vec<_> = raw.arcs.iter().filter(|a| a.t_arc).collect();
    assert_eq!(
        t.len(),
        1,
        "{:?}",
        t.iter().map(|a| a.id).collect::<Vec<_>>()
    );
    let arc = t[0];
    assert!(arc.sectors.iter().any(|s| s.quarter_turns == 2));
    // Around a T-arc three walls meet: 1 + 1 + 2 quarter turns inside, or
    // on the boundary one flat sector and one edge.
    let turns: u32 = arc.sectors.iter().map(|s| s.quarter_turns).sum();
    assert_eq!(turns, if arc.boundary { 3 } else { 4 });
    let bc = c.bc().unwrap().structure().unwrap();
    assert!(bc.arcs.iter().all(|a| !a.t_arc));
}

#[test]
fn wedge_arc_has_valence_five_and_five_walls_in_order() {
    // Five wedges around a vertical edge, one layer: the raw complex is the
    // five wedges, and the singular arc has the five walls between them,
    // consecutive walls bounding a common block.
    let input = generate::wedges(5, 1).input(1).unwrap();
    let c = complexes(&input, false);
    let raw = c.raw().structure().unwrap();
    let inner: Vec<_> = raw
        .arcs
        .iter()
        .filter(|a| a.singular && !a.boundary)
        .collect();
    assert_eq!(inner.len(), 1);
    let arc = inner[0];
    assert_eq!(arc.valence, 5);
    assert_eq!(arc.walls.len(), 5);
    assert!(arc.sectors.iter().all(|s| s.quarter_turns == 1));
    assert_eq!(arc.length.to_string(), "1");
    // Cyclic order: sector i lies between walls i and i + 1, so both walls
    // bound its block.
    for (i, s) in arc.sectors.iter().enumerate() {
        for w in [arc.walls[i], arc.walls[(i + 1) % 5]] {
            let wall = &raw.walls[w.index()];
            assert!(
                wall.sides.iter().any(|side| side.block == s.block),
                "sector {i}"
            );
        }
    }
    let blocks: std::collections::BTreeSet<_> = arc.sectors.iter().map(|s| s.block).collect();
    assert_eq!(blocks.len(), 5);
    // Its ends are nodes on the top and bottom boundary.
    for n in arc.nodes {
        let z = raw.nodes[n.index()].position[2];
        assert!(z == 0.0 || z == 1.0);
    }
    assert_ne!(arc.nodes[0], arc.nodes[1]);
}

#[test]
fn torus_cut_flags() {
    // The ring cut open is one block meeting itself across the cut wall:
    // self-adjacent, torus-cut, 2 × 2 × 16, its own neighbour.
    let input = generate::torus(8, 1).input(2).unwrap();
    let c = complexes(&input, false);
    let raw = c.raw().structure().unwrap();
    assert_eq!(raw.torus_splits, 1);
    assert_eq!(raw.blocks.len(), 1);
    let b = &raw.blocks[0];
    assert!(b.self_adjacent && b.torus_cut);
    let mut dims = b.dims_f64;
    dims.sort_by(f64::total_cmp);
    assert_eq!(dims, [2.0, 2.0, 16.0]);
    let cut: Vec<_> = raw.walls.iter().filter(|w| w.torus_cut).collect();
    assert_eq!(cut.len(), 1);
    assert!(!cut[0].boundary && cut[0].sides.iter().all(|s| s.block == b.id));
    assert_eq!(b.neighbours.len(), 2, "the cut wall, seen from both faces");
    assert!(b
        .neighbours
        .iter()
        .all(|n| n.block == b.id && n.wall == cut[0].id));
    assert_eq!(b.neighbours[0].face, b.neighbours[1].block_face);
    // Split once more: two blocks, neither self-adjacent, both cut.
    let c = complexes(&input, true);
    let raw = c.raw().structure().unwrap();
    assert_eq!(raw.blocks.len(), 2);
    assert!(raw.blocks.iter().all(|b| b.torus_cut && !b.self_adjacent));
    // A model without a torus has no cut flags.
    let input = generate::staircase().input(1).unwrap();
    let s = complexes(&input, false).mc().structure().unwrap();
    assert!(s.blocks.iter().all(|b| !b.torus_cut) && s.walls.iter().all(|w| !w.torus_cut));
}

#[test]
fn blocks_name_their_corners_and_faces() {
    let input = generate::bracket().input(1).unwrap();
    let c = complexes(&input, false);
    let s = c.mc().structure().unwrap();
    for b in &s.blocks {
        for (k, f) in b.faces.iter().enumerate() {
            assert_eq!(f.face, Face::ALL[k]);
            assert!(!f.walls.is_empty());
        }
        let mut corners = b.corners.to_vec();
        corners.sort();
        corners.dedup();
        assert_eq!(corners.len(), 8, "block {}", b.id);
    }
}

/// A loaded copy of the staircase's MC with `edit` applied to its JSON.
fn edited(edit: impl Fn(&mut Structure)) -> crate::Result<crate::validate::Validation> {
    let input = generate::staircase().input(2).unwrap();
    let c = complexes(&input, false);
    let mut s = c.mc().structure().unwrap();
    edit(&mut s);
    let loaded = load(&input, "c.json".as_ref(), &s.to_json())?;
    Ok(validate(&loaded[0].get()))
}

#[test]
fn broken_files_are_refused_or_invalid() {
    // A block's dims changed: the validator finds cells outside its box.
    let r = edited(|s| s.blocks[0].dims[0] = &s.blocks[0].dims[0] + &crate::Rational::ONE).unwrap();
    assert!(!r.is_valid());
    // A cell moved to another block.
    let r = edited(|s| {
        let c = s.blocks[0].cells.pop().unwrap();
        s.blocks[1].cells.push(c);
    });
    assert!(r.map_or(true, |r| !r.is_valid()));
    // A wall's facet dropped: the facet is no wall, charts disagree there.
    let r = edited(|s| {
        let w = s.walls.iter().position(|w| !w.boundary).unwrap();
        s.walls[w].facets.pop();
    });
    assert!(r.map_or(true, |r| !r.is_valid()));
    // Typed errors naming the element.
    let e = edited(|s| {
        let c = s.blocks[0].cells[0];
        s.blocks[2].cells.push(c);
    })
    .unwrap_err();
    assert!(e.to_string().contains("block 2"), "{e}");
    let e = edited(|s| s.arcs[1].walls.push(crate::ids::WallId::new(999))).unwrap_err();
    assert!(
        e.to_string().contains("arc 1") && e.to_string().contains("999"),
        "{e}"
    );
    let e = edited(|s| s.schema_version = 2).unwrap_err();
    assert!(e.to_string().contains("schema_version"), "{e}");
    let e = edited(|s| s.input.sha256 = "0".repeat(64)).unwrap_err();
    assert!(e.to_string().contains("another input"), "{e}");
}

#[test]
fn malformed_json_gets_a_line() {
    let input = generate::staircase().input(1).unwrap();
    let e = load(
        &input,
        "c.json".as_ref(),
        "{\n\"schema_version\": 1,\n oops",
    )
    .unwrap_err();
    assert!(e.to_string().contains("c.json: line 3"), "{e}");
    let e = load(&input, "c.json".as_ref(), "{\"schema_version\": 1}").unwrap_err();
    assert!(e.to_string().contains("complex"), "{e}");
    let e = load(&input, "c.json".as_ref(), "[1e999999999]").unwrap_err();
    let _ = e;
}

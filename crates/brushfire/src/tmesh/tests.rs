//! The T-mesh on the design notes' worked example (§2.4) and small models.

use crate::generate::{self, Layout};
use crate::{run, Complexes, Conformity, Options, TMeshComplex, TMeshOptions};

/// The worked example at twice its size, one voxel thick: the L-shape
/// `[0,12]×[0,6] ∪ [0,6]×[6,12]` with the notch `[10,12]×[0,1]` removed.
/// Its two concave edges are at (6,6) and (10,1).
fn notched_l() -> Layout {
    let mut cells = Vec::new();
    for x in 0..12 {
        for y in 0..12 {
            let lower = y < 6 && !(x >= 10 && y < 1);
            let upper = y >= 6 && x < 6;
            if lower || upper {
                cells.push([x, y, 0]);
            }
        }
    }
    generate::polycube("notched-l", &cells)
}

fn complexes(layout: &Layout) -> Complexes {
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    let c = run(&layout.input(1).unwrap(), &options).unwrap();
    c.check_invariants(false).unwrap();
    c
}

fn added(c: &Complexes, complex: TMeshComplex, conformity: Conformity, layers: u32) -> usize {
    let options = TMeshOptions {
        layers,
        complex,
        conformity: Some(conformity),
        ..TMeshOptions::default()
    };
    let t = c.t_mesh(&options).unwrap();
    t.check().unwrap();
    t.statistics().added
}

#[test]
fn worked_example_counts() {
    let c = complexes(&notched_l());
    assert_eq!(c.mc_plus().complex().block_count(), 5);
    assert_eq!(c.bc().unwrap().complex().block_count(), 6);
    let (mc, bc) = (TMeshComplex::McPlus, TMeshComplex::Bc);
    let (nc, cf) = (Conformity::NonConforming, Conformity::Conforming);
    assert_eq!(added(&c, mc, nc, 1), 15);
    assert_eq!(added(&c, bc, cf, 1), 18);
    assert_eq!(added(&c, mc, nc, 2), 40);
    assert_eq!(added(&c, bc, cf, 2), 48);
}

/// The worked example's T-mesh as JSON, `.vtu` and a picture.
#[test]
fn worked_example_outputs() {
    let c = complexes(&notched_l());
    let t = c.t_mesh(&TMeshOptions::default()).unwrap();
    let json = crate::tmesh::json(&t);
    assert_eq!(json["cells"].as_array().unwrap().len(), 45);
    let vtu = crate::tmesh::vtu(&t);
    assert_eq!(vtu.lines().filter(|l| *l == "12").count(), 45);
    let g = c.t_mesh_geometry(&t).unwrap();
    assert_eq!(g.block_count(), 5);
    let image = crate::render::render(&g, &crate::render::Style::default());
    assert!(!image.to_png().is_empty());
}

/// A T-mesh over `max_cells` is a limit error naming the input, not a bug;
/// the early stops (ring fix-up, conforming sheets) are limits too.
#[test]
fn too_many_cells_is_a_limit_error() {
    let c = complexes(&notched_l());
    let at = |complex, max_cells| {
        c.t_mesh(&TMeshOptions {
            complex,
            max_cells,
            ..TMeshOptions::default()
        })
    };
    // The MC⁺'s 5 blocks and 40 added cells at L = 2.
    assert!(at(TMeshComplex::McPlus, 45).is_ok());
    match at(TMeshComplex::McPlus, 44) {
        Err(crate::Error::TMeshLimit {
            path,
            cells,
            max_cells,
        }) => {
            assert_eq!((cells, max_cells), (45, 44));
            assert!(!path.as_os_str().is_empty());
        }
        other => panic!("{:?}", other.map(|t| t.statistics().added)),
    }
    for max_cells in [1, 5, 20] {
        let e = at(TMeshComplex::Bc, max_cells).map(|t| t.statistics().added);
        assert!(matches!(e, Err(crate::Error::TMeshLimit { .. })), "{e:?}");
    }
}

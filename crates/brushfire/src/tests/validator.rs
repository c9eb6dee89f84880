//! The validator notices broken complexes: each test breaks one thing in a
//! valid complex and expects a violation that names it.

use crate::complex::Complex;
use crate::exact::Rational;
use crate::generate;
use crate::hex::HexMesh;
use crate::ids::{BlockId, VertexId};
use crate::pipeline::Options;
use crate::validate::{validate, validate_singular_on_edges, Violation};

fn staircase() -> (HexMesh, Complex) {
    let mesh = generate::staircase().hex_mesh(2).unwrap();
    let mc = crate::pipeline::run(&mesh, &Options::default()).unwrap().mc;
    assert!(validate(&mesh, &mc).is_valid());
    (mesh, mc)
}

fn violations(mesh: &HexMesh, c: &Complex) -> Vec<Violation> {
    let r = validate(mesh, c);
    assert!(!r.is_valid(), "the validator missed a broken complex");
    r.violations().to_vec()
}

#[test]
fn notices_a_cell_in_the_wrong_block() {
    let (mesh, mut c) = staircase();
    c.cell_block[0] = BlockId(c.cell_block[0].0 ^ 1);
    let v = violations(&mesh, &c);
    assert!(
        v.iter().any(|x| matches!(
            x,
            Violation::CellCount { .. } | Violation::BlocksMeetWithoutWall { .. }
        )),
        "{v:?}"
    );
}

#[test]
fn notices_wrong_block_dimensions() {
    let (mesh, mut c) = staircase();
    c.blocks[0].dims[0] = &c.blocks[0].dims[0] + &Rational::ONE;
    let v = violations(&mesh, &c);
    assert!(
        v.iter()
            .any(|x| matches!(x, Violation::VolumeMismatch { .. })),
        "{v:?}"
    );
    assert!(
        v.iter()
            .any(|x| matches!(x, Violation::WallFacetOffFace { block, .. } if block.0 == 0)),
        "{v:?}"
    );
}

#[test]
fn notices_a_chart_that_does_not_fit() {
    let (mesh, mut c) = staircase();
    let charts = c.cell_chart.exact_mut();
    charts[3].shift[1] = &charts[3].shift[1] + &Rational::new(1, 2).unwrap();
    let v = violations(&mesh, &c);
    assert!(
        v.iter().any(|x| matches!(
            x,
            Violation::ChartMismatch { .. } | Violation::CornerOutsideBlock { .. }
        )),
        "{v:?}"
    );
}

#[test]
fn notices_an_edge_missing_from_its_arc() {
    let (mesh, mut c) = staircase();
    let e = c.arcs[0].edges[0];
    c.edge_arc.set(e.index(), None);
    let v = violations(&mesh, &c);
    assert!(
        v.iter().any(|x| matches!(
            x,
            Violation::EdgeMapping { edge, .. } | Violation::ArcMembership { edge, .. } if *edge == e
        )),
        "{v:?}"
    );
}

#[test]
fn notices_a_wall_missing_from_a_block_face() {
    let (mesh, mut c) = staircase();
    let face = c.blocks[1]
        .faces
        .iter_mut()
        .find(|f| !f.is_empty())
        .unwrap();
    face.pop();
    let v = violations(&mesh, &c);
    assert!(
        v.iter()
            .any(|x| matches!(x, Violation::WallSideListed { times: 0, .. })),
        "{v:?}"
    );
}

#[test]
fn notices_a_misplaced_node() {
    let (mesh, mut c) = staircase();
    let n = &mut c.nodes[0];
    c.vertex_node.set(n.vertex.index(), None);
    n.vertex = VertexId(n.vertex.0 + 1);
    let v = violations(&mesh, &c);
    assert!(
        v.iter().any(|x| matches!(
            x,
            Violation::NodeMapping { .. }
                | Violation::MissingNode { .. }
                | Violation::CornerNotNode { .. }
                | Violation::ArcEnd { .. }
        )),
        "{v:?}"
    );
}

#[test]
fn notices_a_wall_facet_dropped() {
    let (mesh, mut c) = staircase();
    let w = c.walls.iter().position(|w| !w.is_boundary()).unwrap();
    let f = c.walls[w].facets.pop().unwrap();
    c.facet_wall.set(f.index(), None);
    let v = violations(&mesh, &c);
    assert!(
        v.iter()
            .any(|x| matches!(x, Violation::BlocksMeetWithoutWall { facet, .. } if *facet == f)),
        "{v:?}"
    );
}

#[test]
fn notices_a_singular_arc_inside_a_block_face() {
    // Wedges of valence 3 around a singular edge: the MC merges two of the
    // three blocks, so the singular arc lies inside a face of the merged one.
    let mesh = generate::wedges(3, 1).hex_mesh(2).unwrap();
    let run = crate::pipeline::run(&mesh, &Options::default()).unwrap();
    assert_eq!((run.mc_plus.blocks.len(), run.mc.blocks.len()), (3, 2));
    assert!(validate_singular_on_edges(&mesh, &run.raw).is_valid());
    assert!(validate_singular_on_edges(&mesh, &run.mc_plus).is_valid());
    // The MC is a valid complex, but not one whose singularities lie on
    // block edges.
    assert!(validate(&mesh, &run.mc).is_valid());
    let r = validate_singular_on_edges(&mesh, &run.mc);
    let v = r.violations();
    assert!(
        v.iter().any(|x| matches!(
            x,
            Violation::SingularArcOffBlockEdge {
                quarter_turns: 2,
                ..
            }
        )),
        "{v:?}"
    );
}

#[test]
fn notices_a_singular_node_inside_a_block_face() {
    // The MC of the bracket has nodes inside block faces (T-junctions).
    // With no node marked singular, no node is reported; a node marked
    // singular must be reported when it lies inside a face, and no other.
    let mesh = generate::bracket().hex_mesh(2).unwrap();
    let mut mc = crate::pipeline::run(&mesh, &Options::default()).unwrap().mc;
    mc.nodes.iter_mut().for_each(|n| n.singular = false);
    let nodes_reported = |c: &Complex| -> Vec<(usize, usize)> {
        let r = validate_singular_on_edges(&mesh, c);
        assert!(r.count() < 20, "{r}");
        r.violations()
            .iter()
            .filter_map(|x| match x {
                Violation::SingularNodeOffBlockEdge { node, bounds, .. } => {
                    Some((node.index(), *bounds))
                }
                _ => None,
            })
            .collect()
    };
    assert!(nodes_reported(&mc).is_empty());
    let mut reported = 0;
    for n in 0..mc.nodes.len() {
        let mut c = mc.clone();
        c.nodes[n].singular = true;
        for (node, bounds) in nodes_reported(&c) {
            assert_eq!(node, n);
            assert!(bounds < 2);
            reported += 1;
        }
    }
    assert!(
        reported > 0,
        "no node of the bracket's MC lies inside a face"
    );
}

/// Each arc is checked against its own walls, whatever arc was checked
/// before it (the scratch lists are reused), and the report names the arcs
/// in order.
#[test]
fn notices_arcs_with_each_others_walls() {
    let (mesh, mut c) = staircase();
    let sorted = |w: &[crate::ids::WallId]| {
        let mut w = w.to_vec();
        w.sort_unstable();
        w
    };
    let last = c.arcs.len() - 1;
    let other = (1..=last)
        .rev()
        .find(|&b| sorted(&c.arcs[b].walls) != sorted(&c.arcs[0].walls))
        .expect("arcs between different walls");
    let walls = std::mem::take(&mut c.arcs[0].walls);
    c.arcs[0].walls = std::mem::replace(&mut c.arcs[other].walls, walls);
    let changed: Vec<usize> = violations(&mesh, &c)
        .iter()
        .filter_map(|x| match x {
            Violation::ArcChanges { arc, .. } => Some(arc.index()),
            _ => None,
        })
        .collect();
    assert_eq!(changed, [0, other]);
}

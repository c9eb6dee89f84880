//! Parametrized tet meshes built in code: the tet fire (paper Alg. 2) against
//! the hex fire on the same models, fires that must split tets, and inputs
//! that must be refused.

use std::path::PathBuf;

use crate::error::InputErrorKind;
use crate::exact::Rational;
use crate::generate::{self, tetrahedralize_mesh as tetrahedralize, Layout};
use crate::io::hexex::RawParamMesh;
use crate::param::arena::{edge, face, Arena, Level};
use crate::param::input::ParamInput;
use crate::param::mesh::TetMesh;
use crate::pipeline::{run, Options, Run};

/// A parametrization's run: its complexes on the refined meshes.
type ParamRun = Run<Box<TetMesh>>;

use super::all_five;

fn param_of(layout: &Layout, n: u32) -> RawParamMesh {
    let mesh = layout.hex_mesh(n).expect("generated meshes are valid");
    tetrahedralize(&mesh, PathBuf::from(format!("{}.hexex", layout.name)))
}

fn run_param(raw: RawParamMesh) -> (ParamInput, ParamRun) {
    let input = ParamInput::build(raw).expect("seamless by construction");
    let out = run(&input, &all_five()).unwrap_or_else(|e| panic!("{e}"));
    out.check_invariants(&input.path().display().to_string(), false);
    // `out` borrows nothing from `input` (its meshes are refinements).
    (input, out)
}

#[test]
fn tet_fire_finds_what_the_hex_fire_finds() {
    let models = [
        (generate::cube(), 2),
        (generate::wedges(3, 2), 2),
        (generate::wedges(5, 1), 2),
        (generate::l_shape(), 2),
        (generate::staircase(), 2),
        (generate::bracket(), 1),
    ];
    for (layout, n) in models {
        let mesh = layout.hex_mesh(n).unwrap();
        let hex = super::run_checked(&mesh);
        let (input, tets) = run_param(param_of(&layout, n));
        let ([bc, bcr, raw, plus, mc], [hbc, hbcr, hraw, hplus, hmc]) =
            (super::counts(&tets), super::counts(&hex));
        eprintln!("{}: raw {raw} (hex fire {hraw})", layout.name);
        assert_eq!(bc, hbc, "{}: the base complex is unique", layout.name);
        // The raw complex depends on how ties are broken (the hex pipeline
        // also tries a second ignition order); the reductions agree here.
        assert_eq!([bcr, plus, mc], [hbcr, hplus, hmc], "{}", layout.name);
        assert_eq!(
            tets.mesh.tet_count(),
            input.mesh.tet_count(),
            "walls run along hex faces: no splits"
        );
    }
}

#[test]
fn solid_torus_is_cut_and_valid() {
    for twist in 0..4 {
        let (_, out) = run_param(param_of(&generate::torus(8, twist), 1));
        let c = &out;
        assert_eq!(super::counts(c), [1; 5], "twist {twist}");
        assert_eq!(
            c.raw.torus_splits, 1,
            "twist {twist}: one cut opens the ring"
        );
        assert_eq!(c.raw.self_adjacent_block_count(), 1);
    }
}

/// Exact parameters of the positions (the generated positions are
/// multiples of ½, and a polycube's positions are a seamless global chart).
fn global_chart(raw: &mut RawParamMesh, moved: &dyn Fn([f64; 3]) -> Option<[Rational; 3]>) {
    let exact = |x: f64| Rational::new((2.0 * x) as i64, 2).expect("nonzero");
    for t in 0..raw.tets.len() {
        raw.params[t] = raw.tets[t].map(|v| {
            let p = raw.positions[v as usize];
            moved(p).unwrap_or_else(|| p.map(exact))
        });
    }
}

#[test]
fn an_iso_plane_through_tets_splits_them_exactly() {
    // The L-shape's concave edge (x = y = 1) sends the plane x = 1 through
    // the face between the first two voxels. Moving that face's centre to
    // x = 6/5 in the parametrization keeps it seamless (one global chart)
    // but puts the plane through the interior of eight tets.
    let mut plain = param_of(&generate::l_shape(), 1);
    global_chart(&mut plain, &|_| None);
    let mut bent = plain.clone();
    global_chart(&mut bent, &|p| {
        (p == [1.0, 0.5, 0.5]).then(|| {
            let half = Rational::new(1, 2).unwrap();
            [Rational::new(6, 5).unwrap(), half.clone(), half]
        })
    });
    let (_, flat) = run_param(plain);
    let (input, split) = run_param(bent);
    assert_eq!(flat.edge_splits, 0);
    assert!(split.edge_splits > 0, "the plane must split edges");
    assert!(split.mesh.tet_count() > input.mesh.tet_count());
    assert_eq!(
        split.mesh.refinement_mismatch(&input.mesh),
        None,
        "exact volume kept"
    );
    assert_eq!(super::counts(&split), super::counts(&flat));
    assert_eq!(super::counts(&flat), [3, 2, 3, 3, 2]);
    // The split points lie exactly on the plane: the block boxes are exact.
    let mut dims: Vec<Vec<Rational>> = split.raw.blocks.iter().map(|b| b.dims.to_vec()).collect();
    dims.sort();
    assert!(
        dims.iter().all(|d| d.iter().all(|x| x.is_integer())),
        "{dims:?}"
    );
}

#[test]
fn a_face_split_on_two_edges_resolves_to_its_live_pieces() {
    // Which triangulation a face ends up with depends on which of its edges
    // was split first; the pieces a stale name resolves to must be faces
    // that exist, whichever order the splits came in.
    let input = ParamInput::build(param_of(&generate::cube(), 1)).expect("seamless");
    let half = Rational::new(1, 2).expect("nonzero");
    for order in [[0, 1], [1, 0]] {
        let mut arena = Arena::new(&input).expect("an arena");
        let [a, b, c, _] = arena.tets[0];
        let named = face(a, b, c);
        let edges = [edge(a, b), edge(a, c)];
        for i in order {
            arena.split(edges[i], &half, 0, None).expect("a split");
        }
        let pieces = arena.pieces(named);
        assert_eq!(pieces.len(), 3, "{pieces:?}");
        for f in pieces {
            assert!(
                arena.tet_with(&f, 0).is_some(),
                "order {order:?}: {f:?} is no face"
            );
        }
        arena.check().expect("a consistent arena");
    }
}

#[test]
fn a_split_point_is_the_interpolated_one_in_every_chart() {
    // A split computes its point once per input tet's chart around the
    // edge, and takes a coordinate it is given (the crossing plane's) as
    // it is: the result must be the interpolation in every piece.
    let input = ParamInput::build(param_of(&generate::cube(), 1)).expect("seamless");
    let third = Rational::new(1, 3).expect("nonzero");
    // One split first, so that some fans hold several pieces of one input tet.
    let mut fresh = Arena::new(&input).expect("an arena");
    let [a, b, _, _] = fresh.tets[0];
    let half = Rational::new(1, 2).expect("nonzero");
    fresh.split(edge(a, b), &half, 0, None).expect("a split");
    let mut met = false;
    for t in 0..fresh.tet_count() as u32 {
        let corners = fresh.tets[t as usize];
        for (i, j) in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)] {
            let e = edge(corners[i], corners[j]);
            let (pa, pb) = (fresh.param(t, e[0]).unwrap(), fresh.param(t, e[1]).unwrap());
            let Some(k) = (0..3).find(|&k| pa[k] != pb[k]) else {
                continue;
            };
            let value = &pa[k] + &(&third * &(&pb[k] - &pa[k]));
            let level = Level {
                chart: fresh.original[t as usize],
                axis: k,
                value: &value,
            };
            let (mut given, mut plain) = (fresh.clone(), fresh.clone());
            given.split(e, &third, t, Some(level)).expect("a split");
            plain.split(e, &third, t, None).expect("a split");
            given.check().expect("a consistent arena");
            assert_eq!(given.tets, plain.tets);
            assert_eq!(given.params, plain.params, "tet {t}, edge {e:?}");
            let fan = fresh.fan(e, t).expect("a fan");
            let charts: std::collections::BTreeSet<u32> = fan
                .tets
                .iter()
                .map(|&u| fresh.original[u as usize])
                .collect();
            // Both kinds: pieces of one input tet sharing a point, and
            // several charts.
            met |= charts.len() > 1 && fan.tets.len() > charts.len();
        }
    }
    assert!(
        met,
        "no fan with several pieces of one chart and several charts"
    );
}

#[test]
fn a_face_that_is_not_seamless_is_named() {
    // Move the cube's centre in the chart of its first tet only: the faces
    // of that tet at the centre no longer fit their neighbours' charts.
    let mut raw = param_of(&generate::cube(), 1);
    ParamInput::build(raw.clone()).expect("the tetrahedralized cube is seamless");
    let half = Rational::new(1, 2).unwrap();
    assert_eq!(raw.params[0][3], [half.clone(), half.clone(), half.clone()]);
    raw.params[0][3] = [half.clone(), half, Rational::new(3, 5).unwrap()];
    let e = ParamInput::build(raw).expect_err("not seamless");
    assert!(
        matches!(
            e.kind,
            InputErrorKind::NotSeamless {
                tets: [0, _],
                off: None,
                ..
            }
        ),
        "{e}"
    );
    let msg = e.to_string();
    assert!(msg.contains("cube.hexex"), "{msg}");
    assert!(
        msg.contains("not exactly seamless") && msg.contains("face (v"),
        "{msg}"
    );
}

#[test]
fn the_same_input_gives_the_same_complexes() {
    let layout = generate::wedges(5, 1);
    let shape = |c: &ParamRun| {
        [&c.raw, &c.mc_plus, &c.mc]
            .map(|x| {
                let walls: Vec<_> = x
                    .walls
                    .iter()
                    .map(|w| (w.facets.clone(), w.distance.clone()))
                    .collect();
                let dims: Vec<_> = x.blocks.iter().map(|b| b.dims.clone()).collect();
                (walls, dims, x.cell_block.clone())
            })
            .to_vec()
    };
    let (_, first) = run_param(param_of(&layout, 2));
    let (_, second) = run_param(param_of(&layout, 2));
    assert_eq!(first.mesh.tet_count(), second.mesh.tet_count());
    assert!(shape(&first) == shape(&second), "two runs differ");
}

#[test]
fn split_self_adjacent_halves_the_cut_torus_of_tets() {
    let input = ParamInput::build(param_of(&generate::torus(8, 1), 1)).unwrap();
    let options = Options {
        split_self_adjacent: true,
        ..all_five()
    };
    let out = run(&input, &options).unwrap();
    out.check_invariants("tet torus, split", true);
    assert_eq!(super::counts(&out), [2; 5]);
    assert_eq!(out.raw.self_adjacent_block_count(), 0);
    assert_eq!(out.mc.self_adjacent_block_count(), 0);
}

/// The tetrahedralized cube as `.hexex` text, one line per element.
fn cube_text() -> Vec<String> {
    let text = param_of(&generate::cube(), 1).render(crate::io::hexex::Numbers::Exact);
    text.lines().map(String::from).collect()
}

fn refused(lines: &[String]) -> crate::error::InputError {
    let path = std::path::Path::new("broken.hexex");
    let text = lines.join("\n") + "\n";
    match crate::io::hexex::parse(&text, path) {
        Err(e) => e,
        Ok(raw) => ParamInput::build(raw).expect_err("the file must be refused"),
    }
}

#[test]
fn broken_hexex_files_name_the_line_and_the_fault() {
    use crate::error::Location;
    let good = cube_text();
    let first_tet = good
        .iter()
        .position(|l| l.split_whitespace().count() == 16)
        .unwrap();
    let line = first_tet + 1;
    let with = |f: &dyn Fn(&mut Vec<String>)| {
        let mut l = good.clone();
        f(&mut l);
        refused(&l)
    };
    let retoken = |l: &mut Vec<String>, k: usize, token: &str| {
        let mut t: Vec<String> = l[first_tet].split_whitespace().map(String::from).collect();
        t[k] = token.to_string();
        l[first_tet] = t.join(" ");
    };
    let e = with(&|l| retoken(l, 0, "9999"));
    assert!(
        matches!(e.kind, InputErrorKind::IndexOutOfRange { .. }),
        "{e}"
    );
    assert_eq!(e.location, Location::Line(line), "{e}");
    let e = with(&|l| {
        let v = l[first_tet].split_whitespace().next().unwrap().to_string();
        retoken(l, 1, &v)
    });
    assert!(matches!(e.kind, InputErrorKind::DegenerateCell(_)), "{e}");
    assert_eq!(e.location, Location::Line(line), "{e}");
    // The fourth corner's parameters made equal to the first's: volume zero.
    let e = with(&|l| {
        let t: Vec<String> = l[first_tet].split_whitespace().map(String::from).collect();
        for k in 0..3 {
            retoken(l, 13 + k, &t[4 + k]);
        }
    });
    assert!(
        matches!(e.kind, InputErrorKind::InvertedChart { .. }),
        "{e}"
    );
    assert_eq!(e.location, Location::Line(line), "{e}");
    let e = with(&|l| retoken(l, 5, "zero"));
    assert!(matches!(e.kind, InputErrorKind::Syntax { .. }), "{e}");
    assert_eq!(e.location, Location::Line(line), "{e}");
    let e = with(&|l| l.truncate(first_tet + 3));
    assert!(matches!(e.kind, InputErrorKind::Truncated { .. }), "{e}");
    assert!(e.to_string().contains("broken.hexex"), "{e}");
}

/// The connectivity is built beside the tets' check: a file with a
/// non-manifold facet (a tet listed twice) and an inverted tet after it is
/// still refused for the inverted tet, the earlier check, on one thread or
/// two; without the inverted tet, for the facet.
#[test]
fn an_inverted_tet_is_reported_before_the_connectivity_built_beside_it() {
    use crate::error::Location;
    let good = cube_text();
    let first_tet = good
        .iter()
        .position(|l| l.split_whitespace().count() == 16)
        .unwrap();
    let nt: usize = good[first_tet - 1].trim().parse().unwrap();
    let last = first_tet + nt - 1;
    let mut twice = good.clone();
    twice.insert(first_tet, good[first_tet].clone());
    twice[first_tet - 1] = (nt + 1).to_string();
    // The last tet's fourth corner given the first's parameters: volume zero.
    let mut both = twice.clone();
    let t: Vec<String> = both[last + 1]
        .split_whitespace()
        .map(String::from)
        .collect();
    let mut flat = t.clone();
    flat[13..16].clone_from_slice(&t[4..7]);
    both[last + 1] = flat.join(" ");
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let e = refused(&twice);
            assert!(
                matches!(e.kind, InputErrorKind::NonManifoldFacet { cells: 3, .. }),
                "{e}"
            );
            let e = refused(&both);
            assert!(
                matches!(e.kind, InputErrorKind::InvertedChart { tet, .. } if tet == nt),
                "{e}"
            );
            assert_eq!(e.location, Location::Line(last + 2), "{e}");
        });
    }
}

#[test]
fn a_feature_edge_in_a_flat_given_wall_is_an_arc_for_the_validator_too() {
    // The cube [0, 2]³ cut by the given wall u = 1, with the feature edges
    // u = 1, w = 1 across it: two flat walls meet at each feature edge.
    // Discovery makes them arcs (feature edges always are); the validator
    // must agree.
    let mut raw = param_of(&generate::cube(), 2);
    let one = Rational::from_int(1);
    let mut walls = Vec::new();
    let mut edges = Vec::new();
    for (t, p) in raw.tets.iter().zip(&raw.params) {
        for f in [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]] {
            if f.iter().all(|&i| p[i][0] == one) {
                let mut w = f.map(|i| t[i]);
                w.sort_unstable();
                walls.push((w, Rational::ZERO));
            }
        }
        for (i, j) in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)] {
            let on = |k: usize| p[k][0] == one && p[k][2] == one;
            if on(i) && on(j) {
                edges.push([t[i].min(t[j]), t[i].max(t[j])]);
            }
        }
    }
    walls.sort_by_key(|w| w.0);
    walls.dedup();
    edges.sort_unstable();
    edges.dedup();
    assert!(!walls.is_empty() && !edges.is_empty());
    raw.walls = Some(walls);
    raw.features = Some(crate::io::hexex::Features {
        edges,
        ..Default::default()
    });
    let input = ParamInput::build(raw).expect("aligned features, iso walls");
    let options = Options {
        input_walls: true,
        ..all_five()
    };
    let out = run(&input, &options).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(out.raw.blocks.len(), 2);
    out.check_invariants("cube with a given wall and features", false);
}

#[test]
fn walls_touching_a_bend_of_concave_edges_at_a_convex_one_go_in_the_mc_plus() {
    // A 2 × 2 × 1 tower on the corner of a 4 × 4 × 1 slab, in its global
    // chart, with the walls z = 1 under the tower and x = 2, y = 2 right
    // across the slab given: 5 blocks (the tower and four slab quarters).
    // The tower's two concave edges (x = 2 and y = 2 at height 1) meet at
    // (2, 2, 1), where the tower's convex vertical edge starts: a bend of
    // the concave chain, no singular node (a convex boundary edge does not
    // count). The far halves of x = 2 and y = 2 touch the concave edges
    // only there, so the MC⁺ removes one of them (then the other is part of
    // a face of two walls): 4 blocks. Counting the convex edge kept all 5.
    // Fully reduced: the slab in one block, the tower on it.
    let mut cells = Vec::new();
    for x in 0..4 {
        for y in 0..4 {
            cells.push([x, y, 0]);
            if x < 2 && y < 2 {
                cells.push([x, y, 1]);
            }
        }
    }
    let mut raw = param_of(&generate::polycube("tower", &cells), 1);
    global_chart(&mut raw, &|_| None);
    let (one, two) = (Rational::from_int(1), Rational::from_int(2));
    let mut walls = Vec::new();
    for (t, p) in raw.tets.iter().zip(&raw.params) {
        for f in [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]] {
            let all = |on: &dyn Fn(&[Rational; 3]) -> bool| f.iter().all(|&i| on(&p[i]));
            let under_tower = all(&|q| q[2] == one && q[0] <= two && q[1] <= two);
            let across = |a: usize| all(&|q| q[a] == two && q[2] <= one);
            if under_tower || across(0) || across(1) {
                let mut w = f.map(|i| t[i]);
                w.sort_unstable();
                walls.push((w, Rational::ZERO));
            }
        }
    }
    walls.sort_by_key(|w| w.0);
    walls.dedup();
    raw.walls = Some(walls);
    let input = ParamInput::build(raw).expect("a polycube's global chart, iso walls");
    let options = Options {
        input_walls: true,
        ..Options::default()
    };
    let out = run(&input, &options).unwrap_or_else(|e| panic!("{e}"));
    out.check_invariants("tower with given walls", false);
    let counts = [&out.raw, &out.mc_plus, &out.mc].map(|c| c.blocks.len());
    assert_eq!(counts, [5, 4, 2]);
    let at = |v: crate::ids::VertexId| out.mesh.positions[v.index()] == [2.0, 2.0, 1.0];
    let bend = out.raw.nodes.iter().find(|n| at(n.vertex));
    assert!(!bend.expect("a node at the bend").singular);
}

/// Every wall's area as the sum of its facets' areas, one by one.
fn facet_sum(mesh: &TetMesh, facets: &[crate::ids::FacetId]) -> Rational {
    use crate::cells::{CellMesh, FacetArea};
    let mut sum = Rational::ZERO;
    for &f in facets {
        let h = mesh.facet_half_facets(f)[0].expect("a facet has a first half");
        sum = &sum
            + &match mesh.facet_area(h) {
                FacetArea::Whole(n) => Rational::from_int(n),
                FacetArea::Fraction(x) => x.to_rational(),
            };
    }
    sum
}

/// The walls' areas of all five complexes against [`facet_sum`]: the
/// boundary sum (`TetMesh::wall_area`) must give the same exact value.
fn assert_wall_areas(out: &ParamRun, what: &str) {
    use crate::cells::CellMesh;
    let (base_mesh, bc, bcr) = out.base.as_ref().expect("base complex");
    let complexes = [
        (&out.mesh, &out.raw),
        (&out.mesh, &out.mc_plus),
        (&out.mesh, &out.mc),
        (base_mesh, bc),
        (base_mesh, bcr),
    ];
    for (mesh, complex) in complexes {
        for (w, wall) in complex.walls.iter().enumerate() {
            let sum = facet_sum(mesh, &wall.facets);
            assert!(sum > Rational::ZERO, "{what}: wall {w}");
            assert_eq!(
                mesh.wall_area(&wall.facets),
                Some(sum.clone()),
                "{what}: wall {w}"
            );
            assert_eq!(wall.area, sum, "{what}: wall {w}");
        }
    }
}

#[test]
fn wall_areas_from_their_boundaries_are_their_facets_sums() {
    // Split points with wide denominators: the L-shape's face centre moved
    // off the plane x = 1 by a fraction over a denominator near 2^62.
    let mut bent = param_of(&generate::l_shape(), 1);
    global_chart(&mut bent, &|p| {
        (p == [1.0, 0.5, 0.5]).then(|| {
            let x = Rational::new(6_000_000_000_000_000_001, 4_999_999_999_999_999_989);
            let y = Rational::new(1_000_000_000_000_000_003, 2_000_000_000_000_000_001);
            let (x, y) = (x.expect("nonzero"), y.expect("nonzero"));
            [x, y.clone(), y]
        })
    });
    let (input, split) = run_param(bent);
    assert!(split.mesh.tet_count() > input.mesh.tet_count());
    assert_wall_areas(&split, "bent L-shape");
    // Charts that change inside a wall, by a rotation: twisted tori, cut.
    for twist in 0..4 {
        let (_, out) = run_param(param_of(&generate::torus(8, twist), 1));
        assert_wall_areas(&out, &format!("torus, twist {twist}"));
    }
    for (layout, n) in [(generate::bracket(), 1), (generate::staircase(), 2)] {
        let (_, out) = run_param(param_of(&layout, n));
        assert_wall_areas(&out, &layout.name);
    }
}

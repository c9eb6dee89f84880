//! Sanitization (paper Sec. 6): exact parametrizations perturbed by noise
//! come back exactly seamless with the same singularities and complexes;
//! broken ones are refused with typed errors.

use std::path::PathBuf;

use crate::error::InputErrorKind;
use crate::exact::Rational;
use crate::generate::{self, perturbed, tetrahedralize_mesh as tetrahedralize, Layout};
use crate::io::hexex::RawParamMesh;
use crate::param::input::ParamInput;
use crate::param::sanitize::{sanitize, SanitizeReport};
use crate::pipeline::{run, Options};

/// Sanitize, keeping the old shape of the result: the report with the
/// sanitized mesh beside it.
#[derive(Debug)]
struct Sanitized {
    raw: RawParamMesh,
    report: SanitizeReport,
}

impl std::ops::Deref for Sanitized {
    type Target = SanitizeReport;
    fn deref(&self) -> &SanitizeReport {
        &self.report
    }
}

fn sanitized(raw: &RawParamMesh) -> Result<Sanitized, crate::error::InputError> {
    sanitize(raw).map(|(raw, report)| Sanitized { raw, report })
}

fn param_of(layout: &Layout, n: u32) -> RawParamMesh {
    let mesh = layout.hex_mesh(n).expect("generated meshes are valid");
    tetrahedralize(&mesh, PathBuf::from(format!("{}.hexex", layout.name)))
}

fn counts(input: &ParamInput) -> [usize; 5] {
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    let out = run(input, &options).unwrap_or_else(|e| panic!("{e}"));
    out.check_invariants(&input.path().display().to_string(), false);
    super::counts(&out)
}

#[test]
fn noise_is_removed_keeping_singularities_rotations_and_complexes() {
    for (layout, n) in [
        (generate::wedges(5, 1), 1),
        (generate::wedges(3, 1), 1),
        (generate::torus(8, 1), 1),
    ] {
        let exact = param_of(&layout, n);
        let plain = ParamInput::build(exact.clone()).expect("seamless by construction");
        let noisy = perturbed(&exact, 1e-9, 0x9e37_79b9_7f4a_7c15);
        assert!(
            ParamInput::build(noisy.clone()).is_err(),
            "{}: the noise must break exact seamlessness",
            layout.name
        );
        let s = sanitized(&noisy).unwrap_or_else(|e| panic!("{}: {e}", layout.name));
        assert!(
            s.max_change < 1e-7,
            "{}: moved by {}",
            layout.name,
            s.max_change
        );
        let clean = ParamInput::build(s.raw.clone()).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            clean.singular_edge_count(),
            plain.singular_edge_count(),
            "{}",
            layout.name
        );
        assert_eq!(counts(&clean), counts(&plain), "{}", layout.name);
        eprintln!(
            "{}: max change {:.2e}, {} cut sheets, {} boundary sheets",
            layout.name, s.max_change, s.cut_sheets, s.align_sheets
        );
    }
}

/// The bracket's concave edges ignite walls that meet exactly in the integer
/// grid; after noise and sanitization, walls that coincided lie up to a
/// grid step apart and cut thin extra blocks, which the reduction removes
/// again: the MC (and BC⁻) match, the raw complex, MC⁺ and BC are larger.
#[test]
fn noise_on_the_bracket_keeps_its_singularities_and_its_mc() {
    let exact = param_of(&generate::bracket(), 1);
    let plain = ParamInput::build(exact.clone()).expect("seamless by construction");
    let s = sanitized(&perturbed(&exact, 1e-9, 0x9e37_79b9_7f4a_7c15)).expect("sanitizable");
    let clean = ParamInput::build(s.raw.clone()).expect("exactly seamless");
    assert_eq!(clean.singular_edge_count(), plain.singular_edge_count());
    let (after, before) = (counts(&clean), counts(&plain));
    eprintln!("bracket: BC, BC-, raw, MC+, MC {after:?} after, {before:?} before");
    assert_eq!(after[4], before[4], "MC");
    assert_eq!(after[1], before[1], "BC-");
}

#[test]
fn sanitizing_twice_gives_the_same_bytes() {
    let noisy = perturbed(&param_of(&generate::wedges(5, 1), 1), 1e-9, 7);
    let a = sanitized(&noisy).expect("sanitizable");
    let b = sanitized(&noisy).expect("sanitizable");
    let render = |r: &RawParamMesh| r.render(crate::io::hexex::Numbers::Exact);
    assert_eq!(render(&a.raw), render(&b.raw));
}

/// The raw mesh with every corner at vertex `v` moved by `delta` (the same
/// in every chart).
fn moved_vertex(raw: &RawParamMesh, v: u32, delta: f64) -> RawParamMesh {
    let d = Rational::parse(&format!("{delta:e}")).expect("a decimal");
    let mut out = raw.clone();
    for (t, tet) in raw.tets.iter().enumerate() {
        for (k, &x) in tet.iter().enumerate() {
            if x == v {
                for c in &mut out.params[t][k] {
                    *c = &*c + &d;
                }
            }
        }
    }
    out
}

#[test]
fn a_singular_vertex_off_its_axis_is_put_back_or_refused() {
    use crate::cells::CellMesh;
    use crate::ids::EdgeId;
    let exact = param_of(&generate::wedges(5, 1), 1);
    let plain = ParamInput::build(exact.clone()).expect("seamless");
    let e = (0..plain.mesh.edge_count())
        .map(EdgeId::new)
        .find(|&e| plain.mesh.is_singular(e) && !plain.mesh.edge_fan(e).is_boundary())
        .expect("an interior singular edge");
    let v = plain.mesh.edge_vertices(e)[0].0;
    // Slightly off: the fixpoint of the rotations around the edge puts it back.
    let s = sanitized(&moved_vertex(&exact, v, 1e-7)).expect("sanitizable");
    let clean = ParamInput::build(s.raw.clone()).expect("exactly seamless");
    assert_eq!(clean.singular_edge_count(), plain.singular_edge_count());
    assert!(s.max_change < 1e-6, "moved by {}", s.max_change);
    // Far off: refused, naming the tet.
    let e = sanitized(&moved_vertex(&exact, v, 0.3)).expect_err("far off its axis");
    assert!(
        matches!(
            e.kind,
            InputErrorKind::NotSeamless { .. }
                | InputErrorKind::Holonomy { .. }
                | InputErrorKind::SingularEdgeNotAligned { .. }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("tet"), "{e}");
}

#[test]
fn an_inverted_tet_is_refused() {
    let mut raw = param_of(&generate::cube(), 1);
    raw.params[3].swap(0, 1);
    let e = sanitized(&raw).expect_err("inverted");
    assert!(
        matches!(e.kind, InputErrorKind::InvertedChart { tet: 3, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("tet 3"), "{e}");
}

#[test]
fn a_boundary_face_off_its_plane_is_refused() {
    // Move a corner vertex of the cube off all its boundary planes, the same
    // way in every tet (the transitions stay exact): its faces lose alignment.
    let mut raw = param_of(&generate::cube(), 1);
    let shift = Rational::new(1, 10).expect("nonzero");
    for (t, tet) in raw.tets.iter().enumerate() {
        for (k, &v) in tet.iter().enumerate() {
            if v == 0 {
                for x in &mut raw.params[t][k] {
                    *x = &*x + &shift;
                }
            }
        }
    }
    let e = sanitized(&raw).expect_err("not aligned");
    assert!(
        matches!(
            e.kind,
            InputErrorKind::BoundaryNotAligned {
                spread: Some(_),
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("boundary face"), "{e}");
}

#[test]
#[ignore = "needs dev data"]
fn noise_on_exact_dev_parametrizations_is_removed_keeping_their_complexes() {
    let data = super::data_dir();
    for file in [
        "param/mc3d-samples/hex-me/s02c_prism.hexex",
        "param/mc3d-samples/metamesh-guided-hexalab/2017_livesu_cylmaps__femur_shell0.hexex",
        "param/mc3d-samples/metamesh-guided-hexalab/2019_takayama_dualsheet__double-torus.hexex",
    ] {
        let path = data.join(file);
        let text = std::fs::read_to_string(&path).expect("readable");
        let mut exact = crate::io::hexex::parse(&text, &path).expect("well-formed");
        exact.walls = None;
        let plain = ParamInput::build(exact.clone()).expect("exactly seamless");
        let s = sanitized(&perturbed(&exact, 1e-9, 3)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let clean = ParamInput::build(s.raw.clone()).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(
            clean.singular_edge_count(),
            plain.singular_edge_count(),
            "{file}"
        );
        let (after, before) = (counts(&clean), counts(&plain));
        eprintln!(
            "{file}: max change {:.2e}; BC, BC-, raw, MC+, MC {after:?} after, {before:?} before",
            s.max_change
        );
        assert!(s.max_change < 1e-6, "{file}: moved by {}", s.max_change);
        assert_eq!(after[4], before[4], "{file}: MC");
    }
}

#[test]
#[ignore = "needs dev data"]
fn the_float_files_of_the_dev_data_are_made_exactly_seamless() {
    let data = super::data_dir();
    for file in [
        "param/mc3d-tests/hand.hexex",
        "param/mc3d-tests/fancy_ring.hexex",
    ] {
        let path = data.join(file);
        let text = std::fs::read_to_string(&path).expect("readable");
        let raw = crate::io::hexex::parse(&text, &path).expect("well-formed");
        let singular = ParamInput::build(raw.clone()).map(|i| i.singular_edge_count());
        let s = sanitized(&raw).unwrap_or_else(|e| panic!("{e}"));
        let clean = ParamInput::build(s.raw.clone()).unwrap_or_else(|e| panic!("{file}: {e}"));
        if let Ok(n) = singular {
            assert_eq!(clean.singular_edge_count(), n, "{file}");
        }
        assert!(s.max_change < 1e-6, "{file}: moved by {}", s.max_change);
        // Written as doubles, it is still exactly seamless.
        let floats = s.raw.render(crate::io::hexex::Numbers::Float);
        let back = crate::io::hexex::parse(&floats, &path).expect("well-formed");
        ParamInput::build(back).unwrap_or_else(|e| panic!("{file} as doubles: {e}"));
        eprintln!(
            "{file}: max change {:.2e} in {:.3} s, {} cut sheets, {} boundary sheets, {} core constraints",
            s.max_change, s.seconds, s.cut_sheets, s.align_sheets, s.core_rank
        );
    }
}

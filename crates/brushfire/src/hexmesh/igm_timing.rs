//! How long materializing ψ takes, and how much it refines, on dev
//! parametrizations at their own unit (cross-checked against the
//! extraction and read back) and on generated models (halved, and
//! stretched so that σ bends). Not part of the fast suite:
//! `cargo test --release -p brushfire --lib hexmesh::igm_timing -- --ignored --nocapture`
//! (needs the dev data: `$BRUSHFIRE_DATA`, else `../shared/data`).

use std::time::Instant;

use super::igm::refine;
use super::igm_check::verify;
use super::igm_tests::{param_run, read_back_hexes, sigmas, ParamRun, BRACKET};
use super::test_lengths::{moved_lengths, stretched_lengths};
use super::tests::lengths;
use super::{realize, Igm, Layout};
use crate::api::Source;
use crate::complex::Complex;
use crate::generate;
use crate::param::mesh::TetMesh;
use crate::pipeline::run;
use crate::tests::data_dir;
use crate::{Input, ReadOptions};

const RUNS: usize = 5;

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// Refine and verify `RUNS` times; print the counts and median times.
fn time(name: &str, mesh: &TetMesh, complex: &Complex, lens: &[u64]) -> Igm {
    let layout = Layout::new(mesh, complex).unwrap();
    let sig = sigmas(complex, &layout, lens);
    let (mut cut, mut check) = (Vec::new(), Vec::new());
    let mut last = None;
    for _ in 0..RUNS {
        let start = Instant::now();
        let igm = refine(mesh, complex, &layout, &sig).unwrap();
        cut.push(start.elapsed().as_secs_f64());
        let start = Instant::now();
        verify(&igm, mesh).unwrap();
        check.push(start.elapsed().as_secs_f64());
        last = Some(igm);
    }
    let igm = last.expect("ran");
    println!(
        "{name}: {} blocks ({} whole), {} hexes; tets {} -> {} ({:.2}x, {} split), vertices {} -> {}; refine {:.3} s, verify {:.3} s (medians of {RUNS})",
        complex.blocks.len(),
        igm.whole_blocks,
        igm.hexes,
        mesh.tet_count(),
        igm.tets.len(),
        igm.tets.len() as f64 / mesh.tet_count() as f64,
        igm.split_tets,
        crate::cells::CellMesh::vertex_count(mesh),
        igm.positions.len(),
        median(cut),
        median(check),
    );
    igm
}

/// The quantized MC3D test parametrizations.
const DEV: [&str; 3] = ["hand_q", "rockerarm_q", "fancy_ring_q"];

/// Dev parametrization `file` through the param pipeline, timed.
fn dev_run(file: &str) -> ParamRun {
    let path = data_dir().join(format!("param/mc3d-tests/{file}.hexex"));
    let input = Input::read(&path, &ReadOptions::default()).unwrap();
    let Source::Param(param) = input.source() else {
        panic!("{file} is a parametrization");
    };
    let options = crate::pipeline::Options {
        split_self_adjacent: true,
        ..Default::default()
    };
    let start = Instant::now();
    let out = run(&**param, &options).unwrap();
    println!(
        "{file}: {} tets in (sanitized: {}), the param pipeline (complexes validated) took {:.3} s",
        param.mesh.tet_count(),
        input.sanitized().is_some(),
        start.elapsed().as_secs_f64()
    );
    out
}

/// Time ψ on the MC⁺ of `out` with the lengths `lens` gives its layout,
/// and cross-check: the extraction and the IGM read back count alike.
fn timed_and_cross_checked(name: &str, out: &ParamRun, lens: &dyn Fn(&Layout) -> Vec<u64>) {
    let complex = &out.mc_plus;
    let layout = Layout::new(&*out.mesh, complex).unwrap();
    let lens = lens(&layout);
    let igm = time(name, &out.mesh, complex, &lens);
    let extracted = realize(&*out.mesh, complex, &layout, &lens).unwrap();
    assert_eq!(
        extracted.hexes.len() as u64,
        igm.hexes,
        "{name}: extraction"
    );
    assert_eq!(read_back_hexes(&igm) as u64, igm.hexes, "{name}: read back");
}

#[test]
#[ignore = "timing on the dev data"]
fn materialize_on_quantized_dev_parametrizations() {
    for file in DEV {
        let out = dev_run(file);
        let layout = Layout::new(&*out.mesh, &out.mc_plus).unwrap();
        assert!(
            layout.segments.iter().all(|s| s.length.is_integer()),
            "{file}: arc lengths are not integers"
        );
        timed_and_cross_checked(file, &out, &|l| lengths(l, 1));
    }
}

#[test]
#[ignore = "timing on the dev data"]
fn materialize_on_dev_parametrizations_with_other_lengths() {
    for file in DEV {
        timed_and_cross_checked(&format!("{file} moved"), &dev_run(file), &moved_lengths);
    }
}

#[test]
#[ignore = "timing on generated models"]
fn materialize_on_generated_models() {
    let model = generate::bracket();
    for n in [2, 4] {
        let run = param_run(&model.hex_mesh(n).unwrap());
        let complex = &run.mc_plus;
        let layout = Layout::new(&*run.mesh, complex).unwrap();
        time(
            &format!("bracket n={n} halved"),
            &run.mesh,
            complex,
            &lengths(&layout, 2),
        );
        let stretched = stretched_lengths(&run, complex, n, BRACKET)(&layout);
        time(
            &format!("bracket n={n} stretched"),
            &run.mesh,
            complex,
            &stretched,
        );
        let mc = &run.mc;
        let layout = Layout::new(&*run.mesh, mc).unwrap();
        let stretched = stretched_lengths(&run, mc, n, BRACKET)(&layout);
        time(
            &format!("bracket n={n} stretched, MC"),
            &run.mesh,
            mc,
            &stretched,
        );
    }
}

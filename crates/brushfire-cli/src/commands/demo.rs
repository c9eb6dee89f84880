//! `brushfire demo`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use brushfire::analysis::{analyze, Which};
use brushfire::generate;
use brushfire::hex::HexMesh;
use brushfire::io::hexex::Numbers;
use brushfire::io::write::{write_atomic, write_complex};
use brushfire::pipeline::{Complexes, Options};
use brushfire::render::{self, Geometry, Panel, Style};
use brushfire::stats::Statistics;
use brushfire::view::{self, Shown};
use brushfire::Error;

use crate::{exit, table, DemoArgs};

/// The parametrization pipeline (paper Alg. 2) on the valence-5 wedges as a
/// 24-tet integer-grid parametrization: write it as `.hexex`, read it back,
/// compute and write its complexes (the MC with its walls as `.hexex`); then
/// the same with solver-like noise, sanitized on reading.
fn param_demo(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let hex = generate::wedges(5, 1).hex_mesh(2)?;
    let input = dir.join("wedges-5-tets.hexex");
    let raw = generate::tetrahedralize(&hex, input.clone());
    write_atomic(&input, raw.render(Numbers::Exact).as_bytes())?;
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    let a = analyze(&input, &options)?;
    println!("{}", table::row(&a.statistics));
    let mc = dir.join("wedges-5-tets.mc.hexex");
    let vtu = dir.join("wedges-5-tets.mc.vtu");
    a.write(Which::Mc, &mc, Numbers::Exact)?;
    a.write(Which::Mc, &vtu, Numbers::Exact)?;
    // As a solver would write it: doubles with noise of 1e-9, no face
    // exactly seamless. Reading it sanitizes it (paper Sec. 6).
    let noisy = dir.join("wedges-5-noisy.hexex");
    let perturbed = generate::perturbed(&raw, 1e-9, 1);
    write_atomic(&noisy, perturbed.render(Numbers::Float).as_bytes())?;
    let b = analyze(&noisy, &options)?;
    super::print_notes(&noisy, b.input.notes());
    println!("{}", table::row(&b.statistics));
    Ok(vec![input, mc, vtu, noisy])
}

/// The bracket's pictures and page: its MC exploded, its BC next to its MC,
/// and the viewer with its MC, MC⁺ and BC.
fn pictures(mesh: &HexMesh, c: &Complexes, base: &Path) -> Result<Vec<PathBuf>, Error> {
    let mc = Geometry::new(mesh, &c.mc);
    let bc = Geometry::new(mesh, c.bc.as_ref().expect("computed"));
    let style = Style {
        explode: 0.5,
        ..Style::default()
    };
    let exploded = base.with_extension("mc.png");
    write_atomic(&exploded, &render::render(&mc, &style).to_png())?;
    let pair = base.with_extension("bc-mc.png");
    let panels = [
        Panel {
            geometry: &bc,
            caption: super::render::caption("BC", bc.blocks.len()),
        },
        Panel {
            geometry: &mc,
            caption: super::render::caption("MC", mc.blocks.len()),
        },
    ];
    let wide = Style {
        width: 1400,
        height: 600,
        explode: 0.3,
        ..Style::default()
    };
    write_atomic(&pair, &render::side_by_side(&panels, &wide).to_png())?;
    let plus = Geometry::new(mesh, &c.mc_plus);
    let shown = [
        Shown {
            name: "MC",
            geometry: &mc,
        },
        Shown {
            name: "MC⁺",
            geometry: &plus,
        },
        Shown {
            name: "BC",
            geometry: &bc,
        },
    ];
    let html = base.with_extension("html");
    write_atomic(&html, view::page("bracket", &shown).as_bytes())?;
    Ok(vec![exploded, pair, html])
}

/// Generate the built-in models, run the pipeline, write files, print the table.
pub fn demo(args: &DemoArgs) -> Result<ExitCode, crate::exit::Failure> {
    std::fs::create_dir_all(&args.dir).map_err(|e| Error::io(&args.dir, e))?;
    let models = [
        (generate::bracket(), 3),
        (generate::wedges(5, 2), 3),
        (generate::torus(12, 1), 2),
    ];
    println!("{}", table::header());
    let mut written = Vec::new();
    for (layout, n) in &models {
        let start = Instant::now();
        let mesh = layout.hex_mesh(*n)?;
        let read = start.elapsed().as_secs_f64();
        let c = brushfire::hex::run(
            &mesh,
            &Options {
                base_complex: true,
                ..Options::default()
            },
        )?;
        let s = Statistics::of(&layout.name, &mesh, &c, read, start.elapsed().as_secs_f64());
        println!("{}", table::row(&s));
        let base = args.dir.join(&layout.name);
        let mc = base.with_extension("mc.vtu");
        let bc = base.with_extension("bc.vtu");
        let json = base.with_extension("stats.json");
        write_complex(&mesh, &c.mc, &mc)?;
        write_complex(&mesh, c.bc.as_ref().expect("computed"), &bc)?;
        write_atomic(&json, (s.to_json() + "\n").as_bytes())?;
        written.extend([mc, bc, json]);
        if layout.name == "bracket" {
            written.extend(pictures(&mesh, &c, &base)?);
        }
    }
    written.extend(param_demo(&args.dir)?);
    println!("all complexes validated");
    for w in &written {
        println!("wrote {}", w.display());
    }
    let bracket = args.dir.join("bracket");
    println!(
        "pictures: {} and {}; viewer: open {} in a browser",
        bracket.with_extension("mc.png").display(),
        bracket.with_extension("bc-mc.png").display(),
        bracket.with_extension("html").display()
    );
    Ok(ExitCode::from(exit::OK))
}

//! `brushfire demo`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use brushfire::render::{self, Geometry, Panel, Style};
use brushfire::view::{self, Shown};
use brushfire::{
    generate, run, write, write_file, Complexes, Error, HexMeshOptions, Input, Options, Outputs,
    ReadOptions, Sizing, WriteOptions,
};

use crate::{exit, table, DemoArgs};

/// All five complexes.
fn all_five() -> Options {
    Options {
        base_complex: true,
        ..Options::default()
    }
}

/// The parametrization pipeline (paper Alg. 2) on the valence-5 wedges as a
/// 24-tet integer-grid parametrization: write it as `.hexex`, read it back,
/// compute and write its complexes (the MC with its walls as `.hexex`); then
/// the same with solver-like noise, sanitized on reading.
fn param_demo(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let input = dir.join("wedges-5-tets.hexex");
    let tets = generate::wedges(5, 1).parametrization(2)?;
    tets.write(&input, &WriteOptions::default())?;
    let read = ReadOptions::default();
    let c = run(&Input::read(&input, &read)?, &all_five())?;
    println!("{}", table::row(c.statistics()));
    let mc = dir.join("wedges-5-tets.mc.hexex");
    let vtu = dir.join("wedges-5-tets.mc.vtu");
    write(&c.mc(), &mc, &WriteOptions::default())?;
    write(&c.mc(), &vtu, &WriteOptions::default())?;
    // As a solver would write it: doubles with noise of 1e-9, no face
    // exactly seamless. Reading it sanitizes it (paper Sec. 6).
    let noisy = dir.join("wedges-5-noisy.hexex");
    let float = WriteOptions {
        float: true,
        ..WriteOptions::default()
    };
    generate::perturbed(&tets, 1e-9, 1).write(&noisy, &float)?;
    let input = Input::read(&noisy, &read)?;
    super::print_notes(&noisy, input.notes());
    println!("{}", table::row(run(&input, &all_five())?.statistics()));
    Ok(vec![dir.join("wedges-5-tets.hexex"), mc, vtu, noisy])
}

/// The bracket's pictures and page: its MC exploded, its BC next to its MC,
/// and the viewer with its MC, MC⁺ and BC.
fn pictures(c: &Complexes, base: &Path) -> Result<Vec<PathBuf>, Error> {
    let mc = Geometry::of(&c.mc());
    let bc = Geometry::of(&c.bc().expect("computed"));
    let style = Style {
        explode: 0.5,
        ..Style::default()
    };
    let exploded = base.with_extension("mc.png");
    write_file(&exploded, &render::render(&mc, &style).to_png())?;
    let pair = base.with_extension("bc-mc.png");
    let panels = [
        Panel {
            geometry: &bc,
            caption: super::render::caption("BC", bc.block_count()),
        },
        Panel {
            geometry: &mc,
            caption: super::render::caption("MC", mc.block_count()),
        },
    ];
    let wide = Style {
        width: 1400,
        height: 600,
        explode: 0.3,
        ..Style::default()
    };
    write_file(&pair, &render::side_by_side(&panels, &wide).to_png())?;
    let plus = Geometry::of(&c.mc_plus());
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
    write_file(&html, view::page("bracket", &shown).as_bytes())?;
    Ok(vec![exploded, pair, html])
}

/// Hex meshes (paper Sec. 7.1): the bracket as coarse as its MC⁺ allows,
/// with a picture of the two side by side, and the wedges' parametrization
/// at its own scale.
fn hex_demo(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let bracket = super::hexmesh::complexes(&generate::bracket().input(3)?, Options::default())?;
    let coarsest = HexMeshOptions {
        sizing: Sizing::Coarsest,
        ..HexMeshOptions::default()
    };
    let coarse = bracket.hex_mesh(&coarsest)?;
    println!("bracket: {}", super::hexmesh::summary(&coarse.statistics));
    let wedges = super::hexmesh::complexes(
        &Input::read(dir.join("wedges-5-tets.hexex"), &ReadOptions::default())?,
        Options::default(),
    )?;
    let unit = wedges.hex_mesh(&HexMeshOptions::default())?;
    println!(
        "wedges-5-tets: {}",
        super::hexmesh::summary(&unit.statistics)
    );
    let mc_plus = Geometry::of(&bracket.mc_plus());
    let hexes = Geometry::of_hex_mesh(&coarse.mesh)?;
    let panels = [
        Panel {
            geometry: &mc_plus,
            caption: super::render::caption("MC⁺", mc_plus.block_count()),
        },
        Panel {
            geometry: &hexes,
            caption: format!("coarsest: {} hexes", coarse.statistics.hexes),
        },
    ];
    let wide = Style {
        width: 1400,
        height: 600,
        ..Style::default()
    };
    let paths = [
        dir.join("bracket.hexes-coarsest.vtu"),
        dir.join("bracket.hexmesh.png"),
        dir.join("wedges-5-tets.hexes.vtu"),
    ];
    let png = render::side_by_side(&panels, &wide).to_png();
    let mut files = Outputs::new();
    files.hex_mesh(&coarse.mesh, &paths[0])?;
    files.bytes(&paths[1], png);
    files.hex_mesh(&unit.mesh, &paths[2])?;
    files.write()?;
    Ok(paths.to_vec())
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
        let c = run(&layout.input(*n)?, &all_five())?;
        println!("{}", table::row(c.statistics()));
        let base = args.dir.join(&layout.name);
        let mc = base.with_extension("mc.vtu");
        let bc = base.with_extension("bc.vtu");
        let json = base.with_extension("stats.json");
        write(&c.mc(), &mc, &WriteOptions::default())?;
        write(&c.bc().expect("computed"), &bc, &WriteOptions::default())?;
        write_file(&json, (c.statistics().to_json() + "\n").as_bytes())?;
        written.extend([mc, bc, json]);
        if layout.name == "bracket" {
            written.extend(pictures(&c, &base)?);
        }
    }
    written.extend(param_demo(&args.dir)?);
    println!("all complexes validated");
    written.extend(hex_demo(&args.dir)?);
    for w in &written {
        println!("wrote {}", w.display());
    }
    let bracket = args.dir.join("bracket");
    println!(
        "pictures: {}, {} and {}; viewer: open {} in a browser",
        bracket.with_extension("mc.png").display(),
        bracket.with_extension("bc-mc.png").display(),
        bracket.with_extension("hexmesh.png").display(),
        bracket.with_extension("html").display()
    );
    Ok(ExitCode::from(exit::OK))
}

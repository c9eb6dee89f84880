//! `brushfire validate`.

use std::process::ExitCode;

use brushfire::analysis::load;
use brushfire::analysis::Input;
use brushfire::cells::CellMesh;
use brushfire::complex::Complex;
use brushfire::pipeline::Options;
use brushfire::validate::validate as check;

use crate::{exit, ValidateArgs};

/// Print the validator's report on one complex; true when it is valid.
fn report<M: CellMesh>(name: &str, mesh: &M, complex: &Complex) -> bool {
    let report = check(mesh, complex);
    if report.is_valid() {
        println!("{name}: valid ({} blocks)", complex.blocks.len());
    } else {
        println!("{name}: INVALID, {} violations", report.count);
        for v in &report.violations {
            println!("  {v}");
        }
    }
    report.is_valid()
}

/// Build all five complexes of an input and validate each.
pub fn validate(args: &ValidateArgs) -> Result<ExitCode, crate::exit::Failure> {
    let input = load(&args.input)?;
    super::print_notes(&args.input, input.notes());
    // Validation is done here, complex by complex, so that every report is shown.
    let options = Options {
        base_complex: true,
        validate: false,
        ..Options::default()
    };
    let mut valid = true;
    match &input {
        Input::Hex(mesh) => {
            let mesh = mesh.as_ref();
            let c = brushfire::hex::run(mesh, &options)?;
            if let (Some(bc), Some(bcr)) = (&c.bc, &c.bc_reduced) {
                valid &= report("base complex", mesh, bc);
                valid &= report("reduced base complex", mesh, bcr);
            }
            valid &= report("raw motorcycle complex", mesh, &c.raw);
            valid &= report("MC+", mesh, &c.mc_plus);
            valid &= report("MC", mesh, &c.mc);
        }
        Input::Param(input) => {
            let run = brushfire::param::pipeline::run(input, &options)?;
            for w in &run.warnings {
                eprintln!("warning: {}: {w}", args.input.display());
            }
            let c = &run.complexes;
            let fires = [
                ("motorcycle fire", Some(&run.mesh)),
                ("base-complex fire", run.bc_mesh.as_ref()),
            ];
            for (name, mesh) in fires {
                match mesh.map(|m| m.volume_mismatch(&input.mesh)) {
                    None => println!("{name}: not run to the end (see the warning)"),
                    Some(None) => {
                        println!("{name}: refined mesh keeps every tet's exact parametric volume")
                    }
                    Some(Some(t)) => {
                        valid = false;
                        println!("{name}: INVALID, the pieces of input tet {t} change its volume");
                    }
                }
            }
            if let (Some(bm), Some(bc), Some(bcr)) = (&run.bc_mesh, &c.bc, &c.bc_reduced) {
                valid &= report("base complex", bm, bc);
                valid &= report("reduced base complex", bm, bcr);
            }
            valid &= report("raw motorcycle complex", &run.mesh, &c.raw);
            valid &= report("MC+", &run.mesh, &c.mc_plus);
            valid &= report("MC", &run.mesh, &c.mc);
        }
    }
    Ok(ExitCode::from(if valid {
        exit::OK
    } else {
        exit::INTERNAL
    }))
}

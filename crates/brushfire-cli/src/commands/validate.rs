//! `brushfire validate`.

use std::process::ExitCode;

use brushfire::analysis::load;
use brushfire::analysis::Input;
use brushfire::pipeline::Options;
use brushfire::validate::validate as check;
use brushfire::Error;

use crate::{exit, ValidateArgs};

/// Build all five complexes of an input and validate each.
pub fn validate(args: &ValidateArgs) -> Result<ExitCode, Error> {
    let input = load(&args.input)?;
    super::print_notes(&args.input, input.notes());
    let Input::Hex(mesh) = &input;
    // Validation is done here, complex by complex, so that every report is shown.
    let c = brushfire::hex::run(
        mesh,
        &Options {
            base_complex: true,
            validate: false,
            ..Options::default()
        },
    )?;
    let all = [
        ("base complex", c.bc.as_ref()),
        ("reduced base complex", c.bc_reduced.as_ref()),
        ("raw motorcycle complex", Some(&c.raw)),
        ("MC+", Some(&c.mc_plus)),
        ("MC", Some(&c.mc)),
    ];
    let mut valid = true;
    for (name, complex) in all {
        let Some(complex) = complex else { continue };
        let report = check(mesh, complex);
        if report.is_valid() {
            println!("{name}: valid ({} blocks)", complex.blocks.len());
        } else {
            valid = false;
            println!("{name}: INVALID, {} violations", report.count);
            for v in &report.violations {
                println!("  {v}");
            }
        }
    }
    Ok(ExitCode::from(if valid {
        exit::OK
    } else {
        exit::INTERNAL
    }))
}

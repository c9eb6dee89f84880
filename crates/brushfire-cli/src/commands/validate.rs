//! `brushfire validate`.

use std::process::ExitCode;

use brushfire::{run, validate as check, Input, Options, ReadOptions, Violation, Which};

use crate::exit::Failure;
use crate::{exit, ValidateArgs};

/// The names the report uses.
fn name(which: Which) -> &'static str {
    match which {
        Which::Bc => "base complex",
        Which::BcReduced => "reduced base complex",
        Which::Raw => "raw motorcycle complex",
        Which::McPlus => "MC+",
        Which::Mc => "MC",
    }
}

/// Build all five complexes of an input and validate each.
pub fn validate(args: &ValidateArgs) -> Result<ExitCode, Failure> {
    let input = Input::read(&args.input, &ReadOptions::default())?;
    super::print_notes(&args.input, input.notes());
    if let Some(path) = &args.complex_json {
        return validate_file(&input, path);
    }
    // Validation is done here, complex by complex, so that every report is
    // shown (a refined mesh's exact volume included).
    let options = Options {
        base_complex: true,
        validate: false,
        ..Options::default()
    };
    let c = run(&input, &options)?;
    crate::progress::end_stage();
    let mut valid = true;
    if input.is_parametrization() && c.bc().is_none() {
        println!("base-complex fire: not run to the end (see the warning)");
    }
    for complex in c.iter() {
        let report = check(&complex);
        let fire = match complex.which() {
            Which::Raw => Some("motorcycle fire"),
            Which::Bc => Some("base-complex fire"),
            _ => None,
        };
        if let (Some(fire), true) = (fire, input.is_parametrization()) {
            let kept = !report
                .violations()
                .iter()
                .any(|v| matches!(v, Violation::RefinementVolume { .. }));
            if kept {
                println!("{fire}: refined mesh keeps every tet's exact parametric volume");
            } else {
                println!("{fire}: INVALID, the pieces of an input tet change its volume");
            }
        }
        let blocks = complex.complex().block_count();
        if report.is_valid() {
            println!("{}: valid ({blocks} blocks)", name(complex.which()));
        } else {
            valid = false;
            println!(
                "{}: INVALID, {} violations",
                name(complex.which()),
                report.count()
            );
            for v in report.violations() {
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

/// Load the complexes of a `--complex-json` file over the input and
/// validate each; where the validator accepts one, check the fields it
/// implies (positions, lengths, corners, neighbours) against the file's.
fn validate_file(input: &Input, path: &std::path::Path) -> Result<ExitCode, Failure> {
    let text = std::fs::read_to_string(path).map_err(|e| brushfire::Error::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    let files = brushfire::structure::parse(path, &text)?;
    let loaded = brushfire::structure::load(input, path, &text)?;
    let mut valid = true;
    for (file, complex) in files.iter().zip(&loaded) {
        let got = complex.get();
        let report = check(&got);
        let blocks = got.complex().block_count();
        let label = name(got.which());
        if !report.is_valid() {
            valid = false;
            println!("{label}: INVALID, {} violations", report.count());
            for v in report.violations() {
                println!("  {v}");
            }
        } else if let Err(e) = complex.check_derived(file, path) {
            valid = false;
            println!("{label}: INVALID, {e}");
        } else {
            println!("{label}: valid ({blocks} blocks)");
        }
    }
    Ok(ExitCode::from(if valid {
        exit::OK
    } else {
        exit::BAD_MESH
    }))
}

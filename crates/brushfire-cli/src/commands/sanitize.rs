//! `brushfire sanitize`.

use std::process::ExitCode;

use brushfire::error::{InputError, InputErrorKind, Location};
use brushfire::{Error, Input, Parametrization, ReadOptions, Sanitize, WriteOptions};

use crate::exit::Failure;
use crate::outputs::{self, Output};
use crate::{exit, SanitizeArgs};

/// Make a nearly seamless parametrization exactly seamless and write it.
pub fn sanitize(args: &SanitizeArgs) -> Result<ExitCode, Failure> {
    let output = Output {
        option: "-o",
        path: &args.output,
        extensions: &["hexex"],
    };
    outputs::check(&[&args.input], &[output])?;
    let raw = Parametrization::read(&args.input)?;
    let (sanitized, report) = raw.sanitize()?;
    if args.float {
        // Doubles must say the same numbers, or the file would not be seamless.
        if let Some((t, x)) = sanitized.params.iter().enumerate().find_map(|(t, c)| {
            c.iter()
                .flatten()
                .find(|x| x.exact_f64().is_none())
                .map(|x| (t, x))
        }) {
            return Err(InputError::new(
                &args.input,
                Location::Element { kind: "tet", index: t },
                InputErrorKind::Unsupported(format!(
                    "--float: the sanitized parameter {x} of tet {t} is not a double; write exact rationals instead"
                )),
            )
            .into());
        }
    }
    // The result must pass the exact check that every input passes.
    let never = ReadOptions {
        sanitize: Sanitize::Never,
    };
    let checked = Input::from_parametrization(sanitized.clone(), &never).map_err(|e| match e {
        Error::Input(e) => Error::Input(InputError {
            kind: InputErrorKind::AfterSanitizing(Box::new(e.kind)),
            ..e
        }),
        other => other,
    })?;
    let options = WriteOptions {
        float: args.float,
        ..WriteOptions::default()
    };
    sanitized.write(&args.output, &options)?;
    println!(
        "{}: exactly seamless and aligned after moving parameters by at most {:.3e} \
         ({} cut sheets, {} boundary sheets, {} core constraints, {} singular edges) in {:.3} s",
        args.input.display(),
        report.max_change,
        report.cut_sheets,
        report.align_sheets,
        report.core_rank,
        checked.singular_edge_count(),
        report.seconds
    );
    eprintln!("wrote {}", args.output.display());
    Ok(ExitCode::from(exit::OK))
}

//! `brushfire sanitize`.

use std::process::ExitCode;

use brushfire::error::InternalError;
use brushfire::error::{InputError, InputErrorKind, Location};
use brushfire::io::hexex::Numbers;
use brushfire::io::write::write_atomic;
use brushfire::param::input::{read_with, Sanitize};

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
    let (input, report) = read_with(&args.input, Sanitize::Always)?;
    let report = report.ok_or_else(|| {
        brushfire::Error::from(
            InternalError::new("sanitization", "no report though it was asked for")
                .in_file(&args.input),
        )
    })?;
    let numbers = if args.float {
        Numbers::Float
    } else {
        Numbers::Exact
    };
    let raw = &report.raw;
    if args.float {
        // Doubles must say the same numbers, or the file would not be seamless.
        if let Some((t, x)) = raw.params.iter().enumerate().find_map(|(t, c)| {
            c.iter()
                .flatten()
                .find(|x| x.exact_f64().is_none())
                .map(|x| (t, x))
        }) {
            return Err(brushfire::Error::from(InputError::new(
                &args.input,
                Location::Element { kind: "tet", index: t },
                InputErrorKind::Unsupported(format!(
                    "--float: the sanitized parameter {x} of tet {t} is not a double; write exact rationals instead"
                )),
            ))
            .into());
        }
    }
    write_atomic(&args.output, raw.render(numbers).as_bytes())?;
    println!(
        "{}: exactly seamless and aligned after moving parameters by at most {:.3e} \
         ({} cut sheets, {} boundary sheets, {} core constraints, {} singular edges) in {:.3} s",
        args.input.display(),
        report.max_change,
        report.cut_sheets,
        report.align_sheets,
        report.core_rank,
        input.singular_edge_count(),
        report.seconds
    );
    eprintln!("wrote {}", args.output.display());
    Ok(ExitCode::from(exit::OK))
}

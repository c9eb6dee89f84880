//! `brushfire complex`.

use std::process::ExitCode;

use brushfire::error::{InputError, InputErrorKind, Location};
use brushfire::{run, write, write_file, Error, Format, Input, Options, Which, WriteOptions};

use crate::{exit, table, ComplexArgs};

/// Compute the complexes of one input; print, and write what was asked for.
pub fn complex(args: &ComplexArgs) -> Result<ExitCode, Error> {
    if let Some(out) = &args.output {
        let format = Format::of(out)?;
        if format == Format::Hexex && args.exploded.is_some() {
            return Err(InputError::new(
                out,
                Location::File,
                InputErrorKind::Unsupported(
                    "--exploded with a .hexex output (use .vtu, .vtk or .mesh)".into(),
                ),
            )
            .into());
        }
    }
    let options = Options {
        base_complex: args.base_complex,
        input_walls: args.input_walls,
        max_tets: args.max_tets,
        validate: !args.no_validate,
        split_self_adjacent: args.split_self_adjacent,
        ..Options::default()
    };
    let input = Input::read(&args.input, &args.sanitize.read_options())?;
    super::print_notes(&args.input, input.notes());
    let c = run(&input, &options)?;
    println!("{}", table::header());
    println!("{}", table::row(c.statistics()));
    if let Some(out) = &args.output {
        let which = if args.keep_singular_walls {
            Which::McPlus
        } else {
            Which::Mc
        };
        let chosen = c
            .get(which)
            .expect("the motorcycle complexes are always computed");
        let options = WriteOptions {
            explode: args.exploded,
            float: args.float,
        };
        write(&chosen, out, &options)?;
        eprintln!("wrote {}", out.display());
    }
    if let Some(json) = &args.json {
        write_file(json, (c.statistics().to_json() + "\n").as_bytes())?;
        eprintln!("wrote {}", json.display());
    }
    Ok(ExitCode::from(exit::OK))
}

//! `brushfire complex`.

use std::process::ExitCode;

use brushfire::analysis::{analyze, is_param, Which};
use brushfire::io::hexex::Numbers;
use brushfire::io::write::write_atomic;
use brushfire::pipeline::Options;
use brushfire::Error;

use crate::{exit, table, ComplexArgs};

/// Compute the complexes of one input; print, and write what was asked for.
pub fn complex(args: &ComplexArgs) -> Result<ExitCode, Error> {
    if let Some(out) = &args.output {
        if !(is_param(out) && is_param(&args.input)) || args.exploded.is_some() {
            brushfire::io::write::Format::of(out)?;
        }
    }
    let options = Options {
        base_complex: args.base_complex,
        input_walls: args.input_walls,
        max_tets: args.max_tets,
        validate: !args.no_validate,
        split_self_adjacent: args.split_self_adjacent,
        sanitize: args.sanitize.mode(),
        ..Options::default()
    };
    let a = analyze(&args.input, &options)?;
    super::print_notes(&args.input, a.input.notes());
    for w in &a.statistics.warnings {
        eprintln!("warning: {}: {w}", args.input.display());
    }
    println!("{}", table::header());
    println!("{}", table::row(&a.statistics));
    if let Some(out) = &args.output {
        let which = if args.keep_singular_walls {
            Which::McPlus
        } else {
            Which::Mc
        };
        let numbers = if args.float {
            Numbers::Float
        } else {
            Numbers::Exact
        };
        match args.exploded {
            Some(f) => a.write_exploded(which, out, f)?,
            None => a.write(which, out, numbers)?,
        }
        eprintln!("wrote {}", out.display());
    }
    if let Some(json) = &args.json {
        write_atomic(json, (a.statistics.to_json() + "\n").as_bytes())?;
        eprintln!("wrote {}", json.display());
    }
    Ok(ExitCode::from(exit::OK))
}

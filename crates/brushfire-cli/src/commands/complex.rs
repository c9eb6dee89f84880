//! `brushfire complex`.

use std::process::ExitCode;

use brushfire::analysis::{analyze, is_param, Which};
use brushfire::io::hexex::Numbers;
use brushfire::io::write::write_files;
use brushfire::pipeline::Options;

use crate::exit::Failure;
use crate::outputs::{self, Output};
use crate::{exit, table, ComplexArgs};

/// The mesh formats a complex is written in.
const MESH_OUTPUTS: &[&str] = &["vtu", "vtk", "mesh"];

/// Refuse what cannot be written before the work: a `.hexex` output needs a
/// `.hexex` input and no `--exploded`.
fn check_outputs(args: &ComplexArgs) -> Result<(), Failure> {
    let mut list = Vec::new();
    if let Some(out) = &args.output {
        let hexex_ok = is_param(&args.input) && args.exploded.is_none();
        if is_param(out) && !hexex_ok {
            let why = if args.exploded.is_some() {
                "--exploded writes .vtu, .vtk or .mesh, not .hexex (an exploded view is no parametrization)"
            } else {
                "a .hexex output needs a .hexex input (a parametrization); use .vtu, .vtk or .mesh"
            };
            return Err(Failure::Usage(format!("-o {}: {why}", out.display())));
        }
        list.push(Output {
            option: "-o",
            path: out,
            extensions: if hexex_ok {
                &["vtu", "vtk", "mesh", "hexex"]
            } else {
                MESH_OUTPUTS
            },
        });
    }
    if let Some(json) = &args.json {
        list.push(Output {
            option: "--json",
            path: json,
            extensions: &["json"],
        });
    }
    outputs::check(&[&args.input], &list)
}

/// Compute the complexes of one input; print, and write what was asked for
/// (every output or none, once everything else has succeeded).
pub fn complex(args: &ComplexArgs) -> Result<ExitCode, Failure> {
    check_outputs(args)?;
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
    let mut files = Vec::new();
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
        let text = match args.exploded {
            Some(f) => a.exploded_text(which, out, f)?,
            None => a.text(which, out, numbers)?,
        };
        files.push((out.as_path(), text));
    }
    if let Some(json) = &args.json {
        files.push((json.as_path(), a.statistics.to_json() + "\n"));
    }
    let bytes: Vec<(&std::path::Path, &[u8])> =
        files.iter().map(|(p, t)| (*p, t.as_bytes())).collect();
    write_files(&bytes)?;
    for (path, _) in &files {
        eprintln!("wrote {}", path.display());
    }
    Ok(ExitCode::from(exit::OK))
}

//! `brushfire complex`.

use std::process::ExitCode;

use brushfire::{run, Input, Options, Outputs, Which, WriteOptions};

use crate::exit::Failure;
use crate::outputs::{self, is_hexex, Output};
use crate::{exit, table, ComplexArgs};

/// The mesh formats a complex is written in.
const MESH_OUTPUTS: &[&str] = &["vtu", "vtk", "mesh"];

/// Refuse what cannot be written before the work: a `.hexex` output needs a
/// `.hexex` input and no `--exploded`.
fn check_outputs(args: &ComplexArgs) -> Result<(), Failure> {
    let mut list = Vec::new();
    if let Some(out) = &args.output {
        let hexex_ok = is_hexex(&args.input) && args.exploded.is_none();
        if is_hexex(out) && !hexex_ok {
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
    if let Some(json) = &args.complex_json {
        list.push(Output {
            option: "--complex-json",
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
    let options = args.search.apply(Options {
        base_complex: args.base_complex,
        input_walls: args.input_walls,
        max_tets: args.max_tets,
        validate: !args.no_validate,
        split_self_adjacent: args.split_self_adjacent,
        serial: args.serial,
        ..Options::default()
    });
    let input = Input::read(&args.input, &args.sanitize.read_options())?;
    super::print_notes(&args.input, input.notes());
    let c = run(&input, &options)?;
    crate::progress::end_stage();
    println!("{}", table::header());
    println!("{}", table::row(c.statistics()));
    let mut files = Outputs::new();
    let mut written = Vec::new();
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
        files.complex(chosen, out, &options)?;
        written.push(out);
    }
    if let Some(json) = &args.json {
        files.bytes(json, c.statistics().to_json() + "\n");
        written.push(json);
    }
    if let Some(json) = &args.complex_json {
        let text = if args.all {
            let complexes = c.iter().map(|m| m.structure()).collect::<Result<_, _>>()?;
            brushfire::structure::Collection {
                schema_version: brushfire::structure::SCHEMA_VERSION,
                complexes,
            }
            .to_json()
        } else {
            let which = if args.keep_singular_walls {
                Which::McPlus
            } else {
                Which::Mc
            };
            c.get(which)
                .expect("the motorcycle complexes are always computed")
                .structure()?
                .to_json()
        };
        files.bytes(json, text);
        written.push(json);
    }
    files.write()?;
    for path in written {
        eprintln!("wrote {}", path.display());
    }
    // The process ends here: the operating system takes back the complexes
    // and the mesh at once, faster than dropping them piece by piece.
    std::mem::forget((c, input));
    Ok(ExitCode::from(exit::OK))
}

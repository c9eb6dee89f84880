//! `brushfire view`: one self-contained HTML page to look at the complexes.

use std::path::PathBuf;
use std::process::ExitCode;

use brushfire::render::Geometry;
use brushfire::view::{page, Shown};
use brushfire::{write_file, Error, Which};
use clap::Args;

use super::render::InputArgs;
use super::SizingFlags;
use crate::exit::{self, Failure};
use crate::outputs::{self, Output};

/// Arguments of `brushfire view`.
#[derive(Args)]
pub struct ViewArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The page to write (HTML; opens by double-click, needs no network).
    #[arg(short, long, value_name = "PAGE.html")]
    pub output: PathBuf,
    /// Leave out the base complex (faster on large parametrizations).
    #[arg(long)]
    pub no_base_complex: bool,
    /// Also show the hex mesh made from the MC⁺ (as `hexmesh`).
    #[arg(long)]
    pub hexmesh: bool,
    #[command(flatten)]
    pub sizing: SizingFlags,
}

/// Write the viewer page of one input: its MC, MC⁺, (when computed) BC and
/// (when asked) the hex mesh.
pub fn view(args: &ViewArgs) -> Result<ExitCode, Failure> {
    let output = Output {
        option: "-o",
        path: &args.output,
        extensions: &["html", "htm"],
    };
    outputs::check(&[&args.input.input], &[output])?;
    let c = args.input.run(!args.no_base_complex, args.hexmesh)?;
    let mut shown = vec![("MC", Which::Mc), ("MC⁺", Which::McPlus)];
    if c.bc().is_some() {
        shown.push(("BC", Which::Bc));
    }
    let mut geometries = shown
        .iter()
        .map(|&(name, which)| Ok((name, args.input.geometry(&c, which)?)))
        .collect::<Result<Vec<_>, Error>>()?;
    if args.hexmesh {
        let made = c.hex_mesh(&args.sizing.options())?;
        geometries.push(("hexes", Geometry::of_hex_mesh(&made.mesh)?));
    }
    let complexes: Vec<Shown<'_>> = geometries
        .iter()
        .map(|(name, geometry)| Shown { name, geometry })
        .collect();
    let name = args
        .input
        .input
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    write_file(&args.output, page(&name, &complexes).as_bytes())?;
    eprintln!("wrote {}", args.output.display());
    Ok(ExitCode::from(exit::OK))
}

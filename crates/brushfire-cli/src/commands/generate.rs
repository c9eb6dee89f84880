//! `brushfire generate`: a built-in model refined to about N hexes, written
//! as a hex-mesh file, or with `--tets` to about N tets, written as its
//! exact integer-grid parametrization (for benchmarks and reproducible large
//! inputs).

use std::path::PathBuf;
use std::process::ExitCode;

use brushfire::generate;
use clap::Args;

use crate::exit::{self, Failure};
use crate::outputs::{self, Output};

/// Arguments of `brushfire generate`.
#[derive(Args)]
pub struct GenerateArgs {
    /// The built-in model: bracket, wedges, torus, staircase, l-shape or cube.
    pub model: String,
    /// About how many hexes: every coarse hex of the model is split n×n×n,
    /// with n chosen to come nearest.
    #[arg(long, value_name = "N", default_value_t = 100_000,
          value_parser = clap::value_parser!(u64).range(1..=generate::MAX_GENERATED_HEXES))]
    pub cells: u64,
    /// Write a parametrization of about N tets instead: the refined model
    /// with every hex split into 24 tets, in the hex's unit-cube chart
    /// (.hexex, exact parameters).
    #[arg(long, value_name = "N", conflicts_with = "cells",
          value_parser = clap::value_parser!(u64).range(1..=generate::MAX_GENERATED_TETS))]
    pub tets: Option<u64>,
    /// Where to write the hex mesh (.mesh or .vtk), or with --tets the
    /// parametrization (.hexex).
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
}

/// Refine a built-in model and write it.
pub fn generate(args: &GenerateArgs) -> Result<ExitCode, Failure> {
    let Some(layout) = generate::model(&args.model) else {
        return Err(Failure::Usage(format!(
            "unknown model {:?}; the built-in models are {}",
            args.model,
            generate::MODELS.join(", ")
        )));
    };
    let output = Output {
        option: "-o",
        path: &args.output,
        extensions: if args.tets.is_some() {
            &["hexex"]
        } else {
            generate::GENERATED_EXTENSIONS
        },
    };
    outputs::check(&[], &[output])?;
    let (n, count) = match args.tets {
        Some(tets) => {
            let n = layout.refinement_for_tets(tets);
            let tets = layout.write_parametrization(n, &args.output)?;
            (n, format!("{tets} tets"))
        }
        None => {
            let n = layout.refinement_for(args.cells);
            let hexes = layout.write_refined(n, &args.output)?;
            (n, format!("{hexes} hexes"))
        }
    };
    eprintln!(
        "wrote {}: {} refined {n}×{n}×{n}, {count}",
        args.output.display(),
        args.model
    );
    Ok(ExitCode::from(exit::OK))
}

//! `brushfire generate`: a built-in model refined to about N hexes, written
//! as a hex-mesh file (for benchmarks and reproducible large inputs).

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
    /// Where to write the hex mesh (.mesh or .vtk).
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
        extensions: generate::GENERATED_EXTENSIONS,
    };
    outputs::check(&[], &[output])?;
    let n = layout.refinement_for(args.cells);
    let hexes = layout.write_refined(n, &args.output)?;
    eprintln!(
        "wrote {}: {} refined {n}×{n}×{n}, {hexes} hexes",
        args.output.display(),
        args.model
    );
    Ok(ExitCode::from(exit::OK))
}

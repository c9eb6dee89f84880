//! `brushfire hexmesh`: a hex mesh from the motorcycle complex (paper
//! Sec. 7.1), and the sizing flags `render`, `view` and `stats` share.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use brushfire::{
    run, Complexes, HexMeshOptions, HexMeshResult, HexMeshStatistics, Input, Options, Outputs,
    QuantizedComplex, Rational, Sizing, WriteOptions,
};
use clap::{Args, ValueEnum};

use crate::exit::{self, Failure};
use crate::outputs::{self, is_hexex, Output};
use crate::{SanitizeFlags, SearchFlags};

/// The hex mesh formats.
const HEX_MESH_OUTPUTS: &[&str] = &["mesh", "vtk", "vtu", "ovm"];

/// How fine the hexes are (at most one of the three; default `--scale 1`).
#[derive(Args, Clone, Debug)]
pub struct SizingFlags {
    /// Hexes per parameter unit along every arc: each arc gets about S times
    /// its exact parametric length (1, the default, is the
    /// parametrization's own grid; a decimal or a fraction such as 1/2).
    #[arg(long, value_name = "S", value_parser = parse_scale, conflicts_with_all = ["target_hexes", "coarsest"])]
    pub scale: Option<Rational>,
    /// About N hexes: the scale ∛(N / parametric volume).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..), conflicts_with = "coarsest")]
    pub target_hexes: Option<u64>,
    /// As few hexes as the complex allows (scale 0: every arc as short as
    /// the walls' equations let it be).
    #[arg(long)]
    pub coarsest: bool,
    /// The most hexes to make; lengths that would make more are refused
    /// (exit 6) before any hex is made.
    #[arg(long, value_name = "N", default_value_t = 20_000_000, value_parser = clap::value_parser!(u64).range(1..))]
    pub max_hexes: u64,
}

impl SizingFlags {
    /// The sizing these flags ask for.
    pub fn sizing(&self) -> Sizing {
        match (&self.scale, self.target_hexes, self.coarsest) {
            (_, _, true) => Sizing::Coarsest,
            (_, Some(n), _) => Sizing::TargetHexes(n),
            (Some(s), _, _) => Sizing::Scale(s.clone()),
            (None, None, false) => HexMeshOptions::default().sizing,
        }
    }

    /// Hex mesh options with this sizing, everything else default.
    pub fn options(&self) -> HexMeshOptions {
        HexMeshOptions {
            sizing: self.sizing(),
            max_hexes: self.max_hexes,
            ..HexMeshOptions::default()
        }
    }
}

/// A scale: a positive number of at most 30 characters, at most 10⁴.
fn parse_scale(s: &str) -> Result<Rational, String> {
    let t = s.trim();
    let bad = || {
        format!("expected a positive number up to 10000 (a decimal or n/d), found `{s}`; --coarsest is scale 0")
    };
    if t.len() > 30 {
        return Err(bad());
    }
    let value = Rational::parse(t).map_err(|_| bad())?;
    if value <= Rational::ZERO || value > Rational::from_int(10_000) {
        return Err(bad());
    }
    Ok(value)
}

/// Which complex is quantized.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum HexComplexArg {
    /// MC⁺: walls at singularities kept, no block meeting itself.
    McPlus,
    /// The fully reduced MC: fewer blocks, more T-junctions.
    Mc,
}

/// Arguments of `brushfire hexmesh`.
#[derive(Args)]
pub struct HexMeshArgs {
    /// The input: a seamless parametrization (.hexex) or a hex mesh (.mesh,
    /// .vtk, .ovm; a hex mesh is its own integer-grid map).
    pub input: PathBuf,
    /// The hex mesh to write (.mesh, .vtk, .vtu or .ovm), with per hex its
    /// block and grid position, per vertex whether it is singular.
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    #[command(flatten)]
    pub sizing: SizingFlags,
    /// The complex to quantize.
    #[arg(long, value_enum, default_value = "mc-plus")]
    pub complex: HexComplexArg,
    /// Write the statistics (with their `hexmesh` object) as JSON here.
    #[arg(long, value_name = "STATS.json")]
    pub json: Option<PathBuf>,
    /// Rounds of boundary-projected smoothing, at most 1000 (never lowers
    /// the minimum scaled Jacobian, never adds an inverted hex).
    #[arg(long, value_name = "K", default_value_t = 0, value_parser = clap::value_parser!(u16).range(0..=1000))]
    pub smooth: u16,
    /// How long the quantization may search for a proven optimum before it
    /// takes the best solution found (its gap is reported).
    #[arg(long, value_name = "T", default_value = "60", value_parser = parse_seconds)]
    pub solver_seconds: Duration,
    /// Also write the quantized map ψ as an exact integer-grid map on a
    /// refinement of the tet mesh (.hexex; parametrizations only).
    #[arg(long, value_name = "IGM.hexex")]
    pub igm: Option<PathBuf>,
    /// Write the integer-grid map's parameters as the nearest doubles
    /// instead of exact rationals.
    #[arg(long, requires = "igm")]
    pub float: bool,
    /// For a parametrization: the most tets a fire may refine the mesh to.
    #[arg(long, value_name = "N", default_value_t = 4_000_000)]
    pub max_tets: usize,
    #[command(flatten)]
    pub search: SearchFlags,
    #[command(flatten)]
    pub sanitize: SanitizeFlags,
}

/// Seconds: a positive number up to a day.
fn parse_seconds(s: &str) -> Result<Duration, String> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| *v > 0.0 && *v <= 86_400.0)
        .map(Duration::from_secs_f64)
        .ok_or_else(|| format!("expected seconds from 0 to 86400, found `{s}`"))
}

/// The complexes a hex mesh is made from (`options`, with no block meeting
/// itself).
pub fn complexes(input: &Input, options: Options) -> Result<Complexes, brushfire::Error> {
    let options = Options {
        split_self_adjacent: true,
        ..options
    };
    run(input, &options)
}

/// One line about a hex mesh.
pub fn summary(s: &HexMeshStatistics) -> String {
    let solve = if s.optimal {
        "optimal".to_string()
    } else {
        format!("gap {:.2}%", 100.0 * s.gap)
    };
    let complex = match s.complex {
        QuantizedComplex::McPlus => "MC+",
        QuantizedComplex::Mc => "MC",
    };
    let scale = if s.scale == 0.0 {
        "coarsest".to_string()
    } else {
        format!("scale {:.4}", s.scale)
    };
    format!(
        "{complex} {} blocks, {scale}: {} hexes, {} vertices; quantization {solve}; \
         scaled Jacobian min {:.3} mean {:.3}, {} ≤ 0{}; checks passed",
        s.blocks,
        s.hexes,
        s.vertices,
        s.quality.min,
        s.quality.mean,
        s.quality.non_positive,
        if s.smooth_rounds > 0 {
            format!(
                " (smoothed {} rounds: min {:.3} mean {:.3}, {} ≤ 0)",
                s.smooth_rounds, s.smoothed.min, s.smoothed.mean, s.smoothed.non_positive
            )
        } else {
            String::new()
        },
    )
}

/// Make the hex mesh of one input and write it (with the statistics and
/// the integer-grid map when asked; every file or none).
pub fn hexmesh(args: &HexMeshArgs) -> Result<ExitCode, Failure> {
    let mut list = vec![Output {
        option: "-o",
        path: &args.output,
        extensions: HEX_MESH_OUTPUTS,
    }];
    if let Some(json) = &args.json {
        list.push(Output {
            option: "--json",
            path: json,
            extensions: &["json"],
        });
    }
    if let Some(igm) = &args.igm {
        if !is_hexex(&args.input) {
            return Err(Failure::Usage(format!(
                "--igm {}: an integer-grid map needs a parametrization (.hexex) input; a hex mesh is its own",
                igm.display()
            )));
        }
        list.push(Output {
            option: "--igm",
            path: igm,
            extensions: &["hexex"],
        });
    }
    outputs::check(&[&args.input], &list)?;
    let input = Input::read(&args.input, &args.sanitize.read_options())?;
    super::print_notes(&args.input, input.notes());
    let options = Options {
        max_tets: args.max_tets,
        ..Options::default()
    };
    let c = complexes(&input, args.search.apply(options))?;
    let options = HexMeshOptions {
        complex: match args.complex {
            HexComplexArg::McPlus => QuantizedComplex::McPlus,
            HexComplexArg::Mc => QuantizedComplex::Mc,
        },
        smooth: usize::from(args.smooth),
        solver_time: args.solver_seconds,
        igm: args.igm.is_some(),
        ..args.sizing.options()
    };
    let made: HexMeshResult = c.hex_mesh(&options)?;
    crate::progress::end_stage();
    println!("{}: {}", input.name(), summary(&made.statistics));
    let mut files = Outputs::new();
    files.hex_mesh(&made.mesh, &args.output)?;
    if let Some(path) = &args.json {
        let mut statistics = c.statistics().clone();
        statistics.hexmesh = Some(made.statistics.clone());
        files.bytes(path, statistics.to_json() + "\n");
    }
    if let Some(path) = &args.igm {
        let write = WriteOptions {
            float: args.float,
            ..WriteOptions::default()
        };
        files.integer_grid_map(&made, path, &write)?;
    }
    files.write()?;
    for output in &list {
        eprintln!("wrote {}", output.path.display());
    }
    Ok(ExitCode::from(exit::OK))
}

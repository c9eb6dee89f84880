//! `brushfire`: the command-line front end.

mod commands;
mod crash;
mod exit;
mod outputs;
mod progress;
mod table;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

/// Structured block decomposition of volumes: the 3D motorcycle complex.
#[derive(Parser)]
#[command(name = "brushfire", version, about, long_about = None)]
#[command(after_help = exit::EXIT_CODES_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Say more: -v shows each stage as it starts, -vv more detail.
    #[arg(short, long, global = true, action = clap::ArgAction::Count, conflicts_with = "quiet")]
    verbose: u8,
    /// Say less: only errors.
    #[arg(short, long, global = true)]
    quiet: bool,
    /// Worker threads (default: one per core).
    #[arg(long, global = true, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
}

#[derive(Subcommand)]
enum Command {
    /// Compute the motorcycle complex (raw, MC⁺, MC) of one input.
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Complex(ComplexArgs),
    /// Compute all five complexes for many inputs and tabulate them.
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Stats(StatsArgs),
    /// Make a hex mesh from the motorcycle complex (quantization, paper Sec. 7.1).
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Hexmesh(commands::HexMeshArgs),
    /// Make a T-mesh: ring refinement around the singular arcs (paper Sec. 7.2).
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Tmesh(commands::TMeshArgs),
    /// Build every complex of an input and run the validator on each.
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Validate(ValidateArgs),
    /// Run the pipeline on a built-in model and write its files.
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Demo(DemoArgs),
    /// Render a picture (PNG) of the complex of one input.
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Render(commands::RenderArgs),
    /// Write a self-contained HTML page to look at the complexes of one input.
    #[command(after_help = exit::EXIT_CODES_HELP)]
    View(commands::ViewArgs),
    /// Make a nearly seamless parametrization exactly seamless (paper Sec. 6).
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Sanitize(SanitizeArgs),
    /// Write a built-in model refined to about N hexes (.mesh or .vtk).
    #[command(after_help = exit::EXIT_CODES_HELP)]
    Generate(commands::GenerateArgs),
}

/// When to sanitize a parametrization, for the commands that read one.
#[derive(Args)]
pub struct SanitizeFlags {
    /// Sanitize a parametrization even when it is exactly seamless as read
    /// (by default only one that is not is sanitized).
    #[arg(long, conflicts_with = "no_sanitize")]
    pub sanitize: bool,
    /// Refuse a parametrization that is not exactly seamless instead of
    /// sanitizing it.
    #[arg(long)]
    pub no_sanitize: bool,
}

impl SanitizeFlags {
    /// The mode these flags ask for.
    pub fn read_options(&self) -> brushfire::ReadOptions {
        use brushfire::Sanitize;
        let sanitize = match (self.sanitize, self.no_sanitize) {
            (true, _) => Sanitize::Always,
            (_, true) => Sanitize::Never,
            _ => Sanitize::Auto,
        };
        brushfire::ReadOptions { sanitize }
    }
}

/// How hard to search for fewer blocks, for the commands that run the pipeline.
#[derive(Args, Clone, Copy, Debug)]
pub struct SearchFlags {
    /// How many fire and reduction orders to try, keeping the fewest blocks:
    /// `fast` (one of each, the paper's algorithms), `default`, or `best`
    /// (also fires with seeded start delays per singular arc and seeded tie
    /// orders; several times the default's time).
    #[arg(long, value_name = "LEVEL", default_value = "default")]
    pub effort: brushfire::Effort,
    /// The seed of `--effort best`'s start delays and tie orders.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub seed: u64,
    /// Which walls the MC⁺ keeps: `arc`, those a singular arc bounds (as
    /// MC3D does), or `arc-or-node`, also those that touch a singular node
    /// (the paper's words taken literally; more blocks). Either way every
    /// singular arc and node lies on block edges (checked).
    #[arg(long, value_name = "RULE", default_value = "arc")]
    pub mc_plus_rule: brushfire::McPlusRule,
}

impl SearchFlags {
    /// `options` with this search.
    pub fn apply(&self, options: brushfire::Options) -> brushfire::Options {
        brushfire::Options {
            effort: self.effort,
            seed: self.seed,
            mc_plus_rule: self.mc_plus_rule,
            ..options
        }
    }
}

/// Arguments of `brushfire sanitize`.
#[derive(Args)]
pub struct SanitizeArgs {
    /// The parametrization (.hexex).
    pub input: PathBuf,
    /// Where to write the exactly seamless parametrization (.hexex).
    #[arg(short, long, value_name = "OUT.hexex")]
    pub output: PathBuf,
    /// Write doubles instead of exact rationals (refused when a sanitized
    /// value is not a double).
    #[arg(long)]
    pub float: bool,
}

/// Arguments of `brushfire complex`.
#[derive(Args)]
pub struct ComplexArgs {
    /// The input: a hex mesh (.mesh, .vtk, .ovm) or a seamless parametrization (.hexex).
    pub input: PathBuf,
    /// Write the MC (or the MC⁺ with --keep-singular-walls) here (.vtu, .vtk,
    /// .mesh; for a parametrization also .hexex, with the walls).
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Write the statistics as JSON here.
    #[arg(long, value_name = "STATS.json")]
    pub json: Option<PathBuf>,
    /// Write the structure of the MC (or the MC⁺ with --keep-singular-walls)
    /// as JSON here: nodes, arcs, walls and blocks (docs/complex.schema.json).
    #[arg(long, value_name = "OUT.json")]
    pub complex_json: Option<PathBuf>,
    /// With --complex-json: write every complex computed, not one.
    #[arg(long, requires = "complex_json")]
    pub all: bool,
    /// Also compute the base complex (BC) and its reduction (BC⁻).
    #[arg(long)]
    pub base_complex: bool,
    /// Write the MC⁺ (walls at singularities kept) instead of the MC.
    #[arg(long)]
    pub keep_singular_walls: bool,
    /// Build the raw complex from the wall list stored in the .hexex file
    /// (as MC3D's --input-has-walls) instead of running the fire.
    #[arg(long)]
    pub input_walls: bool,
    /// Write the .vtu/.vtk/.mesh output in an exploded view: each block moved
    /// by F times the vector from the model's centre to its own.
    #[arg(long, value_name = "F", value_parser = commands::parse_factor)]
    pub exploded: Option<f64>,
    /// Write parameters in a .hexex output as the nearest doubles instead of
    /// exact rationals.
    #[arg(long)]
    pub float: bool,
    /// For a parametrization: the most tets a fire may refine the mesh to.
    #[arg(long, value_name = "N", default_value_t = 4_000_000)]
    pub max_tets: usize,
    /// Skip the validator (it runs on every complex by default; about a
    /// third of the time).
    #[arg(long)]
    pub no_validate: bool,
    /// Leave no block adjacent to itself: halve the blocks a torus cut
    /// leaves self-adjacent, and keep walls whose removal would make one.
    #[arg(long)]
    pub split_self_adjacent: bool,
    /// Sparse serial construction: fire sources (a singular edge and a face
    /// or half-plane at it) one at a time, each traced to the end, a source
    /// skipped unless needed to keep every sector at 180° or less; the raw
    /// complex is then reduced as usual. The JSON's `serial` object counts
    /// the sources traced, skipped and already burnt.
    #[arg(long)]
    pub serial: bool,
    #[command(flatten)]
    pub search: SearchFlags,
    #[command(flatten)]
    pub sanitize: SanitizeFlags,
}

/// Arguments of `brushfire stats`.
#[derive(Args)]
pub struct StatsArgs {
    /// Input files or folders (walked recursively for .mesh, .vtk, .ovm, .hexex).
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// Write one CSV row per input here.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// For parametrizations: the most tets a fire may refine the mesh to (a
    /// base complex that needs more is left out with a warning).
    #[arg(long, value_name = "N", default_value_t = 4_000_000)]
    pub max_tets: usize,
    /// Leave no block adjacent to itself (see `complex --help`).
    #[arg(long)]
    pub split_self_adjacent: bool,
    /// Sparse serial construction (see `complex --help`).
    #[arg(long)]
    pub serial: bool,
    /// Also make each input's hex mesh from its MC⁺ (as `hexmesh`; implies
    /// --split-self-adjacent) and add its columns.
    #[arg(long)]
    pub hexmesh: bool,
    #[command(flatten)]
    pub sizing: commands::SizingFlags,
    #[command(flatten)]
    pub search: SearchFlags,
    #[command(flatten)]
    pub sanitize: SanitizeFlags,
}

/// Arguments of `brushfire validate`.
#[derive(Args)]
pub struct ValidateArgs {
    /// The input: a hex mesh (.mesh, .vtk, .ovm) or a parametrization (.hexex).
    pub input: PathBuf,
    /// Validate the complexes in this file (as `complex --complex-json`
    /// writes them) over the input, instead of computing them.
    #[arg(long, value_name = "C.json")]
    pub complex_json: Option<PathBuf>,
}

/// Arguments of `brushfire demo`.
#[derive(Args)]
pub struct DemoArgs {
    /// Where to write the demo's files.
    #[arg(default_value = "brushfire-demo")]
    pub dir: PathBuf,
}

impl Command {
    /// The input or inputs, for a message about a panic.
    fn inputs(&self) -> String {
        match self {
            Command::Complex(a) => a.input.display().to_string(),
            Command::Stats(a) => {
                let all: Vec<String> = a.inputs.iter().map(|p| p.display().to_string()).collect();
                all.join(" ")
            }
            Command::Validate(a) => a.input.display().to_string(),
            Command::Hexmesh(a) => a.input.display().to_string(),
            Command::Tmesh(a) => a.input.display().to_string(),
            Command::Demo(a) => a.dir.display().to_string(),
            Command::Render(a) => a.input.input.display().to_string(),
            Command::View(a) => a.input.input.display().to_string(),
            Command::Sanitize(a) => a.input.display().to_string(),
            Command::Generate(a) => a.model.clone(),
        }
    }

    fn run(self) -> Result<ExitCode, exit::Failure> {
        match self {
            Command::Complex(a) => commands::complex(&a),
            Command::Stats(a) => commands::stats(&a),
            Command::Validate(a) => commands::validate(&a),
            Command::Hexmesh(a) => commands::hexmesh(&a),
            Command::Tmesh(a) => commands::tmesh(&a),
            Command::Demo(a) => commands::demo(&a),
            Command::Render(a) => commands::render(&a),
            Command::View(a) => commands::view(&a),
            Command::Sanitize(a) => commands::sanitize(&a),
            Command::Generate(a) => commands::generate(&a),
        }
    }
}

/// Log to standard error at the level `-v`/`-q` ask for (`RUST_LOG`
/// overrides): warnings as `warning: …`, progress lines as they are.
fn init_logging(cli: &Cli) {
    use std::io::{IsTerminal, Write};
    // One input on a terminal: show its stages as they start. Otherwise (a
    // script, or `stats` with its own progress bar) only warnings, so that a
    // refusal stays one line, unless asked.
    let default = match cli.command {
        Command::Stats(_) => log::LevelFilter::Warn,
        _ if std::io::stderr().is_terminal() => log::LevelFilter::Info,
        _ => log::LevelFilter::Warn,
    };
    let level = match (cli.quiet, cli.verbose) {
        (true, _) => log::LevelFilter::Error,
        (_, 0) => default,
        (_, 1) => default.max(log::LevelFilter::Info),
        _ => log::LevelFilter::Debug,
    };
    let mut builder = env_logger::Builder::new();
    builder
        .filter_level(level)
        .format(|out, record| match record.level() {
            log::Level::Error => writeln!(out, "error: {}", record.args()),
            log::Level::Warn => writeln!(out, "warning: {}", record.args()),
            _ => writeln!(out, "{}", record.args()),
        })
        .parse_default_env();
    let logger = progress::StageLogger::new(builder.build());
    log::set_max_level(logger.inner_level());
    let _ = log::set_boxed_logger(Box::new(logger));
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    init_logging(&cli);
    // The global pool is built once, here, before any work, and the
    // command runs on one of its threads: every parallel step inside then
    // starts from a worker, instead of the main thread handing each one
    // over and waiting for it. Workers get a main thread's stack.
    let mut pool = rayon::ThreadPoolBuilder::new().stack_size(8 << 20);
    if let Some(n) = cli.threads {
        pool = pool.num_threads(usize::from(n));
    }
    let _ = pool.build_global();
    crash::install_hook();
    let inputs = cli.command.inputs();
    let result = crash::guarded(&inputs, || rayon::scope(|_| cli.command.run()))
        .unwrap_or_else(|crash| Err(exit::Failure::Crash(crash)));
    progress::end_stage();
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.code())
        }
    }
}

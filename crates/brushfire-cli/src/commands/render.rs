//! `brushfire render`: a PNG picture of a complex.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use brushfire::render::{self, Geometry, Panel, Show, Style, View};
use brushfire::{run, write_file, Complexes, Error, Input, Options, Which};
use clap::{Args, ValueEnum};

use super::SizingFlags;
use crate::exit::Failure;
use crate::outputs::{self, Output};
use crate::{exit, SanitizeFlags};

/// What the picture shows.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ShowArg {
    /// Blocks in distinct colours with outlines, singular arcs bold.
    Blocks,
    /// Inner walls, one colour each.
    Walls,
    /// Every arc, hidden ones lighter.
    Arcs,
    /// The singular arcs, hidden ones lighter.
    Singularities,
    /// Inner walls coloured by how far their fire spread.
    Distance,
}

/// Which complex to draw.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ComplexArg {
    /// The motorcycle complex (fully reduced).
    Mc,
    /// MC⁺ (walls at singularities kept).
    McPlus,
    /// The raw motorcycle complex.
    Raw,
    /// The base complex.
    Bc,
    /// The reduced base complex.
    BcReduced,
}

impl ComplexArg {
    /// The library's name for it.
    pub fn which(self) -> Which {
        match self {
            ComplexArg::Mc => Which::Mc,
            ComplexArg::McPlus => Which::McPlus,
            ComplexArg::Raw => Which::Raw,
            ComplexArg::Bc => Which::Bc,
            ComplexArg::BcReduced => Which::BcReduced,
        }
    }
}

/// Input options shared by `render` and `view`.
#[derive(Args)]
pub struct InputArgs {
    /// The input: a hex mesh (.mesh, .vtk, .ovm) or a seamless parametrization (.hexex).
    pub input: PathBuf,
    /// Build the complex from the walls stored in the .hexex file (a saved
    /// complex, as written by `complex -o OUT.hexex`) instead of running the fire.
    #[arg(long)]
    pub input_walls: bool,
    /// For a parametrization: the most tets a fire may refine the mesh to.
    #[arg(long, value_name = "N", default_value_t = 4_000_000)]
    pub max_tets: usize,
    #[command(flatten)]
    pub sanitize: SanitizeFlags,
}

impl InputArgs {
    /// Run the pipeline, with the base complex when asked; for a hex mesh,
    /// with no block meeting itself.
    pub fn run(&self, base_complex: bool, hexmesh: bool) -> Result<Complexes, Error> {
        let options = Options {
            base_complex,
            split_self_adjacent: hexmesh,
            input_walls: self.input_walls,
            max_tets: self.max_tets,
            ..Options::default()
        };
        let input = Input::read(&self.input, &self.sanitize.read_options())?;
        super::print_notes(&self.input, input.notes());
        let c = run(&input, &options)?;
        crate::progress::end_stage();
        Ok(c)
    }

    /// The geometry of one complex of `c`; the base complexes must have
    /// been computed.
    pub fn geometry(&self, c: &Complexes, which: Which) -> Result<Geometry, Error> {
        let complex = c.get(which).ok_or_else(|| Error::Limit {
            path: self.input.clone(),
            fire: "base-complex fire",
            max_tets: self.max_tets,
        })?;
        Ok(Geometry::of(&complex))
    }
}

/// Arguments of `brushfire render`.
#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The picture to write (PNG).
    #[arg(short, long, value_name = "PICTURE.png")]
    pub output: PathBuf,
    /// Push blocks apart: each moves by F times the vector from the model's
    /// centre to its own.
    #[arg(long, value_name = "F", default_value = "0", value_parser = parse_factor)]
    pub exploded: f64,
    /// Camera azimuth about z and elevation, in degrees.
    #[arg(long, value_name = "AZ,EL", default_value = "35,25", value_parser = parse_view)]
    pub view: View,
    /// Picture size in pixels.
    #[arg(long, value_name = "WxH", default_value = "1024x768", value_parser = parse_size)]
    pub size: (u32, u32),
    /// What to show.
    #[arg(long, value_enum, default_value = "blocks")]
    pub show: ShowArg,
    /// Which complex to draw.
    #[arg(long, value_enum, default_value = "mc")]
    pub complex: ComplexArg,
    /// Draw the base complex and the motorcycle complex next to each other,
    /// each with its block count (with --hexmesh: the MC⁺ and its hex mesh).
    #[arg(long)]
    pub side_by_side: bool,
    /// Draw the hex mesh made from the MC⁺ (as `hexmesh`): blocks coloured,
    /// hex edges drawn.
    #[arg(long)]
    pub hexmesh: bool,
    #[command(flatten)]
    pub sizing: SizingFlags,
}

/// An explosion factor: a number from 0 to 100.
pub fn parse_factor(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| (0.0..=100.0).contains(v))
        .ok_or_else(|| format!("expected a factor from 0 to 100, found `{s}`"))
}

/// `AZ,EL` in degrees.
fn parse_view(s: &str) -> Result<View, String> {
    let (a, e) = s.split_once(',').ok_or("expected AZ,EL, e.g. 35,25")?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("not a number of degrees: `{t}`"))
    };
    Ok(View {
        azimuth: num(a)?,
        elevation: num(e)?.clamp(-89.0, 89.0),
    })
}

/// `WxH` in pixels, each within 16..=4096.
fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or("expected WxH, e.g. 1024x768")?;
    let num = |t: &str| {
        t.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (16..=4096).contains(v))
            .ok_or_else(|| format!("not a size in pixels (16 to 4096): `{t}`"))
    };
    Ok((num(w)?, num(h)?))
}

/// The caption of a complex: its name and block count.
pub fn caption(name: &str, blocks: usize) -> String {
    format!("{name}: {blocks} blocks")
}

/// Render the complex of one input and write the PNG.
pub fn render(args: &RenderArgs) -> Result<ExitCode, Failure> {
    let output = Output {
        option: "-o",
        path: &args.output,
        extensions: &["png"],
    };
    outputs::check(&[&args.input.input], &[output])?;
    let which = args.complex.which();
    let base =
        !args.hexmesh && (args.side_by_side || matches!(which, Which::Bc | Which::BcReduced));
    let c = args.input.run(base, args.hexmesh)?;
    let style = Style {
        show: match args.show {
            ShowArg::Blocks => Show::Blocks,
            ShowArg::Walls => Show::Walls,
            ShowArg::Arcs => Show::Arcs,
            ShowArg::Singularities => Show::Singularities,
            ShowArg::Distance => Show::Distance,
        },
        explode: args.exploded,
        view: args.view,
        width: args.size.0,
        height: args.size.1,
    };
    let start = Instant::now();
    let image = if args.hexmesh {
        let made = c.hex_mesh(&args.sizing.options())?;
        let hexes = Geometry::of_hex_mesh(&made.mesh)?;
        if args.side_by_side {
            let mc = args.input.geometry(&c, Which::McPlus)?;
            render::side_by_side(
                &[
                    Panel {
                        geometry: &mc,
                        caption: caption("MC⁺", mc.block_count()),
                    },
                    Panel {
                        geometry: &hexes,
                        caption: format!("hex mesh: {} hexes", made.statistics.hexes),
                    },
                ],
                &style,
            )
        } else {
            render::render(&hexes, &style)
        }
    } else if args.side_by_side {
        let bc = args.input.geometry(&c, Which::Bc)?;
        let mc = args.input.geometry(&c, Which::Mc)?;
        render::side_by_side(
            &[
                Panel {
                    geometry: &bc,
                    caption: caption("BC", bc.block_count()),
                },
                Panel {
                    geometry: &mc,
                    caption: caption("MC", mc.block_count()),
                },
            ],
            &style,
        )
    } else {
        render::render(&args.input.geometry(&c, which)?, &style)
    };
    let png = image.to_png();
    let seconds = start.elapsed().as_secs_f64();
    write_file(&args.output, &png)?;
    eprintln!(
        "wrote {} ({}×{}, rendered in {seconds:.3} s)",
        args.output.display(),
        image.width,
        image.height
    );
    Ok(ExitCode::from(exit::OK))
}

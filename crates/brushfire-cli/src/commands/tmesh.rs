//! `brushfire tmesh`: a T-mesh for solid T-splines (paper Sec. 7.2), ring
//! refinement around the singular arcs of the MC⁺ or the base complex.

use std::path::PathBuf;
use std::process::ExitCode;

use brushfire::render::{self, Style};
use brushfire::{run, Conformity, Input, Options, Outputs, TMeshComplex, TMeshOptions};
use clap::{Args, ValueEnum};

use crate::exit::{self, Failure};
use crate::outputs::{self, Output};
use crate::SanitizeFlags;

/// Which complex is refined.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum TMeshComplexArg {
    /// The MC⁺ (regular-irreducible): non-conforming cuts by default.
    McPlus,
    /// The base complex: conforming cuts (sheets) by default.
    Bc,
}

/// NC or CF.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ConformityArg {
    /// Cuts stop at block boundaries.
    Nc,
    /// Cuts go on as sheets across walls.
    Cf,
}

/// Arguments of `brushfire tmesh`.
#[derive(Args)]
pub struct TMeshArgs {
    /// The input: a hex mesh (.mesh, .vtk, .ovm) or a seamless
    /// parametrization (.hexex).
    pub input: PathBuf,
    /// The T-mesh to write (.vtu: each cell a hexahedron with its block, grid
    /// position, box in the block's chart and knot intervals; or .json, exact).
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    /// Rings per wall emanating from a singular arc, at i·D/(L+1).
    #[arg(long, value_name = "L", default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=16))]
    pub layers: u32,
    /// The complex to refine.
    #[arg(long, value_enum, default_value = "mc-plus")]
    pub complex: TMeshComplexArg,
    /// Override the complex's default conformity (NC on the MC⁺, CF on the BC).
    #[arg(long, value_enum)]
    pub conformity: Option<ConformityArg>,
    /// Also write the T-mesh as exact JSON here.
    #[arg(long, value_name = "TMESH.json")]
    pub json: Option<PathBuf>,
    /// Also draw it (PNG): the blocks with the cells' edges on their faces.
    #[arg(long, value_name = "PIC.png")]
    pub png: Option<PathBuf>,
    /// The picture's explosion factor: each block moves by this times the
    /// vector from the model's centre to its own.
    #[arg(long, value_name = "F", default_value_t = 0.0, value_parser = super::parse_factor)]
    pub exploded: f64,
    /// Also print +X for all four variants (NC and CF on the MC⁺ and on the BC).
    #[arg(long)]
    pub variants: bool,
    /// For a parametrization: the most tets a fire may refine the mesh to.
    #[arg(long, value_name = "N", default_value_t = 4_000_000)]
    pub max_tets: usize,
    #[command(flatten)]
    pub sanitize: SanitizeFlags,
}

fn conformity(c: ConformityArg) -> Conformity {
    match c {
        ConformityArg::Nc => Conformity::NonConforming,
        ConformityArg::Cf => Conformity::Conforming,
    }
}

/// Refine, print the counts, write what was asked for (all or nothing).
pub fn tmesh(args: &TMeshArgs) -> Result<ExitCode, Failure> {
    let mut list = vec![Output {
        option: "-o",
        path: &args.output,
        extensions: &["vtu", "json"],
    }];
    if let Some(json) = &args.json {
        list.push(Output {
            option: "--json",
            path: json,
            extensions: &["json"],
        });
    }
    if let Some(png) = &args.png {
        list.push(Output {
            option: "--png",
            path: png,
            extensions: &["png"],
        });
    }
    outputs::check(&[&args.input], &list)?;
    let complex = match args.complex {
        TMeshComplexArg::McPlus => TMeshComplex::McPlus,
        TMeshComplexArg::Bc => TMeshComplex::Bc,
    };
    let options = Options {
        base_complex: args.variants || complex == TMeshComplex::Bc,
        max_tets: args.max_tets,
        ..Options::default()
    };
    let input = Input::read(&args.input, &args.sanitize.read_options())?;
    super::print_notes(&args.input, input.notes());
    let c = run(&input, &options)?;
    let tmesh_options = TMeshOptions {
        layers: args.layers,
        complex,
        conformity: args.conformity.map(conformity),
        ..TMeshOptions::default()
    };
    let t = c.t_mesh(&tmesh_options)?;
    let s = t.statistics();
    println!("complex  conformity  L  blocks  cells  +X  ring-arcs  ring-walls");
    println!(
        "{}  {}  {}  {}  {}  {}  {}  {}",
        s.complex.name(),
        conformity_name(s.conformity),
        s.layers,
        s.blocks,
        s.cells,
        s.added,
        s.ring_arcs,
        s.ring_walls
    );
    if args.variants {
        let mut added = Vec::new();
        for (k, cf) in [
            (TMeshComplex::McPlus, Conformity::NonConforming),
            (TMeshComplex::Bc, Conformity::Conforming),
            (TMeshComplex::Bc, Conformity::NonConforming),
            (TMeshComplex::McPlus, Conformity::Conforming),
        ] {
            let o = TMeshOptions {
                complex: k,
                conformity: Some(cf),
                ..tmesh_options.clone()
            };
            added.push(c.t_mesh(&o)?.statistics().added);
        }
        let factor = added[1] as f64 / added[0].max(1) as f64;
        println!("+MC (NC on MC⁺)  +BC (CF on BC)  +BC/+MC  NC on BC  CF on MC⁺");
        println!(
            "{}  {}  {:.2}  {}  {}",
            added[0], added[1], factor, added[2], added[3]
        );
    }
    let picture = match &args.png {
        Some(_) => {
            let style = Style {
                explode: args.exploded,
                ..Style::default()
            };
            Some(render::render(&c.t_mesh_geometry(&t)?, &style).to_png())
        }
        None => None,
    };
    let mut files = Outputs::new();
    files.t_mesh(&t, &args.output)?;
    if let Some(json) = &args.json {
        files.t_mesh(&t, json)?;
    }
    if let (Some(png), Some(bytes)) = (&args.png, picture) {
        files.bytes(png, bytes);
    }
    files.write()?;
    for path in std::iter::once(&args.output)
        .chain(args.json.as_ref())
        .chain(args.png.as_ref())
    {
        eprintln!("wrote {}", path.display());
    }
    Ok(ExitCode::from(exit::OK))
}

fn conformity_name(c: Conformity) -> &'static str {
    match c {
        Conformity::NonConforming => "nc",
        Conformity::Conforming => "cf",
    }
}

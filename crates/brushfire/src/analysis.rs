//! One input through the whole pipeline: load, compute, measure.

use std::path::Path;
use std::time::Instant;

use crate::complex::Complex;
use crate::error::{Error, InputError, InputErrorKind, InternalError, Location};
use crate::hex::HexMesh;
use crate::io::hexex::Numbers;
use crate::io::write::{render, render_scene, write_atomic, Format, Scene};
use crate::param::input::{ParamInput, Sanitize};
use crate::param::mesh::TetMesh;
use crate::pipeline::{Complexes, Options};
use crate::render::Geometry;
use crate::stats::Statistics;

/// A loaded input.
#[derive(Debug)]
pub enum Input {
    /// A hexahedral mesh.
    Hex(Box<HexMesh>),
    /// A tet mesh with a seamless parametrization.
    Param(Box<ParamInput>),
}

impl Input {
    /// Notes about the input worth telling the user.
    pub fn notes(&self) -> &[String] {
        match self {
            Input::Hex(m) => &m.notes,
            Input::Param(p) => &p.notes,
        }
    }
}

/// True when `path` names a `.hexex` parametrization.
pub fn is_param(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("hexex"))
}

/// Load an input file, choosing the reader by extension (a parametrization
/// that is not exactly seamless is sanitized).
pub fn load(path: &Path) -> Result<Input, Error> {
    Ok(load_with(path, Sanitize::Auto)?.0)
}

/// Load an input file, sanitizing a parametrization as `when` says; with the
/// seconds sanitization took, if it ran.
pub fn load_with(path: &Path, when: Sanitize) -> Result<(Input, Option<f64>), Error> {
    if is_param(path) {
        let (input, report) = crate::param::input::read_with(path, when)?;
        return Ok((Input::Param(Box::new(input)), report.map(|r| r.seconds)));
    }
    let raw = crate::io::read_hex_mesh(path)?;
    Ok((Input::Hex(Box::new(HexMesh::build(raw)?)), None))
}

/// The refined tet meshes a param run leaves: the motorcycle complexes'
/// and the base complex's.
#[derive(Debug)]
pub struct Refined {
    /// The mesh of the raw complex, MC⁺ and MC.
    pub mc: TetMesh,
    /// The mesh of the base complex and BC⁻, when computed.
    pub bc: Option<TetMesh>,
}

/// An input with its complexes and statistics.
#[derive(Debug)]
pub struct Analysis {
    /// The input.
    pub input: Input,
    /// For parametrizations, the refined meshes the complexes live on.
    pub refined: Option<Refined>,
    /// Its complexes.
    pub complexes: Complexes,
    /// Its statistics.
    pub statistics: Statistics,
}

/// The mesh a complex lives on: the input hex mesh, or a refined tet mesh.
#[derive(Clone, Copy, Debug)]
pub enum MeshOf<'a> {
    /// A hex mesh.
    Hex(&'a HexMesh),
    /// A (refined) tet mesh.
    Tet(&'a TetMesh),
}

/// Which complex to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// The raw motorcycle complex.
    Raw,
    /// MC⁺.
    McPlus,
    /// MC.
    Mc,
    /// The base complex.
    Bc,
    /// BC⁻.
    BcReduced,
}

impl Analysis {
    /// Write one of the complexes to `path` (format by extension: `.vtu`,
    /// `.vtk`, `.mesh`, and for parametrizations `.hexex` with the walls,
    /// its parameters written as `numbers` say).
    pub fn write(&self, which: Which, path: &Path, numbers: Numbers) -> Result<(), Error> {
        write_atomic(path, self.text(which, path, numbers)?.as_bytes())
    }

    /// The text [`Analysis::write`] writes to `path`.
    pub fn text(&self, which: Which, path: &Path, numbers: Numbers) -> Result<String, Error> {
        let complex = self.complex(which)?;
        match self.mesh(which)? {
            MeshOf::Hex(mesh) => Ok(render(mesh, complex, Format::of(path)?)),
            MeshOf::Tet(mesh) => {
                if let (Input::Param(input), true) = (&self.input, is_param(path)) {
                    Ok(crate::param::output::hexex_text(
                        mesh, complex, input, numbers,
                    ))
                } else {
                    Ok(render(mesh, complex, Format::of(path)?))
                }
            }
        }
    }

    /// Write one of the complexes to `path` (`.vtu`, `.vtk`, `.mesh`) in an
    /// exploded view: each block moved by `factor` times the vector from the
    /// model's centre to its own.
    pub fn write_exploded(&self, which: Which, path: &Path, factor: f64) -> Result<(), Error> {
        write_atomic(path, self.exploded_text(which, path, factor)?.as_bytes())
    }

    /// The text [`Analysis::write_exploded`] writes to `path`.
    pub fn exploded_text(&self, which: Which, path: &Path, factor: f64) -> Result<String, Error> {
        let complex = self.complex(which)?;
        let format = Format::of(path)?;
        Ok(match self.mesh(which)? {
            MeshOf::Hex(mesh) => render_scene(&Scene::exploded(mesh, complex, factor), format),
            MeshOf::Tet(mesh) => render_scene(&Scene::exploded(mesh, complex, factor), format),
        })
    }

    /// One of the complexes; the base complexes only when computed.
    pub fn complex(&self, which: Which) -> Result<&Complex, Error> {
        let c = &self.complexes;
        match which {
            Which::Raw => Some(&c.raw),
            Which::McPlus => Some(&c.mc_plus),
            Which::Mc => Some(&c.mc),
            Which::Bc => c.bc.as_ref(),
            Which::BcReduced => c.bc_reduced.as_ref(),
        }
        .ok_or_else(|| InternalError::new("output", "the base complex was not computed").into())
    }

    /// The mesh a complex lives on.
    pub fn mesh(&self, which: Which) -> Result<MeshOf<'_>, Error> {
        match (&self.input, &self.refined) {
            (Input::Hex(mesh), _) => Ok(MeshOf::Hex(mesh)),
            (Input::Param(_), Some(refined)) => Ok(MeshOf::Tet(match which {
                Which::Bc | Which::BcReduced => refined.bc.as_ref().unwrap_or(&refined.mc),
                _ => &refined.mc,
            })),
            (Input::Param(_), None) => {
                Err(InternalError::new("output", "the refined mesh is missing").into())
            }
        }
    }

    /// One of the complexes flattened for pictures.
    pub fn geometry(&self, which: Which) -> Result<Geometry, Error> {
        let complex = self.complex(which)?;
        Ok(match self.mesh(which)? {
            MeshOf::Hex(mesh) => Geometry::new(mesh, complex),
            MeshOf::Tet(mesh) => Geometry::new(mesh, complex),
        })
    }
}

/// Run `path` through the pipeline.
pub fn analyze(path: &Path, options: &Options) -> Result<Analysis, Error> {
    let start = Instant::now();
    let (input, sanitize) = load_with(path, options.sanitize)?;
    let read = start.elapsed().as_secs_f64() - sanitize.unwrap_or(0.0);
    let name = path.display().to_string();
    match input {
        Input::Hex(mesh) => {
            let c = crate::hex::run(&mesh, options)?;
            let s = Statistics::of(
                &name,
                mesh.as_ref(),
                &c,
                read,
                start.elapsed().as_secs_f64(),
            );
            Ok(Analysis {
                input: Input::Hex(mesh),
                refined: None,
                complexes: c,
                statistics: s,
            })
        }
        Input::Param(input) => {
            if options.input_walls && input.walls.is_none() {
                return Err(InputError::new(
                    path,
                    Location::File,
                    InputErrorKind::Unsupported("--input-walls: the file lists no walls".into()),
                )
                .into());
            }
            let run = crate::param::pipeline::run(&input, options)?;
            let mut s = Statistics::of(
                &name,
                &input.mesh,
                &run.complexes,
                read,
                start.elapsed().as_secs_f64(),
            );
            s.tets = Some(input.mesh.tet_count());
            s.tets_after_trace = Some(run.mesh.tet_count());
            s.tet_splits = Some(run.edge_splits);
            s.features = Some(input.feature_count());
            s.seconds.sanitize = Some(sanitize.unwrap_or(0.0));
            s.sanitized = Some(sanitize.is_some());
            s.warnings = run.warnings.clone();
            Ok(Analysis {
                input: Input::Param(input),
                refined: Some(Refined {
                    mc: run.mesh,
                    bc: run.bc_mesh,
                }),
                complexes: run.complexes,
                statistics: s,
            })
        }
    }
}

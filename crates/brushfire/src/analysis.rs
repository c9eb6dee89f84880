//! One input through the whole pipeline: load, compute, measure.

use std::path::Path;
use std::time::Instant;

use crate::error::Error;
use crate::hex::HexMesh;
use crate::io::write::write_complex;
use crate::pipeline::{Complexes, Options};
use crate::stats::Statistics;

/// A loaded input.
#[derive(Debug)]
pub enum Input {
    /// A hexahedral mesh.
    Hex(HexMesh),
}

impl Input {
    /// Notes about the input worth telling the user.
    pub fn notes(&self) -> &[String] {
        match self {
            Input::Hex(m) => &m.notes,
        }
    }
}

/// Load an input file, choosing the reader by extension.
pub fn load(path: &Path) -> Result<Input, Error> {
    let raw = crate::io::read_hex_mesh(path)?;
    Ok(Input::Hex(HexMesh::build(raw)?))
}

/// An input with its complexes and statistics.
#[derive(Debug)]
pub struct Analysis {
    /// The input.
    pub input: Input,
    /// Its complexes.
    pub complexes: Complexes,
    /// Its statistics.
    pub statistics: Statistics,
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
    /// Write one of the complexes to `path` (format by extension).
    pub fn write(&self, which: Which, path: &Path) -> Result<(), Error> {
        let c = &self.complexes;
        let complex = match which {
            Which::Raw => Some(&c.raw),
            Which::McPlus => Some(&c.mc_plus),
            Which::Mc => Some(&c.mc),
            Which::Bc => c.bc.as_ref(),
            Which::BcReduced => c.bc_reduced.as_ref(),
        }
        .ok_or_else(|| {
            Error::Internal(crate::error::InternalError::new(
                "output",
                "the base complex was not computed",
            ))
        })?;
        match &self.input {
            Input::Hex(mesh) => write_complex(mesh, complex, path),
        }
    }
}

/// Run `path` through the pipeline.
pub fn analyze(path: &Path, options: &Options) -> Result<Analysis, Error> {
    let start = Instant::now();
    let input = load(path)?;
    let read = start.elapsed().as_secs_f64();
    let name = path.display().to_string();
    let (complexes, statistics) = match &input {
        Input::Hex(mesh) => {
            let c = crate::hex::run(mesh, options)?;
            let s = Statistics::of(&name, mesh, &c, read, start.elapsed().as_secs_f64());
            (c, s)
        }
    };
    Ok(Analysis {
        input,
        complexes,
        statistics,
    })
}

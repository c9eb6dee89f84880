//! The mesher's front door (paper Sec. 7.1): a motorcycle complex of a run
//! quantized, one integer length per arc, and its hexes extracted; and the
//! files it writes.

use std::io::Write;
use std::path::Path;

use super::output::{unsupported, Outputs, WriteOptions};
use super::run::{with_mesh, Complexes, MeshRef};
use crate::error::{InternalError, Result};
use crate::hexmesh::write::{to_string, BlockMeshFormat};
use crate::hexmesh::{
    geometry, hexmesh_of, igm_text, BlockMesh, HexMeshOptions, HexMeshResult, QuantizedComplex,
};
use crate::io::hexex::Numbers;
use crate::render::Geometry;

impl Complexes {
    /// The hex mesh of the MC⁺ (or the MC, by [`HexMeshOptions::complex`]):
    /// integer arc lengths that satisfy every wall's equation and minimize
    /// `Σ (ℓ − s·‖a‖)²` for the sizing's `s`, each block an `L_u × L_v × L_w`
    /// grid of hexes, conforming across walls and T-junctions. Every check
    /// (the lengths' equations, the counts, C1–C5) runs on the result; a
    /// failure is an [`Error::Internal`](crate::Error::Internal) naming it. Lengths that would make
    /// more than [`HexMeshOptions::max_hexes`] hexes are an
    /// [`Error::HexLimit`](crate::Error::HexLimit), before any hex is made.
    ///
    /// Compute the complexes with [`Options::split_self_adjacent`] to keep
    /// blocks from meeting themselves, as `brushfire hexmesh` does.
    ///
    /// ```
    /// use brushfire::{run, HexMeshOptions, Input, Options, ReadOptions, Sizing};
    ///
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
    /// let input = Input::read(path, &ReadOptions::default())?;
    /// let options = Options { split_self_adjacent: true, ..Options::default() };
    /// let complexes = run(&input, &options)?;
    /// let coarsest = HexMeshOptions { sizing: Sizing::Coarsest, ..HexMeshOptions::default() };
    /// let hexes = complexes.hex_mesh(&coarsest)?;
    /// // Five blocks around the singular edge; coarsest, one hex each.
    /// assert_eq!(hexes.statistics.hexes, 5);
    /// assert_eq!(hexes.statistics.quality.non_positive, 0);
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    ///
    /// [`Options::split_self_adjacent`]: crate::Options::split_self_adjacent
    pub fn hex_mesh(&self, options: &HexMeshOptions) -> Result<HexMeshResult> {
        let complex = match options.complex {
            QuantizedComplex::McPlus => self.mc_plus(),
            QuantizedComplex::Mc => self.mc(),
        };
        let tets = match complex.mesh() {
            MeshRef::Tet(t) => Some(t),
            MeshRef::Hex(_) => None,
        };
        let made = with_mesh!(complex.mesh(), m => hexmesh_of(m, tets, complex.complex(), options));
        made.map_err(|e| e.in_file(Path::new(self.input().name())))
    }
}

impl<'a> Outputs<'a> {
    /// Add a hex mesh, in the format its path's extension names: `.mesh`,
    /// `.vtk`, `.vtu` or `.ovm`, with per hex its block and grid position,
    /// per vertex whether it lies on a singular arc.
    pub fn hex_mesh(
        &mut self,
        mesh: &'a BlockMesh,
        path: impl AsRef<Path>,
    ) -> Result<&mut Outputs<'a>> {
        let path = path.as_ref();
        let format = BlockMeshFormat::of(path)?;
        let fill = move |out: &mut dyn Write| {
            let text = to_string(mesh, format).map_err(std::io::Error::other)?;
            out.write_all(text.as_bytes())
        };
        Ok(self.push(path, Box::new(fill)))
    }

    /// Add the integer-grid map ψ = σ∘φ of a hex mesh made with
    /// [`HexMeshOptions::igm`] as `.hexex`: the refined tets with their
    /// new parameters, exact (or the nearest doubles with
    /// [`WriteOptions::float`]), for any extractor to cross-check.
    pub fn integer_grid_map(
        &mut self,
        result: &'a HexMeshResult,
        path: impl AsRef<Path>,
        options: &WriteOptions,
    ) -> Result<&mut Outputs<'a>> {
        let path = path.as_ref();
        let Some(igm) = result.igm.as_ref() else {
            return Err(unsupported(path, "an integer-grid map where none was made (HexMeshOptions::igm, parametrizations only)"));
        };
        if !path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("hexex"))
        {
            return Err(unsupported(path, "integer-grid map extension (use .hexex)"));
        }
        let numbers = if options.float {
            Numbers::Float
        } else {
            Numbers::Exact
        };
        let fill = move |out: &mut dyn Write| out.write_all(igm_text(igm, numbers).as_bytes());
        Ok(self.push(path, Box::new(fill)))
    }
}

impl Geometry {
    /// Flatten a hex mesh for drawing: its blocks coloured, every hex edge
    /// a segment.
    pub fn of_hex_mesh(mesh: &BlockMesh) -> Result<Geometry> {
        geometry(mesh).map_err(|f| InternalError::new("drawing", f.to_string()).into())
    }
}

//! The T-mesh's front door (paper Sec. 7.2): a complex of a run refined
//! around its singular arcs, and the files it writes.

use std::io::Write;
use std::path::Path;

use super::output::{unsupported, Outputs};
use super::run::{with_mesh, Complexes};
use crate::error::{InternalError, Result};
use crate::io::write::Fill;
use crate::render::Geometry;
use crate::tmesh::{geometry, json, t_mesh_of, TMesh, TMeshComplex, TMeshOptions};

impl Complexes {
    /// The T-mesh of the MC⁺ or the base complex (by
    /// [`TMeshOptions::complex`]): ring refinement of depth
    /// [`TMeshOptions::layers`] around every singular arc (convex boundary
    /// edges excepted). For each wall emanating from an arc, the cuts lie
    /// at `i·D/(L+1)`, `D` the distance along the wall to the nearest arc
    /// parallel to it or far block face of the unrefined complex, exact;
    /// each cut spans its block. Non-conforming cuts stop at the block
    /// boundary; conforming ones go on as sheets. The result is checked
    /// ([`TMesh::check`]); a failure is an
    /// [`Error::Internal`](crate::Error::Internal).
    ///
    /// ```
    /// use brushfire::{generate, run, Options, TMeshComplex, TMeshOptions};
    ///
    /// // Three voxels in an L: one concave edge, three blocks around it.
    /// let options = Options { base_complex: true, ..Options::default() };
    /// let complexes = run(&generate::l_shape().input(2)?, &options)?;
    /// let one = TMeshOptions { layers: 1, ..TMeshOptions::default() };
    /// let t = complexes.t_mesh(&one)?;
    /// // Every block is cut in two across both walls at the arc: 4 cells each.
    /// assert_eq!(t.statistics().cells, 12);
    /// assert_eq!(t.statistics().added, 9);
    /// let bc = complexes.t_mesh(&TMeshOptions { complex: TMeshComplex::Bc, ..one })?;
    /// assert_eq!(bc.statistics().added, 9);
    /// # Ok::<(), brushfire::Error>(())
    /// ```
    pub fn t_mesh(&self, options: &TMeshOptions) -> Result<TMesh> {
        let file = Path::new(self.input().name());
        let complex = match options.complex {
            TMeshComplex::McPlus => self.mc_plus(),
            TMeshComplex::Bc => self.bc().ok_or_else(|| {
                InternalError::new("T-mesh", "the base complex is missing (see the warnings)")
                    .in_file(file)
            })?,
        };
        let made = with_mesh!(complex.mesh(), m => t_mesh_of(m, complex.complex(), options));
        made.map_err(|e| e.in_file(file))
    }

    /// A T-mesh made from these complexes ([`Complexes::t_mesh`]) for
    /// drawing: the blocks' surfaces with the cells' edges on them.
    pub fn t_mesh_geometry(&self, t: &TMesh) -> Result<Geometry> {
        let complex = match t.statistics().complex {
            TMeshComplex::McPlus => self.mc_plus(),
            TMeshComplex::Bc => self
                .bc()
                .ok_or_else(|| InternalError::new("T-mesh", "the base complex is missing"))?,
        };
        let made = with_mesh!(complex.mesh(), m => geometry(m, complex.complex(), t));
        Ok(made?)
    }
}

impl<'a> Outputs<'a> {
    /// Add a T-mesh, as its path's extension names: `.vtu` (each cell a
    /// hexahedron with its block, grid position, box in the block's chart
    /// and knot intervals) or `.json` (the statistics, each block's cuts
    /// and each cell's box and knot intervals, exact).
    pub fn t_mesh(&mut self, t: &'a TMesh, path: impl AsRef<Path>) -> Result<&mut Outputs<'a>> {
        let path = path.as_ref();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let fill: Fill<'a> = match ext.as_deref() {
            Some("vtu") => {
                Box::new(move |out: &mut dyn Write| out.write_all(crate::tmesh::vtu(t).as_bytes()))
            }
            Some("json") => Box::new(move |out: &mut dyn Write| {
                serde_json::to_writer_pretty(&mut *out, &json(t)).map_err(std::io::Error::other)?;
                out.write_all(b"\n")
            }),
            _ => return Err(unsupported(path, "T-mesh extension (use .vtu or .json)")),
        };
        Ok(self.push(path, fill))
    }
}

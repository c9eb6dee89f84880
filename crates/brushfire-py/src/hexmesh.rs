//! Hex meshes from a complex (paper Sec. 7.1), as numpy arrays.

use std::time::Duration;

use brushfire::{
    BlockMesh, HexMeshOptions, HexMeshResult, Options, Outputs, QuantizedComplex, Rational, Sizing,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{points_array, rows_array, vector};
use crate::errors::guarded;
use crate::input::PyInput;

/// A hex mesh made from a complex: every block an L_u × L_v × L_w grid of
/// hexes, every check run on it.
#[pyclass(name = "HexMesh", module = "brushfire", frozen)]
pub struct PyHexMesh {
    made: HexMeshResult,
}

#[pymethods]
impl PyHexMesh {
    /// Vertex positions, (n, 3) float64.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        points_array(py, &self.made.mesh.positions)
    }

    /// Hexes, (m, 8) int64 vertex indices in VTK order.
    #[getter]
    fn hexes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        rows_array(py, &self.made.mesh.hexes)
    }

    /// Per hex, its block, (m,) int64.
    #[getter]
    fn block<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(
            py,
            self.made
                .mesh
                .hex_block
                .iter()
                .map(|&b| i64::from(b))
                .collect(),
        )
    }

    /// Per hex, the integer position of its lowest corner in its block,
    /// (m, 3) int64.
    #[getter]
    fn grid<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        rows_array(py, &self.made.mesh.hex_grid)
    }

    /// Per vertex, True when it lies on a singular arc, (n,) bool.
    #[getter]
    fn singular<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(py, self.made.mesh.vertex_singular.clone())
    }

    /// What it took and what came out (a dict, the `hexmesh` object of
    /// `brushfire hexmesh --json`): scale, quantization, counts, scaled
    /// Jacobians, seconds.
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let json = serde_json::to_string(&self.made.statistics)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        py.import("json")?.call_method1("loads", (json,))
    }

    /// A meshio.Mesh with the cell data "block" and "grid" and the point
    /// data "singular" (0 or 1; needs meshio).
    fn to_meshio<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let meshio = py.import("meshio")?;
        let cell_data = PyDict::new(py);
        cell_data.set_item("block", vec![self.block(py)])?;
        cell_data.set_item("grid", vec![self.grid(py)?])?;
        let point_data = PyDict::new(py);
        // 0 or 1: meshio's VTU writer takes no booleans.
        let singular: Vec<u8> = self
            .made
            .mesh
            .vertex_singular
            .iter()
            .map(|&s| u8::from(s))
            .collect();
        point_data.set_item("singular", vector(py, singular))?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("cell_data", cell_data)?;
        kwargs.set_item("point_data", point_data)?;
        meshio.getattr("Mesh")?.call(
            (self.points(py)?, vec![("hexahedron", self.hexes(py)?)]),
            Some(&kwargs),
        )
    }

    /// Write it to path: .mesh, .vtk, .vtu or .ovm, with per hex its block
    /// and grid position, per vertex whether it is singular. The file is
    /// replaced whole or not at all.
    fn write(&self, py: Python<'_>, path: std::path::PathBuf) -> PyResult<()> {
        let mesh: &BlockMesh = &self.made.mesh;
        guarded(py, move || {
            let mut outputs = Outputs::new();
            outputs.hex_mesh(mesh, &path)?;
            outputs.write()
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "<brushfire.HexMesh: {} hexes, {} vertices, {} blocks>",
            self.made.mesh.hex_count(),
            self.made.mesh.vertex_count(),
            self.made.mesh.block_count()
        )
    }
}

/// The largest scale taken, as the command line takes it.
const MAX_SCALE: f64 = 10_000.0;

/// The sizing the keywords ask for: at most one of them.
fn sizing(scale: Option<&str>, target_hexes: Option<u64>, coarsest: bool) -> PyResult<Sizing> {
    match (scale, target_hexes, coarsest) {
        (None, None, false) => Ok(Sizing::Scale(Rational::ONE)),
        (Some(s), None, false) => {
            let bad = || {
                PyValueError::new_err(format!(
                    "scale must be a positive number up to 10000 (a decimal or n/d), not {s:?}; coarsest=True is scale 0"
                ))
            };
            let value = Rational::parse(s.trim()).map_err(|_| bad())?;
            if value <= Rational::ZERO || value.to_f64() > MAX_SCALE || s.len() > 30 {
                return Err(bad());
            }
            Ok(Sizing::Scale(value))
        }
        (None, Some(n), false) if n > 0 => Ok(Sizing::TargetHexes(n)),
        (None, None, true) => Ok(Sizing::Coarsest),
        _ => Err(PyValueError::new_err(
            "give at most one of scale, target_hexes (> 0) and coarsest",
        )),
    }
}

/// Make the hex mesh of an input's MC⁺ (or MC): see brushfire.hexmesh.
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (input, *, scale = None, target_hexes = None, coarsest = false, complex = "mc_plus", smooth = 0, solver_seconds = 60.0, max_hexes = 20_000_000, max_tets = 4_000_000))]
pub fn _hexmesh(
    py: Python<'_>,
    input: &PyInput,
    scale: Option<String>,
    target_hexes: Option<u64>,
    coarsest: bool,
    complex: &str,
    smooth: usize,
    solver_seconds: f64,
    max_hexes: u64,
    max_tets: usize,
) -> PyResult<PyHexMesh> {
    let complex = match complex {
        "mc_plus" => QuantizedComplex::McPlus,
        "mc" => QuantizedComplex::Mc,
        _ => {
            return Err(PyValueError::new_err(format!(
                "complex must be 'mc_plus' or 'mc', not {complex:?}"
            )))
        }
    };
    if !(solver_seconds.is_finite() && solver_seconds > 0.0) {
        return Err(PyValueError::new_err("solver_seconds must be positive"));
    }
    let options = HexMeshOptions {
        sizing: sizing(scale.as_deref(), target_hexes, coarsest)?,
        complex,
        smooth,
        solver_time: Duration::from_secs_f64(solver_seconds),
        igm: false,
        max_hexes,
    };
    let run_options = Options {
        split_self_adjacent: true,
        max_tets,
        ..Options::default()
    };
    let input = input.input.clone();
    // Two stages, with Ctrl-C looked at between them.
    let complexes = guarded(py, move || brushfire::run(&input, &run_options))?;
    let made = guarded(py, || complexes.hex_mesh(&options))?;
    Ok(PyHexMesh { made })
}

//! One complex of a run, with numpy arrays of its blocks and of the mesh it
//! lives on.

use std::sync::{Arc, OnceLock};

use brushfire::{Complexes, MeshComplex, Structure, Which, WriteOptions};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{flat_array, points_array, vector};
use crate::errors::{guarded, guarded_ok};
use crate::structure::{self, PyArcs, PyNodes, PyWalls};

/// The kinds `complex(kind=...)` takes, with the complex each names.
const KINDS: [(&str, Which); 5] = [
    ("mc", Which::Mc),
    ("mc_plus", Which::McPlus),
    ("raw", Which::Raw),
    ("bc", Which::Bc),
    ("bc_reduced", Which::BcReduced),
];

/// The complex `kind` names.
pub fn parse_kind(kind: &str) -> PyResult<Which> {
    KINDS
        .iter()
        .find(|(name, _)| *name == kind)
        .map(|&(_, w)| w)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "kind must be one of 'mc', 'mc_plus', 'raw', 'bc', 'bc_reduced', not {kind:?}"
            ))
        })
}

fn kind_name(which: Which) -> &'static str {
    KINDS
        .iter()
        .find(|(_, w)| *w == which)
        .map_or("mc", |(name, _)| name)
}

/// One complex of an input: its blocks, the block of every cell, the mesh
/// it lives on (a parametrization's refined tets), and the run's
/// statistics.
#[pyclass(name = "Complex", module = "brushfire", frozen)]
pub struct PyComplex {
    complexes: Arc<Complexes>,
    which: Which,
    /// Its structure, made when first asked for.
    structure: OnceLock<Structure>,
}

impl PyComplex {
    pub fn new(complexes: Arc<Complexes>, which: Which) -> PyComplex {
        PyComplex {
            complexes,
            which,
            structure: OnceLock::new(),
        }
    }

    fn get(&self) -> MeshComplex<'_> {
        self.complexes
            .get(self.which)
            .expect("checked when the complex was made")
    }

    /// Its structure: nodes, arcs, walls and blocks with their incidences.
    fn made_structure(&self, py: Python<'_>) -> PyResult<&Structure> {
        if let Some(s) = self.structure.get() {
            return Ok(s);
        }
        let complex = self.get();
        let made = guarded(py, move || complex.structure())?;
        Ok(self.structure.get_or_init(|| made))
    }
}

#[pymethods]
impl PyComplex {
    /// Which complex: "mc", "mc_plus", "raw", "bc" or "bc_reduced".
    #[getter]
    fn kind(&self) -> &'static str {
        kind_name(self.which)
    }

    /// Blocks.
    #[getter]
    fn block_count(&self) -> usize {
        self.get().complex().block_count()
    }

    /// Walls (maximal pieces of block boundary between two blocks, or on
    /// the model's boundary).
    #[getter]
    fn wall_count(&self) -> usize {
        self.get().complex().wall_count()
    }

    /// Arcs (chains of edges where walls meet, between nodes).
    #[getter]
    fn arc_count(&self) -> usize {
        self.get().complex().arc_count()
    }

    /// Nodes (where arcs meet).
    #[getter]
    fn node_count(&self) -> usize {
        self.get().complex().node_count()
    }

    /// Per cell of the mesh it lives on (see points and cells), its block:
    /// an int64 array.
    #[getter]
    fn block_of_cell<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let blocks: Vec<i64> = self
            .get()
            .complex()
            .cell_blocks()
            .map(|b| b as i64)
            .collect();
        vector(py, blocks)
    }

    /// The blocks: their dimensions along u, v, w and their cells.
    #[getter]
    fn blocks(&self, py: Python<'_>) -> PyResult<PyBlocks> {
        let complex = self.get().complex();
        let dims: Vec<[brushfire::Rational; 3]> = complex.block_dims().collect();
        let mut cells = vec![Vec::new(); dims.len()];
        for (c, b) in complex.cell_blocks().enumerate() {
            cells[b].push(c as i64);
        }
        let flat: Vec<f64> = dims.iter().flatten().map(|x| x.to_f64()).collect();
        Ok(PyBlocks {
            dims: flat_array(py, flat, 3)?.unbind(),
            dims_exact: dims
                .iter()
                .map(|d| d.clone().map(|x| x.to_string()))
                .collect(),
            cell_counts: vector(py, cells.iter().map(|c| c.len() as i64).collect()).unbind(),
            cells: cells.into_iter().map(|c| vector(py, c).unbind()).collect(),
        })
    }

    /// The nodes: positions, vertices, flags and the arcs at each.
    #[getter]
    fn nodes(&self, py: Python<'_>) -> PyResult<PyNodes> {
        structure::nodes(py, self.made_structure(py)?)
    }

    /// The arcs: each as a polyline of points, with its end nodes, exact
    /// length, valence, flags and the walls around it.
    #[getter]
    fn arcs(&self, py: Python<'_>) -> PyResult<PyArcs> {
        structure::arcs(py, self.made_structure(py)?)
    }

    /// The walls: each as polygons (its mesh facets) over points, with the
    /// blocks on its sides, flags, area, fire distance and bounding arcs.
    #[getter]
    fn walls(&self, py: Python<'_>) -> PyResult<PyWalls> {
        structure::walls(py, self.made_structure(py)?, &self.get())
    }

    /// Everything about the complex's structure as a dict: the JSON of the
    /// library's `Structure`, version `schema_version` (nodes, arcs, walls with
    /// their sides' rectangles in block charts, blocks with their faces,
    /// corner nodes, neighbours and chart transitions; exact numbers as
    /// text).
    #[getter]
    fn structure<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let json = self.made_structure(py)?.to_json();
        py.import("json")?.call_method1("loads", (json,))
    }

    /// Vertex positions of the mesh it lives on, (n, 3) float64: the
    /// input's hex mesh, or a parametrization's tets refined where walls
    /// cross them.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let arrays = self.get().mesh_arrays();
        points_array(py, &arrays.positions)
    }

    /// The cells of the mesh it lives on, (m, 8) hexes in VTK order or
    /// (m, 4) tets, int64 indices into points.
    #[getter]
    fn cells<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let arrays = self.get().mesh_arrays();
        let flat: Vec<i64> = arrays.cells.iter().map(|&v| i64::from(v)).collect();
        flat_array(py, flat, arrays.corners.max(1))
    }

    /// The run's statistics, as `brushfire complex --json` writes them (a
    /// dict: block counts of every complex computed, element counts, stage
    /// times).
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let json = self.complexes.statistics().to_json();
        py.import("json")?.call_method1("loads", (json,))
    }

    /// Run the validator on this complex: the violations it finds, as
    /// messages (empty when valid).
    fn validate(&self, py: Python<'_>) -> PyResult<Vec<String>> {
        let complex = self.get();
        let report = guarded_ok(py, || brushfire::validate(&complex))?;
        Ok(report.violations().iter().map(|v| v.to_string()).collect())
    }

    /// A meshio.Mesh of the mesh it lives on, with the cell data "block"
    /// (needs meshio).
    fn to_meshio<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let meshio = py.import("meshio")?;
        let arrays = self.get().mesh_arrays();
        let cell_type = if arrays.corners == 4 {
            "tetra"
        } else {
            "hexahedron"
        };
        let flat: Vec<i64> = arrays.cells.iter().map(|&v| i64::from(v)).collect();
        let cells = flat_array(py, flat, arrays.corners.max(1))?;
        let points = points_array(py, &arrays.positions)?;
        let cell_data = PyDict::new(py);
        cell_data.set_item("block", vec![self.block_of_cell(py)])?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("cell_data", cell_data)?;
        meshio
            .getattr("Mesh")?
            .call((points, vec![(cell_type, cells)]), Some(&kwargs))
    }

    /// Write the complex to path, the format by its extension: .vtu, .vtk,
    /// .mesh, or .hexex for a parametrization (with its walls). explode
    /// moves each block apart by that factor. The file is replaced whole or
    /// not at all.
    #[pyo3(signature = (path, explode = None, float = false))]
    fn write(
        &self,
        py: Python<'_>,
        path: std::path::PathBuf,
        explode: Option<f64>,
        float: bool,
    ) -> PyResult<()> {
        let complex = self.get();
        let options = WriteOptions { explode, float };
        guarded(py, move || brushfire::write(&complex, &path, &options))
    }

    fn __repr__(&self) -> String {
        let c = self.get().complex();
        format!(
            "<brushfire.Complex {} of {}: {} blocks, {} walls, {} arcs, {} nodes>",
            kind_name(self.which),
            self.complexes.input().name(),
            c.block_count(),
            c.wall_count(),
            c.arc_count(),
            c.node_count()
        )
    }
}

/// The blocks of a complex.
#[pyclass(name = "Blocks", module = "brushfire", frozen)]
pub struct PyBlocks {
    /// Per block, its extent along u, v, w in the parametrization, (k, 3)
    /// float64 (the nearest doubles; see dims_exact).
    #[pyo3(get)]
    dims: Py<PyAny>,
    /// Per block, its extent as exact numbers ("3/2").
    #[pyo3(get)]
    dims_exact: Vec<[String; 3]>,
    /// Per block, its number of cells, (k,) int64.
    #[pyo3(get)]
    cell_counts: Py<PyAny>,
    /// Per block, its cells (int64 arrays of cell indices, ascending).
    #[pyo3(get)]
    cells: Vec<Py<PyAny>>,
}

#[pymethods]
impl PyBlocks {
    fn __len__(&self) -> usize {
        self.dims_exact.len()
    }

    fn __repr__(&self) -> String {
        format!("<brushfire.Blocks: {}>", self.dims_exact.len())
    }
}

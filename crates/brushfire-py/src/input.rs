//! Inputs: read from a file, or made from numpy arrays; and parametrizations
//! as data (sanitized, written).

use std::sync::{Arc, Mutex};

use brushfire::error::{InputError as LibInputError, InputErrorKind, Location};
use brushfire::{Complexes, Input, Options, Parametrization, Rational, ReadOptions, Sanitize};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{points_array, rows_array};
use crate::complex::{parse_kind, PyComplex};
use crate::errors::guarded;

/// How a run was asked for: the options that change its result.
#[derive(Clone, Copy, PartialEq, Eq)]
struct RunKey {
    base_complex: bool,
    validate: bool,
    split_self_adjacent: bool,
    max_tets: usize,
}

/// A checked input: a hex mesh, or a tet mesh with an exactly seamless
/// parametrization. Make one with `read`, `from_hexes` or
/// `from_parametrization`; compute its complexes with `complex()`.
#[pyclass(name = "Input", module = "brushfire", frozen)]
pub struct PyInput {
    pub input: Input,
    /// Runs already made, reused by later `complex()` calls.
    runs: Mutex<Vec<(RunKey, Arc<Complexes>)>>,
}

impl PyInput {
    pub fn new(input: Input) -> PyInput {
        PyInput {
            input,
            runs: Mutex::new(Vec::new()),
        }
    }

    /// The complexes for `key`, computed once.
    fn complexes(&self, py: Python<'_>, key: RunKey) -> PyResult<Arc<Complexes>> {
        let found = self
            .runs
            .lock()
            .expect("not poisoned")
            .iter()
            .find(|(k, _)| {
                *k == key
                    || (k.base_complex
                        && *k
                            == RunKey {
                                base_complex: true,
                                ..key
                            })
            })
            .map(|(_, c)| c.clone());
        if let Some(c) = found {
            return Ok(c);
        }
        let options = Options {
            base_complex: key.base_complex,
            validate: key.validate,
            split_self_adjacent: key.split_self_adjacent,
            max_tets: key.max_tets,
            ..Options::default()
        };
        let input = self.input.clone();
        let complexes = Arc::new(guarded(py, move || brushfire::run(&input, &options))?);
        self.runs
            .lock()
            .expect("not poisoned")
            .push((key, complexes.clone()));
        Ok(complexes)
    }
}

#[pymethods]
impl PyInput {
    /// One complex of this input: kind is "mc" (fully reduced), "mc_plus"
    /// (walls at singularities kept), "raw", "bc" (base complex) or
    /// "bc_reduced". With validate, the validator runs on every complex the
    /// pipeline builds (a violation raises InternalError). The pipeline runs
    /// once per set of options; later calls reuse it.
    #[pyo3(signature = (kind = "mc", validate = true, split_self_adjacent = false, max_tets = 4_000_000))]
    fn complex(
        slf: Bound<'_, Self>,
        kind: &str,
        validate: bool,
        split_self_adjacent: bool,
        max_tets: usize,
    ) -> PyResult<PyComplex> {
        let py = slf.py();
        let which = parse_kind(kind)?;
        let key = RunKey {
            base_complex: matches!(which, brushfire::Which::Bc | brushfire::Which::BcReduced),
            validate,
            split_self_adjacent,
            max_tets,
        };
        let complexes = slf.get().complexes(py, key)?;
        if complexes.get(which).is_none() {
            let why = complexes.warnings().join("; ");
            return Err(crate::errors::BrushfireError::new_err(format!(
                "{}: the {kind} could not be computed: {why}",
                slf.get().input.name()
            )));
        }
        Ok(PyComplex::new(complexes, which))
    }

    /// The path it was read from ("<memory>" for arrays).
    #[getter]
    fn name(&self) -> &str {
        self.input.name()
    }

    /// True for a parametrization, false for a hex mesh.
    #[getter]
    fn is_parametrization(&self) -> bool {
        self.input.is_parametrization()
    }

    /// Cells: hexahedra, or the parametrization's tets.
    #[getter]
    fn cell_count(&self) -> usize {
        self.input.cell_count()
    }

    /// Vertices (those in cells, for a hex mesh).
    #[getter]
    fn vertex_count(&self) -> usize {
        self.input.vertex_count()
    }

    /// Singular edges.
    #[getter]
    fn singular_edge_count(&self) -> usize {
        self.input.singular_edge_count()
    }

    /// Things worth telling about the input (dropped vertices, reoriented
    /// hexes, sanitization).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.input.notes().to_vec()
    }

    /// What sanitizing did (a dict), or None when it did not run.
    #[getter]
    fn sanitized<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        self.input
            .sanitized()
            .map(|r| report_dict(py, r))
            .transpose()
    }

    fn __repr__(&self) -> String {
        let what = if self.input.is_parametrization() {
            "tets"
        } else {
            "hexes"
        };
        format!(
            "<brushfire.Input {}: {} {what}, {} vertices, {} singular edges>",
            self.input.name(),
            self.input.cell_count(),
            self.input.vertex_count(),
            self.input.singular_edge_count()
        )
    }
}

fn sanitize_option(s: &str) -> PyResult<Sanitize> {
    match s {
        "auto" => Ok(Sanitize::Auto),
        "always" => Ok(Sanitize::Always),
        "never" => Ok(Sanitize::Never),
        _ => Err(PyValueError::new_err(format!(
            "sanitize must be 'auto', 'always' or 'never', not {s:?}"
        ))),
    }
}

/// Read an input file: a hex mesh (.mesh, .vtk, .ovm) or a parametrization
/// (.hexex), sanitized as `sanitize` says ("auto": when it is not exactly
/// seamless; "always"; "never": refuse it instead).
#[pyfunction]
#[pyo3(signature = (path, sanitize = "auto"))]
pub fn read(py: Python<'_>, path: std::path::PathBuf, sanitize: &str) -> PyResult<PyInput> {
    let options = ReadOptions {
        sanitize: sanitize_option(sanitize)?,
    };
    let input = guarded(py, move || Input::read(&path, &options))?;
    Ok(PyInput::new(input))
}

/// Check that an index fits, naming the cell that holds it as the library does.
fn vertex_index(value: i64, cell: usize, count: usize) -> Result<u32, LibInputError> {
    u32::try_from(value)
        .ok()
        .filter(|&v| (v as usize) < count)
        .ok_or_else(|| {
            LibInputError::new(
                std::path::Path::new("<memory>"),
                Location::Element {
                    kind: "cell",
                    index: cell,
                },
                InputErrorKind::IndexOutOfRange {
                    index: value,
                    count,
                },
            )
        })
}

/// The points (n, 3) as positions.
fn positions(points: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; 3]>> {
    let a = points.as_array();
    if a.ncols() != 3 {
        return Err(PyValueError::new_err(format!(
            "points must have shape (n, 3), not {:?}",
            a.shape()
        )));
    }
    Ok(a.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect())
}

/// Cells (m, N) of vertex indices, each checked against `count`.
fn cells<const N: usize>(
    cells: &PyReadonlyArray2<'_, i64>,
    count: usize,
    what: &str,
) -> PyResult<Result<Vec<[u32; N]>, LibInputError>> {
    let a = cells.as_array();
    if a.ncols() != N {
        return Err(PyValueError::new_err(format!(
            "{what} must have shape (m, {N}), not {:?}",
            a.shape()
        )));
    }
    let mut out = Vec::with_capacity(a.nrows());
    for (c, row) in a.rows().into_iter().enumerate() {
        let mut cell = [0u32; N];
        for (k, &v) in row.iter().enumerate() {
            match vertex_index(v, c, count) {
                Ok(v) => cell[k] = v,
                Err(e) => return Ok(Err(e)),
            }
        }
        out.push(cell);
    }
    Ok(Ok(out))
}

/// A hex mesh from arrays: points (n, 3) float64 and hexes (m, 8) integer
/// vertex indices in VTK order (0-3 the bottom face, 4-7 the top, 4 above
/// 0; either orientation).
#[pyfunction]
pub fn _from_hexes(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    hexes: PyReadonlyArray2<'_, i64>,
) -> PyResult<PyInput> {
    let vertices = positions(&points)?;
    let hexes = cells::<8>(&hexes, vertices.len(), "hexes")?;
    let input = guarded(py, move || Input::from_hexes(vertices, hexes?))?;
    Ok(PyInput::new(input))
}

/// Parameters from doubles (m, 4, 3), each exactly the double's value.
fn params_from_f64(params: &PyReadonlyArray3<'_, f64>) -> PyResult<Vec<[[Rational; 3]; 4]>> {
    let a = params.as_array();
    let mut out = Vec::with_capacity(a.shape()[0]);
    for t in 0..a.shape()[0] {
        let mut corners: [[Rational; 3]; 4] = Default::default();
        for (k, corner) in corners.iter_mut().enumerate() {
            for (x, value) in corner.iter_mut().enumerate() {
                let f = a[[t, k, x]];
                *value = Rational::from_f64(f).ok_or_else(|| {
                    PyValueError::new_err(format!("params[{t}, {k}, {x}] = {f} is not finite"))
                })?;
            }
        }
        out.push(corners);
    }
    Ok(out)
}

/// Parameters from exact numbers as text, 12 per tet (m·12 of them).
fn params_from_text(text: &[String]) -> PyResult<Vec<[[Rational; 3]; 4]>> {
    let mut out = Vec::with_capacity(text.len() / 12);
    for (t, chunk) in text.chunks(12).enumerate() {
        let mut corners: [[Rational; 3]; 4] = Default::default();
        for (i, s) in chunk.iter().enumerate() {
            corners[i / 3][i % 3] = Rational::parse(s.trim()).map_err(|e| {
                PyValueError::new_err(format!(
                    "params[{t}, {}, {}] = {s:?} is no exact number: {e}",
                    i / 3,
                    i % 3
                ))
            })?;
        }
        out.push(corners);
    }
    Ok(out)
}

/// A parametrization from arrays (see brushfire.from_parametrization): the
/// parameters as doubles (m, 4, 3), or as `exact`, 12 texts per tet.
#[pyfunction]
#[pyo3(signature = (points, tets, params = None, exact = None, sanitize = "auto"))]
pub fn _parametrization(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    tets: PyReadonlyArray2<'_, i64>,
    params: Option<PyReadonlyArray3<'_, f64>>,
    exact: Option<Vec<String>>,
    sanitize: &str,
) -> PyResult<PyParametrization> {
    let when = sanitize_option(sanitize)?;
    let vertices = positions(&points)?;
    let tets = cells::<4>(&tets, vertices.len(), "tets")?;
    let params = match (params, exact) {
        (Some(p), None) => {
            let shape = p.as_array().shape().to_vec();
            if shape[1..] != [4, 3] {
                return Err(PyValueError::new_err(format!(
                    "params must have shape (m, 4, 3), not {shape:?}"
                )));
            }
            params_from_f64(&p)?
        }
        (None, Some(text)) => {
            if text.len() != 12 * tets.as_ref().map_or(0, Vec::len) && tets.is_ok() {
                return Err(PyValueError::new_err(format!(
                    "params hold {} exact numbers; (m, 4, 3) for m tets is 12 per tet",
                    text.len()
                )));
            }
            params_from_text(&text)?
        }
        _ => return Err(PyValueError::new_err("give params or exact, not both")),
    };
    let tets = match tets {
        Ok(t) => t,
        Err(e) => return Err(crate::errors::to_py(py, e.into())),
    };
    if params.len() != tets.len() {
        return Err(PyValueError::new_err(format!(
            "params hold {} tets' parameters for {} tets",
            params.len(),
            tets.len()
        )));
    }
    Ok(PyParametrization {
        data: Parametrization::new(vertices, tets, params),
        report: None,
        sanitize: when,
    })
}

/// A tet mesh with a parametrization, as data: not yet checked. From
/// `brushfire.sanitize`, or made by `from_parametrization` on its way.
#[pyclass(name = "Parametrization", module = "brushfire", frozen)]
pub struct PyParametrization {
    data: Parametrization,
    report: Option<brushfire::SanitizeReport>,
    sanitize: Sanitize,
}

#[pymethods]
impl PyParametrization {
    /// Vertex positions, (n, 3) float64.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        points_array(py, &self.data.positions)
    }

    /// Tets, (m, 4) int64 vertex indices.
    #[getter]
    fn tets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        rows_array(py, &self.data.tets)
    }

    /// The parameters, (m, 4, 3) float64: the nearest doubles to the exact
    /// values (see params_exact).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let flat: Vec<f64> = self
            .data
            .params
            .iter()
            .flat_map(|t| t.iter().flat_map(|c| c.iter().map(Rational::to_f64)))
            .collect();
        let n = self.data.params.len();
        Ok(PyArray1::from_vec(py, flat).reshape([n, 4, 3])?.into_any())
    }

    /// The parameters as exact numbers, a nested list (m, 4, 3) of texts
    /// ("3/4", "-2"), each the exact rational value.
    #[getter]
    fn params_exact(&self) -> Vec<[[String; 3]; 4]> {
        self.data
            .params
            .iter()
            .map(|t| t.clone().map(|c| c.map(|x| x.to_string())))
            .collect()
    }

    /// What sanitizing did (a dict), when this came from brushfire.sanitize.
    #[getter]
    fn report<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        self.report.as_ref().map(|r| report_dict(py, r)).transpose()
    }

    /// Check it (sanitizing as asked when it was made) and make it an Input.
    fn to_input(&self, py: Python<'_>) -> PyResult<PyInput> {
        let data = self.data.clone();
        let options = ReadOptions {
            sanitize: self.sanitize,
        };
        let input = guarded(py, move || Input::from_parametrization(data, &options))?;
        Ok(PyInput::new(input))
    }

    /// Write it as .hexex: exact rationals, or with float=True the nearest
    /// doubles. The file is replaced whole or not at all.
    #[pyo3(signature = (path, float = false))]
    fn write(&self, py: Python<'_>, path: std::path::PathBuf, float: bool) -> PyResult<()> {
        let options = brushfire::WriteOptions {
            float,
            ..Default::default()
        };
        guarded(py, || self_write(&self.data, &path, &options))
    }

    fn __repr__(&self) -> String {
        format!(
            "<brushfire.Parametrization: {} tets, {} vertices{}>",
            self.data.tets.len(),
            self.data.positions.len(),
            if self.report.is_some() {
                ", sanitized"
            } else {
                ""
            }
        )
    }
}

fn self_write(
    data: &Parametrization,
    path: &std::path::Path,
    options: &brushfire::WriteOptions,
) -> brushfire::Result<()> {
    data.write(path, options)
}

fn report_dict<'py>(py: Python<'py>, r: &brushfire::SanitizeReport) -> PyResult<Bound<'py, PyAny>> {
    let d = pyo3::types::PyDict::new(py);
    d.set_item("max_change", r.max_change)?;
    d.set_item("cut_sheets", r.cut_sheets)?;
    d.set_item("align_sheets", r.align_sheets)?;
    d.set_item("core_rank", r.core_rank)?;
    d.set_item("seconds", r.seconds)?;
    Ok(d.into_any())
}

/// Make a nearly seamless parametrization exactly seamless and aligned
/// (paper Sec. 6): from a .hexex path or a Parametrization.
#[pyfunction]
pub fn _sanitize(py: Python<'_>, source: &Bound<'_, PyAny>) -> PyResult<PyParametrization> {
    let data = if let Ok(p) = source.cast::<PyParametrization>() {
        p.get().data.clone()
    } else {
        let path: std::path::PathBuf = source.extract()?;
        guarded(py, move || Parametrization::read(&path))?
    };
    let (data, report) = guarded(py, move || data.sanitize())?;
    Ok(PyParametrization {
        data,
        report: Some(report),
        sanitize: Sanitize::Never,
    })
}

/// One of the models `brushfire demo` generates: "bracket" (a stepped
/// bracket of voxels with concave edges and a tunnel), "wedges-5" (five
/// wedges around a singular edge of valence 5) or "torus-12-1" (a twisted
/// solid torus), refined as the demo refines it; with parametrization=True
/// the wedges as the demo's exactly seamless tet mesh instead.
#[pyfunction]
#[pyo3(signature = (name, parametrization = false))]
pub fn demo_model(py: Python<'_>, name: &str, parametrization: bool) -> PyResult<PyInput> {
    use brushfire::generate;
    let (layout, refine) = match name {
        "bracket" => (generate::bracket(), 3),
        "wedges-5" if parametrization => (generate::wedges(5, 1), 2),
        "wedges-5" => (generate::wedges(5, 2), 3),
        "torus-12-1" => (generate::torus(12, 1), 2),
        _ => {
            return Err(PyValueError::new_err(format!(
                "name must be 'bracket', 'wedges-5' or 'torus-12-1', not {name:?}"
            )))
        }
    };
    if parametrization && name != "wedges-5" {
        return Err(PyValueError::new_err(
            "the demo's parametrization is of 'wedges-5'",
        ));
    }
    let input = guarded(py, move || {
        if parametrization {
            let tets = layout.parametrization(refine)?;
            Input::from_parametrization(tets, &ReadOptions::default())
        } else {
            layout.input(refine)
        }
    })?;
    Ok(PyInput::new(input))
}

//! Python bindings of brushfire (`import brushfire`): inputs from files or
//! numpy arrays, complexes and hex meshes back as numpy arrays. The Rust
//! library is the only implementation; this crate converts and calls its
//! public API, releasing the GIL during the work and turning every error
//! and panic into a Python exception. The package `python/brushfire` wraps
//! this module (`brushfire._brushfire`) with the argument conversions that
//! are easier in Python, the type stubs and the docstrings.

mod arrays;
mod complex;
mod errors;
mod hexmesh;
mod input;
mod structure;

use pyo3::prelude::*;

#[pymodule]
fn _brushfire(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("BrushfireError", py.get_type::<errors::BrushfireError>())?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("InternalError", py.get_type::<errors::InternalError>())?;
    m.add("LimitError", py.get_type::<errors::LimitError>())?;
    m.add_class::<input::PyInput>()?;
    m.add_class::<input::PyParametrization>()?;
    m.add_class::<complex::PyComplex>()?;
    m.add_class::<complex::PyBlocks>()?;
    m.add_class::<hexmesh::PyHexMesh>()?;
    m.add_class::<structure::PyNodes>()?;
    m.add_class::<structure::PyArcs>()?;
    m.add_class::<structure::PyWalls>()?;
    m.add_function(wrap_pyfunction!(input::read, m)?)?;
    m.add_function(wrap_pyfunction!(input::_from_hexes, m)?)?;
    m.add_function(wrap_pyfunction!(input::_parametrization, m)?)?;
    m.add_function(wrap_pyfunction!(input::_sanitize, m)?)?;
    m.add_function(wrap_pyfunction!(input::demo_model, m)?)?;
    m.add_function(wrap_pyfunction!(hexmesh::_hexmesh, m)?)?;
    m.add_function(wrap_pyfunction!(errors::_panic_inside_guard, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}

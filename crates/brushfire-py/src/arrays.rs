//! Rust vectors as numpy arrays.

use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;

/// Positions as an (n, 3) float64 array.
pub fn points_array<'py>(py: Python<'py>, points: &[[f64; 3]]) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = points.iter().flatten().copied().collect();
    Ok(PyArray1::from_vec(py, flat)
        .reshape([points.len(), 3])?
        .into_any())
}

/// Rows of `N` indices as an (m, N) int64 array.
pub fn rows_array<'py, const N: usize, T: Copy + Into<i64>>(
    py: Python<'py>,
    rows: &[[T; N]],
) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<i64> = rows.iter().flatten().map(|&v| v.into()).collect();
    Ok(PyArray1::from_vec(py, flat)
        .reshape([rows.len(), N])?
        .into_any())
}

/// Flat values as an (m, width) array.
pub fn flat_array<'py, T: numpy::Element>(
    py: Python<'py>,
    flat: Vec<T>,
    width: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let rows = flat.len().checked_div(width).unwrap_or(0);
    Ok(PyArray1::from_vec(py, flat)
        .reshape([rows, width])?
        .into_any())
}

/// Values as a 1-D array.
pub fn vector<'py, T: numpy::Element>(py: Python<'py>, values: Vec<T>) -> Bound<'py, PyAny> {
    PyArray1::from_vec(py, values).into_any()
}

//! The library's errors as Python exceptions, and the guard every call into
//! the library runs under: the GIL released, a panic caught and turned into
//! an `InternalError`, Ctrl-C looked at when the call returns.

use std::panic::{catch_unwind, AssertUnwindSafe};

use brushfire::error::{InputError as LibInputError, Location};
use brushfire::Error;
use pyo3::exceptions::{PyException, PyOSError};
use pyo3::prelude::*;

pyo3::create_exception!(
    brushfire,
    BrushfireError,
    PyException,
    "Any error brushfire raises of its own (input, internal, limit)."
);
pyo3::create_exception!(
    brushfire,
    InputError,
    BrushfireError,
    "The input is malformed or is not a valid mesh: `file`, `line` (1-based, or None), \
     `element` (a (kind, index) pair, or None) and `kind` (what is wrong, e.g. 'Syntax') \
     say where and what."
);
pyo3::create_exception!(
    brushfire,
    InternalError,
    BrushfireError,
    "A broken invariant or a panic inside brushfire: a bug, please report it with the input \
     (`file`, when known) and `stage`."
);
pyo3::create_exception!(
    brushfire,
    LimitError,
    BrushfireError,
    "A size limit was reached: too many tets for a fire (max_tets) or too many hexes \
     (max_hexes)."
);

/// Run `work` with the GIL released; a panic becomes an `InternalError`.
/// Then give Ctrl-C its chance: the stages between calls are where an
/// interrupt lands.
pub fn guarded<T: Send>(
    py: Python<'_>,
    work: impl FnOnce() -> brushfire::Result<T> + Send,
) -> PyResult<T> {
    let outcome = py.detach(|| catch_unwind(AssertUnwindSafe(work)));
    py.check_signals()?;
    match outcome {
        Ok(result) => result.map_err(|e| to_py(py, e)),
        Err(payload) => Err(panicked(py, payload.as_ref())),
    }
}

/// The same guard for work that cannot fail but may panic.
pub fn guarded_ok<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    guarded(py, move || Ok(work()))
}

fn panicked(py: Python<'_>, payload: &(dyn std::any::Any + Send)) -> PyErr {
    let message = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".to_string());
    internal(
        py,
        format!("internal error: panic: {message} (this is a bug in brushfire; please report it with the input)"),
        "panic",
        None,
    )
}

fn internal(py: Python<'_>, message: String, stage: &str, file: Option<String>) -> PyErr {
    let err = InternalError::new_err(message);
    let value = err.value(py);
    // Setting attributes on a fresh exception instance cannot fail.
    let _ = value.setattr("stage", stage);
    let _ = value.setattr("file", file);
    err
}

/// The Python exception for a library error.
pub fn to_py(py: Python<'_>, e: Error) -> PyErr {
    let message = e.to_string();
    match e {
        Error::Input(input) => input_error(py, message, &input),
        Error::Internal(internal_error) => internal(
            py,
            message,
            internal_error.stage,
            internal_error
                .file
                .as_ref()
                .map(|f| f.display().to_string()),
        ),
        Error::Io { path, source } => match source.raw_os_error() {
            Some(code) => PyOSError::new_err((code, message, path.display().to_string())),
            None => PyOSError::new_err(message),
        },
        Error::Limit { .. } | Error::HexLimit { .. } | Error::TMeshLimit { .. } => {
            LimitError::new_err(message)
        }
    }
}

fn input_error(py: Python<'_>, message: String, e: &LibInputError) -> PyErr {
    let err = InputError::new_err(message);
    let value = err.value(py);
    let (line, element) = match &e.location {
        Location::Line(l) => (Some(*l), None),
        Location::Element { kind, index } => (None, Some((kind.to_string(), *index))),
        _ => (None, None),
    };
    let _ = value.setattr("file", e.file.display().to_string());
    let _ = value.setattr("line", line);
    let _ = value.setattr("element", element);
    let _ = value.setattr("kind", kind_name(&e.kind));
    err
}

/// The variant's name of an input error's kind (`Syntax`, `NonManifoldEdge`, …).
fn kind_name(kind: &brushfire::error::InputErrorKind) -> String {
    let debug = format!("{kind:?}");
    debug
        .split(|c: char| !c.is_alphanumeric())
        .next()
        .unwrap_or_default()
        .to_string()
}

/// A test hook: a panic inside the guard must come out as `InternalError`.
#[pyfunction]
pub fn _panic_inside_guard(py: Python<'_>) -> PyResult<()> {
    guarded_ok(py, || panic!("raised on purpose by _panic_inside_guard"))
}

//! Writers for a complex over its cell mesh: `.vtu` (ParaView), legacy VTK
//! 3.0 and MEDIT `.mesh`. Files are written to a temporary name and renamed
//! into place, so a failed write never leaves half a file.

mod medit;
mod scene;
mod vtk;
mod vtu;

use std::io::Write;
use std::path::Path;

use crate::cells::CellMesh;
use crate::complex::Complex;
use crate::error::{Error, InputError, InputErrorKind, Location};

pub use scene::Scene;

/// Write `bytes` to `path` atomically (temporary file, then rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    let result = std::fs::File::create(&tmp)
        .and_then(|mut f| {
            f.write_all(bytes)?;
            f.sync_all()
        })
        .and_then(|()| std::fs::rename(&tmp, path));
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::io(path, e));
    }
    Ok(())
}

/// The output formats, by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// VTK XML unstructured grid (`.vtu`).
    Vtu,
    /// Legacy VTK 3.0 ASCII (`.vtk`).
    Vtk,
    /// MEDIT ASCII (`.mesh`).
    Medit,
}

impl Format {
    /// The format named by `path`'s extension.
    pub fn of(path: &Path) -> Result<Format, Error> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("vtu") => Ok(Format::Vtu),
            Some("vtk") => Ok(Format::Vtk),
            Some("mesh") => Ok(Format::Medit),
            _ => Err(Error::Input(InputError::new(
                path,
                Location::File,
                InputErrorKind::Unsupported("output extension (use .vtu, .vtk or .mesh)".into()),
            ))),
        }
    }
}

/// Render `complex` over `mesh` in `format`.
pub fn render<M: CellMesh>(mesh: &M, complex: &Complex, format: Format) -> String {
    render_scene(&Scene::new(mesh, complex), format)
}

/// Render a scene in `format`.
pub fn render_scene(scene: &Scene, format: Format) -> String {
    match format {
        Format::Vtu => vtu::render(scene),
        Format::Vtk => vtk::render(scene),
        Format::Medit => medit::render(scene),
    }
}

/// Write `complex` over `mesh` to `path`, in the format its extension names.
pub fn write_complex<M: CellMesh>(mesh: &M, complex: &Complex, path: &Path) -> Result<(), Error> {
    let format = Format::of(path)?;
    write_atomic(path, render(mesh, complex, format).as_bytes())
}

/// Write `complex` over `mesh` to `path` exploded by `factor` (see
/// [`Scene::exploded`]), in the format its extension names.
pub fn write_exploded<M: CellMesh>(
    mesh: &M,
    complex: &Complex,
    factor: f64,
    path: &Path,
) -> Result<(), Error> {
    let format = Format::of(path)?;
    let scene = Scene::exploded(mesh, complex, factor);
    write_atomic(path, render_scene(&scene, format).as_bytes())
}

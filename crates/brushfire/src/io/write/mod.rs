//! Writers for a complex over its cell mesh: `.vtu` (ParaView), legacy VTK
//! 3.0 and MEDIT `.mesh`, streamed from one flattened [`Scene`]. Files are
//! written to a temporary name and renamed into place, so a failed write
//! never leaves half a file.

mod medit;
mod scene;
mod vtk;
mod vtu;

use std::io::{BufWriter, Write};
use std::path::Path;

use crate::error::Error;

pub use scene::Scene;

/// Write `bytes` to `path` atomically (temporary file, then rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Write to `path` atomically through a buffered writer: `fill` writes the
/// content into a temporary file, which is then renamed into place.
pub fn write_atomic_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Error> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    let result = std::fs::File::create(&tmp)
        .and_then(|f| {
            let mut w = BufWriter::new(f);
            fill(&mut w)?;
            w.into_inner().map_err(|e| e.into_error())?.sync_all()
        })
        .and_then(|()| std::fs::rename(&tmp, path));
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::io(path, e));
    }
    Ok(())
}

/// The formats a scene is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// VTK XML unstructured grid (`.vtu`).
    Vtu,
    /// Legacy VTK 3.0 ASCII (`.vtk`).
    Vtk,
    /// MEDIT ASCII (`.mesh`).
    Medit,
}

/// Write a scene in `format` to `out`.
pub fn write_scene(scene: &Scene, format: Format, out: &mut dyn Write) -> std::io::Result<()> {
    match format {
        Format::Vtu => vtu::write(scene, out),
        Format::Vtk => vtk::write(scene, out),
        Format::Medit => medit::write(scene, out),
    }
}

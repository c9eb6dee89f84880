//! Reading and writing files.

pub mod hexex;
mod lexer;
mod medit;
mod ovm;
mod raw;
mod vtk;

pub mod write;

pub use raw::RawHexMesh;

use std::path::Path;

use crate::error::{Error, InputError, InputErrorKind, Location};

/// Every input format, by file extension: hex meshes and `.hexex`
/// parametrizations.
pub const INPUT_EXTENSIONS: &[&str] = &["mesh", "vtk", "ovm", "hexex"];

/// Read a text file, refusing content that is not UTF-8.
pub fn read_text(path: &Path) -> Result<String, Error> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    String::from_utf8(bytes).map_err(|e| {
        let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        Error::Input(InputError::new(
            path,
            Location::Line(line),
            InputErrorKind::Unsupported("binary or non-UTF-8 content".into()),
        ))
    })
}

/// Parse hexahedra from `text`, choosing the format by `path`'s extension.
pub fn parse_hex_mesh(text: &str, path: &Path) -> Result<RawHexMesh, InputError> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("mesh") => medit::parse(text, path),
        Some("vtk") => vtk::parse(text, path),
        Some("ovm") => ovm::parse(text, path),
        other => Err(InputError::new(
            path,
            Location::File,
            InputErrorKind::Unsupported(format!(
                "file extension {:?} (hex meshes: .mesh, .vtk, .ovm)",
                other.unwrap_or("")
            )),
        )),
    }
}

/// Read hexahedra from a MEDIT, legacy VTK or OVM file.
pub fn read_hex_mesh(path: &Path) -> Result<RawHexMesh, Error> {
    let text = read_text(path)?;
    Ok(parse_hex_mesh(&text, path)?)
}

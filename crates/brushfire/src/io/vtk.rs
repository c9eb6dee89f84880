//! Legacy VTK reader (`# vtk DataFile Version 2.0–5.1`, ASCII,
//! `UNSTRUCTURED_GRID`) for hexahedral meshes.
//!
//! Reads `POINTS` (float or double), `CELLS` in the classic layout (a count
//! before each cell) or the 5.x layout (`OFFSETS` / `CONNECTIVITY`), and
//! `CELL_TYPES`. Cells are classified by their index count: type 12 with 8
//! indices is a hexahedron, and so is type 10 with 8 indices (a mislabelled
//! hexahedron written by some tools; noted). Cells of lower dimension
//! (vertices, lines, triangles, quadrilaterals, …) are skipped with a note;
//! other volume cells are refused. Anything after the cell types
//! (`CELL_DATA`, `POINT_DATA`, `FIELD`) is ignored.

use std::path::Path;

use super::lexer::{float, index, Lexer};
use super::RawHexMesh;
use crate::error::{InputError, InputErrorKind, Location};

const VTK_HEXAHEDRON: i64 = 12;
const VTK_TETRA: i64 = 10;
/// VTK cell types 1–9: vertex, poly-vertex, line, poly-line, triangle,
/// triangle strip, polygon, pixel, quadrilateral.
const SURFACE_TYPES: std::ops::RangeInclusive<i64> = 1..=9;

/// The cells as read: per cell its vertex indices.
struct CellList {
    offsets: Vec<usize>,
    indices: Vec<u32>,
}

/// Parse a legacy VTK file's text.
pub fn parse(text: &str, path: &Path) -> Result<RawHexMesh, InputError> {
    let mut lx = Lexer::new(text, path, None);
    let (line, header) = lx.next_numbered_line().unwrap_or((1, ""));
    if !header.starts_with("# vtk DataFile Version") {
        return Err(lx.syntax_at(line, "the header # vtk DataFile Version x.y", header));
    }
    // The title is free text.
    lx.next_line();
    let encoding = lx.expect_token("ASCII")?;
    if encoding != "ASCII" {
        return Err(lx.error(InputErrorKind::Unsupported(format!("{encoding} VTK files"))));
    }
    let dataset = lx.expect_token("DATASET")?;
    if dataset != "DATASET" {
        return Err(lx.syntax("DATASET", dataset));
    }
    let kind = lx.expect_token("UNSTRUCTURED_GRID")?;
    if kind != "UNSTRUCTURED_GRID" {
        return Err(lx.error(InputErrorKind::Unsupported(format!("VTK dataset {kind}"))));
    }

    let mut mesh = RawHexMesh {
        path: path.to_path_buf(),
        ..RawHexMesh::default()
    };
    let mut cells: Option<CellList> = None;
    let mut types: Option<Vec<i64>> = None;
    while let Some(keyword) = lx.next_token() {
        match keyword {
            "POINTS" => {
                let n = lx.expect_count("the number of points")?;
                let ty = lx.expect_token("the point type")?;
                if !matches!(ty, "float" | "double") {
                    return Err(lx.error(InputErrorKind::Unsupported(format!("point type {ty}"))));
                }
                // A point is at least three one-digit numbers and their spaces.
                if let Some(points) =
                    lx.parallel_lines(n, 3, |t| Some([float(t[0])?, float(t[1])?, float(t[2])?]))
                {
                    mesh.positions = points;
                } else {
                    mesh.positions.reserve(lx.capacity(n, 6));
                    for _ in 0..n {
                        mesh.positions.push(lx.expect_point("a point coordinate")?);
                    }
                }
            }
            "CELLS" => cells = Some(read_cells(&mut lx, mesh.positions.len())?),
            "CELL_TYPES" => {
                let n = lx.expect_count("the number of cell types")?;
                let t = match lx.parallel_lines(n, 1, |t| t[0].parse::<i64>().ok()) {
                    Some(t) => t,
                    None => {
                        let mut t = Vec::with_capacity(lx.capacity(n, 2));
                        for _ in 0..n {
                            t.push(lx.expect_int("a cell type")?);
                        }
                        t
                    }
                };
                types = Some(t);
            }
            "CELL_DATA" | "POINT_DATA" | "FIELD" => break,
            "METADATA" => skip_metadata(&mut lx),
            _ => return Err(lx.error(InputErrorKind::UnknownKeyword(keyword.to_string()))),
        }
    }
    let cells = cells.ok_or_else(|| {
        lx.error(InputErrorKind::Truncated {
            expected: "CELLS".into(),
        })
    })?;
    let types = types.ok_or_else(|| {
        lx.error(InputErrorKind::Truncated {
            expected: "CELL_TYPES".into(),
        })
    })?;
    let n = cells.offsets.len().saturating_sub(1);
    if types.len() != n {
        return Err(InputError::new(
            path,
            Location::File,
            InputErrorKind::Syntax {
                expected: format!("{n} cell types"),
                found: format!("{}", types.len()),
            },
        ));
    }
    let mut relabelled = 0usize;
    let mut skipped = 0usize;
    for (i, &ty) in types.iter().enumerate() {
        let idx = &cells.indices[cells.offsets[i]..cells.offsets[i + 1]];
        let element = Location::Element {
            kind: "cell",
            index: i,
        };
        match (ty, idx.len()) {
            (VTK_HEXAHEDRON, 8) => {}
            (VTK_TETRA, 8) => relabelled += 1,
            (t, _) if SURFACE_TYPES.contains(&t) => {
                skipped += 1;
                continue;
            }
            _ => {
                return Err(InputError::new(
                    path,
                    element,
                    InputErrorKind::NonHexCell(format!(
                        "{} with {} vertices",
                        cell_type_name(ty),
                        idx.len()
                    )),
                ))
            }
        }
        mesh.hexes.push(std::array::from_fn(|k| idx[k]));
    }
    if skipped > 0 {
        mesh.notes.push(format!(
            "{skipped} cells of lower dimension (points, lines, faces) skipped"
        ));
    }
    if relabelled > 0 {
        mesh.notes.push(format!(
            "{relabelled} cells have VTK type 10 (tetrahedron) but 8 vertices; read as hexahedra"
        ));
    }
    Ok(mesh)
}

/// Read a `CELLS` section in either layout.
fn read_cells(lx: &mut Lexer, nv: usize) -> Result<CellList, InputError> {
    let n = lx.expect_count("the number of cells")?;
    let size = lx.expect_count("the cell list size")?;
    if lx.peek_token() == Some("OFFSETS") {
        // VTK 5.x: n is the number of offsets, one more than the cells.
        lx.next_token();
        lx.expect_token("the offset type")?;
        let mut offsets = Vec::with_capacity(lx.capacity(n, 2));
        for _ in 0..n {
            offsets.push(lx.expect_count("an offset")?);
        }
        let word = lx.expect_token("CONNECTIVITY")?;
        if word != "CONNECTIVITY" {
            return Err(lx.syntax("CONNECTIVITY", word));
        }
        lx.expect_token("the connectivity type")?;
        let mut indices = Vec::with_capacity(lx.capacity(size, 2));
        for _ in 0..size {
            indices.push(lx.expect_index("a point index", 0, nv)?);
        }
        if offsets.first() != Some(&0)
            || offsets.windows(2).any(|w| w[0] > w[1])
            || offsets.last() != Some(&size)
        {
            return Err(lx.syntax(
                "increasing offsets from 0 to the connectivity size",
                "others",
            ));
        }
        return Ok(CellList { offsets, indices });
    }
    // The common case: every cell a hexahedron on a line of its own.
    if let Some(hexes) = lx.parallel_lines(n, 9, |t| {
        if t[0] != "8" {
            return None;
        }
        let mut h = [0u32; 8];
        for (c, token) in h.iter_mut().zip(&t[1..]) {
            *c = index(token, 0, nv)?;
        }
        Some(h)
    }) {
        if n.checked_mul(9) != Some(size) {
            return Err(lx.syntax(
                &format!("a cell list of size {size}"),
                &format!("size {}", n.saturating_mul(9)),
            ));
        }
        return Ok(CellList {
            offsets: (0..=n).map(|c| 8 * c).collect(),
            indices: hexes.into_iter().flatten().collect(),
        });
    }
    // A cell is at least its count and one index, each with a space.
    let mut offsets = Vec::with_capacity(lx.capacity(n, 4).saturating_add(1));
    let mut indices = Vec::with_capacity(lx.capacity(size.saturating_sub(n), 2));
    offsets.push(0);
    let mut read = 0usize;
    for _ in 0..n {
        let k = lx.expect_count("the number of points of a cell")?;
        for _ in 0..k {
            indices.push(lx.expect_index("a point index", 0, nv)?);
        }
        read = read.saturating_add(k).saturating_add(1);
        offsets.push(indices.len());
    }
    if read != size {
        return Err(lx.syntax(
            &format!("a cell list of size {size}"),
            &format!("size {read}"),
        ));
    }
    Ok(CellList { offsets, indices })
}

/// Skip a `METADATA` block, which ends at an empty line.
fn skip_metadata(lx: &mut Lexer) {
    lx.rest_of_line();
    while let Some(t) = lx.peek_token() {
        if matches!(
            t,
            "POINTS" | "CELLS" | "CELL_TYPES" | "CELL_DATA" | "POINT_DATA"
        ) {
            break;
        }
        lx.rest_of_line();
    }
}

fn cell_type_name(ty: i64) -> String {
    let name = match ty {
        1 => "a vertex",
        3 => "a line",
        5 => "a triangle",
        9 => "a quadrilateral",
        10 => "a tetrahedron",
        12 => "a hexahedron",
        13 => "a wedge (prism)",
        14 => "a pyramid",
        _ => return format!("a cell of VTK type {ty}"),
    };
    format!("{name} (VTK type {ty})")
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str =
        "# vtk DataFile Version 3.0\nany title\nASCII\n\nDATASET UNSTRUCTURED_GRID\n\
        POINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n";

    #[test]
    fn reads_classic_and_relabelled_cells() {
        let text = format!("{HEAD}CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n10\nCELL_DATA 1\nSCALARS u float 1\n");
        let m = parse(&text, Path::new("a.vtk")).unwrap();
        assert_eq!(m.hexes.len(), 1);
        assert_eq!(m.notes.len(), 1);
    }

    #[test]
    fn reads_offsets_layout() {
        let text = format!(
            "{HEAD}CELLS 2 8\nOFFSETS vtktypeint64\n0 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n"
        );
        let m = parse(&text, Path::new("a.vtk")).unwrap();
        assert_eq!(m.hexes, vec![[0, 1, 2, 3, 4, 5, 6, 7]]);
    }

    #[test]
    fn names_the_non_hex_cell() {
        let text =
            format!("{HEAD}CELLS 2 14\n8 0 1 2 3 4 5 6 7\n4 0 1 2 4\nCELL_TYPES 2\n12\n10\n");
        let e = parse(&text, Path::new("a.vtk")).unwrap_err();
        assert_eq!(
            e.location,
            Location::Element {
                kind: "cell",
                index: 1
            }
        );
        assert!(e.to_string().contains("tetrahedron"), "{e}");
    }

    #[test]
    fn refuses_wrong_sizes() {
        let text = format!("{HEAD}CELLS 1 10\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n");
        assert!(parse(&text, Path::new("a.vtk")).is_err());
        let text = format!("{HEAD}CELLS 1 9\n8 0 1 2 3 4 5 6 8\nCELL_TYPES 1\n12\n");
        let e = parse(&text, Path::new("a.vtk")).unwrap_err();
        assert!(matches!(
            e.kind,
            InputErrorKind::IndexOutOfRange { index: 8, count: 8 }
        ));
    }
}

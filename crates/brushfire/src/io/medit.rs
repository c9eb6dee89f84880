//! MEDIT `.mesh` reader (ASCII) for hexahedral meshes.
//!
//! Accepts `MeshVersionFormatted 1|2|3`, `Dimension 3` with the value on the
//! same or the next line, counts on the keyword's line or the next, 1-based
//! indices with a reference integer after each element, CRLF line endings
//! and `#` comments. Surface sections (`Quadrilaterals`, `Triangles`, `Edges`,
//! …) are range-checked and skipped; volume cells other than hexahedra are
//! refused.

use std::path::Path;

use super::lexer::{float, index, Lexer};
use super::RawHexMesh;
use crate::error::{InputError, InputErrorKind};

/// Sections that list elements of the surface or of lower dimension:
/// keyword, number of vertex indices per entry.
const SKIPPED_ELEMENTS: &[(&str, usize)] = &[
    ("Edges", 2),
    ("Triangles", 3),
    ("Quadrilaterals", 4),
    ("Quads", 4),
];

/// Volume cells this tool does not take.
const OTHER_CELLS: &[&str] = &["Tetrahedra", "Prisms", "Pyramids"];

/// Sections with one vertex or element index per entry.
const INDEX_LISTS: &[&str] = &[
    "Corners",
    "Ridges",
    "RequiredVertices",
    "RequiredEdges",
    "RequiredTriangles",
    "RequiredQuadrilaterals",
];

/// Parse a MEDIT file's text.
pub fn parse(text: &str, path: &Path) -> Result<RawHexMesh, InputError> {
    let mut lx = Lexer::new(text, path, Some(b'#'));
    let mut mesh = RawHexMesh {
        path: path.to_path_buf(),
        ..RawHexMesh::default()
    };
    let mut have_vertices = false;
    let mut have_hexes = false;
    while let Some(keyword) = lx.next_token() {
        match keyword {
            "MeshVersionFormatted" => {
                let v = lx.expect_int("a format version")?;
                if !(1..=4).contains(&v) {
                    return Err(lx.error(InputErrorKind::Unsupported(format!(
                        "MEDIT format version {v}"
                    ))));
                }
            }
            "Dimension" => {
                let d = lx.expect_int("the dimension")?;
                if d != 3 {
                    return Err(lx.error(InputErrorKind::Unsupported(format!(
                        "dimension {d} (only 3D meshes are supported)"
                    ))));
                }
            }
            "Vertices" => {
                if have_vertices {
                    return Err(lx.syntax("one Vertices section", "a second one"));
                }
                let n = lx.expect_count("the number of vertices")?;
                // A vertex is at least four one-digit numbers with spaces.
                if let Some(points) = lx.parallel_lines(n, 4, |t| {
                    t[3].parse::<i64>().ok()?;
                    Some([float(t[0])?, float(t[1])?, float(t[2])?])
                }) {
                    mesh.positions = points;
                } else {
                    mesh.positions.reserve(lx.capacity(n, 8));
                    for _ in 0..n {
                        mesh.positions.push(lx.expect_point("a vertex coordinate")?);
                        lx.expect_int("a vertex reference")?;
                    }
                }
                have_vertices = true;
            }
            "Hexahedra" => {
                if !have_vertices {
                    return Err(lx.syntax("Vertices before Hexahedra", "Hexahedra"));
                }
                if have_hexes {
                    return Err(lx.syntax("one Hexahedra section", "a second one"));
                }
                let n = lx.expect_count("the number of hexahedra")?;
                let nv = mesh.positions.len();
                if let Some(hexes) = lx.parallel_lines(n, 9, |t| {
                    t[8].parse::<i64>().ok()?;
                    let mut h = [0u32; 8];
                    for (c, token) in h.iter_mut().zip(t) {
                        *c = index(token, 1, nv)?;
                    }
                    Some(h)
                }) {
                    mesh.hexes = hexes;
                } else {
                    mesh.hexes.reserve(lx.capacity(n, 18));
                    for _ in 0..n {
                        let mut h = [0u32; 8];
                        for c in &mut h {
                            *c = lx.expect_index("a vertex index", 1, nv)?;
                        }
                        lx.expect_int("a hexahedron reference")?;
                        mesh.hexes.push(h);
                    }
                }
                have_hexes = true;
            }
            "End" => break,
            _ => skip_section(&mut lx, keyword, mesh.positions.len())?,
        }
    }
    if !have_hexes {
        return Err(lx.error(InputErrorKind::Truncated {
            expected: "a Hexahedra section".into(),
        }));
    }
    Ok(mesh)
}

/// Skip (after checking) a section that does not contribute hexahedra.
fn skip_section(lx: &mut Lexer, keyword: &str, nv: usize) -> Result<(), InputError> {
    if let Some(&(_, k)) = SKIPPED_ELEMENTS.iter().find(|(name, _)| *name == keyword) {
        let n = lx.expect_count("the number of elements")?;
        let element = |t: &[&str]| {
            t[k].parse::<i64>().ok()?;
            t[..k]
                .iter()
                .all(|t| index(t, 1, nv).is_some())
                .then_some(())
        };
        if lx.parallel_lines(n, k + 1, element).is_some() {
            return Ok(());
        }
        for _ in 0..n {
            for _ in 0..k {
                lx.expect_index("a vertex index", 1, nv)?;
            }
            lx.expect_int("an element reference")?;
        }
        return Ok(());
    }
    if OTHER_CELLS.contains(&keyword) {
        let n = lx.expect_count("the number of cells")?;
        if n > 0 {
            return Err(lx.error(InputErrorKind::NonHexCell(format!(
                "the file has {n} {keyword} (a hexahedral mesh is required)"
            ))));
        }
        return Ok(());
    }
    if INDEX_LISTS.contains(&keyword) {
        let n = lx.expect_count("the number of entries")?;
        for _ in 0..n {
            lx.expect_int("an index")?;
        }
        return Ok(());
    }
    if keyword.starts_with(|c: char| c.is_ascii_alphabetic()) {
        Err(lx.error(InputErrorKind::UnknownKeyword(keyword.to_string())))
    } else {
        Err(lx.syntax("a section keyword", keyword))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Location;

    const CUBE: &str = "MeshVersionFormatted 2\r\nDimension\r\n3\r\nVertices\r\n8\r\n\
        0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n\
        Quadrilaterals 1\n1 2 3 4 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n";

    #[test]
    fn reads_layout_variants() {
        let m = parse(CUBE, Path::new("cube.mesh")).unwrap();
        assert_eq!(m.positions.len(), 8);
        assert_eq!(m.hexes, vec![[0, 1, 2, 3, 4, 5, 6, 7]]);
    }

    #[test]
    fn refuses_out_of_range_index_with_line() {
        let bad = CUBE.replace("1 2 3 4 5 6 7 8 0", "1 2 3 4 5 6 7 9 0");
        let e = parse(&bad, Path::new("bad.mesh")).unwrap_err();
        assert_eq!(
            e.kind,
            InputErrorKind::IndexOutOfRange { index: 9, count: 8 }
        );
        assert_eq!(e.location, Location::Line(18));
    }

    /// A skipped section's elements read alike a line each (the parallel
    /// path) or spread over lines (token by token), and a bad index in one
    /// is refused at its line.
    #[test]
    fn skipped_sections_are_checked_either_way() {
        let spread = CUBE.replace("1 2 3 4 0\nHex", "1 2\n3 4 0\nHex");
        let m = parse(&spread, Path::new("spread.mesh")).unwrap();
        assert_eq!(m.hexes, vec![[0, 1, 2, 3, 4, 5, 6, 7]]);
        let two = CUBE.replace(
            "Quadrilaterals 1\n1 2 3 4 0",
            "Triangles\n2\n1 2 3 0\n4 5 6 0",
        );
        assert_eq!(parse(&two, Path::new("two.mesh")).unwrap().hexes.len(), 1);
        for (bad, line, index) in [
            (two.replace("4 5 6 0", "4 5 9 0"), 17, 9),
            (two.replace("1 2 3 0", "1 0 3 0"), 16, 0),
        ] {
            let e = parse(&bad, Path::new("bad.mesh")).unwrap_err();
            assert_eq!(e.kind, InputErrorKind::IndexOutOfRange { index, count: 8 });
            assert_eq!(e.location, Location::Line(line));
        }
    }

    #[test]
    fn refuses_truncated_and_garbage() {
        let cut = &CUBE[..CUBE.find("5 6 7 8").unwrap()];
        let e = parse(cut, Path::new("cut.mesh")).unwrap_err();
        assert!(matches!(e.kind, InputErrorKind::Truncated { .. }), "{e}");
        let garbage = CUBE.replace("1 1 1 0", "1 1 x 0");
        let e = parse(&garbage, Path::new("g.mesh")).unwrap_err();
        assert!(matches!(e.kind, InputErrorKind::Syntax { .. }), "{e}");
    }

    #[test]
    fn refuses_other_cells() {
        let tets = CUBE.replace("Hexahedra", "Tetrahedra\n1\n1 2 3 4 0\nHexahedra");
        let e = parse(&tets, Path::new("t.mesh")).unwrap_err();
        assert!(matches!(e.kind, InputErrorKind::NonHexCell(_)), "{e}");
    }
}

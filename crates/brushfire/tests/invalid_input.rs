//! Bad input gets a typed error naming the file and the line or element;
//! never a panic.

use std::path::Path;

use brushfire::error::{Error, InputError, InputErrorKind, Location};
use brushfire::{Input, ReadOptions};

/// A cube's 8 corners, 0–3 bottom, 4–7 top, then a second cube's 4 top
/// corners above it (indices 8–11).
fn points() -> Vec<[f64; 3]> {
    let mut p = vec![
        [0., 0., 0.],
        [1., 0., 0.],
        [1., 1., 0.],
        [0., 1., 0.],
        [0., 0., 1.],
        [1., 0., 1.],
        [1., 1., 1.],
        [0., 1., 1.],
    ];
    p.extend([[0., 0., 2.], [1., 0., 2.], [1., 1., 2.], [0., 1., 2.]]);
    p.extend((0..12).map(|i| [5.0 + i as f64, 0., 0.]));
    p
}

fn build(hexes: Vec<[u32; 8]>) -> Result<Input, InputError> {
    Input::from_hexes(points(), hexes).map_err(input_error)
}

const CUBE: [u32; 8] = [0, 1, 2, 3, 4, 5, 6, 7];
const ABOVE: [u32; 8] = [4, 5, 6, 7, 8, 9, 10, 11];

#[test]
fn repeated_corners_are_degenerate() {
    let e = build(vec![[0, 1, 2, 3, 4, 5, 6, 6]]).unwrap_err();
    assert!(matches!(e.kind, InputErrorKind::DegenerateCell(_)), "{e}");
    assert_eq!(
        e.location,
        Location::Element {
            kind: "cell",
            index: 0
        }
    );
}

#[test]
fn a_face_of_three_hexes_is_non_manifold() {
    let e = build(vec![CUBE, ABOVE, [4, 5, 6, 7, 12, 13, 14, 15]]).unwrap_err();
    assert!(
        matches!(e.kind, InputErrorKind::NonManifoldFacet { cells: 3, .. }),
        "{e}"
    );
}

#[test]
fn hexes_sharing_only_an_edge_are_non_manifold() {
    // The second hex shares the edge (6, 7) of the first and nothing else.
    let e = build(vec![CUBE, [7, 6, 12, 13, 14, 15, 16, 17]]).unwrap_err();
    assert!(
        matches!(e.kind, InputErrorKind::NonManifoldEdge { .. }),
        "{e}"
    );
}

#[test]
fn hexes_sharing_only_a_vertex_are_non_manifold() {
    let e = build(vec![CUBE, [6, 12, 13, 14, 15, 16, 17, 18]]).unwrap_err();
    assert!(
        matches!(e.kind, InputErrorKind::NonManifoldVertex(6)),
        "{e}"
    );
}

#[test]
fn a_mobius_ring_is_non_orientable() {
    // A ring of hexes closed with a reflection.
    let mut l = brushfire::generate::torus(6, 0);
    let last = l.hexes.len() - 1;
    let h = l.hexes[last];
    l.hexes[last] = [h[0], h[1], h[2], h[3], h[4], h[7], h[6], h[5]];
    let e = input_error(l.input(1).unwrap_err());
    assert!(matches!(e.kind, InputErrorKind::NonOrientable), "{e}");
}

#[test]
fn an_empty_mesh_is_refused() {
    let e = build(vec![]).unwrap_err();
    assert_eq!(e.kind, InputErrorKind::Empty);
}

#[test]
fn a_vertex_index_out_of_range_is_refused() {
    let e = build(vec![[0, 1, 2, 3, 4, 5, 6, 99]]).unwrap_err();
    assert_eq!(
        e.kind,
        InputErrorKind::IndexOutOfRange {
            index: 99,
            count: 24
        }
    );
    assert_eq!(
        e.location,
        Location::Element {
            kind: "cell",
            index: 0
        }
    );
}

/// Write `text` to a temporary file named `name` and read it as a hex mesh.
fn read(name: &str, text: &str) -> Error {
    let dir = std::env::temp_dir().join(format!("brushfire-invalid-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let r = Input::read(&path, &ReadOptions::default());
    let _ = std::fs::remove_file(&path);
    r.expect_err("must be refused")
}

fn input_error(e: Error) -> InputError {
    match e {
        Error::Input(i) => i,
        other => panic!("expected an input error, got {other}"),
    }
}

const MEDIT: &str =
    "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n\
0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n";

#[test]
fn medit_errors_name_file_and_line() {
    let e = input_error(read("garbage.mesh", &MEDIT.replace("1 1 1 0", "1 1 one 0")));
    assert!(
        e.to_string()
            .contains("garbage.mesh: line 11: expected a vertex coordinate, found `one`"),
        "{e}"
    );
    let e = input_error(read(
        "range.mesh",
        &MEDIT.replace("5 6 7 8 0", "5 6 7 80 0"),
    ));
    assert_eq!(
        e.kind,
        InputErrorKind::IndexOutOfRange {
            index: 80,
            count: 8
        }
    );
    let e = input_error(read("cut.mesh", &MEDIT[..MEDIT.len() - 15]));
    assert!(matches!(e.kind, InputErrorKind::Truncated { .. }), "{e}");
    let e = input_error(read(
        "word.mesh",
        &MEDIT.replace("Hexahedra", "Hexahedrons"),
    ));
    assert_eq!(e.kind, InputErrorKind::UnknownKeyword("Hexahedrons".into()));
    let e = input_error(read(
        "degenerate.mesh",
        &MEDIT.replace("1 2 3 4 5 6 7 8 0", "1 2 3 4 5 6 7 7 0"),
    ));
    assert!(matches!(e.kind, InputErrorKind::DegenerateCell(_)));
}

#[test]
fn binary_content_is_refused() {
    let e = input_error(read(
        "binary.vtk",
        "# vtk DataFile Version 3.0\n\u{0}\u{ff}",
    ));
    assert!(e.kind.is_format(), "{e}");
}

#[test]
fn unknown_extension_is_refused() {
    let e = input_error(read("cube.stl", MEDIT));
    assert!(matches!(e.kind, InputErrorKind::Unsupported(_)), "{e}");
}

#[test]
fn missing_file_is_an_io_error() {
    let e = Input::read(
        Path::new("/nonexistent/brushfire/cube.mesh"),
        &ReadOptions::default(),
    )
    .unwrap_err();
    assert!(matches!(e, Error::Io { .. }), "{e}");
}

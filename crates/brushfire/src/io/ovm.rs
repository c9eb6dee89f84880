//! OpenVolumeMesh ASCII reader (`OVM ASCII` or `OVM`) for hexahedral meshes.
//!
//! Reads `Vertices`, `Edges`, `Faces` (half-edge indices 2e / 2e+1) and
//! `Polyhedra` (half-face indices 2f / 2f+1, outward oriented), and rebuilds
//! each polyhedron with six quadrilateral faces as a hexahedron in VTK corner
//! order. Property blocks after the polyhedra are ignored.

use std::path::Path;

use super::lexer::Lexer;
use super::RawHexMesh;
use crate::error::{InputError, InputErrorKind, Location};
use crate::shapes::hex::HEX_FACES;

/// Parse an OVM ASCII file's text.
pub fn parse(text: &str, path: &Path) -> Result<RawHexMesh, InputError> {
    let mut lx = Lexer::new(text, path, Some(b'#'));
    let (line, header) = lx.next_numbered_line().unwrap_or((1, ""));
    if header != "OVM ASCII" && header != "OVM" {
        return Err(lx.syntax_at(line, "the header OVM ASCII", header));
    }
    let mut mesh = RawHexMesh {
        path: path.to_path_buf(),
        ..RawHexMesh::default()
    };

    section(&mut lx, "Vertices")?;
    let n = lx.expect_count("the number of vertices")?;
    // Reservations are capped by what the rest of the file can hold: a
    // vertex is at least three numbers with spaces, an edge two, a face or
    // a polyhedron its count and one index.
    mesh.positions.reserve(lx.capacity(n, 6));
    for _ in 0..n {
        mesh.positions.push(lx.expect_point("a vertex coordinate")?);
    }

    section(&mut lx, "Edges")?;
    let ne = lx.expect_count("the number of edges")?;
    let mut edges = Vec::with_capacity(lx.capacity(ne, 4));
    for _ in 0..ne {
        let a = lx.expect_index("a vertex index", 0, n)?;
        let b = lx.expect_index("a vertex index", 0, n)?;
        edges.push([a, b]);
    }

    section(&mut lx, "Faces")?;
    let nf = lx.expect_count("the number of faces")?;
    let mut faces: Vec<Vec<u32>> = Vec::with_capacity(lx.capacity(nf, 4));
    for fi in 0..nf {
        let k = lx.expect_count("the number of half-edges of a face")?;
        let mut cycle = Vec::with_capacity(lx.capacity(k, 2));
        let mut ends = Vec::with_capacity(lx.capacity(k, 2));
        for _ in 0..k {
            let he = lx.expect_index("a half-edge index", 0, 2 * edges.len())? as usize;
            let [a, b] = edges[he / 2];
            let (from, to) = if he % 2 == 0 { (a, b) } else { (b, a) };
            cycle.push(from);
            ends.push(to);
        }
        if (0..k).any(|i| ends[i] != cycle[(i + 1) % k]) {
            return Err(InputError::new(
                path,
                Location::Element {
                    kind: "face",
                    index: fi,
                },
                InputErrorKind::Syntax {
                    expected: "half-edges that form a closed loop".into(),
                    found: "an open chain".into(),
                },
            ));
        }
        faces.push(cycle);
    }

    section(&mut lx, "Polyhedra")?;
    let nc = lx.expect_count("the number of polyhedra")?;
    mesh.hexes.reserve(lx.capacity(nc, 4));
    for ci in 0..nc {
        let k = lx.expect_count("the number of half-faces of a polyhedron")?;
        let mut halves = Vec::with_capacity(lx.capacity(k, 2));
        for _ in 0..k {
            halves.push(lx.expect_index("a half-face index", 0, 2 * faces.len())? as usize);
        }
        let not_hex = |why: String| {
            InputError::new(
                path,
                Location::Element {
                    kind: "cell",
                    index: ci,
                },
                InputErrorKind::NonHexCell(why),
            )
        };
        // Sizes first: copying the cycles of a polyhedron that is not a
        // hexahedron could take far more memory than its line.
        let sizes: Vec<usize> = halves
            .iter()
            .take(12)
            .map(|&hf| faces[hf / 2].len())
            .collect();
        if halves.len() != 6 || sizes.iter().any(|&s| s != 4) {
            let listed = if halves.len() <= 12 {
                format!(" of sizes {sizes:?}")
            } else {
                String::new()
            };
            return Err(not_hex(format!(
                "a polyhedron with {} faces{listed}",
                halves.len()
            )));
        }
        let cycles: Vec<Vec<u32>> = halves
            .iter()
            .map(|&hf| {
                let mut c = faces[hf / 2].clone();
                if hf % 2 == 1 {
                    c.reverse();
                }
                c
            })
            .collect();
        mesh.hexes
            .push(hexahedron_from_faces(&cycles).map_err(not_hex)?);
    }
    Ok(mesh)
}

fn section(lx: &mut Lexer, name: &str) -> Result<(), InputError> {
    let t = lx.expect_token(name)?;
    if t != name {
        return Err(lx.syntax(name, t));
    }
    Ok(())
}

/// Rebuild a hexahedron (VTK order) from six outward quadrilateral cycles
/// (the caller checks that there are six, of four vertices each).
fn hexahedron_from_faces(cycles: &[Vec<u32>]) -> Result<[u32; 8], String> {
    // The outward bottom cycle, reversed, runs as VTK's 0-1-2-3.
    let bottom = [cycles[0][0], cycles[0][3], cycles[0][2], cycles[0][1]];
    let mut top = [u32::MAX; 4];
    for (k, &q) in bottom.iter().enumerate() {
        for c in cycles {
            for i in 0..4 {
                let (a, b) = (c[i], c[(i + 1) % 4]);
                let other = if a == q {
                    b
                } else if b == q {
                    a
                } else {
                    continue;
                };
                if !bottom.contains(&other) {
                    if top[k] != u32::MAX && top[k] != other {
                        return Err(format!(
                            "vertex {q} has more than one edge off the first face"
                        ));
                    }
                    top[k] = other;
                }
            }
        }
    }
    let hex = [
        bottom[0], bottom[1], bottom[2], bottom[3], top[0], top[1], top[2], top[3],
    ];
    let mut sorted = hex;
    sorted.sort_unstable();
    if top.contains(&u32::MAX) || sorted.windows(2).any(|w| w[0] == w[1]) {
        return Err("the faces do not close into a hexahedron with 8 distinct corners".into());
    }
    let mut expected: Vec<[u32; 4]> = HEX_FACES
        .iter()
        .map(|f| {
            let mut s = f.map(|i| hex[i]);
            s.sort_unstable();
            s
        })
        .collect();
    let mut got: Vec<[u32; 4]> = cycles
        .iter()
        .map(|c| {
            let mut s = [c[0], c[1], c[2], c[3]];
            s.sort_unstable();
            s
        })
        .collect();
    expected.sort_unstable();
    got.sort_unstable();
    if expected != got {
        return Err("the faces do not form the six sides of a hexahedron".into());
    }
    Ok(hex)
}

#[cfg(test)]
mod tests {
    use super::*;

    const CUBE: &str = "OVM ASCII\nVertices\n8\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n\
        Edges\n12\n0 1\n1 2\n2 3\n3 0\n4 5\n5 6\n6 7\n7 4\n0 4\n1 5\n2 6\n3 7\n\
        Faces\n6\n4 0 2 4 6\n4 8 10 12 14\n4 18 10 21 3\n4 16 15 23 6\n4 20 12 23 5\n4 0 18 9 17\n\
        Polyhedra\n1\n6 1 2 5 6 9 10\nVProp float \"w\"\n1\n";

    #[test]
    fn rebuilds_a_positive_hexahedron() {
        let m = parse(CUBE, Path::new("c.ovm")).unwrap();
        let h = m.hexes[0];
        let p = |i: usize| m.positions[h[i] as usize];
        let (a, b, d, e) = (p(0), p(1), p(3), p(4));
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [d[0] - a[0], d[1] - a[1], d[2] - a[2]];
        let w = [e[0] - a[0], e[1] - a[1], e[2] - a[2]];
        let det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
            + u[2] * (v[0] * w[1] - v[1] * w[0]);
        assert!(det > 0.0, "hex {h:?} has det {det}");
    }

    #[test]
    fn refuses_a_polyhedron_that_is_not_a_hexahedron() {
        let bad = CUBE.replace("6 1 2 5 6 9 10", "5 1 2 5 6 9");
        let e = parse(&bad, Path::new("c.ovm")).unwrap_err();
        assert_eq!(
            e.location,
            Location::Element {
                kind: "cell",
                index: 0
            }
        );
    }
}

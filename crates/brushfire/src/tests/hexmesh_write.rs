//! Block meshes written and read back through the crate's own readers
//! (`.mesh`, `.vtk`, `.ovm`), their fields found in the text (`.vtk`, `.vtu`,
//! `.ovm`), the same bytes every time.

use crate::generate;
use crate::hex::HexMesh;
use crate::hexmesh::write::{to_file, to_string, BlockMeshFormat};
use crate::hexmesh::{scaled_jacobian, BlockMesh};
use crate::io::read_hex_mesh;
use crate::pipeline::Options;

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("brushfire-hexmesh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The staircase seen through its MC, with positions that are not short
/// decimals (so that the round trip tests the number format too).
fn staircase() -> BlockMesh {
    let mesh = generate::staircase().hex_mesh(2).unwrap();
    let out = crate::pipeline::run(&mesh, &Options::default()).unwrap();
    let mut m = BlockMesh::from_hex_complex(&mesh, &out.mc).unwrap();
    for p in &mut m.positions {
        *p = p.map(|x| x / 3.0 + 0.1);
    }
    m
}

/// The lines after `header` (and a lookup table line) up to the next line
/// starting with a letter or a tag.
fn section<'a>(text: &'a str, header: &str) -> Vec<&'a str> {
    let start = text.find(header).unwrap_or_else(|| panic!("{header}")) + header.len();
    text[start..]
        .lines()
        .skip(1)
        .map(str::trim)
        .skip_while(|l| l.starts_with("LOOKUP_TABLE"))
        .take_while(|l| !l.starts_with(|c: char| c.is_ascii_alphabetic() || c == '<'))
        .collect()
}

fn numbers(lines: &[&str]) -> Vec<u32> {
    lines
        .iter()
        .flat_map(|l| l.split_whitespace())
        .map(|t| t.parse().unwrap())
        .collect()
}

#[test]
fn mesh_vtk_and_ovm_read_back_to_the_same_hexes() {
    let m = staircase();
    for ext in ["mesh", "vtk", "ovm"] {
        let path = temp(&format!("staircase.{ext}"));
        to_file(&m, &path).unwrap();
        let raw = read_hex_mesh(&path).unwrap();
        assert_eq!(raw.positions, m.positions, "{ext}: positions exactly");
        assert_eq!(raw.hexes.len(), m.hex_count(), "{ext}");
        if ext == "ovm" {
            // OVM stores faces, not corner orders: the same vertices, still
            // positively oriented.
            for (a, b) in raw.hexes.iter().zip(&m.hexes) {
                let (mut x, mut y) = (*a, *b);
                x.sort_unstable();
                y.sort_unstable();
                assert_eq!(x, y);
                assert!(scaled_jacobian(&a.map(|v| raw.positions[v as usize])) > 0.0);
            }
        } else {
            assert_eq!(raw.hexes, m.hexes, "{ext}: hexes exactly");
        }
        let back = HexMesh::build(raw).unwrap();
        assert!(back.notes.is_empty(), "{ext}: {:?}", back.notes);
        std::fs::remove_file(path).unwrap();
    }
}

#[test]
fn every_format_carries_blocks_grid_positions_and_singular_vertices() {
    let m = staircase();
    let blocks = m.hex_block.clone();
    let grid: Vec<u32> = m.hex_grid.iter().flatten().copied().collect();
    let singular: Vec<u32> = m.vertex_singular.iter().map(|&b| u32::from(b)).collect();
    assert!(singular.contains(&1) && singular.contains(&0));
    assert!(blocks.iter().max() > Some(&0));

    let vtk = to_string(&m, BlockMeshFormat::Vtk).unwrap();
    assert_eq!(numbers(&section(&vtk, "SCALARS block int 1")), blocks);
    assert_eq!(numbers(&section(&vtk, "SCALARS grid int 3")), grid);
    assert_eq!(numbers(&section(&vtk, "SCALARS singular int 1")), singular);

    let vtu = to_string(&m, BlockMeshFormat::Vtu).unwrap();
    assert!(vtu.contains(&format!(
        "NumberOfPoints=\"{}\" NumberOfCells=\"{}\"",
        m.vertex_count(),
        m.hex_count()
    )));
    assert_eq!(
        numbers(&section(
            &vtu,
            "Name=\"block\" NumberOfComponents=\"1\" format=\"ascii\">"
        )),
        blocks
    );
    assert_eq!(
        numbers(&section(
            &vtu,
            "Name=\"grid\" NumberOfComponents=\"3\" format=\"ascii\">"
        )),
        grid
    );
    assert_eq!(
        numbers(&section(
            &vtu,
            "Name=\"singular\" NumberOfComponents=\"1\" format=\"ascii\">"
        )),
        singular
    );
    let connectivity = numbers(&section(
        &vtu,
        "Name=\"connectivity\" NumberOfComponents=\"8\" format=\"ascii\">",
    ));
    assert_eq!(
        connectivity,
        m.hexes.iter().flatten().copied().collect::<Vec<_>>()
    );

    let ovm = to_string(&m, BlockMeshFormat::Ovm).unwrap();
    assert_eq!(numbers(&section(&ovm, "CProp int \"block\"")), blocks);
    for (axis, name) in ["grid_u", "grid_v", "grid_w"].iter().enumerate() {
        let values = numbers(&section(&ovm, &format!("CProp int \"{name}\"")));
        let want: Vec<u32> = m.hex_grid.iter().map(|g| g[axis]).collect();
        assert_eq!(values, want, "{name}");
    }
    assert_eq!(numbers(&section(&ovm, "VProp bool \"singular\"")), singular);

    let medit = to_string(&m, BlockMeshFormat::Medit).unwrap();
    let hexes = section(&medit, "Hexahedra");
    let refs: Vec<u32> = hexes[1..]
        .iter()
        .map(|l| l.split_whitespace().last().unwrap().parse().unwrap())
        .collect();
    assert_eq!(refs, blocks.iter().map(|b| b + 1).collect::<Vec<_>>());
}

#[test]
fn the_same_mesh_gives_the_same_bytes() {
    let m = staircase();
    for format in [
        BlockMeshFormat::Medit,
        BlockMeshFormat::Vtk,
        BlockMeshFormat::Vtu,
        BlockMeshFormat::Ovm,
    ] {
        let a = to_string(&m, format).unwrap();
        let b = to_string(&staircase(), format).unwrap();
        assert_eq!(a, b, "{format:?}");
    }
}

#[test]
fn an_unknown_extension_is_refused_before_writing() {
    let path = temp("staircase.stl");
    let e = to_file(&staircase(), &path).unwrap_err();
    assert!(e.to_string().contains(".ovm"), "{e}");
    assert!(!path.exists());
}

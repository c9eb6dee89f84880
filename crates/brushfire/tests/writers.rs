//! Written files read back: our `.mesh` and `.vtk` through our own readers,
//! `.vtu` checked for consistent counts.

use brushfire::analysis::{load, Input};
use brushfire::generate;
use brushfire::hex;
use brushfire::io::write::{write_complex, write_exploded};
use brushfire::pipeline::Options;

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("brushfire-writers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn mesh_and_vtk_read_back_with_the_same_complex() {
    let mesh = generate::staircase().hex_mesh(2).unwrap();
    let c = hex::run(&mesh, &Options::default()).unwrap();
    for ext in ["mesh", "vtk"] {
        let path = temp(&format!("staircase.{ext}"));
        write_complex(&mesh, &c.mc, &path).unwrap();
        let Input::Hex(back) = load(&path).unwrap() else {
            panic!("a hex mesh")
        };
        assert_eq!(back.hex_count(), mesh.hex_count(), "{ext}");
        assert_eq!(back.vertex_count(), mesh.vertex_count(), "{ext}");
        let again = hex::run(&back, &Options::default()).unwrap();
        assert_eq!(
            again.mc.blocks.len(),
            c.mc.blocks.len(),
            "{ext}: the same complex"
        );
        std::fs::remove_file(path).unwrap();
    }
}

#[test]
fn vtu_counts_are_consistent() {
    let mesh = generate::wedges(5, 1).hex_mesh(2).unwrap();
    let c = hex::run(&mesh, &Options::default()).unwrap();
    let path = temp("wedges.vtu");
    write_complex(&mesh, &c.mc, &path).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let facets: usize = c.mc.walls.iter().map(|w| w.facets.len()).sum();
    let edges: usize = c.mc.arcs.iter().map(|a| a.edges.len()).sum();
    let cells = mesh.hex_count() + facets + edges;
    assert!(text.contains(&format!(
        "NumberOfPoints=\"{}\" NumberOfCells=\"{cells}\"",
        mesh.vertex_count()
    )));
    let blocks = text
        .split("Name=\"block\"")
        .nth(1)
        .unwrap()
        .split("</DataArray>")
        .next()
        .unwrap();
    let ids: Vec<i64> = blocks
        .split_whitespace()
        .skip(1)
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(ids.len(), cells);
    assert_eq!(ids.iter().filter(|&&b| b >= 0).count(), mesh.hex_count());
    assert_eq!(*ids.iter().max().unwrap() as usize + 1, c.mc.blocks.len());
    std::fs::remove_file(path).unwrap();
}

#[test]
fn unknown_output_extension_is_refused_before_writing() {
    let mesh = generate::cube().hex_mesh(1).unwrap();
    let c = hex::run(&mesh, &Options::default()).unwrap();
    let path = temp("cube.obj");
    assert!(write_complex(&mesh, &c.mc, &path).is_err());
    assert!(!path.exists());
}

/// The numbers of a named `.vtu` array.
fn vtu_array(text: &str, name: &str) -> Vec<f64> {
    array_after(text, &format!("Name=\"{name}\""))
}

/// The numbers of the first `.vtu` array whose tag holds `marker`.
fn array_after(text: &str, marker: &str) -> Vec<f64> {
    text.split(marker)
        .nth(1)
        .unwrap()
        .split("</DataArray>")
        .next()
        .unwrap()
        .split_whitespace()
        .skip_while(|t| !t.ends_with('>'))
        .skip(1)
        .map(|t| t.parse().unwrap())
        .collect()
}

#[test]
fn exploded_vtu_moves_blocks_apart_with_their_fields() {
    let mesh = generate::bracket().hex_mesh(2).unwrap();
    let c = hex::run(&mesh, &Options::default()).unwrap();
    let plain = temp("bracket.vtu");
    let apart = temp("bracket-exploded.vtu");
    write_complex(&mesh, &c.mc, &plain).unwrap();
    write_exploded(&mesh, &c.mc, 0.5, &apart).unwrap();
    let (plain, apart) = (
        std::fs::read_to_string(&plain).unwrap(),
        std::fs::read_to_string(&apart).unwrap(),
    );
    let extent = |text: &str| {
        let p = array_after(text, "NumberOfComponents=\"3\"");
        (0..3)
            .map(|k| {
                let axis = p.iter().skip(k).step_by(3);
                axis.clone().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
                    - axis.fold(f64::INFINITY, |a, &b| a.min(b))
            })
            .collect::<Vec<_>>()
    };
    let (e0, e1) = (extent(&plain), extent(&apart));
    assert!((0..3).all(|k| e1[k] >= e0[k] - 1e-9) && (0..3).any(|k| e1[k] > e0[k] + 1e-6));
    // Every cell keeps its block and carries its block's dimensions.
    let blocks = vtu_array(&apart, "block");
    let dims = vtu_array(&apart, "block_dims");
    assert_eq!(dims.len(), 3 * blocks.len());
    for (i, &b) in blocks.iter().enumerate().take(mesh.hex_count()) {
        let want: Vec<f64> = c.mc.blocks[b as usize]
            .dims
            .iter()
            .map(|d| d.to_f64())
            .collect();
        assert_eq!(&dims[3 * i..3 * i + 3], &want[..], "cell {i}");
    }
    assert_eq!(
        blocks.iter().filter(|&&b| b >= 0.0).count(),
        mesh.hex_count()
    );
    for field in ["wall", "arc", "singular", "distance"] {
        assert_eq!(vtu_array(&apart, field).len(), blocks.len(), "{field}");
    }
}

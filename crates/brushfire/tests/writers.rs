//! Written files read back: our `.mesh` and `.vtk` through our own readers,
//! `.vtu` checked for consistent counts.

use brushfire::{generate, run, write, Input, Options, ReadOptions, WriteOptions};

fn plain() -> WriteOptions {
    WriteOptions::default()
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("brushfire-writers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn mesh_and_vtk_read_back_with_the_same_complex() {
    let mesh = generate::staircase().input(2).unwrap();
    let c = run(&mesh, &Options::default()).unwrap();
    for ext in ["mesh", "vtk"] {
        let path = temp(&format!("staircase.{ext}"));
        write(&c.mc(), &path, &plain()).unwrap();
        let back = Input::read(&path, &ReadOptions::default()).unwrap();
        assert!(!back.is_parametrization());
        assert_eq!(back.cell_count(), mesh.cell_count(), "{ext}");
        assert_eq!(back.vertex_count(), mesh.vertex_count(), "{ext}");
        let again = run(&back, &Options::default()).unwrap();
        assert_eq!(
            again.mc().complex().block_count(),
            c.mc().complex().block_count(),
            "{ext}: the same complex"
        );
        std::fs::remove_file(path).unwrap();
    }
}

#[test]
fn vtu_counts_are_consistent() {
    let mesh = generate::wedges(5, 1).input(2).unwrap();
    let c = run(&mesh, &Options::default()).unwrap();
    let mc = c.mc().complex();
    let path = temp("wedges.vtu");
    write(&c.mc(), &path, &plain()).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let cells = mesh.cell_count() + mc.wall_facet_count() + mc.arc_edge_count();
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
    assert_eq!(ids.iter().filter(|&&b| b >= 0).count(), mesh.cell_count());
    assert_eq!(*ids.iter().max().unwrap() as usize + 1, mc.block_count());
    std::fs::remove_file(path).unwrap();
}

#[test]
fn unknown_output_extension_is_refused_before_writing() {
    let mesh = generate::cube().input(1).unwrap();
    let c = run(&mesh, &Options::default()).unwrap();
    let path = temp("cube.obj");
    assert!(write(&c.mc(), &path, &plain()).is_err());
    assert!(!path.exists());
    // A hex mesh has no .hexex form, nor has an exploded view.
    let path = temp("cube.hexex");
    assert!(write(&c.mc(), &path, &plain()).is_err());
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
    let mesh = generate::bracket().input(2).unwrap();
    let c = run(&mesh, &Options::default()).unwrap();
    let (plain_path, apart) = (temp("bracket.vtu"), temp("bracket-exploded.vtu"));
    write(&c.mc(), &plain_path, &plain()).unwrap();
    let exploded = WriteOptions {
        explode: Some(0.5),
        ..plain()
    };
    write(&c.mc(), &apart, &exploded).unwrap();
    let plain = plain_path;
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
    let block_dims: Vec<_> = c.mc().complex().block_dims().collect();
    for (i, &b) in blocks.iter().enumerate().take(mesh.cell_count()) {
        let want: Vec<f64> = block_dims[b as usize].iter().map(|d| d.to_f64()).collect();
        assert_eq!(&dims[3 * i..3 * i + 3], &want[..], "cell {i}");
    }
    assert_eq!(
        blocks.iter().filter(|&&b| b >= 0.0).count(),
        mesh.cell_count()
    );
    for field in ["wall", "arc", "singular", "distance"] {
        assert_eq!(vtu_array(&apart, field).len(), blocks.len(), "{field}");
    }
}

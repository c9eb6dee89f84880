//! A hex mesh built in memory, without a file: a 3 × 1 × 1 bar of unit
//! cubes with a fourth cube on top of the middle one (a T), through the
//! pipeline; prints each complex's block count and the MC's block sizes.
//!
//! `cargo run -p brushfire --example hexes_from_memory`

use brushfire::{run, validate, Input, Options};

fn main() -> Result<(), brushfire::Error> {
    // Voxels at integer positions; corners shared by position.
    let voxels = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 0, 1]];
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    let mut index = |p: [i32; 3]| -> u32 {
        let p = p.map(f64::from);
        let i = vertices.iter().position(|q| *q == p).unwrap_or_else(|| {
            vertices.push(p);
            vertices.len() - 1
        });
        i as u32
    };
    // VTK corner order: the bottom face counter-clockwise seen from above
    // (corners 0–3), then the top (4–7, each above its bottom corner).
    let corner = |k: i32| {
        [
            i32::from(k % 4 == 1 || k % 4 == 2),
            i32::from(k % 4 >= 2),
            k / 4,
        ]
    };
    let hexes: Vec<[u32; 8]> = voxels
        .iter()
        .map(|v| {
            std::array::from_fn(|k| {
                let c = corner(k as i32);
                index([v[0] + c[0], v[1] + c[1], v[2] + c[2]])
            })
        })
        .collect();
    let input = Input::from_hexes(vertices, hexes)?;
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    let complexes = run(&input, &options)?;
    for c in complexes.iter() {
        assert!(validate(&c).is_valid());
        println!(
            "{:>4}: {} blocks",
            c.which().name(),
            c.complex().block_count()
        );
    }
    for (b, dims) in complexes.mc().complex().block_dims().enumerate() {
        println!("MC block {b}: {} × {} × {}", dims[0], dims[1], dims[2]);
    }
    Ok(())
}

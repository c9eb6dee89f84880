//! Pictures and pages of block meshes: every block's colour shows, grid
//! lines are drawn, block edges are told from grid lines, the same bytes
//! every time.

use brushfire::generate;
use brushfire::hex;
use brushfire::hexmesh::{self, BlockMesh};
use brushfire::pipeline::Options;
use brushfire::render::{self, block_colours, Geometry, Rgb, Style, BACKGROUND};
use brushfire::view;

/// The bracket seen through its MC, each coarse hex refined 3×3×3.
fn bracket() -> (BlockMesh, Geometry) {
    let mesh = generate::bracket().hex_mesh(3).unwrap();
    let out = hex::run(&mesh, &Options::default()).unwrap();
    let m = BlockMesh::from_hex_complex(&mesh, &out.mc).unwrap();
    let g = hexmesh::geometry(&m).unwrap();
    (m, g)
}

fn style(explode: f64) -> Style {
    Style {
        explode,
        width: 320,
        height: 240,
        ..Style::default()
    }
}

/// True when `p` is `c` lit at some intensity (flat shading), to rounding.
fn is_shade_of(p: Rgb, c: Rgb) -> bool {
    let top = (0..3).max_by_key(|&k| c[k]).unwrap();
    let k = f64::from(p[top]) / f64::from(c[top]);
    (0.4..=1.0).contains(&k) && (0..3).all(|i| (f64::from(c[i]) * k - f64::from(p[i])).abs() <= 2.0)
}

#[test]
fn faces_are_block_surfaces_once_per_block() {
    let (m, g) = bracket();
    assert_eq!(g.blocks.len(), m.block_count());
    assert!(g.blocks.len() >= 3);
    for (b, info) in g.blocks.iter().enumerate() {
        let [u, v, w] = info.dims;
        assert_eq!((u * v * w) as usize, info.cells, "block {b}");
        // A box of u × v × w hexes has 2(uv + vw + wu) surface quads.
        let surface = g.faces.iter().filter(|f| f.block == b as u32).count();
        assert_eq!(surface as f64, 2.0 * (u * v + v * w + w * u), "block {b}");
    }
    assert!(g.faces.iter().any(|f| !f.boundary));
    assert!(g.faces.iter().all(|f| f.len == 4));
}

#[test]
fn block_edges_and_grid_lines_are_told_apart() {
    let (_, g) = bracket();
    let fine = g.segments.iter().filter(|s| s.fine).count();
    let bold = g.segments.len() - fine;
    assert!(fine > 0 && bold > 0, "{fine} fine, {bold} block edges");
    // A singular (irregular) edge is never a grid line.
    assert!(g.segments.iter().all(|s| !(s.fine && s.singular)));
    // Each block's box edges: at least its 12 edges' worth of hex edges.
    for (b, info) in g.blocks.iter().enumerate() {
        let [u, v, w] = info.dims;
        let edges = g
            .segments
            .iter()
            .filter(|s| s.block == b as u32 && !s.fine)
            .count();
        assert!(edges as f64 >= 4.0 * (u + v + w), "block {b}: {edges}");
    }
}

#[test]
fn every_block_shows_its_colour_and_the_grid_lines_show() {
    let (_, g) = bracket();
    let image = render::render(&g, &style(0.8));
    assert_eq!(image.get(0, 0), BACKGROUND);
    for (b, &c) in block_colours(&g).iter().enumerate() {
        let hits = image.pixels.iter().filter(|&&p| is_shade_of(p, c)).count();
        assert!(hits > 20, "block {b}: colour {c:?} on {hits} pixels");
    }
    let mut plain = g.clone();
    plain.segments.retain(|s| !s.fine);
    let without = render::render(&plain, &style(0.8));
    let differ = image
        .pixels
        .iter()
        .zip(&without.pixels)
        .filter(|(a, b)| a != b)
        .count();
    assert!(differ > 500, "grid lines change {differ} pixels");
}

#[test]
fn pictures_and_pages_have_the_same_bytes_every_time() {
    let (_, g) = bracket();
    let (_, h) = bracket();
    for show in [
        render::Show::Blocks,
        render::Show::Walls,
        render::Show::Arcs,
    ] {
        let s = Style { show, ..style(0.3) };
        assert_eq!(
            render::render(&g, &s).to_png(),
            render::render(&h, &s).to_png(),
            "{show:?}"
        );
    }
    let page = |g: &Geometry| {
        view::page(
            "bracket",
            &[view::Shown {
                name: "hex",
                geometry: g,
            }],
        )
    };
    let (a, b) = (page(&g), page(&h));
    assert_eq!(a, b);
    assert!(a.contains("\"name\":\"hex\""));
}

//! Pictures of a generated model, checked for what a person looks for:
//! blank background around the model, every block's colour, an exploded
//! view that spreads out, the same bytes every time; and the same for a
//! block mesh made from its complex, with its grid lines.

use crate::hexmesh::{self, BlockMesh};
use crate::param::input::ParamInput;
use crate::render::{self, block_colours, Camera, Geometry, Image, Panel, Rgb, Style, BACKGROUND};
use crate::view;
use crate::{generate, pipeline::Options};

fn bracket() -> Geometry {
    let mesh = generate::bracket().hex_mesh(2).unwrap();
    let c = crate::pipeline::run(&mesh, &Options::default()).unwrap();
    Geometry::new(&mesh, &c.mc)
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
    if c[top] == 0 {
        return p == c;
    }
    let k = f64::from(p[top]) / f64::from(c[top]);
    (0.4..=1.0).contains(&k) && (0..3).all(|i| (f64::from(c[i]) * k - f64::from(p[i])).abs() <= 2.0)
}

#[test]
fn background_is_where_the_model_is_not() {
    let g = bracket();
    let s = style(0.0);
    let image = render::render(&g, &s);
    for (x, y) in [(0, 0), (319, 0), (0, 239), (319, 239)] {
        assert_eq!(image.get(x, y), BACKGROUND, "corner {x},{y}");
    }
    // Everything drawn lies inside the projected box of the model (plus
    // the half width of a line).
    let cam = render::fit(&g, &s);
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in g.exploded_corners(0.0) {
        let q = cam.project(p);
        for k in 0..2 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
        }
    }
    let [x0, y0, x1, y1] = image.content_box(BACKGROUND).expect("something is drawn");
    assert!(f64::from(x0) >= lo[0] - 3.0 && f64::from(x1) <= hi[0] + 3.0);
    assert!(f64::from(y0) >= lo[1] - 3.0 && f64::from(y1) <= hi[1] + 3.0);
    // And the model fills most of its box: a solid, not a wireframe.
    let inside = image.pixels.iter().filter(|&&p| p != BACKGROUND).count();
    let area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    assert!(inside as f64 > 0.3 * area, "{inside} of {area}");
}

#[test]
fn every_block_shows_its_own_colour() {
    let g = bracket();
    let colours = block_colours(&g);
    assert!(g.blocks.len() >= 3, "{} blocks", g.blocks.len());
    // Up to 20 blocks, all colours differ, and none is the background.
    let mut distinct = colours.clone();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), colours.len().min(20));
    assert!(!colours.contains(&BACKGROUND));
    let image = render::render(&g, &style(0.8));
    for (b, &c) in colours.iter().enumerate() {
        let hits = image.pixels.iter().filter(|&&p| is_shade_of(p, c)).count();
        assert!(hits > 20, "block {b}: colour {c:?} on {hits} pixels");
    }
}

#[test]
fn an_exploded_view_spreads_out() {
    let g = bracket();
    let s = style(0.0);
    // One camera for all, fitted to the model with room to spare.
    let cam = Camera::fit(s.view, g.exploded_corners(0.0), s.width, s.height, 0.3);
    let mut last = 0;
    for f in [0.0, 0.25, 0.5] {
        let image = render::render_with(&g, &Style { explode: f, ..s }, &cam);
        let [x0, y0, x1, y1] = image.content_box(BACKGROUND).unwrap();
        let area = (x1 - x0 + 1) * (y1 - y0 + 1);
        assert!(area > last, "explode {f}: box {area} after {last}");
        last = area;
    }
    // The geometry's own bounds grow too.
    let (a, b) = (g.bounds(0.0), g.bounds(0.5));
    assert!((0..3).all(|k| b[0][k] <= a[0][k] && b[1][k] >= a[1][k]));
    assert!((0..3).any(|k| b[1][k] - b[0][k] > a[1][k] - a[0][k] + 1e-9));
}

#[test]
fn rendering_twice_gives_the_same_bytes() {
    let g = bracket();
    for show in [
        render::Show::Blocks,
        render::Show::Distance,
        render::Show::Arcs,
    ] {
        let s = Style { show, ..style(0.3) };
        let a = render::render(&g, &s).to_png();
        let b = render::render(&g, &s).to_png();
        assert_eq!(a, b, "{show:?}");
        assert_eq!(&a[..8], b"\x89PNG\r\n\x1a\n");
    }
}

#[test]
fn side_by_side_puts_captions_over_both_complexes() {
    let mesh = generate::wedges(5, 1).hex_mesh(2).unwrap();
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    let c = crate::pipeline::run(&mesh, &options).unwrap();
    let bc = Geometry::new(&mesh, c.bc().unwrap());
    let mc = Geometry::new(&mesh, &c.mc);
    let s = Style {
        width: 480,
        height: 200,
        ..Style::default()
    };
    let image = render::side_by_side(
        &[
            Panel {
                geometry: &bc,
                caption: format!("BC: {} blocks", bc.blocks.len()),
            },
            Panel {
                geometry: &mc,
                caption: format!("MC: {} blocks", mc.blocks.len()),
            },
        ],
        &s,
    );
    assert_eq!((image.width, image.height), (480, 200));
    // Caption text (dark pixels) in the band above each half, models below.
    let dark = |img: &Image, xs: std::ops::Range<u32>, ys: std::ops::Range<u32>| {
        xs.flat_map(|x| ys.clone().map(move |y| (x, y)))
            .filter(|&(x, y)| img.get(x, y) == [40, 40, 40])
            .count()
    };
    assert!(dark(&image, 0..240, 0..20) > 30);
    assert!(dark(&image, 240..480, 0..20) > 30);
    for half in [0..240, 240..480] {
        let drawn = half
            .flat_map(|x| (30..200).map(move |y| (x, y)))
            .filter(|&(x, y)| image.get(x, y) != BACKGROUND)
            .count();
        assert!(drawn > 1000, "{drawn}");
    }
}

#[test]
fn a_parametrization_renders_its_blocks_from_triangles() {
    let hex_mesh = generate::wedges(5, 1).hex_mesh(2).unwrap();
    let raw = generate::tetrahedralize_mesh(&hex_mesh, "wedges.hexex".into());
    let input = ParamInput::build(raw).expect("seamless by construction");
    let run = crate::pipeline::run(&input, &Options::default()).unwrap();
    let g = Geometry::new(&*run.mesh, &run.mc);
    assert!(g.faces.iter().all(|f| f.len == 3));
    let image = render::render(&g, &style(0.8));
    for (b, &c) in block_colours(&g).iter().enumerate() {
        let hits = image.pixels.iter().filter(|&&p| is_shade_of(p, c)).count();
        assert!(hits > 20, "block {b}: colour {c:?} on {hits} pixels");
    }
    assert_eq!(image.get(0, 0), BACKGROUND);
}

/// The bracket seen through its MC as a block mesh, each coarse hex
/// refined 3×3×3.
fn bracket_block_mesh() -> (BlockMesh, Geometry) {
    let mesh = generate::bracket().hex_mesh(3).unwrap();
    let out = crate::pipeline::run(&mesh, &Options::default()).unwrap();
    let m = BlockMesh::from_hex_complex(&mesh, &out.mc).unwrap();
    let g = hexmesh::geometry(&m).unwrap();
    (m, g)
}

#[test]
fn a_block_mesh_draws_block_surfaces_once_per_block() {
    let (m, g) = bracket_block_mesh();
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
fn a_block_mesh_tells_block_edges_from_grid_lines() {
    let (_, g) = bracket_block_mesh();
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
fn a_block_mesh_shows_every_block_colour_and_its_grid_lines() {
    let (_, g) = bracket_block_mesh();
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
fn a_block_mesh_gives_the_same_picture_and_page_bytes() {
    let (_, g) = bracket_block_mesh();
    let (_, h) = bracket_block_mesh();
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

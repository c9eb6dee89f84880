//! Pictures of a complex, rendered on the CPU: flat-shaded blocks with
//! their outlines, optionally exploded from the model's centre, walls
//! coloured by fire distance, singular arcs in bold black; z-buffered and
//! anti-aliased by supersampling, encoded as PNG. Deterministic: the same
//! geometry and style give the same bytes.
//!
//! ```
//! use brushfire::{generate, render, run, Options};
//!
//! let complexes = run(&generate::wedges(5, 1).input(2)?, &Options::default())?;
//! let g = render::Geometry::of(&complexes.mc());
//! let style = render::Style { width: 160, height: 120, ..render::Style::default() };
//! let png = render::render(&g, &style).to_png();
//! assert_eq!(&png[1..4], b"PNG");
//! # Ok::<(), brushfire::Error>(())
//! ```

mod camera;
mod font;
mod geometry;
mod image;
mod palette;
mod raster;

pub(crate) use camera::Camera;
pub use camera::View;
pub use geometry::Geometry;
pub(crate) use geometry::{BlockInfo, Face, Segment};
pub use image::{Image, Rgb};
pub(crate) use palette::{block_colours, distance_colour, shade, BACKGROUND, SINGULAR};

use palette::{pale, wall_colour};
use raster::Canvas;

/// What a picture shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Show {
    /// Blocks in distinct colours with their outlines, inner singular arcs
    /// bold (singular arcs on the boundary, its sharp edges, dark).
    #[default]
    Blocks,
    /// The inner walls, one colour each, with the arcs.
    Walls,
    /// Every arc over the pale model, hidden ones lighter.
    Arcs,
    /// The singular arcs over the pale model, hidden ones lighter.
    Singularities,
    /// The inner walls coloured by how far their fire spread (their reach:
    /// blue near the fire's origin, orange farthest), with the arcs.
    Distance,
}

/// How to draw a picture.
#[derive(Clone, Copy, Debug)]
pub struct Style {
    /// What to show.
    pub show: Show,
    /// The explosion factor: each block moves by this times the vector
    /// from the model's centre to its own.
    pub explode: f64,
    /// Where the camera looks from.
    pub view: View,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            show: Show::Blocks,
            explode: 0.0,
            view: View::default(),
            width: 1024,
            height: 768,
        }
    }
}

/// Samples per pixel along each axis, at most.
const SUPERSAMPLING: u32 = 3;
/// The most samples a picture takes (7 bytes each): large pictures get
/// fewer samples per pixel.
const MAX_SAMPLES: u64 = 40_000_000;

/// Samples per pixel along each axis for a `width` × `height` picture.
fn supersampling(width: u32, height: u32) -> u32 {
    let pixels = u64::from(width) * u64::from(height);
    (1..=SUPERSAMPLING)
        .rev()
        .find(|&s| pixels * u64::from(s * s) <= MAX_SAMPLES)
        .unwrap_or(1)
}
/// Free border around the model, as a share of the picture.
const MARGIN: f64 = 0.04;

/// The camera that fits `g`, exploded as `style` says, into the picture.
pub(crate) fn fit(g: &Geometry, style: &Style) -> Camera {
    Camera::fit(
        style.view,
        g.exploded_corners(style.explode),
        style.width,
        style.height,
        MARGIN,
    )
}

/// Render `g` as `style` says, framed to fit.
pub fn render(g: &Geometry, style: &Style) -> Image {
    render_with(g, style, &fit(g, style))
}

/// Newell's normal of a polygon, normalized (zero for a degenerate one).
fn normal(p: &[[f64; 3]]) -> [f64; 3] {
    let mut n = [0.0; 3];
    for (i, a) in p.iter().enumerate() {
        let b = p[(i + 1) % p.len()];
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 {
        n.map(|v| v / len)
    } else {
        n
    }
}

/// How a segment is drawn: colour and width in pixels where visible, and
/// where hidden (when drawn there).
type Pen = ((Rgb, f64), Option<(Rgb, f64)>);

/// Render `g` as `style` says through `camera`.
pub(crate) fn render_with(g: &Geometry, style: &Style, camera: &Camera) -> Image {
    let (width, height) = (style.width.max(1), style.height.max(1));
    let samples = supersampling(width, height);
    let mut canvas = Canvas::new(width, height, samples, BACKGROUND);
    let colours = block_colours(g);
    draw_faces(&mut canvas, g, style, camera, &colours);
    let scale = (f64::from(width.min(height)) / 600.0).max(0.5);
    draw_segments(&mut canvas, g, style, camera, &colours, scale);
    canvas.resolve()
}

/// The faces, flat-shaded, coloured as `style.show` says.
fn draw_faces(canvas: &mut Canvas, g: &Geometry, style: &Style, camera: &Camera, colours: &[Rgb]) {
    let light = camera.light();
    let dark = match style.show {
        Show::Arcs | Show::Singularities => 0.8,
        _ => 0.45,
    };
    for face in &g.faces {
        let base = match style.show {
            Show::Blocks => colours[face.block as usize],
            Show::Walls if !face.boundary => wall_colour(face.wall),
            Show::Distance if !face.boundary => distance_colour(face.reach / g.max_distance),
            Show::Arcs | Show::Singularities => [244, 244, 244],
            Show::Walls | Show::Distance => continue,
        };
        let world: Vec<[f64; 3]> = face
            .corners()
            .iter()
            .map(|&p| g.exploded(p, face.block, style.explode))
            .collect();
        let n = normal(&world);
        let lit = (n[0] * light[0] + n[1] * light[1] + n[2] * light[2]).abs();
        let colour = shade(base, dark + (1.0 - dark) * lit);
        let screen: Vec<[f64; 3]> = world.iter().map(|&p| camera.project(p)).collect();
        for k in 1..screen.len() - 1 {
            canvas.triangle([screen[0], screen[k], screen[k + 1]], colour);
        }
    }
}

/// The arc edges: a block mesh's grid lines first (thin), hidden parts of
/// arcs next (thin, x-ray, where the style shows them), then visible ones,
/// bold (inner singular) over thin; widths times `scale`.
fn draw_segments(
    canvas: &mut Canvas,
    g: &Geometry,
    style: &Style,
    camera: &Camera,
    colours: &[Rgb],
    scale: f64,
) {
    let pen = |s: &Segment| -> Pen {
        let block = colours[s.block as usize];
        let bold = s.singular && !s.boundary;
        match (style.show, bold) {
            (Show::Blocks, false) if s.singular => (([25, 25, 25], 1.6), None),
            (Show::Blocks, false) => ((shade(block, 0.4), 1.2), None),
            (Show::Blocks, true) => ((SINGULAR, 4.0), None),
            (Show::Walls | Show::Distance, false) => {
                (([70, 70, 70], 1.0), Some(([190, 190, 190], 1.0)))
            }
            (Show::Arcs, false) => ((shade(block, 0.6), 1.5), Some((pale(block, 0.5), 1.0))),
            (Show::Singularities, false) if s.singular => (([60, 60, 60], 2.0), None),
            (Show::Singularities, false) => (([175, 175, 175], 1.0), None),
            (_, true) => ((SINGULAR, 4.0), Some(([90, 90, 90], 2.0))),
        }
    };
    let ends = |s: &Segment| {
        s.ends
            .map(|p| camera.project(g.exploded(p, s.block, style.explode)))
    };
    let bias = 3.0 * scale;
    // A block mesh's grid lines, thin, under everything else (in pictures
    // of blocks only).
    if style.show == Show::Blocks {
        for s in g.segments.iter().filter(|s| s.fine) {
            let [a, b] = ends(s);
            let colour = shade(colours[s.block as usize], 0.62);
            canvas.line(a, b, 0.7 * scale, bias, Some(colour), None);
        }
    }
    let arcs = || g.segments.iter().filter(|s| !s.fine);
    for s in arcs() {
        if let (_, Some((colour, width))) = pen(s) {
            let [a, b] = ends(s);
            canvas.line(a, b, width * scale, bias, None, Some(colour));
        }
    }
    for bold in [false, true] {
        for s in arcs().filter(|s| (s.singular && !s.boundary) == bold) {
            let ((colour, width), _) = pen(s);
            let [a, b] = ends(s);
            canvas.line(a, b, width * scale, bias, Some(colour), None);
        }
    }
}

/// One panel of a side-by-side picture: what to draw and its caption.
pub struct Panel<'a> {
    /// The complex.
    pub geometry: &'a Geometry,
    /// The caption above it.
    pub caption: String,
}

/// The panels next to each other, each with its caption above it, all
/// through cameras of the same scale (so the same model has the same size).
pub fn side_by_side(panels: &[Panel<'_>], style: &Style) -> Image {
    let n = panels.len().max(1) as u32;
    let text_scale = (style.height / 200).max(2);
    let band = 7 * text_scale + 4 * text_scale;
    let panel_style = Style {
        width: (style.width / n).max(1),
        height: style.height.saturating_sub(band).max(1),
        ..*style
    };
    let cameras: Vec<Camera> = panels
        .iter()
        .map(|p| fit(p.geometry, &panel_style))
        .collect();
    let smallest = cameras
        .iter()
        .map(Camera::pixels_per_unit)
        .fold(f64::INFINITY, f64::min);
    let mut out = Image::filled(style.width.max(1), style.height.max(1), BACKGROUND);
    for (i, (p, cam)) in panels.iter().zip(&cameras).enumerate() {
        let same = cam.with_pixels_per_unit(smallest);
        let picture = render_with(p.geometry, &panel_style, &same);
        let x = i as u32 * panel_style.width;
        out.paste(&picture, x, band);
        let w = Image::text_width(&p.caption, text_scale);
        let tx = x + panel_style.width.saturating_sub(w) / 2;
        out.text(&p.caption, tx, 2 * text_scale, text_scale, [40, 40, 40]);
    }
    out
}

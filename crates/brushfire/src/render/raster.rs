//! The rasterizer: a supersampled colour and depth buffer; triangles and
//! thick lines are filled at sample centres and the result is averaged down
//! to pixels (coverage anti-aliasing).

use super::image::{Image, Rgb};

/// A supersampled canvas.
pub struct Canvas {
    width: usize,
    height: usize,
    samples: usize,
    colour: Vec<Rgb>,
    depth: Vec<f32>,
}

/// Signed doubled area of the triangle `a, b, p` in the x–y plane.
fn edge(a: [f64; 3], b: [f64; 3], p: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
}

impl Canvas {
    /// A `width` × `height` picture with `samples` × `samples` samples per
    /// pixel, filled with `background`.
    pub fn new(width: u32, height: u32, samples: u32, background: Rgb) -> Canvas {
        let s = samples.max(1) as usize;
        let (w, h) = (width as usize * s, height as usize * s);
        Canvas {
            width: w,
            height: h,
            samples: s,
            colour: vec![background; w * h],
            depth: vec![f32::INFINITY; w * h],
        }
    }

    /// Fill the triangle with corners in sample coordinates and depth;
    /// a sample takes `colour` (when given) where the triangle is at least
    /// as near as what is there (and its depth when `write_depth`), else
    /// `hidden` (when given).
    fn fill(
        &mut self,
        t: [[f64; 3]; 3],
        colour: Option<Rgb>,
        write_depth: bool,
        hidden: Option<Rgb>,
    ) {
        let area = edge(t[0], t[1], [t[2][0], t[2][1]]);
        if area.abs() < 1e-12 {
            return;
        }
        let x0 = t.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
        let x1 = t.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max);
        let y0 = t.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        let y1 = t.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
        let xa = (x0 - 0.5).ceil().max(0.0) as usize;
        let ya = (y0 - 0.5).ceil().max(0.0) as usize;
        let xb = ((x1 - 0.5).floor() + 1.0).clamp(0.0, self.width as f64) as usize;
        let yb = ((y1 - 0.5).floor() + 1.0).clamp(0.0, self.height as f64) as usize;
        let inv = 1.0 / area;
        // Barycentric weight i at sample (x, y) is dx[i]·x + dy[i]·y + c[i].
        let mut dx = [0.0; 3];
        let mut dy = [0.0; 3];
        let mut c = [0.0; 3];
        for i in 0..3 {
            let (a, b) = (t[(i + 1) % 3], t[(i + 2) % 3]);
            dx[i] = -(b[1] - a[1]) * inv;
            dy[i] = (b[0] - a[0]) * inv;
            c[i] = ((b[1] - a[1]) * a[0] - (b[0] - a[0]) * a[1]) * inv;
        }
        for y in ya..yb {
            let py = y as f64 + 0.5;
            // The span of sample centres where every weight is ≥ 0.
            let (mut lo, mut hi) = (xa as f64 + 0.5, xb as f64 - 0.5);
            let mut empty = false;
            for i in 0..3 {
                let b = dy[i] * py + c[i];
                if dx[i] > 0.0 {
                    lo = lo.max(-b / dx[i]);
                } else if dx[i] < 0.0 {
                    hi = hi.min(-b / dx[i]);
                } else if b < 0.0 {
                    empty = true;
                }
            }
            if empty || lo > hi {
                continue;
            }
            let from = ((lo - 0.5).floor().max(0.0) as usize).max(xa);
            let to = (((hi - 0.5).ceil() + 1.0).max(0.0) as usize).min(xb);
            for x in from..to {
                let px = x as f64 + 0.5;
                let w = [0, 1, 2].map(|i| dx[i] * px + dy[i] * py + c[i]);
                if w[0] < 0.0 || w[1] < 0.0 || w[2] < 0.0 {
                    continue;
                }
                let z = (w[0] * t[0][2] + w[1] * t[1][2] + w[2] * t[2][2]) as f32;
                let i = y * self.width + x;
                if z <= self.depth[i] {
                    if let Some(c) = colour {
                        self.colour[i] = c;
                        if write_depth {
                            self.depth[i] = z;
                        }
                    }
                } else if let Some(h) = hidden {
                    self.colour[i] = h;
                }
            }
        }
    }

    /// Fill a triangle given in pixel coordinates and depth.
    pub fn triangle(&mut self, t: [[f64; 3]; 3], colour: Rgb) {
        let s = self.samples as f64;
        self.fill(
            t.map(|p| [p[0] * s, p[1] * s, p[2] * s]),
            Some(colour),
            true,
            None,
        );
    }

    /// Draw a line `width` pixels wide between two points in pixel
    /// coordinates and depth, pulled `bias` towards the viewer so that it
    /// shows over the faces it lies on. Lines leave the depth buffer alone;
    /// they paint `colour` where visible and `hidden` where hidden (either
    /// may be left out).
    pub fn line(
        &mut self,
        a: [f64; 3],
        b: [f64; 3],
        width: f64,
        bias: f64,
        colour: Option<Rgb>,
        hidden: Option<Rgb>,
    ) {
        let s = self.samples as f64;
        let (a, b) = (a.map(|v| v * s), b.map(|v| v * s));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 1e-9 {
            return;
        }
        let r = width * s / 2.0;
        let (ux, uy) = (dx / len * r, dy / len * r);
        let z = |p: [f64; 3]| p[2] - bias * s;
        let corner = |p: [f64; 3], sx: f64, sy: f64| {
            [p[0] + sx * ux - sy * uy, p[1] + sx * uy + sy * ux, z(p)]
        };
        let q = [
            corner(a, -1.0, -1.0),
            corner(b, 1.0, -1.0),
            corner(b, 1.0, 1.0),
            corner(a, -1.0, 1.0),
        ];
        self.fill([q[0], q[1], q[2]], colour, false, hidden);
        self.fill([q[0], q[2], q[3]], colour, false, hidden);
    }

    /// Average the samples of each pixel.
    pub fn resolve(&self) -> Image {
        let s = self.samples;
        let (w, h) = (self.width / s, self.height / s);
        let n = (s * s) as u32;
        let mut pixels = Vec::with_capacity(w * h);
        for y in 0..h {
            for x in 0..w {
                let mut sum = [0u32; 3];
                for sy in 0..s {
                    let row = (y * s + sy) * self.width + x * s;
                    for c in &self.colour[row..row + s] {
                        for k in 0..3 {
                            sum[k] += u32::from(c[k]);
                        }
                    }
                }
                pixels.push(sum.map(|v| ((v + n / 2) / n) as u8));
            }
        }
        Image {
            width: w as u32,
            height: h as u32,
            pixels,
        }
    }
}

//! The camera: an orthographic view from a direction given by azimuth and
//! elevation (z up), scaled and centred to fit what it looks at.

/// Where the camera looks from, in degrees: azimuth about the z axis
/// (0 looks from +x towards −x), elevation above the x–y plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Degrees about z.
    pub azimuth: f64,
    /// Degrees above the x–y plane, within ±89.
    pub elevation: f64,
}

impl Default for View {
    fn default() -> Self {
        View {
            azimuth: 35.0,
            elevation: 25.0,
        }
    }
}

/// An orthographic camera mapping model space to pixels.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    right: [f64; 3],
    up: [f64; 3],
    forward: [f64; 3],
    /// Pixels per model unit.
    scale: f64,
    /// The model-space screen coordinates at the picture's centre.
    centre: [f64; 2],
    width: f64,
    height: f64,
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl Camera {
    /// A camera looking from `view` at `points`, fitting them into a
    /// `width` × `height` picture with `margin` (a fraction of the smaller
    /// side) left free around them.
    pub fn fit(
        view: View,
        points: impl Iterator<Item = [f64; 3]>,
        width: u32,
        height: u32,
        margin: f64,
    ) -> Camera {
        let az = view.azimuth.to_radians();
        let el = view.elevation.clamp(-89.0, 89.0).to_radians();
        let eye = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
        let forward = eye.map(|e| -e);
        let right = [-az.sin(), az.cos(), 0.0];
        let up = [-el.sin() * az.cos(), -el.sin() * az.sin(), el.cos()];
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in points {
            let s = [dot(p, right), dot(p, up)];
            for k in 0..2 {
                lo[k] = lo[k].min(s[k]);
                hi[k] = hi[k].max(s[k]);
            }
        }
        if lo[0] > hi[0] {
            lo = [-1.0; 2];
            hi = [1.0; 2];
        }
        let (w, h) = (f64::from(width), f64::from(height));
        let free = 1.0 - 2.0 * margin;
        let extent = [(hi[0] - lo[0]).max(1e-12), (hi[1] - lo[1]).max(1e-12)];
        let scale = (free * w / extent[0]).min(free * h / extent[1]);
        Camera {
            right,
            up,
            forward,
            scale,
            centre: [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0],
            width: w,
            height: h,
        }
    }

    /// The same camera with another scale (same centre and picture size).
    pub fn with_pixels_per_unit(&self, scale: f64) -> Camera {
        Camera { scale, ..*self }
    }

    /// Pixel coordinates (x right, y down) and depth (larger is farther) of `p`.
    pub fn project(&self, p: [f64; 3]) -> [f64; 3] {
        [
            self.width / 2.0 + (dot(p, self.right) - self.centre[0]) * self.scale,
            self.height / 2.0 - (dot(p, self.up) - self.centre[1]) * self.scale,
            dot(p, self.forward) * self.scale,
        ]
    }

    /// The direction light comes from: over the viewer's left shoulder.
    pub fn light(&self) -> [f64; 3] {
        let l =
            [0, 1, 2].map(|k| -0.8 * self.forward[k] + 0.45 * self.up[k] - 0.35 * self.right[k]);
        let n = dot(l, l).sqrt();
        l.map(|v| v / n)
    }

    /// Pixels per model unit.
    pub fn pixels_per_unit(&self) -> f64 {
        self.scale
    }
}

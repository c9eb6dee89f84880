//! Pictures: RGB pixels, PNG bytes, labels, side-by-side composition.

use super::font::{glyph, GLYPH};

/// An 8-bit RGB colour.
pub type Rgb = [u8; 3];

/// An RGB picture, rows top first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` pixels, row by row.
    pub pixels: Vec<Rgb>,
}

impl Image {
    /// A picture filled with `colour`.
    pub fn filled(width: u32, height: u32, colour: Rgb) -> Image {
        Image {
            width,
            height,
            pixels: vec![colour; width as usize * height as usize],
        }
    }

    /// The pixel at column `x`, row `y`.
    pub fn get(&self, x: u32, y: u32) -> Rgb {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// The PNG encoding (8-bit RGB; the same picture gives the same bytes).
    /// Panics on a picture without pixels (width or height 0), which PNG
    /// cannot hold; the renderers make at least 1 × 1.
    pub fn to_png(&self) -> Vec<u8> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Best);
        let data: Vec<u8> = self.pixels.iter().flatten().copied().collect();
        // Writing into memory fails only on sizes PNG cannot hold.
        let written = encoder
            .write_header()
            .and_then(|mut w| w.write_image_data(&data));
        assert!(
            written.is_ok(),
            "PNG encoding of {}×{}",
            self.width,
            self.height
        );
        out
    }

    /// Copy `other` into this picture with its top-left corner at `(x, y)`.
    pub fn paste(&mut self, other: &Image, x: u32, y: u32) {
        for oy in 0..other.height.min(self.height.saturating_sub(y)) {
            for ox in 0..other.width.min(self.width.saturating_sub(x)) {
                let i = (y + oy) as usize * self.width as usize + (x + ox) as usize;
                self.pixels[i] = other.get(ox, oy);
            }
        }
    }

    /// Write `text` with its top-left corner at `(x, y)`, each font pixel
    /// `scale` pixels wide.
    pub fn text(&mut self, text: &str, x: u32, y: u32, scale: u32, colour: Rgb) {
        for (i, c) in text.chars().enumerate() {
            let gx = x + i as u32 * (GLYPH.0 + 1) * scale;
            for (row, bits) in glyph(c).iter().enumerate() {
                for col in 0..GLYPH.0 {
                    if bits & (0x10 >> col) == 0 {
                        continue;
                    }
                    for dy in 0..scale {
                        for dx in 0..scale {
                            let (px, py) = (gx + col * scale + dx, y + row as u32 * scale + dy);
                            if px < self.width && py < self.height {
                                self.pixels[py as usize * self.width as usize + px as usize] =
                                    colour;
                            }
                        }
                    }
                }
            }
        }
    }

    /// The width in pixels of `text` at `scale`.
    pub fn text_width(text: &str, scale: u32) -> u32 {
        (text.chars().count() as u32 * (GLYPH.0 + 1)).saturating_sub(1) * scale
    }

    /// The smallest box `[x0, y0, x1, y1]` (inclusive) holding every pixel
    /// that differs from `background`, or `None` for an empty picture.
    pub fn content_box(&self, background: Rgb) -> Option<[u32; 4]> {
        let mut b: Option<[u32; 4]> = None;
        for y in 0..self.height {
            for x in 0..self.width {
                if self.get(x, y) != background {
                    let e = b.get_or_insert([x, y, x, y]);
                    e[0] = e[0].min(x);
                    e[1] = e[1].min(y);
                    e[2] = e[2].max(x);
                    e[3] = e[3].max(y);
                }
            }
        }
        b
    }
}

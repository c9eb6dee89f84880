//! Colours: well-separated block colours (no two neighbours alike), a ramp
//! for fire distances, flat shading.

use super::geometry::Geometry;
use super::image::Rgb;

/// The white of the background.
pub const BACKGROUND: Rgb = [255, 255, 255];
/// Singular arcs.
pub const SINGULAR: Rgb = [0, 0, 0];

/// A colour from hue (turns), saturation and value.
fn hsv(h: f64, s: f64, v: f64) -> Rgb {
    let h6 = (h.rem_euclid(1.0)) * 6.0;
    let f = h6 - h6.floor();
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
    let (r, g, b) = match h6 as u32 {
        0 => (v, t, p),
        1 => (q, v, p),
        2 => (p, v, t),
        3 => (p, q, v),
        4 => (t, p, v),
        _ => (v, p, q),
    };
    [r, g, b].map(|c| (c * 255.0).round() as u8)
}

/// The block colours: 10 hues at two strengths, consecutive entries far
/// apart in hue.
fn palette() -> Vec<Rgb> {
    (0..20)
        .map(|i| {
            let hue = f64::from((i * 3) % 10) / 10.0 + 0.02;
            if i % 2 == 0 {
                hsv(hue, 0.70, 0.95)
            } else {
                hsv(hue + 0.05, 0.85, 0.70)
            }
        })
        .collect()
}

/// One colour per block: each block takes the least used palette colour
/// that none of its already coloured neighbours has (so up to 20 blocks all
/// differ, and neighbours always differ when the palette allows).
pub fn block_colours(g: &Geometry) -> Vec<Rgb> {
    let palette = palette();
    let mut used = vec![0usize; palette.len()];
    let mut choice: Vec<usize> = Vec::with_capacity(g.blocks.len());
    for (b, info) in g.blocks.iter().enumerate() {
        let taken: Vec<usize> = info
            .neighbours
            .iter()
            .filter(|&&n| (n as usize) < b)
            .map(|&n| choice[n as usize])
            .collect();
        let pick = (0..palette.len())
            .filter(|c| !taken.contains(c))
            .min_by_key(|&c| (used[c], c))
            .unwrap_or(b % palette.len());
        used[pick] += 1;
        choice.push(pick);
    }
    choice.into_iter().map(|c| palette[c]).collect()
}

/// A colour per wall, from the same palette (walls in id order).
pub fn wall_colour(wall: u32) -> Rgb {
    let p = palette();
    p[wall as usize % p.len()]
}

/// The fire-distance ramp at `t` in `[0, 1]`: blue (at the fire's origin)
/// through teal and green to orange (farthest).
pub fn distance_colour(t: f64) -> Rgb {
    const STOPS: [Rgb; 4] = [
        [45, 60, 170],
        [30, 165, 190],
        [150, 210, 80],
        [250, 150, 40],
    ];
    let x = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [0, 1, 2].map(|k| (f64::from(a[k]) * (1.0 - f) + f64::from(b[k]) * f).round() as u8)
}

/// `c` lit at `intensity` (0 black, 1 as is).
pub fn shade(c: Rgb, intensity: f64) -> Rgb {
    c.map(|v| (f64::from(v) * intensity).round().clamp(0.0, 255.0) as u8)
}

/// `c` mixed with white, `t` of the way.
pub fn pale(c: Rgb, t: f64) -> Rgb {
    c.map(|v| (f64::from(v) + (255.0 - f64::from(v)) * t).round() as u8)
}

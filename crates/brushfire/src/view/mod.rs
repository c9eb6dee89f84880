//! The viewer: one self-contained HTML page (no network, no external
//! scripts) with a small WebGL program to orbit, zoom and explode the
//! complexes of one input, toggle blocks, inner walls, arcs and singular
//! arcs, pick a block for its dimensions and neighbours, and switch between
//! complexes (MC, BC, …) or show two of them side by side with one camera.
//! The geometry is embedded as JSON with base64 arrays; the page's script
//! is `viewer.html` beside this file.
//!
//! For tests (and links to a view) the page reads any part of
//! `#explode=F&az=A&el=E&zoom=Z&complex=I&other=J&compare=1`
//! `&blocks=1&walls=0&arcs=1&singular=1&pick=X,Y` from its URL (`pick`
//! clicks at that point once drawn) and reports in its title:
//! `brushfire view ok drawn=N` (N pixels differ from the background),
//! followed by ` picked=B` (the block clicked, or −1) after a pick, or
//! `brushfire view error: …`.

use serde_json::{json, Value};

use crate::render::{block_colours, Geometry};

const TEMPLATE: &str = include_str!("viewer.html");
const SLOT: &str = "/*BRUSHFIRE-DATA*/";

/// One complex shown by the page.
pub struct Shown<'a> {
    /// Its name in the page ("MC", "BC", …).
    pub name: &'a str,
    /// Its geometry.
    pub geometry: &'a Geometry,
}

/// Base64 of `bytes` (standard alphabet, padded).
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(char::from(ALPHABET[(n >> (18 - 6 * i)) as usize & 63]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn f32s(values: &[f32]) -> String {
    base64(
        &values
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect::<Vec<u8>>(),
    )
}

fn u32s(values: &[u32]) -> String {
    base64(
        &values
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect::<Vec<u8>>(),
    )
}

/// One complex as the page's JSON: coordinates centred on the model and
/// scaled to radius 1.
fn complex_json(s: &Shown<'_>) -> Value {
    let g = s.geometry;
    // Centred on the middle of the bounding box (explosions still push
    // away from the centroid: the offsets are differences).
    let [lo, hi] = g.bounds(0.0);
    let c = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0);
    let radius = g
        .exploded_corners(0.0)
        .map(|p| ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2)).sqrt())
        .fold(1e-12, f64::max);
    let local = |p: [f64; 3]| [0, 1, 2].map(|k| ((p[k] - c[k]) / radius) as f32);
    let (mut tri, mut tri_block, mut tri_dist) = (vec![], vec![], vec![]);
    // Inner walls first, then the boundary: two ranges for the page to draw.
    let inner = g.faces.iter().filter(|f| !f.boundary);
    let mut inner_triangles = 0;
    for f in inner.chain(g.faces.iter().filter(|f| f.boundary)) {
        let corners = f.corners();
        for k in 1..corners.len() - 1 {
            for v in [corners[0], corners[k], corners[k + 1]] {
                tri.extend(local(g.points[v as usize]));
            }
            tri_block.push(f.block);
            tri_dist.push((f.reach / g.max_distance) as f32);
            inner_triangles += usize::from(!f.boundary);
        }
    }
    let (mut seg, mut seg_block, mut seg_kind) = (vec![], vec![], vec![]);
    for s in &g.segments {
        for v in s.ends {
            seg.extend(local(g.points[v as usize]));
        }
        seg_block.push(s.block);
        seg_kind.push(match (s.fine, s.singular, s.boundary) {
            (true, _, _) => 3,
            (false, false, _) => 0u8,
            (false, true, true) => 1,
            (false, true, false) => 2,
        });
    }
    let info: Vec<Value> = g
        .blocks
        .iter()
        .map(|b| {
            let offset = [0, 1, 2].map(|k| (b.centroid[k] - g.centroid[k]) / radius);
            json!({
                "c": offset,
                "d": b.dims,
                "n": b.cells,
                "nb": b.neighbours,
            })
        })
        .collect();
    json!({
        "name": s.name,
        "tri": f32s(&tri),
        "triBlock": u32s(&tri_block),
        "triDist": f32s(&tri_dist),
        "innerTriangles": inner_triangles,
        "seg": f32s(&seg),
        "segBlock": u32s(&seg_block),
        "segKind": base64(&seg_kind),
        "info": info,
        "colours": block_colours(g),
    })
}

/// The page showing `complexes` of the input called `name`.
pub fn page(name: &str, complexes: &[Shown<'_>]) -> String {
    let data = json!({
        "name": name,
        "complexes": complexes.iter().map(complex_json).collect::<Vec<_>>(),
    });
    // `</` would end the script element early; `<\/` is the same JSON.
    let text = data.to_string().replace("</", "<\\/");
    TEMPLATE.replacen(SLOT, &text, 1)
}

#[cfg(test)]
mod tests {
    use super::base64;

    #[test]
    fn base64_pads_and_matches_known_values() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }
}

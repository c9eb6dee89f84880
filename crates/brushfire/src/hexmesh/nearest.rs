//! Nearest points on triangle soups and polylines through a uniform grid of
//! buckets: a query looks at rings of buckets around its own until nothing
//! unseen can be nearer, so it costs about the primitives near the answer.

/// A primitive with a nearest-point query.
pub(crate) trait Primitive {
    /// Its bounding box `[low, high]`.
    fn bounds(&self) -> [[f64; 3]; 2];
    /// Its point nearest to `q`.
    fn nearest(&self, q: [f64; 3]) -> [f64; 3];
}

/// A line segment.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Segment(pub [[f64; 3]; 2]);

/// A triangle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Triangle(pub [[f64; 3]; 3]);

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn along(a: [f64; 3], d: [f64; 3], t: f64) -> [f64; 3] {
    [a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]]
}

fn distance2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

fn bounds_of(points: &[[f64; 3]]) -> [[f64; 3]; 2] {
    let mut b = [[f64::INFINITY; 3], [f64::NEG_INFINITY; 3]];
    for p in points {
        for i in 0..3 {
            b[0][i] = b[0][i].min(p[i]);
            b[1][i] = b[1][i].max(p[i]);
        }
    }
    b
}

impl Primitive for Segment {
    fn bounds(&self) -> [[f64; 3]; 2] {
        bounds_of(&self.0)
    }

    fn nearest(&self, q: [f64; 3]) -> [f64; 3] {
        let [a, b] = self.0;
        let d = sub(b, a);
        let len2 = dot(d, d);
        if len2 == 0.0 {
            return a;
        }
        along(a, d, (dot(sub(q, a), d) / len2).clamp(0.0, 1.0))
    }
}

impl Primitive for Triangle {
    fn bounds(&self) -> [[f64; 3]; 2] {
        bounds_of(&self.0)
    }

    /// By the regions of the triangle's plane: the vertices, the edges, or
    /// the inside, decided from barycentric-like dot products.
    fn nearest(&self, q: [f64; 3]) -> [f64; 3] {
        let [a, b, c] = self.0;
        let (ab, ac, aq) = (sub(b, a), sub(c, a), sub(q, a));
        let (d1, d2) = (dot(ab, aq), dot(ac, aq));
        if d1 <= 0.0 && d2 <= 0.0 {
            return a;
        }
        let bq = sub(q, b);
        let (d3, d4) = (dot(ab, bq), dot(ac, bq));
        if d3 >= 0.0 && d4 <= d3 {
            return b;
        }
        let vc = d1 * d4 - d3 * d2;
        if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
            return along(a, ab, d1 / (d1 - d3));
        }
        let cq = sub(q, c);
        let (d5, d6) = (dot(ab, cq), dot(ac, cq));
        if d6 >= 0.0 && d5 <= d6 {
            return c;
        }
        let vb = d5 * d2 - d1 * d6;
        if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
            return along(a, ac, d2 / (d2 - d6));
        }
        let va = d3 * d6 - d5 * d4;
        if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
            return along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
        }
        let total = va + vb + vc;
        if total == 0.0 || !total.is_finite() {
            // A degenerate triangle: its nearest edge point will do.
            return [[a, b], [b, c], [c, a]]
                .into_iter()
                .map(|s| Segment(s).nearest(q))
                .min_by(|x, y| distance2(*x, q).total_cmp(&distance2(*y, q)))
                .unwrap_or(a);
        }
        let (v, w) = (vb / total, vc / total);
        [
            a[0] + ab[0] * v + ac[0] * w,
            a[1] + ab[1] * v + ac[1] * w,
            a[2] + ab[2] * v + ac[2] * w,
        ]
    }
}

/// The buckets of a box of cells `[low, high]` in a grid of `dims`.
fn cells_in(dims: [usize; 3], [lo, hi]: [[usize; 3]; 2]) -> impl Iterator<Item = usize> {
    (lo[2]..=hi[2]).flat_map(move |k| {
        (lo[1]..=hi[1])
            .flat_map(move |j| (lo[0]..=hi[0]).map(move |i| i + dims[0] * (j + dims[1] * k)))
    })
}

/// Primitives bucketed in a uniform grid.
#[derive(Clone, Debug)]
pub(crate) struct NearestIndex<P> {
    items: Vec<P>,
    low: [f64; 3],
    cell: f64,
    dims: [usize; 3],
    /// Bucket `i` holds `members[starts[i]..starts[i + 1]]`.
    starts: Vec<u32>,
    members: Vec<u32>,
}

impl<P: Primitive> NearestIndex<P> {
    /// Bucket `items`: cells about twice the mean primitive size, at most a
    /// few per primitive.
    pub fn new(items: Vec<P>) -> NearestIndex<P> {
        let boxes: Vec<[[f64; 3]; 2]> = items.iter().map(P::bounds).collect();
        let all = bounds_of(&boxes.iter().flatten().copied().collect::<Vec<_>>());
        let (low, high) = if items.is_empty() {
            ([0.0; 3], [0.0; 3])
        } else {
            (all[0], all[1])
        };
        let span: [f64; 3] = std::array::from_fn(|i| (high[i] - low[i]).max(0.0));
        let mean = boxes
            .iter()
            .map(|b| (0..3).map(|i| b[1][i] - b[0][i]).fold(0.0, f64::max))
            .sum::<f64>()
            / items.len().max(1) as f64;
        let largest = span.iter().copied().fold(0.0, f64::max);
        let mut cell = (2.0 * mean).max(largest * 1e-6).max(f64::MIN_POSITIVE);
        let limit = 4 * items.len() + 64;
        let count = |cell: f64| -> [usize; 3] { span.map(|s| (s / cell) as usize + 1) };
        while count(cell).iter().product::<usize>() > limit {
            cell *= 1.5;
        }
        let dims = count(cell);
        let mut index = NearestIndex {
            items,
            low,
            cell,
            dims,
            starts: vec![0; dims.iter().product::<usize>() + 1],
            members: Vec::new(),
        };
        let ranges: Vec<[[usize; 3]; 2]> = boxes
            .iter()
            .map(|b| [index.cell_of(b[0]), index.cell_of(b[1])])
            .collect();
        for r in &ranges {
            for i in cells_in(dims, *r) {
                index.starts[i + 1] += 1;
            }
        }
        for i in 0..index.starts.len() - 1 {
            index.starts[i + 1] += index.starts[i];
        }
        let mut fill = index.starts.clone();
        index.members = vec![0; *index.starts.last().unwrap_or(&0) as usize];
        for (p, r) in ranges.iter().enumerate() {
            for i in cells_in(dims, *r) {
                index.members[fill[i] as usize] = p as u32;
                fill[i] += 1;
            }
        }
        index
    }

    /// The cell holding `p`, clamped to the grid.
    fn cell_of(&self, p: [f64; 3]) -> [usize; 3] {
        std::array::from_fn(|i| {
            let x = ((p[i] - self.low[i]) / self.cell).floor();
            if x.is_nan() || x < 0.0 {
                0
            } else {
                (x as usize).min(self.dims[i] - 1)
            }
        })
    }

    /// The point of the primitives nearest to `q` (ties to the lowest
    /// primitive), or `q` itself when there are none.
    pub fn nearest(&self, q: [f64; 3]) -> [f64; 3] {
        if self.items.is_empty() {
            return q;
        }
        let c = self.cell_of(q);
        let mut best: Option<(f64, u32, [f64; 3])> = None;
        for r in 0.. {
            let lo: [usize; 3] = std::array::from_fn(|i| c[i].saturating_sub(r));
            let hi: [usize; 3] = std::array::from_fn(|i| (c[i] + r).min(self.dims[i] - 1));
            for k in lo[2]..=hi[2] {
                for j in lo[1]..=hi[1] {
                    for i in lo[0]..=hi[0] {
                        let ring = [i.abs_diff(c[0]), j.abs_diff(c[1]), k.abs_diff(c[2])];
                        if ring.into_iter().max() != Some(r) {
                            continue;
                        }
                        let b = i + self.dims[0] * (j + self.dims[1] * k);
                        for &m in
                            &self.members[self.starts[b] as usize..self.starts[b + 1] as usize]
                        {
                            let p = self.items[m as usize].nearest(q);
                            let d = distance2(p, q);
                            if best.is_none_or(|(bd, bm, _)| d < bd || (d == bd && m < bm)) {
                                best = Some((d, m, p));
                            }
                        }
                    }
                }
            }
            // Anything unseen lies beyond the searched box, on a side where
            // the grid goes on.
            let mut bound = f64::INFINITY;
            for i in 0..3 {
                if lo[i] > 0 {
                    bound = bound.min(q[i] - (self.low[i] + lo[i] as f64 * self.cell));
                }
                if hi[i] + 1 < self.dims[i] {
                    bound = bound.min(self.low[i] + (hi[i] + 1) as f64 * self.cell - q[i]);
                }
            }
            if let Some((d, _, p)) = best {
                if bound == f64::INFINITY || d <= bound.max(0.0).powi(2) {
                    return p;
                }
            } else if bound == f64::INFINITY {
                break;
            }
        }
        best.map_or(q, |(_, _, p)| p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic stream of numbers in [0, 1).
    fn noise(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn triangle_regions_give_the_nearest_point() {
        let t = Triangle([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]]);
        assert_eq!(t.nearest([0.5, 0.5, 3.0]), [0.5, 0.5, 0.0]);
        assert_eq!(t.nearest([-1.0, -1.0, 0.0]), [0.0, 0.0, 0.0]);
        assert_eq!(t.nearest([3.0, -1.0, 1.0]), [2.0, 0.0, 0.0]);
        assert_eq!(t.nearest([1.0, -5.0, 0.0]), [1.0, 0.0, 0.0]);
        assert_eq!(t.nearest([2.0, 2.0, 0.0]), [1.0, 1.0, 0.0]);
    }

    #[test]
    fn the_grid_finds_what_brute_force_finds() {
        let mut seed = 7u64;
        let mut tris = Vec::new();
        for _ in 0..300 {
            let a = [0, 1, 2].map(|_| 10.0 * noise(&mut seed));
            let t = [
                a,
                a.map(|x| x + noise(&mut seed)),
                a.map(|x| x - noise(&mut seed)),
            ];
            tris.push(Triangle(t));
        }
        let index = NearestIndex::new(tris.clone());
        for _ in 0..500 {
            let q = [0, 1, 2].map(|_| 14.0 * noise(&mut seed) - 2.0);
            let got = distance2(index.nearest(q), q);
            let want = tris
                .iter()
                .map(|t| distance2(t.nearest(q), q))
                .fold(f64::INFINITY, f64::min);
            assert!(
                (got - want).abs() <= 1e-12 * (1.0 + want),
                "{q:?}: {got} vs {want}"
            );
        }
    }
}

//! Exact convex polytopes inside one tet, in barycentric coordinates of its
//! corners: clipping by half-spaces (a tet cut by a convex cell is the
//! intersection with the cell's half-spaces) and the pulling triangulation,
//! which cuts a face the same way from whichever polytope it is seen.

use std::collections::HashMap;

use crate::exact::Rational;
use crate::shapes::tet::TET_FACETS;

/// Barycentric coordinates over a tet's four corners (they add up to 1).
pub(crate) type Bary = [Rational; 4];

/// A convex polytope with an interior, inside a tet: its vertices (each an
/// extreme point) and its faces, each a cycle of vertex indices holding
/// every vertex that lies on it.
#[derive(Clone, Debug)]
pub(crate) struct Polytope {
    /// Vertices, in barycentric coordinates of the tet.
    pub vertices: Vec<Bary>,
    /// Faces as cycles of indices into `vertices`.
    pub faces: Vec<Vec<usize>>,
}

/// What is left of a polytope on one side of a plane.
#[derive(Clone, Debug)]
pub(crate) enum Clipped {
    /// All of it.
    Whole,
    /// Nothing with an interior.
    Empty,
    /// A proper part.
    Part(Polytope),
}

/// `Σ_k b_k h_k`: an affine function with values `h` at the corners, at `b`.
pub(crate) fn value(b: &Bary, h: &[Rational; 4]) -> Rational {
    let mut sum = Rational::ZERO;
    for k in 0..4 {
        if !b[k].is_zero() && !h[k].is_zero() {
            sum = &sum + &(&b[k] * &h[k]);
        }
    }
    sum
}

impl Polytope {
    /// The whole tet.
    pub fn tet() -> Polytope {
        let vertices = (0..4)
            .map(|k| {
                std::array::from_fn(|i| {
                    if i == k {
                        Rational::ONE
                    } else {
                        Rational::ZERO
                    }
                })
            })
            .collect();
        let faces = TET_FACETS.iter().map(|f| f.to_vec()).collect();
        Polytope { vertices, faces }
    }

    /// The part where the affine function with values `h` at the tet's
    /// corners is at least 0. Errs (a bug) when the faces on the cutting
    /// plane do not close into one polygon.
    pub fn clip(&self, h: &[Rational; 4]) -> Result<Clipped, String> {
        let values: Vec<Rational> = self.vertices.iter().map(|b| value(b, h)).collect();
        let sign: Vec<i32> = values.iter().map(Rational::signum).collect();
        if sign.iter().all(|&s| s >= 0) {
            return Ok(Clipped::Whole);
        }
        if sign.iter().all(|&s| s <= 0) {
            return Ok(Clipped::Empty);
        }
        let mut vertices: Vec<Bary> = Vec::new();
        let mut on_plane: Vec<bool> = Vec::new();
        let mut kept: Vec<Option<usize>> = vec![None; self.vertices.len()];
        for (k, b) in self.vertices.iter().enumerate() {
            if sign[k] >= 0 {
                kept[k] = Some(vertices.len());
                vertices.push(b.clone());
                on_plane.push(sign[k] == 0);
            }
        }
        let mut crossing: HashMap<(usize, usize), usize> = HashMap::new();
        let mut faces: Vec<Vec<usize>> = Vec::new();
        for face in &self.faces {
            let mut out = Vec::with_capacity(face.len() + 1);
            for (i, &a) in face.iter().enumerate() {
                let b = face[(i + 1) % face.len()];
                if let Some(x) = kept[a] {
                    out.push(x);
                }
                if sign[a] * sign[b] < 0 {
                    let id = *crossing.entry((a.min(b), a.max(b))).or_insert_with(|| {
                        // t = h_a / (h_a − h_b) of the way from a to b.
                        let t = &values[a] / &(&values[a] - &values[b]);
                        let (pa, pb) = (&self.vertices[a], &self.vertices[b]);
                        vertices.push(std::array::from_fn(|k| &pa[k] + &(&t * &(&pb[k] - &pa[k]))));
                        on_plane.push(true);
                        vertices.len() - 1
                    });
                    out.push(id);
                }
            }
            if out.len() >= 3 {
                faces.push(out);
            }
        }
        let cap = cap(&faces, &on_plane)?;
        faces.push(cap);
        Ok(Clipped::Part(compact(vertices, faces)))
    }

    /// The pulling triangulation with the vertices ranked by `rank`: every
    /// face not holding the lowest vertex, fanned from its own lowest
    /// vertex, coned to the lowest vertex. A face's fan depends only on its
    /// vertex set and the ranks, so two polytopes that share a face cut it
    /// alike. Tets as vertex indices, in either orientation.
    pub fn pulling(&self, rank: &[u32]) -> Vec<[usize; 4]> {
        let lowest = |vs: &[usize]| {
            *vs.iter()
                .min_by_key(|&&v| rank[v])
                .expect("a face has vertices")
        };
        let all: Vec<usize> = (0..self.vertices.len()).collect();
        let apex = lowest(&all);
        let mut out = Vec::new();
        for face in &self.faces {
            if face.contains(&apex) {
                continue;
            }
            let w = lowest(face);
            let at = face
                .iter()
                .position(|&v| v == w)
                .expect("lowest is on the face");
            let n = face.len();
            for i in 1..n - 1 {
                out.push([apex, w, face[(at + i) % n], face[(at + i + 1) % n]]);
            }
        }
        out
    }
}

/// The face on the cutting plane: the edges of the clipped faces between
/// two points on the plane, chained into a cycle.
fn cap(faces: &[Vec<usize>], on_plane: &[bool]) -> Result<Vec<usize>, String> {
    let mut next: HashMap<usize, Vec<usize>> = HashMap::new();
    for face in faces {
        for (i, &a) in face.iter().enumerate() {
            let b = face[(i + 1) % face.len()];
            if on_plane[a] && on_plane[b] {
                next.entry(a).or_default().push(b);
                next.entry(b).or_default().push(a);
            }
        }
    }
    if next.len() < 3 || next.values().any(|n| n.len() != 2) {
        return Err(format!(
            "the cut is no polygon ({} points on it)",
            next.len()
        ));
    }
    let start = *next.keys().min().expect("points on the plane");
    let mut cycle = vec![start];
    let mut prev = start;
    let mut at = next[&start][0];
    while at != start {
        if cycle.len() > next.len() {
            return Err("the cut does not close".into());
        }
        cycle.push(at);
        let n = &next[&at];
        let step = if n[0] == prev { n[1] } else { n[0] };
        prev = at;
        at = step;
    }
    if cycle.len() != next.len() {
        return Err("the cut falls into several cycles".into());
    }
    Ok(cycle)
}

/// Drop the vertices no face holds and renumber.
fn compact(vertices: Vec<Bary>, faces: Vec<Vec<usize>>) -> Polytope {
    let mut used = vec![None; vertices.len()];
    let mut kept = Vec::new();
    for &v in faces.iter().flatten() {
        if used[v].is_none() {
            used[v] = Some(kept.len());
            kept.push(v);
        }
    }
    let mut slots: Vec<Option<Bary>> = vertices.into_iter().map(Some).collect();
    let vertices = kept
        .iter()
        .map(|&v| slots[v].take().expect("each once"))
        .collect();
    let faces = faces
        .into_iter()
        .map(|f| f.into_iter().map(|v| used[v].expect("used")).collect())
        .collect();
    Polytope { vertices, faces }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    /// Six times the volume of a tet given in barycentric coordinates of
    /// the unit corner tet (0, e1, e2, e3): the determinant of the last
    /// three coordinates' differences.
    fn volume6(t: [&Bary; 4]) -> Rational {
        let d: [[Rational; 3]; 3] =
            std::array::from_fn(|k| std::array::from_fn(|i| &t[k + 1][i + 1] - &t[0][i + 1]));
        let c = |i: usize, j: usize| &(&d[1][i] * &d[2][j]) - &(&d[1][j] * &d[2][i]);
        &(&(&d[0][0] * &c(1, 2)) + &(&d[0][1] * &c(2, 0))) + &(&d[0][2] * &c(0, 1))
    }

    fn volume(p: &Polytope) -> Rational {
        let rank: Vec<u32> = (0..p.vertices.len() as u32).collect();
        p.pulling(&rank)
            .iter()
            .map(|t| volume6(t.map(|v| &p.vertices[v])).abs())
            .sum()
    }

    #[test]
    fn a_plane_through_the_middle_halves_the_volume() {
        // λ1 − λ2 ≥ 0: the plane through corners 0 and 3 and the middle of edge 1–2.
        let h = [
            Rational::ZERO,
            Rational::ONE,
            -Rational::ONE,
            Rational::ZERO,
        ];
        let Clipped::Part(half) = Polytope::tet().clip(&h).unwrap() else {
            panic!("a proper part")
        };
        assert_eq!(half.vertices.len(), 4);
        assert_eq!(half.faces.len(), 4);
        assert_eq!(volume(&half), r(1, 2));
        let other = h.map(|x| -x);
        let Clipped::Part(rest) = Polytope::tet().clip(&other).unwrap() else {
            panic!("a proper part")
        };
        assert_eq!(&volume(&half) + &volume(&rest), Rational::ONE);
    }

    #[test]
    fn clipping_twice_keeps_volumes_and_corners_exact() {
        // Cut off corner 0 (λ0 ≤ 1/2), then a slab across it.
        let a = [r(-1, 2), r(1, 2), r(1, 2), r(1, 2)];
        let b = [r(1, 3), r(1, 3), r(-2, 3), r(1, 3)];
        let Clipped::Part(p) = Polytope::tet().clip(&a).unwrap() else {
            panic!()
        };
        assert_eq!(volume(&p), r(7, 8));
        assert_eq!(p.vertices.len(), 6);
        let Clipped::Part(q) = p.clip(&b).unwrap() else {
            panic!()
        };
        let Clipped::Part(q2) = p.clip(&b.clone().map(|x| -x)).unwrap() else {
            panic!()
        };
        assert_eq!(&volume(&q) + &volume(&q2), r(7, 8));
        for v in q.vertices.iter().chain(&q2.vertices) {
            assert_eq!(v.iter().sum::<Rational>(), Rational::ONE);
            assert!(v.iter().all(|x| x.signum() >= 0));
        }
    }

    #[test]
    fn planes_through_corners_and_outside_are_told_apart() {
        let tet = Polytope::tet();
        // Zero at corners 0 and 1, positive at 2 and 3: all kept.
        let touching = [Rational::ZERO, Rational::ZERO, Rational::ONE, Rational::ONE];
        assert!(matches!(tet.clip(&touching).unwrap(), Clipped::Whole));
        assert!(matches!(
            tet.clip(&touching.map(|x| -x)).unwrap(),
            Clipped::Empty
        ));
        // Through corner 0 and across the opposite face: a proper part with
        // corner 0 kept and two new points.
        let h = [Rational::ZERO, Rational::ONE, -Rational::ONE, Rational::ONE];
        let Clipped::Part(p) = tet.clip(&h).unwrap() else {
            panic!()
        };
        assert_eq!(p.vertices.len(), 5);
    }
}

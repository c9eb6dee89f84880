//! A wall side that is not a rectangle (a boundary wall of a reduced
//! complex can be an L, a U or a frame around a block standing on it) cut
//! into rectangles: from every reflex corner, a cut along the first in-plane
//! axis into the wall up to its boundary. Everything is exact.

use std::collections::HashMap;

use crate::exact::Rational;

/// A point of the wall's plane: coordinates along its two in-plane axes.
pub(crate) type P2 = [Rational; 2];

/// A straight boundary piece of the wall, as given.
#[derive(Clone, Debug)]
pub(crate) struct Side<T> {
    /// Its ends.
    pub ends: [P2; 2],
    /// What it is, for the caller.
    pub tag: T,
}

/// An edge of a rectangle of the decomposition: a piece of a boundary
/// side, or a cut.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Edge<T> {
    /// The part `from → to` of boundary side `tag`.
    Boundary(T),
    /// A cut, by its index in [`Cuts::cuts`].
    Cut(usize),
}

/// The cuts that make a wall rectangles.
#[derive(Clone, Debug)]
pub(crate) struct Cuts {
    /// Each cut's ends: a reflex corner, then where it meets the boundary.
    pub cuts: Vec<[P2; 2]>,
}

/// One rectangle: its boundary counter-clockwise from its low corner, each
/// edge with its ends.
#[derive(Clone, Debug)]
pub(crate) struct Rect<T> {
    /// Edges in order, each `(edge, from, to)`.
    pub edges: Vec<(Edge<T>, P2, P2)>,
}

/// A small exact step: a quarter of the smallest gap between distinct
/// coordinates, so that offset points lie on no line of the picture.
fn step<T>(sides: &[Side<T>]) -> Rational {
    let mut gap: Option<Rational> = None;
    for k in 0..2 {
        let mut xs: Vec<&Rational> = sides
            .iter()
            .flat_map(|s| [&s.ends[0][k], &s.ends[1][k]])
            .collect();
        xs.sort();
        xs.dedup();
        for w in xs.windows(2) {
            let d = w[1] - w[0];
            if gap.as_ref().is_none_or(|g| d < *g) {
                gap = Some(d);
            }
        }
    }
    &gap.unwrap_or(Rational::ONE) / &Rational::from_int(4)
}

/// True when `p` lies inside the region the sides bound (even-odd rule,
/// casting along +i, each vertical side holding its lower end; `p` must lie
/// on no side).
fn inside<T>(sides: &[Side<T>], p: &P2) -> bool {
    let mut crossings = 0;
    for s in sides {
        let [a, b] = &s.ends;
        if a[0] != b[0] || a[0] < p[0] {
            continue;
        }
        let (lo, hi) = if a[1] < b[1] {
            (&a[1], &b[1])
        } else {
            (&b[1], &a[1])
        };
        if *lo <= p[1] && p[1] < *hi {
            crossings += 1;
        }
    }
    crossings % 2 == 1
}

/// The cuts from every reflex corner along the first axis.
pub(crate) fn cuts<T>(sides: &[Side<T>]) -> Cuts {
    let d = step(sides);
    let mut corners: Vec<&P2> = sides.iter().flat_map(|s| s.ends.iter()).collect();
    corners.sort();
    corners.dedup();
    let mut cuts: Vec<[P2; 2]> = Vec::new();
    for v in corners {
        let quadrant = |di: i64, dj: i64| {
            let p = [
                &v[0] + &(&d * &Rational::from_int(di)),
                &v[1] + &(&d * &Rational::from_int(dj)),
            ];
            inside(sides, &p)
        };
        let q = [
            quadrant(1, 1),
            quadrant(-1, 1),
            quadrant(-1, -1),
            quadrant(1, -1),
        ];
        if q.iter().filter(|&&x| x).count() != 3 {
            continue;
        }
        // The ray goes where the wall lies on both sides of it.
        let forward = q[0] && q[3];
        let Some(hit) = first_hit(sides, v, forward) else {
            continue;
        };
        let cut = [v.clone(), hit];
        let mut reversed = cut.clone();
        reversed.reverse();
        if !cuts.contains(&reversed) {
            cuts.push(cut);
        }
    }
    Cuts { cuts }
}

/// The nearest point where the ray from `v` along ±i meets a side across it.
fn first_hit<T>(sides: &[Side<T>], v: &P2, forward: bool) -> Option<P2> {
    let mut best: Option<Rational> = None;
    for s in sides {
        let [a, b] = &s.ends;
        if a[0] != b[0] {
            continue;
        }
        let (lo, hi) = if a[1] < b[1] {
            (&a[1], &b[1])
        } else {
            (&b[1], &a[1])
        };
        let ahead = if forward { a[0] > v[0] } else { a[0] < v[0] };
        if !ahead || v[1] < *lo || v[1] > *hi {
            continue;
        }
        let closer = best
            .as_ref()
            .is_none_or(|x| if forward { a[0] < *x } else { a[0] > *x });
        if closer {
            best = Some(a[0].clone());
        }
    }
    best.map(|x| [x, v[1].clone()])
}

/// The direction of `a → b` as 0 (+i), 1 (+j), 2 (−i), 3 (−j).
fn heading(a: &P2, b: &P2) -> usize {
    if a[1] == b[1] {
        if b[0] > a[0] {
            0
        } else {
            2
        }
    } else if b[1] > a[1] {
        1
    } else {
        3
    }
}

/// The rectangles the sides and cuts bound. The sides must already be
/// split at every cut's end. `None` when some piece inside is no rectangle.
pub(crate) fn rectangles<T: Clone + PartialEq>(
    sides: &[Side<T>],
    cuts: &Cuts,
) -> Option<Vec<Rect<T>>> {
    let d = step(sides);
    // Directed edges: both ways of every side and cut.
    let mut edges: Vec<(Edge<T>, P2, P2)> = Vec::new();
    for s in sides {
        let [a, b] = s.ends.clone();
        edges.push((Edge::Boundary(s.tag.clone()), a.clone(), b.clone()));
        edges.push((Edge::Boundary(s.tag.clone()), b, a));
    }
    for (k, [a, b]) in cuts.cuts.iter().enumerate() {
        edges.push((Edge::Cut(k), a.clone(), b.clone()));
        edges.push((Edge::Cut(k), b.clone(), a.clone()));
    }
    // Per point and heading, the edge leaving it.
    let mut leaving: HashMap<(&P2, usize), usize> = HashMap::new();
    for (e, (_, a, b)) in edges.iter().enumerate() {
        leaving.insert((a, heading(a, b)), e);
    }
    let mut used = vec![false; edges.len()];
    let mut out = Vec::new();
    // Walk each face keeping it on the left: at every point take the
    // first edge clockwise from the way back.
    for start in 0..edges.len() {
        if used[start] {
            continue;
        }
        let mut face = Vec::new();
        let mut e = start;
        loop {
            used[e] = true;
            face.push(e);
            let (_, a, b) = &edges[e];
            let back = (heading(a, b) + 2) % 4;
            let next = (1..4).find_map(|t| leaving.get(&(b, (back + 4 - t) % 4)).copied())?;
            if next == start {
                break;
            }
            if used[next] || face.len() > edges.len() {
                return None;
            }
            e = next;
        }
        // Inside the wall when the point just left of the first edge is.
        let (_, a, b) = &edges[face[0]];
        let mid: P2 = [
            &(&a[0] + &b[0]) / &Rational::from_int(2),
            &(&a[1] + &b[1]) / &Rational::from_int(2),
        ];
        let left = match heading(a, b) {
            0 => [mid[0].clone(), &mid[1] + &d],
            1 => [&mid[0] - &d, mid[1].clone()],
            2 => [mid[0].clone(), &mid[1] - &d],
            _ => [&mid[0] + &d, mid[1].clone()],
        };
        if !inside(sides, &left) {
            continue;
        }
        out.push(rectangle(&edges, &face)?);
    }
    Some(out)
}

/// A face as a rectangle, from its low corner; `None` if it turns right
/// anywhere or has other than four corners.
fn rectangle<T: Clone>(edges: &[(Edge<T>, P2, P2)], face: &[usize]) -> Option<Rect<T>> {
    let n = face.len();
    let mut corners = 0;
    for k in 0..n {
        let (_, a, b) = &edges[face[k]];
        let (_, c, d) = &edges[face[(k + 1) % n]];
        let (h, g) = (heading(a, b), heading(c, d));
        if g == (h + 1) % 4 {
            corners += 1;
        } else if g != h {
            return None;
        }
    }
    if corners != 4 {
        return None;
    }
    let low = (0..n).min_by(|&x, &y| edges[face[x]].1.cmp(&edges[face[y]].1))?;
    let edges = (0..n).map(|k| edges[face[(low + k) % n]].clone()).collect();
    Some(Rect { edges })
}

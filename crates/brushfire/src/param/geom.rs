//! Exact vector arithmetic on parameters, chart fitting, and the parametric
//! angle around an edge counted in quarter turns.

use crate::exact::{decide, Approx, Field, Rational};
use crate::frame::{Rotation, Transition};

/// A point or vector in a chart.
pub type P3 = [Rational; 3];

/// `a − b`.
pub fn sub(a: &P3, b: &P3) -> P3 {
    std::array::from_fn(|i| &a[i] - &b[i])
}

/// `a · b`.
pub fn dot(a: &P3, b: &P3) -> Rational {
    &(&(&a[0] * &b[0]) + &(&a[1] * &b[1])) + &(&a[2] * &b[2])
}

/// `a × b`.
pub fn cross(a: &P3, b: &P3) -> P3 {
    [
        &(&a[1] * &b[2]) - &(&a[2] * &b[1]),
        &(&a[2] * &b[0]) - &(&a[0] * &b[2]),
        &(&a[0] * &b[1]) - &(&a[1] * &b[0]),
    ]
}

/// Six times the signed volume of the tet `p`.
pub fn volume6(p: &[P3; 4]) -> Rational {
    dot(
        &sub(&p[1], &p[0]),
        &cross(&sub(&p[2], &p[0]), &sub(&p[3], &p[0])),
    )
}

/// The transition that maps the triangle `a` onto the triangle `b` corner by
/// corner, if there is one (a cube rotation and a translation).
pub fn fit(a: [&P3; 3], b: [&P3; 3]) -> Option<Transition> {
    if a == b {
        return Some(Transition::identity());
    }
    let (a1, a2) = (sub(a[1], a[0]), sub(a[2], a[0]));
    let (b1, b2) = (sub(b[1], b[0]), sub(b[2], b[0]));
    let r = Rotation::all().find(|r| r.apply(&a1) == b1 && r.apply(&a2) == b2)?;
    let moved = r.apply(a[0]);
    Some(Transition::new(r, sub(b[0], &moved)))
}

/// The axis along which all `points` share a coordinate, if any (the first
/// such axis).
pub fn aligned_axis(points: &[&P3]) -> Option<usize> {
    (0..3).find(|&k| points.iter().all(|p| p[k] == points[0][k]))
}

/// A vector of a [`Field`].
pub type V3<T> = [T; 3];

/// `a − b` in any field.
pub fn vsub<T: Field>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    std::array::from_fn(|i| a[i].clone() - b[i].clone())
}

/// `a · b` in any field.
pub fn vdot<T: Field>(a: &V3<T>, b: &V3<T>) -> T {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}

/// `a × b` in any field.
pub fn vcross<T: Field>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1].clone() * b[2].clone() - a[2].clone() * b[1].clone(),
        a[2].clone() * b[0].clone() - a[0].clone() * b[2].clone(),
        a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone(),
    ]
}

/// `a − b` in a field, computed from the exact values (so that equal
/// coordinates give an exact zero even in the filter).
pub fn difference<T: Field>(a: &P3, b: &P3) -> V3<T> {
    std::array::from_fn(|i| T::difference(&a[i], &b[i]))
}

/// An exact point in a field.
pub fn lift<T: Field>(p: &P3) -> V3<T> {
    std::array::from_fn(|i| T::of(&p[i]))
}

/// A frame of the plane orthogonal to `t`: two vectors `x`, `y` with
/// `x × y` pointing along `t` (not normalized; only signs are used).
/// `least` is the coordinate axis least aligned with `t`.
pub fn frame<T: Field>(t: &V3<T>, least: usize) -> (V3<T>, V3<T>) {
    let e: V3<T> = std::array::from_fn(|i| {
        T::of(if i == least {
            &Rational::ONE
        } else {
            &Rational::ZERO
        })
    });
    let x = vcross(t, &e);
    let y = vcross(t, &x);
    (x, y)
}

/// The quadrant of a direction in the frame `(x, y)`: 0 for angles in
/// [0°, 90°), 1 for [90°, 180°), and so on; `None` when the field cannot
/// tell a sign.
pub fn quadrant<T: Field>(d: &V3<T>, (x, y): &(V3<T>, V3<T>)) -> Option<u32> {
    let (a, b) = (vdot(d, x).sign_of()?, vdot(d, y).sign_of()?);
    Some(match (a, b) {
        (1, 0 | 1) => 0,
        (0 | -1, 1) => 1,
        (-1, 0 | -1) => 2,
        _ => 3,
    })
}

/// The sign of the tet `p`'s volume, through the filter.
pub fn orientation(p: &[P3; 4]) -> i32 {
    decide(|exact| {
        if exact {
            Some(volume6(p).signum())
        } else {
            let q: [V3<Approx>; 4] = std::array::from_fn(|k| lift(&p[k]));
            vdot(
                &vsub(&q[1], &q[0]),
                &vcross(&vsub(&q[2], &q[0]), &vsub(&q[3], &q[0])),
            )
            .sign_of()
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64, z: i64) -> P3 {
        [x, y, z].map(Rational::from_int)
    }

    #[test]
    fn fits_rotations_and_refuses_shears() {
        let a = [p(0, 0, 0), p(1, 0, 0), p(0, 1, 0)];
        let b = [p(5, 5, 5), p(5, 6, 5), p(4, 5, 5)];
        let t = fit([&a[0], &a[1], &a[2]], [&b[0], &b[1], &b[2]]).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(&t.apply(x), y);
        }
        let sheared = [p(0, 0, 0), p(1, 0, 0), p(1, 1, 0)];
        assert!(fit(
            [&a[0], &a[1], &a[2]],
            [&sheared[0], &sheared[1], &sheared[2]]
        )
        .is_none());
    }

    #[test]
    fn quadrants_turn_counter_clockwise_about_the_axis() {
        // Eight directions counter-clockwise about +w: a full turn crosses
        // four quadrant boundaries, each step at most one.
        let f = frame::<Rational>(&p(0, 0, 1), 0);
        let ring = [
            p(1, 0, 0),
            p(1, 1, 0),
            p(0, 1, 0),
            p(-1, 1, 0),
            p(-1, 0, 0),
            p(-1, -1, 0),
            p(0, -1, 0),
            p(1, -1, 0),
        ];
        let q: Vec<u32> = ring.iter().map(|d| quadrant(d, &f).unwrap()).collect();
        let steps: Vec<u32> = (0..8).map(|i| (q[(i + 1) % 8] + 4 - q[i]) % 4).collect();
        assert!(steps.iter().all(|&s| s <= 1), "{q:?}");
        assert_eq!(steps.iter().sum::<u32>(), 4);
        let g = frame::<Rational>(&p(1, 2, 3), 0);
        assert!(dot(&cross(&g.0, &g.1), &p(1, 2, 3)).signum() > 0);
    }
}

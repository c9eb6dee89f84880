//! Exact vector arithmetic on parameters, chart fitting, and the parametric
//! angle around an edge counted in quarter turns.

use num_bigint::BigInt;

use crate::exact::{
    decide, over_common_denominator, over_dyadic_denominator, over_word_denominator,
    over_word_power, Approx, Field, Rational,
};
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

/// Six times the signed volume of the tet `p`. Parameters are brought to
/// one denominator and the determinant taken in integers.
pub fn volume6(p: &[P3; 4]) -> Rational {
    word_volume(p, false).unwrap_or_else(|| scaled_volume(p, false))
}

/// The signed volume of the tet `p`.
pub fn volume(p: &[P3; 4]) -> Rational {
    word_volume(p, true).unwrap_or_else(|| scaled_volume(p, true))
}

/// The determinant of a tet whose parameters share a machine-word
/// denominator (`/ 6` when `sixth`): differences and 2×2 minors in `i128`,
/// only the last products in big integers. `None` when a value is wide or
/// a minor overflows.
fn word_volume(p: &[P3; 4], sixth: bool) -> Option<Rational> {
    let (det, den) = word_determinant(p)?;
    Some(over_word_power(det, den, 3, sixth))
}

/// `(det, d)`: the tet's determinant over `d^3`, for a machine-word common
/// denominator `d` (see [`word_volume`]).
fn word_determinant(p: &[P3; 4]) -> Option<(BigInt, i64)> {
    let values: [&Rational; 12] = std::array::from_fn(|k| &p[k / 3][k % 3]);
    let (n, den) = over_word_denominator(values)?;
    let e: [[i128; 3]; 3] =
        std::array::from_fn(|k| std::array::from_fn(|i| n[3 * (k + 1) + i] as i128 - n[i] as i128));
    let minor = |i: usize, j: usize| {
        e[1][i]
            .checked_mul(e[2][j])?
            .checked_sub(e[1][j].checked_mul(e[2][i])?)
    };
    let c = [minor(1, 2)?, minor(2, 0)?, minor(0, 1)?];
    let det = (0..3)
        .map(|i| BigInt::from(e[0][i]) * BigInt::from(c[i]))
        .sum::<BigInt>();
    Some((det, den))
}

/// The determinant of a tet of wide parameters over one common denominator
/// (`/ 6` when `sixth`): factored when the denominators' odd parts allow,
/// so that reducing it takes no gcd of big numbers.
fn scaled_volume(p: &[P3; 4], sixth: bool) -> Rational {
    let values: Vec<&Rational> = p.iter().flatten().collect();
    if let Some((n, twos, odd)) = over_dyadic_denominator(&values) {
        let mut factors: Vec<u128> = odd.iter().flat_map(|&o| [o; 3]).collect();
        if sixth {
            factors.push(3);
        }
        return Rational::from_factored(determinant(&n), 3 * twos + u64::from(sixth), &factors);
    }
    let (n, den) = over_common_denominator(&values);
    let den = if sixth { den.pow(3) * 6 } else { den.pow(3) };
    Rational::from_big(determinant(&n), den).expect("nonzero denominator")
}

/// `det [p1 − p0, p2 − p0, p3 − p0]` of four integer points given flat.
fn determinant(n: &[BigInt]) -> BigInt {
    let at = |k: usize, i: usize| &n[3 * k + i];
    let e: [[BigInt; 3]; 3] =
        std::array::from_fn(|k| std::array::from_fn(|i| at(k + 1, i) - at(0, i)));
    let c = |i: usize, j: usize| &e[1][i] * &e[2][j] - &e[1][j] * &e[2][i];
    &e[0][0] * c(1, 2) + &e[0][1] * c(2, 0) + &e[0][2] * c(0, 1)
}

/// Twice the signed area of the triangle `[a, b, c]` projected on the plane
/// of axes `i` and `j`.
pub fn area2(a: &P3, b: &P3, c: &P3, i: usize, j: usize) -> Rational {
    let values = [&a[i], &a[j], &b[i], &b[j], &c[i], &c[j]];
    if let Some((n, den)) = over_word_denominator(values) {
        let d = |k: usize| n[k] as i128 - n[k % 2] as i128;
        let cross = d(2)
            .checked_mul(d(5))
            .zip(d(3).checked_mul(d(4)))
            .and_then(|(x, y)| x.checked_sub(y));
        if let Some(cross) = cross {
            return over_word_power(BigInt::from(cross), den, 2, false);
        }
    }
    let cross = |n: &[BigInt]| {
        let (ui, uj, vi, vj) = (&n[2] - &n[0], &n[3] - &n[1], &n[4] - &n[0], &n[5] - &n[1]);
        ui * vj - uj * vi
    };
    if let Some((n, twos, odd)) = over_dyadic_denominator(&values) {
        let factors: Vec<u128> = odd.iter().flat_map(|&o| [o; 2]).collect();
        return Rational::from_factored(cross(&n), 2 * twos, &factors);
    }
    let (n, den) = over_common_denominator(&values);
    Rational::from_big(cross(&n), den.pow(2)).expect("nonzero denominator")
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
/// coordinates give an exact zero even in the filter), given both points
/// rounded to doubles (`ra`, `rb`), which a filter need not convert again.
pub fn difference_rounded<T: Field>(a: &P3, b: &P3, ra: [f64; 3], rb: [f64; 3]) -> V3<T> {
    std::array::from_fn(|i| T::difference_rounded(&a[i], &b[i], [ra[i], rb[i]]))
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
    fn wide_volumes_and_areas_match_term_by_term_arithmetic() {
        let w = |s: &str| Rational::parse(s).unwrap();
        let tet: [P3; 4] = [
            [w("1/3"), w("-7/5"), w("2")],
            [
                w("123456789012345678901/98765432109876543"),
                w("1/7"),
                w("3/8"),
            ],
            [w("5"), w("-2/9"), w("1234567890123456789/1099511627776")],
            [w("-1/11"), w("17/4"), w("-3")],
        ];
        let plain = dot(
            &sub(&tet[1], &tet[0]),
            &cross(&sub(&tet[2], &tet[0]), &sub(&tet[3], &tet[0])),
        );
        assert!(!tet[1][0].is_inline());
        assert_eq!(volume6(&tet), plain);
        assert_eq!(volume(&tet), &plain / &Rational::from_int(6));
        let (u, v) = (sub(&tet[1], &tet[0]), sub(&tet[2], &tet[0]));
        assert_eq!(
            area2(&tet[0], &tet[1], &tet[2], 0, 2),
            &(&u[0] * &v[2]) - &(&u[2] * &v[0])
        );
        // A denominator whose odd part is beyond u128 takes the general path.
        let mut wider = tet.clone();
        wider[3][1] = w(&format!("1/{}", num_bigint::BigInt::from(3).pow(90)));
        let plain = dot(
            &sub(&wider[1], &wider[0]),
            &cross(&sub(&wider[2], &wider[0]), &sub(&wider[3], &wider[0])),
        );
        assert_eq!(volume6(&wider), plain);
        assert_eq!(volume(&wider), &plain / &Rational::from_int(6));
        let (u, v) = (sub(&wider[1], &wider[3]), sub(&wider[2], &wider[3]));
        assert_eq!(
            area2(&wider[3], &wider[1], &wider[2], 0, 1),
            &(&u[0] * &v[1]) - &(&u[1] * &v[0])
        );
    }

    #[test]
    fn word_volumes_and_areas_match_term_by_term_arithmetic() {
        let w = |s: &str| Rational::parse(s).unwrap();
        // Inline values over dyadic, decimal and mixed denominators, with
        // minors near the top of i128 and a numerator at the edge of i64.
        let tets: [[P3; 4]; 3] = [
            [
                [
                    w("-70502439/4194304"),
                    w("8455942321775/2199023255552"),
                    w("0"),
                ],
                [w("33520254591437/8796093022208"), w("1/3"), w("-5")],
                [w("7"), w("-154935164288427/17592186044416"), w("1/7")],
                [w("63067446563843/4398046511104"), w("2/5"), w("9/17")],
            ],
            [
                [w("0.40781000000000001"), w("-0.00413097000000003"), w("1")],
                [
                    w("0.40786600000000001"),
                    w("-0.040320399999999999"),
                    w("-0.190272"),
                ],
                [w("0.39493099999999998"), w("0"), w("-0.17783599999999999")],
                [
                    w("-3"),
                    w("-0.040712199999999997"),
                    w("-0.17780599999999999"),
                ],
            ],
            [
                [w("4611686018427387903"), w("0"), w("0")],
                [w("-4611686018427387903"), w("1"), w("0")],
                [w("0"), w("-4611686018427387903"), w("1")],
                [w("0"), w("0"), w("4611686018427387903")],
            ],
        ];
        for tet in &tets {
            assert!(tet.iter().flatten().all(Rational::is_inline));
            let plain = dot(
                &sub(&tet[1], &tet[0]),
                &cross(&sub(&tet[2], &tet[0]), &sub(&tet[3], &tet[0])),
            );
            assert_eq!(volume6(tet), plain);
            assert_eq!(volume(tet), &plain / &Rational::from_int(6));
            for (i, j) in [(0, 1), (1, 2), (2, 0)] {
                let (u, v) = (sub(&tet[1], &tet[3]), sub(&tet[2], &tet[3]));
                assert_eq!(
                    area2(&tet[3], &tet[1], &tet[2], i, j),
                    &(&u[i] * &v[j]) - &(&u[j] * &v[i])
                );
            }
        }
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

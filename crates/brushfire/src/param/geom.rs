//! Exact vector arithmetic on parameters, chart fitting, and the parametric
//! angle around an edge counted in quarter turns.

use num_bigint::{BigInt, BigUint};

use num_traits::Zero;

use crate::exact::{
    decide, homogeneous, homogeneous_fixed, homogeneous_words, over_word_denominator,
    over_word_power, Approx, Denominator, Field, Fixed, Fraction, Rational,
};
use crate::frame::{Rotation, Transition};

/// A point or vector in a chart.
pub type P3 = [Rational; 3];

/// The binary digits after the point a parameter of the integer fast paths
/// may have: it is counted in units of `2^-SMALL_TWOS`.
pub const SMALL_TWOS: u32 = 8;

/// Parameters of the integer fast paths are below `2^SMALL_BITS` units in
/// magnitude. Differences are then below `2^16` units, their 2×2 minors
/// below `2^33` and 3×3 determinants (or a dot product with a cross
/// product) below `2^51`: no `i64` overflows.
pub const SMALL_BITS: u32 = 15;

/// `r` in units of `2^-SMALL_TWOS`, when it is a whole number of them below
/// `2^SMALL_BITS` in magnitude (as the parameters of files quantized to
/// integers and halves all are).
#[inline]
pub fn small_units(r: &Rational) -> Option<i64> {
    let (num, den) = r.inline_parts()?;
    let twos = den.trailing_zeros();
    if den != 1 << twos || twos > SMALL_TWOS || num.unsigned_abs() >= 1 << SMALL_BITS {
        return None;
    }
    let units = num << (SMALL_TWOS - twos);
    (units.unsigned_abs() < 1 << SMALL_BITS).then_some(units)
}

/// `a − b` in units of `2^-SMALL_TWOS`, when every coordinate of both is
/// [`small_units`].
#[inline]
pub fn small_difference(a: &P3, b: &P3) -> Option<[i64; 3]> {
    let mut out = [0; 3];
    for i in 0..3 {
        out[i] = small_units(&a[i])? - small_units(&b[i])?;
    }
    Some(out)
}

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
    word_volume(p, false).unwrap_or_else(|| volume6_fraction(p).to_rational())
}

/// The signed volume of the tet `p`.
pub fn volume(p: &[P3; 4]) -> Rational {
    word_volume(p, true).unwrap_or_else(|| volume6_fraction(p).sixth().to_rational())
}

/// `det [a b c]`, six times the signed volume of the tet `0 a b c` (the cone
/// over a facet from its chart's origin), unreduced. On an iso-plane
/// `x_m = h` it is `h` times the facet's signed doubled area in the other
/// two coordinates (`(b − a) × (c − a)` has only an `m` component), a
/// degree lower than a determinant.
pub fn cone6_fraction(a: &P3, b: &P3, c: &P3) -> Fraction {
    match aligned_axis(&[a, b, c]) {
        Some(m) => area2_fraction(a, b, c, (m + 1) % 3, (m + 2) % 3).times(&a[m]),
        None => volume6_fraction(&[
            [Rational::ZERO, Rational::ZERO, Rational::ZERO],
            a.clone(),
            b.clone(),
            c.clone(),
        ]),
    }
}

/// Six times the signed volume of the tet `p`, unreduced, over its corners'
/// denominators: for sums and comparisons, which need no reduction.
pub fn volume6_fraction(p: &[P3; 4]) -> Fraction {
    if let Some((det, den)) = word_determinant(p) {
        let twos = den.trailing_zeros();
        let odd = BigUint::from((den >> twos) as u64);
        return Fraction::new(det, Denominator::power(u64::from(3 * twos), odd, 3));
    }
    homogeneous_volume6(p)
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

/// Six times the volume of a tet of wide parameters, from its corners'
/// homogeneous coordinates: `det [p1 − p0, p2 − p0, p3 − p0]` is
/// `−det [X_k Y_k Z_k W_k] / Π W_k`, whose entries are as wide as one
/// corner's, not as the common denominator of all twelve values.
fn homogeneous_volume6(p: &[P3; 4]) -> Fraction {
    let words: Option<Vec<_>> = p
        .iter()
        .map(|q| homogeneous_words([&q[0], &q[1], &q[2]]))
        .collect();
    if let Some(rows) = words {
        let entries = [0, 1, 2, 3].map(|k| {
            let (n, w, _) = &rows[k];
            [n[0], n[1], n[2], *w].map(Fixed::<2>::from_i128)
        });
        let den = rows[0]
            .2
            .times(&rows[1].2)
            .times(&rows[2].2.times(&rows[3].2));
        return Fraction::new(-det4::<2, 4, 8>(&entries), den);
    }
    let rows = p.each_ref().map(|q| homogeneous([&q[0], &q[1], &q[2]]));
    let den = rows[0]
        .2
        .times(&rows[1].2)
        .times(&rows[2].2.times(&rows[3].2));
    let entry = |k: usize, i: usize| if i < 3 { &rows[k].0[i] } else { &rows[k].1 };
    let wide: Option<Vec<Fixed<3>>> = (0..16)
        .map(|x| Fixed::from_bigint(entry(x / 4, x % 4)))
        .collect();
    if let Some(e) = wide {
        let entries = [0, 1, 2, 3].map(|k| [e[4 * k], e[4 * k + 1], e[4 * k + 2], e[4 * k + 3]]);
        return Fraction::new(-det4::<3, 6, 12>(&entries), den);
    }
    // Laplace's expansion by the 2×2 minors of rows 0, 1 and of rows 2, 3.
    let m = |a: usize, b: usize, i: usize, j: usize| {
        entry(a, i) * entry(b, j) - entry(a, j) * entry(b, i)
    };
    let det = m(0, 1, 0, 1) * m(2, 3, 2, 3) - m(0, 1, 0, 2) * m(2, 3, 1, 3)
        + m(0, 1, 0, 3) * m(2, 3, 1, 2)
        + m(0, 1, 1, 2) * m(2, 3, 0, 3)
        - m(0, 1, 1, 3) * m(2, 3, 0, 2)
        + m(0, 1, 2, 3) * m(2, 3, 0, 1);
    Fraction::new(-det, den)
}

/// The determinant of a 4×4 matrix of `L`-limb entries below `2^(64L − 2)`
/// in magnitude, by Laplace's expansion along the 2×2 minors of rows 0, 1
/// and of rows 2, 3 (`M = 2L` limbs hold a minor, `D = 4L` the result).
fn det4<const L: usize, const M: usize, const D: usize>(r: &[[Fixed<L>; 4]; 4]) -> BigInt {
    let m = |a: usize, b: usize, i: usize, j: usize| -> Fixed<M> {
        r[a][i].mul(r[b][j]).sub(r[a][j].mul(r[b][i]))
    };
    let t = |(a, b): (usize, usize), (i, j): (usize, usize)| -> Fixed<D> {
        m(0, 1, a, b).mul(m(2, 3, i, j))
    };
    t((0, 1), (2, 3))
        .sub(t((0, 2), (1, 3)))
        .add(t((0, 3), (1, 2)))
        .add(t((1, 2), (0, 3)))
        .sub(t((1, 3), (0, 2)))
        .add(t((2, 3), (0, 1)))
        .to_bigint()
}

/// The determinant of a 3×3 matrix of `L`-limb entries below `2^(64L − 2)`
/// in magnitude, along its first row (`M = 2L` limbs hold a minor, `D = 3L`
/// the result).
fn det3<const L: usize, const M: usize, const D: usize>(r: &[[Fixed<L>; 3]; 3]) -> BigInt {
    let m = |i: usize, j: usize| -> Fixed<M> { r[1][i].mul(r[2][j]).sub(r[1][j].mul(r[2][i])) };
    let t = |i: usize, j: usize, k: usize| -> Fixed<D> { r[0][i].mul(m(j, k)) };
    t(0, 1, 2).sub(t(1, 0, 2)).add(t(2, 0, 1)).to_bigint()
}

/// Twice the signed area of the triangle `[a, b, c]` projected on the plane
/// of axes `i` and `j`.
pub fn area2(a: &P3, b: &P3, c: &P3, i: usize, j: usize) -> Rational {
    match word_area2(a, b, c, i, j) {
        Some((cross, den)) => over_word_power(BigInt::from(cross), den, 2, false),
        None => wide_area2(a, b, c, i, j).to_rational(),
    }
}

/// [`area2`] unreduced, over its corners' denominators: for exact sums of
/// many areas, which reduce once.
pub fn area2_fraction(a: &P3, b: &P3, c: &P3, i: usize, j: usize) -> Fraction {
    match word_area2(a, b, c, i, j) {
        Some((cross, den)) => {
            let twos = den.trailing_zeros();
            let odd = BigUint::from((den >> twos) as u64);
            Fraction::new(
                BigInt::from(cross),
                Denominator::power(u64::from(2 * twos), odd, 2),
            )
        }
        None => wide_area2(a, b, c, i, j),
    }
}

/// [`area2`] as `cross / den^2` when the six values share a machine-word
/// denominator `den` and the cross product fits `i128`.
fn word_area2(a: &P3, b: &P3, c: &P3, i: usize, j: usize) -> Option<(i128, i64)> {
    let values = [&a[i], &a[j], &b[i], &b[j], &c[i], &c[j]];
    let (n, den) = over_word_denominator(values)?;
    let d = |k: usize| n[k] as i128 - n[k % 2] as i128;
    let cross = d(2)
        .checked_mul(d(5))
        .zip(d(3).checked_mul(d(4)))
        .and_then(|(x, y)| x.checked_sub(y))?;
    Some((cross, den))
}

/// [`area2`] of wide values, unreduced: `(b − a) × (c − a)` is
/// `det [X_k Y_k W_k] / Π W_k` over the corners' homogeneous coordinates in
/// the plane.
fn wide_area2(a: &P3, b: &P3, c: &P3, i: usize, j: usize) -> Fraction {
    let words: Option<Vec<_>> = [a, b, c]
        .iter()
        .map(|q| homogeneous_words([&q[i], &q[j]]))
        .collect();
    if let Some(rows) = words {
        let entries = [0, 1, 2].map(|k| {
            let (n, w, _) = &rows[k];
            [n[0], n[1], *w].map(Fixed::<2>::from_i128)
        });
        let den = rows[0].2.times(&rows[1].2).times(&rows[2].2);
        return Fraction::new(det3::<2, 4, 6>(&entries), den);
    }
    let rows = [a, b, c].map(|q| homogeneous([&q[i], &q[j]]));
    let den = rows[0].2.times(&rows[1].2).times(&rows[2].2);
    let entry = |k: usize, i: usize| if i < 2 { &rows[k].0[i] } else { &rows[k].1 };
    let wide: Option<Vec<Fixed<3>>> = (0..9)
        .map(|x| Fixed::from_bigint(entry(x / 3, x % 3)))
        .collect();
    if let Some(e) = wide {
        let entries = [0, 1, 2].map(|k| [e[3 * k], e[3 * k + 1], e[3 * k + 2]]);
        return Fraction::new(det3::<3, 6, 9>(&entries), den);
    }
    let m = |i: usize, j: usize| entry(1, i) * entry(2, j) - entry(1, j) * entry(2, i);
    let det = entry(0, 0) * m(1, 2) - entry(0, 1) * m(0, 2) + entry(0, 2) * m(0, 1);
    Fraction::new(det, den)
}

/// True when `m` lies on the open segment from `p` to `q` (strictly between
/// them; false when `p = q`), decided exactly.
///
/// In homogeneous coordinates (`x̂ = (x · w, w)` with integers, `w > 0`),
/// `m` is such a point exactly when `m̂ = a p̂ + b q̂` with `a, b > 0`: `a`
/// and `b` are solved (times a nonzero 2×2 minor of `p̂`, `q̂`) from one
/// coordinate and the weight, and the other two coordinates checked. Only
/// products of integers, no gcd: in machine words when the three points
/// share a word denominator, else in stack integers of four or eight limbs
/// when the homogeneous coordinates fit them (see [`homogeneous_fixed`]),
/// else in big integers.
pub fn on_open_segment(p: &P3, q: &P3, m: &P3) -> bool {
    let values: [&Rational; 9] = std::array::from_fn(|k| [p, q, m][k / 3].each_ref()[k % 3]);
    if let Some((n, _)) = over_word_denominator(values) {
        if let Some(inside) = word_on_open_segment(&n) {
            return inside;
        }
    }
    let stack = [p, q, m].map(|x| homogeneous_fixed::<4>([&x[0], &x[1], &x[2]]));
    if let [Some(hp), Some(hq), Some(hm)] = stack {
        return fixed_on_open_segment::<4, 8, 12>(&[hp, hq, hm]);
    }
    let stack = [p, q, m].map(|x| homogeneous_fixed::<8>([&x[0], &x[1], &x[2]]));
    if let [Some(hp), Some(hq), Some(hm)] = stack {
        return fixed_on_open_segment::<8, 16, 24>(&[hp, hq, hm]);
    }
    let rows = [p, q, m].map(|x| {
        let ([a, b, c], w, _) = homogeneous([&x[0], &x[1], &x[2]]);
        [a, b, c, w]
    });
    big_on_open_segment(&rows)
}

/// [`on_open_segment`] of homogeneous points `p̂, q̂, m̂` (rows: three
/// coordinates times the weight, then the weight), in big integers.
fn big_on_open_segment([hp, hq, hm]: &[[BigInt; 4]; 3]) -> bool {
    let (wp, wq, wm) = (&hp[3], &hq[3], &hm[3]);
    // A coordinate along which p and q differ: the minor of that coordinate
    // and the weight is nonzero.
    let Some((i, det)) = (0..3)
        .map(|i| (i, &hp[i] * wq - wp * &hq[i]))
        .find(|(_, det)| !det.is_zero())
    else {
        return false;
    };
    let a = &hm[i] * wq - wm * &hq[i];
    let b = wm * &hp[i] - wp * &hm[i];
    let positive = det.sign();
    a.sign() == positive
        && b.sign() == positive
        && (0..3)
            .filter(|&k| k != i)
            .all(|k| &hm[k] * &det == &a * &hp[k] + &b * &hq[k])
}

/// [`big_on_open_segment`] in `L`-limb stack integers, for entries below
/// `2^(64L − 2)` in magnitude: the minors (`M = 2L` limbs) are below
/// `2^(128L − 3)`, and the last products and their sums (`D = 3L` limbs)
/// below `2^(192L − 4)`, so nothing wraps.
fn fixed_on_open_segment<const L: usize, const M: usize, const D: usize>(
    [hp, hq, hm]: &[[Fixed<L>; 4]; 3],
) -> bool {
    let (wp, wq, wm) = (hp[3], hq[3], hm[3]);
    let minor = |x: Fixed<L>, y: Fixed<L>, z: Fixed<L>, u: Fixed<L>| -> Fixed<M> {
        x.mul::<L, M>(y).sub(z.mul::<L, M>(u))
    };
    let Some((i, det)) = (0..3)
        .map(|i| (i, minor(hp[i], wq, wp, hq[i])))
        .find(|(_, det)| det.signum() != 0)
    else {
        return false;
    };
    let a = minor(hm[i], wq, wm, hq[i]);
    let b = minor(wm, hp[i], wp, hm[i]);
    let positive = det.signum();
    a.signum() == positive
        && b.signum() == positive
        && (0..3)
            .filter(|&k| k != i)
            .all(|k| hm[k].mul::<M, D>(det) == a.mul::<L, D>(hp[k]).add(b.mul::<L, D>(hq[k])))
}

/// [`on_open_segment`] for three points over one word denominator, given as
/// their numerators (`p`, then `q`, then `m`): `None` when a product
/// overflows.
fn word_on_open_segment(n: &[i64; 9]) -> Option<bool> {
    let d = |k: usize| i128::from(n[3 + k]) - i128::from(n[k]);
    let e = |k: usize| i128::from(n[6 + k]) - i128::from(n[k]);
    let Some(i) = (0..3).find(|&i| d(i) != 0) else {
        return Some(false);
    };
    // m − p = λ (q − p) with 0 < λ < 1.
    let (di, ei) = (d(i), e(i));
    if ei.signum() != di.signum() || ei.abs() >= di.abs() {
        return Some(false);
    }
    for k in (0..3).filter(|&k| k != i) {
        if e(k).checked_mul(di)? != ei.checked_mul(d(k))? {
            return Some(false);
        }
    }
    Some(true)
}

/// The transition that maps the triangle `a` onto the triangle `b` corner by
/// corner, if there is one (a cube rotation and a translation).
pub fn fit(a: [&P3; 3], b: [&P3; 3]) -> Option<Transition> {
    fit_with(a, b, || small_fit_rotation(a, b))
}

/// [`fit`], given `small`: the rotation found in integers (`Some`, as
/// [`small_rotation`] finds it) or `None` (not looked for), asked only when
/// the triangles differ. The same transition either way.
pub fn fit_with(
    a: [&P3; 3],
    b: [&P3; 3],
    small: impl FnOnce() -> Option<Option<Rotation>>,
) -> Option<Transition> {
    if a == b {
        return Some(Transition::identity());
    }
    let r = match small() {
        Some(found) => found?,
        None => {
            let (a1, a2) = (sub(a[1], a[0]), sub(a[2], a[0]));
            let (b1, b2) = (sub(b[1], b[0]), sub(b[2], b[0]));
            Rotation::all().find(|r| r.apply(&a1) == b1 && r.apply(&a2) == b2)?
        }
    };
    let moved = r.apply(a[0]);
    Some(Transition::new(r, sub(b[0], &moved)))
}

/// The rotation [`fit`] looks for (the first that maps the edges of `a` from
/// its first corner onto those of `b`, or `None` when none does), found in
/// integers when all parameters of both triangles are [`small_units`];
/// `None` (not looked for) otherwise.
fn small_fit_rotation(a: [&P3; 3], b: [&P3; 3]) -> Option<Option<Rotation>> {
    let (a1, a2) = (small_difference(a[1], a[0])?, small_difference(a[2], a[0])?);
    let (b1, b2) = (small_difference(b[1], b[0])?, small_difference(b[2], b[0])?);
    Some(first_rotation([a1, a2], [b1, b2]))
}

/// The rotation [`fit`] looks for, from the triangles' corners in
/// [`small_units`].
pub fn small_rotation(a: [[i64; 3]; 3], b: [[i64; 3]; 3]) -> Option<Rotation> {
    let edge = |p: &[[i64; 3]; 3], k: usize| std::array::from_fn(|i| p[k][i] - p[0][i]);
    first_rotation([edge(&a, 1), edge(&a, 2)], [edge(&b, 1), edge(&b, 2)])
}

/// The first rotation that maps the edges `a` onto the edges `b`.
fn first_rotation(a: [[i64; 3]; 2], b: [[i64; 3]; 2]) -> Option<Rotation> {
    Rotation::all().find(|r| r.apply_int(a[0]) == b[0] && r.apply_int(a[1]) == b[1])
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
/// `least` is the coordinate axis least aligned with `t`. The first vector,
/// `t × e` for the unit vector `e` along `least`, is `t`'s coordinates
/// moved and negated, with no products (in the filter: no bounds added).
pub fn frame<T: Field>(t: &V3<T>, least: usize) -> (V3<T>, V3<T>) {
    let zero = || T::of(&Rational::ZERO);
    let x = match least {
        0 => [zero(), t[2].clone(), -t[1].clone()],
        1 => [-t[2].clone(), zero(), t[0].clone()],
        _ => [t[1].clone(), -t[0].clone(), zero()],
    };
    let y = vcross(t, &x);
    (x, y)
}

/// The quadrant of a direction in the frame `(x, y)`: 0 for angles in
/// [0°, 90°), 1 for [90°, 180°), and so on; `None` when the field cannot
/// tell a sign. The reference the sweeps' own quadrant tests (filtered,
/// in `i64`, in big integers) are tested against.
#[cfg(test)]
pub fn quadrant<T: Field>(d: &V3<T>, (x, y): &(V3<T>, V3<T>)) -> Option<u32> {
    Some(quadrant_of_signs(
        vdot(d, x).sign_of()?,
        vdot(d, y).sign_of()?,
    ))
}

/// The quadrant of a direction whose coordinates in a frame have the signs
/// `a` and `b` (see `quadrant`).
pub fn quadrant_of_signs(a: i32, b: i32) -> u32 {
    match (a, b) {
        (1, 0 | 1) => 0,
        (0 | -1, 1) => 1,
        (-1, 0 | -1) => 2,
        _ => 3,
    }
}

/// The sign of the tet `p`'s volume, through the filter.
pub fn orientation(p: &[P3; 4]) -> i32 {
    if let Some(sign) = small_orientation(p) {
        return sign;
    }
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

/// The sign of the tet `p`'s volume in integers, when all its parameters are
/// [`small_units`] (exact: the determinant stays below `2^51`).
fn small_orientation(p: &[P3; 4]) -> Option<i32> {
    let e = [
        small_difference(&p[1], &p[0])?,
        small_difference(&p[2], &p[0])?,
        small_difference(&p[3], &p[0])?,
    ];
    let minor = |i: usize, j: usize| e[1][i] * e[2][j] - e[1][j] * e[2][i];
    let det = e[0][0] * minor(1, 2) + e[0][1] * minor(2, 0) + e[0][2] * minor(0, 1);
    Some(det.signum() as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64, z: i64) -> P3 {
        [x, y, z].map(Rational::from_int)
    }

    #[test]
    fn small_units_take_whole_units_below_the_bound_only() {
        let r = |n: i64, d: i64| Rational::new(n, d).unwrap();
        let top = (1 << SMALL_BITS) - 1;
        assert_eq!(small_units(&Rational::ZERO), Some(0));
        assert_eq!(small_units(&r(-1, 2)), Some(-128));
        assert_eq!(small_units(&r(1, 256)), Some(1));
        assert_eq!(small_units(&r(1, 512)), None, "below the unit");
        assert_eq!(small_units(&r(1, 3)), None, "not dyadic");
        assert_eq!(small_units(&r(1, 384)), None, "not dyadic");
        assert_eq!(small_units(&r(top, 256)), Some(top));
        assert_eq!(small_units(&r(-top, 256)), Some(-top));
        assert_eq!(small_units(&r(top + 1, 256)), None, "at the bound");
        assert_eq!(small_units(&r(127, 1)), Some(127 << 8));
        assert_eq!(small_units(&r(128, 1)), None, "at the bound");
        assert_eq!(small_units(&Rational::from_int(i64::MIN)), None);
        let wide = Rational::from_big(1.into(), num_bigint::BigInt::from(2).pow(80)).unwrap();
        assert_eq!(small_units(&wide), None, "not inline");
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
                let cross = &(&u[i] * &v[j]) - &(&u[j] * &v[i]);
                assert_eq!(area2(&tet[3], &tet[1], &tet[2], i, j), cross);
                let unreduced = area2_fraction(&tet[3], &tet[1], &tet[2], i, j);
                assert_eq!(unreduced.to_rational(), cross);
            }
        }
    }

    mod random {
        use super::*;
        use num_rational::BigRational;
        use proptest::prelude::*;

        /// A parameter: dyadic (as written from doubles), over one of a few
        /// shared 45-bit odd parts (split points), or over an odd part beyond
        /// `u128`, with numerators from a few bits up to past `i128`.
        fn value() -> impl Strategy<Value = Rational> {
            let odd = [
                BigInt::from(1),
                BigInt::from(24661261360943u64),
                BigInt::from(96054563405097u64),
                BigInt::from(3).pow(90) * 7,
            ];
            (any::<i64>(), 0u32..90, 0..odd.len(), 0u32..50).prop_map(move |(n, scale, o, twos)| {
                let num = BigInt::from(n) << scale;
                let den = (&odd[o] << twos) * BigInt::from(1 + u64::from(scale % 3));
                Rational::from_big(num, den).expect("nonzero")
            })
        }

        fn point() -> impl Strategy<Value = P3> {
            [value(), value(), value()]
        }

        fn exact(x: &Rational) -> BigRational {
            x.to_string().parse().expect("a fraction")
        }

        fn plain_volume6(t: &[P3; 4]) -> BigRational {
            let q: Vec<Vec<BigRational>> =
                t.iter().map(|p| p.iter().map(exact).collect()).collect();
            let e: Vec<Vec<BigRational>> = (1..4)
                .map(|k| (0..3).map(|i| &q[k][i] - &q[0][i]).collect())
                .collect();
            let minor = |i: usize, j: usize| &e[1][i] * &e[2][j] - &e[1][j] * &e[2][i];
            &e[0][0] * minor(1, 2) + &e[0][1] * minor(2, 0) + &e[0][2] * minor(0, 1)
        }

        /// A parameter for segment tests, of family 0: wide (see [`value`]),
        /// 1: a small dyadic, 2: an integer up to the edge of `i64` (whose
        /// differences overflow the word path's products), 3: any of these.
        fn segment_value(family: usize) -> BoxedStrategy<Rational> {
            let small =
                (-64i64..64, 0u32..4).prop_map(|(n, k)| Rational::new(n, 1 << k).expect("nonzero"));
            let int = any::<i64>().prop_map(Rational::from_int);
            match family {
                0 => value().boxed(),
                1 => small.boxed(),
                2 => int.boxed(),
                _ => prop_oneof![value(), small, int].boxed(),
            }
        }

        /// Two points of one family, and a value of it.
        fn segment_ends() -> impl Strategy<Value = (P3, P3, Rational)> {
            (0usize..4).prop_flat_map(|f| {
                let point = || [segment_value(f), segment_value(f), segment_value(f)];
                (point(), point(), segment_value(f))
            })
        }

        /// True when `m = p + λ (q − p)` for some `0 < λ < 1`, term by term.
        fn plain_on_open_segment(p: &P3, q: &P3, m: &P3) -> bool {
            let [p, q, m] = [p, q, m].map(|x| x.each_ref().map(exact));
            let Some(i) = (0..3).find(|&i| p[i] != q[i]) else {
                return false;
            };
            let lambda = (&m[i] - &p[i]) / (&q[i] - &p[i]);
            let zero = BigRational::from_integer(0.into());
            let one = BigRational::from_integer(1.into());
            lambda > zero
                && lambda < one
                && (0..3).all(|k| m[k] == &p[k] + &lambda * (&q[k] - &p[k]))
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(400))]

            #[test]
            fn points_on_open_segments_match_big_rationals(
                (p, q, nudge) in segment_ends(),
                num in -3i64..12,
                den in 1i64..10,
                moved in 0usize..5,
                same in 0u8..4,
            ) {
                // Ends that share coordinates, as an edge in an iso-plane does.
                let q = match same {
                    0 => [p[0].clone(), q[1].clone(), q[2].clone()],
                    1 => p.clone(),
                    _ => q,
                };
                // λ from below 0 to beyond 1, and the point moved off the
                // line along one axis (or not, for moved ≥ 3).
                let lambda = Rational::new(num, den).expect("nonzero");
                let mut m: P3 = std::array::from_fn(|k| &p[k] + &(&lambda * &(&q[k] - &p[k])));
                if moved < 3 {
                    m[moved] = &m[moved] + &nudge;
                }
                let expected = plain_on_open_segment(&p, &q, &m);
                prop_assert_eq!(on_open_segment(&p, &q, &m), expected);
                prop_assert_eq!(on_open_segment(&q, &p, &m), expected);
                if moved >= 3 && p != q {
                    let inside = lambda > Rational::ZERO && lambda < Rational::ONE;
                    prop_assert_eq!(expected, inside);
                }
            }

            #[test]
            fn volumes_and_areas_match_big_rationals(
                a in point(), b in point(), c in point(), d in point(), mix in 0u8..16
            ) {
                // Corners that share a point's values, as pieces of a tet do.
                let b = if mix & 1 == 1 { a.clone() } else { b };
                let c = if mix & 2 == 2 { [c[0].clone(), a[1].clone(), c[2].clone()] } else { c };
                let tet = [a, b, c, d];
                let v6 = plain_volume6(&tet);
                prop_assert_eq!(exact(&volume6(&tet)), v6.clone());
                prop_assert_eq!(exact(&volume(&tet)), &v6 / BigRational::from_integer(6.into()));
                prop_assert_eq!(exact(&volume6_fraction(&tet).to_rational()), v6);
                for (i, j) in [(0, 1), (1, 2), (2, 0)] {
                    let (u, v) = (sub(&tet[1], &tet[0]), sub(&tet[2], &tet[0]));
                    let cross = &(&u[i] * &v[j]) - &(&u[j] * &v[i]);
                    prop_assert_eq!(area2(&tet[0], &tet[1], &tet[2], i, j), cross.clone());
                    let unreduced = area2_fraction(&tet[0], &tet[1], &tet[2], i, j);
                    prop_assert_eq!(unreduced.to_rational(), cross);
                }
            }
        }
    }

    /// Points at the ends of a segment, beyond them, inside and off its
    /// line, with coordinates wide enough for each of the stack paths and
    /// the big one (a split point's: a wide shared odd part, and a dyadic
    /// level coordinate).
    #[test]
    fn segment_ends_and_lines_at_every_width() {
        let three = BigInt::from(3);
        for bits in [40u32, 100, 160, 300] {
            let odd: BigInt = num_traits::Pow::pow(&three, bits * 100 / 158) + 2; // about `bits` bits, odd
            let over = |n: i64, twos: u32| {
                Rational::from_big(
                    BigInt::from(n) * (odd.clone() - BigInt::from(7)),
                    odd.clone() << twos,
                )
                .unwrap()
            };
            let p: P3 = [over(3, 5), over(-7, 2), Rational::new(5, 8).unwrap()];
            let q: P3 = [over(11, 1), over(2, 6), Rational::new(-3, 4).unwrap()];
            let at =
                |l: Rational| -> P3 { std::array::from_fn(|k| &p[k] + &(&l * &(&q[k] - &p[k]))) };
            let r = |n: i64, d: i64| Rational::new(n, d).unwrap();
            assert!(on_open_segment(&p, &q, &at(r(1, 3))), "{bits} bits");
            assert!(on_open_segment(&q, &p, &at(r(1, 3))), "{bits} bits");
            for outside in [r(0, 1), r(1, 1), r(4, 3), r(-1, 5)] {
                assert!(
                    !on_open_segment(&p, &q, &at(outside.clone())),
                    "{bits} bits, {outside}"
                );
            }
            let mut off = at(r(1, 2));
            off[2] = &off[2] + &over(1, 9);
            assert!(!on_open_segment(&p, &q, &off), "{bits} bits, off the line");
            assert!(!on_open_segment(&p, &p, &p), "{bits} bits, p = q");
            // Collinear ends that differ in one coordinate only.
            let mut flat = p.clone();
            flat[0] = q[0].clone();
            let mid: P3 = std::array::from_fn(|k| &(&p[k] + &flat[k]) * &r(1, 2));
            assert!(
                on_open_segment(&p, &flat, &mid),
                "{bits} bits, one coordinate"
            );
        }
    }

    /// Homogeneous rows in `L`-limb stack integers, when every entry is below
    /// `2^(64L − 2)` in magnitude.
    fn fixed_rows<const L: usize>(rows: &[[BigInt; 4]; 3]) -> Option<[[Fixed<L>; 4]; 3]> {
        let mut out = [[Fixed::from_i128(0); 4]; 3];
        for (o, r) in out.iter_mut().flatten().zip(rows.iter().flatten()) {
            *o = Fixed::from_bigint(r)?;
        }
        Some(out)
    }

    /// Homogeneous rows `p̂`, `q̂` and `m̂ = α p̂ + β q̂` (or a nudged copy)
    /// with entries of up to `bits` bits.
    fn rows_strategy(bits: u32) -> impl proptest::strategy::Strategy<Value = [[BigInt; 4]; 3]> {
        use proptest::prelude::*;
        let entry = move || {
            (any::<[u64; 4]>(), any::<bool>()).prop_map(move |(w, negative)| {
                let x = w.iter().fold(BigInt::from(0), |x, &d| (x << 64) + d) >> (256 - bits);
                if negative {
                    -x
                } else {
                    x
                }
            })
        };
        let row = move || [entry(), entry(), entry(), entry()];
        (row(), row(), -2i64..4, -2i64..4, 0usize..5, 0u8..4).prop_map(
            |(mut p, mut q, alpha, beta, nudged, same)| {
                for w in [&mut p[3], &mut q[3]] {
                    *w = num_traits::Signed::abs(&*w) + 1;
                }
                // A shared coordinate (and weight), or the same point.
                if same == 0 {
                    q[0] = p[0].clone();
                    q[3] = p[3].clone();
                } else if same == 1 {
                    q = p.clone();
                }
                let mut m: [BigInt; 4] = std::array::from_fn(|k| &p[k] * alpha + &q[k] * beta);
                if nudged < 4 {
                    m[nudged] += 1;
                }
                [p, q, m]
            },
        )
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(1000))]

        #[test]
        fn stack_segment_checks_match_big_integers(
            narrow in rows_strategy(121), wide in rows_strategy(185), widest in rows_strategy(248)
        ) {
            let expected = big_on_open_segment(&narrow);
            let h = fixed_rows::<2>(&narrow).expect("entries below 2^126");
            proptest::prop_assert_eq!(fixed_on_open_segment::<2, 4, 6>(&h), expected);
            let h = fixed_rows::<3>(&narrow).expect("entries below 2^190");
            proptest::prop_assert_eq!(fixed_on_open_segment::<3, 6, 9>(&h), expected);
            let expected = big_on_open_segment(&wide);
            let h = fixed_rows::<3>(&wide).expect("entries below 2^190");
            proptest::prop_assert_eq!(fixed_on_open_segment::<3, 6, 9>(&h), expected);
            let h = fixed_rows::<4>(&wide).expect("entries below 2^254");
            proptest::prop_assert_eq!(fixed_on_open_segment::<4, 8, 12>(&h), expected);
            let expected = big_on_open_segment(&widest);
            let h = fixed_rows::<4>(&widest).expect("entries below 2^254");
            proptest::prop_assert_eq!(fixed_on_open_segment::<4, 8, 12>(&h), expected);
            let h = fixed_rows::<8>(&widest).expect("entries below 2^510");
            proptest::prop_assert_eq!(fixed_on_open_segment::<8, 16, 24>(&h), expected);
        }
    }

    mod small {
        use super::*;
        use proptest::prelude::*;

        /// A coordinate in units of the integer paths: often zero, small,
        /// or at the bound on either side.
        fn units() -> impl Strategy<Value = i64> {
            let top = (1i64 << SMALL_BITS) - 1;
            prop_oneof![Just(0), Just(top), Just(-top), -300i64..=300, -top..=top]
        }

        fn point() -> impl Strategy<Value = P3> {
            [units(), units(), units()]
                .prop_map(|p| p.map(|x| Rational::new(x, 1 << SMALL_TWOS).unwrap()))
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(2000))]

            #[test]
            fn integer_orientations_match_exact_volumes(
                a in point(), b in point(), c in point(), d in point(), flat in 0u8..4
            ) {
                // Flat tets (a repeated corner, a shared plane) have sign zero.
                let d = match flat {
                    0 => a.clone(),
                    1 => [d[0].clone(), d[1].clone(), a[2].clone()],
                    _ => d,
                };
                let c = if flat == 1 { [c[0].clone(), c[1].clone(), a[2].clone()] } else { c };
                let b = if flat == 1 { [b[0].clone(), b[1].clone(), a[2].clone()] } else { b };
                let tet = [a, b, c, d];
                prop_assert_eq!(small_orientation(&tet), Some(volume6(&tet).signum()));
            }

            #[test]
            fn integer_fits_find_the_exact_rotation(
                a in [point(), point(), point()],
                other in [point(), point(), point()],
                turn in 0u8..24,
                shift in point(),
                moved in any::<bool>(),
            ) {
                // A rotated and shifted copy (whose corners may leave the
                // integer range), or unrelated corners.
                let r = Rotation::from_index(turn).unwrap();
                let b: [P3; 3] = if moved {
                    std::array::from_fn(|k| {
                        let p = r.apply(&a[k]);
                        std::array::from_fn(|i| &p[i] + &shift[i])
                    })
                } else {
                    other
                };
                let (a, b) = ([&a[0], &a[1], &a[2]], [&b[0], &b[1], &b[2]]);
                let (a1, a2) = (sub(a[1], a[0]), sub(a[2], a[0]));
                let (b1, b2) = (sub(b[1], b[0]), sub(b[2], b[0]));
                let want = Rotation::all().find(|r| r.apply(&a1) == b1 && r.apply(&a2) == b2);
                if let Some(found) = small_fit_rotation(a, b) {
                    prop_assert_eq!(found, want);
                } else {
                    prop_assert!(b.iter().flat_map(|p| p.iter()).any(|x| small_units(x).is_none()));
                }
                if moved {
                    prop_assert!(want.is_some());
                }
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

    /// The frame's first vector, made without products, is `t × e` for the
    /// unit vector along `least`, and its second `t` times the first.
    #[test]
    fn a_frames_first_vector_is_the_cross_product_with_its_axis() {
        let t = p(2, -3, 5);
        for least in 0..3 {
            let e = std::array::from_fn(|i| Rational::from_int(i64::from(i == least)));
            let (x, y) = frame::<Rational>(&t, least);
            assert_eq!(x, cross(&t, &e));
            assert_eq!(y, cross(&t, &x));
        }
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

//! Every tet's corners rounded to doubles once, for the floating-point
//! filter of the singular-edge sweeps: a corner meets the filter in every
//! sweep around its tet's edges, and a wide parameter's rounding costs a
//! look at its big digits each time.

use rayon::prelude::*;

use super::geom::{P3, V3};
use crate::exact::Approx;
#[cfg(doc)]
use crate::exact::Rational;

/// The fewest tets a parallel task rounds: some 1.5 K instructions a tet
/// (see [`crate::par`]).
const PAR_CHUNK: usize = crate::par::min_len(1_500);

/// Per tet, its corners' parameters as [`Rational::to_f64`] rounds them,
/// which of them are exactly that double, and which coordinates two of its
/// corners share: a sweep's difference of two corners then needs no look at
/// their exact values.
pub struct RoundedCorners {
    values: Vec<[[f64; 3]; 4]>,
    /// Bit `3k + i` of a tet's: coordinate `i` of corner `k` is exact.
    exact: Vec<u16>,
    /// Bit `3 (4a + b) + i` of a tet's: corners `a` and `b` have equal
    /// coordinates `i` (set for both orders, and for `a = b`).
    equal: Vec<u64>,
}

/// The bits of [`RoundedCorners::equal`] that pair a corner with itself.
const SAME_CORNER: u64 = {
    let mut bits = 0u64;
    let mut k = 0;
    while k < 4 {
        bits |= 0b111 << (3 * (4 * k + k));
        k += 1;
    }
    bits
};

impl RoundedCorners {
    /// The roundings of every tet's corners (`params`, per tet).
    pub fn of(params: &[[P3; 4]]) -> RoundedCorners {
        let ((values, exact), equal) = params
            .par_iter()
            .with_min_len(PAR_CHUNK)
            .map(|p| {
                let mut exact = 0u16;
                let values: [[f64; 3]; 4] = std::array::from_fn(|k| {
                    std::array::from_fn(|i| {
                        let value = p[k][i].to_f64();
                        if p[k][i].exact_f64() == Some(value) {
                            exact |= 1 << (3 * k + i);
                        }
                        value
                    })
                });
                let is_exact = |k: usize, i: usize| exact >> (3 * k + i) & 1 == 1;
                let mut equal = SAME_CORNER;
                for a in 0..4 {
                    for b in a + 1..4 {
                        for i in 0..3 {
                            // Unequal roundings, or one exact and one not,
                            // are unequal values; two exact ones are their
                            // roundings; only two inexact ones with the same
                            // rounding need their exact values compared.
                            let same = values[a][i] == values[b][i]
                                && is_exact(a, i) == is_exact(b, i)
                                && (is_exact(a, i) || p[a][i] == p[b][i]);
                            if same {
                                equal |= 1 << (3 * (4 * a + b) + i) | 1 << (3 * (4 * b + a) + i);
                            }
                        }
                    }
                }
                ((values, exact), equal)
            })
            .unzip();
        RoundedCorners {
            values,
            exact,
            equal,
        }
    }

    /// Corner `k` of tet `t`, rounded (what `corner_param_f64` gives).
    pub fn corner(&self, t: usize, k: usize) -> [f64; 3] {
        self.values[t][k]
    }

    /// Corner `a` minus corner `b` of tet `t` in the filter: an exact zero
    /// for equal coordinates, as [`super::geom::difference_rounded`] gives,
    /// and otherwise the difference of the kept roundings.
    pub fn difference(&self, t: usize, a: usize, b: usize) -> V3<Approx> {
        let (exact, equal) = (self.exact[t], self.equal[t] >> (3 * (4 * a + b)));
        let (va, vb) = (&self.values[t][a], &self.values[t][b]);
        let approx = |v: f64, k: usize, i: usize| {
            if exact >> (3 * k + i) & 1 == 1 {
                Approx::exact(v)
            } else {
                Approx::rounding(v)
            }
        };
        std::array::from_fn(|i| {
            if equal >> i & 1 == 1 {
                Approx::ZERO
            } else {
                approx(va[i], a, i) - approx(vb[i], b, i)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Field, Rational};
    use proptest::prelude::*;

    /// A coordinate of every kind the filter meets: small dyadics (exact
    /// doubles), thirds (inline, inexact), wide dyadics beyond 53 bits and
    /// wide non-dyadic values, often equal to one another.
    fn coordinate() -> impl Strategy<Value = Rational> {
        let wide = |n: i64, twos: u32, odd: u64| {
            let den = num_bigint::BigInt::from(odd) << twos;
            Rational::from_big(num_bigint::BigInt::from(n) * (1i64 << 40) + 1, den).unwrap()
        };
        prop_oneof![
            (-64i64..64).prop_map(|n| Rational::new(n, 4).unwrap()),
            (-64i64..64).prop_map(|n| Rational::new(n, 3).unwrap()),
            (-(1i64 << 62)..(1i64 << 62)).prop_map(|n| Rational::new(n, 1 << 44).unwrap()),
            (-1000i64..1000, 40u32..90).prop_map(move |(n, t)| wide(n, t, 1)),
            (-1000i64..1000, 40u32..90).prop_map(move |(n, t)| wide(n, t, 3)),
            Just(Rational::ZERO),
        ]
    }

    fn point() -> impl Strategy<Value = P3> {
        [coordinate(), coordinate(), coordinate()]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(1000))]

        /// The kept difference is a sound filter value: its sign, when
        /// known, is the exact difference's, and equal coordinates give an
        /// exact zero; it is never less certain than the difference the
        /// sweep used to make from the exact values. For every ordered pair
        /// of a tet's corners, two of them equal and others sharing a
        /// coordinate.
        #[test]
        fn kept_differences_bound_the_exact_ones(
            a in point(), b in point(), c in point(), same in 0usize..4
        ) {
            let (mut b, mut c) = (b, c);
            if same < 3 {
                b[same] = a[same].clone();
                c[(same + 1) % 3] = b[(same + 1) % 3].clone();
            }
            let corners = [a.clone(), b.clone(), c.clone(), a.clone()];
            let rounded = RoundedCorners::of(std::slice::from_ref(&corners));
            prop_assert_eq!(rounded.corner(0, 1), b.each_ref().map(Rational::to_f64));
            for (x, y) in (0..4).flat_map(|x| (0..4).map(move |y| (x, y))) {
                let (p, q) = (&corners[x], &corners[y]);
                let d = rounded.difference(0, x, y);
                for i in 0..3 {
                    let exact = (&p[i] - &q[i]).signum();
                    if let Some(sign) = d[i].sign_of() {
                        prop_assert_eq!(sign, exact);
                    }
                    if p[i] == q[i] {
                        prop_assert_eq!(d[i].sign_of(), Some(0));
                    }
                    let before = <Approx as Field>::difference_rounded(
                        &p[i], &q[i], [p[i].to_f64(), q[i].to_f64()]);
                    if before.sign_of().is_some() {
                        prop_assert!(d[i].sign_of().is_some(), "{} − {}", p[i], q[i]);
                    }
                }
            }
        }
    }
}

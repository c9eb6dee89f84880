//! Every tet's corners rounded to doubles once, for the floating-point
//! filter of the singular-edge sweeps: a corner meets the filter in every
//! sweep around its tet's edges, and a wide parameter's rounding costs a
//! look at its big digits each time.

use rayon::prelude::*;

use super::geom::{P3, V3};
use crate::exact::{Approx, Rational};

/// The fewest tets a parallel task rounds.
const PAR_CHUNK: usize = 1024;

/// Per tet, its corners' parameters as [`Rational::to_f64`] rounds them, and
/// which of them are exactly that double.
pub struct RoundedCorners {
    values: Vec<[[f64; 3]; 4]>,
    /// Bit `3k + i` of a tet's: coordinate `i` of corner `k` is exact.
    exact: Vec<u16>,
}

impl RoundedCorners {
    /// The roundings of every tet's corners (`params`, per tet).
    pub fn of(params: &[[P3; 4]]) -> RoundedCorners {
        let (values, exact) = params
            .par_iter()
            .with_min_len(PAR_CHUNK)
            .map(|p| {
                let mut exact = 0u16;
                let values = std::array::from_fn(|k| {
                    std::array::from_fn(|i| {
                        let value = p[k][i].to_f64();
                        if p[k][i].exact_f64() == Some(value) {
                            exact |= 1 << (3 * k + i);
                        }
                        value
                    })
                });
                (values, exact)
            })
            .unzip();
        RoundedCorners { values, exact }
    }

    /// Corner `k` of tet `t`, rounded (what `corner_param_f64` gives).
    pub fn corner(&self, t: usize, k: usize) -> [f64; 3] {
        self.values[t][k]
    }

    /// `a − b` in the filter, for corners `a` and `b` of tet `t` with
    /// parameters `pa` and `pb`: an exact zero for equal coordinates, as
    /// [`super::geom::difference_rounded`] gives, from the kept roundings.
    pub fn difference(&self, t: usize, (a, pa): (usize, &P3), (b, pb): (usize, &P3)) -> V3<Approx> {
        let exact = self.exact[t];
        let (va, vb) = (&self.values[t][a], &self.values[t][b]);
        std::array::from_fn(|i| {
            let (ea, eb) = (exact >> (3 * a + i) & 1 == 1, exact >> (3 * b + i) & 1 == 1);
            kept_difference((va[i], ea, &pa[i]), (vb[i], eb, &pb[i]))
        })
    }
}

/// `a − b` in the filter from each value's rounding and whether it is
/// exact. Equal values have equal roundings and flags: two exact ones
/// subtract to an exact zero, and only two inexact ones with the same
/// rounding need their exact values compared.
fn kept_difference(
    (va, ea, a): (f64, bool, &Rational),
    (vb, eb, b): (f64, bool, &Rational),
) -> Approx {
    let approx = |v: f64, exact: bool| {
        if exact {
            Approx::exact(v)
        } else {
            Approx::rounding(v)
        }
    };
    if !ea && !eb && va == vb && a == b {
        return Approx::ZERO;
    }
    approx(va, ea) - approx(vb, eb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Field;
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
        /// sweep used to make from the exact values.
        #[test]
        fn kept_differences_bound_the_exact_ones(a in point(), b in point(), same in 0usize..4) {
            let mut b = b;
            if same < 3 {
                b[same] = a[same].clone();
            }
            let corners = [a.clone(), b.clone(), a.clone(), b.clone()];
            let rounded = RoundedCorners::of(std::slice::from_ref(&corners));
            prop_assert_eq!(rounded.corner(0, 1), b.each_ref().map(Rational::to_f64));
            let d = rounded.difference(0, (0, &a), (1, &b));
            for i in 0..3 {
                let exact = (&a[i] - &b[i]).signum();
                if let Some(sign) = d[i].sign_of() {
                    prop_assert_eq!(sign, exact);
                }
                if a[i] == b[i] {
                    prop_assert_eq!(d[i].sign_of(), Some(0));
                }
                let before = <Approx as Field>::difference_rounded(
                    &a[i], &b[i], [a[i].to_f64(), b[i].to_f64()]);
                if before.sign_of().is_some() {
                    prop_assert!(d[i].sign_of().is_some(), "{} − {}", a[i], b[i]);
                }
            }
        }
    }
}

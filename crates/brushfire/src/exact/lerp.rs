//! A point between two values, `p + λ (q − p)`, as a split point's
//! coordinate is made: one reduction instead of three.

use super::gcd::gcd_u128;
use super::Rational;

/// `p + λ (q − p)`, exact and reduced (the same value as the three
/// operations, with one gcd of words in the common case).
///
/// When `p` and `q` are inline and dyadic (`a / 2^α`, `b / 2^β`, as
/// parameters written from doubles are) and `λ = N / D` is inline, the
/// value is `(a' D + e N) / (2^γ D)` over `γ = max(α, β)`, with `a'`, `b'`
/// the numerators over `2^γ` and `e = b' − a'`. For an odd prime power
/// `p^k` exactly dividing `D`, `p^k` divides `a' D` and `p` does not divide
/// `N`, so the numerator is divisible by `p^j` for `j ≤ k` exactly when `e`
/// is: the odd part of the common factor is `gcd(e, odd part of D)`, and its
/// twos are read off the numerator. Anything that does not fit `i128`
/// takes the three operations.
pub fn between(p: &Rational, q: &Rational, lambda: &Rational) -> Rational {
    if p == q {
        return p.clone();
    }
    if let (Some((a, pa)), Some((b, pb)), Some((n, d))) =
        (p.inline_parts(), q.inline_parts(), lambda.inline_parts())
    {
        if pa & (pa - 1) == 0 && pb & (pb - 1) == 0 {
            if let Some(m) = dyadic_between(a, pa, b, pb, n, d) {
                return m;
            }
        }
    }
    p + &(lambda * &(q - p))
}

/// [`between`] for `p = a / pa`, `q = b / pb` over powers of two and
/// `λ = n / d` (reduced, `pa, pb, d > 0`); `None` when an intermediate
/// overflows `i128`.
fn dyadic_between(a: i64, pa: i64, b: i64, pb: i64, n: i64, d: i64) -> Option<Rational> {
    let gamma = pa.trailing_zeros().max(pb.trailing_zeros());
    let scale = |x: i64, px: i64| (x as i128).checked_mul(1i128 << (gamma - px.trailing_zeros()));
    let (a, b) = (scale(a, pa)?, scale(b, pb)?);
    let (n, d) = (n as i128, d as i128);
    let e = b.checked_sub(a)?;
    let num = a.checked_mul(d)?.checked_add(e.checked_mul(n)?)?;
    if num == 0 {
        return Some(Rational::ZERO);
    }
    let den = d.checked_mul(1i128 << gamma)?;
    let odd = (d >> d.trailing_zeros()) as u128;
    let common_odd = if odd == 1 || e == 0 {
        1
    } else {
        gcd_u128(e.unsigned_abs(), odd) as i128
    };
    let twos = num.trailing_zeros().min(den.trailing_zeros());
    Some(Rational::from_i128_parts(
        (num / common_odd) >> twos,
        (den / common_odd) >> twos,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).expect("nonzero")
    }

    /// The three operations, as the split made them before.
    fn plain(p: &Rational, q: &Rational, lambda: &Rational) -> Rational {
        p + &(lambda * &(q - p))
    }

    #[test]
    fn shared_factors_twos_and_overflow() {
        // e = 3/4 - 1/4 = 1/2 shares nothing with 3; e = 6/8 - 0 shares a
        // 3 with λ's denominator 9; twos cancel across γ and D.
        let cases = [
            (r(1, 4), r(3, 4), r(1, 3)),
            (r(0, 1), r(6, 8), r(2, 9)),
            (r(5, 2), r(-7, 16), r(5, 12)),
            (r(1, 2), r(1, 2), r(1, 3)),
            (r(3, 1), r(-3, 1), r(1, 2)),
            (r(-1, 1 << 40), r(1, 1 << 62), r(1, 3)),
            (
                r(i64::MAX, 1 << 62),
                r(i64::MIN, 1),
                r(i64::MAX - 1, i64::MAX),
            ),
            (r(i64::MIN, 1), r(i64::MAX, 1 << 3), r(1, 1 << 61)),
            // Not dyadic, or not inline: the plain path.
            (r(1, 3), r(2, 5), r(1, 7)),
            (
                &Rational::from_int(i64::MAX) * &Rational::from_int(4),
                r(1, 8),
                r(1, 3),
            ),
        ];
        for (p, q, lambda) in &cases {
            assert_eq!(
                between(p, q, lambda),
                plain(p, q, lambda),
                "{p} {q} {lambda}"
            );
            assert_eq!(
                between(q, p, lambda),
                plain(q, p, lambda),
                "{q} {p} {lambda}"
            );
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        /// Dyadic ends of any width up to `i64`, λ with odd and even
        /// denominators sharing factors with the ends' difference.
        #[test]
        fn matches_the_three_operations(
            a in any::<i64>(), alpha in 0u32..63,
            b in any::<i64>(), beta in 0u32..63,
            n in 1i64..1 << 40, d in 2i64..1 << 40, small in any::<bool>(),
        ) {
            let (a, b) = if small { (a >> 40, b >> 40) } else { (a, b) };
            let p = r(a, 1 << alpha);
            let q = r(b, 1 << beta);
            let lambda = r(n.min(d - 1), d);
            prop_assert_eq!(between(&p, &q, &lambda), plain(&p, &q, &lambda));
            let third = r(1, 3);
            let q3 = &q * &r(3, 1);
            prop_assert_eq!(between(&p, &q3, &third), plain(&p, &q3, &third));
        }
    }
}

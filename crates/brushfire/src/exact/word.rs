//! Inline values over one machine-word denominator, for polynomials (tet
//! volumes, facet areas) evaluated in `i128` with one reduction at the end.

use num_bigint::BigInt;

use super::gcd::gcd_u128;
use super::Rational;

/// `values` as `i64` numerators over one common denominator `d > 0` (the
/// least common multiple of theirs), when every value is inline and the
/// denominator and numerators fit `i64`.
pub fn over_word_denominator<const N: usize>(values: [&Rational; N]) -> Option<([i64; N], i64)> {
    let mut den = 1i64;
    for v in values {
        let (_, d) = v.inline_parts()?;
        if d != den && d != 1 {
            let g = gcd_u128(den as u128, d as u128) as i64;
            den = (den / g).checked_mul(d)?;
        }
    }
    let mut nums = [0i64; N];
    for (n, v) in nums.iter_mut().zip(values) {
        let (a, d) = v.inline_parts()?;
        *n = a.checked_mul(den / d)?;
    }
    Some((nums, den))
}

/// `num / den^power` reduced (`/ 6` more when `sixth`), for `den > 0` and
/// `power ≤ 3`: the denominator stays factored, so no gcd of big numbers is
/// taken.
pub fn over_word_power(num: BigInt, den: i64, power: u32, sixth: bool) -> Rational {
    debug_assert!(den > 0 && power <= 3);
    let twos = den.trailing_zeros();
    let odd = (den >> twos) as u128;
    let mut factors = [odd; 4];
    let mut count = if odd == 1 { 0 } else { power as usize };
    if sixth {
        factors[count] = 3;
        count += 1;
    }
    let twos = u64::from(twos * power + u32::from(sixth));
    Rational::from_factored(num, twos, &factors[..count])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn common_denominators_and_factored_results() {
        let (a, b, c) = (r(3, 4), r(-5, 6), r(7, 1));
        let (nums, den) = over_word_denominator([&a, &b, &c]).unwrap();
        assert_eq!((nums, den), ([9, -10, 84], 12));
        // 10 / (12^2 · 6) = 5 / 432.
        assert_eq!(over_word_power(BigInt::from(10), 12, 2, true), r(5, 432));
        assert_eq!(over_word_power(BigInt::from(-48), 4, 3, false), r(-3, 4));
        assert_eq!(over_word_power(BigInt::from(9), 1, 3, true), r(3, 2));
        // Denominators whose least common multiple overflows, and wide values.
        let wide = r(1, 1 << 62);
        let odd = r(1, (1 << 61) - 1);
        assert!(over_word_denominator([&wide, &odd]).is_none());
        let big = &r(i64::MAX, 1) * &r(4, 1);
        assert!(over_word_denominator([&big]).is_none());
        // A numerator that no longer fits once scaled.
        assert!(over_word_denominator([&r(i64::MAX, 1), &r(1, 2)]).is_none());
    }
}

//! Exact integer helpers: floors of rationals and the per-class integer
//! minimum of the separable objective.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::ToPrimitive;

use crate::exact::{over_common_denominator, Rational};

/// `⌊r⌋`, or `None` when it does not fit `i64`.
pub(crate) fn floor(r: &Rational) -> Option<i64> {
    if let Some(n) = r.to_i64() {
        return Some(n);
    }
    let (nums, den) = over_common_denominator(&[r]);
    nums[0].div_floor(&den).to_i64()
}

/// `n` as a rational.
pub(crate) fn int(n: i64) -> Rational {
    Rational::from_int(n)
}

/// The exact value `w·x² + b·x` of one class's term (the constant dropped).
pub(crate) fn quadratic(w: i64, b: &Rational, x: i64) -> Rational {
    let x = int(x);
    &(&int(w) * &(&x * &x)) + &(b * &x)
}

/// The integer `x ∈ [lo, hi]` minimizing `w·x² + b·x` (`w > 0`; `hi = None`
/// is unbounded) and that minimum; on a tie the smaller `x`. `None` when the
/// minimizer does not fit `i64`.
pub(crate) fn integer_argmin(
    w: i64,
    b: &Rational,
    lo: i64,
    hi: Option<i64>,
) -> Option<(i64, Rational)> {
    // The real minimizer is −b / 2w; the integer one is its floor or ceiling.
    let vertex = (-b).checked_div(&int(2 * w))?;
    let below = floor(&vertex)?;
    let clamp = |x: i64| match hi {
        Some(h) => x.clamp(lo, h),
        None => x.max(lo),
    };
    let (a, c) = (clamp(below), clamp(below.checked_add(1)?));
    let (fa, fc) = (quadratic(w, b, a), quadratic(w, b, c));
    Some(if fc < fa { (c, fc) } else { (a, fa) })
}

/// `gcd` of the absolute values (0 for an empty list).
pub(crate) fn gcd_all(values: impl Iterator<Item = i64>) -> i64 {
    values.fold(0i64, |g, v| g.gcd(&v))
}

/// The positive primitive integer vector proportional to positive rationals:
/// the values over their common denominator, divided by the numerators' gcd.
/// `None` when an entry does not fit `i64`.
pub(crate) fn primitive_multiple(values: &[&Rational]) -> Option<Vec<i64>> {
    let (nums, _) = over_common_denominator(values);
    let g = nums.iter().fold(BigInt::from(0), |g, n| g.gcd(n));
    nums.iter().map(|n| (n / &g).to_i64()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn floors_round_toward_minus_infinity() {
        assert_eq!(floor(&r(7, 2)), Some(3));
        assert_eq!(floor(&r(-7, 2)), Some(-4));
        assert_eq!(floor(&r(6, 3)), Some(2));
        let big = &Rational::from_int(i64::MAX) * &Rational::from_int(4);
        assert_eq!(floor(&big), None);
    }

    #[test]
    fn integer_argmin_clamps_and_breaks_ties_low() {
        // 2x² − 2·(5/2)·2x = 2(x − 5/2)² − const: a tie between 2 and 3.
        let b = r(-10, 1);
        assert_eq!(integer_argmin(2, &b, 1, None).unwrap().0, 2);
        assert_eq!(integer_argmin(2, &b, 3, None).unwrap().0, 3);
        assert_eq!(integer_argmin(2, &b, 1, Some(1)).unwrap().0, 1);
        // x² (target 0) with x ≥ 1.
        assert_eq!(
            integer_argmin(1, &Rational::ZERO, 1, None).unwrap(),
            (1, int(1))
        );
    }

    #[test]
    fn primitive_multiple_of_dyadic_lengths() {
        let v = primitive_multiple(&[&r(3, 4), &r(3, 2), &r(9, 8)]).unwrap();
        assert_eq!(v, vec![2, 4, 3]);
    }
}

//! Exact sums of many rationals.
//!
//! Adding rationals one by one reduces every partial sum by a gcd of ever
//! larger numbers. Parameters written from doubles are dyadic (their
//! denominators are powers of two), and the areas and volumes made from
//! them have denominators `2^k` or `3 · 2^k` (a tet's volume carries a
//! sixth): those terms are gathered as one integer over `3 · 2^k`, with
//! shifts and no gcd at all. The other terms (with the odd denominators of
//! points where the fire split an edge) are kept apart and added pairwise as
//! unreduced fractions, so that a comparison needs no gcd of the large
//! numbers a partial sum of them can have.

use num_bigint::BigInt;
use num_traits::Zero;

use super::Rational;

/// A running exact sum.
#[derive(Clone, Debug, Default)]
pub struct Sum {
    /// The terms of denominator `2^k` or `3 · 2^k`: `dyadic / (3 · 2^exponent)`.
    dyadic: BigInt,
    exponent: u64,
    /// The other terms.
    rest: Vec<Rational>,
    /// Terms small enough to add inline, while their sum stays so.
    inline: Rational,
}

impl Sum {
    /// Add `x`.
    pub fn add(&mut self, x: &Rational) {
        if x.is_zero() {
            return;
        }
        if x.is_inline() && self.inline.is_inline() {
            self.inline = &self.inline + x;
            return;
        }
        let Some((num, k)) = x.third_dyadic_parts() else {
            self.rest.push(x.clone());
            return;
        };
        if k > self.exponent {
            if !self.dyadic.is_zero() {
                self.dyadic <<= k - self.exponent;
            }
            self.exponent = k;
        }
        self.dyadic += num << (self.exponent - k);
    }

    /// The sum so far as an unreduced fraction `(numerator, denominator > 0)`.
    fn fraction(&self) -> (BigInt, BigInt) {
        let mut terms: Vec<(BigInt, BigInt)> = self
            .rest
            .iter()
            .chain([&self.inline])
            .map(Rational::big_parts)
            .collect();
        terms.push((self.dyadic.clone(), BigInt::from(3) << self.exponent));
        while terms.len() > 1 {
            let mut next = Vec::with_capacity(terms.len().div_ceil(2));
            let mut pairs = terms.into_iter();
            while let Some((a, b)) = pairs.next() {
                next.push(match pairs.next() {
                    Some((c, d)) if b == d => (a + c, b),
                    Some((c, d)) => (a * &d + c * &b, b * d),
                    None => (a, b),
                });
            }
            terms = next;
        }
        terms.pop().expect("one term")
    }

    /// True when the sum equals `x` (no gcd of the sum's parts is taken).
    pub fn equals(&self, x: &Rational) -> bool {
        let (n, d) = self.fraction();
        let (a, b) = x.big_parts();
        n * b == a * d
    }

    /// The sum so far.
    pub fn value(&self) -> Rational {
        let (n, d) = self.fraction();
        Rational::from_big(n, d).expect("positive denominator")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn matches_one_by_one_addition() {
        let terms = [
            r(1, 4),
            r(-3, 8),
            r(5, 3),
            r(7, 1 << 40),
            r(-1, 6),
            r(i64::MAX, 1 << 62),
            r(5, 3 << 20),
            r(1, 12),
        ];
        let mut big = &Rational::from_int(i64::MAX) * &Rational::from_int(3);
        big = &big / &Rational::from_int(1 << 50);
        let mut expected = Rational::ZERO;
        let mut total = Sum::default();
        for t in terms.iter().chain([&big]) {
            expected = &expected + t;
            total.add(t);
            assert_eq!(total.value(), expected);
            assert!(total.equals(&expected));
            assert!(!total.equals(&(&expected + &r(1, 1 << 60))));
        }
        let collected: Rational = terms.iter().sum();
        assert_eq!(collected, terms.iter().fold(Rational::ZERO, |a, t| &a + t));
    }
}

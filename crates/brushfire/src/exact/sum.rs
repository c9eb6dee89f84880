//! Exact sums of many rationals.
//!
//! Adding rationals one by one reduces every partial sum by a gcd of ever
//! larger numbers. Instead, terms are gathered by the odd part of their
//! denominators: terms that share one (all dyadic ones, whose odd part is 1;
//! a tet's volume carries a sixth, odd part 3; the pieces of one split tet,
//! whose points share their denominators' odd factors) add up as one
//! integer over `odd · 2^k`, with shifts and no gcd at all. The groups are
//! then added pairwise as unreduced fractions, so that a comparison needs no
//! gcd of the large numbers such a sum can have.

use num_bigint::{BigInt, BigUint};
use num_traits::Zero;
use rustc_hash::FxHashMap;

use super::Rational;

/// A running exact sum.
#[derive(Clone, Debug, Default)]
pub struct Sum {
    /// Per odd part `o` of the terms' denominators: their sum as
    /// `numerator / (o · 2^exponent)`.
    groups: FxHashMap<BigUint, (BigInt, u64)>,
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
        let (num, odd, k) = x.odd_and_twos();
        self.add_fraction(num, odd, k);
    }

    /// Add `num / (odd · 2^k)`, for odd `odd`.
    fn add_fraction(&mut self, num: BigInt, odd: BigUint, k: u64) {
        debug_assert!(odd.bit(0));
        if num.is_zero() {
            return;
        }
        let (sum, exponent) = self
            .groups
            .entry(odd)
            .or_insert_with(|| (BigInt::zero(), k));
        if k > *exponent {
            if !sum.is_zero() {
                *sum <<= k - *exponent;
            }
            *exponent = k;
        }
        *sum += num << (*exponent - k);
    }

    /// The sum so far as an unreduced fraction `(numerator, denominator > 0)`.
    fn fraction(&self) -> (BigInt, BigInt) {
        // Any order of the groups gives the same exact value.
        let mut terms: Vec<(BigInt, BigInt)> = vec![self.inline.big_parts()];
        terms.extend(
            self.groups
                .iter()
                .map(|(odd, (n, k))| (n.clone(), BigInt::from(odd.clone()) << *k)),
        );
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
        // Unreduced fractions give the same value.
        let mut unreduced = Sum::default();
        for t in terms.iter().chain([&big]) {
            let (num, odd, k) = t.odd_and_twos();
            unreduced.add_fraction(num * 15, odd * 5u32, k + 1);
            unreduced.add_fraction(BigInt::zero(), BigUint::from(1u8), 0);
        }
        assert_eq!(unreduced.value(), &expected * &Rational::new(3, 2).unwrap());
        let collected: Rational = terms.iter().sum();
        assert_eq!(collected, terms.iter().fold(Rational::ZERO, |a, t| &a + t));
    }

    mod random {
        use super::*;
        use num_rational::BigRational;
        use proptest::prelude::*;

        /// Inline terms and wide ones over shared and distinct odd parts,
        /// some beyond `u128`.
        fn term() -> impl Strategy<Value = Rational> {
            let odd = [
                BigInt::from(1),
                BigInt::from(3),
                BigInt::from(24661261360943u64),
                BigInt::from(24661261360943u64) * 96054563405097u64,
                BigInt::from(3).pow(90) * 11,
            ];
            (any::<i64>(), 0u32..100, 0..odd.len(), 0u32..80).prop_map(move |(n, s, o, k)| {
                Rational::from_big(BigInt::from(n) << s, &odd[o] << k).expect("nonzero")
            })
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(500))]

            #[test]
            fn sums_match_big_rationals(terms in proptest::collection::vec(term(), 0..20)) {
                let mut sum = Sum::default();
                let mut expected = BigRational::from_integer(0.into());
                for t in &terms {
                    sum.add(t);
                    expected += t.to_string().parse::<BigRational>().expect("a fraction");
                }
                let value = sum.value();
                prop_assert_eq!(value.to_string().parse::<BigRational>().unwrap(), expected);
                prop_assert!(sum.equals(&value));
                prop_assert!(!sum.equals(&(&value + &Rational::new(1, 3).unwrap())));
            }
        }
    }
}

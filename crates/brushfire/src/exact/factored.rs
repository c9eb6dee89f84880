//! Unreduced fractions over factored denominators, for exact sums of many
//! tet volumes and facet areas.
//!
//! A parameter's denominator is `2^k` times an odd part; a mesh has few
//! distinct odd parts (its wide vertices'), and a tet's volume or a facet's
//! area has, over its corners' homogeneous coordinates, a denominator that
//! is a product of them. A [`Fraction`] keeps that product as the list of
//! its distinct odd factors with their multiplicities. Two fractions add
//! over the union of their lists (each factor to the larger multiplicity),
//! so a sum over a whole mesh stays over the product of the mesh's distinct
//! odd parts, not over the product of every term's denominator; no gcd is
//! taken while adding, and [`Fraction::to_rational`] reduces once, by a
//! remainder per listed factor (a prime common to the numerator and the
//! denominator divides some listed factor).

use num_bigint::{BigInt, BigUint};
use num_traits::{One, ToPrimitive, Zero};

use super::fixed::Fixed;
use super::gcd::{gcd, gcd_u128};
use super::rational::remainder;
use super::Rational;

/// `2^twos · Π f^e` over distinct odd factors `f > 1`, sorted.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Denominator {
    twos: u64,
    odd: Vec<(BigUint, u32)>,
}

impl Denominator {
    /// `2^twos · odd^power`, for odd `odd`.
    pub fn power(twos: u64, odd: BigUint, power: u32) -> Denominator {
        debug_assert!(odd.bit(0));
        let odd = if odd.is_one() || power == 0 {
            Vec::new()
        } else {
            vec![(odd, power)]
        };
        Denominator { twos, odd }
    }

    /// The product of `self` and `other` (multiplicities add).
    pub fn times(&self, other: &Denominator) -> Denominator {
        let mut odd = Vec::with_capacity(self.odd.len() + other.odd.len());
        let (mut a, mut b) = (self.odd.iter().peekable(), other.odd.iter().peekable());
        loop {
            let next = match (a.peek(), b.peek()) {
                (Some(x), Some(y)) if x.0 == y.0 => {
                    let e = x.1 + y.1;
                    let f = x.0.clone();
                    a.next();
                    b.next();
                    (f, e)
                }
                (Some(x), Some(y)) if x.0 < y.0 => a.next().cloned().expect("peeked"),
                (Some(_), Some(_)) | (None, Some(_)) => b.next().cloned().expect("peeked"),
                (Some(_), None) => a.next().cloned().expect("peeked"),
                (None, None) => break,
            };
            odd.push(next);
        }
        Denominator {
            twos: self.twos + other.twos,
            odd,
        }
    }

    /// The denominator as an integer.
    pub fn value(&self) -> BigInt {
        let odd = self
            .odd
            .iter()
            .fold(BigUint::one(), |p, (f, e)| p * f.pow(*e));
        BigInt::from(odd) << self.twos
    }
}

/// `num / den`, not reduced.
#[derive(Clone, Debug)]
pub struct Fraction {
    num: BigInt,
    den: Denominator,
}

impl Fraction {
    /// `num / den`.
    pub fn new(num: BigInt, den: Denominator) -> Fraction {
        Fraction { num, den }
    }

    /// Zero.
    pub fn zero() -> Fraction {
        Fraction::new(BigInt::zero(), Denominator::default())
    }

    /// The integer `n`.
    pub fn from_int(n: i64) -> Fraction {
        Fraction::new(BigInt::from(n), Denominator::default())
    }

    /// `|self| / 2`.
    pub fn half_magnitude(self) -> Fraction {
        let mut den = self.den;
        den.twos += 1;
        let num = if self.num.sign() == num_bigint::Sign::Minus {
            -self.num
        } else {
            self.num
        };
        Fraction::new(num, den)
    }

    /// `-self`.
    pub fn negated(self) -> Fraction {
        Fraction::new(-self.num, self.den)
    }

    /// `self · x`, unreduced: `x`'s denominator joins the factors.
    pub fn times(self, x: &Rational) -> Fraction {
        let (n, odd, twos) = x.odd_and_twos();
        let den = self.den.times(&Denominator::power(twos, odd, 1));
        Fraction::new(self.num * n, den)
    }

    /// `self / 6`.
    pub fn sixth(&self) -> Fraction {
        let three = Denominator::power(1, BigUint::from(3u8), 1);
        Fraction::new(self.num.clone(), self.den.times(&three))
    }

    /// `self + other`, over the union of their denominators' factors. The
    /// operands are taken, so that a numerator the sum does not scale or
    /// shift is not copied, and equal factor lists (always, in a dyadic
    /// sum) are not merged.
    pub fn add(self, other: Fraction) -> Fraction {
        if other.num.is_zero() {
            return self;
        }
        if self.num.is_zero() {
            return other;
        }
        // What each side's numerator is scaled by: the other's factors it
        // lacks (or has to a lower power).
        let (mut for_self, mut for_other) = (Scale::default(), Scale::default());
        let odd = if self.den.odd == other.den.odd {
            self.den.odd
        } else {
            let mut odd = Vec::with_capacity(self.den.odd.len().max(other.den.odd.len()));
            let (mut a, mut b) = (
                self.den.odd.iter().peekable(),
                other.den.odd.iter().peekable(),
            );
            loop {
                match (a.peek(), b.peek()) {
                    (Some(x), Some(y)) if x.0 == y.0 => {
                        let (f, ea, eb) = (&x.0, x.1, y.1);
                        if ea < eb {
                            for_self.by(f, eb - ea);
                        } else if eb < ea {
                            for_other.by(f, ea - eb);
                        }
                        odd.push((f.clone(), ea.max(eb)));
                        a.next();
                        b.next();
                    }
                    (Some(x), Some(y)) if x.0 < y.0 => {
                        for_other.by(&x.0, x.1);
                        odd.push(a.next().cloned().expect("peeked"));
                    }
                    (Some(_), Some(_)) | (None, Some(_)) => {
                        let y = b.next().expect("peeked");
                        for_self.by(&y.0, y.1);
                        odd.push(y.clone());
                    }
                    (Some(_), None) => {
                        let x = a.next().expect("peeked");
                        for_other.by(&x.0, x.1);
                        odd.push(x.clone());
                    }
                    (None, None) => break,
                }
            }
            odd
        };
        let twos = self.den.twos.max(other.den.twos);
        let x = shifted(for_self.apply(self.num), twos - self.den.twos);
        let y = shifted(for_other.apply(other.num), twos - other.den.twos);
        Fraction::new(x + y, Denominator { twos, odd })
    }

    /// True when `self` and `other` are the same number (for tests: the
    /// refinement check no longer sums volumes).
    #[cfg(test)]
    pub fn equals(&self, other: &Fraction) -> bool {
        if self.den == other.den {
            return self.num == other.num;
        }
        &self.num * other.den.value() == &other.num * self.den.value()
    }

    /// The value, reduced: a remainder by each listed factor, no gcd of
    /// the large parts.
    pub fn to_rational(&self) -> Rational {
        if self.num.is_zero() {
            return Rational::ZERO;
        }
        let shift = self.num.trailing_zeros().unwrap_or(0).min(self.den.twos);
        let mut num = &self.num >> shift;
        let mut den = BigUint::one();
        for (f, e) in &self.den.odd {
            for copy in 0..*e {
                let (mut rest, mut shared) = (f.clone(), false);
                while !rest.is_one() {
                    let g = common_factor(num.magnitude(), &rest);
                    if g.is_one() {
                        break;
                    }
                    shared = true;
                    num /= BigInt::from(g.clone());
                    rest /= g;
                }
                den *= rest;
                if !shared {
                    // The whole factor is prime to the numerator: so are
                    // its other copies.
                    den *= f.pow(*e - copy - 1);
                    break;
                }
            }
        }
        Rational::from_reduced_parts(num, BigInt::from(den) << (self.den.twos - shift))
    }
}

/// `gcd(x, f)` for odd `f > 1`: through a remainder, in words when `f` fits.
fn common_factor(x: &BigUint, f: &BigUint) -> BigUint {
    match f.to_u128() {
        Some(w) => BigUint::from(gcd_u128(remainder(x, w), w)),
        None => gcd(&(x % f), f),
    }
}

/// A product of factors, gathered in a word while it fits.
#[derive(Default)]
struct Scale {
    word: u128,
    big: Option<BigUint>,
}

impl Scale {
    fn by(&mut self, f: &BigUint, e: u32) {
        for _ in 0..e {
            match (f.to_u128(), self.word.max(1)) {
                (Some(w), acc) if acc.checked_mul(w).is_some() => self.word = acc * w,
                _ => {
                    let big = self.big.take().unwrap_or_else(BigUint::one);
                    self.big = Some(big * self.word.max(1) * f);
                    self.word = 1;
                }
            }
        }
    }

    fn apply(&self, x: BigInt) -> BigInt {
        let mut y = x;
        if self.word > 1 {
            y *= BigInt::from(self.word);
        }
        if let Some(b) = &self.big {
            y *= BigInt::from(b.clone());
        }
        y
    }
}

/// `x · 2^k`, without touching `x` when `k` is zero.
fn shifted(x: BigInt, k: u64) -> BigInt {
    if k == 0 {
        x
    } else {
        x << k
    }
}

/// A running sum of fractions, added pairwise in order (a binary counter),
/// so that no large partial sum meets each small term.
#[derive(Default)]
pub struct FractionSum {
    /// Partial sums of `2^level` terms, by decreasing level.
    stack: Vec<(u32, Fraction)>,
}

impl FractionSum {
    /// Add `x`.
    pub fn add(&mut self, x: Fraction) {
        let mut top = (0, x);
        while let Some((level, _)) = self.stack.last() {
            if *level != top.0 {
                break;
            }
            let (level, below) = self.stack.pop().expect("a last one");
            top = (level + 1, below.add(top.1));
        }
        self.stack.push(top);
    }

    /// The sum.
    pub fn total(self) -> Fraction {
        self.stack
            .into_iter()
            .rev()
            .map(|(_, x)| x)
            .reduce(|a, b| b.add(a))
            .unwrap_or_else(Fraction::zero)
    }
}

/// The homogeneous coordinates of a point: `x_i = coords[i] / w` for
/// integers `coords` and `w = 2^t · Π o`, the product of the distinct odd
/// parts `o` of the coordinates' denominators (by value; not their least
/// common multiple, so that no gcd is taken and the factors stay those of
/// the parameters).
pub fn homogeneous<const N: usize>(x: [&Rational; N]) -> ([BigInt; N], BigInt, Denominator) {
    let parts = x.map(Rational::odd_and_twos);
    let twos = parts.iter().map(|p| p.2).max().unwrap_or(0);
    let mut odd: Vec<&BigUint> = parts.iter().map(|p| &p.1).filter(|o| !o.is_one()).collect();
    odd.sort_unstable();
    odd.dedup();
    let nums = std::array::from_fn(|i| {
        let (n, o, k) = &parts[i];
        let mut n = n << (twos - k);
        for f in &odd {
            if *f != o {
                n *= BigInt::from((*f).clone());
            }
        }
        n
    });
    let den = Denominator {
        twos,
        odd: odd.iter().map(|f| ((*f).clone(), 1)).collect(),
    };
    (nums, den.value(), den)
}

/// [`homogeneous`] in machine words: `None` unless every value's parts fit
/// `i128` and every homogeneous coordinate is below `2^126` in magnitude
/// (so that a product of two and a difference of such products fit 256
/// bits).
pub fn homogeneous_words<const N: usize>(
    x: [&Rational; N],
) -> Option<([i128; N], i128, Denominator)> {
    const BITS: u32 = 126;
    let mut parts = [(0i128, 1u128, 0u32); N];
    let mut odd = [1u128; N];
    let (mut count, mut twos) = (0, 0);
    for (part, v) in parts.iter_mut().zip(x) {
        let (n, d) = v.i128_parts()?;
        let k = d.trailing_zeros();
        let o = (d >> k) as u128;
        if o != 1 && !odd[..count].contains(&o) {
            odd[count] = o;
            count += 1;
        }
        twos = twos.max(k);
        *part = (n, o, k);
    }
    let odd = &mut odd[..count];
    odd.sort_unstable();
    let product = odd.iter().try_fold(1u128, |p, &o| p.checked_mul(o))?;
    if 128 - product.leading_zeros() + twos >= BITS {
        return None;
    }
    let w = (product << twos) as i128;
    let mut nums = [0i128; N];
    for (n, &(a, o, k)) in nums.iter_mut().zip(&parts) {
        let scale = odd
            .iter()
            .filter(|&&f| f != o)
            .fold(1u128 << (twos - k), |p, &f| p * f);
        *n = a.checked_mul(scale as i128)?;
        if n.unsigned_abs() >> BITS != 0 {
            return None;
        }
    }
    let den = Denominator {
        twos: u64::from(twos),
        odd: odd.iter().map(|&f| (BigUint::from(f), 1)).collect(),
    };
    Some((nums, w, den))
}

/// [`homogeneous`] of a point in `L`-limb stack integers (the same
/// coordinates and weight, `[n_0, n_1, n_2, w]`), with no allocation: for
/// a split point, whose coordinates share one odd denominator part (or
/// have none, on an iso-plane), `w` is their least common denominator.
/// `None` when a value's parts need more than `L` limbs or an entry is not
/// below `2^(64L − 2)` in magnitude.
pub fn homogeneous_fixed<const L: usize>(x: [&Rational; 3]) -> Option<[Fixed<L>; 4]> {
    let mut parts = [(false, [0u64; L], [0u64; L], 0u32); 3];
    let mut odd = [[0u64; L]; 3];
    let (mut count, mut twos) = (0, 0);
    for (part, v) in parts.iter_mut().zip(x) {
        let (negative, num, den) = v.limbs::<L>()?;
        let k = limbs::trailing_zeros(&den);
        let o = limbs::shr(&den, k);
        if !limbs::is_one(&o) && !odd[..count].contains(&o) {
            odd[count] = o;
            count += 1;
        }
        twos = twos.max(k);
        *part = (negative, num, o, k);
    }
    let odd = &odd[..count];
    let mut w = [0u64; L];
    w[0] = 1;
    for f in odd {
        w = limbs::mul(&w, f)?;
    }
    let mut out = [Fixed::from_magnitude(false, limbs::shl(&w, twos)?)?; 4];
    for (o, (negative, num, own, k)) in out.iter_mut().zip(&parts) {
        let mut n = limbs::shl(num, twos - k)?;
        for f in odd.iter().filter(|&f| f != own) {
            n = limbs::mul(&n, f)?;
        }
        *o = Fixed::from_magnitude(*negative, n)?;
    }
    Some(out)
}

/// Unsigned integers as `L` little-endian 64-bit limbs.
mod limbs {
    /// The number of trailing zero bits of a nonzero `x`.
    pub fn trailing_zeros<const L: usize>(x: &[u64; L]) -> u32 {
        let mut count = 0;
        for &w in x {
            if w != 0 {
                return count + w.trailing_zeros();
            }
            count += 64;
        }
        count
    }

    /// True when `x` is 1.
    pub fn is_one<const L: usize>(x: &[u64; L]) -> bool {
        x[0] == 1 && x[1..].iter().all(|&w| w == 0)
    }

    /// `x >> k`, for `k < 64 L`.
    pub fn shr<const L: usize>(x: &[u64; L], k: u32) -> [u64; L] {
        let (words, bits) = ((k / 64) as usize, k % 64);
        let mut out = [0u64; L];
        for i in 0..L - words {
            let low = x[i + words] >> bits;
            let high = match x.get(i + words + 1) {
                Some(&h) if bits > 0 => h << (64 - bits),
                _ => 0,
            };
            out[i] = low | high;
        }
        out
    }

    /// `x << k`, when it fits `L` limbs.
    pub fn shl<const L: usize>(x: &[u64; L], k: u32) -> Option<[u64; L]> {
        let (words, bits) = ((k / 64) as usize, k % 64);
        let used = x
            .iter()
            .rposition(|&w| w != 0)
            .map_or(0, |top| 64 * top as u32 + 64 - x[top].leading_zeros());
        if used + k > 64 * L as u32 {
            return if used == 0 { Some([0; L]) } else { None };
        }
        let mut out = [0u64; L];
        for i in (words..L).rev() {
            let low = x[i - words] << bits;
            let carry = match i.checked_sub(words + 1) {
                Some(j) if bits > 0 => x[j] >> (64 - bits),
                _ => 0,
            };
            out[i] = low | carry;
        }
        Some(out)
    }

    /// `x · y`, when it fits `L` limbs.
    pub fn mul<const L: usize>(x: &[u64; L], y: &[u64; L]) -> Option<[u64; L]> {
        let mut out = [0u64; L];
        for (i, &a) in x.iter().enumerate() {
            if a == 0 {
                continue;
            }
            let mut carry = 0u128;
            for (j, &b) in y.iter().enumerate() {
                let t = u128::from(a) * u128::from(b) + carry;
                if i + j >= L {
                    if t != 0 {
                        return None;
                    }
                    continue;
                }
                let t = t + u128::from(out[i + j]);
                out[i + j] = t as u64;
                carry = t >> 64;
            }
            if carry != 0 {
                return None;
            }
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;
    use proptest::prelude::*;

    fn big_of(x: &Fraction) -> BigRational {
        BigRational::new(x.num.clone(), x.den.value())
    }

    fn of(num: i64, twos: u64, odd: &[(u128, u32)]) -> Fraction {
        let mut den = Denominator::power(twos, BigUint::one(), 0);
        for &(f, e) in odd {
            den = den.times(&Denominator::power(0, BigUint::from(f), e));
        }
        Fraction::new(BigInt::from(num), den)
    }

    #[test]
    fn sums_over_the_union_of_factors_and_reduce() {
        // 1/(4·3·5) + 1/(2·5^2) = 1/60 + 1/50 = 11/300.
        let a = of(1, 2, &[(3, 1), (5, 1)]);
        let b = of(1, 1, &[(5, 2)]);
        let s = a.add(b);
        assert_eq!(s.den.value(), BigInt::from(300));
        assert_eq!(s.to_rational(), Rational::new(11, 300).unwrap());
        // Cancellation down to an integer: 7/15 + 8/15 = 1.
        let one = of(7, 0, &[(15, 1)]).add(of(8, 0, &[(15, 1)]));
        assert_eq!(one.to_rational(), Rational::ONE);
        assert!(one.equals(&of(3, 0, &[(3, 1)])));
        assert!(!one.equals(&of(4, 0, &[(3, 1)])));
        // Factors sharing primes (15 and 5): the sum need not be over the
        // least common multiple, and still reduces.
        let x = of(2, 0, &[(15, 2)]).add(of(-2, 0, &[(5, 3)]));
        assert_eq!(
            x.to_rational(),
            &Rational::new(2, 225).unwrap() - &Rational::new(2, 125).unwrap()
        );
        // Dyadic terms (no odd factors): 3/32 + 1/4 = 11/32, and a term
        // over the same factors, unscaled: 1/(4·3) + 1/(8·3) = 1/8.
        let dyadic = of(3, 5, &[]).add(of(1, 2, &[]));
        assert_eq!(dyadic.to_rational(), Rational::new(11, 32).unwrap());
        let same = of(1, 2, &[(3, 1)]).add(of(1, 3, &[(3, 1)]));
        assert_eq!(same.to_rational(), Rational::new(1, 8).unwrap());
        // 3/4 · 5/(2·3) = 5/8, and its negation.
        let product = of(3, 2, &[]).times(&Rational::new(5, 6).unwrap());
        assert_eq!(product.clone().to_rational(), Rational::new(5, 8).unwrap());
        assert_eq!(
            product.negated().to_rational(),
            Rational::new(-5, 8).unwrap()
        );
        assert_eq!(
            of(5, 1, &[]).sixth().to_rational(),
            Rational::new(5, 12).unwrap()
        );
        assert_eq!(Fraction::zero().to_rational(), Rational::ZERO);
        assert!(FractionSum::default().total().equals(&Fraction::zero()));
    }

    #[test]
    fn wide_factors_reduce() {
        // An odd factor beyond u128, to a power, partly cancelled.
        let p = BigUint::from(3u8).pow(90) + 2u8; // odd, about 143 bits
        let den = Denominator::power(3, p.clone(), 2);
        let num = BigInt::from(p.clone()) * 10;
        let x = Fraction::new(num, den);
        let expected = Rational::from_big(BigInt::from(5), BigInt::from(p) * 4).unwrap();
        assert_eq!(x.to_rational(), expected);
    }

    /// A random fraction: a numerator of up to 200 bits over `2^k` and up to
    /// three odd factors from a small pool (some sharing primes, one beyond
    /// u128), to random powers.
    fn fraction() -> impl Strategy<Value = Fraction> {
        let pool: Vec<BigUint> = vec![
            BigUint::from(3u8),
            BigUint::from(15u8),
            BigUint::from(24661261360943u64),
            BigUint::from(24661261360943u128 * 96054563405097),
            BigUint::from(3u8).pow(100) * 7u8,
        ];
        (
            proptest::collection::vec(any::<u64>(), 1..4),
            any::<bool>(),
            0u64..70,
            proptest::collection::vec((0..pool.len(), 1u32..4), 0..4),
        )
            .prop_map(move |(words, negative, twos, factors)| {
                let mut num = words
                    .iter()
                    .fold(BigInt::zero(), |n, &w| (n << 64) + BigInt::from(w));
                if negative {
                    num = -num;
                }
                let mut den = Denominator::power(twos, BigUint::one(), 0);
                for (i, e) in factors {
                    den = den.times(&Denominator::power(0, pool[i].clone(), e));
                }
                Fraction::new(num, den)
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(500))]

        #[test]
        fn sums_and_reductions_match_big_rationals(
            terms in proptest::collection::vec(fraction(), 1..12)
        ) {
            let mut sum = FractionSum::default();
            let mut halves = [FractionSum::default(), FractionSum::default()];
            let mut expected = BigRational::zero();
            for (i, t) in terms.iter().enumerate() {
                expected += big_of(t);
                sum.add(t.clone());
                halves[usize::from(2 * i >= terms.len())].add(t.clone());
                prop_assert_eq!(t.to_rational(), Rational::from_big(
                    big_of(t).numer().clone(), big_of(t).denom().clone()).unwrap());
            }
            let total = sum.total();
            prop_assert_eq!(big_of(&total), expected.clone());
            let exact = Rational::from_big(expected.numer().clone(), expected.denom().clone()).unwrap();
            prop_assert_eq!(total.to_rational(), exact.clone());
            let [first, second] = halves;
            let merged = first.total().add(second.total());
            prop_assert!(merged.equals(&total));
            prop_assert!(!merged.equals(&total.clone().add(of(1, 80, &[]))));
            prop_assert_eq!(big_of(&total.sixth()), expected / BigRational::from_integer(6.into()));
        }

        #[test]
        fn word_homogeneous_coordinates_agree_with_big_ones(
            x in fraction(), y in fraction(), z in fraction()
        ) {
            let p = [x.to_rational(), y.to_rational(), z.to_rational()];
            let (n, w, den) = homogeneous([&p[0], &p[1], &p[2]]);
            match homogeneous_words([&p[0], &p[1], &p[2]]) {
                Some((nw, ww, dw)) => {
                    prop_assert_eq!(&BigInt::from(ww), &w);
                    prop_assert_eq!(nw.map(BigInt::from), n);
                    prop_assert_eq!(dw, den);
                }
                // Refused only when something does not fit.
                None => prop_assert!(
                    w.bits() >= 126 || n.iter().any(|v| v.bits() >= 126)
                        || p.iter().any(|v| v.i128_parts().is_none())
                ),
            }
        }

        #[test]
        fn stack_homogeneous_coordinates_agree_with_big_ones(
            x in fraction(), y in fraction(), z in fraction(), shared in 0u8..4
        ) {
            // Coordinates over one denominator but for powers of two, as a
            // split point's are, or over any.
            let x = x.to_rational();
            let over_x = |f: &Fraction, twos: usize| {
                let (_, d) = x.big_parts();
                Rational::from_big(f.num.clone(), d << twos).expect("nonzero")
            };
            let (y, z) = match shared {
                0 => (over_x(&y, 3), over_x(&z, 0)),
                1 => (over_x(&y, 0), Rational::new(5, 64).expect("nonzero")),
                _ => (y.to_rational(), z.to_rational()),
            };
            let (n, w, _) = homogeneous([&x, &y, &z]);
            let fits = |v: &BigInt| v.bits() <= 254;
            let parts_fit = [&x, &y, &z].iter().all(|v| {
                let (a, b) = v.big_parts();
                a.bits() <= 256 && b.bits() <= 256
            });
            match homogeneous_fixed::<4>([&x, &y, &z]) {
                Some(h) => {
                    prop_assert_eq!(h.map(Fixed::to_bigint), [n[0].clone(), n[1].clone(), n[2].clone(), w]);
                }
                None => prop_assert!(!parts_fit || !fits(&w) || !n.iter().all(fits)),
            }
        }

        #[test]
        fn limb_arithmetic_matches_big_integers(
            a in any::<[u64; 3]>(), b in any::<[u64; 3]>(), k in 0u32..192, top in 0u8..3
        ) {
            let big = |x: &[u64; 3]| x.iter().rev().fold(BigUint::zero(), |s, &d| (s << 64) + d);
            let mut a = a;
            // Short values too, so that products and shifts fit.
            for w in a.iter_mut().skip(usize::from(top) + 1) {
                *w = 0;
            }
            let mut b = b;
            b[2] = 0;
            let limit = BigUint::one() << 192;
            let (x, y) = (big(&a), big(&b));
            prop_assert_eq!(limbs::shl(&a, k).map(|r| big(&r)),
                Some(&x << k).filter(|r| *r < limit));
            prop_assert_eq!(big(&limbs::shr(&a, k)), &x >> k);
            prop_assert_eq!(limbs::mul(&a, &b).map(|r| big(&r)),
                Some(&x * &y).filter(|r| *r < limit));
            if !x.is_zero() {
                prop_assert_eq!(u64::from(limbs::trailing_zeros(&a)), x.trailing_zeros().unwrap());
            }
            prop_assert_eq!(limbs::is_one(&a), x.is_one());
        }

        #[test]
        fn homogeneous_coordinates_are_the_point(
            x in fraction(), y in fraction(), z in fraction()
        ) {
            let p = [x.to_rational(), y.to_rational(), z.to_rational()];
            let (n, w, den) = homogeneous([&p[0], &p[1], &p[2]]);
            prop_assert_eq!(&w, &den.value());
            for i in 0..3 {
                let back = Rational::from_big(n[i].clone(), w.clone()).unwrap();
                prop_assert_eq!(&back, &p[i]);
            }
        }
    }
}

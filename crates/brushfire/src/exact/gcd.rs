//! The greatest common divisor of big integers, by the binary algorithm on
//! machine words in place (no allocation per step), finishing in `u128`
//! once both values fit.

use num_bigint::BigUint;
use std::cmp::Ordering;

/// `gcd(a, b)` of `u128` values.
pub(super) fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    if a > b {
        std::mem::swap(&mut a, &mut b);
    }
    if a <= u128::from(u64::MAX) {
        // One remainder brings a wide operand down to a word (a 90-bit
        // numerator over a 45-bit odd denominator, as parameters often are).
        b %= a;
        if b == 0 {
            return a;
        }
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if (a | b) <= u128::from(u64::MAX) {
            // Both fit a word: the rest in `u64`, at half the cost a step.
            return u128::from(odd_gcd_u64(a as u64, b as u64)) << shift;
        }
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// `gcd(a, b)` of odd `a` and non-zero `b`, by the binary algorithm.
pub(super) fn odd_gcd_u64(mut a: u64, mut b: u64) -> u64 {
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a;
        }
    }
}

/// Little-endian words without high zero words.
fn trim(x: &mut Vec<u64>) {
    while x.last() == Some(&0) {
        x.pop();
    }
}

fn trailing_zeros(x: &[u64]) -> u64 {
    let words = x.iter().take_while(|&&w| w == 0).count();
    words as u64 * 64 + u64::from(x[words].trailing_zeros())
}

/// `x >>= n` in place.
fn shift_right(x: &mut Vec<u64>, n: u64) {
    let (words, bits) = ((n / 64) as usize, (n % 64) as u32);
    x.drain(..words);
    if bits > 0 {
        for i in 0..x.len() {
            let high = x.get(i + 1).map_or(0, |&w| w << (64 - bits));
            x[i] = (x[i] >> bits) | high;
        }
    }
    trim(x);
}

fn compare(x: &[u64], y: &[u64]) -> Ordering {
    x.len()
        .cmp(&y.len())
        .then_with(|| x.iter().rev().cmp(y.iter().rev()))
}

/// `x -= y` in place, for `x ≥ y`.
fn subtract(x: &mut Vec<u64>, y: &[u64]) {
    let mut borrow = false;
    for (i, w) in x.iter_mut().enumerate() {
        let (d, b1) = w.overflowing_sub(y.get(i).copied().unwrap_or(0));
        let (d, b2) = d.overflowing_sub(u64::from(borrow));
        *w = d;
        borrow = b1 || b2;
    }
    trim(x);
}

fn to_u128(x: &[u64]) -> u128 {
    x.iter()
        .rev()
        .fold(0, |acc, &w| (acc << 64) | u128::from(w))
}

/// `gcd(a, b)` of big unsigned integers. Operands of very different sizes
/// are first brought together by one division (the binary steps would
/// otherwise shave the larger one bit by bit).
pub(super) fn gcd(a: &BigUint, b: &BigUint) -> BigUint {
    let (small, large) = if a.bits() <= b.bits() { (a, b) } else { (b, a) };
    if small.bits() > 0 && large.bits() > small.bits() + 64 {
        return gcd(small, &(large % small));
    }
    let (mut u, mut v) = (a.to_u64_digits(), b.to_u64_digits());
    if u.is_empty() {
        return b.clone();
    }
    if v.is_empty() {
        return a.clone();
    }
    let shift = trailing_zeros(&u).min(trailing_zeros(&v));
    let tu = trailing_zeros(&u);
    shift_right(&mut u, tu);
    loop {
        if u.len() <= 2 && v.len() <= 2 {
            return BigUint::from(gcd_u128(to_u128(&u), to_u128(&v))) << shift;
        }
        let tv = trailing_zeros(&v);
        shift_right(&mut v, tv);
        if compare(&u, &v) == Ordering::Greater {
            std::mem::swap(&mut u, &mut v);
        }
        subtract(&mut v, &u);
        if v.is_empty() {
            let words: Vec<u32> = u
                .iter()
                .flat_map(|&w| [w as u32, (w >> 32) as u32])
                .collect();
            return BigUint::from_slice(&words) << shift;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_integer::Integer;

    #[test]
    fn matches_the_library_gcd() {
        let p = BigUint::from(2u32).pow(89) - 1u32; // a Mersenne prime
        let q = BigUint::from(3u32).pow(70);
        let cases = [
            (&p * &q * 12u32, &q * 18u32 * 7u32),
            (&p << 200, &p * 5u32),
            (&q * &q, &q + 1u32),
            (BigUint::from(0u32), q.clone()),
            (BigUint::from(1u32) << 300, BigUint::from(6u32) << 100),
        ];
        for (a, b) in &cases {
            assert_eq!(gcd(a, b), a.gcd(b), "gcd({a}, {b})");
            assert_eq!(gcd(b, a), a.gcd(b));
        }
    }

    #[test]
    fn word_gcd_matches_the_library_gcd() {
        let odd = 24661261360943u128; // a parameter's 45-bit odd factor
        let cases = [
            (0, 0),
            (0, 7),
            (12, 18),
            ((odd * 3) << 50, (odd * 5) << 3),
            (odd * odd * 9, odd << 40),
            (u128::MAX, u128::from(u64::MAX)),
            (u128::MAX - 1, (u128::MAX >> 1) - 4),
            ((1 << 100) + 1, 1 << 64),
            (u128::from(u64::MAX) * 6, u128::from(u64::MAX) * 4),
        ];
        for (a, b) in cases {
            assert_eq!(gcd_u128(a, b), a.gcd(&b), "gcd({a}, {b})");
            assert_eq!(gcd_u128(b, a), a.gcd(&b));
        }
    }

    proptest::proptest! {
        /// Wide steps, then word steps once both values fit `u64`: the
        /// library's gcd, on values of any width with common factors of any
        /// width (below, at and above the word boundary).
        #[test]
        fn word_gcd_matches_the_library_gcd_at_any_width(
            a: u128,
            b: u128,
            common: u64,
            narrow in 0u32..128,
        ) {
            let (x, y) = (a >> narrow, b >> (127 - narrow));
            let (p, q) = ((a >> 66) * u128::from(common), (b >> 64) * u128::from(common >> 2));
            for (x, y) in [(a, b), (x, y), (p, q), (p, (a >> 66) * u128::from(common >> 2))] {
                proptest::prop_assert_eq!(gcd_u128(x, y), x.gcd(&y), "gcd({}, {})", x, y);
            }
        }
    }
}

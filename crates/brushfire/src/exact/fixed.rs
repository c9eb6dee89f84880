//! Fixed-width two's-complement integers on the stack, for the products of
//! determinants whose entries fit a machine word pair: a tet's 4×4
//! homogeneous determinant of `i128` entries takes no allocation, where big
//! integers would allocate for each of its forty-odd operations.

use num_bigint::{BigInt, BigUint, Sign};

/// A signed integer of `L` little-endian 64-bit limbs, two's complement.
/// Arithmetic wraps: callers bound their operands so that it never does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fixed<const L: usize>([u64; L]);

impl<const L: usize> Fixed<L> {
    /// `x`, sign-extended.
    pub fn from_i128(x: i128) -> Self {
        let fill = if x < 0 { u64::MAX } else { 0 };
        let mut limbs = [fill; L];
        for (k, limb) in limbs.iter_mut().enumerate().take(2) {
            *limb = (x >> (64 * k)) as u64;
        }
        Fixed(limbs)
    }

    fn is_negative(&self) -> bool {
        self.0[L - 1] >> 63 == 1
    }

    /// The sign: −1, 0 or 1.
    pub fn signum(&self) -> i32 {
        if self.is_negative() {
            -1
        } else {
            i32::from(self.0.iter().any(|&w| w != 0))
        }
    }

    /// `x`, when its magnitude is below `2^(64L − 2)` (so that the
    /// determinants of such entries fit their result limbs).
    pub fn from_bigint(x: &BigInt) -> Option<Self> {
        if x.bits() > 64 * L as u64 - 2 {
            return None;
        }
        let mut limbs = [0u64; L];
        for (limb, d) in limbs.iter_mut().zip(x.magnitude().iter_u64_digits()) {
            *limb = d;
        }
        let value = Fixed(limbs);
        Some(if x.sign() == Sign::Minus {
            value.neg()
        } else {
            value
        })
    }

    /// `±magnitude` (negative when `negative`), when the magnitude is below
    /// `2^(64L − 2)`, as [`Fixed::from_bigint`] bounds it.
    pub fn from_magnitude(negative: bool, magnitude: [u64; L]) -> Option<Self> {
        if magnitude[L - 1] >> 62 != 0 {
            return None;
        }
        let value = Fixed(magnitude);
        Some(if negative { value.neg() } else { value })
    }

    /// `self + other`, wrapping.
    pub fn add(self, other: Self) -> Self {
        let mut carry = false;
        let mut out = [0u64; L];
        for (o, (a, b)) in out.iter_mut().zip(self.0.iter().zip(&other.0)) {
            let (s, c1) = a.overflowing_add(*b);
            let (s, c2) = s.overflowing_add(u64::from(carry));
            *o = s;
            carry = c1 || c2;
        }
        Fixed(out)
    }

    /// `-self`, wrapping.
    pub fn neg(self) -> Self {
        let mut one = [0u64; L];
        one[0] = 1;
        Fixed(self.0.map(|w| !w)).add(Fixed(one))
    }

    /// `self - other`, wrapping.
    pub fn sub(self, other: Self) -> Self {
        self.add(other.neg())
    }

    /// `|self|` as limbs (exact for every value, as an unsigned number).
    fn magnitude(self) -> [u64; L] {
        if self.is_negative() {
            self.neg().0
        } else {
            self.0
        }
    }

    /// The product in `M ≥ L + K` limbs, so that it cannot overflow.
    pub fn mul<const K: usize, const M: usize>(self, other: Fixed<K>) -> Fixed<M> {
        debug_assert!(M >= L + K);
        let (a, b) = (self.magnitude(), other.magnitude());
        let mut out = [0u64; M];
        for (i, &x) in a.iter().enumerate() {
            if x == 0 {
                continue;
            }
            let mut carry = 0u128;
            for (j, &y) in b.iter().enumerate() {
                let t = u128::from(x) * u128::from(y) + u128::from(out[i + j]) + carry;
                out[i + j] = t as u64;
                carry = t >> 64;
            }
            let mut k = i + K;
            while carry != 0 && k < M {
                let t = u128::from(out[k]) + carry;
                out[k] = t as u64;
                carry = t >> 64;
                k += 1;
            }
        }
        let product = Fixed(out);
        if self.is_negative() != other.is_negative() {
            product.neg()
        } else {
            product
        }
    }

    /// The value as a big integer.
    pub fn to_bigint(self) -> BigInt {
        let sign = if self.is_negative() {
            Sign::Minus
        } else {
            Sign::Plus
        };
        let digits: Vec<u32> = self
            .magnitude()
            .iter()
            .flat_map(|&w| [w as u32, (w >> 32) as u32])
            .collect();
        BigInt::from_biguint(sign, BigUint::new(digits))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn arithmetic_matches_big_integers(
            a in any::<i128>(), b in any::<i128>(), c in any::<i128>(), d in any::<i128>()
        ) {
            let big = |x: i128| BigInt::from(x);
            let (x, y) = (Fixed::<2>::from_i128(a), Fixed::<2>::from_i128(b));
            prop_assert_eq!(x.to_bigint(), big(a));
            let p: Fixed<4> = x.mul(y);
            prop_assert_eq!(p.to_bigint(), big(a) * big(b));
            let q: Fixed<4> = Fixed::<2>::from_i128(c).mul(Fixed::<2>::from_i128(d));
            // Differences of products of values below 2^126 fit 256 bits.
            let (sa, sb, sc, sd) = (a >> 2, b >> 2, c >> 2, d >> 2);
            let m: Fixed<4> = Fixed::<2>::from_i128(sa)
                .mul::<2, 4>(Fixed::<2>::from_i128(sb))
                .sub(Fixed::<2>::from_i128(sc).mul(Fixed::<2>::from_i128(sd)));
            prop_assert_eq!(m.to_bigint(), big(sa) * big(sb) - big(sc) * big(sd));
            prop_assert_eq!(p.signum(), (big(a) * big(b)).cmp(&big(0)) as i32);
            let r: Fixed<8> = p.mul(q);
            prop_assert_eq!(r.to_bigint(), big(a) * big(b) * big(c) * big(d));
            let s: Fixed<8> = x.mul::<4, 8>(q).add(Fixed::from_i128(a)).neg();
            prop_assert_eq!(s.to_bigint(), -(big(a) * big(c) * big(d) + big(a)));
        }
    }

    #[test]
    fn big_integers_round_trip_within_the_bound() {
        let three = BigInt::from(3).pow(118); // 188 bits
        for x in [
            three.clone(),
            -three.clone(),
            BigInt::from(0),
            BigInt::from(-5),
        ] {
            assert_eq!(Fixed::<3>::from_bigint(&x).unwrap().to_bigint(), x);
        }
        assert!(Fixed::<3>::from_bigint(&(BigInt::from(1) << 190u32)).is_none());
        assert!(Fixed::<3>::from_bigint(&((BigInt::from(1) << 190u32) - 1)).is_some());
    }

    #[test]
    fn extremes() {
        let min = Fixed::<2>::from_i128(i128::MIN);
        let square: Fixed<4> = min.mul(min);
        assert_eq!(
            square.to_bigint(),
            BigInt::from(i128::MIN) * BigInt::from(i128::MIN)
        );
        assert_eq!(Fixed::<3>::from_i128(0).neg().to_bigint(), BigInt::from(0));
        assert_eq!(Fixed::<2>::from_i128(-1).to_bigint(), BigInt::from(-1));
    }
}

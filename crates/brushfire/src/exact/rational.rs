//! An exact rational number with an inline fast path.
//!
//! Values whose numerator and denominator fit in `i64` are stored inline and
//! computed with `i128` intermediates; anything larger falls back to an
//! arbitrary-precision [`BigRational`], shared by reference count: copies of
//! a wide value (a split point's parameter in every piece of a tet, the
//! refined mesh's copy of the arena's parameters) share one allocation, so a
//! clone neither allocates nor copies digits. The representation is
//! canonical (a value that fits inline is always inline, fractions are
//! always reduced, the denominator is positive), so structural equality and
//! hashing are exact.

use std::cmp::Ordering;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::num::NonZeroI64;
use std::ops::{Add, Div, Mul, Neg, Sub};
use std::sync::Arc;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// An exact rational number.
pub struct Rational(Repr);

enum Repr {
    /// `num / den` with `den > 0` and `gcd(num, den) == 1`. The denominator
    /// is a `NonZeroI64`, whose niche (zero) marks `Big`: a `Rational` takes
    /// 16 bytes, not 24, and a point's parameters 48.
    Small { num: i64, den: NonZeroI64 },
    /// Only for values that do not fit `Small`; immutable and shared.
    Big(Arc<BigRational>),
}

use super::gcd::{gcd, gcd_u128};

const _: () = assert!(std::mem::size_of::<Rational>() == 16);

/// The denominator of an integer.
const ONE_DEN: NonZeroI64 = match NonZeroI64::new(1) {
    Some(one) => one,
    None => panic!("one is not zero"),
};

/// `Repr::Small { num, den }` for `den > 0`.
#[inline]
const fn small(num: i64, den: i64) -> Repr {
    match NonZeroI64::new(den) {
        Some(den) => Repr::Small { num, den },
        None => panic!("a zero denominator"),
    }
}

impl Rational {
    /// Zero.
    pub const ZERO: Rational = Rational(Repr::Small {
        num: 0,
        den: ONE_DEN,
    });
    /// One.
    pub const ONE: Rational = Rational(Repr::Small {
        num: 1,
        den: ONE_DEN,
    });

    /// The integer `n`.
    pub const fn from_int(n: i64) -> Rational {
        Rational(Repr::Small {
            num: n,
            den: ONE_DEN,
        })
    }

    /// `num / den`, reduced. Returns `None` when `den` is zero.
    pub fn new(num: i64, den: i64) -> Option<Rational> {
        if den == 0 {
            return None;
        }
        Some(Self::from_i128(num as i128, den as i128))
    }

    /// `num / den` already in lowest terms with `den > 0` (not checked in
    /// release builds).
    pub(crate) fn new_reduced(num: i64, den: i64) -> Rational {
        debug_assert!(den > 0 && gcd_u128(num.unsigned_abs() as u128, den as u128) == 1);
        if num == 0 {
            return Rational::ZERO;
        }
        Rational(small(num, den))
    }

    /// `num / den` from arbitrary-precision parts. Returns `None` when `den` is zero.
    pub(crate) fn from_big(num: BigInt, den: BigInt) -> Option<Rational> {
        if den.is_zero() {
            return None;
        }
        Some(Self::from_big_parts(num, den))
    }

    /// Reduce `num / den` (with `den != 0`, neither `i128::MIN`) into
    /// canonical form.
    pub(super) fn from_i128(mut num: i128, mut den: i128) -> Rational {
        debug_assert!(den != 0);
        if den < 0 {
            // i128::MIN cannot arise from products of i64 values.
            num = -num;
            den = -den;
        }
        if num == 0 {
            return Rational::ZERO;
        }
        // Shift out common twos; then only odd parts can share a factor, and
        // a power-of-two denominator (the dyadic case) has none left.
        let twos = num.trailing_zeros().min(den.trailing_zeros());
        num >>= twos;
        den >>= twos;
        let den_odd = den >> den.trailing_zeros();
        if den_odd > 1 {
            let g = gcd_u128(num.unsigned_abs() >> num.trailing_zeros(), den_odd as u128) as i128;
            if g > 1 {
                num /= g;
                den /= g;
            }
        }
        Self::from_i128_parts(num, den)
    }

    /// `num / den` for `den > 0` and `num != 0` sharing no odd factor (a
    /// Knuth-style sum or product whose odd parts are known coprime): only
    /// common twos are shifted out.
    fn from_i128_odd_coprime(mut num: i128, mut den: i128) -> Rational {
        debug_assert!(den > 0 && num != 0);
        let twos = num.trailing_zeros().min(den.trailing_zeros());
        num >>= twos;
        den >>= twos;
        Self::from_i128_parts(num, den)
    }

    /// `num / den`, reduced, with `den > 0`: inline when both fit `i64`.
    #[inline]
    pub(super) fn from_i128_parts(num: i128, den: i128) -> Rational {
        match (i64::try_from(num), i64::try_from(den)) {
            (Ok(num), Ok(den)) => Rational(small(num, den)),
            _ => Rational(Repr::Big(Arc::new(BigRational::new_raw(
                BigInt::from(num),
                BigInt::from(den),
            )))),
        }
    }

    /// Reduce `num / den` (with `den != 0`) given as big integers. Common
    /// factors of two are shifted out first; the remaining gcd is of odd
    /// parts, and is skipped when the denominator is a power of two (the
    /// common case: decimal files written from doubles are dyadic).
    fn from_big_parts(mut num: BigInt, mut den: BigInt) -> Rational {
        debug_assert!(!den.is_zero());
        if num.is_zero() {
            return Rational::ZERO;
        }
        if den.is_negative() {
            num = -num;
            den = -den;
        }
        let twos = num
            .trailing_zeros()
            .unwrap_or(0)
            .min(den.trailing_zeros().unwrap_or(0));
        if twos > 0 {
            num >>= twos;
            den >>= twos;
        }
        let den_odd = &den >> den.trailing_zeros().unwrap_or(0);
        if !den_odd.is_one() {
            let num_odd = &num >> num.trailing_zeros().unwrap_or(0);
            let g = BigInt::from(gcd(num_odd.magnitude(), den_odd.magnitude()));
            if !g.is_one() {
                num /= &g;
                den /= &g;
            }
        }
        Self::from_big_ratio(BigRational::new_raw(num, den))
    }

    /// `num / den`, already reduced, with `den > 0`.
    pub(super) fn from_reduced_parts(num: BigInt, den: BigInt) -> Rational {
        debug_assert!(den.is_positive());
        Self::from_big_ratio(BigRational::new_raw(num, den))
    }

    /// Canonicalize a (reduced) big ratio: demote to inline when it fits.
    fn from_big_ratio(r: BigRational) -> Rational {
        if let (Some(num), Some(den)) = (r.numer().to_i64(), r.denom().to_i64()) {
            return Rational(small(num, den));
        }
        Rational(Repr::Big(Arc::new(r)))
    }

    /// The numerator's sign (true when negative) and the magnitudes of the
    /// numerator and the denominator as `L` little-endian 64-bit limbs,
    /// read in place; `None` when either needs more limbs.
    pub(super) fn limbs<const L: usize>(&self) -> Option<(bool, [u64; L], [u64; L])> {
        let (mut num, mut den) = ([0u64; L], [0u64; L]);
        match &self.0 {
            Repr::Small { num: n, den: d } => {
                if L == 0 {
                    return None;
                }
                num[0] = n.unsigned_abs();
                den[0] = d.get() as u64;
                Some((*n < 0, num, den))
            }
            Repr::Big(b) => {
                let fill = |out: &mut [u64; L], x: &num_bigint::BigUint| {
                    let digits = x.iter_u64_digits();
                    if digits.len() > L {
                        return false;
                    }
                    for (o, d) in out.iter_mut().zip(digits) {
                        *o = d;
                    }
                    true
                };
                let ok =
                    fill(&mut num, b.numer().magnitude()) && fill(&mut den, b.denom().magnitude());
                ok.then_some((b.numer().is_negative(), num, den))
            }
        }
    }

    /// `(n, odd, k)` with `self == n / (odd · 2^k)` and `odd` odd.
    pub(super) fn odd_and_twos(&self) -> (BigInt, num_bigint::BigUint, u64) {
        match &self.0 {
            Repr::Small { num, den } => {
                let den = den.get();
                let k = den.trailing_zeros();
                let odd = num_bigint::BigUint::from((den >> k) as u64);
                (BigInt::from(*num), odd, u64::from(k))
            }
            Repr::Big(b) => {
                let d = b.denom().magnitude();
                let k = d.trailing_zeros().unwrap_or(0);
                (b.numer().clone(), d >> k, k)
            }
        }
    }

    /// `num / (2^twos · Π odd_factors)`, reduced, for odd nonzero factors.
    /// No gcd of big numbers is taken: twos are shifted out, and each
    /// factor meets the numerator through a remainder in `u128`. (A prime
    /// common to the numerator and the product divides some factor, so the
    /// result is in lowest terms once no factor shares one with it.)
    pub(crate) fn from_factored(num: BigInt, twos: u64, odd_factors: &[u128]) -> Rational {
        if num.is_zero() {
            return Rational::ZERO;
        }
        let shift = num.trailing_zeros().unwrap_or(0).min(twos);
        let mut num = num >> shift;
        let mut den = BigInt::one();
        // The denominator's product, gathered in a word while it fits.
        let mut word: u128 = 1;
        for &f in odd_factors {
            debug_assert!(f % 2 == 1);
            let mut f = f;
            while f > 1 {
                let g = gcd_u128(remainder(num.magnitude(), f), f);
                if g == 1 {
                    break;
                }
                num /= g;
                f /= g;
            }
            match word.checked_mul(f) {
                Some(p) => word = p,
                None => {
                    den *= word;
                    word = f;
                }
            }
        }
        den *= word;
        Self::from_reduced_parts(num, den << (twos - shift))
    }

    /// Numerator and (positive) denominator as `i128`, when both fit.
    pub(super) fn i128_parts(&self) -> Option<(i128, i128)> {
        match &self.0 {
            Repr::Small { num, den } => Some((i128::from(*num), i128::from(den.get()))),
            Repr::Big(b) => Some((b.numer().to_i128()?, b.denom().to_i128()?)),
        }
    }

    /// Numerator and (positive) denominator as big integers.
    pub(super) fn big_parts(&self) -> (BigInt, BigInt) {
        match &self.0 {
            Repr::Small { num, den } => (BigInt::from(*num), BigInt::from(den.get())),
            Repr::Big(b) => (b.numer().clone(), b.denom().clone()),
        }
    }

    fn to_big(&self) -> BigRational {
        match &self.0 {
            Repr::Small { num, den } => {
                BigRational::new_raw(BigInt::from(*num), BigInt::from(den.get()))
            }
            Repr::Big(b) => (**b).clone(),
        }
    }

    /// `(numerator, denominator)` when the value is stored inline.
    #[inline]
    pub(crate) fn inline_parts(&self) -> Option<(i64, i64)> {
        match self.0 {
            Repr::Small { num, den } => Some((num, den.get())),
            Repr::Big(_) => None,
        }
    }

    /// True when the value is stored inline (numerator and denominator fit `i64`).
    pub(crate) fn is_inline(&self) -> bool {
        matches!(self.0, Repr::Small { .. })
    }

    /// True for zero.
    #[inline]
    pub fn is_zero(&self) -> bool {
        matches!(self.0, Repr::Small { num: 0, .. })
    }

    /// True when the denominator is one.
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small { den, .. } => den.get() == 1,
            Repr::Big(b) => b.is_integer(),
        }
    }

    /// The integer value, when the value is an integer that fits `i64`.
    pub fn to_i64(&self) -> Option<i64> {
        match &self.0 {
            Repr::Small { num, den } if den.get() == 1 => Some(*num),
            _ => None,
        }
    }

    /// −1, 0 or 1.
    #[inline]
    pub fn signum(&self) -> i32 {
        match &self.0 {
            Repr::Small { num, .. } => num.signum() as i32,
            Repr::Big(b) => {
                if b.is_negative() {
                    -1
                } else if b.is_zero() {
                    0
                } else {
                    1
                }
            }
        }
    }

    /// The absolute value.
    pub fn abs(&self) -> Rational {
        if self.signum() < 0 {
            -self
        } else {
            self.clone()
        }
    }

    /// The nearest `f64` (for geometry output only; never for decisions).
    #[inline]
    pub fn to_f64(&self) -> f64 {
        match &self.0 {
            Repr::Small { num, den } => *num as f64 / den.get() as f64,
            Repr::Big(b) => big_to_f64(b),
        }
    }

    /// The value as an `f64` when that is exact (a dyadic fraction with a
    /// numerator of at most 53 bits).
    pub fn exact_f64(&self) -> Option<f64> {
        match &self.0 {
            Repr::Small { num, den }
                if num.unsigned_abs() <= 1 << 53 && den.get().count_ones() == 1 =>
            {
                Some(*num as f64 / den.get() as f64)
            }
            Repr::Small { .. } => None,
            Repr::Big(b) => {
                let (num, den) = (b.numer(), b.denom());
                let k = den.trailing_zeros()?;
                if den.bits() != k + 1 || num.bits() > 53 {
                    return None;
                }
                // A 53-bit integer times a power of two: exact while normal.
                let x = num.to_f64()?
                    * 2f64.powi(-(k.min(1000) as i32))
                    * 2f64.powi(-((k - k.min(1000)) as i32));
                (x.abs() >= f64::MIN_POSITIVE).then_some(x)
            }
        }
    }

    /// The exact value of a finite double (every one is a dyadic rational);
    /// `None` for infinities and NaN.
    pub fn from_f64(x: f64) -> Option<Rational> {
        if !x.is_finite() {
            return None;
        }
        if x == 0.0 {
            return Some(Rational::ZERO);
        }
        let (mantissa, exponent) = dyadic_parts(x);
        let m = BigInt::from(mantissa) * if x < 0.0 { -1 } else { 1 };
        let one = BigInt::from(1u8);
        Some(if exponent >= 0 {
            Self::from_big_parts(m << exponent as usize, one)
        } else {
            Self::from_big_parts(m, one << (-exponent) as usize)
        })
    }

    /// The multiplicative inverse; `None` for zero.
    pub fn recip(&self) -> Option<Rational> {
        if self.is_zero() {
            return None;
        }
        Some(match &self.0 {
            // Reduced already: only the sign moves to the numerator.
            Repr::Small { num, den } => {
                let den = den.get() as i128;
                let flipped = if *num < 0 { -den } else { den };
                Self::from_i128_parts(flipped, (*num as i128).abs())
            }
            Repr::Big(b) => {
                let (num, den) = (b.numer(), b.denom());
                let flipped = if num.is_negative() { -den } else { den.clone() };
                Self::from_big_ratio(BigRational::new_raw(flipped, num.abs()))
            }
        })
    }

    /// `self / rhs`; `None` when `rhs` is zero.
    pub fn checked_div(&self, rhs: &Rational) -> Option<Rational> {
        rhs.recip().map(|r| self * &r)
    }

    /// The smaller of two values.
    pub fn min(self, other: Rational) -> Rational {
        if other < self {
            other
        } else {
            self
        }
    }

    /// The larger of two values.
    pub fn max(self, other: Rational) -> Rational {
        if other > self {
            other
        } else {
            self
        }
    }
}

/// `x mod f` for `f > 0`: digit by digit in `u128` when `f` fits a word
/// (no big division, no allocation), else by big division.
pub(super) fn remainder(x: &num_bigint::BigUint, f: u128) -> u128 {
    if let Ok(small) = u64::try_from(f) {
        let small = u128::from(small);
        return x
            .iter_u64_digits()
            .rev()
            .fold(0u128, |r, d| ((r << 64) | u128::from(d)) % small);
    }
    (x % f).to_u128().expect("a remainder below f")
}

/// `(m, e)` with `|x| = m · 2^e` for a finite double `x`: its mantissa (with
/// the hidden bit) and exponent.
pub fn dyadic_parts(x: f64) -> (u64, i64) {
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i64;
    let fraction = bits & ((1u64 << 52) - 1);
    if exponent == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u64 << 52), exponent - 1075)
    }
}

impl Clone for Rational {
    #[inline]
    fn clone(&self) -> Self {
        match &self.0 {
            Repr::Small { num, den } => Rational(Repr::Small {
                num: *num,
                den: *den,
            }),
            Repr::Big(b) => Rational(Repr::Big(b.clone())),
        }
    }
}

impl Default for Rational {
    fn default() -> Self {
        Rational::ZERO
    }
}

impl From<i64> for Rational {
    fn from(n: i64) -> Self {
        Rational::from_int(n)
    }
}

impl From<i32> for Rational {
    fn from(n: i32) -> Self {
        Rational::from_int(n as i64)
    }
}

impl PartialEq for Rational {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        match (&self.0, &other.0) {
            (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) => a == c && b == d,
            // Canonical form: equal values have equal parts. (`BigRational`'s
            // own `==` expands both into continued fractions, a big division
            // per step.)
            (Repr::Big(a), Repr::Big(b)) => {
                Arc::ptr_eq(a, b) || (a.numer() == b.numer() && a.denom() == b.denom())
            }
            // Canonical form: an inline value never equals a big one.
            _ => false,
        }
    }
}

impl Eq for Rational {}

impl Hash for Rational {
    fn hash<H: Hasher>(&self, state: &mut H) {
        match &self.0 {
            Repr::Small { num, den } => {
                0u8.hash(state);
                num.hash(state);
                den.hash(state);
            }
            Repr::Big(b) => {
                // The parts, not `BigRational`'s hash (a continued fraction,
                // a big division per term); canonical, so equal values agree.
                1u8.hash(state);
                b.numer().hash(state);
                b.denom().hash(state);
            }
        }
    }
}

impl Rational {
    /// The order of `self` and `other` given their roundings `rx` and `ry`
    /// ([`Rational::to_f64`], kept by the caller), which decide it when they
    /// are far enough apart; exactly otherwise. The same order as `cmp`,
    /// without converting wide values again (a queue compares each key many
    /// times).
    pub fn cmp_rounded(&self, other: &Rational, rx: f64, ry: f64) -> Ordering {
        self.order_with(other, || (rx, ry))
    }

    #[inline]
    fn order_with(&self, other: &Rational, roundings: impl FnOnce() -> (f64, f64)) -> Ordering {
        match (&self.0, &other.0) {
            (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) => {
                if b == d {
                    a.cmp(c)
                } else {
                    (*a as i128 * d.get() as i128).cmp(&(*c as i128 * b.get() as i128))
                }
            }
            (Repr::Big(a), Repr::Big(b)) if Arc::ptr_eq(a, b) => Ordering::Equal,
            _ => match self.signum().cmp(&other.signum()) {
                Ordering::Equal => {
                    let (a, b) = roundings();
                    if let Some(order) = approximate_order(a, b) {
                        return order;
                    }
                    let ((a, b), (c, d)) = (self.big_parts(), other.big_parts());
                    (a * d).cmp(&(c * b))
                }
                unequal => unequal,
            },
        }
    }
}

impl Ord for Rational {
    #[inline]
    fn cmp(&self, other: &Self) -> Ordering {
        self.order_with(other, || (self.to_f64(), other.to_f64()))
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Repr::Small { num, den } if den.get() == 1 => write!(f, "{num}"),
            Repr::Small { num, den } => write!(f, "{num}/{den}"),
            Repr::Big(b) if b.is_integer() => write!(f, "{}", b.numer()),
            Repr::Big(b) => write!(f, "{}/{}", b.numer(), b.denom()),
        }
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl Neg for &Rational {
    type Output = Rational;
    #[inline]
    fn neg(self) -> Rational {
        match &self.0 {
            Repr::Small { num, den } => match num.checked_neg() {
                Some(n) => Rational(Repr::Small { num: n, den: *den }),
                None => Rational::from_big_ratio(-self.to_big()),
            },
            Repr::Big(b) => Rational::from_big_ratio(-(**b).clone()),
        }
    }
}

impl Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        -&self
    }
}

/// The order of two values (of one sign) from their nearest doubles `a` and
/// `b`, when these decide it: each is within a few ulps of its value
/// (relative error below 2⁻⁵⁰, see [`big_to_f64`]), so a relative gap above
/// 2⁻³⁰ is the values' own. `None` (decide exactly) when they are that
/// close, or outside the normal range of doubles.
fn approximate_order(a: f64, b: f64) -> Option<Ordering> {
    let normal = |v: f64| v.is_finite() && v.abs() >= 1e-290 && v.abs() <= 1e290;
    if !(normal(a) && normal(b)) {
        return None;
    }
    let gap = (a - b).abs();
    (gap > a.abs().max(b.abs()) * (1.0 / (1u64 << 30) as f64)).then(|| a.total_cmp(&b))
}

/// The top 64 bits of `x` as `(bits, shift)` with `x ≈ bits · 2^shift`
/// (relative error below 2⁻⁶³).
fn top_bits(x: &num_bigint::BigUint) -> (u64, i64) {
    let shift = x.bits().saturating_sub(64);
    // The two highest 64-bit digits hold the top 64 bits: read them in
    // place (`x >> shift` would allocate a copy of `x`).
    let mut digits = x.iter_u64_digits().rev();
    let Some(high) = digits.next() else {
        return (0, 0);
    };
    if shift == 0 {
        return (high, 0);
    }
    let used = 64 - high.leading_zeros();
    let low = digits.next().unwrap_or(0);
    let top = if used == 64 {
        high
    } else {
        (high << (64 - used)) | (low >> used)
    };
    (top, shift as i64)
}

/// A big ratio as an `f64`, from the top 64 bits of each part: within two
/// ulps (the filter allows four), and without a big division.
fn big_to_f64(b: &BigRational) -> f64 {
    let ((n, sn), (d, sd)) = (
        top_bits(b.numer().magnitude()),
        top_bits(b.denom().magnitude()),
    );
    let exponent = sn - sd;
    if exponent.abs() > 900 {
        return b.to_f64().unwrap_or(f64::NAN);
    }
    let magnitude = (n as f64 / d as f64) * 2f64.powi(exponent as i32);
    if b.is_negative() {
        -magnitude
    } else {
        magnitude
    }
}

/// `gcd(|a|, |b|)` for nonzero `a` and `b`; a power of two needs no search.
fn big_gcd(a: &BigInt, b: &BigInt) -> BigInt {
    let (ta, tb) = (
        a.trailing_zeros().unwrap_or(0),
        b.trailing_zeros().unwrap_or(0),
    );
    if a.magnitude().bits() == ta + 1 || b.magnitude().bits() == tb + 1 {
        return BigInt::one() << ta.min(tb);
    }
    BigInt::from(gcd(a.magnitude(), b.magnitude()))
}

/// `values` as integers over one common denominator (the least common
/// multiple of theirs): `(numerators, denominator)`. Polynomials of the
/// values (volumes, areas) are then evaluated in integers, with one
/// reduction at the end instead of one per operation.
pub fn over_common_denominator(values: &[&Rational]) -> (Vec<BigInt>, BigInt) {
    let parts: Vec<(BigInt, BigInt)> = values.iter().map(|v| v.big_parts()).collect();
    let mut den = BigInt::one();
    for (_, d) in &parts {
        if *d != den && !d.is_one() {
            let g = big_gcd(&den, d);
            den = &den / &g * d;
        }
    }
    let nums = parts
        .into_iter()
        .map(|(n, d)| if d == den { n } else { n * (&den / d) })
        .collect();
    (nums, den)
}

/// `a / b + c / d` for reduced inline operands (`b, d > 0`; `c` is `i128`
/// so that a difference can pass `-c`), by Knuth's method: a prime that
/// divides one denominator and not the other divides neither the sum's
/// numerator `a d + c b` nor, so, its reduced denominator. When either
/// denominator is a power of two (dyadic parameters) no odd prime divides
/// both, and only twos are shifted out: no gcd.
#[inline]
fn small_sum(a: i64, b: i64, c: i128, d: i64) -> Rational {
    let (a, b, d) = (a as i128, b as i128, d as i128);
    let num = a * d + c * b;
    if num == 0 {
        return Rational::ZERO;
    }
    if b == d {
        return Rational::from_i128(a + c, b);
    }
    if b & (b - 1) == 0 || d & (d - 1) == 0 {
        return Rational::from_i128_odd_coprime(num, b * d);
    }
    Rational::from_i128(num, b * d)
}

/// `gcd(|x|, y)` for `y > 0`: twos only when `y` is a power of two.
#[inline]
fn cross_gcd(x: i64, y: i64) -> i64 {
    let (x, y) = (x.unsigned_abs(), y as u64);
    if y & (y - 1) == 0 {
        return 1 << x.trailing_zeros().min(y.trailing_zeros());
    }
    let shift = x.trailing_zeros().min(y.trailing_zeros());
    let y = y >> y.trailing_zeros();
    (super::gcd::odd_gcd_u64(y, x) << shift) as i64
}

/// `(a / b) · (c / d)` for reduced inline operands with nonzero numerators
/// (`b, d > 0`), cancelled across (`gcd(a, d)` and `gcd(c, b)`, in words):
/// the product is then reduced.
#[inline]
fn small_product(a: i64, b: i64, c: i64, d: i64) -> Rational {
    let (g1, g2) = (cross_gcd(a, d), cross_gcd(c, b));
    let (a, d) = (a as i128 / g1 as i128, d as i128 / g1 as i128);
    let (c, b) = (c as i128 / g2 as i128, b as i128 / g2 as i128);
    Rational::from_i128_parts(a * c, b * d)
}

/// `gcd(x, y)` of positive denominators: twos only when either is a power
/// of two (dyadic parameters).
#[inline]
fn denominator_gcd(x: u128, y: u128) -> u128 {
    if x & (x - 1) == 0 || y & (y - 1) == 0 {
        return 1 << x.trailing_zeros().min(y.trailing_zeros());
    }
    gcd_u128(x, y)
}

/// `a / b + c / d` for reduced operands in `i128` (`b, d > 0`) by Knuth's
/// method (see [`big_sum`]) in machine words; `None` when an intermediate
/// overflows `i128` (then the caller takes big integers).
fn word_sum(a: i128, b: i128, c: i128, d: i128) -> Option<Rational> {
    let g = denominator_gcd(b as u128, d as u128) as i128;
    let (b1, d1) = (b / g, d / g);
    let t = a.checked_mul(d1)?.checked_add(c.checked_mul(b1)?)?;
    if t == 0 {
        return Some(Rational::ZERO);
    }
    let g2 = if g == 1 {
        1
    } else {
        gcd_u128(t.unsigned_abs(), g as u128) as i128
    };
    let den = b1.checked_mul(d / g2)?;
    Some(Rational::from_i128_parts(t / g2, den))
}

/// `(a / b) · (c / d)` for reduced operands in `i128` with nonzero
/// numerators (`b, d > 0`), cancelled across as [`big_product`] does, in
/// machine words; `None` when the product overflows `i128`.
fn word_product(a: i128, b: i128, c: i128, d: i128) -> Option<Rational> {
    let g1 = gcd_u128(a.unsigned_abs(), d as u128) as i128;
    let g2 = gcd_u128(c.unsigned_abs(), b as u128) as i128;
    let num = (a / g1).checked_mul(c / g2)?;
    let den = (b / g2).checked_mul(d / g1)?;
    Some(Rational::from_i128_parts(num, den))
}

/// `x + y` (or `x - y`) through big integers by Knuth's method: with
/// `g = gcd(b, d)` only the small `g` can share factors with the sum's
/// numerator, so no gcd of the large numerator is taken. Operands whose
/// parts fit `i128` are added in words while nothing overflows.
fn big_sum(x: &Rational, y: &Rational, subtract: bool) -> Rational {
    if let (Some((a, b)), Some((c, d))) = (x.i128_parts(), y.i128_parts()) {
        let c = if subtract { c.checked_neg() } else { Some(c) };
        if let Some(sum) = c.and_then(|c| word_sum(a, b, c, d)) {
            return sum;
        }
    }
    let ((a, b), (mut c, d)) = (x.big_parts(), y.big_parts());
    if subtract {
        c = -c;
    }
    if b == d {
        return Rational::from_big_parts(a + c, b);
    }
    let g = big_gcd(&b, &d);
    if g.is_one() {
        return Rational::from_reduced_parts(a * &d + c * &b, b * d);
    }
    let (b1, d1) = (&b / &g, &d / &g);
    let t = a * &d1 + c * &b1;
    if t.is_zero() {
        return Rational::ZERO;
    }
    let g2 = big_gcd(&t, &g);
    if g2.is_one() {
        Rational::from_reduced_parts(t, b1 * d)
    } else {
        Rational::from_reduced_parts(t / &g2, b1 * (d / g2))
    }
}

/// `x · y` through big integers, cancelling across (`gcd(a, d)` and
/// `gcd(c, b)`) so that the product needs no gcd.
fn big_product(x: &Rational, y: &Rational) -> Rational {
    if x.is_zero() || y.is_zero() {
        return Rational::ZERO;
    }
    if let (Some((a, b)), Some((c, d))) = (x.i128_parts(), y.i128_parts()) {
        if let Some(product) = word_product(a, b, c, d) {
            return product;
        }
    }
    let ((a, b), (c, d)) = (x.big_parts(), y.big_parts());
    let (g1, g2) = (big_gcd(&a, &d), big_gcd(&c, &b));
    let (a, d) = if g1.is_one() {
        (a, d)
    } else {
        (a / &g1, d / &g1)
    };
    let (c, b) = if g2.is_one() {
        (c, b)
    } else {
        (c / &g2, b / &g2)
    };
    Rational::from_reduced_parts(a * c, b * d)
}

impl Add for &Rational {
    type Output = Rational;
    #[inline]
    fn add(self, rhs: &Rational) -> Rational {
        if rhs.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return rhs.clone();
        }
        if let (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) = (&self.0, &rhs.0)
        {
            if b.get() == 1 && d.get() == 1 {
                if let Some(s) = a.checked_add(*c) {
                    return Rational::from_int(s);
                }
            }
            return small_sum(*a, b.get(), *c as i128, d.get());
        }
        big_sum(self, rhs, false)
    }
}

impl Sub for &Rational {
    type Output = Rational;
    #[inline]
    fn sub(self, rhs: &Rational) -> Rational {
        if rhs.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return -rhs;
        }
        if let (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) = (&self.0, &rhs.0)
        {
            if b.get() == 1 && d.get() == 1 {
                if let Some(s) = a.checked_sub(*c) {
                    return Rational::from_int(s);
                }
            }
            return small_sum(*a, b.get(), -(*c as i128), d.get());
        }
        big_sum(self, rhs, true)
    }
}

impl Mul for &Rational {
    type Output = Rational;
    #[inline]
    fn mul(self, rhs: &Rational) -> Rational {
        if self.is_zero() || rhs.is_zero() {
            return Rational::ZERO;
        }
        if let (Repr::Small { num: a, den: b }, Repr::Small { num: c, den: d }) = (&self.0, &rhs.0)
        {
            if b.get() == 1 && d.get() == 1 {
                if let Some(p) = a.checked_mul(*c) {
                    return Rational::from_int(p);
                }
            }
            return small_product(*a, b.get(), *c, d.get());
        }
        big_product(self, rhs)
    }
}

impl Div for &Rational {
    type Output = Rational;
    /// Panics on division by zero, like integer division; use
    /// [`Rational::checked_div`] where the divisor comes from input.
    fn div(self, rhs: &Rational) -> Rational {
        self.checked_div(rhs)
            .expect("division of a rational by zero")
    }
}

macro_rules! forward_owned {
    ($trait:ident, $method:ident) => {
        impl $trait for Rational {
            type Output = Rational;
            fn $method(self, rhs: Rational) -> Rational {
                (&self).$method(&rhs)
            }
        }
        impl $trait<&Rational> for Rational {
            type Output = Rational;
            fn $method(self, rhs: &Rational) -> Rational {
                (&self).$method(rhs)
            }
        }
        impl $trait<Rational> for &Rational {
            type Output = Rational;
            fn $method(self, rhs: Rational) -> Rational {
                self.$method(&rhs)
            }
        }
    };
}

forward_owned!(Add, add);
forward_owned!(Sub, sub);
forward_owned!(Mul, mul);
forward_owned!(Div, div);

impl std::iter::Sum for Rational {
    fn sum<I: Iterator<Item = Rational>>(iter: I) -> Rational {
        let mut total = super::Sum::default();
        iter.for_each(|x| total.add(&x));
        total.value()
    }
}

impl<'a> std::iter::Sum<&'a Rational> for Rational {
    fn sum<I: Iterator<Item = &'a Rational>>(iter: I) -> Rational {
        let mut total = super::Sum::default();
        iter.for_each(|x| total.add(x));
        total.value()
    }
}

impl One for Rational {
    fn one() -> Self {
        Rational::ONE
    }
}

impl Zero for Rational {
    fn zero() -> Self {
        Rational::ZERO
    }
    fn is_zero(&self) -> bool {
        Rational::is_zero(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn remainders_by_words_and_wide_factors() {
        let x: num_bigint::BigUint = num_bigint::BigUint::from(3u8).pow(200) + 12345u32;
        for f in [
            1u128,
            3,
            7,
            (1 << 45) + 7,
            u64::MAX as u128,
            (1 << 64) + 13,
            u128::MAX,
        ] {
            assert_eq!(remainder(&x, f), (&x % f).to_u128().unwrap(), "mod {f}");
        }
        assert_eq!(remainder(&num_bigint::BigUint::from(0u8), 5), 0);
    }

    #[test]
    fn factored_denominators_reduce_like_a_gcd() {
        // Odd factors sharing primes with each other and with the numerator,
        // numerators with and without twos, and a factor of one.
        let p = 1_000_000_007u128;
        let q = 998_244_353u128;
        let factors = [3 * p, p * q, q, 1, 45];
        for num in [
            BigInt::from(p * q * 9 * 4),
            -BigInt::from(p) * BigInt::from(p) * 1024 * 5,
            BigInt::from(7) << 300,
            BigInt::from(q) * BigInt::from(u128::MAX) * 3,
            BigInt::from(0),
        ] {
            for twos in [0, 1, 5, 200] {
                let den = factors
                    .iter()
                    .fold(BigInt::one(), |d, &f| d * BigInt::from(f))
                    << twos;
                let expected = Rational::from_big(num.clone(), den).unwrap();
                let got = Rational::from_factored(num.clone(), twos, &factors);
                assert_eq!(got, expected, "{num} / 2^{twos}");
                assert_eq!(got.big_parts(), expected.big_parts());
            }
        }
    }

    #[test]
    fn top_bits_are_those_of_the_shifted_value() {
        use num_bigint::BigUint;
        let mut x = BigUint::from(0x9e37_79b9_7f4a_7c15u64);
        for k in 0..200u32 {
            let shift = x.bits().saturating_sub(64);
            let expected = (&x >> shift).iter_u64_digits().next().unwrap_or(0);
            assert_eq!(top_bits(&x), (expected, shift as i64), "{x}");
            x = &x * 3u32 + k;
        }
        assert_eq!(top_bits(&BigUint::from(0u8)), (0, 0));
        assert_eq!(top_bits(&(BigUint::from(1u8) << 128)), (1 << 63, 65));
    }

    #[test]
    fn wide_values_compare_hash_and_equal_by_their_parts() {
        use std::collections::hash_map::DefaultHasher;
        let hash = |x: &Rational| {
            let mut h = DefaultHasher::new();
            x.hash(&mut h);
            h.finish()
        };
        let third = r(1, 3);
        let mut a = Rational::from_big(BigInt::from(7), BigInt::from(3).pow(50)).unwrap();
        for _ in 0..3 {
            let b = &(&a * &third) * &Rational::from_int(3);
            assert!(!a.is_inline());
            assert_eq!(a, b);
            assert_eq!(hash(&a), hash(&b));
            let c = &a + &Rational::from_big(BigInt::from(1), BigInt::from(3).pow(90)).unwrap();
            assert_ne!(a, c);
            assert_eq!(a.cmp(&c), Ordering::Less);
            assert_eq!(c.cmp(&a), Ordering::Greater);
            assert_eq!((-&c).cmp(&-&a), Ordering::Less);
            assert_eq!(a.cmp(&r(1, 2)), a.to_big().cmp(&r(1, 2).to_big()));
            a = &a * &Rational::from_big(BigInt::from(10).pow(30), BigInt::from(11)).unwrap();
        }
    }

    #[test]
    fn reduces_and_normalizes_sign() {
        assert_eq!(r(2, 4), r(1, 2));
        assert_eq!(r(3, -6), r(-1, 2));
        assert_eq!(r(0, -5), Rational::ZERO);
        assert_eq!(r(-1, 2).to_string(), "-1/2");
        assert!(Rational::new(1, 0).is_none());
    }

    #[test]
    fn arithmetic_matches_big_rationals() {
        let values = [
            r(1, 3),
            r(-7, 2),
            r(5, 1),
            r(i64::MAX, 3),
            r(-3, i64::MAX),
            r(0, 1),
        ];
        for a in &values {
            for b in &values {
                let (ba, bb) = (a.to_big(), b.to_big());
                assert_eq!((a + b).to_big(), &ba + &bb, "{a} + {b}");
                assert_eq!((a - b).to_big(), &ba - &bb, "{a} - {b}");
                assert_eq!((a * b).to_big(), &ba * &bb, "{a} * {b}");
                assert_eq!(a.cmp(b), ba.cmp(&bb), "{a} <=> {b}");
                if !b.is_zero() {
                    assert_eq!(a.checked_div(b).unwrap().to_big(), &ba / &bb, "{a} / {b}");
                }
            }
        }
    }

    #[test]
    fn word_paths_agree_with_big_rationals_at_the_edge_of_i128() {
        // Parts at and near the edge of `i128` (the word paths of sums and
        // products, their overflow into big integers) and of `i64` (the
        // inline paths), dyadic and not, sharing factors or not.
        let big = |n: BigInt, d: BigInt| Rational::from_big(n, d).unwrap();
        let two = |k: u32| BigInt::one() << k;
        let max = BigInt::from(i128::MAX);
        let values = [
            big(max.clone(), BigInt::from(3)),
            big(-max.clone() - 1, BigInt::from(7)),
            big(BigInt::from(5), max.clone()),
            big(-max.clone() - 1, max.clone()),
            big(max.clone(), two(126)),
            big(BigInt::from(-3), two(126)),
            big(two(100) + 1, BigInt::from(3).pow(60)),
            big(BigInt::from(3).pow(60) * 2 + 1, two(70) * 3),
            r(i64::MIN, 1),
            r(i64::MAX, 1 << 62),
            r(-7, i64::MAX),
            r(3, 1 << 20),
            r(1, 3),
        ];
        for a in &values {
            assert_eq!(a.recip().map(|x| x.to_big()), Some(a.to_big().recip()));
            for b in &values {
                let (ba, bb) = (a.to_big(), b.to_big());
                assert_eq!((a + b).to_big(), &ba + &bb, "{a} + {b}");
                assert_eq!((a - b).to_big(), &ba - &bb, "{a} - {b}");
                assert_eq!((a * b).to_big(), &ba * &bb, "{a} * {b}");
                assert_eq!((a / b).to_big(), &ba / &bb, "{a} / {b}");
                // Canonical: a result that fits inline is inline.
                let s = &ba + &bb;
                let fits = s.numer().to_i64().is_some() && s.denom().to_i64().is_some();
                assert_eq!((a + b).is_inline(), fits, "{a} + {b}");
            }
        }
    }

    #[test]
    fn overflow_falls_back_and_demotes_back() {
        let big = &Rational::from_int(i64::MAX) * &Rational::from_int(4);
        assert!(!big.is_inline());
        let back = &big / &Rational::from_int(4);
        assert!(back.is_inline());
        assert_eq!(back, Rational::from_int(i64::MAX));
        let neg_min = -Rational::from_int(i64::MIN);
        assert!(!neg_min.is_inline());
        assert_eq!(-neg_min, Rational::from_int(i64::MIN));
    }

    #[test]
    fn equal_values_hash_equally() {
        use std::collections::hash_map::DefaultHasher;
        let h = |x: &Rational| {
            let mut s = DefaultHasher::new();
            x.hash(&mut s);
            s.finish()
        };
        let a = &r(1, 3) + &r(1, 6);
        assert_eq!(h(&a), h(&r(1, 2)));
    }

    mod against_big_rational {
        //! `Rational` against plain `BigRational` on random operands of
        //! every size class: inline (`i64 / i64`), dyadic (a power of two
        //! below, as parameters written from doubles are) and wide
        //! (non-dyadic, up to ~190 bits each part).
        use super::*;
        use proptest::prelude::*;

        /// A big integer of up to `bits` bits from random words.
        fn big(words: &[u64], bits: u32, negative: bool) -> BigInt {
            let mut n = BigInt::zero();
            for &w in words {
                n = (n << 64) + BigInt::from(w);
            }
            let n = n % (BigInt::one() << bits);
            if negative {
                -n
            } else {
                n
            }
        }

        fn inline() -> impl Strategy<Value = (BigInt, BigInt)> {
            (any::<i64>(), 1..=i64::MAX).prop_map(|(n, d)| (BigInt::from(n), BigInt::from(d)))
        }

        fn dyadic() -> impl Strategy<Value = (BigInt, BigInt)> {
            (
                proptest::collection::vec(any::<u64>(), 1..3),
                any::<bool>(),
                0u32..200,
            )
                .prop_map(|(w, neg, k)| (big(&w, 120, neg), BigInt::one() << k))
        }

        fn wide() -> impl Strategy<Value = (BigInt, BigInt)> {
            (
                proptest::collection::vec(any::<u64>(), 1..4),
                proptest::collection::vec(any::<u64>(), 1..4),
                any::<bool>(),
            )
                .prop_map(|(n, d, neg)| {
                    let d = big(&d, 190, false);
                    // Odd, so not dyadic, and never zero.
                    (
                        big(&n, 190, neg),
                        if d.is_zero() {
                            BigInt::from(3)
                        } else {
                            d | BigInt::one()
                        },
                    )
                })
        }

        fn operand() -> impl Strategy<Value = (BigInt, BigInt)> {
            prop_oneof![inline(), dyadic(), wide()]
        }

        fn both((n, d): (BigInt, BigInt)) -> (Rational, BigRational) {
            let big = BigRational::new(n.clone(), d.clone());
            (Rational::from_big(n, d).expect("nonzero denominator"), big)
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(2000))]

            #[test]
            fn arithmetic_and_order_agree(x in operand(), y in operand()) {
                let ((a, ba), (b, bb)) = (both(x), both(y));
                prop_assert_eq!(a.to_big(), ba.clone());
                prop_assert_eq!((&a + &b).to_big(), &ba + &bb);
                prop_assert_eq!((&a - &b).to_big(), &ba - &bb);
                prop_assert_eq!((&a * &b).to_big(), &ba * &bb);
                if !bb.is_zero() {
                    prop_assert_eq!((&a / &b).to_big(), &ba / &bb);
                }
                prop_assert_eq!((-&a).to_big(), -ba.clone());
                prop_assert_eq!(a.cmp(&b), ba.cmp(&bb));
                prop_assert_eq!(a.cmp_rounded(&b, a.to_f64(), b.to_f64()), ba.cmp(&bb));
                // A neighbour too close for doubles: the exact fallback.
                let tiny = Rational::from_big(BigInt::one(), BigInt::one() << 300u32).unwrap();
                let c = &a + &tiny;
                prop_assert_eq!(a.cmp_rounded(&c, a.to_f64(), c.to_f64()), Ordering::Less);
                prop_assert_eq!(c.cmp_rounded(&a, c.to_f64(), a.to_f64()), Ordering::Greater);
                prop_assert_eq!(a.cmp_rounded(&a.clone(), a.to_f64(), a.to_f64()), Ordering::Equal);
                prop_assert_eq!(a == b, ba == bb);
                prop_assert_eq!(a.signum(), if ba.is_zero() { 0 } else if ba.is_positive() { 1 } else { -1 });
                // Canonical: a value that fits inline is inline.
                let fits = ba.numer().to_i64().is_some() && ba.denom().to_i64().is_some();
                prop_assert_eq!(a.is_inline(), fits);
            }

            #[test]
            fn text_and_doubles_round_trip(x in operand()) {
                let (a, ba) = both(x);
                prop_assert_eq!(Rational::parse(&a.to_string()).unwrap(), a.clone());
                let (f, g) = (a.to_f64(), ba.to_f64().unwrap());
                prop_assert!(f == g || (f - g).abs() <= 2.0 * f64::EPSILON * g.abs(), "{} vs {}", f, g);
            }
        }
    }
}

//! A floating-point filter for signs of exact expressions.
//!
//! [`Approx`] carries an `f64` value and a bound on its distance from the
//! exact value, propagated through `+`, `−` and `×` (every rounding adds at
//! most one relative ulp of the result, and a product also the absolute
//! error of underflow). When the bound is smaller than the value's magnitude
//! the sign is certain; otherwise the caller recomputes exactly. An overflow
//! makes the bound infinite. Signs decided here are never wrong, only
//! sometimes unknown.

use std::ops::{Add, Mul, Neg, Sub};

use super::Rational;

/// One relative ulp of an `f64`, with a margin.
const EPS: f64 = 2.3e-16;

/// An `f64` with an error bound.
#[derive(Clone, Copy, Debug)]
pub struct Approx {
    value: f64,
    error: f64,
}

impl Approx {
    /// The nearest `f64` to `r`, with a bound covering the conversion.
    pub fn of(r: &Rational) -> Approx {
        if let Some(value) = r.exact_f64() {
            return Approx { value, error: 0.0 };
        }
        Approx::rounding(r.to_f64())
    }

    /// [`Approx::of`] for `r` whose [`Rational::to_f64`] is `rounded`
    /// (kept from an earlier conversion): a wide value is not converted
    /// again. Its bound is the inexact one even when `rounded` is exact.
    pub fn of_rounded(r: &Rational, rounded: f64) -> Approx {
        if r.is_inline() {
            Approx::of(r)
        } else {
            Approx::rounding(rounded)
        }
    }

    /// `value`, the [`Rational::to_f64`] of some rational that is not a
    /// double, with the bound [`Approx::of`] gives it.
    pub fn rounding(value: f64) -> Approx {
        if !value.is_finite() {
            return Approx {
                value: 0.0,
                error: f64::INFINITY,
            };
        }
        // Conversion of a big rational may be off by a few ulps, and tiny
        // values may lose precision entirely: cover both.
        Approx {
            value,
            error: value.abs() * 4.0 * EPS + f64::MIN_POSITIVE,
        }
    }

    /// A double taken as the exact value it is (infinite ones make a value
    /// whose sign is unknown).
    pub fn exact(x: f64) -> Approx {
        if x.is_finite() {
            Approx {
                value: x,
                error: 0.0,
            }
        } else {
            Approx {
                value: 0.0,
                error: f64::INFINITY,
            }
        }
    }

    /// An exact zero.
    pub const ZERO: Approx = Approx {
        value: 0.0,
        error: 0.0,
    };

    /// The sign of the exact value, when the filter can tell (zero only for
    /// an exact zero).
    pub fn sign(self) -> Option<i32> {
        if self.value == 0.0 && self.error == 0.0 {
            Some(0)
        } else if self.value.abs() > self.error {
            Some(if self.value > 0.0 { 1 } else { -1 })
        } else {
            None
        }
    }

    /// The sign of `a · b` when the filter can tell, in one pass of plain
    /// doubles instead of five filtered operations: a sweep's quadrant test
    /// makes two per spoke. Sound like every filtered sign (never wrong,
    /// only sometimes unknown), though not always decided where the
    /// operations' own bounds would be, nor the other way round. Products
    /// with an exact zero factor are exactly zero and left out; when all
    /// are, the sign is zero.
    ///
    /// The bound. Write `aᵢ`, `bᵢ` for the values, `αᵢ`, `βᵢ` for their
    /// errors (`|aᵢ − a*ᵢ| ≤ αᵢ` against the exact values), `u = 2⁻⁵³` and
    /// `η = 2⁻¹⁰⁷⁵` (half the smallest subnormal). In real arithmetic
    /// `|aᵢbᵢ − a*ᵢb*ᵢ| ≤ |aᵢ|βᵢ + |bᵢ|αᵢ + αᵢβᵢ`. In doubles each product
    /// `pᵢ = fl(aᵢbᵢ)` is off by at most `u|aᵢbᵢ| + η` (relatively, or by
    /// underflow), and the two sums of `s = fl(fl(p₀ + p₁) + p₂)` by `u`
    /// relatively each (a sum that underflows is exact), so
    /// `|s − Σ aᵢbᵢ| ≤ 3u(1 + u)² Σ|aᵢbᵢ| + 4η ≤ 4u Σ|pᵢ| + 8η`. Hence
    /// `|s − a*·b*| ≤ E = Σ(|aᵢ|βᵢ + |bᵢ|αᵢ + αᵢβᵢ) + 4u Σ|pᵢ| + 8η`.
    /// `E` is computed in doubles too, from non-negative values: each of
    /// its terms passes at most 10 roundings, each losing at most `u`
    /// relatively, and its at most 30 operations lose at most `η` each
    /// absolutely (underflow), so the computed `E′` has
    /// `E ≤ E′(1 + 20u) + 30η`. The bound used,
    /// `B = fl(fl(E′ · (1 + 2⁻⁴⁴)) + 2⁻¹⁰²⁰)`, exceeds that even after its
    /// own two roundings (`2⁻⁴⁴ = 512u`, `2⁻¹⁰²⁰ = 2⁵⁵η`), so
    /// `|s| > B` gives the exact sign. Overflow: an infinite or NaN value,
    /// error or `B` (an error is infinite when its value overflowed) fails
    /// the test, and the sign is left to exact arithmetic.
    pub fn dot_sign(a: &[Approx; 3], b: &[Approx; 3]) -> Option<i32> {
        let is_zero = |x: &Approx| x.value == 0.0 && x.error == 0.0;
        let (mut s, mut sum_p, mut propagated) = (0.0f64, 0.0f64, 0.0f64);
        let mut any = false;
        for (x, y) in a.iter().zip(b) {
            if is_zero(x) || is_zero(y) {
                continue;
            }
            any = true;
            let p = x.value * y.value;
            s += p;
            sum_p += p.abs();
            propagated += x.value.abs() * y.error + y.value.abs() * x.error + x.error * y.error;
        }
        if !any {
            return Some(0);
        }
        const FOUR_U: f64 = 1.0 / (1u64 << 51) as f64;
        let e = propagated + FOUR_U * sum_p + 8.0 * f64::from_bits(1) / 2.0;
        let bound = e * (1.0 + 1.0 / (1u64 << 44) as f64) + 4.0 * f64::MIN_POSITIVE;
        (s.is_finite() && s.abs() > bound).then_some(if s > 0.0 { 1 } else { -1 })
    }

    fn rounded(value: f64, error: f64) -> Approx {
        if !value.is_finite() || !error.is_finite() {
            return Approx {
                value: 0.0,
                error: f64::INFINITY,
            };
        }
        Approx {
            value,
            error: error + value.abs() * EPS,
        }
    }
}

impl Add for Approx {
    type Output = Approx;
    fn add(self, b: Approx) -> Approx {
        Approx::rounded(self.value + b.value, self.error + b.error)
    }
}

impl Sub for Approx {
    type Output = Approx;
    fn sub(self, b: Approx) -> Approx {
        Approx::rounded(self.value - b.value, self.error + b.error)
    }
}

impl Mul for Approx {
    type Output = Approx;
    fn mul(self, b: Approx) -> Approx {
        if (self.value == 0.0 && self.error == 0.0) || (b.value == 0.0 && b.error == 0.0) {
            return Approx::ZERO;
        }
        // A product (the value's or an error term's) that underflows loses
        // up to the smallest normal double absolutely, not relatively.
        let err = self.value.abs() * b.error
            + b.value.abs() * self.error
            + self.error * b.error
            + 4.0 * f64::MIN_POSITIVE;
        Approx::rounded(self.value * b.value, err)
    }
}

impl Neg for Approx {
    type Output = Approx;
    fn neg(self) -> Approx {
        Approx {
            value: -self.value,
            error: self.error,
        }
    }
}

/// A number type to evaluate sign predicates in: exact ([`Rational`]) or
/// filtered ([`Approx`]).
pub trait Field:
    Sized + Clone + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// The value of `r` in this type.
    fn of(r: &Rational) -> Self;
    /// The sign, when this type can tell it.
    fn sign_of(&self) -> Option<i32>;
    /// `a − b`.
    fn difference(a: &Rational, b: &Rational) -> Self {
        Self::of(a) - Self::of(b)
    }
    /// `a − b`, given their roundings to `f64` (which a filter may use
    /// instead of converting `a` and `b` again).
    fn difference_rounded(a: &Rational, b: &Rational, _rounded: [f64; 2]) -> Self {
        Self::difference(a, b)
    }
}

impl Field for Approx {
    fn of(r: &Rational) -> Self {
        Approx::of(r)
    }
    fn sign_of(&self) -> Option<i32> {
        self.sign()
    }
    fn difference(a: &Rational, b: &Rational) -> Self {
        if a == b {
            Approx::ZERO
        } else {
            Approx::of(a) - Approx::of(b)
        }
    }
    fn difference_rounded(a: &Rational, b: &Rational, [ra, rb]: [f64; 2]) -> Self {
        if a == b {
            Approx::ZERO
        } else {
            Approx::of_rounded(a, ra) - Approx::of_rounded(b, rb)
        }
    }
}

impl Field for Rational {
    fn of(r: &Rational) -> Self {
        r.clone()
    }
    fn sign_of(&self) -> Option<i32> {
        Some(self.signum())
    }
    fn difference(a: &Rational, b: &Rational) -> Self {
        a - b
    }
}

/// Evaluate a sign predicate with the filter, and exactly where it cannot tell.
pub fn decide<T>(predicate: impl Fn(bool) -> Option<T>) -> T {
    predicate(false).unwrap_or_else(|| predicate(true).expect("exact evaluation always decides"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn certain_signs_are_right_and_doubtful_ones_unknown() {
        let third = Rational::new(1, 3).unwrap();
        let a = Approx::of(&third);
        // 3 · (1/3) − 1 is exactly zero: the filter must not claim a sign.
        let z = a * Approx::of(&Rational::from_int(3)) - Approx::of(&Rational::ONE);
        assert_eq!(z.sign(), None);
        let p = a * a - Approx::of(&Rational::new(1, 10).unwrap());
        assert_eq!(p.sign(), Some(1));
        let big = Rational::parse("1/100000000000000000000000000000000000001").unwrap();
        let tiny = Approx::of(&big)
            - Approx::of(&Rational::parse("1/100000000000000000000000000000000000000").unwrap());
        assert_eq!(
            tiny.sign(),
            None,
            "a difference below the resolution is left to exact arithmetic"
        );
    }

    #[test]
    fn kept_roundings_give_bounds_as_sound_as_fresh_ones() {
        let wide =
            Rational::parse("4226375958665099568579296743/107831749118799754460921856").unwrap();
        let small = Rational::new(-41357278404471, 8796093022208).unwrap();
        for r in [&wide, &small] {
            let kept = Approx::of_rounded(r, r.to_f64());
            let fresh = Approx::of(r);
            assert_eq!(kept.value, fresh.value);
            assert!(kept.error >= fresh.error);
        }
        // Equal values still differ by an exact zero; others get a sign.
        let d = <Approx as Field>::difference_rounded(&wide, &wide, [0.0, 1.0]);
        assert_eq!(d.sign(), Some(0));
        let d = Approx::difference_rounded(&wide, &small, [wide.to_f64(), small.to_f64()]);
        assert_eq!(d.sign(), Some(1));
        let huge = Rational::parse("1e400").unwrap();
        assert_eq!(Approx::of_rounded(&huge, huge.to_f64()).sign(), None);
    }

    /// An exact dot product of three rationals each.
    fn exact_dot(a: &[Rational; 3], b: &[Rational; 3]) -> Rational {
        (0..3).fold(Rational::ZERO, |s, i| &s + &(&a[i] * &b[i]))
    }

    #[test]
    fn dot_signs_are_exact_or_unknown_at_the_edges() {
        let r = |t: &str| Rational::parse(t).unwrap();
        let lift = |v: &[Rational; 3]| v.each_ref().map(Approx::of);
        let sign = |a: &[Rational; 3], b: &[Rational; 3]| Approx::dot_sign(&lift(a), &lift(b));
        let (zero, one, third) = (r("0"), r("1"), r("1/3"));
        // Exact zeros in every product: certain zero, even beside overflow.
        let huge = Approx::exact(f64::INFINITY);
        let z = Approx::ZERO;
        assert_eq!(Approx::dot_sign(&[z, huge, z], &[huge, z, huge]), Some(0));
        // An exact zero reached by cancellation is left to exact arithmetic,
        // with doubles exact (1 − 1) and not (3 · 1/3 − 1).
        let v = [one.clone(), -&one, zero.clone()];
        assert_eq!(sign(&v, &[one.clone(), one.clone(), one.clone()]), None);
        let v = [third.clone(), -&one, zero.clone()];
        assert_eq!(sign(&v, &[r("3"), one.clone(), r("7")]), None);
        // Just off the cancellation by far less than the doubles' resolution.
        let off = r("1/3000000000000000000000000000000");
        let v = [&third + &off, -&one, zero.clone()];
        assert_eq!(sign(&v, &[r("3"), one.clone(), one.clone()]), None);
        // Underflow: every product below the smallest double, signs unknown.
        let tiny = r("1e-200");
        let v = [tiny.clone(), tiny.clone(), zero.clone()];
        assert_eq!(sign(&v, &[tiny.clone(), -&tiny, one.clone()]), None);
        assert_eq!(sign(&v, &[tiny.clone(), tiny.clone(), one.clone()]), None);
        // Overflow of the products or of their sum.
        let big = r("1e200");
        let v = [big.clone(), big.clone(), zero.clone()];
        assert_eq!(sign(&v, &[big.clone(), -&big, one.clone()]), None);
        let v = [r("1e308"), r("1e308"), zero.clone()];
        assert_eq!(sign(&v, &[r("1"), r("1"), one.clone()]), None);
        // Ordinary magnitudes are decided, rightly.
        let v = [third.clone(), r("-2/7"), r("5")];
        let w = [r("3/11"), r("13"), r("-1/9")];
        assert_eq!(sign(&v, &w), Some(exact_dot(&v, &w).signum()));
    }

    mod random {
        use super::*;
        use proptest::prelude::*;

        /// Coordinates of every kind the sweeps meet: zeros, small dyadics
        /// (exact doubles), thirds, wide non-dyadic values, tiny and huge
        /// ones, near one another so that dot products cancel.
        fn coordinate() -> impl Strategy<Value = Rational> {
            let wide = |n: i64, twos: u32| {
                let den = num_bigint::BigInt::from(3u8) << twos;
                Rational::from_big(num_bigint::BigInt::from(n) * (1i64 << 40) + 1, den).unwrap()
            };
            prop_oneof![
                Just(Rational::ZERO),
                (-8i64..8).prop_map(|n| Rational::new(n, 4).unwrap()),
                (-64i64..64).prop_map(|n| Rational::new(n, 3).unwrap()),
                (-1000i64..1000, 40u32..90).prop_map(move |(n, t)| wide(n, t)),
                (-5i64..5).prop_map(
                    |n| &Rational::new(n, 7).unwrap() * &Rational::parse("1e-160").unwrap()
                ),
                (-5i64..5).prop_map(
                    |n| &Rational::new(n, 7).unwrap() * &Rational::parse("1e155").unwrap()
                ),
            ]
        }

        fn vector() -> impl Strategy<Value = [Rational; 3]> {
            [coordinate(), coordinate(), coordinate()]
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(3000))]

            /// A decided sign is the exact one, for vectors lifted from
            /// exact values and for differences of two (as a sweep's spokes
            /// are), with `b` often a multiple of `a`'s swap to cancel.
            #[test]
            fn decided_dot_signs_are_exact(
                a in vector(), b in vector(), c in vector(), cancel in 0usize..3,
            ) {
                let b = if cancel == 0 {
                    [a[1].clone(), -&a[0], b[2].clone()]
                } else {
                    b
                };
                let lift = |v: &[Rational; 3]| v.each_ref().map(Approx::of);
                let exact = exact_dot(&a, &b).signum();
                if let Some(s) = Approx::dot_sign(&lift(&a), &lift(&b)) {
                    prop_assert_eq!(s, exact);
                }
                let d: [Rational; 3] = std::array::from_fn(|i| &a[i] - &c[i]);
                let filtered: [Approx; 3] = std::array::from_fn(|i| {
                    <Approx as Field>::difference(&a[i], &c[i])
                });
                let exact = exact_dot(&d, &b).signum();
                if let Some(s) = Approx::dot_sign(&filtered, &lift(&b)) {
                    prop_assert_eq!(s, exact);
                }
            }
        }
    }

    #[test]
    fn underflow_and_overflow_leave_the_sign_to_exact_arithmetic() {
        // (1e-110)^3 underflows to zero in doubles; its sign is not zero.
        let small = Approx::of(&Rational::parse("1e-110").unwrap());
        assert_eq!((small * small * small).sign(), None);
        let tiny = Approx::exact(1e-300);
        assert_eq!(
            (tiny * tiny - tiny * tiny * Approx::exact(0.5)).sign(),
            None
        );
        let huge = Approx::exact(1e300);
        assert_eq!((huge * huge).sign(), None, "overflow");
        assert_eq!((huge * huge - huge * huge).sign(), None, "inf - inf");
        assert_eq!(Approx::exact(f64::INFINITY).sign(), None);
        // Exact zeros stay certain, and normal magnitudes are decided.
        assert_eq!((Approx::ZERO * huge).sign(), Some(0));
        assert_eq!(
            (Approx::exact(1e-100) * Approx::exact(-1e-100)).sign(),
            Some(-1)
        );
        // The exact fallback decides what the filter cannot.
        let third = Rational::parse("1e-110").unwrap();
        let cube = decide(|exact| {
            if exact {
                Some((&(&third * &third) * &third).signum())
            } else {
                let a = Approx::of(&third);
                (a * a * a).sign()
            }
        });
        assert_eq!(cube, 1);
    }
}

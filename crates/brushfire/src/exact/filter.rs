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

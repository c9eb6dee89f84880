//! Exact arithmetic: every parametric decision is made with these types.

mod factored;
mod filter;
mod fixed;
mod gcd;
mod lerp;
mod parse;
mod rational;
mod sum;
mod word;

pub use factored::{
    homogeneous, homogeneous_fixed, homogeneous_words, Denominator, Fraction, FractionSum,
};
pub use filter::{decide, Approx, Field};
pub use fixed::Fixed;
pub use lerp::between;
pub use parse::{ParseError, MAX_DIGITS};
pub use rational::{dyadic_parts, over_common_denominator, Rational};
pub use sum::Sum;
pub use word::{over_word_denominator, over_word_power};

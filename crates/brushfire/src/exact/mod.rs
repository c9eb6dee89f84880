//! Exact arithmetic: every parametric decision is made with these types.

mod filter;
mod gcd;
mod parse;
mod rational;
mod sum;

pub use filter::{decide, Approx, Field};
pub use parse::ParseError;
pub use rational::{over_common_denominator, Rational};
pub use sum::Sum;

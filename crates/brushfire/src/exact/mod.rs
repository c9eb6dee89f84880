//! Exact arithmetic: every parametric decision is made with these types.

mod filter;
mod parse;
mod rational;

pub use filter::{decide, Approx, Field};
pub use parse::ParseError;
pub use rational::Rational;

//! Exact arithmetic: every parametric decision is made with these types.

mod parse;
mod rational;

pub use parse::ParseError;
pub use rational::Rational;

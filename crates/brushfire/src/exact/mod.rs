//! Exact arithmetic: every parametric decision is made with these types.

mod rational;

pub use rational::Rational;

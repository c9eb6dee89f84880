//! Parametric axes and directions.
//!
//! A [`Dir`] names one of ±u, ±v, ±w: the outward normal of a cuboid face.

use std::fmt;

/// A parametric axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Axis {
    /// The first parameter.
    U = 0,
    /// The second parameter.
    V = 1,
    /// The third parameter.
    W = 2,
}

impl Axis {
    /// All three axes in order.
    pub const ALL: [Axis; 3] = [Axis::U, Axis::V, Axis::W];

    /// The axis with index 0, 1 or 2.
    pub fn from_index(i: usize) -> Axis {
        Axis::ALL[i]
    }

    /// The index 0, 1 or 2.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// One of the six signed axis directions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Dir {
    /// +u
    PosU = 0,
    /// −u
    NegU = 1,
    /// +v
    PosV = 2,
    /// −v
    NegV = 3,
    /// +w
    PosW = 4,
    /// −w
    NegW = 5,
}

impl Dir {
    /// All six directions, in index order.
    pub const ALL: [Dir; 6] = [
        Dir::PosU,
        Dir::NegU,
        Dir::PosV,
        Dir::NegV,
        Dir::PosW,
        Dir::NegW,
    ];

    /// The direction along `axis`, positive or negative.
    pub fn new(axis: Axis, positive: bool) -> Dir {
        Dir::ALL[2 * axis.index() + usize::from(!positive)]
    }

    /// The direction with index `i` (0..6).
    pub fn from_index(i: usize) -> Dir {
        Dir::ALL[i]
    }

    /// The index 0..6.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The axis the direction points along.
    pub fn axis(self) -> Axis {
        Axis::from_index(self.index() / 2)
    }

    /// True for +u, +v, +w.
    pub fn is_positive(self) -> bool {
        self.index() % 2 == 0
    }

    /// The opposite direction.
    pub fn opposite(self) -> Dir {
        Dir::from_index(self.index() ^ 1)
    }

    /// The unit vector as integers.
    pub fn vector(self) -> [i64; 3] {
        let mut v = [0; 3];
        v[self.axis().index()] = if self.is_positive() { 1 } else { -1 };
        v
    }
}

impl Dir {
    /// `+u`, `-u`, `+v`, `-v`, `+w` or `-w`.
    pub fn name(self) -> &'static str {
        ["+u", "-u", "+v", "-v", "+w", "-w"][self.index()]
    }
}

impl fmt::Display for Dir {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_round_trip() {
        for d in Dir::ALL {
            assert_eq!(Dir::new(d.axis(), d.is_positive()), d);
            assert_eq!(d.opposite().opposite(), d);
            assert_ne!(d.opposite(), d);
            assert_eq!(d.opposite().axis(), d.axis());
        }
    }
}

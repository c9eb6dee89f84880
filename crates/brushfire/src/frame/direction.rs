//! Parametric axes and directions, and 6-bit direction sets.
//!
//! A [`Dir`] names one of ±u, ±v, ±w: the outward normal of a cuboid face.
//! A [`DirSet`] holds several: one bit is a face, two perpendicular bits a
//! cuboid edge, three pairwise perpendicular bits a corner.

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

    /// The one-element set.
    pub fn set(self) -> DirSet {
        DirSet(1 << self.index())
    }
}

impl fmt::Display for Dir {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = ["+u", "-u", "+v", "-v", "+w", "-w"][self.index()];
        f.write_str(s)
    }
}

/// A set of directions in 6 bits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct DirSet(u8);

impl DirSet {
    /// The empty set.
    pub const EMPTY: DirSet = DirSet(0);

    /// The raw bits (bit `i` is `Dir::from_index(i)`).
    pub fn bits(self) -> u8 {
        self.0
    }

    /// The number of directions in the set.
    pub fn len(self) -> u32 {
        self.0.count_ones()
    }

    /// True when no direction is in the set.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// True when `d` is in the set.
    pub fn contains(self, d: Dir) -> bool {
        self.0 & (1 << d.index()) != 0
    }

    /// The set with `d` added.
    pub fn with(self, d: Dir) -> DirSet {
        DirSet(self.0 | (1 << d.index()))
    }

    /// The union of two sets.
    pub fn union(self, other: DirSet) -> DirSet {
        DirSet(self.0 | other.0)
    }

    /// True when no two directions of the set share an axis: the set names a
    /// face (1), an edge (2) or a corner (3) of a cuboid.
    pub fn is_cuboid_element(self) -> bool {
        (0..3).all(|a| (self.0 >> (2 * a)) & 0b11 != 0b11)
    }

    /// The directions in the set, in index order.
    pub fn iter(self) -> impl Iterator<Item = Dir> {
        Dir::ALL.into_iter().filter(move |d| self.contains(*d))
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

    #[test]
    fn sets_name_cuboid_elements() {
        let corner = Dir::PosU.set().with(Dir::NegV).with(Dir::PosW);
        assert_eq!(corner.len(), 3);
        assert!(corner.is_cuboid_element());
        assert!(!Dir::PosU.set().with(Dir::NegU).is_cuboid_element());
        assert_eq!(
            corner.iter().collect::<Vec<_>>(),
            vec![Dir::PosU, Dir::NegV, Dir::PosW]
        );
    }
}

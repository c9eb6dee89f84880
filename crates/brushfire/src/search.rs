//! How hard to look for fewer blocks: which fires to light and which tie
//! orders each reduction plays, per [`Effort`].
//!
//! Every order gives a valid complex (the fire's structure never depends on
//! the queue order, and every reduction plays by the same removability rule),
//! so the search only chooses among valid results, and every complex it
//! keeps is validated like any other. The choices are fixed by the effort
//! and the seed: the same input gives the same complexes on every run and
//! with any number of threads (ties go to the first order tried).

use std::fmt;
use std::str::FromStr;

use crate::fire::Ignition;
use crate::reduce::TieBreak;
use crate::seeded::mix;

/// How many orders to try in search of fewer blocks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Effort {
    /// One fire, one tie order: the paper's algorithms as stated.
    Fast,
    /// A hex mesh burns in three ignition orders (singular edges in
    /// canonical order, reversed, and the longest chains of singular edges
    /// first) and each reduction plays the four fixed tie orders; a
    /// parametrization burns once (its fire refines the mesh, the dominant
    /// cost) with the four tie orders.
    #[default]
    Default,
    /// Also fires whose singular arcs start after seeded pseudo-random
    /// delays (propagation-delay variation, per chain of singular edges), on
    /// both kinds of input (and on a parametrization the three ignition
    /// orders of a hex mesh's default), and reductions with seeded pseudo-random tie
    /// orders. Each fire is a full trace: several times the default's time.
    Best,
}

impl Effort {
    /// Every level, cheapest first.
    pub const ALL: [Effort; 3] = [Effort::Fast, Effort::Default, Effort::Best];

    /// The level's name, as the command line spells it.
    pub fn name(self) -> &'static str {
        match self {
            Effort::Fast => "fast",
            Effort::Default => "default",
            Effort::Best => "best",
        }
    }
}

impl fmt::Display for Effort {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Effort {
    type Err = String;
    fn from_str(s: &str) -> Result<Effort, String> {
        Effort::ALL
            .into_iter()
            .find(|e| e.name() == s)
            .ok_or_else(|| format!("expected fast, default or best, found `{s}`"))
    }
}

/// Delayed fires `best` adds on a hex mesh (to the three ignition orders).
const DELAYED_HEX_FIRES: u64 = 10;
/// Delayed fires `best` adds on a parametrization (each refines its own mesh).
const DELAYED_PARAM_FIRES: u64 = 3;
/// Pseudo-random tie orders `best` adds to the four fixed ones.
const RANDOM_TIES: u64 = 24;

/// The most reductions (fires × tie orders) times raw blocks `best` plays
/// per rule: a complex of 8,000 blocks gets 25 games instead of 336 (the
/// games dominate the time there, and their gains are on small complexes).
const GAME_BUDGET: usize = 200_000;

/// The orders one run tries.
pub(crate) struct Orders {
    /// The fires, in the order tried.
    pub ignitions: Vec<Ignition>,
    /// The reductions' tie orders, in the order tried.
    pub ties: Vec<TieBreak>,
}

impl Orders {
    /// True when [`Orders::fit`] keeps every order, whatever the blocks.
    pub(crate) fn fit_keeps_all(&self) -> bool {
        self.ignitions.len() <= 3 && self.ties.len() <= TieBreak::ALL.len()
    }

    /// Drop orders beyond the game budget for a raw complex of `blocks`
    /// blocks: random tie orders first, then delayed fires, never below the
    /// default's three fires and four tie orders.
    pub(crate) fn fit(&mut self, blocks: usize) {
        let games = (GAME_BUDGET / blocks.max(1)).max(8);
        let fixed = TieBreak::ALL.len().min(self.ties.len());
        while self.ignitions.len() * self.ties.len() > games && self.ties.len() > fixed {
            self.ties.pop();
        }
        while self.ignitions.len() * self.ties.len() > games && self.ignitions.len() > 3 {
            self.ignitions.pop();
        }
    }
}

/// What `effort` tries, from `seed`, on a terrain whose fires refine the
/// mesh (`refines`) or not.
pub(crate) fn orders(effort: Effort, seed: u64, refines: bool) -> Orders {
    match effort {
        Effort::Fast => Orders {
            ignitions: vec![Ignition::Forward],
            ties: vec![TieBreak::ReachLowId],
        },
        Effort::Default => Orders {
            ignitions: if refines {
                vec![Ignition::Forward]
            } else {
                vec![Ignition::Forward, Ignition::Reverse, Ignition::LongestFirst]
            },
            ties: TieBreak::ALL.to_vec(),
        },
        Effort::Best => {
            let delayed = if refines {
                DELAYED_PARAM_FIRES
            } else {
                DELAYED_HEX_FIRES
            };
            let mut ignitions = vec![Ignition::Forward, Ignition::Reverse, Ignition::LongestFirst];
            ignitions.extend((0..delayed).map(|i| Ignition::Delayed(mix(seed, i))));
            let mut ties = TieBreak::ALL.to_vec();
            ties.extend((0..RANDOM_TIES).map(|i| TieBreak::Random(mix(seed, 1000 + i))));
            Orders { ignitions, ties }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_grow_and_parse() {
        for refines in [false, true] {
            let sizes: Vec<usize> = Effort::ALL
                .iter()
                .map(|&e| {
                    let o = orders(e, 0, refines);
                    o.ignitions.len() * o.ties.len()
                })
                .collect();
            assert!(sizes.windows(2).all(|w| w[0] < w[1]), "{sizes:?}");
        }
        assert_eq!(
            orders(Effort::Default, 9, true).ignitions,
            [Ignition::Forward]
        );
        for e in Effort::ALL {
            assert_eq!(e.name().parse::<Effort>(), Ok(e));
        }
        assert!("most".parse::<Effort>().is_err());
        assert!(orders(Effort::Default, 0, false).fit_keeps_all());
        let mut big = orders(Effort::Best, 0, false);
        assert!(!big.fit_keeps_all());
        big.fit(8_000);
        assert_eq!((big.ignitions.len(), big.ties.len()), (6, 4));
        big.fit(1_000_000);
        assert_eq!((big.ignitions.len(), big.ties.len()), (3, 4));
        let mut small = orders(Effort::Best, 0, false);
        small.fit(100);
        assert_eq!((small.ignitions.len(), small.ties.len()), (13, 28));
        assert_ne!(
            orders(Effort::Best, 1, false).ignitions,
            orders(Effort::Best, 2, false).ignitions
        );
    }
}

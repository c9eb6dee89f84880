//! Reproducible pseudo-random choices: a number from a seed and a key
//! (SplitMix64's finalizer), the same on every machine and run. The search
//! uses it for start delays and tie orders; keys are positions or canonical
//! ranks, never ids, so renumbering an input changes nothing.

/// A well-mixed 64-bit number from `seed` and `key`.
pub(crate) fn mix(seed: u64, key: u64) -> u64 {
    let mut z = seed ^ key.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// [`mix`] folded over several keys.
pub(crate) fn mix_all(seed: u64, keys: impl IntoIterator<Item = u64>) -> u64 {
    keys.into_iter().fold(seed, mix)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn different_keys_and_seeds_give_different_numbers() {
        let a: Vec<u64> = (0..100).map(|k| mix(7, k)).collect();
        let mut sorted = a.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), 100);
        assert_ne!(mix(1, 5), mix(2, 5));
        assert_eq!(mix_all(3, [1, 2]), mix(mix(3, 1), 2));
        // Fixed values (computed independently): the choices must not change
        // between builds or machines.
        assert_eq!(mix(0, 0), 16_294_208_416_658_607_535);
        assert_eq!(mix(0, 1), 7_960_286_522_194_355_700);
        assert_eq!(mix(5, 3), 15_631_774_881_688_914_435);
    }
}

//! How finely the parallel passes cut their work: one rule for every pass,
//! from what an item of the pass costs.
//!
//! A rayon task (a split, possibly a steal, a join) costs a few
//! microseconds, some ten thousand instructions. A task holding
//! [`TASK_WORK`] instructions of work spends a tenth or less of its time on
//! that, and a small mesh (a few thousand tets: each pass a few hundred
//! microseconds of work) still splits into enough tasks to use every core.
//! Each caller names the cost of its items, measured with callgrind on the
//! dev files, in a comment beside the call. Task sizes change only how the
//! work is spread, never a result: every pass combines its tasks in order.

/// The fewest instructions of work a parallel task should hold.
const TASK_WORK: usize = 40_000;

/// About how many tasks a pass over a small input is cut into when it cuts
/// its work itself ([`per_task`]); a pass left to rayon's adaptive
/// splitting (`with_min_len`) is cut only as far as idle threads steal.
const SMALL_TASKS: usize = 32;

/// The fewest items a parallel task takes when each costs about
/// `instructions`: at least one, and [`TASK_WORK`] of work.
pub(crate) const fn min_len(instructions: usize) -> usize {
    let n = TASK_WORK / if instructions == 0 { 1 } else { instructions };
    if n == 0 {
        1
    } else {
        n
    }
}

/// Items per task when a pass cuts `n` items, each costing about
/// `instructions`, into tasks of at most `most` items: about
/// [`SMALL_TASKS`] tasks on a small input, never fewer items than
/// [`min_len`] says (nor than one).
pub(crate) fn per_task(n: usize, instructions: usize, most: usize) -> usize {
    n.div_ceil(SMALL_TASKS).min(most).max(min_len(instructions))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_len_keeps_a_task_worth_its_cost() {
        assert_eq!(min_len(0), TASK_WORK);
        assert_eq!(min_len(1), TASK_WORK);
        assert_eq!(min_len(1_000), TASK_WORK / 1_000);
        // Items dearer than a whole task's work go one to a task.
        assert_eq!(min_len(TASK_WORK + 1), 1);
        assert_eq!(min_len(usize::MAX), 1);
    }

    #[test]
    fn per_task_is_bounded_both_ways() {
        // A small pass: about SMALL_TASKS tasks, but never below min_len.
        assert_eq!(per_task(32_000, 100, 1 << 14), 32_000 / SMALL_TASKS);
        assert_eq!(per_task(3200, 10, 1 << 14), min_len(10));
        // A big pass: at most `most` items a task.
        assert_eq!(per_task(1 << 30, 100, 1 << 14), 1 << 14);
        // min_len wins over `most` (a task too small to pay is not made).
        assert_eq!(per_task(1 << 30, 10, 16), min_len(10));
        // No items, or cheap ones: still at least one per task.
        assert_eq!(per_task(0, 1 << 20, 1 << 14), 1);
        assert_eq!(per_task(5, 1 << 20, 0), 1);
    }
}

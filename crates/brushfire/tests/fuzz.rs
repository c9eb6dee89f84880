//! Seeded mutations of small valid inputs of every format, each read and run
//! through the front door (`Input::read`, then `run`): every outcome is a success or a typed input
//! error or limit, never a panic, an internal error, or a run over a second.
//! The same cases run longer with `cargo run --release --example fuzz`.

#[path = "../examples/fuzz/cases.rs"]
#[allow(dead_code)]
mod cases;

use std::sync::mpsc;
use std::time::Duration;

#[test]
fn mutated_inputs_get_typed_outcomes_quickly() {
    let dir = std::env::temp_dir().join(format!("brushfire-fuzz-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The cases run on a worker, so that a hang fails the test instead of
    // stopping it.
    let (tx, rx) = mpsc::channel();
    let work = dir.clone();
    std::thread::spawn(move || {
        let tally = cases::fuzz(&work, 2026, 5000, None, Duration::from_secs(1));
        let _ = tx.send(tally);
    });
    let tally = rx
        .recv_timeout(Duration::from_secs(600))
        .expect("the fuzz runs end (a run hangs otherwise)");
    eprintln!(
        "{} runs: {} ok, {} refused; slowest {:.3} s",
        tally.runs,
        tally.ok,
        tally.refused,
        tally.slowest.as_secs_f64()
    );
    assert_eq!(tally.runs, 5000);
    assert!(
        tally.ok > 100 && tally.refused > 1000,
        "{} ok, {} refused",
        tally.ok,
        tally.refused
    );
    let bad: Vec<String> = tally
        .bad
        .iter()
        .map(|(name, k, bad, path)| format!("run {k} from {name}: {bad} ({})", path.display()))
        .collect();
    assert!(bad.is_empty(), "bad runs:\n{}", bad.join("\n"));
    let _ = std::fs::remove_dir_all(&dir);
}

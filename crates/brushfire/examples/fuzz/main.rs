//! A long fuzzing session: `cargo run --release --example fuzz -- --minutes 10`
//! (`--seed N` for another sequence). Prints what it saw; every bad case's
//! input is kept in the work folder it names, and the exit code is 1 when
//! there was one.

mod cases;

use std::time::{Duration, Instant};

fn main() {
    let mut minutes = 1.0f64;
    let mut seed = 1u64;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < args.len() {
        let value = args.get(i + 1).map(String::as_str).unwrap_or("");
        match args[i].as_str() {
            "--minutes" => minutes = value.parse().expect("--minutes takes a number"),
            "--seed" => seed = value.parse().expect("--seed takes an integer"),
            other => panic!("unknown argument {other} (use --minutes M, --seed N)"),
        }
        i += 2;
    }
    let dir = std::env::temp_dir().join(format!("brushfire-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a work folder");
    // Panics are caught and reported per case; keep the default message short.
    std::panic::set_hook(Box::new(|_| {}));
    let start = Instant::now();
    let until = start + Duration::from_secs_f64(minutes * 60.0);
    let tally = cases::fuzz(&dir, seed, u64::MAX, Some(until), Duration::from_secs(1));
    println!(
        "{} runs in {:.1} min (seed {seed}): {} ok, {} refused with a typed error, {} bad; slowest run {:.3} s",
        tally.runs,
        start.elapsed().as_secs_f64() / 60.0,
        tally.ok,
        tally.refused,
        tally.bad.len(),
        tally.slowest.as_secs_f64()
    );
    for (name, k, bad, path) in &tally.bad {
        println!(
            "bad: run {k} from {name}: {bad} (input kept in {})",
            path.display()
        );
    }
    if !tally.bad.is_empty() {
        std::process::exit(1);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

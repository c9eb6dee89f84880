//! The large-mesh benchmark (a dataset-style runner): built-in models
//! refined to about 100K, 1M and 10M hexes, written to files, then per size
//! in one run: a Python token split of the same file (the baseline), the
//! reader alone, reading with the mesh build, and the whole pipeline (all
//! five complexes, validated), with the stage times the statistics report
//! and the peak resident memory of each phase.
//!
//! `cargo run --release -p brushfire --example large -- [--sizes 100000,1000000]
//! [--model bracket] [--format mesh|vtk] [--dir DIR] [--repeat R] [--parse-only true]
//! [--read-only true]`
//!
//! `--read-only true` reads and builds the mesh only (`Input::read`), with no
//! separate parse before it, and reports the process's peak resident memory
//! (`VmHWM`), which is then the read phase's own: run one size per process.
//!
//! Files are made once in DIR (default: the system's temporary folder) and
//! reused. Phases follow the library's progress lines (reading; the
//! motorcycle fires; the base complex, which runs beside the last
//! motorcycle fire; reducing and validating), each phase lasting until a
//! later one begins; resident memory is sampled every 5 ms. Times are
//! medians over the repeats.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use brushfire::{generate, run, Input, Options, ReadOptions};

/// Progress lines with the time they came.
struct Phases {
    lines: Mutex<Vec<(Instant, String)>>,
}

impl log::Log for Phases {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::Level::Info
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            let text = r.args().to_string();
            let phase = text.rsplit(": ").next().unwrap_or("").to_string();
            self.lines.lock().unwrap().push((Instant::now(), phase));
        }
    }
    fn flush(&self) {}
}

/// Resident memory (bytes) sampled with the time.
fn rss() -> u64 {
    let status = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: u64 = status
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .unwrap_or(0);
    pages * 4096
}

/// The process's peak resident memory (bytes), `VmHWM`.
fn peak_rss() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        .unwrap_or(0)
        * 1024
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn python_split(path: &Path) -> Option<f64> {
    let t = Instant::now();
    let out = std::process::Command::new("python3")
        .args([
            "-c",
            "import sys; print(len(open(sys.argv[1], 'rb').read().split()))",
        ])
        .arg(path)
        .output()
        .ok()?;
    out.status.success().then(|| t.elapsed().as_secs_f64())
}

/// The options, as `--help` prints them.
const USAGE: &str = "usage: large [--sizes 100000,1000000] [--model bracket] [--format mesh|vtk] \
[--dir DIR] [--repeat R] [--parse-only true] [--read-only true]";

/// Say what is wrong with the command line, and exit with the usage code.
fn usage_error(message: &str) -> ! {
    eprintln!("large: {message}\n{USAGE}");
    std::process::exit(2)
}

fn main() -> Result<(), brushfire::Error> {
    let mut sizes = vec![100_000u64, 1_000_000];
    let mut model = "bracket".to_string();
    let mut format = "mesh".to_string();
    let mut dir = std::env::temp_dir();
    let mut repeat = 1usize;
    let mut parse_only = false;
    let mut read_only = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--help" || a == "-h" {
            println!("{USAGE}");
            return Ok(());
        }
        let Some(value) = args.next() else {
            usage_error(&format!("{a} takes a value"));
        };
        match a.as_str() {
            "--sizes" => {
                sizes = value
                    .split(',')
                    .map(|s| s.parse().expect("sizes are hex counts"))
                    .collect()
            }
            "--model" => model = value,
            "--format" => format = value,
            "--dir" => dir = PathBuf::from(value),
            "--repeat" => repeat = value.parse().expect("a count"),
            "--parse-only" => parse_only = value == "true",
            "--read-only" => read_only = value == "true",
            other => usage_error(&format!("unknown option {other}")),
        }
    }
    let phases: &'static Phases = Box::leak(Box::new(Phases {
        lines: Mutex::new(Vec::new()),
    }));
    log::set_logger(phases).expect("one logger");
    log::set_max_level(log::LevelFilter::Info);
    let layout = generate::model(&model).expect("a built-in model");
    if read_only {
        println!("| hexes | file MB | python split s | read+build s | peak MB (VmHWM) |");
        println!("|---|---|---|---|---|");
    } else {
        println!(
        "| hexes | file MB | python split s | parse s | parse MB/s | read+build s | fire s | discovery s | reduce s | validate s | total s | µs/hex | peak MB: read, fires, base complex, reduce+validate |"
    );
        println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    }
    for &cells in &sizes {
        let n = layout.refinement_for(cells);
        let path = dir.join(format!("brushfire-{model}-{n}.{format}"));
        if !path.exists() {
            layout.write_refined(n, &path)?;
        }
        let mb = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0) as f64 / 1e6;
        let (mut py, mut parse, mut read) = (Vec::new(), Vec::new(), Vec::new());
        let mut stages: Vec<[f64; 5]> = Vec::new();
        let mut peaks = [0u64; 4];
        let mut hexes = 0;
        if read_only {
            for _ in 0..repeat {
                py.push(python_split(&path).unwrap_or(f64::NAN));
                let t = Instant::now();
                let input = Input::read(&path, &ReadOptions::default())?;
                read.push(t.elapsed().as_secs_f64());
                hexes = input.cell_count();
            }
            println!(
                "| {hexes} | {mb:.1} | {:.2} | {:.2} | {:.0} |",
                median(py),
                median(read),
                peak_rss() as f64 / 1e6
            );
            continue;
        }
        for _ in 0..repeat {
            py.push(python_split(&path).unwrap_or(f64::NAN));
            let t = Instant::now();
            let (_, h) = generate::parse_only(&path)?;
            parse.push(t.elapsed().as_secs_f64());
            hexes = h;
            if parse_only {
                continue;
            }
            phases.lines.lock().unwrap().clear();
            let samples = Arc::new(Mutex::new(Vec::new()));
            let stop = Arc::new(AtomicBool::new(false));
            let sampler = {
                let (samples, stop) = (samples.clone(), stop.clone());
                std::thread::spawn(move || {
                    while !stop.load(Ordering::Relaxed) {
                        samples.lock().unwrap().push((Instant::now(), rss()));
                        std::thread::sleep(Duration::from_millis(5));
                    }
                })
            };
            let t = Instant::now();
            let input = Input::read(&path, &ReadOptions::default())?;
            read.push(t.elapsed().as_secs_f64());
            let options = Options {
                base_complex: true,
                ..Options::default()
            };
            let complexes = run(&input, &options)?;
            stop.store(true, Ordering::Relaxed);
            sampler.join().unwrap();
            let s = &complexes.statistics().seconds;
            stages.push([s.trace, s.build, s.reduce, s.validate, s.total]);
            // Attribute each sample to the latest phase begun by then: the
            // phases overlap (the base complex runs beside the last
            // motorcycle fire), so a line of an earlier phase that comes
            // after a later one's does not move the attribution back.
            let lines = phases.lines.lock().unwrap().clone();
            let phase_of = |at: Instant| {
                (lines.iter().take_while(|(t, _)| *t <= at))
                    .map(|(_, p)| match p.as_str() {
                        p if p.starts_with("motorcycle") || p.starts_with("cutting") => 1,
                        p if p.starts_with("base-complex") => 2,
                        p if p.starts_with("reducing") => 3,
                        _ => 0,
                    })
                    .max()
                    .unwrap_or(0)
            };
            for &(at, bytes) in samples.lock().unwrap().iter() {
                let p = phase_of(at);
                peaks[p] = peaks[p].max(bytes);
            }
            drop(complexes);
            drop(input);
        }
        if parse_only {
            let parse = median(parse);
            println!(
                "| {hexes} | {mb:.1} | {:.2} | {parse:.2} | {:.0} | (parse only) |",
                median(py),
                mb / parse
            );
            continue;
        }
        let col = |i: usize| median(stages.iter().map(|s| s[i]).collect());
        let (read_s, total) = (median(read.clone()), col(4));
        println!(
            "| {hexes} | {mb:.1} | {:.2} | {:.2} | {:.0} | {read_s:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {} |",
            median(py),
            median(parse.clone()),
            mb / median(parse),
            col(0),
            col(1),
            col(2),
            col(3),
            total,
            total / hexes as f64 * 1e6,
            peaks.map(|p| format!("{:.0}", p as f64 / 1e6)).join(", ")
        );
    }
    Ok(())
}

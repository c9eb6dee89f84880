//! `brushfire stats`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use brushfire::{run, write_file, Error, Input, Options, Statistics, INPUT_EXTENSIONS};

use crate::crash::guarded;
use crate::exit::Failure;
use crate::outputs::{self, Output};
use crate::progress::Progress;
use crate::{exit, table, StatsArgs};

/// The input files under `paths`, folders walked recursively, sorted.
fn collect(paths: &[PathBuf]) -> Result<Vec<PathBuf>, Error> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            walk(p, &mut out)?;
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), Error> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, e))?
        .map(|e| e.map(|e| e.path()).map_err(|e| Error::io(dir, e)))
        .collect::<Result<_, _>>()?;
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out)?;
        } else if p
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| INPUT_EXTENSIONS.contains(&e))
        {
            out.push(p);
        }
    }
    Ok(())
}

/// Compute all five complexes (and with `--hexmesh` the hex mesh) for
/// every input; one row each. A file that
/// fails (even by a panic) gets a row with its error, and the batch goes on.
pub fn stats(args: &StatsArgs) -> Result<ExitCode, Failure> {
    let files = collect(&args.inputs)?;
    if let Some(csv) = &args.csv {
        let inputs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
        let csv = Output {
            option: "--csv",
            path: csv,
            extensions: &["csv"],
        };
        outputs::check(&inputs, &[csv])?;
    }
    let progress = Progress::new(files.len());
    let options = args.search.apply(Options {
        base_complex: true,
        max_tets: args.max_tets,
        split_self_adjacent: args.split_self_adjacent || args.hexmesh,
        serial: args.serial,
        ..Options::default()
    });
    let hex_options = args.sizing.options();
    let read = args.sanitize.read_options();
    let mut rows = vec![Statistics::csv_header(args.hexmesh)];
    let mut lines = Vec::new();
    let mut failed = 0;
    for (i, file) in files.iter().enumerate() {
        progress.step(i, &file.display().to_string());
        Statistics::reset_peak_rss();
        let name = file.display().to_string();
        let outcome = guarded(&name, || -> Result<Statistics, Error> {
            let c = run(&Input::read(file, &read)?, &options)?;
            let mut statistics = c.statistics().clone();
            if args.hexmesh {
                statistics.hexmesh = Some(c.hex_mesh(&hex_options)?.statistics);
            }
            Ok(statistics)
        });
        match outcome.and_then(|r| r.map_err(|e| e.to_string())) {
            Ok(s) => {
                rows.push(s.csv_row());
                lines.push(table::row(&s));
            }
            Err(msg) => {
                failed += 1;
                rows.push(Statistics::csv_error_row(&name, &msg, args.hexmesh));
                lines.push(format!("{name:<44} error: {msg}"));
            }
        }
    }
    progress.finish();
    println!("{}", table::header());
    for l in &lines {
        println!("{l}");
    }
    println!("{} inputs, {} failed", files.len(), failed);
    if let Some(csv) = &args.csv {
        write_file(csv, (rows.join("\n") + "\n").as_bytes())?;
        eprintln!("wrote {}", csv.display());
    }
    Ok(ExitCode::from(if failed == 0 {
        exit::OK
    } else {
        exit::SOME_INPUTS_FAILED
    }))
}

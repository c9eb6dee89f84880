//! A parametrization (`.hexex`) to its statistics as JSON on standard
//! output: all five complexes, sanitized first when it is not exactly
//! seamless.
//!
//! `cargo run -p brushfire --example hexex_to_json -- crates/brushfire/data/wedges-5.hexex`

use brushfire::{run, Input, Options, ReadOptions};

fn main() -> Result<(), brushfire::Error> {
    let Some(path) = std::env::args_os().nth(1) else {
        eprintln!("usage: hexex_to_json FILE.hexex");
        std::process::exit(2);
    };
    let input = Input::read(&path, &ReadOptions::default())?;
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    let complexes = run(&input, &options)?;
    println!("{}", complexes.statistics().to_json());
    Ok(())
}

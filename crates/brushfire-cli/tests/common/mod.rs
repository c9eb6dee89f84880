//! What the CLI's test files share: running the binary, a fresh folder,
//! text of an output. (Each test file uses its own part of it.)
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Run `brushfire` with `args`.
pub fn brushfire(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_brushfire"))
        .args(args)
        .output()
        .expect("run brushfire")
}

/// A fresh, empty folder for one test of one test file.
pub fn dir(file: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("brushfire-{file}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Bytes as text (lossy).
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A path as an argument.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

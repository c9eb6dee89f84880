//! Output paths, checked before any work: the extension the command writes,
//! not a folder, not an input, not another output of the same run.

use std::path::{Path, PathBuf};

use crate::exit::Failure;

/// One file a command will write.
pub struct Output<'a> {
    /// The option that names it (for messages), e.g. `-o` or `--json`.
    pub option: &'static str,
    /// The path given.
    pub path: &'a Path,
    /// The extensions it may have (lower case, without the dot).
    pub extensions: &'static [&'static str],
}

/// What makes two paths the same file: the canonical path, and on Unix the
/// device and inode of an existing file (hard links, bind mounts).
#[derive(PartialEq, Eq)]
struct Identity {
    path: PathBuf,
    inode: Option<(u64, u64)>,
}

impl Identity {
    fn of(path: &Path) -> Identity {
        let canonical = std::fs::canonicalize(path).unwrap_or_else(|_| {
            // A file still to be made: its folder's canonical path and its name.
            let dir = match path.parent() {
                Some(d) if !d.as_os_str().is_empty() => d,
                _ => Path::new("."),
            };
            match (std::fs::canonicalize(dir), path.file_name()) {
                (Ok(d), Some(name)) => d.join(name),
                _ => path.to_path_buf(),
            }
        });
        Identity {
            path: canonical,
            inode: inode(path),
        }
    }

    fn same(&self, other: &Identity) -> bool {
        self.path == other.path || (self.inode.is_some() && self.inode == other.inode)
    }
}

#[cfg(unix)]
fn inode(path: &Path) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

#[cfg(not(unix))]
fn inode(_: &Path) -> Option<(u64, u64)> {
    None
}

/// An existing device or pipe: written directly, under any name.
fn is_special(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// True for a `.hexex` path (a parametrization).
pub fn is_hexex(path: &Path) -> bool {
    extension(path).as_deref() == Some("hexex")
}

/// A usage error about `output`.
fn usage(output: &Output, why: &str) -> Failure {
    Failure::Usage(format!(
        "{} {}: {why}",
        output.option,
        output.path.display()
    ))
}

/// Check `outputs` against each other and against `inputs`, before any
/// work is done; each problem is a usage error naming the option.
pub fn check(inputs: &[&Path], outputs: &[Output]) -> Result<(), Failure> {
    let inputs: Vec<(&Path, Identity)> = inputs.iter().map(|p| (*p, Identity::of(p))).collect();
    let mut seen: Vec<(&Output, Identity)> = Vec::new();
    for out in outputs {
        let text = out.path.to_string_lossy();
        if out.path.is_dir() || text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR) {
            return Err(usage(out, "is a folder; give a file name"));
        }
        if is_special(out.path) {
            // A device or pipe takes what is written to it: /dev/null, a fifo.
            continue;
        }
        let ext = extension(out.path);
        if !ext.as_deref().is_some_and(|e| out.extensions.contains(&e)) {
            let known: Vec<String> = out.extensions.iter().map(|e| format!(".{e}")).collect();
            return Err(usage(
                out,
                &format!("the file name must end in {}", known.join(", ")),
            ));
        }
        let id = Identity::of(out.path);
        if let Some((input, _)) = inputs.iter().find(|(_, i)| i.same(&id)) {
            return Err(usage(
                out,
                &format!(
                    "is the input {}; an output never replaces an input",
                    input.display()
                ),
            ));
        }
        if let Some((other, _)) = seen.iter().find(|(_, i)| i.same(&id)) {
            return Err(usage(
                out,
                &format!(
                    "is also the output of {}; give each output its own file",
                    other.option
                ),
            ));
        }
        seen.push((out, id));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn out<'a>(option: &'static str, path: &'a Path, ext: &'static [&'static str]) -> Output<'a> {
        Output {
            option,
            path,
            extensions: ext,
        }
    }

    #[test]
    fn refuses_folders_inputs_twins_and_wrong_extensions() {
        let dir = std::env::temp_dir().join(format!("brushfire-outputs-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let input = dir.join("in.vtk");
        std::fs::write(&input, "x").unwrap();
        let link = dir.join("link.vtk");
        let _ = std::fs::remove_file(&link);
        #[cfg(unix)]
        std::os::unix::fs::symlink(&input, &link).unwrap();
        let mesh = &["vtu", "vtk", "mesh"];
        let msg = |r: Result<(), Failure>| match r {
            Err(Failure::Usage(m)) => m,
            other => panic!("expected a usage error, got {other:?}"),
        };
        let m = msg(check(&[&input], &[out("-o", &input, mesh)]));
        assert!(m.starts_with("-o ") && m.contains("is the input"), "{m}");
        #[cfg(unix)]
        assert!(msg(check(&[&input], &[out("-o", &link, mesh)])).contains("is the input"));
        let dotted = dir.join(".").join("in.vtk");
        assert!(msg(check(
            &[&input],
            &[out("--json", &dotted, &["json", "vtk"])]
        ))
        .contains("is the input"));
        let m = msg(check(&[&input], &[out("-o", &dir.join("x.txt"), mesh)]));
        assert!(m.contains("must end in .vtu, .vtk, .mesh"), "{m}");
        let m = msg(check(&[&input], &[out("-o", &dir, mesh)]));
        assert!(m.contains("is a folder"), "{m}");
        let both = dir.join("both.vtu");
        let m = msg(check(
            &[&input],
            &[
                out("-o", &both, mesh),
                out("--json", &both, &["json", "vtu"]),
            ],
        ));
        assert!(
            m.starts_with("--json") && m.contains("also the output of -o"),
            "{m}"
        );
        assert!(check(&[&input], &[out("-o", &dir.join("new.VTU"), mesh)]).is_ok());
        #[cfg(unix)]
        assert!(check(
            &[&input],
            &[out("--json", Path::new("/dev/null"), &["json"])]
        )
        .is_ok());
    }
}

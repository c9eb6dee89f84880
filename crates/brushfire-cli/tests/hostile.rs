//! Hostile input and output through the binary: what a careless script or
//! a corrupt download produces is refused with one line naming the file and
//! a distinct exit code; nothing crashes, hangs or loses a file.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

mod common;
#[path = "../../brushfire/tests/common/hostile.rs"]
mod hostile_cases;

use brushfire::{generate, Parametrization, Rational, WriteOptions};
use common::{s, text};
use hostile_cases::{MEDIT, OVM, VTK};

/// Run the binary, killing it after `limit` (a hang fails the test).
fn run_for(args: &[&str], limit: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_brushfire"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run brushfire");
    let start = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("brushfire {args:?} ran for more than {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().expect("output")
}

fn brushfire(args: &[&str]) -> Output {
    run_for(args, Duration::from_secs(60))
}

fn dir(name: &str) -> PathBuf {
    common::dir("hostile", name)
}

/// The exit code, and standard error checked to be one line naming `file`.
fn refused(out: &Output, file: &Path) -> (i32, String) {
    let err = text(&out.stderr);
    let name = file.file_name().unwrap().to_str().unwrap();
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
    assert_eq!(lines.len(), 1, "one error line: {err}");
    assert!(lines[0].contains(name), "names {name}: {err}");
    assert!(lines[0].len() < 400, "a short line: {err}");
    (out.status.code().unwrap_or(-1), lines[0].to_string())
}

/// The unit cube as a 24-tet integer-grid parametrization.
fn cube_param() -> Parametrization {
    generate::cube().parametrization(1).unwrap()
}

/// The `.hexex` text of `p`, its parameters exact.
fn exact(p: &Parametrization) -> String {
    p.to_hexex(&WriteOptions::default())
}

/// The `.hexex` text of `p`, its parameters as doubles.
fn float(p: &Parametrization) -> String {
    p.to_hexex(&WriteOptions {
        float: true,
        ..WriteOptions::default()
    })
}

/// `hexex` with a wall list (wall triangles at distance 0) after its tets.
fn with_walls(hexex: &str, walls: &[[u32; 3]]) -> String {
    let lines: Vec<String> = walls
        .iter()
        .map(|[a, b, c]| format!("{a} {b} {c} 0\n"))
        .collect();
    format!("{hexex}{}\n{}", walls.len(), lines.concat())
}

/// `hexex` with feature lists (no vertices) after its tets.
fn with_features(hexex: &str, edges: &[[u32; 2]], faces: &[[u32; 3]]) -> String {
    let mut s = format!("{hexex}0 {} {}\n", edges.len(), faces.len());
    for [a, b] in edges {
        s += &format!("{a} {b}\n");
    }
    for [a, b, c] in faces {
        s += &format!("{a} {b} {c}\n");
    }
    s
}

fn write(d: &Path, name: &str, content: &str) -> PathBuf {
    let p = d.join(name);
    std::fs::write(&p, content).unwrap();
    p
}

/// Class 1: a header count is never trusted for allocation.
#[test]
fn huge_counts_in_small_files_are_refused_quickly() {
    let d = dir("counts");
    let raw = cube_param();
    let (nv, nt) = (raw.positions.len(), raw.tets.len());
    let param = exact(&raw);
    for huge in ["1000000000000", "18446744073709551615"] {
        let cases = hostile_cases::huge_counts(huge, &param, nv, nt);
        for (name, content) in cases {
            let file = write(&d, name, &content);
            let out = run_for(&["complex", s(&file)], Duration::from_secs(20));
            let (code, line) = refused(&out, &file);
            assert_eq!(code, 4, "{name} with {huge}: {line}");
        }
    }
}

/// Class 2: the counts of the `.hexex` wall and feature lists cannot wrap.
#[test]
fn hexex_tail_counts_do_not_wrap() {
    let d = dir("tail");
    let param = exact(&cube_param());
    for tail in [
        "4611686018427387904\n",
        "0 9223372036854775808 0\n",
        "1 0 6148914691236517206\n0\n",
        "1\n0 1 2 0\n0 9223372036854775808 0\n",
    ] {
        let file = write(&d, "wrap.hexex", &format!("{param}{tail}"));
        let (code, line) = refused(&brushfire(&["complex", s(&file)]), &file);
        assert_eq!(code, 4, "{tail:?}: {line}");
        assert!(!line.contains("``"), "no nested backticks: {line}");
    }
}

/// Class 3: one bad file does not stop a `stats` batch.
#[test]
fn stats_goes_on_past_files_that_crashed_it() {
    let d = dir("stats");
    write(&d, "a-good.mesh", MEDIT);
    write(
        &d,
        "b-huge.mesh",
        &MEDIT.replace("Vertices\n8", "Vertices\n18446744073709551615"),
    );
    let twice = MEDIT.replace(
        "Hexahedra\n1\n1 2 3 4 5 6 7 8 0",
        "Hexahedra\n2\n1 2 3 4 5 6 7 8 0\n5 6 7 8 1 2 3 4 0",
    );
    write(&d, "c-twice.mesh", &twice);
    let param = exact(&cube_param());
    write(
        &d,
        "d-wrap.hexex",
        &format!("{param}0 9223372036854775808 0\n"),
    );
    write(&d, "e-good.ovm", OVM);
    let csv = d.join("out.csv");
    let out = brushfire(&["stats", s(&d), "--csv", s(&csv)]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("5 inputs, 3 failed"),
        "{}",
        text(&out.stdout)
    );
    let table = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(rows.len(), 5, "{table}");
    for (row, ok) in rows.iter().zip([true, false, false, false, true]) {
        let error = row.split(',').nth(1).unwrap();
        assert_eq!(error.is_empty(), ok, "{row}");
    }
}

/// Class 4: an exact number too large to compute with is refused at once.
#[test]
fn absurd_exact_numbers_are_refused_quickly() {
    let d = dir("digits");
    let raw = cube_param();
    // The same valid cube, its parameters (as decimals) scaled by 10^999999.
    let mut lines: Vec<String> = float(&raw).lines().map(String::from).collect();
    let first = raw.positions.len() + 2;
    for l in &mut lines[first..first + raw.tets.len()] {
        let t: Vec<&str> = l.split(' ').collect();
        let scaled: Vec<String> = t[4..].iter().map(|x| format!("{x}e999999")).collect();
        *l = format!("{} {}", t[..4].join(" "), scaled.join(" "));
    }
    let file = write(&d, "e999999.hexex", &(lines.join("\n") + "\n"));
    let out = run_for(&["complex", s(&file)], Duration::from_secs(20));
    let (code, line) = refused(&out, &file);
    assert_eq!(code, 6, "{line}");
    assert!(
        line.contains(&format!("line {}", first + 1)) && line.contains("1500"),
        "{line}"
    );
    // Denominators of hundreds of digits, as real files have, still read.
    let big = Rational::parse(&format!("1/{}", "7".repeat(400))).unwrap();
    let mut scaled = raw.clone();
    for x in scaled.params.iter_mut().flatten().flatten() {
        *x = &*x * &big;
    }
    let file = write(&d, "wide.hexex", &exact(&scaled));
    let out = brushfire(&["complex", s(&file)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
}

/// Class 5: input mistakes that reached internal errors are input errors.
#[test]
fn duplicate_cells_and_bad_walls_are_input_errors() {
    let d = dir("dup");
    for (name, second) in [
        ("same.mesh", "1 2 3 4 5 6 7 8"),
        ("turned.mesh", "2 3 4 1 6 7 8 5"),
        ("flipped.mesh", "5 6 7 8 1 2 3 4"),
    ] {
        let twice = MEDIT.replace(
            "Hexahedra\n1\n1 2 3 4 5 6 7 8 0",
            &format!("Hexahedra\n2\n1 2 3 4 5 6 7 8 0\n{second} 0"),
        );
        let file = write(&d, name, &twice);
        let (code, line) = refused(&brushfire(&["complex", s(&file)]), &file);
        assert_eq!(code, 5, "{line}");
        assert!(line.contains("cell 1") && line.contains("cell 0"), "{line}");
    }
    // A wall list whose triangle is not an iso-surface of the parametrization.
    let raw = generate::cube().parametrization(2).unwrap();
    let faces = || {
        raw.tets.iter().zip(&raw.params).flat_map(|(t, p)| {
            [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]
                .map(|f| (f.map(|i| t[i]), f.map(|i| p[i].clone())))
        })
    };
    let flat = |q: &[[Rational; 3]; 3], k: usize| q[0][k] == q[1][k] && q[1][k] == q[2][k];
    let diagonal = faces()
        .find(|(_, q)| (0..3).all(|k| !flat(q, k)))
        .expect("a diagonal face")
        .0;
    let file = write(&d, "walls.hexex", &with_walls(&exact(&raw), &[diagonal]));
    let (code, line) = refused(&brushfire(&["complex", s(&file), "--input-walls"]), &file);
    assert_eq!(code, 5, "{line}");
    assert!(line.contains("wall triangle 0"), "{line}");
    // A feature edge or face off the parameter axes.
    let skew = raw
        .tets
        .iter()
        .zip(&raw.params)
        .flat_map(|(t, p)| {
            [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
                .map(|(i, j)| ([t[i], t[j]], (0..3).filter(|&k| p[i][k] != p[j][k]).count()))
        })
        .find_map(|(e, differ)| (differ > 1).then_some(e))
        .expect("a diagonal edge");
    for featured in [
        with_features(&exact(&raw), &[skew], &[]),
        with_features(&exact(&raw), &[], &[diagonal]),
    ] {
        let file = write(&d, "features.hexex", &featured);
        let (code, line) = refused(&brushfire(&["complex", s(&file)]), &file);
        assert_eq!(code, 5, "{line}");
        assert!(line.contains("feature not aligned"), "{line}");
    }
    // One iso-surface triangle inside the cube: a wall that ends in a block.
    let one = Rational::from_int(1);
    let inner = faces()
        .find(|(_, q)| (0..3).any(|k| flat(q, k) && q[0][k] == one))
        .expect("an inner iso face")
        .0;
    let file = write(&d, "open.hexex", &with_walls(&exact(&raw), &[inner]));
    let out = brushfire(&["complex", s(&file), "--input-walls"]);
    let (code, line) = refused(&out, &file);
    assert_eq!(code, 5, "{line}");
    assert!(line.contains("walls given in the file"), "{line}");
}

/// Class 6: tiny and huge numbers are decided exactly, not by underflow.
#[test]
fn tiny_parameters_and_extreme_coordinates_are_decided_exactly() {
    let d = dir("scale");
    let raw = cube_param();
    let tiny = Rational::parse("1e-110").unwrap();
    let mut scaled = raw.clone();
    for x in scaled.params.iter_mut().flatten().flatten() {
        *x = &*x * &tiny;
    }
    let counts = |file: &Path| {
        let json = file.with_extension("json");
        let out = brushfire(&["complex", s(file), "--json", s(&json)]);
        assert!(
            out.status.success(),
            "{}: {}",
            file.display(),
            text(&out.stderr)
        );
        assert!(
            !text(&out.stderr).contains("tangled"),
            "{}",
            text(&out.stderr)
        );
        let j = std::fs::read_to_string(&json).unwrap();
        j.split("\"blocks\"")
            .nth(1)
            .unwrap()
            .split('}')
            .next()
            .unwrap()
            .to_string()
    };
    let plain = counts(&write(&d, "plain.hexex", &exact(&raw)));
    let small = counts(&write(&d, "small.hexex", &exact(&scaled)));
    assert_eq!(plain, small);
    let base = counts(&write(&d, "plain.mesh", MEDIT));
    for scale in [1e-300, 1e300] {
        let p: Vec<String> = [
            "0 0 0", "1 0 0", "1 1 0", "0 1 0", "0 0 1", "1 0 1", "1 1 1", "0 1 1",
        ]
        .iter()
        .map(|c| {
            let v: Vec<String> = c
                .split(' ')
                .map(|x| format!("{:e}", x.parse::<f64>().unwrap() * scale))
                .collect();
            format!("{} 0", v.join(" "))
        })
        .collect();
        let mesh = format!(
            "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n{}\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n",
            p.join("\n")
        );
        assert_eq!(
            counts(&write(&d, &format!("s{scale:e}.mesh"), &mesh)),
            base,
            "{scale}"
        );
    }
}

/// Class 7: an output never replaces an input or another output, and a
/// failing run writes nothing.
#[test]
fn outputs_never_replace_inputs_or_each_other() {
    let d = dir("outputs");
    let input = write(&d, "same.vtk", VTK);
    for args in [
        vec!["complex", s(&input), "--json", s(&input)],
        vec!["complex", s(&input), "-o", s(&input)],
    ] {
        let out = brushfire(&args);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            text(&out.stderr)
        );
        assert_eq!(std::fs::read_to_string(&input).unwrap(), VTK, "{args:?}");
    }
    let param = write(&d, "s.hexex", &exact(&cube_param()));
    let before = std::fs::read_to_string(&param).unwrap();
    let out = brushfire(&["sanitize", s(&param), "-o", s(&param)]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert_eq!(std::fs::read_to_string(&param).unwrap(), before);
    let both = d.join("both.vtu");
    let out = brushfire(&["complex", s(&input), "-o", s(&both), "--json", s(&both)]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(!both.exists());
    // A run whose JSON cannot be written leaves -o as it was.
    let mc = write(&d, "mc.vtu", "old");
    let out = brushfire(&[
        "complex",
        s(&input),
        "-o",
        s(&mc),
        "--json",
        s(&d.join("no/such/dir.json")),
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", text(&out.stderr));
    assert_eq!(std::fs::read_to_string(&mc).unwrap(), "old");
    // A symbolic link is written through, and stays a link.
    #[cfg(unix)]
    {
        let target = write(&d, "target.vtu", "old");
        let link = d.join("link.vtu");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        let out = brushfire(&["complex", s(&input), "-o", s(&link)]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert!(std::fs::read_to_string(&target)
            .unwrap()
            .contains("UnstructuredGrid"));
        // A device is written to, not replaced: /dev/full refuses the bytes.
        if Path::new("/dev/full").exists() {
            let out = brushfire(&["complex", s(&input), "--json", "/dev/full"]);
            assert_eq!(out.status.code(), Some(3), "{}", text(&out.stderr));
            let kind = std::fs::metadata("/dev/full").unwrap().file_type();
            assert!(!kind.is_file(), "/dev/full is still a device");
        }
        let out = brushfire(&["complex", s(&input), "--json", "/dev/null"]);
        assert!(out.status.success(), "{}", text(&out.stderr));
    }
}

/// Class 8: output mistakes are usage errors naming the option, every
/// command checks its extensions, and messages are short and exact.
#[test]
fn output_mistakes_are_usage_errors_and_messages_are_exact() {
    let d = dir("usage");
    let input = write(&d, "cube.mesh", MEDIT);
    let param = write(&d, "cube.hexex", &exact(&cube_param()));
    let folder = format!("{}/", d.join("somedir").display());
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["complex", s(&input), "-o", "x.txt"], "-o"),
        (vec!["complex", s(&input), "-o", &folder], "-o"),
        (vec!["complex", s(&input), "--json", "x.vtu"], "--json"),
        (
            vec!["complex", s(&param), "--exploded", "0.3", "-o", "x.hexex"],
            "--exploded",
        ),
        (vec!["complex", s(&input), "-o", "x.hexex"], "-o"),
        (vec!["render", s(&input), "-o", "x.jpg"], "-o"),
        (vec!["view", s(&input), "-o", "x.png"], "-o"),
        (vec!["sanitize", s(&param), "-o", "x.vtu"], "-o"),
        (vec!["stats", s(&input), "--csv", "x.json"], "--csv"),
    ];
    for (args, option) in cases {
        let out = brushfire(&args);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.starts_with(&format!("error: {option} ")) || err.contains(option),
            "{args:?}: {err}"
        );
    }
    // Header errors on the header's own line; a byte-order mark is fine.
    for (name, content) in [("h.vtk", "# vtk DataFile v3\n"), ("h.ovm", "OVM BINARY\n")] {
        let file = write(&d, name, content);
        let (code, line) = refused(&brushfire(&["complex", s(&file)]), &file);
        assert_eq!(code, 4);
        assert!(line.contains(": line 1:"), "{line}");
    }
    for (name, content) in [("bom.mesh", MEDIT), ("bom.vtk", VTK), ("bom.ovm", OVM)] {
        let file = write(&d, name, &format!("\u{feff}{content}"));
        let out = brushfire(&["complex", s(&file)]);
        assert!(out.status.success(), "{name}: {}", text(&out.stderr));
    }
    // A long exact number in a message is abbreviated.
    let mut raw = cube_param();
    let wide = Rational::parse(&format!("-1/{}", "3".repeat(600))).unwrap();
    for x in raw.params[0].iter_mut().flatten() {
        *x = &*x * &wide;
    }
    let file = write(&d, "inverted.hexex", &exact(&raw));
    let (code, line) = refused(&brushfire(&["complex", s(&file), "--no-sanitize"]), &file);
    assert_eq!(code, 5, "{line}");
    assert!(line.contains("digits)"), "{line}");
}

/// Class 9 (and all): no input makes the binary panic; a panic would be one
/// line with exit 70 (see the unit test of `crash::guarded`).
#[test]
fn hostile_inputs_never_exit_101() {
    let d = dir("panic");
    let cube = cube_param();
    let param = exact(&cube);
    for (name, content) in [
        (
            "cap.mesh",
            MEDIT.replace("Vertices\n8", "Vertices\n18446744073709551615"),
        ),
        (
            "cap.vtk",
            VTK.replace("CELLS 1 9", "CELLS 18446744073709551615 9"),
        ),
        (
            "cap.ovm",
            OVM.replace("Edges\n12", "Edges\n18446744073709551615"),
        ),
        (
            "cap.hexex",
            param.replace(
                &format!("\n{}\n", cube.tets.len()),
                "\n18446744073709551615\n",
            ),
        ),
    ] {
        let file = write(&d, name, &content);
        for cmd in ["complex", "validate"] {
            let out = brushfire(&[cmd, s(&file)]);
            assert_ne!(
                out.status.code(),
                Some(101),
                "{cmd} {name}: {}",
                text(&out.stderr)
            );
            assert_ne!(
                out.status.code(),
                Some(70),
                "{cmd} {name}: {}",
                text(&out.stderr)
            );
        }
    }
}

//! `brushfire generate`: built-in models refined to about N hexes (or N
//! tets), written as files that read back to the same complexes as the
//! model in memory.

mod common;

use common::{brushfire, s, text};

use brushfire::{generate, run, Options};

/// Run `brushfire generate MODEL FLAG COUNT -o OUT`, which must succeed
/// and say `says`.
fn generate_says(model: &str, flag: &str, count: &str, out: &std::path::Path, says: &str) {
    let o = brushfire(&["generate", model, flag, count, "-o", s(out)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains(says), "{}", text(&o.stderr));
}

#[test]
fn generated_files_have_the_models_complexes() {
    let d = common::dir("generate", "complexes");
    for (model, file) in [
        ("bracket", "b.mesh"),
        ("wedges", "w.vtk"),
        ("torus", "t.mesh"),
    ] {
        let layout = generate::model(model).unwrap();
        let n = layout.refinement_for(3000);
        let out = d.join(file);
        let hexes = layout.hexes.len() * (n as usize).pow(3);
        generate_says(model, "--cells", "3000", &out, &format!("{hexes} hexes"));
        let options = Options {
            base_complex: true,
            ..Options::default()
        };
        let from_file = run(
            &brushfire::Input::read(&out, &Default::default()).unwrap(),
            &options,
        )
        .unwrap();
        let in_memory = run(&layout.input(n).unwrap(), &options).unwrap();
        assert_eq!(from_file.statistics().cells, hexes);
        assert_eq!(
            from_file.statistics().blocks,
            in_memory.statistics().blocks,
            "{model}"
        );
        assert_eq!(
            from_file.statistics().t_arcs,
            in_memory.statistics().t_arcs,
            "{model}"
        );
        assert_eq!(
            from_file.statistics().torus_splits,
            in_memory.statistics().torus_splits,
            "{model}"
        );
    }
}

#[test]
fn generated_parametrizations_have_the_hex_models_complexes() {
    let d = common::dir("generate", "tets");
    for model in ["bracket", "wedges", "torus"] {
        let layout = generate::model(model).unwrap();
        let n = layout.refinement_for_tets(5000);
        let out = d.join(format!("{model}.hexex"));
        let tets = 24 * layout.hexes.len() * (n as usize).pow(3);
        generate_says(model, "--tets", "5000", &out, &format!("{tets} tets"));
        let options = Options {
            base_complex: true,
            ..Options::default()
        };
        let input = brushfire::Input::read(&out, &Default::default()).unwrap();
        assert!(input.is_parametrization() && input.sanitized().is_none());
        let from_file = run(&input, &options).unwrap();
        let hexes = run(&layout.input(n).unwrap(), &options).unwrap();
        let (p, h) = (from_file.statistics(), hexes.statistics());
        assert_eq!(p.cells, tets, "{model}");
        assert_eq!(
            p.tets_after_trace,
            Some(tets),
            "{model}: walls on hex faces"
        );
        // The raw complex depends on the tie order (the hex pipeline tries
        // three ignition orders); the base complex and the reductions agree.
        let counts = |b: &brushfire::stats::BlockCounts| (b.bc, b.bc_reduced, b.mc_plus, b.mc);
        assert_eq!(counts(&p.blocks), counts(&h.blocks), "{model}");
    }
}

#[test]
fn the_bytes_do_not_depend_on_the_thread_count() {
    let d = common::dir("generate", "threads");
    for (model, size, count, ext) in [
        ("wedges", "--cells", "150000", "mesh"),
        ("torus", "--tets", "20000", "hexex"),
    ] {
        let (one, two) = (d.join(format!("one.{ext}")), d.join(format!("two.{ext}")));
        for (threads, out) in [("1", &one), ("2", &two)] {
            let o = brushfire(&[
                "--threads",
                threads,
                "generate",
                model,
                size,
                count,
                "-o",
                s(out),
            ]);
            assert!(o.status.success(), "{}", text(&o.stderr));
        }
        assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&two).unwrap());
    }
}

#[test]
fn bad_requests_are_usage_errors_and_write_nothing() {
    let d = common::dir("generate", "refused");
    let cases: [(&[&str], &str); 6] = [
        (&["teapot", "-o", "x.mesh"], "unknown model"),
        (&["cube", "-o", "x.vtu"], "must end in .mesh, .vtk"),
        (
            &["cube", "--tets", "100", "-o", "x.mesh"],
            "must end in .hexex",
        ),
        (
            &["cube", "--tets", "9", "--cells", "9", "-o", "x.hexex"],
            "--cells",
        ),
        (&["cube", "--cells", "0", "-o", "x.mesh"], "--cells"),
        (&["cube", "-o", "sub/"], "is a folder"),
    ];
    std::fs::create_dir_all(d.join("sub")).unwrap();
    for (args, says) in cases {
        let mut all = vec!["generate"];
        all.extend_from_slice(args);
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_brushfire"))
            .args(&all)
            .current_dir(&d)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o.stderr));
        assert!(
            text(&o.stderr).contains(says),
            "{args:?}: {}",
            text(&o.stderr)
        );
    }
    let left: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, vec![std::ffi::OsString::from("sub")]);
}

//! The same input gives the same bytes: run twice, and on one thread and on
//! two (every complex written, its hex meshes too, statistics without their
//! times).

use brushfire::{
    generate, run, write_to, Effort, Format, HexMeshOptions, Input, Options, Outputs, ReadOptions,
    Sizing, WriteOptions,
};

/// Everything a run produces that must not depend on timing: the
/// statistics' JSON (times and memory left out) and every complex as `.vtu`
/// (and `.hexex` for a parametrization); and the hex meshes of the MC⁺ at
/// scale 1 and at the coarsest, written (with the integer-grid map for a
/// parametrization).
fn outputs(input: &Input) -> Vec<Vec<u8>> {
    let mut out = complexes(input);
    let options = Options {
        split_self_adjacent: true,
        ..Options::default()
    };
    let c = run(input, &options).unwrap();
    let dir = std::env::temp_dir().join(format!(
        "brushfire-determinism-{}-{:?}",
        std::process::id(),
        std::thread::current().id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    for sizing in [HexMeshOptions::default().sizing, Sizing::Coarsest] {
        let made = c
            .hex_mesh(&HexMeshOptions {
                sizing,
                smooth: 2,
                igm: input.is_parametrization(),
                ..HexMeshOptions::default()
            })
            .unwrap();
        let (mesh, igm) = (dir.join("h.vtu"), dir.join("h.hexex"));
        let mut files = Outputs::new();
        files.hex_mesh(&made.mesh, &mesh).unwrap();
        if input.is_parametrization() {
            files
                .integer_grid_map(&made, &igm, &WriteOptions::default())
                .unwrap();
        }
        files.write().unwrap();
        out.push(std::fs::read(&mesh).unwrap());
        if input.is_parametrization() {
            out.push(std::fs::read(&igm).unwrap());
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
    out
}

/// The statistics and every complex, as bytes.
fn complexes(input: &Input) -> Vec<Vec<u8>> {
    complexes_at(input, Effort::Default)
}

/// The statistics and every complex at `effort`, as bytes.
fn complexes_at(input: &Input, effort: Effort) -> Vec<Vec<u8>> {
    let options = Options {
        base_complex: true,
        effort,
        ..Options::default()
    };
    complexes_with(input, &options)
}

/// The statistics and every complex with `options`, as bytes.
fn complexes_with(input: &Input, options: &Options) -> Vec<Vec<u8>> {
    let c = run(input, options).unwrap();
    let mut s = c.statistics().clone();
    s.seconds = Default::default();
    s.peak_rss_bytes = None;
    let mut out = vec![s.to_json().into_bytes()];
    for complex in c.iter() {
        let mut formats = vec![Format::Vtu];
        if input.is_parametrization() {
            formats.push(Format::Hexex);
        }
        for format in formats {
            let mut bytes = Vec::new();
            write_to(&complex, format, &WriteOptions::default(), &mut bytes).unwrap();
            out.push(bytes);
        }
    }
    out
}

fn on_threads(n: usize, input: &Input) -> Vec<Vec<u8>> {
    on_pool(n, || outputs(input))
}

/// `f` run on a pool of `n` threads.
fn on_pool<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> T {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap();
    pool.install(f)
}

fn inputs() -> Vec<Input> {
    let shipped = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
    vec![
        generate::bracket().input(2).unwrap(),
        generate::torus(12, 1).input(2).unwrap(),
        Input::read(shipped, &ReadOptions::default()).unwrap(),
    ]
}

#[test]
fn the_same_input_gives_the_same_bytes() {
    for input in inputs() {
        assert!(
            outputs(&input) == outputs(&input),
            "{}: two runs differ",
            input.name()
        );
    }
}

#[test]
fn one_thread_and_two_give_the_same_bytes() {
    for input in inputs() {
        let (one, two) = (on_threads(1, &input), on_threads(2, &input));
        assert_eq!(one.len(), two.len());
        for (i, (a, b)) in one.iter().zip(&two).enumerate() {
            assert!(
                a == b,
                "{}: output {i} differs between 1 and 2 threads",
                input.name()
            );
        }
    }
}

/// The best effort's extra fires and tie orders run on any number of
/// threads and keep the first best: the same bytes on one thread and two.
#[test]
fn the_best_effort_gives_the_same_bytes_on_one_thread_and_two() {
    for input in inputs() {
        let on = |n: usize| on_pool(n, || complexes_at(&input, Effort::Best));
        assert!(on(1) == on(2), "{}: threads change the bytes", input.name());
    }
}

/// Sparse serial construction, on both kinds of input: the same bytes on
/// one thread and two.
#[test]
fn sparse_serial_gives_the_same_bytes_on_one_thread_and_two() {
    let options = Options {
        serial: true,
        ..Options::default()
    };
    let mut all = inputs();
    let tets = generate::bracket().parametrization(1).unwrap();
    all.push(Input::from_parametrization(tets, &ReadOptions::default()).unwrap());
    for input in all {
        let on = |n: usize| on_pool(n, || complexes_with(&input, &options));
        assert!(on(1) == on(2), "{}: threads change the bytes", input.name());
    }
}

/// Inputs large enough that the fires run side by side and discovery and
/// validation split their passes over cells, facets and edges into several
/// parallel chunks (16K elements each): the same bytes on one, two and
/// three threads. The torus model has its tori cut first.
#[test]
fn chunked_passes_give_the_same_bytes_on_any_thread_count() {
    let inputs = [
        generate::bracket().input(8).unwrap(),
        generate::torus(12, 1).input(12).unwrap(),
    ];
    for input in inputs {
        assert!(input.cell_count() > 16_384, "{}: too small", input.name());
        let on = |n: usize| on_pool(n, || complexes(&input));
        let one = on(1);
        assert!(one == on(2), "{}: 1 and 2 threads differ", input.name());
        assert!(one == on(3), "{}: 1 and 3 threads differ", input.name());
    }
}

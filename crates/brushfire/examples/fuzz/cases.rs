//! The mutation fuzzer shared by `tests/fuzz.rs` (a few thousand runs) and
//! `examples/fuzz` (as long as asked): seeded mutations of small valid
//! inputs of every format, each run through `analysis::analyze` and judged.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use brushfire::analysis::{analyze, is_param};
use brushfire::generate::{self, Layout};
use brushfire::hex::HEX_FACES;
use brushfire::io::hexex::Numbers;
use brushfire::io::write::write_complex;
use brushfire::param::input::Sanitize;
use brushfire::pipeline::Options;
use brushfire::Error;

/// A small deterministic generator (SplitMix64): the same seed gives the
/// same mutations on every machine.
pub struct Rng(u64);

impl Rng {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A number below `n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// A valid input: its file name (whose extension picks the reader) and text.
pub struct Seed {
    /// File name.
    pub name: String,
    /// Content.
    pub text: String,
}

/// An OVM text of a layout's hexes (there is no OVM writer in the library).
fn ovm_text(layout: &Layout, n: u32) -> String {
    use std::collections::HashMap;
    let raw = layout.refine(n);
    let mut edges: Vec<[u32; 2]> = Vec::new();
    let mut edge_of: HashMap<[u32; 2], usize> = HashMap::new();
    let mut faces: Vec<Vec<usize>> = Vec::new();
    let mut face_of: HashMap<[u32; 4], (usize, [u32; 4])> = HashMap::new();
    let mut cells = Vec::new();
    for hex in &raw.hexes {
        let mut halves = Vec::new();
        for f in HEX_FACES {
            let cycle = f.map(|i| hex[i]);
            let mut key = cycle;
            key.sort_unstable();
            if let Some(&(id, first)) = face_of.get(&key) {
                halves.push(2 * id + usize::from(first != cycle));
                continue;
            }
            let mut half_edges = Vec::new();
            for k in 0..4 {
                let (a, b) = (cycle[k], cycle[(k + 1) % 4]);
                let e = *edge_of.entry([a.min(b), a.max(b)]).or_insert_with(|| {
                    edges.push([a, b]);
                    edges.len() - 1
                });
                half_edges.push(2 * e + usize::from(edges[e] != [a, b]));
            }
            face_of.insert(key, (faces.len(), cycle));
            halves.push(2 * faces.len());
            faces.push(half_edges);
        }
        cells.push(halves);
    }
    let mut s = format!("OVM ASCII\nVertices\n{}\n", raw.positions.len());
    for p in &raw.positions {
        s += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    s += &format!("Edges\n{}\n", edges.len());
    for [a, b] in &edges {
        s += &format!("{a} {b}\n");
    }
    let list = |items: &[usize]| {
        let t: Vec<String> = items.iter().map(usize::to_string).collect();
        format!("{} {}\n", items.len(), t.join(" "))
    };
    s += &format!("Faces\n{}\n", faces.len());
    for f in &faces {
        s += &list(f);
    }
    s += &format!("Polyhedra\n{}\n", cells.len());
    for c in &cells {
        s += &list(c);
    }
    s
}

/// The valid inputs mutations start from: small hex meshes as `.mesh`,
/// `.vtk` and `.ovm`, and parametrizations as `.hexex` (exact, as noisy
/// doubles, and with a stored wall list).
pub fn seeds(dir: &Path) -> Vec<Seed> {
    let mut out = Vec::new();
    let layouts = [
        (generate::cube(), 2),
        (generate::staircase(), 1),
        (generate::wedges(5, 1), 1),
        (generate::torus(4, 1), 1),
    ];
    for (layout, n) in &layouts {
        let mesh = layout.hex_mesh(*n).expect("generated meshes are valid");
        let c = brushfire::hex::run(&mesh, &Options::default()).expect("generated meshes run");
        for ext in ["mesh", "vtk"] {
            let path = dir.join(format!("seed-{}.{ext}", layout.name));
            write_complex(&mesh, &c.mc, &path).expect("written");
            out.push(Seed {
                name: format!("{}.{ext}", layout.name),
                text: std::fs::read_to_string(&path).expect("read back"),
            });
        }
        out.push(Seed {
            name: format!("{}.ovm", layout.name),
            text: ovm_text(layout, *n),
        });
    }
    for (layout, n) in [(generate::cube(), 1), (generate::wedges(5, 1), 1)] {
        let mesh = layout.hex_mesh(n).expect("valid");
        let raw = generate::tetrahedralize(&mesh, PathBuf::from("p.hexex"));
        out.push(Seed {
            name: format!("{}.hexex", layout.name),
            text: raw.render(Numbers::Exact),
        });
        let noisy = generate::perturbed(&raw, 1e-9, 7);
        out.push(Seed {
            name: format!("{}-noisy.hexex", layout.name),
            text: noisy.render(Numbers::Float),
        });
        // With a feature list: a vertex, an edge and a face of the first tet.
        let t = raw.tets[0];
        out.push(Seed {
            name: format!("{}-features.hexex", layout.name),
            text: format!(
                "{}1 1 1\n{}\n{} {}\n{} {} {}\n",
                raw.render(Numbers::Exact),
                t[3],
                t[0],
                t[1],
                t[0],
                t[1],
                t[2]
            ),
        });
        // The MC with its walls, for --input-walls.
        let path = dir.join(format!("seed-{}.hexex", layout.name));
        std::fs::write(&path, raw.render(Numbers::Exact)).expect("written");
        let a = analyze(&path, &Options::default()).expect("a valid parametrization");
        let walls = dir.join(format!("seed-{}.mc.hexex", layout.name));
        a.write(brushfire::analysis::Which::Mc, &walls, Numbers::Exact)
            .expect("written");
        out.push(Seed {
            name: format!("{}-walls.hexex", layout.name),
            text: std::fs::read_to_string(&walls).expect("read back"),
        });
    }
    out
}

/// Numbers that break careless readers.
const EXTREMES: &[&str] = &[
    "0",
    "-1",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "1e400",
    "1e999999",
    "1e-110",
    "18446744073709551615",
    "18446744073709551616",
    "4294967295",
    "4294967296",
    "9223372036854775807",
    "-9223372036854775808",
    "4611686018427387904",
    "nan",
    "inf",
    "-0",
    "1/0",
    "0/0",
    "1/3",
    "-7/3",
    "0.1",
    "1.5e-3",
    "3e",
];

/// Huge counts for the places that announce how many elements follow.
const HUGE: &[&str] = &[
    "1000000000000",
    "18446744073709551615",
    "4611686018427387904",
    "9223372036854775808",
    "4294967296",
    "2147483648",
];

/// A byte offset in `text` at a character boundary.
fn boundary(text: &str, at: usize) -> usize {
    let mut i = at.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// The byte ranges of the number-like tokens of `text`.
fn number_tokens(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i].is_ascii_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        let t = &text[start..i];
        if t.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '.') {
            out.push((start, i));
        }
    }
    out
}

/// One mutation of `text`.
fn mutate_once(text: &str, rng: &mut Rng) -> String {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let numbers = || number_tokens(text);
    let replace =
        |(a, b): (usize, usize), with: &str| format!("{}{with}{}", &text[..a], &text[b..]);
    match rng.below(10) {
        0 => text[..boundary(text, rng.below(text.len() + 1))].to_string(),
        1 if !lines.is_empty() => {
            let k = rng.below(lines.len());
            lines
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != k)
                .map(|(_, l)| *l)
                .collect()
        }
        2 if !lines.is_empty() => {
            let k = rng.below(lines.len());
            let mut out: Vec<&str> = lines.clone();
            out.insert(k, lines[k]);
            out.concat()
        }
        3 if lines.len() > 1 => {
            let (i, j) = (rng.below(lines.len()), rng.below(lines.len()));
            let mut out = lines.clone();
            out.swap(i, j);
            out.concat()
        }
        4 => match numbers() {
            n if n.is_empty() => text.to_string(),
            n => replace(*rng.pick(&n), *rng.pick(EXTREMES)),
        },
        5 => match numbers() {
            // Counts stand early on their lines: prefer the first tokens.
            n if n.is_empty() => text.to_string(),
            n => {
                let k = rng.below(n.len()).min(rng.below(n.len()));
                replace(n[k], *rng.pick(HUGE))
            }
        },
        6 => match numbers() {
            // A small integer, often a valid index elsewhere.
            n if n.is_empty() => text.to_string(),
            n => replace(*rng.pick(&n), &rng.below(40).to_string()),
        },
        7 => {
            let at = boundary(text, rng.below(text.len() + 1));
            let junk: String = (0..1 + rng.below(12))
                .map(|_| {
                    *rng.pick(&[
                        'x', '#', '/', '.', 'e', '-', ' ', '\n', '\r', '\u{feff}', 'é', '\0', '7',
                    ])
                })
                .collect();
            format!("{}{junk}{}", &text[..at], &text[at..])
        }
        8 => match numbers() {
            // A number nudged a little: nearly seamless parameters, nearly
            // equal coordinates.
            n if n.is_empty() => text.to_string(),
            n => {
                let (a, b) = *rng.pick(&n);
                let t = &text[a..b];
                let nudged = if t.contains(['.', 'e', '/']) {
                    format!("{t}1")
                } else {
                    format!("{t}.000001")
                };
                replace((a, b), &nudged)
            }
        },
        _ => {
            // Two numbers swapped.
            let n = numbers();
            if n.len() < 2 {
                return text.to_string();
            }
            let (mut a, mut b) = (*rng.pick(&n), *rng.pick(&n));
            if a.0 > b.0 {
                std::mem::swap(&mut a, &mut b);
            }
            if a == b {
                return text.to_string();
            }
            format!(
                "{}{}{}{}{}",
                &text[..a.0],
                &text[b.0..b.1],
                &text[a.1..b.0],
                &text[a.0..a.1],
                &text[b.1..]
            )
        }
    }
}

/// One to three mutations of `text`.
pub fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut t = text.to_string();
    for _ in 0..1 + rng.below(3) {
        t = mutate_once(&t, rng);
    }
    t
}

/// How a run ended, when it ended badly.
#[derive(Debug)]
pub enum Bad {
    /// A panic, with its message.
    Panic(String),
    /// An internal error or an I/O error: bad input must be an input error.
    Error(String),
    /// Longer than allowed.
    Slow(Duration),
}

impl std::fmt::Display for Bad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Bad::Panic(m) => write!(f, "panic: {m}"),
            Bad::Error(m) => write!(f, "{m}"),
            Bad::Slow(t) => write!(f, "ran {:.3} s", t.as_secs_f64()),
        }
    }
}

/// Run one input through the library's read-and-run entry point and judge
/// it: success (`true`), or a typed input error or limit (`false`), within
/// `limit`.
pub fn judge(path: &Path, options: &Options, limit: Duration) -> Result<bool, Bad> {
    let start = Instant::now();
    let outcome = std::panic::catch_unwind(|| analyze(path, options));
    let took = start.elapsed();
    match outcome {
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            return Err(Bad::Panic(msg));
        }
        Ok(Err(e @ (Error::Internal(_) | Error::Io { .. }))) => {
            return Err(Bad::Error(e.to_string()))
        }
        Ok(r) if took <= limit => Ok(r.is_ok()),
        Ok(_) => Err(Bad::Slow(took)),
    }
}

/// The options of a run on `name`: now and then stored walls, forced or
/// refused sanitization; a small tet limit keeps runs short.
pub fn options_for(name: &str, rng: &mut Rng) -> Options {
    let mut o = Options {
        base_complex: rng.below(3) == 0,
        max_tets: 20_000,
        ..Options::default()
    };
    if is_param(Path::new(name)) {
        o.input_walls = name.contains("walls") && rng.below(2) == 0;
        o.sanitize = *rng.pick(&[
            Sanitize::Auto,
            Sanitize::Auto,
            Sanitize::Always,
            Sanitize::Never,
        ]);
    }
    o
}

/// What a fuzzing session saw.
#[derive(Debug, Default)]
pub struct Tally {
    /// Runs made.
    pub runs: usize,
    /// Runs that succeeded.
    pub ok: usize,
    /// Runs refused with a typed input error or a limit.
    pub refused: usize,
    /// The slowest run.
    pub slowest: Duration,
    /// Bad runs: the seed's name, the run's number, what went wrong, and
    /// where its input was kept.
    pub bad: Vec<(String, u64, Bad, PathBuf)>,
}

/// Fuzz `runs` cases (or until `until`), starting from `seed`, in `dir`.
pub fn fuzz(dir: &Path, seed: u64, runs: u64, until: Option<Instant>, limit: Duration) -> Tally {
    let seeds = seeds(dir);
    let mut tally = Tally::default();
    for k in 0..runs {
        if until.is_some_and(|t| Instant::now() > t) {
            break;
        }
        let mut rng = Rng::new(seed ^ k.wrapping_mul(0x2545_f491_4f6c_dd1d));
        let s = &seeds[rng.below(seeds.len())];
        let text = mutate(&s.text, &mut rng);
        let path = dir.join(format!("case-{k}-{}", s.name));
        std::fs::write(&path, &text).expect("a case file");
        let options = options_for(&s.name, &mut rng);
        let start = Instant::now();
        let verdict = judge(&path, &options, limit);
        tally.slowest = tally.slowest.max(start.elapsed());
        tally.runs += 1;
        match verdict {
            Ok(ok) => {
                let _ = std::fs::remove_file(&path);
                if ok {
                    tally.ok += 1;
                } else {
                    tally.refused += 1;
                }
            }
            Err(bad) => tally.bad.push((s.name.clone(), k, bad, path)),
        }
    }
    tally
}

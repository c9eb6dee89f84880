//! The mutation fuzzer shared by `tests/fuzz.rs` (a few thousand runs) and
//! `examples/fuzz` (as long as asked): seeded mutations of small valid
//! inputs of every format, each read and run through the library's front
//! door (`Input::read`, then `run`) and judged.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use brushfire::generate::{self, Layout};
use brushfire::{run, write, Error, Input, Options, ReadOptions, Sanitize, WriteOptions};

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

/// The six faces of a hex in VTK corner order, each a corner cycle turning
/// outward: by the rule of that order (corner `k` at `x = 1` for `k % 4` in
/// 1, 2, at `y = 1` for `k % 4` in 2, 3, at `z = 1` for `k >= 4`).
fn hex_faces() -> [[usize; 4]; 6] {
    let corner = |k: usize| {
        [
            (k % 4 == 1 || k % 4 == 2) as i32,
            (k % 4 >= 2) as i32,
            (k / 4) as i32,
        ]
    };
    std::array::from_fn(|f| {
        let (axis, side) = (f / 2, (f % 2) as i32);
        let mut on: Vec<usize> = (0..8).filter(|&k| corner(k)[axis] == side).collect();
        // Around the face: sort by angle about its centre in the other two axes.
        let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
        let quadrant = |k: usize| match (corner(k)[a], corner(k)[b]) {
            (0, 0) => 0,
            (1, 0) => 1,
            (1, 1) => 2,
            _ => 3,
        };
        on.sort_by_key(|&k| quadrant(k));
        // (a, b, axis) is right-handed: this cycle turns towards +axis.
        if side == 0 {
            on.reverse();
        }
        [on[0], on[1], on[2], on[3]]
    })
}

/// An OVM text of a layout's coarse hexes (OVM has no writer in the
/// library's front door).
fn ovm_text(layout: &Layout) -> String {
    use std::collections::HashMap;
    let mut edges: Vec<[u32; 2]> = Vec::new();
    let mut edge_of: HashMap<[u32; 2], usize> = HashMap::new();
    let mut faces: Vec<Vec<usize>> = Vec::new();
    let mut face_of: HashMap<[u32; 4], (usize, [u32; 4])> = HashMap::new();
    let mut cells = Vec::new();
    for hex in &layout.hexes {
        let mut halves = Vec::new();
        for f in hex_faces() {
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
    let mut s = format!("OVM ASCII\nVertices\n{}\n", layout.vertices.len());
    for p in &layout.vertices {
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
        let input = layout.input(*n).expect("generated meshes are valid");
        let c = run(&input, &Options::default()).expect("generated meshes run");
        for ext in ["mesh", "vtk"] {
            let path = dir.join(format!("seed-{}.{ext}", layout.name));
            write(&c.mc(), &path, &WriteOptions::default()).expect("written");
            out.push(Seed {
                name: format!("{}.{ext}", layout.name),
                text: std::fs::read_to_string(&path).expect("read back"),
            });
        }
        out.push(Seed {
            name: format!("{}.ovm", layout.name),
            text: ovm_text(layout),
        });
    }
    for (layout, n) in [(generate::cube(), 1), (generate::wedges(5, 1), 1)] {
        let raw = layout.parametrization(n).expect("valid");
        let exact = raw.to_hexex(&WriteOptions::default());
        out.push(Seed {
            name: format!("{}.hexex", layout.name),
            text: exact.clone(),
        });
        let noisy = generate::perturbed(&raw, 1e-9, 7);
        let float = WriteOptions {
            float: true,
            ..WriteOptions::default()
        };
        out.push(Seed {
            name: format!("{}-noisy.hexex", layout.name),
            text: noisy.to_hexex(&float),
        });
        // With a feature list: a vertex, an edge and a face of the first tet.
        let t = raw.tets[0];
        out.push(Seed {
            name: format!("{}-features.hexex", layout.name),
            text: format!(
                "{}1 1 1\n{}\n{} {}\n{} {} {}\n",
                exact, t[3], t[0], t[1], t[0], t[1], t[2]
            ),
        });
        // The MC with its walls, for --input-walls.
        let path = dir.join(format!("seed-{}.hexex", layout.name));
        std::fs::write(&path, &exact).expect("written");
        let input = Input::read(&path, &ReadOptions::default()).expect("a valid parametrization");
        let c = run(&input, &Options::default()).expect("it runs");
        let walls = dir.join(format!("seed-{}.mc.hexex", layout.name));
        write(&c.mc(), &walls, &WriteOptions::default()).expect("written");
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
            n => {
                let at = *rng.pick(&n);
                let with = *rng.pick(EXTREMES);
                replace(at, with)
            }
        },
        5 => match numbers() {
            // Counts stand early on their lines: prefer the first tokens.
            n if n.is_empty() => text.to_string(),
            n => {
                let k = rng.below(n.len()).min(rng.below(n.len()));
                let with = *rng.pick(HUGE);
                replace(n[k], with)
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

/// Read and run one input through the library's front door and judge it:
/// success (`true`), or a typed input error or limit (`false`), within
/// `limit`.
pub fn judge(
    path: &Path,
    (options, read): &(Options, ReadOptions),
    limit: Duration,
) -> Result<bool, Bad> {
    let start = Instant::now();
    let outcome =
        std::panic::catch_unwind(|| Input::read(path, read).and_then(|i| run(&i, options)));
    let took = start.elapsed();
    match outcome {
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            Err(Bad::Panic(msg))
        }
        Ok(Err(e @ (Error::Internal(_) | Error::Io { .. }))) => Err(Bad::Error(e.to_string())),
        Ok(r) if took <= limit => Ok(r.is_ok()),
        Ok(_) => Err(Bad::Slow(took)),
    }
}

/// The options of a run on `name` and of reading it: now and then stored
/// walls, forced or refused sanitization; a small tet limit keeps runs short.
pub fn options_for(name: &str, rng: &mut Rng) -> (Options, ReadOptions) {
    let mut o = Options {
        base_complex: rng.below(3) == 0,
        max_tets: 20_000,
        ..Options::default()
    };
    let mut read = ReadOptions::default();
    if name.ends_with(".hexex") {
        o.input_walls = name.contains("walls") && rng.below(2) == 0;
        read.sanitize = *rng.pick(&[
            Sanitize::Auto,
            Sanitize::Auto,
            Sanitize::Always,
            Sanitize::Never,
        ]);
    }
    (o, read)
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

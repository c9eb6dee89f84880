//! `.hexex`: a tet mesh with a per-tet parametrization (libHexEx format, as
//! extended by MC3D with a wall list and a feature list).
//!
//! `NV`, NV lines `x y z`; `NT`, NT lines of 4 vertex indices and 12
//! parameters (u v w per corner, in corner order); optionally `NW` and NW
//! lines `a b c dist` (wall triangles); optionally `FV FE FF` and the feature
//! vertex, edge and face lists. Parameters are read exactly: integers,
//! decimals (with exponents) and fractions `n/d`. The optional sections are
//! told apart by how many tokens are left.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::lexer::Lexer;
use crate::error::{InputError, InputErrorKind, Location};
use crate::exact::{ParseError, Rational};

/// Feature constraints: vertices, edges and faces that must stay in the complex.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Features {
    /// Feature vertices.
    pub vertices: Vec<u32>,
    /// Feature edges.
    pub edges: Vec<[u32; 2]>,
    /// Feature faces.
    pub faces: Vec<[u32; 3]>,
}

/// A tet mesh with its parametrization, as read.
#[derive(Clone, Debug, Default)]
pub struct RawParamMesh {
    /// The file (for messages).
    pub(crate) path: PathBuf,
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Tets as 0-based vertex indices.
    pub tets: Vec<[u32; 4]>,
    /// Per tet, the parameters of its four corners.
    pub params: Vec<[[Rational; 3]; 4]>,
    /// Per tet, the line it was read from.
    pub(crate) tet_lines: Vec<usize>,
    /// The wall triangles with their distances, when the file has them.
    pub(crate) walls: Option<Vec<([u32; 3], Rational)>>,
    /// The feature lists, when the file has them.
    pub(crate) features: Option<Features>,
}

impl RawParamMesh {
    /// The `.hexex` text of this mesh, with its walls and features.
    pub(crate) fn render(&self, numbers: Numbers) -> String {
        render(
            &self.positions,
            &self.tets,
            &self.params,
            self.walls.as_deref(),
            self.features.as_ref(),
            numbers,
        )
    }

    /// The location of tet `t` for messages: its line, when known.
    pub(crate) fn tet_location(&self, t: usize) -> Location {
        match self.tet_lines.get(t) {
            Some(&l) => Location::Line(l),
            None => Location::Element {
                kind: "tet",
                index: t,
            },
        }
    }
}

/// The exact value of number token `t` at `line`, or why it is refused.
fn number(file: &Path, line: usize, t: &str, what: &str) -> Result<Rational, InputError> {
    Rational::parse(t).map_err(|e| {
        let kind = match e {
            ParseError::NotANumber => InputErrorKind::Syntax {
                expected: what.into(),
                found: t.into(),
            },
            ParseError::TooLarge { digits } => InputErrorKind::TooLarge {
                what: what.into(),
                digits,
            },
        };
        InputError::new(file, Location::Line(line), kind)
    })
}

/// A coordinate: any number token, as the nearest `f64` (which must be finite).
fn coordinate(lx: &mut Lexer) -> Result<f64, InputError> {
    let what = "a vertex coordinate";
    let t = lx.expect_token(what)?;
    if let Some(x) = super::lexer::float(t) {
        return Ok(x);
    }
    let x = number(lx.file(), lx.line(), t, what)?.to_f64();
    if !x.is_finite() {
        return Err(lx.syntax("a vertex coordinate within the range of doubles", t));
    }
    Ok(x)
}

/// Parse a `.hexex` file's text.
///
/// The parameters, most of the work, are parsed in parallel chunks once the
/// file's structure has been read; a file with anything wrong is read again
/// in order by [`parse_in_order`], so that the error reported is the first
/// one in the file, whatever the thread count.
pub fn parse(text: &str, path: &Path) -> Result<RawParamMesh, InputError> {
    match parse_parallel(text, path) {
        Some(m) => Ok(m),
        None => parse_in_order(text, path),
    }
}

/// Parameter tokens per tet.
const TET_PARAMETERS: usize = 12;

/// The fewest tet lines a parallel chunk takes: each holds twelve exact
/// numbers, some 2 K instructions to read (see [`crate::par`]).
const MIN_TET_LINES_PER_CHUNK: usize = crate::par::min_len(2_000);

/// Tet lines per parallel chunk for `nt` tets: two chunks a thread (at
/// least [`MIN_TET_LINES_PER_CHUNK`] lines), since each chunk reads a wide
/// token it has not seen again ([`Seen`]), and the fewer the chunks, the
/// fewer times. Only the work depends on the thread count, not the values.
fn tet_lines_per_chunk(nt: usize) -> usize {
    nt.div_ceil(2 * rayon::current_num_threads())
        .max(MIN_TET_LINES_PER_CHUNK)
}

/// A vertex line's coordinates, as [`coordinate`] reads them; `None` for
/// anything it would refuse.
fn vertex_line(t: &[&str]) -> Option<[f64; 3]> {
    let mut p = [0.0; 3];
    for (x, t) in p.iter_mut().zip(t) {
        *x = super::lexer::float(t)
            .or_else(|| Some(Rational::parse(t).ok()?.to_f64()).filter(|x| x.is_finite()))?;
    }
    Some(p)
}

/// The numbers a chunk of tet lines has read, by their tokens: a solver
/// writes a vertex's parameters again in every tet that shares its chart,
/// and a wide one takes a big-integer reduction to read (a clone of it
/// shares its digits).
type Seen<'a> = rustc_hash::FxHashMap<&'a str, Rational>;

/// The shortest token [`tet_line`] looks up in [`Seen`] (shorter ones read
/// faster than they hash).
const SEEN_MIN_LEN: usize = 12;

/// A tet line's vertex indices (below `nv`) and parameters; `None` for
/// anything [`parse_in_order`] would refuse.
fn tet_line<'a>(
    seen: &mut Seen<'a>,
    t: &[&'a str],
    nv: usize,
) -> Option<([u32; 4], [[Rational; 3]; 4])> {
    let mut tet = [0u32; 4];
    for (v, t) in tet.iter_mut().zip(t) {
        *v = super::lexer::index(t, 0, nv)?;
    }
    let mut p: [[Rational; 3]; 4] = Default::default();
    for (x, &t) in p.iter_mut().flatten().zip(&t[4..]) {
        *x = if let &[d @ b'0'..=b'9'] = t.as_bytes() {
            // One digit, the commonest token of files quantized to integers.
            Rational::from_int(i64::from(d - b'0'))
        } else if t.len() < SEEN_MIN_LEN {
            Rational::parse(t).ok()?
        } else if let Some(value) = seen.get(t) {
            value.clone()
        } else {
            let value = Rational::parse(t).ok()?;
            seen.insert(t, value.clone());
            value
        };
    }
    Some((tet, p))
}

/// [`parse`] for a well-formed file: with a vertex or a tet per line, the
/// lines in parallel chunks; otherwise the structure in order, the start of
/// each tet's parameters kept as a byte offset, then the parameters in
/// parallel. `None` at anything unexpected (an error, a comment among the
/// parameters, a file too large for `u32` offsets).
fn parse_parallel(text: &str, path: &Path) -> Option<RawParamMesh> {
    u32::try_from(text.len()).ok()?;
    let mut lx = Lexer::new(text, path, Some(b'#'));
    let mut m = RawParamMesh {
        path: path.to_path_buf(),
        ..RawParamMesh::default()
    };
    let nv = lx.expect_count("").ok()?;
    if let Some(positions) = lx.parallel_lines(nv, 3, vertex_line) {
        m.positions = positions;
    } else {
        read_positions(&mut lx, nv, &mut m)?;
    }
    let nt = lx.expect_count("").ok()?;
    let first = lx.line() + 1;
    let per_line = 4 + TET_PARAMETERS;
    if let Some(rows) = lx.parallel_lines_in(nt, per_line, tet_lines_per_chunk(nt), |seen, t| {
        tet_line(seen, t, nv)
    }) {
        (m.tets, m.params) = rows.into_iter().unzip();
        m.tet_lines = (first..first + nt).collect();
    } else {
        read_tets(text, &mut lx, nv, nt, &mut m)?;
    }
    let mut rest: Vec<(&str, usize)> = Vec::new();
    while let Some(t) = lx.next_token() {
        rest.push((t, lx.line()));
    }
    read_tail(&rest, nv, &mut m, &lx).ok()?;
    Some(m)
}

/// The vertex positions token by token, for [`parse_parallel`].
fn read_positions(lx: &mut Lexer, nv: usize, m: &mut RawParamMesh) -> Option<()> {
    m.positions.reserve(lx.capacity(nv, 6));
    for _ in 0..nv {
        let mut p = [0.0; 3];
        for x in &mut p {
            *x = coordinate(lx).ok()?;
        }
        m.positions.push(p);
    }
    Some(())
}

/// The tets token by token with their parameters in parallel, for
/// [`parse_parallel`].
fn read_tets(text: &str, lx: &mut Lexer, nv: usize, nt: usize, m: &mut RawParamMesh) -> Option<()> {
    use rayon::prelude::*;
    let room = lx.capacity(nt, 32);
    m.tets.reserve(room);
    m.tet_lines.reserve(room);
    let mut starts: Vec<u32> = Vec::with_capacity(room);
    for _ in 0..nt {
        let mut tet = [0u32; 4];
        for v in &mut tet {
            *v = lx.expect_index("", 0, nv).ok()?;
        }
        m.tet_lines.push(lx.line());
        let first = lx.expect_token("").ok()?;
        starts.push((first.as_ptr() as usize - text.as_ptr() as usize) as u32);
        for _ in 1..TET_PARAMETERS {
            lx.expect_token("").ok()?;
        }
        m.tets.push(tet);
    }
    m.params = starts
        .par_iter()
        .with_min_len(MIN_TET_LINES_PER_CHUNK)
        .map(|&start| {
            let mut tokens = text[start as usize..].split_ascii_whitespace();
            let mut p: [[Rational; 3]; 4] = Default::default();
            for x in p.iter_mut().flatten() {
                let t = tokens.next()?;
                if t.starts_with('#') {
                    return None;
                }
                *x = Rational::parse(t).ok()?;
            }
            Some(p)
        })
        .collect::<Option<Vec<_>>>()?;
    Some(())
}

/// [`parse`] token by token in file order, stopping at the first error.
fn parse_in_order(text: &str, path: &Path) -> Result<RawParamMesh, InputError> {
    let mut lx = Lexer::new(text, path, Some(b'#'));
    let mut m = RawParamMesh {
        path: path.to_path_buf(),
        ..RawParamMesh::default()
    };
    let nv = lx.expect_count("the number of vertices")?;
    // Reservations are capped by what the rest of the file can hold: a
    // vertex is at least three numbers with spaces, a tet sixteen.
    m.positions.reserve(lx.capacity(nv, 6));
    for _ in 0..nv {
        m.positions.push([
            coordinate(&mut lx)?,
            coordinate(&mut lx)?,
            coordinate(&mut lx)?,
        ]);
    }
    let nt = lx.expect_count("the number of tets")?;
    let room = lx.capacity(nt, 32);
    m.tets.reserve(room);
    m.params.reserve(room);
    m.tet_lines.reserve(room);
    for _ in 0..nt {
        let mut tet = [0u32; 4];
        for v in &mut tet {
            *v = lx.expect_index("a vertex index", 0, nv)?;
        }
        m.tet_lines.push(lx.line());
        let mut p: [[Rational; 3]; 4] = Default::default();
        for corner in &mut p {
            for x in corner.iter_mut() {
                let what = "a parameter value (integer, decimal or n/d)";
                let t = lx.expect_token(what)?;
                *x = number(lx.file(), lx.line(), t, what)?;
            }
        }
        m.tets.push(tet);
        m.params.push(p);
    }
    let mut rest: Vec<(&str, usize)> = Vec::new();
    while let Some(t) = lx.next_token() {
        rest.push((t, lx.line()));
    }
    read_tail(&rest, nv, &mut m, &lx)?;
    Ok(m)
}

/// The optional wall and feature lists, told apart by how many tokens remain.
fn read_tail(
    rest: &[(&str, usize)],
    nv: usize,
    m: &mut RawParamMesh,
    lx: &Lexer,
) -> Result<(), InputError> {
    if rest.is_empty() {
        return Ok(());
    }
    let count = |i: usize| rest.get(i).and_then(|(t, _)| t.parse::<usize>().ok());
    // The feature counts at `at`, when the lists they announce fill the rest
    // exactly. Counts are checked: a huge one must not wrap around to a fit.
    let features_at = |at: usize| -> Option<(usize, [usize; 3])> {
        let (v, e, f) = (count(at)?, count(at + 1)?, count(at + 2)?);
        let len = e
            .checked_mul(2)?
            .checked_add(f.checked_mul(3)?)?
            .checked_add(v)?
            .checked_add(3)?;
        (len == rest.len() - at).then_some((at, [v, e, f]))
    };
    let walls = count(0).filter(|&nw| {
        nw.checked_mul(4)
            .and_then(|x| x.checked_add(1))
            .is_some_and(|end| end <= rest.len())
    });
    let (walls, features) = match walls {
        Some(nw) if 1 + 4 * nw == rest.len() => (Some(nw), None),
        Some(nw) if features_at(1 + 4 * nw).is_some() => (Some(nw), features_at(1 + 4 * nw)),
        _ if features_at(0).is_some() => (None, features_at(0)),
        _ => {
            let (t, line) = rest[0];
            return Err(InputError::new(
                lx.file(),
                Location::Line(line),
                InputErrorKind::Syntax {
                    expected: format!(
                        "a wall list (NW, then NW lines a b c dist) and/or a feature list \
                         (FV FE FF and the lists) in the {} tokens after the tets",
                        rest.len()
                    ),
                    found: t.into(),
                },
            ));
        }
    };
    let index = |i: usize| -> Result<u32, InputError> {
        let (t, line) = rest[i];
        let v: i64 = t.parse().map_err(|_| {
            InputError::new(
                lx.file(),
                Location::Line(line),
                InputErrorKind::Syntax {
                    expected: "a vertex index".into(),
                    found: t.into(),
                },
            )
        })?;
        if v < 0 || v as usize >= nv {
            return Err(InputError::new(
                lx.file(),
                Location::Line(line),
                InputErrorKind::IndexOutOfRange {
                    index: v,
                    count: nv,
                },
            ));
        }
        Ok(v as u32)
    };
    if let Some(nw) = walls {
        let mut list = Vec::with_capacity(nw);
        for w in 0..nw {
            let i = 1 + 4 * w;
            let (t, line) = rest[i + 3];
            let d = number(lx.file(), line, t, "a wall distance")?;
            list.push(([index(i)?, index(i + 1)?, index(i + 2)?], d));
        }
        m.walls = Some(list);
    }
    if let Some((at, [v, e, f])) = features {
        let mut i = at + 3;
        let mut feats = Features::default();
        for _ in 0..v {
            feats.vertices.push(index(i)?);
            i += 1;
        }
        for _ in 0..e {
            feats.edges.push([index(i)?, index(i + 1)?]);
            i += 2;
        }
        for _ in 0..f {
            feats.faces.push([index(i)?, index(i + 1)?, index(i + 2)?]);
            i += 3;
        }
        m.features = Some(feats);
    }
    Ok(())
}

/// How to write parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Numbers {
    /// Exact rationals (`n/d`).
    Exact,
    /// The nearest doubles, each written as its exact decimal expansion (so
    /// that reading it back, exactly or as a double, gives the same number).
    Float,
}

/// The exact decimal expansion of a finite double (every one is finite:
/// `m · 2^-k = m · 5^k / 10^k`).
pub fn exact_decimal(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x:?}");
    }
    let (mantissa, exponent) = crate::exact::dyadic_parts(x);
    let sign = if x < 0.0 { "-" } else { "" };
    let m = num_bigint::BigUint::from(mantissa);
    if exponent >= 0 {
        return format!("{sign}{}", m << exponent as usize);
    }
    let k = (-exponent) as u32;
    let digits = (m * num_bigint::BigUint::from(5u32).pow(k)).to_string();
    let k = k as usize;
    let padded = format!("{digits:0>width$}", width = k + 1);
    let (int, frac) = padded.split_at(padded.len() - k);
    let frac = frac.trim_end_matches('0');
    if frac.is_empty() {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{frac}")
    }
}

/// Render a `.hexex` text: positions, tets with parameters, and optionally
/// walls and features.
pub fn render(
    positions: &[[f64; 3]],
    tets: &[[u32; 4]],
    params: &[[[Rational; 3]; 4]],
    walls: Option<&[([u32; 3], Rational)]>,
    features: Option<&Features>,
    numbers: Numbers,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", positions.len());
    for p in positions {
        let _ = writeln!(s, "{:?} {:?} {:?}", p[0], p[1], p[2]);
    }
    let _ = writeln!(s, "{}", tets.len());
    for (t, p) in tets.iter().zip(params) {
        let _ = write!(s, "{} {} {} {}", t[0], t[1], t[2], t[3]);
        for x in p.iter().flatten() {
            match numbers {
                Numbers::Exact => {
                    let _ = write!(s, " {x}");
                }
                Numbers::Float => {
                    let _ = write!(s, " {}", exact_decimal(x.to_f64()));
                }
            }
        }
        s.push('\n');
    }
    if let Some(walls) = walls {
        let _ = writeln!(s, "{}", walls.len());
        for (f, d) in walls {
            let _ = writeln!(s, "{} {} {} {d}", f[0], f[1], f[2]);
        }
    }
    if let Some(f) = features {
        let _ = writeln!(
            s,
            "{} {} {}",
            f.vertices.len(),
            f.edges.len(),
            f.faces.len()
        );
        for v in &f.vertices {
            let _ = writeln!(s, "{v}");
        }
        for e in &f.edges {
            let _ = writeln!(s, "{} {}", e[0], e[1]);
        }
        for x in &f.faces {
            let _ = writeln!(s, "{} {} {}", x[0], x[1], x[2]);
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str =
        "4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n0 1 2 3 0 0 0 1/2 0 0 0 0.5 0 0 0 5e-1\n";

    #[test]
    fn doubles_are_written_as_their_exact_expansions() {
        for x in [
            0.1,
            -2.5,
            3.0,
            9.094_947_017_729_282e-13,
            -0.000123,
            123_456_789.125,
        ] {
            let text = exact_decimal(x);
            let back = Rational::parse(&text).unwrap();
            assert_eq!(back.exact_f64(), Some(x), "{x} as {text}");
        }
        assert_eq!(exact_decimal(0.5), "0.5");
        assert_eq!(exact_decimal(-3.0), "-3");
    }

    #[test]
    fn reads_exact_parameters() {
        let m = parse(MINIMAL, Path::new("m.hexex")).unwrap();
        assert_eq!(m.params[0][1][0], Rational::new(1, 2).unwrap());
        assert_eq!(m.params[0][3][2], Rational::new(1, 2).unwrap());
        assert!(m.walls.is_none() && m.features.is_none());
        assert_eq!(m.tet_lines, vec![7]);
    }

    #[test]
    fn every_reading_path_reads_the_same_mesh() {
        // One element per line reads in parallel lines; an element split
        // over lines, or a comment among them, falls back to the token
        // paths, which must read the same values (each tet's line is the
        // line of its last vertex index).
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/wedges-5.hexex");
        let text = std::fs::read_to_string(path).unwrap();
        let lines = parse_parallel(&text, path.as_ref()).expect("well-formed");
        let in_order = parse_in_order(&text, path.as_ref()).unwrap();
        let mut split: Vec<String> = text.lines().map(str::to_string).collect();
        let first_tet = 2 + lines.positions.len();
        split[first_tet] = split[first_tet].replacen(' ', "\n", 1);
        split[1] = split[1].replacen(' ', "\n", 2);
        split.insert(1, "# a comment".into());
        let tokens = parse_parallel(&split.join("\n"), path.as_ref()).expect("well-formed");
        let fractions = text.replacen("\n0.0 ", "\n0/3 ", 1);
        assert_ne!(fractions, text);
        let coordinates = parse_parallel(&fractions, path.as_ref()).expect("well-formed");
        for m in [&in_order, &tokens, &coordinates] {
            assert_eq!(m.positions, lines.positions);
            assert_eq!(m.tets, lines.tets);
            assert_eq!(m.params, lines.params);
            assert_eq!(m.walls, lines.walls);
            assert_eq!(m.features, lines.features);
        }
        assert_eq!(in_order.tet_lines, lines.tet_lines);
        assert_eq!(lines.tet_lines.len(), lines.tets.len());
        assert!(lines.tets.len() > 1);
        let count_line = 2 + lines.positions.len();
        assert_eq!(lines.tet_lines[0], count_line + 1);
        assert_eq!(
            *lines.tet_lines.last().unwrap(),
            count_line + lines.tets.len()
        );
    }

    #[test]
    fn numbers_read_again_from_their_tokens_are_the_numbers_read() {
        // Tokens of 12 characters or more recur across tets and chunks (a
        // chunk keeps those it has read): word-sized, dyadic, wider than a
        // word and wider than 38 digits, next to short ones.
        let tokens = [
            "253126854445421/17592186044416",
            "-1553006127033310078870790765/336570578622952412045901824",
            &format!("{}/3", "7".repeat(45)),
            "0.40781000000000001",
            "-12345678901",
            "1/2",
            "0",
        ];
        let mut text = String::from("4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n700\n");
        for t in 0..700 {
            text.push_str("0 1 2 3");
            for k in 0..12 {
                text.push(' ');
                text.push_str(tokens[(t * 5 + k * 3) % tokens.len()]);
            }
            text.push('\n');
        }
        let path = Path::new("seen.hexex");
        let lines = parse_parallel(&text, path).expect("well-formed");
        let in_order = parse_in_order(&text, path).unwrap();
        assert_eq!(lines.params, in_order.params);
        // Chunks of other sizes (by the thread count) read the same.
        for (threads, lines) in [(1, 350), (2, 175), (5, 70)] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let chunks = pool.install(|| tet_lines_per_chunk(700));
            assert_eq!(chunks, lines.max(MIN_TET_LINES_PER_CHUNK));
            let read = pool
                .install(|| parse_parallel(&text, path))
                .expect("well-formed");
            assert_eq!(read.params, in_order.params);
        }
        assert_eq!(lines.params[0][0][0], Rational::parse(tokens[0]).unwrap());
        assert!(!lines.params[0][1][0].is_inline());
    }

    #[test]
    fn tells_walls_and_features_apart() {
        let walls = format!("{MINIMAL}2\n0 1 2 0\n0 1 3 1/2\n");
        let m = parse(&walls, Path::new("w.hexex")).unwrap();
        assert_eq!(m.walls.as_ref().unwrap().len(), 2);
        assert!(m.features.is_none());
        let both = format!("{walls}1 1 1\n3\n0 1\n0 1 2\n");
        let m = parse(&both, Path::new("b.hexex")).unwrap();
        assert_eq!(m.features.as_ref().unwrap().edges, vec![[0, 1]]);
        let feats = format!("{MINIMAL}1 0 1\n2\n1 2 3\n");
        let m = parse(&feats, Path::new("f.hexex")).unwrap();
        assert!(m.walls.is_none());
        assert_eq!(m.features.unwrap().faces, vec![[1, 2, 3]]);
        let junk = format!("{MINIMAL}2\n0 1 2\n");
        assert!(parse(&junk, Path::new("j.hexex")).is_err());
    }

    #[test]
    fn round_trips_exactly() {
        let m = parse(MINIMAL, Path::new("m.hexex")).unwrap();
        let text = render(&m.positions, &m.tets, &m.params, None, None, Numbers::Exact);
        let back = parse(&text, Path::new("r.hexex")).unwrap();
        assert_eq!(back.params, m.params);
        assert_eq!(back.positions, m.positions);
    }

    #[test]
    fn names_the_line_of_each_bad_parameter_shape() {
        // Broken tokens of the shapes the one-pass number reader takes, and
        // beyond its 38 digits, in the only tet, or in the first or second
        // of 3,000 (read in parallel chunks): the error names its line.
        let (header, tet) = (
            "4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3000\n",
            "0 1 2 3 0 0 0 1/2 0 0 0 0.5 0 0 0 5e-1\n",
        );
        let long = format!("{}/0", "1".repeat(40));
        let huge = "9".repeat(1501);
        for (bad, too_large) in [
            ("1/0", false),
            ("-.", false),
            ("1.2.3", false),
            ("3/-x", false),
            ("+-1", false),
            (long.as_str(), false),
            (huge.as_str(), true),
        ] {
            let broken = tet.replacen("1/2", bad, 1);
            for (text, line) in [
                (MINIMAL.replacen("1/2", bad, 1), 7),
                (format!("{header}{broken}{}", tet.repeat(2999)), 7),
                (format!("{header}{tet}{broken}{}", tet.repeat(2998)), 8),
            ] {
                let e = parse(&text, Path::new("m.hexex")).unwrap_err();
                assert_eq!(e.location, Location::Line(line), "{bad}: {e}");
                assert_eq!(
                    matches!(e.kind, InputErrorKind::TooLarge { .. }),
                    too_large,
                    "{bad}: {e}"
                );
            }
        }
    }

    #[test]
    fn names_the_line_of_bad_tokens() {
        let bad = MINIMAL.replace("1/2", "1/x");
        let e = parse(&bad, Path::new("m.hexex")).unwrap_err();
        assert_eq!(e.location, Location::Line(7));
        let short = MINIMAL.replace(" 5e-1", "");
        let e = parse(&short, Path::new("m.hexex")).unwrap_err();
        assert!(matches!(e.kind, InputErrorKind::Truncated { .. }), "{e}");
    }
}

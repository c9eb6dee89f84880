//! A whitespace tokenizer that knows line numbers, shared by the readers.

use std::path::Path;

use rayon::prelude::*;

use crate::error::{InputError, InputErrorKind, Location};

/// The most lines a parallel chunk of [`Lexer::parallel_lines`] takes.
const LINES_PER_CHUNK: usize = 1 << 15;

/// About what a line of three coordinates costs to parse, in instructions
/// (see [`crate::par`]).
const LINE_COST: usize = 500;

/// The most tokens a line of [`Lexer::parallel_lines`] may hold.
pub const MAX_LINE_TOKENS: usize = 16;

/// Splits a text into whitespace-separated tokens, tracking the line of each.
/// `\r` counts as whitespace, so CRLF files read like LF files.
pub struct Lexer<'a> {
    text: &'a str,
    pos: usize,
    line: usize,
    file: &'a Path,
    comment: Option<u8>,
}

impl<'a> Lexer<'a> {
    /// A lexer over `text`, which came from `file`. Tokens starting with
    /// `comment` run to the end of their line and are skipped.
    /// A UTF-8 byte-order mark at the start is skipped.
    pub fn new(text: &'a str, file: &'a Path, comment: Option<u8>) -> Lexer<'a> {
        Lexer {
            text,
            pos: if text.starts_with('\u{feff}') { 3 } else { 0 },
            line: 1,
            file,
            comment,
        }
    }

    /// The 1-based line of the last token returned (or of the current position).
    pub fn line(&self) -> usize {
        self.line
    }

    /// The file being read.
    pub fn file(&self) -> &'a Path {
        self.file
    }

    /// How many of `count` elements to reserve room for, when each takes at
    /// least `min_bytes` of text: never more than the rest of the file can
    /// hold, so that a huge count in a small file allocates nothing big (it
    /// is refused as truncated when its elements run out).
    pub fn capacity(&self, count: usize, min_bytes: usize) -> usize {
        count.min((self.text.len() - self.pos) / min_bytes.max(1))
    }

    fn skip_space(&mut self) {
        let bytes = self.text.as_bytes();
        while self.pos < bytes.len() {
            let b = bytes[self.pos];
            if b == b'\n' {
                self.line += 1;
                self.pos += 1;
            } else if b.is_ascii_whitespace() {
                self.pos += 1;
            } else if Some(b) == self.comment {
                while self.pos < bytes.len() && bytes[self.pos] != b'\n' {
                    self.pos += 1;
                }
            } else {
                break;
            }
        }
    }

    /// The next token, or `None` at the end of the text.
    pub fn next_token(&mut self) -> Option<&'a str> {
        self.skip_space();
        let bytes = self.text.as_bytes();
        if self.pos >= bytes.len() {
            return None;
        }
        let start = self.pos;
        while self.pos < bytes.len() && !bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        Some(&self.text[start..self.pos])
    }

    /// The next `n` entries read in parallel chunks, when the rest of the
    /// current line is blank and each of the next `n` lines holds exactly
    /// `tokens` tokens (at most [`MAX_LINE_TOKENS`]) that `parse` accepts.
    /// Otherwise `None`, with nothing consumed: the caller reads the
    /// entries one token at a time, which finds the fault and names its
    /// line. The result is what token-by-token reading gives, and the lexer
    /// ends where it would (after the last entry's last token). Allocation
    /// grows with the lines actually there, whatever `n` says.
    pub fn parallel_lines<T: Send + Default>(
        &mut self,
        n: usize,
        tokens: usize,
        parse: impl Fn(&[&str]) -> Option<T> + Sync,
    ) -> Option<Vec<T>> {
        let lines_per_chunk = crate::par::per_task(n, LINE_COST, LINES_PER_CHUNK);
        self.parallel_lines_in(n, tokens, lines_per_chunk, |_: &mut (), t| parse(t))
    }

    /// [`Lexer::parallel_lines`] in chunks of `lines_per_chunk` lines (for
    /// lines that take long to parse), `parse` given a state of its own per
    /// chunk (made by `S::default`, for what lines of one chunk share).
    pub fn parallel_lines_in<S: Default, T: Send + Default>(
        &mut self,
        n: usize,
        tokens: usize,
        lines_per_chunk: usize,
        parse: impl Fn(&mut S, &[&'a str]) -> Option<T> + Sync,
    ) -> Option<Vec<T>> {
        if n == 0 || tokens == 0 || tokens > MAX_LINE_TOKENS {
            return None;
        }
        let bytes = self.text.as_bytes();
        let mut at = self.pos;
        while at < bytes.len() && bytes[at] != b'\n' {
            if !bytes[at].is_ascii_whitespace() {
                return None;
            }
            at += 1;
        }
        // Chunk starts, then the end of the last line (its line break).
        let mut starts = Vec::new();
        let mut line_end = at;
        for i in 0..n {
            if line_end >= bytes.len() {
                return None;
            }
            if i % lines_per_chunk.max(1) == 0 {
                starts.push(line_end + 1);
            }
            line_end = line_break(bytes, line_end + 1);
        }
        starts.push(line_end + 1);
        let text = self.text;
        // Every chunk but the last has exactly `lines_per_chunk` lines: each
        // fills its own part of the result, in place.
        let mut all: Vec<T> = Vec::with_capacity(n);
        all.resize_with(n, T::default);
        let read = all
            .par_chunks_mut(lines_per_chunk.max(1))
            .zip(starts.par_windows(2))
            .all(|(out, w)| {
                let chunk = &text[w[0]..(w[1] - 1).min(text.len())];
                let mut fields = [""; MAX_LINE_TOKENS];
                let mut state = S::default();
                let mut at = 0;
                for slot in out {
                    if !line_fields(chunk, &mut at, &mut fields[..tokens]) {
                        return false;
                    }
                    match parse(&mut state, &fields[..tokens]) {
                        Some(value) => *slot = value,
                        None => return false,
                    }
                    at += 1;
                }
                true
            });
        if !read {
            return None;
        }
        // After the last token of the last line, as token-by-token reading.
        let mut end = line_end;
        while end > 0 && bytes[end - 1].is_ascii_whitespace() {
            end -= 1;
        }
        self.pos = end;
        self.line += n;
        Some(all)
    }

    /// The next token without consuming it.
    pub fn peek_token(&mut self) -> Option<&'a str> {
        let (pos, line) = (self.pos, self.line);
        let t = self.next_token();
        self.pos = pos;
        self.line = line;
        t
    }

    /// The rest of the current line (after the last token), consumed
    /// together with its line break.
    pub fn rest_of_line(&mut self) -> &'a str {
        let bytes = self.text.as_bytes();
        let start = self.pos;
        while self.pos < bytes.len() && bytes[self.pos] != b'\n' {
            self.pos += 1;
        }
        let s = &self.text[start..self.pos];
        if self.pos < bytes.len() {
            self.pos += 1;
            self.line += 1;
        }
        s.trim()
    }

    /// The next whole line, skipping blank lines; `None` at the end.
    pub fn next_line(&mut self) -> Option<&'a str> {
        self.next_numbered_line().map(|(_, l)| l)
    }

    /// The next whole line with its 1-based number, skipping blank lines;
    /// `None` at the end.
    pub fn next_numbered_line(&mut self) -> Option<(usize, &'a str)> {
        self.skip_space();
        if self.pos >= self.text.len() {
            return None;
        }
        let line = self.line;
        Some((line, self.rest_of_line()))
    }

    /// An error at the current line.
    pub fn error(&self, kind: InputErrorKind) -> InputError {
        InputError::new(self.file, Location::Line(self.line), kind)
    }

    /// A syntax error: `expected` was needed, `found` was there.
    pub fn syntax(&self, expected: &str, found: &str) -> InputError {
        self.error(InputErrorKind::Syntax {
            expected: expected.into(),
            found: found.into(),
        })
    }

    /// A syntax error at `line`: `expected` was needed, `found` was there.
    pub fn syntax_at(&self, line: usize, expected: &str, found: &str) -> InputError {
        InputError::new(
            self.file,
            Location::Line(line),
            InputErrorKind::Syntax {
                expected: expected.into(),
                found: found.into(),
            },
        )
    }

    /// The next token, or a truncation error naming what was `expected`.
    pub fn expect_token(&mut self, expected: &str) -> Result<&'a str, InputError> {
        self.next_token().ok_or_else(|| {
            self.error(InputErrorKind::Truncated {
                expected: expected.into(),
            })
        })
    }

    /// The next token as a non-negative count.
    pub fn expect_count(&mut self, what: &str) -> Result<usize, InputError> {
        let t = self.expect_token(what)?;
        t.parse::<usize>().map_err(|_| self.syntax(what, t))
    }

    /// The next token as an integer.
    pub fn expect_int(&mut self, what: &str) -> Result<i64, InputError> {
        let t = self.expect_token(what)?;
        t.parse::<i64>().map_err(|_| self.syntax(what, t))
    }

    /// The next token as a finite floating-point number.
    pub fn expect_float(&mut self, what: &str) -> Result<f64, InputError> {
        let t = self.expect_token(what)?;
        match t.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(self.syntax(what, t)),
        }
    }

    /// The next three tokens as a point.
    pub fn expect_point(&mut self, what: &str) -> Result<[f64; 3], InputError> {
        Ok([
            self.expect_float(what)?,
            self.expect_float(what)?,
            self.expect_float(what)?,
        ])
    }

    /// The next token as an index into `count` elements, `base`-based.
    pub fn expect_index(&mut self, what: &str, base: i64, count: usize) -> Result<u32, InputError> {
        let i = self.expect_int(what)?;
        let zero_based = i - base;
        if zero_based < 0 || zero_based as u64 >= count as u64 {
            return Err(self.error(InputErrorKind::IndexOutOfRange { index: i, count }));
        }
        Ok(zero_based as u32)
    }
}

/// Split the line of `text` from byte `at` into `fields`: true when it holds
/// exactly `fields.len()` tokens (split at ASCII whitespace, as
/// `split_ascii_whitespace` splits). `at` is left at the line's end (its
/// line break, or the end of `text`) when it does.
fn line_fields<'a>(text: &'a str, at: &mut usize, fields: &mut [&'a str]) -> bool {
    let bytes = text.as_bytes();
    let mut i = *at;
    let mut count = 0;
    loop {
        while i < bytes.len() && bytes[i] != b'\n' && bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if i == bytes.len() || bytes[i] == b'\n' {
            *at = i;
            return count == fields.len();
        }
        let start = i;
        i = token_end(bytes, i);
        if count == fields.len() {
            return false;
        }
        // Both ends are at ASCII bytes or the end: char boundaries.
        fields[count] = &text[start..i];
        count += 1;
    }
}

/// Eight bytes as one little-endian word, when there are eight from `i`.
#[inline]
fn word_at(bytes: &[u8], i: usize) -> Option<u64> {
    let chunk = bytes.get(i..i + 8)?;
    Some(u64::from_le_bytes(chunk.try_into().expect("eight bytes")))
}

/// The high bit of each byte of a word.
const HIGH_BITS: u64 = 0x8080_8080_8080_8080;

/// The high bit of the first byte of `w` (in memory order) below `below`
/// (at most 128), and possibly of later ones; zero when no byte is. A byte
/// below `below` borrows in the subtraction and is below 128, so its high
/// bit is set in both factors; an earlier byte, at least `below`, does not
/// borrow, and its high bit in the difference is set only when it is at
/// least `below + 128`, whose own high bit `!w` clears.
#[inline]
fn first_byte_below(w: u64, below: u8) -> u64 {
    w.wrapping_sub(u64::from(below) * 0x0101_0101_0101_0101) & !w & HIGH_BITS
}

/// The first line break at or after `bytes[i]`, or the end: eight bytes at
/// a time (a line break is the zero byte of `w ^ 0x0a0a…`).
fn line_break(bytes: &[u8], mut i: usize) -> usize {
    while let Some(w) = word_at(bytes, i) {
        let hit = first_byte_below(w ^ 0x0a0a_0a0a_0a0a_0a0a, 1);
        if hit != 0 {
            return i + (hit.trailing_zeros() / 8) as usize;
        }
        i += 8;
    }
    bytes[i.min(bytes.len())..]
        .iter()
        .position(|&b| b == b'\n')
        .map_or(bytes.len(), |k| i + k)
}

/// The end of the token starting at `bytes[i]`: the first ASCII whitespace
/// byte after it, or the end. Bytes above a space are never whitespace, so
/// only the others are told apart. A token's first eight bytes are read one
/// by one (most tokens are short), the rest eight at a time.
#[inline]
fn token_end(bytes: &[u8], mut i: usize) -> usize {
    loop {
        let short = (i + 8).min(bytes.len());
        while i < short && bytes[i] > b' ' {
            i += 1;
        }
        if i == short {
            while let Some(w) = word_at(bytes, i) {
                let hit = first_byte_below(w, b' ' + 1);
                if hit != 0 {
                    i += (hit.trailing_zeros() / 8) as usize;
                    break;
                }
                i += 8;
            }
            while i < bytes.len() && bytes[i] > b' ' {
                i += 1;
            }
        }
        if i == bytes.len() || bytes[i].is_ascii_whitespace() {
            return i;
        }
        i += 1;
    }
}

/// A token as a finite floating-point number, as [`Lexer::expect_float`]
/// accepts it.
pub fn float(token: &str) -> Option<f64> {
    token.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// A token as a 0-based index into `count` elements, written `base`-based,
/// as [`Lexer::expect_index`] accepts it.
pub fn index(token: &str, base: i64, count: usize) -> Option<u32> {
    let b = token.as_bytes();
    // Up to 18 digits (no sign) read as `i64` does, without its checks.
    let value = if !b.is_empty() && b.len() <= 18 && b.iter().all(u8::is_ascii_digit) {
        b.iter().fold(0i64, |n, &d| n * 10 + i64::from(d - b'0'))
    } else {
        token.parse::<i64>().ok()?
    };
    let zero_based = value.checked_sub(base)?;
    (zero_based >= 0 && (zero_based as u64) < count as u64).then_some(zero_based as u32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tracks_lines_across_crlf_and_comments() {
        let path = Path::new("t");
        let mut lx = Lexer::new("a b\r\n# note\r\n\r\n  c\n", path, Some(b'#'));
        assert_eq!(lx.next_token(), Some("a"));
        assert_eq!(lx.line(), 1);
        assert_eq!(lx.next_token(), Some("b"));
        assert_eq!(lx.next_token(), Some("c"));
        assert_eq!(lx.line(), 4);
        assert_eq!(lx.next_token(), None);
    }

    #[test]
    fn parallel_lines_read_what_tokens_read_or_nothing() {
        let path = Path::new("t");
        let text = "2\n1 2\r\n3 4\nEnd\n";
        let pair = |t: &[&str]| Some((t[0].parse::<u32>().ok()?, t[1].parse::<u32>().ok()?));
        let mut lx = Lexer::new(text, path, Some(b'#'));
        let n = lx.expect_count("n").unwrap();
        assert_eq!(lx.parallel_lines(n, 2, pair), Some(vec![(1, 2), (3, 4)]));
        assert_eq!(lx.line(), 3);
        assert_eq!(lx.next_token(), Some("End"));
        assert_eq!(lx.line(), 4);
        for bad in [
            "2\n1 2\n3\n",
            "2\n1 2 # c\n3 4\n",
            "2\n1 2\n\n3 4\n",
            "2\n1 x\n3 4\n",
            "2 9\n1 2\n3 4\n",
            "3\n1 2\n3 4\n",
        ] {
            let mut lx = Lexer::new(bad, path, Some(b'#'));
            let n = lx.expect_count("n").unwrap();
            let before = (lx.pos, lx.line());
            assert_eq!(lx.parallel_lines(n, 2, pair), None, "{bad:?}");
            assert_eq!((lx.pos, lx.line()), before, "{bad:?}");
        }
    }

    proptest::proptest! {
        /// The word-at-a-time scans find what byte-by-byte ones find, from
        /// every position: a line break, and a token's end (control bytes
        /// that are not whitespace, and bytes above 127, inside tokens).
        #[test]
        fn word_scans_find_what_byte_scans_find(
            text in "[ \t\r\x0C\x01\x1Fab1~\u{7f}\u{e9}\u{a0}\n]{0,80}",
        ) {
            let b = text.as_bytes();
            for i in 0..=b.len() {
                let expected = b[i..].iter().position(|&x| x == b'\n').map_or(b.len(), |k| i + k);
                proptest::prop_assert_eq!(line_break(b, i), expected);
                let expected = b[i..]
                    .iter()
                    .position(u8::is_ascii_whitespace)
                    .map_or(b.len(), |k| i + k);
                if i < b.len() && !b[i].is_ascii_whitespace() {
                    proptest::prop_assert_eq!(token_end(b, i), expected);
                }
            }
        }

        /// A line's fields are what `split_ascii_whitespace` gives, on any
        /// mix of whitespace (line breaks, `\r`, form feeds), multi-byte
        /// characters and field counts.
        #[test]
        fn line_fields_split_as_split_ascii_whitespace(
            text in "[ \t\r\x0Cab1\u{e9}\u{a0}\n]{0,40}",
            n in 0usize..5,
        ) {
            let mut start = 0;
            for line in text.split('\n') {
                let expected: Vec<&str> = line.split_ascii_whitespace().collect();
                let (mut fields, mut at) = (vec![""; n], start);
                let ok = line_fields(&text, &mut at, &mut fields);
                proptest::prop_assert_eq!(ok, expected.len() == n, "{:?}", line);
                if ok {
                    proptest::prop_assert_eq!(&fields, &expected);
                    proptest::prop_assert_eq!(at, start + line.len());
                }
                start += line.len() + 1;
            }
        }
    }

    #[test]
    fn reports_bad_numbers_with_line() {
        let path = Path::new("t");
        let mut lx = Lexer::new("1\nx2\n", path, None);
        assert_eq!(lx.expect_count("n").unwrap(), 1);
        let e = lx.expect_float("coordinate").unwrap_err();
        assert_eq!(e.location, Location::Line(2));
        assert!(e.to_string().contains("`x2`"), "{e}");
    }
}

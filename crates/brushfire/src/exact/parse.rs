//! Exact parsing of number tokens: integers, decimals (with exponents) and
//! fractions `n/d`, each to the rational it denotes.

use num_bigint::BigInt;

use super::gcd::odd_gcd_u64;
use super::Rational;

/// The most decimal digits the numerator or the denominator of a number
/// token may stand for (about 5,000 bits). Every double's exact decimal
/// expansion fits (at most 767 significant digits over `10^1074`); a token
/// such as `1e999999` would make every operation on it slow.
pub const MAX_DIGITS: u64 = 1500;

/// Why a token is not read as a number.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParseError {
    /// Not an integer, decimal or fraction.
    #[error("not a number (integer, decimal or n/d)")]
    NotANumber,
    /// A number whose numerator or denominator would have more than
    /// 1,500 decimal digits (about as many as given).
    #[error(
        "a number of {digits} digits, more than the {MAX_DIGITS} allowed for the \
         numerator or denominator of an exact number"
    )]
    TooLarge {
        /// Decimal digits of the larger part (saturating).
        digits: u64,
    },
}

/// Split an optional sign off `s`: (negative, rest).
fn sign(s: &str) -> (bool, &str) {
    match s.as_bytes().first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    }
}

fn digits(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// `10^k` as a rational (k may be negative).
fn pow10(k: i64) -> Rational {
    let p = BigInt::from(10u8).pow(k.unsigned_abs() as u32);
    if k >= 0 {
        Rational::from_big(p, BigInt::from(1u8)).expect("non-zero")
    } else {
        Rational::from_big(BigInt::from(1u8), p).expect("non-zero")
    }
}

/// Refuse a part of `digits` decimal digits beyond [`MAX_DIGITS`].
fn check_size(digits: u64) -> Result<(), ParseError> {
    if digits > MAX_DIGITS {
        return Err(ParseError::TooLarge { digits });
    }
    Ok(())
}

/// The number of significant digits of a digit string (no leading zeros).
fn significant(d: &str) -> u64 {
    d.trim_start_matches('0').len() as u64
}

/// An unsigned decimal `ddd[.ddd][e±dd]` as an exact rational.
fn decimal(s: &str) -> Result<Rational, ParseError> {
    let (mantissa, exp) = match s.find(['e', 'E']) {
        Some(i) => {
            let (es_neg, e) = sign(&s[i + 1..]);
            if !digits(e) {
                return Err(ParseError::NotANumber);
            }
            // An exponent of more than 18 digits is far beyond any limit.
            let e: i64 = e
                .parse()
                .map_err(|_| ParseError::TooLarge { digits: u64::MAX })?;
            (&s[..i], if es_neg { -e } else { e })
        }
        None => (s, 0),
    };
    let (int, frac) = match mantissa.find('.') {
        Some(i) => (&mantissa[..i], &mantissa[i + 1..]),
        None => (mantissa, ""),
    };
    if (int.is_empty() && frac.is_empty())
        || !(int.is_empty() || digits(int))
        || !(frac.is_empty() || digits(frac))
    {
        return Err(ParseError::NotANumber);
    }
    let scale = exp.saturating_sub(frac.len() as i64);
    // The value is `int frac · 10^scale`: check the size of both parts first.
    let lead = int
        .bytes()
        .chain(frac.bytes())
        .take_while(|&b| b == b'0')
        .count();
    let numerator = (int.len() + frac.len() - lead) as u64;
    if numerator > 0 {
        check_size(numerator.saturating_add(scale.max(0) as u64))?;
        check_size(scale.min(0).unsigned_abs())?;
    }
    if numerator == 0 {
        return Ok(Rational::ZERO);
    }
    let digits = || int.bytes().chain(frac.bytes()).skip(lead);
    if numerator <= 18 && (-18..=0).contains(&scale) {
        // Fast path: fits i64 over a power of ten, read without allocating.
        let n = digits().fold(0i64, |n, b| n * 10 + i64::from(b - b'0'));
        return Ok(over_power_of_ten(n, (-scale) as u32));
    }
    if numerator <= WORD_DIGITS as u64 && (-(WORD_DIGITS as i64)..=0).contains(&scale) {
        // Up to 38 digits over up to 10^38: both fit `i128`, reduced by a
        // word gcd, with no big integer unless the result is wide.
        let n = word(digits());
        return Ok(Rational::from_i128(n, 10i128.pow((-scale) as u32)));
    }
    let bytes: Vec<u8> = digits().map(|b| b - b'0').collect();
    let n =
        BigInt::from_radix_be(num_bigint::Sign::Plus, &bytes, 10).ok_or(ParseError::NotANumber)?;
    Ok(&Rational::from_big(n, BigInt::from(1u8)).expect("non-zero") * &pow10(scale))
}

/// The most decimal digits that always fit `i128` (`10^38 < 2^127`).
const WORD_DIGITS: usize = 38;

/// The integer of at most [`WORD_DIGITS`] decimal digits.
fn word(digits: impl Iterator<Item = u8>) -> i128 {
    digits.fold(0i128, |n, b| n * 10 + i128::from(b - b'0'))
}

/// `n / 10^k` (`n ≠ 0`, `k ≤ 18`) in lowest terms: only twos and fives can
/// cancel, so no gcd is needed.
fn over_power_of_ten(mut n: i64, k: u32) -> Rational {
    let twos = n.trailing_zeros().min(k);
    n >>= twos;
    let mut fives = 0;
    while fives < k && n % 5 == 0 {
        n /= 5;
        fives += 1;
    }
    let den = (1i64 << (k - twos)) * 5i64.pow(k - fives);
    Rational::new_reduced(n, den)
}

/// `±n / d` (`d ≠ 0`, both below `2^63`) in lowest terms, reduced in `u64`:
/// common twos shifted out, then a gcd of odd parts unless the denominator
/// is a power of two (the dyadic parameters solvers write).
fn word_fraction(neg: bool, n: u64, d: u64) -> Rational {
    if n == 0 {
        return Rational::ZERO;
    }
    let twos = n.trailing_zeros().min(d.trailing_zeros());
    let (mut n, mut d) = (n >> twos, d >> twos);
    let odd = d >> d.trailing_zeros();
    if odd > 1 {
        let g = odd_gcd_u64(odd, n >> n.trailing_zeros());
        n /= g;
        d /= g;
    }
    // Below `2^63`, so the casts are exact.
    Rational::new_reduced(if neg { -(n as i64) } else { n as i64 }, d as i64)
}

/// The digits of `b` from `at` on, up to the first non-digit, as
/// `(value, count, end)`; `None` past [`WORD_DIGITS`] digits.
#[inline]
fn digit_run(b: &[u8], at: usize) -> Option<(u128, usize, usize)> {
    let mut i = at;
    // The first 19 digits in a `u64`, any others in a `u128`.
    let mut short = 0u64;
    while i < b.len() && i - at < 19 && b[i].is_ascii_digit() {
        short = short * 10 + u64::from(b[i] - b'0');
        i += 1;
    }
    let mut value = u128::from(short);
    while i < b.len() && b[i].is_ascii_digit() {
        if i - at == WORD_DIGITS {
            return None;
        }
        value = value * 10 + u128::from(b[i] - b'0');
        i += 1;
    }
    Some((value, i - at, i))
}

/// The common tokens in one pass over their bytes, without allocating
/// unless the value is wide: `[±]n`, `[±]n/d` and `[±]int.frac` with at most
/// [`WORD_DIGITS`] digits in each of `n` and `d` and in `int frac` together.
/// `None` for anything else (exponents, a signed denominator, longer parts,
/// malformed tokens), which [`Rational::parse`] reads the general way; a
/// token read here has the value the general way gives.
fn parse_word(token: &str) -> Option<Rational> {
    let b = token.as_bytes();
    // One digit: the commonest token of files quantized to integers.
    if let &[d] = b {
        return d
            .is_ascii_digit()
            .then(|| Rational::from_int(i64::from(d - b'0')));
    }
    let (neg, at) = match b.first()? {
        b'-' => (true, 1),
        b'+' => (false, 1),
        _ => (false, 0),
    };
    let (n, digits, i) = digit_run(b, at)?;
    let signed = |x: u128| if neg { -(x as i128) } else { x as i128 };
    if i == b.len() {
        return (digits > 0).then(|| match i64::try_from(n) {
            // An integer needs no reduction.
            Ok(small) => Rational::from_int(if neg { -small } else { small }),
            Err(_) => Rational::from_i128(signed(n), 1),
        });
    }
    let (m, more, end) = digit_run(b, i + 1)?;
    if end != b.len() {
        return None;
    }
    match b[i] {
        b'/' if digits > 0 && more > 0 && m != 0 => {
            Some(match (i64::try_from(n), i64::try_from(m)) {
                (Ok(n), Ok(m)) => word_fraction(neg, n as u64, m as u64),
                _ => Rational::from_i128(signed(n), m as i128),
            })
        }
        b'.' if digits + more > 0 && digits + more <= WORD_DIGITS => {
            // `int frac / 10^more`, both below 10^38.
            let scale = 10u128.pow(more as u32);
            let num = n * scale + m;
            Some(match i64::try_from(num) {
                Ok(small) if more <= 18 && small > 0 => {
                    over_power_of_ten(if neg { -small } else { small }, more as u32)
                }
                _ => Rational::from_i128(signed(num), scale as i128),
            })
        }
        _ => None,
    }
}

impl Rational {
    /// Parse an integer, a decimal (`-0.25`, `1.5e-3`, the exact expansion of
    /// a double) or a fraction (`n/d`, signed or not) to the exact value it
    /// denotes.
    pub fn parse(token: &str) -> Result<Rational, ParseError> {
        match parse_word(token) {
            Some(value) => Ok(value),
            None => Rational::parse_general(token),
        }
    }

    /// [`Rational::parse`] for every token shape and size.
    fn parse_general(token: &str) -> Result<Rational, ParseError> {
        let (neg, body) = sign(token);
        let value = match body.split_once('/') {
            Some((n, d)) => {
                let (dneg, d) = sign(d);
                if !digits(n) || !digits(d) {
                    return Err(ParseError::NotANumber);
                }
                check_size(significant(n))?;
                check_size(significant(d))?;
                let (n, d) = (n.trim_start_matches('0'), d.trim_start_matches('0'));
                let v = if d.is_empty() {
                    None
                } else if n.is_empty() {
                    Some(Rational::ZERO)
                } else if n.len() <= WORD_DIGITS && d.len() <= WORD_DIGITS {
                    Some(Rational::from_i128(word(n.bytes()), word(d.bytes())))
                } else {
                    Rational::from_big(
                        n.parse().map_err(|_| ParseError::NotANumber)?,
                        d.parse().map_err(|_| ParseError::NotANumber)?,
                    )
                };
                let v = v.ok_or(ParseError::NotANumber)?;
                if dneg {
                    -v
                } else {
                    v
                }
            }
            None => decimal(body)?,
        };
        Ok(if neg { -value } else { value })
    }
}

impl std::str::FromStr for Rational {
    type Err = ParseError;

    /// See [`Rational::parse`].
    fn from_str(token: &str) -> Result<Rational, ParseError> {
        Rational::parse(token)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Rational {
        Rational::parse(s).unwrap_or_else(|_| panic!("{s}"))
    }

    #[test]
    fn parses_every_token_kind_exactly() {
        assert_eq!(p("7"), Rational::from_int(7));
        assert_eq!(p("-0.25"), Rational::new(-1, 4).unwrap());
        assert_eq!(p("+1.5e-3"), Rational::new(3, 2000).unwrap());
        assert_eq!(p("2E2"), Rational::from_int(200));
        assert_eq!(
            p("-377453767/8388608"),
            Rational::new(-377453767, 8388608).unwrap()
        );
        assert_eq!(p("+3/-6"), Rational::new(-1, 2).unwrap());
        assert_eq!(p(".5"), Rational::new(1, 2).unwrap());
        assert_eq!(p("5."), Rational::from_int(5));
        // The exact expansion of the double nearest 0.1.
        let d = p("0.1000000000000000055511151231257827021181583404541015625");
        assert_eq!(d.to_f64(), 0.1);
        assert_eq!(d, Rational::new(3602879701896397, 1 << 55).unwrap());
        let big = p("-172719383065342064847524228385/5038521001901024644125687808");
        assert!(big.signum() < 0 && !big.is_inline());
    }

    #[test]
    fn refuses_numbers_beyond_the_size_limit_quickly() {
        for s in [
            "1e999999",
            "7.5E-999999",
            "1e99999999999999999999",
            "1/1e5",
            &format!("1/{}", "9".repeat(1501)),
            &"9".repeat(1501),
            &format!("1{}e1", "0".repeat(1500)),
        ] {
            let e = Rational::parse(s).unwrap_err();
            if s == "1/1e5" {
                assert_eq!(e, ParseError::NotANumber);
            } else {
                assert!(matches!(e, ParseError::TooLarge { .. }), "{s}: {e:?}");
            }
        }
        // Within the limit, and the smallest double's exact expansion.
        assert_eq!(p("1e1499").to_f64(), f64::INFINITY);
        assert_eq!(p(&format!("0.{}1", "0".repeat(1498))).signum(), 1);
        let tiny = crate::io::hexex::exact_decimal(f64::from_bits(1));
        assert_eq!(
            p(&tiny).exact_f64(),
            None,
            "subnormal: exact but not normal"
        );
        assert_eq!(p(&format!("{}1", "0".repeat(5000))), Rational::ONE);
        assert_eq!(p("0e999999999"), Rational::ZERO);
    }

    #[test]
    fn short_decimals_are_reduced_like_long_ones() {
        // The allocation-free path (at most 18 digits over at most 10^18)
        // against the value built from big integers.
        let slow = |int: &str, frac: &str, exp: i64| {
            let n: BigInt = format!("{int}{frac}").parse().unwrap();
            &Rational::from_big(n, BigInt::from(1u8)).unwrap() * &pow10(exp - frac.len() as i64)
        };
        for (int, frac) in [
            ("0", "5"),
            ("12", "340"),
            ("0", "000125"),
            ("3", "2"),
            ("123456789", "012345678"),
            ("999999999999999999", ""),
            ("1234567890123456789", ""),
            (
                "0",
                "1000000000000000055511151231257827021181583404541015625",
            ),
            ("7", "8125"),
            ("640", ""),
            ("0", "0000000000000000001"),
        ] {
            for exp in [-20, -3, 0, 2, 5] {
                let token = format!("{int}.{frac}e{exp}");
                assert_eq!(p(&token), slow(int, frac, exp), "{token}");
                assert_eq!(p(&format!("-{token}")), -slow(int, frac, exp), "-{token}");
            }
        }
    }

    #[test]
    fn word_sized_fractions_are_reduced_like_big_ones() {
        // Up to 38 digits each go through `i128`; beyond, through big integers.
        let slow =
            |n: &str, d: &str| Rational::from_big(n.parse().unwrap(), d.parse().unwrap()).unwrap();
        for (n, d) in [
            (
                "4226375958665099568579296743",
                "107831749118799754460921856",
            ),
            ("43034450401679863774825667", "35943916372933251486973952"),
            ("99999999999999999999999999999999999999", "3"),
            ("12", "99999999999999999999999999999999999999"),
            ("170141183460469231731687303715884105727", "2"),
            ("6", "4"),
            ("0", "123456789012345678901234567890123456789"),
            ("000000000000000000000000000000000000000000005", "0010"),
        ] {
            let token = format!("{n}/{d}");
            assert_eq!(p(&token), slow(n, d), "{token}");
            assert_eq!(p(&format!("-{token}")), -slow(n, d), "-{token}");
        }
        assert!(Rational::parse("5/000").is_err());
    }

    #[test]
    fn one_pass_tokens_at_the_edges_of_the_word_path() {
        let general = |t: &str| Rational::parse_general(t).unwrap();
        let nines = "9".repeat(38);
        for t in [
            "0",
            "9",
            "-0",
            "+7",
            "-9223372036854775807",
            "9223372036854775807",
            "-9223372036854775808",
            "9223372036854775808",
            "-0.0",
            "5.",
            ".5",
            "-.125",
            "0.63112696020866321",
            "-0.630470898782028670",
            "1234567890123456789.5",
            &nines,
            &format!("-{nines}/{nines}"),
            &format!("{}.{}", "9".repeat(20), "9".repeat(18)),
            &format!("0.{}1", "0".repeat(36)),
            "-235651921886624659801332395/8382690619301125219680256",
            "9223372036854775807/9223372036854775806",
            "-9223372036854775807/4611686018427387904",
            "9223372036854775808/2",
            "-12/9223372036854775808",
            "-253126854445421/17592186044416",
            "0/17592186044416",
            "6/9",
            "-35/1000",
            "17014118346046923173168730371588410572/2",
        ] {
            assert_eq!(parse_word(t), Some(general(t)), "{t}");
        }
        // Past 38 digits, or any other shape: the general path decides.
        for t in [
            &format!("1{nines}"),
            "170141183460469231731687303715884105727/2",
            &format!("{}.{}", "9".repeat(20), "9".repeat(19)),
            "1e5",
            "3/-6",
            "5/+3",
            "1/0",
            "1/2/3",
            "-",
            ".",
            "",
            "+-1",
            "1.2.3",
        ] {
            assert_eq!(parse_word(t), None, "{t}");
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(4000))]
        /// Every token the one-pass reader takes has the general reader's value.
        #[test]
        fn one_pass_tokens_read_as_the_general_path_reads_them(
            sign in "[-+]?",
            int in "[0-9]{0,40}",
            rest in "(/[0-9]{0,40}|\\.[0-9]{0,40})?",
        ) {
            let token = format!("{sign}{int}{rest}");
            if let Some(value) = parse_word(&token) {
                proptest::prop_assert_eq!(Rational::parse_general(&token), Ok(value), "{}", token);
            } else {
                proptest::prop_assert_eq!(Rational::parse(&token), Rational::parse_general(&token));
            }
        }
    }

    #[test]
    fn refuses_garbage() {
        for s in [
            "", "-", "1/0", "1.2.3", "e5", "1e", "0x10", "1/2/3", "abc", "--1", "1/ 2",
        ] {
            assert!(Rational::parse(s).is_err(), "{s:?} must not parse");
        }
    }
}

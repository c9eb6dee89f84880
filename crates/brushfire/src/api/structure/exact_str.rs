//! Exact numbers as JSON strings (`n/d`, or an integer), read back with the
//! exact parser (which bounds the digits a token may have).

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serializer};

use crate::exact::Rational;

/// Write `x` as `n/d`.
pub fn serialize<S: Serializer>(x: &Rational, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(x)
}

/// Read an exact number from a string.
pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Rational, D::Error> {
    let text = <std::borrow::Cow<'de, str>>::deserialize(d)?;
    Rational::parse(&text).map_err(|e| D::Error::custom(format!("not an exact number: {e}")))
}

/// Three exact numbers as three strings.
pub mod triple {
    use serde::ser::SerializeTuple;
    use serde::{Deserialize, Deserializer, Serializer};

    use crate::exact::Rational;

    /// Write `x` as three strings.
    pub fn serialize<S: Serializer>(x: &[Rational; 3], s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(3)?;
        for v in x {
            t.serialize_element(&v.to_string())?;
        }
        t.end()
    }

    #[derive(Deserialize)]
    #[serde(transparent)]
    struct Exact(#[serde(with = "super")] Rational);

    /// Read three exact numbers.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[Rational; 3], D::Error> {
        let [a, b, c] = <[Exact; 3]>::deserialize(d)?;
        Ok([a.0, b.0, c.0])
    }
}

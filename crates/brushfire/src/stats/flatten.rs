//! A `Serialize` struct flattened into named text fields, in field order:
//! nested structs' keys joined by `_`, `None` as an empty field, lists
//! joined by `; `, seconds (`f64`) with six decimals. This derives the CSV
//! columns from the same struct as the JSON schema.

use serde::ser::{self, Impossible, Serialize};

/// The fields of `value` (a struct), flattened.
pub(super) fn fields<T: Serialize>(value: &T) -> Vec<(String, String)> {
    let mut out = Vec::new();
    value
        .serialize(Field {
            name: String::new(),
            out: &mut out,
        })
        .expect("statistics flatten");
    out
}

/// Why a value cannot be flattened (a kind the statistics do not use).
#[derive(Debug)]
pub(super) struct Unsupported(String);

impl std::fmt::Display for Unsupported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "cannot flatten {}", self.0)
    }
}

impl std::error::Error for Unsupported {}

impl ser::Error for Unsupported {
    fn custom<T: std::fmt::Display>(msg: T) -> Self {
        Unsupported(msg.to_string())
    }
}

/// Serializes one value under `name` into `out`.
struct Field<'a> {
    name: String,
    out: &'a mut Vec<(String, String)>,
}

impl Field<'_> {
    fn put(self, value: String) -> Result<(), Unsupported> {
        self.out.push((self.name, value));
        Ok(())
    }
}

/// The fields of a nested struct, or the items of a list.
struct Compound<'a> {
    name: String,
    out: &'a mut Vec<(String, String)>,
    items: Option<Vec<String>>,
}

macro_rules! display {
    ($($method:ident: $ty:ty),*) => {
        $(fn $method(self, v: $ty) -> Result<(), Unsupported> {
            self.put(v.to_string())
        })*
    };
}

macro_rules! unsupported {
    ($($method:ident($($arg:ty),*) -> $ret:ty),*) => {
        $(fn $method(self, $(_: $arg),*) -> Result<$ret, Unsupported> {
            Err(Unsupported(stringify!($method).into()))
        })*
    };
}

impl<'a> ser::Serializer for Field<'a> {
    type Ok = ();
    type Error = Unsupported;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Impossible<(), Unsupported>;
    type SerializeTupleStruct = Impossible<(), Unsupported>;
    type SerializeTupleVariant = Impossible<(), Unsupported>;
    type SerializeMap = Impossible<(), Unsupported>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Impossible<(), Unsupported>;

    display!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_char: char, serialize_str: &str);

    fn serialize_f32(self, v: f32) -> Result<(), Unsupported> {
        self.serialize_f64(f64::from(v))
    }

    fn serialize_f64(self, v: f64) -> Result<(), Unsupported> {
        self.put(format!("{v:.6}"))
    }

    fn serialize_none(self) -> Result<(), Unsupported> {
        self.put(String::new())
    }

    fn serialize_some<T: ?Sized + Serialize>(self, value: &T) -> Result<(), Unsupported> {
        value.serialize(self)
    }

    fn serialize_unit(self) -> Result<(), Unsupported> {
        self.put(String::new())
    }

    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _name: &'static str,
        value: &T,
    ) -> Result<(), Unsupported> {
        value.serialize(self)
    }

    fn serialize_unit_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
    ) -> Result<(), Unsupported> {
        self.put(variant.to_string())
    }

    fn serialize_seq(self, _len: Option<usize>) -> Result<Compound<'a>, Unsupported> {
        Ok(Compound {
            name: self.name,
            out: self.out,
            items: Some(Vec::new()),
        })
    }

    fn serialize_struct(
        self,
        _name: &'static str,
        _len: usize,
    ) -> Result<Compound<'a>, Unsupported> {
        Ok(Compound {
            name: self.name,
            out: self.out,
            items: None,
        })
    }

    unsupported!(serialize_bytes(&[u8]) -> (), serialize_unit_struct(&'static str) -> (),
        serialize_tuple(usize) -> Self::SerializeTuple,
        serialize_tuple_struct(&'static str, usize) -> Self::SerializeTupleStruct,
        serialize_tuple_variant(&'static str, u32, &'static str, usize) -> Self::SerializeTupleVariant,
        serialize_map(Option<usize>) -> Self::SerializeMap,
        serialize_struct_variant(&'static str, u32, &'static str, usize) -> Self::SerializeStructVariant);

    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        _value: &T,
    ) -> Result<(), Unsupported> {
        Err(Unsupported(variant.into()))
    }
}

impl ser::SerializeStruct for Compound<'_> {
    type Ok = ();
    type Error = Unsupported;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), Unsupported> {
        let name = if self.name.is_empty() {
            key.to_string()
        } else {
            format!("{}_{key}", self.name)
        };
        value.serialize(Field {
            name,
            out: self.out,
        })
    }

    fn end(self) -> Result<(), Unsupported> {
        Ok(())
    }
}

impl ser::SerializeSeq for Compound<'_> {
    type Ok = ();
    type Error = Unsupported;

    fn serialize_element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), Unsupported> {
        let mut one = Vec::new();
        value.serialize(Field {
            name: String::new(),
            out: &mut one,
        })?;
        let items = self.items.as_mut().expect("a list");
        items.extend(one.into_iter().map(|(_, v)| v));
        Ok(())
    }

    fn end(self) -> Result<(), Unsupported> {
        let joined = self.items.unwrap_or_default().join("; ");
        self.out.push((self.name, joined));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::stats::Statistics;

    #[test]
    fn columns_follow_the_json_fields() {
        let s = Statistics {
            input: "a,b".into(),
            warnings: vec!["one".into(), "two".into()],
            ..Statistics::default()
        };
        let json: serde_json::Value = serde_json::from_str(&s.to_json()).unwrap();
        let header = Statistics::csv_header(false);
        let columns: Vec<&str> = header.split(',').collect();
        // Every JSON leaf is a column, in the same order.
        let mut leaves = Vec::new();
        for (k, v) in json.as_object().unwrap() {
            match v.as_object() {
                Some(inner) => leaves.extend(inner.keys().map(|i| format!("{k}_{i}"))),
                None => leaves.push(k.clone()),
            }
        }
        let mut sorted_columns: Vec<&str> =
            columns.iter().copied().filter(|c| *c != "error").collect();
        sorted_columns.sort_unstable();
        leaves.sort_unstable();
        assert_eq!(sorted_columns, leaves);
        assert_eq!(&columns[..3], ["input", "error", "kind"]);
        let row = s.csv_row();
        assert!(row.starts_with("\"a,b\",,"), "{row}");
        assert!(row.ends_with(",one; two"), "{row}");
        assert_eq!(
            Statistics::csv_error_row("x", "bad", false)
                .split(',')
                .count(),
            columns.len()
        );
    }

    #[test]
    fn a_hex_mesh_adds_its_columns_at_the_end() {
        let s = Statistics {
            hexmesh: Some(crate::hexmesh::HexMeshStatistics::default()),
            ..Statistics::default()
        };
        let header = Statistics::csv_header(true);
        let columns = header.split(',').count();
        assert_eq!(s.csv_row().split(',').count(), columns);
        assert_eq!(
            Statistics::csv_error_row("x", "bad", true)
                .split(',')
                .count(),
            columns
        );
        assert!(header.starts_with(&Statistics::csv_header(false)));
        assert!(header.ends_with(",hexmesh_seconds_igm"), "{header}");
        let json: serde_json::Value = serde_json::from_str(&s.to_json()).unwrap();
        assert!(json["hexmesh"]["quality"]["min"].is_number());
        let without: serde_json::Value =
            serde_json::from_str(&Statistics::default().to_json()).unwrap();
        assert!(without.get("hexmesh").is_none());
    }
}

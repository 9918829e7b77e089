//! Finds the first non-finite number (NaN, +-inf) in a `Serialize` value, with its path.
//!
//! serde_json writes NaN and infinities as `null`, indistinguishable from an absent value, so a
//! NaN that leaked into a result would read as "not computed". `--json` output is checked with
//! this before it is printed when `STAGESIM_STRICT_JSON` is set (the property test sets it): a
//! non-finite number is then an error naming its path instead of a silent `null`.

use serde::ser::{self, Serialize};
use std::fmt;

/// Where the first non-finite number sits (`mission.success.probability`), and its value.
#[derive(Debug)]
pub struct NonFinite {
    /// Dotted path of fields and `[index]`es.
    pub path: String,
    /// The value (NaN or an infinity).
    pub value: f64,
}

/// The first non-finite number in `value`, if any.
pub fn first_non_finite(value: &impl Serialize) -> Option<NonFinite> {
    let mut c = Checker { path: Vec::new() };
    match value.serialize(&mut c) {
        Ok(()) => None,
        Err(Found::NonFinite(n)) => Some(n),
        Err(Found::Other(_)) => None,
    }
}

/// Why the walk stopped.
#[derive(Debug)]
enum Found {
    /// A non-finite number.
    NonFinite(NonFinite),
    /// A custom error of a `Serialize` impl (not ours to judge).
    Other(String),
}

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Found::NonFinite(n) => write!(f, "{} = {}", n.path, n.value),
            Found::Other(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for Found {}

impl ser::Error for Found {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Found::Other(msg.to_string())
    }
}

/// A serializer that writes nothing and stops at the first non-finite float.
struct Checker {
    path: Vec<String>,
}

impl Checker {
    fn float(&self, v: f64) -> Result<(), Found> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(Found::NonFinite(NonFinite { path: self.path.join("."), value: v }))
        }
    }

    fn nested<T: Serialize + ?Sized>(&mut self, name: String, v: &T) -> Result<(), Found> {
        self.path.push(name);
        let r = v.serialize(&mut *self);
        self.path.pop();
        r
    }
}

/// Compound values: sequences count their index, maps and structs name their key.
struct Compound<'a> {
    c: &'a mut Checker,
    index: usize,
    key: String,
}

impl Compound<'_> {
    fn element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Found> {
        let name = format!("[{}]", self.index);
        self.index += 1;
        self.c.nested(name, v)
    }
}

macro_rules! ok {
    ($($name:ident: $t:ty),*) => {
        $(fn $name(self, _: $t) -> Result<(), Found> { Ok(()) })*
    };
}

impl<'a> ser::Serializer for &'a mut Checker {
    type Ok = ();
    type Error = Found;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Compound<'a>;
    type SerializeTupleStruct = Compound<'a>;
    type SerializeTupleVariant = Compound<'a>;
    type SerializeMap = Compound<'a>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Compound<'a>;

    ok!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_char: char, serialize_str: &str, serialize_bytes: &[u8]);

    fn serialize_f32(self, v: f32) -> Result<(), Found> {
        self.float(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), Found> {
        self.float(v)
    }
    fn serialize_none(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Found> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<(), Found> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<(), Found> {
        self.nested(variant.to_string(), v)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Compound<'a>, Found> {
        Ok(Compound { c: self, index: 0, key: String::new() })
    }
    fn serialize_tuple(self, _: usize) -> Result<Compound<'a>, Found> {
        Ok(Compound { c: self, index: 0, key: String::new() })
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Found> {
        Ok(Compound { c: self, index: 0, key: String::new() })
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, Found> {
        Ok(Compound { c: self, index: 0, key: String::new() })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Compound<'a>, Found> {
        Ok(Compound { c: self, index: 0, key: String::new() })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Found> {
        Ok(Compound { c: self, index: 0, key: String::new() })
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, Found> {
        Ok(Compound { c: self, index: 0, key: String::new() })
    }
}

macro_rules! sequence {
    ($($tr:ident :: $f:ident),*) => {
        $(impl ser::$tr for Compound<'_> {
            type Ok = ();
            type Error = Found;
            fn $f<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Found> {
                self.element(v)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        })*
    };
}

sequence!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

macro_rules! fields {
    ($($tr:ident),*) => {
        $(impl ser::$tr for Compound<'_> {
            type Ok = ();
            type Error = Found;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                v: &T,
            ) -> Result<(), Found> {
                self.c.nested(key.to_string(), v)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        })*
    };
}

fields!(SerializeStruct, SerializeStructVariant);

impl ser::SerializeMap for Compound<'_> {
    type Ok = ();
    type Error = Found;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Found> {
        // The key as text (a string, or a number written as JSON).
        self.key = match serde_json::to_value(key) {
            Ok(serde_json::Value::String(s)) => s,
            Ok(v) => v.to_string(),
            Err(_) => format!("[{}]", self.index),
        };
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Found> {
        self.index += 1;
        let key = std::mem::take(&mut self.key);
        self.c.nested(key, v)
    }
    fn end(self) -> Result<(), Found> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize)]
    struct Inner {
        ok: f64,
        values: Vec<f64>,
    }

    #[derive(serde::Serialize)]
    struct Outer {
        name: &'static str,
        inner: Option<Inner>,
    }

    #[test]
    fn finds_the_path_of_a_nan() {
        let o = Outer { name: "x", inner: Some(Inner { ok: 1.0, values: vec![2.0, f64::NAN] }) };
        let n = first_non_finite(&o).unwrap();
        assert_eq!(n.path, "inner.values.[1]");
        assert!(n.value.is_nan());
        let fine = Outer { name: "x", inner: Some(Inner { ok: 1.0, values: vec![2.0] }) };
        assert!(first_non_finite(&fine).is_none());
        let map = serde_json::json!({ "a": [1.0, 2.0] });
        assert!(first_non_finite(&map).is_none());
        let inf = std::collections::BTreeMap::from([("k", f64::INFINITY)]);
        assert_eq!(first_non_finite(&inf).unwrap().path, "k");
    }
}

//! A scenario value that is either given or left to the design rule (`"auto"`).

use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize, Serializer};
use std::fmt;
use std::marker::PhantomData;

/// A number the scenario gives, or `"auto"`: the design resolution applies its documented rule
/// once (e.g. the stage count the target needs, the stage height of thesis eq 3.41), and every
/// analysis sees that one value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OrAuto<T> {
    /// Given in the scenario.
    Value(T),
    /// Left to the design rule.
    Auto,
}

/// The numbers an [`OrAuto`] can hold, read from a TOML integer or float.
pub trait Number: Copy + fmt::Display + Serialize {
    /// From a TOML integer; `None` when it does not fit.
    fn from_i64(v: i64) -> Option<Self>;
    /// From a TOML float; `None` when the type needs a whole number.
    fn from_f64(v: f64) -> Option<Self>;
    /// What the type accepts, in words (for the type error).
    const EXPECTED: &'static str;
}

impl Number for u32 {
    fn from_i64(v: i64) -> Option<Self> {
        u32::try_from(v).ok()
    }
    fn from_f64(_: f64) -> Option<Self> {
        None
    }
    const EXPECTED: &'static str = "a whole number or \"auto\"";
}

impl Number for f64 {
    fn from_i64(v: i64) -> Option<Self> {
        Some(v as f64)
    }
    fn from_f64(v: f64) -> Option<Self> {
        Some(v)
    }
    const EXPECTED: &'static str = "a number or \"auto\"";
}

impl<T: Number> Serialize for OrAuto<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            OrAuto::Value(v) => v.serialize(s),
            OrAuto::Auto => s.serialize_str("auto"),
        }
    }
}

impl<'de, T: Number> Deserialize<'de> for OrAuto<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(PhantomData<T>);
        impl<T: Number> Visitor<'_> for V<T> {
            type Value = OrAuto<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(T::EXPECTED)
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                T::from_i64(v)
                    .map(OrAuto::Value)
                    .ok_or_else(|| E::invalid_value(de::Unexpected::Signed(v), &self))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                let i = i64::try_from(v)
                    .map_err(|_| E::invalid_value(de::Unexpected::Unsigned(v), &self))?;
                self.visit_i64(i)
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
                T::from_f64(v)
                    .map(OrAuto::Value)
                    .ok_or_else(|| E::invalid_type(de::Unexpected::Float(v), &self))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                if v.eq_ignore_ascii_case("auto") {
                    Ok(OrAuto::Auto)
                } else {
                    Err(E::invalid_value(de::Unexpected::Str(v), &self))
                }
            }
        }
        d.deserialize_any(V(PhantomData))
    }
}

impl<T: fmt::Display> fmt::Display for OrAuto<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OrAuto::Value(v) => v.fmt(f),
            OrAuto::Auto => f.write_str("auto"),
        }
    }
}

//! JSON objects read as ordered lists of entries, so a duplicate key is seen and
//! refused (a map would silently keep the last).

use serde::de::{Deserialize, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use std::fmt;

/// A JSON object read as an ordered list of entries, so duplicate keys can be seen
/// (a map would silently keep the last).
pub(super) struct Entries(pub(super) Vec<(String, serde_json::Value)>);

impl<'de> Deserialize<'de> for Entries {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Entries, D::Error> {
        deserializer.deserialize_map(EntriesVisitor)
    }
}

struct EntriesVisitor;

impl<'de> Visitor<'de> for EntriesVisitor {
    type Value = Entries;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON object")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Entries, A::Error> {
        let mut entries = Vec::with_capacity(map.size_hint().unwrap_or(4).min(64));
        while let Some(entry) = map.next_entry::<String, serde_json::Value>()? {
            entries.push(entry);
        }
        Ok(Entries(entries))
    }
}

/// A [`Visitor`]'s methods for the JSON scalars, each answering `$wrong(kind)`: for a
/// visitor that accepts one shape of value and says what else it got.
macro_rules! other_json_values {
    ($wrong:path) => {
        fn visit_bool<E>(self, _: bool) -> Result<Self::Value, E> {
            Ok($wrong("a boolean"))
        }
        fn visit_i64<E>(self, _: i64) -> Result<Self::Value, E> {
            Ok($wrong("a number"))
        }
        fn visit_u64<E>(self, _: u64) -> Result<Self::Value, E> {
            Ok($wrong("a number"))
        }
        fn visit_f64<E>(self, _: f64) -> Result<Self::Value, E> {
            Ok($wrong("a number"))
        }
        fn visit_str<E>(self, _: &str) -> Result<Self::Value, E> {
            Ok($wrong("a string"))
        }
        fn visit_unit<E>(self) -> Result<Self::Value, E> {
            Ok($wrong("null"))
        }
    };
}
pub(crate) use other_json_values;

/// A JSON value that should be an object of parameters: its entries in order (so a
/// duplicate key is seen and refused), or what kind of value it was instead.
#[derive(Debug, Clone, PartialEq)]
pub enum JsonItem {
    Object(Vec<(String, serde_json::Value)>),
    NotAnObject(&'static str),
}

impl<'de> Deserialize<'de> for JsonItem {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<JsonItem, D::Error> {
        struct ItemVisitor;
        impl<'de> Visitor<'de> for ItemVisitor {
            type Value = JsonItem;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a JSON value")
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<JsonItem, A::Error> {
                let Entries(entries) = EntriesVisitor.visit_map(map)?;
                Ok(JsonItem::Object(entries))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<JsonItem, A::Error> {
                while seq.next_element::<IgnoredAny>()?.is_some() {}
                Ok(JsonItem::NotAnObject("an array"))
            }
            other_json_values!(JsonItem::NotAnObject);
        }
        deserializer.deserialize_any(ItemVisitor)
    }
}

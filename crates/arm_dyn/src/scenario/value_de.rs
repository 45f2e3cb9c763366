//! A serde `Deserializer` over a borrowed [`toml::Value`] that knows where it is.
//!
//! Scenario files arrive either as TOML text or, from Python, as a `toml::Value` built
//! from a `tomllib` dict; both go through this deserializer, so they give the same result
//! and the same errors. Every error carries the key path of the offending value
//! (`obstacles[2].radius`, `controller.E[1]`): the path is prepended segment by segment as
//! the error travels out of nested tables and arrays, and serde's "missing field" and
//! "unknown field" errors name their key.
//!
//! # Tagged tables
//!
//! Enums use serde's default (externally tagged) derive, and this deserializer maps them
//! onto the flat TOML style `{ kind = "fuzzy", E = [1.5, 3.0] }`: for an enum listed in
//! [`Layout::tags`] of the layout given to [`from_value`], the variant is the string under
//! the tag key and the variant's fields are the table's other keys (with their own paths).
//! A tag may have a default variant, used when the key is absent. A plain string is a unit
//! variant (`integrator = "rk4"`, `motion = "static"`).
//!
//! # Flattened fields
//!
//! A struct field listed in [`Layout::flatten`] has no key of its own: its fields are the
//! parent table's keys that are not the parent's own fields (an obstacle's `shape = "disk"`
//! and `radius` sit beside its `center`; `torque_rate_limit` sits directly under
//! `[limits]`). Errors inside keep the parent's path (`obstacles[2].radius`).
//!
//! # Why a deserializer of our own
//!
//! serde's own answer to both layouts (`#[serde(tag = "...")]`, `#[serde(flatten)]`) buffers
//! the table before it knows the target type, which loses the key path of every error
//! inside (`serde_path_to_error` cannot see through the buffer either) and does not allow
//! `deny_unknown_fields`. Here the path is exact and every unknown key is an error.
//! [`crate::scenario::value_ser`] writes the same layout back.
//!
//! Arrays must have exactly the length the target expects (extra elements are an error).
//! TOML has no null: an `Option` field is `None` only when its key is absent.

use core::fmt;
use serde::de::{
    self, DeserializeSeed, Deserializer, EnumAccess, IntoDeserializer, MapAccess, SeqAccess,
    VariantAccess, Visitor,
};
use toml::Value;

/// One step of a key path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathSegment {
    /// A table key.
    Key(String),
    /// An array index.
    Index(usize),
}

/// Renders a path as `a.b[2].c` (empty for the document itself).
pub fn render_path(path: &[PathSegment]) -> String {
    let mut s = String::new();
    for seg in path {
        match seg {
            PathSegment::Key(k) => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(k);
            }
            PathSegment::Index(i) => {
                s.push('[');
                s.push_str(&i.to_string());
                s.push(']');
            }
        }
    }
    s
}

/// A deserialization error with the key path where it happened.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PathError {
    /// Where (outermost first).
    pub path: Vec<PathSegment>,
    /// What went wrong, and what was expected.
    pub message: String,
}

impl PathError {
    fn at(mut self, seg: PathSegment) -> Self {
        self.path.insert(0, seg);
        self
    }

    fn key(message: impl Into<String>, key: &str) -> Self {
        Self {
            path: vec![PathSegment::Key(key.to_owned())],
            message: message.into(),
        }
    }

    /// The rendered path, e.g. `"obstacles[2].radius"`.
    pub fn path_string(&self) -> String {
        render_path(&self.path)
    }
}

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.path_string(), self.message)
        }
    }
}

impl std::error::Error for PathError {}

fn one_of(names: &'static [&'static str]) -> String {
    if names.is_empty() {
        return "no keys".to_owned();
    }
    let list: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    format!("one of {}", list.join(", "))
}

impl de::Error for PathError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Self {
            path: Vec::new(),
            message: msg.to_string(),
        }
    }

    fn missing_field(field: &'static str) -> Self {
        Self::key("missing required key", field)
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        Self {
            path: Vec::new(),
            message: format!("unknown key `{field}`, expected {}", one_of(expected)),
        }
    }

    fn unknown_variant(variant: &str, expected: &'static [&'static str]) -> Self {
        Self {
            path: Vec::new(),
            message: format!("unknown value \"{variant}\", expected {}", {
                let list: Vec<String> = expected.iter().map(|n| format!("\"{n}\"")).collect();
                format!("one of {}", list.join(", "))
            }),
        }
    }
}

/// The file layout of a schema: which enums are tagged tables and which struct fields are
/// flattened into their parent (module docs). Names are the Rust type and field names as
/// serde sees them.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    /// `(enum name, tag key, default variant)`.
    pub tags: &'static [(&'static str, &'static str, Option<&'static str>)],
    /// `(struct name, field name)`.
    pub flatten: &'static [(&'static str, &'static str)],
}

impl Layout {
    /// The tag rule of enum `name`.
    pub fn tag_rule(&self, name: &str) -> Option<(&'static str, Option<&'static str>)> {
        self.tags
            .iter()
            .find(|(n, _, _)| *n == name)
            .map(|&(_, tag, default)| (tag, default))
    }

    /// The tag key of enum `name`, if it is a tagged table.
    pub fn tag_of(&self, name: &str) -> Option<&'static str> {
        self.tag_rule(name).map(|(tag, _)| tag)
    }

    /// Whether field `field` of struct `name` is flattened.
    pub fn is_flattened(&self, name: &str, field: &str) -> bool {
        self.flatten.iter().any(|&(s, f)| s == name && f == field)
    }

    fn flattened_field(&self, name: &str) -> Option<&'static str> {
        self.flatten
            .iter()
            .find(|(s, _)| *s == name)
            .map(|&(_, f)| f)
    }
}

type Tags = &'static Layout;

/// Deserializes `T` from `value` in the file layout `layout` (module docs).
pub fn from_value<T: de::DeserializeOwned>(
    value: &Value,
    layout: &'static Layout,
) -> Result<T, PathError> {
    T::deserialize(ValueDe {
        value,
        skip: None,
        tags: layout,
    })
}

fn kind_of(v: &Value) -> de::Unexpected<'_> {
    match v {
        Value::String(s) => de::Unexpected::Str(s),
        Value::Integer(i) => de::Unexpected::Signed(*i),
        Value::Float(f) => de::Unexpected::Float(*f),
        Value::Boolean(b) => de::Unexpected::Bool(*b),
        Value::Datetime(_) => de::Unexpected::Other("a datetime"),
        Value::Array(_) => de::Unexpected::Seq,
        Value::Table(_) => de::Unexpected::Map,
    }
}

/// The deserializer of one value. `skip` hides a table key (the tag of a tagged table).
#[derive(Clone, Copy)]
struct ValueDe<'a> {
    value: &'a Value,
    skip: Option<&'a str>,
    tags: Tags,
}

impl<'de> Deserializer<'de> for ValueDe<'_> {
    type Error = PathError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, PathError> {
        match self.value {
            Value::String(s) => visitor.visit_str(s),
            Value::Integer(i) => visitor.visit_i64(*i),
            Value::Float(f) => visitor.visit_f64(*f),
            Value::Boolean(b) => visitor.visit_bool(*b),
            Value::Datetime(d) => visitor.visit_string(d.to_string()),
            Value::Array(a) => {
                let mut seq = SeqDe {
                    items: a,
                    next: 0,
                    tags: self.tags,
                };
                let out = visitor.visit_seq(&mut seq)?;
                if seq.next < a.len() {
                    return Err(de::Error::invalid_length(
                        a.len(),
                        &format!("at most {} elements", seq.next).as_str(),
                    ));
                }
                Ok(out)
            }
            Value::Table(t) => visitor.visit_map(MapDe {
                iter: t.iter(),
                skip: self.skip,
                flattened: None,
                current: None,
                tags: self.tags,
            }),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, PathError> {
        visitor.visit_some(self)
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, PathError> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, PathError> {
        match self.value {
            Value::String(s) => visitor.visit_enum(s.as_str().into_deserializer()),
            Value::Table(t) => {
                let Some((tag, default)) = self.tags.tag_rule(name) else {
                    return Err(de::Error::invalid_type(
                        de::Unexpected::Map,
                        &format!("a string, {}", one_of(variants)).as_str(),
                    ));
                };
                let variant = match t.get(tag) {
                    Some(Value::String(s)) => s.as_str(),
                    Some(other) => {
                        let e: PathError = de::Error::invalid_type(
                            kind_of(other),
                            &format!("a string, {}", one_of(variants)).as_str(),
                        );
                        return Err(e.at(PathSegment::Key(tag.to_owned())));
                    }
                    None => match default {
                        Some(d) => d,
                        None => {
                            return Err(PathError::key(
                                format!("missing required key, expected {}", one_of(variants)),
                                tag,
                            ))
                        }
                    },
                };
                visitor.visit_enum(TaggedEnum {
                    variant,
                    table: self.value,
                    tag,
                    tags: self.tags,
                })
            }
            other => Err(de::Error::invalid_type(
                kind_of(other),
                &format!("a string or a table, {}", one_of(variants)).as_str(),
            )),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, PathError> {
        let (Some(flat), Value::Table(t)) = (self.tags.flattened_field(name), self.value) else {
            return self.deserialize_any(visitor);
        };
        // The struct's own keys stay; every other key goes into the flattened field's
        // virtual table (module docs).
        let mut own = toml::Table::new();
        let mut rest = toml::Table::new();
        for (k, v) in t {
            if Some(k.as_str()) == self.skip {
                continue;
            }
            if fields.contains(&k.as_str()) && k != flat {
                own.insert(k.clone(), v.clone());
            } else {
                rest.insert(k.clone(), v.clone());
            }
        }
        own.insert(flat.to_owned(), Value::Table(rest));
        visitor.visit_map(MapDe {
            iter: own.iter(),
            skip: None,
            flattened: Some(flat),
            current: None,
            tags: self.tags,
        })
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf unit unit_struct seq tuple tuple_struct map identifier
        ignored_any
    }
}

struct SeqDe<'a> {
    items: &'a [Value],
    next: usize,
    tags: Tags,
}

impl<'de> SeqAccess<'de> for SeqDe<'_> {
    type Error = PathError;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, PathError> {
        let Some(value) = self.items.get(self.next) else {
            return Ok(None);
        };
        let i = self.next;
        self.next += 1;
        seed.deserialize(ValueDe {
            value,
            skip: None,
            tags: self.tags,
        })
        .map(Some)
        .map_err(|e| e.at(PathSegment::Index(i)))
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len() - self.next)
    }
}

struct MapDe<'a> {
    iter: toml::map::Iter<'a, String, Value>,
    skip: Option<&'a str>,
    /// The key of a flattened field's virtual table: not a path segment.
    flattened: Option<&'a str>,
    current: Option<(&'a str, &'a Value)>,
    tags: Tags,
}

impl<'de> MapAccess<'de> for MapDe<'_> {
    type Error = PathError;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, PathError> {
        loop {
            let Some((k, v)) = self.iter.next() else {
                return Ok(None);
            };
            if Some(k.as_str()) == self.skip {
                continue;
            }
            self.current = Some((k, v));
            let key: de::value::StrDeserializer<'_, PathError> = de::value::StrDeserializer::new(k);
            return seed
                .deserialize(key)
                .map(Some)
                .map_err(|e| e.at(PathSegment::Key(k.clone())));
        }
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, PathError> {
        let (k, value) = self
            .current
            .take()
            .ok_or_else(|| <PathError as de::Error>::custom("value requested before its key"))?;
        let out = seed.deserialize(ValueDe {
            value,
            skip: None,
            tags: self.tags,
        });
        if Some(k) == self.flattened {
            out
        } else {
            out.map_err(|e| e.at(PathSegment::Key(k.to_owned())))
        }
    }
}

struct TaggedEnum<'a> {
    variant: &'a str,
    table: &'a Value,
    tag: &'static str,
    tags: Tags,
}

impl<'de, 'a> EnumAccess<'de> for TaggedEnum<'a> {
    type Error = PathError;
    type Variant = TaggedVariant<'a>;

    fn variant_seed<V: DeserializeSeed<'de>>(
        self,
        seed: V,
    ) -> Result<(V::Value, TaggedVariant<'a>), PathError> {
        let name: de::value::StrDeserializer<'_, PathError> =
            de::value::StrDeserializer::new(self.variant);
        let v = seed
            .deserialize(name)
            .map_err(|e| e.at(PathSegment::Key(self.tag.to_owned())))?;
        Ok((
            v,
            TaggedVariant {
                variant: self.variant,
                table: self.table,
                tag: self.tag,
                tags: self.tags,
            },
        ))
    }
}

struct TaggedVariant<'a> {
    variant: &'a str,
    table: &'a Value,
    tag: &'static str,
    tags: Tags,
}

impl<'de> VariantAccess<'de> for TaggedVariant<'_> {
    type Error = PathError;

    fn unit_variant(self) -> Result<(), PathError> {
        if let Value::Table(t) = self.table {
            if let Some(k) = t.keys().find(|k| k.as_str() != self.tag) {
                return Err(PathError::key(
                    format!(
                        "unknown key `{k}`: `{} = \"{}\"` takes no other key",
                        self.tag, self.variant
                    ),
                    k,
                ));
            }
        }
        Ok(())
    }

    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<T::Value, PathError> {
        seed.deserialize(ValueDe {
            value: self.table,
            skip: Some(self.tag),
            tags: self.tags,
        })
    }

    fn tuple_variant<V: Visitor<'de>>(
        self,
        _len: usize,
        _visitor: V,
    ) -> Result<V::Value, PathError> {
        Err(de::Error::custom(
            "tuple variants are not supported in scenario files",
        ))
    }

    fn struct_variant<V: Visitor<'de>>(
        self,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, PathError> {
        ValueDe {
            value: self.table,
            skip: Some(self.tag),
            tags: self.tags,
        }
        .deserialize_any(visitor)
    }
}

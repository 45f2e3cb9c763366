//! A serde `Serializer` into a plain tree ([`Node`]) that writes the scenario file layout:
//! the inverse of [`crate::scenario::value_de`], driven by the same [`Layout`]. The tree
//! becomes TOML ([`to_value`], `None` fields left out: TOML has no null) or, in the Python
//! binding, dicts and lists (`None` kept), so scenarios, settings, metrics and results reach
//! every front through their serde derives, never through a hand-kept copy of their fields.
//!
//! Why not `toml::Value::try_from`: serde's derive writes enums externally tagged
//! (`{ disk = { radius = 0.1 } }`) and nested structs as nested tables, while scenario files
//! are flat (`{ shape = "disk", radius = 0.1 }`, `torque_rate_limit` directly under
//! `[limits]`). This serializer sees each enum's and struct's name and applies the layout:
//! a tagged enum becomes its variant's table with the tag key in front (a unit variant is
//! its name, a string, except as a flattened field: `{ tag = name }`), a flattened field's
//! table is merged into its parent.
//!
//! Errors are plain messages ([`SerError`]); with the crate's own types they cannot happen
//! except for a map key that is not a string, or (TOML only) an integer beyond `i64` or a
//! `None` inside an array.

use core::fmt;
use serde::ser::{self, Serialize};

use crate::scenario::value_de::Layout;

/// A serialized value: what serde's data model becomes in a scenario file's layout.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// `None` or a unit.
    None,
    /// A boolean.
    Bool(bool),
    /// A signed integer.
    Int(i64),
    /// An unsigned integer beyond `i64::MAX`.
    UInt(u64),
    /// A float (any, NaN and infinities included).
    Float(f64),
    /// A string.
    Str(String),
    /// A sequence or tuple.
    Seq(Vec<Node>),
    /// A map or struct, in field order.
    Map(Vec<(String, Node)>),
}

type Value = Node;

/// `value` as a [`Node`] tree in the layout `layout` (module docs).
pub fn to_node<T: Serialize + ?Sized>(
    value: &T,
    layout: &'static Layout,
) -> Result<Node, SerError> {
    value.serialize(ValueSer::of(layout))
}

/// `value` as a TOML value in the layout `layout`, `None` fields left out; `None` for a
/// value that is itself `None`.
pub fn to_value<T: Serialize + ?Sized>(
    value: &T,
    layout: &'static Layout,
) -> Result<Option<toml::Value>, SerError> {
    to_node(value, layout).and_then(|n| n.into_toml())
}

impl Node {
    /// The TOML value; `None` for [`Node::None`]. Map entries holding `None` are left out.
    pub fn into_toml(self) -> Result<Option<toml::Value>, SerError> {
        Ok(Some(match self {
            Node::None => return Ok(None),
            Node::Bool(b) => toml::Value::Boolean(b),
            Node::Int(i) => toml::Value::Integer(i),
            Node::UInt(u) => {
                return Err(SerError(format!(
                    "integer {u} does not fit TOML's 64-bit integers"
                )))
            }
            Node::Float(f) => toml::Value::Float(f),
            Node::Str(s) => toml::Value::String(s),
            Node::Seq(items) => {
                let mut a = toml::value::Array::with_capacity(items.len());
                for (i, n) in items.into_iter().enumerate() {
                    match n.into_toml()? {
                        Some(v) => a.push(v),
                        None => {
                            return Err(SerError(format!(
                                "array element {i} is None, which TOML cannot write"
                            )))
                        }
                    }
                }
                toml::Value::Array(a)
            }
            Node::Map(entries) => {
                let mut t = toml::Table::new();
                for (k, n) in entries {
                    if let Some(v) = n.into_toml()? {
                        t.insert(k, v);
                    }
                }
                toml::Value::Table(t)
            }
        }))
    }
}

/// Inserts or replaces `key` in a map's entries.
fn insert(entries: &mut Vec<(String, Node)>, key: String, value: Node) {
    match entries.iter_mut().find(|(k, _)| *k == key) {
        Some(e) => e.1 = value,
        None => entries.push((key, value)),
    }
}

/// Why a value could not be written as TOML.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SerError(pub String);

impl fmt::Display for SerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SerError {}

impl ser::Error for SerError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        SerError(msg.to_string())
    }
}

#[derive(Clone, Copy)]
struct ValueSer {
    layout: &'static Layout,
    /// The value of a flattened field: a unit variant of a tagged enum is then written as
    /// `{ tag = variant }`, so that its tag lands in the parent's table (`stop =
    /// "inelastic"` beside a joint limit's `min` and `max`); elsewhere it stays a string.
    flattened: bool,
}

impl ValueSer {
    /// The serializer of a value that is not a flattened field's.
    fn of(layout: &'static Layout) -> Self {
        Self {
            layout,
            flattened: false,
        }
    }
}

/// Builds the table of a variant in the file layout: tagged (`{ tag = variant, ..fields }`)
/// if the enum has a tag, else externally (`{ variant = fields }`).
fn variant_table(
    layout: &Layout,
    name: &str,
    variant: &'static str,
    fields: Value,
) -> Result<Value, SerError> {
    match layout.tag_of(name) {
        Some(tag) => {
            let mut t = vec![(tag.to_owned(), Node::Str(variant.to_owned()))];
            match fields {
                Node::None => {}
                Node::Map(f) => {
                    for (k, v) in f {
                        insert(&mut t, k, v);
                    }
                }
                other => {
                    return Err(SerError(format!(
                    "variant `{variant}` of `{name}` must hold a table to be tagged, got {other:?}"
                )))
                }
            }
            Ok(Node::Map(t))
        }
        None => Ok(Node::Map(vec![(variant.to_owned(), fields)])),
    }
}

impl ser::Serializer for ValueSer {
    type Ok = Value;
    type Error = SerError;
    type SerializeSeq = SeqSer;
    type SerializeTuple = SeqSer;
    type SerializeTupleStruct = SeqSer;
    type SerializeTupleVariant = ser::Impossible<Value, SerError>;
    type SerializeMap = MapSer;
    type SerializeStruct = StructSer;
    type SerializeStructVariant = StructSer;

    fn serialize_bool(self, v: bool) -> Result<Value, SerError> {
        Ok(Node::Bool(v))
    }
    fn serialize_i8(self, v: i8) -> Result<Value, SerError> {
        self.serialize_i64(i64::from(v))
    }
    fn serialize_i16(self, v: i16) -> Result<Value, SerError> {
        self.serialize_i64(i64::from(v))
    }
    fn serialize_i32(self, v: i32) -> Result<Value, SerError> {
        self.serialize_i64(i64::from(v))
    }
    fn serialize_i64(self, v: i64) -> Result<Value, SerError> {
        Ok(Node::Int(v))
    }
    fn serialize_u8(self, v: u8) -> Result<Value, SerError> {
        self.serialize_i64(i64::from(v))
    }
    fn serialize_u16(self, v: u16) -> Result<Value, SerError> {
        self.serialize_i64(i64::from(v))
    }
    fn serialize_u32(self, v: u32) -> Result<Value, SerError> {
        self.serialize_i64(i64::from(v))
    }
    fn serialize_u64(self, v: u64) -> Result<Value, SerError> {
        Ok(i64::try_from(v).map_or(Node::UInt(v), Node::Int))
    }
    fn serialize_f32(self, v: f32) -> Result<Value, SerError> {
        self.serialize_f64(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<Value, SerError> {
        Ok(Node::Float(v))
    }
    fn serialize_char(self, v: char) -> Result<Value, SerError> {
        Ok(Node::Str(v.to_string()))
    }
    fn serialize_str(self, v: &str) -> Result<Value, SerError> {
        Ok(Node::Str(v.to_owned()))
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<Value, SerError> {
        Ok(Node::Seq(
            v.iter().map(|&b| Node::Int(i64::from(b))).collect(),
        ))
    }
    fn serialize_none(self) -> Result<Value, SerError> {
        Ok(Node::None)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<Value, SerError> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<Value, SerError> {
        Ok(Node::None)
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Result<Value, SerError> {
        Ok(Node::None)
    }
    fn serialize_unit_variant(
        self,
        name: &'static str,
        _index: u32,
        variant: &'static str,
    ) -> Result<Value, SerError> {
        let v = Node::Str(variant.to_owned());
        match self.layout.tag_of(name) {
            Some(tag) if self.flattened => Ok(Node::Map(vec![(tag.to_owned(), v)])),
            _ => Ok(v),
        }
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        value: &T,
    ) -> Result<Value, SerError> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        name: &'static str,
        _index: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<Value, SerError> {
        let inner = value.serialize(ValueSer::of(self.layout))?;
        variant_table(self.layout, name, variant, inner)
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<SeqSer, SerError> {
        Ok(SeqSer {
            items: Vec::with_capacity(len.unwrap_or(0)),
            layout: self.layout,
        })
    }
    fn serialize_tuple(self, len: usize) -> Result<SeqSer, SerError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_struct(self, _name: &'static str, len: usize) -> Result<SeqSer, SerError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_variant(
        self,
        name: &'static str,
        _index: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<Self::SerializeTupleVariant, SerError> {
        Err(SerError(format!(
            "tuple variant `{name}::{variant}` has no TOML layout"
        )))
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<MapSer, SerError> {
        Ok(MapSer {
            table: Vec::new(),
            key: None,
            layout: self.layout,
        })
    }
    fn serialize_struct(self, name: &'static str, _len: usize) -> Result<StructSer, SerError> {
        Ok(StructSer {
            table: Vec::new(),
            name,
            variant: None,
            layout: self.layout,
        })
    }
    fn serialize_struct_variant(
        self,
        name: &'static str,
        _index: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<StructSer, SerError> {
        Ok(StructSer {
            table: Vec::new(),
            name,
            variant: Some(variant),
            layout: self.layout,
        })
    }
}

struct SeqSer {
    items: Vec<Value>,
    layout: &'static Layout,
}

impl SeqSer {
    fn push<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        let v = value.serialize(ValueSer::of(self.layout))?;
        self.items.push(v);
        Ok(())
    }
}

/// The three sequence traits of serde differ only in the element method's name.
macro_rules! seq_impl {
    ($trait:ident, $method:ident) => {
        impl ser::$trait for SeqSer {
            type Ok = Value;
            type Error = SerError;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
                self.push(value)
            }
            fn end(self) -> Result<Value, SerError> {
                Ok(Node::Seq(self.items))
            }
        }
    };
}

seq_impl!(SerializeSeq, serialize_element);
seq_impl!(SerializeTuple, serialize_element);
seq_impl!(SerializeTupleStruct, serialize_field);

struct MapSer {
    table: Vec<(String, Node)>,
    key: Option<String>,
    layout: &'static Layout,
}

impl ser::SerializeMap for MapSer {
    type Ok = Value;
    type Error = SerError;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), SerError> {
        match key.serialize(ValueSer::of(self.layout))? {
            Node::Str(s) => {
                self.key = Some(s);
                Ok(())
            }
            other => Err(SerError(format!("a key must be a string, got {other:?}"))),
        }
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), SerError> {
        let key = self
            .key
            .take()
            .ok_or_else(|| SerError("map value before its key".to_owned()))?;
        let v = value.serialize(ValueSer::of(self.layout))?;
        insert(&mut self.table, key, v);
        Ok(())
    }
    fn end(self) -> Result<Value, SerError> {
        Ok(Node::Map(self.table))
    }
}

struct StructSer {
    table: Vec<(String, Node)>,
    name: &'static str,
    variant: Option<&'static str>,
    layout: &'static Layout,
}

impl StructSer {
    fn field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), SerError> {
        let flattened = self.variant.is_none() && self.layout.is_flattened(self.name, key);
        let v = value.serialize(ValueSer {
            layout: self.layout,
            flattened,
        })?;
        if flattened {
            match v {
                Node::Map(t) => {
                    for (k, x) in t {
                        insert(&mut self.table, k, x);
                    }
                }
                Node::None => {}
                other => {
                    return Err(SerError(format!(
                        "flattened field `{}.{key}` must be a table, got {other:?}",
                        self.name
                    )))
                }
            }
        } else {
            insert(&mut self.table, key.to_owned(), v);
        }
        Ok(())
    }

    fn finish(self) -> Result<Value, SerError> {
        match self.variant {
            None => Ok(Node::Map(self.table)),
            Some(variant) => variant_table(self.layout, self.name, variant, Node::Map(self.table)),
        }
    }
}

impl ser::SerializeStruct for StructSer {
    type Ok = Value;
    type Error = SerError;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), SerError> {
        self.field(key, value)
    }
    fn end(self) -> Result<Value, SerError> {
        self.finish()
    }
}

impl ser::SerializeStructVariant for StructSer {
    type Ok = Value;
    type Error = SerError;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), SerError> {
        self.field(key, value)
    }
    fn end(self) -> Result<Value, SerError> {
        self.finish()
    }
}

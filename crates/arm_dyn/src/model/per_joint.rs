//! Reading a per-joint value: `[joint 1, joint 2]`, or one number meaning the same value for
//! both joints (`kd = 10` is `kd = [10, 10]`). Used with `#[serde(deserialize_with)]` on the
//! `[f64; 2]` fields of the gain and limit types, so every scenario file, Python dict and
//! keyword argument accepts both forms. Writing always gives the pair.

use core::fmt;
use serde::de::{self, Deserializer, SeqAccess, Visitor};

struct PerJoint;

impl<'de> Visitor<'de> for PerJoint {
    type Value = [f64; 2];

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number or an array of 2 numbers [joint 1, joint 2]")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<[f64; 2], E> {
        Ok([v, v])
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<[f64; 2], E> {
        Ok([v as f64, v as f64])
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<[f64; 2], E> {
        Ok([v as f64, v as f64])
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<[f64; 2], A::Error> {
        let a: f64 = s
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let b: f64 = s
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(1, &self))?;
        if s.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(3, &self));
        }
        Ok([a, b])
    }
}

/// `[a, b]` or `a` (both joints).
pub fn per_joint<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
    d.deserialize_any(PerJoint)
}

/// An optional [`per_joint`] value (absent key: `None`).
pub fn per_joint_opt<'de, D: Deserializer<'de>>(d: D) -> Result<Option<[f64; 2]>, D::Error> {
    d.deserialize_any(PerJoint).map(Some)
}

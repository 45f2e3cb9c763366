//! The optional consequent tables of the fuzzy controller: the `table` key of a
//! `kind = "fuzzy"` `[controller]` (docs/design.md section 3).
//!
//! ```text
//! pub type ConsequentTable = [[f64; 6]; 5];   // rows BN SN Z SP BP of e_f, columns FL L CL CR R FR of d
//! pub fn joint_tables<'de, D>(d: D) -> Result<Option<[ConsequentTable; 2]>, D::Error>
//! pub fn check_tables(tables: &[ConsequentTable; 2]) -> Result<(), ArmError>
//! ```
//!
//! A table is dimensionless, like Table 2 (the controller multiplies it by the joint's
//! gain `K`, N m per unit), read with the same erratum (`e_f = q - q_d`, docs/design.md
//! section 1) and sign convention (positive: counter-clockwise; `d < 0`: obstacle on the
//! left). In a file it is either one 5 x 6 array for both joints or `[joint 1, joint 2]`
//! of them; absent means Table 2 (`fuzzy_core::paper::TABLE_2`), so the paper preset and
//! every file without the key behave bit-identically. Written back always per joint.

use core::fmt;
use serde::de::{self, Deserialize, Deserializer, SeqAccess, Visitor};

use crate::error::ArmError;

/// One joint's consequents: `[row of e_f: BN SN Z SP BP][column of d: FL L CL CR R FR]`.
pub type ConsequentTable = [[f64; 6]; 5];

/// The error names of the per-joint tables.
const NAMES: [&str; 2] = ["table[0]", "table[1]"];

/// An element of the outer array: a row (the one-table form) or a whole table (per joint).
enum Element {
    Row([f64; 6]),
    Table(ConsequentTable),
}

/// An entry of an element: a number (of a row) or a row of 6 (of a table); `None` for a row
/// of another length.
enum Item {
    Num(f64),
    Row(Option<[f64; 6]>),
}

struct ItemVisitor;

impl<'de> Visitor<'de> for ItemVisitor {
    type Value = Item;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(EXPECTED)
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Item, E> {
        Ok(Item::Num(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Item, E> {
        Ok(Item::Num(v as f64))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Item, E> {
        Ok(Item::Num(v as f64))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Item, A::Error> {
        let mut row = [0.0; 6];
        let mut n = 0;
        while let Some(v) = s.next_element::<f64>()? {
            if n == 6 {
                return Err(de::Error::invalid_length(7, &self));
            }
            row[n] = v;
            n += 1;
        }
        Ok(Item::Row((n == 6).then_some(row)))
    }
}

impl<'de> Deserialize<'de> for Item {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ItemVisitor)
    }
}

struct ElementVisitor;

impl<'de> Visitor<'de> for ElementVisitor {
    type Value = Element;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(EXPECTED)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Element, A::Error> {
        let mut nums = [0.0; 6];
        let mut rows = [[0.0; 6]; 5];
        let (mut n_nums, mut n_rows) = (0, 0);
        while let Some(item) = s.next_element::<Item>()? {
            match item {
                Item::Num(v) if n_rows == 0 && n_nums < 6 => {
                    nums[n_nums] = v;
                    n_nums += 1;
                }
                Item::Row(Some(r)) if n_nums == 0 && n_rows < 5 => {
                    rows[n_rows] = r;
                    n_rows += 1;
                }
                _ => return Err(de::Error::invalid_value(de::Unexpected::Seq, &self)),
            }
        }
        match (n_nums, n_rows) {
            (6, 0) => Ok(Element::Row(nums)),
            (0, 5) => Ok(Element::Table(rows)),
            _ => Err(de::Error::invalid_value(de::Unexpected::Seq, &self)),
        }
    }
}

impl<'de> Deserialize<'de> for Element {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_seq(ElementVisitor)
    }
}

struct Tables;

const EXPECTED: &str =
    "a 5 x 6 array of numbers (rows BN SN Z SP BP of e_f, columns FL L CL CR R FR of d) \
     for both joints, or [joint 1, joint 2] of them";

impl<'de> Visitor<'de> for Tables {
    type Value = Option<[ConsequentTable; 2]>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(EXPECTED)
    }

    fn visit_none<E: de::Error>(self) -> Result<Self::Value, E> {
        Ok(None)
    }

    fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
        Ok(None)
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        d.deserialize_any(Tables)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Self::Value, A::Error> {
        let mut rows = [[0.0; 6]; 5];
        let mut tables = [[[0.0; 6]; 5]; 2];
        let (mut n_rows, mut n_tables) = (0, 0);
        while let Some(el) = s.next_element::<Element>()? {
            match el {
                Element::Row(r) if n_tables == 0 && n_rows < 5 => {
                    rows[n_rows] = r;
                    n_rows += 1;
                }
                Element::Table(t) if n_rows == 0 && n_tables < 2 => {
                    tables[n_tables] = t;
                    n_tables += 1;
                }
                _ => return Err(de::Error::invalid_length(n_rows + n_tables + 1, &self)),
            }
        }
        match (n_rows, n_tables) {
            (5, 0) => Ok(Some([rows, rows])),
            (0, 2) => Ok(Some(tables)),
            (r, t) => Err(de::Error::invalid_length(r + t, &self)),
        }
    }
}

/// Reads the `table` key (module docs): a 5 x 6 array for both joints or two of them.
pub fn joint_tables<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<[ConsequentTable; 2]>, D::Error> {
    d.deserialize_any(Tables)
}

/// Every entry finite; the error names the joint's table (`"table[1]"`) and the value.
pub fn check_tables(tables: &[ConsequentTable; 2]) -> Result<(), ArmError> {
    for (name, t) in NAMES.iter().zip(tables) {
        if let Some(&v) = t.iter().flatten().find(|v| !v.is_finite()) {
            return Err(ArmError::OutOfRange {
                name,
                value: v,
                expected: "finite entries",
            });
        }
    }
    Ok(())
}

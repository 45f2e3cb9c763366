//! The paper's three scenes (docs/design.md section 5), compiled in from the shipped files
//! `scenarios/paper_case1a.toml`, `paper_case1b.toml` and `paper_case2.toml`, so Rust users,
//! tests and benches load the very files the Python package ships.

use core::fmt;
use core::str::FromStr;

use crate::scenario::{Scenario, ScenarioError};

/// One of the paper's cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PaperCase {
    /// Case 1a: a box and a disk; the arm folds and goes the long way round.
    Case1a,
    /// Case 1b: the box moved away; the arm goes nearly straight.
    Case1b,
    /// Case 2: Case 1b plus a disk rising at 0.3 m/s.
    Case2,
}

impl PaperCase {
    /// All three, in order.
    pub const ALL: [PaperCase; 3] = [PaperCase::Case1a, PaperCase::Case1b, PaperCase::Case2];

    /// `"1a"`, `"1b"` or `"2"`.
    pub const fn name(self) -> &'static str {
        match self {
            PaperCase::Case1a => "1a",
            PaperCase::Case1b => "1b",
            PaperCase::Case2 => "2",
        }
    }

    /// The shipped file's name.
    pub const fn file_name(self) -> &'static str {
        match self {
            PaperCase::Case1a => "paper_case1a.toml",
            PaperCase::Case1b => "paper_case1b.toml",
            PaperCase::Case2 => "paper_case2.toml",
        }
    }

    /// The shipped file's text.
    pub const fn toml(self) -> &'static str {
        match self {
            PaperCase::Case1a => include_str!("../../../../scenarios/paper_case1a.toml"),
            PaperCase::Case1b => include_str!("../../../../scenarios/paper_case1b.toml"),
            PaperCase::Case2 => include_str!("../../../../scenarios/paper_case2.toml"),
        }
    }

    /// The scenario. The shipped files are tested to load, so this does not fail.
    pub fn scenario(self) -> Scenario {
        Scenario::from_toml_str(self.toml())
            .unwrap_or_else(|e| unreachable!("shipped {} does not load: {e}", self.file_name()))
    }
}

impl fmt::Display for PaperCase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for PaperCase {
    type Err = ScenarioError;
    fn from_str(s: &str) -> Result<Self, ScenarioError> {
        PaperCase::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| {
                ScenarioError::invalid(
                    "case",
                    format!("unknown paper case \"{s}\", expected one of \"1a\", \"1b\", \"2\""),
                )
            })
    }
}

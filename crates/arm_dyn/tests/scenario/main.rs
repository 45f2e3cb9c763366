//! Integration tests of `arm_dyn::scenario`: parsing and writing scenario files, the file
//! layout of `value_de` / `value_ser` on schemas of their own, the random-scene generator,
//! fuzzing the parser, and the paper's cases as shipped.

#[path = "../common/mod.rs"]
mod common;

mod descriptions;
mod fuzz_scenario;
mod layout;
mod paper_cases;
mod parsing;
mod random;
mod rule_table;
mod safety_table;

//! Integration tests of `arm_dyn::scenario`: parsing and writing scenario files, the
//! random-scene generator, fuzzing the parser, and the paper's cases as shipped.

#[path = "../common/mod.rs"]
mod common;

mod fuzz_scenario;
mod paper_cases;
mod parsing;
mod random;

//! Helpers shared by arm_dyn's integration test targets (`model`, `geometry`, `control`,
//! `sim`, `scenario`). Each target compiles its own copy of this module
//! (`#[path = "../common/mod.rs"] mod common;`) and uses only part of it.
//!
//! * the shipped scenarios: [`scenarios_dir`], [`load`], [`run`], [`shipped`];
//! * the paper's scenes: [`PAPER_START`], [`PAPER_GOAL`], [`paper_obstacles`] (from
//!   [`PaperCase`], the shipped files compiled in);
//! * the robust preset's defaults before its tuned set, with which the limits of
//!   `tests/sim` were traced: [`untuned_robust_gains`], [`untuned_robust_safety`],
//!   [`with_untuned_robust_preset`]; the preset now: [`with_tuned_robust_preset`];
//! * [`proptest_config`], the case count of the long property tests (`PROPTEST_CASES`);
//! * [`counting_alloc`], the counting global allocator of the targets that check for
//!   allocations.
//!
//! Proptest keeps the failures of a test in `tests/<target>/x.rs` in
//! `tests/proptest-regressions/x.txt` (its default, `SourceParallel`, puts the file
//! beside the nearest directory holding a `main.rs`), so module files are named uniquely
//! across the targets.
#![allow(dead_code)]

pub mod counting_alloc;

use std::path::PathBuf;

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_preset::FuzzyPreset;
use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::control::safety::{SafetyConfig, DEFAULT_K0, DEFAULT_K1, DEFAULT_MARGIN};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::scenario::Scenario;
use arm_dyn::sim::simulator::SimResult;
use arm_dyn::Vec2;
use proptest::test_runner::Config;

/// The repository's `scenarios/` directory.
pub fn scenarios_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
}

/// The shipped scenario at `rel`, relative to `scenarios/` (`"u_trap.toml"`,
/// `"limits/stall_goal_near_obstacle.toml"`). Panics naming the file.
pub fn load(rel: &str) -> Scenario {
    let path = scenarios_dir().join(rel);
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Runs `s`. Panics naming the scenario.
pub fn run(s: &Scenario) -> SimResult {
    s.run().unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

/// The robust preset's gains before its tuned set was adopted (SUITE.md, "The preset's
/// defaults become round 3's"): the paper's, with the 0.25 s look ahead.
pub fn untuned_robust_gains() -> FuzzyGains {
    FuzzyGains {
        preset: FuzzyPreset::Robust,
        ..FuzzyGains::paper_defaults()
    }
}

/// `c` with the robust preset's `[safety]` defaults from before its tuned set in every key
/// it leaves absent that the tuning changed: the generic `k0`, `k1`, `margin`, no sweep,
/// a 3 s evasion horizon (the keys the set did not touch, absent, stay the preset's).
pub fn untuned_robust_safety(c: SafetyConfig) -> SafetyConfig {
    SafetyConfig {
        k0: c.k0.or(Some(DEFAULT_K0)),
        k1: c.k1.or(Some(DEFAULT_K1)),
        margin: c.margin.or(Some(DEFAULT_MARGIN)),
        sweep_time: c.sweep_time.or(Some(0.0)),
        evasion_horizon: c.evasion_horizon.or(Some(3.0)),
        ..c
    }
}

/// `s` run by the robust preset with its untuned defaults: [`untuned_robust_gains`] and
/// `s`'s `[safety]` table (or an empty one) through [`untuned_robust_safety`].
pub fn with_untuned_robust_preset(s: &Scenario) -> Scenario {
    Scenario {
        controller: ControllerConfig::Fuzzy(untuned_robust_gains()),
        safety: Some(untuned_robust_safety(s.safety.unwrap_or_default())),
        ..s.clone()
    }
}

/// `s` run by the robust preset as it is now: its tuned gains and the filter it implies
/// (no `[safety]` table).
pub fn with_tuned_robust_preset(s: &Scenario) -> Scenario {
    Scenario {
        controller: ControllerConfig::Fuzzy(FuzzyGains::robust()),
        safety: None,
        ..s.clone()
    }
}

/// Every shipped scenario file, `scenarios/*.toml` and `scenarios/limits/*.toml`, sorted.
pub fn shipped() -> Vec<PathBuf> {
    let root = scenarios_dir();
    let mut files = Vec::new();
    for dir in [root.clone(), root.join("limits")] {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                files.push(p);
            }
        }
    }
    files.sort();
    files
}

/// The start configuration of the paper's cases, `q = (1.0, 0.3)` rad (docs/design.md section 5).
pub const PAPER_START: Vec2 = Vec2::new(1.0, 0.3);

/// The goal of the paper's cases, `q_d = (-1.0, 0.3)` rad (docs/design.md section 5).
pub const PAPER_GOAL: Vec2 = Vec2::new(-1.0, 0.3);

/// The obstacles of a paper case as shipped (`scenarios/paper_case*.toml`): Case 1a a box
/// at (0.739, -1.531) and a disk, Case 1b the box moved to (1.3, 0.5), Case 2 Case 1b plus
/// a disk rising at 0.3 m/s. `scenario::paper_cases` checks them against docs/design.md.
pub fn paper_obstacles(case: PaperCase) -> Vec<Obstacle> {
    case.scenario()
        .build_obstacles()
        .unwrap_or_else(|e| panic!("Case {case}: {e}"))
}

/// The configuration of the long property tests: `PROPTEST_CASES` cases if set, else
/// `default_cases`; at most 256 shrink iterations.
pub fn proptest_config(default_cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default_cases);
    Config {
        cases,
        max_shrink_iters: 256,
        ..Config::default()
    }
}

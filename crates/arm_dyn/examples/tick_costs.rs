//! The wall time of every control tick of whole runs, as a real-time loop would pay it: each
//! scenario is run once (recording on), then its recorded states are replayed in order
//! through one [`Filtered::tick`] per row (the controller and its safety filter, one memory
//! carried from tick to tick, so evasion and return evaluate at the run's times and on the
//! run's states), each tick timed with `Instant`. Prints, over all ticks of all runs, the
//! median, the 99th, 99.9th and 99.99th percentiles and the largest tick, and how many
//! ticks took longer than 0.1 and 1 ms.
//!
//! ```text
//! cargo run --release -p arm_dyn --example tick_costs -- scenarios/robust_two_movers.toml
//! cargo run --release -p arm_dyn --example tick_costs -- DIR_OF_TOML_SCENES
//! ```
//!
//! Arguments: scenario files, or folders whose `*.toml` files are all read. Single-threaded
//! (one tick at a time, as a control loop runs). A scenario without a safety filter is
//! timed through [`control_tick`] (the sensing and the controller). The replayed
//! torque is not checked against the run's (the simulator shapes the command before its
//! filter); the evaluations' choices depend on the states and the memory only.
//! Exits 2 on an unreadable file.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use std::hint::black_box;

use arm_dyn::control::any_controller::AnyController;
use arm_dyn::control::filtered::{Filtered, FilteredState};
use arm_dyn::control::{control_tick, Controller};
use arm_dyn::model::state::{ArmState, Vec2};
use arm_dyn::scenario::Scenario;

fn main() -> ExitCode {
    let mut files: Vec<PathBuf> = Vec::new();
    for arg in std::env::args().skip(1) {
        let path = PathBuf::from(&arg);
        if path.is_dir() {
            let Ok(entries) = std::fs::read_dir(&path) else {
                eprintln!("tick_costs: cannot read the folder {arg}");
                return ExitCode::from(2);
            };
            let mut found: Vec<PathBuf> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                .collect();
            found.sort();
            files.extend(found);
        } else {
            files.push(path);
        }
    }
    if files.is_empty() {
        eprintln!("usage: tick_costs SCENARIO.toml|DIR ...");
        return ExitCode::from(2);
    }
    let mut ns: Vec<u64> = Vec::new();
    for file in &files {
        match time_run(file, &mut ns) {
            Ok(()) => {}
            Err(message) => {
                eprintln!("tick_costs: {}: {message}", file.display());
                return ExitCode::from(2);
            }
        }
    }
    ns.sort_unstable();
    let n = ns.len();
    let at = |p: f64| ns[((n as f64 * p) as usize).min(n - 1)] as f64 / 1e3;
    let over = |us: u64| ns.iter().filter(|&&t| t > us * 1000).count();
    println!(
        "{} runs, {n} ticks: median {:.2} us, p99 {:.1} us, p99.9 {:.1} us, p99.99 {:.1} us, max {:.1} us; \
         {} ticks over 0.1 ms, {} over 1 ms",
        files.len(),
        at(0.5),
        at(0.99),
        at(0.999),
        at(0.9999),
        ns[n - 1] as f64 / 1e3,
        over(100),
        over(1000),
    );
    ExitCode::SUCCESS
}

/// Runs `file`'s scenario with recording on, then replays its rows through one timed
/// [`Filtered::tick`] each, appending the ticks' wall times (ns) to `ns`.
fn time_run(file: &Path, ns: &mut Vec<u64>) -> Result<(), String> {
    let scenario = Scenario::from_file(file)
        .and_then(|s| s.replace(&[("sim.record".to_owned(), Some(toml::Value::Boolean(true)))]))
        .map_err(|e| e.to_string())?;
    let result = scenario.run().map_err(|e| e.to_string())?;
    let arm = scenario.build_arm().map_err(|e| e.to_string())?;
    let obstacles = scenario.build_obstacles().map_err(|e| e.to_string())?;
    let limits = scenario.plant_limits().map_err(|e| e.to_string())?;
    let config = scenario.sim_config().map_err(|e| e.to_string())?;
    let controller = scenario
        .build_controller(&arm, &obstacles)
        .map_err(|e| e.to_string())?;
    let goal: Vec2 = scenario.goal_q();
    let rows = &result.trajectory;
    let states = (0..rows.len()).map(|k| {
        (
            rows.t[k],
            ArmState::new(Vec2::from(rows.q[k]), Vec2::from(rows.qdot[k])),
        )
    });
    let mut timed = |work: &mut dyn FnMut(f64, ArmState)| {
        for (t, state) in states.clone() {
            let start = Instant::now();
            work(t, black_box(state));
            ns.push(start.elapsed().as_nanos() as u64);
        }
    };
    match scenario
        .safety_filter(&arm, &limits)
        .map_err(|e| e.to_string())?
    {
        Some(filter) => {
            let guarded = Filtered {
                controller,
                filter,
                obstacles: &obstacles,
                sensing_range: config.sensing_range,
            };
            let mut memory = FilteredState::<<AnyController as Controller>::State>::default();
            timed(&mut |t, state| {
                black_box(guarded.tick(&mut memory, &arm, state, goal, t));
            });
        }
        None => {
            let mut memory = <AnyController as Controller>::State::default();
            timed(&mut |t, state| {
                black_box(control_tick(
                    &controller,
                    &mut memory,
                    &arm,
                    state,
                    goal,
                    &obstacles,
                    t,
                    config.sensing_range,
                ));
            });
        }
    }
    Ok(())
}

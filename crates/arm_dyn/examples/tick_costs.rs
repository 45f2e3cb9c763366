//! The wall time of every control tick of whole runs, as a real-time loop would pay it: each
//! scenario is run once (recording on), then its recorded states are replayed in order
//! through one [`Filtered::tick`] per row (the controller and its safety filter, one memory
//! carried from tick to tick, so evasion and return evaluate at the run's times and on the
//! run's states), each tick timed with `Instant`. Prints, over all ticks of all runs, the
//! median, the 99th, 99.9th and 99.99th percentiles and the largest tick, and how many
//! ticks took longer than 0.1 and 1 ms.
//!
//! ```text
//! cargo run --release -p arm_dyn --example tick_costs -- scenarios/paper_case2.toml
//! cargo run --release -p arm_dyn --example tick_costs -- DIR_OF_TOML_SCENES
//! cargo run --release -p arm_dyn --example tick_costs -- --evaluation-delay 0.005 DIR
//! ```
//!
//! Arguments: scenario files, or folders whose `*.toml` files are all read.
//! `--evaluation-delay D` (s) sets `[safety] evaluation_delay` in every scenario with a
//! filter: the ticks then never evaluate, and the replay plays the evaluating task as the
//! simulator does ([`EvaluationTask`]: an evaluation after each tick the schedule calls
//! for, on the memory that tick left, delivered before the first tick at or after
//! `t + D`), timing the evaluations apart from the ticks (a second line). Single-threaded
//! (one tick at a time, as a control loop runs). A scenario without a safety filter is
//! timed through [`control_tick`] (the sensing and the controller). The replayed torque is
//! not checked against the run's (the simulator shapes the command before its filter); the
//! evaluations' choices depend on the states and the memory only. Exits 2 on an
//! unreadable file or a bad argument.

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use arm_dyn::control::any_controller::AnyController;
use arm_dyn::control::filtered::{Filtered, FilteredState};
use arm_dyn::control::safety::evaluation_task::EvaluationTask;
use arm_dyn::control::{control_tick, Controller};
use arm_dyn::model::state::{ArmState, Vec2};
use arm_dyn::scenario::Scenario;

fn main() -> ExitCode {
    let mut files: Vec<PathBuf> = Vec::new();
    let mut delay: Option<f64> = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        if arg == "--evaluation-delay" {
            match args.next().map(|v| v.parse::<f64>()) {
                Some(Ok(d)) => delay = Some(d),
                other => {
                    eprintln!("tick_costs: --evaluation-delay needs seconds, got {other:?}");
                    return ExitCode::from(2);
                }
            }
            continue;
        }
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
        eprintln!("usage: tick_costs [--evaluation-delay S] SCENARIO.toml|DIR ...");
        return ExitCode::from(2);
    }
    let (mut ticks, mut evaluations) = (Vec::new(), Vec::new());
    for file in &files {
        if let Err(message) = time_run(file, delay, &mut ticks, &mut evaluations) {
            eprintln!("tick_costs: {}: {message}", file.display());
            return ExitCode::from(2);
        }
    }
    println!("{} runs, {}", files.len(), summary("ticks", &mut ticks));
    if !evaluations.is_empty() {
        println!(
            "  out of the ticks: {}",
            summary("evaluations", &mut evaluations)
        );
    }
    ExitCode::SUCCESS
}

/// The percentiles of `ns` (wall times, ns) as one line.
fn summary(what: &str, ns: &mut [u64]) -> String {
    ns.sort_unstable();
    let n = ns.len();
    let at = |p: f64| ns[((n as f64 * p) as usize).min(n - 1)] as f64 / 1e3;
    let over = |us: u64| ns.iter().filter(|&&t| t > us * 1000).count();
    format!(
        "{n} {what}: median {:.2} us, p99 {:.1} us, p99.9 {:.1} us, p99.99 {:.1} us, max {:.1} us; \
         {} over 0.1 ms, {} over 1 ms",
        at(0.5),
        at(0.99),
        at(0.999),
        at(0.9999),
        ns[n - 1] as f64 / 1e3,
        over(100),
        over(1000),
    )
}

/// Runs `file`'s scenario with recording on (and `evaluation_delay` = `delay` if given and
/// the scenario has a filter), then replays its rows through one timed [`Filtered::tick`]
/// each, appending the ticks' wall times (ns) to `ticks` and those of the evaluations made
/// between ticks to `evaluations`.
fn time_run(
    file: &Path,
    delay: Option<f64>,
    ticks: &mut Vec<u64>,
    evaluations: &mut Vec<u64>,
) -> Result<(), String> {
    let mut scenario = Scenario::from_file(file)
        .and_then(|s| s.replace(&[("sim.record".to_owned(), Some(toml::Value::Boolean(true)))]))
        .map_err(|e| e.to_string())?;
    if let (Some(d), Some(_)) = (delay, scenario.safety_config()) {
        let key = "safety.evaluation_delay".to_owned();
        scenario = scenario
            .replace(&[(key, Some(toml::Value::Float(d)))])
            .map_err(|e| e.to_string())?;
    }
    let result = scenario.run().map_err(|e| e.to_string())?;
    let arm = scenario.build_arm().map_err(|e| e.to_string())?;
    let obstacles = scenario.build_obstacles().map_err(|e| e.to_string())?;
    let limits = scenario.plant_limits().map_err(|e| e.to_string())?;
    let range = scenario
        .sim_config()
        .map_err(|e| e.to_string())?
        .sensing_range;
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
    let Some(filter) = scenario
        .safety_filter(&arm, &limits)
        .map_err(|e| e.to_string())?
    else {
        let mut memory = <AnyController as Controller>::State::default();
        for (t, state) in states {
            let start = Instant::now();
            black_box(control_tick(
                &controller,
                &mut memory,
                &arm,
                black_box(state),
                goal,
                &obstacles,
                t,
                range,
            ));
            ticks.push(start.elapsed().as_nanos() as u64);
        }
        return Ok(());
    };
    // The evaluating task of a deferring filter (none: the ticks evaluate).
    let mut task = EvaluationTask::of(&filter);
    let guarded = Filtered {
        controller,
        filter,
        obstacles: &obstacles,
        sensing_range: range,
    };
    let mut memory = FilteredState::<<AnyController as Controller>::State>::default();
    for (t, state) in states {
        if let Some(task) = &mut task {
            task.deliver(&mut memory.filter, t);
        }
        let start = Instant::now();
        black_box(guarded.tick(&mut memory, &arm, black_box(state), goal, t));
        ticks.push(start.elapsed().as_nanos() as u64);
        let Some(task) = &mut task else { continue };
        let start = Instant::now();
        let (f, m) = (&guarded.filter, &memory.filter);
        if task.evaluate(t, || f.evaluate(m, state, goal, t, &obstacles, range)) {
            evaluations.push(start.elapsed().as_nanos() as u64);
        }
    }
    Ok(())
}

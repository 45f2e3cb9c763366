//! The host's side of `make firmware-test`: the paper's Case 2 through the simulator
//! (`Scenario::run`, 20 s limit), printed in the firmware's format (crates/arm_firmware,
//! `report.rs`: floats as IEEE bits), and compared with the firmware's output from QEMU.
//!
//! ```text
//! cargo run -p arm_dyn --features libm --example firmware_reference -- target/firmware/qemu.txt
//! cargo run -p arm_dyn --example firmware_reference -- target/firmware/qemu.txt
//! ```
//!
//! * Built with `--features libm` the host computes with the firmware's maths (the `libm`
//!   crate, `arm_dyn::elementary`), so the firmware's f64 line must equal the host's
//!   character for character: same outcome, same tick, the same final state and minimum
//!   clearance bit for bit.
//! * Built without it (the host's default maths, glibc) the runs may differ through `sin`,
//!   `cos` (each within 1 ulp in both libraries); the check is then the same outcome and
//!   stop tick and every compared float within [`STD_BOUND`] (the reasoning is there).
//! * The firmware's f32 line (the single-precision tick) must reach the goal without any
//!   contact; its distance from the f64 run is printed (final state, time to goal, minimum
//!   clearance) and must stay within [`F32_BOUND`].
//!
//! Exits 1 with a message on any mismatch, 2 on a malformed file.

use std::process::ExitCode;

use arm_dyn::model::kinematics::Link;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::sim::outcome::StopReason;
use arm_dyn::sim::simulator::SimResult;

/// Bound for the default (glibc) maths against the firmware's libm: 1e-9 rad, rad/s, m, s.
///
/// Why it holds: the two libraries' `sin`/`cos` differ by at most 1 ulp (2.2e-16 relative)
/// where they differ at all, and everything else is correctly rounded on both; Case 2 is a
/// damped, settling closed loop, so over its 17.5 k ticks such perturbations stay small:
/// measured, the largest difference is 2.8e-16 (min clearance; the final `q` is identical)
/// and the stop tick is the same. The bound leaves six orders of magnitude for other
/// machines' maths libraries, while a real change of the tick (a gain, an obstacle, a branch
/// taken differently) moves these values by 1e-4 or more, and a different stop tick fails
/// the check outright.
pub const STD_BOUND: f64 = 1e-9;

/// Bound for the f32 tick against the f64 run (final `q`, `qdot`, time to goal, minimum
/// clearance): 1e-4 rad, rad/s, s, m. The f32 tick's rounding (6e-8 relative) perturbs the
/// torque by about 1e-6 N m per tick; the damped loop does not amplify it: measured, the runs
/// stop at the same tick and end 2.1e-7 rad apart (minimum clearance 5e-8 m apart), so the
/// bound has a margin of 500 while a wrong law or a missed obstacle moves them by far more.
pub const F32_BOUND: f64 = 1e-4;

/// One parsed `result` line: its outcome name and key -> float values.
struct Line {
    outcome: String,
    fields: Vec<(String, f64)>,
    text: String,
}

fn bits(s: &str) -> Option<f64> {
    u64::from_str_radix(s.strip_prefix("0x")?, 16)
        .ok()
        .map(f64::from_bits)
}

fn parse(text: &str) -> Option<Line> {
    let mut outcome = None;
    let mut fields = Vec::new();
    for kv in text.split_whitespace() {
        let (k, v) = kv.split_once('=')?;
        match k {
            "outcome" => outcome = Some(v.to_string()),
            "q" | "qdot" => {
                let (a, b) = v.split_once(',')?;
                fields.push((format!("{k}1"), bits(a)?));
                fields.push((format!("{k}2"), bits(b)?));
            }
            "ticks" | "link" | "obstacle" => fields.push((k.to_string(), v.parse().ok()?)),
            _ => fields.push((k.to_string(), bits(v)?)),
        }
    }
    Some(Line {
        outcome: outcome?,
        fields,
        text: text.to_string(),
    })
}

fn hex(x: f64) -> String {
    format!("0x{:016x}", x.to_bits())
}

/// The simulator's result in the firmware's format (`report.rs`).
fn line(r: &SimResult, dt: f64) -> String {
    let m = &r.metrics;
    let time = m.stop_reason.time();
    let head = match m.stop_reason {
        StopReason::GoalReached { time_to_goal, .. } => format!(
            "outcome=goal_reached time={} time_to_goal={}",
            hex(time),
            hex(time_to_goal)
        ),
        StopReason::Collision { link, obstacle, .. } => {
            let n = if link == Link::First { 1 } else { 2 };
            format!(
                "outcome=collision time={} link={n} obstacle={obstacle}",
                hex(time)
            )
        }
        other => format!("outcome={} time={}", other.name(), hex(time)),
    };
    let s = r.final_state;
    format!(
        "{head} ticks={} q={},{} qdot={},{} min_clearance={}",
        (time / dt).round() as usize,
        hex(s.q.x),
        hex(s.q.y),
        hex(s.qdot.x),
        hex(s.qdot.y),
        hex(m.min_clearance)
    )
}

fn field(l: &Line, k: &str) -> f64 {
    l.fields
        .iter()
        .find(|(n, _)| n == k)
        .map_or(f64::NAN, |(_, v)| *v)
}

/// Largest `|a - b|` over the fields both lines have (NaN-safe: a missing field counts as
/// infinitely far), printing each.
fn distance(tag: &str, a: &Line, b: &Line) -> f64 {
    let mut worst = 0.0f64;
    for (k, va) in &a.fields {
        let d = (va - field(b, k)).abs();
        let d = if d.is_nan() { f64::INFINITY } else { d };
        println!(
            "  {tag} |{k}| difference {d:.3e} ({va:.9} vs {:.9})",
            field(b, k)
        );
        worst = worst.max(d);
    }
    worst
}

fn main() -> ExitCode {
    let mut scenario = PaperCase::Case2.scenario();
    scenario.sim.duration = 20.0;
    let dt = 1.0 / scenario.sim.control_rate;
    let result = match scenario.run() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let host = line(&result, dt);
    let maths = arm_dyn::elementary::MATHS;
    println!("host maths={maths}");
    println!("result f64 obstacles=3 {host}");
    let Some(path) = std::env::args().nth(1) else {
        return ExitCode::SUCCESS;
    };
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: cannot read {path}: {e}");
            return ExitCode::from(2);
        }
    };
    let find = |tag: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(&format!("result {tag} obstacles=3 ")))
            .and_then(parse)
    };
    let (Some(fw64), Some(host)) = (find("f64"), parse(&host)) else {
        eprintln!("error: {path} has no well-formed `result f64 obstacles=3` line");
        return ExitCode::from(2);
    };
    let mut ok = true;
    if maths == "libm" {
        if fw64.text == host.text {
            println!("f64: firmware == host simulator, bit for bit (libm on both)");
        } else {
            println!(
                "f64 MISMATCH (same maths, must be bit-identical):\n  firmware {}\n  host     {}",
                fw64.text, host.text
            );
            ok = false;
        }
    } else {
        let d = distance("f64 vs std host", &fw64, &host);
        let same = fw64.outcome == host.outcome && field(&fw64, "ticks") == field(&host, "ticks");
        println!("f64: host (std maths) vs firmware (libm): largest difference {d:.3e}, bound {STD_BOUND:e}");
        if !same || d > STD_BOUND {
            println!("f64 MISMATCH beyond the bound");
            ok = false;
        }
    }
    if let Some(fw32) = find("f32") {
        let d = distance("f32 vs f64", &fw32, &fw64);
        let clean = fw32.outcome == "goal_reached" && field(&fw32, "min_clearance") > 0.0;
        println!(
            "f32: outcome {}, largest difference from the f64 run {d:.3e}, bound {F32_BOUND:e}",
            fw32.outcome
        );
        if !clean || d > F32_BOUND {
            println!("f32 FAILED: must reach the goal without contact, within the bound");
            ok = false;
        }
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

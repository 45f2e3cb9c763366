//! Evasion's evaluations out of the filter's tick (`[safety] evaluation_delay`,
//! `SafetyFilter::evaluate`, `SafetyState::deliver`): an evaluation made outside the tick
//! is the tick's own choice bit for bit; a deferring tick never evaluates; delivered at
//! once, the deferring filter is the in-tick one a tick late (equal at every tick but the
//! evaluating ones); the evaluating task (`EvaluationTask`) delivers each result at the
//! first tick at or after its time plus the delay, never before, and loses none; the
//! simulator evaluates and delivers at the configured delay (every delay its own run; the
//! bit-for-bit check of its loop, written without the task, is
//! tests/test_safety_filter.py's numpy loop); a delay outside `[0, EVASION_PERIOD)` is
//! refused by name.

use arm_dyn::control::any_controller::AnyController;
use arm_dyn::control::filtered::{Filtered, FilteredState};
use arm_dyn::control::safety::evaluation_task::EvaluationTask;
use arm_dyn::control::safety::evasion::{evaluation_due, EVASION_PERIOD};
use arm_dyn::control::safety::{SafetyConfig, SafetyFilter, SafetyState};
use arm_dyn::control::Controller;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::Scenario;
use arm_dyn::{ArmState, Vec2};

use crate::common;

/// The robust preset's scene where evasion works hardest among the shipped ones: a rising
/// disk squeezes the arm against a box (docs/design.md section 6).
const SCENE: &str = "limits/squeeze_rising_disk_box.toml";

/// A scenario's parts for replaying its recorded run through `Filtered::tick`.
struct Replay {
    arm: TwoLinkArm,
    obstacles: Vec<Obstacle>,
    controller: AnyController,
    goal: Vec2,
    range: f64,
    /// The recorded run: (t, state) per tick.
    rows: Vec<(f64, ArmState)>,
}

impl Replay {
    fn of(scenario: &Scenario) -> Self {
        let recorded = common::run(scenario);
        let arm = scenario.build_arm().unwrap();
        let obstacles = scenario.build_obstacles().unwrap();
        let controller = scenario.build_controller(&arm, &obstacles).unwrap();
        let tr = &recorded.trajectory;
        let rows = (0..tr.len())
            .map(|k| {
                let state = ArmState::new(Vec2::from(tr.q[k]), Vec2::from(tr.qdot[k]));
                (tr.t[k], state)
            })
            .collect();
        Self {
            arm,
            obstacles,
            controller,
            goal: scenario.goal_q(),
            range: scenario.sim_config().unwrap().sensing_range,
            rows,
        }
    }

    fn filter(&self, scenario: &Scenario) -> SafetyFilter {
        let limits = scenario.plant_limits().unwrap();
        scenario.safety_filter(&self.arm, &limits).unwrap().unwrap()
    }

    /// Every recorded state through one tick of `filter`, in order, with one memory;
    /// `between(k, filter, memory)` runs after tick `k`. Returns each tick's torque bits
    /// and whether evasion had the arm.
    fn ticks(
        &self,
        filter: SafetyFilter,
        mut between: impl FnMut(
            usize,
            &SafetyFilter,
            &mut FilteredState<<AnyController as Controller>::State>,
        ),
    ) -> Vec<([u64; 2], bool)> {
        let guarded = Filtered {
            controller: self.controller.clone(),
            filter,
            obstacles: &self.obstacles,
            sensing_range: self.range,
        };
        let mut memory = FilteredState::default();
        let mut out = Vec::with_capacity(self.rows.len());
        for (k, &(t, state)) in self.rows.iter().enumerate() {
            let (o, report) = guarded.tick(&mut memory, &self.arm, state, self.goal, t);
            out.push(([o.tau.x.to_bits(), o.tau.y.to_bits()], report.evading));
            between(k, &guarded.filter, &mut memory);
        }
        out
    }
}

fn deferring(scenario: &Scenario, delay: f64) -> Scenario {
    scenario
        .replace(&[(
            "safety.evaluation_delay".to_owned(),
            Some(toml::Value::Float(delay)),
        )])
        .unwrap()
}

#[test]
fn an_evaluation_out_of_the_tick_is_the_ticks_own_choice() {
    let scenario = common::load(SCENE);
    let replay = Replay::of(&scenario);
    let filter = replay.filter(&scenario);
    assert!(!filter.defers_evaluations());
    let (mut at, mut evading, mut holding) = (f64::NAN, 0, 0);
    replay.ticks(filter, |k, filter, memory| {
        let (t, state) = replay.rows[k];
        // The ticks where the filter evaluated itself (its schedule).
        if !evaluation_due(at, t) {
            return;
        }
        at = t;
        let outside = filter.evaluate(
            &memory.filter,
            state,
            replay.goal,
            t,
            &replay.obstacles,
            replay.range,
        );
        assert_eq!(
            outside.map(|v| [v.x.to_bits(), v.y.to_bits()]),
            memory
                .filter
                .evasion()
                .map(|v| [v.x.to_bits(), v.y.to_bits()]),
            "tick {k} (t = {t} s)"
        );
        match outside {
            Some(_) => evading += 1,
            None => holding += 1,
        }
    });
    // Both kinds of answer were compared.
    assert!(
        evading > 100 && holding > 10,
        "{evading} evading, {holding} not"
    );
}

#[test]
fn a_deferring_tick_never_evaluates() {
    let scenario = common::load(SCENE);
    let replay = Replay::of(&scenario);
    let deferred = replay.filter(&deferring(&scenario, 0.0));
    assert!(deferred.defers_evaluations());
    let off = replay.filter(
        &scenario
            .replace(&[(
                "safety.evasion_horizon".to_owned(),
                Some(toml::Value::Float(0.0)),
            )])
            .unwrap(),
    );
    let never = replay.ticks(deferred, |_, _, memory| {
        assert_eq!(memory.filter.evasion(), None);
    });
    let without = replay.ticks(off, |_, _, _| {});
    assert_eq!(
        never, without,
        "no delivery: the filter without evasion, bit for bit"
    );
    assert!(never.iter().all(|&(_, evading)| !evading));
}

#[test]
fn delivered_at_once_the_deferring_filter_is_the_in_tick_one_a_tick_late() {
    let scenario = common::load(SCENE);
    let replay = Replay::of(&scenario);
    let in_tick = replay.ticks(replay.filter(&scenario), |_, _, _| {});
    let filter = replay.filter(&deferring(&scenario, 0.0));
    let mut task = EvaluationTask::of(&filter).unwrap();
    let mut evaluating = Vec::new();
    let deferred = replay.ticks(filter, |k, filter, memory| {
        let (t, state) = replay.rows[k];
        let (goal, obstacles, range) = (replay.goal, &replay.obstacles, replay.range);
        let m = &memory.filter;
        if task.evaluate(t, || filter.evaluate(m, state, goal, t, obstacles, range)) {
            evaluating.push(k);
        }
        // Before the next tick: delay 0 hands it the result.
        if let Some(&(next, _)) = replay.rows.get(k + 1) {
            task.deliver(&mut memory.filter, next);
        }
    });
    let mut differ = 0;
    for (k, (a, b)) in in_tick.iter().zip(&deferred).enumerate() {
        if evaluating.binary_search(&k).is_ok() {
            differ += usize::from(a != b);
        } else {
            assert_eq!(a, b, "tick {k}, between evaluations");
        }
    }
    // The evaluating ticks do differ where the choice changed (the law is not vacuous).
    assert!(differ > 0);
}

#[test]
fn the_simulator_evaluates_a_deferring_filter_at_its_delay() {
    let scenario = common::load(SCENE);
    let run_of = |m: &arm_dyn::sim::metrics::Metrics| {
        (m.joint_path_length.to_bits(), m.final_time.to_bits())
    };
    let mut seen = vec![run_of(&common::run(&scenario).metrics)];
    for delay in [0.0, 0.005, 0.049] {
        let m = common::run(&deferring(&scenario, delay)).metrics;
        let evading = m.safety_evasion_fraction.unwrap_or(0.0);
        assert!(
            evading > 0.05,
            "delay {delay}: evasion took the arm in {evading} of the ticks"
        );
        // Every delay its own run, none the in-tick one.
        assert!(
            !seen.contains(&run_of(&m)),
            "delay {delay}: the same run as another"
        );
        seen.push(run_of(&m));
    }
}

#[test]
fn a_delay_outside_one_period_is_refused_by_name() {
    let scenario = common::load(SCENE);
    for bad in [-0.001, EVASION_PERIOD, 0.2, f64::NAN, f64::INFINITY] {
        let e = scenario
            .replace(&[(
                "safety.evaluation_delay".to_owned(),
                Some(toml::Value::Float(bad)),
            )])
            .err()
            .unwrap_or_else(|| panic!("{bad} accepted"))
            .to_string();
        assert!(e.contains("evaluation_delay"), "{bad}: {e}");
    }
}

/// A filter of the paper's arm whose evaluations, among no obstacles, answer return's
/// straight course toward a far goal: a velocity that changes with q.
fn returning(delay: Option<f64>) -> SafetyFilter {
    let config = SafetyConfig {
        evasion_horizon: Some(1.0),
        return_clearance: Some(0.1),
        evaluation_delay: delay,
        ..SafetyConfig::default()
    };
    SafetyFilter::new(TwoLinkArm::paper(), config, None).unwrap()
}

#[test]
fn the_task_delivers_each_result_at_the_first_tick_at_or_after_its_time_plus_the_delay() {
    assert_eq!(
        EvaluationTask::of(&returning(None)),
        None,
        "a filter that evaluates in its ticks has no task"
    );
    let times: Vec<f64> = (0..400).map(|k| k as f64 * 1e-3).collect();
    let goal = Vec2::new(2.0, 1.5);
    for delay in [0.0, 0.0005, 0.001, 0.0071, 0.049] {
        let filter = returning(Some(delay));
        let mut task = EvaluationTask::of(&filter).unwrap();
        assert_eq!(task.delay(), delay);
        assert!(task.last_evaluation().is_nan() && task.pending().is_none());
        let mut memory = SafetyState::default();
        // (tick, result) of each evaluation, (tick, what the memory then tracks) of each
        // delivery.
        let (mut evaluated, mut delivered) = (Vec::new(), Vec::new());
        for (k, &t) in times.iter().enumerate() {
            if task.deliver(&mut memory, t) {
                delivered.push((k, memory.evasion()));
            }
            // (Here the tick, which for a deferring filter only reads `memory.evasion()`.)
            let state = ArmState::new(Vec2::new(1e-3 * k as f64, 0.0), Vec2::zeros());
            let evaluation = || filter.evaluate(&memory, state, goal, t, &[], f64::INFINITY);
            if task.evaluate(t, evaluation) {
                let p = task.pending().unwrap();
                assert_eq!((p.due, task.last_evaluation()), (t + delay, t));
                evaluated.push((k, p.velocity));
            }
        }
        // The schedule: the first tick, then the first one EVASION_PERIOD or more after the
        // last evaluation.
        let mut schedule: Vec<usize> = vec![0];
        for (k, &t) in times.iter().enumerate() {
            if t - times[*schedule.last().unwrap()] >= EVASION_PERIOD {
                schedule.push(k);
            }
        }
        let ticks: Vec<usize> = evaluated.iter().map(|&(k, _)| k).collect();
        assert_eq!(ticks, schedule, "delay {delay}");
        assert!(evaluated.len() >= 7 && evaluated.iter().all(|(_, v)| v.is_some()));
        // Each result at the first tick after the evaluating one at or after its time plus
        // the delay, not before, and none lost (the last one still in flight if no tick is
        // late enough).
        let expected: Vec<_> = evaluated
            .iter()
            .filter_map(|&(k, v)| {
                let later = times[k + 1..].iter().position(|&t| t >= times[k] + delay)?;
                Some((k + 1 + later, v))
            })
            .collect();
        assert_eq!(delivered, expected, "delay {delay}");
        let in_flight = evaluated.len() - delivered.len();
        assert_eq!(
            usize::from(task.pending().is_some()),
            in_flight,
            "delay {delay}"
        );
    }
}

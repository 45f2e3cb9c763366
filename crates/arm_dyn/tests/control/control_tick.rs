//! `controller::control_tick` (the one-tick entry point for a user's own loop) must
//! command exactly what the simulator's controller commanded at the same state and time.

use arm_dyn::control::{control_tick, Controller};
use arm_dyn::{ArmState, Vec2};

use crate::common::load;

#[test]
fn control_tick_reproduces_the_simulators_commanded_torque() {
    for name in ["paper_case1a.toml", "paper_case2.toml", "u_trap.toml"] {
        let sim = load(name).simulator().expect("valid scenario");
        let result = sim.run();
        let tr = &result.trajectory;
        assert!(tr.t.len() > 1000, "{name}: too short a run to compare");
        let mut compared = 0;
        for k in (0..tr.t.len()).step_by(97) {
            let state = ArmState::new(Vec2::from(tr.q[k]), Vec2::from(tr.qdot[k]));
            // These scenes run memoryless laws (the paper preset never reads its
            // memory), so a fresh memory at every sampled tick commands the same torque.
            let out = control_tick(
                sim.controller(),
                &mut Default::default(),
                sim.arm(),
                state,
                sim.goal(),
                sim.obstacles(),
                tr.t[k],
                f64::INFINITY,
            );
            assert_eq!(
                [out.tau.x.to_bits(), out.tau.y.to_bits()],
                [
                    tr.tau_command[k][0].to_bits(),
                    tr.tau_command[k][1].to_bits()
                ],
                "{name} ({}) tick {k} at t = {}",
                sim.controller().name(),
                tr.t[k]
            );
            compared += 1;
        }
        assert!(compared > 10);
    }
}

//! A run's result and its one-line text form. Every float is written as its IEEE 754 bits
//! in hex (`0x...`), so that the host can compare bit for bit and the firmware links no
//! float formatting (nor `core::fmt`: [`crate::text::Line`]).

use arm_dyn::ArmState;

use crate::text::Line;

/// How a run ended (the simulator's `StopReason`, without its depths).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// Settled at the goal at `time` (s), window begun at `time_to_goal` (s).
    GoalReached {
        /// Stop time (s).
        time: f64,
        /// Start of the settled window (s).
        time_to_goal: f64,
    },
    /// Link `link` (1 or 2) penetrated obstacle `obstacle` at `time` (s).
    Collision {
        /// Time (s).
        time: f64,
        /// 1 or 2.
        link: u8,
        /// Index of the obstacle.
        obstacle: usize,
    },
    /// Link 2 folded onto link 1 at `time` (s).
    SelfCollision {
        /// Time (s).
        time: f64,
    },
    /// Non-finite torque or state at `time` (s).
    Diverged {
        /// Time (s).
        time: f64,
    },
    /// Stalled away from the goal at `time` (s).
    Stalled {
        /// Time (s).
        time: f64,
    },
    /// Ran to the time limit `time` (s).
    TimeLimit {
        /// Time (s).
        time: f64,
    },
}

/// What a run reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Report {
    /// How it ended.
    pub outcome: Outcome,
    /// Ticks completed (control ticks followed by a plant step).
    pub ticks: usize,
    /// The final state.
    pub state: ArmState,
    /// Least gap (m) of either link to any obstacle over the run (start and every step).
    pub min_clearance: f64,
}

impl Report {
    /// Appends `outcome=<name> time=<bits> [time_to_goal=<bits>] [link=<n> obstacle=<i>]
    /// ticks=<n> q=<bits>,<bits> qdot=<bits>,<bits> min_clearance=<bits>` to `out`.
    pub fn write(&self, out: &mut Line) {
        let time = match self.outcome {
            Outcome::GoalReached { time, time_to_goal } => {
                out.str("outcome=goal_reached time=").bits(time);
                out.str(" time_to_goal=").bits(time_to_goal);
                None
            }
            Outcome::Collision {
                time,
                link,
                obstacle,
            } => {
                out.str("outcome=collision time=").bits(time);
                out.str(" link=").dec(u64::from(link));
                out.str(" obstacle=").dec(obstacle as u64);
                None
            }
            Outcome::SelfCollision { time } => Some(("self_collision", time)),
            Outcome::Diverged { time } => Some(("diverged", time)),
            Outcome::Stalled { time } => Some(("stalled", time)),
            Outcome::TimeLimit { time } => Some(("time_limit", time)),
        };
        if let Some((name, time)) = time {
            out.str("outcome=").str(name).str(" time=").bits(time);
        }
        let s = &self.state;
        out.str(" ticks=").dec(self.ticks as u64);
        out.str(" q=").bits(s.q.x).str(",").bits(s.q.y);
        out.str(" qdot=").bits(s.qdot.x).str(",").bits(s.qdot.y);
        out.str(" min_clearance=").bits(self.min_clearance);
    }
}

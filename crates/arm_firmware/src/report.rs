//! A run's result and its one-line text form. Every float is written as its IEEE 754 bits
//! in hex (`0x...`), so that the host can compare bit for bit and the firmware links no
//! float formatting.

use core::fmt;

use arm_dyn::ArmState;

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

/// `0x` and the 16 hex digits of `x`'s bits.
struct Bits(f64);

impl fmt::Display for Bits {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "0x{:016x}", self.0.to_bits())
    }
}

impl fmt::Display for Report {
    /// `outcome=<name> time=<bits> [time_to_goal=<bits>] [link=<n> obstacle=<i>]
    /// ticks=<n> q=<bits>,<bits> qdot=<bits>,<bits> min_clearance=<bits>`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.outcome {
            Outcome::GoalReached { time, time_to_goal } => write!(
                f,
                "outcome=goal_reached time={} time_to_goal={}",
                Bits(time),
                Bits(time_to_goal)
            )?,
            Outcome::Collision {
                time,
                link,
                obstacle,
            } => write!(
                f,
                "outcome=collision time={} link={link} obstacle={obstacle}",
                Bits(time)
            )?,
            Outcome::SelfCollision { time } => {
                write!(f, "outcome=self_collision time={}", Bits(time))?
            }
            Outcome::Diverged { time } => write!(f, "outcome=diverged time={}", Bits(time))?,
            Outcome::Stalled { time } => write!(f, "outcome=stalled time={}", Bits(time))?,
            Outcome::TimeLimit { time } => write!(f, "outcome=time_limit time={}", Bits(time))?,
        }
        let s = &self.state;
        write!(
            f,
            " ticks={} q={},{} qdot={},{} min_clearance={}",
            self.ticks,
            Bits(s.q.x),
            Bits(s.q.y),
            Bits(s.qdot.x),
            Bits(s.qdot.y),
            Bits(self.min_clearance)
        )
    }
}

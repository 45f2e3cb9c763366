//! How a simulation ended, and the contacts it met.

use crate::model::kinematics::Link;

/// Why a simulation stopped. Times in s, depths in m, errors in rad.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StopReason {
    /// The arm settled at the goal: `|q - q_d|_inf <= goal_tolerance` and
    /// `|qdot|_inf <= settle_speed` held for `settle_time` (see
    /// [`crate::sim::config::SimConfig`]). `time` is when the run stopped, `time_to_goal`
    /// when the held window began.
    GoalReached {
        /// Stop time (s).
        time: f64,
        /// Start of the settled window (s).
        time_to_goal: f64,
    },
    /// A link capsule penetrated an obstacle (checked at every plant substep).
    Collision {
        /// Time of the substep where the overlap was first seen (s).
        time: f64,
        /// The link.
        link: Link,
        /// Index of the obstacle (scenario order).
        obstacle: usize,
        /// Penetration depth then (m), > 0.
        depth: f64,
    },
    /// Link 2 folded onto link 1 (see [`crate::geometry::self_collision`]).
    SelfCollision {
        /// Time of the substep where the overlap was first seen (s).
        time: f64,
        /// Overlap depth then (m), > 0.
        depth: f64,
    },
    /// The state (or the commanded torque) became non-finite.
    Diverged {
        /// Time (s) of the first non-finite value.
        time: f64,
    },
    /// The arm (or an obstacle) would move farther within one plant substep than the
    /// [`crate::sim::config::MAX_SWEEP_CHECKS`] contact checks of a substep can follow
    /// (more than 1024 capsule radii, `sim::contacts`): a collision could pass
    /// between two checks, so the run stops at the last checked instant instead of being
    /// reported collision-free. Raise `substeps` (or `control_rate`).
    TooFast {
        /// Time of the last checked state (s).
        time: f64,
        /// Bound on the travel of any arm point relative to any obstacle in the substep
        /// that could not be followed (m).
        travel: f64,
    },
    /// Not at the goal and `|qdot|_inf < stall_speed` for `stall_time`: a local minimum or
    /// a deadlock. Reported as stuck, never as success.
    Stalled {
        /// Stop time (s).
        time: f64,
        /// `|q - q_d|_inf` then (rad).
        error: f64,
    },
    /// The run reached its duration.
    TimeLimit {
        /// Stop time (s), the duration.
        time: f64,
    },
}

impl StopReason {
    /// The time the run stopped (s).
    pub fn time(&self) -> f64 {
        match *self {
            StopReason::GoalReached { time, .. }
            | StopReason::Collision { time, .. }
            | StopReason::SelfCollision { time, .. }
            | StopReason::Diverged { time }
            | StopReason::TooFast { time, .. }
            | StopReason::Stalled { time, .. }
            | StopReason::TimeLimit { time } => time,
        }
    }

    /// A short lowercase name: `"goal_reached"`, `"collision"`, `"self_collision"`,
    /// `"diverged"`, `"too_fast"`, `"stalled"`, `"time_limit"`.
    pub fn name(&self) -> &'static str {
        match self {
            StopReason::GoalReached { .. } => "goal_reached",
            StopReason::Collision { .. } => "collision",
            StopReason::SelfCollision { .. } => "self_collision",
            StopReason::Diverged { .. } => "diverged",
            StopReason::TooFast { .. } => "too_fast",
            StopReason::Stalled { .. } => "stalled",
            StopReason::TimeLimit { .. } => "time_limit",
        }
    }
}

/// What touched what.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Contact {
    /// A link capsule and an obstacle (index in scenario order).
    Obstacle {
        /// The link.
        link: Link,
        /// The obstacle's index.
        obstacle: usize,
    },
    /// Link 2 (beyond the elbow exclusion) and link 1.
    SelfCollision,
}

/// One contact episode: from the substep the overlap began to the one it ended (or the
/// end of the run). Per link, only the deepest overlapping obstacle is tracked.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CollisionEvent {
    /// When the overlap was first seen (s).
    pub time: f64,
    /// What overlapped (`kind`, and `link` and `obstacle` for an obstacle contact, sit
    /// beside `time` when written).
    #[serde(flatten)]
    pub contact: Contact,
    /// Depth when first seen (m), > 0.
    pub depth: f64,
    /// Deepest overlap during the episode (m).
    pub max_depth: f64,
    /// When the overlap ended (s); `None` if it lasted to the end of the run (always the
    /// case when the run stops on collisions).
    pub end_time: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::part_to_node;
    use crate::scenario::value_ser::Node;

    #[test]
    fn a_stop_reason_is_written_under_the_name_it_reports() {
        let all = [
            StopReason::GoalReached {
                time: 1.0,
                time_to_goal: 0.5,
            },
            StopReason::Collision {
                time: 1.0,
                link: Link::Second,
                obstacle: 2,
                depth: 0.01,
            },
            StopReason::SelfCollision {
                time: 1.0,
                depth: 0.01,
            },
            StopReason::Diverged { time: 1.0 },
            StopReason::TooFast {
                time: 1.0,
                travel: 2.0,
            },
            StopReason::Stalled {
                time: 1.0,
                error: 0.2,
            },
            StopReason::TimeLimit { time: 1.0 },
        ];
        for r in all {
            let Node::Map(entries) = part_to_node(&r).unwrap() else {
                panic!("{r:?}")
            };
            assert!(
                entries.contains(&("kind".to_owned(), Node::Str(r.name().to_owned()))),
                "{r:?}: {entries:?}"
            );
            assert!(entries.contains(&("time".to_owned(), Node::Float(r.time()))));
        }
        let Node::Map(c) = part_to_node(&all[1]).unwrap() else {
            unreachable!()
        };
        assert!(
            c.contains(&("link".to_owned(), Node::Int(1))),
            "links by index: {c:?}"
        );
    }
}

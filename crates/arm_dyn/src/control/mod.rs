//! The controller interface shared by the fuzzy reactive controller and the baselines.
//!
//! A controller is fixed configuration (`&self`) plus a small per-run memory
//! ([`Controller::State`], passed explicitly as `&mut`): every tick it is handed that
//! memory, the joint state, the goal and what the sensors saw *at this instant* (the
//! nearest obstacle to each link with closest points, see [`crate::geometry::proximity`]),
//! and returns joint torques. It never sees obstacle motion; what it remembers of earlier
//! ticks is what it sensed itself (e.g. the previous clearances, for their rate of change).
//! `torque` must not allocate (checked by a counting allocator in the firmware-loop example
//! and tests).
//!
//! # State
//!
//! A run starts from `State::default()` (the simulator makes one per run, so
//! [`crate::sim::simulator::Simulator::run`] stays `&self` and repeatable). The state is
//! `Copy` and small (tens of bytes), so a caller can snapshot it, and a tick evaluated only
//! for logging works on a copy. Stateless controllers use `()`.

pub mod clearance_rate;
pub mod filtered;
pub mod fuzzy_preset;
pub mod fuzzy_reactive;
pub mod khatib;
pub mod pd_gravity;
pub mod rule_table;
pub mod safety;

// The harmonic field solves a dense panel system at construction (heap); the enums over
// every controller include it. Without `std` the other laws are used directly.
#[cfg(feature = "std")]
pub mod any_controller;
#[cfg(feature = "std")]
pub mod config;
#[cfg(feature = "std")]
pub mod harmonic;

use crate::geometry::proximity::Proximity;
use crate::model::state::{ArmState, Point, Vec2};
use crate::model::trig::Trig;

/// What a controller is given each control tick.
#[derive(Clone, Copy, Debug)]
pub struct ControlInput<'a> {
    /// Time (s). Controllers of this crate are time-invariant; it is passed for logging
    /// and for user controllers that schedule gains.
    pub t: f64,
    /// Joint state (rad, rad/s).
    pub state: ArmState,
    /// Goal configuration q_d (rad).
    pub goal: Vec2,
    /// Sines and cosines of `state.q` ([`Trig::new`]). The segments are computed from
    /// them and controllers take `G(q)` from them
    /// ([`crate::model::arm::TwoLinkArm::gravity_at`]), so a tick pays for the trigonometry
    /// once (it is about a quarter of the fuzzy tick). Must be `Trig::new(state.q)`.
    pub trig: Trig,
    /// Link segments at `state.q`: `[(base, elbow), (elbow, tip)]` (m, base frame), e.g.
    /// [`crate::model::arm::TwoLinkArm::link_segments_at`]`(&trig)`.
    pub segments: [(Point, Point); 2],
    /// Nearest obstacle to each link at time `t`, as sensed.
    pub proximity: &'a Proximity,
}

/// What a controller saw and used, for logging (one value per joint where it applies).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// The joint error the controller acted on (rad), in the one convention of every
    /// recorded or reported error, e = q_d - q (eq. 12; docs/design.md section 1). The
    /// fuzzy controller's own Table 2 input is e_f = q - q_d = -e (the erratum); it is
    /// reported here as e.
    pub e: Vec2,
    /// The distance input per joint (m): for the fuzzy controller the signed clipped
    /// distance of docs/design.md section 3; for the others the unsigned clearance used.
    /// `f64::INFINITY` when nothing is sensed for that joint.
    pub d: [f64; 2],
    /// The artificial potential j_art(q) where the controller has one (harmonic, Khatib).
    pub potential: Option<f64>,
}

impl Observation {
    /// An observation with the given error, nothing sensed and no potential.
    pub fn unsensed(e: Vec2) -> Self {
        Self {
            e,
            d: [f64::INFINITY; 2],
            potential: None,
        }
    }
}

/// A controller's answer for one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOutput {
    /// Joint torques (N m), before any limit or filter of the simulator.
    pub tau: Vec2,
    /// What the controller saw.
    pub observation: Observation,
}

/// A reactive joint-torque controller: `T = f(memory, state, goal, sensing)`.
pub trait Controller {
    /// The per-run memory (module docs): `Default` is the state of a fresh run; `()` for a
    /// memoryless law.
    type State: Copy + Default + core::fmt::Debug;

    /// Joint torques for this tick, updating `state` (the controller's memory of its own
    /// earlier ticks; start a run from `Self::State::default()` and pass the same value
    /// to every tick of that run, in time order). Must not allocate and must not panic
    /// on finite input.
    fn torque(&self, state: &mut Self::State, input: &ControlInput<'_>) -> ControlOutput;

    /// A short name for logs and tables, e.g. `"fuzzy"`.
    fn name(&self) -> &'static str;
}

/// One control tick outside the simulator, for a user's own loop (an external plant, a
/// real robot): poses the link segments of `arm` at `state.q`, senses each link's nearest
/// obstacle among `obstacles` at time `t` within `sensing_range` m (`f64::INFINITY` =
/// unlimited; overlapping obstacles always count), and asks `controller` for torques,
/// updating the run's `memory` (start from `C::State::default()`, one per run).
///
/// This is exactly what [`crate::sim::simulator::Simulator`] does each tick before torque
/// shaping. Cost: one [`Trig::new`] (shared by the segments and the controller's `G`), one [`crate::geometry::proximity::sense`] (linear in the
/// number of obstacles), one `torque`; no allocation.
#[allow(clippy::too_many_arguments)]
pub fn control_tick<C: Controller + ?Sized>(
    controller: &C,
    memory: &mut C::State,
    arm: &crate::model::arm::TwoLinkArm,
    state: ArmState,
    goal: Vec2,
    obstacles: &[crate::geometry::obstacle::Obstacle],
    t: f64,
    sensing_range: f64,
) -> ControlOutput {
    let trig = Trig::new(state.q);
    let segments = arm.link_segments_at(&trig);
    let sensed =
        crate::geometry::proximity::sense(&segments, arm.radius(), obstacles, t, sensing_range);
    controller.torque(
        memory,
        &ControlInput {
            t,
            state,
            goal,
            trig,
            segments,
            proximity: &sensed,
        },
    )
}

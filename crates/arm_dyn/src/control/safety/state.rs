//! The filter's memory of one run ([`SafetyState`]): what the barriers differentiate.

use crate::control::clearance_rate::next_rate;
use crate::model::state::{Point, Vec2};

/// Obstacles (the first, by index) whose clearance history the filter keeps (module docs
/// of [`crate::control::safety`]).
pub const TRACKED: usize = 8;

/// The filter's memory of one run: each tracked link-obstacle pair's last sensed signed
/// clearance and its filtered closing speed (the `h'` estimate). `Default` = a fresh run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SafetyState {
    /// Last signed clearance (m) per `[link][obstacle]`; NaN = not sensed at the last tick.
    pub(super) last: [[f64; TRACKED]; 2],
    /// Filtered closing speed (m/s, > 0 approaching) per pair; `None` until it rests on at
    /// least one difference.
    pub(super) rate: [[Option<f64>; TRACKED]; 2],
    /// Time of the last tick (s); NaN before the first.
    pub(super) t_last: f64,
    /// Each tracked obstacle's sensed position at the last tick (m); NaN = none.
    pub(super) position: [Point; TRACKED],
    /// Each tracked obstacle's sensed velocity (m/s; zero until two positions are known),
    /// kept when evasion is on.
    pub(super) velocity: [Vec2; TRACKED],
    /// The joint velocity (rad/s) evasion tracks, if it has taken over.
    pub(super) evasion: Option<Vec2>,
    /// Time (s) of evasion's last evaluation; NaN before the first.
    pub(super) evasion_at: f64,
}

impl Default for SafetyState {
    fn default() -> Self {
        Self {
            last: [[f64::NAN; TRACKED]; 2],
            rate: [[None; TRACKED]; 2],
            t_last: f64::NAN,
            position: [Point::new(f64::NAN, f64::NAN); TRACKED],
            velocity: [Vec2::zeros(); TRACKED],
            evasion: None,
            evasion_at: f64::NAN,
        }
    }
}

impl SafetyState {
    /// Hands the tick an evaluation's result (`SafetyFilter::evaluate`, for a filter that
    /// defers its evaluations): the joint velocity (rad/s) to track from the next tick on,
    /// or `None` for the nominal torque. A filter that evaluates in its own ticks
    /// overwrites it at its next evaluation. A non-finite velocity gives a non-finite
    /// torque (the simulator stops such a run as diverged); the Python `deliver` refuses it.
    pub fn deliver(&mut self, velocity: Option<Vec2>) {
        self.evasion = velocity;
    }

    /// The joint velocity (rad/s) evasion tracks, if it has taken over (the last
    /// evaluation's or delivered result).
    pub fn evasion(&self) -> Option<Vec2> {
        self.evasion
    }

    /// Feeds pair `(link, j)`'s clearance `c` (m) at a tick `dt` (s) after the previous
    /// one (`advanced`: time moved forward) and returns its closing speed if it has a
    /// history; `None` for an untracked obstacle or a fresh pair.
    pub(super) fn update(
        &mut self,
        link: usize,
        j: usize,
        c: f64,
        dt: f64,
        advanced: bool,
        smoothing: f64,
    ) -> Option<f64> {
        if j >= TRACKED {
            return None;
        }
        let last = self.last[link][j];
        self.last[link][j] = c;
        if !(advanced && last.is_finite() && c.is_finite()) {
            self.rate[link][j] = None;
            return None;
        }
        let r = next_rate(self.rate[link][j], last, c, dt, smoothing);
        self.rate[link][j] = r;
        r
    }

    /// Whether pair `(link, j)` was sensed (within range, its clearance finite) at the
    /// last tick; `false` for an untracked obstacle.
    #[inline(always)]
    pub(super) fn was_sensed(&self, link: usize, j: usize) -> bool {
        j < TRACKED && self.last[link][j].is_finite()
    }

    /// Marks pair `(link, j)` as not sensed at this tick.
    pub(super) fn lose(&mut self, link: usize, j: usize) {
        if j < TRACKED {
            self.last[link][j] = f64::NAN;
            self.rate[link][j] = None;
        }
    }
}

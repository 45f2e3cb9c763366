//! Contacts of a run: the episodes of overlap between the arm and the obstacles or itself,
//! the decision to stop at one, and the bound that decides how often a substep is checked.
//!
//! Contacts are never passed through silently: when a point of the arm or an obstacle can
//! move more than one capsule radius within a substep (bound: `h (|q1dot| (l1 + l2) +
//! |q2dot| l2 + v_max)`, joint speeds the larger of the two end states, `v_max` the
//! largest speed any obstacle's motion ever reaches), the substep is
//! also checked at evenly spaced intermediate instants (linear interpolation of the
//! state), at most [`MAX_SWEEP_CHECKS`] of them, so that every check is less than a
//! radius apart. At the default 1 ms step this only triggers above about 28 rad/s or
//! 50 m/s.

use crate::geometry::obstacle::Obstacle;
use crate::geometry::proximity::Proximity;
use crate::geometry::self_collision::{self_separation, DEFAULT_EXCLUSION_RADII};
use crate::model::kinematics::Link;
use crate::model::state::{ArmState, Point};
use crate::sim::config::{SimConfig, MAX_SWEEP_CHECKS};
use crate::sim::metrics::MetricsAccumulator;
use crate::sim::outcome::{CollisionEvent, Contact, StopReason};

/// Open contact episodes, the list of all of them, and the settings that decide what
/// counts as a contact and whether it stops the run.
pub(crate) struct ContactTracker {
    events: Vec<CollisionEvent>,
    open: [Option<(usize, usize)>; 2],
    self_open: Option<usize>,
    stop_on_collision: bool,
    detect_self_collision: bool,
    radius: f64,
    exclusion: f64,
}

impl ContactTracker {
    /// No episode yet; the settings of `cfg` for an arm of capsule radius `radius` (m).
    pub(crate) fn new(cfg: &SimConfig, radius: f64) -> Self {
        Self {
            events: Vec::new(),
            open: [None; 2],
            self_open: None,
            stop_on_collision: cfg.stop_on_collision,
            detect_self_collision: cfg.detect_self_collision,
            radius,
            exclusion: cfg
                .self_collision_exclusion
                .unwrap_or(DEFAULT_EXCLUSION_RADII * radius),
        }
    }

    /// Every episode, in the order they began.
    pub(crate) fn into_events(self) -> Vec<CollisionEvent> {
        self.events
    }

    /// Records the contacts of the arm at `t` (link `segments`, the obstacles it senses
    /// `truth`): the smaller link gap into `acc`, then the episodes. Returns the reason to
    /// stop: the first new contact, if contacts stop the run (`stop_on_collision`).
    #[inline]
    pub(crate) fn record(
        &mut self,
        t: f64,
        segments: &[(Point, Point); 2],
        truth: &Proximity,
        acc: &mut MetricsAccumulator,
    ) -> Option<StopReason> {
        acc.observe_clearance(min_gap(truth));
        let hit = self.update(t, truth, self.self_sep(segments));
        hit.filter(|_| self.stop_on_collision)
    }

    /// The separation (m) of link 2 from link 1, `INFINITY` when self-collision is not
    /// detected or cannot happen.
    #[inline]
    fn self_sep(&self, segments: &[(Point, Point); 2]) -> f64 {
        if !self.detect_self_collision {
            return f64::INFINITY;
        }
        // Cheap exit: with |q2| <= 90 deg the nearest point of link 1 to any point of link 2
        // is the elbow, so nothing beyond an exclusion longer than 2 r can overlap.
        let (base, elbow) = segments[0];
        let tip = segments[1].1;
        let r = self.radius;
        if self.exclusion > 2.0 * r && (elbow - base).dot(&(tip - elbow)) >= 0.0 {
            return f64::INFINITY;
        }
        self_separation(segments, r, self.exclusion)
    }

    fn close(&mut self, index: usize, t: f64) {
        self.events[index].end_time = Some(t);
    }

    fn open_event(&mut self, t: f64, contact: Contact, depth: f64) -> usize {
        self.events.push(CollisionEvent {
            time: t,
            contact,
            depth,
            max_depth: depth,
            end_time: None,
        });
        self.events.len() - 1
    }

    /// Updates the episodes at time `t`; returns the stop reason of the first new contact.
    fn update(&mut self, t: f64, truth: &Proximity, self_sep: f64) -> Option<StopReason> {
        let mut first = None;
        for (i, link) in Link::ALL.iter().enumerate() {
            let overlap = truth.links[i]
                .filter(|lp| lp.separation.penetration > 0.0)
                .map(|lp| (lp.obstacle, lp.separation.penetration));
            match (overlap, self.open[i]) {
                (Some((o, depth)), Some((open_o, idx))) if o == open_o => {
                    let e = &mut self.events[idx];
                    e.max_depth = e.max_depth.max(depth);
                }
                (Some((o, depth)), current) => {
                    if let Some((_, idx)) = current {
                        self.close(idx, t);
                    }
                    let contact = Contact::Obstacle {
                        link: *link,
                        obstacle: o,
                    };
                    let idx = self.open_event(t, contact, depth);
                    self.open[i] = Some((o, idx));
                    first.get_or_insert(StopReason::Collision {
                        time: t,
                        link: *link,
                        obstacle: o,
                        depth,
                    });
                }
                (None, Some((_, idx))) => {
                    self.close(idx, t);
                    self.open[i] = None;
                }
                (None, None) => {}
            }
        }
        if self_sep < 0.0 {
            let depth = -self_sep;
            match self.self_open {
                Some(idx) => {
                    let e = &mut self.events[idx];
                    e.max_depth = e.max_depth.max(depth);
                }
                None => {
                    self.self_open = Some(self.open_event(t, Contact::SelfCollision, depth));
                    first.get_or_insert(StopReason::SelfCollision { time: t, depth });
                }
            }
        } else if let Some(idx) = self.self_open.take() {
            self.close(idx, t);
        }
        first
    }
}

/// The largest speed (m/s) any of `obstacles` ever has ([`crate::geometry::motion::Motion::max_speed`]), 0 without any.
pub(crate) fn max_obstacle_speed(obstacles: &[Obstacle]) -> f64 {
    obstacles
        .iter()
        .map(|o| o.motion().max_speed())
        .fold(0.0, f64::max)
}

/// The smaller of the two links' gaps (m), `INFINITY` without obstacles.
#[inline]
fn min_gap(p: &Proximity) -> f64 {
    p.links.iter().fold(f64::INFINITY, |m, l| {
        m.min(l.map_or(f64::INFINITY, |l| l.separation.distance))
    })
}

/// Bound (m) on how far any point of an arm with link lengths `[l1, l2]` moves relative to
/// any obstacle within a substep of `h` seconds from state `a` to state `b` (joint speeds:
/// the larger of the two ends), obstacles moving at most `obstacle_speed` (m/s).
#[inline]
pub(crate) fn travel_bound(
    [l1, l2]: [f64; 2],
    a: &ArmState,
    b: &ArmState,
    h: f64,
    obstacle_speed: f64,
) -> f64 {
    let w1 = a.qdot.x.abs().max(b.qdot.x.abs());
    let w2 = a.qdot.y.abs().max(b.qdot.y.abs());
    (w1 * (l1 + l2) + w2 * l2 + obstacle_speed) * h
}

/// Into how many evenly spaced checks a substep that moves at most `travel` (m,
/// [`travel_bound`]) is cut so that consecutive checks are at most `radius` apart: 1
/// (its end only) unless `travel > radius`; `None` when that would take more than
/// [`MAX_SWEEP_CHECKS`] (`travel > 1024 * radius`, or NaN): a collision could then pass
/// between two checks, and the simulator stops the run as
/// [`crate::sim::outcome::StopReason::TooFast`] instead of reporting it collision-free.
#[inline]
pub(crate) fn sweep_checks(travel: f64, radius: f64) -> Option<usize> {
    if travel <= radius {
        Some(1)
    } else if travel <= MAX_SWEEP_CHECKS as f64 * radius {
        Some(((travel / radius).ceil() as usize).min(MAX_SWEEP_CHECKS))
    } else {
        None
    }
}

//! Obstacle motions: where an obstacle's reference point is at time `t`.
//!
//! Frame (docs/design.md section 1): base frame, origin at the arm's base, x right, y up,
//! metres; time in seconds, velocities in m/s, angular velocities in rad/s (CCW
//! positive). Motions are translations only: an obstacle keeps its orientation.
//!
//! Every evaluation ([`Motion::position_at`], [`Motion::velocity_at`]) is allocation
//! free; `Waypoints` uses a binary search over its times (O(log n)), the other
//! variants are O(1) (`Circular` costs one `sin_cos`).
//!
//! The variants have public fields so that they can be matched on and built literally;
//! build them through the validating constructors ([`Motion::constant_velocity`],
//! [`Motion::waypoints`], [`Motion::circular`]) or call [`Motion::validate`].
//! [`crate::geometry::obstacle::Obstacle::with_motion`] validates its argument in any case.

use crate::elementary::sin_cos;
use crate::error::{finite, non_negative, ArmError};
use crate::geometry::lists::{PointList, TimeList};
use crate::model::state::{Point, Vec2};

/// Largest `|angular_velocity|` of a circular motion (rad/s).
pub const MAX_ANGULAR_VELOCITY: f64 = 1.0e6;

/// How an obstacle's reference point moves. In a file: `motion = "static"` or a table
/// `{ kind = "constant_velocity", velocity = [..] }` (keys as the variant's fields).
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "std", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "std", serde(rename_all = "snake_case", deny_unknown_fields))]
pub enum Motion {
    /// Does not move: the reference point stays at the obstacle's initial center.
    #[default]
    Static,
    /// Uniform straight-line motion: `position(t) = start + velocity * t`, `start` the
    /// obstacle's initial center (its position at t = 0). Defined for negative `t` too.
    ConstantVelocity {
        /// Velocity (m/s), base frame.
        velocity: Vec2,
    },
    /// Piecewise-linear path through absolute `points` (m, base frame) reached at
    /// `times` (s, strictly increasing): for `times[i] <= t <= times[i+1]`,
    /// `position(t) = points[i] + (t - times[i]) / (times[i+1] - times[i]) * (points[i+1] - points[i])`.
    /// Holds `points[0]` for `t < times[0]` and the last point after the last time.
    /// The obstacle's initial center is ignored (the path is absolute).
    Waypoints {
        /// Times (s), strictly increasing, finite, as many as `points`.
        times: TimeList,
        /// Positions (m), finite, at least one.
        points: PointList,
    },
    /// Uniform circular motion about an absolute `center`:
    /// `position(t) = center + radius * (cos(phase + w t), sin(phase + w t))`,
    /// `w = angular_velocity` (rad/s, CCW positive), `phase` (rad, from +x, CCW).
    /// The obstacle's initial center is ignored.
    Circular {
        /// Center of the circle (m), base frame.
        center: Point,
        /// Radius of the circle (m), >= 0.
        radius: f64,
        /// Angular velocity (rad/s), CCW positive.
        angular_velocity: f64,
        /// Angle at t = 0 (rad), measured CCW from +x.
        #[cfg_attr(feature = "std", serde(default))]
        phase: f64,
    },
}

impl Motion {
    /// A validated [`Motion::ConstantVelocity`]. Errors: `NonFinite` naming
    /// `"velocity"`.
    pub fn constant_velocity(velocity: Vec2) -> Result<Self, ArmError> {
        let m = Motion::ConstantVelocity { velocity };
        m.validate()?;
        Ok(m)
    }

    /// A validated [`Motion::Waypoints`]. Errors: `TooFew` (`"waypoints.points"`, at
    /// least 1), `OutOfRange` (`"waypoints.times"` when the two lengths differ; the
    /// value is the number of times), `NonFinite` (`"waypoints.times"` /
    /// `"waypoints.points"`), `NotIncreasing` (`"waypoints.times"`, index of the first
    /// time not greater than its predecessor).
    pub fn waypoints(times: TimeList, points: PointList) -> Result<Self, ArmError> {
        let m = Motion::Waypoints { times, points };
        m.validate()?;
        Ok(m)
    }

    /// A validated [`Motion::Circular`]. Errors: `NonFinite` (`"circular.center"`,
    /// `"circular.angular_velocity"`, `"circular.phase"`), `Negative` /
    /// `NonFinite` (`"circular.radius"`).
    pub fn circular(
        center: Point,
        radius: f64,
        angular_velocity: f64,
        phase: f64,
    ) -> Result<Self, ArmError> {
        let m = Motion::Circular {
            center,
            radius,
            angular_velocity,
            phase,
        };
        m.validate()?;
        Ok(m)
    }

    /// Checks the invariants documented on each variant (see the constructors for the
    /// errors). `Static` is always valid.
    pub fn validate(&self) -> Result<(), ArmError> {
        match self {
            Motion::Static => Ok(()),
            Motion::ConstantVelocity { velocity } => {
                for &v in velocity.iter() {
                    finite("velocity", v)?;
                }
                Ok(())
            }
            Motion::Waypoints { times, points } => {
                if points.is_empty() {
                    return Err(ArmError::TooFew {
                        name: "waypoints.points",
                        got: 0,
                        min: 1,
                    });
                }
                if times.len() != points.len() {
                    return Err(ArmError::OutOfRange {
                        name: "waypoints.times",
                        value: times.len() as f64,
                        expected: "as many entries as waypoints.points",
                    });
                }
                for &ti in times.iter() {
                    finite("waypoints.times", ti)?;
                }
                for p in points.iter() {
                    for &c in p.coords.iter() {
                        finite("waypoints.points", c)?;
                    }
                }
                if let Some(i) = (1..times.len()).find(|&i| times[i] <= times[i - 1]) {
                    return Err(ArmError::NotIncreasing {
                        name: "waypoints.times",
                        index: i,
                    });
                }
                Ok(())
            }
            Motion::Circular {
                center,
                radius,
                angular_velocity,
                phase,
            } => {
                for &c in center.coords.iter() {
                    finite("circular.center", c)?;
                }
                non_negative("circular.radius", *radius)?;
                finite("circular.angular_velocity", *angular_velocity)?;
                // |w t| stays finite for every t below 1e302 s (1e308 rad/s made NaN).
                if angular_velocity.abs() > MAX_ANGULAR_VELOCITY {
                    return Err(ArmError::OutOfRange {
                        name: "circular.angular_velocity",
                        value: *angular_velocity,
                        expected: "within +-1e6 rad/s",
                    });
                }
                finite("circular.phase", *phase)?;
                Ok(())
            }
        }
    }

    /// Position (m, base frame) of the reference point at time `t` (s), given its
    /// initial position `start` (used by `Static` and `ConstantVelocity` only).
    ///
    /// `t` should be finite; a NaN `t` yields NaN coordinates (or, for `Waypoints`,
    /// the first point) but never panics. No allocation.
    #[inline(always)]
    pub fn position_at(&self, start: Point, t: f64) -> Point {
        // The two O(1) motions inline (sensing poses every obstacle every tick), the
        // others out of line.
        match self {
            Motion::Static => start,
            Motion::ConstantVelocity { velocity } => start + velocity * t,
            _ => self.position_at_out_of_line(start, t),
        }
    }

    /// [`Motion::position_at`] for `Waypoints` and `Circular`, not inlined (the O(1)
    /// variants are handled there).
    #[inline(never)]
    fn position_at_out_of_line(&self, start: Point, t: f64) -> Point {
        match self {
            Motion::Static | Motion::ConstantVelocity { .. } => self.position_at(start, t),
            Motion::Waypoints { times, points } => {
                let (i, s) = segment_at(times, t);
                match s {
                    None => points[i],
                    Some(s) => points[i] + (points[i + 1] - points[i]) * s,
                }
            }
            Motion::Circular {
                center,
                radius,
                angular_velocity,
                phase,
            } => {
                let (sin, cos) = sin_cos(phase + angular_velocity * t);
                center + Vec2::new(cos, sin) * *radius
            }
        }
    }

    /// The largest speed (m/s) the reference point ever has: 0, `|v|`, `radius |w|`, or
    /// the fastest waypoint segment.
    pub fn max_speed(&self) -> f64 {
        match self {
            Motion::Static => 0.0,
            Motion::ConstantVelocity { velocity } => velocity.norm(),
            Motion::Circular {
                radius,
                angular_velocity,
                ..
            } => radius * angular_velocity.abs(),
            Motion::Waypoints { times, points } => times
                .windows(2)
                .zip(points.windows(2))
                .map(|(t, p)| (p[1] - p[0]).norm() / (t[1] - t[0]))
                .fold(0.0, f64::max),
        }
    }

    /// Velocity (m/s, base frame) of the reference point at time `t` (s): the time
    /// derivative of [`Motion::position_at`]. For `Waypoints` it is the slope of the
    /// segment containing `t` (right derivative at a waypoint time, zero before the
    /// first and from the last time on); for `Circular`,
    /// `radius * w * (-sin(phase + w t), cos(phase + w t))`. No allocation.
    #[inline]
    pub fn velocity_at(&self, t: f64) -> Vec2 {
        match self {
            Motion::Static => Vec2::zeros(),
            Motion::ConstantVelocity { velocity } => *velocity,
            Motion::Waypoints { times, points } => match segment_at(times, t) {
                (_, None) => Vec2::zeros(),
                (i, Some(_)) => (points[i + 1] - points[i]) / (times[i + 1] - times[i]),
            },
            Motion::Circular {
                radius,
                angular_velocity,
                phase,
                ..
            } => {
                let (sin, cos) = sin_cos(phase + angular_velocity * t);
                Vec2::new(-sin, cos) * (radius * angular_velocity)
            }
        }
    }
}

/// Locates `t` in strictly increasing `times` (non-empty) by binary search.
/// Returns `(i, Some(s))` when `times[i] <= t < times[i+1]`, `s` in [0, 1) the fraction
/// of the segment; `(0, None)` before the start (or for NaN), `(n-1, None)` from the
/// last time on.
#[inline]
fn segment_at(times: &[f64], t: f64) -> (usize, Option<f64>) {
    // Index of the first time > t.
    let k = times.partition_point(|&ti| ti <= t);
    if k == 0 {
        (0, None)
    } else if k == times.len() {
        (k - 1, None)
    } else {
        let i = k - 1;
        (i, Some((t - times[i]) / (times[k] - times[i])))
    }
}

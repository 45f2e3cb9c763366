//! One recorded row of a run: the arm's pose, what the controller observed and the
//! torques, with the derived columns (tip speed and clearance, potential, Lyapunov
//! function).

use super::{Pose, Simulator};
use crate::control::{Controller, Observation};
use crate::geometry::distance::point_obstacle;
use crate::geometry::obstacle::Obstacle;
use crate::model::state::{Point, Vec2};
use crate::sim::trajectory::Sample;

impl<C: Controller> Simulator<C> {
    /// One row from `pose`, the controller's observation and the (commanded, applied)
    /// torques.
    pub(super) fn sample(
        &self,
        pose: &Pose,
        observation: &Observation,
        (tau_command, tau): (Vec2, Vec2),
    ) -> Sample {
        let (t, state, segments, truth) = (pose.t, &pose.state, &pose.segments, &pose.truth);
        let tip = segments[1].1;
        let tip_clearance = self.tip_clearance(tip, truth.links[1].map(|l| l.obstacle), t);
        let link_clearance = truth
            .links
            .map(|l| l.map_or(f64::INFINITY, |l| l.separation.distance));
        let potential = observation.potential.unwrap_or(f64::NAN);
        let lyapunov = if potential.is_nan() {
            f64::NAN
        } else {
            potential + self.arm.kinetic_energy(state.q, state.qdot)
        };
        // Tip velocity J(q) qdot from the link geometry (no trigonometry): column i of J
        // is rot90(tip - joint_i).
        let (base, elbow) = segments[0];
        let (r1, r2) = (tip - base, tip - elbow);
        let v = Vec2::new(
            -r1.y * state.qdot.x - r2.y * state.qdot.y,
            r1.x * state.qdot.x + r2.x * state.qdot.y,
        );
        let e = self.goal - state.q;
        Sample {
            t,
            q: state.q.into(),
            qdot: state.qdot.into(),
            tau: tau.into(),
            tau_command: tau_command.into(),
            e: e.into(),
            observed_e: observation.e.into(),
            observed_d: observation.d,
            tip: [tip.x, tip.y],
            tip_speed: (v.x * v.x + v.y * v.y).sqrt(),
            tip_clearance,
            link_clearance,
            potential,
            lyapunov,
        }
    }

    /// The end effector's distance (m) to the nearest obstacle at `t`, 0 inside one,
    /// `INFINITY` without obstacles; the same value as [`proximity::nearest_to_point`].
    /// The obstacle nearest to link 2 (`hint`) is measured first, and any other obstacle
    /// whose centre is farther than the best distance plus its bounding radius is skipped
    /// without an exact query.
    fn tip_clearance(&self, tip: Point, hint: Option<usize>, t: f64) -> f64 {
        let exact = |o: &Obstacle| point_obstacle(tip, o, t).distance;
        let mut best = hint.map_or(f64::INFINITY, |i| exact(&self.obstacles[i]));
        for (i, o) in self.obstacles.iter().enumerate() {
            if Some(i) == hint {
                continue;
            }
            let bound = (tip - o.position_at(t)).norm() - o.bounding_radius();
            if bound < best {
                best = best.min(exact(o));
            }
        }
        best
    }
}

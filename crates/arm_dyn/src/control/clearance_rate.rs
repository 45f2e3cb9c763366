//! How fast each sensed clearance shrinks, estimated from the controller's own sensing
//! history (never from obstacle velocities): the memory behind the fuzzy controller's
//! anticipation and the safety filter's barrier rate `h'`.
//!
//! # Estimate (per link `i`, m/s)
//!
//! With `c_i(k)` link `i`'s sensed signed clearance (m, negative inside) at tick time `t_k` (s) to obstacle `o_i(k)`:
//!
//! ```text
//! v_i(k) = (c_i(k-1) - c_i(k)) / (t_k - t_{k-1})     raw closing speed (> 0: approaching)
//! r_i(k) = r_i(k-1) + a (v_i(k) - r_i(k-1)),  a = dt / (T_r + dt)    first-order low-pass
//! ```
//!
//! `T_r` (s) is the smoothing time (0: the raw backward difference, the slope over the
//! last tick; the paper's eq. 18 allows rules over `d(k)` and `d(k-m+1)`, i.e. such a
//! difference over a window). The estimate restarts (`r = 0`, then one tick of raw
//! difference) whenever the nearest obstacle of the link changes, nothing was sensed at
//! the previous tick, time did not advance, or a value is not finite: a jump of the
//! nearest obstacle is not a motion. Cost: a few flops, no allocation.

use crate::geometry::proximity::Proximity;

/// One step of the estimate of the module docs: the closing speed (m/s) after the clearance
/// went from `last` to `now` (m) in `dt` (s, > 0), from the previous filtered speed
/// (`None`: no history, the raw difference) with smoothing time `smoothing` (s). `None`
/// when the result is not finite. Shared by [`ClearanceRates`] and the safety filter's
/// per-pair history ([`crate::control::safety`]).
#[inline]
pub fn next_rate(
    previous: Option<f64>,
    last: f64,
    now: f64,
    dt: f64,
    smoothing: f64,
) -> Option<f64> {
    let v = (last - now) / dt;
    let r = match previous {
        Some(r0) => r0 + dt / (smoothing + dt) * (v - r0),
        None => v,
    };
    r.is_finite().then_some(r)
}

/// One link's last sensed clearance and its filtered closing speed.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LinkRate {
    /// `(obstacle index, clearance m)` at the previous tick; `None` = nothing sensed.
    last: Option<(usize, f64)>,
    /// Filtered closing speed `r` (m/s, > 0 when the clearance shrinks).
    rate: f64,
    /// Whether `rate` rests on at least one difference of the same obstacle.
    valid: bool,
}

impl Default for LinkRate {
    fn default() -> Self {
        Self {
            last: None,
            rate: 0.0,
            valid: false,
        }
    }
}

/// The closing-speed estimator of the module docs, one slot per link. `Default` is a
/// fresh run (no history).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClearanceRates {
    links: [LinkRate; 2],
    /// Time of the previous update (s); NaN before the first.
    t_last: f64,
}

impl Default for ClearanceRates {
    fn default() -> Self {
        Self {
            links: [LinkRate::default(); 2],
            t_last: f64::NAN,
        }
    }
}

impl ClearanceRates {
    /// Feeds this tick's sensing at time `t` (s) with smoothing time `smoothing` (s,
    /// `T_r` >= 0) and returns each link's closing speed `r_i` (m/s, > 0 approaching;
    /// 0 with no valid history).
    #[inline]
    pub fn update(&mut self, t: f64, proximity: &Proximity, smoothing: f64) -> [f64; 2] {
        let dt = t - self.t_last;
        let advanced = dt > 0.0 && dt.is_finite();
        for (slot, now) in self.links.iter_mut().zip(proximity.links.iter()) {
            let now = now.map(|l| (l.obstacle, l.separation.signed_distance()));
            match (slot.last, now) {
                (Some((o0, c0)), Some((o1, c1))) if o0 == o1 && advanced && c1.is_finite() => {
                    let previous = slot.valid.then_some(slot.rate);
                    let r = next_rate(previous, c0, c1, dt, smoothing);
                    slot.valid = r.is_some();
                    slot.rate = r.unwrap_or(0.0);
                }
                _ => {
                    slot.rate = 0.0;
                    slot.valid = false;
                }
            }
            slot.last = now;
        }
        self.t_last = t;
        self.rates()
    }

    /// The current closing speeds per link (m/s), 0 where there is no valid history.
    #[inline]
    pub fn rates(&self) -> [f64; 2] {
        [self.links[0].rate, self.links[1].rate]
    }

    /// Whether link `i`'s rate rests on a difference of the same obstacle.
    #[inline]
    pub fn is_valid(&self, i: usize) -> bool {
        self.links[i].valid
    }
}

//! The robust fuzzy preset and its three input mechanisms (docs/design.md section 8): what
//! [`crate::control::fuzzy_reactive::FuzzyReactive`] feeds Table 2 instead of eq. (11)'s
//! plain distance when they are on. All only change the distance input `d_i`; the rule
//! bases, the error input and the rest of eq. (17) stay the paper's. In the controller they
//! apply in this order: anticipation (on the clearance), eq. (11), the goal fade, the fold.
//!
//! # Self-collision awareness (joint 2)
//!
//! Joint 2 treats the fold, link 2 closing onto link 1 (and the joint's range limit, which
//! lies before it), as an obstacle. Its clearance is the arc the tip still travels before
//! `|q2|` reaches the fold angle `q_f` (rad):
//!
//! ```text
//! c_fold = l2 * max(q_f - |q2|, 0)                    (m)
//! side   = -1 for q2 > 0 (folding counter-clockwise: link 1 is on the left), +1 otherwise
//! d_fold = side * c_fold                              (no approach distance subtracted)
//! d_2    = d_fold  if c_fold < Df_2 and |d_fold| < |d_2,obstacle| (or nothing is sensed),
//!          else d_2,obstacle
//! ```
//!
//! The nearer of the two wins, as joint 1 already takes the nearer of the two links'
//! obstacles. Table 2's CL column then drives joint 2 back (negative torque for `q2 > 0`),
//! exactly as it drives a link away from an obstacle on its left.
//!
//! # Anticipation (both joints)
//!
//! The paper's rule premises (eq. 18) may read the input's history `d(k), ..., d(k-m+1)`.
//! The controller keeps each link's closing speed `r` (m/s, > 0 approaching), estimated
//! from its own sensed clearances ([`crate::control::clearance_rate`]; never from
//! obstacle velocities), and feeds the rule base the clearance predicted `T_a` seconds
//! ahead, a linear extrapolation of `d(k)` and `d(k-1)`:
//!
//! ```text
//! c_ant = max(c - T_a * max(r, 0), 0)                 (m), then eq. (11): d = side * max(c_ant - d_a, 0)
//! ```
//!
//! A receding obstacle (`r < 0`) is not credited; the same geometry approached twice as
//! fast reaches each distance column `T_a r` metres earlier, so it is answered earlier.
//!
//! # Goal fade (both joints)
//!
//! Near its goal the arm trusts the goal (which is clear) and the safety filter, not Table
//! 2's obstacle columns, which push a joint away even at zero error inside `d_a` and park
//! the arm short of a goal near an obstacle (docs/design.md section 6). With the largest
//! joint error `e = max_i |q_i - q_d,i|` (rad) and the fade width `w_g` (rad):
//!
//! ```text
//! w     = min(e / w_g, 1)
//! |d_i| <- |d_i| + (1 - w) (Df_i - |d_i|)    for a sensed |d_i| < Df_i, its side kept
//! ```
//!
//! `e >= w_g`: the inputs unchanged (bit for bit); at the goal every sensed input reads far,
//! where Table 2's Z row is zero. The fold input is applied after it and never faded.

use serde::{Deserialize, Serialize};

/// Which mechanisms a fuzzy controller has by default: the `preset` key of a
/// `kind = "fuzzy"` `[controller]` table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FuzzyPreset {
    /// Eq. (17) exactly (bit-identical to the paper reproduction): no mechanism on.
    #[default]
    Paper,
    /// The paper's law with self-collision awareness, anticipation and the goal fade on
    /// and tuned gains ([`ROBUST_TORQUE_GAIN`] and its neighbours); a scenario with it also
    /// runs the safety filter with its own tuned settings (`[safety]`, on unless
    /// `enabled = false`).
    Robust,
}

impl FuzzyPreset {
    /// Whether the preset turns the mechanisms (and the scenario's safety filter) on.
    pub const fn is_robust(self) -> bool {
        matches!(self, FuzzyPreset::Robust)
    }
}

/// Joint 2's fold input `(c_fold, side)` (module docs): `q2` (rad), `l2` (m), the fold
/// angle `fold_angle` (rad).
#[inline]
pub fn fold_clearance(q2: f64, l2: f64, fold_angle: f64) -> (f64, f64) {
    let c = l2 * (fold_angle - q2.abs()).max(0.0);
    let side = if q2 > 0.0 { -1.0 } else { 1.0 };
    (c, side)
}

/// The anticipated clearance `c_ant` (m) of the module docs for clearance `c` (m), closing
/// speed `r` (m/s) and look-ahead `lookahead` (s).
#[inline]
pub fn anticipated_clearance(c: f64, r: f64, lookahead: f64) -> f64 {
    (c - lookahead * r.max(0.0)).max(0.0)
}

/// Joint 2's distance input with the fold considered: `d_obstacle` (signed clipped, m, or
/// `None`) against `d_fold = side * c_fold`; the smaller magnitude wins, the obstacle on a
/// tie. The fold is only sensed within `range` (m; joint 2's `Df`, beyond which Table 2
/// reads any distance as far): farther, `d_obstacle` is returned unchanged.
#[inline]
pub fn with_fold(d_obstacle: Option<f64>, (c_fold, side): (f64, f64), range: f64) -> Option<f64> {
    if c_fold.partial_cmp(&range) != Some(core::cmp::Ordering::Less) {
        return d_obstacle;
    }
    match d_obstacle {
        Some(d) if d.abs() <= c_fold => Some(d),
        _ => Some(side * c_fold),
    }
}

/// The robust preset's `goal_fade` (rad) when the gains do not set one (chosen on suite
/// seed 2's goal_near_obstacle scenes; SUITE.md measures it on other seeds).
pub const ROBUST_GOAL_FADE: f64 = 0.3;

// The robust preset's gains where they differ from the paper's: the third round of mined
// tuning (`benchmarks/tune_suite.py --start-from docs/img/tune_suite_mined2.json
// --mine-seeds 150-169`, docs/img/tune_suite_mined3.json's `best`, unrounded), adopted after
// a confirmation on fresh suite seeds (SUITE.md, "The preset's defaults become round 3's").
// The paper's `E` and `Dm` are kept; `FuzzyGains::robust` states the whole set.

/// The robust preset's `K` (N m per unit consequent; the paper's `(15, 70)`).
pub const ROBUST_TORQUE_GAIN: [f64; 2] = [29.730050395744634, 81.34035627620166];
/// The robust preset's `Df` (m; the paper's `(0.15, 0.35)`): both joints react from about
/// 0.5 m.
pub const ROBUST_D_FAR: [f64; 2] = [0.5025391761018384, 0.4582694512418599];
/// The robust preset's `d_a` (m, both joints; the paper's 0.15).
pub const ROBUST_APPROACH: f64 = 0.10615880682094161;
/// The robust preset's `K_D` (N m s; the paper's `(8, 15)`).
pub const ROBUST_KD: [f64; 2] = [12.225098267493461, 12.378525938885593];
/// The robust preset's anticipation time `T_a` (s; 0.25 before the tuning).
pub const ROBUST_LOOKAHEAD: f64 = 0.47109525518607476;

/// The distance inputs `d` (signed clipped, m) faded toward far near the goal (module
/// docs): `e` the largest joint error `max_i |q_i - q_d,i|` (rad), `width` the fade's
/// (rad, > 0), `d_far` each joint's `Df` (m). With `w = min(e / width, 1)`, a sensed
/// `|d_i| < Df_i` becomes `|d_i| + (1 - w) (Df_i - |d_i|)`, its side (sign bit) kept;
/// `e >= width` (or NaN) leaves `d` unchanged.
#[inline]
pub fn goal_faded(d: [Option<f64>; 2], e: f64, width: f64, d_far: [f64; 2]) -> [Option<f64>; 2] {
    // `f64::min` returns 1 for a NaN `e`: the inputs are then left alone.
    let w = (e / width).min(1.0);
    if w >= 1.0 {
        return d;
    }
    let mut out = d;
    for (x, df) in out.iter_mut().zip(d_far) {
        if let Some(v) = x {
            let m = v.abs();
            if m < df {
                *v = (m + (1.0 - w) * (df - m)).copysign(*v);
            }
        }
    }
    out
}

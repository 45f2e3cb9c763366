//! The paper's fuzzy reactive controller, eq. (17) with Table 2 (section IV), as fixed by
//! docs/design.md sections 1 and 3.
//!
//! # Public API
//!
//! ```text
//! pub struct FuzzyGains { pub e_range: [f64; 2], pub torque_gain: [f64; 2],  // E rad, K N m
//!                         pub d_mid: [f64; 2], pub d_far: [f64; 2],          // Dm, Df m
//!                         pub approach: [f64; 2],                            // d_a m
//!                         pub kd: [f64; 2], pub kp_attract: [f64; 2],        // N m s, N m/rad
//!                         pub table: Option<[ConsequentTable; 2]>,           // None: Table 2
//!                         pub preset: FuzzyPreset, pub self_avoidance: Option<bool>,
//!                         pub anticipation: Option<bool>, pub fold_angle: f64,  // rad
//!                         pub lookahead: f64, pub rate_smoothing: f64,         // s
//!                         pub goal_fade: Option<f64> }                         // rad
//! impl FuzzyGains { pub const fn paper_defaults() -> Self; pub const fn robust() -> Self;
//!                   pub const fn preset_defaults(preset: FuzzyPreset) -> Self;
//!                   pub fn validate(&self) -> Result<(), ArmError> }
//! impl Default for FuzzyGains                                     // = paper_defaults()
//! pub struct FuzzyReactive                                        // Copy, 4.8 kB (two rule bases)
//! impl FuzzyReactive {
//!     pub fn new(arm: TwoLinkArm, gains: FuzzyGains) -> Result<Self, ArmError>;
//!     pub fn paper() -> Self;                                     // paper arm, defaults
//!     pub fn arm(&self) -> &TwoLinkArm;
//!     pub fn gains(&self) -> &FuzzyGains;
//!     pub fn rule_bases(&self) -> &[PaperFis<f64>; 2];            // one per joint
//!     pub fn distance_inputs(&self, segments: &[(Point, Point); 2],
//!                            proximity: &Proximity) -> [Option<f64>; 2];  // eq. (11), m
//!     pub fn fuzzy_torque(&self, e_f: Vec2, d: [Option<f64>; 2]) -> Vec2; // K .* t, N m
//! }
//! pub struct FuzzyState { pub rates: ClearanceRates }              // per-run memory
//! impl Controller for FuzzyReactive                               // State = FuzzyState, name() = "fuzzy"
//! ```
//!
//! # Law
//!
//! ```text
//! T = G(q) + tau_fuzzy - K_D qdot + K_pa (q_d - q)                      (17)   N m
//! tau_fuzzy_i = K_i * t_i(e_f_i, d_i)             e_f = q - q_d (erratum, below), rad
//! d_i = side_i * max(d_o,i - d_a,i, 0)            (11), m, side -1 left / +1 right
//! ```
//!
//! * `t_i` is joint `i`'s zero-order Takagi-Sugeno rule base, Table 2 exactly as printed
//!   (`fuzzy_core::paper_rule_base(E_i, Dm_i, Df_i)`): e sets BN SN Z SP BP peaking at
//!   `-E, -E/2, 0, E/2, E`; d sets FL L CL | CR R FR with CL/CR at zero clearance, L/R at
//!   `-/+Dm`, FL/FR from `-/+Df` outwards; product t-norm, weighted average (20). The sign
//!   bit of `d` picks the side, also at zero (`-0.0` = left = CL column, `+0.0` = right = CR).
//!   Output: a dimensionless consequent in `[-0.5, 0.5]`, scaled by `K_i` (N m per unit).
//!   The optional `table` gains replace Table 2 per joint (e.g. a fitted rule base,
//!   [`crate::control::rule_table`]); the sets stay the paper's.
//! * The robust preset (`preset = "robust"`, [`crate::control::fuzzy_preset`]) changes only
//!   the distance inputs `d_i`: anticipated clearances (the sensed closing speed, a history
//!   of the input as eq. (18) allows), a fade toward far within `goal_fade` rad of the goal,
//!   and, for joint 2, the fold onto link 1 as an obstacle. Each is switchable
//!   (`anticipation`, `goal_fade = 0`, `self_avoidance`); with all off the law is the
//!   paper's, bit for bit.
//! * Joint 1 sees the nearer of the two links' nearest obstacles, joint 2 link 2's, the
//!   side judged from the joint's axis ([`crate::geometry::proximity::joint_distances`]); the clipped
//!   signed distance is [`crate::geometry::proximity::signed_clipped_distance`] with `d_a,i`.
//! * A joint that senses nothing (no obstacle, or all beyond the simulator's sensing
//!   range) gets the mean of the FL and FR columns (`eval_unsensed`): no side favoured.
//! * `K_D qdot` is the paper's damping (section V: `K_D = diag(8, 15)` N m s).
//! * `K_pa (q_d - q)`: an optional small attractive P term (docs/design.md section 6, default 0:
//!   the paper has none). `(1, 10)` N m/rad frees the arm from the "obstacle under the
//!   base" local minimum; larger values deadlock it.
//!
//! # Erratum (docs/design.md section 1)
//!
//! The paper defines `e = q_d - q` (eq. 12), but with that input Table 2's far-field
//! columns FL/FR output a torque of the sign of `-e`, pushing every joint *away* from its
//! goal. The table agrees with its own obstacle columns (CL -> move right, CR -> move
//! left) only when fed `e_f = q - q_d`, which is what this controller does (and what it
//! reports as [`Observation::e`]). The table is antisymmetric, `t(-e, -d) = -t(e, d)`, so
//! the alternative fix (flip the output and the side) gives identical motion.
//!
//! # Known limits (docs/design.md section 6)
//!
//! Not the gradient of a potential (no Lyapunov proof, `Observation::potential` is
//! `None`); a joint parks short of an obstacle on its goal side; local minima; torque
//! steps of up to about 12 N m per tick when the nearest obstacle changes side (filter or
//! rate-limit in the simulator); fast head-on obstacles still hit the arm.
//!
//! # Cost, failure behaviour
//!
//! One [`crate::geometry::proximity::joint_distances`] (two cross products), two fuzzy evaluations
//! (at most 4 of the 30 rules fire each), one `G` from the tick's shared
//! [`crate::model::trig::Trig`] (no trigonometry of its own): about 30 ns, no allocation. Never panics: a non-finite state or goal gives a non-finite torque (NaN
//! propagates through `G` and the damping and P products; `fuzzy_core` itself returns
//! its finite fallback 0 for a NaN input), which the simulator reports as divergence.

use fuzzy_core::{paper_rule_base, paper_rule_base_with_table, FuzzyError, PaperFis};

use crate::control::clearance_rate::ClearanceRates;
use crate::control::fuzzy_preset::{
    anticipated_clearance, fold_clearance, goal_faded, with_fold, FuzzyPreset, ROBUST_APPROACH,
    ROBUST_D_FAR, ROBUST_GOAL_FADE, ROBUST_KD, ROBUST_LOOKAHEAD, ROBUST_TORQUE_GAIN,
};
use crate::control::rule_table::{check_tables, joint_tables, ConsequentTable};
use crate::control::{ControlInput, ControlOutput, Controller, Observation};
use crate::error::{non_negative, positive, ArmError};
use crate::geometry::proximity::{joint_distances, signed_clipped_distance, Proximity};
use serde::{Deserialize, Serialize};

use crate::model::arm::{TwoLinkArm, PAPER_KD};
use crate::model::per_joint::per_joint_opt;
use crate::model::state::{ArmState, Point, Vec2};

/// The error names of the per-joint keys, `[joint 1, joint 2]`.
const E: [&str; 2] = ["E[0]", "E[1]"];
const K: [&str; 2] = ["K[0]", "K[1]"];
const DM: [&str; 2] = ["Dm[0]", "Dm[1]"];
const DF: [&str; 2] = ["Df[0]", "Df[1]"];
const DA: [&str; 2] = ["d_a[0]", "d_a[1]"];
const KD: [&str; 2] = ["kd[0]", "kd[1]"];
const KP: [&str; 2] = ["kp[0]", "kp[1]"];

/// The default fold angle (rad) of self-avoidance: inside the suite's q2 range of +-2.6 rad
/// and below the self-collision angle of the default capsules (about 2.8 rad), with room to
/// stop.
const FOLD_ANGLE: f64 = 2.5;
/// The default anticipation time `T_a` (s).
const LOOKAHEAD: f64 = 0.25;
/// The default closing-speed smoothing `T_r` (s).
const RATE_SMOOTHING: f64 = 0.02;

/// Configuration of [`FuzzyReactive`], one entry per joint (module docs). This is the
/// `[controller]` table of `kind = "fuzzy"`: the keys are the paper's names (`E`, `K`,
/// `Dm`, `Df`, `d_a`, `kd`, `kp`), each `[joint 1, joint 2]` or one number for both, every
/// one optional: an absent key takes its `preset`'s value ([`FuzzyGains::paper_defaults`],
/// [`FuzzyGains::robust`]). Errors name the same keys. Written, every key is there (the
/// optional switches only when set), so a written table reads back equal.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "FuzzyKeys")]
pub struct FuzzyGains {
    /// `E` (rad): the error at which BN/BP saturate (peaks at `-E, -E/2, 0, E/2, E`).
    /// Finite, > 0.
    #[serde(rename = "E")]
    pub e_range: [f64; 2],
    /// `K` (N m per unit consequent): scales the rule-base output (in `[-0.5, 0.5]`).
    /// Finite, >= 0.
    #[serde(rename = "K")]
    pub torque_gain: [f64; 2],
    /// `Dm` (m): peaks of L and R at `-Dm`, `+Dm`. Finite, > 0.
    #[serde(rename = "Dm")]
    pub d_mid: [f64; 2],
    /// `Df` (m): FL and FR are 1 beyond `-Df`, `+Df`. Finite, `> Dm`.
    #[serde(rename = "Df")]
    pub d_far: [f64; 2],
    /// `d_a` (m): minimum approach distance of eq. (11), subtracted from the clearance.
    /// Finite, >= 0.
    #[serde(rename = "d_a")]
    pub approach: [f64; 2],
    /// `K_D` (N m s): damping. Finite, >= 0.
    pub kd: [f64; 2],
    /// `K_pa` (N m/rad): optional attractive P term (docs/design.md section 6). Finite, >= 0;
    /// 0 (the paper's law) by default.
    #[serde(rename = "kp")]
    pub kp_attract: [f64; 2],
    /// `table`: per-joint consequent tables replacing Table 2 (dimensionless, rows BN..BP
    /// of `e_f`, columns FL..FR of `d`; [`crate::control::rule_table`]). `None` (the
    /// default): Table 2, and the key is not written (a gains dict without it). Finite entries.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub table: Option<[ConsequentTable; 2]>,
    /// `preset`: `"paper"` (default, eq. 17 exactly) or `"robust"` (self-avoidance and
    /// anticipation on unless switched off below; in a scenario the safety filter too).
    pub preset: FuzzyPreset,
    /// `self_avoidance`: joint 2 treats the fold onto link 1 as an obstacle
    /// ([`crate::control::fuzzy_preset`]); absent = the preset's choice.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub self_avoidance: Option<bool>,
    /// `anticipation`: the clearances fed to the rule bases are predicted `lookahead`
    /// seconds ahead from the sensed closing speed; absent = the preset's choice.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub anticipation: Option<bool>,
    /// `fold_angle` (rad): the `|q2|` at which self-avoidance reads zero clearance.
    /// Finite, > 0 (2.5).
    pub fold_angle: f64,
    /// `lookahead` (s): the anticipation time `T_a`. Finite, >= 0 (0.25; the robust
    /// preset's [`crate::control::fuzzy_preset::ROBUST_LOOKAHEAD`], 0.471).
    pub lookahead: f64,
    /// `rate_smoothing` (s): smoothing time `T_r` of the closing-speed estimate
    /// ([`crate::control::clearance_rate`]). Finite, >= 0 (0.02).
    pub rate_smoothing: f64,
    /// `goal_fade` (rad): within this joint error of the goal (largest of the two joints)
    /// the distance inputs fade toward far, reaching it at the goal
    /// ([`crate::control::fuzzy_preset`]); 0 is off. Finite, >= 0; absent = the preset's
    /// choice ([`crate::control::fuzzy_preset::ROBUST_GOAL_FADE`] for the robust one, else 0;
    /// in a scenario whose safety filter is off, 0: the fade trusts the filter).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goal_fade: Option<f64>,
}

impl FuzzyGains {
    /// The prototype's per-joint values (docs/design.md section 3): `E = (1.5, 3.0)` rad,
    /// `K = (15, 70)` N m, `Dm = (0.05, 0.20)` m, `Df = (0.15, 0.35)` m, `d_a = 0.15` m,
    /// `K_D = (8, 15)` N m s (the paper's), `K_pa = 0`.
    ///
    /// Joint 2 reacts from farther away than joint 1 (with equal ranges the arm stalls
    /// far from the goal), and its large `E2` keeps the folding error in the small-error
    /// rows so that joint 2 unfolds again. Near the goal the law is linear with stiffness
    /// `K_i 0.1 / (E_i / 2) = (2.0, 4.67)` N m/rad; with `K_D1 = 8` on an inertia near
    /// 11 kg m^2, joint 1 settles in about 10 s.
    ///
    /// Measured (paper arm, start `(1.0, 0.3)`, goal `(-1.0, 0.3)`, RK4 at 1 kHz, 25 s,
    /// sensing range 1 m, docs/design.md section 5's scenes): Case 1a reaches the goal within
    /// 0.03 rad along a 3.9 rad joint-space path (the long way round) with a minimum
    /// clearance of 0.24 m; Case 1b within 0.001 rad along 2.05 rad; Case 2 within
    /// 0.01 rad, minimum clearance 0.08 m (PD plus gravity collides in 1a and 2).
    pub const fn paper_defaults() -> Self {
        Self {
            e_range: [1.5, 3.0],
            torque_gain: [15.0, 70.0],
            d_mid: [0.05, 0.20],
            d_far: [0.15, 0.35],
            approach: [0.15, 0.15],
            kd: PAPER_KD,
            kp_attract: [0.0, 0.0],
            table: None,
            preset: FuzzyPreset::Paper,
            self_avoidance: None,
            anticipation: None,
            fold_angle: FOLD_ANGLE,
            lookahead: LOOKAHEAD,
            rate_smoothing: RATE_SMOOTHING,
            goal_fade: None,
        }
    }

    /// The robust preset ([`crate::control::fuzzy_preset`]): self-avoidance, anticipation
    /// and the goal fade on (`fold_angle` 2.5 rad, `lookahead` 0.471 s, `rate_smoothing`
    /// 0.02 s, `goal_fade` 0.3 rad), with tuned gains (the third round of mined tuning,
    /// [`crate::control::fuzzy_preset::ROBUST_TORQUE_GAIN`] and its neighbours):
    /// `K = (29.73, 81.34)` N m, `Df = (0.5025, 0.4583)` m, `d_a = 0.1062` m,
    /// `K_D = (12.23, 12.38)` N m s; the paper's `E = (1.5, 3.0)` rad and
    /// `Dm = (0.05, 0.20)` m. A scenario with it runs the safety filter too, with its own
    /// defaults ([`crate::control::safety::SafetyConfig::robust`]).
    pub const fn robust() -> Self {
        let mut g = Self::paper_defaults();
        g.preset = FuzzyPreset::Robust;
        g.torque_gain = ROBUST_TORQUE_GAIN;
        g.d_far = ROBUST_D_FAR;
        g.approach = [ROBUST_APPROACH; 2];
        g.kd = ROBUST_KD;
        g.lookahead = ROBUST_LOOKAHEAD;
        g
    }

    /// The defaults of `preset`: what a table with only `preset` reads as.
    pub const fn preset_defaults(preset: FuzzyPreset) -> Self {
        match preset {
            FuzzyPreset::Paper => Self::paper_defaults(),
            FuzzyPreset::Robust => Self::robust(),
        }
    }

    /// Whether self-avoidance is on (`self_avoidance`, else the preset's).
    pub fn self_avoidance_on(&self) -> bool {
        self.self_avoidance.unwrap_or(self.preset.is_robust())
    }

    /// Whether anticipation is on (`anticipation`, else the preset's).
    pub fn anticipation_on(&self) -> bool {
        self.anticipation.unwrap_or(self.preset.is_robust())
    }

    /// The goal fade (rad; `goal_fade`, else the preset's; 0 = off).
    pub fn goal_fade_width(&self) -> f64 {
        self.goal_fade.unwrap_or(if self.preset.is_robust() {
            ROBUST_GOAL_FADE
        } else {
            0.0
        })
    }

    /// Checks every entry (field docs). Errors name it by its key, e.g. `"E[1]"`,
    /// `"Df[0]"` (`OutOfRange`, expected `"> Dm"`).
    pub fn validate(&self) -> Result<(), ArmError> {
        crate::geometry::proximity::check_approach(self.approach, DA)?;
        for i in 0..2 {
            positive(E[i], self.e_range[i])?;
            non_negative(K[i], self.torque_gain[i])?;
            positive(DM[i], self.d_mid[i])?;
            positive(DF[i], self.d_far[i])?;
            if self.d_far[i] <= self.d_mid[i] {
                return Err(ArmError::OutOfRange {
                    name: DF[i],
                    value: self.d_far[i],
                    expected: "> Dm",
                });
            }
            non_negative(KD[i], self.kd[i])?;
            non_negative(KP[i], self.kp_attract[i])?;
        }
        if let Some(t) = &self.table {
            check_tables(t)?;
        }
        positive("fold_angle", self.fold_angle)?;
        non_negative("lookahead", self.lookahead)?;
        non_negative("rate_smoothing", self.rate_smoothing)?;
        if let Some(w) = self.goal_fade {
            non_negative("goal_fade", w)?;
        }
        Ok(())
    }
}

impl Default for FuzzyGains {
    fn default() -> Self {
        Self::paper_defaults()
    }
}

/// The `[controller]` keys of `kind = "fuzzy"` as read: every one optional, an absent one
/// taking its value from the table's `preset` ([`FuzzyGains::preset_defaults`]). Not a
/// second schema: [`FuzzyGains`] is what is written and shown; this only holds the keys
/// until the preset is known. A key added to [`FuzzyGains`] is added here too (the test
/// `an_absent_fuzzy_key_takes_its_presets_value_and_a_written_table_reads_back_equal`
/// fails otherwise, the written key being unknown here).
#[derive(Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct FuzzyKeys {
    #[serde(rename = "E", deserialize_with = "per_joint_opt")]
    e_range: Option<[f64; 2]>,
    #[serde(rename = "K", deserialize_with = "per_joint_opt")]
    torque_gain: Option<[f64; 2]>,
    #[serde(rename = "Dm", deserialize_with = "per_joint_opt")]
    d_mid: Option<[f64; 2]>,
    #[serde(rename = "Df", deserialize_with = "per_joint_opt")]
    d_far: Option<[f64; 2]>,
    #[serde(rename = "d_a", deserialize_with = "per_joint_opt")]
    approach: Option<[f64; 2]>,
    #[serde(deserialize_with = "per_joint_opt")]
    kd: Option<[f64; 2]>,
    #[serde(rename = "kp", deserialize_with = "per_joint_opt")]
    kp_attract: Option<[f64; 2]>,
    #[serde(deserialize_with = "joint_tables")]
    table: Option<[ConsequentTable; 2]>,
    preset: FuzzyPreset,
    self_avoidance: Option<bool>,
    anticipation: Option<bool>,
    fold_angle: Option<f64>,
    lookahead: Option<f64>,
    rate_smoothing: Option<f64>,
    goal_fade: Option<f64>,
}

impl From<FuzzyKeys> for FuzzyGains {
    fn from(k: FuzzyKeys) -> Self {
        let d = FuzzyGains::preset_defaults(k.preset);
        FuzzyGains {
            e_range: k.e_range.unwrap_or(d.e_range),
            torque_gain: k.torque_gain.unwrap_or(d.torque_gain),
            d_mid: k.d_mid.unwrap_or(d.d_mid),
            d_far: k.d_far.unwrap_or(d.d_far),
            approach: k.approach.unwrap_or(d.approach),
            kd: k.kd.unwrap_or(d.kd),
            kp_attract: k.kp_attract.unwrap_or(d.kp_attract),
            table: k.table,
            preset: k.preset,
            self_avoidance: k.self_avoidance,
            anticipation: k.anticipation,
            fold_angle: k.fold_angle.unwrap_or(d.fold_angle),
            lookahead: k.lookahead.unwrap_or(d.lookahead),
            rate_smoothing: k.rate_smoothing.unwrap_or(d.rate_smoothing),
            goal_fade: k.goal_fade,
        }
    }
}

/// Maps a [`FuzzyError`] of joint `i`'s rule base onto the [`FuzzyGains`] field it names
/// (`E`/`2/E` -> `e_range`, `Dm`/`1/Dm` -> `d_mid`, `Df`/`1/(Df - Dm)` -> `d_far`).
fn rule_base_error(gains: &FuzzyGains, i: usize, err: FuzzyError) -> ArmError {
    let param = match err {
        FuzzyError::NonFinite { param, .. }
        | FuzzyError::NotPositive { param, .. }
        | FuzzyError::Unordered { param, .. }
        | FuzzyError::ZeroWidth { param, .. } => param,
        _ => "E",
    };
    if param.contains("Df") {
        ArmError::OutOfRange {
            name: DF[i],
            value: gains.d_far[i],
            expected: "> Dm, with 1/(Df - Dm) finite",
        }
    } else if param.contains("Dm") {
        ArmError::OutOfRange {
            name: DM[i],
            value: gains.d_mid[i],
            expected: "> 0, with 1/Dm finite",
        }
    } else {
        ArmError::OutOfRange {
            name: E[i],
            value: gains.e_range[i],
            expected: "> 0, with 2/E finite",
        }
    }
}

/// The memory of one run of [`FuzzyReactive`] ([`Controller::State`]): what it sensed at
/// its own previous ticks. The paper preset never reads it (eq. 17 is memoryless).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FuzzyState {
    /// Closing speed of each link's clearance, from the sensed history.
    pub rates: ClearanceRates,
}

/// The fuzzy reactive controller, eq. (17) (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FuzzyReactive {
    arm: TwoLinkArm,
    gains: FuzzyGains,
    fis: [PaperFis<f64>; 2],
    /// Any mechanism of the robust preset on (else eq. 17's plain inputs).
    mechanisms: bool,
}

impl FuzzyReactive {
    /// A controller for `arm` (its `G` is compensated) with validated `gains`, building
    /// one Table 2 rule base per joint from `(E_i, Dm_i, Df_i)`.
    ///
    /// Errors: [`FuzzyGains::validate`]'s; then a rule base that `fuzzy_core` still
    /// rejects (a width so small that its inverse overflows, e.g.
    /// `d_far - d_mid = 1e-320`) as `OutOfRange` naming the field the
    /// [`FuzzyError`] points at (`"E[i]"`, `"Dm[i]"` or `"Df[i]"`).
    pub fn new(arm: TwoLinkArm, gains: FuzzyGains) -> Result<Self, ArmError> {
        gains.validate()?;
        let build = |i: usize| {
            let (e, dm, df) = (gains.e_range[i], gains.d_mid[i], gains.d_far[i]);
            match &gains.table {
                None => paper_rule_base::<f64>(e, dm, df),
                Some(t) => paper_rule_base_with_table::<f64>(e, dm, df, t[i]),
            }
            .map_err(|err| rule_base_error(&gains, i, err))
        };
        let fis = [build(0)?, build(1)?];
        let mechanisms =
            gains.self_avoidance_on() || gains.anticipation_on() || gains.goal_fade_width() > 0.0;
        Ok(Self {
            arm,
            gains,
            fis,
            mechanisms,
        })
    }

    /// The paper's arm with [`FuzzyGains::paper_defaults`].
    pub fn paper() -> Self {
        Self::new(TwoLinkArm::paper(), FuzzyGains::paper_defaults())
            .expect("the paper defaults are valid")
    }

    /// The arm model whose gravity torque is compensated.
    pub fn arm(&self) -> &TwoLinkArm {
        &self.arm
    }

    /// The gains.
    pub fn gains(&self) -> &FuzzyGains {
        &self.gains
    }

    /// The two rule bases, `[joint 1, joint 2]`.
    pub fn rule_bases(&self) -> &[PaperFis<f64>; 2] {
        &self.fis
    }

    /// The distance input `d_i` (m) of each joint, eq. (11) with the clearance clipped at
    /// zero: `side * max(d_o - d_a,i, 0)`, `-0.0` / `+0.0` within `d_a` on the left /
    /// right; `None` for a joint that senses nothing. `segments` and `proximity` as in
    /// [`ControlInput`].
    #[inline]
    pub fn distance_inputs(
        &self,
        segments: &[(Point, Point); 2],
        proximity: &Proximity,
    ) -> [Option<f64>; 2] {
        let jd = joint_distances(segments, proximity);
        [
            jd[0]
                .as_ref()
                .map(|j| signed_clipped_distance(j, self.gains.approach[0])),
            jd[1]
                .as_ref()
                .map(|j| signed_clipped_distance(j, self.gains.approach[1])),
        ]
    }

    /// The distance inputs with the robust mechanisms that are on
    /// ([`crate::control::fuzzy_preset`]): anticipated clearances (updating the closing
    /// speeds in `memory`), the goal fade (the largest joint error against `goal_fade`),
    /// then joint 2's fold. With all off, [`Self::distance_inputs`].
    #[inline(always)]
    pub fn robust_distance_inputs(
        &self,
        memory: &mut FuzzyState,
        input: &ControlInput<'_>,
    ) -> [Option<f64>; 2] {
        let g = &self.gains;
        let mut jd = joint_distances(&input.segments, input.proximity);
        if g.anticipation_on() {
            let rates = memory
                .rates
                .update(input.t, input.proximity, g.rate_smoothing);
            for j in jd.iter_mut().flatten() {
                j.clearance = anticipated_clearance(j.clearance, rates[j.link], g.lookahead);
            }
        }
        let mut d = [0, 1].map(|i| {
            jd[i]
                .as_ref()
                .map(|j| signed_clipped_distance(j, g.approach[i]))
        });
        let fade = g.goal_fade_width();
        if fade > 0.0 {
            let e = input.state.q - input.goal;
            d = goal_faded(d, e.x.abs().max(e.y.abs()), fade, g.d_far);
        }
        if g.self_avoidance_on() {
            let fold = fold_clearance(input.state.q.y, self.arm.l2(), g.fold_angle);
            d[1] = with_fold(d[1], fold, g.d_far[1]);
        }
        d
    }

    /// `tau_fuzzy` (N m): `K_i * t_i(e_f_i, d_i)`, or `K_i * t_i,unsensed(e_f_i)` (mean of
    /// the FL and FR columns) for `d_i = None`. `e_f = q - q_d` (rad, the erratum of the
    /// module docs), `d` from [`FuzzyReactive::distance_inputs`] (m).
    #[inline]
    pub fn fuzzy_torque(&self, e_f: Vec2, d: [Option<f64>; 2]) -> Vec2 {
        let t = |i: usize| {
            let fis = &self.fis[i];
            let out = match d[i] {
                Some(d) => fis.eval(e_f[i], d),
                None => fis.eval_unsensed(e_f[i]),
            };
            self.gains.torque_gain[i] * out
        };
        Vec2::new(t(0), t(1))
    }
}

impl Controller for FuzzyReactive {
    type State = FuzzyState;

    /// Eq. (17): `T = G(q) + K .* t(q - q_d, d) - K_D qdot + K_pa (q_d - q)` (N m).
    /// Always inlined: in a tick the compiler then keeps the `ControlInput` in registers
    /// instead of spilling it for a call (measured 12 ns of a 176 ns tick).
    #[inline(always)]
    fn torque(&self, memory: &mut FuzzyState, input: &ControlInput<'_>) -> ControlOutput {
        let ArmState { q, qdot } = input.state;
        // ERRATUM (docs/design.md section 1): Table 2 is fed e_f = q - q_d, not eq. (12)'s
        // e = q_d - q; with the paper's sign its far-field columns push away from the goal.
        let e_f = q - input.goal;
        let d = if self.mechanisms {
            self.robust_distance_inputs(memory, input)
        } else {
            self.distance_inputs(&input.segments, input.proximity)
        };
        let tau_fuzzy = self.fuzzy_torque(e_f, d);
        let [kd1, kd2] = self.gains.kd;
        let [kp1, kp2] = self.gains.kp_attract;
        let tau = self.arm.gravity_at(&input.trig)
            + tau_fuzzy
            + Vec2::new(-kd1 * qdot.x - kp1 * e_f.x, -kd2 * qdot.y - kp2 * e_f.y);
        ControlOutput {
            tau,
            observation: Observation {
                // Reported in the one convention of every recorded error, e = q_d - q
                // (docs/design.md section 1); the law's own input e_f is its negative.
                e: input.goal - q,
                d: [d[0].unwrap_or(f64::INFINITY), d[1].unwrap_or(f64::INFINITY)],
                potential: None,
            },
        }
    }

    fn name(&self) -> &'static str {
        "fuzzy"
    }
}

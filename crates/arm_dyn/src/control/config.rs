//! Which controller a scenario runs, as plain data: the `[controller]` table of a scenario
//! file (`kind = "fuzzy"`, `"pd_gravity"`, `"khatib"` or `"harmonic"`, then that law's
//! gains), from which [`ControllerConfig::build`] makes the [`AnyController`].
//!
//! The gains are each controller's own configuration type, so its defaults, its key names
//! and its checks live in one place, beside the law: [`FuzzyGains`], [`PdGains`],
//! [`KhatibGains`], [`HarmonicParams`]. Adding a controller adds a variant here and in
//! [`AnyController`].

use core::fmt;
use core::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::control::any_controller::AnyController;
use crate::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use crate::control::harmonic::{HarmonicController, HarmonicParams};
use crate::control::khatib::{Khatib, KhatibGains};
use crate::control::pd_gravity::{PdGains, PdGravity};
use crate::error::ArmError;
use crate::geometry::obstacle::Obstacle;
use crate::model::arm::TwoLinkArm;
use crate::model::state::Vec2;

/// The `[controller]` table (module docs). Tag key `kind`, required.
// The fuzzy variant carries its optional consequent tables (480 bytes): plain Copy data read
// once per scenario, so it stays inline rather than boxed.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerConfig {
    /// The paper's fuzzy reactive law, eq. (17).
    Fuzzy(FuzzyGains),
    /// PD plus gravity, eq. (14).
    PdGravity(PdGains),
    /// Khatib's FIRAS repulsion plus a quadratic goal well.
    Khatib(KhatibGains),
    /// The harmonic potential field, eq. (16).
    Harmonic(HarmonicParams),
}

/// The controller kinds, in the order of [`ControllerConfig`]'s variants.
pub const KINDS: [ControllerKind; 4] = [
    ControllerKind::Fuzzy,
    ControllerKind::PdGravity,
    ControllerKind::Khatib,
    ControllerKind::Harmonic,
];

/// A controller's kind without its gains: the `kind` string of a file, the name of
/// [`crate::control::Controller::name`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ControllerKind {
    /// `"fuzzy"`.
    Fuzzy,
    /// `"pd_gravity"`.
    PdGravity,
    /// `"khatib"`.
    Khatib,
    /// `"harmonic"`.
    Harmonic,
}

impl ControllerKind {
    /// The name used in files, tables and logs.
    pub const fn name(self) -> &'static str {
        match self {
            ControllerKind::Fuzzy => "fuzzy",
            ControllerKind::PdGravity => "pd_gravity",
            ControllerKind::Khatib => "khatib",
            ControllerKind::Harmonic => "harmonic",
        }
    }

    /// This kind with its default gains.
    pub fn default_config(self) -> ControllerConfig {
        match self {
            ControllerKind::Fuzzy => ControllerConfig::Fuzzy(FuzzyGains::default()),
            ControllerKind::PdGravity => ControllerConfig::PdGravity(PdGains::default()),
            ControllerKind::Khatib => ControllerConfig::Khatib(KhatibGains::default()),
            ControllerKind::Harmonic => ControllerConfig::Harmonic(HarmonicParams::default()),
        }
    }
}

impl fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown controller name; its message lists the known ones.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownController(pub String);

impl fmt::Display for UnknownController {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<String> = KINDS.iter().map(|k| format!("\"{k}\"")).collect();
        write!(
            f,
            "unknown controller \"{}\", expected one of {}",
            self.0,
            names.join(", ")
        )
    }
}

impl core::error::Error for UnknownController {}

impl FromStr for ControllerKind {
    type Err = UnknownController;
    fn from_str(s: &str) -> Result<Self, UnknownController> {
        KINDS
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| UnknownController(s.to_owned()))
    }
}

impl Default for ControllerConfig {
    /// The paper's fuzzy controller with [`FuzzyGains::paper_defaults`].
    fn default() -> Self {
        ControllerConfig::Fuzzy(FuzzyGains::default())
    }
}

impl ControllerConfig {
    /// The kind.
    pub const fn kind(&self) -> ControllerKind {
        match self {
            ControllerConfig::Fuzzy(_) => ControllerKind::Fuzzy,
            ControllerConfig::PdGravity(_) => ControllerKind::PdGravity,
            ControllerConfig::Khatib(_) => ControllerKind::Khatib,
            ControllerConfig::Harmonic(_) => ControllerKind::Harmonic,
        }
    }

    /// What a table with only this `kind` (and, for the fuzzy law, its `preset`) reads as:
    /// the kind's defaults, the preset's for the fuzzy law ([`FuzzyGains::preset_defaults`]).
    /// Writing a scenario leaves out the keys equal to these.
    pub fn defaults_of_preset(&self) -> ControllerConfig {
        match self {
            ControllerConfig::Fuzzy(g) => {
                ControllerConfig::Fuzzy(FuzzyGains::preset_defaults(g.preset))
            }
            other => other.kind().default_config(),
        }
    }

    /// Checks the gains without building anything (the harmonic field is only built by
    /// [`ControllerConfig::build`]). Errors name the key (`Df[0]`, `rho0`, `grid`, ...).
    pub fn validate(&self) -> Result<(), ArmError> {
        match self {
            ControllerConfig::Fuzzy(g) => g.validate(),
            ControllerConfig::PdGravity(g) => g.validate(),
            ControllerConfig::Khatib(g) => g.validate(),
            ControllerConfig::Harmonic(p) => p.validate(),
        }
    }

    /// The controller for `arm` (its model of the plant); the harmonic field is built for
    /// `obstacles` posed at `t = 0` and `goal` (rad). Cost: microseconds, except the
    /// harmonic field (milliseconds to a second: a clearance grid and a panel solve).
    pub fn build(
        &self,
        arm: &TwoLinkArm,
        obstacles: &[Obstacle],
        goal: Vec2,
    ) -> Result<AnyController, ArmError> {
        let arm = *arm;
        Ok(match self {
            ControllerConfig::Fuzzy(g) => FuzzyReactive::new(arm, *g)?.into(),
            ControllerConfig::PdGravity(g) => PdGravity::new(arm, *g)?.into(),
            ControllerConfig::Khatib(g) => Khatib::new(arm, *g)?.into(),
            ControllerConfig::Harmonic(p) => {
                HarmonicController::new(arm, obstacles, goal, *p)?.into()
            }
        })
    }

    /// The configuration a built controller was made from (its gains; the arm and, for
    /// the harmonic field, the scene and the goal are not part of it):
    /// `ControllerConfig::of(&c).build(c.arm(), ..)` makes the same law.
    pub fn of(controller: &AnyController) -> Self {
        match controller {
            AnyController::Fuzzy(c) => ControllerConfig::Fuzzy(*c.gains()),
            AnyController::PdGravity(c) => ControllerConfig::PdGravity(*c.gains()),
            AnyController::Khatib(c) => ControllerConfig::Khatib(*c.gains()),
            AnyController::Harmonic(c) => ControllerConfig::Harmonic(*c.params()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::part_to_node;
    use crate::scenario::value_ser::Node;

    #[test]
    fn every_kind_has_one_name_in_files_in_from_str_and_in_the_built_controller() {
        use crate::control::Controller;
        let arm = TwoLinkArm::paper();
        for kind in KINDS {
            let config = kind.default_config();
            assert_eq!(config.kind(), kind);
            assert_eq!(kind.name().parse::<ControllerKind>(), Ok(kind));
            let Node::Map(entries) = part_to_node(&config).unwrap() else {
                panic!("{kind}: not a table")
            };
            assert_eq!(
                entries.first(),
                Some(&("kind".to_owned(), Node::Str(kind.name().to_owned()))),
                "{kind}: the file's tag"
            );
            let built = config.build(&arm, &[], Vec2::new(0.5, 0.3)).unwrap();
            assert_eq!(built.name(), kind.name());
        }
        let e = "magic".parse::<ControllerKind>().unwrap_err();
        assert!(e.to_string().contains("\"pd_gravity\""), "{e}");
    }
}

//! One type for the four controllers of the crate, so a scenario can pick one at run time
//! while the simulation loop keeps static dispatch: [`AnyController`] implements
//! [`Controller`] by a `match` (no trait object, no heap access per tick beyond what the
//! controller itself reads).

use crate::control::fuzzy_reactive::{FuzzyReactive, FuzzyState};
use crate::control::harmonic::HarmonicController;
use crate::control::khatib::Khatib;
use crate::control::pd_gravity::PdGravity;
use crate::control::{ControlInput, ControlOutput, Controller};

/// Any controller of the crate.
///
/// The variants differ in size (the fuzzy controller carries its two rule bases inline,
/// about 1 KiB; the harmonic one holds its panels on the heap), and they are kept inline
/// on purpose: one `AnyController` per simulation, no boxing, no indirection in `torque`.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)]
pub enum AnyController {
    /// The paper's fuzzy reactive law, eq. (17).
    Fuzzy(FuzzyReactive),
    /// PD plus gravity, eq. (14).
    PdGravity(PdGravity),
    /// Khatib's FIRAS repulsion plus a quadratic goal well.
    Khatib(Khatib),
    /// The harmonic potential field, eq. (16).
    Harmonic(HarmonicController),
}

impl AnyController {
    /// The arm model the controller was built for (its G(q) and geometry).
    pub fn arm(&self) -> &crate::model::arm::TwoLinkArm {
        match self {
            AnyController::Fuzzy(c) => c.arm(),
            AnyController::PdGravity(c) => c.arm(),
            AnyController::Khatib(c) => c.arm(),
            AnyController::Harmonic(c) => c.arm(),
        }
    }
}

/// The memory of one run of an [`AnyController`]: the state of the variant that runs.
///
/// `Default` is [`AnyState::Fresh`] (nothing remembered yet); the first tick replaces it
/// by the running variant's fresh state. A state of another variant (a controller swapped
/// mid-run for one of another kind) is likewise replaced by a fresh one, never misread;
/// a swap within a kind (a replanned harmonic field) keeps it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum AnyState {
    /// No tick yet.
    #[default]
    Fresh,
    /// [`FuzzyReactive`]'s memory.
    Fuzzy(FuzzyState),
    /// The baselines are memoryless.
    Memoryless,
}

impl Controller for AnyController {
    type State = AnyState;

    #[inline]
    fn torque(&self, state: &mut AnyState, input: &ControlInput<'_>) -> ControlOutput {
        match self {
            AnyController::Fuzzy(c) => {
                if !matches!(state, AnyState::Fuzzy(_)) {
                    *state = AnyState::Fuzzy(FuzzyState::default());
                }
                match state {
                    AnyState::Fuzzy(s) => c.torque(s, input),
                    // Unreachable (set just above); a fresh memory keeps it panic-free.
                    _ => c.torque(&mut FuzzyState::default(), input),
                }
            }
            AnyController::PdGravity(c) => {
                *state = AnyState::Memoryless;
                c.torque(&mut (), input)
            }
            AnyController::Khatib(c) => {
                *state = AnyState::Memoryless;
                c.torque(&mut (), input)
            }
            AnyController::Harmonic(c) => {
                *state = AnyState::Memoryless;
                c.torque(&mut (), input)
            }
        }
    }

    fn name(&self) -> &'static str {
        match self {
            AnyController::Fuzzy(c) => c.name(),
            AnyController::PdGravity(c) => c.name(),
            AnyController::Khatib(c) => c.name(),
            AnyController::Harmonic(c) => c.name(),
        }
    }
}

impl From<FuzzyReactive> for AnyController {
    fn from(c: FuzzyReactive) -> Self {
        AnyController::Fuzzy(c)
    }
}

impl From<PdGravity> for AnyController {
    fn from(c: PdGravity) -> Self {
        AnyController::PdGravity(c)
    }
}

impl From<Khatib> for AnyController {
    fn from(c: Khatib) -> Self {
        AnyController::Khatib(c)
    }
}

impl From<HarmonicController> for AnyController {
    fn from(c: HarmonicController) -> Self {
        AnyController::Harmonic(c)
    }
}

//! Integration tests of `arm_dyn::model` (and `arm_dyn::integrate`): the arm's parameters,
//! kinematics, dynamics and the fixed-step integrators.

mod dynamics_laws;
mod dynamics_parameters;
mod kinematics_laws;

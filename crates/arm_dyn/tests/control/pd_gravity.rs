//! Laws the PD-plus-gravity baseline (eq. 14) must obey.

use arm_dyn::control::pd_gravity::{PdGains, PdGravity};
use arm_dyn::control::Controller;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::{TwoLinkArm, PAPER_KD};
use arm_dyn::{ArmError, ArmState, Vec2};
use proptest::prelude::*;

use crate::tick;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn pd_gravity_is_eq14(
        q1 in -3.2..3.2f64, q2 in -3.0..3.0f64,
        v1 in -3.0..3.0f64, v2 in -3.0..3.0f64,
        g1 in -3.2..3.2f64, g2 in -3.0..3.0f64,
        kp1 in 0.0..50.0f64, kp2 in 0.0..50.0f64,
        kd1 in 0.0..20.0f64, kd2 in 0.0..20.0f64,
    ) {
        let arm = TwoLinkArm::paper();
        let gains = PdGains { kp: [kp1, kp2], kd: [kd1, kd2] };
        let c = PdGravity::new(arm, gains).unwrap();
        let q = Vec2::new(q1, q2);
        let qdot = Vec2::new(v1, v2);
        let goal = Vec2::new(g1, g2);
        // Obstacles are ignored: sensing one changes nothing.
        let obstacles = [Obstacle::disk(arm.tip(q) + Vec2::new(0.05, 0.0), 0.1).unwrap()];
        let (out, _) = tick(&c, &arm, ArmState::new(q, qdot), goal, &obstacles, 0.0);
        // T = G(q) + K_p e + K_D edot, e = q_d - q (12), edot = -qdot (13).
        let e = goal - q;
        let g = arm.gravity(q);
        for i in 0..2 {
            let want = g[i] + gains.kp[i] * e[i] + gains.kd[i] * (-qdot[i]);
            prop_assert!((out.tau[i] - want).abs() <= 1e-12 * (1.0 + want.abs()));
        }
        prop_assert_eq!(out.observation.e, e);
        prop_assert_eq!(out.observation.d, [f64::INFINITY; 2]);
        let j = 0.5 * (kp1 * e.x * e.x + kp2 * e.y * e.y);
        prop_assert!((out.observation.potential.unwrap() - j).abs() <= 1e-12 * (1.0 + j));
    }
}

#[test]
fn pd_gravity_defaults_and_validation() {
    let g = PdGains::paper_defaults();
    assert_eq!(g.kd, PAPER_KD);
    assert_eq!(g.kp, [2.0, 5.0]);
    assert_eq!(PdGains::default(), g);
    let c = PdGravity::paper();
    assert_eq!(c.name(), "pd_gravity");
    assert_eq!(c.gains(), &g);
    assert_eq!(c.arm(), &TwoLinkArm::paper());
    let arm = TwoLinkArm::paper();
    let err = |gains| PdGravity::new(arm, gains).unwrap_err();
    assert_eq!(
        err(PdGains {
            kp: [-1.0, 5.0],
            ..g
        }),
        ArmError::Negative {
            name: "kp[0]",
            value: -1.0
        }
    );
    assert!(matches!(
        err(PdGains {
            kd: [8.0, f64::NAN],
            ..g
        }),
        ArmError::NonFinite { name: "kd[1]", .. }
    ));
    // At the goal, at rest: gravity only.
    let q = Vec2::new(-1.0, 0.3);
    let (out, _) = tick(&c, &arm, ArmState::at_rest(q), q, &[], 0.0);
    assert_eq!(out.tau, arm.gravity(q));
    assert_eq!(out.observation.potential, Some(0.0));
}
